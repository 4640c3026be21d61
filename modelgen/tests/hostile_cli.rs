//! Hostile input through the CLI and into the outputs (issue 12): every number
//! flag refuses non-finite and out-of-range values with a true message; a
//! non-finite intermediate result is an error, never `null`; a simulation over
//! a documented limit stops before any work, writing nothing; and awkward but
//! accepted names, hostile texts and file names give emitted Rust that compiles
//! under editions 2021 and 2024 with `-D warnings`, URDF that parses and
//! headers with no live code.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn modelgen(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).current_dir(root()).output().unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("modelgen-hostile-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A layout with a divide by a parameter (`d`), so that `--param d=0` makes
/// intermediate results infinite; one interaction point `T`.
const DIVIDES: &str = "name: divides\nparameters: { l: 0.3, d: 2.0, m: 1.0 }\nmodule_types:\n  pin: { kind: revolute, axis: z }\nchain:\n  - { module: pin, joint: A, link: [\"l/d\", 0, 0], link_body: { mass: m, com: [\"l/d\", 0, 0], inertia: [0.01, 0.02, 0.02] } }\n  - { module: pin, joint: B, axis: y, link: [l, 0, 0], link_body: { mass: m, com: [\"l/2\", 0, 0], inertia: [0.01, 0.02, 0.02] } }\nend: T\ninteraction_points: [T]\n";

