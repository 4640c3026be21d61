//! The regressor against the model's own dynamics (the independent reference
//! is in the `tests` crate): `Y π = M q̈ + C q̇ + g + τ_f` and
//! `Y_B β = Y π` at random states and random parameter values.

use crate::expr::{Env, Tape};
use crate::layout::Layout;
use crate::model::Model;

fn shipped() -> Vec<Layout> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../generated/layouts");
    let mut files: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    files.iter().filter(|p| p.extension().is_some_and(|e| e == "yaml")).map(|p| Layout::from_file(p).unwrap()).collect()
}

/// A fixed pseudo-random value in `[-1, 1)`.
fn noise(k: &mut u64) -> f64 {
    *k = k.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    ((*k >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

#[test]
fn y_pi_is_the_dynamics_and_the_base_regressor_reproduces_it() {
    for layout in shipped().into_iter().filter(|l| !l.inertias.is_empty()) {
        let start = std::time::Instant::now();
        let model = Model::new(&layout);
        let reg = model.regressor.as_ref().expect("a regressor");
        let (dof, n, nb) = (layout.dof(), reg.len(), reg.base.len());
        let d = &model.dynamics;
        let mut roots: Vec<_> = d.rigid_body.iter().chain(&d.friction).copied().collect();
        roots.extend(reg.rows.iter().flatten());
        roots.extend(&reg.values);
        roots.extend(reg.base.rows.iter().flatten());
        roots.extend(&reg.base.values);
        let mut tape = Tape::new(&model.pool, &roots);
        let mut seed = 7;
        let mut worst = 0.0_f64;
        for s in 0..200 {
            let mut params = layout.parameter_values(layout.default_size);
            if s % 2 == 1 {
                params.iter_mut().for_each(|v| *v *= 1.0 + 0.3 * noise(&mut seed));
            }
            let q: Vec<f64> = (0..dof).map(|_| 3.0 * noise(&mut seed)).collect();
            let qd: Vec<f64> = (0..dof).map(|_| 2.0 * noise(&mut seed)).collect();
            let qdd: Vec<f64> = (0..dof).map(|_| 5.0 * noise(&mut seed)).collect();
            let g = [0.0, 0.0, -9.81];
            let v = tape.eval(&Env { params: &params, q: &q, qd: &qd, qdd: &qdd, ext: &g });
            let (tau, rest) = v.split_at(2 * dof);
            let (y, rest) = rest.split_at(dof * n);
            let (pi, rest) = rest.split_at(n);
            let (yb, beta) = rest.split_at(dof * nb);
            for i in 0..dof {
                let want = tau[i] + tau[dof + i];
                let got: f64 = (0..n).map(|k| y[i * n + k] * pi[k]).sum();
                let base: f64 = (0..nb).map(|k| yb[i * nb + k] * beta[k]).sum();
                let scale = tau.iter().fold(1e-3_f64, |m, x| m.max(x.abs()));
                worst = worst.max((got - want).abs() / scale).max((base - want).abs() / scale);
            }
        }
        println!("{}: N_STANDARD {n}, N_BASE {nb}, worst {worst:e}, {:?}", layout.name, start.elapsed());
        for (name, &c) in reg.base.names.iter().zip(&reg.base.combinations) {
            println!(
                "  {name} = {}",
                model.pool.display(
                    c,
                    &super::StandardNames { layout: &layout, regressor: reg },
                    crate::expr::TextStyle::Text
                )
            );
        }
        assert!(worst < 1e-10, "{}: {worst:e}", layout.name);
    }
}
