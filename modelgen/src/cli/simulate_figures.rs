//! The figures of `modelgen simulate`: per size, the joints' displacement,
//! velocity and acceleration and the inertial, Coriolis, gravity and total
//! torques per link (the paper's result plots), the grip force of a grasp,
//! and the figures comparing the sizes.

use super::plots::{figure, Line, Panel};
use modelgen::layout::{JointKind, Layout};
use modelgen::sim::Run;
use std::path::Path;

/// One figure line, decimated to `Limits::max_plot_points` (drawing cost grows with points).
fn series(run: &Run, f: impl Fn(&modelgen::sim::Sample) -> f64) -> Vec<(f64, f64)> {
    let xy = run.samples.iter().map(|s| (s.t, f(s))).collect();
    modelgen::sim::bounds::decimate(xy, modelgen::Limits::default().max_plot_points)
}

fn prismatic(layout: &Layout, i: usize) -> bool {
    matches!(layout.joints[layout.coordinates[i].joint].kind, JointKind::Prismatic { .. })
}

/// The y label of coordinate `i`'s torque: a prismatic joint's is a force.
fn torque_label(layout: &Layout, i: usize, what: &str) -> String {
    if prismatic(layout, i) {
        format!("{what} force [N]")
    } else {
        format!("{what} torque [N m]")
    }
}

/// The stems of the figures drawn for every size (`<stem>_<size>`).
pub(super) const PER_SIZE_FIGURES: [&str; 8] = [
    "grip_force",
    "joint_displacement",
    "joint_velocity",
    "joint_acceleration",
    "point_displacement",
    "point_velocity",
    "point_acceleration",
    "torques",
];

/// The stems of the figures comparing all sizes.
pub(super) const SHARED_FIGURES: [&str; 2] = ["sizes_total_torque", "end_point_path"];

/// The per-size figures of one run, in `dir`, each named `<stem>_<size>`.
fn size_figures(layout: &Layout, size: &str, run: &Run, dir: &Path) -> Result<(), String> {
    let coords: Vec<String> = layout.coordinates.iter().map(|c| c.name.clone()).collect();
    let columns = if coords.len() > 1 { 2 } else { 1 };
    // One panel per unit: revolute coordinates in rad, prismatic ones in m.
    let groups: Vec<(&str, Vec<usize>)> = [("rad", false), ("m", true)]
        .into_iter()
        .map(|(unit, p)| (unit, (0..coords.len()).filter(|&i| prismatic(layout, i) == p).collect::<Vec<_>>()))
        .filter(|(_, members)| !members.is_empty())
        .collect();
    for (stem, title, rate, pick) in [
        ("joint_displacement", "Joint displacement", "", 0),
        ("joint_velocity", "Joint velocity", "/s", 1),
        ("joint_acceleration", "Joint acceleration", "/s²", 2),
    ] {
        let panels: Vec<Panel> = groups
            .iter()
            .map(|(unit, members)| Panel {
                title: match (groups.len(), *unit) {
                    (1, _) => format!("{title} ({size})"),
                    (_, "rad") => format!("revolute joints ({size})"),
                    _ => format!("prismatic joints ({size})"),
                },
                x_label: "t [s]".into(),
                y_label: format!("[{unit}{rate}]"),
                lines: members
                    .iter()
                    .map(|&i| Line { label: coords[i].clone(), xy: series(run, |s| [s.q[i], s.qd[i], s.qdd[i]][pick]) })
                    .collect(),
            })
            .collect();
        let n = panels.len();
        figure(dir, &format!("{stem}_{size}"), &format!("{title} of the robot's joints, size {size}"), &panels, n)?;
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
        let columns = if panels.len() > 1 { 2 } else { 1 };
        figure(dir, &format!("{stem}_{size}"), &format!("{title}, size {size}"), &panels, columns)?;
    }
    let labels = ["inertial", "Coriolis", "gravity", "total"];
    let panels: Vec<Panel> = coords
        .iter()
        .enumerate()
        .map(|(i, c)| Panel {
            title: c.clone(),
            x_label: "t [s]".into(),
            y_label: torque_label(layout, i, ""),
            lines: [0usize, 1, 2, 5]
                .iter()
                .zip(labels)
                .map(|(&k, l)| Line { label: l.into(), xy: series(run, |s| s.torque[k][i]) })
                .collect(),
        })
        .collect();
    figure(
        dir,
        &format!("torques_{size}"),
        &format!("Inertial, Coriolis, gravity and total torques per joint, size {size}"),
        &panels,
        columns,
    )
}

/// The grip force figure of one run with a grasp: the grip needed (and the
/// grip below which the object slips for every μ) over time, and `--grip`.
fn grip_figure(size: &str, run: &Run, grip: Option<f64>, dir: &Path) -> Result<(), String> {
    let g = |f: fn(&modelgen::sim::grip::GraspSample) -> f64| {
        move |s: &modelgen::sim::Sample| s.grasp.as_ref().map_or(f64::NAN, f)
    };
    let mut lines = vec![
        Line { label: "grip needed (μ_min)".into(), xy: series(run, g(|x| x.grip_needed())) },
        Line { label: "slips below (μ_max)".into(), xy: series(run, g(|x| x.grip_slipping())) },
    ];
    if let Some(n) = grip {
        lines.push(Line { label: format!("grip {n} N"), xy: series(run, |_| n) });
    }
    let panels = [
        Panel { title: format!("grip force ({size})"), x_label: "t [s]".into(), y_label: "[N]".into(), lines },
        Panel {
            title: format!("jaw forces ({size})"),
            x_label: "t [s]".into(),
            y_label: "[N]".into(),
            lines: vec![
                Line { label: "N_L − N_R".into(), xy: series(run, g(|x| x.normal_force_difference)) },
                Line { label: "F_y per jaw".into(), xy: series(run, g(|x| x.friction_per_jaw[0])) },
                Line { label: "F_z per jaw".into(), xy: series(run, g(|x| x.friction_per_jaw[1])) },
            ],
        },
    ];
    figure(dir, &format!("grip_force_{size}"), &format!("Grip force the grasped object needs, size {size}"), &panels, 2)
}

/// Every figure: the per-size ones for each run, then those comparing sizes.
pub(super) fn plots(layout: &Layout, runs: &[(String, Run)], grip: Option<f64>, dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    for (size, run) in runs {
        size_figures(layout, size, run, dir)?;
        if layout.grasp.is_some() {
            grip_figure(size, run, grip, dir)?;
        }
    }
    let columns = if layout.dof() > 1 { 2 } else { 1 };
    if runs.len() > 1 {
        let panels: Vec<Panel> = layout
            .coordinates
            .iter()
            .enumerate()
            .map(|(i, c)| Panel {
                title: c.name.clone(),
                x_label: "t [s]".into(),
                y_label: torque_label(layout, i, "total"),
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
