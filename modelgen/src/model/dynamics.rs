//! Symbolic dynamics of any layout, both conventions: the paper's eq. (18)
//! `M(q) q̈ + C(q, q̇) q̇ + g(q) + τ_f − λ_u − Σ_j J_jᵀ Γ_j = τ`.
//!
//! Inverse dynamics is a symbolic Newton–Euler pass, O(n), never the O(n⁴)
//! expansion of the Lagrangian. Each mass item `k` (mass `m`, centre of mass
//! `c` and inertia `I` about it, in its body frame) contributes the force
//! `F_k = m (a_c − g)` and, about its body's origin, the moment
//! `N_k = R c × F_k + R (I α_b + ω_b × I ω_b)` with `ω_b = Rᵀ ω`, `α_b = Rᵀ α`.
//! The backward pass sums them over subtrees, `F_sub(b) = Σ F`, and projects:
//! - **serial**: `N_sub(b) = N_b + Σ_children (N_sub(c) + r_c × F_sub(c))`,
//!   `τ_i = w_i · N_sub(c_i)` for a revolute joint;
//! - **absolute**: `q_i` turns only the segments carried by the bodies whose
//!   orientation it sets (its body and those hanging from it by fixed or
//!   prismatic joints), so the sum stops at revolute children:
//!   `O(b) = N_b + Σ_children (r_c × F_sub(c) + [c not revolute] O(c))`,
//!   `τ_i = a_i · O(c_i)`;
//! - prismatic joints in both: `τ_i = w_i · F_sub(c_i)`.
//!
//! This equals `∂L`-based projection `Σ J_vᵀ F + J_ωᵀ n` (d'Alembert/Kane),
//! hence the Lagrangian result; the tests check it against `M q̈ + C q̇ + g`
//! built from the Christoffel symbols of `M`.
//!
//! From the one pass, by exact substitution: `M q̈` (q̇ = 0, g = 0), `C q̇`
//! (q̈ = 0, g = 0), `g(q)` (q̇ = q̈ = 0) and, for the absolute convention,
//! `M_ij = ∂(M q̈)_i / ∂q̈_j` (serial layouts take M from the composite-rigid-body
//! algorithm of `crba`, about half the operations). The
//! Coriolis matrix is the one of the Christoffel symbols,
//! `C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k`, so that
//! `Ṁ − 2C` is skew-symmetric; it is computed as `½ ∂(C q̇)/∂q̇`, which is the
//! same matrix (the symbols are symmetric in their last two indices) at a
//! fraction of the cost, and the tests compare the two.
//!
//! Gravity enters as three external atoms during the pass so that it can be
//! set to zero or to the layout's vector; interaction forces `Γ_j` (ground
//! frame, newtons, at the layout's `interaction_points`) and the disturbance
//! `λ_u` are external atoms of the emitted functions. `Γ_j` and the skin
//! friction at each contact enter the same pass as point loads ([`Load`]:
//! a force at a point joins its body's wrench), so eq. (18) is one recursion
//! with no point Jacobian formed; the breakdown's terms (`J_jᵀ Γ_j`, `τ_s`)
//! are that pass with the other atoms substituted away.

use super::lower::{lower, lower3};
use super::pass::{Load, LoadFrame};
use super::vec3::dot;
use super::vec3::{self, V3};
use super::Model;
use crate::expr::{ExprId, Node, Pool, Var};
use crate::layout::Convention;

/// What an external atom `Var::Ext(i)` stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum External {
    /// Component `axis` of gravity (substituted before emission).
    Gravity(usize),
    /// Component `axis` of the force at interaction point number `point` \[N\].
    Force {
        /// Index into the layout's `interaction_points`.
        point: usize,
        /// 0, 1, 2 for x, y, z (ground frame).
        axis: usize,
    },
    /// Component `coordinate` of the disturbance torque λ_u.
    Disturbance(usize),
}

