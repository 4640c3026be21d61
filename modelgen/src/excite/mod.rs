//! Exciting trajectories for identification (`modelgen excite`): a finite
//! Fourier series per coordinate ([`fourier`]), within joint ranges and
//! velocity limits, optimized ([`optimize`]) to minimize the condition number
//! of the stacked base regressor ([`condition`]).
//!
//! **Limits.** Per coordinate, the range comes from `--range c=min,max`, else
//! from an exercise's `range_of_motion`, else from the layout's joint limits
//! (`limits: { lower, upper }` at the size preset, see `docs/layout.md`), else
//! the default ±[`DEFAULT_RANGE_REVOLUTE`] rad (±[`DEFAULT_RANGE_PRISMATIC`] m
//! for a prismatic joint); the velocity limit from `--max-velocity`, else the
//! joint's `velocity` limit, else [`DEFAULT_MAX_VELOCITY_REVOLUTE`] rad/s
//! ([`DEFAULT_MAX_VELOCITY_PRISMATIC`] m/s); an acceleration limit only where
//! `--max-acceleration` gives one. The joint limits are the hardware's, so they
//! also bound what the flags and the exercise ask for: a range is cut to
//! `[lower, upper]` (an empty cut is an error) and a speed to `velocity`.
//! Every candidate keeps them by construction, and the result is checked at
//! every written sample ([`Excitation::check`]).
//!
//! **Starting safely.** Every period starts and ends at rest (`q̇ = q̈ = 0`) at
//! `q(0)`; the exercise file written next to the CSV starts at that pose, so
//! a robot moves there first (slowly, by its own means) and then runs the
//! periods back to back without a jump in velocity or acceleration.
//!
//! **The reported condition number** is `σ_max / σ_min` of the base
//! regressor stacked over `samples` equally spaced instants of one period,
//! `t_j = j · period / samples`, j = 0 … samples − 1, at the size's
//! parameter values, unscaled: the same matrix `identify` would form from
//! those instants.

pub mod condition;
mod error;
pub mod fourier;
pub mod optimize;
mod output;

pub use error::ExciteError;
pub use fourier::{Fourier, Series};
pub use output::{csv_rows, exercise_yaml};

use crate::layout::{JointKind, Layout};
use crate::model::Model;
use condition::Stack;

/// Default half range of a revolute coordinate \[rad\].
pub const DEFAULT_RANGE_REVOLUTE: f64 = 1.0;
/// Default half range of a prismatic coordinate \[m\].
pub const DEFAULT_RANGE_PRISMATIC: f64 = 0.1;
/// Default velocity limit of a revolute coordinate \[rad/s\].
pub const DEFAULT_MAX_VELOCITY_REVOLUTE: f64 = 1.0;
/// Default velocity limit of a prismatic coordinate \[m/s\].
pub const DEFAULT_MAX_VELOCITY_PRISMATIC: f64 = 0.2;
/// Most harmonics.
pub const MAX_HARMONICS: usize = 50;
/// Longest period \[s\].
pub const MAX_PERIOD: f64 = 3600.0;
/// Highest rate \[Hz\].
pub const MAX_RATE: f64 = 1e5;
/// Most periods written.
pub const MAX_PERIODS: u32 = 1000;
/// Most CSV rows written (16 min at 1 kHz; some 550 MB for a 7-DOF arm).
pub const MAX_ROWS: u64 = 1_000_000;
/// Most instants per period of the condition number.
pub const MAX_SAMPLES: usize = 100_000;
/// Most objective evaluations.
pub const MAX_EVALUATIONS: usize = 10_000_000;
/// Largest magnitude of a range bound \[rad or m\] (the exercises' bound).
pub const MAX_POSITION: f64 = crate::sim::exercise::MAX_POSITION;

/// Where a coordinate's range comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RangeSource {
    /// `--range`.
    Flag,
    /// The exercise's `range_of_motion`.
    Exercise,
    /// The layout's joint limits (`limits: { lower, upper }`).
    Layout,
    /// The documented default.
    Default,
}

/// The limits of one coordinate.
#[derive(Debug, Clone, PartialEq)]
pub struct JointLimit {
    /// Lowest position \[rad or m\].
    pub min: f64,
    /// Highest position \[rad or m\].
    pub max: f64,
    /// Largest |q̇| \[rad/s or m/s\].
    pub max_velocity: f64,
    /// Largest |q̈| \[rad/s² or m/s²\], if limited.
    pub max_acceleration: Option<f64>,
    /// Where the range comes from.
    pub source: RangeSource,
}

