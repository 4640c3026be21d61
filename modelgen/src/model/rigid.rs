//! Rigid groups and the joints between them, shared by the Newton–Euler
//! passes, the composite-rigid-body mass matrix, the regrouping of inertial
//! parameters and the regressor: bodies welded by fixed joints form one
//! group (its root body and each body's offset from the root), the lumped
//! mass, first moment and inertia of a group about its origin, a group's
//! wrench from its motion, the moving joint between two groups seen from the
//! parent ([`Link`]), and composite inertias carried across such a joint.

use super::lower::{lower, lower3};
use super::vec3::{self, dot, sym3, transpose, M3, V3};
use crate::expr::{ExprId, Pool, Var};
use crate::layout::{JointKind, Layout};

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

/// A moving joint seen from its parent group: `E` (child → parent rotation;
/// `None` for the identity of a prismatic joint), `r` from the parent group's
/// origin to the child's origin (sliding along the axis by `q` for a prismatic
/// joint), all in the parent group's frame, and the unit axis (the same in
/// both frames, `Eᵀ a = a`).
#[derive(Clone, Copy)]
pub(super) struct Link {
    pub(super) rotation: Option<M3>,
    pub(super) offset: V3,
    pub(super) axis: V3,
    pub(super) coordinate: Option<u32>,
}

/// The [`Link`] of joint `j`, `None` for a fixed joint (folded into its
/// group by `shift`, see `rigid::groups`).
pub(super) fn link(p: &mut Pool, layout: &Layout, shift: &[V3], j: usize) -> Option<Link> {
    let joint = &layout.joints[j];
    let (unit, revolute) = match joint.kind {
        JointKind::Fixed => return None,
        JointKind::Revolute { axis } => (axis, true),
        JointKind::Prismatic { axis } => (axis, false),
    };
    let coordinate = joint.coordinate.map(|i| i as u32);
    let o = lower3(p, &joint.origin);
    let mut offset = vec3::add(p, shift[joint.parent], o);
    let axis = match coordinate {
        Some(_) => vec3::constant(p, &unit),
        None => vec3::zero(p),
    };
    let rotation = match (revolute, coordinate) {
        (true, Some(i)) => Some(vec3::rotation(p, &unit, i)),
        _ => None,
    };
    if let (false, Some(i)) = (revolute, coordinate) {
        let q = p.var(Var::Q(i));
        let aq = vec3::scale(p, q, axis);
        offset = vec3::add(p, offset, aq);
    }
    Some(Link { rotation, offset, axis, coordinate })
}

/// A composite rigid body about its group origin, in its group frame.
#[derive(Clone, Copy)]
pub(super) struct Composite {
    pub(super) m: ExprId,
    pub(super) h: V3,
    /// `[xx yy zz xy xz yz]`.
    pub(super) inertia: [ExprId; 6],
}

const PAIRS: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];

/// `E I Eᵀ` of a symmetric `I` given as `[xx yy zz xy xz yz]`.
fn rotate_inertia(p: &mut Pool, e: &vec3::M3, i: &[ExprId; 6]) -> [ExprId; 6] {
    let full = [[i[0], i[3], i[4]], [i[3], i[1], i[5]], [i[4], i[5], i[2]]];
    let ei = vec3::mat_mul(p, e, &full);
    std::array::from_fn(|k| {
        let (a, b) = PAIRS[k];
        let terms: Vec<ExprId> = (0..3).map(|c| p.mul(ei[a][c], e[b][c])).collect();
        p.sum(terms)
    })
}

/// The child's composite `c` in its parent's frame, across `link`.
pub(super) fn carry(p: &mut Pool, c: &Composite, link: &Link) -> Composite {
    let (eh, inertia) = match &link.rotation {
        Some(e) => (vec3::mat_vec(p, e, c.h), rotate_inertia(p, e, &c.inertia)),
        None => (c.h, c.inertia),
    };
    let r = link.offset;
    let mr = vec3::scale(p, c.m, r);
    let h = vec3::add(p, eh, mr);
    let rr = dot(p, r, r);
    let rh = dot(p, r, eh);
    let two = p.constant(2.0);
    let rh2 = p.mul(two, rh);
    let inertia = std::array::from_fn(|k| {
        let (a, b) = PAIRS[k];
        let outer = p.mul(r[a], r[b]);
        let shifted = if a == b { p.sub(rr, outer) } else { p.neg(outer) };
        let parallel = p.mul(c.m, shifted);
        let (hr, rh_ab) = (p.mul(eh[a], r[b]), p.mul(r[a], eh[b]));
        let mixed = p.add(hr, rh_ab);
        let first = if a == b { p.sub(rh2, mixed) } else { p.neg(mixed) };
        let own = p.add(inertia[k], parallel);
        p.add(own, first)
    });
    Composite { m: c.m, h, inertia }
}

pub(super) fn add(p: &mut Pool, a: &Composite, b: &Composite) -> Composite {
    Composite {
        m: p.add(a.m, b.m),
        h: vec3::add(p, a.h, b.h),
        inertia: std::array::from_fn(|k| p.add(a.inertia[k], b.inertia[k])),
    }
}
