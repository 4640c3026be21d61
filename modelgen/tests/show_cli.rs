//! `modelgen show` prints formulas simplified for reading (issue #16):
//! the README's SCARA lines are current, LaTeX has `\cos(\theta_2 + \theta_4)`
//! and `\tfrac`, `--raw` keeps the model's own form, and the errors of
//! `--point`, `--quantity` and `--lumped` list the valid values.

use std::path::PathBuf;
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn modelgen(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).current_dir(root()).output().unwrap()
}

fn run(args: &[&str]) -> String {
    let out = modelgen(args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

fn fails(args: &[&str]) -> String {
    let out = modelgen(args);
    assert!(!out.status.success(), "{args:?} should fail");
    String::from_utf8(out.stderr).unwrap()
}

const SCARA: &str = "generated/layouts/scara.yaml";

#[test]
fn the_readme_shows_the_current_scara_mass_matrix() {
    let text = run(&["show", SCARA, "--quantity", "mass-matrix"]);
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    for name in ["M_1_1", "M_3_3"] {
        let line = text.lines().find(|l| l.starts_with(&format!("{name} = "))).unwrap();
        assert!(readme.lines().any(|l| l == line), "README.md should show `{line}`");
    }
}

#[test]
fn latex_writes_angle_sums_fractions_and_subscripts() {
    let tex = run(&["show", SCARA, "--quantity", "mass-matrix", "--format", "latex"]);
    assert!(tex.contains("\\cos(\\theta_2 + \\theta_4)"), "{tex}");
    assert!(tex.contains("\\tfrac{1}{3} m_1"), "{tex}");
    assert!(tex.contains("d_1^{2}"), "{tex}");
    let rates = run(&["show", SCARA, "--quantity", "coriolis", "--format", "latex"]);
    assert!(rates.contains("\\dot{\\theta}_1"), "{rates}");
}

#[test]
fn raw_prints_the_model_form_and_the_default_is_simplified() {
    let raw = run(&["show", SCARA, "--quantity", "mass-matrix", "--raw"]);
    assert!(raw.contains("0.00009999999999999999*m4"), "{raw}");
    let shown = run(&["show", SCARA, "--quantity", "mass-matrix"]);
    assert!(!shown.contains("0.00009999999999999999") && shown.contains("0.0001*m4"), "{shown}");
    let g = run(&["show", "generated/layouts/shoulder_elbow.yaml", "--quantity", "gravity"]);
    assert!(g.contains("\ng_theta1 = 0\n"), "{g}");
}

#[test]
fn lumped_writes_base_parameters() {
    let text = run(&["show", SCARA, "--lumped"]);
    assert!(text.contains("\nM_3_3 = J3.mR\n") && text.contains("\nM_4_4 = J4.Izz\n"), "{text}");
    assert!(text.contains("\ng_P = 9.81*J3.mR\n"), "{text}");
}

#[test]
fn errors_list_the_valid_values() {
    let e = fails(&["show", SCARA, "--point", "X"]);
    assert!(e.contains("unknown point `X`; the layout's points are: O, J1, J2, J3, J4, E"), "{e}");
    let e = fails(&["show", SCARA, "--quantity", "mass"]);
    assert!(e.contains("possible values: position, velocity, acceleration, jacobian, mass-matrix"), "{e}");
    let e = fails(&["show", SCARA, "--lumped", "--quantity", "jacobian"]);
    assert!(e.contains("use --quantity mass-matrix, coriolis or gravity"), "{e}");
    let e = fails(&["show", SCARA, "--lumped", "--format", "rust"]);
    assert!(e.contains("use --format text or --format latex"), "{e}");
}

/// `--quantity christoffel` prints the SCARA's Γ_ijk in the textbook form of an
/// RRPR arm: only the revolute elbow θ2 and wrist θ4 angles appear, the
/// prismatic coordinate P (index 3) never does, and each symbol is symmetric
/// in its last two indices (so only `j ≤ k` is printed, the zero ones left out).
#[test]
fn christoffel_symbols_of_the_scara_are_short_and_complete() {
    let text = run(&["show", SCARA, "--quantity", "christoffel"]);
    let lines: Vec<&str> = text.lines().filter(|l| l.starts_with("Gamma_")).collect();
    assert_eq!(lines.len(), 12, "{text}");
    assert!(
        lines.contains(&"Gamma_2_1_1 = d1*d2*(0.5*m2 + m3 + m4)*sin(theta2) + 0.01*d1*m4*sin(theta2 + theta4)"),
        "{text}"
    );
    assert!(lines.contains(&"Gamma_4_1_2 = 0.01*d2*m4*sin(theta4)"), "{text}");
    for l in &lines {
        let (name, formula) = l.split_once(" = ").unwrap();
        let ijk: Vec<usize> = name["Gamma_".len()..].split('_').map(|s| s.parse().unwrap()).collect();
        assert!(ijk[1] <= ijk[2], "{name}: j ≤ k only");
        // M does not depend on the slide P and its column is constant, so
        // every symbol with index 3 is zero and left out, and P never appears.
        assert!(!ijk.contains(&3), "{l}");
        assert!(formula != "0" && !formula.split(|c: char| !c.is_alphanumeric()).any(|w| w == "P"), "{l}");
    }
    let elbow = run(&["show", "generated/layouts/elbow.yaml", "--quantity", "christoffel"]);
    assert!(elbow.starts_with("# Christoffel symbols"), "{elbow}");
}
