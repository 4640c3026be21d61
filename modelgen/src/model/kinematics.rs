//! Recursive symbolic kinematics over the layout's joints (see the parent module
//! and `layout` for conventions).
//!
//! For joint `k` from parent body `b` to child `c`, with `r = R_b·origin`
//! (`+ R_b·a·q` when prismatic) and `w = R_b·a` the axis in the ground frame:
//! - serial revolute: `R_c = R_b·Rot(a, q)`, `ω_c = ω_b + w q̇`,
//!   `α_c = α_b + w q̈ + ω_b × (w q̇)`;
//! - absolute revolute: `R_c = Rot(a, q)`, `ω_c = a q̇`, `α_c = a q̈`;
//! - fixed and prismatic: `R_c = R_b`, `ω_c = ω_b`, `α_c = α_b`;
//! - origin: `p_c = p_b + r`, `v_c = v_b + ω_b × r (+ w q̇)`,
//!   `a_c = a_b + α_b × r + ω_b × (ω_b × r) (+ 2 ω_b × (w q̇) + w q̈)`.

use super::lower::lower3;
use super::vec3::{self, V3};
use super::{BodyKinematics, JointFrame, Model, PointKinematics};
use crate::expr::{ExprId, Node, Pool, Var};
use crate::layout::{Convention, JointKind, Layout};

fn ground(pool: &mut Pool) -> BodyKinematics {
    let z = vec3::zero(pool);
    BodyKinematics {
        rotation: vec3::identity(pool),
        position: z,
        angular_velocity: z,
        angular_acceleration: z,
        velocity: z,
        acceleration: z,
    }
}

