//! Finite-difference counterparts of the analytic kinematics, used as an
//! independent cross-check. Everything is derived from [`body_poses`] only.
//!
//! Time derivatives are taken along the quadratic trajectory
//! `q(t) = q + q̇ t + ½ q̈ t²` (so that `q̇(0) = q̇`, `q̈(0) = q̈`) with central
//! differences `D₁(h) = (x(h) − x(−h)) / 2h`, `D₂(h) = (x(h) − 2x(0) + x(−h)) / h²`,
//! improved by one Richardson step `(4 D(h/2) − D(h)) / 3` (error `O(h⁴)`).
//! Angular velocity comes from `[ω]× = Ṙ Rᵀ`, angular acceleration from
//! `[α]× = d/dt (Ṙ Rᵀ) = R̈ Rᵀ + Ṙ Ṙᵀ`. Jacobian columns are central
//! differences in one coordinate at a time.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use super::kinematics::body_poses;
use super::rotation::vee;
use super::{Chain, Point};

/// Base step `h` of the Richardson-extrapolated central differences.
pub const H: f64 = 2e-3;

/// First and second derivatives at `t = 0` of a vector-valued function,
/// by Richardson-extrapolated central differences with base step [`H`].
pub fn derivatives(f: impl Fn(f64) -> DVector<f64>) -> (DVector<f64>, DVector<f64>) {
    let f0 = f(0.0);
    let central = |h: f64| {
        let (plus, minus) = (f(h), f(-h));
        ((&plus - &minus) / (2.0 * h), (&plus - 2.0 * &f0 + &minus) / (h * h))
    };
    let (d1_h, d2_h) = central(H);
    let (d1_half, d2_half) = central(H / 2.0);
    ((4.0 * d1_half - d1_h) / 3.0, (4.0 * d2_half - d2_h) / 3.0)
}

/// `q(t) = q + q̇ t + ½ q̈ t²`.
fn along(q: &DVector<f64>, qd: &DVector<f64>, qdd: &DVector<f64>, t: f64) -> DVector<f64> {
    q + qd * t + qdd * (0.5 * t * t)
}

/// Rotation of `point`'s body and the point position at `q`, packed as a
/// 12-vector `[R (column-major); p]`.
fn packed_pose(chain: &Chain, point: &Point, q: &DVector<f64>) -> DVector<f64> {
    let (r, p) = body_poses(chain, q)[point.body];
    let p = p + r * point.offset;
    DVector::from_iterator(12, r.iter().chain(p.iter()).copied())
}

fn unpack(x: &DVector<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    (Matrix3::from_column_slice(&x.as_slice()[..9]), Vector3::from_column_slice(&x.as_slice()[9..]))
}

/// `(R, Ṙ, R̈, p, ṗ, p̈)` of `point` along the trajectory through `(q, q̇, q̈)`.
#[allow(clippy::type_complexity)]
fn pose_derivatives(
    chain: &Chain,
    point: &Point,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> (Matrix3<f64>, Matrix3<f64>, Matrix3<f64>, Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let (d1, d2) = derivatives(|t| packed_pose(chain, point, &along(q, qd, qdd, t)));
    let (r, p) = unpack(&packed_pose(chain, point, q));
    let (r_dot, p_dot) = unpack(&d1);
    let (r_ddot, p_ddot) = unpack(&d2);
    (r, r_dot, r_ddot, p, p_dot, p_ddot)
}

/// Point velocity by differentiating positions.
pub fn fd_point_velocity(chain: &Chain, point: &Point, q: &DVector<f64>, qd: &DVector<f64>) -> Vector3<f64> {
    pose_derivatives(chain, point, q, qd, &DVector::zeros(chain.dof)).4
}

/// Point acceleration by differentiating positions twice.
pub fn fd_point_acceleration(
    chain: &Chain,
    point: &Point,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> Vector3<f64> {
    pose_derivatives(chain, point, q, qd, qdd).5
}

fn body_origin(body: usize) -> Point {
    Point { body, offset: Vector3::zeros() }
}

/// Body angular velocity from `Ṙ Rᵀ`.
pub fn fd_body_angular_velocity(chain: &Chain, body: usize, q: &DVector<f64>, qd: &DVector<f64>) -> Vector3<f64> {
    let (r, r_dot, ..) = pose_derivatives(chain, &body_origin(body), q, qd, &DVector::zeros(chain.dof));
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
    let (r, r_dot, r_ddot, ..) = pose_derivatives(chain, &body_origin(body), q, qd, qdd);
    vee(&(r_ddot * r.transpose() + r_dot * r_dot.transpose()))
}

/// 6 × dof Jacobian by differences in each coordinate: linear rows from
/// `∂p/∂q_i`, angular rows from `vee(∂R/∂q_i Rᵀ)`.
pub fn fd_geometric_jacobian(chain: &Chain, point: &Point, q: &DVector<f64>) -> DMatrix<f64> {
    let (r, _) = unpack(&packed_pose(chain, point, q));
    let mut jac = DMatrix::zeros(6, chain.dof);
    for i in 0..chain.dof {
        let (d1, _) = derivatives(|t| {
            let mut qt = q.clone();
            qt[i] += t;
            packed_pose(chain, point, &qt)
        });
        let (dr, dp) = unpack(&d1);
        jac.fixed_view_mut::<3, 1>(0, i).copy_from(&dp);
        jac.fixed_view_mut::<3, 1>(3, i).copy_from(&vee(&(dr * r.transpose())));
    }
    jac
}

/// 3 × dof linear Jacobian by differences.
pub fn fd_point_linear_jacobian(chain: &Chain, point: &Point, q: &DVector<f64>) -> DMatrix<f64> {
    fd_geometric_jacobian(chain, point, q).rows(0, 3).into_owned()
}

/// `J̇ q̇` from second differences at `q̈ = 0`: `[a_point; α_body]`.
pub fn fd_jacobian_dot_qd(chain: &Chain, point: &Point, q: &DVector<f64>, qd: &DVector<f64>) -> DVector<f64> {
    let (r, r_dot, r_ddot, _, _, a) = pose_derivatives(chain, point, q, qd, &DVector::zeros(chain.dof));
    let alpha = vee(&(r_ddot * r.transpose() + r_dot * r_dot.transpose()));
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
