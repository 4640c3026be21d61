//! Emits every shipped layout with modelgen's build.rs builder.

fn main() {
    let mut builder = modelgen::Builder::new();
    for name in ["upper_limb", "upper_limb_serial", "elbow", "wrist", "shoulder_elbow", "scara"] {
        builder.layout(format!("layouts/{name}.yaml"));
    }
    builder.layout_for_side("layouts/upper_limb.yaml", modelgen::Side::Left, "upper_limb_left");
    if let Err(e) = builder.generate() {
        // A build script reports errors by failing; the message names file:line:col.
        eprintln!("{e}");
        std::process::exit(1);
    }
}
