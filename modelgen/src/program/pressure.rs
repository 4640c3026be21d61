//! Register pressure: the order of a function's `let`s that keeps few values
//! alive at once, for functions with many outputs.
//!
//! The plan writes `let`s in the order they become available under the
//! [`latency`](super::latency) model, which is what the recursions want: a
//! body's torque waits on its child's, and work that does not wait comes
//! first. A function with hundreds of outputs (the regressor: one entry per
//! joint and standard parameter) has no such chain, and in that order it
//! computes every early value of every column first: hundreds of them are
//! alive at once, far more than the sixteen vector registers of x86-64, and
//! the compiler spills and reloads them (the serial arm's regressor: 716
//! stores and 1,266 loads of spill slots in 4,866 instructions). rustc's
//! backend keeps the written order of a long straight-line block nearly as
//! written, so the order is ours to choose.
//!
//! [`Reads::depth_first`] writes the outputs one by one, each after the `let`s it
//! needs that are not written yet (children in id order), so that a value
//! dies soon after it is made. Which output comes first matters: the
//! regressor's columns share a body's kinematics, so column by column (all
//! joints of one parameter) keeps 41 values alive at the peak where row by
//! row keeps 239 and the latency order 293. [`Reads::live_peak`] measures an order;
//! `plan` keeps the latency order unless its peak is past
//! [`SPILLING_PEAK`] and a depth-first order's is at most half of it.
//! Measured on the serial arm (same run, min of 300 samples of 1,000 calls),
//! depth first made the regressors 7–13 % faster, the Coriolis matrix 4 %,
//! and made the latency-bound `accelerations` (peak 97 → 53) 17 % slower:
//! hence the factor of two.
//!
//! Only the order of the `let`s changes, never an operand order (the sums are
//! flattened and ordered by the same [`Timing`]), so every value is the same
//! bits in either order.

use super::latency::Timing;
use super::Shape;
use crate::expr::{ExprId, Pool};
use std::collections::HashMap;

/// Values alive at once past which the latency order is given up for a
/// depth-first one: about three times the sixteen vector registers (the
/// recursions peak near 30 to 40 and stay in the latency order).
pub const SPILLING_PEAK: usize = 48;

/// The `let`s that the written definition of `id` reads by name: its
/// children, through the ones written inline.
fn read_names(pool: &Pool, timing: &Timing, id: ExprId, out: &mut Vec<ExprId>) {
    let mut stack: Vec<ExprId> = pool.node(id).children().collect();
    while let Some(c) = stack.pop() {
        if timing.is_bound(c) {
            out.push(c);
        } else {
            stack.extend(pool.node(c).children());
        }
    }
}

/// Which `let`s each of a function's `let`s reads, built once per function
/// and shared by [`Reads::live_peak`] and [`Reads::depth_first`].
pub struct Reads<'a> {
    lets: &'a [ExprId],
    /// Position in `lets` of each `let` (a map: a function has hundreds of
    /// `let`s, the pool tens of thousands of nodes).
    position: HashMap<ExprId, usize>,
    /// For every `let` (by position), the positions of the `let`s it reads, each once.
    reads: Vec<Vec<usize>>,
}

