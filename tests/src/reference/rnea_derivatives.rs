//! Partial derivatives of the inverse dynamics `τ = rnea(q, q̇, q̈)`,
//! independent of modelgen:
//!
//! * [`Convention::Serial`]: forward-mode (tangent) differentiation of the
//!   spatial RNEA of [`super::rnea`](mod@super::rnea), exact to rounding. For
//!   one direction `x` (a `q_c` or a `q̇_c`), every quantity `y` of the pass
//!   gets a tangent `ẏ = ∂y/∂x` by the product rule:
//!   `v̇ᵢ = Ẋᵢ v_λ + Xᵢ v̇_λ + Sᵢ ∂q̇ᵢ/∂x`,
//!   `ȧᵢ = Ẋᵢ a_λ + Xᵢ ȧ_λ + v̇ᵢ ×ₘ Sᵢ q̇ᵢ + vᵢ ×ₘ Sᵢ ∂q̇ᵢ/∂x`,
//!   `ḟᵢ = Iᵢ ȧᵢ + v̇ᵢ ×* Iᵢ vᵢ + vᵢ ×* Iᵢ v̇ᵢ`, then backwards
//!   `τ̇ᵢ = Sᵢᵀ Fᵢ'`, `F_λ' += Ẋᵢᵀ Fᵢ + Xᵢᵀ Fᵢ'` with `Fᵢ` the accumulated
//!   (subtree) force. The joint transform's derivative is
//!   `∂Xᵢ/∂qᵢ = −Sᵢ ×ₘ Xᵢ` (Featherstone 2008, eq. 3.35 for the joint
//!   transform `X_J`, composed with the constant tree transform), for
//!   revolute and prismatic joints alike; a unit test checks it by finite
//!   differences.
//! * [`Convention::Absolute`] (projected Newton–Euler): central differences
//!   of [`rnea()`](super::dynamics::rnea) improved by two Richardson steps (error `O(h⁶)`, base
//!   step [`H_ABSOLUTE`]): accurate to about 1e-11 of the torque scale, not
//!   exact; the tests say which tolerance they use for it.

use nalgebra::{DMatrix, DVector, Matrix6, Vector6};

use super::dynamics::rnea;
use super::kinematics::joint_value;
use super::rnea::body_spatial_inertias;
use super::spatial::{crf, crm, motion_subspace, parent_to_child};
use super::{Chain, Convention};

/// Base step of the Richardson-extrapolated differences of the absolute convention.
pub const H_ABSOLUTE: f64 = 1e-2;

