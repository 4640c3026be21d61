//! The latency model the plan orders `let`s and operands by.
//!
//! Rust evaluates `a + b + c` as `(a + b) + c` and never reassociates
//! floating-point sums, so the order in which a sum's terms (and a product's
//! factors) are written fixes the chain of dependent additions the CPU waits
//! on. The emitted recursions are latency-bound: a body's torque adds a few
//! long-known products to the one that arrives last from the child body. The
//! writer lists terms by the time they become available under this model,
//! earliest first, so that the latest joins the chain at its end, and a
//! function's per-call `let`s are written in the order they become available.
//!
//! Times are in cycles of a typical x86-64 core (Zen 4, Golden Cove:
//! 3-cycle addition and multiplication, 13-cycle division). Inputs, constants,
//! `sin`/`cos` (computed before the body) and the values read from `Prepared`
//! are available at 0, in the plain functions too (they compute those first),
//! so that a plain function and its `_with_trig` twin order every sum alike
//! and give the same bits.
//!
//! [`Timing`] holds, per node, whether a function reads it by name (a `let`,
//! a `Prepared` slot, a batched `tanh`) and when it is available; the writer
//! (`emit`) flattens sums and products exactly as [`Timing::sum_terms`] and
//! [`Timing::product_parts`] do, so that the times here are the times of the
//! code as written.

use super::Program;
use crate::expr::{ExprId, Func, Node, Pool};

/// Latency of an addition or subtraction.
pub const ADD: u32 = 3;
/// Latency of a multiplication.
pub const MUL: u32 = 3;
/// Latency of a division.
pub const DIV: u32 = 13;

/// Latency of a call.
pub fn call(f: Func) -> u32 {
    match f {
        Func::Sqrt => 15,
        Func::Tanh => 40,
        Func::Sign => 2,
    }
}

/// Availability of `a ∘ b ∘ …` evaluated left to right over operands ready at
/// `times`, each operation taking `latency`.
pub fn chain(times: impl IntoIterator<Item = u32>, latency: u32) -> u32 {
    let mut it = times.into_iter();
    let first = it.next().unwrap_or(0);
    it.fold(first, |acc, t| acc.max(t) + latency)
}

/// Which nodes a function reads by name, and when each node is available;
/// dense by id over one pool.
#[derive(Debug, Clone)]
pub struct Timing {
    bound: Vec<bool>,
    ready: Vec<u32>,
}

impl Timing {
    /// No node bound, over a pool of `len` nodes.
    pub fn new(len: usize) -> Timing {
        Timing { bound: vec![false; len], ready: vec![0; len] }
    }

    /// Reads `id` by name, available at `ready`.
    pub fn bind(&mut self, id: ExprId, ready: u32) {
        self.bound[id.index()] = true;
        self.ready[id.index()] = ready;
    }

    /// Whether `id` is read by name (else it is written inline in its user).
    pub fn is_bound(&self, id: ExprId) -> bool {
        self.bound[id.index()]
    }

    /// When `id`, as the writer writes it, becomes available: recorded for a
    /// bound node, computed over the written operations for an inline one.
    pub fn ready(&self, pool: &Pool, id: ExprId) -> u32 {
        if self.is_bound(id) {
            return self.ready[id.index()];
        }
        match pool.node(id) {
            Node::Add(..) => {
                let mut times: Vec<u32> = self.sum_terms(pool, id).into_iter().map(|t| self.ready(pool, t)).collect();
                times.sort_unstable();
                chain(times, ADD)
            }
            Node::Mul(..) => {
                let (c, factors) = self.product_parts(pool, id);
                let mut times: Vec<u32> = factors.into_iter().map(|f| self.ready(pool, f)).collect();
                times.sort_unstable();
                if c.abs() != 1.0 {
                    times.insert(0, 0);
                }
                chain(times, MUL)
            }
            Node::Div(a, b) => self.ready(pool, a).max(self.ready(pool, b)) + DIV,
            Node::Call(f, a) => self.ready(pool, a) + call(f),
            _ => 0,
        }
    }

