//! The solve of `M x = b` for one layout's mass matrix, unrolled at generation
//! time into straight-line Rust over `f64` locals (no loops, no allocation, no
//! square roots): the emitted `solve_mass_matrix`, which every emitted forward
//! dynamics calls.
//!
//! # Math
//!
//! M is symmetric positive definite, so it factors as `M = L D Lᵀ` with `L`
//! unit lower triangular and `D = diag(d)`, `d > 0`. Row by row, with
//! `w_ij = L_ij d_j`:
//!
//! ```text
//! w_ij = M_ij − Σ_{k<j} w_ik L_jk,   L_ij = w_ij / d_j        (j < i)
//! d_i  = M_ii − Σ_{k<i} w_ik L_ik
//! ```
//!
//! then `L y = b` forward, `x = D⁻¹ y − …` backward:
//!
//! ```text
//! y_i = b_i − Σ_{k<i} L_ik y_k
//! x_i = y_i / d_i − Σ_{k>i} L_ki x_k                          (i = n−1 … 0)
//! ```
//!
//! Each `1 / d_j` is computed once. Only the lower triangle of M is read, each
//! entry once.
//!
//! # Structural zeros
//!
//! An entry of M whose expression is the constant 0 (bodies of a branched
//! layout that do not move each other) is not read, and the factor's pattern
//! follows by symbolic elimination: `L_ij` is structurally zero when `M_ij` is
//! and no `k < j` has both `L_ik` and `L_jk` non-zero (no fill-in). Products
//! with a structurally zero factor are not emitted. (The SCARA layout has
//! structural zeros; `tests/layouts/fill_in.yaml` has one that fills in.)
//!
//! # Failure
//!
//! A pivot `d_i` that is not `> 0` or not finite (M singular or indefinite in
//! floating point, or NaN / ∞ in M) returns `Err(SingularMassMatrix)` at once;
//! a non-finite solution (NaN or ∞ in `b`, or overflow) does too, so the
//! function never returns NaN silently. This is the test nalgebra's `Cholesky`
//! makes (its pivot is `d_i`'s square root).

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

/// Operation counts of the unrolled solve, stated in its doc comment.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(super) struct Counts {
    pub(super) add: usize,
    pub(super) mul: usize,
    pub(super) div: usize,
}

/// The factor's non-zero pattern (strict lower triangle) for `zero`, the
/// structural zeros of M (`zero[i][j]`, read for `j < i`).
pub(super) fn pattern(zero: &[Vec<bool>]) -> Vec<Vec<bool>> {
    let n = zero.len();
    let mut nz = vec![vec![false; n]; n];
    for i in 0..n {
        for j in 0..i {
            nz[i][j] = !zero[i][j] || (0..j).any(|k| nz[i][k] && nz[j][k]);
        }
    }
    nz
}

