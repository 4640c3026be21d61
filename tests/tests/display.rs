//! Issue #16's acceptance tests for the display simplifier (`modelgen::display`,
//! what `modelgen show` and `modelgen doc` print).
//!
//! For every entry of M and g of the 1- to 4-DOF shipped layouts, the shown
//! formula is read back by the small infix parser below (it shares no code
//! with modelgen's printer or expression core) and
//! - has no more operations than SymPy's `trigsimp` of the expanded formula
//!   (`modelgen/tests/fixtures/trigsimp_ops.tsv`, written once by
//!   `tools/trigsimp_fixtures.py`; operations are binary operators, unary
//!   minuses and calls, counted here on the text);
//! - evaluates to the emitted `mass_matrix` / `gravity_torque` at random
//!   joint states (the layout's default parameters) within 1e-12 relative to
//!   the largest entry, and to the model at random parameters too.
//!
//! The SCARA's mass matrix prints in the textbook form of an RRPR arm.

use modelgen::expr::{Env, TextStyle};
use modelgen::layout::LayoutNames;
use modelgen::{Layout, Model};
use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng};
use std::collections::HashMap;

const TOL: f64 = 1e-12;

/// An infix formula read back: its value and its operation count.
struct Reader<'a> {
    chars: Vec<char>,
    at: usize,
    vars: &'a HashMap<String, f64>,
    ops: usize,
}

impl Reader<'_> {
    fn peek(&mut self) -> Option<char> {
        while self.chars.get(self.at) == Some(&' ') {
            self.at += 1;
        }
        self.chars.get(self.at).copied()
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(c) {
            self.at += 1;
            true
        } else {
            false
        }
    }

    fn sum(&mut self) -> f64 {
        let mut v = if self.eat('-') {
            self.ops += 1;
            -self.product()
        } else {
            self.product()
        };
        loop {
            if self.eat('+') {
                self.ops += 1;
                v += self.product();
            } else if self.eat('-') {
                self.ops += 1;
                v -= self.product();
            } else {
                return v;
            }
        }
    }

    fn product(&mut self) -> f64 {
        let mut v = self.power();
        loop {
            if self.eat('*') {
                self.ops += 1;
                v *= self.power();
            } else if self.eat('/') {
                self.ops += 1;
                v /= self.power();
            } else {
                return v;
            }
        }
    }

    fn power(&mut self) -> f64 {
        let base = self.atom();
        if self.eat('^') {
            self.ops += 1;
            let e = self.atom();
            return base.powf(e);
        }
        base
    }

    fn atom(&mut self) -> f64 {
        if self.eat('(') {
            let v = self.sum();
            assert!(self.eat(')'), "unbalanced parenthesis at {}", self.at);
            return v;
        }
        let start = self.at;
        while self.at < self.chars.len()
            && (self.chars[self.at].is_alphanumeric() || "_.".contains(self.chars[self.at]))
        {
            self.at += 1;
        }
        let word: String = self.chars[start..self.at].iter().collect();
        assert!(!word.is_empty(), "expected a number or name at {start}");
        if word.starts_with(|c: char| c.is_ascii_digit()) {
            return word.parse().unwrap_or_else(|_| panic!("bad number {word}"));
        }
        if self.eat('(') {
            self.ops += 1;
            let arg = self.sum();
            assert!(self.eat(')'), "unbalanced call");
            return match word.as_str() {
                "sin" => arg.sin(),
                "cos" => arg.cos(),
                "tanh" => arg.tanh(),
                "sqrt" => arg.sqrt(),
                "sign" => arg.signum() * (arg != 0.0) as i32 as f64,
                other => panic!("unknown function {other}"),
            };
        }
        *self.vars.get(&word).unwrap_or_else(|| panic!("unknown name {word}"))
    }
}

/// `(value, operations)` of `text` with `vars`.
fn read(text: &str, vars: &HashMap<String, f64>) -> (f64, usize) {
    let mut r = Reader { chars: text.chars().collect(), at: 0, vars, ops: 0 };
    let v = r.sum();
    assert_eq!(r.peek(), None, "trailing text in {text}");
    (v, r.ops)
}

