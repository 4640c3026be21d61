//! `modelgen identify` through the binary: the JSON contract, the output
//! directory, and a clear error naming file, line and column for every bad
//! measurement file — with nothing written to `--out` on an error.
//!
//! The logs here come from modelgen's own interpreter (the elbow layout's
//! `torque` minus its external part); the identification's accuracy against
//! the independent reference is `tests/tests/identification.rs`.

use modelgen::expr::Env;
use modelgen::{Layout, Model};
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn modelgen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).current_dir(root()).output().unwrap()
}

const ELBOW: &str = "generated/layouts/elbow.yaml";

/// A log of the elbow: `q(t) = 0.8 + 0.6 sin(1.3 t) + 0.3 sin(3.1 t)` (or held
/// still), torques from the interpreter, `seconds` at 200 Hz.
fn elbow_log(seconds: f64, still: bool) -> String {
    let layout = Layout::from_file(root().join(ELBOW)).unwrap();
    let model = Model::new(&layout);
    let params = layout.parameter_values(layout.default_size);
    let d = &model.dynamics;
    let mut text = format!("t,q_{0},tau_{0}\n", layout.coordinates[0].name);
    let n = (seconds * 200.0) as usize;
    for k in 0..n {
        let t = k as f64 / 200.0;
        let (q, qd, qdd) = if still {
            (0.5, 0.0, 0.0)
        } else {
            (
                0.8 + 0.6 * (1.3 * t).sin() + 0.3 * (3.1 * t).sin(),
                0.78 * (1.3 * t).cos() + 0.93 * (3.1 * t).cos(),
                -1.014 * (1.3 * t).sin() - 2.883 * (3.1 * t).sin(),
            )
        };
        let env = Env { params: &params, q: &[q], qd: &[qd], qdd: &[qdd], ext: &[] };
        let parts: f64 =
            [&d.inertial, &d.coriolis, &d.gravity, &d.friction].iter().map(|v| model.pool.eval(v, &env)[0]).sum();
        text += &format!("{t},{q},{parts}\n");
    }
    text
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("modelgen-identify-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn json_has_the_documented_keys_and_recovers_noise_free_parameters() {
    let dir = scratch("json");
    let data = write(&dir, "log.csv", &elbow_log(30.0, false));
    let validation = write(&dir, "other.csv", &elbow_log(12.0, false));
    let out = dir.join("out");
    let o = modelgen(&[
        "identify",
        ELBOW,
        "--data",
        &data,
        "--validate",
        &validation,
        "--format",
        "json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let n = v["n_base"].as_u64().unwrap() as usize;
    let base = v["base_parameters"].as_array().unwrap();
    assert_eq!(base.len(), n);
    for p in base {
        for key in ["name", "expression"] {
            assert!(p[key].as_str().is_some_and(|s| !s.is_empty()), "{p}");
        }
        let (value, layout) = (p["value"].as_f64().unwrap(), p["layout_value"].as_f64().unwrap());
        // Noise-free data from the layout's own values: they come back (to
        // the error of differentiating q twice at 200 Hz).
        assert!((value - layout).abs() <= 1e-4 * layout.abs() + 1e-6, "{p}");
    }
    assert!(v["condition_number"].as_f64().unwrap() >= 1.0);
    assert!(v["residual_rms"]["theta4"].as_f64().is_some());
    let overall = v["validation"]["overall_relative_rms"].as_f64().unwrap();
    assert!(overall < 1e-5, "{overall}");
    assert!(v["validation"]["relative_rms"]["theta4"].as_f64().is_some());
    for file in
        ["torque_fit.svg", "torque_fit.png", "torque_validation.svg", "torque_validation.png", "identified.yaml"]
    {
        assert!(out.join(file).is_file(), "{file}");
    }
    // The consistent set in use: the same torques as the layout's own values
    // (the data came from them), through `eval --identified`.
    let identified = out.join("identified.yaml");
    let state = ["--q", "0.7", "--qd", "0.4", "--qdd", "-1.5"];
    let total = |extra: &[&str]| {
        let mut args = vec!["eval", ELBOW];
        args.extend(state);
        args.extend(extra);
        let o = modelgen(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["torque"]["total"][0].as_f64().unwrap()
    };
    let (own, fitted) = (total(&[]), total(&["--identified", identified.to_str().unwrap()]));
    assert!((own - fitted).abs() <= 1e-3 * own.abs(), "{own} vs {fitted}");
}

#[test]
fn every_bad_log_is_named_at_its_line_and_column() {
    let dir = scratch("bad");
    let good = elbow_log(30.0, false);
    let rows: Vec<&str> = good.lines().collect();
    let with_row = |k: usize, row: &str| {
        let mut r = rows.clone();
        r[k] = row;
        r.join("\n") + "\n"
    };
    let cases: Vec<(&str, String, &str)> = vec![
        ("missing", "t,q_theta4\n0,1\n".into(), "no column `tau_theta4`"),
        ("misnamed", good.replacen("tau_theta4", "tau_theta5", 1), "did you mean `tau_theta4`"),
        ("text", with_row(5, "0.02,abc,1.0"), ":6:2: `q_theta4` is `abc`"),
        ("nan", with_row(7, "0.03,NaN,1.0"), ":8:2: `q_theta4` is NaN"),
        ("time", with_row(9, "0.0,0.5,1.0"), ":10:1: t = 0 does not increase"),
        ("short", rows[..40].join("\n") + "\n", "identification needs at least"),
        ("still", elbow_log(30.0, true), "does not excite G.mx, G.mz, G.Iyy, G.fv "),
        ("cells", with_row(3, "0.01,0.5"), ":4:1: 2 cells, but the header has 3"),
    ];
    for (name, text, words) in cases {
        let data = write(&dir, &format!("{name}.csv"), &text);
        let out = dir.join(format!("out-{name}"));
        let o = modelgen(&["identify", ELBOW, "--data", &data, "--out", out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{name}: accepted");
        assert!(err.contains(words), "{name}: {err}");
        assert!(err.contains("hint:"), "{name}: {err}");
        assert!(!out.exists(), "{name}: wrote {}", out.display());
    }
    let o = modelgen(&["identify", "generated/layouts/elbow.yaml", "--data", "no/such.csv"]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("no/such.csv: cannot read"));
    let o = modelgen(&["identify", ELBOW, "--data", "x.csv", "--cutoff", "0"]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("--cutoff"));
}
