//! Structural properties of the emitted dynamics, from the emitted functions
//! alone plus finite differences written here (`dynamics_reference.rs` compares
//! with the independent reference). `property_tests!` checks every shipped
//! module at `STATES` seeded random states spread over its size presets (each
//! test's doc says what); `simulation_tests!` simulates the two 7-DOF arms:
//! energy conservation without friction, and no energy gain with friction.

use modelgen::Side;
use modelgen_tests::adapter::{self, Worst};
use nalgebra::{SMatrix, SVector, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Random states per module, spread over its size presets.
const STATES: usize = 300;
/// Finite-difference step \[s\] along the motion.
const H: f64 = 1e-6;

/// Prints a property's worst case and asserts it passed.
fn finish(label: &str, w: &Worst) {
    println!("{label}: {}", w.summary());
    w.assert_ok(label);
}

macro_rules! property_tests {
    ($($name:ident: $module:ident, $file:literal, $side:ident, masses [$($mass:ident),+], $seed:literal;)*) => {$(
        #[doc = concat!("Properties of `modelgen_generated::", stringify!($module), "`.")]
        mod $name {
            use super::*;
            use modelgen_generated::$module as m;
            type V = SVector<f64, { m::DOF }>;
            type F = [Vector3<f64>; m::N_INTERACTION];
            const LABEL: &str = stringify!($module);

            /// A preset and a random input: q, q̇, q̈, forces, λ, τ.
            struct Sample { p: m::Params, q: V, qd: V, qdd: V, forces: F, lambda: V, tau: V, shown: String }

            fn samples(salt: u64) -> Vec<Sample> {
                let layout = adapter::load_layout($file, Side::$side);
                let mut rng = ChaCha8Rng::seed_from_u64($seed + salt);
                let v = |x: &nalgebra::DVector<f64>| V::from_column_slice(x.as_slice());
                let sample = |n: usize| {
                    let size = m::Size::ALL[n % m::Size::ALL.len()];
                    let i = adapter::random_dynamics_input(&mut rng, &layout, 50.0, 5.0);
                    let (q, qd, qdd) = (v(&i.state.q), v(&i.state.qd), v(&i.state.qdd));
                    let forces: F = core::array::from_fn(|j| i.forces[j]);
                    let shown = format!("{}, {i}", size.name());
                    let (lambda, tau, p) = (v(&i.lambda), v(&i.tau), m::Params::preset(size));
                    Sample { p, q, qd, qdd, forces, lambda, tau, shown }
                };
                (0..STATES).map(sample).collect()
            }

            /// [`Worst::check_scaled`], labelled with the sample.
            fn ck(w: &mut Worst, s: &Sample, what: &str, got: &[f64], want: &[f64], scale: f64) {
                w.check_scaled(got, want, scale, || format!("{LABEL} {}: {what}", s.shown));
            }

            fn energy(q: &V, qd: &V, p: &m::Params) -> f64 {
                m::kinetic_energy(q, qd, p) + m::potential_energy(q, p)
            }

            /// `M = Mᵀ`, Cholesky succeeds, eigenvalues positive, and `T = ½ q̇ᵀ M q̇`.
            #[test]
            fn mass_matrix_is_symmetric_positive_definite() {
                let (mut sym, mut t) = (Worst::new(1e-14), Worst::new(1e-12));
                let mut min_ratio = f64::INFINITY;
                for s in samples(1) {
                    let mm = m::mass_matrix(&s.q, &s.p);
                    ck(&mut sym, &s, "M vs Mᵀ", mm.as_slice(), mm.transpose().as_slice(), mm.amax());
                    assert!(nalgebra::Cholesky::new(mm).is_some(), "{LABEL} {}: M not SPD:{mm}", s.shown);
                    let eig = mm.symmetric_eigenvalues();
                    min_ratio = min_ratio.min(eig.min() / eig.max());
                    let half = 0.5 * s.qd.dot(&(mm * s.qd));
                    ck(&mut t, &s, "T", &[m::kinetic_energy(&s.q, &s.qd, &s.p)], &[half], half);
                }
                println!("{LABEL}: smallest λ_min/λ_max of M = {min_ratio:.3e}");
                assert!(min_ratio > 1e-9, "{LABEL}: M nearly singular ({min_ratio:e})");
                finish(&format!("{LABEL}: M symmetric"), &sym);
                finish(&format!("{LABEL}: T = ½ q̇ᵀMq̇"), &t);
            }

            /// `Ṁ − 2C` is skew-symmetric (equivalently `Ṁ = C + Cᵀ`), with
            /// `Ṁ = (M(q + h q̇) − M(q − h q̇)) / 2h`, to 1e-6 of `‖M‖ ‖q̇‖`.
            #[test]
            fn mdot_minus_2c_is_skew_symmetric() {
                let mut w = Worst::new(1e-6);
                for s in samples(2) {
                    let along = |h: f64| m::mass_matrix(&(s.q + s.qd * h), &s.p);
                    let (plus, minus) = (along(H), along(-H));
                    let n = (plus - minus) / (2.0 * H) - m::coriolis_matrix(&s.q, &s.qd, &s.p) * 2.0;
                    let scale = m::mass_matrix(&s.q, &s.p).amax() * s.qd.amax();
                    let zero = SMatrix::<f64, { m::DOF }, { m::DOF }>::zeros();
                    ck(&mut w, &s, "Ṁ − 2C + (Ṁ − 2C)ᵀ", (n + n.transpose()).as_slice(), zero.as_slice(), scale);
                }
                finish(&format!("{LABEL}: Ṁ − 2C skew"), &w);
            }

            /// `coriolis_matrix(q, q̇) q̇ = coriolis(q, q̇)` (and the breakdown's field).
            #[test]
            fn coriolis_matrix_times_qd_is_coriolis() {
                let mut w = Worst::new(1e-12);
                for s in samples(3) {
                    let c = m::coriolis_matrix(&s.q, &s.qd, &s.p);
                    let want = c * s.qd;
                    let scale = c.amax() * s.qd.amax();
                    ck(&mut w, &s, "C q̇", m::coriolis(&s.q, &s.qd, &s.p).as_slice(), want.as_slice(), scale);
                    let b = m::inverse_dynamics_breakdown(&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda, &s.p);
                    ck(&mut w, &s, "breakdown.coriolis", b.coriolis.as_slice(), want.as_slice(), scale);
                }
                finish(&format!("{LABEL}: C q̇ = coriolis"), &w);
            }

            /// forward(inverse(q̈)) = q̈ and inverse(forward(τ)) = τ with friction,
            /// forces and λ; `M q̈ + bias = τ`; `rigid_body_torque = M q̈ + C q̇ + g`; the steppers are the documented
            /// formulas (one step compared with RK4 / semi-implicit Euler written here).
            #[test]
            fn forward_and_inverse_dynamics_are_inverse() {
                let (mut fi, mut if_) = (Worst::new(1e-9), Worst::new(1e-9));
                let (mut mb, mut st) = (Worst::new(1e-12), Worst::new(1e-12));
                for s in samples(4) {
                    let (q, qd, fo, la, p) = (&s.q, &s.qd, &s.forces, &s.lambda, &s.p);
                    let tau = m::inverse_dynamics(q, qd, &s.qdd, fo, la, p);
                    let qdd = m::forward_dynamics(q, qd, &tau, fo, la, p).expect("forward dynamics");
                    ck(&mut fi, &s, "FD(ID(q̈))", qdd.as_slice(), s.qdd.as_slice(), s.qdd.amax());
                    let a = m::forward_dynamics(q, qd, &s.tau, fo, la, p).expect("forward dynamics");
                    let back = m::inverse_dynamics(q, qd, &a, fo, la, p);
                    let bias = m::mass_matrix_and_bias(q, qd, fo, la, p);
                    let scale = s.tau.amax().max(bias.bias.amax());
                    ck(&mut if_, &s, "ID(FD(τ))", back.as_slice(), s.tau.as_slice(), scale);
                    let sum = bias.mass_matrix * s.qdd + bias.bias;
                    ck(&mut mb, &s, "M q̈ + bias", sum.as_slice(), tau.as_slice(), tau.amax().max(bias.bias.amax()));
                    let rb = m::rigid_body_torque(q, qd, &s.qdd, p);
                    let terms = [m::inertial_torque(q, qd, &s.qdd, p), m::coriolis(q, qd, p), m::gravity_torque(q, p)];
                    let scale = terms.iter().fold(0.0_f64, |x, t| x.max(t.amax()));
                    let sum = terms[0] + terms[1] + terms[2];
                    ck(&mut mb, &s, "rigid_body_torque = M q̈ + C q̇ + g", rb.as_slice(), sum.as_slice(), scale);
                    let dt = 1e-3;
                    let f = |q: &V, v: &V| m::forward_dynamics(q, v, &s.tau, fo, la, p).unwrap();
                    let (k1, v2) = (a, qd + a * (dt / 2.0));
                    let k2 = f(&(q + qd * (dt / 2.0)), &v2);
                    let v3 = qd + k2 * (dt / 2.0);
                    let k3 = f(&(q + v2 * (dt / 2.0)), &v3);
                    let v4 = qd + k3 * dt;
                    let k4 = f(&(q + v3 * dt), &v4);
                    let rk_q = q + (qd + v2 * 2.0 + v3 * 2.0 + v4) * (dt / 6.0);
                    let rk_v = qd + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
                    let got = m::step_rk4(q, qd, &s.tau, fo, la, dt, p).unwrap();
                    ck(&mut st, &s, "step_rk4 q", got.0.as_slice(), rk_q.as_slice(), rk_q.amax());
                    ck(&mut st, &s, "step_rk4 q̇", got.1.as_slice(), rk_v.as_slice(), rk_v.amax());
                    let si = m::step_semi_implicit(q, qd, &s.tau, fo, la, dt, p).unwrap();
                    let v = qd + a * dt;
                    ck(&mut st, &s, "semi-implicit q̇", si.1.as_slice(), v.as_slice(), v.amax());
                    ck(&mut st, &s, "semi-implicit q", si.0.as_slice(), (q + v * dt).as_slice(), q.amax());
                }
                finish(&format!("{LABEL}: forward ∘ inverse"), &fi);
                finish(&format!("{LABEL}: inverse ∘ forward"), &if_);
                finish(&format!("{LABEL}: M q̈ + bias = τ, rigid body"), &mb);
                finish(&format!("{LABEL}: steppers"), &st);
            }

            /// `d(T + V)/dt = q̇ᵀ (τ − τ_f + Σ JᵀΓ + λ)` along the motion `q̈ = FD(τ)`,
            /// the left side by central differences of the emitted energies; and
            /// passively (τ, Γ, λ = 0) `q̇ᵀ τ_f ≥ 0`, so `d(T + V)/dt ≤ 0`.
            #[test]
            fn power_balance() {
                let mut w = Worst::new(1e-6);
                let zero = V::zeros();
                let none: F = [Vector3::zeros(); m::N_INTERACTION];
                for s in samples(5) {
                    for (tau, fo, la) in [(&s.tau, &s.forces, &s.lambda), (&zero, &none, &zero)] {
                        let (q, qd, p) = (&s.q, &s.qd, &s.p);
                        let a = m::forward_dynamics(q, qd, tau, fo, la, p).unwrap();
                        let along = |h: f64| energy(&(q + qd * h), &(qd + a * h), p);
                        let de = (along(H) - along(-H)) / (2.0 * H);
                        let friction = m::friction_torque(q, qd, p);
                        let drive = tau - friction + m::external_torque(q, fo, p) + la;
                        let power = qd.dot(&drive);
                        let g = m::gravity_torque(q, p);
                        let scale = qd.abs().dot(&(drive.abs() + g.abs())) + energy(q, qd, p).abs() * 1e-3;
                        let passive = tau == &zero;
                        ck(&mut w, &s, if passive { "passive d(T+V)/dt" } else { "d(T+V)/dt" }, &[de], &[power], scale);
                        if passive {
                            assert!(qd.dot(&friction) >= 0.0, "{LABEL} {}: friction produces power", s.shown);
                            assert!(de <= 1e-6 * scale, "{LABEL} {}: passive energy grows at {de:e} W", s.shown);
                        }
                    }
                }
                finish(&format!("{LABEL}: power balance"), &w);
            }

            /// `external_torque = Σ_j J_jᵀ Γ_j` with `J_j` from the emitted
            /// `linear_jacobians` at `INTERACTION_POINTS[j]`; the breakdown's field
            /// equals it and forces enter `inverse_dynamics` with a minus sign.
            #[test]
            fn interaction_torque_is_jacobian_transpose_force() {
                let mut w = Worst::new(1e-12);
                let none: F = [Vector3::zeros(); m::N_INTERACTION];
                for s in samples(6) {
                    let jac = m::linear_jacobians(&s.q, &s.p);
                    let (mut want, mut scale) = (V::zeros(), 0.0_f64);
                    for (j, point) in m::INTERACTION_POINTS.iter().enumerate() {
                        let jj = &jac[point.index()];
                        want += jj.transpose() * s.forces[j];
                        scale = scale.max((jj.abs().transpose() * s.forces[j].abs()).amax());
                    }
                    let got = m::external_torque(&s.q, &s.forces, &s.p);
                    ck(&mut w, &s, "external_torque", got.as_slice(), want.as_slice(), scale);
                    let b = m::inverse_dynamics_breakdown(&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda, &s.p);
                    ck(&mut w, &s, "breakdown.external", b.external.as_slice(), want.as_slice(), scale);
                    let with = m::inverse_dynamics(&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda, &s.p);
                    let without = m::inverse_dynamics(&s.q, &s.qd, &s.qdd, &none, &s.lambda, &s.p);
                    let scale = scale.max(without.amax());
                    ck(&mut w, &s, "ID(0) − ID(Γ)", (without - with).as_slice(), want.as_slice(), scale);
                }
                finish(&format!("{LABEL}: Σ JᵀΓ"), &w);
            }

            /// Every `_with_trig` twin, over `JointTrig::new(q)` and
            /// `Prepared::new(p)`, returns exactly what its plain function
            /// returns (compared as `{:?}` text, the shortest round-trip form of
            /// each `f64`, so equal text is equal bits), at random states and at
            /// the same states with angles up to ±100 rad.
            #[test]
            fn with_trig_twins_equal_plain_functions() {
                let mut compared = 0;
                for (n, mut s) in samples(8).into_iter().enumerate() {
                    if n % 2 == 1 {
                        s.q *= 100.0 / std::f64::consts::PI;
                    }
                    let (q, qd, qdd, fo, la, tau, p) = (&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda, &s.tau, &s.p);
                    let t = &m::JointTrig::new(q);
                    let k = &m::Prepared::new(p);
                    assert_eq!(k.params(), p);
                    let mut same = |what: &str, plain: String, twin: String| {
                        assert_eq!(plain, twin, "{LABEL} {}: {what} vs {what}_with_trig", s.shown);
                        compared += 1;
                    };
                    let kinematics = m::point_kinematics(q, qd, qdd, p);
                    same("point_kinematics", format!("{kinematics:?}"), format!("{:?}", m::point_kinematics_with_trig(t, qd, qdd, k)));
                    same("end_jacobian", format!("{:?}", m::end_jacobian(q, p)), format!("{:?}", m::end_jacobian_with_trig(t, k)));
                    same("mass_matrix", format!("{:?}", m::mass_matrix(q, p)), format!("{:?}", m::mass_matrix_with_trig(t, k)));
                    same("gravity_torque", format!("{:?}", m::gravity_torque(q, p)), format!("{:?}", m::gravity_torque_with_trig(t, k)));
                    let rb = m::rigid_body_torque(q, qd, qdd, p);
                    same("rigid_body_torque", format!("{rb:?}"), format!("{:?}", m::rigid_body_torque_with_trig(t, qd, qdd, k)));
                    let id = m::inverse_dynamics(q, qd, qdd, fo, la, p);
                    same("inverse_dynamics", format!("{id:?}"), format!("{:?}", m::inverse_dynamics_with_trig(t, qd, qdd, fo, la, k)));
                    let terms = m::dynamics_terms(q, qd, p);
                    same("dynamics_terms", format!("{terms:?}"), format!("{:?}", m::dynamics_terms_with_trig(t, qd, k)));
                    let mb = m::mass_matrix_and_bias(q, qd, fo, la, p);
                    same("mass_matrix_and_bias", format!("{mb:?}"), format!("{:?}", m::mass_matrix_and_bias_with_trig(t, qd, fo, la, k)));
                    let mr = m::mass_matrix_and_rigid_bias(q, qd, p);
                    same("mass_matrix_and_rigid_bias", format!("{mr:?}"), format!("{:?}", m::mass_matrix_and_rigid_bias_with_trig(t, qd, k)));
                    let fd = m::rigid_body_forward_dynamics(q, qd, tau, p);
                    same("rigid_body_forward_dynamics", format!("{fd:?}"), format!("{:?}", m::rigid_body_forward_dynamics_with_trig(t, qd, tau, k)));
                    assert!(fd.is_ok(), "{LABEL} {}: rigid_body_forward_dynamics: {fd:?}", s.shown);
                    let fd = m::forward_dynamics(q, qd, tau, fo, la, p);
                    same("forward_dynamics", format!("{fd:?}"), format!("{:?}", m::forward_dynamics_with_trig(t, qd, tau, fo, la, k)));
                }
                assert_eq!(compared, 11 * STATES);
            }

            /// `forward_dynamics`, `rigid_body_forward_dynamics` (and its
            /// `_with_trig` twin), `step_rk4` and `step_semi_implicit` return
            /// `Err(SingularMassMatrix)`, never NaN, when every mass parameter is 0
            /// (M = 0 or singular) and when q (all of it), q̇ or τ is not finite,
            /// except that `rigid_body_forward_dynamics` may ignore an infinite q̇
            /// that does not enter it (one joint has no C q̇).
            #[test]
            fn forward_dynamics_errs_when_singular() {
                for s in samples(7).into_iter().take(20) {
                    let (fo, la) = (&s.forces, &s.lambda);
                    let mut p = s.p;
                    $(p.$mass = 0.0;)+
                    // Every q NaN: a single coordinate may legitimately be unused (θ1
                    // about the vertical first axis of a serial chain enters nothing).
                    let nan_q = V::repeat(f64::NAN);
                    let mut inf_qd = s.qd;
                    inf_qd[m::DOF - 1] = f64::INFINITY;
                    let nan_tau = s.tau * f64::NAN;
                    let cases = [
                        (&s.q, &s.qd, &s.tau, &p, "zero masses"),
                        (&nan_q, &s.qd, &s.tau, &s.p, "q = NaN"),
                        (&s.q, &inf_qd, &s.tau, &s.p, "q̇ = ∞"),
                        (&s.q, &s.qd, &nan_tau, &s.p, "τ = NaN"),
                    ];
                    for (q, qd, tau, p, what) in cases {
                        let fd = m::forward_dynamics(q, qd, tau, fo, la, p);
                        assert_eq!(fd, Err(m::SingularMassMatrix), "{LABEL} {}: {what}: forward_dynamics", s.shown);
                        // Without friction, q̇ enters only through C q̇, which one joint
                        // does not have: there an infinite q̇ changes nothing.
                        let rigid = m::rigid_body_forward_dynamics(q, qd, tau, p);
                        let unchanged = m::rigid_body_forward_dynamics(q, &s.qd, tau, p);
                        let allowed = rigid == Err(m::SingularMassMatrix) || (what == "q̇ = ∞" && rigid == unchanged);
                        assert!(allowed, "{LABEL} {}: {what}: rigid: {rigid:?}", s.shown);
                        let (t, k) = (&m::JointTrig::new(q), &m::Prepared::new(p));
                        let twin = m::rigid_body_forward_dynamics_with_trig(t, qd, tau, k);
                        assert_eq!(twin, rigid, "{LABEL} {}: {what}: rigid twin", s.shown);
                        assert_eq!(m::forward_dynamics_with_trig(t, qd, tau, fo, la, k), fd, "{LABEL} {}: {what}: twin", s.shown);
                        assert!(m::step_rk4(q, qd, tau, fo, la, 1e-3, p).is_err(), "{LABEL}: {what}: step_rk4");
                        assert!(m::step_semi_implicit(q, qd, tau, fo, la, 1e-3, p).is_err(), "{LABEL}: {what}: semi");
                    }
                }
            }
        }
    )*};
}

property_tests! {
    upper_limb: upper_limb, "upper_limb.yaml", Right, masses [m_motor, m_conn, body_mass], 10;
    upper_limb_left: upper_limb_left, "upper_limb.yaml", Left, masses [m_motor, m_conn, body_mass], 20;
    upper_limb_serial: upper_limb_serial, "upper_limb_serial.yaml", Right, masses [m_motor, m_conn, body_mass], 30;
    elbow: elbow, "elbow.yaml", Right, masses [m_motor, m_conn], 40;
    wrist: wrist, "wrist.yaml", Right, masses [m_motor, m_conn], 50;
    shoulder_elbow: shoulder_elbow, "shoulder_elbow.yaml", Right, masses [m_motor, m_conn], 60;
    scara: scara, "scara.yaml", Right, masses [m1, m2, m3, m4], 70;
    bilateral: bilateral, "bilateral.yaml", Right, masses [m_motor, m_conn, body_mass], 75;
}

macro_rules! simulation_tests {
    ($($name:ident: $module:ident, friction [$($f:ident),+], $seed:literal;)*) => {$(
        #[doc = concat!("Simulations of `modelgen_generated::", stringify!($module), "`.")]
        mod $name {
            use super::*;
            use modelgen_generated::$module as m;
            type V = SVector<f64, { m::DOF }>;
            const LABEL: &str = stringify!($module);
            const NONE: [Vector3<f64>; m::N_INTERACTION] = [Vector3::new(0.0, 0.0, 0.0); m::N_INTERACTION];

            fn energy(q: &V, qd: &V, p: &m::Params) -> f64 {
                m::kinetic_energy(q, qd, p) + m::potential_energy(q, p)
            }

            fn frictionless(size: m::Size) -> m::Params {
                let mut p = m::Params::preset(size);
                $(p.$f = 0.0;)+
                p
            }

            /// Largest `|E(t) − E(0)|` and largest `T(t)` over `steps` passive
            /// (τ = 0) RK4 steps of length `dt` from `(q, q̇)`.
            fn drift(mut q: V, mut qd: V, dt: f64, steps: usize, p: &m::Params) -> (f64, f64) {
                let (e0, z) = (energy(&q, &qd, p), V::zeros());
                let (mut worst, mut t_max) = (0.0_f64, 0.0_f64);
                for _ in 0..steps {
                    (q, qd) = m::step_rk4(&q, &qd, &z, &NONE, &z, dt, p).expect("regular mass matrix");
                    worst = worst.max((energy(&q, &qd, p) - e0).abs());
                    t_max = t_max.max(m::kinetic_energy(&q, &qd, p));
                }
                (worst, t_max)
            }

            /// Without friction and with τ = 0, `T + V` is conserved over 10 s at
            /// 1 kHz with RK4: `max |E(t) − E(0)| < 1e-6 · max(|E(0)|, max T)`, for
            /// each preset, swinging ±0.3 rad / ±1 rad/s about a hanging
            /// equilibrium (found by gradient flow `q ← q + 10⁻³ q̈(q, 0)`). From a
            /// random pose the arm falls and its wrist spins at hundreds of rad/s,
            /// where RK4 at 1 kHz itself drifts by ~1e-3; there the test instead
            /// requires the drift over 1 s to fall ≥ 8× when dt halves (RK4 order
            /// 4), i.e. the emitted model is exactly conservative.
            #[test]
            fn passive_frictionless_motion_conserves_energy() {
                let mut rng = ChaCha8Rng::seed_from_u64($seed);
                let z = V::zeros();
                for size in m::Size::ALL {
                    let p = frictionless(size);
                    let mut q = V::from_fn(|_, _| rng.gen_range(-3.0..3.0));
                    for _ in 0..3000 {
                        q += m::forward_dynamics(&q, &z, &z, &NONE, &z, &p).unwrap() * 1e-3;
                    }
                    assert!(m::gravity_torque(&q, &p).amax() < 1e-8, "{LABEL}: no equilibrium found");
                    q += V::from_fn(|_, _| rng.gen_range(-0.3..0.3));
                    let qd = V::from_fn(|_, _| rng.gen_range(-1.0..1.0));
                    let e0 = energy(&q, &qd, &p);
                    let (worst, t_max) = drift(q, qd, 1e-3, 10_000, &p);
                    let relative = worst / e0.abs().max(t_max);
                    let name = size.name();
                    println!(
                        "{LABEL} {name}: 10 s at 1 kHz: E0 = {e0:.4} J, max T = {t_max:.4} J, max |ΔE| = {worst:.3e} J, \
                         relative {relative:.3e} (/max T: {:.3e})",
                        worst / t_max
                    );
                    assert!(relative < 1e-6, "{LABEL} {name}: energy drift {relative:e} from q = {q:?}, qd = {qd:?}");

                    let q = V::from_fn(|_, _| rng.gen_range(-3.0..3.0));
                    let qd = V::from_fn(|_, _| rng.gen_range(-2.0..2.0));
                    let (coarse, _) = drift(q, qd, 5e-4, 2000, &p);
                    let (fine, t_max) = drift(q, qd, 2.5e-4, 4000, &p);
                    println!(
                        "{LABEL} {name}: violent 1 s: max |ΔE| {coarse:.3e} J (dt 5e-4), {fine:.3e} J (dt 2.5e-4), \
                         max T = {t_max:.3} J"
                    );
                    let converges = coarse >= 8.0 * fine || fine < 1e-12 * t_max;
                    assert!(converges, "{LABEL} {name}: drift does not converge ({coarse:e} → {fine:e})");
                }
            }

            /// With the presets' friction and τ = 0 the energy never increases
            /// from one step to the next (allowance `1e-10 · max(1, |E|)` for
            /// rounding and integration error), for RK4 at 1 kHz over 2 s and
            /// semi-implicit Euler at 10 kHz over 1 s, from random states.
            #[test]
            fn friction_never_increases_energy() {
                let mut rng = ChaCha8Rng::seed_from_u64($seed + 1);
                let z = V::zeros();
                for size in m::Size::ALL {
                    let p = m::Params::preset(size);
                    for (method, dt, steps) in [("rk4", 1e-3, 2000), ("semi-implicit", 1e-4, 10_000)] {
                        let mut q = V::from_fn(|_, _| rng.gen_range(-3.0..3.0));
                        let mut qd = V::from_fn(|_, _| rng.gen_range(-3.0..3.0));
                        let e0 = energy(&q, &qd, &p);
                        let (mut e, mut worst) = (e0, f64::NEG_INFINITY);
                        for k in 0..steps {
                            let next = match method {
                                "rk4" => m::step_rk4(&q, &qd, &z, &NONE, &z, dt, &p),
                                _ => m::step_semi_implicit(&q, &qd, &z, &NONE, &z, dt, &p),
                            };
                            (q, qd) = next.expect("regular mass matrix");
                            let en = energy(&q, &qd, &p);
                            worst = worst.max(en - e);
                            let rose = en - e;
                            assert!(rose <= 1e-10 * e.abs().max(1.0), "{LABEL} {size:?} {method}: step {k}: E rose {rose:e} J");
                            e = en;
                        }
                        println!("{LABEL} {size:?} {method}: E {e0:.4} → {e:.4} J, largest step change {worst:.3e} J");
                        assert!(e < e0, "{LABEL}: no dissipation");
                    }
                }
            }
        }
    )*};
}

simulation_tests! {
    upper_limb_simulation: upper_limb, friction [b_joint, fc_joint, c_skin, f_skin], 80;
    upper_limb_serial_simulation: upper_limb_serial, friction [b_joint, fc_joint, c_skin, f_skin], 90;
}
