// An identified file names the layout it was identified for; an error in it
// points at the `identified` argument, with the file's line and column.
modelgen_macros::model!("tests/ui/arm.yaml", identified = "tests/ui/identified_other_layout.yaml");

fn main() {}
