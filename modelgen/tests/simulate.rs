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
        &Options {
            mode: Mode::Kinematic,
            size: 1,
            plant_size: None,
            plant_mass_scale: 1.0,
            disturbance: false,
            passive: vec![],
            integrator: Default::default(),
        },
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
        &Options {
            mode: Mode::ComputedTorque,
            size: 1,
            plant_size: None,
            plant_mass_scale: 1.0,
            disturbance: false,
            passive: vec![],
            integrator: Default::default(),
        },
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
        &Options {
            mode: Mode::ComputedTorque,
            size: 1,
            plant_size: None,
            plant_mass_scale: 1.2,
            disturbance: false,
            passive: vec![],
            integrator: Default::default(),
        },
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
        &Options {
            mode: Mode::Impedance,
            size: 2,
            plant_size: None,
            plant_mass_scale: 1.0,
            disturbance: false,
            passive: vec![],
            integrator: Default::default(),
        },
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
        "joint_displacement_medium",
        "joint_velocity_small",
        "joint_acceleration_large",
        "torques_medium",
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

/// A patient force must act at an interaction point: anywhere else it would
/// have no Jacobian in Σ JᵀΓ and be dropped, so it is an error at its key.
#[test]
fn a_patient_force_off_an_interaction_point_is_an_error() {
    let text = format!("{ELBOW}patient_force: {{ point: M, force: [0, 0, -5] }}\n");
    let err = exercise(&text, &layout("elbow.yaml")).unwrap_err().to_string();
    assert!(err.contains("test.yaml:5:") && err.contains("interaction point") && err.contains("hint:"), "{err}");
    let l = layout("upper_limb.yaml");
    let on =
        "name: e\nsegments:\n  - hold: { duration: 0.1 }\npatient_force: { point: forearm_cuff, force: [0, 0, -5] }\n";
    assert!(exercise(on, &l).is_ok());
    let off = "name: e\nsegments:\n  - hold: { duration: 0.1 }\npatient_force: { point: G, force: [0, 0, -5] }\n";
    let err = exercise(off, &l).unwrap_err().to_string();
    assert!(err.contains("test.yaml:4:") && err.contains("upper_arm_cuff, forearm_cuff, T"), "{err}");
}

/// Computed torque runs without the patient force unless it is asked for as a
/// disturbance: then the plant feels it and tracking suffers.
#[test]
fn computed_torque_applies_the_patient_force_only_as_a_disturbance() {
    let l = layout("upper_limb.yaml");
    let text = std::fs::read_to_string(root().join("generated/exercises/upper_limb_rehab.yaml")).unwrap();
    let mut with_force = exercise(&text, &l).unwrap();
    with_force.segments.truncate(1);
    assert!(with_force.patient_force.is_some());
    let mut without = with_force.clone();
    without.patient_force = None;
    let model = Model::new(&l);
    let run = |ex: &Exercise, mode: Mode, disturbance: bool| {
        let options = Options {
            mode,
            size: 1,
            plant_size: None,
            plant_mass_scale: 1.0,
            disturbance,
            passive: vec![],
            integrator: Default::default(),
        };
        simulate(&model, ex, &options, &mut |_, _| {})
    };
    let worst = |r: &modelgen::sim::Run| r.summary.rms_tracking_error.iter().fold(0.0f64, |m, e| m.max(*e));
    let ignored = run(&with_force, Mode::ComputedTorque, false).unwrap();
    let none = run(&without, Mode::ComputedTorque, false).unwrap();
    assert_eq!(ignored.summary.rms_tracking_error, none.summary.rms_tracking_error);
    assert!(ignored.samples.iter().all(|s| s.torque[4].iter().all(|&x| x == 0.0)), "no external torque");
    let disturbed = run(&with_force, Mode::ComputedTorque, true).unwrap();
    assert!(worst(&disturbed) > 10.0 * worst(&none), "{} vs {}", worst(&disturbed), worst(&none));
    assert!(disturbed.samples.iter().any(|s| s.torque[4].iter().any(|&x| x != 0.0)), "the plant feels Γ");
    let err = run(&with_force, Mode::Impedance, true).unwrap_err();
    assert!(err.contains("computed-torque"), "{err}");
    let err = run(&without, Mode::ComputedTorque, true).unwrap_err();
    assert!(err.contains("patient_force"), "{err}");
}