/// What to excite and how.
#[derive(Debug, Clone)]
pub struct Options {
    /// Size preset whose parameter values the regressor is evaluated at.
    pub size: usize,
    /// Harmonics H (≥ 2: the first is spent on starting at rest).
    pub harmonics: usize,
    /// Period \[s\].
    pub period: f64,
    /// Rate of the written samples \[Hz\].
    pub rate: f64,
    /// Periods written.
    pub periods: u32,
    /// Instants per period of the condition number.
    pub samples: usize,
    /// `--range` entries: coordinate name, min, max.
    pub ranges: Vec<(String, f64, f64)>,
    /// An exercise's `range_of_motion`, per coordinate (infinite where it
    /// gives none), and the file it comes from.
    pub exercise_range: Option<(Vec<(f64, f64)>, String)>,
    /// `--max-velocity` entries: a coordinate name (`None`: every coordinate) and the limit.
    pub max_velocity: Vec<(Option<String>, f64)>,
    /// `--max-acceleration` entries, as `max_velocity`.
    pub max_acceleration: Vec<(Option<String>, f64)>,
    /// Seed of the search.
    pub seed: u64,
    /// Objective evaluations of the search.
    pub evaluations: usize,
}

impl Default for Options {
    /// The CLI's defaults: the layout's first size preset (set `size` to
    /// `layout.default_size` for its default), 5 harmonics, a 10 s period,
    /// 1 kHz, one period, 100 instants, the ranges and velocity limits of
    /// the module doc, seed 0, 1000 evaluations.
    fn default() -> Options {
        Options {
            size: 0,
            harmonics: 5,
            period: 10.0,
            rate: 1000.0,
            periods: 1,
            samples: 100,
            ranges: Vec::new(),
            exercise_range: None,
            max_velocity: Vec::new(),
            max_acceleration: Vec::new(),
            seed: 0,
            evaluations: 1000,
        }
    }
}

/// An optimized exciting trajectory.
#[derive(Debug, Clone)]
pub struct Excitation {
    /// The trajectory (one period).
    pub trajectory: Fourier,
    /// The limits it keeps.
    pub limits: Vec<JointLimit>,
    /// Condition number of the stacked base regressor (see the module doc).
    pub condition_number: f64,
    /// The same for the seeded starting trajectory.
    pub initial_condition_number: f64,
    /// N_BASE.
    pub n_base: usize,
    /// The instants of the condition number \[s\].
    pub times: Vec<f64>,
}

fn prismatic(layout: &Layout, i: usize) -> bool {
    matches!(layout.joints[layout.coordinates[i].joint].kind, JointKind::Prismatic { .. })
}

fn coordinate(layout: &Layout, flag: &'static str, name: &str) -> Result<usize, ExciteError> {
    let names: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    names.iter().position(|n| *n == name).ok_or_else(|| ExciteError::UnknownCoordinate {
        flag,
        name: name.to_string(),
        known: names.join(", "),
        hint: crate::error::closest(name, names.iter().copied())
            .map(|k| format!("did you mean `{k}`?"))
            .unwrap_or_else(|| "use the layout's coordinate names".into()),
    })
}

