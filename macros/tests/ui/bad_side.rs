// `side` is "left" or "right".
modelgen_macros::model!("tests/ui/arm.yaml", side = "up");

fn main() {}
