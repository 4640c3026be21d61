//! `modelgen eval --torque-joints`: the combined dynamics of the paper's
//! problem 3 through the CLI, checked by plugging its answer back into the
//! same command's inverse dynamics (`torque.total` at the returned q̈ gives
//! the given torques on the torque joints and the returned ones elsewhere),
//! and against `forward_dynamics` when every joint is a torque joint.

use std::path::PathBuf;
use std::process::Command;

fn eval(args: &[&str]) -> Result<serde_json::Value, String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut all = vec!["eval"];
    all.extend_from_slice(args);
    let out = Command::new(env!("CARGO_BIN_EXE_modelgen")).args(&all).current_dir(root).output().unwrap();
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    Ok(serde_json::from_slice(&out.stdout).unwrap())
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn list(v: &[f64]) -> String {
    v.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(",")
}

fn close(a: &[f64], b: &[f64], what: &str) {
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= 1e-10 * (1.0 + y.abs()), "{what}: {a:?} vs {b:?}");
    }
}

#[test]
fn hybrid_answers_satisfy_inverse_dynamics() {
    let layout = "generated/layouts/upper_limb_serial.yaml";
    let state = ["--q", "0.1,0.2,-0.3,0.4,0.5,-0.6,0.7", "--qd", "0.3,-0.2,0.1,0.5,-0.4,0.2,0.1"];
    let (qdd, tau) = ("1,-0.5,0.25,2,-1,0.5,0.3", "0.5,4,-2,1.5,0.1,-0.05,0.02");
    for mask in ["theta2", "theta1,theta4,theta7", "theta3,theta5,theta6"] {
        let mut args = vec![layout];
        args.extend(state);
        args.extend(["--qdd", qdd, "--tau", tau, "--torque-joints", mask]);
        let v = eval(&args).unwrap();
        let h = &v["hybrid_dynamics"];
        let (hq, ht) = (numbers(&h["qdd"]), numbers(&h["tau"]));
        let given_qdd: Vec<f64> = qdd.split(',').map(|x| x.parse().unwrap()).collect();
        let given_tau: Vec<f64> = tau.split(',').map(|x| x.parse().unwrap()).collect();
        let coordinates: Vec<String> =
            v["coordinates"].as_array().unwrap().iter().map(|c| c.as_str().unwrap().to_string()).collect();
        for (i, c) in coordinates.iter().enumerate() {
            let torque_joint = mask.split(',').any(|m| m == c);
            let (given, got) = if torque_joint { (given_tau[i], ht[i]) } else { (given_qdd[i], hq[i]) };
            assert_eq!(given, got, "{mask}: {c} keeps its given value");
        }
        let mut back = vec![layout];
        back.extend(state);
        let q = list(&hq);
        back.extend(["--qdd", &q]);
        let total = numbers(&eval(&back).unwrap()["torque"]["total"]);
        close(&total, &ht, mask);
    }
    // All torque joints: forward dynamics.
    let all = "theta1,theta2,theta3,theta4,theta5,theta6,theta7";
    let mut args = vec![layout];
    args.extend(state);
    args.extend(["--tau", tau, "--torque-joints", all]);
    let v = eval(&args).unwrap();
    close(&numbers(&v["hybrid_dynamics"]["qdd"]), &numbers(&v["forward_dynamics"]), "all torque joints");
}

#[test]
fn bad_masks_are_explained() {
    let e = eval(&["--q", "0,0,0,0,0,0,0", "--tau", "0,0,0,0,0,0,0", "--torque-joints", "theta9"]).unwrap_err();
    assert!(e.contains("`theta9` is not a coordinate") && e.contains("theta1"), "{e}");
    let e = eval(&["--q", "0,0,0,0,0,0,0", "--torque-joints", "theta1"]).unwrap_err();
    assert!(e.contains("--torque-joints needs --tau"), "{e}");
}

#[test]
fn simulate_passive_is_checked_before_any_work() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = std::env::temp_dir().join(format!("modelgen-passive-{}", std::process::id()));
    let run = |extra: &[&str]| {
        let mut args = vec!["simulate", "--exercise", "generated/exercises/upper_limb_rehab.yaml", "--out"];
        let dir = out.to_str().unwrap().to_string();
        args.push(&dir);
        args.extend_from_slice(extra);
        let o = Command::new(env!("CARGO_BIN_EXE_modelgen")).args(&args).current_dir(&root).output().unwrap();
        assert!(!o.status.success(), "{extra:?} accepted");
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    assert!(run(&["--mode", "impedance", "--passive", "theta9"]).contains("`theta9` is not a coordinate"));
    assert!(run(&["--passive", "theta4"]).contains("--passive needs --mode computed-torque or impedance"));
    let all = "theta1,theta2,theta3,theta4,theta5,theta6,theta7";
    assert!(run(&["--mode", "impedance", "--passive", all]).contains("every coordinate is passive"));
    assert!(!out.exists(), "nothing written");
}
