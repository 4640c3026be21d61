//! From measured samples to the states and torques the least squares use:
//! zero-phase low-pass filtering, differentiation and decimation — the
//! "parallel filtering and decimation" of Gautier (1997).
//!
//! - The measured q (and q̇ / q̈ where measured) go through a second-order
//!   Butterworth low-pass at `cutoff` run forward then backward (`filtfilt`:
//!   zero phase, fourth-order magnitude, −6 dB at the cut-off), the signal
//!   padded at both ends by its odd reflection over three cut-off periods so
//!   the start-up transient falls outside it.
//! - q̇ and q̈ that the file does not have are central differences of the
//!   filtered q (of the filtered q̇ for q̈ when q̇ is measured).
//! - The states are kept at an intermediate rate of at least
//!   [`INTERMEDIATE_PER_CUTOFF`] samples per cut-off period. There the caller
//!   evaluates the regressor and filters its columns with the cut-off filter
//!   at that rate, and τ goes through the very same filter ([`like_torque`]),
//!   so that both sides of `τ = Y_B β` went through it once — which matters
//!   where `Y_B` is sharper than the motion (the Coulomb columns at a
//!   velocity reversal, which are computed from every sample).
//! - [`States::keep`] then drops the first and last two cut-off periods
//!   (where the differences and the filter's ends are poor) and keeps about
//!   2.5 samples per cut-off period, so consecutive residuals are nearly
//!   uncorrelated, as the standard deviations of the least squares assume.

use super::data::Measurements;
use biquad::{Biquad, Coefficients, DirectForm2Transposed, ToHertz, Type, Q_BUTTERWORTH_F64};

/// The cut-off when none is given \[Hz\]: far above the 0.1–2 Hz of
/// rehabilitation motions and excitation trajectories, low enough that the
/// twice-differentiated encoder noise stays small.
pub const DEFAULT_CUTOFF: f64 = 10.0;

/// The sampling rate must be at least this many times the cut-off.
pub const MIN_RATE_PER_CUTOFF: f64 = 5.0;

/// Samples kept per cut-off period by the default decimation.
const KEPT_PER_CUTOFF_PERIOD: f64 = 2.5;

/// Samples per cut-off period at which the regressor is evaluated and filtered.
pub const INTERMEDIATE_PER_CUTOFF: f64 = 10.0;

/// The anti-alias filter before thinning τ to the intermediate rate, in cut-offs.
const ANTI_ALIAS_PER_CUTOFF: f64 = 3.0;

/// How the samples are filtered and thinned.
#[derive(Debug, Clone, Copy)]
pub struct Filtering {
    /// The low-pass cut-off \[Hz\].
    pub cutoff: f64,
    /// Keep every `decimation`-th sample (`None`: the default of the module docs).
    pub decimation: Option<usize>,
}

impl Default for Filtering {
    fn default() -> Self {
        Filtering { cutoff: DEFAULT_CUTOFF, decimation: None }
    }
}

/// Filtered and differentiated samples at the intermediate rate, one row per
/// sample, and which of them the least squares keep.
#[derive(Debug, Clone, Default)]
pub struct States {
    /// The intermediate sampling rate \[Hz\].
    pub rate: f64,
    /// The cut-off \[Hz\].
    pub cutoff: f64,
    /// Indices of the rows the least squares use.
    pub keep: Vec<usize>,
    /// Time \[s\].
    pub t: Vec<f64>,
    /// `q[k]`: all coordinates at kept sample `k`.
    pub q: Vec<Vec<f64>>,
    /// Rates.
    pub qd: Vec<Vec<f64>>,
    /// Accelerations.
    pub qdd: Vec<Vec<f64>>,
    /// Filtered torques.
    pub tau: Vec<Vec<f64>>,
    /// The decimation from the file's rate to the kept samples.
    pub decimation: usize,
    /// The file's rate \[Hz\].
    pub full_rate: f64,
    /// Every `thinning`-th sample of the file is a row here.
    pub thinning: usize,
    /// `qd_full[c]`: the rate of coordinate `c` at every sample of the file,
    /// for the regressor's discontinuous columns (see [`like_torque`]).
    pub qd_full: Vec<Vec<f64>>,
}

