//! The hand-written (non-symbolic) dynamics items of an emitted module: the
//! structs the dynamics functions return, forward dynamics (eq. (18) and
//! rigid-body) by the emitted `solve_mass_matrix` (`emit::solve`), and
//! simulation steps built on it.

use super::select::Selection;
use proc_macro2::TokenStream;
use quote::quote;

/// The doc paragraph of the `forces` argument (Γ) of the emitted functions.
const FORCES_DOC: &str = " `forces[j]` is Γ_j \\[N\\], the force the environment (the patient, a \
    load) exerts on the arm at the interaction point [`INTERACTION_POINTS`]`[j]`, in ground-frame \
    coordinates. It enters eq. (18) as `− Σ_j J_jᵀ Γ_j` (J_j: that point's linear Jacobian): a \
    force along the motion lowers the torque the actuators supply. No force: \
    `[Vector3::zeros(); N_INTERACTION]`.";

/// The doc paragraph of the `lambda` argument (λ_u).
const LAMBDA_DOC: &str = " `lambda` is λ_u, a disturbance in joint space: `lambda[i]` \\[N m, or N \
    for a prismatic coordinate\\] acts on coordinate `i` alongside the actuators (the patient's \
    own joint torque, an unmodelled load), so eq. (18) subtracts it: `τ = … − λ_u`. None: \
    `SVector::zeros()`.";