/// The dynamics terms of a model, one expression per joint unless noted.
#[derive(Debug, Clone, Default)]
pub struct Dynamics {
    /// Meaning of each external atom.
    pub externals: Vec<External>,
    /// `M q̈`.
    pub inertial: Vec<ExprId>,
    /// `C q̇` (Coriolis and centrifugal).
    pub coriolis: Vec<ExprId>,
    /// `g(q)`.
    pub gravity: Vec<ExprId>,
    /// `M q̈ + C q̇ + g` in one Newton–Euler pass.
    pub rigid_body: Vec<ExprId>,
    /// Joint friction τ_r.
    pub joint_friction: Vec<ExprId>,
    /// Skin friction τ_s.
    pub skin_friction: Vec<ExprId>,
    /// τ_f = τ_r + τ_s.
    pub friction: Vec<ExprId>,
    /// `Σ_j J_jᵀ Γ_j`.
    pub external: Vec<ExprId>,
    /// `λ_u` (its atoms).
    pub disturbance: Vec<ExprId>,
    /// τ: `M q̈ + C q̇ + g + τ_f − Σ J_jᵀ Γ_j − λ_u`.
    pub total: Vec<ExprId>,
    /// τ at `q̈ = 0`: what forward dynamics subtracts from the applied torque.
    pub bias: Vec<ExprId>,
    /// `C q̇ + g`: the rigid-body part of `bias` (what `aba`-style forward
    /// dynamics subtracts), from the same Newton–Euler pass at `q̈ = 0`.
    pub rigid_bias: Vec<ExprId>,
    /// `M[i][j]`.
    pub mass_matrix: Vec<Vec<ExprId>>,
    /// `C[i][j]`.
    pub coriolis_matrix: Vec<Vec<ExprId>>,
    /// Kinetic energy T \[J\].
    pub kinetic_energy: ExprId,
    /// Potential energy V = −Σ m gᵀ p_c \[J\].
    pub potential_energy: ExprId,
    /// The body-frame pass before substitution, for the serial derivatives.
    pub(crate) raw: RawPass,
}

/// The body-frame Newton–Euler pass as it left `newton_euler_local` (with the
/// motors' armature), before its atoms are substituted and like terms
/// collected: what `derivatives_local` differentiates, as it needs the
/// wrench carried across each joint, which collecting like terms flattens
/// into the torques' sums. Empty for the ground-frame pass. Nodes already in
/// the pool: storing them adds none.
#[derive(Debug, Clone, Default)]
pub(crate) struct RawPass {
    /// The torques, with atoms.
    pub(crate) tau: Vec<ExprId>,
    /// Per joint, the wrench carried across it (see `pass::Pass::carried`).
    pub(crate) carried: Vec<Option<[V3; 2]>>,
    /// Gravity, for the gravity atoms.
    gravity: V3,
    /// Per skin-friction contact, its drag force in the pass's frame.
    drag: Vec<ExprId>,
    /// The first placeholder atom of the drag forces.
    drag_base: u32,
}

impl RawPass {
    /// `roots` (nodes of the raw pass) with the substitutions of the rigid
    /// body's torque (`loaded = false`: `q̇`, `q̈` and gravity kept, the
    /// forces and drag zero) or of eq. (18)'s pass (every atom kept).
    pub(crate) fn substitute(&self, p: &mut Pool, roots: &[ExprId], loaded: bool) -> Vec<ExprId> {
        let keep = if loaded {
            Keep { qd: true, qdd: true, gravity: true, forces: true, drag: true }
        } else {
            Keep { qd: true, qdd: true, gravity: true, ..NONE }
        };
        substitute(p, roots, keep, self.gravity, &self.drag, self.drag_base)
    }
}

/// `roots` with the atoms `keep` does not keep zeroed, gravity's replaced by
/// `gravity` and the drag placeholders (from `drag_base`) by `drag`.
fn substitute(p: &mut Pool, roots: &[ExprId], keep: Keep, gravity: V3, drag: &[ExprId], drag_base: u32) -> Vec<ExprId> {
    let zero = p.zero();
    p.substitute(roots, |_, n| match n {
        Node::Var(Var::Qd(_)) if !keep.qd => Some(zero),
        Node::Var(Var::Qdd(_)) if !keep.qdd => Some(zero),
        Node::Var(Var::Ext(k)) if k < 3 => Some(if keep.gravity { gravity[k as usize] } else { zero }),
        Node::Var(Var::Ext(k)) if k >= drag_base => Some(if keep.drag { drag[(k - drag_base) as usize] } else { zero }),
        Node::Var(Var::Ext(_)) if !keep.forces => Some(zero),
        _ => None,
    })
}

