//! Identified parameter files (`modelgen::identified`): the YAML round trip,
//! applying a file (`--identified`, `Request::identified`, `Builder`), and
//! every error at its line and column.
//!
//! The lumped group values are computed here independently of the library
//! (parallel-axis theorem over the layout's inertias), so that a file of the
//! layout's own values changes no torque.

use modelgen::identified::{Identified, IdentifiedBody, IdentifiedFriction, IdentifiedSkin, Only};
use modelgen::layout::{InertiaSource, JointKind};
use modelgen::{Layout, Side};
use nalgebra::{Matrix3, Vector3};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn layout_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../generated/layouts").join(name)
}

fn layout(name: &str) -> Layout {
    Layout::from_file(layout_path(name)).unwrap()
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("modelgen-identified-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// Runs the binary; (success, stdout, stderr).
fn run(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).output().unwrap();
    (out.status.success(), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

/// `what` of the layout at `size` that `only` covers, lumped per moving body
/// by hand: m = Σ m_i, c = Σ m_i c_i / m, I = Σ I_i + m_i (|d|² E − d dᵀ).
fn lumped(layout: &Layout, size: usize, only: Only) -> Identified {
    let p = layout.parameter_values(size);
    let ev = |e: &modelgen::layout::ParamExpr| e.eval(&p);
    // Group root and origin (in the root's frame) of each body.
    let mut root = vec![0usize; layout.bodies()];
    let mut origin = vec![Vector3::zeros(); layout.bodies()];
    for (j, joint) in layout.joints.iter().enumerate() {
        if joint.kind == JointKind::Fixed {
            root[j + 1] = root[joint.parent];
            origin[j + 1] =
                origin[joint.parent] + Vector3::new(ev(&joint.origin[0]), ev(&joint.origin[1]), ev(&joint.origin[2]));
        } else {
            root[j + 1] = j + 1;
        }
    }
    let takes = |s: InertiaSource| match only {
        Only::All => true,
        Only::Robot => s == InertiaSource::Module,
        Only::Patient => s == InertiaSource::Body,
    };
    let mut bodies = Vec::new();
    for b in (1..layout.bodies()).filter(|&b| root[b] == b) {
        let parts: Vec<_> = layout.inertias.iter().filter(|i| root[i.body] == b && takes(i.source)).collect();
        let mut m = 0.0;
        let mut first = Vector3::zeros();
        for i in &parts {
            let c = origin[i.body] + Vector3::new(ev(&i.com[0]), ev(&i.com[1]), ev(&i.com[2]));
            m += ev(&i.mass);
            first += ev(&i.mass) * c;
        }
        let c = if m > 0.0 { first / m } else { Vector3::zeros() };
        let mut t = Matrix3::zeros();
        for i in &parts {
            let d = origin[i.body] + Vector3::new(ev(&i.com[0]), ev(&i.com[1]), ev(&i.com[2])) - c;
            let v: Vec<f64> = i.inertia.iter().map(ev).collect();
            let own = Matrix3::new(v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2]);
            t += own + ev(&i.mass) * (Matrix3::identity() * d.norm_squared() - d * d.transpose());
        }
        bodies.push(IdentifiedBody {
            joint: layout.joints[b - 1].name.clone(),
            mass: m,
            com: [c.x, c.y, c.z],
            inertia: [t[(0, 0)], t[(1, 1)], t[(2, 2)], t[(0, 1)], t[(0, 2)], t[(1, 2)]],
        });
    }
    let friction = only != Only::Patient;
    Identified {
        layout: layout.name.clone(),
        side: layout.side,
        size: layout.sizes[size].name.clone(),
        only,
        bodies,
        joint_friction: if friction {
            let f = layout.joints.iter().filter_map(|j| j.friction.as_ref().map(|f| (j, f)));
            f.map(|(j, f)| IdentifiedFriction {
                joint: j.name.clone(),
                viscous: ev(&f.viscous),
                coulomb: ev(&f.coulomb),
            })
            .collect()
        } else {
            Vec::new()
        },
        skin_friction: if friction {
            let s = layout.contacts.iter();
            s.map(|c| IdentifiedSkin {
                point: layout.points[c.point].name.clone(),
                viscous: ev(&c.viscous),
                coulomb: ev(&c.coulomb),
            })
            .collect()
        } else {
            Vec::new()
        },
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1e-9)
}

#[test]
fn round_trip_is_bit_exact() {
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        f64::from_bits(x)
    };
    let mut awkward =
        vec![0.1, -0.0, 0.0, 1e-7, 5e-324, f64::MAX, f64::MIN_POSITIVE, 1.0 / 3.0, std::f64::consts::PI, 1e17];
    while awkward.len() < 200 {
        let v = next();
        if v.is_finite() {
            awkward.push(v);
        }
    }
    let mut k = 0;
    let mut take = || {
        k += 1;
        awkward[k % awkward.len()]
    };
    let bodies = (0..15)
        .map(|i| IdentifiedBody {
            joint: if i == 0 { "null".into() } else { format!("J{i}") },
            mass: take().abs(),
            com: [take(), take(), take()],
            inertia: [take(), take(), take(), take(), take(), take()],
        })
        .collect();
    let id = Identified {
        layout: "arm".into(),
        side: Side::Left,
        size: "true".into(),
        only: Only::Robot,
        bodies,
        joint_friction: vec![IdentifiedFriction { joint: "A".into(), viscous: take(), coulomb: take() }],
        skin_friction: vec![IdentifiedSkin { point: "cuff".into(), viscous: take(), coulomb: take() }],
    };
    let text = id.to_yaml();
    assert!(text.starts_with("# @generated by modelgen identify\n"), "{text}");
    let back = Identified::from_yaml(&text, "id.yaml").unwrap_or_else(|e| panic!("{e}\n{text}"));
    let bits = |id: &Identified| -> Vec<u64> {
        let mut v = Vec::new();
        for b in &id.bodies {
            v.push(b.mass.to_bits());
            v.extend(b.com.iter().chain(&b.inertia).map(|x| x.to_bits()));
        }
        for f in &id.joint_friction {
            v.extend([f.viscous.to_bits(), f.coulomb.to_bits()]);
        }
        for s in &id.skin_friction {
            v.extend([s.viscous.to_bits(), s.coulomb.to_bits()]);
        }
        v
    };
    assert_eq!(back, id);
    assert_eq!(bits(&back), bits(&id));
    assert_eq!(back.to_yaml(), text, "deterministic");
    // An empty list and every mode.
    for only in [Only::All, Only::Patient, Only::Robot] {
        let id = Identified { only, joint_friction: Vec::new(), skin_friction: Vec::new(), ..id.clone() };
        assert_eq!(Identified::from_yaml(&id.to_yaml(), "x").unwrap(), id);
    }
}

#[test]
fn the_library_lumps_as_the_parallel_axis_theorem_says() {
    for name in ["upper_limb_serial.yaml", "upper_limb.yaml", "elbow.yaml"] {
        let l = layout(name);
        for only in [Only::All, Only::Robot, Only::Patient] {
            for size in 0..l.sizes.len() {
                let (a, b) = (Identified::from_layout(&l, size, only), lumped(&l, size, only));
                assert_eq!(
                    (a.bodies.len(), &a.joint_friction, &a.skin_friction),
                    (b.bodies.len(), &b.joint_friction, &b.skin_friction)
                );
                for (x, y) in a.bodies.iter().zip(&b.bodies) {
                    assert_eq!(x.joint, y.joint);
                    let xs = std::iter::once(x.mass).chain(x.com).chain(x.inertia);
                    let ys = std::iter::once(y.mass).chain(y.com).chain(y.inertia);
                    for (u, v) in xs.zip(ys) {
                        assert!((u - v).abs() <= 1e-14 * (1.0 + u.abs()), "{name} {only:?} {}: {u} vs {v}", x.joint);
                    }
                }
            }
        }
    }
}

fn eval(args: &[&str]) -> Value {
    let (ok, out, err) = run(args);
    assert!(ok, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Number(n) => vec![n.as_f64().unwrap()],
        Value::Array(a) => a.iter().flat_map(numbers).collect(),
        _ => Vec::new(),
    }
}

#[test]
fn own_values_give_the_same_torques_in_every_mode() {
    let dir = temp_dir("own");
    for (name, q) in [
        ("upper_limb_serial.yaml", "0.3,-0.4,0.5,0.9,-0.2,0.1,0.35"),
        ("upper_limb.yaml", "0.3,-0.4,0.5,0.9,-0.2,0.1,0.35"),
    ] {
        let path = layout_path(name);
        let l = layout(name);
        let size = l.size("large").unwrap();
        let common =
            ["--size", "large", "--q", q, "--qd", "0.5,-0.3,0.2,0.1,-0.6,0.4,0.2", "--qdd", "1,-2,0.5,0.3,-1,2,0.7"];
        let mut args: Vec<&str> = vec!["eval", path.to_str().unwrap()];
        args.extend(common);
        let want = eval(&args);
        for only in [Only::All, Only::Robot, Only::Patient] {
            let file = write(&dir, &format!("{name}-{only:?}.yaml"), &lumped(&l, size, only).to_yaml());
            let mut with = args.clone();
            with.extend(["--identified", file.to_str().unwrap()]);
            let got = eval(&with);
            for key in ["mass_matrix", "gravity", "coriolis", "friction", "torque"] {
                let (a, b) = (numbers(&want[key]), numbers(&got[key]));
                assert_eq!(a.len(), b.len(), "{key}");
                let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for (x, y) in a.iter().zip(&b) {
                    assert!((x - y).abs() <= 1e-12 * scale, "{name} {only:?} {key}: {x} vs {y}");
                }
            }
            // Folding the identified size works too, and changes no torque.
            let mut folded = with.clone();
            folded.extend(["--fold", "large"]);
            let got = eval(&folded);
            for (x, y) in numbers(&want["torque"]["total"]).iter().zip(numbers(&got["torque"]["total"])) {
                assert!(close(*x, y, 1e-12), "{name} {only:?} folded: {x} vs {y}");
            }
        }
    }
}

#[test]
fn a_heavier_forearm_raises_the_gravity_torque_as_m_g_x_cos_q() {
    // The elbow: joint G about -y, gravity -9.81 z, so a point mass m at x
    // along the link has potential m g x sin q and gravity torque m g x cos q.
    let dir = temp_dir("elbow");
    let l = layout("elbow.yaml");
    let size = l.size("large").unwrap();
    let mut id = lumped(&l, size, Only::All);
    id.bodies[0] = IdentifiedBody { joint: "G".into(), mass: 2.5, com: [0.2, 0.0, 0.0], inertia: [0.0; 6] };
    let file = write(&dir, "id.yaml", &id.to_yaml());
    let path = layout_path("elbow.yaml");
    for q in [0.0f64, 0.3, -1.1] {
        let qs = format!("{q}");
        let out = eval(&[
            "eval",
            path.to_str().unwrap(),
            "--size",
            "large",
            "--q",
            &qs,
            "--identified",
            file.to_str().unwrap(),
        ]);
        let g = out["gravity"][0].as_f64().unwrap();
        assert!(close(g, 2.5 * 9.81 * 0.2 * q.cos(), 1e-12), "q = {q}: {g}");
    }
    // The identified size is the default size.
    let out = eval(&["eval", path.to_str().unwrap(), "--q", "0.3", "--identified", file.to_str().unwrap()]);
    assert_eq!(out["size"], "large");
    assert!(close(out["gravity"][0].as_f64().unwrap(), 2.5 * 9.81 * 0.2 * 0.3f64.cos(), 1e-12));
    // And the layout's own values give its own torque.
    let own = eval(&["eval", path.to_str().unwrap(), "--size", "large", "--q", "0"]);
    let m = &lumped(&l, size, Only::All).bodies[0];
    assert!(close(own["gravity"][0].as_f64().unwrap(), m.mass * 9.81 * m.com[0], 1e-12));
}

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
fn builder_request_and_cli_emit_the_same_identified_code() {
    let dir = temp_dir("emit");
    let l = layout("elbow.yaml");
    let mut id = lumped(&l, l.size("large").unwrap(), Only::All);
    id.bodies[0].mass = 1.2345678;
    id.joint_friction[0].viscous = 0.0421;
    let file = write(&dir, "id.yaml", &id.to_yaml());
    let path = layout_path("elbow.yaml");
    let shown = path.display().to_string();
    let request = modelgen::Request::file(&path, &shown).identified(Some(file.clone()));
    let code = request.code().unwrap();
    let own = modelgen::Request::file(&path, &shown).code().unwrap();
    assert_ne!(code, own);
    assert!(code.contains("m[(0, 0)] = 1.2345678;"), "the identified mass is a constant of `standard_parameters`");
    assert!(code.contains("0.0421 * qd[0]"), "the identified viscous coefficient is a constant");
    assert!(
        code.contains(&format!("with the parameters identified in `{}`", file.display())),
        "the module doc says so"
    );
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let written =
        modelgen::Builder::new().layout(&path).identified(&file).out_dir(&out).quiet(true).generate().unwrap();
    assert_eq!(std::fs::read_to_string(&written[0]).unwrap(), code);
    let (ok, cli, err) = run(&["emit", path.to_str().unwrap(), "--identified", file.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert_eq!(cli, code);
    // The library's own reading of the file matches the layout it applies.
    let applied = l.with_identified(&Identified::from_file(&file).unwrap(), "id.yaml").unwrap();
    assert_eq!(applied.inertias.len(), 1);
    assert_eq!(applied.inertias[0].source, InertiaSource::Identified);
}

#[test]
fn a_left_arm_takes_a_file_identified_on_the_left_arm() {
    let dir = temp_dir("left");
    let l = layout("upper_limb_serial.yaml").with_side(Side::Left);
    let size = l.size("large").unwrap();
    let file = write(&dir, "id.yaml", &lumped(&l, size, Only::All).to_yaml());
    let path = layout_path("upper_limb_serial.yaml");
    let args = ["--size", "large", "--side", "left", "--q", "0.3,-0.4,0.5,0.9,-0.2,0.1,0.35"];
    let mut plain = vec!["eval", path.to_str().unwrap()];
    plain.extend(args);
    let want = eval(&plain);
    plain.extend(["--identified", file.to_str().unwrap()]);
    let got = eval(&plain);
    let (a, b) = (numbers(&want["gravity"]), numbers(&got["gravity"]));
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(scale > 0.1);
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() <= 1e-12 * scale, "{x} vs {y}");
    }
}
