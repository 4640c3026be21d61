//! Every file in `tests/invalid/` is an invalid layout whose first line lists,
//! after `# expect:`, `;`-separated fragments the error message must contain
//! (the file:line:column, the key path, what was expected, the hint).

use std::path::PathBuf;

fn corpus() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/invalid");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    assert!(files.len() >= 40, "the invalid-layout corpus has {} files", files.len());
    files
}

#[test]
fn every_invalid_layout_gets_its_message() {
    for path in corpus() {
        let text = std::fs::read_to_string(&path).unwrap();
        let expect = text
            .lines()
            .next()
            .and_then(|l| l.trim_start_matches('\u{feff}').strip_prefix("# expect: "))
            .unwrap_or_else(|| panic!("{} lacks `# expect:`", path.display()));
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let err = modelgen::Layout::from_yaml(&text, &name).expect_err(&name).to_string();
        for fragment in expect.split("; ") {
            assert!(err.contains(fragment), "{name}: expected `{fragment}` in:\n{err}");
        }
        assert!(err.contains("hint:"), "{name}: no hint in:\n{err}");
    }
}

/// The builder and the CLI give the library's message, naming the file as it was given.
#[test]
fn every_entry_point_gives_the_same_message() {
    let out = std::env::temp_dir().join(format!("modelgen-errors-{}", std::process::id()));
    for path in corpus() {
        let shown = format!("tests/invalid/{}", path.file_name().unwrap().to_string_lossy());
        let text = std::fs::read_to_string(&path).unwrap();
        let error = modelgen::Layout::from_yaml(&text, &shown).unwrap_err();
        let expected = error.to_string();
        // Relative paths are resolved against CARGO_MANIFEST_DIR, as in a build script.
        let err = modelgen::Builder::new().layout(&shown).out_dir(&out).quiet(true).generate().unwrap_err();
        assert_eq!(err.to_string(), expected, "the builder on {shown}");
        let cli = std::process::Command::new(env!("CARGO_BIN_EXE_modelgen"))
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .arg("check")
            .arg(&shown)
            .output()
            .unwrap();
        assert_eq!(cli.status.code(), Some(1), "the CLI on {shown}");
        let stderr = String::from_utf8_lossy(&cli.stderr);
        // The CLI may render the message its own way, but with the place and the hint.
        let site = error.site().unwrap();
        let place = format!("{}:{}:{}", site.file, site.line, site.column);
        let hint = expected.split("hint: ").nth(1).unwrap();
        assert!(
            stderr.contains(&place) && stderr.contains(hint),
            "the CLI on {shown}: `{place}`, `{hint}` in:\n{stderr}"
        );
    }
    assert!(!out.exists(), "no output for an invalid layout");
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
