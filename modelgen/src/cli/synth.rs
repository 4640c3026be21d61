//! `modelgen synth`: a synthetic serial chain of N revolute joints with mixed
//! axes and full, generic inertia tensors, for scaling studies (issue #4).
//! The chain is deterministic for a given `--seed`.

use super::Failure;
use std::fmt::Write;

#[derive(clap::Args)]
pub(crate) struct SynthArgs {
    /// Degrees of freedom.
    #[arg(long)]
    dof: usize,
    /// Seed of the deterministic generator.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Output file; default: standard output.
    #[arg(short, long)]
    output: Option<std::path::PathBuf>,
}

/// A small deterministic generator (xorshift), so the layout needs no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// The layout text.
pub(crate) fn layout(dof: usize, seed: u64) -> String {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15 ^ seed.wrapping_mul(0x2545_F491_4F6C_DD1D));
    let axes = ["z", "x", "y", "-y", "y", "z", "x", "-z", "-x"];
    let mut s = String::new();
    let _ = writeln!(s, "# Synthetic {dof}-DOF serial chain (modelgen synth --dof {dof} --seed {seed}): mixed axes,");
    let _ = writeln!(s, "# link lengths and masses as parameters, full inertia tensors. For scaling studies.");
    let _ = writeln!(s, "name: chain{dof}\nconvention: serial\nparameters:");
    for i in 1..=dof {
        let _ = writeln!(s, "  l{i}: {:.4}\n  m{i}: {:.4}", rng.range(0.1, 0.4), rng.range(0.5, 3.0));
    }
    let _ = writeln!(s, "module_types:\n  motor: {{ kind: revolute }}\nchain:");
    for i in 1..=dof {
        let axis = axes[(i - 1) % axes.len()];
        let dir = (i - 1) % 3;
        let mut link = ["0".to_string(), "0".to_string(), "0".to_string()];
        link[dir] = format!("l{i}");
        let mut com = ["0.01".to_string(), "-0.02".to_string(), "0.015".to_string()];
        com[dir] = format!("\"l{i}/2\"");
        // A diagonally dominant tensor with products: positive definite and within the triangle inequality.
        let (a, b, c) = (rng.range(0.8, 1.2), rng.range(0.8, 1.2), rng.range(0.8, 1.2));
        let (xy, xz, yz) = (rng.range(-0.05, 0.05), rng.range(-0.05, 0.05), rng.range(-0.05, 0.05));
        let k = |x: f64| format!("\"{x:.4}*m{i}*l{i}*l{i}/12\"");
        let _ = writeln!(
            s,
            "  - {{ module: motor, joint: J{i}, coordinate: q{i}, axis: {axis}, link: [{}], friction: {{ viscous: 0.05 }},\n      link_body: {{ mass: m{i}, com: [{}], inertia: [{}, {}, {}, {}, {}, {}] }} }}",
            link.join(", "),
            com.join(", "),
            k(a),
            k(b),
            k(c),
            k(xy),
            k(xz),
            k(yz)
        );
    }
    let _ = writeln!(s, "end: E");
    s
}

pub(crate) fn run(args: &SynthArgs) -> Result<(), Failure> {
    // The layout must pass `check` with the default limits, one module per DOF.
    let max = modelgen::Limits::default().max_modules;
    if args.dof == 0 || args.dof > max {
        return Err(Failure(format!(
            "error: --dof: expected 1 to {max} (the default `Limits::max_modules`), found {}",
            args.dof
        )));
    }
    let text = layout(args.dof, args.seed);
    modelgen::Layout::from_yaml(&text, "synthetic")
        .map_err(|e| Failure(format!("error: the synthetic layout is invalid (a bug): {e}")))?;
    match &args.output {
        Some(path) => {
            modelgen::emit::write_if_changed(path, text.as_bytes())?;
        }
        None => out!("{text}"),
    }
    Ok(())
}
