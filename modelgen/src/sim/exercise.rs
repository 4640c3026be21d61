//! Rehabilitation exercises: a YAML description of a joint-space motion,
//! sampled into desired `q_d(t), q̇_d(t), q̈_d(t)`.
//!
//! ```yaml
//! name: elbow_flexion
//! doc: Elbow flexion/extension sweeps, then a reach and a slow oscillation.
//! sample_rate: 100          # [Hz] of the written samples (default 100)
//! control_rate: 1000        # [Hz] of the controller and integrator (default 1000)
//! range_of_motion:          # the patient's safe range per coordinate [rad or m]
//!   theta4: [-0.1, 2.4]
//! poses:                    # named poses, one value per coordinate (in `coordinates` order)
//!   rest: [0, 0, 0, 0.2, 0, 0, 0]
//!   reach: [0.3, 0.2, 0.6, 1.2, 0, 0, 0]
//! start: rest               # initial pose (default: all zeros)
//! segments:                 # played in order, each from where the last ended
//!   - sweep: { coordinate: theta4, to: 1.5, duration: 2, repetitions: 2 }   # min-jerk out and back
//!   - reach: { to: reach, duration: 1.5, repetitions: 1 }                   # min-jerk out and back
//!   - sinusoid: { coordinate: theta3, amplitude: 0.3, frequency: 0.5, cycles: 2 }
//!   - hold: { duration: 0.5 }
//!   - fourier: { period: 10, periods: 1, coefficients: { theta4: { q0: 0.5, a: [0.2], b: [0.0] } } }
//! patient_force: { point: T, force: [0, 0, -5] }   # [N], ground frame, at an interaction point
//! ```
//!
//! The patient force is constant, in the ground frame, and acts at one of the
//! layout's `interaction_points` (any other point is an error at the
//! `point:` key). Where it acts depends on the mode (see [`crate::sim`]):
//! `impedance` applies it to the plant (the patient pushing against the
//! assisting springs); `kinematic` includes its `−JᵀΓ` in the replayed
//! torques; `computed-torque` ignores it unless the run asks for it as a
//! disturbance (`Options::disturbance`, the CLI's `--disturbance`), which the
//! controller does not know about.
//!
//! Minimum-jerk legs follow `s(τ) = 10τ³ − 15τ⁴ + 6τ⁵` (rest to rest). A
//! sinusoid is `q = c + A sin(2π f t)` about the pose it starts from, for whole
//! cycles, so it ends where it began. A `fourier` segment is a finite Fourier
//! series per listed coordinate for whole periods, as `modelgen excite` writes
//! it (see [`super::fourier_segment`]). Every sampled pose is checked against
//! `range_of_motion`.
//!
//! Every number is checked where it is read (file:line:column in the error):
//! coordinates (poses, targets, amplitudes, ranges) finite and within
//! ±[`MAX_POSITION`]; durations, rates and frequencies positive and finite,
//! `control_rate` at most [`MAX_RATE`], a sinusoid's frequency at most half the
//! control rate (so the integrator resolves it); the patient force finite and
//! each component within ±[`MAX_FORCE`]. The total work is bounded separately,
//! before a simulation starts (see [`crate::Limits`]).

use super::fourier_segment::{Context, RawFourier};
use crate::error::{closest, Error, Result, Site};
use crate::excite::fourier::Series;
use crate::layout::locate::Locations;
use crate::layout::Layout;
use serde::Deserialize;
use std::collections::BTreeMap;

/// Largest magnitude of a coordinate an exercise writes [rad or m].
pub const MAX_POSITION: f64 = 1e3;
/// Largest control rate \[Hz\].
pub const MAX_RATE: f64 = 1e6;
/// Largest magnitude of a patient force component \[N\].
pub const MAX_FORCE: f64 = 1e6;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawExercise {
    name: String,
    #[serde(default)]
    doc: String,
    #[serde(default)]
    sample_rate: Option<f64>,
    #[serde(default)]
    control_rate: Option<f64>,
    #[serde(default)]
    range_of_motion: BTreeMap<String, [f64; 2]>,
    #[serde(default)]
    poses: BTreeMap<String, Vec<f64>>,
    #[serde(default)]
    start: Option<String>,
    /// Each item is a one-key mapping `{sweep: {…}}` (serde_yaml would want tags).
    #[serde(with = "serde_yaml::with::singleton_map_recursive")]
    segments: Vec<RawSegment>,
    #[serde(default)]
    patient_force: Option<RawForce>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "lowercase")]
