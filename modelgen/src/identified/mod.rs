//! Identified parameters: what `modelgen identify` writes to
//! `DIR/identified.yaml`, and what `--identified FILE` /
//! [`Builder::identified`](crate::Builder) put in place of a layout's own
//! inertial and friction values.
//!
//! ## Meaning of each entry
//! - A [`IdentifiedBody`] is the whole mass of one *moving body's rigid
//!   group* (the body created by joint `joint` and everything welded to it by
//!   fixed joints), or the robot's or the patient's share of it (below).
//!   `com` is measured from the body origin (the joint's point) and `inertia`
//!   is about the centre of mass, both in the body frame (parallel to the
//!   ground frame at `q = 0`), `[xx, yy, zz, xy, xz, yz]` with `xy = −∫ x y dm`,
//!   exactly as a layout's `inertia` key; units kg, m, kg·m².
//! - [`IdentifiedFriction`] replaces the viscous and Coulomb coefficients of one
//!   joint's friction (its smoothing scale stays the layout's);
//!   [`IdentifiedSkin`] those of one skin contact; [`IdentifiedMotor`] the
//!   rotor inertia and motor-side friction of one joint's motor (gear ratio
//!   and smoothing scale stay the layout's).
//!
//! ## What is replaced
//! - [`Only::All`]: every inertia on the listed bodies (modules' links and
//!   connectors and the `bodies:` entries) and the listed friction;
//! - [`Only::Robot`]: the modules' inertias and the friction; the patient's
//!   `bodies:` stay the layout's (they vary by size);
//! - [`Only::Patient`]: only the `bodies:` entries; the robot stays the layout's.
//!
//! With [`Only::Robot`] an entry is the robot's share of the group (its
//! modules' links and connectors), with [`Only::Patient`] the share of the
//! layout's `bodies:` on it, with [`Only::All`] the whole group. An entry with
//! every number zero adds nothing (a group without a patient body, say).
//!
//! ## Applying it
//! [`Layout::with_identified`](crate::Layout::with_identified) removes the
//! replaced [`Inertia`](crate::layout::Inertia) items of every moving body's
//! group (told apart by their [`InertiaSource`](crate::layout::InertiaSource))
//! and puts one constant inertia per entry on the moving body itself; the
//! listed friction coefficients become constants, smoothing scales stay. The
//! file must name the layout, the arm (`side`, after `--side`) and one of its
//! size presets, list every moving body (with `only: patient`, every one
//! with a `bodies:` entry on its group) and, unless `only: patient`, every
//! joint with friction and every skin contact. The identified numbers hold at
//! the lengths of that size: it becomes the layout's default size (of
//! `eval`, `simulate`, `urdf` and the emitted `Params::default()`), folding
//! another size is refused, and evaluating another size (`eval --size`)
//! mixes this size's masses with that size's lengths. The layout's `doc` then names the file, so the emitted module
//! says which parameters it has.
//!
//! [`Identified::from_layout`] gives a layout's own values at one size, lumped
//! per group (the prior of an identification; applied, it changes no torque).
//!
//! ## The file
//! [`Identified::to_yaml`] gives it (deterministic; every number in Rust's
//! shortest form that reads back to the same bits) and [`Identified::write`]
//! writes it atomically; [`Identified::from_yaml`]
//! and [`Identified::from_file`] read it strictly (unknown keys, non-finite
//! numbers and negative masses are errors at their `file:line:column`):
//!
//! ```yaml
//! identified:
//!   layout: elbow
//!   side: right
//!   size: large
//!   only: all          # robot | patient | all
//! bodies:
//!   - { joint: G, mass: 0.67, com: [0.07, 0.0, 0.0], inertia: [0.0004, 0.004, 0.004, 0.0, 0.0, 0.0] }
//! joint_friction:
//!   - { joint: G, viscous: 0.04, coulomb: 0.1 }
//! skin_friction: []
//! ```

mod apply;
mod apply_motors;
mod prior;
mod yaml;

pub(crate) use apply::apply_file;
#[cfg(feature = "cli")]
pub(crate) use apply::groups;
pub use yaml::GENERATED_HEADER;

use crate::layout::Side;

/// Which part of the model an identification estimated (`--only`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Only {
    /// The robot's own inertias and every friction coefficient; the patient known.
    Robot,
    /// Only what the patient adds (the layout's `bodies:`); the robot known.
    Patient,
    /// Everything.
    All,
}

/// The contents of an `identified.yaml` file (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Identified {
    /// The layout's `name` it was identified for.
    pub layout: String,
    /// The arm of the layout as identified (after `--side`); applying the
    /// file to the other arm is refused.
    pub side: Side,
    /// The size preset whose values were the prior and the known part.
    pub size: String,
    /// What was identified.
    pub only: Only,
    /// One entry per moving body, in body order (with [`Only::Patient`], at
    /// least one per moving body that carries a `bodies:` entry).
    pub bodies: Vec<IdentifiedBody>,
    /// One entry per joint with friction, in joint order (empty for [`Only::Patient`]).
    pub joint_friction: Vec<IdentifiedFriction>,
    /// One entry per skin contact, in layout order (empty for [`Only::Patient`]).
    pub skin_friction: Vec<IdentifiedSkin>,
    /// One entry per joint with a motor, in joint order (empty for
    /// [`Only::Patient`]; the file's `motors:` may be left out when empty).
    pub motors: Vec<IdentifiedMotor>,
}

/// The identified motor of one joint (its gear ratio and smoothing scale stay
/// the layout's; see [`Motor`](crate::layout::Motor)).
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifiedMotor {
    /// The joint's point name.
    pub joint: String,
    /// Rotor inertia `I_m` \[kg·m²\].
    pub rotor_inertia: f64,
    /// Motor-side viscous coefficient \[N·m·s/rad\] (0 without motor friction).
    pub viscous: f64,
    /// Motor-side Coulomb magnitude \[N·m\] (0 without motor friction).
    pub coulomb: f64,
}

/// The identified mass properties of one moving body's rigid group.
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifiedBody {
    /// The joint that creates the body (its point name, e.g. `A`).
    pub joint: String,
    /// Mass \[kg\].
    pub mass: f64,
    /// Centre of mass from the body origin, body frame \[m\].
    pub com: [f64; 3],
    /// Inertia about the centre of mass, body frame, `[xx, yy, zz, xy, xz, yz]` \[kg·m²\].
    pub inertia: [f64; 6],
}

/// The identified friction of one joint.
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifiedFriction {
    /// The joint's point name.
    pub joint: String,
    /// Viscous coefficient \[N·m·s/rad or N·s/m\].
    pub viscous: f64,
    /// Coulomb magnitude \[N·m or N\].
    pub coulomb: f64,
}

/// The identified friction of one skin contact.
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifiedSkin {
    /// The contact's point name.
    pub point: String,
    /// Viscous coefficient \[N·s/m\].
    pub viscous: f64,
    /// Coulomb magnitude \[N\].
    pub coulomb: f64,
}
