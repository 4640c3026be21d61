//! `M⁻¹` for one layout's mass matrix, unrolled at generation time from the
//! same `L D Lᵀ` factorization as `solve_mass_matrix` (`emit::solve`): the
//! emitted `invert_mass_matrix`, behind `mass_matrix_inverse` and the
//! forward-dynamics derivatives.
//!
//! # Math
//!
//! With `M = L D Lᵀ` (`L` unit lower triangular, `D = diag(d)`),
//! `M⁻¹ = Xᵀ D⁻¹ X` for `X = L⁻¹`, itself unit lower triangular:
//!
//! ```text
//! X_ij = −L_ij − Σ_{j<k<i} L_ik X_kj                       (j < i)
//! Z_kb = X_kb / d_k   (Z_kk = 1 / d_k)
//! (M⁻¹)_ab = Z_ab + Σ_{k>a} X_ka Z_kb                       (b ≤ a)
//! ```
//!
//! and the upper triangle mirrors the lower one (M⁻¹ is symmetric). Each
//! `1 / d_k` is the factorization's one division per pivot.
//!
//! # Structural zeros
//!
//! The factor's pattern is `emit::solve`'s; `X_ij` is structurally zero when
//! `L_ij` is and no `j < k < i` has both `L_ik` and `X_kj` non-zero, and a
//! product with a structurally zero factor is not emitted. An entry of M⁻¹
//! with no term stays 0 (two decoupled blocks of M have decoupled inverses).
//!
//! # Failure
//!
//! As the solve: a pivot that is not positive and finite, or a non-finite
//! entry of the result, is `Err(SingularMassMatrix)`; never NaN.

use super::solve::{factor, pattern, Counts};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// The non-zero pattern of `X = L⁻¹` (strict lower triangle) from the factor's `nz`.
fn inverse_pattern(nz: &[Vec<bool>]) -> Vec<Vec<bool>> {
    let n = nz.len();
    let mut x = vec![vec![false; n]; n];
    for i in 0..n {
        for j in 0..i {
            x[i][j] = nz[i][j] || (j + 1..i).any(|k| nz[i][k] && x[k][j]);
        }
    }
    x
}

/// `[additions, multiplications, divisions]` of the emitted
/// `invert_mass_matrix` for `model`, for `modelgen stats`.
pub fn inverse_cost(model: &crate::model::Model) -> [usize; 3] {
    let counts = unrolled(&super::solve::structural_zeros(model), &syn::parse_quote!(::nalgebra)).1;
    [counts.add, counts.mul, counts.div]
}

/// The emitted `invert_mass_matrix` for a mass matrix with structural zeros `zero`.
pub(super) fn inverse_function(zero: &[Vec<bool>], na: &syn::Path) -> TokenStream {
    unrolled(zero, na).0
}

