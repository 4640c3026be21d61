//! The standard inertial and friction parameters π and the regressor
//! `Y(q, q̇, q̈)` with `Y π = M q̈ + C q̇ + g + τ_f` (eq. (18) without the
//! interaction forces and λ_u), both conventions.
//!
//! ## Standard parameters, in this order
//! 1. Per **moving body** — every body created by a revolute or prismatic
//!    joint, in body order, whether or not the layout puts mass on it — ten
//!    parameters of its rigid group (the body and every body welded to it by
//!    fixed joints, lumped: a welded body has no parameters of its own):
//!    `m`, `m c_x`, `m c_y`, `m c_z`, `I_xx`, `I_yy`, `I_zz`, `I_xy`, `I_xz`,
//!    `I_yz`. `c` is the centre of mass from the body origin (the joint's
//!    point) and `I` the inertia tensor about the body origin (not the centre
//!    of mass), both in the **body frame** (parallel to the ground frame at
//!    `q = 0`, see `layout`); `I_xy` is the tensor entry `−∫ x y dm`, as the
//!    layout's `inertia` lists it. Units kg, kg·m, kg·m².
//!    Names `{joint}.m`, `{joint}.mx`, …, `{joint}.Iyz` after the joint that
//!    creates the body (`BODY_NAMES`).
//! 2. Per joint with friction, in joint order: the viscous coefficient
//!    (`{joint}.fv`, column `q̇_i`) and the Coulomb magnitude (`{joint}.fc`,
//!    column `tanh(q̇_i / smooth)` or `sign(q̇_i)`), even when several joints
//!    share one layout parameter.
//! 3. Per joint with a motor, in joint order: the rotor inertia
//!    (`{joint}.Im`, column `k² q̈_i`) and, when the motor has friction, its
//!    motor-side viscous coefficient (`{joint}.motor_fv`, column `k² q̇_i`) and
//!    Coulomb magnitude (`{joint}.motor_fc`, column `k s(k q̇_i)`); the gear
//!    ratio `k` stays a fixed input like the lengths (see `layout::Motor`).
//! 4. Per skin contact, in layout order: viscous (`{point}.skin_fv`, column
//!    `J_pᵀ v_p`) and Coulomb (`{point}.skin_fc`, column
//!    `J_pᵀ v_p / √(|v_p|² + smooth²)`). Smoothing scales stay fixed inputs.
//!
//! ## Derivation
//! The convention's own Newton–Euler pass runs once with a fresh atom per
//! inertial parameter in place of each group's `(m, h, I_o)`: its per-group
//! wrench `F = m a + α × h + ω × (ω × h)`, `N = h × a + I_o α + ω × (I_o ω)`
//! is linear in them, and so is every step of the backward pass. Joint and
//! skin friction are written with atoms for their coefficients, the skin drag
//! joining the pass as point loads as in `dynamics`. Then τ is linear in the
//! atoms and column `k` is `∂τ/∂π_k` (`Pool::partial`), which contains no
//! atom any more (asserted). Lengths stay symbolic inputs of `Y`.
//!
//! The atoms are external atoms past every index the dynamics use
//! (`Regressor::atom_base`); they never reach emitted code except through
//! the base parameters' printed combinations.

use super::lower::lower;
use super::pass::{Load, LoadFrame};
use super::rigid::{groups, lump, Group};
use super::vec3;
use super::vec3::dot;
use super::Model;
use crate::expr::{ExprId, Node, Var};
use crate::layout::{Convention, JointKind};

