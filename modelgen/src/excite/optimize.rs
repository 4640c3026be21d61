//! The search for an exciting trajectory: a (1+1) evolution strategy with the
//! one-fifth success rule (Rechenberg; Hansen, Arnold and Auger 2015, §4.1)
//! over the free coefficients, from a seeded random start.
//!
//! The search runs in a box-free space `x`; [`Space::decode`] maps every `x`
//! to a trajectory that starts at rest and keeps every limit (the offset
//! clamped, the oscillation scaled down where it would leave the range or
//! pass the velocity limit), so constraints need no penalty. The objective is
//! `ln cond(W)` of the stacked base regressor on the instants of one period.
//!
//! A fixed number of evaluations and a hand-written generator (SplitMix64,
//! Box–Muller normals) make the result a function of the seed alone.

use super::condition::Stack;
use super::fourier::{Fourier, Series};
use super::JointLimit;

/// Grid points per period (per harmonic) of the limit check in [`Space::decode`].
const GRID_PER_HARMONIC: usize = 32;

/// SplitMix64 (Steele, Lea and Flood 2014): small, fast, and the same on
/// every platform.
pub struct Rng(u64);

impl Rng {
    /// A generator from `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in (0, 1).
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Standard normal (Box–Muller).
    pub fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

/// The search space: per coordinate an offset and the harmonics 2..H of `a`
/// and `b`, in units of the coordinate's half range and velocity limit.
pub struct Space<'a> {
    /// The limits, per coordinate.
    pub limits: &'a [JointLimit],
    /// H.
    pub harmonics: usize,
    /// Period \[s\].
    pub period: f64,
}

impl Space<'_> {
    /// Free coefficients per coordinate.
    fn per_coordinate(&self) -> usize {
        1 + 2 * (self.harmonics - 1)
    }

    /// Dimension of `x`.
    pub fn dimension(&self) -> usize {
        self.limits.len() * self.per_coordinate()
    }

    /// The feasible trajectory of `x` (see the module doc).
    pub fn decode(&self, x: &[f64]) -> Fourier {
        let m = self.per_coordinate();
        let h = self.harmonics;
        let series = self
            .limits
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let v = &x[i * m..(i + 1) * m];
                let a: Vec<f64> = v[1..h].iter().map(|c| c * l.max_velocity).collect();
                let b: Vec<f64> = v[h..].iter().map(|c| c * l.max_velocity).collect();
                let centre = 0.5 * (l.min + l.max);
                let half = 0.5 * (l.max - l.min);
                fit(Series::at_rest(centre + v[0].tanh() * half, &a, &b), l, self.period, GRID_PER_HARMONIC * h)
            })
            .collect();
        Fourier { period: self.period, series }
    }
}

/// `s` scaled and shifted into `limit` (over the whole period, see
/// `Series::extremes`): the oscillation shrunk by the least factor ≤ 1 that
/// fits the range, the velocity limit and any acceleration limit, then the
/// offset clamped.
pub fn fit(s: Series, limit: &JointLimit, period: f64, grid: usize) -> Series {
    let q0 = s.q0;
    let oscillation = Series { q0: 0.0, ..s };
    let (lo, hi, v, acc) = oscillation.extremes(period, grid);
    // A hair inside, so rounding never puts a sample on the wrong side.
    let (width, vmax) = ((limit.max - limit.min) * (1.0 - 1e-9), limit.max_velocity * (1.0 - 1e-9));
    let mut scale: f64 = 1.0;
    if hi - lo > width {
        scale = scale.min(width / (hi - lo));
    }
    if v > vmax {
        scale = scale.min(vmax / v);
    }
    if let Some(amax) = limit.max_acceleration.map(|a| a * (1.0 - 1e-9)) {
        if acc > amax {
            scale = scale.min(amax / acc);
        }
    }
    let (lo, hi) = (lo * scale, hi * scale);
    // Keep a margin from both bounds (at most 1e-9 of the range, within the
    // room left), then clamp the offset; `max`/`min` rather than `clamp`,
    // which would panic on crossed bounds.
    let room = (limit.max - limit.min) - (hi - lo);
    let margin = (0.25 * room).clamp(0.0, 1e-9 * (limit.max - limit.min));
    let q0 = q0.max(limit.min - lo + margin).min(limit.max - hi - margin);
    let a = oscillation.a.iter().map(|c| c * scale).collect();
    let b = oscillation.b.iter().map(|c| c * scale).collect();
    Series { q0, a, b }
}

/// What a search found.
pub struct Found {
    /// The best trajectory.
    pub best: Fourier,
    /// The seeded starting trajectory.
    pub initial: Fourier,
    /// Its `ln cond`.
    pub initial_log_condition: f64,
    /// The best `ln cond`.
    pub log_condition: f64,
}

/// Minimizes `ln cond` over `space` with `evaluations` objective
/// evaluations, from the start drawn from `seed`.
pub fn search(space: &Space<'_>, stack: &mut Stack, times: &[f64], seed: u64, evaluations: usize) -> Found {
    let n = space.dimension();
    let mut rng = Rng::new(seed);
    let mut x: Vec<f64> = (0..n).map(|_| 0.5 * rng.normal()).collect();
    let mut f = stack.log_condition(&space.decode(&x), times);
    let initial = space.decode(&x);
    let initial_log_condition = f;
    // Hansen et al.'s damping for the (1+1)-ES step size.
    let damping = 1.0 + n as f64 / 2.0;
    let mut sigma = 0.3;
    let mut y = vec![0.0; n];
    for _ in 1..evaluations {
        for (yi, xi) in y.iter_mut().zip(&x) {
            *yi = xi + sigma * rng.normal();
        }
        let fy = stack.log_condition(&space.decode(&y), times);
        if fy <= f {
            std::mem::swap(&mut x, &mut y);
            f = fy;
            sigma *= (0.8 / damping).exp();
        } else {
            sigma *= (-0.2 / damping).exp();
        }
        sigma = sigma.clamp(1e-6, 2.0);
    }
    Found { best: space.decode(&x), initial, initial_log_condition, log_condition: f }
}
