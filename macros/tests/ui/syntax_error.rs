// A YAML syntax error keeps its file:line:col.
modelgen_macros::model!("tests/ui/syntax_error.yaml");

fn main() {}