/// What τ goes through, for a signal `x` at the file's `rate`: anti-aliased
/// for the intermediate rate by a filter at three cut-offs (transparent below
/// the cut-off), thinned to every `thinning`-th sample, then the cut-off
/// filter at the intermediate rate — the filter `identify::stack` applies to
/// the regressor's columns. The Coulomb columns `sign(q̇)` (or a sharp
/// `tanh(q̇ / ε)`) go through it too, from every sample of the file: evaluated
/// only at the intermediate rate, their steps would land up to one
/// intermediate step off.
pub fn like_torque(x: &[f64], rate: f64, thinning: usize, cutoff: f64) -> Vec<f64> {
    let smooth = if thinning > 1 { filtfilt(x, rate, ANTI_ALIAS_PER_CUTOFF * cutoff) } else { x.to_vec() };
    let thin: Vec<f64> = smooth.iter().step_by(thinning).copied().collect();
    filtfilt(&thin, rate / thinning as f64, cutoff)
}

/// The number of samples a file needs for `filtering` at `rate` to leave
/// `rows` kept states.
pub fn samples_needed(filtering: &Filtering, rate: f64, rows: usize) -> usize {
    2 * edge(filtering.cutoff, rate) + rows * decimation(filtering, rate) + 1
}

fn edge(cutoff: f64, rate: f64) -> usize {
    (2.0 * rate / cutoff).ceil() as usize
}

fn decimation(filtering: &Filtering, rate: f64) -> usize {
    filtering
        .decimation
        .unwrap_or_else(|| ((rate / (KEPT_PER_CUTOFF_PERIOD * filtering.cutoff)).floor() as usize).max(1))
}

/// Applies the module's processing to `m` (its rate at least
/// [`MIN_RATE_PER_CUTOFF`] times the cut-off, checked by the caller).
pub fn states(m: &Measurements, filtering: &Filtering) -> States {
    let step = m.step();
    let rate = 1.0 / step;
    let low = |x: &[f64]| filtfilt(x, rate, filtering.cutoff);
    let n = m.len();
    let dof = m.q.len();
    let mut q = Vec::with_capacity(dof);
    let mut qd = Vec::with_capacity(dof);
    let mut qdd = Vec::with_capacity(dof);
    for c in 0..dof {
        let qc = low(&m.q[c]);
        let qdc = match &m.qd[c] {
            Some(v) => low(v),
            None => difference(&qc, step),
        };
        let qddc = match &m.qdd[c] {
            Some(v) => low(v),
            None if m.qd[c].is_some() => difference(&qdc, step),
            None => second_difference(&qc, step),
        };
        q.push(qc);
        qd.push(qdc);
        qdd.push(qddc);
    }
    let total = decimation(filtering, rate);
    // The intermediate step: a divisor of the total decimation, at least
    // INTERMEDIATE_PER_CUTOFF samples per cut-off period.
    let wanted = ((rate / (INTERMEDIATE_PER_CUTOFF * filtering.cutoff)).floor() as usize).clamp(1, total);
    let first = (1..=wanted).rev().find(|d| total.is_multiple_of(*d)).unwrap_or(1);
    let intermediate = rate / first as f64;
    // τ: anti-aliased for the intermediate rate (a filter transparent below
    // the cut-off), thinned, then the cut-off filter at the intermediate rate
    // — the same filter `stack` applies to the regressor's columns.
    let tau: Vec<Vec<f64>> = m.tau.iter().map(|x| like_torque(x, rate, first, filtering.cutoff)).collect();
    let mut out = States {
        rate: intermediate,
        cutoff: filtering.cutoff,
        decimation: total,
        full_rate: rate,
        thinning: first,
        ..States::default()
    };
    let row = |v: &[Vec<f64>], k: usize| v.iter().map(|x| x[k]).collect::<Vec<_>>();
    for (i, k) in (0..n).step_by(first).enumerate() {
        out.tau.push(row(&tau, i));
        out.t.push(m.t[k]);
        out.q.push(row(&q, k));
        out.qd.push(row(&qd, k));
        out.qdd.push(row(&qdd, k));
    }
    out.qd_full = qd;
    let rows = out.t.len();
    let edge = (edge(filtering.cutoff, rate) / first).min(rows / 2);
    out.keep = (edge..rows - edge).step_by(total / first).collect();
    out
}

