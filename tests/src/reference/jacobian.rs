//! Geometric Jacobians of a body-fixed point, built column by column from
//! the joint screws (no differentiation).
//!
//! Only joints on the path from the point's body to the ground contribute;
//! all other columns are zero. Let `p` be the point, `c` the child body of the
//! joint owning coordinate `i`, `b` its parent and `w = R_b a` the joint axis
//! in the ground frame.
//!
//! **Serial convention.** A revolute `q_i` rotates the whole subtree below
//! `c` about the line through the pivot `p_c` with direction `w`:
//! linear column `w × (p − p_c)`, angular column `w`. A prismatic `q_i`
//! translates the subtree: linear column `w`, angular column `0`.
//!
//! **Absolute convention.** A revolute `q_i` sets only `R_c = Rot(a, q_i)`
//! (with `a` in the ground frame, so `∂R_c/∂q_i = [a]× R_c`). This rotation
//! is inherited by the bodies hanging below `c` through prismatic and fixed
//! joints — call `c` their *orientation owner* — but not by bodies below the
//! next revolute joint, whose orientation is absolute again. The position
//! `p` is a sum of segments along the path, each of the form `R_x · (const)`
//! (segment `p_j − p_parent(j) = R_parent(j)(o_j + a_j q_j)`, and the final
//! segment `R_B · offset`). Differentiating, only the segments whose rotating
//! body `x` is owned by `c` change, each by `a × segment`, so the linear
//! column is `a × Σ_{segments owned by c} segment` and the angular column is
//! `a` if the point's body is owned by `c`, `0` otherwise. Prismatic columns
//! are as in the serial case (`R_b a`).

use nalgebra::{DMatrix, DVector, Vector3};

use super::kinematics::{body_motions, body_poses, point_acceleration_from};
use super::{Chain, Convention, JointKind, Point};

/// Orientation owner of each body in the absolute convention: the nearest
/// body at or above it that is created by a revolute joint (`0` = ground).
fn orientation_owners(chain: &Chain) -> Vec<usize> {
    let mut owner = vec![0];
    for (k, joint) in chain.joints.iter().enumerate() {
        let o = if joint.kind == JointKind::Revolute { k + 1 } else { owner[joint.parent] };
        owner.push(o);
    }
    owner
}

/// 6 × dof geometric Jacobian of `point`: rows 0–2 map `q̇` to the point's
/// linear velocity, rows 3–5 to its body's angular velocity (ground frame).
pub fn geometric_jacobian(chain: &Chain, point: &Point, q: &DVector<f64>) -> DMatrix<f64> {
    let poses = body_poses(chain, q);
    let (r_body, p_body) = poses[point.body];
    let p = p_body + r_body * point.offset;
    let path = chain.path_to_ground(point.body);
    let owner = orientation_owners(chain);

    // Segments of the path as (rotating body, ground-frame vector).
    let mut segments = vec![(point.body, r_body * point.offset)];
    for &j in path.iter().filter(|&&j| j != 0) {
        let parent = chain.parent(j);
        segments.push((parent, poses[j].1 - poses[parent].1));
    }

    let mut jac = DMatrix::zeros(6, chain.dof);
    for &c in path.iter().filter(|&&c| c != 0) {
        let joint = &chain.joints[c - 1];
        let Some(i) = joint.coordinate else { continue };
        let w = poses[joint.parent].0 * joint.axis;
        let (linear, angular) = match (joint.kind, chain.convention) {
            (JointKind::Prismatic, _) => (w, Vector3::zeros()),
            (JointKind::Revolute, Convention::Serial) => (w.cross(&(p - poses[c].1)), w),
            (JointKind::Revolute, Convention::Absolute) => {
                let a = joint.axis;
                let moved: Vector3<f64> = segments.iter().filter(|(x, _)| owner[*x] == c).map(|(_, s)| s).sum();
                let angular = if owner[point.body] == c { a } else { Vector3::zeros() };
                (a.cross(&moved), angular)
            }
            (JointKind::Fixed, _) => unreachable!("fixed joints have no coordinate"),
        };
        jac.fixed_view_mut::<3, 1>(0, i).copy_from(&linear);
        jac.fixed_view_mut::<3, 1>(3, i).copy_from(&angular);
    }
    jac
}

/// 3 × dof linear Jacobian of `point`: column `i` is `∂p/∂q_i` (ground frame).
pub fn point_linear_jacobian(chain: &Chain, point: &Point, q: &DVector<f64>) -> DMatrix<f64> {
    geometric_jacobian(chain, point, q).rows(0, 3).into_owned()
}

/// 3 × dof angular Jacobian of a body: `ω_body = J_ω q̇` (ground frame).
pub fn angular_jacobian(chain: &Chain, body: usize, q: &DVector<f64>) -> DMatrix<f64> {
    let point = Point { body, offset: Vector3::zeros() };
    geometric_jacobian(chain, &point, q).rows(3, 3).into_owned()
}

/// The velocity-product term `J̇ q̇` (6 entries: point acceleration, then
/// body angular acceleration), i.e. the accelerations at `q̈ = 0`.
pub fn jacobian_dot_qd(chain: &Chain, point: &Point, q: &DVector<f64>, qd: &DVector<f64>) -> DVector<f64> {
    let m = &body_motions(chain, q, qd, &DVector::zeros(chain.dof))[point.body];
    let a = point_acceleration_from(m, &point.offset);
    DVector::from_iterator(6, a.iter().chain(m.alpha.iter()).copied())
}