/// Names of the ten inertial parameters of a body, in order.
pub const BODY_PARAMETER_SUFFIXES: [&str; 10] = ["m", "mx", "my", "mz", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"];

/// Above this many partial-derivative node visits (expression DAG of τ times
/// the number of standard parameters) no regressor is derived: the symbolic
/// columns of a chain of hundreds of modules would take minutes and GBs.
/// Every shipped layout is two orders of magnitude below.
const MAX_DERIVATIVE_WORK: usize = 40_000_000;

/// What one standard parameter is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StandardParameter {
    /// Component `component` (see [`BODY_PARAMETER_SUFFIXES`]) of the rigid
    /// group whose root is `body`.
    Body {
        /// The moving body (its joint is `body − 1`).
        body: usize,
        /// 0 mass, 1–3 first moment, 4–9 inertia about the origin.
        component: usize,
    },
    /// The viscous coefficient of joint `joint`'s friction.
    JointViscous {
        /// Index into the layout's joints.
        joint: usize,
    },
    /// The Coulomb magnitude of joint `joint`'s friction.
    JointCoulomb {
        /// Index into the layout's joints.
        joint: usize,
    },
    /// The rotor inertia `I_m` of joint `joint`'s motor.
    RotorInertia {
        /// Index into the layout's joints.
        joint: usize,
    },
    /// The motor-side viscous coefficient of joint `joint`'s motor.
    MotorViscous {
        /// Index into the layout's joints.
        joint: usize,
    },
    /// The motor-side Coulomb magnitude of joint `joint`'s motor.
    MotorCoulomb {
        /// Index into the layout's joints.
        joint: usize,
    },
    /// The viscous coefficient of skin contact `contact`.
    ContactViscous {
        /// Index into the layout's contacts.
        contact: usize,
    },
    /// The Coulomb magnitude of skin contact `contact`.
    ContactCoulomb {
        /// Index into the layout's contacts.
        contact: usize,
    },
}

/// The regressor of a model (see the module docs).
#[derive(Debug, Clone, Default)]
pub struct Regressor {
    /// What each standard parameter is.
    pub parameters: Vec<StandardParameter>,
    /// Their names.
    pub names: Vec<String>,
    /// `Var::Ext(atom_base + k)` stands for standard parameter `k` in
    /// [`BaseParameters::combinations`].
    pub atom_base: u32,
    /// π from the layout's parameters.
    pub values: Vec<ExprId>,
    /// `Y[i][k]`: row per coordinate, column per standard parameter.
    pub rows: Vec<Vec<ExprId>>,
    /// The base parameters.
    pub base: BaseParameters,
}

impl Regressor {
    /// Number of standard parameters.
    pub fn len(&self) -> usize {
        self.parameters.len()
    }

    /// True when there are no parameters.
    pub fn is_empty(&self) -> bool {
        self.parameters.is_empty()
    }

    /// The atom of standard parameter `k`.
    pub fn atom(&self, k: usize) -> Var {
        Var::Ext(self.atom_base + k as u32)
    }
}

/// The base parameters of a model.
#[derive(Debug, Clone, Default)]
pub struct BaseParameters {
    /// Their names.
    pub names: Vec<String>,
    /// Each as a linear combination of the standard atoms
    /// (`Regressor::atom`), with the layout's parameters in the coefficients.
    pub combinations: Vec<ExprId>,
    /// Each from the layout's parameters.
    pub values: Vec<ExprId>,
    /// The standard column each one's column is.
    pub columns: Vec<usize>,
    /// `Y_B[i][j]`.
    pub rows: Vec<Vec<ExprId>>,
}

impl BaseParameters {
    /// Number of base parameters.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }
}

