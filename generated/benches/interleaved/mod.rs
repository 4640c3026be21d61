//! The low-noise timing shared by `rounds.rs` and `panda.rs`: every case is
//! timed over [`CALLS`] calls per round, [`ROUNDS`] rounds interleaved (all
//! cases back to back within each round, so a slow stretch of the shared host
//! slows them all), and reported as minimum, first quartile and median.

use nalgebra::SVector;
use rand::{Rng, SeedableRng};
use std::time::Instant;

/// Distinct states cycled through.
pub(crate) const STATES: usize = 64;
/// Calls per round.
pub(crate) const CALLS: usize = 20_000;
/// Rounds.
pub(crate) const ROUNDS: usize = 100;

/// [`STATES`] seeded `(q, q̇, q̈)` with every component in `[-2, 2)`.
pub(crate) fn states<const N: usize>() -> Vec<(SVector<f64, N>, SVector<f64, N>, SVector<f64, N>)> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut v = || SVector::<f64, N>::from_fn(|_, _| rng.gen_range(-2.0..2.0));
    (0..STATES).map(|_| (v(), v(), v())).collect()
}

/// Nanoseconds per call of `f(i)` over one round. Generic, so each case is
/// monomorphized and the emitted function inlined into its loop.
pub(crate) fn round(f: impl Fn(usize)) -> f64 {
    let start = Instant::now();
    for i in 0..CALLS {
        f(i);
    }
    start.elapsed().as_secs_f64() / CALLS as f64 * 1e9
}

/// Prints minimum, first quartile and median of each case's rounds.
pub(crate) fn report(names: &[&str], times: &mut [Vec<f64>]) {
    let width = names.iter().map(|n| n.len()).max().unwrap_or(0) + 2;
    println!("{:<width$} {:>8} {:>8} {:>8}  [ns per call, {ROUNDS} rounds of {CALLS}]", "case", "min", "p25", "median");
    for (name, t) in names.iter().zip(times.iter_mut()) {
        t.sort_by(f64::total_cmp);
        println!("{name:<width$} {:>8.1} {:>8.1} {:>8.1}", t[0], t[t.len() / 4], t[t.len() / 2]);
    }
}
