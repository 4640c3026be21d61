//! Operation counts of emitted code, before and after sharing.
//!
//! Each composite node costs what its emitted Rust costs: `Add` one addition
//! (a subtraction when the right term is negated), `Mul` one multiplication —
//! except `±1 · x`, which is a sign — `Div` one division, `Sqrt` one square
//! root. Each coordinate whose sine or cosine is used costs one `sin_cos` call,
//! counted as 2 in `trig`. `flops` is `add + mul + div + sqrt` (trigonometric
//! calls are reported apart, as their cost is tens of flops).
//!
//! *After* CSE every reachable node is computed once. *Before* CSE is the cost
//! of the same roots written as trees, every use recomputed (what a naive
//! expansion emits), computed in `f64` because it can be astronomically large.

use super::Program;
use crate::expr::{ExprId, Func, Node, Pool};

/// Counts of floating-point operations.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct OpCounts {
    /// Additions and subtractions.
    pub add: f64,
    /// Multiplications.
    pub mul: f64,
    /// Divisions.
    pub div: f64,
    /// Square roots.
    pub sqrt: f64,
    /// Sines and cosines.
    pub trig: f64,
    /// Other function calls (`tanh`, `sign`).
    pub special: f64,
}

impl OpCounts {
    /// `add + mul + div + sqrt`.
    pub fn flops(&self) -> f64 {
        self.add + self.mul + self.div + self.sqrt
    }

    fn plus(self, o: OpCounts) -> OpCounts {
        OpCounts {
            add: self.add + o.add,
            mul: self.mul + o.mul,
            div: self.div + o.div,
            sqrt: self.sqrt + o.sqrt,
            trig: self.trig + o.trig,
            special: self.special + o.special,
        }
    }
}

fn own_cost(pool: &Pool, node: Node) -> OpCounts {
    let mut c = OpCounts::default();
    match node {
        Node::Add(..) => c.add = 1.0,
        Node::Mul(a, _) => {
            let sign = pool.as_const(a).is_some_and(|k| k == 1.0 || k == -1.0);
            if !sign {
                c.mul = 1.0;
            }
        }
        Node::Div(..) => c.div = 1.0,
        Node::Call(Func::Sqrt, _) => c.sqrt = 1.0,
        Node::Call(_, _) => c.special = 1.0,
        _ => {}
    }
    c
}

impl Program {
    /// Operations of the scheduled program (every node once; the nodes it
    /// reads as given cost nothing).
    pub fn op_counts(&self, pool: &Pool) -> OpCounts {
        let mut total = OpCounts { trig: 2.0 * self.trig.len() as f64, ..OpCounts::default() };
        for &id in self.nodes() {
            if self.stops().binary_search(&id).is_err() {
                total = total.plus(own_cost(pool, pool.node(id)));
            }
        }
        total
    }

    /// The longest chain of dependent operations from the inputs (the nodes
    /// read as given, `sin`/`cos` and the variables count 0) to a root: what
    /// bounds the program's time on a core that overlaps independent
    /// operations, whatever their number.
    pub fn critical_path(&self, pool: &Pool) -> usize {
        let mut depth = vec![0usize; pool.len()];
        for &id in self.nodes() {
            if self.stops().binary_search(&id).is_ok() {
                continue;
            }
            let node = pool.node(id);
            let own = own_cost(pool, node);
            let d = node.children().map(|c| depth[c.index()]).max().unwrap_or(0);
            depth[id.index()] = d + usize::from(own.flops() + own.special > 0.0);
        }
        self.roots.iter().map(|r| depth[r.index()]).max().unwrap_or(0)
    }

    /// Operations of the roots written as trees, every shared use recomputed.
    pub fn op_counts_without_sharing(&self, pool: &Pool) -> OpCounts {
        trees_above(pool, &self.roots, self.stops())
    }
}

/// Operations of `roots` as expanded trees.
pub fn tree_counts(pool: &Pool, roots: &[ExprId]) -> OpCounts {
    trees_above(pool, roots, &[])
}

/// Operations of `roots` as expanded trees, the `stops` (ascending) free.
fn trees_above(pool: &Pool, roots: &[ExprId], stops: &[ExprId]) -> OpCounts {
    let is_stop = |id: ExprId| stops.binary_search(&id).is_ok();
    let mut cost = vec![OpCounts::default(); pool.len()];
    for id in pool.reachable_above(roots.iter().copied(), &is_stop) {
        if is_stop(id) {
            continue;
        }
        let node = pool.node(id);
        let mut c = own_cost(pool, node);
        if let Node::Sin(_) | Node::Cos(_) = node {
            c.trig = 1.0;
        }
        for ch in node.children() {
            c = c.plus(cost[ch.index()]);
        }
        cost[id.index()] = c;
    }
    roots.iter().fold(OpCounts::default(), |acc, r| acc.plus(cost[r.index()]))
}
