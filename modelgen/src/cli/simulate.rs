//! `modelgen simulate`: an exercise on a layout, per size, to CSV, a summary
//! JSON and figures (see `modelgen::sim` for the modes).

use super::plots::{figure, Line, Panel};
use super::{size_index, Failure, LayoutArgs};
use clap::ValueEnum;
use modelgen::layout::{JointKind, Layout};
use modelgen::sim::{simulate_with, Exercise, Mode, Options, Run};
use modelgen::Model;
use serde_json::{json, Map};
use std::path::{Path, PathBuf};

#[derive(Copy, Clone, PartialEq, Eq, ValueEnum)]
pub(crate) enum ModeArg {
    Kinematic,
    ComputedTorque,
    Impedance,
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
    /// Plant size preset, when it differs from the controller's model (model mismatch).
    #[arg(long)]
    plant_size: Option<String>,
    /// Factor on the plant's masses and inertias (model mismatch), e.g. 1.2.
    #[arg(long, default_value_t = 1.0)]
    mass_scale: f64,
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
fn write_run(layout: &Layout, run: &Run, dir: &Path) -> Result<(), Failure> {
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
    Ok(())
}

/// Largest `--mass-scale`: a plant a thousand times heavier is no model mismatch.
const MAX_MASS_SCALE: f64 = 1e3;

/// One figure line, decimated to `Limits::max_plot_points` (drawing cost grows with points).
fn series(run: &Run, f: impl Fn(&modelgen::sim::Sample) -> f64) -> Vec<(f64, f64)> {
    let xy = run.samples.iter().map(|s| (s.t, f(s))).collect();
    modelgen::sim::bounds::decimate(xy, modelgen::Limits::default().max_plot_points)
}

fn plots(layout: &Layout, runs: &[(String, Run)], dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    let coords: Vec<String> = layout.coordinates.iter().map(|c| c.name.clone()).collect();
    let (size, run) = &runs[runs.len() / 2];
    let columns = if coords.len() > 1 { 2 } else { 1 };
    for (stem, title, rate, pick) in [
        ("joint_displacement", "Joint displacement", "", 0),
        ("joint_velocity", "Joint velocity", "/s", 1),
        ("joint_acceleration", "Joint acceleration", "/s²", 2),
    ] {
        let lines = coords
            .iter()
            .enumerate()
            .map(|(i, c)| Line { label: c.clone(), xy: series(run, |s| [s.q[i], s.qd[i], s.qdd[i]][pick]) })
            .collect();
        let panel = Panel {
            title: format!("{title} ({size})"),
            x_label: "t [s]".into(),
            y_label: format!("[rad{rate} or m{rate}]"),
            lines,
        };
        figure(dir, stem, &format!("{title} of the robot's joints, size {size}"), &[panel], 1)?;
    }
    // The paper's Figs. 10, 21, 22 plot the joints' translational displacement,
    // velocity and acceleration: one panel per actuated joint point and the end.
    let mut shown: Vec<usize> =
        layout.joints.iter().filter(|j| j.coordinate.is_some()).filter_map(|j| layout.point(&j.name)).collect();
    shown.push(layout.end_point);
    shown.dedup();
    for (stem, title, unit, k) in [
        ("point_displacement", "Translational displacement of the joints", "m", 0),
        ("point_velocity", "Translational velocity of the joints", "m/s", 1),
        ("point_acceleration", "Translational acceleration of the joints", "m/s²", 2),
    ] {
        let panels: Vec<Panel> = shown
            .iter()
            .map(|&p| Panel {
                title: format!("point {}", layout.points[p].name),
                x_label: "t [s]".into(),
                y_label: format!("[{unit}]"),
                lines: ["x", "y", "z"]
                    .iter()
                    .enumerate()
                    .map(|(a, name)| Line { label: (*name).into(), xy: series(run, |s| s.points[p][3 * k + a]) })
                    .collect(),
            })
            .collect();
        figure(dir, stem, &format!("{title}, size {size}"), &panels, if panels.len() > 1 { 2 } else { 1 })?;
    }
    let labels = ["inertial", "Coriolis", "gravity", "total"];
    let panels: Vec<Panel> = coords
        .iter()
        .enumerate()
        .map(|(i, c)| Panel {
            title: c.clone(),
            x_label: "t [s]".into(),
            y_label: "torque [N m]".into(),
            lines: [0usize, 1, 2, 5]
                .iter()
                .zip(labels)
                .map(|(&k, l)| Line { label: l.into(), xy: series(run, |s| s.torque[k][i]) })
                .collect(),
        })
        .collect();
    figure(
        dir,
        "torques",
        &format!("Inertial, Coriolis, gravity and total torques per joint, size {size}"),
        &panels,
        columns,
    )?;
    if runs.len() > 1 {
        let panels: Vec<Panel> = coords
            .iter()
            .enumerate()
            .map(|(i, c)| Panel {
                title: c.clone(),
                x_label: "t [s]".into(),
                y_label: "total torque [N m]".into(),
                lines: runs
                    .iter()
                    .map(|(name, r)| Line { label: name.clone(), xy: series(r, |s| s.torque[5][i]) })
                    .collect(),
            })
            .collect();
        figure(dir, "sizes_total_torque", "Total joint torque for every body size", &panels, columns)?;
    }
    let end = layout.end_point;
    let name = &layout.points[end].name;
    let panels: Vec<Panel> = [(0, 1, "x", "y"), (0, 2, "x", "z"), (1, 2, "y", "z")]
        .iter()
        .map(|&(a, b, la, lb)| Panel {
            title: format!("{la}{lb} projection"),
            x_label: format!("{la} [m]"),
            y_label: format!("{lb} [m]"),
            lines: runs
                .iter()
                .map(|(n, r)| Line {
                    label: n.clone(),
                    xy: modelgen::sim::bounds::decimate(
                        r.samples.iter().map(|s| (s.points[end][a], s.points[end][b])).collect(),
                        modelgen::Limits::default().max_plot_points,
                    ),
                })
                .collect(),
        })
        .collect();
    figure(dir, "end_point_path", &format!("Path of the end point {name}"), &panels, 3)
}

pub(crate) fn run(args: &SimulateArgs) -> Result<(), Failure> {
    let layout = args.layout.load()?;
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
    let limits = modelgen::Limits::default();
    modelgen::sim::bounds::check_work(&exercise, &layout, sizes.len(), &limits, &args.exercise.display().to_string())?;
    let model = Model::try_new(&layout, &limits)?;
    let steps = (exercise.duration() * exercise.control_rate) as u64;
    let bar = indicatif::ProgressBar::new(steps * sizes.len() as u64);
    let mut runs = Vec::new();
    let mut summary = Map::new();
    for (k, &size) in sizes.iter().enumerate() {
        let options = Options { mode, size, plant_size, plant_mass_scale: args.mass_scale };
        let base = k as u64 * steps;
        let run =
            simulate_with(&model, &exercise, &options, &limits, &mut |done, _| bar.set_position(base + done as u64))
                .map_err(|e| Failure(format!("error: {e}")))?;
        let name = layout.sizes[size].name.clone();
        write_run(&layout, &run, &args.out.join(&name))?;
        let per_joint = |v: &[f64]| -> Map<String, serde_json::Value> {
            layout.coordinates.iter().zip(v).map(|(c, x)| (c.name.clone(), json!(x))).collect()
        };
        let mut s = json!({
            "peak_torque": per_joint(&run.summary.peak_torque),
            "peak_power": per_joint(&run.summary.peak_power),
            "rms_tracking_error": per_joint(&run.summary.rms_tracking_error),
        });
        if let Some([w_robot, w_patient, w_friction, delta_e]) = run.summary.energy {
            s["energy"] = json!({
                "robot_work": w_robot, "patient_work": w_patient, "friction_work": w_friction,
                "energy_change": delta_e, "balance_residual": delta_e - (w_robot + w_patient - w_friction),
            });
        }
        summary.insert(name.clone(), s);
        runs.push((name, run));
    }
    bar.finish_and_clear();
    let doc = json!({
        "layout": layout.name,
        "exercise": exercise.name,
        "mode": format!("{:?}", mode).to_lowercase(),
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
        plots(&layout, &runs, &args.out.join("figures")).map_err(|e| Failure(format!("error: figures: {e}")))?;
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
