//! The validated layout: what a YAML file describes, checked and expanded.
//!
//! ## Bodies, joints and frames
//! Body 0 is the ground. The chain's modules expand, in order, into joints;
//! joint `k` connects its parent body to a new body `k + 1`, whose origin is the
//! joint's point (the pivot of a revolute joint). Every body frame is parallel
//! to the ground frame at `q = 0`. `origin` vectors and point offsets are
//! written in the parent body's frame, in metres; axes are unit vectors in the
//! parent body's frame (equal to the ground frame at `q = 0`); angles in
//! radians, positive by the right-hand rule about the axis.
//!
//! A module instance expands into its actuated joint (named `joint`, the body
//! moved by the coordinate), then, when `fixed` names one, a fixed joint at the
//! end of the `link` vector (its body carries the `connector`). The next
//! module's joint sits at the end of the connector, unless it names a
//! `parent:` point: then the layout is a tree, and the limbs of `branches:`
//! hang from named points too (see `branch.rs`). Bodies are numbered in
//! expansion order, so a joint's parent body always comes before its child.
//!
//! ## Conventions
//! - [`Convention::Serial`] (URDF): `R_child = R_parent · Rot(axis, q)`.
//! - [`Convention::Absolute`] (the paper's eqs. 11–65): a revolute joint sets its
//!   body's orientation by its own angle about a ground-fixed axis,
//!   `R_child = Rot(axis, q)`, whatever the parent does. Fixed and prismatic
//!   joints keep the parent's orientation in both conventions; a prismatic
//!   joint slides its body along `R_parent · axis` by `q` metres.
//!
//! ## Sides
//! The geometry is written for one arm (`written_for`, default right). Building
//! the other `side` mirrors it in the plane normal to `lateral_axis`: with the
//! reflection `S`, every vector `v → S v`, a prismatic axis `a → S a` and a
//! revolute axis `a → −S a`, so that the same joint angle gives the mirror-image
//! pose (`S Rot(a, θ) S = Rot(−S a, θ)`).

mod branch;
mod checker;
pub(crate) mod diagnostics;
mod dynamics_data;
mod expand;
mod grasp;
mod joint_limits;
mod limits;
pub(crate) mod locate;
mod motor;
pub mod names;
mod ordered;
pub mod pexpr;
mod raw;
mod validate;

pub use grasp::Grasp;
pub use limits::{Limits, MAX_EXPRESSION_NESTING, MAX_EXPRESSION_OPERATORS, MAX_MAGNITUDE};
pub use pexpr::ParamExpr;
pub(crate) use validate::camel_case;
// The exercise reader (the `cli` feature) accepts a byte-order mark too.
#[cfg(feature = "cli")]
pub(crate) use validate::strip_bom;

use crate::error::Result;
use nalgebra::{Unit, Vector3};

/// How joint angles compose into body orientations (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Convention {
    /// Each angle relative to the previous link, as in URDF.
    Serial,
    /// Each revolute angle about a ground-fixed axis, as in the paper.
    Absolute,
}

/// Which arm a layout builds. Parsed from `left` / `right` ([`str::parse`]),
/// the one spelling the CLI, the macro and the layout file share.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Side {
    /// The left arm.
    Left,
    /// The right arm.
    Right,
}

impl std::str::FromStr for Side {
    type Err = crate::error::Error;

    fn from_str(s: &str) -> Result<Side> {
        match s {
            "left" => Ok(Side::Left),
            "right" => Ok(Side::Right),
            other => Err(crate::error::Error::UnknownSide { found: other.to_string() }),
        }
    }
}

/// A joint's kind, with its unit axis in the parent body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointKind {
    /// Rotation by `q` \[rad\] about `axis`.
    Revolute {
        /// Rotation axis.
        axis: Unit<Vector3<f64>>,
    },
    /// Translation by `q` \[m\] along `axis`.
    Prismatic {
        /// Slide direction.
        axis: Unit<Vector3<f64>>,
    },
    /// A rigid connection.
    Fixed,
}

