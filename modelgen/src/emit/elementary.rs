//! The emitted module's elementary functions. Every function starts with the
//! sines and cosines of the coordinates, one pair per joint, which costs about
//! as much as the rest of a rigid-body inverse dynamics, and the smooth
//! Coulomb friction takes a `tanh` per joint. The libm calls are opaque to
//! the optimizer; `verbatim/elementary.rs` holds branch-free reductions and
//! polynomials that rustc inlines and, for `sin_cos_all`, vectorizes across
//! the joints (seven `sin_cos`: about 1.9× faster than libm on baseline
//! x86-64, 3.5× with `-C target-cpu=native`; `tanh`: about 1.5×, and
//! `tanh_all` vectorizes a function's batch of them, see `tanh_batch`; see
//! BENCHMARKS.md), within one ulp of libm for sin/cos and a few for `tanh`.
//! The same file is compiled into modelgen's tests, so what is emitted is
//! what is tested.

use proc_macro2::TokenStream;
use quote::ToTokens;

/// The source of the emitted trigonometry (also `include!`d by the tests).
const SOURCE: &str = include_str!("verbatim/elementary.rs");

/// `sin_cos_all` choosing AVX2 code at run time (also `include!`d by the tests).
const DISPATCH: &str = include_str!("verbatim/sin_cos_dispatch.rs");

/// `sin_cos_all` without run-time CPU detection: no `unsafe` in the module,
/// for crates that `forbid(unsafe_code)` ([`EmitOptions::cpu_dispatch`](super::EmitOptions)).
const PORTABLE: &str = "
/// `(sin q_i, cos q_i)` of every coordinate at once: what each emitted
/// function computes first ([`sin_cos_portable`]; emitted without run-time
/// CPU detection).
#[inline(always)]
pub fn sin_cos_all<const N: usize>(q: &[f64; N]) -> ([f64; N], [f64; N]) {
    sin_cos_portable(q)
}
";

/// `sin_cos_reduced`, `sin_cos_portable`, `sin_cos_all` (dispatching on the
/// CPU when `cpu_dispatch`), `tanh_fast` and `tanh_all`, as items of the emitted module.
pub(super) fn items(cpu_dispatch: bool) -> TokenStream {
    let file: syn::File = syn::parse_str(SOURCE).expect("verbatim/elementary.rs is valid Rust");
    let all = if cpu_dispatch { DISPATCH } else { PORTABLE };
    let all: syn::File = syn::parse_str(all).expect("the sin_cos_all source is valid Rust");
    let mut out = file.into_token_stream();
    out.extend(all.into_token_stream());
    out
}

#[cfg(test)]
#[allow(unreachable_pub)]
mod tests {
    include!("verbatim/elementary.rs");
    include!("verbatim/sin_cos_dispatch.rs");

    /// A xorshift stream of `f64` in `[-range, range)`.
    fn uniform(seed: u64, range: f64) -> impl Iterator<Item = f64> {
        let mut state = seed;
        std::iter::repeat_with(move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            ((state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * range
        })
    }

    #[test]
    fn within_one_ulp_of_libm() {
        for (seed, range) in [(1, 1.0), (2, 4.0), (3, 50.0), (4, 99_999.0)] {
            for x in uniform(seed, range).take(500_000) {
                let (s, c) = sin_cos_reduced(x);
                let (s0, c0) = x.sin_cos();
                // One ulp of 1: values are at most 1 in magnitude.
                assert!((s - s0).abs() <= f64::EPSILON && (c - c0).abs() <= f64::EPSILON, "x = {x:e}");
            }
        }
    }

    #[test]
    fn quadrants_and_special_values() {
        use std::f64::consts::FRAC_PI_2;
        for k in -8..=8 {
            let x = k as f64 * FRAC_PI_2;
            let (s, c) = sin_cos_reduced(x);
            assert!((s - x.sin()).abs() < 1e-15 && (c - x.cos()).abs() < 1e-15, "k = {k}");
        }
        assert_eq!(sin_cos_reduced(0.0), (0.0, 1.0));
        // Outside the reduced range, every coordinate goes to libm.
        let q = [0.3, 1e6, -2.0];
        let (s, c) = sin_cos_all(&q);
        for i in 0..3 {
            assert_eq!((s[i], c[i]), q[i].sin_cos());
        }
        let (s, c) = sin_cos_all(&[f64::NAN, 0.5]);
        assert!(s[0].is_nan() && c[0].is_nan());
        assert_eq!((s[1], c[1]), 0.5f64.sin_cos());
        let (s, _) = sin_cos_all(&[f64::INFINITY]);
        assert!(s[0].is_nan());
    }

    #[test]
    fn tanh_within_a_few_ulp_of_libm() {
        let mut worst: f64 = 0.0;
        for (seed, range) in [(5, 25.0), (6, 1.0), (7, 1e-3), (8, 1e-9), (9, 1e-200)] {
            for x in uniform(seed, range).take(400_000) {
                let (got, want) = (tanh_fast(x), x.tanh());
                let rel = if want == 0.0 { got.abs() } else { ((got - want) / want).abs() };
                worst = worst.max(rel);
                assert!(rel <= 4.0 * f64::EPSILON, "x = {x:e}: {got} vs {want}");
            }
        }
        assert!(worst > 0.0, "compared against libm, not itself");
        assert_eq!(tanh_fast(0.0), 0.0);
        assert!(tanh_fast(-0.0).is_sign_negative());
        assert!(tanh_fast(f64::NAN).is_nan());
        assert_eq!((tanh_fast(f64::INFINITY), tanh_fast(-f64::INFINITY)), (1.0, -1.0));
        assert_eq!((tanh_fast(20.0), tanh_fast(1e300)), (1.0, 1.0));
    }

    #[test]
    fn tanh_all_is_tanh_fast_lane_by_lane() {
        let x: Vec<f64> = uniform(10, 3.0).take(19).chain([0.0, -0.0, 25.0, f64::NAN]).collect();
        let x: [f64; 23] = x.try_into().expect("23 values");
        let all = tanh_all(x);
        for (a, &v) in all.iter().zip(&x) {
            assert_eq!(a.to_bits(), tanh_fast(v).to_bits(), "x = {v:e}");
        }
    }

    #[test]
    fn only_the_dispatching_items_have_unsafe() {
        let unsafe_blocks = |on: bool| super::items(on).to_string().matches("unsafe").count();
        assert!(unsafe_blocks(true) > 0);
        assert_eq!(unsafe_blocks(false), 0);
    }

    /// The dispatched `sin_cos_all` (AVX2 code where this CPU has it)
    /// gives exactly the bits of the portable pass and the scalar kernel.
    #[test]
    fn all_matches_the_scalar_kernel() {
        let mut stream = uniform(9, 7.0);
        for _ in 0..2_000 {
            let q: [f64; 7] = std::array::from_fn(|_| stream.next().unwrap());
            let (s, c) = sin_cos_all(&q);
            assert_eq!((s, c), sin_cos_portable(&q));
            for i in 0..7 {
                assert_eq!((s[i], c[i]), sin_cos_reduced(q[i]));
            }
        }
        let q: [f64; 19] = std::array::from_fn(|i| i as f64 - 9.5);
        assert_eq!(sin_cos_all(&q), sin_cos_portable(&q), "blocks of 8 and a padded rest");
    }
}