fn failed(out: &Output) -> String {
    assert_eq!(out.status.code(), Some(1), "stdout: {}", String::from_utf8_lossy(&out.stdout));
    assert!(out.stdout.is_empty(), "printed on failure: {}", String::from_utf8_lossy(&out.stdout));
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn every_number_flag_refuses_non_finite_and_huge_values() {
    let dir = scratch("flags");
    let layout = dir.join("divides.yaml");
    std::fs::write(&layout, DIVIDES).unwrap();
    let l = layout.to_str().unwrap();
    let bad = ["nan", "NaN", "inf", "-inf", "infinity", "1e308", "-1e10", "abc", "", "0x1"];
    let mut n = 0;
    for flag in ["q", "qd", "qdd", "tau"] {
        for v in bad {
            let value = format!("0,{v}");
            let flag_arg = format!("--{flag}");
            let args: Vec<&str> = if flag == "q" {
                vec!["eval", l, &flag_arg, &value]
            } else {
                vec!["eval", l, "--q", "0,0", &flag_arg, &value]
            };
            let err = failed(&modelgen(&args));
            assert!(err.contains(&format!("--{flag}")) && err.contains(&format!("`{}`", v.trim())), "{args:?}: {err}");
            n += 1;
        }
        // Wrong counts say how many, of what.
        let flag_arg = format!("--{flag}");
        let args: Vec<&str> =
            if flag == "q" { vec!["eval", l, "--q", "1,2,3"] } else { vec!["eval", l, "--q", "0,0", &flag_arg, "1"] };
        let err = failed(&modelgen(&args));
        assert!(err.contains("expected 2 comma-separated values (one per coordinate"), "{err}");
    }
    for v in bad {
        let p = format!("l={v}");
        let err = failed(&modelgen(&["eval", l, "--q", "0,0", "--param", &p]));
        assert!(err.contains("--param"), "{err}");
        let f = format!("T=0,0,{v}");
        let err = failed(&modelgen(&["eval", l, "--q", "0,0", "--force", &f]));
        assert!(err.contains("--force"), "{err}");
        n += 2;
    }
    // The messages of the issue: a parameter takes one value, a force three components.
    let err = failed(&modelgen(&["eval", l, "--q", "0,0", "--param", "l=1,2"]));
    assert!(err.contains("expected 1 comma-separated value (the value of `l`), found 2"), "{err}");
    let err = failed(&modelgen(&["eval", l, "--q", "0,0", "--force", "T=1,2"]));
    assert!(err.contains("expected 3 comma-separated values (force components fx,fy,fz [N]), found 2"), "{err}");
    assert!(n >= 60);
}

#[test]
fn a_non_finite_result_is_an_error_never_null() {
    let dir = scratch("nonfinite");
    let layout = dir.join("divides.yaml");
    std::fs::write(&layout, DIVIDES).unwrap();
    let l = layout.to_str().unwrap();
    let ok = modelgen(&["eval", l, "--q", "0.1,0.2", "--qd", "1,1", "--tau", "1,1"]);
    assert!(ok.status.success(), "{}", String::from_utf8_lossy(&ok.stderr));
    let text = String::from_utf8(ok.stdout).unwrap();
    assert!(!text.contains("null") && serde_json::from_str::<serde_json::Value>(&text).is_ok());
    // d = 0 divides by zero; tiny d overflows products; each, with and without --tau.
    for d in ["0", "1e-300", "-0", "1e-200"] {
        for tau in [None, Some("1,1")] {
            let p = format!("d={d}");
            let mut args = vec!["eval", l, "--q", "0.1,0.2", "--qd", "1e9,1e9", "--param", &p];
            if let Some(t) = tau {
                args.extend(["--tau", t]);
            }
            let err = failed(&modelgen(&args));
            assert!(err.contains("is not finite") && err.contains("hint:"), "{args:?}: {err}");
        }
    }
}

/// An exercise for `elbow.yaml` holding still for `seconds` at the given rates.
fn hold(seconds: &str, sample: &str, control: &str) -> String {
    format!("name: h\nsample_rate: {sample}\ncontrol_rate: {control}\nsegments:\n  - hold: {{ duration: {seconds} }}\n")
}

#[test]
fn a_simulation_over_a_limit_stops_before_any_work() {
    let dir = scratch("limits");
    // The upper limb writes about 5.7 KB a sample: 150,000 samples (under the
    // sample limit) are over the output limit.
    for (layout, text, limit) in [
        ("elbow.yaml", hold("1e9", "100", "1000"), "integrator steps"),
        ("elbow.yaml", hold("1e300", "100", "1000"), "integrator steps"),
        ("elbow.yaml", hold("20", "100", "1e6"), "integrator steps"),
        ("elbow.yaml", hold("500", "1000", "1000"), "written samples per size"),
        ("upper_limb.yaml", hold("150", "1000", "1000"), "bytes of CSV output"),
    ] {
        let exercise = dir.join("ex.yaml");
        std::fs::write(&exercise, &text).unwrap();
        let out_dir = dir.join("out");
        let start = std::time::Instant::now();
        let out = modelgen(&[
            "simulate",
            &format!("generated/layouts/{layout}"),
            "--exercise",
            exercise.to_str().unwrap(),
            "--out",
            out_dir.to_str().unwrap(),
            "--mode",
            "computed-torque",
        ]);
        let err = failed(&out);
        assert!(err.contains(limit) && err.contains("Limits::max_"), "{text}: {err}");
        assert!(!out_dir.exists(), "{text}: wrote {}", out_dir.display());
        // Not a speed goal: a run that started the work would take minutes.
        assert!(start.elapsed().as_secs() < 60);
    }
    for scale in ["0", "-1", "nan", "inf", "1e300"] {
        let out = modelgen(&[
            "simulate",
            "generated/layouts/elbow.yaml",
            "--exercise",
            "generated/exercises/elbow_flexion.yaml",
            "--out",
            dir.join("o2").to_str().unwrap(),
            &format!("--mass-scale={scale}"),
        ]);
        assert!(failed(&out).contains("--mass-scale"));
    }
}

/// A layout whose every name is accepted by the name policy but awkward:
/// names of prelude items, of the emitted API in other namespaces, weak
/// keywords, leading underscores; texts with every hostile character.
fn awkward() -> String {
    let doc = "\\\"quotes\\\", back\\\\slash, CR\\r LF\\n tab\\t NUL\\0 ESC\\e */ /* --> -- <!-- ]]> \\u202e bidi é ω 中 🦀 $&%#_^~{}";
    format!(
        "name: union\ndoc: \"{doc}\"\nsizes: {{ raw: \"{doc}\", none: b, all: c, f64: d }}\nparameters:\n  p: {{ doc: \"{doc}\", unit: \"{doc}\", value: 0.2 }}\n  q: 0.1\n  self_: 0.1\n  union: 1.0\n  default: 0.01\n  index: 0.02\n  __l: 0.03\nmodule_types:\n  Self_: {{ kind: revolute, axis: z, friction: {{ viscous: default, coulomb: index, smooth: 0.1 }} }}\n  r: {{ kind: prismatic, axis: x }}\norigin: None\nchain:\n  - {{ module: Self_, joint: Some, coordinate: Ok, fixed: Point, link: [p, 0, q], connector: [0, __l, 0],\n      link_body: {{ mass: union, com: [\"p/2\", 0, 0], inertia: [0.01, 0.02, 0.02] }},\n      connector_body: {{ mass: \"union/2\", com: [0, 0, 0] }} }}\n  - {{ module: r, joint: Size, coordinate: gen_, link_body: {{ mass: 0.5, com: [0, 0, 0] }} }}\n  - {{ module: Self_, joint: Params, coordinate: DOF, axis: y, link: [self_, 0, 0] }}\nend: END_POINT\npoints:\n  - {{ name: forward_kinematics, on: Size, offset: [0, 0, 0.1] }}\n  - {{ name: macro_rules, on: Some, offset: [0, 0, 0.1] }}\n  - {{ name: __, on: Point, offset: [0, 0, 0.1] }}\n  - {{ name: f64, on: Params, offset: [0, 0, 0.1] }}\n  - {{ name: Self_, on: END_POINT, offset: [0, 0, 0.1] }}\ncontacts:\n  - {{ point: macro_rules, viscous: 0.5, coulomb: 0.3 }}\ninteraction_points: [END_POINT, __]\n"
    )
}

/// The rlib of nalgebra that this test's own dependencies were built with
/// (several may sit in `deps/`): the first that links a probe crate.
fn nalgebra_rlib(deps: &Path, work: &Path) -> PathBuf {
    let probe = work.join("probe.rs");
    std::fs::write(&probe, "pub fn f() -> ::nalgebra::Vector3<f64> { ::nalgebra::Vector3::zeros() }\n").unwrap();
    let mut candidates: Vec<PathBuf> = std::fs::read_dir(deps)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let name = p.file_name().unwrap().to_string_lossy();
            name.starts_with("libnalgebra-") && name.ends_with(".rlib")
        })
        .collect();
    candidates.sort();
    candidates
        .into_iter()
        .find(|rlib| rustc(deps, rlib, &probe, "2021", work).status.success())
        .expect("an nalgebra rlib in the target directory")
}

