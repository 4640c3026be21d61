//! The URDF reader: XML (roxmltree, which keeps every node's byte range, so
//! each error gets its line and column) → plain data, with every number, joint
//! type and inertial checked where it is written. Structure (root, cycles,
//! branches) is [`super::tree`]'s job.

use super::ImportError;
use crate::error::Site;
use crate::layout::Limits;
use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use roxmltree::{Document, Node};

/// A line and column in the URDF file (from 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Pos {
    pub(super) line: usize,
    pub(super) column: usize,
}

/// A pose `xyz` \[m\] + `rpy` \[rad\] of a child frame in its parent frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Pose {
    pub(super) xyz: Vector3<f64>,
    pub(super) rpy: Vector3<f64>,
}

impl Pose {
    fn identity() -> Pose {
        Pose { xyz: Vector3::zeros(), rpy: Vector3::zeros() }
    }
}

/// A link's `<inertial>`: mass \[kg\], the centre-of-mass frame in the link
/// frame, and the inertia about the centre of mass in that frame \[kg·m²\].
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Inertial {
    pub(super) origin: Pose,
    pub(super) mass: f64,
    pub(super) inertia: Matrix3<f64>,
}

/// One `<link>`.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Link {
    pub(super) name: String,
    pub(super) pos: Pos,
    pub(super) inertial: Option<Inertial>,
}

/// The joint types the importer accepts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Kind {
    /// `revolute` or `continuous`.
    Revolute,
    /// `prismatic`.
    Prismatic,
    /// `fixed`.
    Fixed,
}

/// One `<joint>`.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Joint {
    pub(super) name: String,
    pub(super) pos: Pos,
    pub(super) kind: Kind,
    pub(super) parent: String,
    pub(super) parent_pos: Pos,
    pub(super) child: String,
    pub(super) child_pos: Pos,
    pub(super) origin: Pose,
    /// Unit axis in the joint (child) frame.
    pub(super) axis: Vector3<f64>,
    /// Its `<limit>` as used: position range (not for `continuous`, nor
    /// `0 0`, a common stand-in for none), positive speed and effort.
    pub(super) limit: Limit,
    /// `(rotor inertia, gear ratio)` of the motor a `<transmission>` gives it
    /// (see [`read_transmission`]).
    pub(super) motor: Option<(f64, f64)>,
}

/// The parts of a `<limit>` the importer keeps (see [`Joint::limit`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct Limit {
    pub(super) range: Option<(f64, f64)>,
    pub(super) velocity: Option<f64>,
    pub(super) effort: Option<f64>,
}

/// A URDF robot as read: links and joints in document order.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Robot {
    pub(super) name: String,
    pub(super) pos: Pos,
    pub(super) links: Vec<Link>,
    pub(super) joints: Vec<Joint>,
}

/// Places in one document, for the errors.
struct Ctx<'a, 'i> {
    doc: &'a Document<'i>,
    file: &'a str,
}

impl Ctx<'_, '_> {
    fn pos_at(&self, byte: usize) -> Pos {
        let p = self.doc.text_pos_at(byte);
        Pos { line: p.row as usize, column: p.col as usize }
    }

    fn pos(&self, node: Node<'_, '_>) -> Pos {
        self.pos_at(node.range().start)
    }

    fn site(&self, pos: Pos, path: &str) -> Site {
        Site { file: self.file.to_string(), line: pos.line, column: pos.column, path: path.to_string() }
    }

    fn attr_pos(&self, node: Node<'_, '_>, name: &str) -> Pos {
        match node.attribute_node(name) {
            Some(a) => self.pos_at(a.range().start),
            None => self.pos(node),
        }
    }

    /// A required attribute.
    fn required<'n>(&self, node: Node<'n, '_>, name: &str, path: &str, hint: &str) -> Result<&'n str, ImportError> {
        node.attribute(name).ok_or_else(|| ImportError::Missing {
            site: self.site(self.pos(node), path),
            what: format!("attribute `{name}` of `<{}>`", node.tag_name().name()),
            hint: hint.to_string(),
        })
    }

