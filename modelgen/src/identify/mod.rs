//! Identification of the base parameters from measured joint positions and
//! torques (the paper's second dynamic problem): `modelgen identify`.
//!
//! 1. [`data`]: the CSV (`t`, `q_c`, `tau_c`, optional `qd_c`, `qdd_c`).
//! 2. [`filter`]: zero-phase low-pass, differentiation, decimation.
//! 3. The base regressor `Y_B(q, q̇, q̈)` of the model (`model::regressor`) is
//!    evaluated at every kept sample and stacked; what is known (with
//!    `--only patient`, the robot; with `--only robot`, the patient's
//!    `bodies:`) is moved to the left-hand side as `Y_B K π_known`, and the
//!    base parameters that involve an unknown standard parameter are solved
//!    for ([`least_squares`]: OLS, then WLS with per-joint noise).
//! 4. [`consistent`]: one physically consistent standard parameter set as
//!    near them as the data allow, as an [`Identified`].

pub mod consistent;
pub mod data;
pub mod error;
pub mod filter;
pub mod least_squares;
pub mod standard;

pub use data::Measurements;
pub use error::{DataError, Place};
pub use filter::{Filtering, States};

use crate::expr::{Env, Tape};
use crate::identified::{Identified, IdentifiedBody, IdentifiedFriction, IdentifiedMotor, IdentifiedSkin, Only};
use crate::layout::InertiaSource;
use crate::model::{Regressor, StandardParameter};
use crate::Model;
use nalgebra::{DMatrix, DVector};

/// What to identify and how.
pub struct Options {
    /// The size preset whose values are the prior and the known part.
    pub size: usize,
    /// What is unknown.
    pub only: Only,
    /// The filter.
    pub filtering: Filtering,
}

/// One identified base parameter.
#[derive(Debug, Clone)]
pub struct Estimate {
    /// Index among the model's base parameters.
    pub index: usize,
    /// Its name.
    pub name: String,
    /// The weighted least-squares value (the known part included).
    pub value: f64,
    /// Its standard deviation.
    pub std_dev: f64,
    /// The ordinary least-squares value.
    pub ols: f64,
    /// The layout's own value.
    pub prior: f64,
}

/// Measured and predicted torques at the kept samples.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// Time \[s\].
    pub t: Vec<f64>,
    /// `measured[k][c]`, filtered like the fit's.
    pub measured: Vec<Vec<f64>>,
    /// `predicted[k][c]`: `Y_B β`.
    pub predicted: Vec<Vec<f64>>,
}

impl Comparison {
    /// Per coordinate `‖τ − τ̂‖ / ‖τ‖`.
    pub fn relative_rms(&self) -> Vec<f64> {
        let dof = self.measured.first().map_or(0, Vec::len);
        (0..dof)
            .map(|c| {
                let (e, s) = self.sums(c);
                if s > 0.0 {
                    (e / s).sqrt()
                } else {
                    e.sqrt()
                }
            })
            .collect()
    }

    /// `sqrt(Σ residual²) / sqrt(Σ τ²)` pooled over coordinates and samples.
    pub fn overall_relative_rms(&self) -> f64 {
        let dof = self.measured.first().map_or(0, Vec::len);
        let (e, s) = (0..dof).map(|c| self.sums(c)).fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
        if s > 0.0 {
            (e / s).sqrt()
        } else {
            e.sqrt()
        }
    }

    fn sums(&self, c: usize) -> (f64, f64) {
        self.measured
            .iter()
            .zip(&self.predicted)
            .fold((0.0, 0.0), |(e, s), (m, p)| (e + (m[c] - p[c]).powi(2), s + m[c].powi(2)))
    }
}

