//! The symbolic model: ids of every kinematic and dynamic quantity of a
//! [`Layout`] (points, bodies, Jacobians; with mass data M, C, g, friction,
//! interaction torques, energies and the paper's eq. (18), see [`Dynamics`]).
//!
//! ## Conventions
//! - All vectors are in the ground frame: positions \[m\], linear velocities
//!   \[m/s\], accelerations \[m/s²\], angular velocities \[rad/s\], angular
//!   accelerations \[rad/s²\]. Orientations map body-frame vectors to the ground.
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

mod base_display;
mod base_parameters;
mod crba;
mod derivatives;
mod derivatives_local;
mod dynamics;
mod grasp;
mod kinematics;
mod lower;
mod motor;
mod newton_euler_ground;
mod newton_euler_local;
mod pass;
mod regressor;
mod regroup;
mod rigid;
pub(crate) mod vec3;

pub use base_display::{base_parameter_formula, BaseFormula};
pub use derivatives::Derivatives;
pub use dynamics::{christoffel, christoffel_symbols, Dynamics, External};
pub use grasp::GraspTerms;
pub use regressor::BaseParameters;
pub use regressor::{Regressor, StandardNames, StandardParameter, BODY_PARAMETER_SUFFIXES};
pub use vec3::{M3, V3};

use crate::error::{Error, Result};
use crate::expr::{ExprId, Pool};
use crate::layout::{Convention, JointKind, Layout, Limits};
use crate::timings::Timings;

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
    /// The standard-parameter regressor and the base parameters, for a
    /// layout with mass data (`None` without, or for a chain too large to
    /// derive its columns symbolically; see `regressor`).
    pub regressor: Option<Regressor>,
    /// The grasped object's quantities (eqs. 7–8), for a layout with a
    /// `grasp:` key (see `grasp`).
    pub grasp: Option<GraspTerms>,
    /// The partial derivatives of the inverse dynamics, for a layout with
    /// mass data (see `derivatives`).
    pub derivatives: Option<Derivatives>,
}

impl Model {
    /// Derives every kinematic and dynamic quantity of `layout`, whatever its
    /// size: a layout read within [`Limits::max_modules`] always derives (it
    /// may take seconds and hundreds of MB near that limit). For untrusted
    /// input, [`Model::try_new`] also bounds the expression growth.
    pub fn new(layout: &Layout) -> Model {
        derive_on_large_stack(layout, &mut Timings::off())
    }

    /// [`Model::new`] within `limits.max_nodes` expression nodes: a layout
    /// whose estimated size (from its counts of revolute joints, points and
    /// mass items, before deriving anything) or actual size (after deriving)
    /// is over the limit gives [`Error::TooManyNodes`].
    pub fn try_new(layout: &Layout, limits: &Limits) -> Result<Model> {
        Model::try_new_timed(layout, limits, &mut Timings::off())
    }

    /// [`Model::try_new`], recording the time of each derivation stage in
    /// `timings` (`model.kinematics`, `model.dynamics`, …).
    pub fn try_new_timed(layout: &Layout, limits: &Limits, timings: &mut Timings) -> Result<Model> {
        let too_many = |nodes, estimated| Error::TooManyNodes {
            file: layout.file.clone(),
            nodes,
            estimated,
            limit: limits.max_nodes,
        };
        let estimate = estimate_nodes(layout);
        if estimate > limits.max_nodes {
            return Err(too_many(estimate, true));
        }
        let model = derive_on_large_stack(layout, timings);
        if model.node_count() > limits.max_nodes {
            return Err(too_many(model.node_count(), false));
        }
        Ok(model)
    }

    /// Number of distinct expression nodes in the arena.
    pub fn node_count(&self) -> usize {
        self.pool.len()
    }
}

/// A rough count of the expression nodes [`Model::new`] makes for `layout`,
/// from its shape alone; it errs low, so that only layouts surely over a limit
/// are refused before deriving.
///
/// Measured on chains of 8 to 200 modules: with `r` revolute joints, serial
/// point Jacobians cost about `8 r` nodes per point and serial dynamics
/// `50 r²` to `120 r²` plus `8 r` per mass item; absolute dynamics about
/// `5 r²` to `10 r²`; prismatic joints next to nothing. The estimate takes the
/// low ends (a test checks that it stays below the actual count of every
/// shipped layout).
pub fn estimate_nodes(layout: &Layout) -> usize {
    let revolute = layout.joints.iter().filter(|j| matches!(j.kind, JointKind::Revolute { .. })).count();
    let (points, masses) = (layout.points.len(), layout.inertias.len());
    let linear = layout.joints.len() + points + masses;
    let (point_cost, square_cost, mass_cost) = match layout.convention {
        Convention::Serial => (8, 50, 8),
        Convention::Absolute => (0, 5, 0),
    };
    let dynamics = if masses == 0 { 0 } else { square_cost * revolute * revolute + mass_cost * masses * revolute };
    (linear + point_cost * points * revolute).saturating_add(dynamics)
}

/// Kinematics, then the dynamics terms over them, then the regressor.
fn derive(layout: &Layout, timings: &mut Timings) -> Model {
    let mut model = timings.time("model.kinematics", || kinematics::derive(layout));
    model.dynamics = timings.time("model.dynamics", || dynamics::derive(&mut model));
    let regressor = timings.time("model.regressor", || regressor::derive(&mut model));
    model.regressor = regressor.map(|(mut regressor, masses)| {
        regressor.base =
            timings.time("model.base_parameters", || base_parameters::derive(&mut model, &regressor, &masses));
        regressor
    });
    // Last, so that the other functions' expressions (and emitted code) do
    // not depend on whether the layout has a grasp.
    model.grasp = timings.time("model.grasp", || grasp::derive(&mut model));
    // After the grasp, for the same reason: the derivatives' nodes come last.
    model.derivatives = timings.time("model.derivatives", || derivatives::derive(&mut model));
    model
}

/// Stack for deriving: the derivative and substitution passes recurse along
/// expression depth, which grows with the chain.
const DERIVE_STACK: usize = 256 << 20;

/// Derives on a thread with a [`DERIVE_STACK`] stack (reserved, not
/// committed), so that a long chain cannot overflow the caller's stack (a
/// test thread has 2 MiB); a panic inside is passed on.
fn derive_on_large_stack(layout: &Layout, timings: &mut Timings) -> Model {
    let mut on_worker = Timings::new();
    let model = std::thread::scope(|scope| {
        let worker = std::thread::Builder::new()
            .name("modelgen-derive".into())
            .stack_size(DERIVE_STACK)
            .spawn_scoped(scope, || derive(layout, &mut on_worker));
        match worker {
            Ok(handle) => Some(handle.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic))),
            Err(_) => None,
        }
    });
    match model {
        Some(model) => {
            for (name, elapsed) in on_worker.stages() {
                timings.record(name, *elapsed);
            }
            model
        }
        // No thread to be had (a sandbox without threads): derive here.
        None => derive(layout, timings),
    }
}

#[cfg(test)]
mod derivatives_tests;
#[cfg(test)]
mod tests;
