//! [`Identified::from_layout`]: a layout's own values at one size, as an
//! identified file would give them (the prior of an identification, and the
//! file that changes nothing when applied).
//!
//! A group's parts `i` (mass `m_i`, centre of mass `c_i` from the moving
//! body's origin — the welded body's origin plus the part's `com` — and
//! inertia `I_i` about `c_i`) lump into `m = Σ m_i`, `c = Σ m_i c_i / m` (0
//! when `m = 0`) and, by the parallel-axis theorem with `d_i = c_i − c`,
//! `I = Σ I_i + m_i (|d_i|² E − d_i d_iᵀ)`, all in the moving body's frame
//! (welded frames are parallel to it).

use super::apply::{groups, replaced};
use super::{Identified, IdentifiedBody, IdentifiedFriction, IdentifiedMotor, IdentifiedSkin, Only};
use crate::layout::Layout;
use nalgebra::{Matrix3, Vector3};

impl Identified {
    /// The values of `layout` at size preset index `size` that `only` covers
    /// ([`Only::Robot`]: the modules' share of each moving body and the
    /// friction; [`Only::Patient`]: the `bodies:` share; [`Only::All`]:
    /// everything). Applying it with [`Layout::with_identified`] gives the
    /// same dynamics at that size, to rounding.
    ///
    /// # Panics
    /// When `size` is not a preset index of `layout`.
    pub fn from_layout(layout: &Layout, size: usize, only: Only) -> Identified {
        assert!(size < layout.sizes.len(), "size preset index {size} out of range");
        let values = layout.parameter_values(size);
        let root = groups(layout);
        // Origin of each body in its group root's frame.
        let mut origin = vec![Vector3::zeros(); layout.bodies()];
        for (j, joint) in layout.joints.iter().enumerate() {
            if root[j + 1] != j + 1 {
                let o = Vector3::from_fn(|i, _| joint.origin[i].eval(&values));
                origin[j + 1] = origin[joint.parent] + o;
            }
        }
        let mut bodies = Vec::new();
        for b in (1..layout.bodies()).filter(|&b| root[b] == b) {
            let parts: Vec<(f64, Vector3<f64>, Matrix3<f64>)> = layout
                .inertias
                .iter()
                .filter(|i| root[i.body] == b && replaced(only, i.source))
                .map(|i| {
                    let v: Vec<f64> = i.inertia.iter().map(|e| e.eval(&values)).collect();
                    let tensor = Matrix3::new(v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2]);
                    let com = origin[i.body] + Vector3::from_fn(|k, _| i.com[k].eval(&values));
                    (i.mass.eval(&values), com, tensor)
                })
                .collect();
            let mass: f64 = parts.iter().map(|p| p.0).sum();
            let com = if mass == 0.0 {
                Vector3::zeros()
            } else {
                parts.iter().map(|p| p.0 * p.1).sum::<Vector3<f64>>() / mass
            };
            let tensor: Matrix3<f64> = parts
                .iter()
                .map(|(m, c, t)| {
                    let d = c - com;
                    t + *m * (Matrix3::identity() * d.dot(&d) - d * d.transpose())
                })
                .sum();
            bodies.push(IdentifiedBody {
                joint: layout.joints[b - 1].name.clone(),
                mass,
                com: [com.x, com.y, com.z],
                inertia: [
                    tensor[(0, 0)],
                    tensor[(1, 1)],
                    tensor[(2, 2)],
                    tensor[(0, 1)],
                    tensor[(0, 2)],
                    tensor[(1, 2)],
                ],
            });
        }
        let friction = only != Only::Patient;
        let joint_friction = match friction {
            false => Vec::new(),
            true => layout
                .joints
                .iter()
                .filter_map(|j| {
                    j.friction.as_ref().map(|f| IdentifiedFriction {
                        joint: j.name.clone(),
                        viscous: f.viscous.eval(&values),
                        coulomb: f.coulomb.eval(&values),
                    })
                })
                .collect(),
        };
        let skin_friction = match friction {
            false => Vec::new(),
            true => layout
                .contacts
                .iter()
                .map(|c| IdentifiedSkin {
                    point: layout.points[c.point].name.clone(),
                    viscous: c.viscous.eval(&values),
                    coulomb: c.coulomb.eval(&values),
                })
                .collect(),
        };
        let motors = match friction {
            false => Vec::new(),
            true => layout
                .joints
                .iter()
                .filter_map(|j| {
                    let m = j.motor.as_ref()?;
                    let f = |e: Option<&crate::layout::ParamExpr>| e.map_or(0.0, |e| e.eval(&values));
                    Some(IdentifiedMotor {
                        joint: j.name.clone(),
                        rotor_inertia: m.rotor_inertia.eval(&values),
                        viscous: f(m.friction.as_ref().map(|f| &f.viscous)),
                        coulomb: f(m.friction.as_ref().map(|f| &f.coulomb)),
                    })
                })
                .collect(),
        };
        Identified {
            layout: layout.name.clone(),
            side: layout.side,
            size: layout.sizes[size].name.clone(),
            only,
            bodies,
            joint_friction,
            skin_friction,
            motors,
        }
    }
}