/// A named parameter with one value per size preset.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Its name: a Rust identifier, the `Params` field name.
    pub name: String,
    /// What it is and where its numbers come from.
    pub doc: String,
    /// Its unit (`m`, `kg`, …), possibly empty.
    pub unit: String,
    /// One value per size preset, in preset order.
    pub values: Vec<f64>,
}

/// A size preset (e.g. child / teen / adult).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SizePreset {
    /// Its name: a Rust identifier, the `Params` constructor name.
    pub name: String,
    /// What it stands for.
    pub doc: String,
}

/// One joint of the expanded chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// The joint's point name (the paper's A, B, …).
    pub name: String,
    /// Parent body index (0 = ground); the joint creates body `index + 1`.
    pub parent: usize,
    /// Joint position relative to the parent body's origin, parent frame \[m\].
    pub origin: [ParamExpr; 3],
    /// Kind and axis.
    pub kind: JointKind,
    /// Index of its coordinate in `q`, for revolute and prismatic joints.
    pub coordinate: Option<usize>,
    /// Its friction, if any.
    pub friction: Option<Friction>,
    /// Its limits (actuated joints only), if the layout gives any.
    pub limits: Option<JointLimits>,
    /// Its motor and gearbox (actuated joints only), if the layout gives one.
    pub motor: Option<Motor>,
}

/// A joint's motor and gearbox, as in a pin-motor module: a rotor of inertia
/// `I_m` about its own axis drives the joint through a gear of ratio `k`
/// (motor turns per joint turn; rad/m for a prismatic joint's screw), so the
/// rotor turns at `k q̇`.
///
/// Seen from the joint (the usual "armature" model of Spong, and Pinocchio's
/// `armature`): the reflected inertia `k² I_m` adds to M's diagonal entry of
/// the joint's coordinate, and the motor-side friction
/// `b_m ω_m + f_m s(ω_m)` at `ω_m = k q̇` adds `k² b_m q̇ + k f_m s(k q̇)` to
/// τ_r (with `s = tanh(ω_m / smooth)`, or `sign` without a scale, `smooth`
/// in rad/s at the motor). The rotor's mass belongs in the body that carries
/// it; the gyroscopic coupling of a spinning rotor with the links' rotation
/// (terms in `k I_m`, not `k²`) is neglected, as in those models: with the
/// large ratios of geared modules it is smaller by the factor `1/k`.
#[derive(Debug, Clone, PartialEq)]
pub struct Motor {
    /// The rotor's moment of inertia about its axis `I_m` \[kg·m²\], ≥ 0.
    pub rotor_inertia: ParamExpr,
    /// The gear ratio `k`, > 0.
    pub gear_ratio: ParamExpr,
    /// Motor-side friction (motor units: N·m·s/rad, N·m, rad/s), if any.
    pub friction: Option<Friction>,
}

/// A joint's hardware limits, each optional: the position range
/// `[lower, upper]` \[rad or m\], the speed `velocity` \[rad/s or m/s\] and
/// the torque or force `effort` \[N·m or N\]. Not an exercise's
/// `range_of_motion` (the patient's), and not [`Limits`] (bounds on work).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct JointLimits {
    /// Lowest position.
    pub lower: Option<ParamExpr>,
    /// Highest position (at least `lower`).
    pub upper: Option<ParamExpr>,
    /// Largest speed (positive).
    pub velocity: Option<ParamExpr>,
    /// Largest effort (positive).
    pub effort: Option<ParamExpr>,
}

