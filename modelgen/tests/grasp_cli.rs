//! The grasp from the command line (issue #14, eqs. 7–8): `eval`'s `"grasp"`
//! with `--object-mass` and `--mu`, `simulate --grip` flagging slip below the
//! grip needed and not above it, and the flags' errors.

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn modelgen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_modelgen")).current_dir(root()).args(args).output().unwrap()
}

fn eval(extra: &[&str]) -> Value {
    let mut args = vec!["eval", "generated/layouts/scara.yaml"];
    args.extend(extra);
    let out = modelgen(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

fn failure(args: &[&str]) -> String {
    let out = modelgen(args);
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(out.stdout.is_empty(), "no output on failure");
    String::from_utf8(out.stderr).unwrap()
}

/// At rest, at any pose: N_min = m g / (2 μ_min), with the flags' mass and μ.
#[test]
fn eval_grasp_at_rest_with_the_flags() {
    for (q, m, mu) in [("0,0,0,0", 0.3, 0.3), ("1.1,-0.7,0.05,2.0", 1.7, 0.45), ("-2,2.5,-0.1,-1", 0.02, 0.9)] {
        let mass = m.to_string();
        let range = format!("{mu},1.0");
        let d = eval(&["--q", q, "--object-mass", &mass, "--mu", &range, "--format", "json"]);
        let g = &d["grasp"];
        let n_min = g["normal_force_min"].as_f64().unwrap();
        let want = m * 9.81 / (2.0 * mu);
        assert!((n_min - want).abs() <= 1e-12 * want, "{n_min} vs {want}");
        assert_eq!(g["mass"].as_f64(), Some(m));
        assert_eq!(g["mu"][0].as_f64(), Some(mu));
        for key in ["object_acceleration", "friction_per_jaw", "normal_force_difference", "joint_torque"] {
            assert!(!g[key].is_null(), "{key}");
        }
        assert_eq!(g["object_acceleration"].as_array().unwrap().len(), 3);
        assert_eq!(g["friction_per_jaw"].as_array().unwrap().len(), 2);
    }
    // Without the flags: the layout's own values.
    let g = &eval(&["--q", "0,0,0,0"])["grasp"];
    assert_eq!(g["mass"].as_f64(), Some(0.3));
    assert_eq!(g["mu"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect::<Vec<_>>(), [0.3, 0.6]);
}

#[test]
fn grasp_flags_errors() {
    let scara = "generated/layouts/scara.yaml";
    let cases: [(&[&str], &str); 6] = [
        (&["eval", scara, "--q", "0,0,0,0", "--mu", "0.6,0.3"], "min 0.6 > max 0.3"),
        (&["eval", scara, "--q", "0,0,0,0", "--mu", "0,0.3"], "expected positive friction coefficients"),
        (&["eval", scara, "--q", "0,0,0,0", "--mu", "0.3"], "expected 2 comma-separated values"),
        (&["eval", scara, "--q", "0,0,0,0", "--object-mass", "-1"], "expected a positive mass"),
        (&["eval", "generated/layouts/elbow.yaml", "--q", "0", "--object-mass", "1"], "has no `grasp:` key"),
        (
            &[
                "simulate",
                "generated/layouts/elbow.yaml",
                "--exercise",
                "generated/exercises/elbow_flexion.yaml",
                "--out",
                "/nonexistent/never-written",
                "--grip",
                "5",
            ],
            "has no `grasp:` key",
        ),
    ];
    for (args, fragment) in cases {
        let err = failure(args);
        assert!(err.contains(fragment) && err.contains("hint:"), "{args:?}: {err}");
    }
}

fn simulate(out: &std::path::Path, grip: &str) -> (Value, String) {
    let run = modelgen(&[
        "simulate",
        "generated/layouts/scara.yaml",
        "--exercise",
        "generated/exercises/scara_pick_place.yaml",
        "--mode",
        "computed-torque",
        "--no-plots",
        "--grip",
        grip,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let summary: Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    (summary["sizes"]["nominal"]["grasp"].clone(), String::from_utf8(run.stderr).unwrap())
}

/// A grip below the peak grip needed reports slip (summary, CSV, a warning);
/// one above it does not.
#[test]
fn simulate_flags_slip_below_the_grip_needed_and_not_above() {
    let out = std::env::temp_dir().join(format!("modelgen-grasp-sim-{}", std::process::id()));
    let (g, _) = simulate(&out, "1000");
    assert_eq!(g["slip"], Value::Bool(false), "{g}");
    assert_eq!(g["may_slip_samples"].as_u64(), Some(0));
    let peak = g["peak_grip_needed"].as_f64().unwrap();
    // At least the weight's share at rest: m g / (2 μ_min).
    assert!(peak > 0.3 * 9.81 / 0.6, "{peak}");
    let above = format!("{}", peak * 1.001);
    let (g, err) = simulate(&out, &above);
    assert_eq!(g["slip"], Value::Bool(false), "{g}");
    assert!(!err.contains("slip"), "{err}");
    let below = format!("{}", peak * 0.999);
    let (g, err) = simulate(&out, &below);
    assert_eq!(g["slip"], Value::Bool(true), "{g}");
    assert!(g["may_slip_samples"].as_u64().unwrap() >= 1);
    assert!(err.contains("may slip"), "{err}");
    let csv = std::fs::read_to_string(out.join("nominal/grasp.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(header.contains("normal_force_min [N]") && header.ends_with("may_slip,slips"), "{header}");
    let flagged = csv.lines().skip(1).filter(|l| l.split(',').nth(11) == Some("1")).count() as u64;
    assert_eq!(flagged, g["may_slip_samples"].as_u64().unwrap());
    // Far below: slips for every coefficient in the range, too.
    let (g, _) = simulate(&out, "1");
    assert!(g["slip_samples"].as_u64().unwrap() > 0 && g["first_slip_t"].as_f64() == Some(0.0), "{g}");
    std::fs::remove_dir_all(&out).unwrap();
}
