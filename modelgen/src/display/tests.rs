//! One test per rewrite of the display simplifier, in the s-expression form.

use super::{formula, operations};
use crate::expr::{Names, Pool, TextStyle};

struct TestNames;

impl Names for TestNames {
    fn parameter(&self, i: u32) -> String {
        ["m", "l1", "l2", "l6", "l7", "d2"][i as usize].to_string()
    }
    fn coordinate(&self, i: u32) -> String {
        format!("theta{}", i + 1)
    }
}

fn show(s: &str) -> String {
    show_in(s, TextStyle::Text)
}

fn show_in(s: &str, style: TextStyle) -> String {
    let mut p = Pool::new();
    let e = p.parse(s).expect("a valid s-expression");
    formula(&p, e, &TestNames, style).expect("small enough")
}

#[test]
fn collects_like_terms_and_cancels() {
    // 1/12 d² m + 1/4 m d² → d²·m/3; −2P(…) + 2P(…) cancels.
    assert_eq!(show("(+ (* 0.08333333333333333 p5 p5 p0) (* 0.25 p0 p5 p5))"), "m*d2^2/3");
    assert_eq!(show("(+ (* -2 p1 (+ p0 p2)) (* 2 p1 (+ p0 p2)))"), "0");
}

#[test]
fn pythagoras() {
    // m sin²θ1 + m cos²θ1 = m, also inside products.
    assert_eq!(show("(+ (* p0 (sin q0) (sin q0)) (* p0 (cos q0) (cos q0)))"), "m");
    assert_eq!(show("(* (sin q1) (+ (* p1 (sin q0) (sin q0)) (* p1 (cos q0) (cos q0))))"), "l1*sin(theta2)");
}

#[test]
fn angle_sums_and_differences() {
    assert_eq!(show("(+ (* (cos q1) (cos q3)) (* -1 (sin q1) (sin q3)))"), "cos(theta2 + theta4)");
    assert_eq!(show("(+ (* (cos q1) (cos q3)) (* (sin q1) (sin q3)))"), "cos(theta2 - theta4)");
    assert_eq!(show("(+ (* (sin q0) (cos q1)) (* (cos q0) (sin q1)))"), "sin(theta1 + theta2)");
    // Three joints: cos(θ1 + θ2) cos θ3 − sin(θ1 + θ2) sin θ3.
    let c12 = "(+ (* (cos q0) (cos q1)) (* -1 (sin q0) (sin q1)))";
    let s12 = "(+ (* (sin q0) (cos q1)) (* (cos q0) (sin q1)))";
    assert_eq!(show(&format!("(+ (* {c12} (cos q2)) (* -1 {s12} (sin q2)))")), "cos(theta1 + theta2 + theta3)");
}

#[test]
fn powers_where_a_textbook_writes_them() {
    // m l1² cos²θ2 + l2 sinθ1 cosθ1: powers, not double angles.
    let s = show("(* p0 p1 p1 (cos q1) (cos q1))");
    assert_eq!(s, "m*l1^2*cos(theta2)^2");
}

#[test]
fn short_decimals_and_fractions() {
    assert_eq!(show("(* 0.00009999999999999999 p0)"), "0.0001*m");
    assert_eq!(show("(* 0.3333333333333333 p0)"), "m/3");
    assert_eq!(show("(* 0.5833333333333334 p0)"), "7*m/12");
    assert_eq!(show("(+ 0.00015 (* 0.00009999999999999999 p0))"), "0.00015 + 0.0001*m");
}

#[test]
fn factors_parameter_groups() {
    // l6 sinθ3 + l7 sinθ3 → (l6 + l7) sinθ3, the paper's grouping.
    assert_eq!(show("(+ (* p3 (sin q2)) (* p4 (sin q2)))"), "(l6 + l7)*sin(theta3)");
    // A common numeric content pulls out: 9.81 m l1 cosθ1 + 9.81 m l2 cosθ1.
    assert_eq!(show("(+ (* 9.81 p0 p1 (cos q0)) (* 9.81 p0 p2 (cos q0)))"), "9.81*m*(l1 + l2)*cos(theta1)");
}

#[test]
fn textbook_order() {
    // Constants first, then by trigonometric degree.
    let s = show("(+ (* p1 (cos q1) (cos q2)) (* p2 (cos q1)) p0)");
    assert_eq!(s, "m + l2*cos(theta2) + l1*cos(theta2)*cos(theta3)");
}

#[test]
fn latex() {
    let s = show_in(
        "(+ (* 0.08333333333333333 p0 (cos q1) (cos q3)) (* -0.08333333333333333 p0 (sin q1) (sin q3)))",
        TextStyle::Latex,
    );
    assert_eq!(s, "\\tfrac{1}{12} m \\cos(\\theta_2 + \\theta_4)");
    assert_eq!(show_in("(* p1 qd0 qd0)", TextStyle::Latex), "l_1 \\dot{\\theta}_1^{2}");
}

#[test]
fn kept_whole_nodes_print_simplified_parts() {
    assert_eq!(show("(tanh (* 100 (+ qd0 (* 0 qd1))))"), "tanh(100*theta1_dot)");
}

#[test]
fn counts_operations_as_the_fixture_script() {
    assert_eq!(operations("-2*x + cos(a - b)^2"), 6);
    assert_eq!(operations("m"), 0);
}

#[test]
fn products_that_differ_in_one_parameter_merge() {
    // l1 (m + 2 d2) sinθ1 + l2 (m + 2 d2) sinθ1 → (l1 + l2)(m + 2 d2) sinθ1.
    let s = show("(+ (* p1 p0 (sin q0)) (* p2 p0 (sin q0)) (* 2 p1 p5 (sin q0)) (* 2 p2 p5 (sin q0)))");
    assert_eq!(s, "(l1 + l2)*(m + 2*d2)*sin(theta1)");
}

#[test]
fn kept_whole_nodes_can_be_named_and_defined_once() {
    let mut p = Pool::new();
    let e = p.parse("(+ (* p0 (tanh qd0)) (* p1 (tanh qd0)))").unwrap();
    let kept = super::kept_whole(&p, &[e]);
    assert_eq!(kept.len(), 1);
    let named: super::Named = [(kept[0], ("s0".to_string(), "s_{0}".to_string()))].into();
    assert_eq!(super::formula_named(&p, e, &TestNames, TextStyle::Text, &named).unwrap(), "s0*(m + l1)");
    let (text, latex) = super::definition_text_and_latex(&p, kept[0], &TestNames, &named);
    assert_eq!((text.as_str(), latex.as_str()), ("tanh(theta1_dot)", "\\tanh\\left(\\dot{\\theta}_1\\right)"));
}
