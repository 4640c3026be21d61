//! Composite rigid body algorithm for the joint-space mass matrix
//! (Featherstone 2008, §6.2, Table 6.2) for [`Convention::Serial`] chains.
//!
//! 1. Composite inertias, leaves to root: `I^c_i = I_i`, `I^c_λ += Xᵢᵀ I^c_i Xᵢ`.
//! 2. For each movable joint `i`: `F = I^c_i Sᵢ`, `H_ii = Sᵢᵀ F`; then walk up
//!    the ancestors `j`, carrying `F ← X_jᵀ F` into each parent frame, and set
//!    `H_ij = H_ji = Fᵀ S_j` for every movable ancestor joint `j`.
//!
//! Rows and columns of `H` are indexed by generalized coordinate.

use nalgebra::{DMatrix, DVector};

use super::kinematics::joint_value;
use super::rnea::body_spatial_inertias;
use super::spatial::{motion_subspace, parent_to_child};
use super::{Chain, Convention};

/// Joint-space mass matrix `M(q)` (dof × dof) by CRBA.
/// Panics unless `chain.convention` is [`Convention::Serial`].
pub fn spatial_crba(chain: &Chain, q: &DVector<f64>) -> DMatrix<f64> {
    assert_eq!(chain.convention, Convention::Serial, "CRBA needs the serial convention");
    let xs: Vec<_> =
        (0..chain.joints.len()).map(|k| parent_to_child(&chain.joints[k], joint_value(chain, k, q))).collect();
    let mut composite = body_spatial_inertias(chain);
    for (k, joint) in chain.joints.iter().enumerate().rev() {
        let carried = xs[k].transpose() * composite[k + 1] * xs[k];
        composite[joint.parent] += carried;
    }

    let mut h = DMatrix::zeros(chain.dof, chain.dof);
    for (k, joint) in chain.joints.iter().enumerate() {
        let (Some(s), Some(row)) = (motion_subspace(joint), joint.coordinate) else {
            continue;
        };
        let mut f = composite[k + 1] * s;
        h[(row, row)] = s.dot(&f);
        let mut body = k + 1;
        loop {
            f = xs[body - 1].transpose() * f;
            body = chain.parent(body);
            if body == 0 {
                break;
            }
            let ancestor = &chain.joints[body - 1];
            if let (Some(s_j), Some(col)) = (motion_subspace(ancestor), ancestor.coordinate) {
                h[(row, col)] = f.dot(&s_j);
                h[(col, row)] = h[(row, col)];
            }
        }
    }
    h
}
