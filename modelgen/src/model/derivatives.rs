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
//! # Per convention
//!
//! - Absolute (ground-frame pass): forward mode over the torques as emitted.
//!   A joint's rotation is elementary there and reaches only its own body,
//!   so `∂/∂q_j` stays local (1.9× the function's flops on the upper limb).
//! - Serial (body-frame pass): a coordinate moves its whole subtree, so
//!   `∂/∂q_j` travels down every frame below joint `j` and back up. The rows
//!   at and below joint `j` stay forward mode — the perturbation has to go
//!   down the subtree anyway (Carpentier and Mansard's composite inertias
//!   would replace that walk by 6 × 6 composites of the inertia and its rate
//!   per body, which in body frames cost more than the walk at 7 DOF: each
//!   composite is carried through a rotation, where forward mode carries a
//!   few sparse vectors) — but the rows above it are read off the wrench
//!   carried across joint `j` and the joint twists above it, shared by the
//!   `q` and `q̇` columns (`derivatives_local`). The pass is differentiated
//!   before its like terms are collected (`dynamics::RawPass`), where that
//!   wrench is still a node. On the serial upper limb (`modelgen stats`,
//!   `_with_trig` twins) the rigid-body derivatives cost 4,759 flops instead
//!   of 4,864 by plain forward mode over the collected torques, eq. (18)'s
//!   6,329 instead of 6,470 (like terms collected over the derivatives
//!   afterwards, which also keeps `Prepared` at its size): a small gain,
//!   because forward mode's transports up the chain are sparse already; the
//!   walk down the subtree (≈ 45 flops per joint pair and coordinate) is the
//!   bulk, and stays.
//!
//! Coordinate `j`'s sine and cosine are atoms with `∂ sin q_j/∂q_j = cos q_j`,
//! so the derivative stays in the `JointTrig` atoms the `_with_trig` twins
//! read. The exact Coulomb law `sign(q̇)` has derivative 0 (almost
//! everywhere); the smooth law `tanh(q̇/ε)` is differentiated exactly.
//!
//! Computed after every other quantity of the model, so that adding these
//! nodes does not renumber, and so change the emitted code of, any other
//! function.

use super::derivatives_local::Twists;
use super::dynamics::RawPass;
use super::vec3::V3;
use super::Model;
use crate::expr::{ExprId, Pool, Var};
use crate::layout::Layout;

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

/// `[∂τ/∂q, ∂τ/∂q̇]` of the body-frame pass `raw`: the rigid body's torque
/// (`local = None`), or eq. (18)'s with the joint-local terms `local =
/// (τ_r, λ_u)` added. Rows at and below a column's joint by forward mode over
/// the raw pass (its like terms not collected, so that the wrench carried
/// across each joint is a node), rows above it from that wrench (see
/// `derivatives_local`); `τ_r` and `λ_u` by forward mode everywhere.
fn serial(
    p: &mut Pool,
    layout: &Layout,
    twists: &Twists,
    raw: &RawPass,
    local: Option<&(Vec<ExprId>, Vec<ExprId>)>,
) -> [Vec<Vec<ExprId>>; 2] {
    let dof = layout.dof();
    let mut roots = raw.tau.clone();
    for [f, n] in raw.carried.iter().flatten() {
        roots.extend(f.iter().chain(n));
    }
    let subbed = raw.substitute(p, &roots, local.is_some());
    let mut rest = subbed[dof..].iter().copied();
    let mut next3 = || -> V3 { std::array::from_fn(|_| rest.next().expect("three ids per vector")) };
    let carried: Vec<Option<[V3; 2]>> = raw.carried.iter().map(|c| c.map(|_| [next3(), next3()])).collect();
    let tau = &subbed[..dof];
    [Var::Q as fn(u32) -> Var, Var::Qd].map(|var| {
        let above = twists.above_diagonal(p, layout, &carried, var);
        (0..dof)
            .map(|i| {
                (0..dof)
                    .map(|j| {
                        let x = var(j as u32);
                        let pass = match above[i][j] {
                            Some(e) => e,
                            None => p.partial(tau[i], x),
                        };
                        match local {
                            Some((friction, disturbance)) => {
                                let f = p.partial(friction[i], x);
                                let l = p.partial(disturbance[i], x);
                                let t = p.add(pass, f);
                                p.sub(t, l)
                            }
                            None => pass,
                        }
                    })
                    .collect()
            })
            .collect()
    })
}

/// `matrices` with like terms collected across all of them at once (as
/// `dynamics` does for the torques), which the uncollected pass leaves to do.
fn collect<const N: usize>(p: &mut Pool, mut matrices: [Vec<Vec<ExprId>>; N]) -> [Vec<Vec<ExprId>>; N] {
    let roots: Vec<ExprId> = matrices.iter().flatten().flatten().copied().collect();
    let collected = p.collect_like_terms(&roots);
    for (slot, new) in matrices.iter_mut().flatten().flatten().zip(collected) {
        *slot = new;
    }
    matrices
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
    let raw = d.raw.clone();
    let local = (d.joint_friction.clone(), d.disturbance.clone());
    let p = &mut model.pool;
    let [rigid_dq, rigid_dqd, total_dq, total_dqd] = if raw.carried.is_empty() {
        [
            jacobian(p, &rigid, dof, Var::Q),
            jacobian(p, &rigid, dof, Var::Qd),
            jacobian(p, &total, dof, Var::Q),
            jacobian(p, &total, dof, Var::Qd),
        ]
    } else {
        let twists = Twists::new(p, &model.layout);
        let [rq, rqd] = serial(p, &model.layout, &twists, &raw, None);
        let [tq, tqd] = serial(p, &model.layout, &twists, &raw, Some(&local));
        collect(p, [rq, rqd, tq, tqd])
    };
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
