//! Bounded work: an alias bomb, a 10 MB file, a 1,000-module chain and absurd
//! expression growth each end, within seconds, with the error of their limit,
//! naming the file, the limit and how to raise it — through the library, the
//! build.rs builder and the CLI.

// The errors carry their whole diagnostic, as in the library.
#![allow(clippy::result_large_err)]

use modelgen::{Error, Layout, Limits, Model};
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// Far more than any of these needs, even unoptimized on a loaded machine.
const QUICK: Duration = Duration::from_secs(5);

fn timed<T>(what: &str, f: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let out = f();
    assert!(start.elapsed() < QUICK, "{what} took {:?}", start.elapsed());
    out
}

/// A serial chain of `n` revolute modules, with link masses when `mass`.
fn chain(n: usize, mass: bool) -> String {
    let mut s = String::from("name: long\nparameters: { l: 0.1, m: 1.0 }\nmodule_types:\n  pin:\n    kind: revolute\n");
    s += "    link: [l, 0, 0]\n";
    if mass {
        s += "    link_body: { mass: m, com: [\"l/2\", 0, 0], inertia: [0.001, 0.002, 0.002] }\n";
    }
    s += "chain:\n";
    for i in 0..n {
        s += &format!("  - {{ module: pin, joint: J{i}, axis: {} }}\n", ["z", "y", "x"][i % 3]);
    }
    s
}

/// The classic "billion laughs": 10 levels of 10 aliases, 10^10 nodes once expanded.
fn alias_bomb() -> String {
    let mut s = String::from("name: bomb\nmodule_types:\n  m: { kind: revolute, axis: z }\n");
    s += "chain: [ { module: m, joint: A } ]\ndoc: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\npoints:\n";
    for level in 1..10 {
        let refs = vec![format!("*a{}", level - 1); 10].join(", ");
        s += &format!("  - &a{level} [{refs}]\n");
    }
    s
}

