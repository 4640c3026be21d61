// `fold` names one of the layout's size presets.
modelgen_macros::model!("tests/ui/arm.yaml", fold = "huge");

fn main() {}
