//! The URDF tree → the layout's modules at the zero pose (a chain, or a tree
//! whose branches the layout writes with `parent:`).
//!
//! Each link `L` gets its zero-pose ground orientation and position by
//! composing the joint origins from the root, `R_L = R_P · Rpy(rpy_J)` and
//! `p_L = p_P + R_P · xyz_J` (URDF's `Rpy(r, p, y) = Rz(y) · Ry(p) · Rx(r)`),
//! and the moving body it is welded to: its own if its parent joint moves, its
//! parent's if that joint is fixed, the ground (body 0) for the root. Every
//! layout vector is then a difference of these positions in ground axes: a
//! moving joint's offset from its parent body's origin, a welded link's point
//! offset from its body's origin, a centre of mass from its body's origin.
//! Masses on one body are combined (mass-weighted centre of mass, inertias
//! about it by the parallel-axis theorem `I + m (|d|² E − d dᵀ)`).

use super::read::{self, Kind, Pos, Robot};
use super::ImportError;
use nalgebra::{Matrix3, SymmetricEigen, Vector3};

/// One moving joint and the body it creates, in preorder from the root
/// (children in document order), so that every parent body comes first.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Body {
    /// The moving joint (index into `Robot::joints`).
    pub(super) joint: usize,
    /// The body it hangs from: 0 for the ground, else `1 + ` index into `Imported::bodies`.
    pub(super) parent: usize,
    /// Its child link (index into `Robot::links`), where the body's origin is.
    pub(super) link: usize,
    /// The joint's position from its parent body's origin, ground axes \[m\].
    pub(super) offset: Vector3<f64>,
    /// The joint axis in ground axes at `q = 0` (unit).
    pub(super) axis: Vector3<f64>,
    /// The combined mass data of every link welded to the body, if any.
    pub(super) mass: Option<Lumped>,
}

/// Mass properties combined over the links welded to one body.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Lumped {
    /// Total mass \[kg\], positive.
    pub(super) mass: f64,
    /// Centre of mass from the body origin, ground axes \[m\].
    pub(super) com: Vector3<f64>,
    /// Inertia about the centre of mass, ground axes \[kg·m²\]: zero (a point
    /// mass) or positive definite.
    pub(super) inertia: Matrix3<f64>,
    /// The links whose masses it combines, in document order.
    pub(super) links: Vec<usize>,
}

/// A link that is no body's origin: a named point.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Welded {
    /// The link (index into `Robot::links`).
    pub(super) link: usize,
    /// Its body: 0 for the ground, else `1 + ` index into `Imported::bodies`.
    pub(super) body: usize,
    /// Its frame's origin from the body origin, ground axes \[m\].
    pub(super) offset: Vector3<f64>,
}

/// The bodies the layout writer prints.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Imported {
    /// The root link (the ground).
    pub(super) root: usize,
    /// The moving bodies from the ground outwards.
    pub(super) bodies: Vec<Body>,
    /// The other links, in document order.
    pub(super) welded: Vec<Welded>,
    /// Links whose masses are welded to the ground and so dropped.
    pub(super) grounded_masses: Vec<usize>,
}

/// URDF's fixed-axis roll-pitch-yaw rotation `Rz(y) Ry(p) Rx(r)`, with
/// entries below 1e-15 in magnitude (`cos(π/2)` in floating point) set to 0
/// so that quarter turns give exact axes.
pub(super) fn rpy(v: &Vector3<f64>) -> Matrix3<f64> {
    let (sr, cr) = v.x.sin_cos();
    let (sp, cp) = v.y.sin_cos();
    let (sy, cy) = v.z.sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cr, -sr, 0.0, sr, cr);
    let ry = Matrix3::new(cp, 0.0, sp, 0.0, 1.0, 0.0, -sp, 0.0, cp);
    let rz = Matrix3::new(cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0);
    (rz * ry * rx).map(|x| if x.abs() < 1e-15 { 0.0 } else { x })
}

/// `v` with components below 1e-15 of its largest set to 0 (rounding left by
/// composed rotations), and no negative zeros.
pub(super) fn clean(v: Vector3<f64>) -> Vector3<f64> {
    let big = v.amax();
    v.map(|x| if x.abs() <= 1e-15 * big { 0.0 } else { x })
}

fn clean_matrix(m: Matrix3<f64>) -> Matrix3<f64> {
    let big = m.amax();
    let m = m.map(|x| if x.abs() <= 1e-15 * big { 0.0 } else { x });
    (m + m.transpose()) / 2.0
}

