//! The symbolic model: ids of every kinematic quantity of a [`Layout`].
//!
//! ## Conventions
//! - All vectors are in the ground frame: positions [m], linear velocities
//!   [m/s], accelerations [m/s²], angular velocities [rad/s], angular
//!   accelerations [rad/s²]. Orientations map body-frame vectors to the ground.
//! - `linear_jacobians[p]` is `∂v_p/∂q̇`, 3 × DOF: row `k` is the ground-frame
//!   axis x, y, z, column `i` is coordinate `i`.
//! - `end_jacobian` is the geometric Jacobian of the end point, 6 × DOF: rows
//!   0–2 its linear velocity, rows 3–5 its body's angular velocity (ground frame).
//! - `end_jacobian_dot_qd` is `J̇ q̇` (6 rows, same order): the end point's linear
//!   and angular acceleration with `q̈ = 0`.
//!
//! Velocities and accelerations come from the recursion (`v = v_o + ω × r`,
//! `a = a_o + α × r + ω × (ω × r)`), which yields the same closed forms as
//! differentiating positions, with much smaller expression DAGs; the unit tests
//! check one against the other.

mod dynamics;
mod kinematics;
mod newton_euler_ground;
mod newton_euler_local;
pub(crate) mod vec3;

pub use dynamics::{christoffel, Dynamics, External};
pub use vec3::{M3, V3};

use crate::expr::{ExprId, Pool};
use crate::layout::Layout;

/// Kinematics of one body (the ground is body 0).
#[derive(Debug, Clone, Copy)]
pub struct BodyKinematics {
    /// Orientation `R` (body → ground), row-major.
    pub rotation: M3,
    /// Position of the body origin.
    pub position: V3,
    /// Angular velocity `ω`.
    pub angular_velocity: V3,
    /// Angular acceleration `α`.
    pub angular_acceleration: V3,
    /// Velocity of the body origin.
    pub velocity: V3,
    /// Acceleration of the body origin.
    pub acceleration: V3,
}

/// Position, velocity and acceleration of one named point.
#[derive(Debug, Clone, Copy)]
pub struct PointKinematics {
    /// Position.
    pub position: V3,
    /// Linear velocity.
    pub velocity: V3,
    /// Linear acceleration.
    pub acceleration: V3,
}

/// Where a joint sits and turns, in the ground frame.
#[derive(Debug, Clone, Copy)]
pub struct JointFrame {
    /// `r`: from the parent body's origin to the joint (including a prismatic slide).
    pub offset: V3,
    /// `w`: the axis in the ground frame (zero for fixed joints).
    pub axis: V3,
}

/// A layout's symbolic model. Build with [`Model::new`].
#[derive(Debug, Clone)]
pub struct Model {
    /// The expression arena every id below lives in.
    pub pool: Pool,
    /// The validated layout.
    pub layout: Layout,
    /// Per body, ground first.
    pub bodies: Vec<BodyKinematics>,
    /// Per named point, in layout order.
    pub points: Vec<PointKinematics>,
    /// Per named point, its linear Jacobian as `[column i][row k]`.
    pub linear_jacobians: Vec<Vec<V3>>,
    /// Index of the end point (the layout's `end`, else its last chain point).
    pub end_point: usize,
    /// Geometric Jacobian of the end point, `[column i][row k]`, 6 rows.
    pub end_jacobian: Vec<[ExprId; 6]>,
    /// `J̇ q̇` of the end point, 6 rows.
    pub end_jacobian_dot_qd: [ExprId; 6],
    /// Gravity acceleration, ground frame.
    pub gravity: V3,
    /// Per joint, its offset and ground-frame axis.
    pub joint_frames: Vec<JointFrame>,
    /// The dynamics terms.
    pub dynamics: Dynamics,
}

impl Model {
    /// Derives every kinematic quantity of `layout`.
    pub fn new(layout: &Layout) -> Model {
        kinematics::derive(layout)
    }

    /// Number of distinct expression nodes in the arena.
    pub fn node_count(&self) -> usize {
        self.pool.len()
    }
}

#[cfg(test)]
mod tests;