/// `(∂τ/∂q, ∂τ/∂q̇)`, entry `(i, j)` = `∂τ_i/∂x_j`, of [`rnea`] (gravity included).
pub fn rnea_derivatives(
    chain: &Chain,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> (DMatrix<f64>, DMatrix<f64>) {
    match chain.convention {
        Convention::Serial => spatial_rnea_derivatives(chain, q, qd, qdd),
        Convention::Absolute => {
            let dq = richardson_jacobian(q, |x| rnea(chain, x, qd, qdd));
            let dqd = richardson_jacobian(qd, |x| rnea(chain, q, x, qdd));
            (dq, dqd)
        }
    }
}

/// The Jacobian of `f` at `x` by central differences `D(h)` with two
/// Richardson steps: `D₁ = (4 D(h/2) − D(h)) / 3`, then `(16 D₁(h/2) − D₁(h)) / 15`.
pub fn richardson_jacobian(x: &DVector<f64>, f: impl Fn(&DVector<f64>) -> DVector<f64>) -> DMatrix<f64> {
    let n = x.len();
    let columns: Vec<DVector<f64>> = (0..n)
        .map(|j| {
            let central = |h: f64| {
                let (mut plus, mut minus) = (x.clone(), x.clone());
                plus[j] += h;
                minus[j] -= h;
                (f(&plus) - f(&minus)) / (2.0 * h)
            };
            let (d_h, d_2, d_4) = (central(H_ABSOLUTE), central(H_ABSOLUTE / 2.0), central(H_ABSOLUTE / 4.0));
            let (r_h, r_2) = ((4.0 * &d_2 - &d_h) / 3.0, (4.0 * &d_4 - &d_2) / 3.0);
            (16.0 * r_2 - r_h) / 15.0
        })
        .collect();
    DMatrix::from_columns(&columns)
}

/// Forward-mode derivatives of the spatial RNEA (see the module documentation).
/// Panics unless `chain.convention` is [`Convention::Serial`].
pub fn spatial_rnea_derivatives(
    chain: &Chain,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> (DMatrix<f64>, DMatrix<f64>) {
    assert_eq!(chain.convention, Convention::Serial, "spatial RNEA needs the serial convention");
    let inertias = body_spatial_inertias(chain);
    let (n, dof) = (chain.body_count(), chain.dof);
    let g = chain.gravity;
    // The primal pass, keeping every body's quantities.
    let mut v = vec![Vector6::zeros(); n];
    let mut a = vec![Vector6::zeros(); n];
    a[0] = Vector6::new(0.0, 0.0, 0.0, -g.x, -g.y, -g.z);
    let mut f = vec![Vector6::zeros(); n];
    let mut xs = Vec::with_capacity(chain.joints.len());
    let mut ss = Vec::with_capacity(chain.joints.len());
    for (k, joint) in chain.joints.iter().enumerate() {
        let (i, parent) = (k + 1, joint.parent);
        let x = parent_to_child(joint, joint_value(chain, k, q));
        let s = motion_subspace(joint).unwrap_or_else(Vector6::zeros);
        let (xd, xdd) = (joint_value(chain, k, qd), joint_value(chain, k, qdd));
        v[i] = x * v[parent] + s * xd;
        a[i] = x * a[parent] + s * xdd + crm(&v[i]) * s * xd;
        f[i] = inertias[i] * a[i] + crf(&v[i]) * inertias[i] * v[i];
        xs.push(x);
        ss.push(s);
    }
    // Subtree forces: f[i] is complete once every child (a larger index) has added to it.
    for (k, joint) in chain.joints.iter().enumerate().rev() {
        let transmitted = xs[k].transpose() * f[k + 1];
        f[joint.parent] += transmitted;
    }

    let mut dq = DMatrix::zeros(dof, dof);
    let mut dqd = DMatrix::zeros(dof, dof);
    for direction in 0..2 * dof {
        let (wrt_q, c) = (direction < dof, direction % dof);
        let mut dv = vec![Vector6::zeros(); n];
        let mut da = vec![Vector6::zeros(); n];
        let mut df = vec![Vector6::zeros(); n];
        let mut dxs = Vec::with_capacity(chain.joints.len());
        for (k, joint) in chain.joints.iter().enumerate() {
            let (i, parent, s, x) = (k + 1, joint.parent, ss[k], xs[k]);
            let mine = joint.coordinate == Some(c);
            let dx = if wrt_q && mine { -crm(&s) * x } else { Matrix6::zeros() };
            let dxd = if !wrt_q && mine { 1.0 } else { 0.0 };
            let xd = joint_value(chain, k, qd);
            dv[i] = dx * v[parent] + x * dv[parent] + s * dxd;
            da[i] = dx * a[parent] + x * da[parent] + crm(&dv[i]) * s * xd + crm(&v[i]) * s * dxd;
            df[i] = inertias[i] * da[i] + crf(&dv[i]) * inertias[i] * v[i] + crf(&v[i]) * inertias[i] * dv[i];
            dxs.push(dx);
        }
        let column = if wrt_q { &mut dq } else { &mut dqd };
        for (k, joint) in chain.joints.iter().enumerate().rev() {
            let i = k + 1;
            if let (Some(s), Some(row)) = (motion_subspace(joint), joint.coordinate) {
                column[(row, c)] = s.dot(&df[i]);
            }
            let transmitted = dxs[k].transpose() * f[i] + xs[k].transpose() * df[i];
            df[joint.parent] += transmitted;
        }
    }
    (dq, dqd)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::random::{random_chain, random_state};
    use crate::reference::JointKind;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// `∂X/∂q = −S ×ₘ X` for revolute and prismatic joints, by central differences.
    #[test]
    fn joint_transform_derivative_is_minus_s_cross_x() {
        let mut rng = ChaCha8Rng::seed_from_u64(31);
        let mut checked = 0;
        for _ in 0..20 {
            let chain = random_chain(&mut rng, 4, Convention::Serial);
            for revolute in chain.joints.iter().filter(|j| j.kind == JointKind::Revolute) {
                let mut prismatic = revolute.clone();
                prismatic.kind = JointKind::Prismatic;
                for joint in [revolute, &prismatic] {
                    let s = motion_subspace(joint).unwrap();
                    let (x0, h) = (0.7, 1e-6);
                    let fd = (parent_to_child(joint, x0 + h) - parent_to_child(joint, x0 - h)) / (2.0 * h);
                    let analytic = -crm(&s) * parent_to_child(joint, x0);
                    assert!((fd - analytic).amax() < 1e-8, "{:?}: {fd} vs {analytic}", joint.kind);
                    checked += 1;
                }
            }
        }
        assert!(checked > 0, "no joint sampled");
    }

    /// The forward-mode derivatives equal Richardson differences of `rnea` on random serial chains.
    #[test]
    fn forward_mode_matches_differences() {
        let mut rng = ChaCha8Rng::seed_from_u64(32);
        for _ in 0..20 {
            let chain = random_chain(&mut rng, 5, Convention::Serial);
            let (q, qd, qdd) = random_state(&mut rng, chain.dof);
            let (dq, dqd) = spatial_rnea_derivatives(&chain, &q, &qd, &qdd);
            let fq = richardson_jacobian(&q, |x| rnea(&chain, x, &qd, &qdd));
            let fqd = richardson_jacobian(&qd, |x| rnea(&chain, &q, x, &qdd));
            let scale = fq.amax().max(fqd.amax()).max(1.0);
            assert!((&dq - &fq).amax() < 1e-8 * scale, "∂τ/∂q: {dq} vs {fq}");
            assert!((&dqd - &fqd).amax() < 1e-8 * scale, "∂τ/∂q̇: {dqd} vs {fqd}");
        }
    }
}
