//! Independent numeric reference for kinematics and dynamics of articulated
//! chains (serial chains and trees).
//!
//! This module is the *ground truth* against which generated symbolic code is
//! tested. It deliberately shares no code with the symbolic generator: every
//! quantity is computed numerically at a given state by classical textbook
//! algorithms, and the algorithms are cross-checked against each other
//! (analytic recursions vs. finite differences, spatial RNEA vs. projected
//! Newton–Euler, CRBA vs. Jacobian-form mass matrix, closed forms).
//!
//! # Conventions
//!
//! * Units: SI (metres, radians, kilograms, seconds, newtons).
//! * Bodies are numbered `0..=joints.len()`. Body `0` is the ground
//!   (`R = I`, `p = 0`). Joint `k` connects its `parent` body to the child
//!   body `k + 1`; the child's origin is the joint's pivot.
//! * Every body frame has the orientation of the ground frame at `q = 0`.
//! * `R` of a body maps body-frame coordinates to ground-frame coordinates;
//!   `p` is the position of the body origin in the ground frame.
//! * All velocities, accelerations, Jacobians and forces returned by the
//!   kinematics functions are expressed in the **ground frame**.
//! * Jacobians have one column per generalized coordinate (`dof` columns).
//!   The 6-row geometric Jacobian stacks linear velocity (rows 0–2) above
//!   angular velocity (rows 3–5).
//! * [`Convention::Serial`] is the URDF convention (a revolute joint rotates
//!   the child relative to its parent); [`Convention::Absolute`] makes each
//!   revolute coordinate the absolute angle of its child about a ground-fixed
//!   axis. See [`Convention`] for the exact formulas.
//!
//! # Files (one algorithm per file)
//!
//! * [`rotation`] – skew matrices, Rodrigues' formula, `vee`.
//! * [`kinematics`] – poses, velocity and acceleration recursions.
//! * [`jacobian`] – geometric Jacobians and `J̇ q̇`.
//! * [`finite_difference`] – finite-difference versions of the above.
//! * [`spatial`] – Featherstone's spatial (6D) vector algebra.
//! * [`rnea`](mod@rnea) – recursive Newton–Euler inverse dynamics (serial convention).
//! * [`crba`](mod@crba) – composite rigid body algorithm (serial convention).
//! * [`projected`] – projected Newton–Euler (Kane) form, any convention.
//! * [`dynamics`] – convention-dispatching dynamics API, energies, Coriolis
//!   matrix, external forces.
//! * [`standard`] – inverse dynamics from standard inertial parameters
//!   (mass, first moment, inertia about the body origin), any values.
//! * [`random`] – seeded random chains and states for tests.
//! * [`urdf_tree`] – a URDF file read by `urdf-rs`, with homogeneous
//!   transforms and spatial RNEA in its own link frames.

use nalgebra::{Matrix3, Vector3};

pub mod crba;
pub mod dynamics;
pub mod finite_difference;
pub mod jacobian;
pub mod kinematics;
pub mod projected;
pub mod random;
pub mod rnea;
pub mod rnea_derivatives;
pub mod rotation;
pub mod spatial;
pub mod standard;
pub mod urdf_tree;

#[cfg(test)]
mod closed_form;

pub use dynamics::{
    coriolis_matrix_fd, coriolis_torque, crba, external_torque, forward_dynamics, gravity_torque, kinetic_energy,
    potential_energy, rnea,
};
pub use jacobian::{geometric_jacobian, jacobian_dot_qd, point_linear_jacobian};
pub use kinematics::{
    body_angular_acceleration, body_angular_velocity, body_poses, point_acceleration, point_position, point_velocity,
};
pub use random::{random_chain, random_state};

/// How a revolute joint coordinate determines the orientation of its child.
///
/// For joint `k` with parent body `b`, child body `c = k + 1`, coordinate
/// value `q_i`, unit axis `a` and origin `o`:
///
/// | kind      | `Serial`                | `Absolute`             |
/// |-----------|-------------------------|------------------------|
/// | revolute  | `R_c = R_b · Rot(a, q_i)` | `R_c = Rot(a, q_i)` (`a` in ground frame) |
/// | prismatic | `R_c = R_b`             | `R_c = R_b`            |
/// | fixed     | `R_c = R_b`             | `R_c = R_b`            |
///
/// Positions follow the same rule in both conventions:
/// `p_c = p_b + R_b · o` (plus `R_b · a · q_i` for a prismatic joint).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// Relative (URDF-like) joint angles.
    Serial,
    /// Absolute joint angles about ground-fixed axes.
    Absolute,
}

