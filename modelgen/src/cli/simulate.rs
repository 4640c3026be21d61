//! `modelgen simulate`: an exercise on a layout, per size, to CSV, a summary
//! JSON and figures (see `modelgen::sim` for the modes).

use super::simulate_figures::{plots, PER_SIZE_FIGURES, SHARED_FIGURES};
use super::{size_index, Failure, LayoutArgs};
use clap::ValueEnum;
use modelgen::layout::{JointKind, Layout};
use modelgen::sim::{simulate_with, Exercise, Integrator, Mode, Options, Run};
use modelgen::Model;
use serde_json::{json, Map};
use std::path::{Path, PathBuf};

#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
pub(crate) enum ModeArg {
    Kinematic,
    ComputedTorque,
    Impedance,
}

/// `--integrator`: see [`Integrator`].
#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
pub(crate) enum IntegratorArg {
    /// Classical Runge–Kutta (four forward dynamics per step).
    Rk4,
    /// Linearly implicit trapezoidal step with the forward-dynamics
    /// derivatives: stable at 1 kHz however sharp the smooth Coulomb law.
    Implicit,
}

#[derive(clap::Args)]
pub(crate) struct SimulateArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// Exercise YAML file.
    #[arg(long)]
    exercise: PathBuf,
    /// Size preset (default: the layout's default size).
    #[arg(long, conflicts_with = "all_sizes")]
    size: Option<String>,
    /// Run every size preset and compare them on shared figures.
    #[arg(long)]
    all_sizes: bool,
    /// How the arm is driven.
    #[arg(long, value_enum, default_value = "kinematic")]
    mode: ModeArg,
    /// How the plant is integrated: `rk4`, or `implicit` for stiff friction
    /// (a sharp smooth-Coulomb scale, e.g. `v_joint` = 0.01 rad/s).
    #[arg(long, value_enum, default_value = "rk4")]
    integrator: IntegratorArg,
    /// Plant size preset, when it differs from the controller's model (model mismatch).
    #[arg(long)]
    plant_size: Option<String>,
    /// Factor on the plant's masses and inertias (model mismatch), e.g. 1.2.
    #[arg(long, default_value_t = 1.0)]
    mass_scale: f64,
    /// Computed-torque mode: apply the exercise's `patient_force` to the plant
    /// as a disturbance the controller does not know about (without it,
    /// computed torque runs without the patient force; impedance and kinematic
    /// modes always apply it).
    #[arg(long)]
    disturbance: bool,
    /// Passive joints (comma-separated coordinates): their motors are off,
    /// so only the patient force (then always applied), friction and
    /// gravity move them while the robot drives the others; with computed
    /// torque the controller solves the combined dynamics.
    #[arg(long, value_name = "c1,c2,...")]
    passive: Option<String>,
    /// A layout with `grasp:`: the grip force [N] (the mean of the two jaws'
    /// normal forces) to check along the run; the summary flags the samples
    /// where it is too low and the object may slip.
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    grip: Option<String>,
    /// The grasped object's mass and friction range (a layout with `grasp:`).
    #[command(flatten)]
    grasp: super::grasp::GraspArgs,
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
    /// Skip the figures (CSV and summary only).
    #[arg(long)]
    no_plots: bool,
}

fn unit(layout: &Layout, i: usize, rate: &str) -> String {
    let joint = &layout.joints[layout.coordinates[i].joint];
    let base = if matches!(joint.kind, JointKind::Prismatic { .. }) { "m" } else { "rad" };
    format!("{base}{rate}")
}

fn write_csv(path: &Path, header: &[String], rows: impl Iterator<Item = Vec<f64>>) -> Result<(), Failure> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let io = |e: csv::Error| Failure(format!("error: {}: {e}", path.display()));
    w.write_record(header).map_err(io)?;
    for r in rows {
        w.write_record(r.iter().map(|v| format!("{v}"))).map_err(io)?;
    }
    let bytes = w.into_inner().map_err(|e| Failure(format!("error: {}: {e}", path.display())))?;
    modelgen::emit::write_if_changed(path, &bytes)?;
    Ok(())
}

