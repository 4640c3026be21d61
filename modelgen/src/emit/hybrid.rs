//! The emitted combined (hybrid) dynamics — the paper's third dynamic
//! problem, "determining unknown forces and acceleration based on the forces
//! in certain joints": some joints follow a prescribed motion (their q̈ is
//! given, their torque unknown), the others are free or torque-controlled
//! (their τ is given, their q̈ unknown).
//!
//! # Math
//!
//! With the joints split into motion joints `A` and torque joints `B`,
//! eq. (18) `M q̈ + b = τ` (`b` the bias τ(q̈ = 0): C q̇ + g + τ_f − Σ JᵀΓ − λ_u,
//! from `mass_matrix_and_bias`) reads, block by block,
//!
//! ```text
//! M_BB q̈_B = τ_B − b_B − M_BA q̈_A        (solved: LDLᵀ of the principal block M_BB)
//! τ_A      = M_AA q̈_A + M_AB q̈_B + b_A
//! ```
//!
//! `M_BB` is a principal submatrix of a symmetric positive definite matrix,
//! hence positive definite: no full inverse of M is formed, only `M_BB` is
//! factored. With every joint a motion joint the result is
//! `inverse_dynamics`, and with every joint a torque joint `forward_dynamics`,
//! bit for bit (the same code runs). A pivot that is not positive and finite,
//! or a non-finite result, is `Err(SingularMassMatrix)`, never NaN.

use proc_macro2::TokenStream;
use quote::quote;

