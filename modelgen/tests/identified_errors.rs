//! Every error of an identified file (`--identified`) names its file, line
//! and column, the key path, what was expected and a hint.

mod identified_support;

use identified_support::*;
use modelgen::identified::{Identified, Only};

/// The elbow's own values at size large, as a file's text.
fn elbow_text(only: Only) -> String {
    let l = layout("elbow.yaml");
    lumped(&l, l.size("large").unwrap(), only).to_yaml()
}

/// Line and column (from 1) of the first `needle` in `text`.
fn place(text: &str, needle: &str) -> (usize, usize) {
    let at = text.find(needle).unwrap_or_else(|| panic!("`{needle}` not in\n{text}"));
    let line = text[..at].matches('\n').count() + 1;
    let column = at - text[..at].rfind('\n').map_or(0, |n| n + 1) + 1;
    (line, column)
}

/// `check` of the elbow with `text` as its identified file: the error message.
fn error_of(name: &str, layout_text: Option<&str>, text: &str, extra: &[&str]) -> String {
    let dir = temp_dir(name);
    let file = write(&dir, "id.yaml", text);
    let layout = match layout_text {
        Some(t) => write(&dir, "layout.yaml", t),
        None => layout_path("elbow.yaml"),
    };
    let mut args = vec!["check", layout.to_str().unwrap(), "--identified", file.to_str().unwrap()];
    args.extend(extra);
    let (ok, _, err) = run(&args);
    assert!(!ok, "{name}: accepted");
    err.replace(&format!("{}", file.display()), "id.yaml")
}

/// An error case: its name, the identified file's text, the layout's text
/// (default: the elbow's), extra arguments, the text at the error's place and
/// a part of the message.
type Case<'a> = (&'a str, String, Option<String>, Vec<&'a str>, &'a str, &'a str);

#[test]
fn every_error_names_its_line_and_column() {
    let good = elbow_text(Only::All);
    let l = layout("elbow.yaml");
    let mass = format!("mass: {:?}", lumped(&l, l.size("large").unwrap(), Only::All).bodies[0].mass);
    assert!(good.contains(&mass), "{good}");
    let no_bodies = Identified { bodies: Vec::new(), ..lumped(&l, l.size("large").unwrap(), Only::All) }.to_yaml();
    let (ok, out, err) = {
        let dir = temp_dir("good");
        let file = write(&dir, "id.yaml", &good);
        run(&["check", layout_path("elbow.yaml").to_str().unwrap(), "--identified", file.to_str().unwrap()])
    };
    assert!(ok && out.starts_with("ok:"), "{err}");
    let cases: Vec<Case<'_>> = vec![
        // name, file text, layout text, extra args, where (needle), message part
        ("unknown_key", good.replace("mass:", "masss:"), None, vec![], "masss", "unknown key `masss`"),
        ("nan", good.replace(&mass, "mass: .nan"), None, vec![], "mass: .nan", "expected a finite number, found NaN"),
        (
            "negative",
            good.replace(&mass, "mass: -0.5"),
            None,
            vec![],
            "mass: -0.5",
            "expected a mass at least 0 [kg], found -0.5",
        ),
        (
            "layout",
            good.replace("layout: elbow", "layout: wrist"),
            None,
            vec![],
            "layout: wrist",
            "identified for layout `wrist`",
        ),
        (
            "side",
            good.clone(),
            None,
            vec!["--side", "left"],
            "side: right",
            "identified on the right arm, but this build is the left arm",
        ),
        ("size", good.replace("size: large", "size: lareg"), None, vec![], "size: lareg", "did you mean `large`?"),
        (
            "fold",
            good.clone(),
            None,
            vec!["--fold", "small"],
            "size: large",
            "identified at size `large`, but size `small` is folded",
        ),
        (
            "unknown_joint",
            good.replace("joint: G, mass", "joint: Gg, mass"),
            None,
            vec![],
            "joint: Gg",
            "unknown joint `Gg`",
        ),
        (
            "fixed",
            good.replace("joint: G, mass", "joint: H, mass"),
            None,
            vec![],
            "joint: H",
            "`H` is a fixed joint: its body is welded to `G`'s",
        ),
        ("missing", no_bodies, None, vec![], "bodies: []", "no entry for the moving body `G`"),
        (
            "duplicate_key",
            good.replace("  only: all", "  only: all\n  only: all"),
            None,
            vec![],
            "  only: all\n  only",
            "duplicate key `only`",
        ),
        (
            "no_friction",
            good.clone(),
            Some(
                std::fs::read_to_string(layout_path("elbow.yaml"))
                    .unwrap()
                    .replace(", friction: { viscous: b_joint, coulomb: fc_joint }", ""),
            ),
            vec![],
            "joint: G, viscous",
            "joint `G` has no friction in the layout",
        ),
        (
            "no_contact",
            good.replace("skin_friction: []", "skin_friction:\n  - { point: M, viscous: 1.0, coulomb: 0.5 }"),
            None,
            vec![],
            "point: M",
            "point `M` has no skin contact",
        ),
        (
            "friction_missing",
            good.replace("joint_friction:\n  - { joint: G, viscous: 0.04, coulomb: 0.1 }", "joint_friction: []"),
            None,
            vec![],
            "joint_friction",
            "no entry for the joint with friction `G`",
        ),
        (
            "patient_friction",
            good.replace("only: all", "only: patient"),
            None,
            vec![],
            "joint: G, viscous",
            "`only: patient` identifies no friction",
        ),
    ];
    for (name, text, layout_text, extra, needle, message) in cases {
        if name == "friction_missing" {
            assert!(text.contains("joint_friction: []"), "{text}");
        }
        let err = error_of(name, layout_text.as_deref(), &text, &extra);
        let (line, column) = match name {
            // The second of the two keys.
            "duplicate_key" => (place(&text, needle).0 + 1, 3),
            _ => place(&text, needle),
        };
        // The place is the key of the value (or the value, for the reader's own errors).
        let prefix = format!("error: id.yaml:{line}:{column}: ");
        assert!(err.starts_with(&prefix), "{name}: want {prefix}…, got\n{err}");
        assert!(err.contains(message), "{name}: want `{message}` in\n{err}");
        assert!(err.contains("hint: "), "{name}: no hint in\n{err}");
    }
}

