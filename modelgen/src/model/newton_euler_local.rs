//! The Newton–Euler pass in body frames, used for the serial convention: each
//! body's velocities, accelerations and forces are expressed in its own frame,
//! so a joint contributes one elementary rotation `E = Rot(a, q)` (five
//! structural zeros and ones for a basis axis) instead of a product of all the
//! rotations above it. Gravity enters as the base acceleration `−g`.
//!
//! Forward, for joint `j` from body `b` to body `c`, offset `o` and axis `a`
//! in `b`'s frame (so `Eᵀ a = a`), `r = o (+ a q)` for a prismatic joint:
//! - `a_j = a_b + α_b × r + ω_b × (ω_b × r)`, `v_j = v_b + ω_b × r`;
//! - revolute: `ω_c = Eᵀ ω_b + a q̇`, `α_c = Eᵀ α_b + a q̈ + (Eᵀ ω_b) × a q̇`,
//!   `a_c = Eᵀ a_j`, `v_c = Eᵀ v_j`;
//! - prismatic: `ω_c = ω_b`, `α_c = α_b`, `a_c = a_j + 2 ω_b × a q̇ + a q̈`,
//!   `v_c = v_j + a q̇`; fixed: `ω, α` kept, `a_c = a_j`, `v_c = v_j`.
//!
//! Mass items are lumped per rigid group (a body and those fixed to it), about
//! the group origin, then regrouped across revolute joints (`regroup`):
//! `F = m a + α × h + ω × (ω × h)` (as `m a + U h`, see `vec3::spin`),
//! `N = h × a + I_o α + ω × I_o ω` with `h = Σ m c` and `I_o` the group's
//! inertia about its origin.
//!
//! Fixed joints are folded into offsets from their group's origin.
//!
//! Point loads (see `dynamics::Load`) join their group's wrench before the
//! backward pass: `F += L`, `N += r × L`, with a ground-frame `L` turned into
//! the group's frame joint by joint.
//!
//! Backward: `F(b) += E F(c)`, `N(b) += E N(c) + r × E F(c)`, and `τ = a · N(c)`
//! (revolute) or `a · F(c)` (prismatic), all in body frames.

use super::lower::lower3;
use super::pass::{Load, LoadFrame, Pass};
use super::rigid::{add_wrench, Group};
use super::rigid::{group_wrench, groups, link, Link, Motion};
use super::vec3::{self, V3};
use super::vec3::{dot, transpose};
use super::Model;
use crate::expr::{Pool, Var};
use crate::layout::{JointKind, Layout};

#[derive(Clone, Copy)]
struct Local {
    w: V3,
    dw: V3,
    v: V3,
    acc: V3,
}

fn offset_point(p: &mut Pool, b: &Local, r: V3) -> (V3, V3) {
    let wr = vec3::cross(p, b.w, r);
    let v = vec3::add(p, b.v, wr);
    let u = vec3::spin(p, b.w, b.dw);
    let t = vec3::mat_vec(p, &u, r);
    (v, vec3::add(p, b.acc, t))
}

/// `v` (ground axes) in the frame of group `g`, turned down the chain by each
/// joint's `Eᵀ` from the ground.
fn to_group_frame(p: &mut Pool, layout: &Layout, root: &[usize], links: &[Option<Link>], g: usize, v: V3) -> V3 {
    let mut path = Vec::new();
    let mut b = g;
    while b != 0 {
        path.push(b - 1);
        b = root[layout.joints[b - 1].parent];
    }
    path.iter().rev().fold(v, |v, &j| match links[j].and_then(|l| l.rotation) {
        Some(e) => vec3::mat_vec(p, &transpose(&e), v),
        None => v,
    })
}