/// The doc paragraphs explaining `forces` and `lambda`, for a function that
/// takes them.
pub(super) fn argument_docs(forces: bool, lambda: bool) -> TokenStream {
    let docs = [(forces, FORCES_DOC), (lambda, LAMBDA_DOC)].into_iter().filter(|(on, _)| *on).map(|(_, d)| d);
    quote!(#(#[doc = ""] #[doc = #docs])*)
}

/// The structs of the dynamics functions `selection` has, `SingularMassMatrix`
/// (with `solve_mass_matrix`; `impl core::error::Error` when `no_std`, else
/// `std`'s) and the hand-written functions it has. With every function the
/// tokens are those of one `quote!` of all the items in this order.
pub(super) fn items(na: &syn::Path, selection: &Selection, no_std: bool) -> TokenStream {
    let args = argument_docs(true, true);
    let error_trait = if no_std { quote!(::core::error::Error) } else { quote!(::std::error::Error) };
    let mut out = TokenStream::new();
    let mut item = |name: &str, tokens: TokenStream| {
        if selection.has(name) {
            out.extend(tokens);
        }
    };
    item(
        "inverse_dynamics_breakdown",
        quote! {
        /// Joint torques split as the paper's Fig. 23 plots them; `total` is eq. (18):
        /// `inertial + coriolis + gravity + friction − external − λ_u`.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct TorqueBreakdown {
            /// M(q) q̈.
            pub inertial: #na::SVector<f64, DOF>,
            /// C(q, q̇) q̇.
            pub coriolis: #na::SVector<f64, DOF>,
            /// g(q).
            pub gravity: #na::SVector<f64, DOF>,
            /// τ_f = τ_r + τ_s.
            pub friction: #na::SVector<f64, DOF>,
            /// Σ_j J_jᵀ Γ_j.
            pub external: #na::SVector<f64, DOF>,
            /// τ.
            pub total: #na::SVector<f64, DOF>,
        }
        },
    );
    item(
        "mass_matrix_and_bias",
        quote! {
        /// M(q) and the bias torques τ(q̈ = 0), from [`mass_matrix_and_bias`].
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct MassAndBias {
            /// M(q).
            pub mass_matrix: #na::SMatrix<f64, DOF, DOF>,
            /// C q̇ + g + τ_f − Σ JᵀΓ − λ_u.
            pub bias: #na::SVector<f64, DOF>,
        }
        },
    );
    item(
        "mass_matrix_and_rigid_bias",
        quote! {
        /// M(q) and the rigid-body bias C q̇ + g, from [`mass_matrix_and_rigid_bias`].
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct MassAndRigidBias {
            /// M(q).
            pub mass_matrix: #na::SMatrix<f64, DOF, DOF>,
            /// C(q, q̇) q̇ + g(q).
            pub bias: #na::SVector<f64, DOF>,
        }
        },
    );
    item(
        "dynamics_terms",
        quote! {
        /// M, C q̇, g and the end Jacobian, from [`dynamics_terms`].
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct DynamicsTerms {
            /// M(q).
            pub mass_matrix: #na::SMatrix<f64, DOF, DOF>,
            /// C(q, q̇) q̇.
            pub coriolis: #na::SVector<f64, DOF>,
            /// g(q).
            pub gravity: #na::SVector<f64, DOF>,
            /// The end point's geometric Jacobian (rows 0–2 linear, 3–5 angular).
            pub end_jacobian: #na::SMatrix<f64, 6, DOF>,
        }
        },
    );
    item(
        "solve_mass_matrix",
        quote! {
        /// Forward dynamics failed: M(q) is not numerically positive definite
        /// (a singular configuration, or non-finite inputs).
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub struct SingularMassMatrix;

        impl ::core::fmt::Display for SingularMassMatrix {
            fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                f.write_str("the mass matrix is not positive definite at this state")
            }
        }

        impl #error_trait for SingularMassMatrix {}
        },
    );
    item(
        "forward_dynamics",
        quote! {
        /// Forward dynamics of the paper's eq. (18): q̈ solving
        /// M(q) q̈ = τ − bias(q, q̇, Γ, λ_u), with [`mass_matrix_and_bias`] and
        /// [`solve_mass_matrix`] (no allocation). Errors instead of returning NaN
        /// when M is not positive definite or the inputs are not finite.
        #args
        #[inline]
        pub fn forward_dynamics(
            q: &#na::SVector<f64, DOF>,
            qd: &#na::SVector<f64, DOF>,
            tau: &#na::SVector<f64, DOF>,
            forces: &[#na::Vector3<f64>; N_INTERACTION],
            lambda: &#na::SVector<f64, DOF>,
            p: &Params,
        ) -> ::core::result::Result<#na::SVector<f64, DOF>, SingularMassMatrix> {
            let mb = mass_matrix_and_bias(q, qd, forces, lambda, p);
            solve_mass_matrix(&mb.mass_matrix, &(tau - mb.bias))
        }

        /// [`forward_dynamics`] for a control loop, with the sines and cosines of
        /// `q` precomputed in `trig` ([`JointTrig::new`]) and the parameter-only
        /// values in `k` ([`Prepared::new`]): the same result, without calling
        /// `sin_cos` or recomputing lumped inertias.
        #args
        #[inline]
        pub fn forward_dynamics_with_trig(
            trig: &JointTrig,
            qd: &#na::SVector<f64, DOF>,
            tau: &#na::SVector<f64, DOF>,
            forces: &[#na::Vector3<f64>; N_INTERACTION],
            lambda: &#na::SVector<f64, DOF>,
            k: &Prepared,
        ) -> ::core::result::Result<#na::SVector<f64, DOF>, SingularMassMatrix> {
            let mb = mass_matrix_and_bias_with_trig(trig, qd, forces, lambda, k);
            solve_mass_matrix(&mb.mass_matrix, &(tau - mb.bias))
        }
        },
    );
    item(
        "rigid_body_forward_dynamics",
        quote! {
        /// Rigid-body forward dynamics, what numeric libraries call ABA:
        /// q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)), without friction, interaction
        /// forces or λ_u, with [`mass_matrix_and_rigid_bias`] and
        /// [`solve_mass_matrix`] (no allocation). Errors instead of returning NaN
        /// when M is not positive definite or the inputs are not finite.
        #[inline]
        pub fn rigid_body_forward_dynamics(
            q: &#na::SVector<f64, DOF>,
            qd: &#na::SVector<f64, DOF>,
            tau: &#na::SVector<f64, DOF>,
            p: &Params,
        ) -> ::core::result::Result<#na::SVector<f64, DOF>, SingularMassMatrix> {
            let mb = mass_matrix_and_rigid_bias(q, qd, p);
            solve_mass_matrix(&mb.mass_matrix, &(tau - mb.bias))
        }

        /// [`rigid_body_forward_dynamics`] for a control loop, with the sines and
        /// cosines of `q` precomputed in `trig` ([`JointTrig::new`]) and the
        /// parameter-only values in `k` ([`Prepared::new`]): the same result,
        /// without calling `sin_cos` or recomputing lumped inertias.
        #[inline]
        pub fn rigid_body_forward_dynamics_with_trig(
            trig: &JointTrig,
            qd: &#na::SVector<f64, DOF>,
            tau: &#na::SVector<f64, DOF>,
            k: &Prepared,
        ) -> ::core::result::Result<#na::SVector<f64, DOF>, SingularMassMatrix> {
            let mb = mass_matrix_and_rigid_bias_with_trig(trig, qd, k);
            solve_mass_matrix(&mb.mass_matrix, &(tau - mb.bias))
        }
        },
    );
    item(
        "step_rk4",
        quote! {
        /// One classical Runge–Kutta (RK4) step of length `dt` \[s\] of the state
        /// `(q, q̇)` under constant `tau`, `forces` and `lambda` (the parameter-only
        /// values computed once for its four [`forward_dynamics`] evaluations).
        #args
        #[inline]
        pub fn step_rk4(
            q: &#na::SVector<f64, DOF>,
            qd: &#na::SVector<f64, DOF>,
            tau: &#na::SVector<f64, DOF>,
            forces: &[#na::Vector3<f64>; N_INTERACTION],
            lambda: &#na::SVector<f64, DOF>,
            dt: f64,
            p: &Params,
        ) -> ::core::result::Result<(#na::SVector<f64, DOF>, #na::SVector<f64, DOF>), SingularMassMatrix> {
            let k = Prepared::new(p);
            let f = |q: &#na::SVector<f64, DOF>, qd: &#na::SVector<f64, DOF>| {
                forward_dynamics_with_trig(&JointTrig::new(q), qd, tau, forces, lambda, &k)
            };
            let k1v = *qd;
            let k1a = f(q, qd)?;
            let (q2, v2) = (q + k1v * (dt / 2.0), qd + k1a * (dt / 2.0));
            let k2a = f(&q2, &v2)?;
            let (q3, v3) = (q + v2 * (dt / 2.0), qd + k2a * (dt / 2.0));
            let k3a = f(&q3, &v3)?;
            let (q4, v4) = (q + v3 * dt, qd + k3a * dt);
            let k4a = f(&q4, &v4)?;
            let q_next = q + (k1v + v2 * 2.0 + v3 * 2.0 + v4) * (dt / 6.0);
            let qd_next = qd + (k1a + k2a * 2.0 + k3a * 2.0 + k4a) * (dt / 6.0);
            Ok((q_next, qd_next))
        }
        },
    );
    item(
        "step_semi_implicit",
        quote! {
        /// One semi-implicit (symplectic) Euler step: `q̇ ← q̇ + dt q̈(q, q̇)`, then `q ← q + dt q̇`.
        #args
        #[inline]
        pub fn step_semi_implicit(
            q: &#na::SVector<f64, DOF>,
            qd: &#na::SVector<f64, DOF>,
            tau: &#na::SVector<f64, DOF>,
            forces: &[#na::Vector3<f64>; N_INTERACTION],
            lambda: &#na::SVector<f64, DOF>,
            dt: f64,
            p: &Params,
        ) -> ::core::result::Result<(#na::SVector<f64, DOF>, #na::SVector<f64, DOF>), SingularMassMatrix> {
            let qdd = forward_dynamics(q, qd, tau, forces, lambda, p)?;
            let qd_next = qd + qdd * dt;
            Ok((q + qd_next * dt, qd_next))
        }
        },
    );
    out
}