/// Joint friction (the paper's τ_r): `viscous · q̇ + coulomb · s(q̇)` with
/// `s = tanh(q̇ / smooth)`, or `sign(q̇)` without a smoothing scale.
#[derive(Debug, Clone, PartialEq)]
pub struct Friction {
    /// Viscous coefficient \[N·m·s/rad or N·s/m\].
    pub viscous: ParamExpr,
    /// Coulomb magnitude \[N·m or N\].
    pub coulomb: ParamExpr,
    /// Velocity scale of the smooth law, if any.
    pub smooth: Option<ParamExpr>,
}

/// Mass properties fixed on one body: the link of a module, its connector, or
/// an extra body such as a patient's arm segment.
#[derive(Debug, Clone, PartialEq)]
pub struct Inertia {
    /// A name for reports (`A.link`, `B.connector`, `upper_arm`).
    pub name: String,
    /// The body it is fixed on.
    pub body: usize,
    /// Mass \[kg\].
    pub mass: ParamExpr,
    /// Centre of mass from the body origin, body frame \[m\].
    pub com: [ParamExpr; 3],
    /// Inertia about the centre of mass, body frame, `[xx, yy, zz, xy, xz, yz]` \[kg·m²\].
    pub inertia: [ParamExpr; 6],
    /// Where it comes from: a module (the robot) or the `bodies:` list (the patient).
    pub source: InertiaSource,
}

/// What an [`Inertia`] stands for, so that identified values can replace the
/// robot's share or the patient's share of a body alone
/// ([`Layout::with_identified`](crate::Layout::with_identified)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InertiaSource {
    /// A module's `link_body` or `connector_body`: part of the robot.
    Module,
    /// An entry of the layout's `bodies:` list (e.g. a patient's arm segment).
    Body,
    /// A whole moving body's rigid group (robot and bodies together), put in
    /// place by an identified file with `only: all`.
    Identified,
}

/// Skin friction at a point (the paper's τ_s): the force
/// `viscous · v + coulomb · v / sqrt(|v|² + smooth²)` opposes the point's velocity `v`.
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    /// The point's index.
    pub point: usize,
    /// Viscous coefficient \[N·s/m\].
    pub viscous: ParamExpr,
    /// Coulomb magnitude \[N\].
    pub coulomb: ParamExpr,
    /// Velocity scale \[m/s\].
    pub smooth: ParamExpr,
}

/// A joint coordinate, in `q` order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Coordinate {
    /// Its name (e.g. `theta1`).
    pub name: String,
    /// The joint it drives.
    pub joint: usize,
}

/// A named point fixed on a body.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// Its name.
    pub name: String,
    /// The body it moves with.
    pub body: usize,
    /// Offset from the body origin, body frame \[m\].
    pub offset: [ParamExpr; 3],
}

/// A validated, expanded layout. Build with [`Layout::from_file`] or [`Layout::from_yaml`].
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Model name (a Rust identifier).
    pub name: String,
    /// What it models.
    pub doc: String,
    /// The file it came from, as named by the caller.
    pub file: String,
    /// Composition convention.
    pub convention: Convention,
    /// The arm this layout builds.
    pub side: Side,
    /// Index (0, 1, 2 for x, y, z) of the mirror-plane normal.
    pub lateral_axis: usize,
    /// Gravity acceleration in the ground frame \[m/s²\].
    pub gravity: [ParamExpr; 3],
    /// Size presets.
    pub sizes: Vec<SizePreset>,
    /// Index of the default preset.
    pub default_size: usize,
    /// Parameters, in file order.
    pub parameters: Vec<Parameter>,
    /// Joints from the ground outwards.
    pub joints: Vec<Joint>,
    /// Coordinates in `q` order.
    pub coordinates: Vec<Coordinate>,
    /// Named points, in definition order: origin, then each module's joint and
    /// fixed points, then the end point, then extra points.
    pub points: Vec<Point>,
    /// Index of the end point: the `end_effector` key's point, else the `end` key's, else the last chain point.
    pub end_point: usize,
    /// Mass properties, in definition order.
    pub inertias: Vec<Inertia>,
    /// Skin-friction contacts.
    pub contacts: Vec<Contact>,
    /// Points where external forces act, in input order.
    pub interaction_points: Vec<usize>,
    /// The size preset whose values were folded into every expression, if any
    /// (see [`Layout::with_folded_parameters`]).
    pub folded: Option<usize>,
    /// The object held between two jaws, if the layout has a `grasp:` key
    /// (the paper's eqs. 7–8).
    pub grasp: Option<Grasp>,
    /// Named masks of the combined dynamics (the `hybrid:` key), each emitted
    /// as an unrolled `hybrid_dynamics_<name>`.
    pub hybrid_masks: Vec<HybridMask>,
}

