//! The emitted derivatives — `rigid_body_torque_derivatives`,
//! `inverse_dynamics_derivatives`, `interaction_velocity_derivatives`, `mass_matrix_inverse`,
//! `rigid_body_forward_dynamics_derivatives`, `forward_dynamics_derivatives`
//! and their `_with_trig` twins — of every shipped module with mass data, at
//! `STATES` seeded random states per layout (split over its size presets):
//!
//! - against central differences of the emitted function they differentiate
//!   (`rigid_body_torque`, `inverse_dynamics`, `rigid_body_forward_dynamics`,
//!   `forward_dynamics`), step `H`, relative `FD_TOL`: this covers friction
//!   (smooth Coulomb, skin friction) and the interaction forces;
//! - the rigid-body ones against the independent reference
//!   (`reference::rnea_derivatives`): forward-mode spatial RNEA for serial
//!   chains at `REF_TOL`, and for the absolute convention (projected
//!   Newton–Euler, which has no forward-mode version) Richardson-extrapolated
//!   differences at `REF_TOL_ABSOLUTE`; the forward-dynamics ones against
//!   `−M⁻¹ ∂τ/∂x` of the reference at the reference's q̈;
//! - `∂τ/∂Γ_k` against `−J_kᵀ` of the reference's point Jacobians (`REF_TOL`);
//! - `interaction_velocity_derivatives` (`∂v_k/∂q`) against differences of
//!   `velocities` and, at `REF_TOL_ABSOLUTE`, of the reference's point velocities;
//! - `M⁻¹ M = I` (`INVERSE_TOL`), `M⁻¹` exactly symmetric, the twins bit for
//!   bit equal to their plain functions, and the forward derivatives' `q̈` and
//!   `minv` equal to `forward_dynamics` / `mass_matrix_inverse`.
//!
//! Tolerances are scale-aware (`Worst::check_scaled`): a component may differ
//! by `tol · max(|want_i|, ‖want‖∞)` of its matrix.