/// Kind of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about `axis` by `q_i` radians (right-hand rule).
    Revolute,
    /// Translation along `axis` by `q_i` metres.
    Prismatic,
    /// Rigid attachment (no coordinate).
    Fixed,
}

/// One joint, creating the body `k + 1` if it is the `k`-th joint.
#[derive(Clone, Debug)]
pub struct Joint {
    /// Index of the parent body (`0` = ground); always smaller than the child.
    pub parent: usize,
    /// Pivot position relative to the parent body's origin, in the parent
    /// body frame \[m\].
    pub origin: Vector3<f64>,
    /// Unit axis in the parent body frame (for [`Convention::Absolute`]
    /// revolute joints: in the ground frame).
    pub axis: Vector3<f64>,
    /// Joint kind.
    pub kind: JointKind,
    /// Index into `q` for revolute and prismatic joints, `None` for fixed.
    pub coordinate: Option<usize>,
}

/// Mass properties of one body.
#[derive(Clone, Debug)]
pub struct Inertia {
    /// Mass \[kg\].
    pub mass: f64,
    /// Centre of mass in the body frame \[m\].
    pub com: Vector3<f64>,
    /// Rotational inertia about the centre of mass, body frame \[kg m²\].
    pub inertia: Matrix3<f64>,
}

impl Inertia {
    /// A massless body.
    pub fn zero() -> Self {
        Inertia { mass: 0.0, com: Vector3::zeros(), inertia: Matrix3::zeros() }
    }
}

/// A kinematic tree with optional mass properties.
#[derive(Clone, Debug)]
pub struct Chain {
    /// Angle convention of the revolute joints.
    pub convention: Convention,
    /// Number of generalized coordinates (length of `q`).
    pub dof: usize,
    /// Joints in order; joint `k` creates body `k + 1`.
    pub joints: Vec<Joint>,
    /// One entry per body (index = body index, entry 0 = ground is ignored).
    /// May be empty for kinematics-only use.
    pub inertias: Vec<Inertia>,
    /// Gravitational acceleration in the ground frame \[m/s²\], e.g. `[0, 0, -9.81]`.
    pub gravity: Vector3<f64>,
}

/// A point fixed on a body.
#[derive(Clone, Debug)]
pub struct Point {
    /// Body index (`0` = ground).
    pub body: usize,
    /// Position relative to the body origin, in the body frame \[m\].
    pub offset: Vector3<f64>,
}

impl Chain {
    /// Number of bodies including the ground.
    pub fn body_count(&self) -> usize {
        self.joints.len() + 1
    }

    /// Parent body of body `body` (`body >= 1`).
    pub fn parent(&self, body: usize) -> usize {
        self.joints[body - 1].parent
    }

    /// Bodies from `body` up to the ground, both included: `[body, …, 0]`.
    pub fn path_to_ground(&self, body: usize) -> Vec<usize> {
        let mut path = vec![body];
        let mut b = body;
        while b != 0 {
            b = self.parent(b);
            path.push(b);
        }
        path
    }

    /// Checks the structural invariants documented on the types.
    pub fn validate(&self) -> Result<(), String> {
        let mut seen = vec![false; self.dof];
        for (k, j) in self.joints.iter().enumerate() {
            if j.parent > k {
                return Err(format!("joint {k}: parent {} is not an earlier body", j.parent));
            }
            if (j.axis.norm() - 1.0).abs() > 1e-9 && j.kind != JointKind::Fixed {
                return Err(format!("joint {k}: axis is not a unit vector"));
            }
            match (j.kind, j.coordinate) {
                (JointKind::Fixed, None) => {}
                (JointKind::Fixed, Some(_)) => return Err(format!("joint {k}: fixed with coordinate")),
                (_, None) => return Err(format!("joint {k}: movable without coordinate")),
                (_, Some(i)) if i >= self.dof => return Err(format!("joint {k}: coordinate {i} ≥ dof")),
                (_, Some(i)) if seen[i] => return Err(format!("joint {k}: coordinate {i} reused")),
                (_, Some(i)) => seen[i] = true,
            }
        }
        if seen.iter().any(|s| !s) {
            return Err("some coordinate is not used by any joint".into());
        }
        if !self.inertias.is_empty() && self.inertias.len() != self.body_count() {
            return Err("inertias must be empty or have one entry per body".into());
        }
        Ok(())
    }

    /// Mass properties of body `body`; panics if the chain has no inertias.
    pub fn inertia(&self, body: usize) -> &Inertia {
        assert!(!self.inertias.is_empty(), "dynamics requires Chain::inertias (one per body)");
        &self.inertias[body]
    }
}
