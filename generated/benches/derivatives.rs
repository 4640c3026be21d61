//! Runtime of the emitted derivatives (issue #15) for the 7-DOF upper limb,
//! serial (`upper_limb_serial`) and absolute (`upper_limb`), `Params::large()`
//! behind `black_box`, at 64 fixed random states cycled through: beside
//! `rigid_body_torque` (RNEA), `rigid_body_torque_derivatives` (RNEA
//! derivatives) and its `_with_trig` twin, `inverse_dynamics_derivatives`,
//! `mass_matrix_inverse`, `rigid_body_forward_dynamics_derivatives` (ABA
//! derivatives) and its twin, `forward_dynamics_derivatives` and
//! `step_implicit` against `step_rk4`. Pinocchio's `computeRNEADerivatives`,
//! `computeABADerivatives` and `computeMinverse` are timed by the peer kit
//! (`../shared/peer-bench`), not here.
//!
//! ```sh
//! cargo bench -p modelgen-generated --bench derivatives
//! cargo bench -p modelgen-generated --bench derivatives -- serial   # a criterion filter
//! ```

#![allow(missing_docs)] // a benchmark binary

use criterion::{black_box, Criterion};
use modelgen_generated::{upper_limb, upper_limb_serial};
use nalgebra::{SVector, Vector3};
use rand::{Rng, SeedableRng};
use std::time::Duration;

const N: usize = upper_limb_serial::DOF;
const F: usize = upper_limb_serial::N_INTERACTION;
const STATES: usize = 64;

struct State {
    q: SVector<f64, N>,
    qd: SVector<f64, N>,
    qdd: SVector<f64, N>,
    tau: SVector<f64, N>,
    forces: [Vector3<f64>; F],
    lambda: SVector<f64, N>,
}

fn states() -> Vec<State> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15);
    let mut v = |r: f64| SVector::<f64, N>::from_fn(|_, _| rng.gen_range(-r..r));
    (0..STATES)
        .map(|_| State {
            q: v(1.5),
            qd: v(2.0),
            qdd: v(3.0),
            tau: v(2.0),
            forces: [Vector3::new(1.0, -2.0, 3.0); F],
            lambda: v(0.5),
        })
        .collect()
}

/// Times `f` cycling through the states.
fn run<T>(b: &mut criterion::Bencher<'_>, states: &[State], f: impl Fn(&State) -> T) {
    let mut k = 0usize;
    b.iter(|| {
        let s = black_box(&states[k]);
        k = (k + 1) & (STATES - 1);
        f(s)
    });
}

macro_rules! bench_module {
    ($c:expr, $states:expr, $m:ident, $robot:literal) => {{
        use $m as m;
        let p = black_box(m::Params::large());
        let k = m::Prepared::new(&p);
        let trig: Vec<m::JointTrig> = $states.iter().map(|s| m::JointTrig::new(&s.q)).collect();
        let mut g = $c.benchmark_group($robot);
        g.bench_function("rigid_body_torque", |b| run(b, $states, |s| m::rigid_body_torque(&s.q, &s.qd, &s.qdd, &p)));
        g.bench_function("rigid_body_torque_derivatives", |b| {
            run(b, $states, |s| m::rigid_body_torque_derivatives(&s.q, &s.qd, &s.qdd, &p))
        });
        g.bench_function("rigid_body_torque_derivatives_with_trig", |b| {
            let mut i = 0usize;
            b.iter(|| {
                let k2 = black_box(i);
                i = (i + 1) & (STATES - 1);
                let s = &$states[k2];
                m::rigid_body_torque_derivatives_with_trig(&trig[k2], &s.qd, &s.qdd, &k)
            })
        });
        g.bench_function("inverse_dynamics_derivatives", |b| {
            run(b, $states, |s| m::inverse_dynamics_derivatives(&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda, &p))
        });
        g.bench_function("mass_matrix_inverse", |b| run(b, $states, |s| m::mass_matrix_inverse(&s.q, &p)));
        g.bench_function("rigid_body_forward_dynamics_derivatives", |b| {
            run(b, $states, |s| m::rigid_body_forward_dynamics_derivatives(&s.q, &s.qd, &s.tau, &p))
        });
        g.bench_function("rigid_body_forward_dynamics_derivatives_with_trig", |b| {
            let mut i = 0usize;
            b.iter(|| {
                let k2 = black_box(i);
                i = (i + 1) & (STATES - 1);
                let s = &$states[k2];
                m::rigid_body_forward_dynamics_derivatives_with_trig(&trig[k2], &s.qd, &s.tau, &k)
            })
        });
        g.bench_function("forward_dynamics_derivatives", |b| {
            run(b, $states, |s| m::forward_dynamics_derivatives(&s.q, &s.qd, &s.tau, &s.forces, &s.lambda, &p))
        });
        g.bench_function("step_implicit", |b| {
            run(b, $states, |s| m::step_implicit(&s.q, &s.qd, &s.tau, &s.forces, &s.lambda, 1e-3, &p))
        });
        g.bench_function("step_rk4", |b| {
            run(b, $states, |s| m::step_rk4(&s.q, &s.qd, &s.tau, &s.forces, &s.lambda, 1e-3, &p))
        });
        g.finish();
    }};
}

fn main() {
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
        .sample_size(30)
        .configure_from_args();
    let states = states();
    bench_module!(c, &states, upper_limb_serial, "serial");
    bench_module!(c, &states, upper_limb, "absolute");
    c.final_summary();
}
