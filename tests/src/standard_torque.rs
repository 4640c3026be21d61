//! The standard parameters π of a layout computed from its mass items and
//! friction data in the documented order (per moving body `m, m c, I_o`,
//! welded bodies lumped, then joint friction, motors and skin friction), and the torque of
//! each column from the independent reference: what the regressor and the
//! identification are checked against.

use crate::adapter::{self, State};
use crate::reference::standard::{standard_rnea, StandardInertia};
use crate::reference::{self, Chain};
use modelgen::layout::JointKind as LayoutKind;
use modelgen::Layout;
use nalgebra::DVector;

/// What a standard parameter is, read from the documented order.
#[derive(Clone, Copy, Debug)]
pub enum Column {
    Body {
        body: usize,
        component: usize,
    },
    JointViscous {
        coordinate: usize,
    },
    JointCoulomb {
        coordinate: usize,
        smooth: Option<f64>,
    },
    /// A rotor inertia `I_m` seen through gear ratio `ratio`: `ratio² q̈`.
    RotorInertia {
        coordinate: usize,
        ratio: f64,
    },
    /// Motor-side viscous friction: the rotor turns at `ratio q̇`, and its
    /// torque `b ratio q̇` reaches the joint multiplied by `ratio`.
    MotorViscous {
        coordinate: usize,
        ratio: f64,
    },
    /// Motor-side Coulomb friction `f s(ratio q̇)`, times `ratio` at the joint.
    MotorCoulomb {
        coordinate: usize,
        ratio: f64,
        smooth: Option<f64>,
    },
    SkinViscous {
        contact: usize,
    },
    SkinCoulomb {
        contact: usize,
    },
}

/// The documented standard parameters of `layout` at `params`: the columns
/// and π, computed here from the layout's data.
pub fn standard_reference(layout: &Layout, params: &[f64], chain: &Chain) -> (Vec<Column>, Vec<f64>) {
    // Each body's group root (up through fixed joints) and its origin's offset
    // from the root's, in the root's frame (frames are parallel at q = 0).
    let poses = reference::body_poses(chain, &DVector::zeros(chain.dof));
    let mut root: Vec<usize> = (0..chain.body_count()).collect();
    for (k, j) in layout.joints.iter().enumerate() {
        if j.kind == LayoutKind::Fixed {
            root[k + 1] = root[j.parent];
        }
    }
    let mut lumped = vec![StandardInertia::zero(); chain.body_count()];
    for (body, item) in adapter::mass_items(layout, params) {
        let r = root[body];
        let offset = poses[body].1 - poses[r].1;
        let s = StandardInertia::from_com(item.mass, &item.com, &item.inertia, &offset);
        let t = &mut lumped[r];
        t.mass += s.mass;
        t.first_moment += s.first_moment;
        t.inertia += s.inertia;
    }
    let (mut columns, mut pi) = (Vec::new(), Vec::new());
    for (k, j) in layout.joints.iter().enumerate() {
        if j.kind != LayoutKind::Fixed {
            columns.extend((0..10).map(|component| Column::Body { body: k + 1, component }));
            pi.extend(lumped[k + 1].ten());
        }
    }
    for j in &layout.joints {
        let (Some(coordinate), Some(f)) = (j.coordinate, &j.friction) else { continue };
        let smooth = f.smooth.as_ref().map(|s| s.eval(params));
        columns.extend([Column::JointViscous { coordinate }, Column::JointCoulomb { coordinate, smooth }]);
        pi.extend([f.viscous.eval(params), f.coulomb.eval(params)]);
    }
    for j in &layout.joints {
        let (Some(coordinate), Some(m)) = (j.coordinate, &j.motor) else { continue };
        let ratio = m.gear_ratio.eval(params);
        columns.push(Column::RotorInertia { coordinate, ratio });
        pi.push(m.rotor_inertia.eval(params));
        if let Some(f) = &m.friction {
            let smooth = f.smooth.as_ref().map(|s| s.eval(params));
            columns.extend([
                Column::MotorViscous { coordinate, ratio },
                Column::MotorCoulomb { coordinate, ratio, smooth },
            ]);
            pi.extend([f.viscous.eval(params), f.coulomb.eval(params)]);
        }
    }
    for (contact, c) in layout.contacts.iter().enumerate() {
        columns.extend([Column::SkinViscous { contact }, Column::SkinCoulomb { contact }]);
        pi.extend([c.viscous.eval(params), c.coulomb.eval(params)]);
    }
    (columns, pi)
}

/// The reference's value of one column at `s`.
pub fn column_reference(layout: &Layout, params: &[f64], chain: &Chain, column: Column, s: &State) -> DVector<f64> {
    let mut tau = DVector::zeros(chain.dof);
    let skin = |contact: usize| {
        let c = &layout.contacts[contact];
        let point = adapter::point_from_layout(layout, params, c.point);
        let v = reference::point_velocity(chain, &point, &s.q, &s.qd);
        let smooth = c.smooth.eval(params);
        let jt = reference::point_linear_jacobian(chain, &point, &s.q).transpose();
        (jt, v, (v.norm_squared() + smooth * smooth).sqrt())
    };
    match column {
        Column::Body { body, component } => {
            let mut standard = vec![StandardInertia::zero(); chain.body_count()];
            let mut ten = [0.0; 10];
            ten[component] = 1.0;
            standard[body] = StandardInertia::from_ten(&ten);
            tau = standard_rnea(chain, &standard, &s.q, &s.qd, &s.qdd);
        }
        Column::JointViscous { coordinate } => tau[coordinate] = s.qd[coordinate],
        Column::JointCoulomb { coordinate, smooth } => tau[coordinate] = coulomb(s.qd[coordinate], smooth),
        Column::RotorInertia { coordinate, ratio } => tau[coordinate] = ratio * ratio * s.qdd[coordinate],
        Column::MotorViscous { coordinate, ratio } => tau[coordinate] = ratio * (ratio * s.qd[coordinate]),
        Column::MotorCoulomb { coordinate, ratio, smooth } => {
            tau[coordinate] = ratio * coulomb(ratio * s.qd[coordinate], smooth)
        }
        Column::SkinViscous { contact } => {
            let (jt, v, _) = skin(contact);
            tau = jt * v;
        }
        Column::SkinCoulomb { contact } => {
            let (jt, v, d) = skin(contact);
            tau = jt * (v / d);
        }
    }
    tau
}

/// The Coulomb law at velocity `v`: `tanh(v / smooth)`, or `sign(v)` (0 at rest).
fn coulomb(v: f64, smooth: Option<f64>) -> f64 {
    match smooth {
        Some(eps) => (v / eps).tanh(),
        None if v == 0.0 => 0.0,
        None => v.signum(),
    }
}

/// The reference's `M q̈ + C q̇ + g + τ_f` with the layout's own mass data
/// (motors' reflected inertia and friction included, from their columns).
pub fn torque_reference(
    layout: &Layout,
    params: &[f64],
    chain: &Chain,
    columns: &[Column],
    pi: &[f64],
    s: &State,
) -> DVector<f64> {
    let mut tau = reference::rnea(chain, &s.q, &s.qd, &s.qdd);
    for (&c, &value) in columns.iter().zip(pi) {
        if !matches!(c, Column::Body { .. }) {
            tau += column_reference(layout, params, chain, c, s) * value;
        }
    }
    tau
}
