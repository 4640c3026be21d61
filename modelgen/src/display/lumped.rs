//! M, C q̇ and g written in the base parameters, as SYMORO+ prints them
//! (`show --lumped`): usually the shortest closed form of a rigid-body model.
//!
//! With the base regressor `Y_B(q, q̇, q̈)` and the base parameters `β`,
//! `M q̈ + C q̇ + g + τ_f = Y_B β`. Keeping only the rigid-body columns
//! (dropping the friction coefficients' columns), `τ_rb = Σ_j Y_B[·][j] β_j`
//! with each `β_j` an atom; then `M_ik = ∂τ_rb,i / ∂q̈_k` (τ_rb is linear in
//! q̈), `g = τ_rb(q̇ = 0, q̈ = 0)` and `C q̇ = τ_rb(q̈ = 0) − g`.
//!
//! Built in a copy of the model's pool, for display only.

use crate::expr::{ExprId, Names, Node, Pool, Var};
use crate::model::StandardParameter;
use crate::Model;

/// The lumped rigid-body dynamics of a model.
#[derive(Debug, Clone)]
pub struct Lumped {
    /// The pool the formulas live in (a copy of the model's, extended).
    pub pool: Pool,
    /// `Var::Ext(atom_base + j)` stands for base parameter `j`.
    pub atom_base: u32,
    /// The base parameters' names (`Model::regressor`'s `base.names`).
    pub names: Vec<String>,
    /// `M[i][k]` in the base parameters.
    pub mass_matrix: Vec<Vec<ExprId>>,
    /// `C(q, q̇) q̇` in the base parameters.
    pub coriolis: Vec<ExprId>,
    /// `g(q)` in the base parameters.
    pub gravity: Vec<ExprId>,
}

impl Lumped {
    /// The lumped dynamics of `model`; `None` without a regressor (no mass data).
    pub fn new(model: &Model) -> Option<Lumped> {
        let reg = model.regressor.as_ref()?;
        let base = &reg.base;
        let mut pool = model.pool.clone();
        // After the standard parameters' atoms, so one slice evaluates both.
        let atom_base = reg.atom_base + reg.len() as u32;
        let n = base.rows.len();
        let rigid: Vec<usize> = (0..base.len())
            .filter(|&j| matches!(reg.parameters[base.columns[j]], StandardParameter::Body { .. }))
            .collect();
        let torque: Vec<ExprId> = base
            .rows
            .iter()
            .map(|row| {
                let terms: Vec<ExprId> = rigid
                    .iter()
                    .map(|&j| {
                        let beta = pool.var(Var::Ext(atom_base + j as u32));
                        pool.mul(row[j], beta)
                    })
                    .collect();
                pool.sum(terms)
            })
            .collect();
        let mass_matrix: Vec<Vec<ExprId>> =
            torque.iter().map(|&t| (0..n).map(|k| pool.partial(t, Var::Qdd(k as u32))).collect()).collect();
        let zero = pool.zero();
        let no_acceleration =
            pool.substitute(&torque, |_, node| matches!(node, Node::Var(Var::Qdd(_))).then_some(zero));
        let gravity = pool.substitute(&no_acceleration, |_, node| {
            matches!(node, Node::Var(Var::Qd(_) | Var::Qdd(_))).then_some(zero)
        });
        let coriolis: Vec<ExprId> = no_acceleration.iter().zip(&gravity).map(|(&a, &g)| pool.sub(a, g)).collect();
        Some(Lumped { pool, atom_base, names: base.names.clone(), mass_matrix, coriolis, gravity })
    }
}

/// Names of a lumped formula's atoms: the layout's, and the base parameters.
pub struct LumpedNames<'a> {
    /// The layout's names for everything else.
    pub inner: &'a dyn Names,
    /// The lumped dynamics.
    pub lumped: &'a Lumped,
}

impl Names for LumpedNames<'_> {
    fn parameter(&self, i: u32) -> String {
        self.inner.parameter(i)
    }
    fn coordinate(&self, i: u32) -> String {
        self.inner.coordinate(i)
    }
    fn external(&self, i: u32) -> String {
        match i.checked_sub(self.lumped.atom_base) {
            Some(j) if (j as usize) < self.lumped.names.len() => self.lumped.names[j as usize].clone(),
            _ => self.inner.external(i),
        }
    }
}