#[test]
fn a_value_without_its_text_is_placed_as_to_yaml_writes_it() {
    let l = layout("elbow.yaml");
    let id = Identified { layout: "wrist".into(), ..lumped(&l, l.size("large").unwrap(), Only::Robot) };
    let (line, column) = place(&id.to_yaml(), "layout: wrist");
    let e = l.with_identified(&id, "id.yaml").unwrap_err().to_string();
    assert!(e.starts_with(&format!("id.yaml:{line}:{column}: at `identified.layout`: ")), "{e}");
}

#[test]
fn a_patient_file_lists_the_bodies_that_carry_the_patient() {
    let dir = temp_dir("patient");
    let path = layout_path("upper_limb_serial.yaml");
    let l = layout("upper_limb_serial.yaml");
    let full = lumped(&l, l.size("large").unwrap(), Only::Patient);
    // The patient's upper arm, forearm and hand are on E, G and R: the others may go.
    let carried = |b: &modelgen::identified::IdentifiedBody| ["E", "G", "R"].contains(&b.joint.as_str());
    let some = Identified { bodies: full.bodies.iter().filter(|b| carried(b)).cloned().collect(), ..full.clone() };
    let args = |file: &std::path::Path| {
        let q = "0.3,-0.4,0.5,0.9,-0.2,0.1,0.35";
        eval(&["eval", path.to_str().unwrap(), "--q", q, "--identified", file.to_str().unwrap()])
    };
    let (a, b) = (args(&write(&dir, "full.yaml", &full.to_yaml())), args(&write(&dir, "some.yaml", &some.to_yaml())));
    assert_eq!(numbers(&a["torque"]), numbers(&b["torque"]));
    let too_few = Identified { bodies: some.bodies[1..].to_vec(), ..some };
    let file = write(&dir, "too_few.yaml", &too_few.to_yaml());
    let (ok, _, err) = run(&["check", path.to_str().unwrap(), "--identified", file.to_str().unwrap()]);
    assert!(!ok);
    assert!(err.contains("no entry for the moving body `E`"), "{err}");
    assert!(err.contains("a `bodies:` entry of the layout is on it"), "{err}");
}
