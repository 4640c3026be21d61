//! The Newton–Euler pass in the ground frame, used for the absolute convention
//! (where every orientation is one elementary rotation, so ground-frame
//! quantities stay small). See `dynamics` for the recursion and its projection.

use super::dynamics::{dot, sym3, transpose, Pass};
use super::kinematics::{lower, moving_point};
use super::vec3::{self, V3};
use super::Model;
use crate::layout::{Convention, JointKind};

pub(super) fn pass(model: &mut Model, g_atoms: V3) -> Pass {
    let layout = &model.layout;
    let nb = layout.bodies();
    let p = &mut model.pool;
    let mut force = vec![vec3::zero(p); nb];
    let mut moment = vec![vec3::zero(p); nb];
    let mut kinetic = Vec::new();
    for item in &layout.inertias {
        let b = model.bodies[item.body];
        let m = lower(p, &item.mass);
        let c = [lower(p, &item.com[0]), lower(p, &item.com[1]), lower(p, &item.com[2])];
        let inertia: [_; 6] = std::array::from_fn(|k| lower(p, &item.inertia[k]));
        let rc = vec3::mat_vec(p, &b.rotation, c);
        let (_, vc, ac) = moving_point(p, &b, rc);
        let minus_one = p.constant(-1.0);
        let minus_g = vec3::scale(p, minus_one, g_atoms);
        let a_minus_g = vec3::add(p, ac, minus_g);
        let f = vec3::scale(p, m, a_minus_g);
        let rt = transpose(&b.rotation);
        let wb = vec3::mat_vec(p, &rt, b.angular_velocity);
        let alb = vec3::mat_vec(p, &rt, b.angular_acceleration);
        let h = sym3(p, &inertia, wb);
        let ia = sym3(p, &inertia, alb);
        let gyro = vec3::cross(p, wb, h);
        let n_body = vec3::add(p, ia, gyro);
        let n = vec3::mat_vec(p, &b.rotation, n_body);
        let lever = vec3::cross(p, rc, f);
        let total = vec3::add(p, lever, n);
        force[item.body] = vec3::add(p, force[item.body], f);
        moment[item.body] = vec3::add(p, moment[item.body], total);
        let vv = dot(p, vc, vc);
        let mv = p.mul(m, vv);
        let wh = dot(p, wb, h);
        kinetic.push(p.add(mv, wh));
    }
    let mut tau = vec![p.zero(); layout.dof()];
    for (j, joint) in layout.joints.iter().enumerate().rev() {
        let child = j + 1;
        let frame = model.joint_frames[j];
        let lever = vec3::cross(p, frame.offset, force[child]);
        if let Some(i) = joint.coordinate {
            tau[i] = match joint.kind {
                JointKind::Prismatic { .. } => dot(p, frame.axis, force[child]),
                _ => dot(p, frame.axis, moment[child]),
            };
        }
        let carried = match (layout.convention, joint.kind) {
            (Convention::Absolute, JointKind::Revolute { .. }) => lever,
            _ => vec3::add(p, moment[child], lever),
        };
        moment[joint.parent] = vec3::add(p, moment[joint.parent], carried);
        force[joint.parent] = vec3::add(p, force[joint.parent], force[child]);
    }
    Pass { tau, kinetic }
}
