//! The YAML file format, as deserialized by serde before any validation.
//!
//! Every struct rejects unknown keys. See `docs/layout.md` for the format with
//! a complete commented example; the doc comments here say what each key means.

use super::ordered::OrderedMap;
use serde::Deserialize;

/// A number, or an arithmetic expression over parameter names (`"l6 + l7"`);
/// checked during validation, where the error can name its place.
pub(crate) type Scalar = serde_yaml::Value;

/// An axis: `x`, `-y`, `+z`, or a vector `[ax, ay, az]`; checked during validation.
pub(crate) type RawAxis = serde_yaml::Value;

/// A parameter: a number (every size), or `{doc, unit, value, <size>: number…}`.
pub(crate) type RawParameter = serde_yaml::Value;

/// A joint kind as spelled in YAML.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RawKind {
    /// A rotation about the axis.
    Revolute,
    /// A translation along the axis.
    Prismatic,
    /// A rigid connection, no coordinate.
    Fixed,
}

/// Declares a struct with its own keys followed by the keys a module
/// instance shares with its module type: the type's value is the default, an
/// instance's overrides it (`expand::inherited`). One list for both, so the two
/// cannot drift apart. Not `#[serde(flatten)]`, which serde cannot combine
/// with `deny_unknown_fields` and which hides the struct names the
/// diagnostics translate.
macro_rules! with_module_keys {
    ($(#[$meta:meta])* struct $name:ident { $($(#[$fmeta:meta])* $field:ident: $ty:ty,)* }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub(crate) struct $name {
            $($(#[$fmeta])* pub(crate) $field: $ty,)*
            /// Joint axis, in the module's parent frame.
            #[serde(default)]
            pub(crate) axis: Option<RawAxis>,
            /// Link vector: joint point → fixed point.
            #[serde(default)]
            pub(crate) link: Option<Vec<Scalar>>,
            /// Connector vector: fixed point → next module's joint.
            #[serde(default)]
            pub(crate) connector: Option<Vec<Scalar>>,
            /// Inertia of the body moved by the joint (the link).
            #[serde(default)]
            pub(crate) link_body: Option<RawBody>,
            /// Inertia of the fixed joint's body (the connector).
            #[serde(default)]
            pub(crate) connector_body: Option<RawBody>,
            /// Joint friction.
            #[serde(default)]
            pub(crate) friction: Option<RawFriction>,
            /// Motor and gearbox of the actuated joint.
            #[serde(default)]
            pub(crate) motor: Option<RawMotor>,
        }
    };
}

with_module_keys! {
    /// A reusable module type: the defaults its instances start from.
    struct RawModuleType {
        /// What the module is (documentation only).
        #[serde(default)]
        #[allow(dead_code)]
        doc: String,
        /// Kind of its actuated joint.
        kind: RawKind,
    }
}

/// A joint's motor and gearbox: rotor inertia, gear ratio, motor-side friction.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMotor {
    /// The rotor's moment of inertia about its own axis \[kg·m²\].
    pub(crate) rotor_inertia: Scalar,
    /// Motor turns per joint turn (rad/m for a prismatic joint's screw), positive.
    pub(crate) gear_ratio: Scalar,
    /// Motor-side friction, in motor units (N·m·s/rad, N·m, rad/s).
    #[serde(default)]
    pub(crate) friction: Option<RawFriction>,
}

/// Mass properties of a rigid body, in its body frame.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawBody {
    /// Mass \[kg\].
    pub(crate) mass: Scalar,
    /// Centre of mass from the body origin (or from `on`), body frame \[m\].
    #[serde(default)]
    pub(crate) com: Option<Vec<Scalar>>,
    /// Inertia about the centre of mass [kg·m²]: `[ixx, iyy, izz]` or
    /// `[ixx, iyy, izz, ixy, ixz, iyz]`.
    #[serde(default)]
    pub(crate) inertia: Option<Vec<Scalar>>,
}

/// Joint friction, the paper's τ_r: `viscous · q̇ + coulomb · s(q̇)`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawFriction {
    /// Viscous coefficient \[N·m·s/rad or N·s/m\].
    #[serde(default)]
    pub(crate) viscous: Option<Scalar>,
    /// Coulomb friction magnitude \[N·m or N\].
    #[serde(default)]
    pub(crate) coulomb: Option<Scalar>,
    /// Velocity scale of the smooth law `s = tanh(q̇ / smooth)`; without it `s = sign(q̇)`.
    #[serde(default)]
    pub(crate) smooth: Option<Scalar>,
}

