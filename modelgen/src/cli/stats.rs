//! `modelgen stats`: per emitted function (`_with_trig` twins included, which
//! cost their plain function's flops without its sin/cos and without the
//! parameter-only values they read from `Prepared`; `Prepared::new` is the row
//! `prepared_new`), operation counts before and after sharing, plus
//! generation time and expression-node counts.
//!
//! The hand-written functions of a module with mass data are listed too, their
//! counts composed from what they call: `solve_mass_matrix` (the unrolled
//! LDLᵀ solve; no program, so no depth or latency), `joint_trig_new` (one
//! `sin_cos` per coordinate), `forward_dynamics` = `mass_matrix_and_bias` +
//! the solve + DOF subtractions `τ − bias` (likewise the rigid-body and
//! `_with_trig` variants), `step_semi_implicit` = `forward_dynamics` + 2 DOF
//! multiply-adds, `step_rk4` = `prepared_new` + 4 × (`joint_trig_new` +
//! `forward_dynamics_with_trig`) + its stage arithmetic (12 DOF
//! multiplications, 14 DOF additions, `dt/2` and `dt/6`);
//! `invert_mass_matrix` (the unrolled `M⁻¹`), `mass_matrix_inverse` and the
//! forward-dynamics derivatives likewise (see `derivative_rows`). Their `lets`,
//! `depth` and `latency` are not defined (JSON `null`, text `-`).
//!
//! `est_bytes` (JSON `code_bytes_estimate`) estimates each function's machine
//! code from its op counts — an estimate, not a measurement: a linear model
//! fitted to the symbol sizes of the paper's robot's `no_std` module built
//! for x86-64 at opt-level 3 (`nm -S`; see README, "Embedded"): in `f64`
//! 4 bytes per flop, 40 per `let` (its spills and stores) and 2100 for the
//! inlined `sin_cos_all` of a function that computes sines; in `f32` 3, 35
//! and 1130. Per function it is within 15 % of the measured size for half
//! of them and 40 % for nine in ten; the module's total within 2 %. The
//! hand-written functions call the others (the code of what they call is in
//! those rows): only `solve_mass_matrix`, which calls nothing, is estimated
//! (from its flops).

use super::{Failure, LayoutArgs};
use clap::ValueEnum;
use modelgen::program::{OpCounts, Program};
use modelgen::Model;
use serde_json::{json, Map, Value};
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

/// One row of the table: the counts of a function.
#[derive(Clone, Copy)]
struct Row {
    after: OpCounts,
    before: OpCounts,
    /// `lets`, critical path and latency of its program; `None` for the
    /// hand-written functions, whose counts are composed.
    program: Option<(usize, usize, u32)>,
}

impl Row {
    /// The counts of a composition of rows (`parts` with multiplicities) plus
    /// `extra` operations of its own, written once (no sharing to undo).
    fn composed(parts: &[(f64, &Row)], extra: OpCounts) -> Row {
        let mut after = extra;
        let mut before = extra;
        for (times, row) in parts {
            after = add(after, row.after, *times);
            before = add(before, row.before, *times);
        }
        Row { after, before, program: None }
    }
}

fn add(a: OpCounts, b: OpCounts, times: f64) -> OpCounts {
    OpCounts {
        add: a.add + times * b.add,
        mul: a.mul + times * b.mul,
        div: a.div + times * b.div,
        sqrt: a.sqrt + times * b.sqrt,
        trig: a.trig + times * b.trig,
        special: a.special + times * b.special,
    }
}

