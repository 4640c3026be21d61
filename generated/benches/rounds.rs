//! A low-noise A/B harness for one change of the emitter: each variant timed
//! over 20,000 calls per round, 100 rounds interleaved, minimum, first
//! quartile and median reported. Run it at two commits to compare them:
//!
//! ```sh
//! cargo bench -p modelgen-generated --bench rounds
//! RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=target/native cargo bench -p modelgen-generated --bench rounds
//! ```
//!
//! Unlike criterion's separate groups, the variants run back to back within
//! each round, so a slow stretch of the shared host slows them all; the
//! minimum over rounds is stable to about 1 %. The last cases time the
//! serial arm emitted with the opt-in fused multiply–adds (`fma = true`:
//! `mul_add` chains, the AVX2 + FMA copy at run time) beside the default
//! module. The model data goes through
//! `black_box` at every call, so that no parameter-only work is hoisted out
//! of the loop. The figures of BENCHMARKS.md's
//! "levers that change time" come from this harness.

mod interleaved;

use modelgen_generated::{upper_limb as abs, upper_limb_serial as ser};
use nalgebra::Vector3;
use std::hint::black_box;

/// The serial arm with fused multiply–adds, only the timed functions.
mod fused {
    modelgen_macros::model!(
        "layouts/upper_limb_serial.yaml",
        fma = true,
        functions = ["regressor", "rigid_body_torque", "mass_matrix"]
    );
}

fn main() {
    let states = interleaved::states::<7>();
    let (ps, pa) = black_box((ser::Params::large(), abs::Params::large()));
    let (ks, ka) = black_box((ser::Prepared::new(&ps), abs::Prepared::new(&pa)));
    let ts: Vec<ser::JointTrig> = states.iter().map(|s| ser::JointTrig::new(&s.0)).collect();
    let ta: Vec<abs::JointTrig> = states.iter().map(|s| abs::JointTrig::new(&s.0)).collect();
    let forces = [Vector3::new(1.0, 2.0, 3.0); abs::N_INTERACTION];
    let s = |i: usize| black_box(&states[i % interleaved::STATES]);
    let names = [
        "serial rigid_body_torque (plain)",
        "serial rigid_body_torque_with_trig over JointTrig::new",
        "serial rigid_body_torque_with_trig alone",
        "serial JointTrig::new",
        "absolute inverse_dynamics_with_trig alone",
        "serial regressor (plain)",
        "serial rigid_body_regressor (plain)",
        "serial base_regressor (plain)",
        "serial mass_matrix (plain)",
        "fma: serial regressor (plain)",
        "fma: serial rigid_body_torque (plain)",
        "fma: serial mass_matrix (plain)",
    ];
    let pf = black_box(fused::Params::large());
    let mut times = vec![Vec::with_capacity(interleaved::ROUNDS); names.len()];
    for _ in 0..interleaved::ROUNDS {
        times[0].push(interleaved::round(|i| {
            black_box(ser::rigid_body_torque(&s(i).0, &s(i).1, &s(i).2, black_box(&ps)));
        }));
        times[1].push(interleaved::round(|i| {
            black_box(ser::rigid_body_torque_with_trig(
                &ser::JointTrig::new(&s(i).0),
                &s(i).1,
                &s(i).2,
                black_box(&ks),
            ));
        }));
        times[2].push(interleaved::round(|i| {
            black_box(ser::rigid_body_torque_with_trig(
                black_box(&ts[i % interleaved::STATES]),
                &s(i).1,
                &s(i).2,
                black_box(&ks),
            ));
        }));
        times[3].push(interleaved::round(|i| {
            black_box(ser::JointTrig::new(&s(i).0));
        }));
        times[4].push(interleaved::round(|i| {
            let st = s(i);
            black_box(abs::inverse_dynamics_with_trig(
                black_box(&ta[i % interleaved::STATES]),
                &st.1,
                &st.2,
                &forces,
                &st.0,
                black_box(&ka),
            ));
        }));
        times[5].push(interleaved::round(|i| {
            black_box(ser::regressor(&s(i).0, &s(i).1, &s(i).2, black_box(&ps)));
        }));
        times[6].push(interleaved::round(|i| {
            black_box(ser::rigid_body_regressor(&s(i).0, &s(i).1, &s(i).2, black_box(&ps)));
        }));
        times[7].push(interleaved::round(|i| {
            black_box(ser::base_regressor(&s(i).0, &s(i).1, &s(i).2, black_box(&ps)));
        }));
        times[8].push(interleaved::round(|i| {
            black_box(ser::mass_matrix(&s(i).0, black_box(&ps)));
        }));
        times[9].push(interleaved::round(|i| {
            black_box(fused::regressor(&s(i).0, &s(i).1, &s(i).2, black_box(&pf)));
        }));
        times[10].push(interleaved::round(|i| {
            black_box(fused::rigid_body_torque(&s(i).0, &s(i).1, &s(i).2, black_box(&pf)));
        }));
        times[11].push(interleaved::round(|i| {
            black_box(fused::mass_matrix(&s(i).0, black_box(&pf)));
        }));
    }
    interleaved::report(&names, &mut times);
}