/// The CSV files of one run, in `dir`.
fn write_run(layout: &Layout, run: &Run, grip: Option<f64>, dir: &Path) -> Result<(), Failure> {
    std::fs::create_dir_all(dir).map_err(|e| Failure(format!("error: {}: {e}", dir.display())))?;
    let coords: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    let joint_header = |rate: &str| -> Vec<String> {
        std::iter::once("t [s]".to_string())
            .chain(coords.iter().enumerate().map(|(i, c)| format!("{c} [{}]", unit(layout, i, rate))))
            .collect()
    };
    let torque_unit = |i: usize| {
        if matches!(layout.joints[layout.coordinates[i].joint].kind, JointKind::Prismatic { .. }) {
            "N"
        } else {
            "N m"
        }
    };
    let torque_header: Vec<String> = std::iter::once("t [s]".to_string())
        .chain(coords.iter().enumerate().map(|(i, c)| format!("{c} [{}]", torque_unit(i))))
        .collect();
    let with_t = |t: f64, v: &[f64]| std::iter::once(t).chain(v.iter().copied()).collect::<Vec<f64>>();
    let s = &run.samples;
    write_csv(&dir.join("joint_desired.csv"), &joint_header(""), s.iter().map(|x| with_t(x.t, &x.q_desired)))?;
    write_csv(&dir.join("joint_displacement.csv"), &joint_header(""), s.iter().map(|x| with_t(x.t, &x.q)))?;
    write_csv(&dir.join("joint_velocity.csv"), &joint_header("/s"), s.iter().map(|x| with_t(x.t, &x.qd)))?;
    write_csv(&dir.join("joint_acceleration.csv"), &joint_header("/s^2"), s.iter().map(|x| with_t(x.t, &x.qdd)))?;
    for (k, (name, unit)) in [("position", "m"), ("velocity", "m/s"), ("acceleration", "m/s^2")].iter().enumerate() {
        let header: Vec<String> = std::iter::once("t [s]".to_string())
            .chain(layout.points.iter().flat_map(|p| ["x", "y", "z"].map(|a| format!("{}_{a} [{unit}]", p.name))))
            .collect();
        write_csv(
            &dir.join(format!("point_{name}.csv")),
            &header,
            s.iter().map(|x| {
                std::iter::once(x.t).chain(x.points.iter().flat_map(|p| p[3 * k..3 * k + 3].to_vec())).collect()
            }),
        )?;
    }
    for (k, name) in ["inertial", "coriolis", "gravity", "friction", "external", "total"].iter().enumerate() {
        write_csv(
            &dir.join(format!("torque_{name}.csv")),
            &torque_header,
            s.iter().map(|x| with_t(x.t, &x.torque[k])),
        )?;
    }
    if layout.grasp.is_some() {
        write_grasp_csv(run, grip, &dir.join("grasp.csv"))?;
    }
    Ok(())
}

/// `grasp.csv`: the grasp quantities per sample, the grip needed and, with
/// `--grip`, whether the object may slip (1) there.
fn write_grasp_csv(run: &Run, grip: Option<f64>, path: &Path) -> Result<(), Failure> {
    let mut header: Vec<String> = vec!["t [s]".into()];
    header.extend(modelgen::sim::grip::GRASP_COLUMNS.iter().map(|c| c.to_string()));
    header.push("grip_needed [N]".into());
    if grip.is_some() {
        header.push("may_slip".into());
        header.push("slips".into());
    }
    let rows = run.samples.iter().filter_map(|s| {
        let g = s.grasp?;
        let mut row = vec![s.t];
        row.extend(g.values());
        row.push(g.grip_needed());
        if let Some(n) = grip {
            row.push(if n < g.grip_needed() { 1.0 } else { 0.0 });
            row.push(if n < g.grip_slipping() { 1.0 } else { 0.0 });
        }
        Some(row)
    });
    write_csv(path, &header, rows)
}

/// Largest `--mass-scale`: a plant a thousand times heavier is no model mismatch.
const MAX_MASS_SCALE: f64 = 1e3;

/// The CSV files [`write_run`] writes in a size's directory.
fn run_files() -> Vec<String> {
    let mut files: Vec<String> =
        ["joint_desired", "joint_displacement", "joint_velocity", "joint_acceleration"].map(String::from).to_vec();
    files.extend(["position", "velocity", "acceleration"].map(|q| format!("point_{q}")));
    files.extend(["inertial", "coriolis", "gravity", "friction", "external", "total"].map(|k| format!("torque_{k}")));
    files.push("grasp".into());
    files.into_iter().map(|f| format!("{f}.csv")).collect()
}

