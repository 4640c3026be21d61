//! Emits the paper's robot (`upper_limb`), its serial twin and the SCARA for
//! a `#![no_std]` crate, in `f64` and in `f32`, and the paper's robot with
//! only a controller's functions, through modelgen's build.rs builder as a
//! firmware crate would.

use modelgen::emit::Scalar;
use modelgen::{Builder, Side};

/// `(layout file under generated/layouts, module name)`.
const LAYOUTS: [(&str, &str); 3] =
    [("upper_limb.yaml", "upper_limb"), ("upper_limb_serial.yaml", "upper_limb_serial"), ("scara.yaml", "scara")];

/// What a joint controller calls: inverse dynamics (computed torque),
/// forward dynamics (a model-based observer) and the points' positions.
const CONTROLLER: [&str; 3] = ["inverse_dynamics", "forward_dynamics", "positions"];

fn main() {
    let layout = |file: &str| format!("../../generated/layouts/{file}");
    for (scalar, suffix) in [(Scalar::F64, ""), (Scalar::F32, "_f32")] {
        let mut all = Builder::new();
        all.no_std(true).scalar(scalar);
        for (file, name) in LAYOUTS {
            // Every shipped layout here is written for the right arm: no mirroring.
            all.layout_for_side(layout(file), Side::Right, &format!("{name}{suffix}"));
        }
        let mut controller = Builder::new();
        controller.no_std(true).scalar(scalar).functions(CONTROLLER).layout_for_side(
            layout("upper_limb.yaml"),
            Side::Right,
            &format!("upper_limb_controller{suffix}"),
        );
        for builder in [all, controller] {
            if let Err(e) = builder.generate() {
                // A build script reports errors by failing; the message names file:line:col.
                eprintln!("{e}");
                std::process::exit(1);
            }
        }
    }
}
