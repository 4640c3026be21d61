//! Simulating an exercise on a model: kinematic replay, computed-torque
//! tracking, or impedance (assist-as-needed) control with a patient force.
//!
//! The model is evaluated through compiled [`Tape`]s, so any layout can be
//! simulated without compiling emitted code. Conventions:
//! - **kinematic**: the arm follows the exercise exactly; torques are the
//!   inverse dynamics `τ = M q̈ + C q̇ + g + τ_f − JᵀΓ` along it, Γ the
//!   exercise's patient force (zero without one).
//! - **computed-torque**: `τ = M̂ (q̈_d + K_d ė + K_p e) + b̂(q, q̇)` with the
//!   controller's model (hat) at the chosen size, `e = q_d − q`,
//!   `K_p = ω²`, `K_d = 2ω` (critically damped, ω = 20 rad/s); the plant may
//!   differ (another size, or all masses and inertias scaled). The exercise's
//!   patient force is *not* applied: the controller's bias assumes Γ = 0, so a
//!   force on the plant would be a disturbance it does not know about. Ask for
//!   that explicitly with [`Options::disturbance`] (the CLI's `--disturbance`).
//! - **impedance**: `τ = ĝ(q) + K (q_d − q) + D (q̇_d − q̇)`, with per-joint
//!   `K_i = ω² M_ii`, `D_i = 2ω M_ii` at the start pose, ω = [`IMPEDANCE_OMEGA`]:
//!   a soft spring that assists as needed while the patient's force acts at its
//!   point on the plant.
//!
//! - **passive joints** ([`Options::passive`], the CLI's `--passive`, with
//!   computed torque or impedance): their motors are off (τ_i = 0), so only
//!   the patient force, friction, gravity and the coupling with the other
//!   joints move them, and the patient force is applied. With computed
//!   torque the controller solves the combined dynamics (the paper's problem
//!   3) on its model: the driven joints take `q̈_d + K_d ė + K_p e`, the
//!   passive ones `τ = 0`, `M_PP q̈_P = −b_P − M_PD q̈_D`, and the driven
//!   joints' torques are `τ_D = M_D· q̈ + b_D`.
//!
//! The plant is integrated at the exercise's control rate, torques held over
//! each step, by RK4 ([`Integrator::Rk4`], the default) or by the linearly
//! implicit trapezoidal step of `implicit` ([`Integrator::Implicit`], with
//! the forward-dynamics derivatives: stable however sharp the smooth Coulomb
//! law). For the dynamic modes the energy bookkeeping
//! `ΔE = W_robot + W_patient − W_friction` (with `E = T + V`) is reported,
//! the powers integrated by Simpson's rule over the RK4 stages or by the
//! trapezoidal rule over an implicit step.

use super::exercise::Exercise;
pub use super::sample::Sample;
use crate::expr::{Env, Tape};
use crate::layout::{Layout, Limits, ParamExpr};
use crate::model::Model;
use nalgebra::{DMatrix, DVector};

/// Natural frequency \[rad/s\] of the impedance controller's joint springs.
pub const IMPEDANCE_OMEGA: f64 = 6.0;

/// How the arm is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Replay the exercise exactly.
    Kinematic,
    /// Computed-torque tracking.
    ComputedTorque,
    /// Impedance (assist-as-needed) control with the patient's force.
    Impedance,
}

/// How the plant's state is advanced over one control period.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Integrator {
    /// Classical Runge–Kutta, four forward-dynamics evaluations per step:
    /// stable only while `dt` times the stiffest friction slope stays small.
    #[default]
    Rk4,
    /// The linearly implicit trapezoidal (Rosenbrock, γ = ½) step of
    /// `sim::implicit`: one forward dynamics with its derivatives per step,
    /// A-stable, second order.
    Implicit,
}

