// A layout path may not leave the crate's workspace.
modelgen_macros::model!("../../../../../../../../arm.yaml");

fn main() {}
