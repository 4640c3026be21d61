//! URDF import: what is refused, each with the file, line and column and a
//! message naming the cause (one case per `ImportError` cause), what ROS and
//! Pinocchio accept is accepted (massless links, zero mass and inertia,
//! fixed leaves as points), and `modelgen import` writes a layout that
//! `check` accepts and that emits the same code as the `.urdf` itself.

use modelgen::{Error, Layout, Limits};

/// A robot around `body`: a base link and whatever the case adds.
fn robot(body: &str) -> String {
    format!("<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"base\"/>\n{body}</robot>\n")
}

const ARM: &str = r#"  <link name="a"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="a"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
  </joint>
"#;

// Errors are cold and carry their whole diagnostic.
#[allow(clippy::result_large_err)]
fn import(text: &str) -> Result<Layout, Error> {
    Layout::from_urdf_with(text, "case.urdf", &Limits::default())
}

/// `(case, URDF text, "line:column", words the message must contain)`.
fn cases() -> Vec<(&'static str, String, &'static str, Vec<&'static str>)> {
    let arm_with = |extra: &str| robot(&format!("{ARM}{extra}"));
    vec![
        ("malformed XML", robot("  <link name=\"a\">\n"), "5:1", vec!["malformed XML"]),
        ("DTD", format!("<!DOCTYPE robot [<!ENTITY a \"b\">]>\n{}", robot(ARM)), "1:1", vec!["malformed XML"]),
        ("not a robot", "<model name=\"x\"/>".into(), "1:1", vec!["`<model>`", "not `<robot>`"]),
        (
            "mimic",
            arm_with(
                "  <link name=\"b\"/>\n  <joint name=\"j2\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n    <mimic joint=\"j1\"/></joint>\n",
            ),
            "10:5",
            vec!["mimic", "`j2`", "`j1`"],
        ),
        (
            "floating",
            robot("  <link name=\"a\"/>\n  <joint name=\"free\" type=\"floating\"><parent link=\"base\"/><child link=\"a\"/></joint>\n"),
            "5:22",
            vec!["`floating`", "not supported"],
        ),
        (
            "planar",
            robot("  <link name=\"a\"/>\n  <joint name=\"p\" type=\"planar\"><parent link=\"base\"/><child link=\"a\"/></joint>\n"),
            "5:19",
            vec!["`planar`"],
        ),
        (
            "unknown type",
            robot("  <link name=\"a\"/>\n  <joint name=\"s\" type=\"ball\"><parent link=\"base\"/><child link=\"a\"/></joint>\n"),
            "5:19",
            vec!["unknown type `ball`"],
        ),
        ("duplicate link", arm_with("  <link name=\"a\"/>\n"), "8:3", vec!["duplicate link name `a`", "line 4"]),
        (
            "duplicate joint",
            arm_with("  <link name=\"b\"/>\n  <joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"),
            "9:3",
            vec!["duplicate joint name `j1`"],
        ),
        (
            "unknown link",
            robot("  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"nowhere\"/></joint>\n"),
            "4:56",
            vec!["child link `nowhere`"],
        ),
        (
            "two parents",
            arm_with("  <joint name=\"j2\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/></joint>\n"),
            "8:57",
            vec!["cycle", "`a` is the child of joint `j1` (line 5) and of joint `j2`"],
        ),
        (
            "loop without root",
            "<robot name=\"r\">\n<link name=\"a\"/><link name=\"b\"/>\n<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n<joint name=\"ba\" type=\"revolute\"><parent link=\"b\"/><child link=\"a\"/></joint>\n</robot>".into(),
            "3:1",
            vec!["cycle", "none can be the root"],
        ),
        (
            "self loop",
            robot("  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"base\"/></joint>\n"),
            "4:56",
            vec!["cycle", "to itself"],
        ),
        ("two roots", arm_with("  <link name=\"lost\"/>\n"), "8:3", vec!["second root", "`lost`"]),
        (
            "negative mass",
            robot("  <link name=\"a\"><inertial><mass value=\"-1\"/></inertial></link>\n"),
            "4:34",
            vec!["negative mass -1"],
        ),
        (
            "not positive semi-definite",
            robot("  <link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"2\"/></inertial></link>\n"),
            "4:45",
            vec!["not positive semi-definite"],
        ),
        (
            "triangle inequality",
            robot("  <link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"3\"/></inertial></link>\n"),
            "4:45",
            vec!["triangle inequality"],
        ),
        (
            "zero axis",
            robot("  <link name=\"a\"/>\n  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/><axis xyz=\"0 0 0\"/></joint>\n"),
            "5:79",
            vec!["zero axis"],
        ),
        (
            "bad number",
            robot("  <link name=\"a\"/>\n  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/><origin xyz=\"0 nan 1\"/></joint>\n"),
            "5:81",
            vec!["3 finite numbers", "`0 nan 1`"],
        ),
        ("no moving joint", robot("  <link name=\"a\"/>\n  <joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"a\"/></joint>\n"), "2:1", vec!["no moving joint"]),
        (
            "missing child",
            robot("  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/></joint>\n"),
            "4:3",
            vec!["missing element `<child>`"],
        ),
        (
            "zero mass with inertia",
            robot("  <link name=\"a\"><inertial><mass value=\"0\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\"/></inertial></link>\n  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/></joint>\n"),
            "4:3",
            vec!["zero mass but a non-zero inertia"],
        ),
    ]
}

