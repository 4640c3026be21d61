//! The implicit integrator (`Integrator::Implicit`, `simulate --integrator
//! implicit`) with a physically sharp smooth-Coulomb law: the paper's robot
//! with `v_joint` = 0.01 rad/s (a tenth of the shipped 0.1, which exists only
//! for RK4's stability) under impedance control at the exercise's 1 kHz.

use modelgen::sim::{simulate, Exercise, Integrator, Mode, Options};
use modelgen::{Layout, Model};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// upper_limb.yaml with the smooth Coulomb scale `v_joint` set to `scale` rad/s.
fn sharp_layout(scale: f64) -> Layout {
    let path = root().join("generated/layouts/upper_limb.yaml");
    let text = std::fs::read_to_string(&path).unwrap();
    let line = text.lines().find(|l| l.trim_start().starts_with("v_joint:")).expect("v_joint in the layout");
    assert!(line.contains("value: 0.1 }"), "{line}");
    let sharp = text.replace(line, &line.replace("value: 0.1 }", &format!("value: {scale} }}")));
    Layout::from_yaml(&sharp, &path.display().to_string()).unwrap()
}

fn run(layout: &Layout, integrator: Integrator) -> Result<[f64; 4], String> {
    let text = std::fs::read_to_string(root().join("generated/exercises/upper_limb_rehab.yaml")).unwrap();
    let mut ex = Exercise::from_yaml(&text, "upper_limb_rehab.yaml", layout).unwrap();
    // The elbow sweeps, the reach and the wrist oscillation (7 s of the 11.5).
    ex.segments.remove(0);
    ex.segments.truncate(3);
    assert_eq!(ex.control_rate, 1000.0);
    let options = Options {
        mode: Mode::Impedance,
        size: 0,
        plant_size: None,
        plant_mass_scale: 1.0,
        disturbance: false,
        passive: vec![],
        integrator,
    };
    let run = simulate(&Model::new(layout), &ex, &options, &mut |_, _| {})?;
    Ok(run.summary.energy.unwrap())
}

#[test]
fn implicit_step_is_stable_and_balances_energy_with_sharp_friction() {
    let layout = sharp_layout(0.01);
    let [robot, patient, friction, delta] = run(&layout, Integrator::Implicit).expect("the implicit step runs");
    let residual = delta - (robot + patient - friction);
    let scale = robot.abs() + patient.abs() + friction.abs();
    println!("implicit, v_joint = 0.01: ΔE {delta}, W_robot {robot}, W_patient {patient}, W_friction {friction}, residual {residual:e} ({:e} of the work)", residual / scale);
    assert!(friction > 0.0, "friction dissipates");
    assert!(
        residual.abs() < 1e-3 * scale,
        "ΔE {delta} vs W_robot {robot} + W_patient {patient} − W_friction {friction}"
    );

    match run(&layout, Integrator::Rk4) {
        Err(e) => println!("rk4, v_joint = 0.01: {e}"),
        Ok([robot, patient, friction, delta]) => {
            let residual = delta - (robot + patient - friction);
            println!("rk4, v_joint = 0.01: residual {residual:e}");
            assert!(
                residual.is_nan() || residual.abs() >= 1e-3 * (robot.abs() + patient.abs() + friction.abs()),
                "RK4 at 1 kHz balanced energy with v_joint = 0.01: the implicit step's case is not shown"
            );
        }
    }
}