/// `Given`, `Hybrid`, `hybrid_dynamics` and its `_with_trig` twin.
pub(super) fn items(na: &syn::Path) -> TokenStream {
    quote! {
        /// What [`hybrid_dynamics`] is given for one joint.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Given {
            /// A motion joint: its acceleration q̈_i is prescribed, its torque is computed.
            Acceleration,
            /// A torque joint (free, back-drivable or torque-controlled): its
            /// torque τ_i is given, its acceleration is computed.
            Torque,
        }

        /// The result of [`hybrid_dynamics`]: full vectors, the given entries copied.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct Hybrid {
            /// q̈ of every joint.
            pub qdd: #na::SVector<f64, DOF>,
            /// τ of every joint.
            pub tau: #na::SVector<f64, DOF>,
        }

        /// Combined (hybrid) dynamics of eq. (18), the paper's third dynamic
        /// problem: `known[i]` is q̈_i where `given[i]` is [`Given::Acceleration`]
        /// and τ_i where it is [`Given::Torque`]; returns every q̈ and every τ.
        /// Only the torque joints' block of M is factored (no inverse of M).
        /// Every joint a motion joint gives [`inverse_dynamics`] and every joint a
        /// torque joint [`forward_dynamics`], bit for bit. `forces` and `lambda`
        /// are those of [`inverse_dynamics`].
        #[inline]
        pub fn hybrid_dynamics(
            q: &#na::SVector<f64, DOF>,
            qd: &#na::SVector<f64, DOF>,
            known: &#na::SVector<f64, DOF>,
            given: &[Given; DOF],
            forces: &[#na::Vector3<f64>; N_INTERACTION],
            lambda: &#na::SVector<f64, DOF>,
            p: &Params,
        ) -> ::core::result::Result<Hybrid, SingularMassMatrix> {
            if given.iter().all(|g| *g == Given::Acceleration) {
                let tau = inverse_dynamics(q, qd, known, forces, lambda, p);
                return hybrid_checked(Hybrid { qdd: *known, tau });
            }
            let mb = mass_matrix_and_bias(q, qd, forces, lambda, p);
            hybrid_solve(&mb.mass_matrix, &mb.bias, known, given)
        }

        /// [`hybrid_dynamics`] for a control loop, with the sines and cosines of
        /// `q` precomputed in `trig` ([`JointTrig::new`]) and the parameter-only
        /// values in `k` ([`Prepared::new`]): the same result.
        #[inline]
        pub fn hybrid_dynamics_with_trig(
            trig: &JointTrig,
            qd: &#na::SVector<f64, DOF>,
            known: &#na::SVector<f64, DOF>,
            given: &[Given; DOF],
            forces: &[#na::Vector3<f64>; N_INTERACTION],
            lambda: &#na::SVector<f64, DOF>,
            k: &Prepared,
        ) -> ::core::result::Result<Hybrid, SingularMassMatrix> {
            if given.iter().all(|g| *g == Given::Acceleration) {
                let tau = inverse_dynamics_with_trig(trig, qd, known, forces, lambda, k);
                return hybrid_checked(Hybrid { qdd: *known, tau });
            }
            let mb = mass_matrix_and_bias_with_trig(trig, qd, forces, lambda, k);
            hybrid_solve(&mb.mass_matrix, &mb.bias, known, given)
        }

        /// `h`, or `Err` when any entry is not finite.
        fn hybrid_checked(h: Hybrid) -> ::core::result::Result<Hybrid, SingularMassMatrix> {
            if h.qdd.iter().chain(h.tau.iter()).all(|x| x.is_finite()) {
                Ok(h)
            } else {
                Err(SingularMassMatrix)
            }
        }

        /// The block solve of [`hybrid_dynamics`] over M and the bias `b`.
        #[allow(clippy::needless_range_loop)]
        fn hybrid_solve(
            m: &#na::SMatrix<f64, DOF, DOF>,
            b: &#na::SVector<f64, DOF>,
            known: &#na::SVector<f64, DOF>,
            given: &[Given; DOF],
        ) -> ::core::result::Result<Hybrid, SingularMassMatrix> {
            if given.iter().all(|g| *g == Given::Torque) {
                let qdd = solve_mass_matrix(m, &(known - b))?;
                return hybrid_checked(Hybrid { qdd, tau: *known });
            }
            // The torque joints, in coordinate order.
            let mut free = [0usize; DOF];
            let mut n = 0;
            for i in 0..DOF {
                if given[i] == Given::Torque {
                    free[n] = i;
                    n += 1;
                }
            }
            // r = τ_B − b_B − M_BA q̈_A
            let mut r = [0.0f64; DOF];
            for a in 0..n {
                let i = free[a];
                let mut s = known[i] - b[i];
                for j in 0..DOF {
                    if given[j] == Given::Acceleration {
                        s -= m[(i, j)] * known[j];
                    }
                }
                r[a] = s;
            }
            // M_BB = L D Lᵀ, row by row (the lower triangle of M is read).
            let mut l = [[0.0f64; DOF]; DOF];
            let mut d = [0.0f64; DOF];
            for a in 0..n {
                for c in 0..=a {
                    let mut s = m[(free[a], free[c])];
                    for e in 0..c {
                        s -= l[a][e] * l[c][e] * d[e];
                    }
                    if c == a {
                        if !(s > 0.0 && s.is_finite()) {
                            return Err(SingularMassMatrix);
                        }
                        d[a] = s;
                    } else {
                        l[a][c] = s / d[c];
                    }
                }
            }
            // L y = r, then Lᵀ x = D⁻¹ y.
            for a in 0..n {
                for e in 0..a {
                    r[a] -= l[a][e] * r[e];
                }
            }
            for a in (0..n).rev() {
                r[a] /= d[a];
                for e in a + 1..n {
                    r[a] -= l[e][a] * r[e];
                }
            }
            let mut qdd = *known;
            for a in 0..n {
                qdd[free[a]] = r[a];
            }
            // τ_A = (M q̈ + b)_A; τ_B as given.
            let mut tau = *known;
            for i in 0..DOF {
                if given[i] == Given::Acceleration {
                    let mut s = b[i];
                    for j in 0..DOF {
                        s += m[(i, j)] * qdd[j];
                    }
                    tau[i] = s;
                }
            }
            hybrid_checked(Hybrid { qdd, tau })
        }
    }
}

/// `hybrid_dynamics_<name>` for each of the layout's named masks (the
/// `hybrid:` key): [`items`]' solve unrolled for that mask at generation time
/// — the same floating-point operations in the same order as the run-time
/// mask's loops, so the result is bit for bit `hybrid_dynamics`' with that
/// mask, without its branches on the mask or its loops.
pub(super) fn named(layout: &crate::Layout, na: &syn::Path) -> TokenStream {
    layout.hybrid_masks.iter().map(|mask| named_one(layout, mask, na)).collect()
}

