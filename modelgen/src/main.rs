fn main() {
    let layout = modelgen::Layout::default_layout();
    let model = modelgen::model::Model::new(&layout);
    print!("{}", modelgen::emit::emit_file(&model, &Default::default()));
}
