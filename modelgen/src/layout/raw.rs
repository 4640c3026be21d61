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

/// A reusable module type: the defaults its instances start from.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawModuleType {
    /// What the module is (documentation only).
    #[serde(default)]
    #[allow(dead_code)]
    pub(crate) doc: String,
    /// Kind of its actuated joint.
    pub(crate) kind: RawKind,
    /// Default joint axis, in the module's parent frame.
    #[serde(default)]
    pub(crate) axis: Option<RawAxis>,
    /// Default link vector: joint point → fixed point.
    #[serde(default)]
    pub(crate) link: Option<Vec<Scalar>>,
    /// Default connector vector: fixed point → next module's joint.
    #[serde(default)]
    pub(crate) connector: Option<Vec<Scalar>>,
}

/// One module instance in the chain.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawModule {
    /// The module type's name.
    pub(crate) module: String,
    /// Name of the joint point (the paper's A, C, E, …).
    pub(crate) joint: String,
    /// Name of the joint coordinate (e.g. `theta1`); defaults to `q<k>`.
    #[serde(default)]
    pub(crate) coordinate: Option<String>,
    /// Axis, overriding the type's.
    #[serde(default)]
    pub(crate) axis: Option<RawAxis>,
    /// Link vector, overriding the type's.
    #[serde(default)]
    pub(crate) link: Option<Vec<Scalar>>,
    /// Name of the fixed joint at the end of the link (the paper's B, D, …).
    #[serde(default)]
    pub(crate) fixed: Option<String>,
    /// Connector vector, overriding the type's.
    #[serde(default)]
    pub(crate) connector: Option<Vec<Scalar>>,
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

/// The whole layout file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawLayout {
    /// Rust-identifier name of the model.
    pub(crate) name: String,
    /// What the layout models.
    #[serde(default)]
    pub(crate) doc: String,
    /// `serial` (default) or `absolute`.
    #[serde(default)]
    pub(crate) convention: Option<String>,
    /// Which arm to build: `right` (default) or `left`.
    #[serde(default)]
    pub(crate) side: Option<String>,
    /// Which arm the geometry below is written for (default `right`).
    #[serde(default)]
    pub(crate) written_for: Option<String>,
    /// Normal of the sagittal mirror plane: `x`, `y` or `z` (default `y`).
    #[serde(default)]
    pub(crate) lateral_axis: Option<String>,
    /// Gravity acceleration in the ground frame [m/s²] (default `[0, 0, -9.81]`).
    #[serde(default)]
    pub(crate) gravity: Option<Vec<Scalar>>,
    /// Size presets, in order, name → description.
    #[serde(default)]
    pub(crate) sizes: Option<RawSizes>,
    /// The preset used when none is named.
    #[serde(default)]
    pub(crate) default_size: Option<String>,
    /// Named parameters.
    #[serde(default)]
    pub(crate) parameters: OrderedMap<RawParameter>,
    /// Name of the ground-fixed origin point (default `O`).
    #[serde(default)]
    pub(crate) origin: Option<String>,
    /// Offset from the origin to the first module's joint, ground frame.
    #[serde(default)]
    pub(crate) base: Option<Vec<Scalar>>,
    /// Module types by name.
    pub(crate) module_types: OrderedMap<RawModuleType>,
    /// The module instances from the ground outwards.
    pub(crate) chain: Vec<RawModule>,
    /// Name of the point at the end of the last connector (the paper's T).
    #[serde(default)]
    pub(crate) end: Option<String>,
    /// Extra named points.
    #[serde(default)]
    pub(crate) points: Vec<RawPoint>,
}
