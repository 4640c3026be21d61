//! The serial derivatives (`derivatives_local`: rows above a joint from the
//! wrench carried across it) against plain forward mode over the emitted
//! torques, on serial chains, a serial tree, a prismatic joint and geared
//! motors. The emitted code is checked against an independent reference in
//! `tests/tests/derivatives.rs`; this covers the layouts that test does not
//! (the serial tree and the geared layout's eq. (18)).

use super::*;
use crate::expr::{Env, Var};
use crate::layout::{Convention, Layout};

fn forward_mode(p: &mut Pool, roots: &[ExprId], var: fn(u32) -> Var) -> Vec<Vec<ExprId>> {
    roots.iter().map(|&r| (0..roots.len()).map(|j| p.partial(r, var(j as u32))).collect()).collect()
}

fn check(file: &str) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(file);
    let layout = Layout::from_file(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
    assert_eq!(layout.convention, Convention::Serial, "{file}");
    let mut model = Model::new(&layout);
    let d = model.derivatives.clone().expect("mass data");
    let (rigid, total) = (model.dynamics.rigid_body.clone(), model.dynamics.total.clone());
    let pairs = [
        ("rigid ∂q", &d.rigid_dq, forward_mode(&mut model.pool, &rigid, Var::Q)),
        ("rigid ∂q̇", &d.rigid_dqd, forward_mode(&mut model.pool, &rigid, Var::Qd)),
        ("total ∂q", &d.total_dq, forward_mode(&mut model.pool, &total, Var::Q)),
        ("total ∂q̇", &d.total_dqd, forward_mode(&mut model.pool, &total, Var::Qd)),
    ];
    let params = layout.parameter_values(layout.default_size);
    let n = layout.dof();
    let mut x: u64 = 0x2545_F491_4F6C_DD1D;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
    };
    for _ in 0..50 {
        let q: Vec<f64> = (0..n).map(|_| next()).collect();
        let qd: Vec<f64> = (0..n).map(|_| next()).collect();
        let qdd: Vec<f64> = (0..n).map(|_| next()).collect();
        let ext: Vec<f64> = (0..model.dynamics.externals.len()).map(|_| next()).collect();
        let env = Env { params: &params, q: &q, qd: &qd, qdd: &qdd, ext: &ext };
        for (what, ours, reference) in &pairs {
            let ids: Vec<ExprId> = ours.iter().flatten().chain(reference.iter().flatten()).copied().collect();
            let v = model.pool.eval(&ids, &env);
            let (a, b) = v.split_at(n * n);
            let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            for k in 0..n * n {
                assert!(
                    (a[k] - b[k]).abs() <= 1e-12 * scale,
                    "{file} {what}[{}][{}]: {} vs forward mode {}",
                    k / n,
                    k % n,
                    a[k],
                    b[k]
                );
            }
        }
    }
}

#[test]
fn serial_derivatives_equal_forward_mode_on_a_chain() {
    check("generated/layouts/upper_limb_serial.yaml");
}

#[test]
fn serial_derivatives_equal_forward_mode_with_a_prismatic_joint() {
    check("generated/layouts/scara.yaml");
}

#[test]
fn serial_derivatives_equal_forward_mode_on_a_tree() {
    check("tests/layouts/three_branch.yaml");
}

#[test]
fn serial_derivatives_equal_forward_mode_with_motors() {
    check("tests/layouts/geared.yaml");
}