/// Every row, in emission order, the hand-written functions after the
/// generated ones, from the module's [`Plan`](modelgen::program::Plan).
fn rows(model: &Model, plan: &modelgen::program::Plan) -> Vec<(String, Row)> {
    // `reads_trig`: false for the twins, which take their sines and cosines from a `JointTrig`.
    let row = |program: &Program, reads_trig: bool, latency: u32| {
        let (mut after, before) = (program.op_counts(&model.pool), program.op_counts_without_sharing(&model.pool));
        if !reads_trig {
            after.trig = 0.0;
        }
        Row { after, before, program: Some((program.lets.len(), program.critical_path(&model.pool), latency)) }
    };
    let mut out = Vec::new();
    for f in &plan.functions {
        // The plain function runs its whole program (its hoisted values included).
        let whole = Program::schedule(&model.pool, &f.function.roots());
        let latency = modelgen::program::program_latency(&model.pool, &whole);
        out.push((f.function.name.to_string(), row(&whole, true, latency)));
        // The twin over a precomputed `JointTrig` and `Prepared`: the same code
        // without its sin/cos calls and its parameter-only values.
        if let Some(twin) = f.function.trig_name() {
            out.push((twin, row(&f.program, false, f.latency)));
        }
    }
    out.push((
        "prepared_new".into(),
        row(&plan.hoist.program, false, modelgen::program::prepared_latency(model, plan)),
    ));
    if !model.layout.inertias.is_empty() {
        hand_written(model, &mut out);
    }
    out
}

/// The rows of the hand-written dynamics functions, composed from `rows`.
fn hand_written(model: &Model, rows: &mut Vec<(String, Row)>) {
    let dof = model.layout.dof() as f64;
    let get = |rows: &[(String, Row)], name: &str| {
        rows.iter().find(|(n, _)| n == name).map(|(_, r)| *r).unwrap_or_else(|| panic!("stats: no row `{name}`"))
    };
    let ops = |add: f64, mul: f64, div: f64| OpCounts { add, mul, div, ..OpCounts::default() };
    let [a, m, d] = modelgen::emit::solve_cost(model).map(|c| c as f64);
    let solve = Row::composed(&[], ops(a, m, d));
    let trig = Row::composed(&[], OpCounts { trig: 2.0 * dof, ..OpCounts::default() });
    rows.push(("solve_mass_matrix".into(), solve));
    rows.push(("joint_trig_new".into(), trig));
    for (name, calls) in [
        ("forward_dynamics", "mass_matrix_and_bias"),
        ("forward_dynamics_with_trig", "mass_matrix_and_bias_with_trig"),
        ("rigid_body_forward_dynamics", "mass_matrix_and_rigid_bias"),
        ("rigid_body_forward_dynamics_with_trig", "mass_matrix_and_rigid_bias_with_trig"),
    ] {
        let row = Row::composed(&[(1.0, &get(rows, calls)), (1.0, &solve)], ops(dof, 0.0, 0.0));
        rows.push((name.into(), row));
    }
    let fd_trig = get(rows, "forward_dynamics_with_trig");
    let prepared = get(rows, "prepared_new");
    let rk4 = Row::composed(&[(1.0, &prepared), (4.0, &trig), (4.0, &fd_trig)], ops(14.0 * dof, 12.0 * dof, 2.0));
    let semi = Row::composed(&[(1.0, &get(rows, "forward_dynamics"))], ops(2.0 * dof, 2.0 * dof, 0.0));
    rows.push(("step_rk4".into(), rk4));
    rows.push(("step_semi_implicit".into(), semi));
    derivative_rows(model, rows);
}

