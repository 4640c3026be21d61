//! Joint limits (`limits:` on a module; issue #18 part 3): validated at every
//! size preset, imported from URDF `<limit>`, exported to URDF without
//! stand-ins where given, and checked by `simulate` (each quantity beyond
//! its limit reported per joint with times, on stderr and in summary.json).

use modelgen::{Error, Layout, Limits};

const LAYOUT: &str = r#"
name: limited
sizes: { small: s, large: l }
parameters:
  reach: { small: 1.0, large: 2.0 }
module_types:
  pin: { kind: revolute, axis: y }
  rail: { kind: prismatic, axis: x }
  block: { kind: fixed }
chain:
  - module: pin
    joint: A
    coordinate: shoulder
    link: [0, 0, 0.3]
    link_body: { mass: 2, com: [0, 0, 0.15], inertia: [0.02, 0.02, 0.002] }
    limits: { lower: -1.5, upper: "reach", velocity: 2, effort: 40 }
  - module: rail
    joint: B
    coordinate: slide
    link: [0.2, 0, 0]
    link_body: { mass: 1, com: [0.1, 0, 0] }
    limits: { effort: 30 }
"#;

#[test]
fn limits_are_read_folded_and_exported_without_stand_ins() {
    let layout = Layout::from_yaml(LAYOUT, "limited.yaml").unwrap();
    let a = layout.joints[0].limits.clone().expect("limits of A");
    let params = layout.parameter_values(1);
    assert_eq!(a.upper.as_ref().map(|e| e.eval(&params)), Some(2.0));
    assert_eq!(layout.with_folded_parameters(0).joints[0].limits.clone().unwrap().upper.unwrap().eval(&[]), 1.0);
    let urdf = modelgen::urdf::to_urdf(&layout, 1).unwrap();
    assert!(urdf.contains(r#"<limit lower="-1.5" upper="2" effort="40" velocity="2"/>"#), "{urdf}");
    // Only what is not given gets a stand-in.
    assert!(urdf.contains(r#"<limit lower="-10" upper="10" effort="30" velocity="100"/>"#), "{urdf}");
    // And back: the exported URDF's limits are imported.
    let back = Layout::from_urdf_with(&urdf, "limited.urdf", &Limits::default()).unwrap();
    let l = back.joints[0].limits.clone().unwrap();
    let p = back.parameter_values(0);
    let get = |e: &Option<modelgen::layout::ParamExpr>| e.as_ref().map(|e| e.eval(&p));
    assert_eq!(
        (get(&l.lower), get(&l.upper), get(&l.velocity), get(&l.effort)),
        (Some(-1.5), Some(2.0), Some(2.0), Some(40.0))
    );
}

#[test]
fn bad_limits_are_refused_with_their_place() {
    let cases = [
        ("upper: \"reach\"", "upper: -2", "chain[0].limits.upper", "lower -1.5 > upper -2"),
        ("velocity: 2", "velocity: 0", "chain[0].limits.velocity", "positive"),
        ("effort: 40", "effort: -1", "chain[0].limits.effort", "positive"),
        ("limits: { lower: -1.5", "limitz: { lower: -1.5", "chain[0]", "limitz"),
    ];
    for (from, to, path, words) in cases {
        let text = LAYOUT.replace(from, to);
        let e = Layout::from_yaml(&text, "limited.yaml").expect_err(to).to_string();
        assert!(e.contains(path) && e.contains(words), "{to}: {e}");
    }
    let fixed =
        LAYOUT.replace("limits: { effort: 30 }", "fixed: C\n  - { module: block, joint: D, limits: { effort: 1 } }");
    let e = Layout::from_yaml(&fixed, "limited.yaml").unwrap_err();
    assert!(matches!(e, Error::Invalid { .. }) && e.to_string().contains("no limits on a fixed module"), "{e}");
}

#[test]
fn urdf_limits_are_imported_except_continuous_ranges() {
    let urdf = r#"<robot name="r"><link name="base"/><link name="a"/><link name="b"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
  <limit lower="-1" upper="1" effort="10" velocity="3"/></joint>
<joint name="j2" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
  <limit lower="-1" upper="1" effort="5" velocity="0"/></joint>
</robot>"#;
    let layout = Layout::from_urdf_with(urdf, "r.urdf", &Limits::default()).unwrap();
    let p = layout.parameter_values(0);
    let l1 = layout.joints[0].limits.clone().unwrap();
    assert_eq!(l1.lower.unwrap().eval(&p), -1.0);
    let l2 = layout.joints[1].limits.clone().unwrap();
    assert!(l2.lower.is_none() && l2.upper.is_none() && l2.velocity.is_none(), "{l2:?}");
    assert_eq!(l2.effort.unwrap().eval(&p), 5.0);
    let names: Vec<&str> = layout.parameters.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["j1_lower", "j1_upper", "j1_velocity", "j1_effort", "j2_effort"]);
    let bad = urdf.replace(r#"lower="-1" upper="1" effort="10""#, r#"lower="1" upper="-1" effort="10""#);
    let e = Layout::from_urdf_with(&bad, "r.urdf", &Limits::default()).unwrap_err().to_string();
    assert!(e.starts_with("r.urdf:3:") && e.contains("lower 1 > upper -1"), "{e}");
}

#[test]
fn simulate_reports_each_limit_passed_per_joint_with_times() {
    let bin = env!("CARGO_BIN_EXE_modelgen");
    let dir = std::env::temp_dir().join(format!("modelgen-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("limited.yaml"), LAYOUT).unwrap();
    // Out to 1.8 rad in 1 s and back: past upper = 1.0 (small), and faster than 2 rad/s.
    let exercise = "name: fast\nsample_rate: 100\ncontrol_rate: 1000\nsegments:\n  - sweep: { coordinate: shoulder, to: 1.8, duration: 1.0, repetitions: 1 }\n";
    std::fs::write(dir.join("fast.yaml"), exercise).unwrap();
    let out = std::process::Command::new(bin)
        .current_dir(&dir)
        .args([
            "simulate",
            "limited.yaml",
            "--exercise",
            "fast.yaml",
            "--size",
            "small",
            "--mode",
            "kinematic",
            "--no-plots",
            "--out",
            "run",
        ])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("joint `shoulder` passes its position limit 1"), "{stderr}");
    assert!(stderr.contains("joint `shoulder` passes its velocity limit 2"), "{stderr}");
    assert!(!stderr.contains("`slide`"), "the slide stays at 0: {stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("run/summary.json")).unwrap()).unwrap();
    let v = summary["sizes"]["small"]["limit_violations"].as_array().unwrap().clone();
    let position = v.iter().find(|x| x["quantity"] == "position").expect("a position violation");
    assert_eq!(position["coordinate"], "shoulder");
    assert_eq!(position["limit"], 1.0);
    let (first, last) = (position["first_s"].as_f64().unwrap(), position["last_s"].as_f64().unwrap());
    // Min-jerk out (1 s) and back (1 s): beyond 1 rad on a span symmetric about the peak at t = 1 s.
    assert!(0.0 < first && first < 1.0 && 1.0 < last && last < 2.0, "{position}");
    assert!((first + last - 2.0).abs() < 0.011, "{position}");
    assert!((position["worst"].as_f64().unwrap() - 1.8).abs() < 1e-6, "{position}");
    let _ = std::fs::remove_dir_all(&dir);
}
