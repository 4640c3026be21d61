//! Expression tables: each row is one canonicalization or derivative fact.

use super::*;

/// Parses both forms into one pool: canonical forms are the same node.
fn same(input: &str, expected: &str) -> bool {
    let mut pool = Pool::new();
    let (a, b) = (pool.parse(input).unwrap(), pool.parse(expected).unwrap());
    a == b
}

#[test]
fn constructors_canonicalize() {
    let table = [
        ("(+ 1 2)", "3"),
        ("(+ q0 0)", "q0"),
        ("(* q0 1)", "q0"),
        ("(* q0 0)", "0"),
        ("(+ q0 q0)", "(* 2 q0)"),
        ("(- q0 q0)", "0"),
        ("(+ (* 2 p1) (* 3 p1))", "(* 5 p1)"),
        ("(* 2 (* 3 q1))", "(* 6 q1)"),
        ("(* q1 (* 3 q0))", "(* 3 (* q0 q1))"),
        ("(* q1 q0)", "(* q0 q1)"),
        ("(- (- q0))", "q0"),
        ("(/ q0 2)", "(* 0.5 q0)"),
        ("(/ q0 q0)", "1"),
        ("(sqrt 4)", "2"),
    ];
    for (input, expected) in table {
        assert!(same(input, expected), "canonical form of {input} is {expected}");
    }
}

#[test]
fn equal_terms_are_one_node() {
    let mut pool = Pool::new();
    let a = pool.parse("(+ (* p0 (cos q0)) p1)").unwrap();
    let b = pool.parse("(+ p1 (* (cos q0) p0))").unwrap();
    assert_eq!(a, b);
}

#[test]
fn time_derivatives() {
    let table = [
        ("(sin q0)", "(* (cos q0) qd0)"),
        ("(cos q0)", "(* -1 (* (sin q0) qd0))"),
        ("(* p0 q1)", "(* p0 qd1)"),
        ("qd2", "qdd2"),
        ("p3", "0"),
    ];
    for (input, expected) in table {
        let mut pool = Pool::new();
        let e = pool.parse(input).unwrap();
        let d = pool.time_derivative(e);
        let want = pool.parse(expected).unwrap();
        assert_eq!(pool.sexpr(d), pool.sexpr(want), "d/dt {input}");
    }
}

#[test]
fn partial_derivatives() {
    let mut pool = Pool::new();
    let e = pool.parse("(* p0 (sin q0) (cos q1) qd0)").unwrap();
    let d = pool.partial(e, Var::Q(1));
    let want = pool.parse("(- (* p0 (sin q0) (sin q1) qd0))").unwrap();
    assert_eq!(d, want);
    assert_eq!(pool.partial(e, Var::Qd(0)), pool.parse("(* p0 (sin q0) (cos q1))").unwrap());
}

#[test]
fn derivative_of_quotient_and_root_matches_finite_difference() {
    let mut pool = Pool::new();
    let e = pool.parse("(/ (sqrt (+ 2 (sin q0))) (+ 3 (cos q0)))").unwrap();
    let d = pool.partial(e, Var::Q(0));
    let f = |q: f64| pool.eval_one(e, &Env { q: &[q], ..Env::default() });
    let h = 1e-6;
    let fd = (f(0.3 + h) - f(0.3 - h)) / (2.0 * h);
    let exact = pool.eval_one(d, &Env { q: &[0.3], ..Env::default() });
    assert!((fd - exact).abs() < 1e-8, "{fd} vs {exact}");
}

#[test]
fn shared_subterms_are_differentiated_once() {
    let mut pool = Pool::new();
    let mut e = pool.parse("(sin q0)").unwrap();
    for _ in 0..40 {
        e = pool.mul(e, e); // (sin q0)^(2^40) as a 40-deep DAG
    }
    let before = pool.len();
    pool.time_derivative(e);
    assert!(pool.len() - before < 200, "derivative added {} nodes", pool.len() - before);
}