/// The rows of the hand-written inverse and forward-dynamics derivatives:
/// `invert_mass_matrix` (the unrolled `L D Lᵀ` inverse), `mass_matrix_inverse`
/// = `mass_matrix` + the inverse, and each forward derivative's twin = its
/// `mass_matrix_and_…bias_with_trig` + the inverse + `q̈ = M⁻¹ (τ − bias)` (DOF
/// subtractions, a DOF × DOF product) + its torque derivatives' twin at `q̈` +
/// two DOF × DOF matrix products by M⁻¹ (the negation is a sign), the plain
/// function = `JointTrig::new` + `Prepared::new` + the twin; `step_implicit`
/// = `forward_dynamics_derivatives` + its linear algebra (approximate: an LU
/// solve counted as (DOF³ − DOF)/3 multiply-adds plus the triangular solves).
fn derivative_rows(model: &Model, rows: &mut Vec<(String, Row)>) {
    let n = model.layout.dof() as f64;
    let get = |rows: &[(String, Row)], name: &str| {
        rows.iter().find(|(r, _)| r == name).map(|(_, r)| *r).unwrap_or_else(|| panic!("stats: no row `{name}`"))
    };
    let ops = |add: f64, mul: f64, div: f64| OpCounts { add, mul, div, ..OpCounts::default() };
    let [a, m, d] = modelgen::emit::inverse_cost(model).map(|c| c as f64);
    let inverse = Row::composed(&[], ops(a, m, d));
    rows.push(("invert_mass_matrix".into(), inverse));
    for (name, calls) in
        [("mass_matrix_inverse", "mass_matrix"), ("mass_matrix_inverse_with_trig", "mass_matrix_with_trig")]
    {
        let row = Row::composed(&[(1.0, &get(rows, calls)), (1.0, &inverse)], OpCounts::default());
        rows.push((name.into(), row));
    }
    let own = ops(n + n * (n - 1.0) + 2.0 * n * n * (n - 1.0), n * n + 2.0 * n * n * n, 0.0);
    // The plain forward derivatives are their twins over one `JointTrig::new`
    // and one `Prepared::new` (see `emit::derivatives`).
    let (trig, prepared) = (get(rows, "joint_trig_new"), get(rows, "prepared_new"));
    for (name, bias, torque) in [
        (
            "rigid_body_forward_dynamics_derivatives_with_trig",
            "mass_matrix_and_rigid_bias_with_trig",
            "rigid_body_torque_derivatives_with_trig",
        ),
        (
            "forward_dynamics_derivatives_with_trig",
            "mass_matrix_and_bias_with_trig",
            "inverse_dynamics_derivatives_with_trig",
        ),
    ] {
        let parts = [(1.0, &get(rows, bias)), (1.0, &inverse), (1.0, &get(rows, torque))];
        let twin = Row::composed(&parts, own);
        let plain = Row::composed(&[(1.0, &trig), (1.0, &prepared), (1.0, &twin)], OpCounts::default());
        rows.push((name.strip_suffix("_with_trig").expect("a twin's name").into(), plain));
        rows.push((name.into(), twin));
    }
    // step_implicit: the forward derivatives, the step's matrix (2 DOF² each
    // way), its right-hand side (a DOF × DOF product, 2 DOF more), the LU solve
    // without pivoting's count ((DOF³ − DOF)/3 each way for the factor, DOF²
    // for the two triangular solves, DOF divisions) and the state update (3
    // DOF each).
    let lu = ops((n * n * n - n) / 3.0 + n * n, (n * n * n - n) / 3.0 + n * n, n);
    let extra = ops(2.0 * n * n + n * n + 3.0 * n, 2.0 * n * n + n * n + 3.0 * n, 0.0);
    let fwd = get(rows, "forward_dynamics_derivatives");
    rows.push(("step_implicit".into(), Row::composed(&[(1.0, &fwd)], add(lu, extra, 1.0))));
}

/// The estimated machine-code size of `r` \[bytes\] for x86-64, `(f64, f32)`
/// (see the module doc; `None` for the composed rows).
fn code_bytes(name: &str, r: &Row) -> Option<(f64, f64)> {
    let flops = r.after.flops();
    let (lets, sines) = match r.program {
        Some((lets, _, _)) => (lets as f64, if r.after.trig > 0.0 { 1.0 } else { 0.0 }),
        None if name == "solve_mass_matrix" || name == "invert_mass_matrix" => (0.0, 0.0),
        None => return None,
    };
    Some((4.0 * flops + 40.0 * lets + 2100.0 * sines, 3.0 * flops + 35.0 * lets + 1130.0 * sines))
}

/// A count as JSON: an integer when it is one (every count below 2⁵³ is),
/// else the float (counts without sharing can be astronomically large).
fn count(v: f64) -> Value {
    if v.fract() == 0.0 && v.abs() < 9.007_199_254_740_992e15 {
        json!(v as i64)
    } else {
        json!(v)
    }
}

