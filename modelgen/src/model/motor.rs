//! What a joint's motor and gearbox ([`Motor`](crate::layout::Motor)) add to
//! the dynamics, per coordinate `i` driven by joints with motors: the
//! reflected inertia (armature) `Σ k² I_m` on `M_ii`, and the motor-side
//! friction seen from the joint, `k² b_m q̇_i + k f_m s(k q̇_i)`.
//!
//! Also the smooth Coulomb law every friction term of the model shares,
//! [`coulomb_law`].

use super::lower::lower;
use crate::expr::{ExprId, Pool, Var};
use crate::layout::{Friction, Layout, ParamExpr};

/// `s(x)`: `tanh(x / smooth)` with a smoothing scale, `sign(x)` without.
pub(super) fn coulomb_law(p: &mut Pool, x: ExprId, smooth: Option<&ParamExpr>) -> ExprId {
    match smooth {
        Some(eps) => {
            let eps = lower(p, eps);
            let r = p.div(x, eps);
            p.tanh(r)
        }
        None => p.sign(x),
    }
}

/// The armature `Σ k² I_m` of each coordinate (`None` where no motor drives it).
pub(super) fn armature(p: &mut Pool, layout: &Layout) -> Vec<Option<ExprId>> {
    let mut out = vec![None; layout.dof()];
    for joint in &layout.joints {
        let (Some(i), Some(motor)) = (joint.coordinate, &joint.motor) else { continue };
        let k = lower(p, &motor.gear_ratio);
        let kk = p.mul(k, k);
        let im = lower(p, &motor.rotor_inertia);
        let a = p.mul(kk, im);
        out[i] = Some(match out[i] {
            Some(b) => p.add(b, a),
            None => a,
        });
    }
    out
}

/// The regressor columns of one motor with friction, from the joint side:
/// `(k² q̇, k s(k q̇))`, multiplying `b_m` and `f_m`.
pub(super) fn friction_columns(p: &mut Pool, gear_ratio: &ParamExpr, friction: &Friction, i: usize) -> [ExprId; 2] {
    let qd = p.var(Var::Qd(i as u32));
    let k = lower(p, gear_ratio);
    let w = p.mul(k, qd);
    let viscous = p.mul(k, w);
    let s = coulomb_law(p, w, friction.smooth.as_ref());
    [viscous, p.mul(k, s)]
}

/// The motor-side friction torque of each coordinate seen from the joint.
pub(super) fn friction(p: &mut Pool, layout: &Layout) -> Vec<Option<ExprId>> {
    let mut out = vec![None; layout.dof()];
    for joint in &layout.joints {
        let (Some(i), Some(motor)) = (joint.coordinate, &joint.motor) else { continue };
        let Some(fr) = &motor.friction else { continue };
        let [viscous, coulomb] = friction_columns(p, &motor.gear_ratio, fr, i);
        let (bm, fm) = (lower(p, &fr.viscous), lower(p, &fr.coulomb));
        let (a, b) = (p.mul(bm, viscous), p.mul(fm, coulomb));
        let t = p.add(a, b);
        out[i] = Some(match out[i] {
            Some(u) => p.add(u, t),
            None => t,
        });
    }
    out
}