/// The limits of every coordinate (see the module doc for the precedence).
pub fn limits(layout: &Layout, options: &Options) -> Result<Vec<JointLimit>, ExciteError> {
    let dof = layout.dof();
    let mut out: Vec<JointLimit> = (0..dof)
        .map(|i| {
            let (r, v) = if prismatic(layout, i) {
                (DEFAULT_RANGE_PRISMATIC, DEFAULT_MAX_VELOCITY_PRISMATIC)
            } else {
                (DEFAULT_RANGE_REVOLUTE, DEFAULT_MAX_VELOCITY_REVOLUTE)
            };
            JointLimit { min: -r, max: r, max_velocity: v, max_acceleration: None, source: RangeSource::Default }
        })
        .collect();
    if let Some((range, file)) = &options.exercise_range {
        for (i, &(lo, hi)) in range.iter().enumerate().take(dof) {
            if lo.is_finite() && hi.is_finite() {
                check_range(&format!("{file}: range_of_motion"), &layout.coordinates[i].name, lo, hi)?;
                out[i] = JointLimit { min: lo, max: hi, source: RangeSource::Exercise, ..out[i] };
            }
        }
    }
    let hardware = hardware_limits(layout, options.size);
    for (i, h) in hardware.iter().enumerate() {
        let (Some(lo), Some(hi)) = (h.lower, h.upper) else { continue };
        if lo < hi && out[i].source == RangeSource::Default {
            out[i] = JointLimit { min: lo, max: hi, source: RangeSource::Layout, ..out[i] };
        }
    }
    let mut seen = vec![false; dof];
    for (name, lo, hi) in &options.ranges {
        let i = coordinate(layout, "--range", name)?;
        if std::mem::replace(&mut seen[i], true) {
            return Err(ExciteError::Repeated { flag: "--range", name: name.clone() });
        }
        check_range("--range", name, *lo, *hi)?;
        out[i] = JointLimit { min: *lo, max: *hi, source: RangeSource::Flag, ..out[i] };
    }
    let velocity = per_coordinate(layout, "--max-velocity", &options.max_velocity)?;
    let acceleration = per_coordinate(layout, "--max-acceleration", &options.max_acceleration)?;
    for ((l, v), a) in out.iter_mut().zip(velocity).zip(acceleration) {
        l.max_velocity = v.unwrap_or(l.max_velocity);
        l.max_acceleration = a;
    }
    // The hardware bounds whatever the range came from.
    for (i, (l, h)) in out.iter_mut().zip(&hardware).enumerate() {
        let (lo, hi) = (l.min.max(h.lower.unwrap_or(f64::NEG_INFINITY)), l.max.min(h.upper.unwrap_or(f64::INFINITY)));
        if lo >= hi {
            return Err(ExciteError::OutsideJointLimits {
                name: layout.coordinates[i].name.clone(),
                lo: l.min,
                hi: l.max,
                lower: h.lower.unwrap_or(f64::NEG_INFINITY),
                upper: h.upper.unwrap_or(f64::INFINITY),
            });
        }
        (l.min, l.max) = (lo, hi);
        if let Some(v) = h.velocity {
            l.max_velocity = l.max_velocity.min(v);
        }
    }
    Ok(out)
}

/// A coordinate's hardware limits at one size preset.
struct Hardware {
    lower: Option<f64>,
    upper: Option<f64>,
    velocity: Option<f64>,
}

/// The joint limits of each coordinate at size `size` (of the first joint a
/// coordinate drives that has any).
fn hardware_limits(layout: &Layout, size: usize) -> Vec<Hardware> {
    let values = layout.parameter_values(size.min(layout.sizes.len().saturating_sub(1)));
    layout
        .coordinates
        .iter()
        .map(|c| {
            let limits = layout.joints[c.joint].limits.as_ref();
            let get = |e: Option<&crate::layout::ParamExpr>| e.map(|e| e.eval(&values));
            Hardware {
                lower: get(limits.and_then(|l| l.lower.as_ref())),
                upper: get(limits.and_then(|l| l.upper.as_ref())),
                velocity: get(limits.and_then(|l| l.velocity.as_ref())),
            }
        })
        .collect()
}

/// The per-coordinate values of a `V | c=V` flag: an all-coordinates value
/// first, then per-coordinate ones override it; each positive and finite.
fn per_coordinate(
    layout: &Layout,
    flag: &'static str,
    entries: &[(Option<String>, f64)],
) -> Result<Vec<Option<f64>>, ExciteError> {
    let mut out = vec![None; layout.dof()];
    let mut seen = vec![false; layout.dof()];
    let mut every = false;
    for pass in [false, true] {
        for (name, v) in entries.iter().filter(|(n, _)| n.is_some() == pass) {
            let shown = name.clone().unwrap_or_else(|| "every coordinate".into());
            if !(v.is_finite() && *v > 0.0 && *v <= MAX_POSITION) {
                return Err(ExciteError::Limit { flag, name: shown, found: *v });
            }
            match name {
                None => {
                    if std::mem::replace(&mut every, true) {
                        return Err(ExciteError::Repeated { flag, name: shown });
                    }
                    out.iter_mut().for_each(|l| *l = Some(*v));
                }
                Some(n) => {
                    let i = coordinate(layout, flag, n)?;
                    if std::mem::replace(&mut seen[i], true) {
                        return Err(ExciteError::Repeated { flag, name: n.clone() });
                    }
                    out[i] = Some(*v);
                }
            }
        }
    }
    Ok(out)
}

