//! Finite-difference counterparts of the analytic kinematics, used as an
//! independent cross-check. Everything is derived from [`body_poses`] only.
//!
//! Time derivatives are taken along the quadratic trajectory
//! `q(t) = q + q̇ t + ½ q̈ t²` with central differences:
//! `ẋ ≈ (x(h) − x(−h)) / 2h`, `ẍ ≈ (x(h) − 2x(0) + x(−h)) / h²`.
//! Angular velocity comes from `[ω]× = Ṙ Rᵀ`, angular acceleration from
//! `[α]× = d/dt (Ṙ Rᵀ) = R̈ Rᵀ + Ṙ Ṙᵀ`.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use super::kinematics::body_poses;
use super::rotation::vee;
use super::{Chain, Point};

/// Step for first derivatives.
pub const H1: f64 = 1e-5;
/// Step for second derivatives.
pub const H2: f64 = 1e-4;

/// `q(t) = q + q̇ t + ½ q̈ t²`.
fn along(q: &DVector<f64>, qd: &DVector<f64>, qdd: &DVector<f64>, t: f64) -> DVector<f64> {
    q + qd * t + qdd * (0.5 * t * t)
}

/// Pose `(R, p)` of `point`'s body and the point position at `q`.
fn pose(chain: &Chain, point: &Point, q: &DVector<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    let (r, p) = body_poses(chain, q)[point.body];
    (r, p + r * point.offset)
}

/// Point velocity by a central difference of positions.
pub fn fd_point_velocity(chain: &Chain, point: &Point, q: &DVector<f64>, qd: &DVector<f64>) -> Vector3<f64> {
    let z = DVector::zeros(chain.dof);
    let plus = pose(chain, point, &along(q, qd, &z, H1)).1;
    let minus = pose(chain, point, &along(q, qd, &z, -H1)).1;
    (plus - minus) / (2.0 * H1)
}