    /// `items` stably sorted by when they become available, earliest first.
    pub fn by_ready(&self, pool: &Pool, items: &mut [ExprId]) {
        items.sort_by_cached_key(|&t| self.ready(pool, t));
    }

    /// The terms of the flattened sum `id` (down to bound nodes), in pool order.
    pub fn sum_terms(&self, pool: &Pool, id: ExprId) -> Vec<ExprId> {
        let mut terms = Vec::new();
        let mut stack = vec![id];
        while let Some(e) = stack.pop() {
            match pool.node(e) {
                Node::Add(a, b) if e == id || !self.is_bound(e) => {
                    stack.push(b);
                    stack.push(a);
                }
                _ => terms.push(e),
            }
        }
        terms
    }

    /// Coefficient and factors of the flattened product `id` (down to bound
    /// nodes; a non-product is `1 · id`).
    pub fn product_parts(&self, pool: &Pool, id: ExprId) -> (f64, Vec<ExprId>) {
        let mut factors = Vec::new();
        let mut c = 1.0;
        let mut stack = vec![id];
        while let Some(e) = stack.pop() {
            match pool.node(e) {
                Node::Mul(a, b) if e == id || !self.is_bound(e) => {
                    stack.push(b);
                    stack.push(a);
                }
                Node::Const(bits) if !self.is_bound(e) => c *= f64::from_bits(bits),
                _ => factors.push(e),
            }
        }
        (c, factors)
    }

    /// Binds each of `lets` (a topological order, e.g. ascending ids) at the
    /// time it becomes available over the bindings before it, and returns
    /// those times.
    pub fn time_lets(&mut self, pool: &Pool, lets: impl IntoIterator<Item = ExprId>) -> Vec<u32> {
        lets.into_iter()
            .map(|id| {
                let t = self.ready(pool, id);
                self.bind(id, t);
                t
            })
            .collect()
    }
}

/// Cycles until the last root of `program` is available, its operands
/// ordered as the writer orders them, with unbounded parallelism (so a lower
/// bound on a real core), `sin`/`cos` and the stops free.
pub fn program_latency(pool: &Pool, program: &Program) -> u32 {
    let mut timing = Timing::new(pool.len());
    for &s in program.stops() {
        timing.bind(s, 0);
    }
    timing.time_lets(pool, program.lets.iter().copied());
    program.roots.iter().map(|&r| timing.ready(pool, r)).max().unwrap_or(0)
}

/// `qd1 qd2 qd3 qd4 + qd5 qd6 + qd0 qd7` and its first term, which is
/// created first (smaller ids, so first in the pool's canonical order) but
/// ready last (three dependent multiplications): the test case of the
/// latency order, here and in the writer's tests.
#[cfg(test)]
pub(crate) fn late_term_sum(pool: &mut Pool) -> (ExprId, ExprId) {
    let qd = |pool: &mut Pool, i| pool.var(crate::expr::Var::Qd(i));
    let mut deep = qd(pool, 1);
    for i in 2..5 {
        let x = qd(pool, i);
        deep = pool.mul(deep, x);
    }
    let (a, b, c, d) = (qd(pool, 5), qd(pool, 6), qd(pool, 0), qd(pool, 7));
    let (ab, cd) = (pool.mul(a, b), pool.mul(c, d));
    (pool.sum(vec![deep, ab, cd]), deep)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_latest_term_joins_the_sum_last() {
        let mut pool = Pool::default();
        let (sum, deep) = late_term_sum(&mut pool);
        let program = Program::schedule(&pool, &[sum]);
        // (a b + c d) + deep: both products at 3, their sum at 6, deep at 9, the total at 12;
        // deep first would give ((deep + a b) + c d) = 15.
        assert_eq!(program_latency(&pool, &program), 12);
        let timing = Timing::new(pool.len());
        let mut terms = timing.sum_terms(&pool, sum);
        timing.by_ready(&pool, &mut terms);
        assert_eq!(terms.last(), Some(&deep), "the deep product is listed last");
    }

    #[test]
    fn chains_wait_for_their_latest_operand() {
        assert_eq!(chain([0, 0, 0], ADD), 6);
        assert_eq!(chain([0, 10], MUL), 13);
        assert_eq!(chain([7], ADD), 7);
    }
}