/// The regressor of `model` (its base parameters still empty: see
/// `base_parameters::derive`) and each moving body's parameter atoms; `None`
/// without mass data or past [`MAX_DERIVATIVE_WORK`].
pub(super) fn derive(model: &mut Model) -> Option<(Regressor, Vec<Option<Group>>)> {
    let layout = model.layout.clone();
    if layout.inertias.is_empty() {
        return None;
    }
    let dof = layout.dof();
    let p = &mut model.pool;
    let (root, shift) = groups(p, &layout);
    let lumped = lump(p, &layout, &root, &shift);
    let mut parameters = Vec::new();
    let mut values = Vec::new();
    let zero = p.zero();
    for (j, joint) in layout.joints.iter().enumerate() {
        if joint.kind == JointKind::Fixed {
            continue;
        }
        let body = j + 1;
        let (m, h, i) = lumped[body].unwrap_or((zero, [zero; 3], [zero; 6]));
        values.extend([m, h[0], h[1], h[2]]);
        values.extend(i);
        parameters.extend((0..10).map(|component| StandardParameter::Body { body, component }));
    }
    for (joint, j) in layout.joints.iter().enumerate() {
        let (Some(_), Some(fr)) = (j.coordinate, &j.friction) else { continue };
        parameters.extend([StandardParameter::JointViscous { joint }, StandardParameter::JointCoulomb { joint }]);
        values.push(lower(p, &fr.viscous));
        values.push(lower(p, &fr.coulomb));
    }
    for (joint, j) in layout.joints.iter().enumerate() {
        let (Some(_), Some(motor)) = (j.coordinate, &j.motor) else { continue };
        parameters.push(StandardParameter::RotorInertia { joint });
        values.push(lower(p, &motor.rotor_inertia));
        if let Some(fr) = &motor.friction {
            parameters.extend([StandardParameter::MotorViscous { joint }, StandardParameter::MotorCoulomb { joint }]);
            values.push(lower(p, &fr.viscous));
            values.push(lower(p, &fr.coulomb));
        }
    }
    for (contact, c) in layout.contacts.iter().enumerate() {
        parameters
            .extend([StandardParameter::ContactViscous { contact }, StandardParameter::ContactCoulomb { contact }]);
        values.push(lower(p, &c.viscous));
        values.push(lower(p, &c.coulomb));
    }
    let n = parameters.len();
    // Past the dynamics' externals and their skin-drag placeholders.
    let atom_base = (model.dynamics.externals.len() + 3 * layout.contacts.len()) as u32;
    let atom = |k: usize| Var::Ext(atom_base + k as u32);
    let drag_base = atom_base + n as u32;

    let mut masses: Vec<Option<Group>> = vec![None; layout.bodies()];
    for (k, par) in parameters.iter().enumerate() {
        if let StandardParameter::Body { body, component: 0 } = *par {
            let a: Vec<ExprId> = (0..10).map(|c| p.var(atom(k + c))).collect();
            masses[body] = Some((a[0], [a[1], a[2], a[3]], std::array::from_fn(|c| a[4 + c])));
        }
    }
    let g_atoms = [p.var(Var::Ext(0)), p.var(Var::Ext(1)), p.var(Var::Ext(2))];
    let loads: Vec<Load> = layout
        .contacts
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let a = drag_base + 3 * k as u32;
            let force = [p.var(Var::Ext(a)), p.var(Var::Ext(a + 1)), p.var(Var::Ext(a + 2))];
            Load { point: c.point, force, frame: LoadFrame::Pass }
        })
        .collect();
    let pass = match layout.convention {
        Convention::Serial => super::newton_euler_local::pass(model, g_atoms, &loads, Some(&masses)),
        Convention::Absolute => super::newton_euler_ground::pass(model, g_atoms, &loads, Some(&masses)),
    };
    let p = &mut model.pool;
    let mut tau = pass.tau;
    let mut drag = Vec::new();
    for (k, par) in parameters.iter().enumerate() {
        match *par {
            StandardParameter::JointViscous { joint } => {
                let j = &layout.joints[joint];
                let (Some(i), Some(fr)) = (j.coordinate, &j.friction) else { unreachable!("listed above") };
                let qd = p.var(Var::Qd(i as u32));
                let s = super::motor::coulomb_law(p, qd, fr.smooth.as_ref());
                let (fv, fc) = (p.var(atom(k)), p.var(atom(k + 1)));
                let (a, b) = (p.mul(fv, qd), p.mul(fc, s));
                let t = p.add(tau[i], a);
                tau[i] = p.add(t, b);
            }
            StandardParameter::RotorInertia { joint } => {
                let j = &layout.joints[joint];
                let (Some(i), Some(motor)) = (j.coordinate, &j.motor) else { unreachable!("listed above") };
                let kr = lower(p, &motor.gear_ratio);
                let kk = p.mul(kr, kr);
                let qdd = p.var(Var::Qdd(i as u32));
                let im = p.var(atom(k));
                let col = p.mul(kk, qdd);
                let t = p.mul(im, col);
                tau[i] = p.add(tau[i], t);
            }
            StandardParameter::MotorViscous { joint } => {
                let j = &layout.joints[joint];
                let (Some(i), Some(motor)) = (j.coordinate, &j.motor) else { unreachable!("listed above") };
                let Some(fr) = &motor.friction else { unreachable!("listed above") };
                let [viscous, coulomb] = super::motor::friction_columns(p, &motor.gear_ratio, fr, i);
                let (fv, fc) = (p.var(atom(k)), p.var(atom(k + 1)));
                let (a, b) = (p.mul(fv, viscous), p.mul(fc, coulomb));
                let t = p.add(tau[i], a);
                tau[i] = p.add(t, b);
            }
            StandardParameter::ContactViscous { contact } => {
                let c = &layout.contacts[contact];
                let v = pass.load_velocity[contact];
                let vv = dot(p, v, v);
                let eps = lower(p, &c.smooth);
                let ee = p.mul(eps, eps);
                let d2 = p.add(vv, ee);
                let d = p.sqrt(d2);
                let (fv, fc) = (p.var(atom(k)), p.var(atom(k + 1)));
                let coulomb = p.div(fc, d);
                let coef = p.add(fv, coulomb);
                drag.extend(vec3::scale(p, coef, v));
            }
            _ => {}
        }
    }
    let gravity = model.gravity;
    let tau = p.substitute(&tau, |_, node| match node {
        Node::Var(Var::Ext(k)) if k < 3 => Some(gravity[k as usize]),
        Node::Var(Var::Ext(k)) if k >= drag_base => Some(drag[(k - drag_base) as usize]),
        _ => None,
    });
    let work = p.dag_size(tau.iter().copied()).saturating_mul(n);
    if work > MAX_DERIVATIVE_WORK {
        return None;
    }
    let mut rows: Vec<Vec<ExprId>> = tau.iter().map(|&t| (0..n).map(|k| p.partial(t, atom(k))).collect()).collect();
    // τ is linear in π: no column may still hold an atom.
    let flat: Vec<ExprId> = rows.iter().flatten().copied().collect();
    let cleared = p.substitute(&flat, |p, node| match node {
        Node::Var(Var::Ext(k)) if k >= atom_base => Some(p.zero()),
        _ => None,
    });
    assert_eq!(flat, cleared, "the regressor's columns still depend on the parameters");
    let mut all = flat;
    all.extend(&values);
    let collected = p.collect_like_terms(&all);
    for (i, row) in rows.iter_mut().enumerate() {
        row.copy_from_slice(&collected[i * n..(i + 1) * n]);
    }
    let values = collected[dof * n..].to_vec();
    let names = parameters.iter().map(|par| name(&layout, par)).collect();
    Some((Regressor { parameters, names, atom_base, values, rows, base: Default::default() }, masses))
}

