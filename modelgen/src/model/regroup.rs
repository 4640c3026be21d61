//! Grouping inertial parameters across revolute joints (Khalil and Bennis's
//! base-parameter rules, in closed form for any basis axis): the part of a
//! child's mass distribution that turning its joint cannot change moves to the
//! parent, so the body-frame passes carry fewer non-zero parameters.
//!
//! For a revolute joint about the basis axis `e_k` (either sign) of its
//! child's frame, with `b = k + 1`, `c = k + 2` (mod 3), split the child's
//! `(m, h, I)` about its origin (which is on the axis) into
//! - the part kept: mass 0, first moment `h` without its `k` component,
//!   inertia `I` with `I_bb → 0` and `I_cc → I_cc − I_bb`;
//! - the part moved: mass `m` at the origin, first moment `h_k e_k`, inertia
//!   `I_bb (1 − e_k e_kᵀ)`. It is symmetric about the axis and has no inertia
//!   about it, so it exerts on the parent, at every `q̇` and `q̈`, the wrench
//!   it would exert fixed to the parent, its moment along the axis is zero
//!   (the joint's own torque is unchanged), and its kinetic energy is the
//!   same; as the child's frame at `q = 0` is the parent's, it is added to
//!   the parent's group across the joint's offset (parallel-axis theorem with
//!   the first moment, see `crba`), from the tip to the base.
//!
//! Every joint torque, hence M and C, is unchanged; what moves to the ground
//! disappears. Joints about other axes, and prismatic joints, keep their
//! child's parameters.

use super::rigid::{add, carry, link, lump, Composite, Group};
use super::vec3::V3;
use crate::expr::Pool;
use crate::layout::{JointKind, Layout};

/// The basis axis `k` of a unit axis `±e_k`, if it is one.
pub(super) fn basis_axis(axis: &nalgebra::Vector3<f64>) -> Option<usize> {
    (0..3).find(|&k| axis[k].abs() == 1.0 && (0..3).all(|j| j == k || axis[j] == 0.0))
}

/// The rigid groups of `rigid::lump`, regrouped: what the
/// serial passes (Newton–Euler and the composite-rigid-body M) carry.
pub(super) fn regrouped(p: &mut Pool, layout: &Layout, root: &[usize], shift: &[V3]) -> Vec<Option<Group>> {
    let mut groups = lump(p, layout, root, shift);
    regroup(p, layout, root, shift, &mut groups);
    groups
}

/// Moves what each revolute joint's child cannot change to its parent group,
/// from the tip to the base (`root`, `shift` from `rigid::groups`).
pub(super) fn regroup(p: &mut Pool, layout: &Layout, root: &[usize], shift: &[V3], groups: &mut [Option<Group>]) {
    let zero = p.zero();
    for (j, joint) in layout.joints.iter().enumerate().rev() {
        let JointKind::Revolute { axis } = joint.kind else { continue };
        let (Some(k), Some(_)) = (basis_axis(&axis), joint.coordinate) else { continue };
        let child = j + 1;
        let Some((m, h, inertia)) = groups[child] else { continue };
        let (b, c) = ((k + 1) % 3, (k + 2) % 3);
        let lambda = inertia[b];
        let mut kept_h = h;
        kept_h[k] = zero;
        let mut kept_i = inertia;
        kept_i[b] = zero;
        kept_i[c] = p.sub(inertia[c], lambda);
        groups[child] = Some((zero, kept_h, kept_i));

        let parent = root[joint.parent];
        if parent == 0 {
            continue; // the ground does not move
        }
        let mut moved_h = [zero; 3];
        moved_h[k] = h[k];
        let mut moved_i = [zero; 6];
        moved_i[b] = lambda;
        moved_i[c] = lambda;
        let mut across = link(p, layout, shift, j).expect("a moving joint has a link");
        // The moved part is symmetric about the axis: the same in the parent's frame at any q.
        across.rotation = None;
        let moved = carry(p, &Composite { m, h: moved_h, inertia: moved_i }, &across);
        let sum = match groups[parent] {
            None => moved,
            Some((m, h, inertia)) => add(p, &Composite { m, h, inertia }, &moved),
        };
        groups[parent] = Some((sum.m, sum.h, sum.inertia));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Env;
    use crate::layout::Convention;
    use crate::model::rigid::{groups, lump};

    #[test]
    fn revolute_children_keep_no_mass_and_every_mass_reaches_the_ground() {
        let mut layout = Layout::default_layout();
        layout.convention = Convention::Serial;
        let mut p = Pool::new();
        let (root, shift) = groups(&mut p, &layout);
        let before = lump(&mut p, &layout, &root, &shift);
        let after = regrouped(&mut p, &layout, &root, &shift);
        let values = layout.parameter_values(layout.default_size);
        let env = Env { params: &values, ..Env::default() };
        let mass = |g: &[Option<Group>]| -> f64 { g.iter().flatten().map(|(m, _, _)| p.eval_one(*m, &env)).sum() };
        // Every joint of the upper limb is revolute about a basis axis, so each
        // group's mass moves to its parent and on, to the ground: the chain keeps
        // only first moments across the axes and inertias.
        assert!(mass(&before) > 1.0 && mass(&after) == 0.0, "{} {}", mass(&before), mass(&after));
        let moments: f64 = after.iter().flatten().flat_map(|(_, h, _)| h.map(|x| p.eval_one(x, &env).abs())).sum();
        assert!(moments > 0.1, "{moments}");
        for (j, joint) in layout.joints.iter().enumerate() {
            let (JointKind::Revolute { axis }, Some((m, h, i))) = (joint.kind, after[j + 1]) else { continue };
            let k = basis_axis(&axis).expect("basis axes");
            assert_eq!(p.eval_one(m, &env), 0.0, "{}", joint.name);
            assert_eq!(p.eval_one(h[k], &env), 0.0, "{}", joint.name);
            assert_eq!(p.eval_one(i[(k + 1) % 3], &env), 0.0, "{}", joint.name);
        }
    }
}
