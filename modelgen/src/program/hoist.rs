//! Hoisting parameter-only work out of the per-call programs.
//!
//! With symbolic parameters a good share of a dynamics function depends on
//! the parameters alone: the lumped mass, first moment and inertia of every
//! rigid group about its origin, products of lengths, the constant parts of
//! offsets. A controller evaluates the same parameters thousands of times a
//! second, so the emitted `Prepared::new` computes those values once and the
//! `_with_trig` twins read them.
//!
//! A node is *parameter-only* when every leaf below it is a parameter or a
//! constant. The *slots* are the maximal composite parameter-only nodes that
//! a per-call program reaches (a parameter-only node whose user depends on
//! the state, or a root); the per-call program stops at them
//! ([`Program::schedule_above`]) and the hoist program computes all of them
//! from the parameters, sharing what they have in common.

use super::Program;
use crate::expr::{ExprId, Node, Pool, Var};

/// Whether each node (dense by id) depends on the parameters alone.
fn parameter_only(pool: &Pool) -> Vec<bool> {
    let mut only = vec![false; pool.len()];
    // Children come before parents in the arena, so one pass in id order.
    for i in 0..pool.len() {
        let node = pool.node(ExprId::from_index(i));
        only[i] = match node {
            Node::Const(_) | Node::Var(Var::Param(_)) => true,
            Node::Var(_) | Node::Sin(_) | Node::Cos(_) => false,
            _ => node.children().all(|c| only[c.index()]),
        };
    }
    only
}

/// The parameter-only values a set of per-call programs share.
#[derive(Debug, Clone)]
pub struct Hoist {
    /// The slots, ascending by id: what the per-call programs read.
    pub slots: Vec<ExprId>,
    /// Slot index per node, dense by id.
    slot: Vec<Option<u32>>,
    /// Computes every slot from the parameters (the slots are its roots).
    pub program: Program,
}

impl Hoist {
    /// The slots of the programs over each of `root_sets`.
    pub fn new(pool: &Pool, root_sets: &[Vec<ExprId>]) -> Hoist {
        let only = parameter_only(pool);
        let mut is_slot = vec![false; pool.len()];
        let mut seen = vec![false; pool.len()];
        let mut stack: Vec<ExprId> = root_sets.iter().flatten().copied().collect();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            let node = pool.node(id);
            if only[id.index()] {
                is_slot[id.index()] = !node.is_leaf();
            } else {
                stack.extend(node.children());
            }
        }
        let slots: Vec<ExprId> = (0..pool.len()).filter(|&i| is_slot[i]).map(ExprId::from_index).collect();
        let mut slot = vec![None; pool.len()];
        for (k, s) in slots.iter().enumerate() {
            slot[s.index()] = Some(k as u32);
        }
        let program = Program::schedule(pool, &slots);
        Hoist { slots, slot, program }
    }

    /// The slot index of `id`, if it is one.
    pub fn slot(&self, id: ExprId) -> Option<usize> {
        self.slot.get(id.index()).copied().flatten().map(|k| k as usize)
    }

    /// A per-call program over `roots` that reads the slots instead of computing them.
    pub fn per_call(&self, pool: &Pool, roots: &[ExprId]) -> Program {
        Program::schedule_above(pool, roots, &|id| self.slot(id).is_some())
    }

    /// The hoist program's `let`s (indices into `program.lets`) that compute
    /// the slots `per_call` reads: what the plain function, which takes the
    /// parameters, computes first.
    pub fn lets_for(&self, pool: &Pool, per_call: &Program) -> Vec<usize> {
        let needed = pool.reachable(per_call.stops().iter().copied());
        let mut want = vec![false; pool.len()];
        for id in needed {
            want[id.index()] = true;
        }
        (0..self.program.lets.len()).filter(|&k| want[self.program.lets[k].index()]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::{Convention, Layout};
    use crate::model::Model;

    fn serial() -> Model {
        let mut layout = Layout::default_layout();
        layout.convention = Convention::Serial;
        Model::new(&layout)
    }

    /// The roots of the emitted function `name` (gravity substituted).
    fn roots(model: &Model, name: &str) -> Vec<ExprId> {
        crate::program::catalog(model).into_iter().find(|f| f.name == name).expect("emitted").roots()
    }

    #[test]
    fn slots_are_the_maximal_parameter_only_nodes_a_program_reads() {
        let model = serial();
        let pool = &model.pool;
        let roots = roots(&model, "rigid_body_torque");
        let hoist = Hoist::new(pool, std::slice::from_ref(&roots));
        let only = parameter_only(pool);
        assert!(hoist.slots.len() > 20, "the lumped inertias of seven groups: {}", hoist.slots.len());
        for &s in &hoist.slots {
            assert!(only[s.index()] && !pool.node(s).is_leaf());
        }
        let per_call = hoist.per_call(pool, &roots);
        assert_eq!(per_call.stops(), &hoist.slots[..], "one program: it reads every slot");
        for &id in per_call.nodes() {
            let node = pool.node(id);
            if only[id.index()] && !node.is_leaf() {
                assert!(hoist.slot(id).is_some(), "parameter-only work left per call: {node:?}");
            } else if hoist.slot(id).is_none() {
                // Maximal: a slot's users depend on the state.
                assert!(!only[id.index()] || node.is_leaf());
            }
        }
        let full = Program::schedule(pool, &roots).op_counts(pool).flops();
        let split = per_call.op_counts(pool).flops() + hoist.program.op_counts(pool).flops();
        assert!(per_call.op_counts(pool).flops() < 0.8 * full, "{} of {full}", per_call.op_counts(pool).flops());
        assert!(split <= full + 1e-9, "hoisting adds no work: {split} vs {full}");
        // The plain program computes exactly the hoisted lets its per-call part reads.
        assert_eq!(hoist.lets_for(pool, &per_call).len(), hoist.program.lets.len());
    }

    #[test]
    fn folded_parameters_leave_nothing_to_hoist() {
        let mut layout = Layout::default_layout().with_folded_parameters(0);
        layout.convention = Convention::Serial;
        let model = Model::new(&layout);
        let hoist = Hoist::new(&model.pool, &[roots(&model, "rigid_body_torque")]);
        assert!(hoist.slots.is_empty(), "{} slots", hoist.slots.len());
    }
}