impl Dynamics {
    /// Index of the external atom for the force at interaction point `point`, axis `axis`.
    pub fn force_atom(&self, point: usize, axis: usize) -> Option<usize> {
        self.externals.iter().position(|e| *e == External::Force { point, axis })
    }
}

/// Which atoms a substitution keeps, zeroes or replaces.
#[derive(Clone, Copy)]
struct Keep {
    qd: bool,
    qdd: bool,
    gravity: bool,
    forces: bool,
    drag: bool,
}

const NONE: Keep = Keep { qd: false, qdd: false, gravity: false, forces: false, drag: false };

pub(super) fn derive(model: &mut Model) -> Dynamics {
    let layout = model.layout.clone();
    let dof = layout.dof();
    // Atoms: gravity, then the interaction forces Γ_j, then λ_u — the emitted
    // meanings, in `externals` — then, past its end, three placeholder atoms
    // per skin-friction contact for its force in the pass's frame, replaced by
    // that force's expression before any result leaves this function.
    let mut externals: Vec<External> = (0..3).map(External::Gravity).collect();
    let p = &mut model.pool;
    let g_atoms: V3 = [p.var(Var::Ext(0)), p.var(Var::Ext(1)), p.var(Var::Ext(2))];
    let minus_one = p.constant(-1.0);
    let mut loads = Vec::new();
    for (j, &point) in layout.interaction_points.iter().enumerate() {
        let base = externals.len() as u32;
        externals.extend((0..3).map(|axis| External::Force { point: j, axis }));
        let gamma: V3 = [p.var(Var::Ext(base)), p.var(Var::Ext(base + 1)), p.var(Var::Ext(base + 2))];
        // The actuators balance the applied Γ: L = −Γ, so τ gains −Jᵀ Γ.
        loads.push(Load { point, force: vec3::scale(p, minus_one, gamma), frame: LoadFrame::Ground });
    }
    let disturbance: Vec<ExprId> = (0..dof)
        .map(|i| {
            externals.push(External::Disturbance(i));
            p.var(Var::Ext(externals.len() as u32 - 1))
        })
        .collect();
    let drag_base = externals.len() as u32;
    for (k, contact) in layout.contacts.iter().enumerate() {
        let a = drag_base + 3 * k as u32;
        let force = [p.var(Var::Ext(a)), p.var(Var::Ext(a + 1)), p.var(Var::Ext(a + 2))];
        loads.push(Load { point: contact.point, force, frame: LoadFrame::Pass });
    }
    let pass = match layout.convention {
        Convention::Serial => super::newton_euler_local::pass(model, g_atoms, &loads, None),
        Convention::Absolute => super::newton_euler_ground::pass(model, g_atoms, &loads, None),
    };
    let p = &mut model.pool;
    let mut tau = pass.tau;
    let mut kinetic2 = pass.kinetic;
    // The motors' reflected inertia `k² I_m q̈_i` joins the pass's torques
    // before any term is split off, so M q̈, M and T carry it everywhere.
    let armature = super::motor::armature(p, &layout);
    for (i, a) in armature.iter().enumerate() {
        let Some(a) = *a else { continue };
        let (qd, qdd) = (p.var(Var::Qd(i as u32)), p.var(Var::Qdd(i as u32)));
        let aq = p.mul(a, qdd);
        tau[i] = p.add(tau[i], aq);
        let w = p.mul(qd, qd);
        kinetic2.push(p.mul(a, w));
    }
    let half = p.constant(0.5);
    let kinetic: Vec<ExprId> = kinetic2.iter().map(|&t| p.mul(half, t)).collect();
    // V = −Σ m gᵀ p_c, from the ground-frame centre-of-mass positions.
    let mut potential = Vec::new();
    for item in &layout.inertias {
        let b = model.bodies[item.body];
        let m = lower(p, &item.mass);
        let c = lower3(p, &item.com);
        let rc = vec3::mat_vec(p, &b.rotation, c);
        let pc = vec3::add(p, b.position, rc);
        let gp = dot(p, g_atoms, pc);
        let mgp = p.mul(m, gp);
        potential.push(p.neg(mgp));
    }

    // Skin friction at each contact: the actuators overcome the drag
    // `(c_v + c_c / √(|v|² + ε²)) v`, with v the point's velocity in the pass's
    // frame (|v| is frame-independent).
    let n_forces = layout.interaction_points.len();
    let mut drag: Vec<ExprId> = Vec::new();
    for (k, contact) in layout.contacts.iter().enumerate() {
        let v = pass.load_velocity[n_forces + k];
        let vv = dot(p, v, v);
        let eps = lower(p, &contact.smooth);
        let ee = p.mul(eps, eps);
        let d2 = p.add(vv, ee);
        let d = p.sqrt(d2);
        let cv = lower(p, &contact.viscous);
        let cc = lower(p, &contact.coulomb);
        let k = p.div(cc, d);
        let coef = p.add(cv, k);
        drag.extend(vec3::scale(p, coef, v));
    }

    let gravity_exprs = model.gravity;
    let zero = p.zero();
    let sub = |p: &mut Pool, roots: &[ExprId], keep: Keep| substitute(p, roots, keep, gravity_exprs, &drag, drag_base);
    let rigid_body = sub(p, &tau, Keep { qd: true, qdd: true, gravity: true, ..NONE });
    let inertial = sub(p, &tau, Keep { qdd: true, ..NONE });
    let coriolis = sub(p, &tau, Keep { qd: true, ..NONE });
    let gravity = sub(p, &tau, Keep { gravity: true, ..NONE });
    let skin_friction = sub(p, &tau, Keep { drag: true, ..NONE });
    let balance = sub(p, &tau, Keep { forces: true, ..NONE });
    let external: Vec<ExprId> = balance.iter().map(|&t| p.neg(t)).collect();
    let loaded = sub(p, &tau, Keep { qd: true, qdd: true, gravity: true, forces: true, drag: true });
    let potential_energy = {
        let v = p.sum(potential);
        sub(p, &[v], Keep { gravity: true, ..NONE })[0]
    };
    let kinetic_energy = p.sum(kinetic);

    // Serial: the composite-rigid-body algorithm. Absolute: M_ij = ∂(M q̈)_i/∂q̈_j
    // (each segment's rotation is elementary there, so the pass is already
    // small); taking row min(i, j) makes both triangles one node.
    let mass_matrix = match layout.convention {
        Convention::Serial => {
            let mut m = super::crba::mass_matrix(p, &layout);
            for (i, a) in armature.iter().enumerate() {
                if let Some(a) = *a {
                    m[i][i] = p.add(m[i][i], a);
                }
            }
            m
        }
        Convention::Absolute => (0..dof)
            .map(|i| (0..dof).map(|j| p.partial(inertial[i.min(j)], Var::Qdd(i.max(j) as u32))).collect())
            .collect(),
    };
    // The Christoffel-symbol C equals ½ ∂(C q̇)/∂q̇: with the symmetric Γ_ijk,
    // ∂/∂q̇_j Σ_kl Γ_ikl q̇_k q̇_l = 2 Σ_k Γ_ijk q̇_k = 2 C_ij. Differentiating the
    // Newton–Euler C q̇ is far cheaper than the O(n³) partials of M.
    let coriolis_matrix: Vec<Vec<ExprId>> = (0..dof)
        .map(|i| {
            (0..dof)
                .map(|j| {
                    let d = p.partial(coriolis[i], Var::Qd(j as u32));
                    p.mul(half, d)
                })
                .collect()
        })
        .collect();

    // Joint friction τ_r: viscous + Coulomb (smooth or sign law) per joint,
    // and the motor-side friction of its motor seen from the joint.
    let mut joint_friction = vec![zero; dof];
    for joint in &layout.joints {
        let (Some(i), Some(fr)) = (joint.coordinate, &joint.friction) else { continue };
        let qd = p.var(Var::Qd(i as u32));
        let b = lower(p, &fr.viscous);
        let fc = lower(p, &fr.coulomb);
        let s = super::motor::coulomb_law(p, qd, fr.smooth.as_ref());
        let (bv, cs) = (p.mul(b, qd), p.mul(fc, s));
        let t = p.add(bv, cs);
        joint_friction[i] = p.add(joint_friction[i], t);
    }
    for (i, m) in super::motor::friction(p, &layout).into_iter().enumerate() {
        if let Some(m) = m {
            joint_friction[i] = p.add(joint_friction[i], m);
        }
    }
    let friction: Vec<ExprId> = (0..dof).map(|i| p.add(joint_friction[i], skin_friction[i])).collect();
    // One pass for the whole of eq. (18): every load joins the wrenches.
    let total: Vec<ExprId> = (0..dof)
        .map(|i| {
            let t = p.add(loaded[i], joint_friction[i]);
            p.sub(t, disturbance[i])
        })
        .collect();
    let bias = p.substitute(&total, |_, n| matches!(n, Node::Var(Var::Qdd(_))).then_some(zero));
    let rigid_bias = p.substitute(&rigid_body, |_, n| matches!(n, Node::Var(Var::Qdd(_))).then_some(zero));
    let raw = match layout.convention {
        Convention::Serial => {
            RawPass { tau: tau.clone(), carried: pass.carried, gravity: gravity_exprs, drag, drag_base }
        }
        Convention::Absolute => RawPass::default(),
    };
    let mut d = Dynamics {
        raw,
        externals,
        inertial,
        coriolis,
        gravity,
        rigid_body,
        joint_friction,
        skin_friction,
        friction,
        external,
        disturbance,
        total,
        bias,
        rigid_bias,
        mass_matrix,
        coriolis_matrix,
        kinetic_energy,
        potential_energy,
    };
    collect_like_terms(p, &mut d);
    d
}

