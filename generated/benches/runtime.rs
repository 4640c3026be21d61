//! Runtime of the emitted code (issue #4): every emitted kinematics and
//! dynamics function of the 7-DOF upper limb, serial (`upper_limb_serial`) and
//! absolute (`upper_limb`, the paper's), with symbolic parameters (`emitted`,
//! `Params::large()`) and with the `large` preset folded into constants
//! (`folded`, `model!(…, fold = "large")`), each beside a fast numeric
//! reference (`numeric`, see `numeric/mod.rs`) in the same run, at 64 fixed
//! random states cycled through with `black_box` inputs (and `black_box` model
//! data, so nothing folds the parameters but `folded`). Also `mass_matrix_and_bias`
//! (emitted only: where `forward_dynamics` spends its time), the `_with_trig`
//! twins (emitted and folded, each state's `JointTrig` built before timing) and
//! `JointTrig::new` itself, and baselines: seven `sin_cos`, seven `tanh`, and a
//! 7 × 7 solve by nalgebra's Cholesky, by a fixed-size loop and by the emitted
//! unrolled `solve_mass_matrix`.
//!
//! ```sh
//! cargo bench -p modelgen-generated --bench runtime            # everything, ~4 min on 2 cores
//! cargo bench -p modelgen-generated --bench runtime -- serial  # a criterion filter
//! ```
//!
//! Before timing, every numeric reference is checked against the emitted
//! function (and the folded one) at all 64 states to 1e-9 (relative), so the
//! comparison is of equal work; every `_with_trig` twin against its plain
//! function too. At the end a table of medians (ns per call)
//! and ratios `numeric / emitted` is printed for the benchmarks of this run.

#![allow(missing_docs)] // a benchmark binary

mod numeric;

use criterion::{black_box, Bencher, Criterion};
use modelgen_generated::{upper_limb, upper_limb_serial};
use nalgebra::{SMatrix, SVector, Vector3};
use numeric::{absolute::Absolute, serial::Serial, Chain, Numeric};
use rand::{Rng, SeedableRng};
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

#[allow(dead_code, unreachable_pub)]
mod folded_serial {
    modelgen_macros::model!("layouts/upper_limb_serial.yaml", fold = "large");
}
#[allow(dead_code, unreachable_pub)]
mod folded_absolute {
    modelgen_macros::model!("layouts/upper_limb.yaml", fold = "large");
}

const N: usize = upper_limb_serial::DOF;
const P: usize = upper_limb_serial::N_POINTS;
const F: usize = upper_limb_serial::N_INTERACTION;
/// Skin contacts of the upper-limb layouts (the two cuffs).
const C: usize = 2;
/// Number of states cycled through (a power of two).
const STATES: usize = 64;
const SIZE: &str = "large";
/// Agreement required between the numeric references and the emitted code.
const TOLERANCE: f64 = 1e-9;

type Vec7 = SVector<f64, N>;

/// One benchmark input.
struct State {
    q: Vec7,
    qd: Vec7,
    qdd: Vec7,
    tau: Vec7,
    forces: [Vector3<f64>; F],
    lambda: Vec7,
}

fn states() -> Vec<State> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
    let mut v = |scale: f64| Vec7::from_fn(|_, _| scale * rng.gen_range(-1.0..1.0));
    let mut out = Vec::new();
    for _ in 0..STATES {
        let (q, qd, qdd, tau) = (v(std::f64::consts::PI), v(2.0), v(5.0), v(5.0));
        let lambda = v(0.5);
        let f = v(20.0);
        let forces = [Vector3::new(f[0], f[1], f[2]), Vector3::new(f[3], f[4], f[5]), Vector3::new(f[6], -f[0], f[1])];
        out.push(State { q, qd, qdd, tau, forces, lambda });
    }
    out
}

