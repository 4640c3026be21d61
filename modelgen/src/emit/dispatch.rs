//! Whole functions compiled for AVX2 and chosen at run time.
//!
//! Cargo builds for baseline x86-64 (SSE2) unless told otherwise, and most
//! users never pass `-C target-cpu`. The emitted straight-line code then runs
//! as two-operand SSE2 instructions, each destructive operation preceded by a
//! copy, and `sin_cos_all` in 2-lane registers. So each emitted function is
//! written once and compiled twice: for the crate's ISA, and for AVX2 (VEX
//! three-operand forms, 4-lane registers), the latter taken when the CPU has
//! it (`is_x86_feature_detected!`, cached by `std`). Both run the same IEEE
//! operations in the same order (Rust never contracts `a * b + c` into a
//! fused multiply-add), so they give the same bits; a test compares them.
//! Built with AVX2 enabled (`-C target-cpu=native` on such a CPU), or for
//! another architecture, the `cfg` removes the second copy and the check.
//!
//! A module with the opt-in fused multiply–adds (`EmitOptions::fma`) writes
//! `mul_add`, which is a libm call unless FMA instructions are enabled: its
//! second copy is compiled for AVX2 and FMA and taken when the CPU has both.
//! `mul_add` is correctly rounded either way, so both copies still give the
//! same bits.

use proc_macro2::{Ident, TokenStream};
use quote::quote;

/// Whether and for what a function gets its run-time chosen second copy.
#[derive(Debug, Clone, Copy)]
pub(super) struct Dispatch {
    /// Compile a second copy and choose at run time.
    pub(super) on: bool,
    /// The copy is for AVX2 and FMA (the body writes `mul_add`), not AVX2 alone.
    pub(super) fma: bool,
}

/// `pub fn name(args) -> ret { body }` with `attrs`; when `dispatch.on`, the
/// body moves into a nested `#[inline(always)] fn body`, called directly or
/// through a nested `#[target_feature(enable = "avx2")] fn avx2` (`"avx2,fma"`
/// with `dispatch.fma`), which is sound to call once
/// `is_x86_feature_detected!` holds for each feature.
pub(super) fn function(
    attrs: TokenStream,
    name: &Ident,
    args: &[(Ident, TokenStream)],
    ret: &TokenStream,
    body: TokenStream,
    dispatch: Dispatch,
) -> TokenStream {
    let params: Vec<TokenStream> = args.iter().map(|(n, ty)| quote!(#n: #ty)).collect();
    if !dispatch.on {
        return quote! {
            #attrs
            #[inline]
            pub fn #name(#(#params),*) -> #ret { #body }
        };
    }
    let names: Vec<&Ident> = args.iter().map(|(n, _)| n).collect();
    let copy = if dispatch.fma {
        quote! {
            #[cfg(all(target_arch = "x86_64", not(all(target_feature = "avx2", target_feature = "fma"))))]
            {
                #[target_feature(enable = "avx2,fma")]
                unsafe fn avx2(#(#params),*) -> #ret {
                    body(#(#names),*)
                }
                if ::std::is_x86_feature_detected!("avx2") && ::std::is_x86_feature_detected!("fma") {
                    return unsafe { avx2(#(#names),*) };
                }
            }
        }
    } else {
        quote! {
            #[cfg(all(target_arch = "x86_64", not(target_feature = "avx2")))]
            {
                #[target_feature(enable = "avx2")]
                unsafe fn avx2(#(#params),*) -> #ret {
                    body(#(#names),*)
                }
                if ::std::is_x86_feature_detected!("avx2") {
                    return unsafe { avx2(#(#names),*) };
                }
            }
        }
    };
    quote! {
        #attrs
        #[inline]
        pub fn #name(#(#params),*) -> #ret {
            #[inline(always)]
            fn body(#(#params),*) -> #ret { #body }
            #copy
            body(#(#names),*)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::format_ident;

    #[test]
    fn one_body_two_copies_only_when_dispatching() {
        let args = [(format_ident!("x"), quote!(f64))];
        let emit = |on, fma| {
            function(
                quote!(#[doc = " Doubles."]),
                &format_ident!("twice"),
                &args,
                &quote!(f64),
                quote!(x + x),
                Dispatch { on, fma },
            )
            .to_string()
        };
        let plain = emit(false, false);
        assert!(!plain.contains("unsafe") && !plain.contains("target_feature"), "{plain}");
        assert_eq!(plain.matches("x + x").count(), 1, "{plain}");
        let dispatched = emit(true, false);
        assert_eq!(dispatched.matches("x + x").count(), 1, "one body: {dispatched}");
        for needle in
            ["target_feature (enable = \"avx2\")", "is_x86_feature_detected", "not (target_feature = \"avx2\")"]
        {
            assert!(dispatched.contains(needle), "{needle}: {dispatched}");
        }
        syn::parse_str::<syn::ItemFn>(&dispatched).expect("valid Rust");
        assert!(!dispatched.contains("fma"), "{dispatched}");
        // The fused module's copy needs both features, checked both at run time.
        let fused = emit(true, true);
        assert_eq!(fused.matches("x + x").count(), 1, "one body: {fused}");
        for needle in ["target_feature (enable = \"avx2,fma\")", "is_x86_feature_detected ! (\"fma\")"] {
            assert!(fused.contains(needle), "{needle}: {fused}");
        }
        syn::parse_str::<syn::ItemFn>(&fused).expect("valid Rust");
        assert!(!emit(false, true).contains("target_feature"), "no copy without dispatch");
    }
}