fn fixtures() -> HashMap<(String, String), usize> {
    let text = include_str!("../../modelgen/tests/fixtures/trigsimp_ops.tsv");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            ((f[0].to_string(), f[1].to_string()), f[2].parse().expect("a count"))
        })
        .collect()
}

/// The shown M (upper triangle) and g entries of `name`: `(label, root, text)`.
fn shown(model: &Model) -> Vec<(String, modelgen::expr::ExprId, String)> {
    let names = LayoutNames(&model.layout);
    let d = &model.dynamics;
    let mut out = Vec::new();
    for (i, row) in d.mass_matrix.iter().enumerate() {
        for (j, &r) in row.iter().enumerate().skip(i) {
            out.push((format!("M_{}_{}", i + 1, j + 1), r));
        }
    }
    for (c, &r) in model.layout.coordinates.iter().zip(&d.gravity) {
        out.push((format!("g_{}", c.name), r));
    }
    out.into_iter()
        .map(|(l, r)| {
            let text = modelgen::display::formula(&model.pool, r, &names, TextStyle::Text).expect("small enough");
            (l, r, text)
        })
        .collect()
}

fn load(name: &str) -> Model {
    let path = format!("{}/../generated/layouts/{name}.yaml", env!("CARGO_MANIFEST_DIR"));
    let layout = Layout::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    Model::new(&layout)
}

/// Variables of the printed text at parameters `params` and joint angles `q`.
fn variables(model: &Model, params: &[f64], q: &[f64]) -> HashMap<String, f64> {
    let mut vars: HashMap<String, f64> =
        model.layout.parameters.iter().zip(params).map(|(p, &v)| (p.name.clone(), v)).collect();
    for (c, &v) in model.layout.coordinates.iter().zip(q) {
        vars.insert(c.name.clone(), v);
    }
    vars
}

/// The emitted `(M, g)` at joint angles `q`, default parameters.
type Emitted = dyn Fn(&[f64]) -> (DMatrix<f64>, DVector<f64>);

/// Checks every shown entry of `name` against the fixture, `emitted(q)` = (M, g)
/// at the default parameters, and the model at random parameters.
fn check(name: &str, emitted: &Emitted) {
    let model = load(name);
    let fixture = fixtures();
    let entries = shown(&model);
    let defaults = model.layout.parameter_values(model.layout.default_size);
    let n = model.layout.coordinates.len();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(16);
    for (label, _, text) in &entries {
        let bound = fixture[&(name.to_string(), label.clone())];
        let (_, ops) = read(text, &variables(&model, &defaults, &vec![0.0; n]));
        assert!(ops <= bound, "{name} {label}: {ops} operations, trigsimp has {bound}:\n{text}");
    }
    for _ in 0..200 {
        let q: Vec<f64> = (0..n).map(|_| rng.gen_range(-3.0..3.0)).collect();
        let (m, g) = emitted(&q);
        let vars = variables(&model, &defaults, &q);
        let m_scale = m.amax().max(f64::MIN_POSITIVE);
        let g_scale = g.amax().max(1.0);
        for (label, _, text) in &entries {
            let (value, _) = read(text, &vars);
            let (want, scale) = match label.strip_prefix("M_") {
                Some(ij) => {
                    let (i, j) = ij.split_once('_').unwrap();
                    (m[(i.parse::<usize>().unwrap() - 1, j.parse::<usize>().unwrap() - 1)], m_scale)
                }
                None => {
                    let c = model.layout.coordinates.iter().position(|c| format!("g_{}", c.name) == *label).unwrap();
                    (g[c], g_scale)
                }
            };
            assert!(
                (value - want).abs() <= TOL * scale,
                "{name} {label} at q = {q:?}: shown {value}, emitted {want}\n{text}"
            );
        }
        // Random parameters against the model itself (the emitted module has its defaults).
        let params: Vec<f64> = defaults.iter().map(|v| v * rng.gen_range(0.5..1.5)).collect();
        let vars = variables(&model, &params, &q);
        let zeros = vec![0.0; n];
        let ext = vec![0.0; 64];
        let env = Env { params: &params, q: &q, qd: &zeros, qdd: &zeros, ext: &ext };
        let values: Vec<f64> = entries.iter().map(|e| model.pool.eval_one(e.1, &env)).collect();
        let scale = values.iter().fold(f64::MIN_POSITIVE, |a, v| a.max(v.abs()));
        for ((label, _, text), want) in entries.iter().zip(values) {
            let (value, _) = read(text, &vars);
            assert!(
                (value - want).abs() <= TOL * scale.max(1.0),
                "{name} {label}: shown {value}, model {want}\n{text}"
            );
        }
    }
}

