//! The regressor through the CLI: `eval`'s JSON keys are consistent with its
//! own torques (`regressor · standard_parameters = inertial + coriolis +
//! gravity + friction`, and the base pair gives the same), and `show
//! --quantity base-parameters` prints the SCARA's regrouped parameters, and
//! the serial upper limb's as the README shows them.

use std::path::PathBuf;
use std::process::Command;

fn run(args: &[&str]) -> String {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).current_dir(root).output().unwrap();
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

#[test]
fn eval_gives_a_regressor_that_reproduces_its_torques() {
    for (file, q) in [
        ("generated/layouts/scara.yaml", "0.3,-0.7,0.05,1.1"),
        ("generated/layouts/upper_limb.yaml", "0.1,0.2,-0.3,0.4,0.5,-0.6,0.7"),
    ] {
        let n = q.split(',').count();
        let qd: Vec<String> = (0..n).map(|i| format!("{}", 0.3 * i as f64 - 0.5)).collect();
        let qdd: Vec<String> = (0..n).map(|i| format!("{}", 1.0 - 0.4 * i as f64)).collect();
        let text = run(&["eval", file, "--q", q, "--qd", &qd.join(","), "--qdd", &qdd.join(","), "--format", "json"]);
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let pi: Vec<f64> =
            v["standard_parameters"].as_array().unwrap().iter().map(|p| p["value"].as_f64().unwrap()).collect();
        let beta: Vec<f64> =
            v["base_parameters"].as_array().unwrap().iter().map(|p| p["value"].as_f64().unwrap()).collect();
        assert!(v["base_parameters"][0]["expression"].as_str().is_some_and(|e| !e.is_empty()), "{file}");
        // The expressions are the ones `show` prints.
        let shown = run(&["show", file, "--quantity", "base-parameters"]);
        for b in v["base_parameters"].as_array().unwrap() {
            let line = format!("{} = {}", b["name"].as_str().unwrap(), b["expression"].as_str().unwrap());
            assert!(shown.lines().any(|l| l == line), "{file}: `{line}` is not what show prints");
        }
        let y: Vec<Vec<f64>> = v["regressor"].as_array().unwrap().iter().map(numbers).collect();
        let yb: Vec<Vec<f64>> = v["base_regressor"].as_array().unwrap().iter().map(numbers).collect();
        assert_eq!((y.len(), yb.len()), (n, n), "{file}: one row per coordinate");
        let t = &v["torque"];
        let parts = ["inertial", "coriolis", "gravity", "friction"].map(|k| numbers(&t[k]));
        let want: Vec<f64> = (0..n).map(|i| parts.iter().map(|p| p[i]).sum()).collect();
        let scale = want.iter().fold(1e-3_f64, |m, x| m.max(x.abs()));
        for i in 0..n {
            assert_eq!((y[i].len(), yb[i].len()), (pi.len(), beta.len()), "{file}: row {i}");
            let got: f64 = y[i].iter().zip(&pi).map(|(a, b)| a * b).sum();
            let base: f64 = yb[i].iter().zip(&beta).map(|(a, b)| a * b).sum();
            assert!((got - want[i]).abs() <= 1e-10 * scale, "{file} row {i}: Y π {got} vs {}", want[i]);
            assert!((base - want[i]).abs() <= 1e-10 * scale, "{file} row {i}: Y_B β {base} vs {}", want[i]);
        }
    }
}

#[test]
fn show_prints_the_base_parameters() {
    let text = run(&["show", "generated/layouts/scara.yaml", "--quantity", "base-parameters"]);
    assert!(text.starts_with("# 12 base parameters of 44 standard ones"), "{text}");
    assert!(text.contains("J1.IzzR = J1.Izz + d1^2*J2.m\n"), "{text}");
    assert!(text.contains("J2.IzzR = J2.Izz + J3.Izz + 2*d2*J3.mx\n"), "{text}");
}

/// The README's snippet of the serial upper limb's base parameters is what
/// `show` prints now.
#[test]
fn the_readme_shows_current_base_parameters() {
    let text = run(&["show", "generated/layouts/upper_limb_serial.yaml", "--quantity", "base-parameters"]);
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    for name in ["C.IxxR", "E.IxxR"] {
        let line = text.lines().find(|l| l.starts_with(&format!("{name} = "))).unwrap();
        assert!(readme.lines().any(|l| l == line), "README.md should show `{line}`");
    }
    assert!(text.contains("\nE.IxxR = E.Ixx - E.Izz + (l6 + l7)^2*(G.m + M.m + P.m + R.m)\n"), "{text}");
}
