//! `modelgen identify`: base parameters from a measurement CSV (see
//! `modelgen::identify`), printed as text or JSON; with `--out DIR` also the
//! consistent parameter set as `DIR/identified.yaml` and the measured
//! against predicted torques as figures.

use super::plots::{figure, Line, Panel};
use super::{size_index, Failure, LayoutArgs};
use clap::ValueEnum;
use modelgen::expr::TextStyle;
use modelgen::identified::Only;
use modelgen::identify::{self, Comparison, Filtering, Identification, Measurements};
use modelgen::layout::InertiaSource;
use modelgen::Model;
use serde_json::{json, Map, Value};
use std::path::{Path, PathBuf};

/// Measurement files above this size are refused (a 7-DOF log at 1 kHz is
/// about 12 MB a minute).
const MAX_DATA_BYTES: u64 = 1 << 30;

#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
pub(crate) enum OnlyArg {
    Robot,
    Patient,
    All,
}

#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
pub(crate) enum Format {
    Text,
    Json,
}

#[derive(clap::Args)]
pub(crate) struct IdentifyArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// Measurement CSV: `t`, then per coordinate `q_c`, `tau_c`, optionally `qd_c`, `qdd_c`.
    #[arg(long)]
    data: PathBuf,
    /// Size preset giving the prior values and the known part (default: the layout's default).
    #[arg(long)]
    size: Option<String>,
    /// A second measurement CSV to predict: relative RMS of predicted vs measured torque.
    #[arg(long)]
    validate: Option<PathBuf>,
    /// What is unknown: the robot (patient known), the patient's `bodies:` (robot known), or all.
    #[arg(long, value_enum, default_value = "all")]
    only: OnlyArg,
    /// Low-pass cut-off of the zero-phase filter [Hz].
    #[arg(long, default_value_t = identify::filter::DEFAULT_CUTOFF)]
    cutoff: f64,
    /// Keep every N-th filtered sample (default: about 2.5 per cut-off period).
    #[arg(long, value_name = "N")]
    decimate: Option<usize>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Directory for `identified.yaml` and the figures.
    #[arg(long)]
    out: Option<PathBuf>,
}

fn read(path: &Path, model: &Model) -> Result<Measurements, Failure> {
    let names: Vec<String> = model.layout.coordinates.iter().map(|c| c.name.clone()).collect();
    identify::data::read(path, &path.display().to_string(), &names, 3, MAX_DATA_BYTES)
        .map_err(|e| Failure(format!("error: {e}")))
}

pub(crate) fn run(args: &IdentifyArgs) -> Result<(), Failure> {
    if !(args.cutoff.is_finite() && args.cutoff > 0.0 && args.cutoff <= 1e6) {
        return Err(Failure(format!(
            "error: --cutoff {}: expected a frequency in Hz above 0 (and at most 1e6)",
            args.cutoff
        )));
    }
    if args.decimate == Some(0) {
        return Err(Failure("error: --decimate 0: expected 1 or more (1 keeps every sample)".into()));
    }
    let layout = args.layout.load()?;
    let size = size_index(&layout, args.size.as_deref())?;
    let model = Model::try_new(&layout, &modelgen::Limits::default())?;
    let Some(regressor) = model.regressor.as_ref() else {
        return Err(Failure(format!(
            "error: {}: the layout has no mass data, so there is nothing to identify",
            layout.file
        )));
    };
    let only = match args.only {
        OnlyArg::Robot => Only::Robot,
        OnlyArg::Patient => Only::Patient,
        OnlyArg::All => Only::All,
    };
    if only == Only::Patient && !layout.inertias.iter().any(|i| i.source == InertiaSource::Body) {
        return Err(Failure(format!(
            "error: --only patient: {} has no `bodies:` (the patient's segments), so there is nothing of the patient to identify\n  hint: use --only all or --only robot",
            layout.file
        )));
    }
    let data = read(&args.data, &model)?;
    let options =
        identify::Options { size, only, filtering: Filtering { cutoff: args.cutoff, decimation: args.decimate } };
    let started = std::time::Instant::now();
    let result = identify::identify(&model, &data, &options).map_err(|e| Failure(format!("error: {e}")))?;
    let seconds = started.elapsed().as_secs_f64();
    let params = layout.parameter_values(size);
    let validation = match &args.validate {
        Some(path) => {
            let data = read(path, &model)?;
            let states = identify::prepare(&data, &options.filtering, layout.dof(), 0)
                .map_err(|e| Failure(format!("error: {e}")))?;
            Some(identify::compare(&model, regressor, &params, &states, &result.beta))
        }
        None => None,
    };
    let expression = |j: usize| modelgen::model::base_parameter_formula(&model, j, TextStyle::Text);
    if let Some(dir) = &args.out {
        write_outputs(dir, &model, &result, validation.as_ref())?;
    }
    match args.format {
        Format::Json => {
            let out = to_json(&model, &result, validation.as_ref(), &expression);
            let cause = "the measurements overflowed the least squares: check their units";
            outln!("{}", super::finite::json_text(&out, cause)?);
        }
        Format::Text => print_text(&model, &result, validation.as_ref(), &expression, seconds),
    }
    Ok(())
}

fn per_coordinate(model: &Model, values: &[f64]) -> Map<String, Value> {
    model.layout.coordinates.iter().zip(values).map(|(c, v)| (c.name.clone(), json!(v))).collect()
}

