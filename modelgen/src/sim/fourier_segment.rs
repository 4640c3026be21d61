//! The `fourier` segment of an exercise: a finite Fourier series per listed
//! coordinate (see [`crate::excite::fourier`]), for whole periods, as
//! `modelgen excite` writes it.
//!
//! ```yaml
//! segments:
//!   - fourier:
//!       period: 10          # [s]
//!       periods: 2          # whole periods (default 1)
//!       coefficients:       # per coordinate; unlisted ones hold still
//!         theta1: { q0: 0.1, a: [0.2, -0.1], b: [0.05, 0.3] }   # a, b: [rad/s or m/s]
//! ```
//!
//! `q(t)` is absolute, and must start where the segment begins (the pose the
//! previous segments end at, within 1e-9): the series' `q(0) = q0 − Σ b_k/(k ω)`.
//! As whole periods it ends there too. Checked where read: the period positive
//! and finite; `periods` at least 1; `a` and `b` of one length from 1 to
//! [`MAX_HARMONICS`](crate::excite::MAX_HARMONICS); every number finite and
//! within ±[`MAX_POSITION`]; the highest harmonic `H / period` at most half
//! the control rate; and the motion within `range_of_motion` on a grid of 64
//! points per period per harmonic.

use super::exercise::MAX_POSITION;
use crate::error::{Error, Result, Site};
use crate::excite::fourier::Series;
use crate::excite::MAX_HARMONICS;
use serde::Deserialize;
use std::collections::BTreeMap;

/// One coordinate's series as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSeries {
    q0: f64,
    a: Vec<f64>,
    b: Vec<f64>,
}

/// The segment as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawFourier {
    period: f64,
    #[serde(default = "one")]
    periods: u32,
    coefficients: BTreeMap<String, RawSeries>,
}

fn one() -> u32 {
    1
}

/// What the validation needs from the exercise being read.
pub(super) struct Context<'a> {
    /// The site of a key path.
    pub site: &'a dyn Fn(&str) -> Site,
    /// The index of a coordinate named at a key path.
    pub coordinate: &'a dyn Fn(&str, &str) -> Result<usize>,
    /// Coordinate names.
    pub names: &'a [&'a str],
    /// The control rate \[Hz\].
    pub control_rate: f64,
    /// Where the segment begins.
    pub current: &'a [f64],
    /// The range of motion per coordinate.
    pub range: &'a [(f64, f64)],
}

/// A validated `fourier` segment: `(coordinate, series)` pairs, the period
/// \[s\] and the number of periods.
pub(super) type Validated = (Vec<(usize, Series)>, f64, u32);

impl RawFourier {
    /// Validates the segment at key path `path` (`segments[k].fourier`).
    pub(super) fn validate(&self, path: &str, cx: &Context<'_>) -> Result<Validated> {
        let invalid = |p: &str, expected: String, found: String, hint: &str| Error::Invalid {
            site: (cx.site)(p),
            expected,
            found,
            hint: hint.into(),
        };
        let period = self.period;
        if !(period.is_finite() && period > 0.0) {
            return Err(invalid(
                &format!("{path}.period"),
                "a positive period [s]".into(),
                format!("{period}"),
                "use a positive, finite number",
            ));
        }
        if self.periods == 0 {
            return Err(invalid(
                &format!("{path}.periods"),
                "at least 1 period".into(),
                "0".into(),
                "leave it out for one period",
            ));
        }
        if self.coefficients.is_empty() {
            return Err(invalid(
                &format!("{path}.coefficients"),
                "a series for at least one coordinate".into(),
                "none".into(),
                "write e.g. `theta1: { q0: 0, a: [0.1], b: [0] }`",
            ));
        }
        let mut out = Vec::new();
        for (name, raw) in &self.coefficients {
            let at = format!("{path}.coefficients.{name}");
            let i = (cx.coordinate)(&at, name)?;
            let h = raw.a.len();
            if h == 0 || h > MAX_HARMONICS || raw.b.len() != h {
                return Err(invalid(
                    &at,
                    format!("`a` and `b` of one length, 1 to {MAX_HARMONICS} harmonics"),
                    format!("{} values in `a` and {} in `b`", raw.a.len(), raw.b.len()),
                    "give one `a` and one `b` per harmonic k = 1..H",
                ));
            }
            for (key, values) in [("q0", std::slice::from_ref(&raw.q0)), ("a", &raw.a[..]), ("b", &raw.b[..])] {
                if let Some((k, v)) =
                    values.iter().enumerate().find(|(_, v)| !(v.is_finite() && v.abs() <= MAX_POSITION))
                {
                    let p = if key == "q0" { format!("{at}.q0") } else { format!("{at}.{key}[{k}]") };
                    return Err(invalid(
                        &p,
                        format!("a finite number within ±{MAX_POSITION}"),
                        format!("{v}"),
                        "q0 is in rad (m), a and b in rad/s (m/s)",
                    ));
                }
            }
            let highest = h as f64 / period;
            if highest > cx.control_rate / 2.0 {
                return Err(invalid(
                    &format!("{path}.period"),
                    format!(
                        "a period of at least {} s, so that the highest harmonic ({h} / period) is at most half the control rate",
                        2.0 * h as f64 / cx.control_rate
                    ),
                    format!("{period}"),
                    "lengthen the period, use fewer harmonics, or raise `control_rate`",
                ));
            }
            let series = Series { q0: raw.q0, a: raw.a.clone(), b: raw.b.clone() };
            let omega = 2.0 * std::f64::consts::PI / period;
            let (q_start, _, _) = series.eval(omega, 0.0);
            let here = cx.current[i];
            if (q_start - here).abs() > 1e-9 * here.abs().max(1.0) {
                return Err(invalid(
                    &format!("{at}.q0"),
                    format!("a series that starts where the segment begins, `{name}` = {here}"),
                    format!("q({name}) = {q_start} at the segment's start"),
                    &format!(
                        "set q0 to {:?}, or start the exercise at the series' first pose",
                        raw.q0 + here - q_start
                    ),
                ));
            }
            let (lo, hi) = cx.range[i];
            let grid = 64 * h;
            for j in 0..grid {
                let t = j as f64 * period / grid as f64;
                let (q, _, _) = series.eval(omega, t);
                if !(q >= lo - 1e-12 && q <= hi + 1e-12 && q.abs() <= MAX_POSITION) {
                    return Err(invalid(
                        &at,
                        format!("a motion within the range of motion of `{}`, [{lo}, {hi}]", cx.names[i]),
                        format!("{q} at t = {t} s"),
                        "reduce the amplitudes, or widen `range_of_motion` if the patient's range allows it",
                    ));
                }
            }
            out.push((i, series));
        }
        Ok((out, period, self.periods))
    }
}