/// Point acceleration by a second central difference of positions.
pub fn fd_point_acceleration(
    chain: &Chain,
    point: &Point,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> Vector3<f64> {
    let plus = pose(chain, point, &along(q, qd, qdd, H2)).1;
    let mid = pose(chain, point, q).1;
    let minus = pose(chain, point, &along(q, qd, qdd, -H2)).1;
    (plus - 2.0 * mid + minus) / (H2 * H2)
}

/// Body angular velocity from `Ṙ Rᵀ`.
pub fn fd_body_angular_velocity(chain: &Chain, body: usize, q: &DVector<f64>, qd: &DVector<f64>) -> Vector3<f64> {
    let z = DVector::zeros(chain.dof);
    let r = body_poses(chain, q)[body].0;
    let r_plus = body_poses(chain, &along(q, qd, &z, H1))[body].0;
    let r_minus = body_poses(chain, &along(q, qd, &z, -H1))[body].0;
    let r_dot = (r_plus - r_minus) / (2.0 * H1);
    vee(&(r_dot * r.transpose()))
}

/// Body angular acceleration from `R̈ Rᵀ + Ṙ Ṙᵀ`.
pub fn fd_body_angular_acceleration(
    chain: &Chain,
    body: usize,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> Vector3<f64> {
    let r = body_poses(chain, q)[body].0;
    let r_plus = body_poses(chain, &along(q, qd, qdd, H2))[body].0;
    let r_minus = body_poses(chain, &along(q, qd, qdd, -H2))[body].0;
    let r_dot = (r_plus - r_minus) / (2.0 * H2);
    let r_ddot = (r_plus - 2.0 * r + r_minus) / (H2 * H2);
    vee(&(r_ddot * r.transpose() + r_dot * r_dot.transpose()))
}

/// 6 × dof Jacobian by central differences in each coordinate: linear rows
/// from `∂p/∂q_i`, angular rows from `vee(∂R/∂q_i Rᵀ)`.
pub fn fd_geometric_jacobian(chain: &Chain, point: &Point, q: &DVector<f64>) -> DMatrix<f64> {
    let (r, _) = pose(chain, point, q);
    let mut jac = DMatrix::zeros(6, chain.dof);
    for i in 0..chain.dof {
        let mut qp = q.clone();
        let mut qm = q.clone();
        qp[i] += H1;
        qm[i] -= H1;
        let (rp, pp) = pose(chain, point, &qp);
        let (rm, pm) = pose(chain, point, &qm);
        let dp = (pp - pm) / (2.0 * H1);
        let w = vee(&((rp - rm) / (2.0 * H1) * r.transpose()));
        jac.fixed_view_mut::<3, 1>(0, i).copy_from(&dp);
        jac.fixed_view_mut::<3, 1>(3, i).copy_from(&w);
    }
    jac
}

/// 3 × dof linear Jacobian by central differences.
pub fn fd_point_linear_jacobian(chain: &Chain, point: &Point, q: &DVector<f64>) -> DMatrix<f64> {
    fd_geometric_jacobian(chain, point, q).rows(0, 3).into_owned()
}

/// `J̇ q̇` from second differences at `q̈ = 0`: `[a_point; α_body]`.
pub fn fd_jacobian_dot_qd(chain: &Chain, point: &Point, q: &DVector<f64>, qd: &DVector<f64>) -> DVector<f64> {
    let z = DVector::zeros(chain.dof);
    let a = fd_point_acceleration(chain, point, q, qd, &z);
    let alpha = fd_body_angular_acceleration(chain, point.body, q, qd, &z);
    DVector::from_iterator(6, a.iter().chain(alpha.iter()).copied())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::jacobian::{geometric_jacobian, jacobian_dot_qd};
    use crate::reference::kinematics::*;
    use crate::reference::random::{random_chain, random_point, random_state};
    use crate::reference::Convention;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    const TOL: f64 = 1e-6;

    fn close(a: &[f64], b: &[f64], what: &str) {
        let err = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        let scale = 1.0 + b.iter().map(|y| y.abs()).fold(0.0, f64::max);
        assert!(err < TOL * scale, "{what}: error {err:e}\n{a:?}\n{b:?}");
    }

    /// Runs `check` on many random chains, states and points of both conventions.
    fn for_random_cases(seed: u64, mut check: impl FnMut(&Chain, &Point, [&DVector<f64>; 3])) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        for convention in [Convention::Serial, Convention::Absolute] {
            for trial in 0..40 {
                let chain = random_chain(&mut rng, 1 + trial % 7, convention);
                chain.validate().unwrap();
                let (q, qd, qdd) = random_state(&mut rng, chain.dof);
                let point = random_point(&mut rng, &chain);
                check(&chain, &point, [&q, &qd, &qdd]);
            }
        }
    }

    #[test]
    fn point_velocity_and_acceleration_match_fd() {
        for_random_cases(1, |c, p, [q, qd, qdd]| {
            close(point_velocity(c, p, q, qd).as_slice(), fd_point_velocity(c, p, q, qd).as_slice(), "v");
            let a = point_acceleration(c, p, q, qd, qdd);
            close(a.as_slice(), fd_point_acceleration(c, p, q, qd, qdd).as_slice(), "a");
        });
    }

    #[test]
    fn angular_velocity_and_acceleration_match_fd() {
        for_random_cases(2, |c, p, [q, qd, qdd]| {
            let w = body_angular_velocity(c, p.body, q, qd);
            close(w.as_slice(), fd_body_angular_velocity(c, p.body, q, qd).as_slice(), "ω");
            let al = body_angular_acceleration(c, p.body, q, qd, qdd);
            close(al.as_slice(), fd_body_angular_acceleration(c, p.body, q, qd, qdd).as_slice(), "α");
        });
    }

    #[test]
    fn jacobians_match_fd_and_map_velocities() {
        for_random_cases(3, |c, p, [q, qd, qdd]| {
            let j = geometric_jacobian(c, p, q);
            close(j.as_slice(), fd_geometric_jacobian(c, p, q).as_slice(), "J");
            let jqd = &j * qd;
            close(&jqd.as_slice()[..3], point_velocity(c, p, q, qd).as_slice(), "J q̇ (linear)");
            close(&jqd.as_slice()[3..], body_angular_velocity(c, p.body, q, qd).as_slice(), "J q̇ (angular)");
            let jd = jacobian_dot_qd(c, p, q, qd);
            close(jd.as_slice(), fd_jacobian_dot_qd(c, p, q, qd).as_slice(), "J̇ q̇");
            // Full acceleration = J q̈ + J̇ q̇.
            let acc = &j * qdd + jd;
            close(&acc.as_slice()[..3], point_acceleration(c, p, q, qd, qdd).as_slice(), "J q̈ + J̇ q̇");
        });
    }
}