/// A named mask of the combined dynamics: per coordinate, whether its torque
/// is given (a torque joint) rather than its acceleration (a motion joint).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HybridMask {
    /// Its name, a snake-case identifier: `hybrid_dynamics_<name>`.
    pub name: String,
    /// What it stands for.
    pub doc: String,
    /// Per coordinate, in `q` order: `true` for a torque joint.
    pub torque: Vec<bool>,
}

impl Layout {
    /// Reads and validates a layout file with the default [`Limits`]. `file`
    /// is also the name used in errors.
    pub fn from_file(file: impl AsRef<std::path::Path>) -> Result<Layout> {
        Self::from_file_with(file, &Limits::default())
    }

    /// [`Layout::from_file`] with `limits`.
    pub fn from_file_with(file: impl AsRef<std::path::Path>, limits: &Limits) -> Result<Layout> {
        let path = file.as_ref();
        Self::load(path, &path.display().to_string(), limits)
    }

    /// Reads and validates the layout file at `path`, naming it `shown` in
    /// errors (e.g. the path as the user wrote it, before resolving it against
    /// a manifest directory). Reads at most `limits.max_file_bytes` bytes.
    ///
    /// A file whose name ends in `.urdf` (any case) is a URDF robot
    /// description: it is imported ([`crate::urdf_import`]) and the layout it
    /// gives is validated as any other.
    pub fn load(path: &std::path::Path, shown: &str, limits: &Limits) -> Result<Layout> {
        let text = read_text(path, shown, limits)?;
        if crate::urdf_import::is_urdf(path) {
            return Self::from_urdf_with(&text, shown, limits);
        }
        Self::from_yaml_with(&text, shown, limits)
    }

    /// Imports and validates the URDF document `text` within `limits`;
    /// `file` names it in errors and is the layout's [`Layout::file`].
    pub fn from_urdf_with(text: &str, file: &str, limits: &Limits) -> Result<Layout> {
        let yaml = crate::urdf_import::to_layout_yaml(text, file, limits)?;
        // The importer writes only what validation accepts; should it not,
        // the message names the imported layout (what `modelgen import` prints).
        let mut layout = Self::from_yaml_with(&yaml, &format!("{file} (as imported by `modelgen import`)"), limits)?;
        layout.file = file.to_string();
        Ok(layout)
    }

    /// Validates layout YAML `text` with the default [`Limits`]; `file` names it in errors.
    pub fn from_yaml(text: &str, file: &str) -> Result<Layout> {
        Self::from_yaml_with(text, file, &Limits::default())
    }

    /// Validates layout YAML `text` within `limits`; `file` names it in errors.
    pub fn from_yaml_with(text: &str, file: &str, limits: &Limits) -> Result<Layout> {
        validate::validate(text, file, limits)
    }

    /// The built-in default: the paper's upper-limb robot (absolute convention).
    pub fn default_layout() -> Layout {
        Self::from_yaml(DEFAULT_LAYOUT, "upper_limb.yaml").expect("the built-in layout is valid")
    }

    /// Degrees of freedom (number of coordinates).
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    /// Number of bodies, ground included.
    pub fn bodies(&self) -> usize {
        self.joints.len() + 1
    }

    /// Index of the named point.
    pub fn point(&self, name: &str) -> Option<usize> {
        self.points.iter().position(|p| p.name == name)
    }