fn layout(file: &str) -> modelgen::Layout {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("layouts").join(file);
    modelgen::Layout::from_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn chain(layout: &modelgen::Layout, names: &[&str]) -> Chain<N, P, F, C> {
    let ours: Vec<&str> = layout.points.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(ours, names, "point order of the layout and the emitted module");
    Chain::from_layout(layout, SIZE)
}

/// Worst relative difference seen by the start-up check.
#[derive(Default)]
struct Check {
    worst: f64,
    compared: usize,
}

impl Check {
    fn close(&mut self, what: &str, a: impl IntoIterator<Item = f64>, b: impl IntoIterator<Item = f64>) {
        let (a, b): (Vec<f64>, Vec<f64>) = (a.into_iter().collect(), b.into_iter().collect());
        assert_eq!(a.len(), b.len(), "{what}: lengths");
        let scale = a.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        for (x, y) in a.iter().zip(&b) {
            let d = (x - y).abs() / scale;
            assert!(d <= TOLERANCE, "{what}: numeric reference {y} vs emitted {x} (relative difference {d:.2e})");
            self.worst = self.worst.max(d);
        }
        self.compared += 1;
    }
}

fn flat<const K: usize>(v: &[Vector3<f64>; K]) -> Vec<f64> {
    v.iter().flat_map(|x| x.iter().copied()).collect()
}

fn sl<const R: usize, const S: usize>(m: &SMatrix<f64, R, S>) -> Vec<f64> {
    m.as_slice().to_vec()
}

/// Times `f` cycling through the states.
fn run<T>(b: &mut Bencher<'_>, states: &[State], f: &impl Fn(&State) -> T) {
    let mut k = 0usize;
    b.iter(|| {
        let s = black_box(&states[k]);
        k = (k + 1) & (STATES - 1);
        f(s)
    });
}

/// Times `f` cycling through the state indices (for inputs prepared per state,
/// such as each state's `JointTrig`).
fn run_indexed<T>(b: &mut Bencher<'_>, f: &impl Fn(usize) -> T) {
    let mut k = 0usize;
    b.iter(|| {
        let i = black_box(k);
        k = (k + 1) & (STATES - 1);
        f(i)
    });
}

/// One function: emitted, folded and numeric side by side in one criterion
/// group, and where given `prepared` (the `_with_trig` twin over `JointTrig::new(q)`, built
/// in the timing, and a `Prepared` built once, as a controller calls it).
macro_rules! trio {
    ($c:expr, $robot:expr, $name:literal, $states:expr, $e:expr, $f:expr, $n:expr $(, prepared: $p:expr)?) => {{
        let mut g = $c.benchmark_group(format!("{}/{}", $robot, $name));
        g.bench_function("emitted", |b| run(b, $states, &$e));
        $(g.bench_function("prepared", |b| run(b, $states, &$p));)?
        g.bench_function("folded", |b| run(b, $states, &$f));
        g.bench_function("numeric", |b| run(b, $states, &$n));
        g.finish();
    }};
}

/// Compares the emitted value with the folded and numeric ones.
macro_rules! three {
    ($check:ident, $what:literal, $conv:expr, $ev:expr, $fv:expr, $nv:expr) => {{
        let (e, f, n) = ($conv(&$ev), $conv(&$fv), $conv(&$nv));
        $check.close(concat!($what, " (folded)"), e.clone(), f);
        $check.close(concat!($what, " (numeric)"), e, n);
    }};
}

/// A `_with_trig` twin, emitted and folded, in the group `robot/name`; `$e` and
/// `$f` take the state index.
macro_rules! twin {
    ($c:expr, $robot:expr, $name:literal, $e:expr, $f:expr) => {{
        let mut g = $c.benchmark_group(format!("{}/{}", $robot, $name));
        g.bench_function("emitted", |b| run_indexed(b, &$e));
        g.bench_function("folded", |b| run_indexed(b, &$f));
        g.finish();
    }};
}

/// Asserts that a `_with_trig` twin returns exactly what its plain function
/// returns (`{:?}` prints each `f64` in its shortest round-trip form).
macro_rules! same {
    ($m:ident, $plain:ident($($a:expr),*), $twin:ident($($b:expr),*)) => {{
        let (x, y) = (format!("{:?}", $m::$plain($($a),*)), format!("{:?}", $m::$twin($($b),*)));
        assert_eq!(x, y, concat!(stringify!($m), "::", stringify!($twin), " differs from ", stringify!($plain)));
    }};
}

/// Checks and benchmarks one robot: `$em` the emitted module, `$fo` the
/// folded one, `$num` the numeric reference.
macro_rules! robot {
    ($c:expr, $robot:literal, $em:ident, $fo:ident, $num:expr, $states:expr) => {{
        // Every model's data opaque to the optimizer (`black_box`), as when it is
        // read from a file at run time: no constant folding of the parameters
        // through inlining, for the emitted functions or the numeric references.
        let num = black_box($num);
        let states: &[State] = $states;
        let pe = black_box($em::Params::large());
        let pf = black_box($fo::Params::large());
        // What a controller builds once per parameter set, like the numeric references' `Chain`.
        let (prep_e, prep_f) = black_box(($em::Prepared::new(&pe), $fo::Prepared::new(&pf)));
        let mut check = Check::default();
        for s in states {
            let (q, qd, qdd, tau, fx, la) = (&s.q, &s.qd, &s.qdd, &s.tau, &s.forces, &s.lambda);
            three!(check, "positions", flat, $em::positions(q, &pe), $fo::positions(q, &pf), num.positions(q));
            three!(check, "velocities", flat, $em::velocities(q, qd, &pe), $fo::velocities(q, qd, &pf), num.velocities(q, qd));
            three!(check,
                "accelerations",
                flat,
                $em::accelerations(q, qd, qdd, &pe),
                $fo::accelerations(q, qd, qdd, &pf),
                num.accelerations(q, qd, qdd)
            );
            let (ke, kf, kn) =
                ($em::point_kinematics(q, qd, qdd, &pe), $fo::point_kinematics(q, qd, qdd, &pf), num.point_kinematics(q, qd, qdd));
            three!(check, "point_kinematics.position", flat, ke.position, kf.position, kn.position);
            three!(check, "point_kinematics.velocity", flat, ke.velocity, kf.velocity, kn.velocity);
            three!(check, "point_kinematics.acceleration", flat, ke.acceleration, kf.acceleration, kn.acceleration);
            three!(check, "end_jacobian", sl, $em::end_jacobian(q, &pe), $fo::end_jacobian(q, &pf), num.end_jacobian(q));
            three!(check, "mass_matrix", sl, $em::mass_matrix(q, &pe), $fo::mass_matrix(q, &pf), num.mass_matrix(q));
            three!(check, "coriolis", sl, $em::coriolis(q, qd, &pe), $fo::coriolis(q, qd, &pf), num.coriolis(q, qd));
            three!(check, "gravity_torque", sl, $em::gravity_torque(q, &pe), $fo::gravity_torque(q, &pf), num.gravity_torque(q));
            three!(check,
                "rigid_body_torque",
                sl,
                $em::rigid_body_torque(q, qd, qdd, &pe),
                $fo::rigid_body_torque(q, qd, qdd, &pf),
                num.rigid_body_torque(q, qd, qdd)
            );
            three!(check,
                "inverse_dynamics",
                sl,
                $em::inverse_dynamics(q, qd, qdd, fx, la, &pe),
                $fo::inverse_dynamics(q, qd, qdd, fx, la, &pf),
                num.inverse_dynamics(q, qd, qdd, fx, la)
            );
            let (be, bf, bn) = (
                $em::inverse_dynamics_breakdown(q, qd, qdd, fx, la, &pe),
                $fo::inverse_dynamics_breakdown(q, qd, qdd, fx, la, &pf),
                num.inverse_dynamics_breakdown(q, qd, qdd, fx, la),
            );
            three!(check, "breakdown.inertial", sl, be.inertial, bf.inertial, bn.inertial);
            three!(check, "breakdown.coriolis", sl, be.coriolis, bf.coriolis, bn.coriolis);
            three!(check, "breakdown.gravity", sl, be.gravity, bf.gravity, bn.gravity);
            three!(check, "breakdown.friction", sl, be.friction, bf.friction, bn.friction);
            three!(check, "breakdown.external", sl, be.external, bf.external, bn.external);
            three!(check, "breakdown.total", sl, be.total, bf.total, bn.total);
            let (te, tf, tn) =
                ($em::dynamics_terms(q, qd, &pe), $fo::dynamics_terms(q, qd, &pf), num.dynamics_terms(q, qd));
            three!(check, "dynamics_terms.mass_matrix", sl, te.mass_matrix, tf.mass_matrix, tn.mass_matrix);
            three!(check, "dynamics_terms.coriolis", sl, te.coriolis, tf.coriolis, tn.coriolis);
            three!(check, "dynamics_terms.gravity", sl, te.gravity, tf.gravity, tn.gravity);
            three!(check, "dynamics_terms.end_jacobian", sl, te.end_jacobian, tf.end_jacobian, tn.end_jacobian);
            let (re, rf, rn) = (
                $em::mass_matrix_and_rigid_bias(q, qd, &pe),
                $fo::mass_matrix_and_rigid_bias(q, qd, &pf),
                num.mass_matrix_and_rigid_bias(q, qd),
            );
            three!(check, "mass_matrix_and_rigid_bias.mass_matrix", sl, re.mass_matrix, rf.mass_matrix, rn.0);
            three!(check, "mass_matrix_and_rigid_bias.bias", sl, re.bias, rf.bias, rn.1);
            three!(check,
                "rigid_body_forward_dynamics",
                sl,
                $em::rigid_body_forward_dynamics(q, qd, tau, &pe).expect("M is positive definite"),
                $fo::rigid_body_forward_dynamics(q, qd, tau, &pf).expect("M is positive definite"),
                num.rigid_body_forward_dynamics(q, qd, tau).expect("M is positive definite")
            );
            // The twins, emitted and folded, against their plain functions.
            let (te, tf) = (&$em::JointTrig::new(q), &$fo::JointTrig::new(q));
            same!($em, point_kinematics(q, qd, qdd, &pe), point_kinematics_with_trig(te, qd, qdd, &prep_e));
            same!($fo, point_kinematics(q, qd, qdd, &pf), point_kinematics_with_trig(tf, qd, qdd, &prep_f));
            same!($em, end_jacobian(q, &pe), end_jacobian_with_trig(te, &prep_e));
            same!($fo, end_jacobian(q, &pf), end_jacobian_with_trig(tf, &prep_f));
            same!($em, mass_matrix(q, &pe), mass_matrix_with_trig(te, &prep_e));
            same!($fo, mass_matrix(q, &pf), mass_matrix_with_trig(tf, &prep_f));
            same!($em, gravity_torque(q, &pe), gravity_torque_with_trig(te, &prep_e));
            same!($fo, gravity_torque(q, &pf), gravity_torque_with_trig(tf, &prep_f));
            same!($em, rigid_body_torque(q, qd, qdd, &pe), rigid_body_torque_with_trig(te, qd, qdd, &prep_e));
            same!($fo, rigid_body_torque(q, qd, qdd, &pf), rigid_body_torque_with_trig(tf, qd, qdd, &prep_f));
            same!($em, inverse_dynamics(q, qd, qdd, fx, la, &pe), inverse_dynamics_with_trig(te, qd, qdd, fx, la, &prep_e));
            same!($fo, inverse_dynamics(q, qd, qdd, fx, la, &pf), inverse_dynamics_with_trig(tf, qd, qdd, fx, la, &prep_f));
            same!($em, dynamics_terms(q, qd, &pe), dynamics_terms_with_trig(te, qd, &prep_e));
            same!($fo, dynamics_terms(q, qd, &pf), dynamics_terms_with_trig(tf, qd, &prep_f));
            same!($em, mass_matrix_and_bias(q, qd, fx, la, &pe), mass_matrix_and_bias_with_trig(te, qd, fx, la, &prep_e));
            same!($fo, mass_matrix_and_bias(q, qd, fx, la, &pf), mass_matrix_and_bias_with_trig(tf, qd, fx, la, &prep_f));
            same!($em, mass_matrix_and_rigid_bias(q, qd, &pe), mass_matrix_and_rigid_bias_with_trig(te, qd, &prep_e));
            same!($fo, mass_matrix_and_rigid_bias(q, qd, &pf), mass_matrix_and_rigid_bias_with_trig(tf, qd, &prep_f));
            same!($em, rigid_body_forward_dynamics(q, qd, tau, &pe), rigid_body_forward_dynamics_with_trig(te, qd, tau, &prep_e));
            same!($fo, rigid_body_forward_dynamics(q, qd, tau, &pf), rigid_body_forward_dynamics_with_trig(tf, qd, tau, &prep_f));
            three!(check,
                "forward_dynamics",
                sl,
                $em::forward_dynamics(q, qd, tau, fx, la, &pe).expect("M is positive definite"),
                $fo::forward_dynamics(q, qd, tau, fx, la, &pf).expect("M is positive definite"),
                num.forward_dynamics(q, qd, tau, fx, la).expect("M is positive definite")
            );
        }
        eprintln!(
            "{}: numeric references agree with the emitted and folded code: {} comparisons at {} states, worst relative difference {:.1e}",
            $robot, check.compared, states.len(), check.worst
        );

        let c: &mut Criterion = $c;
        let r = $robot;
        let num = &num;
        trio!(c, r, "positions", states, |s: &State| $em::positions(&s.q, &pe), |s: &State| $fo::positions(&s.q, &pf), |s: &State| num.positions(&s.q));
        trio!(c, r, "velocities", states, |s: &State| $em::velocities(&s.q, &s.qd, &pe), |s: &State| $fo::velocities(&s.q, &s.qd, &pf), |s: &State| num.velocities(&s.q, &s.qd));
        trio!(c, r, "accelerations", states,
            |s: &State| $em::accelerations(&s.q, &s.qd, &s.qdd, &pe),
            |s: &State| $fo::accelerations(&s.q, &s.qd, &s.qdd, &pf),
            |s: &State| num.accelerations(&s.q, &s.qd, &s.qdd));
        trio!(c, r, "point_kinematics", states,
            |s: &State| $em::point_kinematics(&s.q, &s.qd, &s.qdd, &pe),
            |s: &State| $fo::point_kinematics(&s.q, &s.qd, &s.qdd, &pf),
            |s: &State| num.point_kinematics(&s.q, &s.qd, &s.qdd),
            prepared: |s: &State| $em::point_kinematics_with_trig(&$em::JointTrig::new(&s.q), &s.qd, &s.qdd, &prep_e));
        trio!(c, r, "end_jacobian", states, |s: &State| $em::end_jacobian(&s.q, &pe), |s: &State| $fo::end_jacobian(&s.q, &pf), |s: &State| num.end_jacobian(&s.q),
            prepared: |s: &State| $em::end_jacobian_with_trig(&$em::JointTrig::new(&s.q), &prep_e));
        trio!(c, r, "mass_matrix", states, |s: &State| $em::mass_matrix(&s.q, &pe), |s: &State| $fo::mass_matrix(&s.q, &pf), |s: &State| num.mass_matrix(&s.q),
            prepared: |s: &State| $em::mass_matrix_with_trig(&$em::JointTrig::new(&s.q), &prep_e));
        trio!(c, r, "coriolis", states, |s: &State| $em::coriolis(&s.q, &s.qd, &pe), |s: &State| $fo::coriolis(&s.q, &s.qd, &pf), |s: &State| num.coriolis(&s.q, &s.qd));
        trio!(c, r, "gravity_torque", states, |s: &State| $em::gravity_torque(&s.q, &pe), |s: &State| $fo::gravity_torque(&s.q, &pf), |s: &State| num.gravity_torque(&s.q),
            prepared: |s: &State| $em::gravity_torque_with_trig(&$em::JointTrig::new(&s.q), &prep_e));
        trio!(c, r, "rigid_body_torque", states,
            |s: &State| $em::rigid_body_torque(&s.q, &s.qd, &s.qdd, &pe),
            |s: &State| $fo::rigid_body_torque(&s.q, &s.qd, &s.qdd, &pf),
            |s: &State| num.rigid_body_torque(&s.q, &s.qd, &s.qdd),
            prepared: |s: &State| $em::rigid_body_torque_with_trig(&$em::JointTrig::new(&s.q), &s.qd, &s.qdd, &prep_e));
        trio!(c, r, "inverse_dynamics", states,
            |s: &State| $em::inverse_dynamics(&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda, &pe),
            |s: &State| $fo::inverse_dynamics(&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda, &pf),
            |s: &State| num.inverse_dynamics(&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda),
            prepared: |s: &State| $em::inverse_dynamics_with_trig(&$em::JointTrig::new(&s.q), &s.qd, &s.qdd, &s.forces, &s.lambda, &prep_e));
        trio!(c, r, "inverse_dynamics_breakdown", states,
            |s: &State| $em::inverse_dynamics_breakdown(&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda, &pe),
            |s: &State| $fo::inverse_dynamics_breakdown(&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda, &pf),
            |s: &State| num.inverse_dynamics_breakdown(&s.q, &s.qd, &s.qdd, &s.forces, &s.lambda));
        trio!(c, r, "forward_dynamics", states,
            |s: &State| $em::forward_dynamics(&s.q, &s.qd, &s.tau, &s.forces, &s.lambda, &pe).ok(),
            |s: &State| $fo::forward_dynamics(&s.q, &s.qd, &s.tau, &s.forces, &s.lambda, &pf).ok(),
            |s: &State| num.forward_dynamics(&s.q, &s.qd, &s.tau, &s.forces, &s.lambda),
            prepared: |s: &State| $em::forward_dynamics_with_trig(&$em::JointTrig::new(&s.q), &s.qd, &s.tau, &s.forces, &s.lambda, &prep_e).ok());
        trio!(c, r, "dynamics_terms", states,
            |s: &State| $em::dynamics_terms(&s.q, &s.qd, &pe),
            |s: &State| $fo::dynamics_terms(&s.q, &s.qd, &pf),
            |s: &State| num.dynamics_terms(&s.q, &s.qd),
            prepared: |s: &State| $em::dynamics_terms_with_trig(&$em::JointTrig::new(&s.q), &s.qd, &prep_e));
        trio!(c, r, "mass_matrix_and_rigid_bias", states,
            |s: &State| $em::mass_matrix_and_rigid_bias(&s.q, &s.qd, &pe),
            |s: &State| $fo::mass_matrix_and_rigid_bias(&s.q, &s.qd, &pf),
            |s: &State| num.mass_matrix_and_rigid_bias(&s.q, &s.qd),
            prepared: |s: &State| $em::mass_matrix_and_rigid_bias_with_trig(&$em::JointTrig::new(&s.q), &s.qd, &prep_e));
        trio!(c, r, "rigid_body_forward_dynamics", states,
            |s: &State| $em::rigid_body_forward_dynamics(&s.q, &s.qd, &s.tau, &pe).ok(),
            |s: &State| $fo::rigid_body_forward_dynamics(&s.q, &s.qd, &s.tau, &pf).ok(),
            |s: &State| num.rigid_body_forward_dynamics(&s.q, &s.qd, &s.tau),
            prepared: |s: &State| $em::rigid_body_forward_dynamics_with_trig(&$em::JointTrig::new(&s.q), &s.qd, &s.tau, &prep_e).ok());
        // The identification regressor Y(q, q̇, q̈) (DOF × N_STANDARD) and the
        // base regressor (DOF × N_BASE); no numeric counterpart here (the peer
        // comparison times Pinocchio's computeJointTorqueRegressor).
        let mut g = c.benchmark_group(format!("{r}/regressor"));
        g.bench_function("emitted", |b| run(b, states, &|s: &State| $em::regressor(&s.q, &s.qd, &s.qdd, &pe)));
        g.bench_function("prepared", |b| {
            run(b, states, &|s: &State| $em::regressor_with_trig(&$em::JointTrig::new(&s.q), &s.qd, &s.qdd, &prep_e))
        });
        g.bench_function("folded", |b| run(b, states, &|s: &State| $fo::regressor(&s.q, &s.qd, &s.qdd, &pf)));
        g.finish();
        let mut g = c.benchmark_group(format!("{r}/rigid_body_regressor"));
        g.bench_function("emitted", |b| run(b, states, &|s: &State| $em::rigid_body_regressor(&s.q, &s.qd, &s.qdd, &pe)));
        g.bench_function("folded", |b| run(b, states, &|s: &State| $fo::rigid_body_regressor(&s.q, &s.qd, &s.qdd, &pf)));
        g.finish();
        let mut g = c.benchmark_group(format!("{r}/base_regressor"));
        g.bench_function("emitted", |b| run(b, states, &|s: &State| $em::base_regressor(&s.q, &s.qd, &s.qdd, &pe)));
        g.bench_function("folded", |b| run(b, states, &|s: &State| $fo::base_regressor(&s.q, &s.qd, &s.qdd, &pf)));
        g.finish();
        // Precomputed sin/cos: `JointTrig::new` alone, then the twins with each
        // state's `JointTrig` built before timing.
        let mut g = c.benchmark_group(format!("{r}/joint_trig_new"));
        g.bench_function("emitted", |b| run(b, states, &|s: &State| $em::JointTrig::new(&s.q)));
        g.bench_function("folded", |b| run(b, states, &|s: &State| $fo::JointTrig::new(&s.q)));
        g.finish();
        let te: Vec<$em::JointTrig> = states.iter().map(|s| $em::JointTrig::new(&s.q)).collect();
        let tf: Vec<$fo::JointTrig> = states.iter().map(|s| $fo::JointTrig::new(&s.q)).collect();
        let (te, tf, st) = (&te, &tf, states);
        twin!(c, r, "point_kinematics_with_trig",
            |k: usize| $em::point_kinematics_with_trig(&te[k], &st[k].qd, &st[k].qdd, &prep_e),
            |k: usize| $fo::point_kinematics_with_trig(&tf[k], &st[k].qd, &st[k].qdd, &prep_f));
        twin!(c, r, "end_jacobian_with_trig",
            |k: usize| $em::end_jacobian_with_trig(&te[k], &prep_e),
            |k: usize| $fo::end_jacobian_with_trig(&tf[k], &prep_f));
        twin!(c, r, "mass_matrix_with_trig",
            |k: usize| $em::mass_matrix_with_trig(&te[k], &prep_e),
            |k: usize| $fo::mass_matrix_with_trig(&tf[k], &prep_f));
        twin!(c, r, "gravity_torque_with_trig",
            |k: usize| $em::gravity_torque_with_trig(&te[k], &prep_e),
            |k: usize| $fo::gravity_torque_with_trig(&tf[k], &prep_f));
        twin!(c, r, "rigid_body_torque_with_trig",
            |k: usize| $em::rigid_body_torque_with_trig(&te[k], &st[k].qd, &st[k].qdd, &prep_e),
            |k: usize| $fo::rigid_body_torque_with_trig(&tf[k], &st[k].qd, &st[k].qdd, &prep_f));
        twin!(c, r, "inverse_dynamics_with_trig",
            |k: usize| $em::inverse_dynamics_with_trig(&te[k], &st[k].qd, &st[k].qdd, &st[k].forces, &st[k].lambda, &prep_e),
            |k: usize| $fo::inverse_dynamics_with_trig(&tf[k], &st[k].qd, &st[k].qdd, &st[k].forces, &st[k].lambda, &prep_f));
        twin!(c, r, "dynamics_terms_with_trig",
            |k: usize| $em::dynamics_terms_with_trig(&te[k], &st[k].qd, &prep_e),
            |k: usize| $fo::dynamics_terms_with_trig(&tf[k], &st[k].qd, &prep_f));
        twin!(c, r, "mass_matrix_and_bias_with_trig",
            |k: usize| $em::mass_matrix_and_bias_with_trig(&te[k], &st[k].qd, &st[k].forces, &st[k].lambda, &prep_e),
            |k: usize| $fo::mass_matrix_and_bias_with_trig(&tf[k], &st[k].qd, &st[k].forces, &st[k].lambda, &prep_f));
        twin!(c, r, "mass_matrix_and_rigid_bias_with_trig",
            |k: usize| $em::mass_matrix_and_rigid_bias_with_trig(&te[k], &st[k].qd, &prep_e),
            |k: usize| $fo::mass_matrix_and_rigid_bias_with_trig(&tf[k], &st[k].qd, &prep_f));
        twin!(c, r, "rigid_body_forward_dynamics_with_trig",
            |k: usize| $em::rigid_body_forward_dynamics_with_trig(&te[k], &st[k].qd, &st[k].tau, &prep_e).ok(),
            |k: usize| $fo::rigid_body_forward_dynamics_with_trig(&tf[k], &st[k].qd, &st[k].tau, &prep_f).ok());
        // Where the emitted forward dynamics spends its time: M and the bias in one pass.
        let mut g = c.benchmark_group(format!("{r}/mass_matrix_and_bias"));
        g.bench_function("emitted", |b| {
            run(b, states, &|s: &State| $em::mass_matrix_and_bias(&s.q, &s.qd, &s.forces, &s.lambda, &pe))
        });
        g.bench_function("folded", |b| {
            run(b, states, &|s: &State| $fo::mass_matrix_and_bias(&s.q, &s.qd, &s.forces, &s.lambda, &pf))
        });
        g.finish();
    }};
}

/// Costs shared by many functions: seven `sin_cos`, seven `tanh` (smooth Coulomb
/// friction), and the 7 × 7 solve.
fn baselines(c: &mut Criterion, states: &[State]) {
    let mut g = c.benchmark_group("baseline/sin_cos_x7");
    g.bench_function("libm", |b| {
        run(b, states, &|s: &State| {
            let mut acc = [0.0; 2 * N];
            for i in 0..N {
                let (x, y) = s.q[i].sin_cos();
                acc[2 * i] = x;
                acc[2 * i + 1] = y;
            }
            acc
        })
    });
    g.finish();
    let mut g = c.benchmark_group("baseline/tanh_x7");
    g.bench_function("libm", |b| run(b, states, &|s: &State| s.qd.map(|x| (x * 100.0).tanh())));
    g.finish();
    let p = upper_limb_serial::Params::large();
    let ms: Vec<SMatrix<f64, N, N>> = states.iter().map(|s| upper_limb_serial::mass_matrix(&s.q, &p)).collect();
    let mut g = c.benchmark_group("baseline/cholesky_solve_7x7");
    let mut k = 0usize;
    g.bench_function("nalgebra", |b| {
        b.iter(|| {
            let (m, s) = black_box((&ms[k], &states[k]));
            k = (k + 1) & (STATES - 1);
            nalgebra::linalg::Cholesky::new(*m).map(|ch| ch.solve(&s.tau))
        })
    });
    g.bench_function("fixed_size", |b| {
        b.iter(|| {
            let (m, s) = black_box((&ms[k], &states[k]));
            k = (k + 1) & (STATES - 1);
            numeric::cholesky_solve(m, &s.tau)
        })
    });
    // What the emitted forward dynamics uses: LDLᵀ unrolled for this layout's M.
    g.bench_function("emitted_unrolled", |b| {
        b.iter(|| {
            let (m, s) = black_box((&ms[k], &states[k]));
            k = (k + 1) & (STATES - 1);
            upper_limb_serial::solve_mass_matrix(m, &s.tau)
        })
    });
    g.finish();
}

/// Where criterion writes its results (as criterion 0.5 decides it, made explicit).
fn criterion_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("CRITERION_HOME") {
        return PathBuf::from(d);
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target"));
    target.join("criterion")
}

/// Medians [ns] of this run's benchmarks: `(group, function) → ns`.
fn medians(dir: &Path, since: SystemTime) -> Vec<(String, String, f64)> {
    let mut out = Vec::new();
    let Ok(groups) = std::fs::read_dir(dir) else { return out };
    for g in groups.flatten() {
        let Ok(functions) = std::fs::read_dir(g.path()) else { continue };
        for f in functions.flatten() {
            let new = f.path().join("new");
            let (Ok(meta), Ok(est)) = (
                std::fs::read_to_string(new.join("benchmark.json")),
                std::fs::read_to_string(new.join("estimates.json")),
            ) else {
                continue;
            };
            let fresh =
                std::fs::metadata(new.join("estimates.json")).and_then(|m| m.modified()).is_ok_and(|t| t >= since);
            let (Ok(meta), Ok(est)) =
                (serde_json::from_str::<serde_json::Value>(&meta), serde_json::from_str::<serde_json::Value>(&est))
            else {
                continue;
            };
            let (Some(group), Some(function), Some(median)) =
                (meta["group_id"].as_str(), meta["function_id"].as_str(), est["median"]["point_estimate"].as_f64())
            else {
                continue;
            };
            if fresh {
                out.push((group.to_string(), function.to_string(), median));
            }
        }
    }
    out.sort_by(|a, b| (&a.0, &a.1).cmp(&(&b.0, &b.1)));
    out
}

fn summary(dir: &Path, since: SystemTime) {
    let m = medians(dir, since);
    if m.is_empty() {
        return;
    }
    let get = |g: &str, f: &str| m.iter().find(|x| x.0 == g && x.1 == f).map(|x| x.2);
    let mut groups: Vec<&str> = m.iter().map(|x| x.0.as_str()).collect();
    groups.dedup();
    let ns = |x: Option<f64>| x.map_or("—".to_string(), |v| format!("{v:.1}"));
    let ratio = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) => format!("{:.2}×", a / b),
        _ => "—".to_string(),
    };
    println!("\nRuntime medians [ns per call] (criterion median of this run; ratio = numeric / emitted)\n");
    println!(
        "| {:<46} | {:>9} | {:>9} | {:>9} | {:>17} | {:>16} |",
        "function", "emitted", "folded", "numeric", "numeric / emitted", "numeric / folded"
    );
    println!("|{:-<48}|{:->11}|{:->11}|{:->11}|{:->19}|{:->18}|", "", ":", ":", ":", ":", ":");
    for g in groups.iter().filter(|g| !g.starts_with("baseline/")) {
        let (e, f, n) = (get(g, "emitted"), get(g, "folded"), get(g, "numeric"));
        println!(
            "| {:<46} | {:>9} | {:>9} | {:>9} | {:>17} | {:>16} |",
            format!("`{g}`"),
            ns(e),
            ns(f),
            ns(n),
            ratio(n, e),
            ratio(n, f)
        );
    }
    for g in groups.iter().filter(|g| g.starts_with("baseline/")) {
        for (grp, func, v) in m.iter().filter(|x| x.0 == *g) {
            println!("{grp}/{func}: {v:.1} ns");
        }
    }
    println!("\n(results under {})", dir.display());
}

fn main() {
    let since = SystemTime::now();
    let dir = criterion_dir();
    let states = states();

    let serial_layout = layout("upper_limb_serial.yaml");
    let serial = Serial::new(chain(&serial_layout, &upper_limb_serial::POINT_NAMES));
    let absolute_layout = layout("upper_limb.yaml");
    assert_eq!(absolute_layout.contacts.len(), C);
    let absolute = Absolute::new(chain(&absolute_layout, &upper_limb::POINT_NAMES));

    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_millis(1500))
        .sample_size(50)
        .nresamples(10_000)
        .without_plots()
        .output_directory(&dir)
        .configure_from_args();

    robot!(&mut c, "upper_limb_serial", upper_limb_serial, folded_serial, serial, &states);
    robot!(&mut c, "upper_limb", upper_limb, folded_absolute, absolute, &states);
    baselines(&mut c, &states);

    c.final_summary();
    // As criterion decides it: `cargo bench` passes `--bench`; `cargo test --benches` does not.
    let args: Vec<String> = std::env::args().collect();
    let benchmarking = args.iter().any(|a| a == "--bench")
        && !args.iter().any(|a| a == "--test" || a == "--list" || a.starts_with("--profile-time"));
    if benchmarking {
        summary(&dir, since);
    }
}