fn to_json(
    model: &Model,
    r: &Identification,
    validation: Option<&Comparison>,
    expression: &dyn Fn(usize) -> String,
) -> Value {
    let n_base = model.regressor.as_ref().map_or(0, |reg| reg.base.len());
    let base: Vec<Value> = r
        .estimates
        .iter()
        .map(|e| {
            json!({"name": e.name, "value": e.value, "std_dev": e.std_dev, "expression": expression(e.index),
                   "ols_value": e.ols, "layout_value": e.prior})
        })
        .collect();
    let mut out = json!({
        "layout": model.layout.name,
        "only": r.only.as_str(),
        "n_base": n_base,
        "n_identified": r.estimates.len(),
        "base_parameters": base,
        "condition_number": r.condition_number,
        "scaled_condition_number": r.scaled_condition_number,
        "residual_rms": per_coordinate(model, &r.residual_rms),
        "samples": r.samples,
        "decimation": r.decimation,
        "cutoff_hz": r.cutoff,
        "fit_relative_rms": per_coordinate(model, &r.fit.relative_rms()),
        "consistent_set": {
            "method": "least-squares cost of the base parameters (their inverse covariance) minimized over positive-definite pseudo-inertias and non-negative friction, ties broken towards the layout's values (ADMM)",
            "iterations": r.consistent.iterations,
            "converged": r.consistent.converged,
            "distance": r.consistent.distance,
            "max_deviation_std_devs": r.consistent.max_deviation,
        },
    });
    if let Some(v) = validation {
        out.as_object_mut().expect("an object").insert(
            "validation".into(),
            json!({"relative_rms": per_coordinate(model, &v.relative_rms()), "overall_relative_rms": v.overall_relative_rms()}),
        );
    }
    out
}

fn print_text(
    model: &Model,
    r: &Identification,
    validation: Option<&Comparison>,
    expression: &dyn Fn(usize) -> String,
    seconds: f64,
) {
    let n_base = model.regressor.as_ref().map_or(0, |reg| reg.base.len());
    outln!(
        "{}: identified {} of {} base parameters (--only {}) from {} samples (cut-off {} Hz, every {}th kept) in {:.3} s",
        model.layout.name,
        r.estimates.len(),
        n_base,
        r.only.as_str(),
        r.samples,
        r.cutoff,
        r.decimation,
        seconds
    );
    outln!("condition number {:.4e} (scaled {:.4e})", r.condition_number, r.scaled_condition_number);
    outln!("{:<24} {:>14} {:>12} {:>9} {:>14}  expression", "base parameter", "value", "std dev", "rel.", "layout");
    for e in &r.estimates {
        let relative = if e.value != 0.0 { 100.0 * e.std_dev / e.value.abs() } else { f64::INFINITY };
        outln!(
            "{:<24} {:>14.6e} {:>12.3e} {:>8.2}% {:>14.6e}  {}",
            e.name,
            e.value,
            e.std_dev,
            relative,
            e.prior,
            expression(e.index)
        );
    }
    for (c, coordinate) in model.layout.coordinates.iter().enumerate() {
        outln!(
            "{}: residual RMS {:.4e}, fit relative RMS {:.3}%",
            coordinate.name,
            r.residual_rms[c],
            100.0 * r.fit.relative_rms()[c]
        );
    }
    outln!(
        "consistent set: {} iterations, {:.3} from the fit in its uncertainty, largest base-parameter change {:.3} standard deviations",
        r.consistent.iterations,
        r.consistent.distance,
        r.consistent.max_deviation
    );
    if let Some(v) = validation {
        for (c, coordinate) in model.layout.coordinates.iter().enumerate() {
            outln!("validation {}: relative RMS {:.3}%", coordinate.name, 100.0 * v.relative_rms()[c]);
        }
        outln!("validation overall relative RMS {:.3}%", 100.0 * v.overall_relative_rms());
    }
}

fn write_outputs(
    dir: &Path,
    model: &Model,
    r: &Identification,
    validation: Option<&Comparison>,
) -> Result<(), Failure> {
    std::fs::create_dir_all(dir).map_err(|e| Failure(format!("error: {}: {e}", dir.display())))?;
    let unit = |c: usize| {
        let joint = &model.layout.joints[model.layout.coordinates[c].joint];
        if matches!(joint.kind, modelgen::layout::JointKind::Prismatic { .. }) {
            "N"
        } else {
            "N m"
        }
    };
    let panels = |cmp: &Comparison| -> Vec<Panel> {
        model
            .layout
            .coordinates
            .iter()
            .enumerate()
            .map(|(c, coordinate)| Panel {
                title: coordinate.name.clone(),
                x_label: "t [s]".into(),
                y_label: format!("torque [{}]", unit(c)),
                lines: vec![
                    Line {
                        label: "measured".into(),
                        xy: cmp.t.iter().zip(&cmp.measured).map(|(t, m)| (*t, m[c])).collect(),
                    },
                    Line {
                        label: "predicted".into(),
                        xy: cmp.t.iter().zip(&cmp.predicted).map(|(t, p)| (*t, p[c])).collect(),
                    },
                ],
            })
            .collect()
    };
    r.identified.write(&dir.join("identified.yaml"))?;
    let columns = if model.layout.dof() > 1 { 2 } else { 1 };
    let title = format!("{}: measured and predicted joint torques", model.layout.name);
    figure(dir, "torque_fit", &title, &panels(&r.fit), columns)
        .map_err(|e| Failure(format!("error: {}: {e}", dir.display())))?;
    if let Some(v) = validation {
        let title = format!("{}: predicted joint torques on the validation data", model.layout.name);
        figure(dir, "torque_validation", &title, &panels(v), columns)
            .map_err(|e| Failure(format!("error: {}: {e}", dir.display())))?;
    }
    Ok(())
}
