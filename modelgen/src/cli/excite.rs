//! `modelgen excite`: an exciting trajectory for identification (see
//! `modelgen::excite`), written as a CSV of `t, q_c…, qd_c…, qdd_c…` and as an
//! exercise file next to it that `modelgen simulate --exercise` runs.

use super::{size_index, Failure, LayoutArgs};
use clap::ValueEnum;
use modelgen::excite::{csv_rows, excite, exercise_yaml, Options, RangeSource};
use modelgen::sim::Exercise;
use modelgen::Model;
use serde_json::{json, Map, Value};
use std::path::PathBuf;

#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
pub(crate) enum Format {
    Text,
    Json,
}

#[derive(clap::Args)]
pub(crate) struct ExciteArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// Size preset whose parameter values the regressor is evaluated at (default: the layout's default size).
    #[arg(long)]
    size: Option<String>,
    /// Harmonics H of the Fourier series (at least 2).
    #[arg(long, default_value_t = 5)]
    harmonics: usize,
    /// Period [s].
    #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
    period: f64,
    /// Rate of the written samples [Hz].
    #[arg(long, default_value_t = 1000.0, allow_hyphen_values = true)]
    rate: f64,
    /// Periods written to the CSV and the exercise.
    #[arg(long, default_value_t = 1)]
    periods: u32,
    /// Equally spaced instants per period the condition number is computed on.
    #[arg(long, default_value_t = 100)]
    samples: usize,
    /// Range of a coordinate, `c=min,max` [rad or m] (repeatable); overrides the exercise's.
    #[arg(long = "range", value_name = "c=min,max", allow_hyphen_values = true)]
    ranges: Vec<String>,
    /// An exercise file whose `range_of_motion` gives the ranges not given by --range.
    #[arg(long)]
    exercise: Option<PathBuf>,
    /// Velocity limit, `V` for every coordinate or `c=V` for one (repeatable) [rad/s or m/s].
    #[arg(long = "max-velocity", value_name = "V|c=V", allow_hyphen_values = true)]
    max_velocity: Vec<String>,
    /// Acceleration limit, `A` for every coordinate or `c=A` for one (repeatable) [rad/s² or m/s²]; default: none.
    #[arg(long = "max-acceleration", value_name = "A|c=A", allow_hyphen_values = true)]
    max_acceleration: Vec<String>,
    /// Seed of the search: the same seed gives the same files.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Objective evaluations of the search (more: slower, better conditioned).
    #[arg(long, default_value_t = 1000)]
    evaluations: usize,
    /// What to print: a summary, or JSON.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// The CSV to write; the exercise goes next to it, with the extension `.yaml`.
    #[arg(long)]
    out: PathBuf,
}

fn range(text: &str) -> Result<(String, f64, f64), Failure> {
    let bad = || {
        Failure(format!(
            "error: --range `{text}`: expected c=min,max, e.g. --range theta1=-0.5,1.0\n  hint: a coordinate name, `=`, then two numbers [rad or m]"
        ))
    };
    let (name, values) = text.split_once('=').ok_or_else(bad)?;
    if name.trim().is_empty() {
        return Err(bad());
    }
    let v = super::finite::numbers("range", values, 2, &format!("min,max of `{}`", name.trim()))?;
    Ok((name.trim().to_string(), v[0], v[1]))
}

/// `V` or `c=V` of `--flag`.
fn limit(flag: &str, text: &str) -> Result<(Option<String>, f64), Failure> {
    match text.split_once('=') {
        Some((name, v)) => Ok((Some(name.trim().to_string()), super::finite::number(flag, v)?)),
        None => Ok((None, super::finite::number(flag, text)?)),
    }
}