/// A count as text: an integer, or in scientific notation when too large.
fn count_text(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v:.3e}")
    }
}

fn row_json(name: &str, r: &Row) -> Value {
    let (a, b) = (r.after, r.before);
    let (lets, depth, latency) = match r.program {
        Some((l, d, t)) => (json!(l), json!(d), json!(t)),
        None => (Value::Null, Value::Null, Value::Null),
    };
    json!({
        "add": count(a.add), "mul": count(a.mul), "div": count(a.div), "trig": count(a.trig), "sqrt": count(a.sqrt),
        "flops": count(a.flops()),
        "before_cse": {"add": count(b.add), "mul": count(b.mul), "div": count(b.div), "trig": count(b.trig), "sqrt": count(b.sqrt), "flops": count(b.flops())},
        "lets": lets,
        "critical_path": depth,
        "latency_cycles": latency,
        "code_bytes_estimate": code_bytes(name, r).map_or(Value::Null, |(d, s)| json!({"x86_64_f64": count(d), "x86_64_f32": count(s)})),
    })
}

/// The text table: a header and one line per row, every column as wide as
/// its widest cell (names left-aligned, numbers right-aligned).
fn table(rows: &[(String, Row)]) -> String {
    let header = ["function", "add", "mul", "div", "trig", "flops", "depth", "latency", "flops w/o CSE", "est_bytes"];
    let dash = || "-".to_string();
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|(name, r)| {
            let a = r.after;
            vec![
                name.clone(),
                count_text(a.add),
                count_text(a.mul),
                count_text(a.div),
                count_text(a.trig),
                count_text(a.flops()),
                r.program.map_or_else(dash, |p| p.1.to_string()),
                r.program.map_or_else(dash, |p| p.2.to_string()),
                count_text(r.before.flops()),
                code_bytes(name, r).map_or_else(dash, |(d, _)| count_text(d)),
            ]
        })
        .collect();
    let widths: Vec<usize> = (0..header.len())
        .map(|k| cells.iter().map(|c| c[k].chars().count()).chain([header[k].len()]).max().unwrap_or(0))
        .collect();
    let line = |cells: &[&str]| {
        let mut s = format!("{:<w$}", cells[0], w = widths[0]);
        for (cell, w) in cells[1..].iter().zip(&widths[1..]) {
            s.push_str(&format!("  {cell:>w$}"));
        }
        s.push('\n');
        s
    };
    let mut out = line(&header);
    for c in &cells {
        out.push_str(&line(&c.iter().map(String::as_str).collect::<Vec<_>>()));
    }
    out
}

