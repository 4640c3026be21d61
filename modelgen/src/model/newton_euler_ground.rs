//! The Newton–Euler pass in the ground frame, used for the absolute convention
//! (where every orientation is one elementary rotation, so ground-frame
//! quantities stay small). See `dynamics` for the recursion and its projection.
//!
//! Mass items are lumped per rigid group (a body and the bodies fixed to it,
//! which share its orientation), about the group's origin, from parameters
//! alone: `m`, first moment `h = Σ m c` and `I_o = Σ I_c + m (|c|² 1 − c cᵀ)`
//! in the body frame. With `h_w = R h`, `ω_b = Rᵀ ω`, `α_b = Rᵀ α`:
//! `F = m (a_o − g) + α × h_w + ω × (ω × h_w)` and, about the origin,
//! `N = h_w × (a_o − g) + R (I_o α_b + ω_b × I_o ω_b)`.

use super::lower::lower3;
use super::pass::{Load, Pass};
use super::rigid::{add_wrench, group_wrench, groups, lump, Group, Motion};
use super::vec3::dot;
use super::vec3::{self, V3};
use super::Model;
use crate::layout::{Convention, JointKind};

/// The pass; `masses` replaces the layout's lumped groups (per body, `Some`
/// at group roots, about the group origin in its frame) when given — the
/// regressor passes fresh atoms.
pub(super) fn pass(model: &mut Model, g_atoms: V3, loads: &[Load], masses: Option<&[Option<Group>]>) -> Pass {
    let layout = &model.layout;
    let nb = layout.bodies();
    let p = &mut model.pool;
    let (root, shift) = groups(p, layout);
    let lumped = match masses {
        Some(m) => m.to_vec(),
        None => lump(p, layout, &root, &shift),
    };
    let zero = vec3::zero(p);
    let mut force = vec![zero; nb];
    let mut moment = vec![zero; nb];
    let mut kinetic = Vec::new();
    let minus_one = p.constant(-1.0);
    let minus_g = vec3::scale(p, minus_one, g_atoms);
    for (b, group) in lumped.iter().enumerate() {
        let Some((m, h, inertia)) = *group else { continue };
        let body = model.bodies[b];
        let hw = vec3::mat_vec(p, &body.rotation, h);
        let a_g = vec3::add(p, body.acceleration, minus_g);
        let motion =
            Motion { w: body.angular_velocity, dw: body.angular_acceleration, v: body.velocity, acc: a_g, spin: None };
        let (f, n, t2) = group_wrench(p, m, hw, &inertia, &motion, Some(&body.rotation));
        force[b] = f;
        moment[b] = n;
        kinetic.push(t2);
    }
    // Point loads (ground axes): `F += L`, `N += r × L` about the group's origin.
    let mut load_velocity = Vec::new();
    for load in loads {
        let point = &layout.points[load.point];
        load_velocity.push(model.points[load.point].velocity);
        let g = root[point.body];
        if g == 0 {
            continue;
        }
        let o = lower3(p, &point.offset);
        let local = vec3::add(p, shift[point.body], o);
        let r = vec3::mat_vec(p, &model.bodies[g].rotation, local);
        let lever = vec3::cross(p, r, load.force);
        add_wrench(p, &mut force, &mut moment, g, load.force, lever);
    }
    let mut tau = vec![p.zero(); layout.dof()];
    for (j, joint) in layout.joints.iter().enumerate().rev() {
        if joint.kind == JointKind::Fixed {
            continue;
        }
        let child = j + 1;
        let frame = model.joint_frames[j];
        if let Some(i) = joint.coordinate {
            tau[i] = match joint.kind {
                JointKind::Prismatic { .. } => dot(p, frame.axis, force[child]),
                _ => dot(p, frame.axis, moment[child]),
            };
        }
        // From the parent group's origin: R_parent · shift + the joint's own offset.
        let parent = root[joint.parent];
        let s = vec3::mat_vec(p, &model.bodies[joint.parent].rotation, shift[joint.parent]);
        let r = vec3::add(p, s, frame.offset);
        let lever = vec3::cross(p, r, force[child]);
        let carried = match (layout.convention, joint.kind) {
            (Convention::Absolute, JointKind::Revolute { .. }) => lever,
            _ => vec3::add(p, moment[child], lever),
        };
        let f = force[child];
        add_wrench(p, &mut force, &mut moment, parent, f, carried);
    }
    Pass { tau, kinetic, load_velocity, carried: Vec::new() }
}