fn named_one(layout: &crate::Layout, mask: &crate::layout::HybridMask, na: &syn::Path) -> TokenStream {
    use proc_macro2::Literal;
    use quote::format_ident;
    let n = mask.torque.len();
    let name = format_ident!("hybrid_dynamics_{}", mask.name);
    let lit = Literal::usize_unsuffixed;
    let free: Vec<usize> = (0..n).filter(|&i| mask.torque[i]).collect();
    let torque_doc = if free.is_empty() {
        " Every joint a motion joint: [`inverse_dynamics`].".to_string()
    } else {
        let names: Vec<String> = free.iter().map(|&i| format!("`{}`", layout.coordinates[i].name)).collect();
        format!(" Torque joints: {}; the other coordinates are motion joints.", names.join(", "))
    };
    let user_doc =
        if mask.doc.is_empty() { String::new() } else { format!(" The mask: {}.", mask.doc.trim_end_matches('.')) };
    let doc = format!(
        " [`hybrid_dynamics`] unrolled for the named mask `{}` (the layout's `hybrid:` key): `known[i]` is q̈_i on a motion joint and τ_i on a torque joint; the same result, bit for bit.{user_doc}",
        mask.name
    );
    let body = if free.is_empty() {
        quote! {
            let tau = inverse_dynamics(q, qd, known, forces, lambda, p);
            hybrid_checked(Hybrid { qdd: *known, tau })
        }
    } else if free.len() == n {
        quote! {
            let mb = mass_matrix_and_bias(q, qd, forces, lambda, p);
            let qdd = solve_mass_matrix(&mb.mass_matrix, &(known - mb.bias))?;
            hybrid_checked(Hybrid { qdd, tau: *known })
        }
    } else {
        let nb = free.len();
        let r = |a: usize| format_ident!("r{}", a);
        let l = |a: usize, c: usize| format_ident!("l{}_{}", a, c);
        let d = |a: usize| format_ident!("d{}", a);
        let mut code = Vec::new();
        // r = τ_B − b_B − M_BA q̈_A, as the loop does: j in coordinate order.
        for (a, &i) in free.iter().enumerate() {
            let (ra, li) = (r(a), lit(i));
            let mut terms = Vec::new();
            for j in (0..n).filter(|&j| !mask.torque[j]) {
                let lj = lit(j);
                terms.push(quote!(s -= m[(#li, #lj)] * known[#lj];));
            }
            code.push(quote!(let mut #ra = { let mut s = known[#li] - b[#li]; #(#terms)* s };));
        }
        // M_BB = L D Lᵀ, row by row.
        for a in 0..nb {
            for c in 0..=a {
                let (fa, fc) = (lit(free[a]), lit(free[c]));
                let terms: Vec<TokenStream> = (0..c)
                    .map(|e| {
                        let (lae, lce, de) = (l(a, e), l(c, e), d(e));
                        quote!(s -= #lae * #lce * #de;)
                    })
                    .collect();
                let value = quote!({ let mut s = m[(#fa, #fc)]; #(#terms)* s });
                if c == a {
                    let da = d(a);
                    code.push(quote! {
                        let #da = #value;
                        if !(#da > 0.0 && #da.is_finite()) {
                            return ::core::result::Result::Err(SingularMassMatrix);
                        }
                    });
                } else {
                    let (lac, dc) = (l(a, c), d(c));
                    code.push(quote!(let #lac = #value / #dc;));
                }
            }
        }
        // L y = r, then Lᵀ x = D⁻¹ y.
        for a in 0..nb {
            let ra = r(a);
            for e in 0..a {
                let (lae, re) = (l(a, e), r(e));
                code.push(quote!(#ra -= #lae * #re;));
            }
        }
        for a in (0..nb).rev() {
            let (ra, da) = (r(a), d(a));
            code.push(quote!(#ra /= #da;));
            for e in a + 1..nb {
                let (lea, re) = (l(e, a), r(e));
                code.push(quote!(#ra -= #lea * #re;));
            }
        }
        let sets = free.iter().enumerate().map(|(a, &i)| {
            let (ra, li) = (r(a), lit(i));
            quote!(qdd[#li] = #ra;)
        });
        let taus = (0..n).filter(|&i| !mask.torque[i]).map(|i| {
            let li = lit(i);
            let terms = (0..n).map(|j| {
                let lj = lit(j);
                quote!(s += m[(#li, #lj)] * qdd[#lj];)
            });
            quote!(tau[#li] = { let mut s = b[#li]; #(#terms)* s };)
        });
        quote! {
            let mb = mass_matrix_and_bias(q, qd, forces, lambda, p);
            let (m, b) = (&mb.mass_matrix, &mb.bias);
            #(#code)*
            let mut qdd = *known;
            #(#sets)*
            let mut tau = *known;
            #(#taus)*
            hybrid_checked(Hybrid { qdd, tau })
        }
    };
    quote! {
        #[doc = #doc]
        #[doc = ""]
        #[doc = #torque_doc]
        #[allow(clippy::all, unused_mut)]
        #[inline]
        pub fn #name(
            q: &#na::SVector<f64, DOF>,
            qd: &#na::SVector<f64, DOF>,
            known: &#na::SVector<f64, DOF>,
            forces: &[#na::Vector3<f64>; N_INTERACTION],
            lambda: &#na::SVector<f64, DOF>,
            p: &Params,
        ) -> ::core::result::Result<Hybrid, SingularMassMatrix> {
            #body
        }
    }
}
