//! Bounds on a simulation's work, checked before it starts, and the check that
//! what it computed is finite before anything is written.
//!
//! The work of one run is `duration × control_rate` integrator steps and
//! `duration × sample_rate` written samples; a `simulate` command writes, per
//! size preset and per sample, `4 (1 + dof) + 3 (1 + 3 points) + 6 (1 + dof)`
//! numbers to CSV, estimated at [`BYTES_PER_NUMBER`] bytes each (the longest
//! `f64` Rust prints is 24 characters, plus the comma).

use super::exercise::Exercise;
use super::sample::Sample;
use crate::error::{Error, Result};
use crate::layout::{Layout, Limits};

/// The estimate of one written number's bytes.
pub const BYTES_PER_NUMBER: u64 = 25;

/// Checks that simulating `exercise` on `layout` for `runs` size presets stays
/// within `limits`; `file` names the exercise in the error.
pub fn check_work(exercise: &Exercise, layout: &Layout, runs: usize, limits: &Limits, file: &str) -> Result<()> {
    let duration = exercise.duration();
    let count = |rate: f64| {
        let n = duration * rate;
        // Rounded up; a non-finite or huge product saturates, and is over any limit.
        if n.is_finite() && n < u64::MAX as f64 {
            n.ceil() as u64 + 1
        } else {
            u64::MAX
        }
    };
    let over = |what, count: u64, limit: usize, field| {
        if count > limit as u64 {
            Err(Error::TooMuchWork { file: file.to_string(), what, count, limit, field })
        } else {
            Ok(())
        }
    };
    over("integrator steps", count(exercise.control_rate), limits.max_sim_steps, "max_sim_steps")?;
    let samples = count(exercise.sample_rate.min(exercise.control_rate));
    over("written samples per size", samples, limits.max_samples, "max_samples")?;
    let (dof, points) = (layout.dof() as u64, layout.points.len() as u64);
    // grasp.csv: t, the grasp quantities, the grip needed and two slip flags.
    let grasp = if layout.grasp.is_some() { 3 + super::grip::GRASP_COLUMNS.len() as u64 } else { 0 };
    let numbers = 4 * (1 + dof) + 3 * (1 + 3 * points) + 6 * (1 + dof) + grasp;
    let bytes = samples.saturating_mul(numbers).saturating_mul(BYTES_PER_NUMBER).saturating_mul(runs as u64);
    over("bytes of CSV output", bytes, limits.max_output_bytes, "max_output_bytes")
}

/// The first non-finite number of `sample`, as an error naming the quantity,
/// the time and the state it was computed at.
pub fn check_sample(layout: &Layout, sample: &Sample) -> Result<()> {
    let coords = |i: usize| layout.coordinates[i].name.as_str();
    let mut quantities: Vec<(String, f64)> = Vec::new();
    for (what, v) in [("q", &sample.q), ("q̇", &sample.qd), ("q̈", &sample.qdd), ("desired q", &sample.q_desired)] {
        quantities.extend(v.iter().enumerate().map(|(i, &x)| (format!("{what} of `{}`", coords(i)), x)));
    }
    let parts = ["inertial", "Coriolis", "gravity", "friction", "external", "total"];
    for (k, part) in parts.iter().enumerate() {
        let torque = &sample.torque[k];
        quantities
            .extend(torque.iter().enumerate().map(|(i, &x)| (format!("the {part} torque of `{}`", coords(i)), x)));
    }
    for (p, values) in sample.points.iter().enumerate() {
        for (k, &x) in values.iter().enumerate() {
            let what = ["position", "velocity", "acceleration"][k / 3];
            quantities
                .push((format!("the {what} of point `{}` ({})", layout.points[p].name, ["x", "y", "z"][k % 3]), x));
        }
    }
    if let Some(g) = &sample.grasp {
        for (name, x) in super::grip::GRASP_COLUMNS.iter().zip(g.values()) {
            quantities.push((format!("grasp quantity {name}"), x));
        }
    }
    match quantities.into_iter().find(|(_, x)| !x.is_finite()) {
        None => Ok(()),
        Some((quantity, value)) => Err(Error::NonFinite {
            quantity: format!("the simulation's {quantity}"),
            value,
            at: format!(" at t = {:.4} s (q = {:?})", sample.t, sample.q),
            cause: "it overflowed: check the exercise's targets, amplitudes and frequencies, and the layout's parameter values (a zero or huge mass or length?)".into(),
        }),
    }
}

