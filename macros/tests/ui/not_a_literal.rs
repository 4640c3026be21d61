// The layout path is a string literal.
const LAYOUT: &str = "tests/ui/arm.yaml";
modelgen_macros::model!(LAYOUT);

fn main() {}
