// A path that names no file; paths are relative to CARGO_MANIFEST_DIR.
modelgen_macros::model!("tests/ui/no_such_layout.yaml");

fn main() {}
