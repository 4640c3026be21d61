//! A URDF robot read straight from its file with `urdf-rs` (not modelgen's
//! reader, which uses roxmltree) and computed in the URDF's own link frames,
//! sharing nothing with modelgen's zero-pose layout geometry:
//!
//! * Kinematics by 4 × 4 homogeneous transforms from the root,
//!   `T_child = T_parent · T(xyz, Rpy(rpy)) · T_joint(q)` with
//!   `Rpy(r, p, y) = Rz(y) Ry(p) Rx(r)`, `T_joint` a rotation `Rot(a, q)`
//!   (revolute, continuous), a translation `a q` (prismatic) or the identity
//!   (fixed), `a` the joint's unit axis in its own frame.
//! * Dynamics by spatial RNEA ([`super::spatial`], Featherstone Table 5.1)
//!   over every link, fixed ones included (they pass their force on), each
//!   link's spatial inertia built in its own frame from `<inertial>` (origin
//!   xyz + rpy, the inertia rotated by `R_c I R_cᵀ`).
//!
//! The root link's frame is the ground frame; gravity `[0, 0, −9.81]`.

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Matrix6, Rotation3, Unit, Vector3, Vector6};

use super::spatial::{crf, crm, mc_inertia, plux};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Revolute,
    Prismatic,
    Fixed,
}

/// The joint into one non-root link.
#[derive(Clone, Debug)]
struct TreeJoint {
    /// Parent link (index into `UrdfTree::links`, earlier than the child).
    parent: usize,
    /// Origin rotation and translation in the parent link frame.
    rotation: Matrix3<f64>,
    translation: Vector3<f64>,
    /// Unit axis in the joint frame.
    axis: Vector3<f64>,
    kind: Kind,
    /// Index into `q` for moving joints.
    coordinate: Option<usize>,
}

/// A URDF tree in parent-before-child order.
#[derive(Clone, Debug)]
pub struct UrdfTree {
    /// Link names, parents before children (the root first).
    pub links: Vec<String>,
    /// The joint into each link (`None` for the root).
    joints: Vec<Option<TreeJoint>>,
    /// Spatial inertia of each link about its frame origin, link coordinates.
    inertias: Vec<Matrix6<f64>>,
    /// Gravity in the root frame \[m/s²\].
    pub gravity: Vector3<f64>,
    /// Number of coordinates.
    pub dof: usize,
}

/// `Rz(y) Ry(p) Rx(r)`.
pub fn rpy_matrix(rpy: [f64; 3]) -> Matrix3<f64> {
    Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]).into_inner()
}

impl UrdfTree {
    /// Reads URDF `text` with urdf-rs; `coordinates` names the moving joints
    /// in `q` order (every revolute, continuous and prismatic joint once).
    pub fn from_urdf(text: &str, coordinates: &[&str]) -> UrdfTree {
        let robot = urdf_rs::read_from_string(text).expect("urdf-rs reads the file");
        let child_of: HashMap<&str, usize> =
            robot.joints.iter().enumerate().map(|(j, joint)| (joint.child.link.as_str(), j)).collect();
        let root = robot.links.iter().find(|l| !child_of.contains_key(l.name.as_str())).expect("a root link");
        let mut links = vec![root.name.clone()];
        let mut joints = vec![None];
        let mut index: HashMap<String, usize> = HashMap::from([(root.name.clone(), 0)]);
        // Breadth-first from the root: parents before children.
        let mut k = 0;
        while k < links.len() {
            let parent = links[k].clone();
            for joint in robot.joints.iter().filter(|j| j.parent.link == parent) {
                let kind = match joint.joint_type {
                    urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => Kind::Revolute,
                    urdf_rs::JointType::Prismatic => Kind::Prismatic,
                    urdf_rs::JointType::Fixed => Kind::Fixed,
                    ref other => panic!("joint {}: {other:?} is not in the reference", joint.name),
                };
                let coordinate = match kind {
                    Kind::Fixed => None,
                    _ => Some(
                        coordinates
                            .iter()
                            .position(|c| *c == joint.name)
                            .unwrap_or_else(|| panic!("no coordinate for joint {}", joint.name)),
                    ),
                };
                let axis = Vector3::from(joint.axis.xyz.0);
                joints.push(Some(TreeJoint {
                    parent: k,
                    rotation: rpy_matrix(joint.origin.rpy.0),
                    translation: Vector3::from(joint.origin.xyz.0),
                    axis: axis / axis.norm(),
                    kind,
                    coordinate,
                }));
                index.insert(joint.child.link.clone(), links.len());
                links.push(joint.child.link.clone());
            }
            k += 1;
        }
        assert_eq!(links.len(), robot.links.len(), "every link is reachable from the root");
        let mut inertias = vec![Matrix6::zeros(); links.len()];
        for link in &robot.links {
            let i = &link.inertial;
            let t = &i.inertia;
            let r = rpy_matrix(i.origin.rpy.0);
            let about_com = Matrix3::new(t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz);
            inertias[index[&link.name]] =
                mc_inertia(i.mass.value, &Vector3::from(i.origin.xyz.0), &(r * about_com * r.transpose()));
        }
        UrdfTree { links, joints, inertias, gravity: Vector3::new(0.0, 0.0, -9.81), dof: coordinates.len() }
    }

