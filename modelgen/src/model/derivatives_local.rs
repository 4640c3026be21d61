//! The rows above a joint of the serial (body-frame) derivatives, from the
//! wrench carried across that joint: Carpentier and Mansard's observation
//! that a coordinate moves only its subtree, written for the body-frame pass.
//!
//! # Math
//!
//! In the body-frame pass (`newton_euler_local`), `x_j` (`q_j` or `q̇_j` of
//! joint `j`, from group `b` to group `c`) changes nothing above `j`: the
//! groups on the path from the ground to `b` keep their motion, frames and
//! own wrenches, and every moment sum they carry upwards is linear in the
//! wrench `W_j = (f_j, n_j)` that `c`'s subtree exerts across `j`, carried
//! into `b`'s frame (`n_j` about `b`'s origin; the pass's `carried`). So for
//! a joint `i` on that path,
//!
//! ```text
//! ∂τ_i/∂x_j = ω_i · ∂n_j/∂x_j + l_i · ∂f_j/∂x_j
//! ```
//!
//! where `(ω_i, l_i)` is joint `i`'s unit twist `S_i` expressed in `b`'s frame
//! at `b`'s origin: `(a_i, 0)` in `i`'s child frame for a revolute joint,
//! `(0, a_i)` for a prismatic one (so that `τ_i = S_i · W`), carried down
//! the path by each joint's `(ω, l) → (Eᵀ ω, Eᵀ (l + ω × r))` (the dual of
//! the pass's `F → E F`, `N → E N + r × E F`).
//!
//! # Why
//!
//! Forward mode carries each column's `∂W_j` up the path once for `q_j` and
//! once for `q̇_j` (two force transports per joint above `j`); the twists
//! depend on `q` alone, so one motion transport per joint serves both
//! derivatives (and eq. (18)'s as well as the rigid body's), and hash-consing
//! shares the twists between columns with a common path. The rows at and
//! below `j` stay forward mode over the pass (`Pool::partial`), where the
//! perturbation has to travel down the subtree anyway. Measured on the
//! serial upper limb, see `derivatives`.

use super::rigid::{groups, link, Link};
use super::vec3::{self, dot, transpose, V3};
use crate::expr::{ExprId, Pool, Var};
use crate::layout::{JointKind, Layout};

/// Each moving joint's unit twist (`[ω, l]`) and coordinate, expressed in
/// the frame of its parent group `b`, for every coordinate joint on the
/// path from the ground down to `b` (ground-most first).
pub(super) struct Twists {
    /// Per joint `j`: the twists of the joints above `j`, in `b(j)`'s frame.
    above: Vec<Vec<(u32, [V3; 2])>>,
}

impl Twists {
    /// The twists of `layout`'s body-frame pass.
    pub(super) fn new(p: &mut Pool, layout: &Layout) -> Twists {
        let (root, shift) = groups(p, layout);
        let links: Vec<Option<Link>> = (0..layout.joints.len()).map(|j| link(p, layout, &shift, j)).collect();
        // Per group root (body index), the twists above it in its frame; the
        // ground has none. Joints come parent-first, so one pass down.
        let mut at_group: Vec<Vec<(u32, [V3; 2])>> = vec![Vec::new(); layout.bodies()];
        let mut above = vec![Vec::new(); layout.joints.len()];
        for (j, joint) in layout.joints.iter().enumerate() {
            let Some(l) = links[j] else { continue };
            let b = root[joint.parent];
            above[j] = at_group[b].clone();
            // Into the child group's frame: move the reference point to the
            // child origin, then turn the axes by Eᵀ.
            let mut child: Vec<(u32, [V3; 2])> = at_group[b]
                .iter()
                .map(|&(i, [w, v])| {
                    let wr = vec3::cross(p, w, l.offset);
                    let v = vec3::add(p, v, wr);
                    match l.rotation {
                        Some(e) => {
                            let et = transpose(&e);
                            (i, [vec3::mat_vec(p, &et, w), vec3::mat_vec(p, &et, v)])
                        }
                        None => (i, [w, v]),
                    }
                })
                .collect();
            if let Some(i) = l.coordinate {
                let zero = vec3::zero(p);
                let twist = match joint.kind {
                    JointKind::Prismatic { .. } => [zero, l.axis],
                    _ => [l.axis, zero],
                };
                child.push((i, twist));
            }
            at_group[j + 1] = child;
        }
        Twists { above }
    }

    /// `entries[i][j] = Some(∂τ_i/∂x_j)` for every coordinate `i` of a joint
    /// above coordinate `j`'s joint, from `carried` (the pass's carried
    /// wrenches, with the same substitutions as the torques differentiated);
    /// `None` elsewhere.
    pub(super) fn above_diagonal(
        &self,
        p: &mut Pool,
        layout: &Layout,
        carried: &[Option<[V3; 2]>],
        var: fn(u32) -> Var,
    ) -> Vec<Vec<Option<ExprId>>> {
        let dof = layout.dof();
        let mut out = vec![vec![None; dof]; dof];
        for (j, joint) in layout.joints.iter().enumerate() {
            let (Some(cj), Some([f, n])) = (joint.coordinate, carried[j]) else { continue };
            let x = var(cj as u32);
            let df = f.map(|e| p.partial(e, x));
            let dn = n.map(|e| p.partial(e, x));
            for &(i, [w, l]) in &self.above[j] {
                let a = dot(p, w, dn);
                let b = dot(p, l, df);
                out[i as usize][cj] = Some(p.add(a, b));
            }
        }
        out
    }
}
