//! The latency model the writer orders operands by.
//!
//! Rust evaluates `a + b + c` as `(a + b) + c` and never reassociates
//! floating-point sums, so the order the writer lists a sum's terms (and a
//! product's factors) in fixes the chain of dependent additions the CPU
//! waits on. The emitted recursions are latency-bound: a body's torque adds
//! a few long-known products to the one that arrives last from the child
//! body. The writer lists terms by the time they become available under this
//! model, earliest first, so that the latest joins the chain at its end.
//!
//! Times are in cycles of a typical x86-64 core (Zen 4, Golden Cove:
//! 3-cycle addition and multiplication, 13-cycle division). Inputs, constants,
//! `sin`/`cos` (computed before the body) and the values read from `Prepared`
//! are available at 0, in the plain functions too (they compute those first),
//! so that a plain function and its `_with_trig` twin order every sum alike
//! and give the same bits.

use super::expr::{Bindings, ExprWriter};
use crate::expr::{ExprId, Func, Pool};
use crate::program::Program;
use proc_macro2::TokenStream;

/// Latency of an addition or subtraction.
pub(super) const ADD: u32 = 3;
/// Latency of a multiplication.
pub(super) const MUL: u32 = 3;
/// Latency of a division.
pub(super) const DIV: u32 = 13;

/// Latency of a call.
pub(super) fn call(f: Func) -> u32 {
    match f {
        Func::Sqrt => 15,
        Func::Tanh => 40,
        Func::Sign => 2,
    }
}

/// Availability of `a ∘ b ∘ …` evaluated left to right over operands ready at
/// `times`, each operation taking `latency`.
pub(super) fn chain(times: impl IntoIterator<Item = u32>, latency: u32) -> u32 {
    let mut it = times.into_iter();
    let first = it.next().unwrap_or(0);
    it.fold(first, |acc, t| acc.max(t) + latency)
}

/// Binds each of `lets` (in id order) in `bound`, still unnamed, at the time
/// it becomes available over the bindings before it, and returns those times.
/// A let reads only lets of smaller id, so each is timed as the writer will
/// see it.
pub(super) fn time_lets(pool: &Pool, bound: &mut Bindings, lets: impl IntoIterator<Item = ExprId>) -> Vec<u32> {
    lets.into_iter()
        .map(|id| {
            let t = ExprWriter { pool, bound, params: &[], ext: &[], libm: false }.ready(id);
            bound.bind(id, TokenStream::new(), t);
            t
        })
        .collect()
}

/// Cycles until the last root of `program` is available, its operands
/// ordered as the writer orders them, with unbounded parallelism (so a lower
/// bound on a real core), `sin`/`cos` and the stops free.
pub fn program_latency(pool: &Pool, program: &Program) -> u32 {
    let mut bound = Bindings::new(pool.len());
    for &s in program.stops() {
        bound.bind(s, TokenStream::new(), 0);
    }
    time_lets(pool, &mut bound, program.lets.iter().copied());
    let writer = ExprWriter { pool, bound: &bound, params: &[], ext: &[], libm: false };
    program.roots.iter().map(|&r| writer.ready(r)).max().unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Var;

    #[test]
    fn the_latest_term_joins_the_sum_last() {
        let mut pool = Pool::default();
        let qd = |pool: &mut Pool, i| pool.var(Var::Qd(i));
        // Created first (smaller ids, so first in the pool's canonical order),
        // but ready last: three dependent multiplications.
        let mut deep = qd(&mut pool, 1);
        for i in 2..5 {
            let x = qd(&mut pool, i);
            deep = pool.mul(deep, x);
        }
        let (a, b, c, d) = (qd(&mut pool, 5), qd(&mut pool, 6), qd(&mut pool, 0), qd(&mut pool, 7));
        let (ab, cd) = (pool.mul(a, b), pool.mul(c, d));
        let sum = pool.sum(vec![deep, ab, cd]);
        let program = Program::schedule(&pool, &[sum]);
        // (a b + c d) + deep: both products at 3, their sum at 6, deep at 9, the total at 12;
        // deep first would give ((deep + a b) + c d) = 15.
        assert_eq!(program_latency(&pool, &program), 12);
        let bound = Bindings::new(pool.len());
        let w = ExprWriter { pool: &pool, bound: &bound, params: &[], ext: &[], libm: false };
        let text = w.definition(sum).to_string().replace(' ', "");
        assert!(text.ends_with("qd[1]*qd[2]*qd[3]*qd[4]"), "{text}");
    }

    #[test]
    fn chains_wait_for_their_latest_operand() {
        assert_eq!(chain([0, 0, 0], ADD), 6);
        assert_eq!(chain([0, 10], MUL), 13);
        assert_eq!(chain([7], ADD), 7);
    }
}