    /// `count` finite numbers from the attribute `name` (or `default` when it is absent).
    fn numbers(
        &self,
        node: Node<'_, '_>,
        name: &str,
        count: usize,
        default: Option<f64>,
        path: &str,
    ) -> Result<Vec<f64>, ImportError> {
        let Some(text) = node.attribute(name) else {
            return match default {
                Some(d) => Ok(vec![d; count]),
                None => Err(ImportError::Missing {
                    site: self.site(self.pos(node), path),
                    what: format!("attribute `{name}` of `<{}>`", node.tag_name().name()),
                    hint: format!("write {name}=\"…\" with {count} number(s)"),
                }),
            };
        };
        let values: Vec<Option<f64>> =
            text.split_ascii_whitespace().map(|w| w.parse::<f64>().ok().filter(|x| x.is_finite())).collect();
        if values.len() == count && values.iter().all(Option::is_some) {
            return Ok(values.into_iter().map(|v| v.unwrap_or_default()).collect());
        }
        let found: String = text.chars().take(60).collect();
        let found = if text.chars().count() > 60 { format!("{found}…") } else { found };
        Err(ImportError::Number {
            site: self.site(self.attr_pos(node, name), &format!("{path}/@{name}")),
            expected: if count == 1 { "one finite number".into() } else { format!("{count} finite numbers") },
            found,
        })
    }

    /// The pose of an optional `<origin>` child.
    fn origin(&self, parent: Node<'_, '_>, path: &str) -> Result<Pose, ImportError> {
        match child(parent, "origin") {
            None => Ok(Pose::identity()),
            Some(o) => {
                let path = format!("{path}/origin");
                let xyz = self.numbers(o, "xyz", 3, Some(0.0), &path)?;
                let rpy = self.numbers(o, "rpy", 3, Some(0.0), &path)?;
                Ok(Pose { xyz: Vector3::from_column_slice(&xyz), rpy: Vector3::from_column_slice(&rpy) })
            }
        }
    }
}

/// The first child element named `name`.
fn child<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Node<'a, 'i>> {
    node.children().find(|c| c.is_element() && c.tag_name().name() == name)
}

/// An XPath-like key path for an element with a name, e.g. `/robot/joint[@name="j1"]`.
fn named_path(kind: &str, name: &str) -> String {
    let shown: String = name.chars().take(80).flat_map(char::escape_default).collect();
    format!("/robot/{kind}[@name=\"{shown}\"]")
}

