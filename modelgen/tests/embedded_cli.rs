//! `modelgen emit --no-std --scalar f32 --functions …` (issue 17): the module
//! for a firmware crate, and the errors of its flags. That such a module
//! compiles in a `#![no_std]` crate and computes what the `std` one does is
//! `tests/no_std` (the `modelgen-nostd` crate).

use std::path::PathBuf;
use std::process::{Command, Output};

fn modelgen(args: &[&str]) -> Output {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).current_dir(root).output().unwrap()
}

#[test]
fn emit_no_std_f32_with_only_the_named_functions() {
    let out = modelgen(&[
        "emit",
        "generated/layouts/upper_limb.yaml",
        "--no-std",
        "--scalar",
        "f32",
        "--functions",
        "inverse_dynamics,positions",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let code = String::from_utf8(out.stdout).unwrap();
    for needle in ["pub fn inverse_dynamics(", "pub fn inverse_dynamics_with_trig(", "pub fn positions(", "[f32; DOF]"]
    {
        assert!(code.contains(needle), "{needle}");
    }
    for gone in ["f64", "::std::", "pub fn mass_matrix(", "pub fn forward_dynamics(", "is_x86_feature_detected"] {
        assert!(!code.contains(gone), "{gone}");
    }
    syn_free_parse_check(&code);
}

/// Balanced delimiters: a cheap check that the output is whole (the
/// emitter itself parses what it writes with syn).
fn syn_free_parse_check(code: &str) {
    let (open, close) = (code.matches('{').count(), code.matches('}').count());
    assert_eq!(open, close);
}

#[test]
fn an_unknown_function_or_scalar_is_a_clear_error_and_writes_nothing() {
    let dir = std::env::temp_dir().join(format!("modelgen-embedded-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("out.rs");
    let _ = std::fs::remove_file(&file);
    let out = modelgen(&[
        "emit",
        "generated/layouts/scara.yaml",
        "--functions",
        "inverse_dynamics,mass_matrx",
        "-o",
        file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("generated/layouts/scara.yaml: the emitted module has no function `mass_matrx`"), "{err}");
    assert!(err.contains("did you mean `mass_matrix`?"), "{err}");
    assert!(err.contains("positions, velocities") && err.contains("forward_dynamics"), "lists the valid names: {err}");
    assert!(!file.exists(), "an error wrote the output");
    let out = modelgen(&["emit", "--scalar", "f16"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("f16") && err.contains("f32"), "{err}");
}

/// `emit --fma`: the opt-in fused module from the CLI (sums of products as
/// `mul_add` chains, each function's run-time copy for AVX2 + FMA), and its
/// refusal with `--no-std` (`f64::mul_add` needs `std`), writing nothing.
#[test]
fn emit_fma_fuses_and_refuses_no_std() {
    let out = modelgen(&["emit", "generated/layouts/elbow.yaml", "--fma"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let code = String::from_utf8(out.stdout).unwrap();
    assert!(code.contains(".mul_add("), "fused sums");
    assert!(code.contains("\"fma\""), "an FMA copy chosen at run time");
    let plain = String::from_utf8(modelgen(&["emit", "generated/layouts/elbow.yaml"]).stdout).unwrap();
    assert!(!plain.contains(".mul_add("), "the default stays unfused");
    let dir = std::env::temp_dir().join(format!("modelgen_fma_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("elbow.rs");
    let out = modelgen(&["emit", "generated/layouts/elbow.yaml", "--fma", "--no-std", "-o", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("generated/layouts/elbow.yaml") && err.contains("need `std`") && err.contains("hint:"),
        "{err}"
    );
    assert!(!file.exists(), "nothing written");
    std::fs::remove_dir_all(&dir).unwrap();
}