/// The pass; `masses` replaces the layout's regrouped groups (per body, `Some`
/// at group roots, about the group origin in its frame) when given — the
/// regressor passes fresh atoms.
pub(super) fn pass(model: &mut Model, g_atoms: V3, loads: &[Load], masses: Option<&[Option<Group>]>) -> Pass {
    let layout = &model.layout;
    let nb = layout.bodies();
    let p = &mut model.pool;
    let minus_one = p.constant(-1.0);
    let zero = vec3::zero(p);
    let base = Local { w: zero, dw: zero, v: zero, acc: vec3::scale(p, minus_one, g_atoms) };
    let mut local = vec![base; nb];
    // Rigid groups: a body and the bodies fixed to it share one frame, so fixed
    // joints cost nothing at run time (see `rigid::groups`).
    let (root, shift) = groups(p, layout);
    let mut links: Vec<Option<Link>> = Vec::new();
    for (j, joint) in layout.joints.iter().enumerate() {
        let Some(link) = link(p, layout, &shift, j) else {
            links.push(None);
            continue;
        };
        let b = local[root[joint.parent]];
        let (axis, r) = (link.axis, link.offset);
        let i = link.coordinate;
        let (v_j, a_j) = offset_point(p, &b, r);
        let child = match (joint.kind, i) {
            (JointKind::Revolute { .. }, Some(i)) => {
                let e = link.rotation.expect("a revolute joint turns its child");
                let et = transpose(&e);
                let (qd, qdd) = (p.var(Var::Qd(i)), p.var(Var::Qdd(i)));
                let w_in = vec3::mat_vec(p, &et, b.w);
                let a_qd = vec3::scale(p, qd, axis);
                let a_qdd = vec3::scale(p, qdd, axis);
                let w = vec3::add(p, w_in, a_qd);
                let dw_in = vec3::mat_vec(p, &et, b.dw);
                let cor = vec3::cross(p, w_in, a_qd);
                let dw = vec3::add(p, dw_in, a_qdd);
                let dw = vec3::add(p, dw, cor);
                links.push(Some(link));
                Local { w, dw, v: vec3::mat_vec(p, &et, v_j), acc: vec3::mat_vec(p, &et, a_j) }
            }
            (JointKind::Prismatic { .. }, Some(i)) => {
                let (qd, qdd) = (p.var(Var::Qd(i)), p.var(Var::Qdd(i)));
                let a_qd = vec3::scale(p, qd, axis);
                let a_qdd = vec3::scale(p, qdd, axis);
                let two = p.constant(2.0);
                let cor = vec3::cross(p, b.w, a_qd);
                let cor = vec3::scale(p, two, cor);
                let extra = vec3::add(p, cor, a_qdd);
                links.push(Some(link));
                Local { w: b.w, dw: b.dw, v: vec3::add(p, v_j, a_qd), acc: vec3::add(p, a_j, extra) }
            }
            _ => unreachable!("fixed joints are skipped above"),
        };
        local[j + 1] = child;
    }

    let groups = match masses {
        Some(m) => m.to_vec(),
        None => super::regroup::regrouped(p, layout, &root, &shift),
    };
    let mut force = vec![zero; nb];
    let mut moment = vec![zero; nb];
    let mut kinetic = Vec::new();
    for (b, group) in groups.iter().enumerate() {
        let Some((m, h, inertia)) = *group else { continue };
        let lb = local[b];
        let spin = Some(vec3::spin(p, lb.w, lb.dw));
        let motion = Motion { w: lb.w, dw: lb.dw, v: lb.v, acc: lb.acc, spin };
        let (f, n, t2) = group_wrench(p, m, h, &inertia, &motion, None);
        force[b] = f;
        moment[b] = n;
        kinetic.push(t2);
    }

    let mut load_velocity = Vec::new();
    for load in loads {
        let point = &layout.points[load.point];
        let g = root[point.body];
        let o = lower3(p, &point.offset);
        let r = vec3::add(p, shift[point.body], o);
        let lg = local[g];
        let wr = vec3::cross(p, lg.w, r);
        load_velocity.push(vec3::add(p, lg.v, wr));
        if g == 0 {
            continue;
        }
        let f = match load.frame {
            LoadFrame::Ground => to_group_frame(p, layout, &root, &links, g, load.force),
            LoadFrame::Pass => load.force,
        };
        let lever = vec3::cross(p, r, f);
        add_wrench(p, &mut force, &mut moment, g, f, lever);
    }

    let mut tau = vec![p.zero(); layout.dof()];
    let mut carried = vec![None; layout.joints.len()];
    for (j, joint) in layout.joints.iter().enumerate().rev() {
        if joint.kind == JointKind::Fixed {
            continue;
        }
        let child = j + 1;
        let Some(Link { rotation: e, offset: r, axis, .. }) = links[j] else { continue };
        if let Some(i) = joint.coordinate {
            tau[i] = match joint.kind {
                JointKind::Prismatic { .. } => dot(p, axis, force[child]),
                _ => dot(p, axis, moment[child]),
            };
        }
        let (f, n) = match e {
            Some(e) => (vec3::mat_vec(p, &e, force[child]), vec3::mat_vec(p, &e, moment[child])),
            None => (force[child], moment[child]),
        };
        let lever = vec3::cross(p, r, f);
        let n = vec3::add(p, n, lever);
        carried[j] = Some([f, n]);
        let parent = root[joint.parent];
        add_wrench(p, &mut force, &mut moment, parent, f, n);
    }
    Pass { tau, kinetic, load_velocity, carried }
}
