//! URDF import: a serial robot description → a layout (YAML text), which
//! [`Layout::load`](crate::Layout::load) then validates like any layout, so
//! `check`, `show`, `emit`, `eval`, the [`Builder`](crate::Builder) and the
//! macro read a `.urdf` file directly and `modelgen import` writes the YAML.
//!
//! ## What is read (ROS / Pinocchio semantics)
//! - `<link>`: its `<inertial>` (`origin` xyz + rpy, `mass`, `inertia`); a
//!   link without one is massless, and zero mass with zero inertia is valid.
//!   `<visual>`, `<collision>` and every other element are ignored.
//! - `<joint>`: `revolute` and `continuous` (a revolute coordinate), `prismatic`
//!   and `fixed`, with `origin` (xyz + rpy, default zero), `axis` (default
//!   `1 0 0`, normalized) and `parent` / `child`. `<limit>`, `<dynamics>`,
//!   `<safety_controller>` and `<calibration>` are not used.
//!
//! ## How it maps onto the layout
//! Every layout body frame is parallel to the ground frame at `q = 0`, so the
//! importer composes the URDF origins at the zero pose: link `L` with parent
//! joint `J` (origin `xyz_J`, `rpy_J`) has the ground orientation
//! `R_L = R_parent · Rpy(rpy_J)` (URDF's `Rz(yaw) Ry(pitch) Rx(roll)`) and the
//! position `p_L = p_parent + R_parent · xyz_J`; the root link's frame is the
//! ground frame. A moving joint becomes a module whose axis is `R_L · axis_J`
//! (the joint axis in ground axes at `q = 0`: `convention: serial` then gives
//! the URDF's `R_L(q) = R_parent(q) Rpy Rot(axis, q)`, up to the constant
//! `R_L`, for every `q`); its body starts at `p_L`.
//! Links welded by fixed joints move with their moving body: their masses are
//! combined into that body's `link_body` (total mass, centre of mass, inertia
//! about it by the parallel-axis theorem, as Pinocchio merges fixed joints),
//! and each becomes a named point at its frame's origin. Masses welded to the
//! root never move and are dropped.
//!
//! Trees too: the bodies are written in preorder from the root (children in
//! document order); a body whose parent body is not the one written just
//! before it (a second branch, e.g. the other arm of a two-arm robot) is a
//! module with `parent:` (its parent body's point) and `base:` (the joint's
//! offset from that body's origin). Fixed side branches are lumped as above.
//!
//! ## Names
//! Coordinates are the URDF joint names, points the URDF link names (the
//! root link is the layout's `origin`), the model the robot's name, all made
//! to follow the layout's name policy (non-identifier characters → `_`,
//! lower case where the policy wants it, a keyword gets a trailing `_`,
//! repeats get `_2`, `_3` in document order). Every non-zero number becomes a
//! parameter named after its joint or link: `<joint>_x/_y/_z` (the joint's
//! offset from its parent body's origin, ground axes), `<link>_x/_y/_z` (a
//! welded link's point), `<link>_mass`, `<link>_com_x…`, `<link>_ixx …
//! _iyz` (the moving link's body); exact zeros stay literal `0`, so the
//! symbolic core drops their terms.

mod names;
mod read;
mod tree;
mod write;

use crate::error::Site;
use crate::layout::Limits;

