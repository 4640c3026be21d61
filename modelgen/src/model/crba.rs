//! The mass matrix of a serial (body-frame) layout by the composite-rigid-body
//! algorithm, symbolically: O(n²) small steps instead of differentiating the
//! Newton–Euler `M q̈` (whose per-column passes repeat the whole backward
//! recursion).
//!
//! Every rigid group (see `rigid::groups`) carries, about its
//! origin and in its frame, the mass `m`, first moment `h = Σ m c` and inertia
//! `I`. Backward, each group's composite — itself and everything it carries —
//! is moved into its parent's frame through the joint's [`Link`] (`E`, `r`):
//! `m' = m`, `h' = E h + m r`,
//! `I' = E I Eᵀ + m (|r|² 1 − r rᵀ) + 2 (r·E h) 1 − (E h) rᵀ − r (E h)ᵀ`
//! (the parallel-axis theorem with the first moment about the child's origin).
//!
//! Then, per joint `i` with unit axis `a` in its child's frame, the momentum of
//! the child's composite moving with unit rate along the joint is
//! `f = a × h`, `n = I a` (revolute) or `f = m a`, `n = h × a` (prismatic);
//! `M_ii = a · n` (revolute) or `a · f`. Carried up through each ancestor's
//! link, `f ← E f`, `n ← E n + r × (E f)`, it gives `M_ki = a_k · n` (revolute
//! `k`) or `a_k · f` (prismatic) in the ancestor's child frame, whose origin is
//! on `k`'s axis.

use super::rigid::groups;
use super::rigid::{add, carry, Composite};
use super::rigid::{link, Link};
use super::vec3::{self, V3};
use super::vec3::{dot, sym3};
use crate::expr::{ExprId, Pool};
use crate::layout::{JointKind, Layout};

/// `M[i][j]` of a serial layout, indexed by coordinate; both triangles share
/// their nodes.
pub(super) fn mass_matrix(p: &mut Pool, layout: &Layout) -> Vec<Vec<ExprId>> {
    let (root, shift) = groups(p, layout);
    let lumped = super::regroup::regrouped(p, layout, &root, &shift);
    let links: Vec<Option<Link>> = (0..layout.joints.len()).map(|j| link(p, layout, &shift, j)).collect();
    let zero = p.zero();
    let empty = Composite { m: zero, h: [zero; 3], inertia: [zero; 6] };
    let mut composite: Vec<Composite> = lumped
        .iter()
        .map(|g| match *g {
            Some((m, h, inertia)) => Composite { m, h, inertia },
            None => empty,
        })
        .collect();
    for (j, joint) in layout.joints.iter().enumerate().rev() {
        let Some(link) = &links[j] else { continue };
        let carried = carry(p, &composite[j + 1], link);
        let parent = root[joint.parent];
        composite[parent] = add(p, &composite[parent], &carried);
    }

    let dof = layout.dof();
    let mut m = vec![vec![zero; dof]; dof];
    let project = |p: &mut Pool, kind: JointKind, axis: V3, f: V3, n: V3| match kind {
        JointKind::Prismatic { .. } => dot(p, axis, f),
        _ => dot(p, axis, n),
    };
    for (i, joint) in layout.joints.iter().enumerate() {
        let (Some(own), Some(ci)) = (&links[i], joint.coordinate) else { continue };
        let c = composite[i + 1];
        let (mut f, mut n) = match joint.kind {
            JointKind::Prismatic { .. } => (vec3::scale(p, c.m, own.axis), vec3::cross(p, c.h, own.axis)),
            _ => (vec3::cross(p, own.axis, c.h), sym3(p, &c.inertia, own.axis)),
        };
        let mii = project(p, joint.kind, own.axis, f, n);
        m[ci][ci] = p.add(m[ci][ci], mii);
        // Up the chain: across joint `k` (child body `k + 1`), then project on
        // the joint whose child is the group reached.
        let mut k = i;
        loop {
            let across = links[k].expect("only moving joints are crossed");
            let (ef, en) = match &across.rotation {
                Some(e) => (vec3::mat_vec(p, e, f), vec3::mat_vec(p, e, n)),
                None => (f, n),
            };
            let lever = vec3::cross(p, across.offset, ef);
            (f, n) = (ef, vec3::add(p, en, lever));
            let group = root[layout.joints[k].parent];
            if group == 0 {
                break;
            }
            k = group - 1;
            let ancestor = &layout.joints[k];
            let (Some(up), Some(ck)) = (&links[k], ancestor.coordinate) else { break };
            let mki = project(p, ancestor.kind, up.axis, f, n);
            m[ck][ci] = p.add(m[ck][ci], mki);
            if ck != ci {
                m[ci][ck] = m[ck][ci];
            } else {
                // A coordinate driving two joints of one chain counts both orders.
                m[ci][ci] = p.add(m[ci][ci], mki);
            }
        }
    }
    m
}
