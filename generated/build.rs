//! Emits every shipped layout (`shipped.rs`) with modelgen's build.rs builder.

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
    if let Err(e) = builder.generate() {
        // A build script reports errors by failing; the message names file:line:col.
        eprintln!("{e}");
        std::process::exit(1);
    }
}