pub(crate) fn run(args: &ExciteArgs) -> Result<(), Failure> {
    let ext = args.out.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    if ext == "yaml" || ext == "yml" {
        return Err(Failure(format!(
            "error: --out {}: expected the CSV's path; the exercise is written next to it with the extension .yaml\n  hint: write e.g. --out traj.csv",
            args.out.display()
        )));
    }
    let yaml_path = args.out.with_extension("yaml");
    let layout = args.layout.load()?;
    let size = size_index(&layout, args.size.as_deref())?;
    let ranges = args.ranges.iter().map(|r| range(r)).collect::<Result<Vec<_>, _>>()?;
    let max_velocity = args.max_velocity.iter().map(|v| limit("max-velocity", v)).collect::<Result<Vec<_>, _>>()?;
    let max_acceleration =
        args.max_acceleration.iter().map(|v| limit("max-acceleration", v)).collect::<Result<Vec<_>, _>>()?;
    let exercise_range = match &args.exercise {
        None => None,
        Some(path) => {
            let file = path.display().to_string();
            let text =
                std::fs::read_to_string(path).map_err(|source| modelgen::Error::Read { file: file.clone(), source })?;
            Some((Exercise::from_yaml(&text, &file, &layout)?.range, file))
        }
    };
    let options = Options {
        size,
        harmonics: args.harmonics,
        period: args.period,
        rate: args.rate,
        periods: args.periods,
        samples: args.samples,
        ranges,
        exercise_range,
        max_velocity,
        max_acceleration,
        seed: args.seed,
        evaluations: args.evaluations,
    };
    let model = Model::try_new(&layout, &modelgen::Limits::default())?;
    let started = std::time::Instant::now();
    let result = excite(&model, &options).map_err(|e| Failure(format!("error: {e}")))?;
    let elapsed = started.elapsed().as_secs_f64();
    let coords: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    let header: Vec<String> = std::iter::once("t".to_string())
        .chain(["q", "qd", "qdd"].iter().flat_map(|k| coords.iter().map(move |c| format!("{k}_{c}"))))
        .collect();
    let mut w = csv::Writer::from_writer(Vec::new());
    let io = |e: csv::Error| Failure(format!("error: {}: {e}", args.out.display()));
    w.write_record(&header).map_err(io)?;
    let mut rows = 0usize;
    for r in csv_rows(&result.trajectory, args.rate, args.periods) {
        w.write_record(r.iter().map(|v| format!("{v:?}"))).map_err(io)?;
        rows += 1;
    }
    let csv_bytes = w.into_inner().map_err(|e| Failure(format!("error: {}: {e}", args.out.display())))?;
    let name = args.out.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "excite".into());
    let yaml = exercise_yaml(&layout, &result, &name, args.rate, args.periods);
    modelgen::emit::write_if_changed(&args.out, &csv_bytes)?;
    modelgen::emit::write_if_changed(&yaml_path, yaml.as_bytes())?;
    let files = [args.out.display().to_string(), yaml_path.display().to_string()];
    match args.format {
        Format::Text => {
            outln!(
                "condition number {:.4e} of the stacked base regressor (N_BASE {}, {} instants per period; the seeded start: {:.4e}), {:.2} s",
                result.condition_number,
                result.n_base,
                options.samples,
                result.initial_condition_number,
                elapsed
            );
            outln!("wrote {} ({rows} rows, every limit checked at every row) and {}", files[0], files[1]);
        }
        Format::Json => {
            let mut coefficients = Map::new();
            let mut limits = Map::new();
            for ((c, s), l) in coords.iter().zip(&result.trajectory.series).zip(&result.limits) {
                coefficients.insert(c.to_string(), json!({"q0": s.q0, "a": s.a, "b": s.b}));
                let source = match l.source {
                    RangeSource::Flag => "--range",
                    RangeSource::Exercise => "exercise",
                    RangeSource::Layout => "layout",
                    RangeSource::Default => "default",
                };
                let mut limit =
                    json!({"min": l.min, "max": l.max, "max_velocity": l.max_velocity, "range_from": source});
                if let Some(a) = l.max_acceleration {
                    limit["max_acceleration"] = json!(a);
                }
                limits.insert(c.to_string(), limit);
            }
            let doc = json!({
                "condition_number": result.condition_number,
                "initial_condition_number": result.initial_condition_number,
                "n_base": result.n_base,
                "harmonics": args.harmonics,
                "period": args.period,
                "rate": args.rate,
                "periods": args.periods,
                "samples": options.samples,
                "seed": args.seed,
                "evaluations": args.evaluations,
                "limits": Value::Object(limits),
                "coefficients": Value::Object(coefficients),
                "files": files,
            });
            let text = super::finite::json_text(&doc, "the trajectory overflowed: check --range and --max-velocity")?;
            outln!("{text}");
        }
    }
    Ok(())
}