/// Reads and checks the URDF document `text` (named `file` in errors).
pub(super) fn read(text: &str, file: &str, limits: &Limits) -> Result<Robot, ImportError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let options = roxmltree::ParsingOptions { allow_dtd: false, ..Default::default() };
    let doc = Document::parse_with_options(text, options).map_err(|e| {
        let p = e.pos();
        ImportError::Xml {
            site: Site { file: file.to_string(), line: p.row as usize, column: p.col as usize, path: String::new() },
            message: e.to_string(),
        }
    })?;
    let ctx = Ctx { doc: &doc, file };
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(ImportError::NotRobot {
            site: ctx.site(ctx.pos(root), "/"),
            found: root.tag_name().name().chars().take(80).collect(),
        });
    }
    let name = ctx.required(root, "name", "/robot", "name the robot: <robot name=\"my_arm\">")?.to_string();
    let elements = root.children().filter(|c| c.is_element()).count();
    if elements > limits.max_entries.saturating_mul(2) {
        return Err(ImportError::TooLarge {
            site: ctx.site(ctx.pos(root), "/robot"),
            what: "elements in <robot>",
            count: elements,
            limit: limits.max_entries.saturating_mul(2),
            field: "max_entries",
        });
    }
    let mut links: Vec<Link> = Vec::new();
    let mut joints: Vec<Joint> = Vec::new();
    let mut transmissions = Vec::new();
    for node in root.children().filter(|c| c.is_element()) {
        match node.tag_name().name() {
            "link" => {
                let link = read_link(&ctx, node)?;
                if let Some(first) = links.iter().find(|l| l.name == link.name) {
                    return Err(ImportError::Duplicate {
                        site: ctx.site(link.pos, &named_path("link", &link.name)),
                        what: "link",
                        name: link.name,
                        first_line: first.pos.line,
                    });
                }
                links.push(link);
            }
            "joint" => {
                let joint = read_joint(&ctx, node)?;
                if let Some(first) = joints.iter().find(|j| j.name == joint.name) {
                    return Err(ImportError::Duplicate {
                        site: ctx.site(joint.pos, &named_path("joint", &joint.name)),
                        what: "joint",
                        name: joint.name,
                        first_line: first.pos.line,
                    });
                }
                joints.push(joint);
            }
            "transmission" => transmissions.extend(read_transmission(&ctx, node)?),
            // Materials, gazebo tags, …: not part of the dynamics.
            _ => {}
        }
    }
    // Transmissions may come before their joints: attached once all are read.
    for (joint, pos, rotor_inertia, gear_ratio) in transmissions {
        match joints.iter_mut().find(|j| j.name == joint) {
            Some(j) if j.kind != Kind::Fixed => j.motor = Some((rotor_inertia, gear_ratio)),
            _ => {
                return Err(ImportError::Missing {
                    site: ctx.site(pos, "/robot/transmission/joint"),
                    what: format!("a revolute or prismatic joint `{joint}` for the transmission's motor"),
                    hint: "name one of the robot's moving joints in the transmission's <joint name=\"…\">".into(),
                })
            }
        }
    }
    Ok(Robot { name, pos: ctx.pos(root), links, joints })
}

fn read_link(ctx: &Ctx<'_, '_>, node: Node<'_, '_>) -> Result<Link, ImportError> {
    let name = ctx.required(node, "name", "/robot/link", "every link has a name: <link name=\"…\">")?.to_string();
    let path = named_path("link", &name);
    let pos = ctx.pos(node);
    let inertial = match child(node, "inertial") {
        None => None,
        Some(i) => {
            let ipath = format!("{path}/inertial");
            let origin = ctx.origin(i, &ipath)?;
            let mass = match child(i, "mass") {
                Some(m) => {
                    let mass = ctx.numbers(m, "value", 1, None, &format!("{ipath}/mass"))?[0];
                    if mass < 0.0 {
                        return Err(ImportError::NegativeMass {
                            site: ctx.site(ctx.attr_pos(m, "value"), &format!("{ipath}/mass/@value")),
                            link: name,
                            mass,
                        });
                    }
                    mass
                }
                None => 0.0,
            };
            let inertia = match child(i, "inertia") {
                Some(t) => {
                    let tpath = format!("{ipath}/inertia");
                    let mut v = [0.0; 6];
                    for (k, key) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"].iter().enumerate() {
                        v[k] = ctx.numbers(t, key, 1, Some(0.0), &tpath)?[0];
                    }
                    let m = Matrix3::new(v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5]);
                    check_inertia(&m).map_err(|(moments, problem)| ImportError::Inertia {
                        site: ctx.site(ctx.pos(t), &tpath),
                        link: name.clone(),
                        moments,
                        problem,
                    })?;
                    m
                }
                None => Matrix3::zeros(),
            };
            Some(Inertial { origin, mass, inertia })
        }
    };
    Ok(Link { name, pos, inertial })
}