enum RawSegment {
    Sweep {
        coordinate: String,
        to: f64,
        duration: f64,
        #[serde(default = "one")]
        repetitions: u32,
    },
    Reach {
        to: String,
        duration: f64,
        #[serde(default = "one")]
        repetitions: u32,
    },
    Sinusoid {
        coordinate: String,
        amplitude: f64,
        frequency: f64,
        #[serde(default = "one")]
        cycles: u32,
    },
    Hold {
        duration: f64,
    },
    Fourier(RawFourier),
}

fn one() -> u32 {
    1
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawForce {
    point: String,
    force: [f64; 3],
}

/// One piece of motion, from the pose where the previous one ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Segment {
    /// Min-jerk to `to` and back, `repetitions` times; `duration` per leg \[s\].
    MinJerk {
        /// Target pose (all coordinates).
        to: Vec<f64>,
        /// Seconds per leg.
        duration: f64,
        /// Out-and-back repetitions.
        repetitions: u32,
    },
    /// `q_c = c + A sin(2π f t)` on one coordinate for whole cycles.
    Sinusoid {
        /// Coordinate index.
        coordinate: usize,
        /// Amplitude \[rad or m\].
        amplitude: f64,
        /// Frequency \[Hz\].
        frequency: f64,
        /// Number of cycles.
        cycles: u32,
    },
    /// Stay still \[s\].
    Hold(f64),
    /// A finite Fourier series per listed coordinate (the others hold
    /// still), absolute, for whole periods.
    Fourier {
        /// `(coordinate index, series)`.
        series: Vec<(usize, Series)>,
        /// Period \[s\].
        period: f64,
        /// Number of periods.
        periods: u32,
    },
}

/// A validated exercise.
#[derive(Debug, Clone, PartialEq)]
pub struct Exercise {
    /// Its name.
    pub name: String,
    /// What it is.
    pub doc: String,
    /// Written samples per second.
    pub sample_rate: f64,
    /// Controller and integrator steps per second.
    pub control_rate: f64,
    /// Initial pose.
    pub start: Vec<f64>,
    /// The motion.
    pub segments: Vec<Segment>,
    /// Safe range per coordinate, `(low, high)`.
    pub range: Vec<(f64, f64)>,
    /// A constant patient force at a point: `(point index, force [N])`.
    pub patient_force: Option<(usize, [f64; 3])>,
}

/// The desired motion at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct Desired {
    /// `q_d`.
    pub q: Vec<f64>,
    /// `q̇_d`.
    pub qd: Vec<f64>,
    /// `q̈_d`.
    pub qdd: Vec<f64>,
}

