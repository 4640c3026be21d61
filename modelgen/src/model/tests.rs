//! The recursion against differentiation of positions, on the built-in layout
//! and its serial twin.

use super::*;
use crate::expr::Env;
use crate::layout::{Convention, Layout};

fn states(dof: usize, n: usize) -> Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    // A small deterministic generator keeps this test free of dependencies.
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
    };
    (0..n)
        .map(|_| {
            ((0..dof).map(|_| next()).collect(), (0..dof).map(|_| next()).collect(), (0..dof).map(|_| next()).collect())
        })
        .collect()
}

fn check_recursion_equals_differentiation(layout: &Layout) {
    let mut model = Model::new(layout);
    let params = layout.parameter_values(layout.default_size);
    for (k, point) in model.points.clone().iter().enumerate() {
        for axis in 0..3 {
            let dv = model.pool.time_derivative(point.position[axis]);
            let da = model.pool.time_derivative(point.velocity[axis]);
            for (q, qd, qdd) in states(layout.dof(), 20) {
                let env = Env { params: &params, q: &q, qd: &qd, qdd: &qdd, ext: &[] };
                let v = model.pool.eval(&[point.velocity[axis], dv, point.acceleration[axis], da], &env);
                assert!((v[0] - v[1]).abs() < 1e-12, "velocity of point {k} axis {axis}: {} vs {}", v[0], v[1]);
                assert!((v[2] - v[3]).abs() < 1e-11, "acceleration of point {k} axis {axis}: {} vs {}", v[2], v[3]);
            }
        }
    }
}

#[test]
fn absolute_recursion_equals_differentiation() {
    check_recursion_equals_differentiation(&Layout::default_layout());
}

#[test]
fn serial_recursion_equals_differentiation() {
    let mut layout = Layout::default_layout();
    layout.convention = Convention::Serial;
    check_recursion_equals_differentiation(&layout);
}

#[test]
fn absolute_point_b_is_the_papers_eq_29() {
    let model = Model::new(&Layout::default_layout());
    let b = model.layout.point("B").unwrap();
    let names = crate::layout::LayoutNames(&model.layout);
    let show = |id| model.pool.display(id, &names, crate::expr::TextStyle::Text);
    assert_eq!(show(model.points[b].position[0]), "l1 - l2*cos(theta1)");
    assert_eq!(show(model.points[b].position[1]), "l2*sin(theta1)");
    assert_eq!(show(model.points[b].velocity[0]), "l2*theta1_dot*sin(theta1)");
    assert_eq!(show(model.points[b].velocity[1]), "l2*theta1_dot*cos(theta1)");
}

/// Bound on the nodes the derivative functions reach for the default layout
/// (1,773 now; the functions' own nodes included, as they share them).
const DERIVATIVE_NODES: usize = 2200;

#[test]
fn model_stays_small() {
    let model = Model::new(&Layout::default_layout());
    // What the emitted functions reach (1,983 now): the arena also keeps the
    // nodes that like-term collection replaced.
    // The regressor functions are counted on their own.
    // So are the derivative functions (`derivatives`), which come last.
    let regressor = ["regressor", "standard_parameters", "base_regressor", "base_parameters"];
    let derivatives =
        ["rigid_body_torque_derivatives", "inverse_dynamics_derivatives", "interaction_velocity_derivatives"];
    let mut functions = crate::program::catalog(&model);
    let (deriv, kept): (Vec<_>, Vec<_>) = functions.drain(..).partition(|f| derivatives.contains(&f.name));
    assert_eq!(deriv.len(), derivatives.len(), "the derivative functions are emitted");
    let live = model.pool.dag_size(deriv.iter().flat_map(|f| f.roots()));
    assert!(live < DERIVATIVE_NODES, "{live} nodes reached by the derivative functions");
    let functions = kept;
    let (reg, rest): (Vec<_>, Vec<_>) = functions.iter().partition(|f| regressor.contains(&f.name));
    let live = model.pool.dag_size(rest.iter().flat_map(|f| f.roots()));
    assert!(live < 2500, "{live} nodes reached by the emitted functions (kinematics and dynamics)");
    assert_eq!(reg.len(), regressor.len(), "the regressor functions are emitted");
    let live = model.pool.dag_size(reg.iter().flat_map(|f| f.roots()));
    assert!(live < 1500, "{live} nodes reached by the regressor functions");
}

