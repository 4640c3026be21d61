//! Golden files: the emitted module of every shipped layout, checked in under
//! `generated/expected/` so that any change to emitted code is a diff in
//! review. The files compared are the ones this crate's build.rs wrote (what a
//! user's build script gets). After an intended change, bless them with
//!
//! ```sh
//! MODELGEN_BLESS=1 cargo test -p modelgen-generated --test golden
//! ```
//!
//! and review the diff; without the variable a mismatch fails and names the
//! first differing line.

use std::path::PathBuf;

include!("../shipped.rs");

fn expected_path(module: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("expected").join(format!("{module}_expected.rs"))
}

#[test]
fn emitted_modules_match_the_golden_files() {
    let bless = std::env::var_os("MODELGEN_BLESS").is_some_and(|v| !v.is_empty() && v != "0");
    let mut failures = Vec::new();
    for &(_, _, module) in SHIPPED {
        let emitted_path = PathBuf::from(env!("OUT_DIR")).join(format!("{module}.rs"));
        let emitted = std::fs::read_to_string(&emitted_path).unwrap_or_else(|e| {
            panic!("{}: {e} (build.rs writes one file per shipped layout)", emitted_path.display())
        });
        let path = expected_path(module);
        if bless {
            if std::fs::read_to_string(&path).ok().as_deref() != Some(emitted.as_str()) {
                std::fs::write(&path, &emitted).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            }
            continue;
        }
        let expected = std::fs::read_to_string(&path).unwrap_or_default();
        if expected != emitted {
            let line = expected
                .lines()
                .zip(emitted.lines())
                .position(|(a, b)| a != b)
                .map_or_else(|| expected.lines().count().min(emitted.lines().count()) + 1, |k| k + 1);
            failures.push(format!(
                "{module}: differs from {} at line {line} (expected {} lines, emitted {})",
                path.display(),
                expected.lines().count(),
                emitted.lines().count()
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{}\nIf the change is intended: MODELGEN_BLESS=1 cargo test -p modelgen-generated --test golden",
        failures.join("\n")
    );
}

/// No golden file is left over from a layout that is no longer shipped.
#[test]
fn every_golden_file_is_a_shipped_layout() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("expected");
    for entry in std::fs::read_dir(&dir).expect("generated/expected") {
        let name = entry.expect("an entry").file_name().to_string_lossy().into_owned();
        let module = name.strip_suffix("_expected.rs").unwrap_or_else(|| panic!("{name}: not a golden file"));
        assert!(SHIPPED.iter().any(|s| s.2 == module), "{name}: no shipped layout emits it");
    }
}
