//! Standard parameter vectors π of identified values (and of a layout's
//! own, through [`Identified::from_layout`], which splits them into the
//! robot's and the patient's share), the numeric matrix `K` of the base
//! parameters (`β = K π`), and conversions between a body's ten standard
//! parameters and its mass, centre of mass and inertia about the centre.
//!
//! Conventions are those of `model::regressor`: per moving body `m`, `m c`
//! and the inertia tensor about the body origin `[xx, yy, zz, xy, xz, yz]`
//! (tensor entries, `xy = −∫ x y dm`), body frame; welded bodies are lumped
//! onto the moving body they hang from.

use crate::expr::{Env, Tape};
use crate::identified::Identified;
use crate::layout::Layout;
use crate::model::{Regressor, StandardParameter};
use crate::Model;

/// π of `identified` (a body or friction entry it does not list is zero).
pub fn from_identified(layout: &Layout, regressor: &Regressor, identified: &Identified) -> Vec<f64> {
    let body = |joint: &str| identified.bodies.iter().find(|b| b.joint == joint);
    let friction = |joint: &str| identified.joint_friction.iter().find(|f| f.joint == joint);
    let skin = |point: &str| identified.skin_friction.iter().find(|f| f.point == point);
    let motor = |joint: &str| identified.motors.iter().find(|m| m.joint == joint);
    let contact_point = |c: usize| layout.points[layout.contacts[c].point].name.as_str();
    regressor
        .parameters
        .iter()
        .map(|par| match *par {
            StandardParameter::Body { body: b, component } => body(&layout.joints[b - 1].name)
                .map_or(0.0, |e| from_mass_properties(e.mass, e.com, e.inertia)[component]),
            StandardParameter::JointViscous { joint } => {
                friction(&layout.joints[joint].name).map_or(0.0, |f| f.viscous)
            }
            StandardParameter::JointCoulomb { joint } => {
                friction(&layout.joints[joint].name).map_or(0.0, |f| f.coulomb)
            }
            StandardParameter::RotorInertia { joint } => {
                motor(&layout.joints[joint].name).map_or(0.0, |m| m.rotor_inertia)
            }
            StandardParameter::MotorViscous { joint } => motor(&layout.joints[joint].name).map_or(0.0, |m| m.viscous),
            StandardParameter::MotorCoulomb { joint } => motor(&layout.joints[joint].name).map_or(0.0, |m| m.coulomb),
            StandardParameter::ContactViscous { contact } => skin(contact_point(contact)).map_or(0.0, |f| f.viscous),
            StandardParameter::ContactCoulomb { contact } => skin(contact_point(contact)).map_or(0.0, |f| f.coulomb),
        })
        .collect()
}

/// A body's ten standard parameters from its mass `m`, centre of mass `c`
/// (from the body origin) and inertia `ic` about the centre of mass.
pub fn from_mass_properties(m: f64, c: [f64; 3], ic: [f64; 6]) -> [f64; 10] {
    let [x, y, z] = c;
    [
        m,
        m * x,
        m * y,
        m * z,
        ic[0] + m * (y * y + z * z),
        ic[1] + m * (x * x + z * z),
        ic[2] + m * (x * x + y * y),
        ic[3] - m * x * y,
        ic[4] - m * x * z,
        ic[5] - m * y * z,
    ]
}

/// The inverse of [`from_mass_properties`]: `(m, c, ic)`; a body without mass
/// gets `c = 0` and its origin inertia as `ic`.
pub fn to_mass_properties(p: &[f64; 10]) -> (f64, [f64; 3], [f64; 6]) {
    let m = p[0];
    if m.abs() < 1e-12 {
        return (0.0, [0.0; 3], [p[4], p[5], p[6], p[7], p[8], p[9]]);
    }
    let c = [p[1] / m, p[2] / m, p[3] / m];
    let back = from_mass_properties(m, c, [0.0; 6]);
    let ic = std::array::from_fn(|a| p[4 + a] - back[4 + a]);
    (m, c, ic)
}

/// `K[j][k]`: the coefficient of standard parameter `k` in base parameter `j`
/// at the layout's parameter values `params`.
pub fn base_matrix(model: &Model, regressor: &Regressor, params: &[f64]) -> Vec<Vec<f64>> {
    let base = &regressor.base;
    let n = regressor.len();
    let mut tape = Tape::new(&model.pool, &base.combinations);
    let mut ext = vec![0.0; regressor.atom_base as usize + n];
    let mut k_matrix = vec![vec![0.0; n]; base.len()];
    let mut column = vec![0.0; base.len()];
    let zeros = vec![0.0; model.layout.dof()];
    for k in 0..n {
        ext[regressor.atom_base as usize + k] = 1.0;
        let env = Env { params, q: &zeros, qd: &zeros, qdd: &zeros, ext: &ext };
        tape.eval_into(&env, &mut column);
        for (j, v) in column.iter().enumerate() {
            k_matrix[j][k] = *v;
        }
        ext[regressor.atom_base as usize + k] = 0.0;
    }
    k_matrix
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mass_properties_round_trip() {
        let p = from_mass_properties(2.0, [0.1, -0.2, 0.3], [0.01, 0.02, 0.03, 0.001, -0.002, 0.003]);
        let (m, c, ic) = to_mass_properties(&p);
        assert_eq!(m, 2.0);
        for a in 0..3 {
            assert!((c[a] - [0.1, -0.2, 0.3][a]).abs() < 1e-15);
        }
        for a in 0..6 {
            assert!((ic[a] - [0.01, 0.02, 0.03, 0.001, -0.002, 0.003][a]).abs() < 1e-15);
        }
    }

    #[test]
    fn the_layouts_own_values_give_the_models_standard_parameters() {
        for file in ["upper_limb.yaml", "upper_limb_serial.yaml", "scara.yaml"] {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated/layouts").join(file);
            let layout = Layout::from_file(&path).unwrap();
            let model = Model::new(&layout);
            let reg = model.regressor.as_ref().unwrap();
            for size in 0..layout.sizes.len() {
                let params = layout.parameter_values(size);
                let zeros = vec![0.0; layout.dof()];
                let env = Env { params: &params, q: &zeros, qd: &zeros, qdd: &zeros, ext: &[] };
                let symbolic = model.pool.eval(&reg.values, &env);
                let own = Identified::from_layout(&layout, size, crate::identified::Only::All);
                let numeric = from_identified(&layout, reg, &own);
                for (k, (a, b)) in symbolic.iter().zip(&numeric).enumerate() {
                    assert!((a - b).abs() <= 1e-12 * (1.0 + a.abs()), "{file} {}: {a} vs {b}", reg.names[k]);
                }
            }
        }
    }
}