/// The result of [`identify`].
#[derive(Debug, Clone)]
pub struct Identification {
    /// What was identified.
    pub only: Only,
    /// The identified base parameters (those involving an unknown).
    pub estimates: Vec<Estimate>,
    /// Every base parameter's value: identified, or known from the layout.
    pub beta: Vec<f64>,
    /// Condition number of the stacked base regressor (its identified columns, unscaled).
    pub condition_number: f64,
    /// The same after scaling each column by its parameter's typical magnitude.
    pub scaled_condition_number: f64,
    /// Residual RMS per coordinate of the weighted fit.
    pub residual_rms: Vec<f64>,
    /// The per-coordinate noise estimate the weights used.
    pub noise: Vec<f64>,
    /// Kept samples, and the decimation and cut-off used.
    pub samples: usize,
    /// Every `decimation`-th filtered sample was kept.
    pub decimation: usize,
    /// The low-pass cut-off \[Hz\].
    pub cutoff: f64,
    /// The consistent standard set.
    pub consistent: consistent::Consistent,
    /// The consistent set as the file `--identified` reads.
    pub identified: Identified,
    /// The fit on the identification data.
    pub fit: Comparison,
}

/// The base regressor at every state, each column filtered like the
/// torques (see [`filter`]), stacked over the kept states (`dof` rows each).
pub fn stack(model: &Model, regressor: &Regressor, params: &[f64], states: &States) -> DMatrix<f64> {
    let dof = model.layout.dof();
    let nb = regressor.base.len();
    let roots: Vec<_> = regressor.base.rows.iter().flatten().copied().collect();
    let mut tape = Tape::new(&model.pool, &roots);
    let mut out = vec![0.0; roots.len()];
    let n = states.t.len();
    // series[i * nb + j][k]: entry (i, j) at state k.
    let mut series = vec![vec![0.0; n]; dof * nb];
    for k in 0..n {
        let env = Env { params, q: &states.q[k], qd: &states.qd[k], qdd: &states.qdd[k], ext: &[] };
        tape.eval_into(&env, &mut out);
        for (s, v) in series.iter_mut().zip(&out) {
            s[k] = *v;
        }
    }
    let mut filtered: Vec<Vec<f64>> = series.iter().map(|s| filter::filtfilt(s, states.rate, states.cutoff)).collect();
    // The Coulomb columns (joint and motor side), a step at each velocity
    // reversal: from every sample. A motor's is `k s(k q̇)`.
    for (j, &column) in regressor.base.columns.iter().enumerate() {
        let layout = &model.layout;
        let (joint, ratio, friction) = match regressor.parameters[column] {
            StandardParameter::JointCoulomb { joint } => (joint, None, layout.joints[joint].friction.as_ref()),
            StandardParameter::MotorCoulomb { joint } => {
                let motor = layout.joints[joint].motor.as_ref();
                (joint, motor.map(|m| m.gear_ratio.eval(params)), motor.and_then(|m| m.friction.as_ref()))
            }
            _ => continue,
        };
        let (Some(i), Some(friction)) = (layout.joints[joint].coordinate, friction) else {
            continue;
        };
        let smooth = friction.smooth.as_ref().map(|s| s.eval(params));
        let k = ratio.unwrap_or(1.0);
        let law: Vec<f64> = states.qd_full[i]
            .iter()
            .map(|&qd| {
                let v = k * qd;
                k * match smooth {
                    Some(eps) => (v / eps).tanh(),
                    None if v == 0.0 => 0.0,
                    None => v.signum(),
                }
            })
            .collect();
        let processed = filter::like_torque(&law, states.full_rate, states.thinning, states.cutoff);
        filtered[i * nb + j] = processed;
    }
    let mut a = DMatrix::zeros(states.keep.len() * dof, nb);
    for (r, &k) in states.keep.iter().enumerate() {
        for i in 0..dof {
            for j in 0..nb {
                a[(r * dof + i, j)] = filtered[i * nb + j][k];
            }
        }
    }
    a
}

