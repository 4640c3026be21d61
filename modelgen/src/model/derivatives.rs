//! Exact partial derivatives of the inverse dynamics, for the emitted
//! `rigid_body_torque_derivatives` and `inverse_dynamics_derivatives`.
//!
//! # Math
//!
//! `τ(q, q̇, q̈, Γ, λ_u)` is the paper's eq. (18) (`Dynamics::total`),
//! `τ_rb(q, q̇, q̈) = M q̈ + C q̇ + g` its rigid-body part
//! (`Dynamics::rigid_body`). This module forms, row `i` = torque `i`,
//! column `j` = coordinate `j`:
//! - `∂τ/∂q` and `∂τ/∂q̇` (`∂τ/∂q̈` is `M`, emitted already);
//! - `∂τ/∂Γ_j = −J_jᵀ`, DOF × 3 per interaction point: eq. (18) subtracts
//!   `J_jᵀ Γ_j`, so a force along a point's motion lowers the actuator torque
//!   (the same sign as the `forces` argument everywhere); `∂τ/∂λ_u = −1` is
//!   not formed;
//! - `∂v_k/∂q` of each interaction point's velocity (3 × DOF), for an
//!   estimator or controller of the contact (`∂v_k/∂q̇` is the point's linear
//!   Jacobian, emitted already).
//!
//! # Why this is forward mode over the recursion
//!
//! The torques are DAGs over the Newton–Euler pass's intermediate vectors
//! (hash-consing keeps each body's velocity, acceleration and wrench one
//! node), and [`Pool::partial`] memoizes per `(node, variable)`. So
//! differentiating the roots is forward-mode differentiation of the pass:
//! each intermediate is differentiated once per variable, never the
//! flattened expression of `τ`. A derivative node that equals a node of the
//! function itself (e.g. `∂(m x)/∂x = m`, or a rotated axis that appears in
//! both) is the same id, so a function that returns both shares it.
//!
//! Coordinate `j`'s sine and cosine are atoms with `∂ sin q_j/∂q_j = cos q_j`,
//! so the derivative stays in the `JointTrig` atoms the `_with_trig` twins
//! read. The exact Coulomb law `sign(q̇)` has derivative 0 (almost
//! everywhere); the smooth law `tanh(q̇/ε)` is differentiated exactly.
//!
//! Computed after every other quantity of the model, so that adding these
//! nodes does not renumber, and so change the emitted code of, any other
//! function.

use super::Model;
use crate::expr::{ExprId, Pool, Var};

/// The partial derivatives of the inverse dynamics (see the module documentation).
#[derive(Debug, Clone, Default)]
pub struct Derivatives {
    /// `∂τ_rb/∂q`, `[i][j]` = `∂τ_rb,i/∂q_j`.
    pub rigid_dq: Vec<Vec<ExprId>>,
    /// `∂τ_rb/∂q̇`.
    pub rigid_dqd: Vec<Vec<ExprId>>,
    /// `∂τ/∂q` of eq. (18), friction and interaction forces included.
    pub total_dq: Vec<Vec<ExprId>>,
    /// `∂τ/∂q̇` of eq. (18).
    pub total_dqd: Vec<Vec<ExprId>>,
    /// Per interaction point `j`, `∂τ/∂Γ_j = −J_jᵀ`: `[j][i][axis]`.
    pub total_dforces: Vec<Vec<[ExprId; 3]>>,
    /// Per interaction point `k`, `∂v_k/∂q` of its ground-frame velocity:
    /// `[k][axis][j]` (`∂v/∂q̇` is its linear Jacobian).
    pub interaction_velocity_dq: Vec<[Vec<ExprId>; 3]>,
}

/// Jacobian `[i][j] = ∂roots_i/∂var(j)` over `dof` variables.
fn jacobian(p: &mut Pool, roots: &[ExprId], dof: usize, var: fn(u32) -> Var) -> Vec<Vec<ExprId>> {
    roots.iter().map(|&r| (0..dof).map(|j| p.partial(r, var(j as u32))).collect()).collect()
}

/// The derivatives of `model`'s dynamics; `None` without mass data.
pub(super) fn derive(model: &mut Model) -> Option<Derivatives> {
    if model.layout.inertias.is_empty() {
        return None;
    }
    let dof = model.layout.dof();
    let d = &model.dynamics;
    let (rigid, total) = (d.rigid_body.clone(), d.total.clone());
    let atoms: Vec<[u32; 3]> = (0..model.layout.interaction_points.len())
        .map(|j| {
            let atom = |axis| d.force_atom(j, axis).expect("every interaction point has force atoms") as u32;
            [atom(0), atom(1), atom(2)]
        })
        .collect();
    let p = &mut model.pool;
    let rigid_dq = jacobian(p, &rigid, dof, Var::Q);
    let rigid_dqd = jacobian(p, &rigid, dof, Var::Qd);
    let total_dq = jacobian(p, &total, dof, Var::Q);
    let total_dqd = jacobian(p, &total, dof, Var::Qd);
    let total_dforces =
        atoms.iter().map(|a| total.iter().map(|&t| a.map(|k| p.partial(t, Var::Ext(k)))).collect()).collect();
    let velocities: Vec<[ExprId; 3]> =
        model.layout.interaction_points.iter().map(|&point| model.points[point].velocity).collect();
    let p = &mut model.pool;
    let interaction_velocity_dq = velocities
        .iter()
        .map(|v| v.map(|axis| (0..dof).map(|j| p.partial(axis, Var::Q(j as u32))).collect()))
        .collect();
    Some(Derivatives { rigid_dq, rigid_dqd, total_dq, total_dqd, total_dforces, interaction_velocity_dq })
}
