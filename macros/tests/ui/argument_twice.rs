// Each argument at most once.
modelgen_macros::model!("tests/ui/arm.yaml", side = "left", side = "right");

fn main() {}
