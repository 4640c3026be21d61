//! Hostile layouts and exercises, class by class (issue 12): each test
//! generates the cases of its class from a table of names, values or places,
//! so that a rule, not one example, is what passes.
//!
//! - names: every keyword of every edition, every reserved emitted name, upper
//!   case where rustc wants snake case, `ground`, and every URDF clash, in
//!   every place a layout gives a name;
//! - negative friction in every place, for one size preset or all;
//! - a byte-order mark before every shipped layout and every invalid one;
//! - non-finite and out-of-range numbers in every numeric key of an exercise.

#![allow(clippy::result_large_err)] // the library's errors carry their whole diagnostic

use modelgen::layout::names::{GROUND, POINT_RESERVED, RUST_KEYWORDS, SIZE_RESERVED};
use modelgen::{Error, Layout};
use std::collections::BTreeMap;
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The places a layout gives a name, each with its key path (`{}`: the name).
const SLOTS: [&str; 10] =
    ["model", "size", "parameter", "module_type", "origin", "joint", "fixed", "coordinate", "end", "point"];

/// A two-module layout whose name in `slot` is `name` (every name quoted, so
/// that `true` or `null` stays text). Returns the text and the name's key path and line.
fn with_name(slot: &str, name: &str) -> (String, String, usize) {
    let mut n: BTreeMap<&str, String> = [
        ("model", "arm"),
        ("size", "small"),
        ("parameter", "l"),
        ("module_type", "pin"),
        ("origin", "O"),
        ("joint", "A"),
        ("fixed", "B"),
        ("coordinate", "theta"),
        ("end", "T"),
        ("point", "cuff"),
    ]
    .into_iter()
    .map(|(k, v)| (k, v.to_string()))
    .collect();
    n.insert(slot, name.to_string());
    let q = |k: &str| format!("\"{}\"", n[k]);
    let text = format!(
        "name: {}\nsizes: {{ {}: a, big: b }}\nparameters: {{ {}: 0.1 }}\nmodule_types:\n  {}: {{ kind: revolute, axis: z }}\norigin: {}\nchain:\n  - {{ module: {}, joint: {}, fixed: {}, coordinate: {}, link: [{}, 0, 0] }}\n  - {{ module: {}, joint: C, coordinate: theta2, axis: y }}\nend: {}\npoints:\n  - {{ name: {}, on: {}, offset: [0, 0, 0.1] }}\n",
        q("model"),
        q("size"),
        q("parameter"),
        q("module_type"),
        q("origin"),
        q("module_type"),
        q("joint"),
        q("fixed"),
        q("coordinate"),
        q("parameter"),
        q("module_type"),
        q("end"),
        q("point"),
        q("joint"),
    );
    let (path, line) = match slot {
        "model" => ("name".to_string(), 1),
        "size" => (format!("sizes.{name}"), 2),
        "parameter" => (format!("parameters.{name}"), 3),
        "module_type" => (format!("module_types.{name}"), 5),
        "origin" => ("origin".to_string(), 6),
        "joint" => ("chain[0].joint".to_string(), 8),
        "fixed" => ("chain[0].fixed".to_string(), 8),
        "coordinate" => ("chain[0].coordinate".to_string(), 8),
        "end" => ("end".to_string(), 10),
        _ => ("points[0].name".to_string(), 12),
    };
    (text, path, line)
}

/// `name` in `slot` is refused with an error at its line and key path, naming it.
fn refused(slot: &str, name: &str) -> String {
    let (text, path, line) = with_name(slot, name);
    let err =
        Layout::from_yaml(&text, "h.yaml").err().unwrap_or_else(|| panic!("`{name}` accepted as {slot}:\n{text}"));
    let site = err.site().unwrap_or_else(|| panic!("{err}"));
    assert_eq!((site.line, site.path.as_str()), (line, path.as_str()), "`{name}` as {slot}: {err}");
    let message = err.to_string();
    assert!(message.contains(&format!("`{name}`")) && message.contains("hint:"), "{message}");
    message
}

fn accepted(slot: &str, name: &str) -> Layout {
    let (text, _, _) = with_name(slot, name);
    Layout::from_yaml(&text, "h.yaml").unwrap_or_else(|e| panic!("`{name}` as {slot}: {e}"))
}

#[test]
fn the_template_is_valid() {
    let l = accepted("model", "arm");
    assert_eq!((l.dof(), l.points.len(), l.sizes.len()), (2, 6, 2));
}