pub(crate) fn run(args: &StatsArgs) -> Result<(), Failure> {
    let start = Instant::now();
    let layout = args.layout.load()?;
    let model = Model::try_new(&layout, &modelgen::Limits::default())?;
    let code = modelgen::emit::emit_file(&model, &Default::default());
    let seconds = start.elapsed().as_secs_f64();
    let plan = modelgen::program::plan(&model);
    let rows = rows(&model, &plan);
    match args.format {
        Format::Json => {
            let functions: Map<String, Value> = rows.iter().map(|(n, r)| (n.clone(), row_json(n, r))).collect();
            let out = json!({
                "layout": layout.name,
                "dof": layout.dof(),
                "generation_seconds": seconds,
                "expression_nodes": model.node_count(),
                "emitted_lines": code.lines().count(),
                "functions": functions,
            });
            outln!("{}", serde_json::to_string_pretty(&out).expect("JSON"));
        }
        Format::Text => {
            outln!(
                "{} ({} DOF): generated in {:.4} s, {} expression nodes, {} emitted lines",
                layout.name,
                layout.dof(),
                seconds,
                model.node_count(),
                code.lines().count()
            );
            out!("{}", table(&rows));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(file: &str) -> Model {
        let path = format!("{}/../generated/layouts/{file}", env!("CARGO_MANIFEST_DIR"));
        Model::new(&modelgen::Layout::from_file(path).unwrap())
    }

    /// Every column of the text table ends at the same character on every
    /// line, and every count is an integer (no `27.0`).
    #[test]
    fn the_text_table_lines_up_with_integer_counts() {
        let model = model("scara.yaml");
        let rows = rows(&model, &modelgen::program::plan(&model));
        let text = table(&rows);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), rows.len() + 1);
        let width = lines[0].chars().count();
        // Right edges of the header's columns: where a name ends before the
        // two-space gap between columns, or the line ends.
        let header = lines[0].as_bytes();
        let edges: Vec<usize> = (0..header.len())
            .filter(|&i| header[i] != b' ' && (i + 1 == header.len() || header[i + 1..].starts_with(b"  ")))
            .collect();
        assert_eq!(edges.len(), 10, "{}", lines[0]);
        for line in &lines {
            assert_eq!(line.chars().count(), width, "{line:?}\n{text}");
            for &e in &edges[1..] {
                assert_ne!(line.as_bytes()[e], b' ', "column ending at {e} not right-aligned in {line:?}\n{text}");
            }
            assert!(!line.contains(".0 ") && !line.ends_with(".0"), "{line:?}");
        }
        for name in ["forward_dynamics", "solve_mass_matrix", "step_rk4", "step_semi_implicit", "prepared_new"] {
            assert!(lines.iter().any(|l| l.split_whitespace().next() == Some(name)), "no row {name}:\n{text}");
        }
    }

    /// The composed rows add up, and the solve costs what the emitted
    /// `solve_mass_matrix` says it costs.
    #[test]
    fn composed_rows_add_up_to_what_they_call() {
        let model = model("upper_limb.yaml");
        let rows = rows(&model, &modelgen::program::plan(&model));
        let flops = |name: &str| rows.iter().find(|(n, _)| n == name).unwrap().1.after.flops();
        let dof = model.layout.dof() as f64;
        let solve = flops("solve_mass_matrix");
        assert_eq!(flops("forward_dynamics"), flops("mass_matrix_and_bias") + solve + dof);
        assert_eq!(
            flops("rigid_body_forward_dynamics_with_trig"),
            flops("mass_matrix_and_rigid_bias_with_trig") + solve + dof
        );
        assert_eq!(flops("step_semi_implicit"), flops("forward_dynamics") + 4.0 * dof);
        for name in ["rigid_body_forward_dynamics_derivatives", "forward_dynamics_derivatives"] {
            let twin = format!("{name}_with_trig");
            assert_eq!(flops(name), flops("prepared_new") + flops(&twin), "{name}");
        }
        assert_eq!(
            flops("step_rk4"),
            flops("prepared_new") + 4.0 * flops("forward_dynamics_with_trig") + 26.0 * dof + 2.0
        );
        let code = modelgen::emit::emit_file(&model, &Default::default());
        let [a, m, d] = modelgen::emit::solve_cost(&model);
        let stated = format!("Cost: {a} additions, {m} multiplications, {d} divisions, no square roots.");
        assert!(code.contains(&stated), "the emitted solve does not state {stated:?}");
        let json = row_json("step_rk4", &rows.iter().find(|(n, _)| n == "step_rk4").unwrap().1);
        assert!(json["flops"].is_u64() && json["lets"].is_null(), "{json}");
        assert!(json["code_bytes_estimate"].is_null(), "{json}");
        let id = row_json("inverse_dynamics", &rows.iter().find(|(n, _)| n == "inverse_dynamics").unwrap().1);
        // Measured (nm -S, x86-64, opt-level 3): 10276 bytes in f64, 7536 in f32.
        let (d, s) = (
            id["code_bytes_estimate"]["x86_64_f64"].as_f64().unwrap(),
            id["code_bytes_estimate"]["x86_64_f32"].as_f64().unwrap(),
        );
        assert!((d - 10276.0).abs() < 0.4 * 10276.0 && (s - 7536.0).abs() < 0.4 * 7536.0, "{id}");
    }
}
