//! The imported Franka Panda (`tests/urdf/panda_arm_hand.urdf`, emitted by
//! `build.rs` through URDF import) timed like `rounds.rs`, so that its figures
//! sit beside Pinocchio's on the same URDF (the peer kit,
//! `pinocchio-bench tests/urdf/panda_arm_hand.urdf 20000 100 64`):
//!
//! ```sh
//! cargo bench -p modelgen-generated --bench panda
//! ```
//!
//! Each case is timed over 20,000 calls per round, 100 rounds interleaved;
//! minimum, first quartile and median reported. The model data goes through
//! `black_box` at every call, as Pinocchio's `Model` is opaque to its loop.

mod interleaved;

#[allow(dead_code, missing_docs, unreachable_pub)]
mod panda {
    include!(concat!(env!("OUT_DIR"), "/panda.rs"));
}

use std::hint::black_box;

fn main() {
    assert_eq!(panda::DOF, 7);
    let states = interleaved::states::<7>();
    let p = black_box(panda::Params::default());
    let s = |i: usize| black_box(&states[i % interleaved::STATES]);
    let names = [
        "rigid_body_torque (rnea)",
        "mass_matrix (crba)",
        "rigid_body_forward_dynamics (aba)",
        "gravity_torque (computeGeneralizedGravity)",
        "positions (forwardKinematics + frames)",
        "regressor (computeJointTorqueRegressor)",
    ];
    let mut times = vec![Vec::with_capacity(interleaved::ROUNDS); names.len()];
    for _ in 0..interleaved::ROUNDS {
        times[0].push(interleaved::round(|i| {
            black_box(panda::rigid_body_torque(&s(i).0, &s(i).1, &s(i).2, black_box(&p)));
        }));
        times[1].push(interleaved::round(|i| {
            black_box(panda::mass_matrix(&s(i).0, black_box(&p)));
        }));
        times[2].push(interleaved::round(|i| {
            black_box(panda::rigid_body_forward_dynamics(&s(i).0, &s(i).1, &s(i).2, black_box(&p)).ok());
        }));
        times[3].push(interleaved::round(|i| {
            black_box(panda::gravity_torque(&s(i).0, black_box(&p)));
        }));
        times[4].push(interleaved::round(|i| {
            black_box(panda::positions(&s(i).0, black_box(&p)));
        }));
        times[5].push(interleaved::round(|i| {
            black_box(panda::regressor(&s(i).0, &s(i).1, &s(i).2, black_box(&p)));
        }));
    }
    interleaved::report(&names, &mut times);
}