/// Names for printing base-parameter combinations: the layout's parameters
/// and coordinates, and the standard parameters' names for their atoms.
pub struct StandardNames<'a> {
    /// The layout.
    pub layout: &'a crate::layout::Layout,
    /// Its regressor.
    pub regressor: &'a Regressor,
}

impl crate::expr::Names for StandardNames<'_> {
    fn parameter(&self, i: u32) -> String {
        crate::layout::LayoutNames(self.layout).parameter(i)
    }
    fn coordinate(&self, i: u32) -> String {
        crate::layout::LayoutNames(self.layout).coordinate(i)
    }
    fn external(&self, i: u32) -> String {
        match i.checked_sub(self.regressor.atom_base) {
            Some(k) if (k as usize) < self.regressor.len() => self.regressor.names[k as usize].clone(),
            _ => crate::layout::LayoutNames(self.layout).external(i),
        }
    }
}

fn name(layout: &crate::layout::Layout, par: &StandardParameter) -> String {
    let point = |c: usize| &layout.points[layout.contacts[c].point].name;
    match *par {
        StandardParameter::Body { body, component } => {
            format!("{}.{}", layout.joints[body - 1].name, BODY_PARAMETER_SUFFIXES[component])
        }
        StandardParameter::JointViscous { joint } => format!("{}.fv", layout.joints[joint].name),
        StandardParameter::JointCoulomb { joint } => format!("{}.fc", layout.joints[joint].name),
        StandardParameter::RotorInertia { joint } => format!("{}.Im", layout.joints[joint].name),
        StandardParameter::MotorViscous { joint } => format!("{}.motor_fv", layout.joints[joint].name),
        StandardParameter::MotorCoulomb { joint } => format!("{}.motor_fc", layout.joints[joint].name),
        StandardParameter::ContactViscous { contact } => format!("{}.skin_fv", point(contact)),
        StandardParameter::ContactCoulomb { contact } => format!("{}.skin_fc", point(contact)),
    }
}

#[cfg(test)]
#[path = "regressor_tests.rs"]
mod tests;