    /// Index of the named size preset.
    pub fn size(&self, name: &str) -> Option<usize> {
        self.sizes.iter().position(|s| s.name == name)
    }

    /// Parameter values of preset `size`.
    pub fn parameter_values(&self, size: usize) -> Vec<f64> {
        self.parameters.iter().map(|p| p.values[size]).collect()
    }

    /// The same layout with the values of size preset `size` folded into every
    /// expression as constants: the emitted code then computes nothing that
    /// depends on the parameters alone (fewer operations, one size only). The
    /// `Params` struct is still emitted but no function reads it.
    pub fn with_folded_parameters(&self, size: usize) -> Layout {
        let values = self.parameter_values(size);
        let fold = |e: &mut ParamExpr| *e = ParamExpr::Number(e.eval(&values));
        let mut out = self.clone();
        out.folded = Some(size);
        for j in &mut out.joints {
            j.origin.iter_mut().for_each(fold);
            if let Some(l) = &j.limits {
                j.limits = Some(l.map(|e| ParamExpr::Number(e.eval(&values))));
            }
            let fold_friction = |f: &mut Friction| {
                fold(&mut f.viscous);
                fold(&mut f.coulomb);
                f.smooth.iter_mut().for_each(fold);
            };
            j.friction.iter_mut().for_each(fold_friction);
            if let Some(m) = &mut j.motor {
                fold(&mut m.rotor_inertia);
                fold(&mut m.gear_ratio);
                m.friction.iter_mut().for_each(fold_friction);
            }
        }
        for p in &mut out.points {
            p.offset.iter_mut().for_each(fold);
        }
        out.gravity.iter_mut().for_each(fold);
        for b in &mut out.inertias {
            fold(&mut b.mass);
            b.com.iter_mut().for_each(fold);
            b.inertia.iter_mut().for_each(fold);
        }
        for c in &mut out.contacts {
            fold(&mut c.viscous);
            fold(&mut c.coulomb);
            fold(&mut c.smooth);
        }
        if let Some(g) = &mut out.grasp {
            fold(&mut g.mass);
            fold(&mut g.stiffness);
            g.mu.iter_mut().for_each(fold);
        }
        out
    }

    /// The same layout with the grasped object (its `grasp:` key) added to
    /// the grasp point's body as a point mass at that point — the arm holding
    /// the object, the paper's eq. (7), whose mass matrix and torques then
    /// include the object's. Unchanged without a grasp.
    pub fn with_grasped_object(&self) -> Layout {
        let mut out = self.clone();
        if let Some(g) = &self.grasp {
            let point = &self.points[g.point];
            let zero = ParamExpr::Number(0.0);
            out.inertias.push(Inertia {
                name: "grasped_object".into(),
                body: point.body,
                mass: g.mass.clone(),
                com: point.offset.clone(),
                inertia: std::array::from_fn(|_| zero.clone()),
                source: InertiaSource::Body,
            });
        }
        out
    }

    /// The same layout built for `side`: mirrored when it differs (see module docs).
    pub fn with_side(&self, side: Side) -> Layout {
        if side == self.side {
            return self.clone();
        }
        let mut out = self.clone();
        out.side = side;
        let l = self.lateral_axis;
        out.joints.iter_mut().for_each(|j| mirror_joint(j, l));
        out.points.iter_mut().for_each(|p| mirror_vector(&mut p.offset, l));
        out.inertias.iter_mut().for_each(|b| mirror_inertia(b, l));
        mirror_vector(&mut out.gravity, l);
        if let Some(g) = &mut out.grasp {
            // The jaw normal is a direction on the body, mirrored like an offset.
            let mut a = g.axis.into_inner();
            a[l] = -a[l];
            g.axis = Unit::new_unchecked(a);
        }
        out
    }
}