/// Whether `m` is an inertia some rigid body has: positive semi-definite and
/// each principal moment at most the sum of the other two (with a relative
/// tolerance of 1e-9 for rounded decimals). On failure: the moments and what is wrong.
pub(super) fn check_inertia(m: &Matrix3<f64>) -> Result<(), (String, &'static str)> {
    let mut e: Vec<f64> = SymmetricEigen::new(*m).eigenvalues.iter().copied().collect();
    e.sort_by(f64::total_cmp);
    let tol = 1e-9 * e.iter().map(|x| x.abs()).sum::<f64>();
    let moments = format!("{:.6e}, {:.6e}, {:.6e}", e[0], e[1], e[2]);
    if e[0] < -tol {
        Err((moments, "is not positive semi-definite"))
    } else if e[2] > e[0] + e[1] + tol {
        Err((moments, "violates the triangle inequality (the largest is more than the sum of the other two)"))
    } else {
        Ok(())
    }
}

fn read_joint(ctx: &Ctx<'_, '_>, node: Node<'_, '_>) -> Result<Joint, ImportError> {
    let name = ctx.required(node, "name", "/robot/joint", "every joint has a name: <joint name=\"…\" type=\"…\">")?;
    let name = name.to_string();
    let path = named_path("joint", &name);
    let pos = ctx.pos(node);
    let ty = ctx.required(node, "type", &path, "give the joint type: revolute, continuous, prismatic or fixed")?;
    let kind = match ty {
        "revolute" | "continuous" => Kind::Revolute,
        "prismatic" => Kind::Prismatic,
        "fixed" => Kind::Fixed,
        "floating" | "planar" => {
            return Err(ImportError::MultiDof {
                site: ctx.site(ctx.attr_pos(node, "type"), &format!("{path}/@type")),
                joint: name,
                kind: ty.to_string(),
            })
        }
        other => {
            return Err(ImportError::UnknownJointType {
                site: ctx.site(ctx.attr_pos(node, "type"), &format!("{path}/@type")),
                joint: name,
                found: other.chars().take(60).collect(),
            })
        }
    };
    if let Some(m) = child(node, "mimic") {
        return Err(ImportError::Mimic {
            site: ctx.site(ctx.pos(m), &format!("{path}/mimic")),
            joint: name,
            leader: m.attribute("joint").unwrap_or("?").chars().take(80).collect(),
        });
    }
    let link_of = |role: &str| -> Result<(String, Pos), ImportError> {
        let Some(n) = child(node, role) else {
            return Err(ImportError::Missing {
                site: ctx.site(pos, &path),
                what: format!("element `<{role}>` of joint `{name}`"),
                hint: format!("name the {role} link: <{role} link=\"…\"/>"),
            });
        };
        let link = ctx.required(n, "link", &format!("{path}/{role}"), &format!("<{role} link=\"…\"/>"))?;
        Ok((link.to_string(), ctx.pos(n)))
    };
    let (parent, parent_pos) = link_of("parent")?;
    let (child_name, child_pos) = link_of("child")?;
    let origin = ctx.origin(node, &path)?;
    let axis = match (kind, child(node, "axis")) {
        (Kind::Fixed, _) => Vector3::x(),
        (_, None) => Vector3::x(),
        (_, Some(a)) => {
            let v = Vector3::from_column_slice(&ctx.numbers(a, "xyz", 3, None, &format!("{path}/axis"))?);
            let norm = v.norm();
            if !(norm > 1e-12 && norm.is_finite()) {
                return Err(ImportError::ZeroAxis {
                    site: ctx.site(ctx.attr_pos(a, "xyz"), &format!("{path}/axis/@xyz")),
                    joint: name,
                });
            }
            v / norm
        }
    };
    let mut limit = Limit::default();
    if let (false, Some(l)) = (kind == Kind::Fixed, child(node, "limit")) {
        let lpath = format!("{path}/limit");
        let get = |key: &str| -> Result<Option<f64>, ImportError> {
            Ok(match l.attribute(key) {
                Some(_) => Some(ctx.numbers(l, key, 1, None, &lpath)?[0]),
                None => None,
            })
        };
        let (lower, upper) = (get("lower")?.unwrap_or(0.0), get("upper")?.unwrap_or(0.0));
        if ty != "continuous" && (lower, upper) != (0.0, 0.0) {
            if lower > upper {
                return Err(ImportError::LimitOrder {
                    site: ctx.site(ctx.attr_pos(l, "upper"), &format!("{lpath}/@upper")),
                    joint: name,
                    lower,
                    upper,
                });
            }
            limit.range = Some((lower, upper));
        }
        limit.velocity = get("velocity")?.filter(|v| *v > 0.0);
        limit.effort = get("effort")?.filter(|v| *v > 0.0);
    }
    Ok(Joint { name, pos, kind, parent, parent_pos, child: child_name, child_pos, origin, axis, limit, motor: None })
}

