//! Entry points over precomputed sine and cosine: the emitted `JointTrig`
//! (`q` with `sin q_i`, `cos q_i` of every coordinate) and the prologue of
//! every function, which takes its `s_i`, `c_i` either from the coordinates
//! (`sin_cos_all`, see `elementary`) or from a `JointTrig`.
//!
//! One `sin_cos` costs 11–14 ns on a desktop core, so a controller that
//! evaluates several quantities at one `q` pays for them once through
//! `JointTrig::new` and then calls the `_with_trig` twins. A twin's body is the
//! plain function's body with only this prologue changed (`let q = &trig.q;`
//! serves every other use of `q`), so both compute bit-identical results.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// Where a function reads its joint coordinates' sines and cosines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum TrigSource {
    /// From `q: &SVector<f64, DOF>`, one `sin_cos` per used coordinate.
    Coordinates,
    /// From `trig: &JointTrig`, no trigonometric call.
    Precomputed,
    /// From `q`, one libm `q[i].sin_cos()` per used coordinate (self-contained
    /// snippets, which have no `sin_cos_all`).
    Libm,
}

/// `let (s_i, c_i) = …;` for every coordinate in `used` (ascending), and for
/// [`TrigSource::Precomputed`] first `let q = &trig.q;`.
pub(super) fn prologue(source: TrigSource, used: &[u32]) -> TokenStream {
    let lets = used.iter().map(|&i| {
        let (s, c) = (format_ident!("s{}", i), format_ident!("c{}", i));
        let i = Literal::usize_unsuffixed(i as usize);
        match source {
            TrigSource::Coordinates => quote!(let (#s, #c) = (sin[#i], cos[#i]);),
            TrigSource::Precomputed => quote!(let (#s, #c) = (trig.sin[#i], trig.cos[#i]);),
            TrigSource::Libm => quote!(let (#s, #c) = q[#i].sin_cos();),
        }
    });
    // Every coordinate's sin and cos in one vectorizable pass (see `elementary`).
    let first = match source {
        TrigSource::Coordinates if used.is_empty() => TokenStream::new(),
        TrigSource::Libm => TokenStream::new(),
        TrigSource::Coordinates => quote!(let (sin, cos) = sin_cos_all::<DOF>(&(*q).into());),
        TrigSource::Precomputed => quote!(let q = &trig.q;),
    };
    quote!(#first #(#lets)*)
}

/// The emitted `JointTrig` struct and its constructor.
pub(super) fn joint_trig(na: &syn::Path) -> TokenStream {
    quote! {
        /// Joint coordinates with the sine and cosine of each, computed once by
        /// [`JointTrig::new`], for the `_with_trig` twins of the functions that take
        /// `q`: each equals its plain function bit for bit without calling `sin_cos`.
        /// Only revolute coordinates' entries are read (angles in radians); prismatic
        /// ones' are computed but unused.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct JointTrig {
            /// The joint coordinates `q`.
            pub q: #na::SVector<f64, DOF>,
            /// `sin q_i`.
            pub sin: [f64; DOF],
            /// `cos q_i`.
            pub cos: [f64; DOF],
        }

        impl JointTrig {
            /// `q` with the sine and cosine of every coordinate, as the plain functions compute them.
            #[inline]
            pub fn new(q: &#na::SVector<f64, DOF>) -> JointTrig {
                let (sin, cos) = sin_cos_all::<DOF>(&(*q).into());
                JointTrig { q: *q, sin, cos }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prologues_differ_only_in_where_sin_and_cos_come_from() {
        let plain = prologue(TrigSource::Coordinates, &[0, 3]).to_string();
        assert_eq!(plain.matches("sin_cos_all").count(), 1, "{plain}");
        assert!(plain.contains("let (s3 , c3) = (sin [3] , cos [3]) ;") && !plain.contains("trig"), "{plain}");
        let twin = prologue(TrigSource::Precomputed, &[0, 3]).to_string();
        assert!(!twin.contains("sin_cos"), "{twin}");
        assert!(twin.starts_with("let q = & trig . q ;"), "{twin}");
        assert!(twin.contains("let (s3 , c3) = (trig . sin [3] , trig . cos [3]) ;"), "{twin}");
        assert_eq!(prologue(TrigSource::Coordinates, &[]).to_string(), "");
    }
}
