//! Forward kinematics: poses, and the classical velocity / acceleration
//! recursions from the ground outwards.
//!
//! All results are in the ground frame. For joint `k` (parent `b`, child
//! `c = k + 1`, axis `a`, origin `o`, coordinate `q_i`) the recursions are:
//!
//! * angular velocity / acceleration
//!   * Serial revolute: `ω_c = ω_b + w q̇_i`, `α_c = α_b + w q̈_i + ω_b × w q̇_i`
//!     with the world axis `w = R_b a`;
//!   * Absolute revolute: `ω_c = a q̇_i`, `α_c = a q̈_i`;
//!   * prismatic / fixed: `ω_c = ω_b`, `α_c = α_b`.
//! * origin velocity / acceleration (both conventions), with the lever
//!   `r = p_c − p_b = R_b (o + a q_i)` (the `a q_i` term only for prismatic):
//!   * `v_c = v_b + ω_b × r (+ w q̇_i)`
//!   * `a_c = a_b + α_b × r + ω_b × (ω_b × r) (+ 2 ω_b × w q̇_i + w q̈_i)`.
//! * a point `P` on body `B` with lever `r = R_B · offset`:
//!   `v = v_B + ω_B × r`, `a = a_B + α_B × r + ω_B × (ω_B × r)`.

use nalgebra::{DVector, Matrix3, Matrix4, Rotation3, Translation3, Unit, Vector3};

use super::rotation::rodrigues;
use super::{Chain, Convention, JointKind, Point};

/// Pose and motion of one body origin, all in the ground frame.
#[derive(Clone, Debug)]
pub struct BodyMotion {
    /// Orientation (body → ground).
    pub rotation: Matrix3<f64>,
    /// Origin position \[m\].
    pub position: Vector3<f64>,
    /// Angular velocity \[rad/s\].
    pub omega: Vector3<f64>,
    /// Angular acceleration \[rad/s²\].
    pub alpha: Vector3<f64>,
    /// Origin velocity \[m/s\].
    pub velocity: Vector3<f64>,
    /// Origin acceleration \[m/s²\].
    pub acceleration: Vector3<f64>,
}

/// Coordinate value of joint `k` in `x` (0 for fixed joints).
pub(crate) fn joint_value(chain: &Chain, k: usize, x: &DVector<f64>) -> f64 {
    chain.joints[k].coordinate.map_or(0.0, |i| x[i])
}

/// Poses `(R, p)` of all bodies, index = body index (0 = ground).
///
/// Serial convention: homogeneous transforms
/// `T_c = T_b · Trans(o) · Rot(a, q)` (revolute) or `T_b · Trans(o) · Trans(a q)`
/// (prismatic). Absolute convention: per-segment Rodrigues rotations.
pub fn body_poses(chain: &Chain, q: &DVector<f64>) -> Vec<(Matrix3<f64>, Vector3<f64>)> {
    match chain.convention {
        Convention::Serial => serial_poses(chain, q),
        Convention::Absolute => absolute_poses(chain, q),
    }
}

fn serial_poses(chain: &Chain, q: &DVector<f64>) -> Vec<(Matrix3<f64>, Vector3<f64>)> {
    let mut t: Vec<Matrix4<f64>> = vec![Matrix4::identity()];
    for (k, joint) in chain.joints.iter().enumerate() {
        let x = joint_value(chain, k, q);
        let to_pivot = Translation3::from(joint.origin).to_homogeneous();
        let motion = match joint.kind {
            JointKind::Revolute => Rotation3::from_axis_angle(&Unit::new_normalize(joint.axis), x).to_homogeneous(),
            JointKind::Prismatic => Translation3::from(joint.axis * x).to_homogeneous(),
            JointKind::Fixed => Matrix4::identity(),
        };
        t.push(t[joint.parent] * to_pivot * motion);
    }
    t.iter().map(|m| (m.fixed_view::<3, 3>(0, 0).into_owned(), m.fixed_view::<3, 1>(0, 3).into_owned())).collect()
}

fn absolute_poses(chain: &Chain, q: &DVector<f64>) -> Vec<(Matrix3<f64>, Vector3<f64>)> {
    let mut poses = vec![(Matrix3::identity(), Vector3::zeros())];
    for (k, joint) in chain.joints.iter().enumerate() {
        let x = joint_value(chain, k, q);
        let (r_b, p_b) = poses[joint.parent];
        let pose = match joint.kind {
            JointKind::Revolute => (rodrigues(&joint.axis, x), p_b + r_b * joint.origin),
            JointKind::Prismatic => (r_b, p_b + r_b * (joint.origin + joint.axis * x)),
            JointKind::Fixed => (r_b, p_b + r_b * joint.origin),
        };
        poses.push(pose);
    }
    poses
}

/// Position of a point in the ground frame: `p = p_B + R_B · offset`.
pub fn point_position(chain: &Chain, point: &Point, q: &DVector<f64>) -> Vector3<f64> {
    let (r, p) = body_poses(chain, q)[point.body];
    p + r * point.offset
}