/// Why a URDF file cannot be imported. Every variant names the file, line and
/// column of the element or attribute at fault, and how to fix it.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ImportError {
    /// The file is not well-formed XML (or uses a DTD, which is not read).
    #[error("{site}: malformed XML: {message}\n  hint: fix the XML syntax at that place (URDF files are plain XML without a DTD)")]
    Xml {
        /// Where the parser stopped.
        site: Site,
        /// The XML parser's message.
        message: String,
    },
    /// The document element is not `<robot>`.
    #[error("{site}: the document element is `<{found}>`, not `<robot>`\n  hint: a URDF file has one `<robot name=\"…\">` element holding its links and joints")]
    NotRobot {
        /// Where the document element is.
        site: Site,
        /// Its name.
        found: String,
    },
    /// A required element or attribute is missing.
    #[error("{site}: missing {what}\n  hint: {hint}")]
    Missing {
        /// The element lacking it.
        site: Site,
        /// What is missing, e.g. "attribute `name`".
        what: String,
        /// How to fix it.
        hint: String,
    },
    /// A numeric attribute is not the expected number of finite numbers.
    #[error("{site}: expected {expected}, found `{found}`\n  hint: write finite decimal numbers separated by spaces, e.g. xyz=\"0 0 0.333\"")]
    Number {
        /// Where the attribute is.
        site: Site,
        /// What it takes.
        expected: String,
        /// What the file says (shortened).
        found: String,
    },
    /// A joint mimics another: its coordinate would not be independent.
    #[error("{site}: joint `{joint}` has a `<mimic>` of `{leader}`: mimic joints are not supported (the layout has one independent coordinate per moving joint)\n  hint: remove the mimicking joint and its link (e.g. a gripper's second finger), or make it `fixed`")]
    Mimic {
        /// Where the `<mimic>` element is.
        site: Site,
        /// The mimicking joint.
        joint: String,
        /// The joint it follows.
        leader: String,
    },
    /// A floating or planar joint, which has several coordinates.
    #[error("{site}: joint `{joint}` is `{kind}`: floating and planar joints are not supported (fixed-base serial chains only)\n  hint: fix the base (`type=\"fixed\"`), or model the free motion as revolute and prismatic joints in a chain")]
    MultiDof {
        /// Where the joint is.
        site: Site,
        /// The joint.
        joint: String,
        /// `floating` or `planar`.
        kind: String,
    },
    /// A joint type URDF does not define.
    #[error("{site}: joint `{joint}` has the unknown type `{found}`\n  hint: URDF joint types are revolute, continuous, prismatic, fixed (and floating, planar, which are not supported)")]
    UnknownJointType {
        /// Where the type is.
        site: Site,
        /// The joint.
        joint: String,
        /// The type as written.
        found: String,
    },
    /// Two links or two joints share a name.
    #[error("{site}: duplicate {what} name `{name}`, already used at line {first_line}\n  hint: give each {what} its own name")]
    Duplicate {
        /// Where the second one is.
        site: Site,
        /// `link` or `joint`.
        what: &'static str,
        /// The name.
        name: String,
        /// Line of the first one.
        first_line: usize,
    },
    /// A joint names a link that does not exist.
    #[error("{site}: joint `{joint}` names the {role} link `{link}`, which is not defined\n  hint: define `<link name=\"{link}\"/>` or correct the name")]
    UnknownLink {
        /// Where the reference is.
        site: Site,
        /// The joint.
        joint: String,
        /// `parent` or `child`.
        role: &'static str,
        /// The missing link.
        link: String,
    },
    /// The joints form a closed loop: a link is the child of two joints, a
    /// joint connects a link to itself, or no link is free to be the root.
    #[error("{site}: the joints form a cycle: {detail}\n  hint: URDF describes trees; remove the joint that closes the loop")]
    Cycle {
        /// Where the loop is closed.
        site: Site,
        /// What closes it.
        detail: String,
    },
    /// More than one link is no joint's child: the description is not connected.
    #[error("{site}: link `{second}` is a second root (no joint has it as child), besides `{first}`\n  hint: connect it to the robot with a joint, or remove it")]
    SeveralRoots {
        /// Where the second root link is.
        site: Site,
        /// The first root link.
        first: String,
        /// The second.
        second: String,
    },
    /// The description has no revolute, continuous or prismatic joint.
    #[error("{site}: robot `{robot}` has no moving joint, so the model would have no coordinate\n  hint: a layout needs at least one revolute, continuous or prismatic joint")]
    NoMovingJoint {
        /// Where the robot element is.
        site: Site,
        /// The robot's name.
        robot: String,
    },
    /// A joint axis of zero length.
    #[error("{site}: joint `{joint}` has a zero axis\n  hint: give a non-zero direction, e.g. <axis xyz=\"0 0 1\"/>")]
    ZeroAxis {
        /// Where the axis is.
        site: Site,
        /// The joint.
        joint: String,
    },
    /// A `<limit>` whose `lower` is above its `upper`.
    #[error("{site}: joint `{joint}` has the limits lower {lower} > upper {upper}\n  hint: swap them; for a joint without position limits write `type=\"continuous\"`")]
    LimitOrder {
        /// Where `upper` is.
        site: Site,
        /// The joint.
        joint: String,
        /// Its lower limit.
        lower: f64,
        /// Its upper limit.
        upper: f64,
    },
    /// A negative mass.
    #[error("{site}: link `{link}` has the negative mass {mass}\n  hint: masses are zero (a massless frame) or positive [kg]")]
    NegativeMass {
        /// Where the mass is.
        site: Site,
        /// The link.
        link: String,
        /// The mass.
        mass: f64,
    },
    /// An inertia that no rigid body has: not positive semi-definite, or a
    /// principal moment larger than the sum of the other two.
    #[error("{site}: link `{link}` has an inertia with principal moments {moments}, which {problem}\n  hint: check the moments and the signs of the products of inertia (URDF lists ixx ixy ixz iyy iyz izz)")]
    Inertia {
        /// Where the inertia is.
        site: Site,
        /// The link.
        link: String,
        /// Its principal moments.
        moments: String,
        /// What is wrong.
        problem: &'static str,
    },
    /// Mass data that is physical but that a layout cannot hold.
    #[error("{site}: {message}\n  hint: {hint}")]
    Unrepresentable {
        /// Where the link is.
        site: Site,
        /// What the layout cannot hold.
        message: String,
        /// What to do.
        hint: String,
    },
    /// The description has more links or joints than
    /// [`Limits::max_modules`](crate::Limits::max_modules) allows moving
    /// joints, or [`Limits::max_entries`](crate::Limits::max_entries) elements.
    #[error("{site}: {count} {what}, over the limit of {limit}\n  hint: import a smaller description, or raise `Limits::{field}` (`Builder::limits`; the macro and the CLI use the defaults)")]
    TooLarge {
        /// Where the robot element is.
        site: Site,
        /// What is counted.
        what: &'static str,
        /// How many there are.
        count: usize,
        /// The limit.
        limit: usize,
        /// The `Limits` field.
        field: &'static str,
    },
}

