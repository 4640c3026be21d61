//! Finite Fourier series trajectories (Swevers, Ganseman, Tükel, De Schutter
//! and Van Brussel, 1997), one per coordinate:
//!
//! ```text
//! q_i(t)  = q0_i + Σ_{k=1..H} (a_ik / (k ω)) sin(k ω t) − (b_ik / (k ω)) cos(k ω t)
//! q̇_i(t)  =        Σ_{k=1..H}  a_ik cos(k ω t) + b_ik sin(k ω t)
//! q̈_i(t)  =        Σ_{k=1..H} −a_ik k ω sin(k ω t) + b_ik k ω cos(k ω t)
//! ```
//!
//! with `ω = 2π / period`. The series is periodic, so a robot can repeat it
//! and average the measurements over periods. `a_ik` and `b_ik` are velocity
//! amplitudes \[rad/s or m/s\].
//!
//! **At rest at the start.** [`Series::at_rest`] builds a series whose
//! `q̇(0) = Σ a_ik = 0` and `q̈(0) = ω Σ k b_ik = 0` by solving for the first
//! harmonic: `a_i1 = −Σ_{k≥2} a_ik`, `b_i1 = −Σ_{k≥2} k b_ik`. Then every period
//! starts and ends at rest at `q(0)`, and repeating periods is smooth.
//!
//! **Bounds between samples.** [`Series::extremes`] gives the range of `q` and
//! the largest `|q̇|` and `|q̈|` over the whole period, not only on a grid: the
//! grid's extremes widened by `h²/8 · max|f''|` (a smooth `f` exceeds its grid
//! maximum by at most that between grid points `h` apart), with `max|f''|`
//! bounded above by the sum of the harmonics' amplitudes.

use std::f64::consts::PI;

/// The series of one coordinate.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Offset `q0` \[rad or m\].
    pub q0: f64,
    /// `a_k`, k = 1..H \[rad/s or m/s\].
    pub a: Vec<f64>,
    /// `b_k`, k = 1..H \[rad/s or m/s\].
    pub b: Vec<f64>,
}

/// A whole trajectory: a series per coordinate, one period.
#[derive(Debug, Clone, PartialEq)]
pub struct Fourier {
    /// Period \[s\].
    pub period: f64,
    /// One series per coordinate, in `coordinates` order.
    pub series: Vec<Series>,
}

impl Series {
    /// A series at rest at `t = 0`: `a[0]` and `b[0]` solved from the higher
    /// harmonics `a_rest`, `b_rest` (k = 2..H, so `H = a_rest.len() + 1`).
    pub fn at_rest(q0: f64, a_rest: &[f64], b_rest: &[f64]) -> Series {
        let a1 = -a_rest.iter().sum::<f64>();
        let b1 = -b_rest.iter().enumerate().map(|(j, b)| (j + 2) as f64 * b).sum::<f64>();
        Series {
            q0,
            a: std::iter::once(a1).chain(a_rest.iter().copied()).collect(),
            b: std::iter::once(b1).chain(b_rest.iter().copied()).collect(),
        }
    }

    /// Number of harmonics H.
    pub fn harmonics(&self) -> usize {
        self.a.len()
    }

    /// `(q, q̇, q̈)` at `t` for fundamental `omega` \[rad/s\].
    pub fn eval(&self, omega: f64, t: f64) -> (f64, f64, f64) {
        let (mut q, mut qd, mut qdd) = (self.q0, 0.0, 0.0);
        for (j, (&a, &b)) in self.a.iter().zip(&self.b).enumerate() {
            let kw = (j + 1) as f64 * omega;
            let (s, c) = (kw * t).sin_cos();
            q += (a * s - b * c) / kw;
            qd += a * c + b * s;
            qdd += (b * c - a * s) * kw;
        }
        (q, qd, qdd)
    }

    /// Upper bound of `|d^n/dt^n (q − q0)|` over all t, n = 0..=4.
    fn derivative_bound(&self, omega: f64, n: i32) -> f64 {
        self.a
            .iter()
            .zip(&self.b)
            .enumerate()
            .map(|(j, (a, b))| a.hypot(*b) * ((j + 1) as f64 * omega).powi(n - 1))
            .sum()
    }

    /// `(min q, max q, max |q̇|, max |q̈|)` over the whole period (see the
    /// module doc), from a grid of `grid` points widened to bound the values
    /// between them.
    pub fn extremes(&self, period: f64, grid: usize) -> (f64, f64, f64, f64) {
        let omega = 2.0 * PI / period;
        let grid = grid.max(2);
        let h = period / grid as f64;
        let (mut lo, mut hi, mut v, mut a) = (f64::INFINITY, f64::NEG_INFINITY, 0.0_f64, 0.0_f64);
        for j in 0..grid {
            let (q, qd, qdd) = self.eval(omega, j as f64 * h);
            lo = lo.min(q);
            hi = hi.max(q);
            v = v.max(qd.abs());
            a = a.max(qdd.abs());
        }
        let widen = h * h / 8.0;
        let bound = |n| widen * self.derivative_bound(omega, n);
        (lo - bound(2), hi + bound(2), v + bound(3), a + bound(4))
    }
}

impl Fourier {
    /// Fundamental frequency ω = 2π / period \[rad/s\].
    pub fn omega(&self) -> f64 {
        2.0 * PI / self.period
    }

    /// Number of harmonics H (of the first series; all have the same).
    pub fn harmonics(&self) -> usize {
        self.series.first().map_or(0, Series::harmonics)
    }

    /// `(q, q̇, q̈)` of every coordinate at `t` \[s\].
    pub fn eval(&self, t: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let w = self.omega();
        let n = self.series.len();
        let (mut q, mut qd, mut qdd) = (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
        for s in &self.series {
            let (a, b, c) = s.eval(w, t);
            q.push(a);
            qd.push(b);
            qdd.push(c);
        }
        (q, qd, qdd)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_rest_starts_at_rest_and_derivatives_match() {
        let s = Series::at_rest(0.2, &[0.3, -0.1], &[0.05, 0.2]);
        let w = 2.0 * PI / 3.0;
        let (_, qd, qdd) = s.eval(w, 0.0);
        assert!(qd.abs() < 1e-15 && qdd.abs() < 1e-15, "{qd} {qdd}");
        let h = 1e-5;
        for t in [0.1, 0.7, 2.9] {
            let (q, qd, qdd) = s.eval(w, t);
            let (qp, qdp, _) = s.eval(w, t + h);
            let (qm, qdm, _) = s.eval(w, t - h);
            assert!(((qp - qm) / (2.0 * h) - qd).abs() < 1e-8);
            assert!(((qdp - qdm) / (2.0 * h) - qdd).abs() < 1e-8);
            let (q3, _, _) = s.eval(w, t + 3.0);
            assert!((q3 - q).abs() < 1e-12, "periodic");
        }
    }

    #[test]
    fn extremes_bound_a_fine_grid() {
        let s = Series::at_rest(0.0, &[0.4, -0.3, 0.2], &[0.1, 0.0, -0.2]);
        let (lo, hi, v, a) = s.extremes(2.0, 16);
        let (flo, fhi, fv, fa) = s.extremes(2.0, 100_000);
        assert!(lo <= flo && hi >= fhi && v >= fv && a >= fa);
        assert!(fhi - hi < 0.2 * (fhi - flo));
    }
}
