//! Scheduling: expression roots → a straight-line program with shared
//! subexpressions bound once.
//!
//! Hash-consing already made every equal subterm one node, so common
//! subexpression elimination reduces to deciding which nodes get a `let`:
//! every composite node used more than once among the roots, and every root
//! itself. Single-use nodes are written inline in their only user, up to a
//! nesting depth, past which they are bound too (deep nesting slows rustc).
//! Bound nodes are listed in id order, which is a topological order.
//!
//! This folder is the planning stage between the symbolic [`Model`](crate::Model)
//! and the writer (`emit`): the [`catalog`](mod@catalog) of functions, [`Program`]
//! scheduling, hoisting parameter-only work ([`Hoist`]), the [`tanh_batch`],
//! the [`latency`] model, the order that keeps register [`pressure`] low, and
//! the [`plan`](plan()) that puts them together as data.

pub mod catalog;
mod hoist;
pub mod latency;
mod plan;
pub mod pressure;
mod stats;
pub mod tanh_batch;

pub use catalog::{catalog, Function, Inputs, Output, Shape, WITH_TRIG_SUFFIX};
pub use hoist::Hoist;
pub use latency::{program_latency, Timing};
pub use plan::{plan, plan_only, prepared_latency, FunctionPlan, Plan};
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
    /// Nodes the program reads as given instead of computing (see
    /// [`Program::schedule_above`]), ascending.
    stops: Vec<ExprId>,
    /// Every node the program reaches, stops included, ascending.
    nodes: Vec<ExprId>,
}

impl Program {
    /// Schedules `roots`.
    pub fn schedule(pool: &Pool, roots: &[ExprId]) -> Program {
        Program::schedule_above(pool, roots, &|_| false)
    }

    /// Schedules `roots`, reading every node where `stop` holds as given, like
    /// a leaf (the writer names it; see `Hoist`).
    pub fn schedule_above(pool: &Pool, roots: &[ExprId], stop: &dyn Fn(ExprId) -> bool) -> Program {
        let order = pool.reachable_above(roots.iter().copied(), stop);
        let stops: Vec<ExprId> = order.iter().copied().filter(|&id| stop(id)).collect();
        let mut is_stop = vec![false; pool.len()];
        for s in &stops {
            is_stop[s.index()] = true;
        }
        let mut uses = vec![0u32; pool.len()];
        for &id in order.iter().filter(|id| !is_stop[id.index()]) {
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
            if node.is_leaf() || is_stop[id.index()] {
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
        let lets = order.iter().copied().filter(|id| bound[id.index()]).collect();
        Program { roots: roots.to_vec(), lets, trig, bound, stops, nodes: order }
    }

    /// The nodes read as given, ascending.
    pub fn stops(&self) -> &[ExprId] {
        &self.stops
    }

    /// Every node the program reaches (its stops included), ascending.
    pub fn nodes(&self) -> &[ExprId] {
        &self.nodes
    }

    /// True when `id` is written as a `let` temporary rather than inline.
    pub fn is_bound(&self, id: ExprId) -> bool {
        self.bound.get(id.index()).copied().unwrap_or(false)
    }
}
