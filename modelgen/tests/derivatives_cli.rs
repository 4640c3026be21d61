//! `modelgen eval`'s derivative keys on the SCARA (a prismatic joint, an
//! interaction point): `inverse_dynamics_derivatives` and, with `--tau`,
//! `forward_dynamics_derivatives` against central differences of the same
//! command's `torque.total` and `forward_dynamics`; `dtau_dforces` against
//! differences in `--force`; `mass_matrix_inverse` times `mass_matrix` is I
//! and equals `dqdd_dtau`.

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

const Q: [f64; 4] = [0.4, -0.7, 0.05, 0.3];
const QD: [f64; 4] = [0.5, -0.2, 0.1, 0.4];
const QDD: [f64; 4] = [0.3, 0.1, -0.2, 0.6];
const TAU: [f64; 4] = [1.0, 2.0, 3.0, 0.5];
const FORCE: [f64; 3] = [1.0, -2.0, 3.0];
const H: f64 = 1e-6;

fn list(v: &[f64]) -> String {
    v.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(",")
}

fn eval(q: &[f64], qd: &[f64], force: &[f64]) -> Value {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let args = [
        "eval".to_string(),
        "generated/layouts/scara.yaml".into(),
        format!("--q={}", list(q)),
        format!("--qd={}", list(qd)),
        format!("--qdd={}", list(&QDD)),
        format!("--tau={}", list(&TAU)),
        format!("--force=E={}", list(force)),
    ];
    let out = Command::new(env!("CARGO_BIN_EXE_modelgen")).args(&args).current_dir(root).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

fn vector(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn rows(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().unwrap().iter().map(vector).collect()
}

/// Column `j` of `rows` against `fd` at relative 1e-6 of the matrix's scale.
fn close_column(rows: &[Vec<f64>], j: usize, fd: &[f64], what: &str) {
    let scale = rows.iter().flatten().fold(1e-3_f64, |m, x| m.max(x.abs()));
    for (i, (r, f)) in rows.iter().zip(fd).enumerate() {
        assert!((r[j] - f).abs() <= 1e-6 * scale, "{what}[{i}][{j}]: {} vs differences {f}", r[j]);
    }
}

#[test]
fn eval_derivatives_match_differences_of_eval() {
    let base = eval(&Q, &QD, &FORCE);
    let id = &base["inverse_dynamics_derivatives"];
    let fwd = &base["forward_dynamics_derivatives"];
    let shifted = |x: &[f64], j: usize, h: f64| {
        let mut y = x.to_vec();
        y[j] += h;
        y
    };
    let diff = |plus: &Value, minus: &Value, key: &dyn Fn(&Value) -> Vec<f64>| -> Vec<f64> {
        key(plus).iter().zip(key(minus)).map(|(a, b)| (a - b) / (2.0 * H)).collect()
    };
    let total = |v: &Value| vector(&v["torque"]["total"]);
    let qdd = |v: &Value| vector(&v["forward_dynamics"]);
    for j in 0..4 {
        let (p, m) = (eval(&shifted(&Q, j, H), &QD, &FORCE), eval(&shifted(&Q, j, -H), &QD, &FORCE));
        close_column(&rows(&id["dtau_dq"]), j, &diff(&p, &m, &total), "dtau_dq");
        close_column(&rows(&fwd["dqdd_dq"]), j, &diff(&p, &m, &qdd), "dqdd_dq");
        let (p, m) = (eval(&Q, &shifted(&QD, j, H), &FORCE), eval(&Q, &shifted(&QD, j, -H), &FORCE));
        close_column(&rows(&id["dtau_dqd"]), j, &diff(&p, &m, &total), "dtau_dqd");
        close_column(&rows(&fwd["dqdd_dqd"]), j, &diff(&p, &m, &qdd), "dqdd_dqd");
    }
    for axis in 0..3 {
        let (p, m) = (eval(&Q, &QD, &shifted(&FORCE, axis, H)), eval(&Q, &QD, &shifted(&FORCE, axis, -H)));
        close_column(&rows(&id["dtau_dforces"]["E"]), axis, &diff(&p, &m, &total), "dtau_dforces");
    }
    let (minv, mass) = (rows(&base["mass_matrix_inverse"]), rows(&base["mass_matrix"]));
    assert_eq!(minv, rows(&fwd["dqdd_dtau"]));
    for (i, row) in minv.iter().enumerate() {
        for j in 0..4 {
            let product: f64 = row.iter().zip(&mass).map(|(a, m)| a * m[j]).sum();
            let want = if i == j { 1.0 } else { 0.0 };
            assert!((product - want).abs() < 1e-12, "(M⁻¹ M)[{i}][{j}] = {product}");
        }
    }
    assert!(base["rigid_body_torque_derivatives"]["dtau_dq"].is_array());
}