#[test]
fn substitution_removes_zeroed_terms() {
    let mut pool = Pool::new();
    let e = pool.parse("(+ (* p0 qdd0) (* p1 qd0 qd0))").unwrap();
    let zero = pool.zero();
    let r = pool.substitute(&[e], |_, n| matches!(n, Node::Var(Var::Qdd(_))).then_some(zero))[0];
    // Products are not re-associated: only local rules apply.
    assert_eq!(r, pool.parse("(* (* p1 qd0) qd0)").unwrap());
}

#[test]
fn infix_and_latex() {
    struct N;
    impl Names for N {
        fn parameter(&self, i: u32) -> String {
            format!("l{}", i + 1)
        }
        fn coordinate(&self, i: u32) -> String {
            format!("theta{}", i + 1)
        }
    }
    let mut pool = Pool::new();
    let e = pool.parse("(- p0 (* p1 (cos q0)))").unwrap();
    assert_eq!(pool.display(e, &N, TextStyle::Text), "l1 - l2*cos(theta1)");
    assert_eq!(pool.display(e, &N, TextStyle::Latex), "l_{1} - l_{2} \\cos\\theta_{1}");
    let v = pool.parse("(* p1 qd0 (sin q0))").unwrap();
    assert_eq!(pool.display(v, &N, TextStyle::Latex), "l_{2} \\dot{\\theta}_{1} \\sin\\theta_{1}");
}

/// Collects like terms of `input` as the only root, and checks the result is
/// `expected` (as a canonical node) and evaluates the same.
fn collects(input: &str, expected: &str) {
    let mut pool = Pool::new();
    let e = pool.parse(input).unwrap();
    let want = pool.parse(expected).unwrap();
    let got = pool.collect_like_terms(&[e])[0];
    assert_eq!(got, want, "{input} collects to {}, not {expected}", pool.sexpr(got));
    let env = Env { params: &[0.3, -1.7, 2.2], q: &[0.4, -0.9], qd: &[1.1, 0.6], ..Env::default() };
    let (a, b) = (pool.eval_one(e, &env), pool.eval_one(got, &env));
    assert!((a - b).abs() <= 1e-15 * a.abs().max(1.0), "{input}: {a} vs {b}");
}

#[test]
fn like_terms_collect_across_a_sum() {
    // Numeric coefficients at different depths of one sum.
    collects("(+ (+ qd0 (* 0.2 (sin q0))) (* 0.3 (sin q0)))", "(+ qd0 (* 0.5 (sin q0)))");
    collects("(+ (+ (* 2 qd1) qd0) (- qd1))", "(+ qd1 qd0)");
    collects("(+ (+ qd0 (sin q0)) (- (sin q0)))", "qd0");
    // Parameter coefficients on a shared factor: l6 x + l7 x → (l6 + l7) x.
    collects("(+ (+ (* p0 (cos q1)) qd0) (* p1 (cos q1)))", "(+ (* (+ p0 p1) (cos q1)) qd0)");
    collects("(+ (+ (* 2 (* p0 qd1)) qd0) (* p2 qd1))", "(+ (* (+ (* 2 p0) p2) qd1) qd0)");
    // Different factors stay apart.
    collects("(+ (* p0 (cos q1)) (* p1 (sin q1)))", "(+ (* p0 (cos q1)) (* p1 (sin q1)))");
}

#[test]
fn shared_sums_are_kept_whole() {
    let mut pool = Pool::new();
    // `s` is used by both roots: flattening it into `a` would compute it twice.
    let s = pool.parse("(+ qd0 (* 0.2 (sin q0)))").unwrap();
    let x = pool.parse("(* 0.3 (sin q0))").unwrap();
    let a = pool.add(s, x);
    let b = pool.parse("(* qd1 (+ qd0 (* 0.2 (sin q0))))").unwrap();
    let out = pool.collect_like_terms(&[a, b]);
    assert_eq!(out[0], a, "{}", pool.sexpr(out[0]));
    assert_eq!(out[1], b);
}
