//! Convention-independent dynamics API.
//!
//! The equations of motion are `M(q) q̈ + C(q, q̇) q̇ + g(q) = τ`, with `τ`
//! the generalized forces (torques \[N m\] for revolute, forces \[N\] for
//! prismatic coordinates), indexed by coordinate.
//!
//! * [`Convention::Serial`]: spatial RNEA ([`super::rnea`](mod@super::rnea)) and CRBA
//!   ([`super::crba`](mod@super::crba)).
//! * [`Convention::Absolute`]: projected Newton–Euler ([`super::projected`]),
//!   since RNEA's parent-relative joint model does not apply.

use nalgebra::{DMatrix, DVector, Vector3};

use super::crba::spatial_crba;
use super::jacobian::point_linear_jacobian;
use super::kinematics::{body_motions, point_velocity_from};
use super::projected::{projected_inverse_dynamics, projected_mass_matrix};
use super::rnea::spatial_rnea;
use super::{Chain, Convention, Point};

/// Finite-difference step for `∂M/∂q_k`.
const H_MASS: f64 = 1e-6;

/// Inverse dynamics `τ = M q̈ + C q̇ + g` (gravity included).
pub fn rnea(chain: &Chain, q: &DVector<f64>, qd: &DVector<f64>, qdd: &DVector<f64>) -> DVector<f64> {
    match chain.convention {
        Convention::Serial => spatial_rnea(chain, q, qd, qdd),
        Convention::Absolute => projected_inverse_dynamics(chain, q, qd, qdd),
    }
}

/// Mass matrix `M(q)`, symmetric positive definite.
pub fn crba(chain: &Chain, q: &DVector<f64>) -> DMatrix<f64> {
    match chain.convention {
        Convention::Serial => spatial_crba(chain, q),
        Convention::Absolute => projected_mass_matrix(chain, q),
    }
}

/// Gravity torque `g(q) = rnea(q, 0, 0)`.
pub fn gravity_torque(chain: &Chain, q: &DVector<f64>) -> DVector<f64> {
    let z = DVector::zeros(chain.dof);
    rnea(chain, q, &z, &z)
}

/// Velocity-product torque `C(q, q̇) q̇ = rnea(q, q̇, 0)` with gravity off.
pub fn coriolis_torque(chain: &Chain, q: &DVector<f64>, qd: &DVector<f64>) -> DVector<f64> {
    let mut no_gravity = chain.clone();
    no_gravity.gravity = Vector3::zeros();
    rnea(&no_gravity, q, qd, &DVector::zeros(chain.dof))
}

/// Forward dynamics: solves `M q̈ = τ − rnea(q, q̇, 0)` by Cholesky.
pub fn forward_dynamics(chain: &Chain, q: &DVector<f64>, qd: &DVector<f64>, tau: &DVector<f64>) -> DVector<f64> {
    let bias = rnea(chain, q, qd, &DVector::zeros(chain.dof));
    let cholesky = crba(chain, q).cholesky().expect("mass matrix must be positive definite");
    cholesky.solve(&(tau - bias))
}

/// Kinetic energy `T = Σ ½ m |v_com|² + ½ ωᵀ (R I Rᵀ) ω` \[J\].
pub fn kinetic_energy(chain: &Chain, q: &DVector<f64>, qd: &DVector<f64>) -> f64 {
    let motions = body_motions(chain, q, qd, &DVector::zeros(chain.dof));
    (1..chain.body_count())
        .map(|b| {
            let (inertia, m) = (chain.inertia(b), &motions[b]);
            let v = point_velocity_from(m, &inertia.com);
            let w_body = m.rotation.transpose() * m.omega;
            0.5 * inertia.mass * v.norm_squared() + 0.5 * w_body.dot(&(inertia.inertia * w_body))
        })
        .sum()
}

/// Potential energy `V = −Σ m gᵀ p_com` \[J\] (zero at the ground origin).
pub fn potential_energy(chain: &Chain, q: &DVector<f64>) -> f64 {
    let motions = body_motions(chain, q, &DVector::zeros(chain.dof), &DVector::zeros(chain.dof));
    (1..chain.body_count())
        .map(|b| {
            let (inertia, m) = (chain.inertia(b), &motions[b]);
            -inertia.mass * chain.gravity.dot(&(m.position + m.rotation * inertia.com))
        })
        .sum()
}

/// `∂M/∂q_k` by central differences of [`crba`].
pub fn mass_matrix_derivatives_fd(chain: &Chain, q: &DVector<f64>) -> Vec<DMatrix<f64>> {
    (0..chain.dof)
        .map(|k| {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[k] += H_MASS;
            qm[k] -= H_MASS;
            (crba(chain, &qp) - crba(chain, &qm)) / (2.0 * H_MASS)
        })
        .collect()
}

/// Coriolis matrix from Christoffel symbols of the first kind,
/// `C_ij = Σ_k c_ijk q̇_k`, `c_ijk = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i)`,
/// with `∂M/∂q` by finite differences. With this choice `Ṁ − 2C` is
/// skew-symmetric and `C q̇` equals [`coriolis_torque`].
pub fn coriolis_matrix_fd(chain: &Chain, q: &DVector<f64>, qd: &DVector<f64>) -> DMatrix<f64> {
    let dm = mass_matrix_derivatives_fd(chain, q);
    let n = chain.dof;
    DMatrix::from_fn(n, n, |i, j| (0..n).map(|k| 0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)]) * qd[k]).sum())
}

/// Generalized forces produced by a ground-frame `force` \[N\] applied at
/// `point`: `τ = J_linear(point)ᵀ force`.
pub fn external_torque(chain: &Chain, point: &Point, q: &DVector<f64>, force: Vector3<f64>) -> DVector<f64> {
    point_linear_jacobian(chain, point, q).transpose() * force
}

#[cfg(test)]
#[path = "dynamics_tests.rs"]
mod tests;
