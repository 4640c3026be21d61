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

#[allow(dead_code, missing_docs, unreachable_pub)]
mod panda {
    include!(concat!(env!("OUT_DIR"), "/panda.rs"));
}

use nalgebra::SVector;
use rand::{Rng, SeedableRng};
use std::hint::black_box;
use std::time::Instant;

type V7 = SVector<f64, 7>;
const STATES: usize = 64;
const CALLS: usize = 20_000;
const ROUNDS: usize = 100;

fn main() {
    assert_eq!(panda::DOF, 7);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut v = || V7::from_fn(|_, _| rng.gen_range(-2.0..2.0));
    let states: Vec<(V7, V7, V7)> = (0..STATES).map(|_| (v(), v(), v())).collect();
    let p = black_box(panda::Params::default());
    let s = |i: usize| black_box(&states[i % STATES]);
    fn round(f: impl Fn(usize)) -> f64 {
        let start = Instant::now();
        for i in 0..CALLS {
            f(i);
        }
        start.elapsed().as_secs_f64() / CALLS as f64 * 1e9
    }
    let names = [
        "rigid_body_torque (rnea)",
        "mass_matrix (crba)",
        "rigid_body_forward_dynamics (aba)",
        "gravity_torque (computeGeneralizedGravity)",
        "positions (forwardKinematics + frames)",
        "regressor (computeJointTorqueRegressor)",
    ];
    let mut times = vec![Vec::with_capacity(ROUNDS); names.len()];
    for _ in 0..ROUNDS {
        times[0].push(round(|i| {
            black_box(panda::rigid_body_torque(&s(i).0, &s(i).1, &s(i).2, black_box(&p)));
        }));
        times[1].push(round(|i| {
            black_box(panda::mass_matrix(&s(i).0, black_box(&p)));
        }));
        times[2].push(round(|i| {
            black_box(panda::rigid_body_forward_dynamics(&s(i).0, &s(i).1, &s(i).2, black_box(&p)).ok());
        }));
        times[3].push(round(|i| {
            black_box(panda::gravity_torque(&s(i).0, black_box(&p)));
        }));
        times[4].push(round(|i| {
            black_box(panda::positions(&s(i).0, black_box(&p)));
        }));
        times[5].push(round(|i| {
            black_box(panda::regressor(&s(i).0, &s(i).1, &s(i).2, black_box(&p)));
        }));
    }
    println!("{:<48} {:>8} {:>8} {:>8}  [ns per call, {ROUNDS} rounds of {CALLS}]", "case", "min", "p25", "median");
    for (name, t) in names.iter().zip(&mut times) {
        t.sort_by(f64::total_cmp);
        println!("{name:<48} {:>8.1} {:>8.1} {:>8.1}", t[0], t[ROUNDS / 4], t[ROUNDS / 2]);
    }
}