/// The filtered torques at the kept states, stacked like [`stack`].
pub fn torques(states: &States) -> DVector<f64> {
    DVector::from_iterator(
        states.keep.len() * states.tau.first().map_or(0, Vec::len),
        states.keep.iter().flat_map(|&k| states.tau[k].iter().copied()),
    )
}

/// Predicted torques `Y_B β` at the kept states, compared with their filtered torques.
pub fn compare(model: &Model, regressor: &Regressor, params: &[f64], states: &States, beta: &[f64]) -> Comparison {
    comparison(states, &stack(model, regressor, params, states), beta)
}

fn comparison(states: &States, a: &DMatrix<f64>, beta: &[f64]) -> Comparison {
    let dof = states.tau.first().map_or(0, Vec::len);
    let tau = a * DVector::from_column_slice(beta);
    Comparison {
        t: states.keep.iter().map(|&k| states.t[k]).collect(),
        measured: states.keep.iter().map(|&k| states.tau[k].clone()).collect(),
        predicted: (0..states.keep.len()).map(|r| (0..dof).map(|c| tau[r * dof + c]).collect()).collect(),
    }
}

/// Filters `data` and checks there is enough of it for `unknowns` base parameters.
pub fn prepare(data: &Measurements, filtering: &Filtering, dof: usize, unknowns: usize) -> Result<States, DataError> {
    let rate = 1.0 / data.step();
    if rate < filter::MIN_RATE_PER_CUTOFF * filtering.cutoff {
        return Err(DataError::CutoffTooHigh {
            file: data.file.clone(),
            cutoff: filtering.cutoff,
            rate,
            needed: filter::MIN_RATE_PER_CUTOFF * filtering.cutoff,
        });
    }
    let rows = (3 * unknowns).div_ceil(dof.max(1)) + 10;
    let needed = filter::samples_needed(filtering, rate, rows);
    if data.len() < needed {
        return Err(DataError::TooFewSamples { file: data.file.clone(), found: data.len(), needed });
    }
    Ok(filter::states(data, filtering))
}

