//! End-to-end identification against the independent reference.
//!
//! A "true" robot differs from the layout's preset by up to ±30 % per body
//! (mass, each centre-of-mass component, the inertia about the centre) and
//! per friction coefficient. Its joint torques along a random finite Fourier
//! trajectory (60 s at 1 kHz) come from the reference's Newton–Euler pass on
//! standard parameters plus the reference's friction (`standard_torque`),
//! which share no code with the symbolic path. The log then gets what a real
//! one has: 1 % Gaussian noise on each joint torque (of its RMS) and joint
//! angles quantized to a 16-bit encoder; velocities and accelerations are
//! left for the identification to estimate. Checked:
//! - every identified base parameter is within 3 standard deviations of the
//!   true one (`β = K π_true`, `K` the base parameters' combinations);
//! - on a second trajectory, the torque the identified parameters predict is
//!   within 2 % relative RMS of the (noisy) measurement;
//! - the consistent standard set has positive masses and positive-definite
//!   pseudo-inertias, and gives the same torques as the identified β;
//! - with the robot known (`--only patient`), a patient whose segments are
//!   off by 30 % is identified and the robot is not touched;
//! - the same along `modelgen excite`'s optimized trajectory instead of a
//!   random one;
//! - `identified.yaml` written, read back and applied gives a model whose
//!   torques (modelgen's interpreter) are within 2 % of the true robot's.

