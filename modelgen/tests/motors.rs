//! Motor blocks (`motor:` on a module type or instance; issue #18 part 3):
//! read with per-size values and folded; every bad value refused with its
//! file, line, key path and a hint. (The dynamics they add are checked
//! against the reference in `tests/tests/motors.rs`.)

use modelgen::{Error, Layout};

const LAYOUT: &str = r#"
name: geared_pin
sizes: { small: s, large: l }
parameters:
  i_m: { small: 0.00001, large: 0.00003 }
module_types:
  pin: { kind: revolute, axis: y, motor: { rotor_inertia: i_m, gear_ratio: 100 } }
  block: { kind: fixed }
chain:
  - module: pin
    joint: A
    link: [0, 0, 0.3]
    link_body: { mass: 2, com: [0, 0, 0.15], inertia: [0.02, 0.02, 0.002] }
  - module: pin
    joint: B
    link: [0.2, 0, 0]
    link_body: { mass: 1, com: [0.1, 0, 0] }
    motor: { rotor_inertia: 0.000002, gear_ratio: 50, friction: { viscous: 0.0001, coulomb: 0.002, smooth: 5 } }
"#;

#[test]
fn motors_are_read_per_size_overridden_and_folded() {
    let layout = Layout::from_yaml(LAYOUT, "geared_pin.yaml").unwrap();
    let a = layout.joints[0].motor.clone().expect("A's motor from its type");
    assert_eq!(a.rotor_inertia.eval(&layout.parameter_values(1)), 0.00003);
    assert!(a.friction.is_none());
    let b = layout.joints[1].motor.clone().expect("B's own motor");
    assert_eq!(b.gear_ratio.eval(&[]), 50.0);
    assert_eq!(b.friction.unwrap().smooth.unwrap().eval(&[]), 5.0);
    let folded = layout.with_folded_parameters(0);
    assert_eq!(folded.joints[0].motor.clone().unwrap().rotor_inertia.eval(&[]), 0.00001);
    // M_AA gains k² I_m at the folded size: the CLI's eval shows it.
    let model = modelgen::Model::new(&layout);
    let bare = Layout::from_yaml(&LAYOUT.replace(", motor: { rotor_inertia: i_m, gear_ratio: 100 }", ""), "x.yaml");
    let bare = modelgen::Model::new(&bare.unwrap());
    let (m, m0) = (&model.dynamics.mass_matrix[0][0], &bare.dynamics.mass_matrix[0][0]);
    let params = layout.parameter_values(1);
    let bare_params: Vec<f64> = bare.layout.parameter_values(1);
    let (q, zero) = ([0.3, -0.2], [0.0; 2]);
    let env = modelgen::expr::Env { params: &params, q: &q, qd: &zero, qdd: &zero, ext: &[] };
    let bare_env = modelgen::expr::Env { params: &bare_params, ..env };
    let (x, x0) = (model.pool.eval_one(*m, &env), bare.pool.eval_one(*m0, &bare_env));
    assert!((x - x0 - 100.0 * 100.0 * 0.00003).abs() < 1e-12, "{x} vs {x0}");
}

#[test]
fn bad_motors_are_refused_with_their_place() {
    let cases = [
        ("rotor_inertia: 0.000002", "rotor_inertia: -0.000002", "chain[1].motor.rotor_inertia", "at least 0"),
        ("gear_ratio: 50", "gear_ratio: 0", "chain[1].motor.gear_ratio", "motor turns per joint turn"),
        ("gear_ratio: 100", "gear_ratio: -3", "module_types.pin.motor.gear_ratio", "positive"),
        ("viscous: 0.0001", "viscous: -0.0001", "chain[1].motor.friction.viscous", "feed energy"),
        ("smooth: 5", "smooth: 0", "chain[1].motor.friction.smooth", "positive"),
        ("gear_ratio: 50,", "gear_ratio: 50, ratio: 3,", "chain[1].motor", "ratio"),
        ("{ rotor_inertia: 0.000002, ", "{ ", "chain[1].motor", "rotor_inertia"),
    ];
    for (from, to, path, words) in cases {
        assert!(LAYOUT.contains(from), "{from}");
        let text = LAYOUT.replace(from, to);
        let e = Layout::from_yaml(&text, "geared_pin.yaml").expect_err(to).to_string();
        assert!(e.contains("geared_pin.yaml:") && e.contains(path) && e.contains(words), "{to}: {e}");
    }
    let fixed = LAYOUT
        .replace("    motor: { rotor_inertia: 0.000002", "    fixed: C\n    motor: { rotor_inertia: 0.000002")
        + "  - { module: block, joint: D, motor: { rotor_inertia: 1, gear_ratio: 1 } }\n";
    let e = Layout::from_yaml(&fixed, "geared_pin.yaml").unwrap_err();
    assert!(matches!(e, Error::Invalid { .. }) && e.to_string().contains("no motor on a fixed module"), "{e}");
}