/// An extra rigid body (e.g. a patient's arm segment) fixed on the body of point `on`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawExtraBody {
    /// Its name.
    pub(crate) name: String,
    /// What it is and where its numbers come from.
    #[serde(default)]
    #[allow(dead_code)]
    pub(crate) doc: String,
    /// The point whose body carries it; `com` is measured from this point.
    pub(crate) on: String,
    /// Mass \[kg\].
    pub(crate) mass: Scalar,
    /// Centre of mass from `on`, body frame \[m\].
    #[serde(default)]
    pub(crate) com: Option<Vec<Scalar>>,
    /// Inertia about the centre of mass, as in [`RawBody`].
    #[serde(default)]
    pub(crate) inertia: Option<Vec<Scalar>>,
}

/// Skin friction at a named point (the paper's τ_s): a force opposing the
/// point's velocity `v`, `viscous · v + coulomb · v / sqrt(|v|² + smooth²)`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawContact {
    /// The named point.
    pub(crate) point: String,
    /// Viscous coefficient \[N·s/m\].
    #[serde(default)]
    pub(crate) viscous: Option<Scalar>,
    /// Coulomb force magnitude \[N\].
    #[serde(default)]
    pub(crate) coulomb: Option<Scalar>,
    /// Velocity scale \[m/s\] (default 0.001).
    #[serde(default)]
    pub(crate) smooth: Option<Scalar>,
}

with_module_keys! {
    /// One module instance in the chain.
    struct RawModule {
        /// The module type's name.
        module: String,
        /// Name of the joint point (the paper's A, C, E, …).
        joint: String,
        /// Name of the joint coordinate (e.g. `theta1`); defaults to `q<k>`.
        #[serde(default)]
        coordinate: Option<String>,
        /// Name of the fixed joint at the end of the link (the paper's B, D, …).
        #[serde(default)]
        fixed: Option<String>,
        /// Joint limits (position range, speed, effort), each optional.
        #[serde(default)]
        limits: Option<RawJointLimits>,
        /// The point this module's joint sits at (a branch): by default the end
        /// of the previous module's connector.
        #[serde(default)]
        parent: Option<String>,
        /// With `parent:`, from that point to this module's joint, in its body's
        /// frame (default zero) \[m\].
        #[serde(default)]
        base: Option<Vec<Scalar>>,
    }
}

/// A joint's limits: `[lower, upper]` \[rad or m\], `velocity` \[rad/s or
/// m/s\], `effort` \[N·m or N\]; each optional.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawJointLimits {
    /// Lowest position.
    #[serde(default)]
    pub(crate) lower: Option<Scalar>,
    /// Highest position.
    #[serde(default)]
    pub(crate) upper: Option<Scalar>,
    /// Largest speed, positive.
    #[serde(default)]
    pub(crate) velocity: Option<Scalar>,
    /// Largest torque or force, positive.
    #[serde(default)]
    pub(crate) effort: Option<Scalar>,
}

/// An extra named point fixed on the body that starts at point `on`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPoint {
    /// The point's name.
    pub(crate) name: String,
    /// A joint, fixed or origin point: the new point moves with that point's body.
    pub(crate) on: String,
    /// Offset from `on`, in that body's frame.
    pub(crate) offset: Vec<Scalar>,
}

/// A size preset: its name is the key, its value a description.
pub(crate) type RawSizes = OrderedMap<String>;