/// Zero-phase low-pass of `x` sampled at `rate` (see the module docs).
pub fn filtfilt(x: &[f64], rate: f64, cutoff: f64) -> Vec<f64> {
    let n = x.len();
    if n < 3 {
        return x.to_vec();
    }
    let coefficients = Coefficients::<f64>::from_params(Type::LowPass, rate.hz(), cutoff.hz(), Q_BUTTERWORTH_F64)
        .expect("a cut-off below the Nyquist frequency (checked by the caller)");
    let pad = ((3.0 * rate / cutoff).ceil() as usize).min(n - 1);
    let mut padded = Vec::with_capacity(n + 2 * pad);
    padded.extend((1..=pad).rev().map(|k| 2.0 * x[0] - x[k]));
    padded.extend_from_slice(x);
    padded.extend((1..=pad).map(|k| 2.0 * x[n - 1] - x[n - 1 - k]));
    let run = |signal: &mut Vec<f64>| {
        let mut filter = DirectForm2Transposed::<f64>::new(coefficients);
        // Start in the steady state of the first value, not from zero.
        let first = signal[0];
        for _ in 0..pad {
            filter.run(first);
        }
        for v in signal.iter_mut() {
            *v = filter.run(*v);
        }
    };
    run(&mut padded);
    padded.reverse();
    run(&mut padded);
    padded.reverse();
    padded[pad..pad + n].to_vec()
}

/// Central differences (one-sided at the ends) of `x` with step `h`.
pub fn difference(x: &[f64], h: f64) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return vec![0.0; n];
    }
    (0..n)
        .map(|k| match k {
            0 => (x[1] - x[0]) / h,
            k if k == n - 1 => (x[n - 1] - x[n - 2]) / h,
            k => (x[k + 1] - x[k - 1]) / (2.0 * h),
        })
        .collect()
}

/// Second central differences of `x` (the ends copy their neighbours).
pub fn second_difference(x: &[f64], h: f64) -> Vec<f64> {
    let n = x.len();
    if n < 3 {
        return vec![0.0; n];
    }
    let mut d: Vec<f64> =
        (0..n).map(|k| if k == 0 || k == n - 1 { 0.0 } else { (x[k + 1] - 2.0 * x[k] + x[k - 1]) / (h * h) }).collect();
    d[0] = d[1];
    d[n - 1] = d[n - 2];
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_slow_signals_without_phase_and_removes_fast_ones() {
        let rate = 1000.0;
        let t: Vec<f64> = (0..5000).map(|k| k as f64 / rate).collect();
        let slow: Vec<f64> = t.iter().map(|t| (2.0 * std::f64::consts::PI * 0.5 * t).sin()).collect();
        let fast: Vec<f64> = t.iter().map(|t| 0.1 * (2.0 * std::f64::consts::PI * 200.0 * t).sin()).collect();
        let x: Vec<f64> = slow.iter().zip(&fast).map(|(a, b)| a + b).collect();
        let y = filtfilt(&x, rate, 10.0);
        // The edges `states` drops (two cut-off periods) are left out.
        let worst = (200..4800).map(|k| (y[k] - slow[k]).abs()).fold(0.0, f64::max);
        assert!(worst < 2e-4, "worst {worst}");
    }

    #[test]
    fn differences_of_a_parabola_are_exact() {
        let h = 0.01;
        let x: Vec<f64> = (0..50).map(|k| 3.0 * (k as f64 * h).powi(2)).collect();
        let d = difference(&x, h);
        let dd = second_difference(&x, h);
        for k in 1..49 {
            assert!((d[k] - 6.0 * k as f64 * h).abs() < 1e-9);
            assert!((dd[k] - 6.0).abs() < 1e-6);
        }
    }
}
