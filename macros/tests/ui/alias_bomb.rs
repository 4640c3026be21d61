// The macro reads layouts within the default `modelgen::Limits`.
modelgen_macros::model!("tests/ui/alias_bomb.yaml");

fn main() {}
