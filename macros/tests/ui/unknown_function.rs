modelgen_macros::model!("tests/ui/arm.yaml", no_std = true, scalar = "f32", functions = ["positions", "inverse_dynamic"]);

fn main() {}
