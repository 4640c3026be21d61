//! The documentation's examples are real: the commented layout in
//! docs/layout.md validates and means what its comments say, and the serial
//! twin differs from the paper's layout only in name, doc and convention; the
//! emitted docs say what they promise; the CLI's commands take the arguments
//! the README gives them (`errata` without a layout, `doc -o`, `eval --lambda`).

use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

#[test]
fn the_layout_doc_example_validates() {
    let doc = std::fs::read_to_string(root().join("docs/layout.md")).unwrap();
    let start = doc.find("```yaml\n").expect("a yaml block") + 8;
    let end = start + doc[start..].find("```").unwrap();
    let layout = modelgen::Layout::from_yaml(&doc[start..end], "docs/layout.md").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(layout.dof(), 2);
    assert_eq!(layout.sizes.len(), 3);
    let names: Vec<&str> = layout.points.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["O", "A", "B", "C", "T", "cuff"]);
    assert_eq!(layout.coordinates[0].name, "theta1");
    assert_eq!(layout.parameter_values(layout.default_size), vec![0.2883, 0.05]);
}

/// The tree example of docs/layout.md validates and is what its text says:
/// six coordinates in module order, both arms on the neck's body, the left
/// arm the mirror image of the right, `end_jacobian` at the right hand.
#[test]
fn the_layout_doc_tree_example_validates() {
    let doc = std::fs::read_to_string(root().join("docs/layout.md")).unwrap();
    let section = doc.find("## Trees (branching layouts)").expect("the trees section");
    let start = section + doc[section..].find("```yaml\n").expect("a yaml block") + 8;
    let end = start + doc[start..].find("```").unwrap();
    let layout = modelgen::Layout::from_yaml(&doc[start..end], "docs/layout.md").unwrap_or_else(|e| panic!("{e}"));
    let coords: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(coords, ["psi", "lift", "shoulder_r", "elbow_r", "shoulder_l", "elbow_l"]);
    let neck = layout.points[layout.point("neck").unwrap()].body;
    let parent = |c: &str| layout.joints[layout.coordinates.iter().find(|x| x.name == c).unwrap().joint].parent;
    assert_eq!([parent("lift"), parent("shoulder_r"), parent("shoulder_l")], [neck; 3]);
    let values = layout.parameter_values(0);
    let joint = |c: &str| &layout.joints[layout.coordinates.iter().find(|x| x.name == c).unwrap().joint];
    let origin = |c: &str| joint(c).origin.clone().map(|e| e.eval(&values));
    let (right, left) = (origin("shoulder_r"), origin("shoulder_l"));
    assert_eq!(right, [0.0, 0.18, 0.0], "w along y from the neck");
    assert_eq!([right[0], -right[1], right[2]], left, "the left shoulder is the mirror image");
    let axis = |c: &str| match joint(c).kind {
        modelgen::layout::JointKind::Revolute { axis } => axis.into_inner(),
        k => panic!("{k:?}"),
    };
    // A revolute axis a maps to −S a: the shoulder's x (in the mirror plane) to −x.
    assert_eq!(axis("shoulder_l"), -axis("shoulder_r"));
    assert_eq!(layout.points[layout.end_point].name, "hand_r");
}

#[test]
fn the_serial_twin_differs_only_in_name_doc_and_convention() {
    let read = |f: &str| std::fs::read_to_string(root().join("generated/layouts").join(f)).unwrap();
    let strip = |text: String| -> Vec<String> {
        text.lines()
            .filter(|l| {
                !l.starts_with('#')
                    && !l.starts_with("name:")
                    && !l.starts_with("doc:")
                    && !l.starts_with("convention:")
            })
            .map(str::to_string)
            .collect()
    };
    assert_eq!(strip(read("upper_limb.yaml")), strip(read("upper_limb_serial.yaml")));
    let serial = modelgen::Layout::from_file(root().join("generated/layouts/upper_limb_serial.yaml")).unwrap();
    assert_eq!(serial.convention, modelgen::Convention::Serial);
}

