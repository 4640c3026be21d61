//! `modelgen excite`: the CSV's rates are the derivatives of its positions
//! (finite differences), every limit holds at every row, the reported
//! condition number equals one computed here from `modelgen eval`'s
//! `base_regressor` at the CSV's rows, the search improves on its start, the
//! exercise file runs in `simulate`, bad input names its flag, and one seed
//! gives one set of bytes.

#![allow(clippy::result_large_err)] // the library's errors carry their whole diagnostic

use modelgen::nalgebra::DMatrix;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn layout(name: &str) -> String {
    root().join("generated/layouts").join(name).display().to_string()
}

fn modelgen(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).output().unwrap()
}

fn ok(args: &[&str]) -> String {
    let out = modelgen(args);
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

fn fresh_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("modelgen-excite-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Header and rows of a CSV of numbers.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    (header, rows)
}

/// A quick excitation of the SCARA (RRPR): short period, few samples.
const QUICK: [&str; 10] = ["--period", "2", "--rate", "200", "--harmonics", "3", "--samples", "20", "--format", "json"];

fn excite(layout_file: &str, out: &Path, extra: &[&str]) -> Value {
    let out = out.display().to_string();
    let mut args = vec!["excite", layout_file, "--out", &out];
    args.extend(QUICK);
    args.extend(extra);
    if !extra.contains(&"--evaluations") {
        args.extend(["--evaluations", "150"]);
    }
    serde_json::from_str(&ok(&args)).unwrap()
}

#[test]
fn rates_are_the_derivatives_of_the_positions_and_the_limits_hold() {
    let dir = fresh_dir("derivatives");
    let csv = dir.join("traj.csv");
    let extra = [
        "--range",
        "theta1=-0.3,0.9",
        "--range",
        "P=-0.05,0.02",
        "--max-velocity",
        "0.8",
        "--max-velocity",
        "P=0.05",
        "--max-acceleration",
        "theta4=0.7",
    ];
    let doc = excite(&layout("scara.yaml"), &csv, &extra);
    let (header, rows) = read_csv(&csv);
    let coords = ["theta1", "theta2", "P", "theta4"];
    let mut expected = vec!["t".to_string()];
    for k in ["q", "qd", "qdd"] {
        expected.extend(coords.iter().map(|c| format!("{k}_{c}")));
    }
    assert_eq!(header, expected);
    assert_eq!(rows.len(), 400, "one period of 2 s at 200 Hz");
    let dof = coords.len();
    let h = 1.0 / 200.0;
    for (i, c) in coords.iter().enumerate() {
        let limits = &doc["limits"][c];
        let (lo, hi, v) = (
            limits["min"].as_f64().unwrap(),
            limits["max"].as_f64().unwrap(),
            limits["max_velocity"].as_f64().unwrap(),
        );
        match *c {
            "theta1" => assert_eq!((lo, hi, v), (-0.3, 0.9, 0.8)),
            "P" => assert_eq!((lo, hi, v), (-0.05, 0.02, 0.05)),
            _ => assert_eq!((lo, hi, v), (-1.0, 1.0, 0.8), "the documented default range"),
        }
        let column = |k: usize| rows.iter().map(|r| r[1 + k * dof + i]).collect::<Vec<f64>>();
        let (q, qd, qdd) = (column(0), column(1), column(2));
        assert!(q.iter().all(|x| (lo..=hi).contains(x)), "{c} leaves [{lo}, {hi}]");
        assert!(qd.iter().all(|x| x.abs() <= v), "{c} is faster than {v}");
        match limits.get("max_acceleration").and_then(Value::as_f64) {
            Some(a) => {
                assert_eq!((*c, a), ("theta4", 0.7));
                assert!(qdd.iter().all(|x| x.abs() <= a), "{c} accelerates more than {a}");
            }
            None => assert_ne!(*c, "theta4", "no acceleration limit unless asked for"),
        }
        assert!(qd[0].abs() < 1e-12 && qdd[0].abs() < 1e-12, "{c} starts at rest");
        // Central differences: error h²/6 |q⃛|, far below these tolerances.
        let scale = |x: &[f64]| x.iter().fold(0.0_f64, |m, y| m.max(y.abs())).max(1e-9);
        for n in 1..rows.len() - 1 {
            let dq = (q[n + 1] - q[n - 1]) / (2.0 * h);
            let dqd = (qd[n + 1] - qd[n - 1]) / (2.0 * h);
            assert!((dq - qd[n]).abs() < 1e-3 * scale(&qd), "{c} at row {n}: {dq} vs {}", qd[n]);
            assert!((dqd - qdd[n]).abs() < 1e-3 * scale(&qdd), "{c} at row {n}: {dqd} vs {}", qdd[n]);
        }
        // Periodic: the row after the last is the first.
        let last = rows.len() - 1;
        assert!(((q[0] - q[last]) / h - qd[last]).abs() < 1e-3 * scale(&qd));
    }
}

#[test]
fn the_reported_condition_number_is_the_stacked_base_regressor_s() {
    let dir = fresh_dir("condition");
    let csv = dir.join("traj.csv");
    let doc = excite(&layout("scara.yaml"), &csv, &[]);
    let (_, rows) = read_csv(&csv);
    // 20 instants of a 2 s period at 200 Hz: every 20th row.
    let dof = 4;
    let mut stacked: Vec<f64> = Vec::new();
    let mut n_base = 0;
    for row in rows.iter().step_by(20) {
        let list = |k: usize| {
            row[1 + k * dof..1 + (k + 1) * dof].iter().map(|v| format!("{v:?}")).collect::<Vec<_>>().join(",")
        };
        let (q, qd, qdd) = (list(0), list(1), list(2));
        let out = ok(&["eval", &layout("scara.yaml"), "--q", &q, "--qd", &qd, "--qdd", &qdd, "--format", "json"]);
        let v: Value = serde_json::from_str(&out).unwrap();
        for r in v["base_regressor"].as_array().unwrap() {
            let r: Vec<f64> = r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
            n_base = r.len();
            stacked.extend(r);
        }
    }
    assert_eq!(n_base as u64, doc["n_base"].as_u64().unwrap());
    let w = DMatrix::from_row_slice(stacked.len() / n_base, n_base, &stacked);
    let s = w.singular_values();
    let here = s.max() / s.min();
    let reported = doc["condition_number"].as_f64().unwrap();
    assert!((here - reported).abs() < 1e-8 * reported, "{here} vs {reported}");
}

#[test]
fn the_search_improves_much_on_its_start() {
    let dir = fresh_dir("improves");
    let doc = excite(&layout("shoulder_elbow.yaml"), &dir.join("traj.csv"), &["--evaluations", "300"]);
    let (best, start) = (doc["condition_number"].as_f64().unwrap(), doc["initial_condition_number"].as_f64().unwrap());
    assert!(best < start / 4.0, "{best} vs the start's {start}");
}

#[test]
fn the_exercise_file_runs_in_simulate() {
    let dir = fresh_dir("simulate");
    let csv = dir.join("traj.csv");
    let scara = layout("scara.yaml");
    excite(&scara, &csv, &["--periods", "2"]);
    let yaml = dir.join("traj.yaml");
    let sim = dir.join("sim");
    ok(&[
        "simulate",
        &scara,
        "--exercise",
        &yaml.display().to_string(),
        "--out",
        &sim.display().to_string(),
        "--no-plots",
    ]);
    let (_, ours) = read_csv(&csv);
    let size = std::fs::read_dir(&sim).unwrap().flatten().find(|e| e.path().is_dir()).unwrap().path();
    let (_, replayed) = read_csv(&size.join("joint_desired.csv"));
    assert_eq!(ours.len(), 800);
    assert_eq!(replayed.len(), 801, "simulate also writes the closing sample");
    for (a, b) in ours.iter().zip(&replayed) {
        assert!((a[0] - b[0]).abs() < 1e-9);
        for i in 0..4 {
            assert!((a[1 + i] - b[1 + i]).abs() < 1e-9, "t = {}: {} vs {}", a[0], a[1 + i], b[1 + i]);
        }
    }
}

#[test]
fn bad_input_names_its_flag() {
    let dir = fresh_dir("errors");
    let out = dir.join("traj.csv").display().to_string();
    let scara = layout("scara.yaml");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--range", "theta9=0,1"], "--range: unknown coordinate `theta9`"),
        (vec!["--range", "theta1=1,0"], "min < max"),
        (vec!["--range", "theta1=0,nan"], "`nan` is not a finite number"),
        (vec!["--range", "theta1=0,x"], "`x` is not a number"),
        (vec!["--range", "theta1=0,inf"], "not a finite number"),
        (vec!["--range", "theta1"], "expected c=min,max"),
        (vec!["--range", "theta1=0,1", "--range", "theta1=0,2"], "given twice"),
        (vec!["--max-velocity", "-1"], "--max-velocity: the limit of `every coordinate` must be positive"),
        (vec!["--max-velocity", "thetaa1=1"], "did you mean `theta1`?"),
        (vec!["--max-acceleration", "theta1=0"], "--max-acceleration: the limit of `theta1` must be positive"),
        (
            vec!["--max-acceleration", "1", "--max-acceleration", "2"],
            "--max-acceleration: coordinate `every coordinate` is given twice",
        ),
        (vec!["--harmonics", "0"], "--harmonics: expected a whole number from 2"),
        (vec!["--harmonics", "1000"], "--harmonics: expected a whole number from 2 to 50"),
        (vec!["--period", "0"], "--period: expected a positive"),
        (vec!["--period", "-3"], "--period: expected a positive"),
        (vec!["--rate", "1"], "--rate: 1 Hz cannot sample the highest harmonic, 5 / 10 s = 0.5 Hz"),
        (vec!["--rate", "inf"], "--rate: expected a positive, finite rate"),
        (vec!["--samples", "3"], "--samples: expected"),
        (vec!["--periods", "0"], "--periods"),
        (vec!["--periods", "200"], "is 2000000 rows, expected 1 to 1000 periods and at most 1000000 rows"),
        (vec!["--evaluations", "0"], "--evaluations"),
        (vec!["--size", "giant"], "unknown size `giant`"),
        (vec!["--exercise", "/nonexistent/ex.yaml"], "cannot read"),
    ];
    for (extra, fragment) in cases {
        // Every case fails before the search (so the default 1000 evaluations do not run).
        let mut args = vec!["excite", &scara, "--out", &out];
        args.extend(&extra);
        let o = modelgen(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(fragment), "{extra:?}: {err}");
    }
    // The elbow without its bodies: kinematics only.
    let text = std::fs::read_to_string(layout("elbow.yaml")).unwrap();
    let massless: String = text
        .lines()
        .map(|l| {
            if l.contains("link_body") {
                "      }"
            } else if l.contains("connector_body") {
                ""
            } else {
                l
            }
        })
        .map(|l| l.replace("fixed: H, connector: [l9, 0, 0],", "fixed: H, connector: [l9, 0, 0]"))
        .collect::<Vec<_>>()
        .join("\n");
    let kinematic_dir = fresh_dir("massless");
    let massless_file = kinematic_dir.join("massless.yaml");
    std::fs::write(&massless_file, massless).unwrap();
    let o = modelgen(&["excite", &massless_file.display().to_string(), "--out", &out]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("no mass data"), "{err}");
    let yaml_out = dir.join("traj.yaml").display().to_string();
    let o = modelgen(&["excite", &scara, "--out", &yaml_out]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("expected the CSV's path"));
    assert!(std::fs::read_dir(&dir).unwrap().next().is_none(), "no file written on an error");
}