/// Declares a struct with its own keys followed by the keys of a module
/// list — the layout's main chain and each limb of a tree have the same:
/// `chain`, `end`, `points`, `bodies` (see `with_module_keys` for why a macro).
macro_rules! with_limb_keys {
    ($(#[$meta:meta])* struct $name:ident { $($(#[$fmeta:meta])* $field:ident: $ty:ty,)* }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub(crate) struct $name {
            $($(#[$fmeta])* pub(crate) $field: $ty,)*
            /// The module instances, from the root outwards.
            pub(crate) chain: Vec<RawModule>,
            /// Name of the point at the end of the last connector (the paper's T).
            #[serde(default)]
            pub(crate) end: Option<String>,
            /// Extra named points on its bodies.
            #[serde(default)]
            pub(crate) points: Vec<RawPoint>,
            /// Extra rigid bodies on its bodies (the patient's arm segments, a handle, …).
            #[serde(default)]
            pub(crate) bodies: Vec<RawExtraBody>,
        }
    };
}

with_limb_keys! {
    /// The whole layout file.
    struct RawLayout {
        /// Rust-identifier name of the model.
        name: String,
        /// What the layout models.
        #[serde(default)]
        doc: String,
        /// `serial` (default) or `absolute`.
        #[serde(default)]
        convention: Option<String>,
        /// Which arm to build: `right` (default) or `left`.
        #[serde(default)]
        side: Option<String>,
        /// Which arm the geometry below is written for (default `right`).
        #[serde(default)]
        written_for: Option<String>,
        /// Normal of the sagittal mirror plane: `x`, `y` or `z` (default `y`).
        #[serde(default)]
        lateral_axis: Option<String>,
        /// Gravity acceleration in the ground frame \[m/s²\] (default `[0, 0, -9.81]`).
        #[serde(default)]
        gravity: Option<Vec<Scalar>>,
        /// Size presets, in order, name → description.
        #[serde(default)]
        sizes: Option<RawSizes>,
        /// The preset used when none is named.
        #[serde(default)]
        default_size: Option<String>,
        /// Named parameters.
        #[serde(default)]
        parameters: OrderedMap<RawParameter>,
        /// Name of the ground-fixed origin point (default `O`).
        #[serde(default)]
        origin: Option<String>,
        /// Offset from the origin to the first module's joint, ground frame.
        #[serde(default)]
        base: Option<Vec<Scalar>>,
        /// Module types by name.
        module_types: OrderedMap<RawModuleType>,
        /// Points with skin friction.
        #[serde(default)]
        contacts: Vec<RawContact>,
        /// Points where external forces Γ act, in input order.
        #[serde(default)]
        interaction_points: Vec<String>,
        /// An object held between two jaws (the paper's SCARA grasp, eqs. 7–8).
        #[serde(default)]
        grasp: Option<RawGrasp>,
        /// Named fixed masks of the combined dynamics, each emitted unrolled.
        #[serde(default)]
        hybrid: Vec<RawHybridMask>,
        /// Module lists written once, instanced by `branches` (see `limb.rs`).
        #[serde(default)]
        limbs: OrderedMap<RawLimb>,
        /// Instances of `limbs`, each hung from a point, mirrored for its side.
        #[serde(default)]
        branches: Vec<RawBranch>,
        /// The point of `end_jacobian` (default: `end`, else the chain's last point).
        #[serde(default)]
        end_effector: Option<String>,
    }
}

with_limb_keys! {
    /// A module list written once for the layout's `written_for` side, with its
    /// own end point, extra points and bodies; every name in it is local.
    struct RawLimb {
        /// What the limb is (documentation only).
        #[serde(default)]
        #[allow(dead_code)]
        doc: String,
    }
}

/// One instance of a limb: where it hangs, which side it is built for and
/// how its names are told apart from the other instances'.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawBranch {
    /// The limb's name (a key of `limbs`).
    pub(crate) limb: String,
    /// The point the limb's first joint hangs from.
    pub(crate) parent: String,
    /// From `parent` to the first joint, in the parent body's frame, written
    /// for `written_for` (mirrored with the limb) \[m\].
    #[serde(default)]
    pub(crate) base: Option<Vec<Scalar>>,
    /// `left` or `right` (default: `written_for`): the other side mirrors it.
    #[serde(default)]
    pub(crate) side: Option<String>,
    /// Appended to every name of the limb (points, coordinates, bodies).
    pub(crate) suffix: String,
}

/// A named mask of the combined dynamics: the coordinates whose torque is given.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawHybridMask {
    /// Its name: the emitted function is `hybrid_dynamics_<name>`.
    pub(crate) name: String,
    /// What the mask stands for (documentation only).
    #[serde(default)]
    pub(crate) doc: String,
    /// The torque joints (free, back-drivable or torque-controlled); the
    /// other coordinates' accelerations are given.
    pub(crate) torque_joints: Vec<String>,
}

/// An object held between two jaws at a point (the paper's eqs. 7–8).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawGrasp {
    /// What the object is (documentation only).
    #[serde(default)]
    #[allow(dead_code)]
    pub(crate) doc: String,
    /// The object's mass \[kg\]: a number or a parameter expression.
    pub(crate) mass: Scalar,
    /// The jaw normal in the frame of the point's body (default `x`).
    #[serde(default)]
    pub(crate) axis: Option<RawAxis>,
    /// The contact stiffness of each jaw \[N/m\] (the linearly elastic contact).
    pub(crate) stiffness: Scalar,
    /// The friction coefficient's range `[min, max]`.
    pub(crate) mu: Vec<Scalar>,
    /// Where the object is held (default: the layout's end point).
    #[serde(default)]
    pub(crate) point: Option<String>,
}
