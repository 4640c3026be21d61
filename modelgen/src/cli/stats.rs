//! `modelgen stats`: per emitted function (`_with_trig` twins included, which
//! cost their plain function's flops without its sin/cos and without the
//! parameter-only values they read from `Prepared`; `Prepared::new` is the row
//! `prepared_new`), operation counts before and after sharing, plus
//! generation time and expression-node counts.

use super::{Failure, LayoutArgs};
use clap::ValueEnum;
use modelgen::program::Program;
use modelgen::Model;
use serde_json::{json, Map};
use std::time::Instant;

#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
pub(crate) enum Format {
    Text,
    Json,
}

#[derive(clap::Args)]
pub(crate) struct StatsArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
}

pub(crate) fn run(args: &StatsArgs) -> Result<(), Failure> {
    let start = Instant::now();
    let layout = args.layout.load()?;
    let model = Model::try_new(&layout, &modelgen::Limits::default())?;
    let plan = modelgen::program::plan(&model);
    let code = modelgen::emit::write_file(&model, &Default::default(), &plan);
    let seconds = start.elapsed().as_secs_f64();
    let mut functions = Map::new();
    // `reads_trig`: false for the twins, which take their sines and cosines from a `JointTrig`.
    let row = |program: &Program, reads_trig: bool, latency: u32| {
        let (after, before) = (program.op_counts(&model.pool), program.op_counts_without_sharing(&model.pool));
        let trig = if reads_trig { after.trig } else { 0.0 };
        json!({
            "add": after.add, "mul": after.mul, "div": after.div, "trig": trig, "sqrt": after.sqrt,
            "flops": after.flops(),
            "before_cse": {"add": before.add, "mul": before.mul, "div": before.div, "trig": before.trig, "sqrt": before.sqrt, "flops": before.flops()},
            "lets": program.lets.len(),
            "critical_path": program.critical_path(&model.pool),
            "latency_cycles": latency,
        })
    };
    for f in &plan.functions {
        // The plain function runs its whole program (hoisted values included).
        let whole = Program::schedule(&model.pool, &f.function.roots());
        let latency = modelgen::program::program_latency(&model.pool, &whole);
        functions.insert(f.function.name.to_string(), row(&whole, true, latency));
        // The twin over a precomputed `JointTrig` and `Prepared`: the same code
        // without its sin/cos calls and its parameter-only values.
        if let Some(twin) = f.function.trig_name() {
            functions.insert(twin, row(&f.program, false, f.latency));
        }
    }
    functions.insert(
        "prepared_new".into(),
        row(&plan.hoist.program, false, modelgen::program::prepared_latency(&model, &plan)),
    );
    let out = json!({
        "layout": layout.name,
        "dof": layout.dof(),
        "generation_seconds": seconds,
        "expression_nodes": model.node_count(),
        "emitted_lines": code.lines().count(),
        "functions": functions,
    });
    match args.format {
        Format::Json => outln!("{}", serde_json::to_string_pretty(&out).expect("JSON")),
        Format::Text => {
            outln!(
                "{} ({} DOF): generated in {:.4} s, {} expression nodes, {} emitted lines",
                layout.name,
                layout.dof(),
                seconds,
                model.node_count(),
                code.lines().count()
            );
            outln!(
                "{:<38} {:>8} {:>8} {:>6} {:>6} {:>8} {:>6} {:>8} {:>14}",
                "function",
                "add",
                "mul",
                "div",
                "trig",
                "flops",
                "depth",
                "latency",
                "flops w/o CSE"
            );
            for (name, v) in &functions {
                outln!(
                    "{:<38} {:>8} {:>8} {:>6} {:>6} {:>8} {:>6} {:>8} {:>14}",
                    name,
                    v["add"],
                    v["mul"],
                    v["div"],
                    v["trig"],
                    v["flops"],
                    v["critical_path"],
                    v["latency_cycles"],
                    v["before_cse"]["flops"]
                );
            }
        }
    }
    Ok(())
}