macro_rules! emitted {
    ($m:ident) => {
        |q: &[f64]| {
            use modelgen_generated::$m;
            let q = nalgebra::SVector::<f64, { $m::DOF }>::from_column_slice(q);
            let p = $m::Params::default();
            let m = $m::mass_matrix(&q, &p);
            let g = $m::gravity_torque(&q, &p);
            (DMatrix::from_column_slice($m::DOF, $m::DOF, m.as_slice()), DVector::from_column_slice(g.as_slice()))
        }
    };
}

#[test]
fn elbow_shown_dynamics_is_short_and_right() {
    check("elbow", &emitted!(elbow));
}

#[test]
fn wrist_shown_dynamics_is_short_and_right() {
    check("wrist", &emitted!(wrist));
}

#[test]
fn shoulder_elbow_shown_dynamics_is_short_and_right() {
    check("shoulder_elbow", &emitted!(shoulder_elbow));
}

#[test]
fn scara_shown_dynamics_is_short_and_right() {
    check("scara", &emitted!(scara));
}

/// An RRPR arm's M as a textbook writes it (Spong's SCARA with centred
/// links, `I = m d²/12`): per joint-angle term one mass combination,
/// `d1 d2 (m2 + 2 m3 + 2 m4) cos θ2`, the tool's offset in `cos θ4` and
/// `cos(θ2 + θ4)`; the quill moves only itself (`M_3_3 = m3 + m4`, zeros in
/// its row); θ1 enters nowhere.
#[test]
fn scara_mass_matrix_is_the_textbook_rrpr_form() {
    let model = load("scara");
    let text: HashMap<String, String> = shown(&model).into_iter().map(|(l, _, t)| (l, t)).collect();
    assert_eq!(
        text["M_1_1"],
        "0.00025 + d1^2*(m1/3 + m2 + m3 + m4) + d2^2*(m2/3 + m3 + m4) + 0.0001*m4 \
         + d1*d2*(m2 + 2*m3 + 2*m4)*cos(theta2) + 0.02*d1*m4*cos(theta2 + theta4) + 0.02*d2*m4*cos(theta4)"
    );
    assert_eq!(text["M_2_2"], "0.00025 + d2^2*(m2/3 + m3 + m4) + 0.0001*m4 + 0.02*d2*m4*cos(theta4)");
    assert_eq!(text["M_3_3"], "m3 + m4");
    assert_eq!(text["M_4_4"], "0.00015 + 0.0001*m4");
    for zero in ["M_1_3", "M_2_3", "M_3_4"] {
        assert_eq!(text[zero], "0", "{zero}");
    }
    assert!(text.values().all(|t| !t.contains("theta1")), "θ1 enters M nowhere");
    assert_eq!(text["g_P"], "9.81*(m3 + m4)");
}

