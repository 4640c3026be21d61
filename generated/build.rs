//! Emits every shipped layout (`shipped.rs`) with modelgen's build.rs builder,
//! and the imported Panda for the peer benchmark.

include!("shipped.rs");

fn main() {
    let mut builder = modelgen::Builder::new();
    for &(file, side, module) in SHIPPED {
        let path = format!("layouts/{file}");
        match side {
            "left" => builder.layout_for_side(path, modelgen::Side::Left, module),
            _ => builder.layout(path),
        };
    }
    println!("cargo:rerun-if-changed=shipped.rs");
    // The imported Franka Panda, for `benches/panda.rs` beside Pinocchio on the
    // same URDF: emitted into OUT_DIR but not part of the library (only the
    // benchmark `include!`s it), and only the functions it times.
    let mut panda = modelgen::Builder::new();
    panda.layout_for_side("../tests/urdf/panda_arm_hand.urdf", modelgen::Side::Right, "panda").functions([
        "rigid_body_torque",
        "mass_matrix",
        "rigid_body_forward_dynamics",
        "gravity_torque",
        "positions",
        "regressor",
    ]);
    for b in [&builder, &panda] {
        if let Err(e) = b.generate() {
            // A build script reports errors by failing; the message names file:line:col.
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
