//! The plan: every decision about what a model's module computes and in
//! which order, as data, before a token is written.
//!
//! [`plan`] takes the [`catalog`](super::catalog) of functions and, for each,
//! - schedules its per-call [`Program`] (the `let`s that share its
//!   subexpressions); a function with a `_with_trig` twin reads the
//!   parameter-only values of the module's [`Hoist`] (the emitted
//!   `Prepared`) instead of computing them, and its plain form computes the
//!   hoisted `let`s it needs first ([`FunctionPlan::hoisted`]);
//! - picks the `tanh` calls computed together in one `tanh_all`
//!   ([`tanh_batch`](super::tanh_batch));
//! - times every value under the [`latency`](super::latency) model and puts
//!   the per-call `let`s in the order they become available (a topological
//!   order, so that work that does not wait on the sines or on child bodies
//!   comes first).
//!
//! `emit` writes a [`Plan`]; `modelgen stats` reads one. A plain function and
//! its twin run the same per-call lets in the same order with the same
//! operand order, so they give the same bits.

use super::catalog::{catalog, Function};
use super::latency::{self, Timing};
use super::stats::OpCounts;
use super::{pressure, tanh_batch, Hoist, Program};
use crate::expr::ExprId;
use crate::model::Model;

/// Everything `emit` writes for one model.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The functions, in emission order.
    pub functions: Vec<FunctionPlan>,
    /// The parameter-only values the twins read from `Prepared`.
    pub hoist: Hoist,
    /// Every `let` of the hoist program timed in id order (`Prepared::new`
    /// writes them in that order, and so do the plain functions).
    pub hoist_timing: Timing,
}

/// One function of the catalog, planned.
#[derive(Debug, Clone)]
pub struct FunctionPlan {
    /// The catalog entry: name, inputs, outputs.
    pub function: Function,
    /// The per-call program; with a twin, it reads the hoist's slots as given.
    pub program: Program,
    /// With a twin: the hoist program's `let`s (indices into
    /// `hoist.program.lets`) that the plain function computes first.
    pub hoisted: Vec<usize>,
    /// The `tanh` nodes computed in one batch before the per-call `let`s.
    pub tanh_batch: Vec<ExprId>,
    /// The per-call `let`s in the order they are written (batched `tanh`s
    /// excluded).
    pub lets: Vec<ExprId>,
    /// The per-call bindings: stops at 0, the batch after its arguments,
    /// each let when it becomes available.
    pub timing: Timing,
    /// What the plain function runs (its hoisted lets included).
    pub plain_counts: OpCounts,
    /// What the per-call program runs (the twin's cost, without sin/cos).
    pub per_call_counts: OpCounts,
    /// Modeled cycles until the last output is available (per-call program).
    pub latency: u32,
}

impl FunctionPlan {
    /// Whether a `_with_trig` twin is emitted.
    pub fn twinned(&self) -> bool {
        self.function.with_trig
    }
}

/// Plans every function of `model`'s catalog.
pub fn plan(model: &Model) -> Plan {
    plan_only(model, |_| true)
}

/// [`plan`] of only the catalog functions `keep` accepts (by name): the
/// hoist (`Prepared`) then holds only what their twins read.
pub fn plan_only(model: &Model, keep: impl Fn(&str) -> bool) -> Plan {
    let pool = &model.pool;
    let functions: Vec<Function> = catalog(model).into_iter().filter(|f| keep(f.name)).collect();
    let twinned: Vec<Vec<ExprId>> = functions.iter().filter(|f| f.with_trig).map(Function::roots).collect();
    let hoist = Hoist::new(pool, &twinned);
    let mut hoist_timing = Timing::new(pool.len());
    hoist_timing.time_lets(pool, hoist.program.lets.iter().copied());
    let functions = on_two_threads(functions, |f| plan_function(model, &hoist, f));
    Plan { functions, hoist, hoist_timing }
}