use modelgen::identified::Only;
use modelgen::identify::{self, data, Filtering, Identification};
use modelgen::layout::InertiaSource;
use modelgen::{Layout, Model, Side};
use modelgen_tests::adapter::{self, State};
use modelgen_tests::reference::standard::{standard_rnea, StandardInertia};
use modelgen_tests::reference::Chain;
use modelgen_tests::standard_torque::{column_reference, standard_reference, Column};
use nalgebra::{DVector, Matrix3, Matrix4, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const RATE: f64 = 1000.0;
const ENCODER_COUNTS: f64 = 65536.0;
const NOISE: f64 = 0.01;

/// `q_i(t) = q0_i + Σ_k a_ik/(kω) sin(kωt) − b_ik/(kω) cos(kωt)`.
struct Fourier {
    q0: Vec<f64>,
    a: Vec<Vec<f64>>,
    b: Vec<Vec<f64>>,
    omega: f64,
}

impl Fourier {
    fn random(rng: &mut impl Rng, dof: usize, harmonics: usize, period: f64) -> Fourier {
        let mut coefficients =
            || (0..dof).map(|_| (0..harmonics).map(|_| rng.gen_range(-0.3..0.3)).collect()).collect();
        let (a, b) = (coefficients(), coefficients());
        let q0 = (0..dof).map(|_| rng.gen_range(-0.3..0.3)).collect();
        Fourier { q0, a, b, omega: 2.0 * std::f64::consts::PI / period }
    }

    fn at(&self, t: f64) -> State {
        let n = self.q0.len();
        let (mut q, mut qd, mut qdd) = (DVector::from_column_slice(&self.q0), DVector::zeros(n), DVector::zeros(n));
        for i in 0..n {
            for (k, (a, b)) in self.a[i].iter().zip(&self.b[i]).enumerate() {
                let w = (k + 1) as f64 * self.omega;
                let (s, c) = (w * t).sin_cos();
                q[i] += a / w * s - b / w * c;
                qd[i] += a * c + b * s;
                qdd[i] += -a * w * s + b * w * c;
            }
        }
        State { q, qd, qdd }
    }
}

/// The "true" robot: a chain, its standard parameters per body and the
/// friction columns with their values.
struct Truth {
    chain: Chain,
    bodies: Vec<StandardInertia>,
    friction: Vec<(Column, f64)>,
    pi: Vec<f64>,
}

/// `ten` (m, m c, I_o) scaled: m × f_m, each c component × its factor, I_c × f_I.
fn perturb(ten: &[f64], rng: &mut impl Rng, spread: f64) -> [f64; 10] {
    let s = StandardInertia::from_ten(ten);
    if s.mass <= 0.0 {
        return s.ten();
    }
    let c = s.first_moment / s.mass;
    let about_com = s.inertia - s.mass * (Matrix3::identity() * c.norm_squared() - c * c.transpose());
    let mut f = || 1.0 + rng.gen_range(-spread..spread);
    let mass = s.mass * f();
    let c = Vector3::new(c.x * f(), c.y * f(), c.z * f());
    StandardInertia::from_com(mass, &c, &(about_com * f()), &Vector3::zeros()).ten()
}

impl Truth {
    fn new(layout: &Layout, params: &[f64], rng: &mut impl Rng, bodies_only: Option<&dyn Fn(usize) -> bool>) -> Truth {
        let chain = adapter::chain_from_layout(layout, params);
        let (columns, mut pi) = standard_reference(layout, params, &chain);
        let mut bodies = vec![StandardInertia::zero(); chain.body_count()];
        let mut friction = Vec::new();
        let mut k = 0;
        while k < columns.len() {
            match columns[k] {
                Column::Body { body, component: 0 } => {
                    let changed = bodies_only.is_none_or(|f| f(body));
                    let ten =
                        if changed { perturb(&pi[k..k + 10], rng, 0.3) } else { std::array::from_fn(|a| pi[k + a]) };
                    pi[k..k + 10].copy_from_slice(&ten);
                    bodies[body] = StandardInertia::from_ten(&ten);
                    k += 10;
                }
                column => {
                    if bodies_only.is_none() {
                        pi[k] *= 1.0 + rng.gen_range(-0.3..0.3);
                    }
                    friction.push((column, pi[k]));
                    k += 1;
                }
            }
        }
        Truth { chain, bodies, friction, pi }
    }

    fn torque(&self, layout: &Layout, params: &[f64], s: &State) -> DVector<f64> {
        let mut tau = standard_rnea(&self.chain, &self.bodies, &s.q, &s.qd, &s.qdd);
        for &(column, value) in &self.friction {
            tau += column_reference(layout, params, &self.chain, column, s) * value;
        }
        tau
    }
}

/// A logged run of `seconds` along `trajectory`: CSV bytes with noisy torques and quantized angles.
fn log(
    layout: &Layout,
    params: &[f64],
    truth: &Truth,
    trajectory: &dyn Fn(f64) -> State,
    seconds: f64,
    rng: &mut impl Rng,
) -> Vec<u8> {
    let n = (seconds * RATE) as usize;
    let dof = layout.dof();
    let states: Vec<State> = (0..n).map(|k| trajectory(k as f64 / RATE)).collect();
    let torques: Vec<DVector<f64>> = states.iter().map(|s| truth.torque(layout, params, s)).collect();
    let rms: Vec<f64> =
        (0..dof).map(|c| (torques.iter().map(|t| t[c] * t[c]).sum::<f64>() / n as f64).sqrt()).collect();
    let quantum = 2.0 * std::f64::consts::PI / ENCODER_COUNTS;
    let mut text = String::from("t");
    for c in &layout.coordinates {
        text += &format!(",q_{}", c.name);
    }
    for c in &layout.coordinates {
        text += &format!(",tau_{}", c.name);
    }
    text.push('\n');
    for (k, (s, tau)) in states.iter().zip(&torques).enumerate() {
        text += &format!("{}", k as f64 / RATE);
        for c in 0..dof {
            text += &format!(",{}", (s.q[c] / quantum).round() * quantum);
        }
        for c in 0..dof {
            // Box–Muller: a standard normal from two uniforms.
            let (u1, u2): (f64, f64) = (rng.gen_range(1e-12..1.0), rng.gen());
            let normal = (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos();
            text += &format!(",{}", tau[c] + NOISE * rms[c] * normal);
        }
        text.push('\n');
    }
    text.into_bytes()
}

fn names(layout: &Layout) -> Vec<String> {
    layout.coordinates.iter().map(|c| c.name.clone()).collect()
}

struct Run {
    layout: Layout,
    model: Model,
    params: Vec<f64>,
    truth: Truth,
    result: Identification,
    validation_rms: f64,
    identified_rms: f64,
}

/// The identified file written, read back and applied to the layout: the
/// new model's inverse dynamics (modelgen's interpreter) against the true
/// robot's (the reference) along `trajectory`, noise-free, as relative RMS.
fn through_identified_file(
    layout: &Layout,
    result: &Identification,
    truth: &Truth,
    trajectory: &dyn Fn(f64) -> State,
) -> f64 {
    let text = result.identified.to_yaml();
    let file = modelgen::identified::Identified::from_yaml(&text, "identified.yaml").unwrap();
    assert_eq!(file, result.identified, "the file reads back as written");
    let fitted = layout.with_identified(&file, "identified.yaml").unwrap();
    let model = Model::new(&fitted);
    let params = fitted.parameter_values(fitted.default_size);
    let truth_params = layout.parameter_values(layout.sizes.len() - 1);
    let d = &model.dynamics;
    let (mut error, mut size) = (0.0, 0.0);
    for k in 0..400 {
        let s = trajectory(k as f64 * 0.05);
        let (q, qd, qdd) = (s.q.as_slice().to_vec(), s.qd.as_slice().to_vec(), s.qdd.as_slice().to_vec());
        let env = modelgen::expr::Env { params: &params, q: &q, qd: &qd, qdd: &qdd, ext: &[] };
        let parts: Vec<Vec<f64>> =
            [&d.inertial, &d.coriolis, &d.gravity, &d.friction].iter().map(|v| model.pool.eval(v, &env)).collect();
        let want = truth.torque(layout, &truth_params, &s);
        for c in 0..layout.dof() {
            let got: f64 = parts.iter().map(|p| p[c]).sum();
            error += (got - want[c]).powi(2);
            size += want[c].powi(2);
        }
    }
    (error / size).sqrt()
}

/// Identifies `file` (`only`) from a log along a random Fourier trajectory,
/// or along `modelgen excite`'s optimized one when `excite`.
fn run(file: &str, only: Only, seed: u64, excite: bool) -> Run {
    // A shipped layout, or one of the tests' own (`tests/layouts/…`).
    let layout = match file.strip_prefix("tests/") {
        Some(own) => {
            let path = format!("{}/{own}", env!("CARGO_MANIFEST_DIR"));
            Layout::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
        }
        None => adapter::load_layout(file, Side::Right),
    };
    let size = layout.sizes.len() - 1;
    let params = layout.parameter_values(size);
    let model = Model::new(&layout);
    // MODELGEN_IDENTIFY_SEED replaces every test's seed, to try others.
    let seed = std::env::var("MODELGEN_IDENTIFY_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(seed);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let patient_bodies: Vec<usize> = {
        // The moving body each patient segment rides on (up through fixed joints).
        let mut root: Vec<usize> = (0..layout.bodies()).collect();
        for (j, joint) in layout.joints.iter().enumerate() {
            if joint.kind == modelgen::layout::JointKind::Fixed {
                root[j + 1] = root[joint.parent];
            }
        }
        layout.inertias.iter().filter(|i| i.source == InertiaSource::Body).map(|i| root[i.body]).collect()
    };
    let carries = |b: usize| patient_bodies.contains(&b);
    let truth =
        Truth::new(&layout, &params, &mut rng, (only == Only::Patient).then_some(&carries as &dyn Fn(usize) -> bool));
    let dof = layout.dof();
    let random = Fourier::random(&mut rng, dof, 5, 10.0);
    let other = Fourier::random(&mut rng, dof, 4, 7.0);
    let optimized = excite.then(|| {
        let options = modelgen::excite::Options { size, ..Default::default() };
        modelgen::excite::excite(&model, &options).unwrap().trajectory
    });
    let excitation = |t: f64| match &optimized {
        Some(f) => {
            let (q, qd, qdd) = f.eval(t);
            State { q: DVector::from_vec(q), qd: DVector::from_vec(qd), qdd: DVector::from_vec(qdd) }
        }
        None => random.at(t),
    };
    let other = |t: f64| other.at(t);
    let measured = log(&layout, &params, &truth, &excitation, 60.0, &mut rng);
    let validation = log(&layout, &params, &truth, &other, 20.0, &mut rng);
    if let Some(dir) = std::env::var_os("MODELGEN_IDENTIFY_DUMP") {
        // The logs for the docs and the timing in BENCHMARKS.md.
        let dir = std::path::Path::new(&dir).join(format!("{}_{}", layout.name, only.as_str()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("excitation.csv"), &measured).unwrap();
        std::fs::write(dir.join("validation.csv"), &validation).unwrap();
    }
    let data = data::parse(&measured, "excitation.csv", &names(&layout), 3).unwrap();
    let options = identify::Options { size, only, filtering: Filtering::default() };
    let result = identify::identify(&model, &data, &options).unwrap_or_else(|e| panic!("{file}: {e}"));
    let regressor = model.regressor.as_ref().unwrap();
    let data = data::parse(&validation, "validation.csv", &names(&layout), 3).unwrap();
    let states = identify::prepare(&data, &options.filtering, dof, 0).unwrap();
    let predicted = identify::compare(&model, regressor, &params, &states, &result.beta);
    let identified_rms = through_identified_file(&layout, &result, &truth, &other);
    Run { validation_rms: predicted.overall_relative_rms(), identified_rms, layout, model, params, truth, result }
}

fn check_within_three_sigma(r: &Run) {
    let regressor = r.model.regressor.as_ref().unwrap();
    let k = identify::standard::base_matrix(&r.model, regressor, &r.params);
    let mut worst = (0.0, String::new());
    for e in &r.result.estimates {
        let truth: f64 = k[e.index].iter().zip(&r.truth.pi).map(|(a, b)| a * b).sum();
        let z = (e.value - truth).abs() / e.std_dev;
        if z > worst.0 {
            worst = (z, format!("{}: identified {} ± {}, true {}", e.name, e.value, e.std_dev, truth));
        }
    }
    eprintln!(
        "{}: worst base parameter {:.2} σ ({}), validation {:.3} %, through identified.yaml {:.3} %",
        r.layout.name,
        worst.0,
        worst.1,
        100.0 * r.validation_rms,
        100.0 * r.identified_rms
    );
    assert!(worst.0 <= 3.0, "{}: {:.2} standard deviations off: {}", r.layout.name, worst.0, worst.1);
}

/// Positive mass and pseudo-inertia of each identified body.
fn check_consistent(r: &Run) {
    for b in &r.result.identified.bodies {
        assert!(b.mass > 0.0, "{}: mass {}", b.joint, b.mass);
        let c = Vector3::from(b.com);
        let i = b.inertia;
        let ic = Matrix3::new(i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2]);
        // Σ about the origin = ½ tr(I_o) 1 − I_o; J = [[Σ, h], [hᵀ, m]].
        let io = ic + b.mass * (Matrix3::identity() * c.norm_squared() - c * c.transpose());
        let sigma = Matrix3::identity() * (0.5 * io.trace()) - io;
        let h = c * b.mass;
        let mut j = Matrix4::zeros();
        j.fixed_view_mut::<3, 3>(0, 0).copy_from(&sigma);
        j.fixed_view_mut::<3, 1>(0, 3).copy_from(&h);
        j.fixed_view_mut::<1, 3>(3, 0).copy_from(&h.transpose());
        j[(3, 3)] = b.mass;
        let min = j.symmetric_eigenvalues().min();
        assert!(min > 0.0, "{}: pseudo-inertia eigenvalue {min}", b.joint);
    }
    let c = &r.result.consistent;
    eprintln!(
        "consistent set: distance {:.3}, largest change {:.3} σ, {} iterations",
        c.distance, c.max_deviation, c.iterations
    );
    // The truth is consistent and about √p from the fit: the nearest consistent set is no farther.
    assert!(c.converged, "the consistent set's splitting did not converge");
    let p = r.result.estimates.len() as f64;
    assert!(c.distance <= p.sqrt() + 3.0, "consistent set {} from the fit ({} parameters)", c.distance, p);
}

#[test]
fn identifies_the_serial_upper_limb_from_a_noisy_quantized_log() {
    let r = run("upper_limb_serial.yaml", Only::All, 7, false);
    check_within_three_sigma(&r);
    assert!(r.validation_rms < 0.02, "validation relative RMS {}", r.validation_rms);
    assert!(r.identified_rms < 0.02, "through identified.yaml: relative RMS {}", r.identified_rms);
    check_consistent(&r);
}

#[test]
fn identifies_the_absolute_upper_limb_from_a_noisy_quantized_log() {
    let r = run("upper_limb.yaml", Only::All, 11, false);
    check_within_three_sigma(&r);
    assert!(r.validation_rms < 0.02, "validation relative RMS {}", r.validation_rms);
    assert!(r.identified_rms < 0.02, "through identified.yaml: relative RMS {}", r.identified_rms);
    check_consistent(&r);
}

#[test]
fn identifies_a_new_patient_with_the_robot_known() {
    let r = run("upper_limb_serial.yaml", Only::Patient, 3, false);
    check_within_three_sigma(&r);
    assert!(r.validation_rms < 0.02, "validation relative RMS {}", r.validation_rms);
    assert!(r.identified_rms < 0.02, "through identified.yaml: relative RMS {}", r.identified_rms);
    assert!(r.result.identified.joint_friction.is_empty() && r.result.identified.skin_friction.is_empty());
    assert!(!r.result.identified.bodies.is_empty());
    check_consistent(&r);
}

#[test]
fn identifies_the_absolute_upper_limb_along_the_excite_trajectory() {
    // The workflow of docs/identification.md: `modelgen excite`'s trajectory
    // (six periods of its 10 s one), run on the "true" robot, identified.
    let r = run("upper_limb.yaml", Only::All, 5, true);
    check_within_three_sigma(&r);
    assert!(r.validation_rms < 0.02, "validation relative RMS {}", r.validation_rms);
    assert!(r.identified_rms < 0.02, "through identified.yaml: relative RMS {}", r.identified_rms);
    check_consistent(&r);
}

#[test]
fn identifies_a_geared_arm_with_its_motors() {
    // tests/layouts/geared.yaml: rotor inertias, gear ratios and motor-side
    // friction (viscous and Coulomb, smooth and exact) on four joints, a
    // prismatic ball screw among them. The true motors differ from the preset
    // like the friction does; the reference adds them from their definition
    // (`standard_torque`), and identified.yaml carries them back (`motors:`).
    let r = run("tests/layouts/geared.yaml", Only::All, 13, false);
    check_within_three_sigma(&r);
    assert!(r.validation_rms < 0.02, "validation relative RMS {}", r.validation_rms);
    assert!(r.identified_rms < 0.02, "through identified.yaml: relative RMS {}", r.identified_rms);
    assert!(!r.result.identified.motors.is_empty(), "the identified file has the motors");
    check_consistent(&r);
}
