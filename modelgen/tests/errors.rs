//! Every file in `tests/invalid/` is an invalid layout whose first line lists,
//! after `# expect:`, `;`-separated fragments the error message must contain
//! (the file:line:column, the key path, what was expected, the hint).

use std::path::PathBuf;

#[test]
fn every_invalid_layout_gets_its_message() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/invalid");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    assert!(files.len() >= 20);
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let expect = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect: "))
            .unwrap_or_else(|| panic!("{} lacks `# expect:`", path.display()));
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let err = modelgen::Layout::from_yaml(&text, &name).expect_err(&name).to_string();
        for fragment in expect.split("; ") {
            assert!(err.contains(fragment), "{name}: expected `{fragment}` in:\n{err}");
        }
        assert!(err.contains("hint:"), "{name}: no hint in:\n{err}");
    }
}

#[test]
fn the_cli_check_exits_1_with_the_message() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/invalid/unknown_module_type.yaml");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_modelgen")).arg("check").arg(&path).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("unknown_module_type.yaml:6:17") && stderr.contains("unknown module type `n`"), "{stderr}");
}

#[test]
fn the_shipped_layouts_check() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../generated/layouts");
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        modelgen::Layout::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
    }
}