/// Identifies `model`'s base parameters from `data` (see the module docs).
pub fn identify(model: &Model, data: &Measurements, options: &Options) -> Result<Identification, DataError> {
    let layout = &model.layout;
    let regressor = model.regressor.as_ref().expect("the caller checks for mass data");
    let params = layout.parameter_values(options.size);
    let dof = layout.dof();
    // The patient's share: the layout's `bodies:` (no friction).
    let own = |only| standard::from_identified(layout, regressor, &Identified::from_layout(layout, options.size, only));
    let (patient, total) = (own(Only::Patient), own(Only::All));
    let (known, prior): (Vec<f64>, Vec<f64>) = match options.only {
        Only::All => (vec![0.0; total.len()], total.clone()),
        Only::Robot => (patient.clone(), total.iter().zip(&patient).map(|(t, p)| t - p).collect()),
        Only::Patient => (total.iter().zip(&patient).map(|(t, p)| t - p).collect(), patient.clone()),
    };
    let free = free_parameters(layout, regressor, options.only);
    let scale = typical_magnitudes(regressor, &prior);
    let k = standard::base_matrix(model, regressor, &params);
    let touch = |j: usize| -> f64 { (0..total.len()).filter(|&c| free[c]).map(|c| k[j][c].abs() * scale[c]).sum() };
    let reach = |j: usize| -> f64 { (0..total.len()).map(|c| k[j][c].abs() * scale[c]).sum() };
    let unknown: Vec<usize> = (0..regressor.base.len()).filter(|&j| touch(j) > 1e-12 * reach(j)).collect();
    let beta_known: Vec<f64> = k.iter().map(|row| row.iter().zip(&known).map(|(a, b)| a * b).sum()).collect();
    let states = prepare(data, &options.filtering, dof, unknown.len())?;
    let a_full = stack(model, regressor, &params, &states);
    let tau = torques(&states);
    let y = &tau - &a_full * DVector::from_column_slice(&beta_known);
    let a = a_full.select_columns(&unknown);
    let column_scale: Vec<f64> = unknown.iter().map(|&j| touch(j)).collect();
    let (ols, wls) = least_squares::solve(&a, &y, dof, &column_scale);
    if !wls.unexcited.is_empty() {
        let names: Vec<&str> = wls.unexcited.iter().map(|&c| regressor.base.names[unknown[c]].as_str()).collect();
        return Err(DataError::Unexcited {
            file: data.file.clone(),
            names: names.join(", "),
            condition: wls.scaled_condition,
        });
    }
    let mut beta = beta_known.clone();
    for (c, &j) in unknown.iter().enumerate() {
        beta[j] += wls.value[c];
    }
    let prior_beta: Vec<f64> = k.iter().map(|row| row.iter().zip(&total).map(|(a, b)| a * b).sum()).collect();
    let estimates = unknown
        .iter()
        .enumerate()
        .map(|(c, &j)| Estimate {
            index: j,
            name: regressor.base.names[j].clone(),
            value: beta[j],
            std_dev: wls.std_dev[c],
            ols: beta_known[j] + ols.value[c],
            prior: prior_beta[j],
        })
        .collect::<Vec<_>>();
    if let Some(e) = estimates.iter().find(|e| !(e.value.is_finite() && e.std_dev.is_finite())) {
        return Err(DataError::NotFiniteResult {
            file: data.file.clone(),
            what: format!("base parameter `{}`", e.name),
        });
    }
    let unknowns = consistent::Unknowns {
        bodies: regressor
            .parameters
            .iter()
            .enumerate()
            .filter(|&(c, p)| free[c] && matches!(p, StandardParameter::Body { component: 0, .. }))
            .map(|(c, _)| (c, length_scale(&prior[c..c + 10])))
            .collect(),
        friction: (0..total.len())
            .filter(|&c| free[c] && !matches!(regressor.parameters[c], StandardParameter::Body { .. }))
            .map(|c| (c, scale[c]))
            .collect(),
    };
    let k_u: Vec<Vec<f64>> = unknown.iter().map(|&j| k[j].clone()).collect();
    let gamma: Vec<f64> = wls.value.clone();
    let consistent = consistent::project(&k_u, &gamma, &wls.std_dev, &wls.information, &prior, &unknowns);
    let identified = to_identified(model, regressor, options, &consistent.standard, &unknowns);
    let condition_number = least_squares::condition_number(&a);
    let fit = comparison(&states, &a_full, &beta);
    Ok(Identification {
        only: options.only,
        estimates,
        beta,
        condition_number,
        scaled_condition_number: wls.scaled_condition,
        residual_rms: wls.residual_rms.clone(),
        noise: wls.sigma.clone(),
        samples: states.keep.len(),
        decimation: states.decimation,
        cutoff: options.filtering.cutoff,
        consistent,
        identified,
        fit,
    })
}

/// Which standard parameters are unknown for `only`.
fn free_parameters(layout: &crate::Layout, regressor: &Regressor, only: Only) -> Vec<bool> {
    let root = crate::identified::groups(layout);
    let carries_patient =
        |b: usize| layout.inertias.iter().any(|i| root[i.body] == b && i.source == InertiaSource::Body);
    regressor
        .parameters
        .iter()
        .map(|p| match (only, p) {
            (Only::All | Only::Robot, _) => true,
            (Only::Patient, StandardParameter::Body { body, .. }) => carries_patient(*body),
            (Only::Patient, _) => false,
        })
        .collect()
}

/// A length of the body for the consistent-set metric: its centre's distance
/// from the origin, at least 5 cm.
fn length_scale(p: &[f64]) -> f64 {
    let m = p[0];
    let c = if m.abs() > 1e-12 { (p[1] * p[1] + p[2] * p[2] + p[3] * p[3]).sqrt() / m.abs() } else { 0.0 };
    c.max(0.05)
}