/// `xy` thinned to at most `max` points, evenly by index, the first and last kept.
pub fn decimate(xy: Vec<(f64, f64)>, max: usize) -> Vec<(f64, f64)> {
    let n = xy.len();
    if n <= max || max < 2 {
        return xy;
    }
    (0..max).map(|k| xy[k * (n - 1) / (max - 1)]).collect()
}

#[cfg(test)]
mod tests {
    use super::{check_sample, check_work, decimate};
    use crate::layout::{Layout, Limits};
    use crate::sim::{Exercise, Sample};

    /// Every number of a sample, made NaN or infinite in turn, is named.
    #[test]
    fn every_non_finite_sample_value_is_named() {
        let layout = Layout::default_layout();
        let (dof, n) = (layout.dof(), layout.points.len());
        let sample = Sample {
            t: 0.25,
            q_desired: vec![0.0; dof],
            q: vec![0.0; dof],
            qd: vec![0.0; dof],
            qdd: vec![0.0; dof],
            points: vec![[0.0; 9]; n],
            torque: std::array::from_fn(|_| vec![0.0; dof]),
            grasp: None,
        };
        check_sample(&layout, &sample).unwrap();
        let mut cases = 0;
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in 0..dof {
                for k in 0..10 {
                    let mut s = sample.clone();
                    match k {
                        0 => s.q[i] = bad,
                        1 => s.qd[i] = bad,
                        2 => s.qdd[i] = bad,
                        3 => s.q_desired[i] = bad,
                        _ => s.torque[k - 4][i] = bad,
                    }
                    let m = check_sample(&layout, &s).unwrap_err().to_string();
                    let coord = &layout.coordinates[i].name;
                    assert!(m.contains(&format!("`{coord}`")) && m.contains("t = 0.2500 s"), "{m}");
                    cases += 1;
                }
            }
            for p in 0..n {
                for c in 0..9 {
                    let mut s = sample.clone();
                    s.points[p][c] = bad;
                    let m = check_sample(&layout, &s).unwrap_err().to_string();
                    assert!(m.contains(&format!("point `{}`", layout.points[p].name)), "{m}");
                    cases += 1;
                }
            }
        }
        assert!(cases > 500);
    }

    #[test]
    fn work_over_each_limit_is_refused_before_it_starts() {
        let layout = Layout::default_layout();
        let text = |d: &str, s: &str, c: &str| {
            format!("name: h\nsample_rate: {s}\ncontrol_rate: {c}\nsegments:\n  - hold: {{ duration: {d} }}\n")
        };
        let ex = |t: String| Exercise::from_yaml(&t, "e.yaml", &layout).unwrap();
        let limits = Limits::default();
        check_work(&ex(text("10", "100", "1000")), &layout, 3, &limits, "e.yaml").unwrap();
        for (t, runs, field) in [
            (text("1e308", "100", "1000"), 1, "max_sim_steps"),
            (text("1001", "100", "1000"), 1, "max_sim_steps"),
            (text("500", "1000", "1000"), 1, "max_samples"),
            (text("100", "1000", "1000"), 3, "max_output_bytes"),
        ] {
            let m = check_work(&ex(t.clone()), &layout, runs, &limits, "e.yaml").unwrap_err().to_string();
            assert!(m.starts_with("e.yaml: the simulation needs") && m.contains(field), "{t}: {m}");
        }
    }

    #[test]
    fn decimation_keeps_the_ends_and_the_bound() {
        for n in [0usize, 1, 2, 3, 10, 999, 1000, 1001, 12_345] {
            for max in [2usize, 3, 7, 1000] {
                let xy: Vec<(f64, f64)> = (0..n).map(|i| (i as f64, 0.0)).collect();
                let out = decimate(xy.clone(), max);
                assert!(out.len() <= max.max(n.min(max)), "{n} {max}");
                assert_eq!(out.len(), n.min(max), "{n} {max}");
                if n > 0 {
                    assert_eq!(out.first(), xy.first());
                    assert_eq!(out.last(), xy.last());
                }
                assert!(out.windows(2).all(|w| w[0].0 < w[1].0), "increasing, no repeats: {n} {max}");
            }
        }
    }
}
