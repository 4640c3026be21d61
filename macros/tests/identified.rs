//! `model!(…, identified = "…")` expands the layout with the identified
//! parameters: a file of the layout's own values (at size `large`) gives the
//! layout's own torques, and a heavier forearm the gravity torque a hand
//! computation gives.

use nalgebra::{SVector, Vector3};

mod own {
    modelgen_macros::model!("../generated/layouts/elbow.yaml");
}
mod identified_own {
    modelgen_macros::model!("../generated/layouts/elbow.yaml", identified = "tests/identified/elbow_large.yaml");
}
mod identified_heavy {
    modelgen_macros::model!("../generated/layouts/elbow.yaml", identified = "tests/identified/elbow_heavy.yaml");
}

#[test]
fn the_layouts_own_values_give_its_own_torques() {
    let forces: [Vector3<f64>; 0] = [];
    for (q, qd, qdd) in [(0.3, -0.5, 1.2), (-1.1, 2.0, -0.4), (2.5, 0.1, 0.0)] {
        let (q, qd, qdd, lambda) = (SVector::from([q]), SVector::from([qd]), SVector::from([qdd]), SVector::zeros());
        let want = own::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &own::Params::large())[0];
        let p = identified_own::Params::large();
        let got = identified_own::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &p)[0];
        assert!((want - got).abs() <= 1e-12 * want.abs().max(1e-3), "{want} vs {got}");
    }
}

#[test]
fn a_heavier_forearm_has_the_gravity_torque_m_g_x_cos_q() {
    // Joint G turns about -y under gravity -9.81 z: a point mass m at x along
    // the link has the potential m g x sin q, so g(q) = m g x cos q.
    for q in [0.0f64, 0.7, -2.0] {
        let g = identified_heavy::gravity_torque(&SVector::from([q]), &identified_heavy::Params::large())[0];
        let want = 2.5 * 9.81 * 0.2 * q.cos();
        assert!((g - want).abs() <= 1e-12 * want.abs().max(1e-3), "q = {q}: {g} vs {want}");
    }
    // The identified viscous coefficient is the friction's.
    let p = identified_heavy::Params::large();
    let tau_f = identified_heavy::friction_torque(&SVector::from([0.0]), &SVector::from([2.0]), &p)[0];
    assert!((tau_f - (0.5 * 2.0 + 0.1)).abs() <= 1e-12, "{tau_f}");
}
