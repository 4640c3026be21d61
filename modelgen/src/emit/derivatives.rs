//! The hand-written items around the emitted derivatives: the structs that
//! `rigid_body_torque_derivatives` and `inverse_dynamics_derivatives` return,
//! `mass_matrix_inverse` (M(q) by the symbolic function, inverted by the
//! unrolled `invert_mass_matrix` of `emit::inverse`) and the forward-dynamics
//! derivatives.
//!
//! # Forward-dynamics derivatives
//!
//! Forward dynamics `q̈ = FD(q, q̇, τ, …)` solves `ID(q, q̇, q̈, …) = τ`.
//! Differentiating that identity, `∂ID/∂x + M ∂q̈/∂x = 0` for `x = q, q̇`
//! (with `∂ID/∂q̈ = M`), so
//!
//! ```text
//! ∂q̈/∂q = −M⁻¹ ∂ID/∂q,   ∂q̈/∂q̇ = −M⁻¹ ∂ID/∂q̇   (both at q̈ = FD(…)),   ∂q̈/∂τ = M⁻¹
//! ```
//!
//! the identity Carpentier and Mansard's ABA derivatives use. The emitted
//! functions form M and the bias in one pass, M⁻¹ once, `q̈ = M⁻¹ (τ − bias)`,
//! then the inverse-dynamics derivatives at that `q̈` and two products by M⁻¹.
//! The plain functions run their `_with_trig` twins over one `JointTrig` and
//! one `Prepared`, so the two symbolic calls share the sines, cosines and
//! parameter-only values.
//!
//! The products stay dense `M⁻¹ · ∂τ/∂x`: `M⁻¹` is returned anyway (it is
//! `∂q̈/∂τ`), and solving with the `L D Lᵀ` factors instead costs the same,
//! `DOF² (2 DOF − 1)` flops per matrix (a forward and a back substitution of
//! `DOF (DOF − 1)` flops and `DOF` products per column), so reusing the
//! factors would not save work.

use super::select::Selection;
use proc_macro2::TokenStream;
use quote::quote;