/// `first − Σ a_k b_k`, writing `first` only when there is one (`None` for a
/// structural zero) and counting the operations.
pub(super) fn difference(first: Option<TokenStream>, products: &[(Ident, Ident)], counts: &mut Counts) -> TokenStream {
    let mut out = TokenStream::new();
    let mut empty = true;
    if let Some(first) = first {
        out.extend(first);
        empty = false;
    }
    for (a, b) in products {
        counts.mul += 1;
        if empty {
            out.extend(quote!(-#a * #b));
            empty = false;
        } else {
            counts.add += 1;
            out.extend(quote!(- #a * #b));
        }
    }
    if empty {
        quote!(0.0)
    } else {
        out
    }
}

/// The structural zeros of `model`'s mass matrix: `zero[i][j]` when `M_ij`
/// is the constant 0.
pub(super) fn structural_zeros(model: &crate::model::Model) -> Vec<Vec<bool>> {
    model.dynamics.mass_matrix.iter().map(|row| row.iter().map(|&id| model.pool.is_const(id, 0.0)).collect()).collect()
}

/// `[additions, multiplications, divisions]` of the emitted
/// `solve_mass_matrix` for `model` (what its doc comment states; no square
/// roots), for `modelgen stats`.
pub fn solve_cost(model: &crate::model::Model) -> [usize; 3] {
    let counts = unrolled(&structural_zeros(model), &syn::parse_quote!(::nalgebra)).1;
    [counts.add, counts.mul, counts.div]
}

/// The emitted `solve_mass_matrix` for a mass matrix with structural zeros
/// `zero` (`zero[i][j]`: `M_ij` is the constant 0; symmetric).
pub(super) fn solve_function(zero: &[Vec<bool>], na: &syn::Path) -> TokenStream {
    unrolled(zero, na).0
}

/// The statements of the `L D Lᵀ` factorization of `m` (see the module
/// documentation): `w{i}_{j}`, `l{i}_{j}`, `d{i}` and `r{i} = 1 / d{i}` for
/// the non-zero pattern `nz` (from [`pattern`]), returning
/// `Err(SingularMassMatrix)` at a bad pivot; shared with `emit::inverse`.
pub(super) fn factor(zero: &[Vec<bool>], nz: &[Vec<bool>], counts: &mut Counts) -> Vec<TokenStream> {
    let n = zero.len();
    let w = |i: usize, j: usize| format_ident!("w{}_{}", i, j);
    let l = |i: usize, j: usize| format_ident!("l{}_{}", i, j);
    let d = |i: usize| format_ident!("d{}", i);
    let r = |i: usize| format_ident!("r{}", i);
    let entry = |i: usize, j: usize| {
        let (li, lj) = (Literal::usize_unsuffixed(i), Literal::usize_unsuffixed(j));
        quote!(m[(#li, #lj)])
    };
    let mut factor = Vec::new();
    for i in 0..n {
        for j in (0..i).filter(|&j| nz[i][j]) {
            let products: Vec<_> = (0..j).filter(|&k| nz[i][k] && nz[j][k]).map(|k| (w(i, k), l(j, k))).collect();
            let first = (!zero[i][j]).then(|| entry(i, j));
            let value = difference(first, &products, counts);
            let (wij, lij, rj) = (w(i, j), l(i, j), r(j));
            counts.mul += 1;
            factor.push(quote!(let #wij = #value; let #lij = #wij * #rj;));
        }
        let products: Vec<_> = (0..i).filter(|&k| nz[i][k]).map(|k| (w(i, k), l(i, k))).collect();
        let first = (!zero[i][i]).then(|| entry(i, i));
        let value = difference(first, &products, counts);
        let (di, ri) = (d(i), r(i));
        counts.div += 1;
        factor.push(quote! {
            let #di = #value;
            if !(#di > 0.0 && #di < f64::INFINITY) {
                return ::core::result::Result::Err(SingularMassMatrix);
            }
            let #ri = 1.0 / #di;
        });
    }
    factor
}

/// [`solve_function`] and its operation counts.
fn unrolled(zero: &[Vec<bool>], na: &syn::Path) -> (TokenStream, Counts) {
    let n = zero.len();
    let nz = pattern(zero);
    let mut counts = Counts::default();
    let lit = Literal::usize_unsuffixed;
    let l = |i: usize, j: usize| format_ident!("l{}_{}", i, j);
    let r = |i: usize| format_ident!("r{}", i);
    let y = |i: usize| format_ident!("y{}", i);
    let x = |i: usize| format_ident!("x{}", i);

    let factor = factor(zero, &nz, &mut counts);

    let mut forward = Vec::new();
    for (i, row) in nz.iter().enumerate() {
        let products: Vec<_> = (0..i).filter(|&k| row[k]).map(|k| (l(i, k), y(k))).collect();
        let li = lit(i);
        let value = difference(Some(quote!(b[#li])), &products, &mut counts);
        let yi = y(i);
        forward.push(quote!(let #yi = #value;));
    }

    let mut backward = Vec::new();
    for i in (0..n).rev() {
        let products: Vec<_> = (i + 1..n).filter(|&k| nz[k][i]).map(|k| (l(k, i), x(k))).collect();
        let (yi, ri) = (y(i), r(i));
        counts.mul += 1;
        let value = difference(Some(quote!(#yi * #ri)), &products, &mut counts);
        let xi = x(i);
        backward.push(quote!(let #xi = #value;));
    }
    let xs = (0..n).map(x);

    let filled = (0..n).flat_map(|i| (0..i).map(move |j| (i, j))).filter(|&(i, j)| nz[i][j] && zero[i][j]).count();
    let skipped = (0..n).flat_map(|i| (0..i).map(move |j| (i, j))).filter(|&(i, j)| !nz[i][j]).count();
    let pattern_doc = format!(
        " Unrolled for this layout's M: {skipped} structurally zero entries of the factor's strict lower triangle \
         skipped, {filled} filled in."
    );
    let cost = format!(
        " Cost: {} additions, {} multiplications, {} divisions, no square roots.",
        counts.add, counts.mul, counts.div
    );
    let tokens = quote! {
        /// Solves `M x = b` for this module's mass matrix M (from [`mass_matrix`] or
        /// one of the functions that return it) by an `L D Lᵀ` factorization and two
        /// triangular solves, unrolled at generation time: straight-line code over
        /// `f64` locals, no allocation. Reads only the lower triangle of `m`, and
        /// not the entries that are structurally zero in this layout's M, so `m`
        /// must have this module's pattern.
        ///
        /// Errors when a pivot of the factorization is not positive and finite (M
        /// not numerically positive definite, or NaN / ∞ in it) or when the
        /// solution is not finite (NaN / ∞ in `b`): never returns NaN.
        #[doc = ""]
        #[doc = #pattern_doc]
        #[doc = #cost]
        #[allow(clippy::all)]
        #[inline]
        pub fn solve_mass_matrix(
            m: &#na::SMatrix<f64, DOF, DOF>,
            b: &#na::SVector<f64, DOF>,
        ) -> ::core::result::Result<#na::SVector<f64, DOF>, SingularMassMatrix> {
            #(#factor)*
            #(#forward)*
            #(#backward)*
            let x = #na::SVector::<f64, DOF>::from([#(#xs),*]);
            if x.iter().all(|v| v.is_finite()) {
                ::core::result::Result::Ok(x)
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

    fn dense(n: usize) -> Vec<Vec<bool>> {
        vec![vec![false; n]; n]
    }

    #[test]
    fn dense_pattern_is_full() {
        let nz = pattern(&dense(4));
        for (i, row) in nz.iter().enumerate() {
            assert!(row[..i].iter().all(|&x| x), "row {i}: {row:?}");
        }
    }

    /// A star: bodies 1 and 2 both hang from body 0 and do not move each other,
    /// so `M[2][1] = 0`, and eliminating 0 first fills it in.
    #[test]
    fn fill_in_follows_elimination() {
        let mut zero = dense(3);
        zero[1][2] = true;
        zero[2][1] = true;
        assert!(pattern(&zero)[2][1], "M[2][1] fills in through coordinate 0");
        // Block diagonal: {0, 1} and {2} decoupled, nothing fills.
        let mut zero = dense(3);
        for (a, b) in [(2, 0), (2, 1)] {
            zero[a][b] = true;
            zero[b][a] = true;
        }
        let nz = pattern(&zero);
        assert!(nz[1][0] && !nz[2][0] && !nz[2][1], "{nz:?}");
    }

    #[test]
    fn structural_zeros_are_not_read() {
        let mut zero = dense(3);
        for (a, b) in [(2, 0), (2, 1)] {
            zero[a][b] = true;
            zero[b][a] = true;
        }
        let na: syn::Path = syn::parse_quote!(::nalgebra);
        let code = solve_function(&zero, &na).to_string();
        assert!(code.contains("m [(1 , 0)]"), "{code}");
        assert!(!code.contains("m [(2 , 0)]") && !code.contains("m [(2 , 1)]"), "{code}");
        assert!(!code.contains("l2_0") && !code.contains("l2_1"), "{code}");
        // 3 pivots → 3 divisions.
        assert!(code.contains("3 divisions"), "{code}");
    }
}
