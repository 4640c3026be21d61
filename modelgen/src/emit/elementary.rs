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
//! what is tested. An `f32` module gets `verbatim/elementary_f32.rs`, the
//! same functions for single precision (bounds in its docs, tested here).
//!
//! A `no_std` module cannot call `f64::sin_cos` (the fallback for huge and
//! non-finite angles) nor `f64::sqrt`: they go through nalgebra's
//! `ComplexField` (`sin_cos_core`, `sqrt_core`), which is libm's without
//! `std` (nalgebra's `libm` feature) and `std`'s with it.

use super::{EmitOptions, Scalar};
use proc_macro2::TokenStream;
use quote::{quote, ToTokens};

/// The source of the emitted trigonometry (also `include!`d by the tests).
const SOURCE: &str = include_str!("verbatim/elementary.rs");

/// The `f32` source (also `include!`d by the tests).
const SOURCE_F32: &str = include_str!("verbatim/elementary_f32.rs");

/// The libm call of both sources' fallback, replaced in a `no_std` module.
const STD_FALLBACK: &str = "q[i].sin_cos()";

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
/// CPU when it should, see [`EmitOptions::cpu_dispatch`]), `tanh_fast` and
/// `tanh_all`, as items of the emitted module (in `f64` types: an `f32`
/// source is written in `f32` already, the rest is retyped with the module);
/// for `no_std`, also `sin_cos_core` and `sqrt_core` over nalgebra `na`.
pub(super) fn items(options: &EmitOptions, na: &syn::Path) -> TokenStream {
    let source = match options.scalar {
        Scalar::F64 => SOURCE,
        Scalar::F32 => SOURCE_F32,
    };
    let source = if options.no_std {
        assert_eq!(source.matches(STD_FALLBACK).count(), 1, "one libm fallback in the verbatim source");
        source.replace(STD_FALLBACK, "sin_cos_core(q[i])")
    } else {
        source.to_string()
    };
    let file: syn::File = syn::parse_str(&source).expect("the verbatim elementary source is valid Rust");
    let all = if options.dispatch() { DISPATCH } else { PORTABLE };
    let all: syn::File = syn::parse_str(all).expect("the sin_cos_all source is valid Rust");
    let mut out = file.into_token_stream();
    out.extend(all.into_token_stream());
    if options.no_std {
        out.extend(quote! {
            /// `(sin x, cos x)` through nalgebra's `ComplexField` (libm's without
            /// `std`): [`sin_cos_portable`]'s fallback for huge and non-finite angles.
            #[inline]
            fn sin_cos_core(x: f64) -> (f64, f64) {
                <f64 as #na::ComplexField>::sin_cos(x)
            }

            /// `sqrt x`, correctly rounded, through nalgebra's `ComplexField` (libm's
            /// without `std`, the same bits as `f64::sqrt`).
            #[allow(dead_code)]
            #[inline(always)]
            fn sqrt_core(x: f64) -> f64 {
                <f64 as #na::ComplexField>::sqrt(x)
            }
        });
    }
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
        let na: syn::Path = syn::parse_quote!(::nalgebra);
        let unsafe_blocks = |cpu_dispatch: bool, no_std: bool| {
            let options = crate::emit::EmitOptions { cpu_dispatch, no_std, ..Default::default() };
            super::items(&options, &na).to_string().matches("unsafe").count()
        };
        assert!(unsafe_blocks(true, false) > 0);
        assert_eq!(unsafe_blocks(false, false), 0);
        assert_eq!(unsafe_blocks(true, true), 0, "no_std has no run-time detection");
    }

    #[test]
    fn no_std_items_name_no_std_and_no_libm_method() {
        let na: syn::Path = syn::parse_quote!(::nalgebra);
        for scalar in [crate::emit::Scalar::F64, crate::emit::Scalar::F32] {
            let options = crate::emit::EmitOptions { no_std: true, scalar, ..Default::default() };
            let text = super::items(&options, &na).to_string();
            assert!(!text.contains(":: std ::"), "{text}");
            assert!(!text.contains(". sin_cos ()"), "{text}");
            assert!(text.contains("ComplexField > :: sin_cos"), "{text}");
        }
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

/// The `f32` elementary functions against `f64` references.
#[cfg(test)]
#[allow(unreachable_pub)]
mod tests_f32 {
    include!("verbatim/elementary_f32.rs");

    fn uniform(seed: u64, range: f64) -> impl Iterator<Item = f32> {
        let mut state = seed;
        std::iter::repeat_with(move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (((state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * range) as f32
        })
    }

    /// Within 1 ulp of 1 (absolute) of the exact sine and cosine (from `f64`).
    #[test]
    fn sin_cos_within_one_ulp_of_the_exact_values() {
        let mut worst: f64 = 0.0;
        for (seed, range) in [(1, 1.0), (2, 4.0), (3, 50.0), (4, 9_999.0)] {
            for x in uniform(seed, range).take(250_000) {
                let (s, c) = sin_cos_reduced(x);
                let (s0, c0) = (x as f64).sin_cos();
                let err = (s as f64 - s0).abs().max((c as f64 - c0).abs());
                worst = worst.max(err);
                assert!(err <= f32::EPSILON as f64, "x = {x:e}: error {err:e}");
            }
        }
        assert!(worst > 0.0);
        for k in -8..=8 {
            let x = k as f32 * std::f32::consts::FRAC_PI_2;
            let (s, c) = sin_cos_reduced(x);
            let (s0, c0) = (x as f64).sin_cos();
            assert!((s as f64 - s0).abs() < 2e-7 && (c as f64 - c0).abs() < 2e-7, "k = {k}");
        }
        assert_eq!(sin_cos_reduced(0.0), (0.0, 1.0));
        let (s, c) = sin_cos_portable(&[0.3f32, 2e4, f32::NAN]);
        assert_eq!((s[0], c[0]), sin_cos_reduced(0.3));
        assert_eq!((s[1], c[1]), 2e4f32.sin_cos(), "outside the fast range: libm");
        assert!(s[2].is_nan());
    }

    /// Within 3 ulp (relative) of the exact `tanh` (from `f64`).
    #[test]
    fn tanh_within_three_ulp_of_the_exact_value() {
        let mut worst: f64 = 0.0;
        for (seed, range) in [(5, 25.0), (6, 1.0), (7, 1e-3), (8, 1e-9), (9, 1e-30)] {
            for x in uniform(seed, range).take(250_000) {
                let (got, want) = (tanh_fast(x) as f64, (x as f64).tanh());
                let rel = if want == 0.0 { got.abs() } else { ((got - want) / want).abs() };
                worst = worst.max(rel);
                assert!(rel <= 3.0 * f32::EPSILON as f64, "x = {x:e}: {got} vs {want}");
            }
        }
        assert!(worst > 0.0);
        assert_eq!(tanh_fast(0.0), 0.0);
        assert!(tanh_fast(-0.0).is_sign_negative());
        assert!(tanh_fast(f32::NAN).is_nan());
        assert_eq!((tanh_fast(f32::INFINITY), tanh_fast(-f32::INFINITY)), (1.0, -1.0));
        let x: [f32; 11] = std::array::from_fn(|i| i as f32 * 0.7 - 3.0);
        let all = tanh_all(x);
        for (a, &v) in all.iter().zip(&x) {
            assert_eq!(a.to_bits(), tanh_fast(v).to_bits());
        }
    }
}