/// `v → S v`: the reflection in the plane normal to axis `l`.
fn mirror_vector(v: &mut [ParamExpr; 3], l: usize) {
    v[l] = v[l].clone().negated();
}

/// A joint mirrored in the plane normal to axis `l`: its origin `o → S o`, a
/// prismatic axis `a → S a`, a revolute axis `a → −S a` (see the module docs).
fn mirror_joint(j: &mut Joint, l: usize) {
    mirror_vector(&mut j.origin, l);
    j.kind = match j.kind {
        JointKind::Revolute { axis } => {
            let mut a = -axis.into_inner();
            a[l] = -a[l];
            JointKind::Revolute { axis: Unit::new_unchecked(a) }
        }
        JointKind::Prismatic { axis } => {
            let mut a = axis.into_inner();
            a[l] = -a[l];
            JointKind::Prismatic { axis: Unit::new_unchecked(a) }
        }
        JointKind::Fixed => JointKind::Fixed,
    };
}

/// Mass properties mirrored in the plane normal to axis `l`: `c → S c`, `I → S I S`.
fn mirror_inertia(b: &mut Inertia, l: usize) {
    mirror_vector(&mut b.com, l);
    // I → S I S: a product of inertia with one lateral index changes sign.
    for (k, (i, j)) in [(3, (0, 1)), (4, (0, 2)), (5, (1, 2))] {
        if (i == l) != (j == l) {
            b.inertia[k] = b.inertia[k].clone().negated();
        }
    }
}

/// Reads the file at `path` (named `shown` in errors) as UTF-8 text of at most
/// `limits.max_file_bytes` bytes, never reading more than one byte past that.
pub(crate) fn read_text(path: &std::path::Path, shown: &str, limits: &Limits) -> Result<String> {
    use std::io::Read;
    let read_error = |source| crate::Error::Read { file: shown.to_string(), source };
    let file = std::fs::File::open(path).map_err(read_error)?;
    let limit = u64::try_from(limits.max_file_bytes).unwrap_or(u64::MAX);
    let too_large = |bytes| crate::Error::FileTooLarge { file: shown.to_string(), bytes, limit: limits.max_file_bytes };
    if let Ok(meta) = file.metadata() {
        if meta.is_file() && meta.len() > limit {
            return Err(too_large(meta.len()));
        }
    }
    let mut bytes = Vec::new();
    file.take(limit.saturating_add(1)).read_to_end(&mut bytes).map_err(read_error)?;
    if bytes.len() as u64 > limit {
        return Err(too_large(bytes.len() as u64));
    }
    String::from_utf8(bytes).map_err(|e| diagnostics::not_utf8(shown, e))
}

/// The paper's upper-limb robot, shipped inside the crate.
pub const DEFAULT_LAYOUT: &str = include_str!("../../../generated/layouts/upper_limb.yaml");

/// The layout's own names for expression atoms (parameters and coordinates).
pub struct LayoutNames<'a>(pub &'a Layout);

impl crate::expr::Names for LayoutNames<'_> {
    fn parameter(&self, i: u32) -> String {
        self.0.parameters[i as usize].name.clone()
    }
    fn coordinate(&self, i: u32) -> String {
        self.0.coordinates[i as usize].name.clone()
    }
    /// The external atoms of the dynamics: gravity `g_x…`, then for each
    /// interaction point `P` the force `F_P_x…`, then the disturbance `lambda_i`.
    fn external(&self, i: u32) -> String {
        let n = self.0.interaction_points.len();
        let axis = |k: u32| ["x", "y", "z"][k as usize % 3];
        match i {
            0..=2 => format!("g_{}", axis(i)),
            _ if ((i - 3) as usize) < 3 * n => {
                let point = &self.0.points[self.0.interaction_points[(i - 3) as usize / 3]].name;
                format!("F_{point}_{}", axis(i - 3))
            }
            _ => format!("lambda_{}", i as usize - 3 - 3 * n + 1),
        }
    }
}