/// [`inverse_function`] and its operation counts.
fn unrolled(zero: &[Vec<bool>], na: &syn::Path) -> (TokenStream, Counts) {
    let n = zero.len();
    let nz = pattern(zero);
    let xnz = inverse_pattern(&nz);
    let mut counts = Counts::default();
    let lit = Literal::usize_unsuffixed;
    let l = |i: usize, j: usize| format_ident!("l{}_{}", i, j);
    let r = |i: usize| format_ident!("r{}", i);
    let x = |i: usize, j: usize| format_ident!("x{}_{}", i, j);
    let z = |i: usize, j: usize| format_ident!("z{}_{}", i, j);
    let mut body = factor(zero, &nz, &mut counts);

    // X = L⁻¹, column by column down each row.
    for i in 0..n {
        for j in (0..i).filter(|&j| xnz[i][j]) {
            let mut terms: Vec<TokenStream> = Vec::new();
            if nz[i][j] {
                let lij = l(i, j);
                terms.push(quote!(#lij));
            }
            for k in (j + 1..i).filter(|&k| nz[i][k] && xnz[k][j]) {
                let (lik, xkj) = (l(i, k), x(k, j));
                counts.mul += 1;
                terms.push(quote!(#lik * #xkj));
            }
            counts.add += terms.len() - 1;
            let xij = x(i, j);
            body.push(quote!(let #xij = -(#(#terms)+*);));
        }
    }
    // Z = D⁻¹ X (the diagonal is r_k itself).
    for (k, row) in xnz.iter().enumerate() {
        for b in (0..k).filter(|&b| row[b]) {
            let (zkb, xkb, rk) = (z(k, b), x(k, b), r(k));
            counts.mul += 1;
            body.push(quote!(let #zkb = #xkb * #rk;));
        }
    }
    // M⁻¹ = Xᵀ Z, lower triangle, mirrored.
    let mut sets = Vec::new();
    for a in 0..n {
        for b in 0..=a {
            let mut terms: Vec<TokenStream> = Vec::new();
            if a == b {
                let ra = r(a);
                terms.push(quote!(#ra));
            } else if xnz[a][b] {
                let zab = z(a, b);
                terms.push(quote!(#zab));
            }
            for k in (a + 1..n).filter(|&k| xnz[k][a] && xnz[k][b]) {
                // k > a ≥ b, so Z_kb is off the diagonal, non-zero by the filter.
                let (xka, zkb) = (x(k, a), z(k, b));
                counts.mul += 1;
                terms.push(quote!(#xka * #zkb));
            }
            if terms.is_empty() {
                continue;
            }
            counts.add += terms.len() - 1;
            let (la, lb) = (lit(a), lit(b));
            if a == b {
                sets.push(quote!(out[(#la, #la)] = #(#terms)+*;));
            } else {
                let v = format_ident!("v{}_{}", a, b);
                sets.push(quote!(let #v = #(#terms)+*; out[(#la, #lb)] = #v; out[(#lb, #la)] = #v;));
            }
        }
    }
    let cost = format!(
        " Cost: {} additions, {} multiplications, {} divisions, no square roots.",
        counts.add, counts.mul, counts.div
    );
    let tokens = quote! {
        /// The inverse of this module's mass matrix M (from [`mass_matrix`] or one
        /// of the functions that return it), from the `L D Lᵀ` factorization of
        /// [`solve_mass_matrix`] and `M⁻¹ = L⁻ᵀ D⁻¹ L⁻¹`, unrolled at generation
        /// time: straight-line code over `f64` locals, no allocation, the
        /// structural zeros of this layout's M (and of its factor) skipped. Reads
        /// only the lower triangle of `m`; the result is exactly symmetric.
        ///
        /// Errors when a pivot is not positive and finite (M not numerically
        /// positive definite, or NaN / ∞ in it) or an entry of the result is not
        /// finite: never returns NaN.
        #[doc = ""]
        #[doc = #cost]
        #[allow(clippy::all)]
        #[inline]
        pub fn invert_mass_matrix(
            m: &#na::SMatrix<f64, DOF, DOF>,
        ) -> ::core::result::Result<#na::SMatrix<f64, DOF, DOF>, SingularMassMatrix> {
            #(#body)*
            let mut out = #na::SMatrix::<f64, DOF, DOF>::zeros();
            #(#sets)*
            if out.iter().all(|v| v.is_finite()) {
                ::core::result::Result::Ok(out)
            } else {
                ::core::result::Result::Err(SingularMassMatrix)
            }
        }
    };
    (tokens, counts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_pattern_fills_through_the_elimination() {
        // A chain 0 — 1 — 2 (tridiagonal M): L⁻¹ is dense below the diagonal.
        let mut nz = vec![vec![false; 3]; 3];
        nz[1][0] = true;
        nz[2][1] = true;
        assert!(inverse_pattern(&nz)[2][0]);
        // Block diagonal {0, 1}, {2}: nothing couples 2.
        let mut nz = vec![vec![false; 3]; 3];
        nz[1][0] = true;
        let x = inverse_pattern(&nz);
        assert!(x[1][0] && !x[2][0] && !x[2][1]);
    }
}