    /// The joint's own rotation and translation at `q` (after the origin).
    fn motion(j: &TreeJoint, q: &DVector<f64>) -> (Matrix3<f64>, Vector3<f64>) {
        let x = j.coordinate.map_or(0.0, |c| q[c]);
        match j.kind {
            Kind::Revolute => {
                (Rotation3::from_axis_angle(&Unit::new_normalize(j.axis), x).into_inner(), Vector3::zeros())
            }
            Kind::Prismatic => (Matrix3::identity(), j.axis * x),
            Kind::Fixed => (Matrix3::identity(), Vector3::zeros()),
        }
    }

    /// Each link's homogeneous transform to the root frame at `q`.
    pub fn transforms(&self, q: &DVector<f64>) -> Vec<Matrix4<f64>> {
        let h = |r: &Matrix3<f64>, p: &Vector3<f64>| {
            let mut t = Matrix4::identity();
            t.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
            t.fixed_view_mut::<3, 1>(0, 3).copy_from(p);
            t
        };
        let mut out: Vec<Matrix4<f64>> = Vec::with_capacity(self.links.len());
        for joint in &self.joints {
            out.push(match joint {
                None => Matrix4::identity(),
                Some(j) => {
                    let (r, p) = Self::motion(j, q);
                    out[j.parent] * h(&j.rotation, &j.translation) * h(&r, &p)
                }
            });
        }
        out
    }

    /// The origin of link `name` in the root frame at `q`.
    pub fn link_position(&self, name: &str, q: &DVector<f64>) -> Vector3<f64> {
        let k = self.links.iter().position(|l| l == name).unwrap_or_else(|| panic!("no link {name}"));
        self.transforms(q)[k].fixed_view::<3, 1>(0, 3).into_owned()
    }

    /// `τ = M q̈ + C q̇ + g` by spatial RNEA in link coordinates; `gravity`
    /// false leaves `g` out.
    pub fn rnea(&self, q: &DVector<f64>, qd: &DVector<f64>, qdd: &DVector<f64>, gravity: bool) -> DVector<f64> {
        let n = self.links.len();
        let g = if gravity { self.gravity } else { Vector3::zeros() };
        let mut v = vec![Vector6::zeros(); n];
        let mut a = vec![Vector6::zeros(); n];
        let mut f = vec![Vector6::zeros(); n];
        let mut xs = vec![Matrix6::identity(); n];
        let mut s = vec![None; n];
        a[0] = Vector6::new(0.0, 0.0, 0.0, -g.x, -g.y, -g.z);
        for (i, joint) in self.joints.iter().enumerate() {
            let Some(j) = joint else { continue };
            let (r, p) = Self::motion(j, q);
            // Child frame: rotation R_o R_j, origin t_o + R_o p_j in the parent frame.
            let e = (j.rotation * r).transpose();
            let x = plux(&e, &(j.translation + j.rotation * p));
            let si = match j.kind {
                Kind::Revolute => Some(Vector6::new(j.axis.x, j.axis.y, j.axis.z, 0.0, 0.0, 0.0)),
                Kind::Prismatic => Some(Vector6::new(0.0, 0.0, 0.0, j.axis.x, j.axis.y, j.axis.z)),
                Kind::Fixed => None,
            };
            let (xd, xdd) = j.coordinate.map_or((0.0, 0.0), |c| (qd[c], qdd[c]));
            let sv = si.unwrap_or_else(Vector6::zeros);
            v[i] = x * v[j.parent] + sv * xd;
            a[i] = x * a[j.parent] + sv * xdd + crm(&v[i]) * sv * xd;
            f[i] = self.inertias[i] * a[i] + crf(&v[i]) * self.inertias[i] * v[i];
            xs[i] = x;
            s[i] = si;
        }
        let mut tau = DVector::zeros(self.dof);
        for i in (1..n).rev() {
            let j = self.joints[i].as_ref().expect("not the root");
            if let (Some(si), Some(c)) = (s[i], j.coordinate) {
                tau[c] = si.dot(&f[i]);
            }
            let back = xs[i].transpose() * f[i];
            f[j.parent] += back;
        }
        tau
    }

    /// The mass matrix, column by column from RNEA without gravity or velocity.
    pub fn mass_matrix(&self, q: &DVector<f64>) -> DMatrix<f64> {
        let zero = DVector::zeros(self.dof);
        let mut m = DMatrix::zeros(self.dof, self.dof);
        for c in 0..self.dof {
            let mut e = DVector::zeros(self.dof);
            e[c] = 1.0;
            m.set_column(c, &self.rnea(q, &zero, &e, false));
        }
        m
    }

    /// `C(q, q̇) q̇`.
    pub fn coriolis(&self, q: &DVector<f64>, qd: &DVector<f64>) -> DVector<f64> {
        self.rnea(q, qd, &DVector::zeros(self.dof), false)
    }

    /// `g(q)`.
    pub fn gravity_torque(&self, q: &DVector<f64>) -> DVector<f64> {
        let zero = DVector::zeros(self.dof);
        self.rnea(q, &zero, &zero, true)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_is_rz_ry_rx() {
        let (r, p, y) = (0.3, -0.7, 1.1);
        let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), r);
        let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), p);
        let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), y);
        let want = (rz * ry * rx).into_inner();
        assert!((rpy_matrix([r, p, y]) - want).amax() < 1e-15);
    }
}
