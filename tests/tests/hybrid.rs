//! The emitted combined (hybrid) dynamics, the paper's third dynamic problem,
//! for every shipped module with mass data, at seeded random states and
//! random masks (each joint a motion or a torque joint):
//! - the complete eq. (18): the returned q̈ and τ plugged back into the
//!   emitted `inverse_dynamics` give τ on every joint (so the given torques
//!   on torque joints), the given q̈ is returned unchanged on motion joints,
//!   and a q̈ drawn first is recovered on the torque joints;
//! - against the independent reference (friction off, no forces, λ = 0): the
//!   reference's `rnea` at the returned q̈ gives the returned τ;
//! - all-motion = `inverse_dynamics` and all-torque = `forward_dynamics`, bit
//!   for bit; non-finite input is `Err`, never NaN.

use modelgen::Side;
use modelgen_tests::adapter;
use modelgen_tests::reference;
use nalgebra::DVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Random states (and masks) per module.
const STATES: usize = 400;
/// Relative tolerance, scaled by the largest torque of the state.
const TOL: f64 = 1e-10;

fn close(got: &[f64], want: &[f64], what: &str) {
    let scale = want.iter().chain(got).fold(1.0f64, |m, x| m.max(x.abs()));
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= TOL * scale,
            "{what}[{k}]: {g:e} vs {w:e} (scale {scale:e})\n  got  {got:?}\n  want {want:?}"
        );
    }
}

macro_rules! hybrid_tests {
    ($($test:ident: $module:ident, [$($friction:ident),*], $file:literal, $side:ident, $seed:literal;)*) => {$(
        #[test]
        fn $test() {
            use modelgen_generated::$module as m;
            use nalgebra::{SVector, Vector3};
            const N: usize = m::DOF;
            let layout = adapter::load_layout($file, Side::$side);
            let mut rng = ChaCha8Rng::seed_from_u64($seed);
            for k in 0..STATES {
                let size = k % m::Size::ALL.len();
                let full = m::Params::preset(m::Size::ALL[size]);
                let input = adapter::random_dynamics_input(&mut rng, &layout, 40.0, 5.0);
                let s = |v: &DVector<f64>| SVector::<f64, N>::from_column_slice(v.as_slice());
                let (q, qd, qdd_true) = (s(&input.state.q), s(&input.state.qd), s(&input.state.qdd));
                let forces: [Vector3<f64>; m::N_INTERACTION] = ::core::array::from_fn(|j| input.forces[j]);
                let lambda = s(&input.lambda);
                let given: [m::Given; N] =
                    ::core::array::from_fn(|_| if rng.gen_bool(0.5) { m::Given::Torque } else { m::Given::Acceleration });
                let what = || format!("{}: state {k} ({:?}), {input}", stringify!($module), given);

                // The complete eq. (18).
                let tau_true = m::inverse_dynamics(&q, &qd, &qdd_true, &forces, &lambda, &full);
                let known = SVector::<f64, N>::from_fn(|i, _| match given[i] {
                    m::Given::Acceleration => qdd_true[i],
                    m::Given::Torque => tau_true[i],
                });
                let h = m::hybrid_dynamics(&q, &qd, &known, &given, &forces, &lambda, &full)
                    .unwrap_or_else(|_| panic!("singular: {}", what()));
                for i in 0..N {
                    match given[i] {
                        m::Given::Acceleration => assert_eq!(h.qdd[i], known[i], "{}", what()),
                        m::Given::Torque => assert_eq!(h.tau[i], known[i], "{}", what()),
                    }
                }
                let back = m::inverse_dynamics(&q, &qd, &h.qdd, &forces, &lambda, &full);
                close(back.as_slice(), h.tau.as_slice(), &format!("inverse dynamics of the result, {}", what()));
                close(h.tau.as_slice(), tau_true.as_slice(), &format!("tau, {}", what()));
                // q̈ is recovered to the conditioning of M_BB: compare torques, which is what is exact.
                let twin = m::hybrid_dynamics_with_trig(
                    &m::JointTrig::new(&q), &qd, &known, &given, &forces, &lambda, &m::Prepared::new(&full),
                );
                assert_eq!(twin, Ok(h), "twin, {}", what());

                // Against the reference: friction off, no forces, λ = 0.
                #[allow(unused_mut)]
                let mut rigid = full;
                $(rigid.$friction = 0.0;)*
                let zero_forces = [Vector3::zeros(); m::N_INTERACTION];
                let zero = SVector::<f64, N>::zeros();
                let h = m::hybrid_dynamics(&q, &qd, &known, &given, &zero_forces, &zero, &rigid)
                    .unwrap_or_else(|_| panic!("singular: {}", what()));
                let friction_names: &[&str] = &[$(stringify!($friction)),*];
                let mut params = layout.parameter_values(size);
                for name in friction_names {
                    let i = layout.parameters.iter().position(|p| p.name == *name).expect("a friction parameter");
                    params[i] = 0.0;
                }
                let chain = adapter::dynamic_chain_from_layout(&layout, &params);
                let qdd = DVector::from_column_slice(h.qdd.as_slice());
                let want = reference::rnea(&chain, &input.state.q, &input.state.qd, &qdd);
                // The SCARA's friction is written as literals, so Params cannot switch it off.
                let has_literal_friction = friction_names.is_empty()
                    && (layout.joints.iter().any(|j| j.friction.is_some()) || !layout.contacts.is_empty());
                if !has_literal_friction {
                    close(h.tau.as_slice(), want.as_slice(), &format!("reference rnea, {}", what()));
                }

                // The two ends are the existing functions, bit for bit.
                let all_motion = [m::Given::Acceleration; N];
                let h = m::hybrid_dynamics(&q, &qd, &qdd_true, &all_motion, &forces, &lambda, &full).unwrap();
                assert_eq!(h.tau, m::inverse_dynamics(&q, &qd, &qdd_true, &forces, &lambda, &full));
                let all_torque = [m::Given::Torque; N];
                let h = m::hybrid_dynamics(&q, &qd, &tau_true, &all_torque, &forces, &lambda, &full).unwrap();
                assert_eq!(Ok(h.qdd), m::forward_dynamics(&q, &qd, &tau_true, &forces, &lambda, &full));

                // Non-finite input is an error, for any mask.
                let mut bad = known;
                bad[rng.gen_range(0..N)] = f64::NAN;
                assert!(m::hybrid_dynamics(&q, &qd, &bad, &given, &forces, &lambda, &full).is_err(), "{}", what());
            }
        }
    )*};
}

hybrid_tests! {
    upper_limb_hybrid: upper_limb, [b_joint, fc_joint, c_skin, f_skin], "upper_limb.yaml", Right, 1100;
    upper_limb_left_hybrid: upper_limb_left, [b_joint, fc_joint, c_skin, f_skin], "upper_limb.yaml", Left, 1200;
    upper_limb_serial_hybrid: upper_limb_serial, [b_joint, fc_joint, c_skin, f_skin], "upper_limb_serial.yaml", Right, 1300;
    elbow_hybrid: elbow, [b_joint, fc_joint], "elbow.yaml", Right, 1400;
    wrist_hybrid: wrist, [b_joint, fc_joint], "wrist.yaml", Right, 1500;
    shoulder_elbow_hybrid: shoulder_elbow, [b_joint, fc_joint], "shoulder_elbow.yaml", Right, 1600;
    scara_hybrid: scara, [], "scara.yaml", Right, 1700;
    bilateral_hybrid: bilateral, [b_joint, fc_joint, c_skin, f_skin], "bilateral.yaml", Right, 1800;
}