#[test]
fn keywords_of_every_edition_are_refused_in_every_place() {
    for slot in SLOTS {
        for k in RUST_KEYWORDS.iter().chain(&["_", "1x", "a-b", "é", "a b", "r#type", ""]) {
            if k.is_empty() && ["size", "parameter", "module_type"].contains(&slot) {
                continue; // an empty key has no key path to point at
            }
            let message = refused(slot, k);
            assert!(message.contains("Rust identifier"), "{message}");
        }
    }
}

#[test]
fn upper_case_is_refused_where_rustc_wants_snake_case() {
    for slot in ["model", "size", "parameter"] {
        for name in ["Arm", "L1", "SMALL", "upperArm", "a_B"] {
            let message = refused(slot, name);
            assert!(message.contains("lower case") && message.contains(&name.to_ascii_lowercase()), "{message}");
        }
    }
    // Points, coordinates and module types only appear as enum variants
    // (allowed any case) or strings.
    for slot in ["module_type", "joint", "fixed", "coordinate", "end", "point", "origin"] {
        for name in ["Upper", "L1", "theta_A"] {
            accepted(slot, name);
        }
    }
}

#[test]
fn names_that_shadow_the_emitted_api_are_refused() {
    for slot in ["origin", "joint", "fixed", "end", "point"] {
        for name in POINT_RESERVED {
            assert!(refused(slot, name).contains("items of the emitted `Point`"));
        }
    }
    for name in SIZE_RESERVED {
        assert!(refused("size", name).contains("items of the emitted `Params`"));
    }
    for slot in ["joint", "fixed"] {
        assert!(refused(slot, GROUND).contains("built-in body"));
    }
    // Elsewhere those names are harmless: a parameter `index` is a field, a point `ground` a name.
    for (slot, name) in [("parameter", "index"), ("parameter", "default"), ("point", GROUND), ("end", GROUND)] {
        accepted(slot, name);
    }
}

#[test]
fn every_urdf_name_clash_is_refused() {
    let base = accepted("model", "arm");
    let joints: Vec<String> = base.joints.iter().map(|j| j.name.clone()).collect();
    let points: Vec<String> = base.points.iter().map(|p| p.name.clone()).collect();
    let mut cases: Vec<(&str, String)> = vec![("point", "base_link".into()), ("end", "base_link".into())];
    for j in &joints {
        // A point link named like the body link of a joint.
        for slot in ["point", "end", "origin"] {
            cases.push((slot, format!("body_{j}")));
        }
    }
    for p in &points {
        // A coordinate (a URDF joint) named like a point's frame joint.
        cases.push(("coordinate", format!("{p}_frame")));
    }
    // A coordinate named like the fixed joint.
    cases.push(("coordinate", "B".into()));
    let mut n = 0;
    for (slot, name) in &cases {
        let (text, _, _) = with_name(slot, name);
        match Layout::from_yaml(&text, "h.yaml") {
            Err(e @ Error::NameClash { .. }) => {
                let m = e.to_string();
                assert!(m.contains("URDF") && m.contains("hint:"), "{m}");
                n += 1;
            }
            other => panic!("`{name}` as {slot}: {other:?}"),
        }
    }
    assert!(n >= 12, "{n} clashes");
}

#[test]
fn negative_friction_is_refused_in_every_place_and_preset() {
    let places = [
        ("module_types.pin.friction", "  pin: { kind: revolute, axis: z, friction: { KEY: VALUE } }\n", ""),
        ("chain[0].friction", "  pin: { kind: revolute, axis: z }\n", ", friction: { KEY: VALUE }"),
    ];
    for key in ["viscous", "coulomb"] {
        for (value, size) in
            [("-0.1", None), ("f", Some("big")), ("\"-f\"", Some("small")), ("\"f - 0.3\"", Some("small"))]
        {
            for (path, ty, instance) in places {
                let text = format!(
                    "name: x\nsizes: {{ small: a, big: b }}\nparameters: {{ f: {{ small: 0.2, big: -0.2 }} }}\nmodule_types:\n{}chain:\n  - {{ module: pin, joint: A{} }}\n",
                    ty.replace("KEY", key).replace("VALUE", value),
                    instance.replace("KEY", key).replace("VALUE", value)
                );
                let err = Layout::from_yaml(&text, "f.yaml").unwrap_err();
                let m = err.to_string();
                assert_eq!(err.site().unwrap().path, format!("{path}.{key}"), "{m}");
                assert!(m.contains("a number at least 0") && m.contains("energy"), "{m}");
                if let Some(size) = size {
                    assert!(m.contains(&format!("for size `{size}`")), "{m}");
                }
            }
            let text = format!(
                "name: x\nsizes: {{ small: a, big: b }}\nparameters: {{ f: {{ small: 0.2, big: -0.2 }} }}\nmodule_types:\n  pin: {{ kind: revolute, axis: z }}\nchain:\n  - {{ module: pin, joint: A }}\ncontacts:\n  - {{ point: A, {key}: {value} }}\n"
            );
            let err = Layout::from_yaml(&text, "f.yaml").unwrap_err();
            assert_eq!(err.site().unwrap().path, format!("contacts[0].{key}"), "{err}");
        }
    }
}