fn temp_file(name: &str, content: &[u8]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("modelgen-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, content).unwrap();
    path
}

#[test]
fn the_defaults_are_the_documented_ones() {
    let d = Limits::default();
    assert_eq!(
        (d.max_file_bytes, d.max_yaml_nodes, d.max_modules, d.max_entries, d.max_nodes),
        (1 << 20, 1_000_000, 32, 1_000, 500_000)
    );
}

#[test]
fn an_alias_bomb_is_refused_before_it_is_expanded() {
    let text = alias_bomb();
    assert!(text.len() < 1000);
    let err = timed("the alias bomb", || Layout::from_yaml(&text, "bomb.yaml")).unwrap_err();
    assert!(matches!(err, Error::YamlTooLarge { limit: 1_000_000, .. }), "{err:?}");
    let msg = err.to_string();
    assert!(msg.starts_with("bomb.yaml:"), "{msg}");
    assert!(msg.contains("more than 1000000 nodes") && msg.contains("Limits::max_yaml_nodes"), "{msg}");
    // A layout that uses aliases moderately is fine.
    let moderate = "name: x\nmodule_types:\n  m: { kind: revolute, axis: z, link: &l [0.1, 0, 0] }\n\
                    chain:\n  - { module: m, joint: A, link: *l }\n  - { module: m, joint: B, link: *l }\n";
    Layout::from_yaml(moderate, "moderate.yaml").unwrap();
}

#[test]
fn a_10_mb_file_is_refused_without_reading_it_whole() {
    let mut big = chain(3, false).into_bytes();
    big.extend(b"doc: \"");
    big.resize(10 << 20, b'x');
    big.extend(b"\"\n");
    let path = temp_file("big.yaml", &big);
    let err = timed("the 10 MB file", || Layout::from_file(&path)).unwrap_err();
    assert!(matches!(err, Error::FileTooLarge { limit: 1_048_576, .. }), "{err:?}");
    let msg = err.to_string();
    assert!(msg.contains("big.yaml: the layout file is 10485") && msg.contains("over the limit of 1048576 bytes"));
    assert!(msg.contains("raise `Limits::max_file_bytes`"), "{msg}");
    // The same text handed over in memory.
    let text = String::from_utf8(big).unwrap();
    let err = timed("the 10 MB text", || Layout::from_yaml(&text, "big.yaml")).unwrap_err();
    assert!(matches!(err, Error::FileTooLarge { .. }), "{err:?}");
    // Through the builder, which names the file as it was given.
    let out = path.with_file_name("out");
    let err = timed("the builder", || modelgen::Builder::new().layout(&path).out_dir(&out).quiet(true).generate())
        .unwrap_err();
    assert!(matches!(err, Error::FileTooLarge { .. }), "{err:?}");
    assert!(!out.join("long.rs").exists(), "nothing is written");
    // Raised, the limit lets it through (and the text is valid).
    let limits = Limits { max_file_bytes: 11 << 20, ..Limits::default() };
    let layout = Layout::from_file_with(&path, &limits).unwrap();
    assert_eq!(layout.dof(), 3);
    std::fs::remove_file(&path).unwrap();
}

#[test]
fn a_1000_module_chain_is_refused_by_the_module_limit() {
    let text = chain(1000, true);
    let err = timed("the 1,000-module chain", || Layout::from_yaml(&text, "long.yaml")).unwrap_err();
    assert!(matches!(err, Error::TooManyModules { count: 1000, limit: 32, .. }), "{err:?}");
    let msg = err.to_string();
    assert!(msg.starts_with("long.yaml:8:1: at `chain`: the chain has 1000 modules, over the limit of 32"), "{msg}");
    assert!(msg.contains("raise `Limits::max_modules`"), "{msg}");
    // With the module limit raised, the expression-node limit stops it before
    // any derivation starts.
    let limits = Limits { max_modules: 1000, ..Limits::default() };
    let layout = timed("validating 1,000 modules", || Layout::from_yaml_with(&text, "long.yaml", &limits)).unwrap();
    let err = timed("the node estimate", || Model::try_new(&layout, &limits)).unwrap_err();
    assert!(matches!(err, Error::TooManyNodes { estimated: true, limit: 500_000, .. }), "{err:?}");
    let msg = err.to_string();
    assert!(msg.starts_with("long.yaml: the model needs about "), "{msg}");
    assert!(msg.contains("(estimated before deriving), over the limit of 500000"), "{msg}");
    assert!(msg.contains("raise `Limits::max_nodes`"), "{msg}");
}

#[test]
fn absurd_expression_growth_is_refused_by_the_node_limit() {
    // 150 serial modules with masses pass a raised module limit; their
    // dynamics would need about 2.7 million nodes.
    let wide = Limits { max_modules: 150, ..Limits::default() };
    let layout = Layout::from_yaml_with(&chain(150, true), "growth.yaml", &wide).unwrap();
    let limits = Limits::default();
    let err = timed("the growth estimate", || Model::try_new(&layout, &Limits { max_nodes: 1_000_000, ..limits }))
        .unwrap_err();
    assert!(matches!(err, Error::TooManyNodes { estimated: true, limit: 1_000_000, .. }), "{err:?}");
    // An estimate under the limit but an actual count over it: the count after
    // deriving decides.
    let small = Layout::default_layout();
    let estimate = modelgen::model::estimate_nodes(&small);
    let err = Model::try_new(&small, &Limits { max_nodes: estimate, ..limits }).unwrap_err();
    match &err {
        Error::TooManyNodes { nodes, estimated: false, limit, .. } => assert!(nodes > limit, "{err}"),
        other => panic!("{other:?}"),
    }
    assert!(err.to_string().starts_with("upper_limb.yaml: the model needs "), "{err}");
    assert!(Model::try_new(&small, &limits).is_ok());
}

#[test]
fn the_estimate_errs_low_on_every_shipped_layout() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../generated/layouts");
    for entry in std::fs::read_dir(dir).unwrap() {
        let layout = Layout::from_file(entry.unwrap().path()).unwrap();
        for layout in
            [layout.with_side(modelgen::Side::Left), layout.with_folded_parameters(layout.default_size), layout]
        {
            let (estimate, actual) = (modelgen::model::estimate_nodes(&layout), Model::new(&layout).node_count());
            assert!(estimate <= actual, "{}: estimate {estimate} > actual {actual}", layout.file);
        }
    }
}

