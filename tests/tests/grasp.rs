//! The paper's SCARA grasp (eqs. 7–8): the emitted `scara::grasp` and
//! `scara::inverse_dynamics_with_object` against the independent reference
//! (`modelgen_tests::reference`, no code shared with the symbolic path), at
//! seeded random states and object masses.
//!
//! Eq. (8) as derived (the printed matrix has 0 where the third row's m
//! belongs, see docs/errata.md): with the jaw frame's z vertical,
//! `N_L − N_R = m a_x`, `2 F_y = m a_y`, `2 F_z − w = m a_z`, `a` the object's
//! acceleration in the jaw frame — the grasp point's, from the reference
//! kinematics — and `w = m g`. Eq. (7): the arm holding the object needs
//! `τ = rnea(q, q̇, q̈) − J_Gᵀ Γ` with the object's force on the arm
//! `Γ = m (g − a_G)`, which is also the reference's inverse dynamics with the
//! object added to the end body as a point mass.

use modelgen::Side;
use modelgen_generated::scara::{self, Params, Point, DOF};
use modelgen_tests::{adapter, reference};
use nalgebra::{DVector, SVector, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const STATES: usize = 500;
const TOL: f64 = 1e-9;
const G: f64 = 9.81;

fn close(got: f64, want: f64, scale: f64, what: &dyn Fn() -> String) {
    assert!((got - want).abs() <= TOL * scale.max(1.0), "{}: {got:e} vs {want:e}", what());
}

/// A random object mass and its layout-order parameter values.
fn params(rng: &mut ChaCha8Rng, layout: &modelgen::Layout) -> (Params, Vec<f64>, f64) {
    let mut p = Params::nominal();
    p.m_obj = rng.gen_range(0.05..3.0);
    let mut values = layout.parameter_values(0);
    let k = layout.parameters.iter().position(|x| x.name == "m_obj").expect("scara has m_obj");
    values[k] = p.m_obj;
    (p, values, p.m_obj)
}

fn state(rng: &mut ChaCha8Rng, layout: &modelgen::Layout) -> (SVector<f64, DOF>, SVector<f64, DOF>, SVector<f64, DOF>) {
    let s = adapter::random_state(rng, layout);
    let v = |x: &DVector<f64>| SVector::<f64, DOF>::from_column_slice(x.as_slice());
    (v(&s.q), v(&s.qd), v(&s.qdd))
}

fn dv(x: &SVector<f64, DOF>) -> DVector<f64> {
    DVector::from_column_slice(x.as_slice())
}

/// At rest, at any pose, the grip needed is m g / (2 μ_min): each jaw carries
/// half the weight by friction, and the jaws need no extra normal force.
#[test]
fn at_rest_the_minimum_normal_force_is_half_the_weight_over_mu_min() {
    let layout = adapter::load_layout("scara.yaml", Side::Right);
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    let zero = SVector::<f64, DOF>::zeros();
    let (mu_min, mu_max, k) = (0.3, 0.6, 20000.0);
    for n in 0..STATES {
        let (p, _, m) = params(&mut rng, &layout);
        let (q, _, _) = state(&mut rng, &layout);
        let g = scara::grasp(&q, &zero, &zero, &p);
        let what = || format!("state {n}, q = {q:?}, m = {m}");
        let w = m * G;
        close(g.normal_force_min, w / (2.0 * mu_min), w, &what);
        close(g.normal_force_slip, w / (2.0 * mu_max), w, &what);
        close(g.squeeze_min, w / (2.0 * mu_min * k), w / k, &what);
        close(g.normal_force_difference, 0.0, w, &what);
        close(g.friction_per_jaw[0], 0.0, w, &what);
        close(g.friction_per_jaw[1], w / 2.0, w, &what);
        assert_eq!(g.object_acceleration.norm(), 0.0, "{}", what());
    }
}

/// Eq. (8) row by row, with the object's acceleration from the reference's
/// kinematics (the grasp point's acceleration in the end body's frame), and
/// its magnitude against finite differences of the reference's positions.
#[test]
fn eq_8_holds_row_by_row_against_the_reference_kinematics() {
    let layout = adapter::load_layout("scara.yaml", Side::Right);
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    for n in 0..STATES {
        let (p, values, m) = params(&mut rng, &layout);
        let (q, qd, qdd) = state(&mut rng, &layout);
        let chain = adapter::chain_from_layout(&layout, &values);
        let point = adapter::point_from_layout(&layout, &values, Point::E.index());
        let a_ground = reference::kinematics::point_acceleration(&chain, &point, &dv(&q), &dv(&qd), &dv(&qdd));
        let rotation = reference::kinematics::body_poses(&chain, &dv(&q))[point.body].0;
        // The jaw frame is the end body's (jaw normal x, the default axis).
        let a = rotation.transpose() * a_ground;
        let g = scara::grasp(&q, &qd, &qdd, &p);
        let what = || format!("state {n}: q = {q:?}, qd = {qd:?}, qdd = {qdd:?}, m = {m}");
        let scale = m * (a.norm() + G);
        for k in 0..3 {
            close(g.object_acceleration[k], a[k], a.norm(), &|| format!("a[{k}], {}", what()));
        }
        let w = m * G;
        close(g.normal_force_difference, m * a.x, scale, &|| format!("N_L − N_R = m a_x, {}", what()));
        close(2.0 * g.friction_per_jaw[0], m * a.y, scale, &|| format!("2 F_y = m a_y, {}", what()));
        close(2.0 * g.friction_per_jaw[1] - w, m * a.z, scale, &|| format!("2 F_z − w = m a_z, {}", what()));
        let tangential = g.friction_per_jaw.norm();
        close(g.normal_force_min, tangential / 0.3, scale, &what);
        // |a| is frame-independent: the grasp point's acceleration by
        // differentiating the reference's positions twice.
        let fd = reference::finite_difference::fd_point_acceleration(&chain, &point, &dv(&q), &dv(&qd), &dv(&qdd));
        let norm = g.object_acceleration.norm();
        assert!((norm - fd.norm()).abs() <= 1e-6 * fd.norm().max(1.0), "|a| {norm} vs FD {}: {}", fd.norm(), what());
    }
}

/// The joint friction of the shipped layout, from its own numbers (τ_r =
/// viscous q̇ + coulomb sign q̇), which the reference does not model.
fn friction(layout: &modelgen::Layout, values: &[f64], qd: &SVector<f64, DOF>) -> DVector<f64> {
    let mut out = DVector::zeros(DOF);
    for (i, c) in layout.coordinates.iter().enumerate() {
        if let Some(f) = &layout.joints[c.joint].friction {
            assert!(f.smooth.is_none(), "the SCARA's friction is the exact Coulomb law");
            out[i] = f.viscous.eval(values) * qd[i] + f.coulomb.eval(values) * qd[i].signum();
        }
    }
    out
}

/// Eq. (7): the arm's torque holding the object is the reference inverse
/// dynamics with the object's force applied at the grasp point, and the same
/// as the reference's inverse dynamics of the arm with the object as a point
/// mass on the end body; `grasp().joint_torque` is the difference.
#[test]
fn eq_7_the_torque_with_the_object_is_the_reference_with_its_force_at_the_grasp_point() {
    let layout = adapter::load_layout("scara.yaml", Side::Right);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let forces = [Vector3::zeros(); scara::N_INTERACTION];
    let lambda = SVector::<f64, DOF>::zeros();
    for n in 0..STATES {
        let (p, values, m) = params(&mut rng, &layout);
        let (q, qd, qdd) = state(&mut rng, &layout);
        let (dq, dqd, dqdd) = (dv(&q), dv(&qd), dv(&qdd));
        let chain = adapter::dynamic_chain_from_layout(&layout, &values);
        let point = adapter::point_from_layout(&layout, &values, Point::E.index());
        let a_g = reference::kinematics::point_acceleration(&chain, &point, &dq, &dqd, &dqdd);
        let gamma = m * (chain.gravity - a_g);
        let want = reference::dynamics::rnea(&chain, &dq, &dqd, &dqdd)
            - reference::dynamics::external_torque(&chain, &point, &dq, gamma)
            + friction(&layout, &values, &qd);
        let mut carrying = chain.clone();
        let object = reference::Inertia { mass: m, com: point.offset, inertia: nalgebra::Matrix3::zeros() };
        carrying.inertias[point.body] = adapter::combine_inertias(&[chain.inertias[point.body].clone(), object]);
        let want_mass = reference::dynamics::rnea(&carrying, &dq, &dqd, &dqdd) + friction(&layout, &values, &qd);
        let got = scara::inverse_dynamics_with_object(&q, &qd, &qdd, &forces, &lambda, &p);
        let plain = scara::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &p);
        let load = scara::grasp(&q, &qd, &qdd, &p).joint_torque;
        let scale = want.amax();
        for i in 0..DOF {
            let what = || format!("τ[{i}], state {n}: q = {q:?}, qd = {qd:?}, qdd = {qdd:?}, m = {m}");
            close(got[i], want[i], scale, &what);
            close(got[i], want_mass[i], scale, &what);
            close(load[i], got[i] - plain[i], scale, &what);
        }
    }
}

