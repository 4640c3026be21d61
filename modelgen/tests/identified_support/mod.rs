//! What the identified-file tests share: the binary, temporary files, and
//! the lumped group values computed independently of the library
//! (parallel-axis theorem over the layout's inertias).

// Each test file uses its own part of this module.
#![allow(dead_code)]

use modelgen::identified::{Identified, IdentifiedBody, IdentifiedFriction, IdentifiedSkin, Only};
use modelgen::layout::{InertiaSource, JointKind};
use modelgen::Layout;
use nalgebra::{Matrix3, Vector3};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

pub(crate) fn layout_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../generated/layouts").join(name)
}

pub(crate) fn layout(name: &str) -> Layout {
    Layout::from_file(layout_path(name)).unwrap()
}

pub(crate) fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("modelgen-identified-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub(crate) fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// Runs the binary; (success, stdout, stderr).
pub(crate) fn run(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_modelgen")).args(args).output().unwrap();
    (out.status.success(), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

/// `what` of the layout at `size` that `only` covers, lumped per moving body
/// by hand: m = Σ m_i, c = Σ m_i c_i / m, I = Σ I_i + m_i (|d|² E − d dᵀ).
pub(crate) fn lumped(layout: &Layout, size: usize, only: Only) -> Identified {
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
        // The shipped layouts have no motors (tests/layouts/geared.yaml does).
        motors: Vec::new(),
    }
}

pub(crate) fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1e-9)
}

pub(crate) fn eval(args: &[&str]) -> Value {
    let (ok, out, err) = run(args);
    assert!(ok, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

pub(crate) fn numbers(v: &Value) -> Vec<f64> {
    match v {
        Value::Number(n) => vec![n.as_f64().unwrap()],
        Value::Array(a) => a.iter().flat_map(numbers).collect(),
        _ => Vec::new(),
    }
}
