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

use super::dynamics::{dot, sym3, transpose, Load, Pass};
use super::kinematics::{lower, lower3};
use super::vec3::{self, V3};
use super::Model;
use crate::expr::{ExprId, Pool};
use crate::layout::{Convention, JointKind, Layout};

/// Rigid groups: `root[b]`, and `shift[b]` the offset of b's origin from the
/// root's, in the root's frame (parameters only).
pub(super) fn groups(p: &mut Pool, layout: &Layout) -> (Vec<usize>, Vec<V3>) {
    let nb = layout.bodies();
    let zero = vec3::zero(p);
    let mut root = vec![0usize; nb];
    let mut shift = vec![zero; nb];
    for (j, joint) in layout.joints.iter().enumerate() {
        if joint.kind == JointKind::Fixed {
            let o = lower3(p, &joint.origin);
            root[j + 1] = root[joint.parent];
            shift[j + 1] = vec3::add(p, shift[joint.parent], o);
        } else {
            root[j + 1] = j + 1;
        }
    }
    (root, shift)
}

/// Mass, first moment and inertia about the origin of each rigid group (body frame).
pub(super) type Group = (ExprId, V3, [ExprId; 6]);

pub(super) fn lump(p: &mut Pool, layout: &Layout, root: &[usize], shift: &[V3]) -> Vec<Option<Group>> {
    let mut groups: Vec<Option<Group>> = vec![None; layout.bodies()];
    for item in &layout.inertias {
        let m = lower(p, &item.mass);
        let own = lower3(p, &item.com);
        let c = vec3::add(p, shift[item.body], own);
        let i_c: [ExprId; 6] = std::array::from_fn(|k| lower(p, &item.inertia[k]));
        let mc = vec3::scale(p, m, c);
        let cc = dot(p, c, c);
        let pairs = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
        let i_o: [ExprId; 6] = std::array::from_fn(|k| {
            let (a, b) = pairs[k];
            let outer = p.mul(c[a], c[b]);
            let shifted = if a == b { p.sub(cc, outer) } else { p.neg(outer) };
            let ms = p.mul(m, shifted);
            p.add(i_c[k], ms)
        });
        let g = &mut groups[root[item.body]];
        *g = Some(match *g {
            None => (m, mc, i_o),
            Some((m0, h0, i0)) => {
                let m1 = p.add(m0, m);
                let h1 = vec3::add(p, h0, mc);
                (m1, h1, std::array::from_fn(|k| p.add(i0[k], i_o[k])))
            }
        });
    }
    groups
}

/// A frame's motion: angular velocity and acceleration, origin velocity, and
/// origin acceleration minus gravity, all in one frame.
pub(super) struct Motion {
    pub(super) w: V3,
    pub(super) dw: V3,
    pub(super) v: V3,
    pub(super) acc: V3,
    /// `[α]× + [ω]×[ω]×` (see `vec3::spin`) when the pass shares it between the
    /// body's offsets; `None` takes `α × h + ω × (ω × h)` by cross products,
    /// fewer operations when `ω` and `α` are sparse (the ground frame of the
    /// absolute convention).
    pub(super) spin: Option<vec3::M3>,
}

/// Force, moment about the origin and twice the kinetic energy of a rigid
/// group (mass `m`, first moment `h` in the motion's frame, inertia about the
/// origin in the body frame) — `F = m a + α × h + ω × (ω × h)`,
/// `N = h × a + R (I α_b + ω_b × I ω_b)`, `2T = m |v|² + 2 v·(ω × h) + ω_b·I ω_b`,
/// where `R` maps body to motion frame (`None`: they coincide).
pub(super) fn group_wrench(
    p: &mut Pool,
    m: ExprId,
    h: V3,
    inertia: &[ExprId; 6],
    s: &Motion,
    rotation: Option<&vec3::M3>,
) -> (V3, V3, ExprId) {
    let ma = vec3::scale(p, m, s.acc);
    let wh = vec3::cross(p, s.w, h);
    let uh = match &s.spin {
        Some(u) => vec3::mat_vec(p, u, h),
        None => {
            let ah = vec3::cross(p, s.dw, h);
            let wwh = vec3::cross(p, s.w, wh);
            vec3::add(p, ah, wwh)
        }
    };
    let f = vec3::add(p, ma, uh);
    let (wb, alb) = match rotation {
        Some(r) => {
            let rt = transpose(r);
            (vec3::mat_vec(p, &rt, s.w), vec3::mat_vec(p, &rt, s.dw))
        }
        None => (s.w, s.dw),
    };
    let iw = sym3(p, inertia, wb);
    let ia = sym3(p, inertia, alb);
    let gyro = vec3::cross(p, wb, iw);
    let n_body = vec3::add(p, ia, gyro);
    let n = match rotation {
        Some(r) => vec3::mat_vec(p, r, n_body),
        None => n_body,
    };
    let ha = vec3::cross(p, h, s.acc);
    let moment = vec3::add(p, n, ha);
    let vv = dot(p, s.v, s.v);
    let mvv = p.mul(m, vv);
    let two = p.constant(2.0);
    let vwh = dot(p, s.v, wh);
    let cross_term = p.mul(two, vwh);
    let wiw = dot(p, wb, iw);
    let t = p.add(mvv, cross_term);
    (f, moment, p.add(t, wiw))
}

/// Adds the wrench `(f, n)` (force, moment about the origin of group `b`) to
/// group `b`'s sums: what both passes do for a point load (`n = r × f`) and
/// for a child's wrench carried to its parent.
pub(super) fn add_wrench(p: &mut Pool, force: &mut [V3], moment: &mut [V3], b: usize, f: V3, n: V3) {
    force[b] = vec3::add(p, force[b], f);
    moment[b] = vec3::add(p, moment[b], n);
}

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
    Pass { tau, kinetic, load_velocity }
}