impl Exercise {
    /// Reads and validates an exercise for `layout`; `file` names it in errors.
    pub fn from_yaml(text: &str, file: &str, layout: &Layout) -> Result<Exercise> {
        let text = crate::layout::strip_bom(text);
        let at = Locations::index(text);
        let site = |path: &str| {
            let (line, column) = at.find(path);
            Site { file: file.to_string(), line, column, path: path.to_string() }
        };
        let de = serde_yaml::Deserializer::from_str(text);
        let raw: RawExercise = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            let (line, column) = inner.location().map(|l| (l.line(), l.column())).unwrap_or_else(|| at.find(&path));
            Error::Yaml {
                site: Site { file: file.into(), line, column, path },
                message: inner.to_string().split(" at line ").next().unwrap_or_default().to_string(),
                hint: "see the exercise format in modelgen/src/sim/exercise.rs or generated/exercises/".into(),
            }
        })?;
        let invalid = |path: &str, expected: &str, found: String, hint: &str| Error::Invalid {
            site: site(path),
            expected: expected.into(),
            found,
            hint: hint.into(),
        };
        let names: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
        let coordinate = |path: &str, name: &str| {
            names.iter().position(|n| *n == name).ok_or_else(|| Error::Unknown {
                site: site(path),
                what: "coordinate",
                name: name.into(),
                known: names.join(", "),
                hint: closest(name, names.iter().copied())
                    .map(|k| format!("did you mean `{k}`?"))
                    .unwrap_or_else(|| "use the layout's coordinate names".into()),
            })
        };
        let dof = layout.dof();
        let mut range = vec![(f64::NEG_INFINITY, f64::INFINITY); dof];
        for (name, [lo, hi]) in &raw.range_of_motion {
            let path = format!("range_of_motion.{name}");
            let i = coordinate(&path, name)?;
            if !(lo.is_finite() && hi.is_finite() && lo < hi && lo.abs() <= MAX_POSITION && hi.abs() <= MAX_POSITION) {
                return Err(invalid(
                    &path,
                    &format!("[low, high] with low < high, finite, within ±{MAX_POSITION}"),
                    format!("[{lo}, {hi}]"),
                    "write e.g. [-0.5, 2.0]",
                ));
            }
            range[i] = (*lo, *hi);
        }
        let mut poses = BTreeMap::new();
        for (name, values) in &raw.poses {
            let path = format!("poses.{name}");
            if values.len() != dof || values.iter().any(|v| !(v.is_finite() && v.abs() <= MAX_POSITION)) {
                return Err(invalid(
                    &path,
                    &format!("{dof} finite values within ±{MAX_POSITION}, one per coordinate ({})", names.join(", ")),
                    format!("{values:?}"),
                    "list one value per coordinate",
                ));
            }
            poses.insert(name.clone(), values.clone());
        }
        let pose = |path: &str, name: &str| {
            poses.get(name).cloned().ok_or_else(|| {
                let known: Vec<&str> = poses.keys().map(String::as_str).collect();
                Error::Unknown {
                    site: site(path),
                    what: "pose",
                    name: name.into(),
                    known: known.join(", "),
                    hint: closest(name, known.iter().copied())
                        .map(|k| format!("did you mean `{k}`?"))
                        .unwrap_or_else(|| "define it under `poses:`".into()),
                }
            })
        };
        let start = match &raw.start {
            Some(name) => pose("start", name)?,
            None => vec![0.0; dof],
        };
        let positive = |path: &str, v: f64, what: &str| {
            if v > 0.0 && v.is_finite() {
                Ok(v)
            } else {
                Err(invalid(path, &format!("a positive {what}"), format!("{v}"), "use a positive, finite number"))
            }
        };
        let coordinate_value = |path: &str, v: f64, what: &str| {
            if v.is_finite() && v.abs() <= MAX_POSITION {
                Ok(v)
            } else {
                Err(invalid(
                    path,
                    &format!("a finite {what} within ±{MAX_POSITION} [rad or m]"),
                    format!("{v}"),
                    "joint coordinates are in radians or metres",
                ))
            }
        };
        let control_rate = positive("control_rate", raw.control_rate.unwrap_or(1000.0), "rate [Hz]")?;
        if control_rate > MAX_RATE {
            return Err(invalid(
                "control_rate",
                &format!("a control rate of at most {MAX_RATE:e} Hz"),
                format!("{control_rate}"),
                "1000 Hz resolves the arm's dynamics",
            ));
        }
        let mut segments = Vec::new();
        // Every segment ends where it began (legs go out and back, sinusoids run
        // whole cycles), so each starts from the start pose.
        let current = start.clone();
        for (k, s) in raw.segments.iter().enumerate() {
            let path = format!("segments[{k}]");
            let seg = match s {
                RawSegment::Sweep { coordinate: c, to, duration, repetitions } => {
                    let i = coordinate(&format!("{path}.sweep.coordinate"), c)?;
                    let mut target = current.clone();
                    target[i] = coordinate_value(&format!("{path}.sweep.to"), *to, "target")?;
                    Segment::MinJerk {
                        to: target,
                        duration: positive(&format!("{path}.sweep.duration"), *duration, "duration [s]")?,
                        repetitions: *repetitions,
                    }
                }
                RawSegment::Reach { to, duration, repetitions } => Segment::MinJerk {
                    to: pose(&format!("{path}.reach.to"), to)?,
                    duration: positive(&format!("{path}.reach.duration"), *duration, "duration [s]")?,
                    repetitions: *repetitions,
                },
                RawSegment::Sinusoid { coordinate: c, amplitude, frequency, cycles } => {
                    let fpath = format!("{path}.sinusoid.frequency");
                    let frequency = positive(&fpath, *frequency, "frequency [Hz]")?;
                    if frequency > control_rate / 2.0 {
                        return Err(invalid(
                            &fpath,
                            &format!("a frequency of at most half the control rate, {} Hz", control_rate / 2.0),
                            format!("{frequency}"),
                            "lower the frequency, or raise `control_rate`",
                        ));
                    }
                    Segment::Sinusoid {
                        coordinate: coordinate(&format!("{path}.sinusoid.coordinate"), c)?,
                        amplitude: coordinate_value(&format!("{path}.sinusoid.amplitude"), *amplitude, "amplitude")?,
                        frequency,
                        cycles: *cycles,
                    }
                }
                RawSegment::Hold { duration } => {
                    Segment::Hold(positive(&format!("{path}.hold.duration"), *duration, "duration [s]")?)
                }
                RawSegment::Fourier(raw) => {
                    let cx = Context {
                        site: &site,
                        coordinate: &coordinate,
                        names: &names,
                        control_rate,
                        current: &current,
                        range: &range,
                    };
                    let (series, period, periods) = raw.validate(&format!("{path}.fourier"), &cx)?;
                    Segment::Fourier { series, period, periods }
                }
            };
            // The extreme poses of the segment must be within range.
            let extremes: Vec<Vec<f64>> = match &seg {
                Segment::MinJerk { to, .. } => vec![to.clone()],
                Segment::Sinusoid { coordinate, amplitude, .. } => {
                    let (mut a, mut b) = (current.clone(), current.clone());
                    a[*coordinate] += amplitude;
                    b[*coordinate] -= amplitude;
                    vec![a, b]
                }
                // Checked on a grid where read.
                Segment::Hold(_) | Segment::Fourier { .. } => vec![],
            };
            for pose in extremes.iter().chain(std::iter::once(&current)) {
                for (i, (&v, &(lo, hi))) in pose.iter().zip(&range).enumerate() {
                    if v < lo - 1e-12 || v > hi + 1e-12 {
                        return Err(invalid(
                            &path,
                            &format!("poses within the range of motion of `{}`, [{lo}, {hi}]", names[i]),
                            format!("{v} for `{}`", names[i]),
                            "reduce the motion, or widen `range_of_motion` if the patient's range allows it",
                        ));
                    }
                }
            }
            segments.push(seg);
        }
        let patient_force = match &raw.patient_force {
            None => None,
            Some(f) => {
                let point = layout.point(&f.point).ok_or_else(|| {
                    let known: Vec<&str> = layout.points.iter().map(|p| p.name.as_str()).collect();
                    Error::Unknown {
                        site: site("patient_force.point"),
                        what: "point",
                        name: f.point.clone(),
                        known: known.join(", "),
                        hint: "name one of the layout's points".into(),
                    }
                })?;
                // Only an interaction point has the Jacobian rows Σ JᵀΓ is built
                // from: a force anywhere else would be silently dropped.
                if !layout.interaction_points.contains(&point) {
                    let known: Vec<&str> =
                        layout.interaction_points.iter().map(|&p| layout.points[p].name.as_str()).collect();
                    return Err(invalid(
                        "patient_force.point",
                        &if known.is_empty() {
                            "an interaction point (the layout has none)".to_string()
                        } else {
                            format!("one of the layout's interaction points ({})", known.join(", "))
                        },
                        format!("`{}`, which is not one", f.point),
                        "name a point listed in the layout's `interaction_points`, or add it there",
                    ));
                }
                for (i, v) in f.force.iter().enumerate() {
                    if !(v.is_finite() && v.abs() <= MAX_FORCE) {
                        return Err(invalid(
                            &format!("patient_force.force[{i}]"),
                            &format!("a finite force component within ±{MAX_FORCE:e} N"),
                            format!("{v}"),
                            "the patient's force is in newtons, ground frame, e.g. [0, 0, -5]",
                        ));
                    }
                }
                Some((point, f.force))
            }
        };
        let sample_rate = positive("sample_rate", raw.sample_rate.unwrap_or(100.0), "rate [Hz]")?;
        Ok(Exercise { name: raw.name, doc: raw.doc, sample_rate, control_rate, start, segments, range, patient_force })
    }

    /// Total duration \[s\].
    pub fn duration(&self) -> f64 {
        self.segments.iter().map(segment_duration).sum()
    }

    /// The desired motion at time `t` \[s\] (clamped to the exercise).
    pub fn desired(&self, t: f64) -> Desired {
        let n = self.start.len();
        let mut rest = t.max(0.0);
        for seg in &self.segments {
            let d = segment_duration(seg);
            if rest <= d {
                return sample(seg, &self.start, rest);
            }
            rest -= d;
        }
        Desired { q: self.start.clone(), qd: vec![0.0; n], qdd: vec![0.0; n] }
    }
}

