// The layout path is relative to the crate root: an absolute path is refused.
modelgen_macros::model!("/etc/arm.yaml");

fn main() {}