/// `show --lumped`: M, C q̇ and g written in the base parameters, read back
/// with β from the model's base parameter values, equal the model's M, C q̇
/// and g at random states and parameters.
#[test]
fn lumped_dynamics_equal_the_model() {
    for name in ["scara", "shoulder_elbow", "wrist"] {
        let model = load(name);
        let lumped = modelgen::display::Lumped::new(&model).expect("the layout has mass data");
        let layout_names = LayoutNames(&model.layout);
        let names = modelgen::display::LumpedNames { inner: &layout_names, lumped: &lumped };
        let d = &model.dynamics;
        let n = model.layout.coordinates.len();
        let mut pairs = Vec::new(); // (lumped text, model root)
        for i in 0..n {
            for k in 0..n {
                pairs.push((lumped.mass_matrix[i][k], d.mass_matrix[i][k]));
            }
            pairs.push((lumped.coriolis[i], d.coriolis[i]));
            pairs.push((lumped.gravity[i], d.gravity[i]));
        }
        let texts: Vec<String> = pairs
            .iter()
            .map(|&(l, _)| modelgen::display::formula(&lumped.pool, l, &names, TextStyle::Text).expect("small enough"))
            .collect();
        let reg = model.regressor.as_ref().unwrap();
        let defaults = model.layout.parameter_values(model.layout.default_size);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1616);
        for _ in 0..50 {
            let params: Vec<f64> = defaults.iter().map(|v| v * rng.gen_range(0.5..1.5)).collect();
            let q: Vec<f64> = (0..n).map(|_| rng.gen_range(-3.0..3.0)).collect();
            let qd: Vec<f64> = (0..n).map(|_| rng.gen_range(-2.0..2.0)).collect();
            let zeros = vec![0.0; n];
            let ext = vec![0.0; 1024];
            let env = Env { params: &params, q: &q, qd: &qd, qdd: &zeros, ext: &ext };
            let mut vars = variables(&model, &params, &q);
            for (c, &v) in model.layout.coordinates.iter().zip(&qd) {
                vars.insert(format!("{}_dot", c.name), v);
            }
            for (j, &b) in reg.base.values.iter().enumerate() {
                vars.insert(reg.base.names[j].clone(), model.pool.eval_one(b, &env));
            }
            let wants: Vec<f64> = pairs.iter().map(|&(_, m)| model.pool.eval_one(m, &env)).collect();
            let scale = wants.iter().fold(1.0_f64, |a, v| a.max(v.abs()));
            for ((text, want), k) in texts.iter().zip(&wants).zip(0..) {
                let (value, _) = read(text, &vars);
                assert!((value - want).abs() <= 1e-10 * scale, "{name} lumped #{k}: {value} vs {want}\n{text}");
            }
        }
    }
}