/// Pose, velocity and acceleration of every body origin by the outward
/// recursion described in the module documentation.
pub fn body_motions(chain: &Chain, q: &DVector<f64>, qd: &DVector<f64>, qdd: &DVector<f64>) -> Vec<BodyMotion> {
    let poses = body_poses(chain, q);
    let zero = Vector3::zeros();
    let mut out = vec![BodyMotion {
        rotation: Matrix3::identity(),
        position: zero,
        omega: zero,
        alpha: zero,
        velocity: zero,
        acceleration: zero,
    }];
    for (k, joint) in chain.joints.iter().enumerate() {
        let parent = &out[joint.parent];
        let (x, xd, xdd) = (joint_value(chain, k, q), joint_value(chain, k, qd), joint_value(chain, k, qdd));
        let (r_b, w_b, al_b) = (parent.rotation, parent.omega, parent.alpha);
        let w = r_b * joint.axis;
        let slide = if joint.kind == JointKind::Prismatic { x } else { 0.0 };
        let lever = r_b * (joint.origin + joint.axis * slide);

        let (omega, alpha) = match (joint.kind, chain.convention) {
            (JointKind::Revolute, Convention::Serial) => (w_b + w * xd, al_b + w * xdd + w_b.cross(&(w * xd))),
            (JointKind::Revolute, Convention::Absolute) => (joint.axis * xd, joint.axis * xdd),
            _ => (w_b, al_b),
        };
        let mut velocity = parent.velocity + w_b.cross(&lever);
        let mut acceleration = parent.acceleration + al_b.cross(&lever) + w_b.cross(&w_b.cross(&lever));
        if joint.kind == JointKind::Prismatic {
            velocity += w * xd;
            acceleration += 2.0 * w_b.cross(&(w * xd)) + w * xdd;
        }
        let (rotation, position) = poses[k + 1];
        out.push(BodyMotion { rotation, position, omega, alpha, velocity, acceleration });
    }
    out
}

/// Angular velocity of `body` in the ground frame \[rad/s\].
pub fn body_angular_velocity(chain: &Chain, body: usize, q: &DVector<f64>, qd: &DVector<f64>) -> Vector3<f64> {
    let zeros = DVector::zeros(chain.dof);
    body_motions(chain, q, qd, &zeros)[body].omega
}

/// Angular acceleration of `body` in the ground frame \[rad/s²\].
pub fn body_angular_acceleration(
    chain: &Chain,
    body: usize,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> Vector3<f64> {
    body_motions(chain, q, qd, qdd)[body].alpha
}

/// Velocity of a body-fixed point in the ground frame \[m/s\].
pub fn point_velocity(chain: &Chain, point: &Point, q: &DVector<f64>, qd: &DVector<f64>) -> Vector3<f64> {
    point_velocity_from(&body_motions(chain, q, qd, &DVector::zeros(chain.dof))[point.body], &point.offset)
}

/// Acceleration of a body-fixed point in the ground frame \[m/s²\].
pub fn point_acceleration(
    chain: &Chain,
    point: &Point,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> Vector3<f64> {
    point_acceleration_from(&body_motions(chain, q, qd, qdd)[point.body], &point.offset)
}

/// Acceleration of the point at `offset` (body frame) on a body with motion `m`.
pub fn point_acceleration_from(m: &BodyMotion, offset: &Vector3<f64>) -> Vector3<f64> {
    let r = m.rotation * offset;
    m.acceleration + m.alpha.cross(&r) + m.omega.cross(&m.omega.cross(&r))
}

/// Velocity of the point at `offset` (body frame) on a body with motion `m`.
pub fn point_velocity_from(m: &BodyMotion, offset: &Vector3<f64>) -> Vector3<f64> {
    m.velocity + m.omega.cross(&(m.rotation * offset))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::random::{random_chain, random_parallel_axis_chain, random_point, random_state};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn rotations_are_orthonormal() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for convention in [Convention::Serial, Convention::Absolute] {
            let chain = random_chain(&mut rng, 6, convention);
            let (q, _, _) = random_state(&mut rng, chain.dof);
            for (r, _) in body_poses(&chain, &q) {
                assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-12);
                assert!((r.determinant() - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn serial_and_absolute_coincide_at_zero() {
        let mut rng = ChaCha8Rng::seed_from_u64(12);
        for dof in 1..8 {
            let serial = random_chain(&mut rng, dof, Convention::Serial);
            let absolute = Chain { convention: Convention::Absolute, ..serial.clone() };
            let q = DVector::zeros(dof);
            let point = random_point(&mut rng, &serial);
            let ps = point_position(&serial, &point, &q);
            let pa = point_position(&absolute, &point, &q);
            assert!((ps - pa).norm() < 1e-12);
            for (s, a) in body_poses(&serial, &q).iter().zip(body_poses(&absolute, &q)) {
                assert!((s.0 - a.0).norm() < 1e-12 && (s.1 - a.1).norm() < 1e-12);
            }
        }
    }

    #[test]
    fn absolute_equals_serial_for_parallel_axes() {
        let mut rng = ChaCha8Rng::seed_from_u64(13);
        for dof in 1..8 {
            let (serial, t) = random_parallel_axis_chain(&mut rng, dof);
            let absolute = Chain { convention: Convention::Absolute, ..serial.clone() };
            let (q, qd, qdd) = random_state(&mut rng, dof);
            let (qa, qda, qdda) = (&t * &q, &t * &qd, &t * &qdd);
            let ms = body_motions(&serial, &q, &qd, &qdd);
            let ma = body_motions(&absolute, &qa, &qda, &qdda);
            for (s, a) in ms.iter().zip(&ma) {
                assert!((s.rotation - a.rotation).norm() < 1e-12);
                assert!((s.position - a.position).norm() < 1e-12);
                assert!((s.omega - a.omega).norm() < 1e-12 && (s.alpha - a.alpha).norm() < 1e-12);
                assert!((s.velocity - a.velocity).norm() < 1e-12);
                assert!((s.acceleration - a.acceleration).norm() < 1e-11);
            }
        }
    }
}