#[test]
fn every_refused_urdf_names_file_line_column_and_cause() {
    for (case, text, at, words) in cases() {
        let e = match import(&text) {
            Ok(_) => panic!("{case}: accepted"),
            Err(e) => e,
        };
        assert!(matches!(e, Error::Urdf(_)), "{case}: not an import error: {e:?}");
        let message = e.to_string();
        assert!(message.starts_with(&format!("case.urdf:{at}")), "{case}: expected case.urdf:{at}, got:\n{message}");
        for w in words {
            assert!(message.contains(w), "{case}: `{w}` missing from:\n{message}");
        }
        assert!(message.contains("hint:"), "{case}: no hint:\n{message}");
        // The message shows the place, never the file.
        assert!(
            !message.contains("<?xml") && !message.contains("<link name=\"base\"") && message.len() < 700,
            "{case}: {message}"
        );
    }
}

#[test]
fn the_vendored_panda_with_its_mimic_finger_is_refused_naming_mimic() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/urdf/panda.urdf");
    let e = Layout::from_file(path).unwrap_err().to_string();
    assert!(e.contains("panda.urdf:199:9") && e.contains("mimic") && e.contains("panda_finger_joint2"), "{e}");
}

#[test]
fn ros_semantics_massless_links_zero_inertia_and_fixed_leaves_as_points() {
    // A massless link (no <inertial>), zero mass and zero inertia (a tool
    // frame), a point mass, a massless fixed leaf on the arm and one on the
    // ground, and an awkward robot name and link names.
    let text = robot(&format!(
        "{ARM}  <link name=\"tool-0\"><inertial><mass value=\"0\"/><inertia ixx=\"0\" iyy=\"0\" izz=\"0\"/></inertial></link>
  <joint name=\"tool\" type=\"fixed\"><parent link=\"a\"/><child link=\"tool-0\"/><origin xyz=\"0.2 0 0\" rpy=\"0 0 1.5707963267948966\"/></joint>
  <link name=\"camera\"/>
  <joint name=\"cam\" type=\"fixed\"><parent link=\"base\"/><child link=\"camera\"/><origin xyz=\"1 0 0\"/></joint>
  <link name=\"type\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"0.5\"/></inertial></link>
  <joint name=\"slide\" type=\"prismatic\"><parent link=\"a\"/><child link=\"type\"/><origin xyz=\"0 0 0\" rpy=\"1.5707963267948966 0 0\"/><axis xyz=\"0 0 1\"/></joint>
"
    ))
    .replace("name=\"r\"", "name=\"My Robot\"");
    // `tool-0` and `type` both hang off `a`, but only `slide` moves: no branching.
    let layout = import(&text).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(layout.name, "my_robot");
    assert_eq!(layout.dof(), 2);
    let names: Vec<&str> = layout.points.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["base", "a", "type_", "tool_0", "camera"]);
    let coords: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(coords, ["j1", "slide"]);
    // The slide's axis: joint z turned by roll π/2 → −y in ground axes.
    match layout.joints[1].kind {
        modelgen::layout::JointKind::Prismatic { axis } => {
            assert!((axis.into_inner() - nalgebra::Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-15)
        }
        k => panic!("{k:?}"),
    }
    // Two mass items: link `a` and the point mass on the slide; the tool frame is massless.
    assert_eq!(layout.inertias.len(), 2);
    let tool = &layout.points[layout.point("tool_0").unwrap()];
    assert_eq!(tool.body, 1);
}