/// `docs/appendix.md` (kept current by `modelgen/tests/docs.rs`) writes the
/// paper robot's eq. (18) row by row in the terms it prints above (M, C q̇, g,
/// τ_f, Σ JᵀΓ, each simplified): read back in order, every line defining a
/// name for the lines after it, `tau_theta_i` equals the emitted
/// `inverse_dynamics` at random states, forces and disturbances.
#[test]
fn the_documented_inverse_dynamics_equals_the_emitted_one() {
    use modelgen_generated::upper_limb;
    let doc = include_str!("../../docs/appendix.md");
    let from = doc.find("## Mass matrix").expect("the dynamics sections");
    let lines: Vec<(&str, &str)> = doc[from..]
        .lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| l.split_once(" = "))
        .take_while(|(name, _)| !name.starts_with("base_") && !name.contains('.'))
        .collect();
    assert!(lines.iter().any(|(n, _)| *n == "tau_theta7"), "the inverse-dynamics block is in the document");
    let model = load("upper_limb");
    let defaults = model.layout.parameter_values(model.layout.default_size);
    let p = upper_limb::Params::default();
    let n = upper_limb::DOF;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(18);
    for _ in 0..100 {
        let mut draw = |r: f64| -> Vec<f64> { (0..n).map(|_| rng.gen_range(-r..r)).collect() };
        let (q, qd, qdd, lambda) = (draw(3.0), draw(2.0), draw(5.0), draw(1.0));
        let forces: Vec<[f64; 3]> =
            (0..upper_limb::N_INTERACTION).map(|_| std::array::from_fn(|_| rng.gen_range(-20.0..20.0))).collect();
        let mut vars = variables(&model, &defaults, &q);
        for (k, c) in model.layout.coordinates.iter().enumerate() {
            vars.insert(format!("{}_dot", c.name), qd[k]);
            vars.insert(format!("{}_ddot", c.name), qdd[k]);
            vars.insert(format!("lambda_{}", k + 1), lambda[k]);
        }
        for (j, &point) in model.layout.interaction_points.iter().enumerate() {
            for (a, axis) in ["x", "y", "z"].iter().enumerate() {
                vars.insert(format!("F_{}_{axis}", model.layout.points[point].name), forces[j][a]);
            }
        }
        for (name, text) in &lines {
            let (value, _) = read(text, &vars);
            vars.insert(name.to_string(), value);
        }
        let v = |x: &[f64]| nalgebra::SVector::<f64, { upper_limb::DOF }>::from_column_slice(x);
        let f: [nalgebra::Vector3<f64>; upper_limb::N_INTERACTION] =
            std::array::from_fn(|j| nalgebra::Vector3::from(forces[j]));
        let tau = upper_limb::inverse_dynamics(&v(&q), &v(&qd), &v(&qdd), &f, &v(&lambda), &p);
        let scale = tau.amax().max(1.0);
        for (k, c) in model.layout.coordinates.iter().enumerate() {
            let shown = vars[&format!("tau_{}", c.name)];
            assert!((shown - tau[k]).abs() <= 1e-11 * scale, "tau_{}: documented {shown}, emitted {}", c.name, tau[k]);
        }
    }
}

/// `show --quantity christoffel`: every Christoffel symbol of the first kind
/// of M, simplified for reading and read back, gives the emitted `coriolis`
/// (C q̇) as `Σ_jk Γ_ijk q̇_j q̇_k` at random states.
#[test]
fn shown_christoffel_symbols_give_the_emitted_coriolis_torques() {
    macro_rules! check {
        ($m:ident) => {{
            use modelgen_generated::$m;
            let mut model = load(stringify!($m));
            let m = model.dynamics.mass_matrix.clone();
            let gamma = modelgen::model::christoffel_symbols(&mut model.pool, &m);
            let names = LayoutNames(&model.layout);
            let n = $m::DOF;
            let text: Vec<Vec<Vec<String>>> = gamma
                .iter()
                .map(|plane| {
                    plane
                        .iter()
                        .map(|row| {
                            row.iter()
                                .map(|&g| modelgen::display::formula(&model.pool, g, &names, TextStyle::Text).unwrap())
                                .collect()
                        })
                        .collect()
                })
                .collect();
            let defaults = model.layout.parameter_values(model.layout.default_size);
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(19);
            for _ in 0..100 {
                let q: Vec<f64> = (0..n).map(|_| rng.gen_range(-3.0..3.0)).collect();
                let qd: Vec<f64> = (0..n).map(|_| rng.gen_range(-2.0..2.0)).collect();
                let vars = variables(&model, &defaults, &q);
                let v = |x: &[f64]| nalgebra::SVector::<f64, { $m::DOF }>::from_column_slice(x);
                let c = $m::coriolis(&v(&q), &v(&qd), &$m::Params::default());
                let scale = c.amax().max(1e-3);
                for i in 0..n {
                    let mut sum = 0.0;
                    for j in 0..n {
                        for k in 0..n {
                            assert_eq!(text[i][j][k], text[i][k][j], "Γ is symmetric in j, k");
                            sum += read(&text[i][j][k], &vars).0 * qd[j] * qd[k];
                        }
                    }
                    assert!(
                        (sum - c[i]).abs() <= 1e-11 * scale,
                        "{} C q̇[{i}]: Σ Γ q̇ q̇ = {sum}, emitted {}",
                        stringify!($m),
                        c[i]
                    );
                }
            }
        }};
    }
    check!(elbow);
    check!(wrist);
    check!(shoulder_elbow);
    check!(scara);
}
