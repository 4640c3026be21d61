// Arguments are `side`, `fold` and `nalgebra`.
modelgen_macros::model!("tests/ui/arm.yaml", size = "large");

fn main() {}
