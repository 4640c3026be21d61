//! Recursive Newton–Euler inverse dynamics with spatial vectors
//! (Featherstone 2008, §5.3, Table 5.1) for [`Convention::Serial`] chains.
//!
//! All quantities of body `i` are in body `i` coordinates (origin at the
//! pivot). Gravity enters as a fictitious base acceleration `a₀ = −[0; g]`.
//!
//! Forward pass, for each joint (parent `λ`, child `i`, transform `Xᵢ`,
//! subspace `Sᵢ`):
//! `vᵢ = Xᵢ v_λ + Sᵢ q̇ᵢ`,
//! `aᵢ = Xᵢ a_λ + Sᵢ q̈ᵢ + vᵢ ×ₘ Sᵢ q̇ᵢ`,
//! `fᵢ = Iᵢ aᵢ + vᵢ ×* Iᵢ vᵢ`.
//! Backward pass: `τᵢ = Sᵢᵀ fᵢ`, `f_λ += Xᵢᵀ fᵢ`. Fixed joints have no `S`
//! (no velocity contribution, no torque) but still pass their force on, so
//! rigidly attached bodies load their parent.

use nalgebra::{DVector, Matrix6, Vector6};

use super::kinematics::joint_value;
use super::spatial::{crf, crm, mc_inertia, motion_subspace, parent_to_child};
use super::{Chain, Convention};

/// Spatial inertia of every body about its own origin, body coordinates.
pub(crate) fn body_spatial_inertias(chain: &Chain) -> Vec<Matrix6<f64>> {
    (0..chain.body_count())
        .map(|b| {
            let inertia = chain.inertia(b);
            mc_inertia(inertia.mass, &inertia.com, &inertia.inertia)
        })
        .collect()
}

/// Generalized forces `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` by spatial RNEA.
/// Panics unless `chain.convention` is [`Convention::Serial`].
pub fn spatial_rnea(chain: &Chain, q: &DVector<f64>, qd: &DVector<f64>, qdd: &DVector<f64>) -> DVector<f64> {
    spatial_rnea_with(chain, &body_spatial_inertias(chain), q, qd, qdd)
}

/// [`spatial_rnea`] with the bodies' spatial inertias about their origins
/// (body coordinates) given, whatever their values.
pub(crate) fn spatial_rnea_with(
    chain: &Chain,
    inertias: &[Matrix6<f64>],
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> DVector<f64> {
    assert_eq!(chain.convention, Convention::Serial, "spatial RNEA needs the serial convention");
    let g = chain.gravity;
    let n = chain.body_count();
    let mut v = vec![Vector6::zeros(); n];
    let mut a = vec![Vector6::zeros(); n];
    a[0] = Vector6::new(0.0, 0.0, 0.0, -g.x, -g.y, -g.z);
    let mut f = vec![Vector6::zeros(); n];
    let mut xs = Vec::with_capacity(chain.joints.len());

    for (k, joint) in chain.joints.iter().enumerate() {
        let (i, parent) = (k + 1, joint.parent);
        let x = parent_to_child(joint, joint_value(chain, k, q));
        let s = motion_subspace(joint).unwrap_or_else(Vector6::zeros);
        let (xd, xdd) = (joint_value(chain, k, qd), joint_value(chain, k, qdd));
        v[i] = x * v[parent] + s * xd;
        a[i] = x * a[parent] + s * xdd + crm(&v[i]) * s * xd;
        f[i] = inertias[i] * a[i] + crf(&v[i]) * inertias[i] * v[i];
        xs.push(x);
    }

    let mut tau = DVector::zeros(chain.dof);
    for (k, joint) in chain.joints.iter().enumerate().rev() {
        let i = k + 1;
        if let (Some(s), Some(c)) = (motion_subspace(joint), joint.coordinate) {
            tau[c] = s.dot(&f[i]);
        }
        let transmitted = xs[k].transpose() * f[i];
        f[joint.parent] += transmitted;
    }
    tau
}