/// Two moving children of one link (and a second chain from the root) import
/// as a tree: the second branch of each is a module with `parent:` and
/// `base:`, the parent array is the URDF's, and the imported layout text
/// validates on its own.
#[test]
fn branching_robots_import_as_trees() {
    let text = robot(&format!(
        "{ARM}  <link name=\"b\"><inertial><mass value=\"0.5\"/><inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\"/></inertial></link>
  <link name=\"c\"><inertial><mass value=\"0.4\"/><inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\"/></inertial></link>
  <link name=\"d\"><inertial><mass value=\"0.3\"/><inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\"/></inertial></link>
  <joint name=\"jb\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><origin xyz=\"0 0.1 0.2\"/><axis xyz=\"1 0 0\"/></joint>
  <joint name=\"jc\" type=\"prismatic\"><parent link=\"a\"/><child link=\"c\"/><origin xyz=\"0 -0.1 0.2\"/><axis xyz=\"0 0 1\"/></joint>
  <joint name=\"jd\" type=\"revolute\"><parent link=\"base\"/><child link=\"d\"/><origin xyz=\"0.5 0 0\"/><axis xyz=\"0 1 0\"/></joint>
"
    ));
    let layout = import(&text).unwrap_or_else(|e| panic!("{e}"));
    let coords: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(coords, ["j1", "jb", "jc", "jd"]);
    let parents: Vec<usize> = layout.joints.iter().map(|j| j.parent).collect();
    assert_eq!(parents, [0, 1, 1, 0], "jb and jc on link a's body, jd on the ground");
    let yaml = modelgen::urdf_import::to_layout_yaml(&text, "case.urdf", &Limits::default()).unwrap();
    assert!(yaml.contains("    parent: \"a\"\n") && yaml.contains("    parent: \"base\"\n"), "{yaml}");
    let again = Layout::from_yaml(&yaml, "imported.yaml").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(again.joints, layout.joints);
}

#[test]
fn names_that_clash_after_sanitizing_get_suffixes_in_document_order() {
    let text = robot(
        "  <link name=\"a.b\"/><link name=\"a-b\"/>
  <joint name=\"j-1\" type=\"revolute\"><parent link=\"base\"/><child link=\"a.b\"/></joint>
  <joint name=\"j.1\" type=\"revolute\"><parent link=\"a.b\"/><child link=\"a-b\"/><origin xyz=\"0 0 1\"/></joint>
",
    );
    let layout = import(&text).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = layout.points.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["base", "a_b", "a_b_2"]);
    let coords: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(coords, ["j_1", "j_1_2"]);
    let params: Vec<&str> = layout.parameters.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(params, ["j_1_2_z"], "parameters are named after the coordinate");
    // Deterministic: the same text gives the same layout.
    assert_eq!(import(&text).unwrap(), layout);
}

#[test]
fn modelgen_import_writes_a_layout_that_emits_the_same_code_as_the_urdf() {
    let bin = env!("CARGO_BIN_EXE_modelgen");
    let dir = std::env::temp_dir().join(format!("modelgen-import-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = dir.join("arm.urdf");
    std::fs::write(&urdf, robot(ARM)).unwrap();
    let yaml = dir.join("arm.yaml");
    let run = |args: &[&std::ffi::OsStr]| {
        let out = std::process::Command::new(bin).args(args).output().unwrap();
        assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap()
    };
    run(&["import".as_ref(), urdf.as_os_str(), "-o".as_ref(), yaml.as_os_str()]);
    assert!(run(&["check".as_ref(), yaml.as_os_str()]).starts_with("ok:"));
    assert!(run(&["check".as_ref(), urdf.as_os_str()]).starts_with("ok:"));
    let body = |code: String| code.lines().filter(|l| !l.starts_with("//")).collect::<Vec<_>>().join("\n");
    let from_yaml = body(run(&["emit".as_ref(), yaml.as_os_str()]));
    let from_urdf = body(run(&["emit".as_ref(), urdf.as_os_str()]));
    assert!(from_yaml.contains("pub fn mass_matrix("));
    assert_eq!(from_yaml, from_urdf);
    // A refused file: exit 1 with the place, nothing written.
    let bad = dir.join("bad.urdf");
    std::fs::write(&bad, robot("  <link name=\"a\">\n")).unwrap();
    let out_file = dir.join("bad.yaml");
    let out = std::process::Command::new(bin)
        .args(["import".as_ref(), bad.as_os_str(), "-o".as_ref(), out_file.as_os_str()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.urdf:5:1"));
    assert!(!out_file.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// docs/urdf.md's complete example is what the importer prints for its URDF.
#[test]
fn the_documented_example_is_current() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/urdf.md")).unwrap();
    let block = |fence: &str| {
        let start = doc.find(fence).unwrap_or_else(|| panic!("no {fence} block")) + fence.len() + 1;
        doc[start..start + doc[start..].find("```").unwrap()].to_string()
    };
    let (xml, yaml) = (block("```xml"), block("```yaml"));
    let imported = modelgen::urdf_import::to_layout_yaml(&xml, "two_link.urdf", &Limits::default()).unwrap();
    assert_eq!(imported, yaml, "update docs/urdf.md with `modelgen import` of its example");
    Layout::from_yaml(&yaml, "two_link.yaml").unwrap();
}