use modelgen::Side;
use modelgen_tests::adapter::{self, Worst};
use modelgen_tests::reference::{self, rnea_derivatives::rnea_derivatives, Convention};
use nalgebra::{DMatrix, DVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Random states per layout, split over its size presets.
const STATES: usize = 1000;
/// Central-difference step (rad, m, rad/s, N m, N).
const H: f64 = 1e-6;
/// Relative tolerance against central differences of the emitted functions.
const FD_TOL: f64 = 1e-6;
/// Relative tolerance against the reference's forward-mode derivatives.
const REF_TOL: f64 = 1e-10;
/// Relative tolerance against the reference's Richardson differences (absolute
/// convention): their own error is ~1e-11 of the torque scale (step 1e-2,
/// error O(h⁶) plus rounding 1e-16 / h).
const REF_TOL_ABSOLUTE: f64 = 1e-9;
/// `M⁻¹ M = I`: largest entry of `M⁻¹ M − I`, relative to 1, allowed per unit
/// of `‖M‖∞ ‖M⁻¹‖∞` (the condition number that bounds its rounding).
const INVERSE_TOL: f64 = 1e-12;
/// Interaction force components in `±FORCE` N, λ and τ in `±TORQUE`.
const FORCE: f64 = 50.0;
/// See [`FORCE`].
const TORQUE: f64 = 5.0;

/// Central differences of `f` at `x`: the Jacobian (column `j` = `∂f/∂x_j`)
/// and `‖f(x)‖∞`, which bounds their rounding error (about `ε ‖f‖ / H`).
struct Differences {
    jacobian: DMatrix<f64>,
    scale: f64,
}

/// [`Differences`] of `f` at `x`.
fn fd_jacobian(x: &DVector<f64>, f: impl Fn(&DVector<f64>) -> DVector<f64>) -> Differences {
    let scale = f(x).amax();
    let columns: Vec<DVector<f64>> = (0..x.len())
        .map(|j| {
            let (mut plus, mut minus) = (x.clone(), x.clone());
            plus[j] += H;
            minus[j] -= H;
            (f(&plus) - f(&minus)) / (2.0 * H)
        })
        .collect();
    Differences { jacobian: DMatrix::from_columns(&columns), scale }
}

/// Floor of a comparison with [`Differences`], per unit of `‖f‖∞`: the
/// differences' rounding (`ε ‖f‖ / H` ≈ 2e-10 ‖f‖, more where M⁻¹ amplifies
/// the rounding of q̈) must stay within `FD_TOL` of it, also where the
/// derivative itself is small (q̇ ≈ 0 makes ∂(C q̇)/∂q̇ vanish).
const FD_FLOOR: f64 = 1e-2;

/// One [`Worst`] per compared quantity, in first-use order.
#[derive(Default)]
struct Report(Vec<(&'static str, Worst)>);

impl Report {
    /// Compares matrices with floor `‖want‖∞` at `tol`.
    fn check(
        &mut self,
        name: &'static str,
        tol: f64,
        got: &DMatrix<f64>,
        want: &DMatrix<f64>,
        at: &dyn Fn() -> String,
    ) {
        self.check_floor(name, tol, got, want, want.amax(), at);
    }

    /// Compares `got` with central differences at `FD_TOL`, floor
    /// `max(‖J‖∞, FD_FLOOR ‖f‖∞)`.
    fn check_fd(&mut self, name: &'static str, got: &DMatrix<f64>, want: &Differences, at: &dyn Fn() -> String) {
        let floor = want.jacobian.amax().max(FD_FLOOR * want.scale);
        self.check_floor(name, FD_TOL, got, &want.jacobian, floor, at);
    }

    /// Compares matrices with the given floor at `tol`.
    fn check_floor(
        &mut self,
        name: &'static str,
        tol: f64,
        got: &DMatrix<f64>,
        want: &DMatrix<f64>,
        floor: f64,
        at: &dyn Fn() -> String,
    ) {
        let worst = match self.0.iter().position(|(n, _)| *n == name) {
            Some(i) => &mut self.0[i].1,
            None => {
                self.0.push((name, Worst::new(tol)));
                &mut self.0.last_mut().unwrap().1
            }
        };
        worst.check_scaled(got.as_slice(), want.as_slice(), floor, || format!("{}: {name} (column-major)", at()));
    }

    fn finish(&self, label: &str) {
        for (name, w) in &self.0 {
            println!("  {name}: {}", w.summary());
        }
        for (name, w) in &self.0 {
            w.assert_ok(&format!("{label}: {name}"));
        }
    }
}

/// `M⁻¹ M − I` judged against the rounding that M's conditioning allows.
fn check_inverse(report: &mut Report, minv: &DMatrix<f64>, m: &DMatrix<f64>, at: &dyn Fn() -> String) {
    let n = m.nrows();
    let norm = |x: &DMatrix<f64>| (0..n).map(|i| x.row(i).iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    let condition = norm(m) * norm(minv);
    let identity = DMatrix::identity(n, n);
    let product = minv * m;
    let at = || format!("{} (cond∞ M = {condition:.3e})", at());
    report.check_floor("M⁻¹ M vs I", INVERSE_TOL, &product, &identity, 1.0, &at);
    let scaled = &identity + (&product - &identity) / condition.max(1.0);
    report.check_floor("M⁻¹ M vs I (per unit of cond∞ M)", INVERSE_TOL, &scaled, &identity, 1.0, &at);
    assert_eq!(minv, &minv.transpose(), "{}: M⁻¹ is not exactly symmetric", at());
}

/// Runs every check on module `$m` (layout `$file`, right arm), seed `$seed`.
macro_rules! check_module {
    ($m:ident, $file:literal, $seed:literal) => {{
        use modelgen_generated::$m as m;
        use nalgebra::{SMatrix, SVector, Vector3};
        const N: usize = m::DOF;
        let layout = adapter::load_layout($file, Side::Right);
        let label = format!("{} ({})", layout.name, $file);
        let mut report = Report::default();
        let mut rng = ChaCha8Rng::seed_from_u64($seed);
        let per_size = STATES.div_ceil(layout.sizes.len());
        let mut states = 0;
        for size in 0..layout.sizes.len() {
            let params = layout.parameter_values(size);
            let chain = adapter::dynamic_chain_from_layout(&layout, &params);
            let interaction = adapter::interaction_points_from_layout(&layout, &params);
            let ref_tol = match chain.convention {
                Convention::Serial => REF_TOL,
                Convention::Absolute => REF_TOL_ABSOLUTE,
            };
            let p = m::Params::preset(m::Size::ALL[size]);
            let k = m::Prepared::new(&p);
            for n in 0..per_size {
                let input = adapter::random_dynamics_input(&mut rng, &layout, FORCE, TORQUE);
                let at = || format!("{label}, size {}, state #{n} ({input})", layout.sizes[size].name);
                let sv = |v: &DVector<f64>| SVector::<f64, N>::from_column_slice(v.as_slice());
                let dv = |v: SVector<f64, N>| DVector::from_column_slice(v.as_slice());
                let dm = |x: SMatrix<f64, N, N>| DMatrix::from_column_slice(N, N, x.as_slice());
                let st = &input.state;
                let (q, qd, qdd, tau, lambda) = (sv(&st.q), sv(&st.qd), sv(&st.qdd), sv(&input.tau), sv(&input.lambda));
                let forces: [Vector3<f64>; m::N_INTERACTION] = ::core::array::from_fn(|j| input.forces[j]);
                let trig = m::JointTrig::new(&q);

                // Rigid-body inverse dynamics.
                let rd = m::rigid_body_torque_derivatives(&q, &qd, &qdd, &p);
                assert_eq!(rd, m::rigid_body_torque_derivatives_with_trig(&trig, &qd, &qdd, &k), "{}", at());
                let fq = fd_jacobian(&st.q, |x| dv(m::rigid_body_torque(&sv(x), &qd, &qdd, &p)));
                let fqd = fd_jacobian(&st.qd, |x| dv(m::rigid_body_torque(&q, &sv(x), &qdd, &p)));
                report.check_fd("rigid ∂τ/∂q vs FD", &dm(rd.dtau_dq), &fq, &at);
                report.check_fd("rigid ∂τ/∂q̇ vs FD", &dm(rd.dtau_dqd), &fqd, &at);
                let (rq, rqd) = rnea_derivatives(&chain, &st.q, &st.qd, &st.qdd);
                report.check("rigid ∂τ/∂q vs reference", ref_tol, &dm(rd.dtau_dq), &rq, &at);
                report.check("rigid ∂τ/∂q̇ vs reference", ref_tol, &dm(rd.dtau_dqd), &rqd, &at);

                // The complete eq. (18).
                let id = m::inverse_dynamics_derivatives(&q, &qd, &qdd, &forces, &lambda, &p);
                let twin = m::inverse_dynamics_derivatives_with_trig(&trig, &qd, &qdd, &forces, &lambda, &k);
                assert_eq!(id, twin, "{}", at());
                let fq = fd_jacobian(&st.q, |x| dv(m::inverse_dynamics(&sv(x), &qd, &qdd, &forces, &lambda, &p)));
                let fqd = fd_jacobian(&st.qd, |x| dv(m::inverse_dynamics(&q, &sv(x), &qdd, &forces, &lambda, &p)));
                report.check_fd("∂τ/∂q vs FD", &dm(id.dtau_dq), &fq, &at);
                report.check_fd("∂τ/∂q̇ vs FD", &dm(id.dtau_dqd), &fqd, &at);
                for (j, point) in interaction.iter().enumerate() {
                    let got = DMatrix::from_column_slice(N, 3, id.dtau_dforces[j].as_slice());
                    let want = -reference::point_linear_jacobian(&chain, point, &st.q).transpose();
                    report.check("∂τ/∂Γ vs −Jᵀ (reference)", REF_TOL, &got, &want, &at);
                    let fg = fd_jacobian(&DVector::from_column_slice(input.forces[j].as_slice()), |g| {
                        let mut f = forces;
                        f[j] = Vector3::new(g[0], g[1], g[2]);
                        dv(m::inverse_dynamics(&q, &qd, &qdd, &f, &lambda, &p))
                    });
                    report.check_fd("∂τ/∂Γ vs FD", &got, &fg, &at);
                }

                // ∂v/∂q of the interaction points: differences of the emitted
                // velocities, and of the reference's (Richardson, REF_TOL_ABSOLUTE).
                let dv_dq = m::interaction_velocity_derivatives(&q, &qd, &p);
                for (j, (point, reference_point)) in m::INTERACTION_POINTS.iter().zip(&interaction).enumerate() {
                    let got = DMatrix::from_column_slice(3, N, dv_dq[j].as_slice());
                    let fd = fd_jacobian(&st.q, |x| {
                        DVector::from_column_slice(m::velocities(&sv(x), &qd, &p)[point.index()].as_slice())
                    });
                    report.check_fd("∂v/∂q (interaction points) vs FD", &got, &fd, &at);
                    let want = reference::rnea_derivatives::richardson_jacobian(&st.q, |x| {
                        DVector::from_column_slice(
                            reference::point_velocity(&chain, reference_point, x, &st.qd).as_slice(),
                        )
                    });
                    report.check("∂v/∂q (interaction points) vs reference", REF_TOL_ABSOLUTE, &got, &want, &at);
                }

                // M⁻¹.
                let mm = dm(m::mass_matrix(&q, &p));
                let minv = m::mass_matrix_inverse(&q, &p).unwrap_or_else(|e| panic!("{}: {e}", at()));
                assert_eq!(Ok(minv), m::mass_matrix_inverse_with_trig(&trig, &k), "{}", at());
                check_inverse(&mut report, &dm(minv), &mm, &at);

                // Forward dynamics of eq. (18).
                let fwd = m::forward_dynamics_derivatives(&q, &qd, &tau, &forces, &lambda, &p)
                    .unwrap_or_else(|e| panic!("{}: {e}", at()));
                let twin = m::forward_dynamics_derivatives_with_trig(&trig, &qd, &tau, &forces, &lambda, &k);
                assert_eq!(Ok(fwd), twin, "{}", at());
                assert_eq!(fwd.minv, minv, "{}: minv is not mass_matrix_inverse", at());
                let plain = m::forward_dynamics(&q, &qd, &tau, &forces, &lambda, &p).unwrap();
                let col = |v: SVector<f64, N>| DMatrix::from_column_slice(N, 1, v.as_slice());
                report.check("q̈ vs forward_dynamics", 1e-10, &col(fwd.qdd), &col(plain), &at);
                let fwd_of = |q: &DVector<f64>, qd: &DVector<f64>, tau: &DVector<f64>| {
                    dv(m::forward_dynamics(&sv(q), &sv(qd), &sv(tau), &forces, &lambda, &p).unwrap())
                };
                let fq = fd_jacobian(&st.q, |x| fwd_of(x, &st.qd, &input.tau));
                let fqd = fd_jacobian(&st.qd, |x| fwd_of(&st.q, x, &input.tau));
                let ftau = fd_jacobian(&input.tau, |x| fwd_of(&st.q, &st.qd, x));
                report.check_fd("∂q̈/∂q vs FD", &dm(fwd.dqdd_dq), &fq, &at);
                report.check_fd("∂q̈/∂q̇ vs FD", &dm(fwd.dqdd_dqd), &fqd, &at);
                report.check_fd("∂q̈/∂τ = M⁻¹ vs FD", &dm(fwd.minv), &ftau, &at);

                // Rigid-body forward dynamics, against the reference at its own q̈.
                let rf = m::rigid_body_forward_dynamics_derivatives(&q, &qd, &tau, &p).unwrap();
                assert_eq!(Ok(rf), m::rigid_body_forward_dynamics_derivatives_with_trig(&trig, &qd, &tau, &k));
                let rfd_of = |q: &DVector<f64>, qd: &DVector<f64>| {
                    dv(m::rigid_body_forward_dynamics(&sv(q), &sv(qd), &tau, &p).unwrap())
                };
                let fq = fd_jacobian(&st.q, |x| rfd_of(x, &st.qd));
                let fqd = fd_jacobian(&st.qd, |x| rfd_of(&st.q, x));
                report.check_fd("rigid ∂q̈/∂q vs FD", &dm(rf.dqdd_dq), &fq, &at);
                report.check_fd("rigid ∂q̈/∂q̇ vs FD", &dm(rf.dqdd_dqd), &fqd, &at);
                let qdd_ref = reference::forward_dynamics(&chain, &st.q, &st.qd, &input.tau);
                let minv_ref = reference::crba(&chain, &st.q).try_inverse().expect("M is invertible");
                let (rq, rqd) = rnea_derivatives(&chain, &st.q, &st.qd, &qdd_ref);
                let want_q = -(&minv_ref * rq);
                let want_qd = -(&minv_ref * rqd);
                report.check("rigid ∂q̈/∂q vs reference", ref_tol * 10.0, &dm(rf.dqdd_dq), &want_q, &at);
                report.check("rigid ∂q̈/∂q̇ vs reference", ref_tol * 10.0, &dm(rf.dqdd_dqd), &want_qd, &at);
                states += 1;
            }
        }
        println!("{label}: {states} states");
        report.finish(&label);
    }};
}

#[test]
fn upper_limb_derivatives() {
    check_module!(upper_limb, "upper_limb.yaml", 1500);
}

#[test]
fn upper_limb_serial_derivatives() {
    check_module!(upper_limb_serial, "upper_limb_serial.yaml", 1501);
}

#[test]
fn scara_derivatives() {
    check_module!(scara, "scara.yaml", 1502);
}

#[test]
fn elbow_derivatives() {
    check_module!(elbow, "elbow.yaml", 1503);
}

#[test]
fn wrist_derivatives() {
    check_module!(wrist, "wrist.yaml", 1504);
}

#[test]
fn shoulder_elbow_derivatives() {
    check_module!(shoulder_elbow, "shoulder_elbow.yaml", 1505);
}

/// The two-arm tree (14 DOF): the derivatives of one arm's torques by the
/// other arm's coordinates are zero, and the checks above hold for the tree.
#[test]
fn bilateral_derivatives() {
    check_module!(bilateral, "bilateral.yaml", 1506);
}

#[allow(dead_code, unreachable_pub, missing_docs)]
mod fill_in {
    modelgen_macros::model!("layouts/fill_in.yaml");
}

/// `M⁻¹` where M has a structural zero that the factorization fills in
/// (`tests/layouts/fill_in.yaml`): `M⁻¹ M = I`, and `M⁻¹` equals the inverse
/// of the reference's CRBA.
#[test]
fn inverse_with_fill_in_matches_the_reference() {
    let path = format!("{}/layouts/fill_in.yaml", env!("CARGO_MANIFEST_DIR"));
    let layout = modelgen::Layout::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let params = layout.parameter_values(layout.default_size);
    let chain = adapter::dynamic_chain_from_layout(&layout, &params);
    let p = fill_in::Params::default();
    let mut rng = ChaCha8Rng::seed_from_u64(1510);
    let mut report = Report::default();
    const N: usize = fill_in::DOF;
    for n in 0..500 {
        let s = adapter::random_state(&mut rng, &layout);
        let at = || format!("fill_in, state #{n} ({s})");
        let q = nalgebra::SVector::<f64, N>::from_column_slice(s.q.as_slice());
        let minv = fill_in::mass_matrix_inverse(&q, &p).expect("M is positive definite");
        let minv = DMatrix::from_column_slice(N, N, minv.as_slice());
        let m = fill_in::mass_matrix(&q, &p);
        check_inverse(&mut report, &minv, &DMatrix::from_column_slice(N, N, m.as_slice()), &at);
        let want = reference::crba(&chain, &s.q).try_inverse().expect("M is invertible");
        report.check("M⁻¹ vs reference", 1e-9, &minv, &want, &at);
    }
    report.finish("fill_in");
}

/// `invert_mass_matrix` refuses what is not positive definite or not finite.
#[test]
fn inverse_of_a_bad_matrix_is_an_error() {
    use modelgen_generated::upper_limb as m;
    let q = nalgebra::SVector::<f64, { m::DOF }>::from_fn(|i, _| 0.3 * i as f64);
    let good = m::mass_matrix(&q, &m::Params::medium());
    assert!(m::invert_mass_matrix(&good).is_ok());
    let mut nan = good;
    nan[(2, 1)] = f64::NAN;
    assert_eq!(m::invert_mass_matrix(&nan), Err(m::SingularMassMatrix));
    assert_eq!(m::invert_mass_matrix(&-good), Err(m::SingularMassMatrix));
    let mut infinite = good;
    infinite[(0, 0)] = f64::INFINITY;
    assert_eq!(m::invert_mass_matrix(&infinite), Err(m::SingularMassMatrix));
}

/// `step_implicit` is a second-order step: against `step_rk4` (fourth order)
/// from the same state (friction off), the difference shrinks ~8× when `dt`
/// halves (local error `O(dt³)`); and where the smooth Coulomb law is sharp
/// (`v_joint` = 0.01 rad/s, 1 kHz) it stays finite and balances energy.
#[test]
fn step_implicit_is_second_order_and_stable_with_sharp_friction() {
    use modelgen_generated::upper_limb as m;
    use nalgebra::SVector;
    const N: usize = m::DOF;
    let layout = adapter::load_layout("upper_limb.yaml", Side::Right);
    // The order is the smooth regime's property: without friction, whose
    // sharp laws (skin friction's ε = 0.01 m/s) are stiff at these steps.
    let mut p = m::Params::medium();
    (p.b_joint, p.fc_joint, p.c_skin, p.f_skin) = (0.0, 0.0, 0.0, 0.0);
    let mut rng = ChaCha8Rng::seed_from_u64(1520);
    let forces = [nalgebra::Vector3::zeros(); m::N_INTERACTION];
    let mut ratios = Vec::new();
    for _ in 0..200 {
        let input = adapter::random_dynamics_input(&mut rng, &layout, FORCE, TORQUE);
        let sv = |v: &DVector<f64>| SVector::<f64, N>::from_column_slice(v.as_slice());
        let (q, qd, tau, lambda) = (sv(&input.state.q), sv(&input.state.qd), sv(&input.tau), sv(&input.lambda));
        let error = |dt: f64| {
            let (qi, vi) = m::step_implicit(&q, &qd, &tau, &forces, &lambda, dt, &p).unwrap();
            let (qr, vr) = m::step_rk4(&q, &qd, &tau, &forces, &lambda, dt, &p).unwrap();
            (qi - qr).amax().max((vi - vr).amax())
        };
        ratios.push(error(2e-3) / error(1e-3));
    }
    ratios.sort_by(f64::total_cmp);
    let median = ratios[ratios.len() / 2];
    println!("step_implicit vs step_rk4: error ratio at dt 2e-3 / 1e-3: median {median:.2}, min {:.2}", ratios[0]);
    assert!((6.0..10.0).contains(&median), "not second order: median ratio {median}");

    // Free motion (τ = 0, no forces) from a raised pose: the arm falls and
    // swings for 2 s, friction dissipating tens of joules. The balance
    // ΔE = −W_f (friction power by the trapezoidal rule over each step) holds
    // to the step's second-order error, ~(dt ω)² with |q̇| up to ~10 rad/s.
    let mut sharp = m::Params::medium();
    sharp.v_joint = 0.01;
    let energy =
        |q: &SVector<f64, N>, qd: &SVector<f64, N>| m::kinetic_energy(q, qd, &sharp) + m::potential_energy(q, &sharp);
    let zero = SVector::<f64, N>::zeros();
    let mut q = SVector::<f64, N>::from_fn(|i, _| 0.2 * i as f64 - 0.5);
    let mut qd = SVector::<f64, N>::from_fn(|i, _| 0.05 * (i as f64 - 3.0));
    let (e0, mut friction) = (energy(&q, &qd), 0.0);
    let power = |q: &SVector<f64, N>, qd: &SVector<f64, N>| m::friction_torque(q, qd, &sharp).dot(qd);
    for _ in 0..2000 {
        let p0 = power(&q, &qd);
        (q, qd) = m::step_implicit(&q, &qd, &zero, &forces, &zero, 1e-3, &sharp).expect("the step stays finite");
        friction += 0.5e-3 * (p0 + power(&q, &qd));
    }
    let delta = energy(&q, &qd) - e0;
    println!("sharp friction, 2 s free motion at 1 kHz: ΔE {delta:.6} J, W_f {friction:.6} J, |q̇| ≤ {:.2}", qd.amax());
    assert!(friction > 1.0, "friction dissipated only {friction} J");
    assert!((delta + friction).abs() < 2e-3 * friction, "ΔE {delta} J vs −W_f {} J", -friction);
}