/// A typical magnitude of every standard parameter: a body's mass (at least a
/// tenth of the mean body mass), times its length scale for first moments and
/// its square for inertias; friction at least 0.01.
fn typical_magnitudes(regressor: &Regressor, prior: &[f64]) -> Vec<f64> {
    let masses: Vec<f64> = regressor
        .parameters
        .iter()
        .zip(prior)
        .filter(|(p, _)| matches!(p, StandardParameter::Body { component: 0, .. }))
        .map(|(_, m)| m.abs())
        .collect();
    let mean = masses.iter().sum::<f64>() / masses.len().max(1) as f64;
    let floor = (0.1 * mean).max(1e-3);
    let mut out = vec![0.0; prior.len()];
    for (c, p) in regressor.parameters.iter().enumerate() {
        out[c] = match *p {
            StandardParameter::Body { component, .. } => {
                let start = c - component;
                let m = prior[start].abs().max(floor);
                let l = length_scale(&prior[start..start + 10]);
                match component {
                    0 => m,
                    1..=3 => m * l,
                    _ => m * l * l,
                }
            }
            // A motor's parameters act through its gear ratio (k² I_m, k² b_m,
            // k f_m): their own magnitude is their scale, however small, or
            // the consistent set's splitting weighs them hundreds of times
            // too heavily and stops far from the fit.
            StandardParameter::RotorInertia { .. }
            | StandardParameter::MotorViscous { .. }
            | StandardParameter::MotorCoulomb { .. }
                if prior[c] != 0.0 =>
            {
                prior[c].abs()
            }
            _ => prior[c].abs().max(0.01),
        };
    }
    out
}

fn to_identified(
    model: &Model,
    regressor: &Regressor,
    options: &Options,
    standard: &[f64],
    unknowns: &consistent::Unknowns,
) -> Identified {
    let layout = &model.layout;
    let bodies = unknowns
        .bodies
        .iter()
        .map(|&(start, _)| {
            let StandardParameter::Body { body, .. } = regressor.parameters[start] else { unreachable!("a body") };
            let p: [f64; 10] = std::array::from_fn(|a| standard[start + a]);
            let (mass, com, inertia) = standard::to_mass_properties(&p);
            IdentifiedBody { joint: layout.joints[body - 1].name.clone(), mass, com, inertia }
        })
        .collect();
    let mut joint_friction = Vec::new();
    let mut skin_friction = Vec::new();
    let mut motors = Vec::new();
    if options.only != Only::Patient {
        for (c, p) in regressor.parameters.iter().enumerate() {
            match *p {
                StandardParameter::JointViscous { joint } => joint_friction.push(IdentifiedFriction {
                    joint: layout.joints[joint].name.clone(),
                    viscous: standard[c],
                    coulomb: standard[c + 1],
                }),
                StandardParameter::RotorInertia { joint } => {
                    let friction =
                        matches!(regressor.parameters.get(c + 1), Some(StandardParameter::MotorViscous { .. }));
                    motors.push(IdentifiedMotor {
                        joint: layout.joints[joint].name.clone(),
                        rotor_inertia: standard[c],
                        viscous: if friction { standard[c + 1] } else { 0.0 },
                        coulomb: if friction { standard[c + 2] } else { 0.0 },
                    })
                }
                StandardParameter::ContactViscous { contact } => skin_friction.push(IdentifiedSkin {
                    point: layout.points[layout.contacts[contact].point].name.clone(),
                    viscous: standard[c],
                    coulomb: standard[c + 1],
                }),
                _ => {}
            }
        }
    }
    Identified {
        layout: layout.name.clone(),
        side: layout.side,
        size: layout.sizes[options.size].name.clone(),
        only: options.only,
        bodies,
        joint_friction,
        skin_friction,
        motors,
    }
}