/// Options of one simulation.
#[derive(Debug, Clone)]
pub struct Options {
    /// How the arm is driven.
    pub mode: Mode,
    /// Size preset of the controller's model (and of the plant unless `plant_size`).
    pub size: usize,
    /// Size preset of the plant, if different (a model-mismatch study).
    pub plant_size: Option<usize>,
    /// Factor on every mass and inertia of the plant (1.0: none).
    pub plant_mass_scale: f64,
    /// Computed-torque mode only: apply the exercise's patient force to the
    /// plant as a disturbance the controller does not model (default off:
    /// computed torque then runs without it). An error in the other modes,
    /// which apply it anyway, and for an exercise without a patient force.
    pub disturbance: bool,
    /// Per coordinate: a passive joint, its motor off (empty: none; see the
    /// module docs). Not for kinematic mode.
    pub passive: Vec<bool>,
    /// How the plant is integrated.
    pub integrator: Integrator,
}

/// Per-joint results of a run.
#[derive(Debug, Clone, Default)]
pub struct Summary {
    /// max |τ_i| \[N·m or N\].
    pub peak_torque: Vec<f64>,
    /// max |τ_i q̇_i| \[W\].
    pub peak_power: Vec<f64>,
    /// RMS of q_d − q.
    pub rms_tracking_error: Vec<f64>,
    /// `[W_robot, W_patient, W_friction, ΔE]` \[J\] for the dynamic modes.
    pub energy: Option<[f64; 4]>,
}

/// A finished run.
#[derive(Debug, Clone)]
pub struct Run {
    /// The samples.
    pub samples: Vec<Sample>,
    /// The summary.
    pub summary: Summary,
}

/// A model's compiled tapes and its parameter values.
struct Evaluator {
    params: Vec<f64>,
    points: Tape,
    breakdown: Tape,
    mass_bias: Tape,
    energy: Tape,
    /// g(q), for the impedance controller.
    gravity: Tape,
    /// τ_f then Σ JᵀΓ, for the power bookkeeping inside each RK4 stage.
    power: Tape,
    /// The grasp quantities ([`super::grip::GraspSample::roots`]), for a layout with `grasp:`.
    grasp: Option<Tape>,
    /// `∂τ/∂q` then `∂τ/∂q̇` of eq. (18), row-major, for the implicit step
    /// (compiled on first use).
    derivatives: Option<Tape>,
    derivative_roots: Vec<crate::expr::ExprId>,
    dof: usize,
    ext_len: usize,
}

impl Evaluator {
    fn new(model: &Model, params: Vec<f64>) -> Evaluator {
        let d = &model.dynamics;
        let pts: Vec<_> =
            model.points.iter().flat_map(|p| p.position.into_iter().chain(p.velocity).chain(p.acceleration)).collect();
        let br: Vec<_> = [&d.inertial, &d.coriolis, &d.gravity, &d.friction, &d.external, &d.total]
            .iter()
            .flat_map(|v| v.iter().copied())
            .collect();
        let mb: Vec<_> = d.mass_matrix.iter().flatten().copied().chain(d.bias.iter().copied()).collect();
        Evaluator {
            params,
            points: Tape::new(&model.pool, &pts),
            breakdown: Tape::new(&model.pool, &br),
            mass_bias: Tape::new(&model.pool, &mb),
            energy: Tape::new(&model.pool, &[d.kinetic_energy, d.potential_energy]),
            gravity: Tape::new(&model.pool, &d.gravity),
            power: Tape::new(&model.pool, &[d.friction.as_slice(), d.external.as_slice()].concat()),
            grasp: model.grasp.as_ref().map(|g| Tape::new(&model.pool, &super::grip::GraspSample::roots(g))),
            derivatives: None,
            derivative_roots: model.derivatives.as_ref().map_or_else(Vec::new, |d| {
                d.total_dq.iter().flatten().chain(d.total_dqd.iter().flatten()).copied().collect()
            }),
            dof: model.layout.dof(),
            ext_len: d.externals.len(),
        }
    }

    /// (M, bias) at a state.
    fn mass_bias(&mut self, q: &[f64], qd: &[f64], ext: &[f64]) -> (DMatrix<f64>, DVector<f64>) {
        let n = self.dof;
        let env = Env { params: &self.params, q, qd, qdd: &[], ext };
        let v = self.mass_bias.eval(&env);
        (DMatrix::from_row_slice(n, n, &v[..n * n]), DVector::from_column_slice(&v[n * n..]))
    }