fn segment_duration(seg: &Segment) -> f64 {
    match seg {
        Segment::MinJerk { duration, repetitions, .. } => 2.0 * duration * f64::from(*repetitions),
        Segment::Sinusoid { frequency, cycles, .. } => f64::from(*cycles) / frequency,
        Segment::Hold(d) => *d,
        Segment::Fourier { period, periods, .. } => period * f64::from(*periods),
    }
}

fn sample(seg: &Segment, from: &[f64], t: f64) -> Desired {
    let n = from.len();
    match seg {
        Segment::MinJerk { to, duration, .. } => {
            let leg = (t / duration).floor();
            let tau = (t - leg * duration) / duration;
            let outward = (leg as u64).is_multiple_of(2);
            let (s, sd, sdd) = min_jerk(tau.clamp(0.0, 1.0));
            let sign = if outward { 1.0 } else { -1.0 };
            let base: Vec<f64> = if outward { from.to_vec() } else { to.clone() };
            let mut d = Desired { q: base.clone(), qd: vec![0.0; n], qdd: vec![0.0; n] };
            for i in 0..n {
                let delta = (to[i] - from[i]) * sign;
                d.q[i] = base[i] + delta * s;
                d.qd[i] = delta * sd / duration;
                d.qdd[i] = delta * sdd / (duration * duration);
            }
            d
        }
        Segment::Sinusoid { coordinate, amplitude, frequency, .. } => {
            let w = 2.0 * std::f64::consts::PI * frequency;
            let mut d = Desired { q: from.to_vec(), qd: vec![0.0; n], qdd: vec![0.0; n] };
            d.q[*coordinate] += amplitude * (w * t).sin();
            d.qd[*coordinate] = amplitude * w * (w * t).cos();
            d.qdd[*coordinate] = -amplitude * w * w * (w * t).sin();
            d
        }
        Segment::Hold(_) => Desired { q: from.to_vec(), qd: vec![0.0; n], qdd: vec![0.0; n] },
        Segment::Fourier { series, period, .. } => {
            let w = 2.0 * std::f64::consts::PI / period;
            let mut d = Desired { q: from.to_vec(), qd: vec![0.0; n], qdd: vec![0.0; n] };
            for (i, s) in series {
                (d.q[*i], d.qd[*i], d.qdd[*i]) = s.eval(w, t);
            }
            d
        }
    }
}

/// Minimum-jerk profile `s(τ) = 10τ³ − 15τ⁴ + 6τ⁵` and its first two derivatives in τ.
pub fn min_jerk(tau: f64) -> (f64, f64, f64) {
    let (t2, t3) = (tau * tau, tau * tau * tau);
    (
        10.0 * t3 - 15.0 * t3 * tau + 6.0 * t3 * t2,
        30.0 * t2 - 60.0 * t3 + 30.0 * t2 * t2,
        60.0 * tau - 180.0 * t2 + 120.0 * t3,
    )
}