#[test]
fn one_seed_gives_one_set_of_bytes() {
    let files = |name: &str, seed: &str| {
        let dir = fresh_dir(name);
        excite(&layout("scara.yaml"), &dir.join("traj.csv"), &["--seed", seed]);
        (std::fs::read(dir.join("traj.csv")).unwrap(), std::fs::read(dir.join("traj.yaml")).unwrap())
    };
    let (a, b, c) = (files("seed-a", "7"), files("seed-b", "7"), files("seed-c", "8"));
    assert!(a == b, "same seed, same files");
    assert!(a.0 != c.0 && a.1 != c.1, "another seed, another trajectory");
}

#[test]
fn fourier_segments_are_checked_where_read() {
    let elbow = modelgen::Layout::from_file(root().join("generated/layouts/elbow.yaml")).unwrap();
    let read = |segment: &str| {
        let text = format!("name: f\nrange_of_motion: {{ theta4: [-0.5, 0.5] }}\nsegments:\n  - fourier: {segment}\n");
        modelgen::sim::Exercise::from_yaml(&text, "f.yaml", &elbow)
    };
    // q(0) = q0 − b₁/ω − b₂/(2ω) = 0 with ω = 2π/2: starts at the default start pose, 0.
    let w = std::f64::consts::PI;
    let good = format!(
        "{{ period: 2, periods: 3, coefficients: {{ theta4: {{ q0: {:?}, a: [0.1, -0.1], b: [0.2, 0] }} }} }}",
        0.2 / w
    );
    let ex = read(&good).unwrap();
    assert_eq!(ex.duration(), 6.0);
    let d = ex.desired(0.7);
    let (s, c) = (w * 0.7).sin_cos();
    let (s2, c2) = (2.0 * w * 0.7).sin_cos();
    assert!((d.q[0] - (0.2 / w + (0.1 * s - 0.2 * c) / w - 0.1 * s2 / (2.0 * w))).abs() < 1e-12);
    assert!((d.qd[0] - (0.1 * c + 0.2 * s - 0.1 * c2)).abs() < 1e-12);
    assert!((d.qdd[0] - ((0.2 * c - 0.1 * s) * w + 0.1 * s2 * 2.0 * w)).abs() < 1e-12);
    let cases = [
        ("{ period: 0, coefficients: { theta4: { q0: 0, a: [0.1], b: [0] } } }", "f.yaml:4:", "a positive period"),
        (
            "{ period: 2, periods: 0, coefficients: { theta4: { q0: 0, a: [0.1], b: [0] } } }",
            "f.yaml:4:",
            "at least 1 period",
        ),
        (
            "{ period: 2, coefficients: { theta9: { q0: 0, a: [0.1], b: [0] } } }",
            "f.yaml:4:",
            "unknown coordinate `theta9`",
        ),
        (
            "{ period: 2, coefficients: { theta4: { q0: 0, a: [0.1, 0], b: [0] } } }",
            "f.yaml:4:",
            "`a` and `b` of one length",
        ),
        ("{ period: 2, coefficients: { theta4: { q0: 0, a: [.nan], b: [0] } } }", "f.yaml:4:", "a finite number"),
        (
            "{ period: 2, coefficients: { theta4: { q0: 0.3, a: [0.1], b: [0] } } }",
            "f.yaml:4:",
            "starts where the segment begins",
        ),
        (
            "{ period: 2, coefficients: { theta4: { q0: 0, a: [5], b: [0] } } }",
            "f.yaml:4:",
            "within the range of motion of `theta4`",
        ),
        (
            "{ period: 0.001, coefficients: { theta4: { q0: 0, a: [0.001], b: [0] } } }",
            "f.yaml:4:",
            "at most half the control rate",
        ),
        (
            "{ period: 2, coefficients: { theta4: { q0: 0, a: [0.1], b: [0], c: [1] } } }",
            "f.yaml:4:",
            "unknown field `c`",
        ),
        ("{ period: 2, coefficients: {} }", "f.yaml:4:", "a series for at least one coordinate"),
    ];
    for (segment, place, fragment) in cases {
        let err = read(segment).unwrap_err().to_string();
        assert!(err.contains(place) && err.contains(fragment) && err.contains("hint:"), "{segment}: {err}");
    }
}

#[test]
fn ranges_come_from_the_flag_then_the_exercise_then_the_default() {
    let dir = fresh_dir("sources");
    let exercise = root().join("generated/exercises/elbow_flexion.yaml").display().to_string();
    let elbow = layout("elbow.yaml");
    let limits = |extra: &[&str]| {
        let mut args = vec!["--exercise", exercise.as_str()];
        args.extend(extra);
        excite(&elbow, &dir.join("traj.csv"), &args)["limits"]["theta4"].clone()
    };
    let from_exercise = limits(&[]);
    assert_eq!((from_exercise["min"].as_f64(), from_exercise["max"].as_f64()), (Some(-0.1), Some(2.2)));
    assert_eq!(from_exercise["range_from"], "exercise");
    let from_flag = limits(&["--range", "theta4=0.2,0.9"]);
    assert_eq!((from_flag["min"].as_f64(), from_flag["max"].as_f64()), (Some(0.2), Some(0.9)));
    assert_eq!(from_flag["range_from"], "--range");
    let yaml = std::fs::read_to_string(dir.join("traj.yaml")).unwrap();
    assert!(yaml.contains("  theta4: [0.2, 0.9]\n"), "the limits are the exercise's range of motion:\n{yaml}");
}