/// Removes what an earlier `simulate` into `out` wrote and this run did not:
/// the CSV directories of sizes not run now and figures not drawn now. Only
/// names `simulate` itself writes are touched (a size directory is removed
/// only when that leaves it empty), so a user's own files stay.
fn remove_stale(out: &Path, layout: &Layout, sizes: &[String], plotted: bool) -> Result<(), Failure> {
    // The sizes an earlier run may have written: this layout's, and those
    // its summary.json lists (it may have been another layout).
    let mut earlier: Vec<String> = layout.sizes.iter().map(|s| s.name.clone()).collect();
    if let Ok(text) = std::fs::read_to_string(out.join("summary.json")) {
        if let Ok(serde_json::Value::Object(doc)) = serde_json::from_str::<serde_json::Value>(&text) {
            if let Some(serde_json::Value::Object(old)) = doc.get("sizes") {
                earlier.extend(old.keys().cloned());
            }
        }
    }
    // A size name is a plain identifier, but an old summary.json is not ours to trust.
    earlier.retain(|s| !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-'));
    earlier.sort();
    earlier.dedup();
    let mut stale: Vec<PathBuf> = Vec::new();
    for size in earlier.iter().filter(|s| !sizes.contains(s)) {
        stale.extend(run_files().iter().map(|f| out.join(size).join(f)));
    }
    let figures = out.join("figures");
    for size in &earlier {
        let drawn = plotted && sizes.contains(size);
        if !drawn {
            stale.extend(PER_SIZE_FIGURES.iter().map(|stem| figures.join(format!("{stem}_{size}"))));
        }
    }
    // Before per-size names, the per-size figures had no size suffix.
    stale.extend(PER_SIZE_FIGURES.iter().map(|stem| figures.join(stem)));
    for stem in SHARED_FIGURES {
        let drawn = plotted && (stem != "sizes_total_torque" || sizes.len() > 1);
        if !drawn {
            stale.push(figures.join(stem));
        }
    }
    for path in stale {
        let candidates = if path.extension().is_some_and(|e| e == "csv") {
            vec![path]
        } else {
            vec![path.with_extension("svg"), path.with_extension("png")]
        };
        for file in candidates {
            match std::fs::remove_file(&file) {
                Ok(()) => {}
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => return Err(Failure(format!("error: {}: cannot remove a stale file: {e}", file.display()))),
            }
        }
    }
    for dir in earlier.iter().filter(|s| !sizes.contains(s)).map(|s| out.join(s)).chain([figures]) {
        // Fails, as it should, when the directory holds anything else.
        let _ = std::fs::remove_dir(dir);
    }
    Ok(())
}

/// Relative energy-balance residual above which a run is reported on stderr:
/// RK4 at the control rate balances to ~1e-9 on smooth dynamics, so a larger
/// residual means the step is too coarse for the friction law (or the plant).
pub(crate) const ENERGY_DRIFT_WARNING: f64 = 1e-4;

pub(crate) fn run(args: &SimulateArgs) -> Result<(), Failure> {
    let mut layout = args.layout.load()?;
    super::grasp::apply(&mut layout, &args.grasp)?;
    let grip = grip_flag(&layout, args.grip.as_deref())?;
    let text = std::fs::read_to_string(&args.exercise)
        .map_err(|source| modelgen::Error::Read { file: args.exercise.display().to_string(), source })?;
    let exercise = Exercise::from_yaml(&text, &args.exercise.display().to_string(), &layout)?;
    if !(args.mass_scale > 0.0 && args.mass_scale <= MAX_MASS_SCALE) {
        return Err(Failure(format!(
            "error: --mass-scale: expected a factor in (0, {MAX_MASS_SCALE}], found {}\n  hint: 1.2 makes the plant 20% heavier than the controller's model",
            args.mass_scale
        )));
    }
    let sizes: Vec<usize> = if args.all_sizes {
        (0..layout.sizes.len()).collect()
    } else {
        vec![size_index(&layout, args.size.as_deref())?]
    };
    let plant_size = args.plant_size.as_deref().map(|s| size_index(&layout, Some(s))).transpose()?;
    let mode = match args.mode {
        ModeArg::Kinematic => Mode::Kinematic,
        ModeArg::ComputedTorque => Mode::ComputedTorque,
        ModeArg::Impedance => Mode::Impedance,
    };
    if args.disturbance && mode != Mode::ComputedTorque {
        return Err(Failure(
            "error: --disturbance is for --mode computed-torque; impedance and kinematic modes apply the patient force anyway"
                .into(),
        ));
    }
    if args.disturbance && exercise.patient_force.is_none() {
        return Err(Failure(format!(
            "error: --disturbance: the exercise {} has no `patient_force` to apply",
            args.exercise.display()
        )));
    }
    let passive = passive_mask(&layout, args.passive.as_deref(), mode)?;
    let applied = exercise.patient_force.is_some()
        && (passive.iter().any(|p| *p) || modelgen::sim::patient_force_applied(mode, args.disturbance));
    if exercise.patient_force.is_some() && !applied {
        eprintln!(
            "note: computed-torque mode does not apply the exercise's patient_force; pass --disturbance to apply it to the plant as a disturbance the controller does not know about"
        );
    }
    let limits = modelgen::Limits::default();
    modelgen::sim::bounds::check_work(&exercise, &layout, sizes.len(), &limits, &args.exercise.display().to_string())?;
    let model = Model::try_new(&layout, &limits)?;
    let steps = (exercise.duration() * exercise.control_rate) as u64;
    let bar = indicatif::ProgressBar::new(steps * sizes.len() as u64);
    let mut runs = Vec::new();
    let mut summary = Map::new();
    for (k, &size) in sizes.iter().enumerate() {
        let options = Options {
            mode,
            size,
            plant_size,
            plant_mass_scale: args.mass_scale,
            disturbance: args.disturbance,
            passive: passive.clone(),
            integrator: match args.integrator {
                IntegratorArg::Rk4 => Integrator::Rk4,
                IntegratorArg::Implicit => Integrator::Implicit,
            },
        };
        let base = k as u64 * steps;
        let run =
            simulate_with(&model, &exercise, &options, &limits, &mut |done, _| bar.set_position(base + done as u64))
                .map_err(|e| Failure(format!("error: {e}")))?;
        let name = layout.sizes[size].name.clone();
        if k == 0 {
            let names: Vec<String> = sizes.iter().map(|&s| layout.sizes[s].name.clone()).collect();
            remove_stale(&args.out, &layout, &names, !args.no_plots)?;
        }
        write_run(&layout, &run, grip, &args.out.join(&name))?;
        let per_joint = |v: &[f64]| -> Map<String, serde_json::Value> {
            layout.coordinates.iter().zip(v).map(|(c, x)| (c.name.clone(), json!(x))).collect()
        };
        let mut s = json!({
            "peak_torque": per_joint(&run.summary.peak_torque),
            "peak_power": per_joint(&run.summary.peak_power),
            "rms_tracking_error": per_joint(&run.summary.rms_tracking_error),
        });
        if let Some([w_robot, w_patient, w_friction, delta_e]) = run.summary.energy {
            let residual = delta_e - (w_robot + w_patient - w_friction);
            let scale = w_robot.abs() + w_patient.abs() + w_friction.abs() + delta_e.abs();
            let relative = if scale > 0.0 { residual.abs() / scale } else { 0.0 };
            s["energy"] = json!({
                "robot_work": w_robot, "patient_work": w_patient, "friction_work": w_friction,
                "energy_change": delta_e, "balance_residual": residual, "relative_residual": relative,
            });
            if relative > ENERGY_DRIFT_WARNING {
                eprintln!(
                    "warning: size {}: the energy balance drifts by {residual:.3e} J ({:.1e} of the work done, over {ENERGY_DRIFT_WARNING:.0e}): \
                     the control step 1/{} s is too coarse for this plant (a sharp friction law?); raise the exercise's `control_rate`",
                    layout.sizes[size].name, relative, exercise.control_rate
                );
            }
        }
        let violations = modelgen::sim::joint_limits::violations(&layout, size, &run.samples);
        for v in &violations {
            eprintln!(
                "warning: size {name}: joint `{}` passes its {} limit {} ({} samples, t = {:.3} s to {:.3} s, worst {})",
                v.coordinate, v.quantity, v.limit, v.samples, v.first, v.last, v.worst
            );
        }
        s["limit_violations"] = violations
            .iter()
            .map(|v| {
                json!({"coordinate": v.coordinate, "quantity": v.quantity, "limit": v.limit, "worst": v.worst,
                       "first_s": v.first, "last_s": v.last, "samples": v.samples})
            })
            .collect();
        if let Some(g) = grasp_summary(&run, grip, &name) {
            s["grasp"] = g;
        }
        summary.insert(name.clone(), s);
        runs.push((name, run));
    }
    bar.finish_and_clear();
    let doc = json!({
        "layout": layout.name,
        "exercise": exercise.name,
        // The CLI's spelling of the mode, so the summary names what was typed.
        "mode": args.mode.to_possible_value().expect("no skipped variant").get_name(),
        "patient_force_applied": applied,
        "duration_s": exercise.duration(),
        "sample_rate_hz": exercise.sample_rate,
        "control_rate_hz": exercise.control_rate,
        "units": {"peak_torque": "N m (N for prismatic joints)", "peak_power": "W", "rms_tracking_error": "rad (m)", "energy": "J"},
        "sizes": summary,
    });
    let cause = "the simulation's energy bookkeeping overflowed: check the exercise and --mass-scale";
    let text = super::finite::json_text(&doc, cause)? + "\n";
    modelgen::emit::write_if_changed(&args.out.join("summary.json"), text.as_bytes())?;
    if !args.no_plots {
        plots(&layout, &runs, grip, &args.out.join("figures")).map_err(|e| Failure(format!("error: figures: {e}")))?;
    }
    outln!(
        "wrote {} ({} size{}) to {}",
        exercise.name,
        runs.len(),
        if runs.len() == 1 { "" } else { "s" },
        args.out.display()
    );
    Ok(())
}

/// `--grip`'s force [N]: positive, and only for a layout with `grasp:`.
fn grip_flag(layout: &Layout, text: Option<&str>) -> Result<Option<f64>, Failure> {
    let Some(text) = text else { return Ok(None) };
    if layout.grasp.is_none() {
        return Err(Failure(format!(
            "error: --grip: the layout `{}` has no `grasp:` key, so it holds no object to grip\n  hint: add a `grasp:` section (mass, stiffness, mu; see docs/layout.md#grasp), e.g. as in generated/layouts/scara.yaml",
            layout.file
        )));
    }
    let n = super::finite::number("grip", text)?;
    if n <= 0.0 {
        return Err(Failure(format!(
            "error: --grip: expected a positive grip force [N], found {n}\n  hint: the grip is the mean of the two jaws' normal forces, e.g. --grip 20"
        )));
    }
    Ok(Some(n))
}

/// The summary's `grasp` object of one run, with a warning on stderr when the
/// given grip lets the object slip.
fn grasp_summary(run: &Run, grip: Option<f64>, size: &str) -> Option<serde_json::Value> {
    let (peak, at) = modelgen::sim::grip::peak_grip_needed(&run.samples)?;
    let mut out = json!({"peak_grip_needed": peak, "peak_grip_needed_t": at});
    if let Some(report) = grip.and_then(|n| modelgen::sim::grip::check_grip(&run.samples, n)) {
        out["grip"] = json!(report.grip);
        out["slip"] = json!(report.slips());
        out["may_slip_samples"] = json!(report.may_slip_samples);
        out["slip_samples"] = json!(report.slip_samples);
        // Times only where there is one (a JSON null would read as a non-finite number).
        if let Some(t) = report.first_may_slip {
            out["first_may_slip_t"] = json!(t);
        }
        if let Some(t) = report.first_slip {
            out["first_slip_t"] = json!(t);
        }
        if report.slips() {
            eprintln!(
                "warning: size {size}: the grip {} N is below the {peak:.4} N the object needs at t = {at:.3} s: it may slip from t = {:.3} s ({} of {} samples){}",
                report.grip,
                report.first_may_slip.unwrap_or(0.0),
                report.may_slip_samples,
                run.samples.len(),
                match report.first_slip {
                    Some(t) => format!(", and slips for every friction coefficient in the range from t = {t:.3} s"),
                    None => String::new(),
                }
            );
        }
    }
    Some(out)
}

/// `--passive`'s coordinates as a per-coordinate mask (empty without the flag).
fn passive_mask(layout: &Layout, text: Option<&str>, mode: Mode) -> Result<Vec<bool>, Failure> {
    let Some(text) = text else { return Ok(Vec::new()) };
    if mode == Mode::Kinematic {
        return Err(Failure(
            "error: --passive needs --mode computed-torque or impedance: a kinematic replay moves every joint exactly"
                .into(),
        ));
    }
    let names: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    let mut mask = vec![false; names.len()];
    for name in text.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        let Some(i) = names.iter().position(|n| *n == name) else {
            return Err(Failure(format!(
                "error: --passive: `{name}` is not a coordinate; the layout's coordinates are: {}",
                names.join(", ")
            )));
        };
        mask[i] = true;
    }
    if mask.iter().all(|p| *p) {
        return Err(Failure(
            "error: --passive: every coordinate is passive, so the robot drives nothing; leave at least one out".into(),
        ));
    }
    Ok(mask)
}