pub(super) fn derive(layout: &Layout) -> Model {
    let mut pool = Pool::new();
    let p = &mut pool;
    let mut bodies = vec![ground(p)];
    let mut joint_frames = Vec::new();
    for joint in &layout.joints {
        let b = bodies[joint.parent];
        let origin = lower3(p, &joint.origin);
        let mut r = vec3::mat_vec(p, &b.rotation, origin);
        let mut child = b;
        let mut slide = None;
        match (joint.kind, joint.coordinate) {
            (JointKind::Revolute { axis }, Some(i)) => {
                let i = i as u32;
                let (qd, qdd) = (p.var(Var::Qd(i)), p.var(Var::Qdd(i)));
                match layout.convention {
                    Convention::Serial => {
                        let rot = vec3::rotation(p, &axis, i);
                        child.rotation = vec3::mat_mul(p, &b.rotation, &rot);
                        let a = vec3::constant(p, &axis);
                        let w = vec3::mat_vec(p, &b.rotation, a);
                        let w_qd = vec3::scale(p, qd, w);
                        child.angular_velocity = vec3::add(p, b.angular_velocity, w_qd);
                        let w_qdd = vec3::scale(p, qdd, w);
                        let coriolis = vec3::cross(p, b.angular_velocity, w_qd);
                        let sum = vec3::add(p, w_qdd, coriolis);
                        child.angular_acceleration = vec3::add(p, b.angular_acceleration, sum);
                    }
                    Convention::Absolute => {
                        child.rotation = vec3::rotation(p, &axis, i);
                        let a = vec3::constant(p, &axis);
                        child.angular_velocity = vec3::scale(p, qd, a);
                        child.angular_acceleration = vec3::scale(p, qdd, a);
                    }
                }
            }
            (JointKind::Prismatic { axis }, Some(i)) => {
                let i = i as u32;
                let a = vec3::constant(p, &axis);
                let w = vec3::mat_vec(p, &b.rotation, a);
                let q = p.var(Var::Q(i));
                let wq = vec3::scale(p, q, w);
                r = vec3::add(p, r, wq);
                slide = Some((w, i));
            }
            _ => {}
        }
        let axis_world = match joint.kind {
            JointKind::Revolute { axis } if layout.convention == Convention::Absolute => vec3::constant(p, &axis),
            JointKind::Revolute { axis } | JointKind::Prismatic { axis } => {
                let a = vec3::constant(p, &axis);
                vec3::mat_vec(p, &b.rotation, a)
            }
            JointKind::Fixed => vec3::zero(p),
        };
        joint_frames.push(JointFrame { offset: r, axis: axis_world });
        let (position, mut velocity, mut acceleration) = moving_point(p, &b, r);
        if let Some((w, i)) = slide {
            let (qd, qdd) = (p.var(Var::Qd(i)), p.var(Var::Qdd(i)));
            let w_qd = vec3::scale(p, qd, w);
            velocity = vec3::add(p, velocity, w_qd);
            let twice = p.constant(2.0);
            let cor = vec3::cross(p, b.angular_velocity, w_qd);
            let cor = vec3::scale(p, twice, cor);
            let w_qdd = vec3::scale(p, qdd, w);
            let extra = vec3::add(p, cor, w_qdd);
            acceleration = vec3::add(p, acceleration, extra);
        }
        child.position = position;
        child.velocity = velocity;
        child.acceleration = acceleration;
        bodies.push(child);
    }

    let points: Vec<PointKinematics> = layout
        .points
        .iter()
        .map(|pt| {
            let b = bodies[pt.body];
            let offset = lower3(p, &pt.offset);
            let r = vec3::mat_vec(p, &b.rotation, offset);
            let (position, velocity, acceleration) = moving_point(p, &b, r);
            PointKinematics { position, velocity, acceleration }
        })
        .collect();

    let dof = layout.dof() as u32;
    let linear_jacobians: Vec<Vec<V3>> =
        points.iter().map(|pt| (0..dof).map(|i| pt.velocity.map(|v| p.partial(v, Var::Qd(i)))).collect()).collect();
    let end_point = layout.end_point;
    let end_body = bodies[layout.points[end_point].body];
    let end_jacobian: Vec<[ExprId; 6]> = (0..dof)
        .map(|i| {
            let lin = linear_jacobians[end_point][i as usize];
            let ang = end_body.angular_velocity.map(|w| p.partial(w, Var::Qd(i)));
            [lin[0], lin[1], lin[2], ang[0], ang[1], ang[2]]
        })
        .collect();
    let a = points[end_point].acceleration;
    let al = end_body.angular_acceleration;
    let zero = p.zero();
    let no_qdd = p.substitute(&[a[0], a[1], a[2], al[0], al[1], al[2]], |_, n| {
        matches!(n, Node::Var(Var::Qdd(_))).then_some(zero)
    });
    let end_jacobian_dot_qd = [no_qdd[0], no_qdd[1], no_qdd[2], no_qdd[3], no_qdd[4], no_qdd[5]];
    let gravity = lower3(p, &layout.gravity);
    Model {
        pool,
        layout: layout.clone(),
        bodies,
        points,
        linear_jacobians,
        end_point,
        end_jacobian,
        end_jacobian_dot_qd,
        gravity,
        joint_frames,
        dynamics: Default::default(),
        regressor: None,
        grasp: None,
        derivatives: None,
    }
}

/// Position, velocity and acceleration of the point `r` away from body `b`'s origin
/// (`r` fixed in the body, in the ground frame).
pub(super) fn moving_point(p: &mut Pool, b: &BodyKinematics, r: V3) -> (V3, V3, V3) {
    let position = vec3::add(p, b.position, r);
    let wr = vec3::cross(p, b.angular_velocity, r);
    let velocity = vec3::add(p, b.velocity, wr);
    let ar = vec3::cross(p, b.angular_acceleration, r);
    let wwr = vec3::cross(p, b.angular_velocity, wr);
    let t = vec3::add(p, ar, wwr);
    let acceleration = vec3::add(p, b.acceleration, t);
    (position, velocity, acceleration)
}