/// A `<transmission>`'s motor: its joint's name and position, and `(rotor
/// inertia, gear ratio)` when its `<actuator>` gives Drake's
/// `<drake:rotor_inertia value>` (the gear ratio from `<drake:gear_ratio
/// value>`, else ROS's `<mechanicalReduction>`, else 1). A ROS transmission
/// without a rotor inertia adds nothing to the dynamics: `None`.
#[allow(clippy::type_complexity)]
fn read_transmission(ctx: &Ctx<'_, '_>, node: Node<'_, '_>) -> Result<Option<(String, Pos, f64, f64)>, ImportError> {
    let name = node.attribute("name").unwrap_or("");
    let path = named_path("transmission", name);
    let (Some(joint), Some(actuator)) = (child(node, "joint"), child(node, "actuator")) else { return Ok(None) };
    let Some(rotor) = child(actuator, "rotor_inertia") else { return Ok(None) };
    let apath = format!("{path}/actuator");
    let joint_name = ctx.required(joint, "name", &format!("{path}/joint"), "<joint name=\"…\"/>")?;
    let rotor_inertia = ctx.numbers(rotor, "value", 1, None, &format!("{apath}/rotor_inertia"))?[0];
    let gear_ratio = match (child(actuator, "gear_ratio"), child(actuator, "mechanicalReduction")) {
        (Some(g), _) => ctx.numbers(g, "value", 1, None, &format!("{apath}/gear_ratio"))?[0],
        (None, Some(m)) => {
            let text = m.text().unwrap_or("").trim();
            text.parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| ImportError::Number {
                site: ctx.site(ctx.pos(m), &format!("{apath}/mechanicalReduction")),
                expected: "one finite number".into(),
                found: text.chars().take(60).collect(),
            })?
        }
        (None, None) => 1.0,
    };
    if rotor_inertia < 0.0 || gear_ratio <= 0.0 {
        return Err(ImportError::Number {
            site: ctx.site(ctx.pos(actuator), &apath),
            expected: "a rotor inertia ≥ 0 and a gear ratio > 0".into(),
            found: format!("rotor inertia {rotor_inertia}, gear ratio {gear_ratio}"),
        });
    }
    Ok(Some((joint_name.to_string(), ctx.pos(joint), rotor_inertia, gear_ratio)))
}

/// The site of `pos` in `file` with key path `path`.
pub(super) fn site(file: &str, pos: Pos, path: &str) -> Site {
    Site { file: file.to_string(), line: pos.line, column: pos.column, path: path.to_string() }
}

/// The key path of the link or joint named `name`.
pub(super) fn path_of(kind: &str, name: &str) -> String {
    named_path(kind, name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inertia_check_accepts_rods_and_points_and_refuses_the_unphysical() {
        assert!(check_inertia(&Matrix3::zeros()).is_ok());
        assert!(check_inertia(&Matrix3::from_diagonal(&Vector3::new(0.0, 1.0, 1.0))).is_ok());
        assert!(check_inertia(&Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 3.0))).is_err());
        assert!(check_inertia(&Matrix3::from_diagonal(&Vector3::new(-1.0, 1.0, 1.0))).is_err());
    }
}
