//! Projected Newton–Euler equations (Kane's method / d'Alembert's principle),
//! valid for **any** convention because it only needs correct kinematics.
//!
//! For every body `k` with mass `m_k`, centre-of-mass acceleration `a_k`,
//! angular velocity `ω_k`, angular acceleration `α_k` and world-frame inertia
//! about the centre of mass `I_k = R_k I_k,body R_kᵀ`, the generalized forces
//! are the Newton–Euler residuals projected onto the partial velocities
//! (the Jacobian columns):
//!
//! `τ = Σ_k J_v,kᵀ m_k (a_k − g) + J_ω,kᵀ (I_k α_k + ω_k × I_k ω_k)`,
//!
//! and the mass matrix is `M = Σ_k m_k J_v,kᵀ J_v,k + J_ω,kᵀ I_k J_ω,k`.
//! Here `J_v,k` is the linear Jacobian of body `k`'s centre of mass and
//! `J_ω,k` the angular Jacobian of body `k` (see [`super::jacobian`]).

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use super::jacobian::geometric_jacobian;
use super::kinematics::{body_motions, point_acceleration_from};
use super::{Chain, Point};

/// Jacobian blocks `(J_v, J_ω)` of body `body`'s centre of mass.
fn com_jacobians(chain: &Chain, body: usize, q: &DVector<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    let point = Point { body, offset: chain.inertia(body).com };
    let j = geometric_jacobian(chain, &point, q);
    (j.rows(0, 3).into_owned(), j.rows(3, 3).into_owned())
}

/// World-frame rotational inertia about the centre of mass, `R I Rᵀ`.
fn world_inertia(rotation: &Matrix3<f64>, body_inertia: &Matrix3<f64>) -> Matrix3<f64> {
    rotation * body_inertia * rotation.transpose()
}

/// Inverse dynamics `τ(q, q̇, q̈)` (gravity included) by projection.
pub fn projected_inverse_dynamics(
    chain: &Chain,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> DVector<f64> {
    let motions = body_motions(chain, q, qd, qdd);
    let mut tau = DVector::zeros(chain.dof);
    for (body, m) in motions.iter().enumerate().skip(1) {
        let inertia = chain.inertia(body);
        let (jv, jw) = com_jacobians(chain, body, q);
        let force: Vector3<f64> = inertia.mass * (point_acceleration_from(m, &inertia.com) - chain.gravity);
        let i_world = world_inertia(&m.rotation, &inertia.inertia);
        let moment = i_world * m.alpha + m.omega.cross(&(i_world * m.omega));
        tau += jv.transpose() * force + jw.transpose() * moment;
    }
    tau
}

/// Mass matrix `M(q)` in Jacobian form.
pub fn projected_mass_matrix(chain: &Chain, q: &DVector<f64>) -> DMatrix<f64> {
    let motions = body_motions(chain, q, &DVector::zeros(chain.dof), &DVector::zeros(chain.dof));
    let mut mass = DMatrix::zeros(chain.dof, chain.dof);
    for (body, m) in motions.iter().enumerate().skip(1) {
        let inertia = chain.inertia(body);
        let (jv, jw) = com_jacobians(chain, body, q);
        let i_world = world_inertia(&m.rotation, &inertia.inertia);
        mass += inertia.mass * jv.transpose() * &jv + jw.transpose() * i_world * &jw;
    }
    mass
}
