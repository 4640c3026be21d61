// A layout error: file:line:col of the bad key, at the path literal.
modelgen_macros::model!("tests/ui/unknown_module.yaml");

fn main() {}