impl<'a> Reads<'a> {
    /// The reads of `lets`, bound as `timing` binds them.
    pub fn new(pool: &Pool, timing: &Timing, lets: &'a [ExprId]) -> Reads<'a> {
        let position: HashMap<ExprId, usize> = lets.iter().enumerate().map(|(k, &id)| (id, k)).collect();
        let mut buffer = Vec::new();
        let reads = lets
            .iter()
            .map(|&id| {
                buffer.clear();
                read_names(pool, timing, id, &mut buffer);
                let mut list: Vec<usize> = buffer.iter().filter_map(|c| position.get(c).copied()).collect();
                list.sort_unstable();
                list.dedup();
                list
            })
            .collect();
        Reads { lets, position, reads }
    }

    /// The most `let` values alive at once when `order` (a permutation of
    /// the `let`s) is written: a value lives from its `let` to its last
    /// reader among the `let`s; an output is stored as soon as it is made
    /// (the compiler sinks the stores), so being an output does not keep a
    /// value alive.
    pub fn live_peak(&self, order: &[ExprId]) -> usize {
        let mut remaining = vec![0usize; self.lets.len()];
        for list in &self.reads {
            for &r in list {
                remaining[r] += 1;
            }
        }
        let (mut alive, mut peak) = (0usize, 0usize);
        for id in order {
            let k = self.position[id];
            for &r in &self.reads[k] {
                remaining[r] -= 1;
                if remaining[r] == 0 {
                    alive -= 1;
                }
            }
            if remaining[k] > 0 {
                alive += 1;
            }
            peak = peak.max(alive);
        }
        peak
    }

    /// The `let`s written output by output in `outputs` order, each output
    /// after the `let`s it needs that are not written yet, depth first,
    /// children in id order; `let`s no output needs (none, in a scheduled
    /// program) last.
    pub fn depth_first(&self, pool: &Pool, timing: &Timing, outputs: &[ExprId]) -> Vec<ExprId> {
        let mut written = vec![false; self.lets.len()];
        let mut order = Vec::with_capacity(self.lets.len());
        let mut visit = |k: usize| {
            let mut stack = vec![(k, false)];
            while let Some((k, children_done)) = stack.pop() {
                if written[k] {
                    continue;
                }
                if children_done {
                    written[k] = true;
                    order.push(self.lets[k]);
                    continue;
                }
                stack.push((k, true));
                stack.extend(self.reads[k].iter().rev().filter(|&&r| !written[r]).map(|&r| (r, false)));
            }
        };
        let mut ids = Vec::new();
        for root in outputs {
            match self.position.get(root) {
                Some(&k) => visit(k),
                None => {
                    // An output written inline (or a leaf): the lets it reads.
                    ids.clear();
                    read_names(pool, timing, *root, &mut ids);
                    let mut ks: Vec<usize> = ids.iter().filter_map(|c| self.position.get(c).copied()).collect();
                    ks.sort_unstable();
                    ks.into_iter().for_each(&mut visit);
                }
            }
        }
        (0..self.lets.len()).for_each(visit);
        order
    }
}

/// The roots of outputs of `shapes`, matrices column by column (all rows of
/// one column, then the next), everything else as listed.
pub fn column_major(outputs: &[(Shape, &[ExprId])]) -> Vec<ExprId> {
    let mut roots = Vec::new();
    for &(shape, ids) in outputs {
        match shape {
            Shape::Matrix(rows, cols) => {
                for c in 0..cols {
                    roots.extend((0..rows).map(|r| ids[r * cols + c]));
                }
            }
            _ => roots.extend_from_slice(ids),
        }
    }
    roots
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Var;
    use crate::program::Program;

    /// Two independent chains written interleaved by availability keep both
    /// alive; depth first keeps one.
    #[test]
    fn depth_first_keeps_fewer_values_alive() {
        let mut pool = Pool::default();
        let mut roots = Vec::new();
        for chain in 0..2u32 {
            let mut x = pool.var(Var::Qd(chain));
            let mut users = Vec::new();
            for k in 0..4u32 {
                let y = pool.var(Var::Q(k + 4 * chain));
                x = pool.mul(x, y);
                // Each step is read twice, so it gets a let.
                let z = pool.var(Var::Qdd(k + 4 * chain));
                users.push(pool.add(x, z));
            }
            roots.extend(users);
        }
        let program = Program::schedule(&pool, &roots);
        let mut timing = Timing::new(pool.len());
        let ready = timing.time_lets(&pool, program.lets.iter().copied());
        let mut by_ready: Vec<usize> = (0..program.lets.len()).collect();
        by_ready.sort_by_key(|&i| (ready[i], i));
        let latency: Vec<ExprId> = by_ready.into_iter().map(|i| program.lets[i]).collect();
        let reads = Reads::new(&pool, &timing, &program.lets);
        let deep = reads.depth_first(&pool, &timing, &roots);
        assert_eq!(deep.len(), program.lets.len());
        let (a, b) = (reads.live_peak(&latency), reads.live_peak(&deep));
        assert!(b < a, "depth first {b}, latency order {a}");
        // Topological: every let after the lets it reads.
        let at: HashMap<ExprId, usize> = deep.iter().enumerate().map(|(k, &id)| (id, k)).collect();
        for (k, list) in reads.reads.iter().enumerate() {
            for &r in list {
                assert!(at[&program.lets[r]] < at[&program.lets[k]]);
            }
        }
    }

    #[test]
    fn matrices_go_column_by_column() {
        let mut pool = Pool::default();
        let ids: Vec<ExprId> = (0..6).map(|k| pool.var(Var::Q(k))).collect();
        let order = column_major(&[(Shape::Matrix(2, 3), &ids), (Shape::Vector(2), &ids[..2])]);
        let expected = [0, 3, 1, 4, 2, 5, 0, 1].map(|k| ids[k]);
        assert_eq!(order, expected);
    }
}
