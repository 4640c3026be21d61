//! Exercises and simulation: parsing and its errors, a kinematic replay against
//! the analytic minimum-jerk profile, computed-torque tracking on the exact
//! model, the energy balance in impedance mode, and the files `simulate` writes.

#![allow(clippy::result_large_err)] // the library's errors carry their whole diagnostic

use modelgen::sim::{exercise::min_jerk, simulate, Exercise, Mode, Options};
use modelgen::{Layout, Model};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn layout(name: &str) -> Layout {
    Layout::from_file(root().join("generated/layouts").join(name)).unwrap()
}

fn exercise(text: &str, layout: &Layout) -> modelgen::Result<Exercise> {
    Exercise::from_yaml(text, "test.yaml", layout)
}

const ELBOW: &str = "name: e\nrange_of_motion: { theta4: [-0.1, 2.0] }\nsegments:\n  - sweep: { coordinate: theta4, to: 1.5, duration: 2.0 }\n";

#[test]
fn exercise_errors_name_their_place() {
    let l = layout("elbow.yaml");
    let cases = [
        ("name: e\nsegments:\n  - sweep: { coordinate: theta9, to: 1, duration: 1 }\n", "test.yaml:3:", "unknown coordinate `theta9`"),
        ("name: e\nrange_of_motion: { theta4: [0, 1] }\nsegments:\n  - sweep: { coordinate: theta4, to: 1.5, duration: 1 }\n", "test.yaml:4:", "range of motion of `theta4`"),
        ("name: e\nsegments:\n  - reach: { to: nowhere, duration: 1 }\n", "test.yaml:3:", "unknown pose `nowhere`"),
        ("name: e\nsegments:\n  - hold: { duration: -1 }\n", "test.yaml:3:", "a positive duration"),
        ("name: e\nsegments:\n  - jump: { duration: 1 }\n", "test.yaml:3:", "unknown variant `jump`"),
        ("name: e\nposes: { rest: [0, 1] }\nsegments: []\n", "test.yaml:2:", "1 finite values"),
    ];
    for (text, place, fragment) in cases {
        let err = exercise(text, &l).unwrap_err().to_string();
        assert!(err.contains(place) && err.contains(fragment) && err.contains("hint:"), "{err}");
    }
}

#[test]
fn kinematic_replay_follows_the_minimum_jerk_profile() {
    let l = layout("elbow.yaml");
    let ex = exercise(ELBOW, &l).unwrap();
    assert_eq!(ex.duration(), 4.0);
    let run = simulate(
        &Model::new(&l),
        &ex,
        &Options { mode: Mode::Kinematic, size: 1, plant_size: None, plant_mass_scale: 1.0 },
        &mut |_, _| {},
    )
    .unwrap();
    assert_eq!(run.samples.len(), 401);
    for s in &run.samples {
        let (leg, tau) = if s.t <= 2.0 { (1.0, s.t / 2.0) } else { (-1.0, (s.t - 2.0) / 2.0) };
        let (p, v, a) = min_jerk(tau);
        let base = if leg > 0.0 { 0.0 } else { 1.5 };
        assert!((s.q[0] - (base + leg * 1.5 * p)).abs() < 1e-12, "t = {}", s.t);
        assert!((s.qd[0] - leg * 1.5 * v / 2.0).abs() < 1e-12);
        assert!((s.qdd[0] - leg * 1.5 * a / 4.0).abs() < 1e-12);
    }
    assert!(run.summary.rms_tracking_error[0] == 0.0);
}

