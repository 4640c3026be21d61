//! Compile-fail tests: every misuse of `model!` is a `compile_error!` at the
//! offending literal, with the file:line:col of a layout error. The `.stderr`
//! files are checked in; re-bless them with `TRYBUILD=overwrite cargo test -p
//! modelgen-macros --test ui` after a deliberate change of a message.
//!
//! trybuild compiles each case in a crate of its own, under
//! `<target>/tests/trybuild/modelgen-macros/`, which is then the
//! `CARGO_MANIFEST_DIR` the macro resolves layout paths against. So that the
//! cases can name their layouts as users do (`model!("tests/ui/arm.yaml")`),
//! the layouts checked in beside them are copied there first.

use std::path::{Path, PathBuf};

/// Cargo's target directory: the ancestor of this test binary holding `CACHEDIR.TAG`.
fn target_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.ancestors()
        .find(|dir| dir.join("CACHEDIR.TAG").exists())
        .map(Path::to_path_buf)
        .unwrap_or_else(|| exe.ancestors().nth(3).unwrap().to_path_buf())
}

#[test]
fn ui() {
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/ui");
    let there = target_dir().join("tests/trybuild").join(env!("CARGO_PKG_NAME")).join("tests/ui");
    std::fs::create_dir_all(&there).unwrap();
    for entry in std::fs::read_dir(&here).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "yaml") {
            std::fs::copy(&path, there.join(path.file_name().unwrap())).unwrap();
        }
    }
    // trybuild builds the macro and its dependency tree again, in a target
    // directory of its own (its rustflags differ, so nothing could be shared).
    // The workspace's opt-levels for fast generation (`build-override` 3,
    // modelgen 1) would compile modelgen, syn and nalgebra optimized there
    // too, for cases that only fail; debug info is not needed either. Cargo
    // reads these for trybuild's child `cargo check`, above the manifest.
    std::env::set_var("CARGO_PROFILE_DEV_BUILD_OVERRIDE_OPT_LEVEL", "0");
    std::env::set_var("CARGO_PROFILE_DEV_PACKAGE_MODELGEN_OPT_LEVEL", "0");
    std::env::set_var("CARGO_PROFILE_DEV_BUILD_OVERRIDE_DEBUG", "0");
    std::env::set_var("CARGO_PROFILE_DEV_DEBUG", "0");
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
