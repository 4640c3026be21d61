//! The exported URDF, parsed back by an independent reader (urdf-rs), carries
//! the layout's masses, inertias, axes, origins and point frames.

use nalgebra::{Matrix3, Vector3};
use std::path::PathBuf;

fn layout(name: &str) -> modelgen::Layout {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../generated/layouts").join(name);
    modelgen::Layout::from_file(path).unwrap()
}

fn v(a: [f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

#[test]
fn serial_layouts_round_trip_through_urdf() {
    for name in ["upper_limb_serial.yaml", "scara.yaml", "shoulder_elbow.yaml", "wrist.yaml", "elbow.yaml"] {
        let layout = layout(name);
        for size in 0..layout.sizes.len() {
            let params = layout.parameter_values(size);
            let text = modelgen::urdf::to_urdf(&layout, size).unwrap();
            let robot = urdf_rs::read_from_string(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(robot.name, layout.name);
            // Joints: one per layout joint, named by coordinate (actuated) or point (fixed).
            for (j, joint) in layout.joints.iter().enumerate() {
                let want_name = match joint.coordinate {
                    Some(i) => layout.coordinates[i].name.clone(),
                    None => joint.name.clone(),
                };
                let u = robot
                    .joints
                    .iter()
                    .find(|u| u.name == want_name)
                    .unwrap_or_else(|| panic!("{name}: joint {want_name}"));
                assert_eq!(u.child.link, format!("body_{}", joint.name));
                let origin = v(u.origin.xyz.0);
                let expect = Vector3::new(
                    joint.origin[0].eval(&params),
                    joint.origin[1].eval(&params),
                    joint.origin[2].eval(&params),
                );
                assert!((origin - expect).norm() < 1e-12, "{name}: origin of {want_name}");
                match joint.kind {
                    modelgen::layout::JointKind::Revolute { axis }
                    | modelgen::layout::JointKind::Prismatic { axis } => {
                        assert!((v(u.axis.xyz.0) - axis.into_inner()).norm() < 1e-12, "{name}: axis of {want_name}");
                    }
                    modelgen::layout::JointKind::Fixed => assert!(matches!(u.joint_type, urdf_rs::JointType::Fixed)),
                }
                let _ = j;
            }
            // Masses: the URDF total equals the layout's total; inertias are physical.
            let total: f64 = robot.links.iter().map(|l| l.inertial.mass.value).sum();
            let layout_total: f64 = layout.inertias.iter().map(|i| i.mass.eval(&params)).sum();
            assert!((total - layout_total).abs() < 1e-12 * layout_total.max(1.0), "{name}: total mass");
            for link in &robot.links {
                let i = &link.inertial.inertia;
                let m = Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
                if link.inertial.mass.value > 0.0 {
                    assert!(m.symmetric_eigenvalues().iter().all(|&e| e > 0.0), "{name}: inertia of {}", link.name);
                }
            }
            // Point frames: a link per named point, fixed at its offset.
            for point in &layout.points {
                assert!(robot.links.iter().any(|l| l.name == point.name), "{name}: frame link {}", point.name);
                let joint = robot.joints.iter().find(|u| u.name == format!("{}_frame", point.name)).unwrap();
                let expect = Vector3::new(
                    point.offset[0].eval(&params),
                    point.offset[1].eval(&params),
                    point.offset[2].eval(&params),
                );
                assert!((v(joint.origin.xyz.0) - expect).norm() < 1e-12);
            }
        }
    }
}

#[test]
fn combined_body_inertia_uses_the_parallel_axis_theorem() {
    // Body of joint E in the serial upper limb carries the E module link and the upper arm.
    let layout = layout("upper_limb_serial.yaml");
    let params = layout.parameter_values(2);
    let text = modelgen::urdf::to_urdf(&layout, 2).unwrap();
    let robot = urdf_rs::read_from_string(&text).unwrap();
    let link = robot.links.iter().find(|l| l.name == "body_E").unwrap();
    let body = layout.joints.iter().position(|j| j.name == "E").unwrap() + 1;
    let items: Vec<_> = layout.inertias.iter().filter(|i| i.body == body).collect();
    assert_eq!(items.len(), 2, "module link and upper arm");
    let m: f64 = items.iter().map(|i| i.mass.eval(&params)).sum();
    assert!((link.inertial.mass.value - m).abs() < 1e-12);
    // Both centres lie on the z axis of the body, so ixx = Σ (I_k,xx + m_k dz²).
    let com_z = items.iter().map(|i| i.mass.eval(&params) * i.com[2].eval(&params)).sum::<f64>() / m;
    assert!((link.inertial.origin.xyz.0[2] - com_z).abs() < 1e-12);
    let ixx: f64 = items
        .iter()
        .map(|i| i.inertia[0].eval(&params) + i.mass.eval(&params) * (i.com[2].eval(&params) - com_z).powi(2))
        .sum();
    assert!((link.inertial.inertia.ixx - ixx).abs() < 1e-12);
}

#[test]
fn an_absolute_layout_has_no_urdf() {
    let err = modelgen::urdf::to_urdf(&layout("upper_limb.yaml"), 0).unwrap_err().to_string();
    assert!(err.contains("URDF cannot express the `absolute` convention") && err.contains("hint:"), "{err}");
}