/// Runs [`Pool::collect_like_terms`] over every expression of `d` at once.
fn collect_like_terms(p: &mut Pool, d: &mut Dynamics) {
    let mut slots: Vec<&mut ExprId> = Vec::new();
    for v in [
        &mut d.inertial,
        &mut d.coriolis,
        &mut d.gravity,
        &mut d.rigid_body,
        &mut d.joint_friction,
        &mut d.skin_friction,
        &mut d.friction,
        &mut d.external,
        &mut d.disturbance,
        &mut d.total,
        &mut d.bias,
        &mut d.rigid_bias,
    ] {
        slots.extend(v.iter_mut());
    }
    for m in [&mut d.mass_matrix, &mut d.coriolis_matrix] {
        slots.extend(m.iter_mut().flatten());
    }
    slots.push(&mut d.kinetic_energy);
    slots.push(&mut d.potential_energy);
    let roots: Vec<ExprId> = slots.iter().map(|s| **s).collect();
    for (slot, new) in slots.into_iter().zip(p.collect_like_terms(&roots)) {
        *slot = new;
    }
}

/// `C_ij = Σ_k Γ_ijk q̇_k` from the [`christoffel_symbols`], the definition
/// (used by the tests to check the cheaper form above).
pub fn christoffel(p: &mut Pool, m: &[Vec<ExprId>]) -> Vec<Vec<ExprId>> {
    let gamma = christoffel_symbols(p, m);
    let n = m.len();
    let mut c = vec![vec![p.zero(); n]; n];
    for i in 0..n {
        for j in 0..n {
            let terms: Vec<ExprId> = (0..n)
                .map(|k| {
                    let qd = p.var(Var::Qd(k as u32));
                    p.mul(gamma[i][j][k], qd)
                })
                .collect();
            c[i][j] = p.sum(terms);
        }
    }
    c
}

/// The Christoffel symbols of the first kind of the mass matrix `m`,
/// `Γ[i][j][k] = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i)`, symmetric in `j`
/// and `k`: `(C q̇)_i = Σ_jk Γ_ijk q̇_j q̇_k`. Only `show --quantity
/// christoffel` and the tests form them (n³ partials; never emitted).
pub fn christoffel_symbols(p: &mut Pool, m: &[Vec<ExprId>]) -> Vec<Vec<Vec<ExprId>>> {
    let n = m.len();
    let half = p.constant(0.5);
    let mut gamma = vec![vec![vec![p.zero(); n]; n]; n];
    for i in 0..n {
        for j in 0..n {
            for k in j..n {
                let a = p.partial(m[i][j], Var::Q(k as u32));
                let b = p.partial(m[i][k], Var::Q(j as u32));
                let d = p.partial(m[j][k], Var::Q(i as u32));
                let s = p.add(a, b);
                let s = p.sub(s, d);
                let g = p.mul(half, s);
                gamma[i][j][k] = g;
                gamma[i][k][j] = g;
            }
        }
    }
    gamma
}