#[test]
fn the_urdf_export_writes_each_motor_as_a_transmission() {
    let layout = Layout::from_yaml(LAYOUT, "geared_pin.yaml").unwrap();
    let urdf = modelgen::urdf::to_urdf(&layout, 1).unwrap();
    assert!(urdf.contains(r#"<robot name="geared_pin" xmlns:drake="http://drake.mit.edu">"#), "{urdf}");
    for (name, ratio, rotor) in [("q1", "100", "0.00003"), ("q2", "50", "0.000002")] {
        let block = format!(
            "  <transmission name=\"{name}_transmission\">\n    <type>transmission_interface/SimpleTransmission</type>\n    <joint name=\"{name}\">\n      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>\n    </joint>\n    <actuator name=\"{name}_motor\">\n      <mechanicalReduction>{ratio}</mechanicalReduction>\n      <drake:rotor_inertia value=\"{rotor}\"/>\n      <drake:gear_ratio value=\"{ratio}\"/>\n"
        );
        assert!(urdf.contains(&block), "{name}: {urdf}");
    }
    assert_eq!(urdf.matches("motor-side friction").count(), 1, "only B's motor has friction");
    // Without motors the export is as before: no namespace.
    let bare = LAYOUT
        .replace(", motor: { rotor_inertia: i_m, gear_ratio: 100 }", "")
        .replace("    motor: { rotor_inertia: 0.000002, gear_ratio: 50, friction: { viscous: 0.0001, coulomb: 0.002, smooth: 5 } }\n", "");
    let urdf = modelgen::urdf::to_urdf(&Layout::from_yaml(&bare, "x.yaml").unwrap(), 1).unwrap();
    assert!(!urdf.contains("drake") && !urdf.contains("transmission"), "{urdf}");
}

/// Export → import keeps the motors (Drake's rotor inertia and gear ratio in
/// the transmission; its motor-side friction has no URDF element), and a ROS
/// transmission without a rotor inertia adds none.
#[test]
fn urdf_transmissions_with_a_rotor_inertia_import_as_motors() {
    let layout = Layout::from_yaml(LAYOUT, "geared_pin.yaml").unwrap();
    let urdf = modelgen::urdf::to_urdf(&layout, 1).unwrap();
    let back = Layout::from_urdf_with(&urdf, "geared_pin.urdf", &modelgen::Limits::default()).unwrap();
    let values = back.parameter_values(back.default_size);
    let motors: Vec<(f64, f64)> = back
        .joints
        .iter()
        .filter_map(|j| j.motor.as_ref())
        .map(|m| (m.rotor_inertia.eval(&values), m.gear_ratio.eval(&values)))
        .collect();
    assert_eq!(motors, [(0.00003, 100.0), (0.000002, 50.0)]);
    let (a, b) = (modelgen::Model::new(&layout.with_folded_parameters(1)), modelgen::Model::new(&back));
    let q = [0.4, -0.7];
    let zero = [0.0; 2];
    let folded = modelgen::expr::Env { params: &[], q: &q, qd: &zero, qdd: &zero, ext: &[] };
    let imported = modelgen::expr::Env { params: &values, ..folded };
    for i in 0..2 {
        let x = a.pool.eval_one(a.dynamics.mass_matrix[i][i], &folded);
        let y = b.pool.eval_one(b.dynamics.mass_matrix[i][i], &imported);
        assert!((x - y).abs() <= 1e-12 * x.abs(), "M_{i}{i}: {x} vs {y}");
    }
    // ROS's own transmissions (UR5: mechanicalReduction 1, no rotor inertia) add no motor.
    let ur5 = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/urdf/ur5_robot.urdf");
    let ur5 = Layout::from_file(ur5).unwrap();
    assert!(ur5.joints.iter().all(|j| j.motor.is_none()));
    // A transmission naming no moving joint is refused at its place.
    let bad = urdf.replacen(
        "<joint name=\"q1\">\n      <hardwareInterface>",
        "<joint name=\"nope\">\n      <hardwareInterface>",
        1,
    );
    let e = Layout::from_urdf_with(&bad, "bad.urdf", &modelgen::Limits::default()).unwrap_err().to_string();
    assert!(e.contains("bad.urdf:") && e.contains("nope"), "{e}");
}
