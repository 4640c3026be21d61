//! Which `tanh` calls of a function are computed together.
//!
//! The smooth Coulomb law of eq. (18) takes `tanh(q̇_i / v)` per joint. Each
//! `tanh_fast` is a polynomial, an exponent and a division; written inline,
//! seven of them are seven scalar chains, and the division unit serializes
//! them. Their arguments read only the inputs and parameters, so a function
//! computes them first, in one vectorizable `tanh_all` (the same bits as
//! `tanh_fast` lane by lane, see `emit/verbatim/elementary.rs`), and reads
//! `tanh[k]` after: the absolute robot's eq. (18) inverse dynamics 93 → 60 ns
//! native, 104 → 66 ns on a baseline build (twin alone, `--bench rounds`).

use super::latency::{self, Timing};
use super::Program;
use crate::expr::{ExprId, Func, Node, Pool};

/// The `tanh` nodes of `program` whose arguments read no per-call `let`
/// (only inputs, parameters and the program's stops), ascending; empty when
/// fewer than two, which gain nothing from a batch.
pub fn batchable(pool: &Pool, program: &Program) -> Vec<ExprId> {
    let is_stop = |id: ExprId| program.stops().binary_search(&id).is_ok();
    let batch: Vec<ExprId> = program
        .nodes()
        .iter()
        .copied()
        .filter(|&id| !is_stop(id))
        .filter(|&id| match pool.node(id) {
            Node::Call(Func::Tanh, arg) => {
                pool.reachable_above([arg], &is_stop).into_iter().all(|n| is_stop(n) || !program.is_bound(n))
            }
            _ => false,
        })
        .collect();
    if batch.len() < 2 {
        Vec::new()
    } else {
        batch
    }
}

/// The argument of each `tanh` node of `batch`.
pub fn arguments(pool: &Pool, batch: &[ExprId]) -> Vec<ExprId> {
    batch
        .iter()
        .map(|&t| match pool.node(t) {
            Node::Call(Func::Tanh, arg) => arg,
            _ => unreachable!("a batch holds tanh calls only"),
        })
        .collect()
}

/// When the batch's values are available under `timing`: after its latest
/// argument, one `tanh` later.
pub fn ready(pool: &Pool, timing: &Timing, batch: &[ExprId]) -> u32 {
    arguments(pool, batch).iter().map(|&a| timing.ready(pool, a)).max().unwrap_or(0) + latency::call(Func::Tanh)
}