fn check_range(flag: &str, name: &str, lo: f64, hi: f64) -> Result<(), ExciteError> {
    if lo.is_finite() && hi.is_finite() && lo < hi && lo.abs() <= MAX_POSITION && hi.abs() <= MAX_POSITION {
        Ok(())
    } else {
        Err(ExciteError::Range { flag: flag.to_string(), name: name.to_string(), lo, hi, max_abs: MAX_POSITION })
    }
}

/// Rows written for `periods` periods at `rate`: `ceil(periods · period · rate)`,
/// at `t = n / rate` (the sample that would close the last period is the
/// first one of the next repetition, so it is not written).
pub fn rows(period: f64, rate: f64, periods: u32) -> u64 {
    let n = (f64::from(periods) * period * rate * (1.0 - 1e-12)).ceil();
    if n.is_finite() && n < u64::MAX as f64 {
        (n as u64).max(1)
    } else {
        u64::MAX
    }
}

/// Validates the scalar options (harmonics, period, rate, periods, samples,
/// evaluations) for a model with `n_base` base parameters and `dof` coordinates.
pub fn check_options(options: &Options, dof: usize, n_base: usize) -> Result<(), ExciteError> {
    let h = options.harmonics;
    if !(2..=MAX_HARMONICS).contains(&h) {
        return Err(ExciteError::Harmonics { found: h, max: MAX_HARMONICS });
    }
    let period = options.period;
    if !(period.is_finite() && period > 0.0 && period <= MAX_PERIOD) {
        return Err(ExciteError::Period { found: period, max: MAX_PERIOD });
    }
    let rate = options.rate;
    if !(rate.is_finite() && rate > 0.0 && rate <= MAX_RATE) {
        return Err(ExciteError::Rate { found: rate, max: MAX_RATE });
    }
    let highest = h as f64 / period;
    if rate <= 2.0 * highest {
        return Err(ExciteError::Nyquist { rate, harmonics: h, period, highest, needed: 2.0 * highest });
    }
    let per_period = rows(period, rate, 1);
    let total = rows(period, rate, options.periods);
    if options.periods == 0 || options.periods > MAX_PERIODS || total > MAX_ROWS {
        return Err(ExciteError::Periods {
            found: options.periods,
            per_period,
            total,
            max: MAX_PERIODS,
            max_rows: MAX_ROWS,
        });
    }
    let min = n_base.div_ceil(dof.max(1)).max(2 * h + 1);
    if options.samples < min || options.samples > MAX_SAMPLES {
        return Err(ExciteError::Samples { found: options.samples, min, max: MAX_SAMPLES, n_base });
    }
    if options.evaluations == 0 || options.evaluations > MAX_EVALUATIONS {
        return Err(ExciteError::Evaluations { found: options.evaluations, max: MAX_EVALUATIONS });
    }
    Ok(())
}

/// Optimizes an exciting trajectory for `model` (see the module doc).
pub fn excite(model: &Model, options: &Options) -> Result<Excitation, ExciteError> {
    let layout = &model.layout;
    let params = layout.parameter_values(options.size);
    let mut stack = Stack::new(model, params).ok_or_else(|| ExciteError::NoRegressor { file: layout.file.clone() })?;
    let n_base = stack.columns();
    check_options(options, layout.dof(), n_base)?;
    let limits = limits(layout, options)?;
    let times: Vec<f64> = (0..options.samples).map(|j| j as f64 * options.period / options.samples as f64).collect();
    let space = optimize::Space { limits: &limits, harmonics: options.harmonics, period: options.period };
    let found = optimize::search(&space, &mut stack, &times, options.seed, options.evaluations);
    let w = stack.matrix(&found.best, &times);
    let condition_number = condition::condition_number(&w);
    if !condition_number.is_finite() || condition::rank(&w) < n_base {
        return Err(ExciteError::Unexcited { rank: condition::rank(&w), n_base });
    }
    let initial_condition_number = condition::condition_number(&stack.matrix(&found.initial, &times));
    let excitation =
        Excitation { trajectory: found.best, limits, condition_number, initial_condition_number, n_base, times };
    excitation.check(layout, options.rate, options.periods)?;
    Ok(excitation)
}