    /// q̈ of the plant under τ; an error if M, the bias or τ is not finite
    /// (named as such, not as an indefinite M) or M is not positive definite.
    fn forward(&mut self, q: &[f64], qd: &[f64], tau: &DVector<f64>, ext: &[f64]) -> Result<DVector<f64>, String> {
        self.forward_factored(q, qd, tau, ext).map(|(qdd, _)| qdd)
    }

    /// [`Evaluator::forward`] and the Cholesky factor of M it solved with.
    fn forward_factored(
        &mut self,
        q: &[f64],
        qd: &[f64],
        tau: &DVector<f64>,
        ext: &[f64],
    ) -> Result<(DVector<f64>, nalgebra::Cholesky<f64, nalgebra::Dyn>), String> {
        let (m, bias) = self.mass_bias(q, qd, ext);
        for (what, values) in
            [("mass matrix", m.as_slice()), ("bias torque", bias.as_slice()), ("torque", tau.as_slice())]
        {
            if let Some(v) = values.iter().find(|v| !v.is_finite()) {
                return Err(format!(
                    "the plant's {what} has the value {v} at q = {q:?}, q̇ = {qd:?}\n  hint: the state or a parameter overflowed: check the exercise's targets and rates and the layout's parameter values"
                ));
            }
        }
        let chol =
            m.cholesky().ok_or_else(|| format!("the plant's mass matrix is not positive definite at q = {q:?}"))?;
        Ok((chol.solve(&(tau - bias)), chol))
    }

    /// q̈ and its derivatives `∂q̈/∂q = −M⁻¹ ∂τ/∂q`, `∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇`
    /// (at that q̈) for the implicit step.
    fn linearize(
        &mut self,
        pool: &crate::expr::Pool,
        q: &[f64],
        qd: &[f64],
        tau: &DVector<f64>,
        ext: &[f64],
    ) -> Result<super::implicit::Linearization, String> {
        let n = self.dof;
        let (qdd, chol) = self.forward_factored(q, qd, tau, ext)?;
        let roots = &self.derivative_roots;
        let tape = self.derivatives.get_or_insert_with(|| Tape::new(pool, roots));
        let v = tape.eval(&Env { params: &self.params, q, qd, qdd: qdd.as_slice(), ext });
        let (dq, dqd) = (DMatrix::from_row_slice(n, n, &v[..n * n]), DMatrix::from_row_slice(n, n, &v[n * n..]));
        Ok((qdd, -chol.solve(&dq), -chol.solve(&dqd)))
    }
}

/// Whether a run in `mode` applies the exercise's patient force (to the plant,
/// or in kinematic mode to the replayed torques); a run with passive joints
/// always does (the patient moves them).
pub fn patient_force_applied(mode: Mode, disturbance: bool) -> bool {
    match mode {
        Mode::Kinematic | Mode::Impedance => true,
        Mode::ComputedTorque => disturbance,
    }
}

/// `[τ · q̇, (Σ JᵀΓ) · q̇, τ_f · q̇]` at a state \[W\]: the robot's, the
/// patient's and the friction's power.
fn powers(plant: &mut Evaluator, q: &DVector<f64>, qd: &DVector<f64>, tau: &DVector<f64>, ext: &[f64]) -> [f64; 3] {
    let dof = plant.dof;
    let env = Env { params: &plant.params, q: q.as_slice(), qd: qd.as_slice(), qdd: &[], ext };
    let b = plant.power.eval(&env);
    let p_f: f64 = (0..dof).map(|i| b[i] * qd[i]).sum();
    let p_e: f64 = (0..dof).map(|i| b[dof + i] * qd[i]).sum();
    [tau.dot(qd), p_e, p_f]
}

/// The plant's layout: another preset and/or scaled masses.
fn plant_layout(layout: &Layout, scale: f64) -> Layout {
    let mut plant = layout.clone();
    if scale != 1.0 {
        let times = |e: &ParamExpr| ParamExpr::Mul(Box::new(ParamExpr::Number(scale)), Box::new(e.clone()));
        for item in &mut plant.inertias {
            item.mass = times(&item.mass);
            for k in 0..6 {
                item.inertia[k] = times(&item.inertia[k]);
            }
        }
    }
    plant
}