#[test]
fn too_many_entries_of_a_list() {
    let mut text = chain(2, false);
    text += "points:\n";
    for i in 0..1001 {
        text += &format!("  - {{ name: p{i}, on: J0, offset: [0, 0, 0.1] }}\n");
    }
    let err = timed("1,001 points", || Layout::from_yaml(&text, "points.yaml")).unwrap_err();
    assert!(matches!(err, Error::TooManyEntries { what: "points", count: 1001, limit: 1000, .. }), "{err:?}");
    assert!(err.to_string().contains("points.yaml:10:1: at `points`: 1001 points, over the limit of 1000"), "{err}");
}

#[test]
fn the_builder_applies_its_limits() {
    let path = temp_file("four.yaml", chain(4, false).as_bytes());
    let out = path.with_file_name("four-out");
    let limits = Limits { max_modules: 3, ..Limits::default() };
    let err = modelgen::Builder::new().layout(&path).out_dir(&out).quiet(true).limits(limits).generate().unwrap_err();
    assert!(matches!(err, Error::TooManyModules { count: 4, limit: 3, .. }), "{err:?}");
    let limits = Limits { max_nodes: 10, ..Limits::default() };
    let err = modelgen::Builder::new().layout(&path).out_dir(&out).quiet(true).limits(limits).generate().unwrap_err();
    assert!(matches!(err, Error::TooManyNodes { .. }), "{err:?}");
    assert!(!out.join("long.rs").exists());
    modelgen::Builder::new().layout(&path).out_dir(&out).quiet(true).generate().unwrap();
    assert!(out.join("long.rs").exists());
    std::fs::remove_dir_all(&out).unwrap();
    std::fs::remove_file(&path).unwrap();
}

#[test]
fn a_file_that_is_not_utf8_names_the_place() {
    let path = temp_file("latin1.yaml", b"name: x\ndoc: caf\xe9\n");
    let err = Layout::from_file(&path).unwrap_err().to_string();
    assert!(err.contains("latin1.yaml:2:9: the file is not valid UTF-8 text") && err.contains("hint:"), "{err}");
    std::fs::remove_file(&path).unwrap();
}

#[test]
fn the_cli_reports_the_limits() {
    let bomb = temp_file("cli_bomb.yaml", alias_bomb().as_bytes());
    let long = temp_file("cli_long.yaml", chain(1000, false).as_bytes());
    for (path, fragment) in [(&bomb, "nodes once its aliases"), (&long, "the chain has 1000 modules")] {
        let out = timed("the CLI", || {
            std::process::Command::new(env!("CARGO_BIN_EXE_modelgen")).arg("check").arg(path).output().unwrap()
        });
        assert_eq!(out.status.code(), Some(1));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(fragment) && stderr.contains("hint:"), "{stderr}");
    }
    std::fs::remove_file(&bomb).unwrap();
    std::fs::remove_file(&long).unwrap();
}

#[test]
fn huge_expressions_and_nesting_do_not_overflow_the_stack() {
    // On a test thread (2 MiB of stack): the parsers, the evaluation and the
    // locator are bounded in depth, whatever the file says.
    let base = "name: x\nparameters: { l: 0.1 }\nmodule_types:\n  m: { kind: revolute, axis: z }\n";
    let cases = [
        format!(
            "{base}chain: [ {{ module: m, joint: A, link: [\"{}l{}\", 0, 0] }} ]\n",
            "(".repeat(200_000),
            ")".repeat(200_000)
        ),
        format!("{base}chain: [ {{ module: m, joint: A, link: [\"{}l\", 0, 0] }} ]\n", "-".repeat(500_000)),
        format!("{base}chain: [ {{ module: m, joint: A, link: [\"{}\", 0, 0] }} ]\n", vec!["l"; 200_000].join("+")),
        format!("{base}chain: [ {{ module: m, joint: A }} ]\ndoc: {}{}\n", "[".repeat(400_000), "]".repeat(400_000)),
        format!(
            "{base}chain: [ {{ module: m, joint: A }} ]\ndoc: {}1{}\n",
            "{a: ".repeat(150_000),
            "}".repeat(150_000)
        ),
    ];
    for (k, text) in cases.iter().enumerate() {
        let err = timed("a huge expression", || Layout::from_yaml(text, "huge.yaml")).unwrap_err().to_string();
        assert!(err.contains("nested") || err.contains("operators") || err.contains("nests deeper"), "case {k}: {err}");
    }
}
