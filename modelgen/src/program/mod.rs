//! Scheduling: expression roots → a straight-line program with shared
//! subexpressions bound once.
//!
//! Hash-consing already made every equal subterm one node, so common
//! subexpression elimination reduces to deciding which nodes get a `let`:
//! every composite node used more than once among the roots, and every root
//! itself. Single-use nodes are written inline in their only user, up to a
//! nesting depth, past which they are bound too (deep nesting slows rustc).
//! Bound nodes are listed in id order, which is a topological order.

mod stats;

pub use stats::{tree_counts, OpCounts};

use crate::expr::{ExprId, Node, Pool};

/// Inline nesting depth past which a single-use node gets its own `let`.
const MAX_INLINE_DEPTH: usize = 6;

/// A scheduled straight-line program over one pool.
#[derive(Debug, Clone)]
pub struct Program {
    /// The output expressions, in output order.
    pub roots: Vec<ExprId>,
    /// Nodes bound to `let` temporaries, in evaluation order.
    pub lets: Vec<ExprId>,
    /// Coordinates whose `sin`/`cos` the program uses, ascending.
    pub trig: Vec<u32>,
    bound: Vec<bool>,
}

impl Program {
    /// Schedules `roots`.
    pub fn schedule(pool: &Pool, roots: &[ExprId]) -> Program {
        let order = pool.reachable(roots.iter().copied());
        let mut uses = vec![0u32; pool.len()];
        for &id in &order {
            for c in pool.node(id).children() {
                uses[c.index()] += 1;
            }
        }
        for r in roots {
            uses[r.index()] += 2;
        }
        let mut bound = vec![false; pool.len()];
        let mut depth = vec![0usize; pool.len()];
        let mut trig = Vec::new();
        for &id in &order {
            let node = pool.node(id);
            match node {
                Node::Sin(i) | Node::Cos(i) => trig.push(i),
                _ => {}
            }
            if node.is_leaf() {
                continue;
            }
            let d = 1 + node.children().map(|c| depth[c.index()]).max().unwrap_or(0);
            if uses[id.index()] > 1 || d > MAX_INLINE_DEPTH {
                bound[id.index()] = true;
                depth[id.index()] = 0;
            } else {
                depth[id.index()] = d;
            }
        }
        trig.sort_unstable();
        trig.dedup();
        let lets = order.into_iter().filter(|id| bound[id.index()]).collect();
        Program { roots: roots.to_vec(), lets, trig, bound }
    }

    /// True when `id` is written as a `let` temporary rather than inline.
    pub fn is_bound(&self, id: ExprId) -> bool {
        self.bound.get(id.index()).copied().unwrap_or(false)
    }
}