impl Excitation {
    /// Checks every limit at every written sample (`periods` periods at `rate`).
    pub fn check(&self, layout: &Layout, rate: f64, periods: u32) -> Result<(), ExciteError> {
        for row in csv_rows(&self.trajectory, rate, periods) {
            let dof = self.limits.len();
            for (i, l) in self.limits.iter().enumerate() {
                let (q, qd) = (row[1 + i], row[1 + dof + i]);
                let name = || layout.coordinates[i].name.clone();
                if !(q >= l.min && q <= l.max) {
                    let limit = if q < l.min { l.min } else { l.max };
                    return Err(ExciteError::LimitBroken { what: "range", name: name(), t: row[0], value: q, limit });
                }
                if qd.is_nan() || qd.abs() > l.max_velocity {
                    return Err(ExciteError::LimitBroken {
                        what: "velocity",
                        name: name(),
                        t: row[0],
                        value: qd,
                        limit: l.max_velocity,
                    });
                }
                let qdd = row[1 + 2 * dof + i];
                if let Some(limit) = l.max_acceleration {
                    if qdd.is_nan() || qdd.abs() > limit {
                        return Err(ExciteError::LimitBroken {
                            what: "acceleration",
                            name: name(),
                            t: row[0],
                            value: qdd,
                            limit,
                        });
                    }
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excite_with_the_defaults_keeps_the_limits() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated/layouts/elbow.yaml");
        let layout = crate::Layout::from_file(path).unwrap();
        let model = Model::new(&layout);
        let options = Options { size: layout.default_size, evaluations: 50, ..Default::default() };
        let found = excite(&model, &options).unwrap();
        assert!(found.condition_number <= found.initial_condition_number);
        assert_eq!(found.times.len(), 100);
        found.check(&layout, 1000.0, 1).unwrap();
        let (q, qd, qdd) = found.trajectory.eval(0.0);
        assert!(q[0].abs() <= 1.0 && qd[0].abs() < 1e-12 && qdd[0].abs() < 1e-12);
    }

    /// The elbow with hardware limits on its one joint.
    fn limited_elbow(limits: &str) -> Layout {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated/layouts/elbow.yaml");
        let text = std::fs::read_to_string(path).unwrap();
        let text = text.replacen("coordinate: theta4,", &format!("coordinate: theta4, limits: {limits},"), 1);
        assert!(text.contains("limits:"), "the elbow layout's module line changed");
        crate::Layout::from_yaml(&text, "elbow.yaml").unwrap()
    }

    #[test]
    fn joint_limits_are_the_default_range_and_bound_every_other() {
        let layout = limited_elbow("{ lower: -0.5, upper: 1.2, velocity: 0.4 }");
        let options = Options { size: layout.default_size, ..Default::default() };
        let l = &limits(&layout, &options).unwrap()[0];
        assert_eq!((l.min, l.max, l.max_velocity, l.source), (-0.5, 1.2, 0.4, RangeSource::Layout));
        // A wider --range and a faster --max-velocity are cut to the hardware's.
        let wide =
            Options { ranges: vec![("theta4".into(), -2.0, 0.3)], max_velocity: vec![(None, 3.0)], ..options.clone() };
        let l = &limits(&layout, &wide).unwrap()[0];
        assert_eq!((l.min, l.max, l.max_velocity, l.source), (-0.5, 0.3, 0.4, RangeSource::Flag));
        let outside = Options { ranges: vec![("theta4".into(), 1.5, 2.0)], ..options.clone() };
        let e = limits(&layout, &outside).unwrap_err().to_string();
        assert!(e.contains("outside the joint's limits [-0.5, 1.2]"), "{e}");
        // One bound only: the other side keeps the default.
        let layout = limited_elbow("{ upper: 0.2 }");
        let l = &limits(&layout, &options).unwrap()[0];
        assert_eq!((l.min, l.max), (-1.0, 0.2));
        // And the optimized trajectory keeps them.
        let layout = limited_elbow("{ lower: -0.5, upper: 1.2, velocity: 0.4 }");
        let model = Model::new(&layout);
        let found = excite(&model, &Options { evaluations: 30, ..options }).unwrap();
        found.check(&layout, 1000.0, 1).unwrap();
    }
}