/// The derivative items `selection` has (all of them by default).
pub(super) fn items(na: &syn::Path, selection: &Selection) -> TokenStream {
    let args = super::hand_written::argument_docs(true, true);
    let vector = quote!(#na::SVector<f64, DOF>);
    let matrix = quote!(#na::SMatrix<f64, DOF, DOF>);
    let forces = quote!([#na::Vector3<f64>; N_INTERACTION]);
    let result = quote!(::core::result::Result<ForwardDerivatives, SingularMassMatrix>);
    let mut out = TokenStream::new();
    let mut item = |name: &str, tokens: TokenStream| {
        if selection.has(name) {
            out.extend(tokens);
        }
    };
    item(
        "rigid_body_torque_derivatives",
        quote! {
            /// The partial derivatives of the rigid-body torque, from
            /// [`rigid_body_torque_derivatives`]: entry `(i, j)` is ∂τ_i/∂x_j.
            #[derive(Debug, Clone, Copy, PartialEq)]
            pub struct TorqueDerivatives {
                /// ∂τ/∂q.
                pub dtau_dq: #matrix,
                /// ∂τ/∂q̇.
                pub dtau_dqd: #matrix,
            }
        },
    );
    item(
        "inverse_dynamics_derivatives",
        quote! {
            /// The partial derivatives of eq. (18), from [`inverse_dynamics_derivatives`]:
            /// entry `(i, j)` is ∂τ_i/∂x_j.
            #[derive(Debug, Clone, Copy, PartialEq)]
            pub struct InverseDynamicsDerivatives {
                /// ∂τ/∂q.
                pub dtau_dq: #matrix,
                /// ∂τ/∂q̇.
                pub dtau_dqd: #matrix,
                /// ∂τ/∂Γ_k = −J_kᵀ per interaction point k (DOF × 3, ground-frame
                /// force components), in [`INTERACTION_POINTS`] order.
                pub dtau_dforces: [#na::SMatrix<f64, DOF, 3>; N_INTERACTION],
            }
        },
    );
    item(
        "mass_matrix_inverse",
        quote! {
            /// M(q)⁻¹, by [`mass_matrix`] and the unrolled [`invert_mass_matrix`]
            /// (structural zeros skipped). Errors when M is not numerically
            /// positive definite or the inputs are not finite.
            #[inline]
            pub fn mass_matrix_inverse(
                q: &#vector,
                p: &Params,
            ) -> ::core::result::Result<#matrix, SingularMassMatrix> {
                invert_mass_matrix(&mass_matrix(q, p))
            }

            /// [`mass_matrix_inverse`] over precomputed sines and cosines `trig`
            /// ([`JointTrig::new`]) and parameter-only values `k` ([`Prepared::new`]).
            #[inline]
            pub fn mass_matrix_inverse_with_trig(
                trig: &JointTrig,
                k: &Prepared,
            ) -> ::core::result::Result<#matrix, SingularMassMatrix> {
                invert_mass_matrix(&mass_matrix_with_trig(trig, k))
            }
        },
    );
    let forward_struct = quote! {
        /// Forward dynamics and its partial derivatives, from
        /// [`forward_dynamics_derivatives`] or [`rigid_body_forward_dynamics_derivatives`]:
        /// entry `(i, j)` is ∂q̈_i/∂x_j.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct ForwardDerivatives {
            /// q̈, the forward dynamics itself.
            pub qdd: #vector,
            /// ∂q̈/∂q = −M⁻¹ ∂τ/∂q at this q̈.
            pub dqdd_dq: #matrix,
            /// ∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇ at this q̈.
            pub dqdd_dqd: #matrix,
            /// M(q)⁻¹, which is also ∂q̈/∂τ.
            pub minv: #matrix,
        }
    };
    // Emitted once, with whichever forward derivative comes first.
    let mut forward_struct = Some(forward_struct);
    let mut take_struct = || forward_struct.take().unwrap_or_default();
    let body = |mb: TokenStream, d: TokenStream| {
        quote! {
            let mb = #mb;
            let minv = invert_mass_matrix(&mb.mass_matrix)?;
            let qdd = minv * (tau - mb.bias);
            if !qdd.iter().all(|v| v.is_finite()) {
                return ::core::result::Result::Err(SingularMassMatrix);
            }
            let d = #d;
            ::core::result::Result::Ok(ForwardDerivatives {
                qdd,
                dqdd_dq: -(minv * d.dtau_dq),
                dqdd_dqd: -(minv * d.dtau_dqd),
                minv,
            })
        }
    };
    if selection.has("rigid_body_forward_dynamics_derivatives") {
        let s = take_struct();
        // The plain function is its twin over `JointTrig::new` and `Prepared::new`:
        // the bias and the derivatives would otherwise each compute the sines,
        // cosines and parameter-only values (12 sin/cos and 326 flops more on the
        // serial upper limb); bit for bit the same result.
        let plain =
            quote!(rigid_body_forward_dynamics_derivatives_with_trig(&JointTrig::new(q), qd, tau, &Prepared::new(p)));
        let twin = body(
            quote!(mass_matrix_and_rigid_bias_with_trig(trig, qd, k)),
            quote!(rigid_body_torque_derivatives_with_trig(trig, qd, &qdd, k)),
        );
        item(
            "rigid_body_forward_dynamics_derivatives",
            quote! {
                #s
                /// Rigid-body forward dynamics ([`rigid_body_forward_dynamics`], no friction,
                /// interaction forces or λ_u) and its derivatives: q̈, ∂q̈/∂q, ∂q̈/∂q̇ and
                /// ∂q̈/∂τ = M⁻¹, what numeric libraries call the ABA derivatives. From the
                /// identity ID(q, q̇, FD(q, q̇, τ)) = τ: ∂q̈/∂x = −M⁻¹ ∂τ/∂x at that q̈,
                /// with [`rigid_body_torque_derivatives`] and [`invert_mass_matrix`].
                /// Errors when M is not positive definite or the inputs are not finite.
                #[inline]
                pub fn rigid_body_forward_dynamics_derivatives(
                    q: &#vector,
                    qd: &#vector,
                    tau: &#vector,
                    p: &Params,
                ) -> #result {
                    #plain
                }

                /// [`rigid_body_forward_dynamics_derivatives`] over precomputed sines and
                /// cosines `trig` ([`JointTrig::new`]) and parameter-only values `k`
                /// ([`Prepared::new`]).
                #[inline]
                pub fn rigid_body_forward_dynamics_derivatives_with_trig(
                    trig: &JointTrig,
                    qd: &#vector,
                    tau: &#vector,
                    k: &Prepared,
                ) -> #result {
                    #twin
                }
            },
        );
    }
    if selection.has("forward_dynamics_derivatives") {
        let s = take_struct();
        // As for the rigid-body one: one `JointTrig` and one `Prepared` for both calls.
        let plain = quote!(forward_dynamics_derivatives_with_trig(
            &JointTrig::new(q),
            qd,
            tau,
            forces,
            lambda,
            &Prepared::new(p)
        ));
        let twin = body(
            quote!(mass_matrix_and_bias_with_trig(trig, qd, forces, lambda, k)),
            quote!(inverse_dynamics_derivatives_with_trig(trig, qd, &qdd, forces, lambda, k)),
        );
        item(
            "forward_dynamics_derivatives",
            quote! {
                #s
                /// Forward dynamics of the complete eq. (18) ([`forward_dynamics`]) and its
                /// derivatives: q̈, ∂q̈/∂q, ∂q̈/∂q̇ and ∂q̈/∂τ = M⁻¹ (then ∂q̈/∂λ_u = M⁻¹ and
                /// ∂q̈/∂Γ_k = −M⁻¹ ∂τ/∂Γ_k = M⁻¹ J_kᵀ). From the identity
                /// ID(q, q̇, FD(…), Γ, λ_u) = τ: ∂q̈/∂x = −M⁻¹ ∂τ/∂x at that q̈, with
                /// [`inverse_dynamics_derivatives`] and [`invert_mass_matrix`]. Errors when
                /// M is not positive definite or the inputs are not finite.
                #args
                #[inline]
                pub fn forward_dynamics_derivatives(
                    q: &#vector,
                    qd: &#vector,
                    tau: &#vector,
                    forces: &#forces,
                    lambda: &#vector,
                    p: &Params,
                ) -> #result {
                    #plain
                }

                /// [`forward_dynamics_derivatives`] over precomputed sines and cosines
                /// `trig` ([`JointTrig::new`]) and parameter-only values `k`
                /// ([`Prepared::new`]).
                #args
                #[inline]
                pub fn forward_dynamics_derivatives_with_trig(
                    trig: &JointTrig,
                    qd: &#vector,
                    tau: &#vector,
                    forces: &#forces,
                    lambda: &#vector,
                    k: &Prepared,
                ) -> #result {
                    #twin
                }
            },
        );
    }
    item(
        "step_implicit",
        quote! {
            /// One linearly implicit trapezoidal step (one-stage Rosenbrock, γ = ½) of
            /// length `dt` \[s\] of the state `(q, q̇)` under constant `tau`, `forces`
            /// and `lambda`, with [`forward_dynamics_derivatives`]: with
            /// `A_q = ∂q̈/∂q`, `A_v = ∂q̈/∂q̇`,
            /// `(1 − (dt/2) A_v − (dt²/4) A_q) Δv = dt q̈ + (dt²/2) A_q q̇`,
            /// `q̇' = q̇ + Δv`, `q' = q + (dt/2)(q̇ + q̇')`.
            ///
            /// A-stable (a stiff decaying mode such as a sharp smooth-Coulomb law near
            /// q̇ = 0 is damped at any `dt`, where RK4 needs `dt` below 2.8 over its
            /// rate), second order, and the trapezoidal rule itself on a linear
            /// conservative system, so energy-consistent. One forward dynamics with its
            /// derivatives and one DOF × DOF LU solve per step. Errors when M or the
            /// step's matrix is singular or the inputs are not finite.
            #args
            #[inline]
            pub fn step_implicit(
                q: &#vector,
                qd: &#vector,
                tau: &#vector,
                forces: &#forces,
                lambda: &#vector,
                dt: f64,
                p: &Params,
            ) -> ::core::result::Result<(#vector, #vector), SingularMassMatrix> {
                let d = forward_dynamics_derivatives(q, qd, tau, forces, lambda, p)?;
                let h = dt / 2.0;
                let a = <#matrix>::identity() - d.dqdd_dqd * h - d.dqdd_dq * (h * h);
                let rhs = d.qdd * dt + d.dqdd_dq * qd * (dt * h);
                let dv = a.lu().solve(&rhs).ok_or(SingularMassMatrix)?;
                let qd_next = qd + dv;
                let q_next = q + (qd + qd_next) * h;
                if q_next.iter().chain(qd_next.iter()).all(|v| v.is_finite()) {
                    ::core::result::Result::Ok((q_next, qd_next))
                } else {
                    ::core::result::Result::Err(SingularMassMatrix)
                }
            }
        },
    );
    out
}