fn files(dir: &str) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    out.sort();
    out
}

#[test]
fn a_byte_order_mark_changes_nothing() {
    let mut n = 0;
    for path in files("generated/layouts").into_iter().chain(files("modelgen/tests/invalid")) {
        let text = std::fs::read_to_string(&path).unwrap();
        let plain = Layout::from_yaml(&text, "b.yaml");
        let marked = Layout::from_yaml(&format!("\u{feff}{text}"), "b.yaml");
        match (plain, marked) {
            (Ok(a), Ok(b)) => assert_eq!(a, b, "{}", path.display()),
            (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "{}", path.display()),
            (a, b) => panic!("{}: {a:?} / {b:?}", path.display()),
        }
        n += 1;
    }
    assert!(n > 70);
    // And for exercises, through the file reader the CLI uses too.
    let elbow = Layout::from_file(root().join("generated/layouts/elbow.yaml")).unwrap();
    let scara = Layout::from_file(root().join("generated/layouts/scara.yaml")).unwrap();
    for path in files("generated/exercises") {
        let text = std::fs::read_to_string(&path).unwrap();
        let layout = if text.contains("theta7") {
            Layout::default_layout()
        } else if text.contains("scara.yaml") {
            scara.clone()
        } else {
            elbow.clone()
        };
        let a = modelgen::sim::Exercise::from_yaml(&text, "e.yaml", &layout).unwrap();
        let b = modelgen::sim::Exercise::from_yaml(&format!("\u{feff}{text}"), "e.yaml", &layout).unwrap();
        assert_eq!(a, b);
    }
}

/// Every numeric key of an exercise, with values it must refuse where it is read.
#[test]
fn every_exercise_number_is_checked_where_it_is_read() {
    let layout = Layout::from_file(root().join("generated/layouts/elbow.yaml")).unwrap();
    let template = [
        ("sample_rate", "sample_rate: V\n"),
        ("control_rate", "control_rate: V\n"),
        ("range_of_motion.theta4", "range_of_motion: { theta4: [V, 2.0] }\n"),
        ("poses.rest", "poses: { rest: [V] }\n"),
        ("segments[0].sweep.to", "segments:\n  - sweep: { coordinate: theta4, to: V, duration: 1 }\n"),
        ("segments[0].sweep.duration", "segments:\n  - sweep: { coordinate: theta4, to: 1, duration: V }\n"),
        ("segments[0].reach.duration", "poses: { p: [1] }\nsegments:\n  - reach: { to: p, duration: V }\n"),
        (
            "segments[0].sinusoid.amplitude",
            "segments:\n  - sinusoid: { coordinate: theta4, amplitude: V, frequency: 1 }\n",
        ),
        (
            "segments[0].sinusoid.frequency",
            "segments:\n  - sinusoid: { coordinate: theta4, amplitude: 0.1, frequency: V }\n",
        ),
        ("segments[0].hold.duration", "segments:\n  - hold: { duration: V }\n"),
        ("patient_force.force[1]", "patient_force: { point: M, force: [0, V, 0] }\n"),
    ];
    let non_finite = [".nan", ".NaN", ".inf", "-.inf", "+.inf", ".Inf"];
    let mut n = 0;
    for (path, body) in template {
        let positive = path.ends_with("rate") || path.ends_with("duration") || path.ends_with("frequency");
        let mut bad: Vec<&str> = non_finite.to_vec();
        if positive {
            bad.extend(["0", "-1", "-1e308"]);
        } else {
            bad.extend(["1e308", "-1e308", "1e7"]);
        }
        if path.ends_with("frequency") || path == "control_rate" {
            bad.push("1e300"); // over the control rate's bound, or half of it
        }
        for v in bad {
            let mut text = format!("name: e\n{}", body.replace('V', v));
            if !text.contains("segments:") {
                text += "segments: []\n";
            }
            let err = modelgen::sim::Exercise::from_yaml(&text, "e.yaml", &layout)
                .err()
                .unwrap_or_else(|| panic!("{path} = {v} accepted"));
            let line = text.lines().position(|l| l.contains(v)).unwrap() + 1;
            let m = err.to_string();
            assert!(m.starts_with(&format!("e.yaml:{line}:")) && m.contains("hint:"), "{path} = {v}: {m}");
            n += 1;
        }
    }
    assert!(n > 90, "{n} cases");
}
