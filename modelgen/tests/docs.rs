//! The documentation's examples are real: the commented layout in
//! docs/layout.md validates and means what its comments say, and the serial
//! twin differs from the paper's layout only in name, doc and convention.

use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

#[test]
fn the_layout_doc_example_validates() {
    let doc = std::fs::read_to_string(root().join("docs/layout.md")).unwrap();
    let start = doc.find("```yaml\n").expect("a yaml block") + 8;
    let end = start + doc[start..].find("```").unwrap();
    let layout = modelgen::Layout::from_yaml(&doc[start..end], "docs/layout.md").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(layout.dof(), 2);
    assert_eq!(layout.sizes.len(), 3);
    let names: Vec<&str> = layout.points.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["O", "A", "B", "C", "T", "cuff"]);
    assert_eq!(layout.coordinates[0].name, "theta1");
    assert_eq!(layout.parameter_values(layout.default_size), vec![0.2883, 0.05]);
}

#[test]
fn the_serial_twin_differs_only_in_name_doc_and_convention() {
    let read = |f: &str| std::fs::read_to_string(root().join("generated/layouts").join(f)).unwrap();
    let strip = |text: String| -> Vec<String> {
        text.lines()
            .filter(|l| {
                !l.starts_with('#')
                    && !l.starts_with("name:")
                    && !l.starts_with("doc:")
                    && !l.starts_with("convention:")
            })
            .map(str::to_string)
            .collect()
    };
    assert_eq!(strip(read("upper_limb.yaml")), strip(read("upper_limb_serial.yaml")));
    let serial = modelgen::Layout::from_file(root().join("generated/layouts/upper_limb_serial.yaml")).unwrap();
    assert_eq!(serial.convention, modelgen::Convention::Serial);
}