impl ImportError {
    /// Where in the URDF file the problem is.
    pub fn site(&self) -> &Site {
        match self {
            ImportError::Xml { site, .. }
            | ImportError::NotRobot { site, .. }
            | ImportError::Missing { site, .. }
            | ImportError::Number { site, .. }
            | ImportError::Mimic { site, .. }
            | ImportError::MultiDof { site, .. }
            | ImportError::UnknownJointType { site, .. }
            | ImportError::Duplicate { site, .. }
            | ImportError::UnknownLink { site, .. }
            | ImportError::Cycle { site, .. }
            | ImportError::SeveralRoots { site, .. }
            | ImportError::NoMovingJoint { site, .. }
            | ImportError::ZeroAxis { site, .. }
            | ImportError::LimitOrder { site, .. }
            | ImportError::NegativeMass { site, .. }
            | ImportError::Inertia { site, .. }
            | ImportError::Unrepresentable { site, .. }
            | ImportError::TooLarge { site, .. } => site,
        }
    }
}

/// Whether `path` names a URDF file (by its extension, in any case).
pub fn is_urdf(path: &std::path::Path) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
}

/// The layout YAML of the URDF document `text`; `file` names it in errors and
/// in the layout's `doc`.
pub fn to_layout_yaml(text: &str, file: &str, limits: &Limits) -> Result<String, ImportError> {
    let robot = read::read(text, file, limits)?;
    let imported = tree::build(&robot, file)?;
    Ok(write::yaml(&robot, &imported, file))
}

/// Reads the URDF file at `path` (named `shown` in errors, within `limits`)
/// and returns its layout YAML, validated: what `modelgen import` writes.
pub fn import_file(path: &std::path::Path, shown: &str, limits: &Limits) -> crate::Result<String> {
    let text = crate::layout::read_text(path, shown, limits)?;
    let yaml = to_layout_yaml(&text, shown, limits)?;
    crate::Layout::from_urdf_with(&text, shown, limits)?;
    Ok(yaml)
}