/// The shipped documents for the paper's robot are what the CLI generates now.
#[test]
fn the_appendix_and_errata_in_docs_are_current() {
    let run = |args: &[&str]| {
        let out =
            std::process::Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).current_dir(root()).output().unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap()
    };
    for (args, file) in [
        (&["doc"][..], "docs/appendix.md"),
        (&["doc", "--format", "latex"][..], "docs/appendix.tex"),
        (&["errata"][..], "docs/errata.md"),
    ] {
        let shipped = std::fs::read_to_string(root().join(file)).unwrap();
        assert!(run(args) == shipped, "{file} is stale: regenerate it with `modelgen {} -o {file}`", args.join(" "));
    }
}

/// The LaTeX document compiles, where a TeX engine is installed.
#[test]
fn the_latex_appendix_compiles() {
    let Ok(status) = std::process::Command::new("pdflatex").arg("--version").output() else {
        eprintln!("skipped: no pdflatex on this machine (install texlive-latex-base to run this check)");
        return;
    };
    assert!(status.status.success());
    let dir = std::env::temp_dir().join(format!("modelgen-tex-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(root().join("docs/appendix.tex"), dir.join("appendix.tex")).unwrap();
    let out = std::process::Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", "appendix.tex"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "pdflatex failed:\n{}", String::from_utf8_lossy(&out.stdout));
    assert!(std::fs::metadata(dir.join("appendix.pdf")).unwrap().len() > 10_000);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The errata names the known typos (issue #5: at least eqs. 29, 44, 55, 57).
#[test]
fn the_errata_lists_the_known_typos() {
    let layout = modelgen::Layout::default_layout();
    let errata = modelgen::paper::errata(&layout).unwrap();
    let entries = &errata.entries;
    let wrong: Vec<u32> = entries.iter().filter(|e| !e.causes.is_empty()).map(|e| e.eq).collect();
    for eq in [29, 31, 40, 44, 55, 57, 60] {
        assert!(wrong.contains(&eq), "eq. {eq} should be listed");
    }
    let b = entries.iter().find(|e| e.eq == 29 && e.axis == "x").unwrap();
    assert_eq!(b.causes.len(), 1);
    assert!(b.causes[0].starts_with("wrong index: cos(theta2) printed for cos(theta1)"), "{:?}", b.causes);
    let r = entries.iter().find(|e| e.eq == 60 && e.axis == "z").unwrap();
    assert_eq!(r.causes, vec!["missing term l13".to_string()]);
    // Every row that is not a typo is reproduced exactly by the absolute-convention layout.
    assert!(entries.iter().filter(|e| e.causes.is_empty()).count() >= 80);
}

/// Every printed form of a line is compared, and a form printed cut off is an
/// erratum of its own (issue #16): eq. 64's first `v_xS` stops at `l10 θ̇5 cos`.
#[test]
fn the_errata_compares_every_printed_form_a_cut_off_one_included() {
    let layout = modelgen::Layout::default_layout();
    let errata = modelgen::paper::errata(&layout).unwrap();
    let row = |eq: u32, axis: &str, form: u8| {
        errata.entries.iter().find(|e| e.eq == eq && e.axis == axis && e.form == Some(form)).unwrap()
    };
    let cut = row(64, "x", 1);
    assert_eq!(cut.truncated.as_deref(), Some("+ l10 thd5 cos"));
    assert_eq!(
        cut.causes,
        [
            "truncated: the printed line stops at `+ l10 thd5 cos`",
            "not printed after the cut: l10*theta5_dot*cos(theta5)",
            "not printed after the cut: -l12*theta6_dot*sin(theta6)",
        ]
    );
    assert!(row(64, "x", 2).causes.is_empty(), "the second form of v_xS is right");
    // eq. 15's v_yT has the same wrong length in both forms.
    for form in [1, 2] {
        assert_eq!(row(15, "y", form).causes.len(), 1);
        assert!(row(15, "y", form).causes[0].starts_with("wrong length: l4 printed for l2"));
    }
    let pairs: Vec<(u32, &str, usize)> =
        errata.forms.iter().map(|f| (f.eq, f.axis.as_str(), f.differences.len())).collect();
    assert_eq!(pairs.len(), 7, "{pairs:?}");
    for f in &errata.forms {
        if f.eq == 64 {
            assert_eq!(f.differences.len(), 2);
            assert!(f.differences.iter().all(|d| d.starts_with("cut off from the first form:")));
        } else {
            assert!(f.differences.is_empty(), "eq. {} {}: {:?}", f.eq, f.axis, f.differences);
        }
    }
}

fn modelgen(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).current_dir(root()).output().unwrap()
}

/// The emitted module says what the robot is, then its convention and side,
/// once each.
#[test]
fn the_module_doc_says_its_convention_once() {
    let layout = modelgen::Layout::from_file(root().join("generated/layouts/upper_limb.yaml")).unwrap();
    let code = modelgen::emit::emit_file(&modelgen::Model::new(&layout), &Default::default());
    let line = code.lines().find(|l| l.contains("Model `upper_limb`")).expect("the NAME doc");
    assert_eq!(line.trim(), "/// Model `upper_limb`: The paper's 7-DOF modular upper-limb robot (eqs. 11-65); absolute convention, right arm.");
    assert!(!code.contains("[m]") && !code.contains("[kg]"), "units rustdoc would read as links");
    for argument in ["`forces[j]` is Γ_j", "`lambda` is λ_u"] {
        assert!(code.contains(argument), "the docs explain {argument}");
    }
}

/// `errata` takes no layout (the printed appendix is the paper robot's);
/// `doc` takes `-o` like the other commands and keeps `--out`.
#[test]
fn errata_takes_no_layout_and_doc_takes_dash_o() {
    let out = modelgen(&["errata", "generated/layouts/elbow.yaml"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("unexpected argument"));
    let dir = std::env::temp_dir().join(format!("modelgen-doc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for flag in ["-o", "--output", "--out"] {
        let file = dir.join(format!("elbow{flag}.md"));
        let out = modelgen(&["doc", "generated/layouts/elbow.yaml", flag, file.to_str().unwrap()]);
        assert!(out.status.success(), "{flag}: {}", String::from_utf8_lossy(&out.stderr));
        assert!(std::fs::read_to_string(&file).unwrap().contains("theta4"), "{flag}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `eval --lambda` is λ_u of eq. (18): it lowers the total torque by itself,
/// and forward dynamics agrees (τ computed with λ_u, fed back with λ_u, gives q̈).
#[test]
fn eval_takes_the_disturbance_lambda() {
    let eval = |extra: &[&str]| -> serde_json::Value {
        let q = ["--q", "0.1,0.2,0.3,0.9,-0.2,0.3,0.1", "--qd", "0.3,-0.1,0.2,0.5,0.1,-0.4,0.2"];
        let out = modelgen(&[&["eval", "--qdd", "1,2,-1,0.5,0.3,-0.2,0.7"][..], &q, extra].concat());
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let lambda = [0.5, -1.0, 0.25, 2.0, -0.75, 0.1, 0.3];
    let text = lambda.map(|v| v.to_string()).join(",");
    let (plain, disturbed) = (eval(&[]), eval(&["--lambda", &text]));
    let total = |v: &serde_json::Value| -> Vec<f64> {
        v["torque"]["total"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
    };
    for ((a, b), l) in total(&plain).iter().zip(total(&disturbed)).zip(lambda) {
        assert!((a - l - b).abs() < 1e-12 * (1.0 + a.abs()), "τ(λ) = τ(0) − λ: {a} − {l} vs {b}");
    }
    let tau = total(&disturbed).iter().map(|v| v.to_string()).collect::<Vec<_>>().join(",");
    let back = eval(&["--lambda", &text, "--tau", &tau]);
    for (k, (x, want)) in
        back["forward_dynamics"].as_array().unwrap().iter().zip([1.0, 2.0, -1.0, 0.5, 0.3, -0.2, 0.7]).enumerate()
    {
        assert!((x.as_f64().unwrap() - want).abs() < 1e-9, "q̈[{k}] = {x}, want {want}");
    }
    let bad = modelgen(&["eval", "--q", "0,0,0,0,0,0,0", "--lambda", "1,2"]);
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert!(!bad.status.success() && stderr.contains("--lambda") && stderr.contains("expected 7"), "{stderr}");
}