fn rustc(deps: &Path, nalgebra: &Path, file: &Path, edition: &str, work: &Path) -> Output {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    Command::new(rustc)
        .args(["--edition", edition, "--crate-type", "lib", "-D", "warnings", "--crate-name", "hostile"])
        .arg("-L")
        .arg(format!("dependency={}", deps.display()))
        .arg("--extern")
        .arg(format!("nalgebra={}", nalgebra.display()))
        .arg("--emit=metadata")
        .arg("--out-dir")
        .arg(work)
        .arg(file)
        .output()
        .unwrap()
}

#[test]
fn awkward_names_and_texts_give_output_that_compiles_and_parses() {
    let work = scratch("compile");
    // A file name with newlines, a CR, an XML comment's `--` and end (no `/`:
    // no file name can hold one; `*/` is in the texts).
    let layout = work.join("evil\nfn injected() {}\r\n -- --> \u{202e}.yaml");
    std::fs::write(&layout, awkward()).unwrap();
    let l = layout.to_str().unwrap();
    let emitted = work.join("union.rs");
    let out = modelgen(&["emit", l, "-o", emitted.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let code = std::fs::read_to_string(&emitted).unwrap();
    assert!(!code.lines().skip(1).any(|line| line.contains("injected")), "the file name became code");
    let header = code.lines().next().unwrap();
    assert!(header.starts_with("// @generated") && header.contains("evil fn injected() {}"), "{header}");
    let deps = std::env::current_exe().unwrap().parent().unwrap().to_path_buf();
    let nalgebra = nalgebra_rlib(&deps, &work);
    // Also without the AVX2 dispatch and with the parameters folded (no `p` read).
    let plain = work.join("plain.rs");
    let out = modelgen(&["emit", l, "--no-cpu-dispatch", "--fold", "none", "-o", plain.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for file in [&emitted, &plain] {
        for edition in ["2021", "2024"] {
            let out = rustc(&deps, &nalgebra, file, edition, &work);
            assert!(
                out.status.success(),
                "{} edition {edition}:\n{}",
                file.display(),
                String::from_utf8_lossy(&out.stderr)
            );
        }
    }
    // The URDF parses with a reader that is not our writer, names intact.
    let out = modelgen(&["urdf", l]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let urdf = String::from_utf8(out.stdout).unwrap();
    let robot = urdf_rs::read_from_string(&urdf).unwrap_or_else(|e| panic!("{e}\n{urdf}"));
    assert_eq!(robot.name, "union");
    assert!(robot.links.iter().any(|k| k.name == "__") && robot.joints.iter().any(|j| j.name == "gen_"));
    let comment = urdf.lines().nth(1).unwrap();
    let inner = comment.strip_prefix("<!--").and_then(|c| c.strip_suffix("-->")).unwrap();
    assert!(!inner.contains("--") && !inner.ends_with('-'), "{comment}");
    // JSON (eval) parses; LaTeX and Markdown keep every text on its line and
    // the header comment whole.
    let out = modelgen(&["eval", l, "--q", "0.1,0.01,0.2", "--force", "__=1,2,3"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap();
    for format in ["markdown", "latex"] {
        let out = modelgen(&["doc", l, "--format", format]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(!text.lines().any(|line| line.starts_with("fn injected")), "{format}: the file name broke its comment");
        let first = text.lines().next().unwrap();
        if format == "markdown" {
            let inner = first.strip_prefix("<!--").and_then(|c| c.strip_suffix("-->")).unwrap();
            assert!(!inner.contains("--"), "{first}");
        } else {
            assert!(first.starts_with('%'), "{first}");
        }
        assert!(!text.contains('\r') && !text.contains('\u{202e}') && !text.contains('\0'));
    }
}