/// The emitted `grasp` is the symbolic model's, through the interpreter
/// (`modelgen::expr::Env`), at random states: emission loses nothing.
#[test]
fn the_emitted_grasp_matches_the_interpreter() {
    let layout = adapter::load_layout("scara.yaml", Side::Right);
    let model = modelgen::Model::new(&layout);
    let terms = model.grasp.as_ref().expect("scara has a grasp");
    let mut rng = ChaCha8Rng::seed_from_u64(78);
    for n in 0..STATES {
        let (p, values, _) = params(&mut rng, &layout);
        let (q, qd, qdd) = state(&mut rng, &layout);
        let ext = vec![0.0; model.dynamics.externals.len()];
        let env =
            modelgen::expr::Env { params: &values, q: q.as_slice(), qd: qd.as_slice(), qdd: qdd.as_slice(), ext: &ext };
        let eval = |ids: &[modelgen::expr::ExprId]| model.pool.eval(ids, &env);
        let g = scara::grasp(&q, &qd, &qdd, &p);
        let mut got: Vec<f64> = g.object_acceleration.iter().chain(g.friction_per_jaw.iter()).copied().collect();
        got.extend([g.normal_force_difference, g.normal_force_min, g.normal_force_slip, g.squeeze_min]);
        got.extend(g.joint_torque.iter());
        let mut roots = terms.object_acceleration.to_vec();
        roots.extend(terms.friction_per_jaw);
        roots.extend([
            terms.normal_force_difference,
            terms.normal_force_min,
            terms.normal_force_slip,
            terms.squeeze_min,
        ]);
        roots.extend(&terms.joint_torque);
        let want = eval(&roots);
        let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for (k, (a, b)) in got.iter().zip(&want).enumerate() {
            close(*a, *b, scale, &|| format!("root {k}, state {n}"));
        }
    }
}
