//! What the two Newton–Euler passes (`newton_euler_local`, `newton_euler_ground`)
//! take and give: point loads on the bodies' wrenches, and the joint torques
//! and kinetic energies of a pass.

use super::vec3::V3;
use crate::expr::ExprId;

/// The result of a Newton–Euler pass: joint torques with gravity atoms, and
/// each mass item's `2 T_k = m |v_c|² + ω_bᵀ I ω_b`.
pub(super) struct Pass {
    pub(super) tau: Vec<ExprId>,
    pub(super) kinetic: Vec<ExprId>,
    /// Per load, its point's velocity in the pass's frame.
    pub(super) load_velocity: Vec<V3>,
    /// Per joint, the wrench its child's subtree exerts across it, as carried
    /// into the parent group's frame: `[force, moment about the parent
    /// group's origin]` (body-frame pass only; `None` for fixed joints, and
    /// empty for the ground-frame pass). The serial derivatives read the
    /// rows above a joint off it (see `derivatives`).
    pub(super) carried: Vec<Option<[V3; 2]>>,
}

/// A force the actuators must supply at a named point, on top of the inertial
/// and gravity wrenches: it adds `J_pᵀ L` to τ. The pass folds it into its
/// body's wrench (≈ 20 flops) instead of forming the point's Jacobian.
pub(super) struct Load {
    /// The point's index.
    pub(super) point: usize,
    /// `L`.
    pub(super) force: V3,
    /// The axes `force` is written in.
    pub(super) frame: LoadFrame,
}

/// Axes of a [`Load`].
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum LoadFrame {
    /// The ground frame.
    Ground,
    /// Whatever frame the pass works in at the point's body (placeholder
    /// atoms, replaced by expressions in that frame after the pass).
    Pass,
}