fn modelgen(args: &[&str], out: &std::path::Path) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).arg(out).current_dir(root()).output().unwrap()
}

/// Re-running into the same directory removes what the earlier run wrote for
/// sizes it does not run now (and only that); the summary spells the mode as
/// the CLI does; every size gets its per-joint figures.
#[test]
fn a_rerun_leaves_no_stale_sizes_and_keeps_other_files() {
    let out = std::env::temp_dir().join(format!("modelgen-rerun-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let base = ["simulate", "generated/layouts/elbow.yaml", "--exercise", "generated/exercises/elbow_flexion.yaml"];
    let all = modelgen(&[&base[..], &["--all-sizes", "--mode", "computed-torque", "--out"]].concat(), &out);
    assert!(all.status.success(), "{}", String::from_utf8_lossy(&all.stderr));
    for size in ["small", "medium", "large"] {
        for stem in ["joint_displacement", "joint_velocity", "joint_acceleration", "torques", "point_velocity"] {
            assert!(out.join(format!("figures/{stem}_{size}.png")).exists(), "{stem}_{size}.png");
        }
    }
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(summary.contains("\"mode\": \"computed-torque\""), "{summary}");
    std::fs::write(out.join("large/notes.txt"), "mine").unwrap();
    std::fs::write(out.join("figures/mine.png"), "mine").unwrap();
    let one = modelgen(&[&base[..], &["--size", "small", "--out"]].concat(), &out);
    assert!(one.status.success(), "{}", String::from_utf8_lossy(&one.stderr));
    assert!(out.join("small/torque_total.csv").exists() && out.join("figures/torques_small.svg").exists());
    assert!(!out.join("medium").exists(), "medium/ is stale");
    assert!(!out.join("large/torque_total.csv").exists(), "large/ CSV is stale");
    assert!(out.join("large/notes.txt").exists() && out.join("figures/mine.png").exists(), "a user's files stay");
    for stale in ["torques_large.png", "joint_velocity_medium.svg", "sizes_total_torque.png"] {
        assert!(!out.join("figures").join(stale).exists(), "{stale} is stale");
    }
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(summary.contains("\"mode\": \"kinematic\"") && !summary.contains("\"large\""), "{summary}");
    std::fs::remove_dir_all(&out).unwrap();
}

/// A sharp friction law at too coarse a step breaks the energy balance: the
/// CLI says so on stderr (and in summary.json), not only in the summary.
#[test]
fn an_energy_balance_that_drifts_warns_on_stderr() {
    let dir = std::env::temp_dir().join(format!("modelgen-drift-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let exercise = |rate: u32| {
        let path = dir.join(format!("scara_{rate}.yaml"));
        let text = format!(
            "name: slide\ncontrol_rate: {rate}\nsample_rate: 50\nsegments:\n  - sweep: {{ coordinate: P, to: 0.1, duration: 0.5 }}\n  - sinusoid: {{ coordinate: theta1, amplitude: 0.5, frequency: 2, cycles: 2 }}\n"
        );
        std::fs::write(&path, text).unwrap();
        path.display().to_string()
    };
    let run = |rate: u32| {
        let file = exercise(rate);
        let mut args = vec!["simulate", "generated/layouts/scara.yaml", "--exercise", &file, "--mode", "impedance"];
        if rate < 1000 {
            args.push("--no-plots");
        }
        args.push("--out");
        let out = modelgen(&args, &dir.join(format!("out_{rate}")));
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stderr).unwrap()
    };
    let coarse = run(100);
    assert!(coarse.contains("warning:") && coarse.contains("energy balance drifts"), "{coarse}");
    let fine = run(4000);
    assert!(!fine.contains("energy balance"), "{fine}");
    // The prismatic joint P: its torque panel is a force, its displacement in m.
    let figures = dir.join("out_4000/figures");
    let find = |prefix: &str| {
        let entry = std::fs::read_dir(&figures).unwrap().map(|e| e.unwrap().path()).find(|p| {
            let name = p.file_name().unwrap().to_string_lossy().to_string();
            name.starts_with(prefix) && name.ends_with(".svg")
        });
        std::fs::read_to_string(entry.unwrap_or_else(|| panic!("no {prefix}*.svg"))).unwrap()
    };
    let torques = find("torques_");
    assert!(torques.contains("force [N]") && torques.contains("torque [N m]"), "a prismatic joint's panel is a force");
    let displacement = find("joint_displacement_");
    assert!(displacement.contains("[m]") && displacement.contains("[rad]"), "one panel per unit");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `--passive`: the passive joint's applied torque is zero at every sample
/// (the plant's inverse dynamics at the simulated state, so this checks the
/// whole loop), the patient force moves it away from the exercise, and with
/// computed torque the combined dynamics keep the driven joints on track.
#[test]
fn passive_joints_get_no_motor_torque_and_the_others_still_track() {
    let l = layout("upper_limb.yaml");
    let text = std::fs::read_to_string(root().join("generated/exercises/upper_limb_rehab.yaml")).unwrap();
    let mut ex = exercise(&text, &l).unwrap();
    ex.segments.truncate(2);
    assert!(ex.patient_force.is_some(), "the patient moves the passive joint");
    let elbow = l.coordinates.iter().position(|c| c.name == "theta4").unwrap();
    let mut passive = vec![false; l.dof()];
    passive[elbow] = true;
    let model = Model::new(&l);
    for mode in [Mode::ComputedTorque, Mode::Impedance] {
        let options = Options {
            mode,
            size: 1,
            plant_size: None,
            plant_mass_scale: 1.0,
            disturbance: false,
            passive: passive.clone(),
            integrator: Default::default(),
        };
        let run = simulate(&model, &ex, &options, &mut |_, _| {}).unwrap();
        let peak: f64 = run.samples.iter().flat_map(|s| s.torque[5].iter()).fold(0.0, |m, t| m.max(t.abs()));
        for s in &run.samples {
            let tau = s.torque[5][elbow];
            assert!(tau.abs() <= 1e-9 * peak, "{mode:?}: the passive elbow's torque {tau} at t = {}", s.t);
        }
        assert!(run.summary.rms_tracking_error[elbow] > 1e-2, "{mode:?}: the passive elbow followed the exercise");
        if mode == Mode::ComputedTorque {
            // Without the patient's force (which the controller cannot know)
            // the combined dynamics keep every driven joint on its track.
            let mut quiet = ex.clone();
            quiet.patient_force = None;
            let run = simulate(&model, &quiet, &options, &mut |_, _| {}).unwrap();
            // At every sample the plant's q̈ of a driven joint is exactly the
            // commanded q̈_d + K_d ė + K_p e (K_p = 400, K_d = 40).
            for s in &run.samples {
                let d = quiet.desired(s.t);
                for i in (0..l.dof()).filter(|&i| i != elbow) {
                    let v = d.qdd[i] + 40.0 * (d.qd[i] - s.qd[i]) + 400.0 * (d.q[i] - s.q[i]);
                    assert!(
                        (s.qdd[i] - v).abs() <= 1e-8 * (1.0 + v.abs()),
                        "t = {}: joint {i}: {} vs {v}",
                        s.t,
                        s.qdd[i]
                    );
                }
            }
            assert!(run.summary.rms_tracking_error[elbow] > 1e-2, "the passive elbow fell under gravity");
        }
    }
    let kinematic = Options {
        mode: Mode::Kinematic,
        size: 1,
        plant_size: None,
        plant_mass_scale: 1.0,
        disturbance: false,
        passive,
        integrator: Default::default(),
    };
    assert!(simulate(&model, &ex, &kinematic, &mut |_, _| {}).unwrap_err().contains("dynamic mode"));
}