/// Builds the chain of `robot` (named `file` in errors).
pub(super) fn build(robot: &Robot, file: &str) -> Result<Imported, ImportError> {
    let n = robot.links.len();
    let index: std::collections::BTreeMap<&str, usize> =
        robot.links.iter().enumerate().map(|(i, l)| (l.name.as_str(), i)).collect();
    let joint_site = |j: usize, pos: Pos| read::site(file, pos, &read::path_of("joint", &robot.joints[j].name));
    // Parent and child link of every joint; the joint that has each link as child.
    let mut ends = Vec::with_capacity(robot.joints.len());
    let mut parent_joint: Vec<Option<usize>> = vec![None; n];
    for (j, joint) in robot.joints.iter().enumerate() {
        let find = |name: &str, role: &'static str, pos: Pos| {
            index.get(name).copied().ok_or_else(|| ImportError::UnknownLink {
                site: joint_site(j, pos),
                joint: joint.name.clone(),
                role,
                link: name.chars().take(80).collect(),
            })
        };
        let parent = find(&joint.parent, "parent", joint.parent_pos)?;
        let child = find(&joint.child, "child", joint.child_pos)?;
        if parent == child {
            return Err(ImportError::Cycle {
                site: joint_site(j, joint.child_pos),
                detail: format!("joint `{}` connects link `{}` to itself", joint.name, joint.child),
            });
        }
        if let Some(first) = parent_joint[child] {
            return Err(ImportError::Cycle {
                site: joint_site(j, joint.child_pos),
                detail: format!(
                    "link `{}` is the child of joint `{}` (line {}) and of joint `{}`",
                    joint.child, robot.joints[first].name, robot.joints[first].pos.line, joint.name
                ),
            });
        }
        parent_joint[child] = Some(j);
        ends.push((parent, child));
    }
    let robot_site = read::site(file, robot.pos, "/robot");
    let mut roots = (0..n).filter(|&l| parent_joint[l].is_none());
    let root = match roots.next() {
        Some(r) => r,
        None if robot.joints.is_empty() => {
            return Err(ImportError::NoMovingJoint { site: robot_site, robot: robot.name.clone() })
        }
        None => {
            return Err(ImportError::Cycle {
                site: joint_site(0, robot.joints[0].pos),
                detail: "every link is the child of a joint, so none can be the root".into(),
            })
        }
    };
    if let Some(second) = roots.next() {
        let l = &robot.links[second];
        return Err(ImportError::SeveralRoots {
            site: read::site(file, l.pos, &read::path_of("link", &l.name)),
            first: robot.links[root].name.clone(),
            second: l.name.clone(),
        });
    }
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (j, &(parent, _)) in ends.iter().enumerate() {
        children[parent].push(j);
    }
    // Zero-pose orientation and preorder from the root (children in document
    // order); positions come below, relative to each link's body origin.
    let mut pose: Vec<Option<Matrix3<f64>>> = vec![None; n];
    pose[root] = Some(Matrix3::identity());
    let mut order = Vec::with_capacity(n);
    let mut stack = vec![root];
    while let Some(l) = stack.pop() {
        order.push(l);
        let r = pose[l].expect("set before the push");
        for &j in children[l].iter().rev() {
            let c = ends[j].1;
            pose[c] = Some(r * rpy(&robot.joints[j].origin.rpy));
            stack.push(c);
        }
    }
    if let Some(l) = (0..n).find(|&l| pose[l].is_none()) {
        let j = parent_joint[l].expect("only the root has no parent joint");
        return Err(ImportError::Cycle {
            site: joint_site(j, robot.joints[j].child_pos),
            detail: format!(
                "link `{}` is not reachable from the root `{}`",
                robot.links[l].name, robot.links[root].name
            ),
        });
    }
    let pose: Vec<Matrix3<f64>> = pose.into_iter().map(|p| p.expect("checked")).collect();
    // Which links have a moving joint at or below them.
    let mut moving_below = vec![false; n];
    for &l in order.iter().rev() {
        moving_below[l] = children[l].iter().any(|&j| robot.joints[j].kind != Kind::Fixed || moving_below[ends[j].1]);
    }
    if !moving_below[root] {
        return Err(ImportError::NoMovingJoint { site: robot_site, robot: robot.name.clone() });
    }
    // Bodies in preorder (each after its parent body); each link's position
    // from its body's origin, `rel_L = rel_P + R_P · xyz_J`
    // (0 for a body's own link), so that a plain chain keeps its decimals.
    let mut body_of = vec![0usize; n];
    let mut rel = vec![Vector3::zeros(); n];
    let mut bodies = Vec::new();
    for &l in &order {
        if let Some(j) = parent_joint[l] {
            let (parent, _) = ends[j];
            let joint = &robot.joints[j];
            let offset = rel[parent] + pose[parent] * joint.origin.xyz;
            if joint.kind == Kind::Fixed {
                body_of[l] = body_of[parent];
                rel[l] = offset;
            } else {
                bodies.push(Body {
                    joint: j,
                    parent: body_of[parent],
                    link: l,
                    offset: clean(offset),
                    axis: clean(pose[l] * joint.axis).normalize(),
                    mass: None,
                });
                body_of[l] = bodies.len();
            }
        }
    }
    let mut welded = Vec::new();
    let mut grounded_masses = Vec::new();
    // Per body: (link, mass, centre of mass from the body origin, inertia about it), ground axes.
    type Part = (usize, f64, Vector3<f64>, Matrix3<f64>);
    let mut parts: Vec<Vec<Part>> = vec![Vec::new(); bodies.len() + 1];
    for (l, link) in robot.links.iter().enumerate() {
        let (b, r) = (body_of[l], pose[l]);
        let is_origin = l == root || (b > 0 && bodies[b - 1].link == l);
        if !is_origin {
            welded.push(Welded { link: l, body: b, offset: clean(rel[l]) });
        }
        let Some(inertial) = &link.inertial else { continue };
        if inertial.mass == 0.0 && inertial.inertia == Matrix3::zeros() {
            continue; // a massless frame
        }
        if b == 0 {
            grounded_masses.push(l);
            continue;
        }
        if inertial.mass == 0.0 {
            return Err(ImportError::Unrepresentable {
                site: read::site(file, link.pos, &format!("{}/inertial", read::path_of("link", &link.name))),
                message: format!("link `{}` has zero mass but a non-zero inertia", link.name),
                hint: "a layout body has a positive mass; give the mass, or zero the inertia for a massless frame"
                    .into(),
            });
        }
        let rc = r * rpy(&inertial.origin.rpy);
        let com = rel[l] + r * inertial.origin.xyz;
        parts[b].push((l, inertial.mass, com, rc * inertial.inertia * rc.transpose()));
    }
    for (b, items) in parts.iter().enumerate().skip(1) {
        if items.is_empty() {
            continue;
        }
        let mass: f64 = items.iter().map(|i| i.1).sum();
        let com = items.iter().map(|i| i.2 * i.1).sum::<Vector3<f64>>() / mass;
        let mut inertia = Matrix3::zeros();
        for (_, m, c, i) in items {
            let d = c - com;
            inertia += i + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *m;
        }
        let inertia = clean_matrix(inertia);
        if inertia != Matrix3::zeros() && SymmetricEigen::new(inertia).eigenvalues.min() <= 0.0 {
            let link = &robot.links[bodies[b - 1].link];
            return Err(ImportError::Unrepresentable {
                site: read::site(file, link.pos, &read::path_of("link", &link.name)),
                message: format!(
                    "the body of link `{}` (with the links welded to it) has a singular inertia: a layout body's inertia is positive definite or zero (a point mass)",
                    link.name
                ),
                hint: "give the thin or flat part a small thickness (a tiny positive principal moment), or zero its inertia".into(),
            });
        }
        bodies[b - 1].mass =
            Some(Lumped { mass, com: clean(com), inertia, links: items.iter().map(|i| i.0).collect() });
    }
    Ok(Imported { root, bodies, welded, grounded_masses })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_is_fixed_axis_roll_pitch_yaw() {
        use std::f64::consts::FRAC_PI_2;
        // Roll a quarter turn: y → z.
        assert_eq!(rpy(&Vector3::new(FRAC_PI_2, 0.0, 0.0)) * Vector3::y(), Vector3::z());
        // Yaw after pitch: x → (pitch) −z … then yaw leaves z alone.
        let r = rpy(&Vector3::new(0.0, FRAC_PI_2, FRAC_PI_2));
        assert_eq!(r * Vector3::x(), -Vector3::z());
        assert_eq!(r * Vector3::z(), Vector3::y());
    }
}