#[test]
fn computed_torque_tracks_on_the_exact_model_and_suffers_from_mismatch() {
    let l = layout("upper_limb.yaml");
    let text = std::fs::read_to_string(root().join("generated/exercises/upper_limb_rehab.yaml")).unwrap();
    let mut ex = exercise(&text, &l).unwrap();
    ex.segments.truncate(2);
    ex.patient_force = None; // the controller knows every force
    let model = Model::new(&l);
    let exact = simulate(
        &model,
        &ex,
        &Options { mode: Mode::ComputedTorque, size: 1, plant_size: None, plant_mass_scale: 1.0 },
        &mut |_, _| {},
    )
    .unwrap();
    let worst = exact.summary.rms_tracking_error.iter().fold(0.0f64, |m, e| m.max(*e));
    // The patient force is unknown to the controller: a small, bounded error remains.
    // Exact up to the zero-order hold of τ over each 1 ms step.
    assert!(worst < 2e-3, "RMS tracking error {worst}");
    let wrong = simulate(
        &model,
        &ex,
        &Options { mode: Mode::ComputedTorque, size: 1, plant_size: None, plant_mass_scale: 1.2 },
        &mut |_, _| {},
    )
    .unwrap();
    let worse = wrong.summary.rms_tracking_error.iter().fold(0.0f64, |m, e| m.max(*e));
    assert!(worse > worst, "+20 % masses should track worse: {worse} vs {worst}");
    assert!(worse < 0.1, "but stay bounded (the sweeps span over 1 rad): {worse}");
}

#[test]
fn impedance_mode_balances_energy() {
    let l = layout("upper_limb.yaml");
    let text = std::fs::read_to_string(root().join("generated/exercises/upper_limb_rehab.yaml")).unwrap();
    let mut ex = exercise(&text, &l).unwrap();
    ex.segments.truncate(3);
    let run = simulate(
        &Model::new(&l),
        &ex,
        &Options { mode: Mode::Impedance, size: 2, plant_size: None, plant_mass_scale: 1.0 },
        &mut |_, _| {},
    )
    .unwrap();
    let [robot, patient, friction, delta] = run.summary.energy.unwrap();
    let residual = delta - (robot + patient - friction);
    let scale = robot.abs() + patient.abs() + friction.abs();
    assert!(friction > 0.0, "friction dissipates");
    assert!(
        residual.abs() < 1e-6 * scale.max(1.0),
        "ΔE {delta} vs W_robot {robot} + W_patient {patient} − W_friction {friction}"
    );
}

#[test]
fn simulate_writes_csv_summary_and_figures() {
    let out = std::env::temp_dir().join(format!("modelgen-sim-{}", std::process::id()));
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_modelgen"))
        .args([
            "simulate",
            "generated/layouts/elbow.yaml",
            "--exercise",
            "generated/exercises/elbow_flexion.yaml",
            "--all-sizes",
            "--out",
        ])
        .arg(&out)
        .current_dir(root())
        .status()
        .unwrap();
    assert!(status.success());
    let header = std::fs::read_to_string(out.join("large/torque_total.csv")).unwrap();
    assert!(header.starts_with("t [s],theta4 [N m]\n"), "{}", &header[..40]);
    let q = std::fs::read_to_string(out.join("small/joint_velocity.csv")).unwrap();
    assert!(q.starts_with("t [s],theta4 [rad/s]\n"));
    let points = std::fs::read_to_string(out.join("medium/point_position.csv")).unwrap();
    assert!(points.lines().next().unwrap().contains("M_z [m]"));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!(
        summary["sizes"]["large"]["peak_torque"]["theta4"].as_f64().unwrap()
            > summary["sizes"]["small"]["peak_torque"]["theta4"].as_f64().unwrap()
    );
    for stem in [
        "joint_displacement",
        "joint_velocity",
        "joint_acceleration",
        "torques",
        "sizes_total_torque",
        "end_point_path",
    ] {
        let png = std::fs::read(out.join(format!("figures/{stem}.png"))).unwrap();
        assert!(png.len() > 1000 && png.starts_with(b"\x89PNG\r\n\x1a\n"), "{stem}.png");
        let svg = std::fs::read_to_string(out.join(format!("figures/{stem}.svg"))).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>") && svg.contains("<text"), "{stem}.svg");
    }
    std::fs::remove_dir_all(&out).unwrap();
}
