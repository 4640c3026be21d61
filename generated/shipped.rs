// The shipped layouts, in one place: `generated/build.rs` emits each of them,
// and the tests (golden files, determinism, references) walk the same list.
// Plain data, `include!`d by both, so it names no modelgen type.
//
// Each entry: (layout file under `generated/layouts/`, side, emitted module name).

/// The shipped layouts: `(file, side, module)`.
pub const SHIPPED: &[(&str, &str, &str)] = &[
    ("upper_limb.yaml", "right", "upper_limb"),
    ("upper_limb_serial.yaml", "right", "upper_limb_serial"),
    ("elbow.yaml", "right", "elbow"),
    ("wrist.yaml", "right", "wrist"),
    ("shoulder_elbow.yaml", "right", "shoulder_elbow"),
    ("scara.yaml", "right", "scara"),
    ("upper_limb.yaml", "left", "upper_limb_left"),
    ("bilateral.yaml", "right", "bilateral"),
];