/// Simulates `exercise` on `model` within the default [`Limits`];
/// `progress(done, total)` is called along the way.
pub fn simulate(
    model: &Model,
    exercise: &Exercise,
    options: &Options,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Run, String> {
    simulate_with(model, exercise, options, &Limits::default(), progress)
}

/// [`simulate`] within `limits` (checked before the work starts). Every
/// written sample is checked finite: a NaN or infinite value is an error
/// naming the quantity and the time, never a sample.
pub fn simulate_with(
    model: &Model,
    exercise: &Exercise,
    options: &Options,
    limits: &Limits,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Run, String> {
    // With a grasp, the arm carries the object (eq. 7): controller and plant
    // are the arm with the object as a point mass at the grasp point.
    let carried;
    let model = if model.layout.grasp.is_some() && !model.layout.inertias.is_empty() {
        carried = Model::new(&model.layout.with_grasped_object());
        &carried
    } else {
        model
    };
    let layout = &model.layout;
    super::bounds::check_work(exercise, layout, 1, limits, &exercise.name).map_err(|e| e.to_string())?;
    let dof = layout.dof();
    if layout.inertias.is_empty() && options.mode != Mode::Kinematic {
        return Err("the layout has no mass data: only `--mode kinematic` is possible".into());
    }
    let mut controller = Evaluator::new(model, layout.parameter_values(options.size));
    let scaled_plant;
    let plant_model = if options.plant_mass_scale != 1.0 {
        scaled_plant = Model::new(&plant_layout(layout, options.plant_mass_scale));
        &scaled_plant
    } else {
        model
    };
    let mut plant = Evaluator::new(plant_model, layout.parameter_values(options.plant_size.unwrap_or(options.size)));
    if options.disturbance && options.mode != Mode::ComputedTorque {
        return Err("a disturbance is for computed-torque mode; the other modes apply the patient force anyway".into());
    }
    if options.disturbance && exercise.patient_force.is_none() {
        return Err("a disturbance needs the exercise's `patient_force`, and this exercise has none".into());
    }
    let passive = options.passive.iter().any(|p| *p);
    if passive && options.mode == Mode::Kinematic {
        return Err("passive joints need a dynamic mode (computed-torque or impedance): a kinematic replay moves every joint exactly".into());
    }
    if passive && options.passive.len() != dof {
        return Err(format!("{} passive flags for {dof} coordinates", options.passive.len()));
    }
    let mut ext = vec![0.0; controller.ext_len];
    if let Some((point, force)) =
        exercise.patient_force.filter(|_| passive || patient_force_applied(options.mode, options.disturbance))
    {
        // `Exercise::from_yaml` checks the point; an `Exercise` built by hand
        // gets the same refusal instead of a force silently dropped.
        let j = layout.interaction_points.iter().position(|&p| p == point).ok_or_else(|| {
            format!(
                "the patient force acts at `{}`, which is not one of the layout's interaction points",
                layout.points[point].name
            )
        })?;
        for axis in 0..3 {
            ext[model.dynamics.force_atom(j, axis).expect("an atom per axis")] = force[axis];
        }
    }
    let no_ext = vec![0.0; controller.ext_len];
    let dt = 1.0 / exercise.control_rate;
    let steps = (exercise.duration() * exercise.control_rate).round() as usize;
    let every = (exercise.control_rate / exercise.sample_rate).round().max(1.0) as usize;
    let start = exercise.desired(0.0);
    let (mut q, mut qd) = (DVector::from_vec(start.q.clone()), DVector::from_vec(start.qd.clone()));
    let mut samples = Vec::new();
    let mut work = [0.0f64; 3];
    let energy = |ev: &mut Evaluator, q: &DVector<f64>, qd: &DVector<f64>| {
        let v = ev.energy.eval(&Env { params: &ev.params, q: q.as_slice(), qd: qd.as_slice(), qdd: &[], ext: &[] });
        v[0] + v[1]
    };
    let e0 = if options.mode == Mode::Kinematic { 0.0 } else { energy(&mut plant, &q, &qd) };
    // Computed torque: K_p = ω², K_d = 2ω. Impedance: per joint K_i = ω_i² M_ii,
    // D_i = 2 ω_i M_ii at the start pose (critically damped, soft: assist as needed),
    // so light distal joints get proportionally light gains and stay resolvable.
    let gains = (400.0, 40.0);
    let (m0, _) = controller.mass_bias(&start.q, &vec![0.0; dof], &no_ext);
    let stiffness = DVector::from_fn(dof, |i, _| IMPEDANCE_OMEGA * IMPEDANCE_OMEGA * m0[(i, i)]);
    let damping = DVector::from_fn(dof, |i, _| 2.0 * IMPEDANCE_OMEGA * m0[(i, i)]);
    for step in 0..=steps {
        let t = step as f64 * dt;
        let des = exercise.desired(t);
        let control = |ctrl: &mut Evaluator,
                       q: &DVector<f64>,
                       qd: &DVector<f64>,
                       des: &super::exercise::Desired|
         -> Result<DVector<f64>, String> {
            let e = DVector::from_vec(des.q.clone()) - q;
            let ed = DVector::from_vec(des.qd.clone()) - qd;
            match options.mode {
                Mode::ComputedTorque => {
                    let (m, bias) = ctrl.mass_bias(q.as_slice(), qd.as_slice(), &no_ext);
                    let v = DVector::from_vec(des.qdd.clone()) + ed * gains.1 + e * gains.0;
                    if passive {
                        let zero = vec![0.0; dof];
                        return super::combined::solve(&m, &bias, &options.passive, &zero, v.as_slice())
                            .map(|(_, tau)| tau)
                            .ok_or_else(|| {
                                format!("the passive joints' block of the controller's mass matrix is singular at q = {q:?}")
                            });
                    }
                    Ok(m * v + bias)
                }
                Mode::Impedance => {
                    let env = Env { params: &ctrl.params, q: q.as_slice(), qd: &[], qdd: &[], ext: &no_ext };
                    let g = DVector::from_vec(ctrl.gravity.eval(&env));
                    let mut tau = g + e.component_mul(&stiffness) + ed.component_mul(&damping);
                    for (i, _) in options.passive.iter().enumerate().filter(|(_, p)| **p) {
                        tau[i] = 0.0;
                    }
                    Ok(tau)
                }
                Mode::Kinematic => Ok(DVector::zeros(dof)),
            }
        };
        let (qdd, tau_applied) = match options.mode {
            Mode::Kinematic => {
                q = DVector::from_vec(des.q.clone());
                qd = DVector::from_vec(des.qd.clone());
                (DVector::from_vec(des.qdd.clone()), None)
            }
            _ => {
                let tau = control(&mut controller, &q, &qd, &des)?;
                let a = plant.forward(q.as_slice(), qd.as_slice(), &tau, &ext)?;
                (a, Some(tau))
            }
        };
        if step.is_multiple_of(every) {
            let qdd_v = qdd.as_slice().to_vec();
            let pts = plant.points.eval(&Env {
                params: &plant.params,
                q: q.as_slice(),
                qd: qd.as_slice(),
                qdd: &qdd_v,
                ext: &ext,
            });
            let ev = if options.mode == Mode::Kinematic { &mut controller } else { &mut plant };
            let br = ev.breakdown.eval(&Env {
                params: &ev.params,
                q: q.as_slice(),
                qd: qd.as_slice(),
                qdd: &qdd_v,
                ext: &ext,
            });
            let torque: [Vec<f64>; 6] = std::array::from_fn(|k| br[k * dof..(k + 1) * dof].to_vec());
            let env = Env { params: &ev.params, q: q.as_slice(), qd: qd.as_slice(), qdd: &qdd_v, ext: &ext };
            let grasp = ev.grasp.as_mut().map(|t| super::grip::GraspSample::from_values(&t.eval(&env)));
            let sample = Sample {
                t,
                q_desired: des.q.clone(),
                q: q.as_slice().to_vec(),
                qd: qd.as_slice().to_vec(),
                qdd: qdd_v,
                points: pts.chunks(9).map(|c| std::array::from_fn(|k| c[k])).collect(),
                torque,
                grasp,
            };
            super::bounds::check_sample(layout, &sample).map_err(|e| e.to_string())?;
            samples.push(sample);
            progress(step, steps);
        }
        if step == steps {
            break;
        }
        if let (Some(tau), Integrator::Implicit) = (&tau_applied, options.integrator) {
            // The implicit step with τ held; work by the trapezoidal rule.
            let lin = plant.linearize(&plant_model.pool, q.as_slice(), qd.as_slice(), tau, &ext)?;
            let (q1, qd1) = super::implicit::step(&q, &qd, &lin, dt)
                .ok_or_else(|| format!("the implicit step's matrix is singular at t = {t:.3} s"))?;
            let p0 = powers(&mut plant, &q, &qd, tau, &ext);
            let p1 = powers(&mut plant, &q1, &qd1, tau, &ext);
            for k in 0..3 {
                work[k] += dt / 2.0 * (p0[k] + p1[k]);
            }
            (q, qd) = (q1, qd1);
            if !(q.iter().chain(qd.iter()).all(|x| x.is_finite())) {
                return Err(format!("the simulation diverged at t = {t:.3} s"));
            }
        } else if let Some(tau) = tau_applied {
            // RK4 with τ held over the step; work integrated with Simpson's rule.
            let mut f = |q: &DVector<f64>, qd: &DVector<f64>| -> Result<(DVector<f64>, [f64; 3]), String> {
                let a = plant.forward(q.as_slice(), qd.as_slice(), &tau, &ext)?;
                let b = plant.power.eval(&Env {
                    params: &plant.params,
                    q: q.as_slice(),
                    qd: qd.as_slice(),
                    qdd: &[],
                    ext: &ext,
                });
                let p_f: f64 = (0..dof).map(|i| b[i] * qd[i]).sum();
                let p_e: f64 = (0..dof).map(|i| b[dof + i] * qd[i]).sum();
                Ok((a, [tau.dot(qd), p_e, p_f]))
            };
            let (a1, p1) = f(&q, &qd)?;
            let (q2, v2) = (&q + &qd * (dt / 2.0), &qd + &a1 * (dt / 2.0));
            let (a2, p2) = f(&q2, &v2)?;
            let (q3, v3) = (&q + &v2 * (dt / 2.0), &qd + &a2 * (dt / 2.0));
            let (a3, p3) = f(&q3, &v3)?;
            let (q4, v4) = (&q + &v3 * dt, &qd + &a3 * dt);
            let (a4, p4) = f(&q4, &v4)?;
            for k in 0..3 {
                work[k] += dt / 6.0 * (p1[k] + 2.0 * p2[k] + 2.0 * p3[k] + p4[k]);
            }
            q += (&qd + &v2 * 2.0 + &v3 * 2.0 + &v4) * (dt / 6.0);
            qd += (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (dt / 6.0);
            if !(q.iter().chain(qd.iter()).all(|x| x.is_finite())) {
                return Err(format!("the simulation diverged at t = {t:.3} s"));
            }
        }
    }
    let mut summary = Summary {
        peak_torque: vec![0.0; dof],
        peak_power: vec![0.0; dof],
        rms_tracking_error: vec![0.0; dof],
        energy: None,
    };
    for s in &samples {
        for i in 0..dof {
            summary.peak_torque[i] = summary.peak_torque[i].max(s.torque[5][i].abs());
            summary.peak_power[i] = summary.peak_power[i].max((s.torque[5][i] * s.qd[i]).abs());
            summary.rms_tracking_error[i] += (s.q_desired[i] - s.q[i]).powi(2);
        }
    }
    for e in &mut summary.rms_tracking_error {
        *e = (*e / samples.len().max(1) as f64).sqrt();
    }
    if options.mode != Mode::Kinematic {
        let e1 = energy(&mut plant, &q, &qd);
        summary.energy = Some([work[0], work[1], work[2], e1 - e0]);
    }
    Ok(Run { samples, summary })
}