/// `items` mapped by `f` on two threads, each taking the next item as it
/// finishes one (functions are planned independently of each other), in
/// the order of `items` whichever thread planned what.
fn on_two_threads<T: Send, R: Send>(items: Vec<T>, f: impl Fn(T) -> R + Sync) -> Vec<R> {
    let queue = std::sync::Mutex::new(items.into_iter().enumerate());
    let worker = || {
        let mut done = Vec::new();
        loop {
            let next = queue.lock().expect("no planning thread panicked").next();
            match next {
                Some((k, item)) => done.push((k, f(item))),
                None => return done,
            }
        }
    };
    let (mut done, other) = std::thread::scope(|s| {
        let second = s.spawn(worker);
        let first = worker();
        (first, second.join().expect("planning on the second thread"))
    });
    done.extend(other);
    done.sort_unstable_by_key(|&(k, _)| k);
    done.into_iter().map(|(_, r)| r).collect()
}

fn plan_function(model: &Model, hoist: &Hoist, function: Function) -> FunctionPlan {
    let pool = &model.pool;
    let roots = function.roots();
    let (program, hoisted, plain_counts) = if function.with_trig {
        let program = hoist.per_call(pool, &roots);
        let hoisted = hoist.lets_for(pool, &program);
        // The plain function computes the slots it reads too.
        let counts = Program::schedule(pool, &roots).op_counts(pool);
        (program, hoisted, counts)
    } else {
        let program = Program::schedule(pool, &roots);
        let counts = program.op_counts(pool);
        (program, Vec::new(), counts)
    };
    let per_call_counts = program.op_counts(pool);
    let tanh_batch = tanh_batch::batchable(pool, &program);
    let mut timing = Timing::new(pool.len());
    for &s in program.stops() {
        timing.bind(s, 0);
    }
    if !tanh_batch.is_empty() {
        let ready = tanh_batch::ready(pool, &timing, &tanh_batch);
        for &t in &tanh_batch {
            timing.bind(t, ready);
        }
    }
    let lets: Vec<ExprId> = program.lets.iter().copied().filter(|&id| !timing.is_bound(id)).collect();
    let ready = timing.time_lets(pool, lets.iter().copied());
    // Ties keep id order; each value is ready after its operands, so this is topological.
    let mut order: Vec<usize> = (0..lets.len()).collect();
    order.sort_by_key(|&i| (ready[i], i));
    let by_ready: Vec<ExprId> = order.into_iter().map(|i| lets[i]).collect();
    let lets = less_pressure(model, &function, &timing, &lets, by_ready);
    let latency = program.roots.iter().map(|&r| timing.ready(pool, r)).max().unwrap_or(0);
    FunctionPlan { function, program, hoisted, tanh_batch, lets, timing, plain_counts, per_call_counts, latency }
}

/// `by_ready`, or where it keeps more than [`pressure::SPILLING_PEAK`]
/// values alive, the depth-first order of `lets` (outputs column by column)
/// if that keeps at most half as many (see `pressure`: below that, the
/// latency order's overlap of the recursions was worth more than the spills
/// it saves, measured on the serial arm).
fn less_pressure(
    model: &Model,
    function: &Function,
    timing: &Timing,
    lets: &[ExprId],
    by_ready: Vec<ExprId>,
) -> Vec<ExprId> {
    let pool = &model.pool;
    let reads = pressure::Reads::new(pool, timing, lets);
    let peak = reads.live_peak(&by_ready);
    if peak <= pressure::SPILLING_PEAK {
        return by_ready;
    }
    let outputs: Vec<_> = function.outputs.iter().map(|o| (o.shape, o.roots.as_slice())).collect();
    let deep = reads.depth_first(pool, timing, &pressure::column_major(&outputs));
    let deep_peak = reads.live_peak(&deep);
    if 2 * deep_peak <= peak {
        deep
    } else {
        by_ready
    }
}

/// [`latency::program_latency`] of the hoist program (what `Prepared::new` waits).
pub fn prepared_latency(model: &Model, plan: &Plan) -> u32 {
    latency::program_latency(&model.pool, &plan.hoist.program)
}
