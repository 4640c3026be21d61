//! Scaling of the generator with DOF on synthetic serial chains (`modelgen
//! synth`): generation time, expression nodes, emitted flops per function and,
//! with `--compile`, the release compile time of the emitted module; prints a
//! Markdown table and the fitted growth exponents (least squares on log–log).
//!
//! `cargo run --release -p modelgen --example scaling [-- --compile]`

use std::process::Command;
use std::time::Instant;

fn synth(dof: usize) -> String {
    let bin = concat!(env!("CARGO_MANIFEST_DIR"), "/../target/release/modelgen");
    let out = Command::new(bin).args(["synth", "--dof", &dof.to_string()]).output();
    match out {
        Ok(o) if o.status.success() => String::from_utf8(o.stdout).expect("UTF-8"),
        _ => panic!("build the CLI first: cargo build --release -p modelgen"),
    }
}

/// DOF, generation [s], nodes, ID flops, M flops, kinematics flops, lines, compile [s].
type Row = (usize, f64, usize, f64, f64, f64, usize, Option<f64>);

fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (lx, ly): (Vec<f64>, Vec<f64>) = points.iter().map(|(x, y)| (x.ln(), y.ln())).unzip();
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let num: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    let den: f64 = lx.iter().map(|x| (x - mx) * (x - mx)).sum();
    num / den
}

fn main() {
    let compile = std::env::args().any(|a| a == "--compile");
    let dofs = [2usize, 4, 7, 12, 18, 24];
    let work = std::env::temp_dir().join("modelgen-scaling");
    let mut rows: Vec<Row> = Vec::new();
    for &dof in &dofs {
        let text = synth(dof);
        let mut best = f64::INFINITY;
        let mut code = String::new();
        let mut model = None;
        for _ in 0..3 {
            let t = Instant::now();
            let layout = modelgen::Layout::from_yaml(&text, "synthetic").expect("valid");
            let m = modelgen::Model::new(&layout);
            code = modelgen::emit::emit_file(&m, &Default::default());
            best = best.min(t.elapsed().as_secs_f64());
            model = Some(m);
        }
        let model = model.expect("generated");
        let flops = |name: &str| {
            let f = modelgen::program::catalog(&model).into_iter().find(|f| f.name == name).expect("emitted");
            modelgen::program::Program::schedule(&model.pool, &f.roots()).op_counts(&model.pool).flops()
        };
        let compile_s = if compile {
            let dir = work.join(format!("chain{dof}"));
            std::fs::create_dir_all(dir.join("src")).expect("temp dir");
            std::fs::write(dir.join("Cargo.toml"), format!("[package]\nname = \"chain{dof}\"\nversion = \"0.0.0\"\nedition = \"2021\"\n[dependencies]\nnalgebra = \"0.33\"\n[workspace]\n")).expect("write");
            std::fs::write(dir.join("src/lib.rs"), &code).expect("write");
            let target = work.join("target");
            let build = |dir: &std::path::Path| {
                Command::new("cargo")
                    .args(["build", "--release", "--quiet"])
                    .env("CARGO_TARGET_DIR", &target)
                    .current_dir(dir)
                    .status()
                    .expect("cargo")
            };
            assert!(build(&dir).success(), "the emitted chain{dof} compiles");
            // Time a rebuild of the emitted crate alone (nalgebra is built).
            std::fs::write(dir.join("src/lib.rs"), format!("{code}\n// touched\n")).expect("write");
            let t = Instant::now();
            assert!(build(&dir).success());
            Some(t.elapsed().as_secs_f64())
        } else {
            None
        };
        rows.push((
            dof,
            best,
            model.node_count(),
            flops("rigid_body_torque"),
            flops("mass_matrix"),
            flops("point_kinematics"),
            code.lines().count(),
            compile_s,
        ));
    }
    println!("| DOF | generation [s] | nodes | `rigid_body_torque` flops | `mass_matrix` flops | `point_kinematics` flops | emitted lines | release compile [s] |");
    println!("|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (dof, t, nodes, id, m, k, lines, c) in &rows {
        let c = c.map(|c| format!("{c:.1}")).unwrap_or_else(|| "–".into());
        println!("| {dof} | {t:.3} | {nodes} | {id:.0} | {m:.0} | {k:.0} | {lines} | {c} |");
    }
    let fit = |f: &dyn Fn(&Row) -> f64| slope(&rows.iter().map(|r| (r.0 as f64, f(r))).collect::<Vec<_>>());
    println!(
        "\nfitted exponents (y ∝ DOF^k): generation {:.2}, nodes {:.2}, rigid_body_torque {:.2}, mass_matrix {:.2}, point_kinematics {:.2}",
        fit(&|r| r.1),
        fit(&|r| r.2 as f64),
        fit(&|r| r.3),
        fit(&|r| r.4),
        fit(&|r| r.5)
    );
}
