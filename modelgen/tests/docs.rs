//! The documentation's examples are real: the commented layout in
//! docs/layout.md validates and means what its comments say, and the serial
//! twin differs from the paper's layout only in name, doc and convention.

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
        assert!(
            run(args) == shipped,
            "{file} is stale: regenerate it with `modelgen {} {}`",
            args.join(" "),
            if file.ends_with(".md") && args[0] == "errata" { "-o docs/errata.md" } else { "--out <file>" }
        );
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
    let entries = modelgen::paper::errata(&layout).unwrap();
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