/// The Newton–Euler torques equal the Euler–Lagrange equations built from the
/// model's own kinetic and potential energy, by symbolic differentiation:
/// `τ_i = d/dt(∂T/∂q̇_i) − ∂T/∂q_i + ∂V/∂q_i` — and `M_ij = ∂²T/∂q̇_i∂q̇_j`.
fn check_newton_euler_equals_lagrange(layout: &Layout) {
    let mut model = Model::new(layout);
    let d = model.dynamics.clone();
    let pool = &mut model.pool;
    let dof = layout.dof();
    let mut lagrange = Vec::new();
    let mut mass = Vec::new();
    for i in 0..dof as u32 {
        let dt_dqd = pool.partial(d.kinetic_energy, crate::expr::Var::Qd(i));
        let ddt = pool.time_derivative(dt_dqd);
        let dt_dq = pool.partial(d.kinetic_energy, crate::expr::Var::Q(i));
        let dv_dq = pool.partial(d.potential_energy, crate::expr::Var::Q(i));
        let e = pool.sub(ddt, dt_dq);
        lagrange.push(pool.add(e, dv_dq));
        for j in 0..dof as u32 {
            mass.push(pool.partial(dt_dqd, crate::expr::Var::Qd(j)));
        }
    }
    let params = layout.parameter_values(layout.default_size);
    for (q, qd, qdd) in states(dof, 25) {
        let env = Env { params: &params, q: &q, qd: &qd, qdd: &qdd, ext: &[] };
        let ne = pool.eval(&d.rigid_body, &env);
        let el = pool.eval(&lagrange, &env);
        let scale = ne.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        for i in 0..dof {
            assert!(
                (ne[i] - el[i]).abs() < 1e-10 * scale,
                "{}: τ_{i} Newton–Euler {} vs Lagrange {}",
                layout.name,
                ne[i],
                el[i]
            );
        }
        let m_ne: Vec<f64> = d.mass_matrix.iter().flat_map(|r| pool.eval(r, &env)).collect();
        let m_el = pool.eval(&mass, &env);
        for (a, b) in m_ne.iter().zip(&m_el) {
            assert!((a - b).abs() < 1e-12 * (1.0 + b.abs()), "{}: M {a} vs ∂²T/∂q̇² {b}", layout.name);
        }
    }
}

#[test]
fn newton_euler_equals_lagrange_absolute() {
    check_newton_euler_equals_lagrange(&Layout::default_layout());
}

#[test]
fn newton_euler_equals_lagrange_serial() {
    let mut layout = Layout::default_layout();
    layout.convention = Convention::Serial;
    check_newton_euler_equals_lagrange(&layout);
}

/// The emitted Coriolis matrix (½ ∂(C q̇)/∂q̇) is the Christoffel-symbol matrix.
#[test]
fn coriolis_matrix_is_the_christoffel_matrix() {
    for convention in [Convention::Absolute, Convention::Serial] {
        let mut layout = Layout::default_layout();
        layout.convention = convention;
        let mut model = Model::new(&layout);
        let m = model.dynamics.mass_matrix.clone();
        let c = super::christoffel(&mut model.pool, &m);
        let params = layout.parameter_values(0);
        for (q, qd, _) in states(layout.dof(), 10) {
            let env = Env { params: &params, q: &q, qd: &qd, qdd: &[], ext: &[] };
            for (row, want) in model.dynamics.coriolis_matrix.iter().zip(&c) {
                let (a, b) = (model.pool.eval(row, &env), model.pool.eval(want, &env));
                for (x, y) in a.iter().zip(&b) {
                    assert!((x - y).abs() < 1e-12 * (1.0 + y.abs()), "{convention:?}: {x} vs {y}");
                }
            }
        }
    }
}
