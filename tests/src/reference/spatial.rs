//! Spatial (6D) vector algebra after Featherstone, *Rigid Body Dynamics
//! Algorithms* (2008), chapter 2, in Plücker coordinates.
//!
//! * Motion vector `[ω; v]`: angular velocity, then the linear velocity of
//!   the body-fixed point currently at the frame origin.
//! * Force vector `[n; f]`: moment about the frame origin, then force.
//! * `X = plux(E, r)` transforms motion vectors from frame A to frame B, where
//!   `E` maps A-coordinates to B-coordinates and `r` is B's origin in A
//!   coordinates: `X = [E 0; −E[r]× E]`. Forces transform with `X* = X⁻ᵀ`,
//!   so a force in B is carried back to A by `Xᵀ`.

use nalgebra::{Matrix3, Matrix6, Rotation3, Unit, Vector3, Vector6};

use super::rotation::skew;
use super::{Joint, JointKind};

/// Motion cross product matrix: `crm(v) m = v ×ₘ m`.
pub fn crm(v: &Vector6<f64>) -> Matrix6<f64> {
    let w = skew(&v.fixed_rows::<3>(0).into_owned());
    let u = skew(&v.fixed_rows::<3>(3).into_owned());
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&u);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
    m
}

/// Force cross product matrix: `crf(v) f = v ×* f = −crm(v)ᵀ f`.
pub fn crf(v: &Vector6<f64>) -> Matrix6<f64> {
    -crm(v).transpose()
}

/// Plücker motion transform from A to B (see module docs).
pub fn plux(e: &Matrix3<f64>, r: &Vector3<f64>) -> Matrix6<f64> {
    let mut x = Matrix6::zeros();
    x.fixed_view_mut::<3, 3>(0, 0).copy_from(e);
    x.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-e * skew(r)));
    x.fixed_view_mut::<3, 3>(3, 3).copy_from(e);
    x
}

/// Spatial inertia about the frame origin of a body with mass `m`, centre of
/// mass `c` and rotational inertia `ic` about the centre of mass (all in the
/// same frame): `[ic + m[c]×[c]×ᵀ, m[c]×; m[c]×ᵀ, m 1]`.
pub fn mc_inertia(m: f64, c: &Vector3<f64>, ic: &Matrix3<f64>) -> Matrix6<f64> {
    let cx = skew(c);
    let mut i = Matrix6::zeros();
    i.fixed_view_mut::<3, 3>(0, 0).copy_from(&(ic + m * cx * cx.transpose()));
    i.fixed_view_mut::<3, 3>(0, 3).copy_from(&(m * cx));
    i.fixed_view_mut::<3, 3>(3, 0).copy_from(&(m * cx.transpose()));
    i.fixed_view_mut::<3, 3>(3, 3).copy_from(&(m * Matrix3::identity()));
    i
}

/// Joint model for the serial convention (Featherstone's `jcalc` composed
/// with the tree transform): the motion transform from the parent frame to
/// the child frame at joint value `x`.
///
/// The child frame sits at `origin` (plus `axis·x` if prismatic) in parent
/// coordinates, rotated by `Rot(axis, x)` if revolute.
pub fn parent_to_child(joint: &Joint, x: f64) -> Matrix6<f64> {
    match joint.kind {
        JointKind::Revolute => {
            let rel = Rotation3::from_axis_angle(&Unit::new_normalize(joint.axis), x);
            plux(&rel.matrix().transpose(), &joint.origin)
        }
        JointKind::Prismatic => plux(&Matrix3::identity(), &(joint.origin + joint.axis * x)),
        JointKind::Fixed => plux(&Matrix3::identity(), &joint.origin),
    }
}

/// Motion subspace `S` of a joint in child coordinates: `[a; 0]` (revolute,
/// note `Rot(a, x) a = a`), `[0; a]` (prismatic), `None` (fixed).
pub fn motion_subspace(joint: &Joint) -> Option<Vector6<f64>> {
    let a = joint.axis;
    match joint.kind {
        JointKind::Revolute => Some(Vector6::new(a.x, a.y, a.z, 0.0, 0.0, 0.0)),
        JointKind::Prismatic => Some(Vector6::new(0.0, 0.0, 0.0, a.x, a.y, a.z)),
        JointKind::Fixed => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::random::{random_inertia, random_rotation, random_vector};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn spatial_kinetic_energy_matches_classical() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for _ in 0..20 {
            let b = random_inertia(&mut rng);
            let (w, v_origin) = (random_vector(&mut rng, 2.0), random_vector(&mut rng, 2.0));
            let v = Vector6::new(w.x, w.y, w.z, v_origin.x, v_origin.y, v_origin.z);
            let spatial = 0.5 * (v.transpose() * mc_inertia(b.mass, &b.com, &b.inertia) * v)[0];
            let v_com = v_origin + w.cross(&b.com);
            let classical = 0.5 * b.mass * v_com.norm_squared() + 0.5 * (w.transpose() * b.inertia * w)[0];
            assert!((spatial - classical).abs() < 1e-12);
        }
    }

    #[test]
    fn transforms_compose_and_cross_products_are_dual() {
        let mut rng = ChaCha8Rng::seed_from_u64(8);
        let (e1, r1) = (random_rotation(&mut rng), random_vector(&mut rng, 1.0));
        let (e2, r2) = (random_rotation(&mut rng), random_vector(&mut rng, 1.0));
        // A → B → C equals A → C with E = E2 E1 and r = r1 + E1ᵀ r2.
        let composed = plux(&e2, &r2) * plux(&e1, &r1);
        let direct = plux(&(e2 * e1), &(r1 + e1.transpose() * r2));
        assert!((composed - direct).norm() < 1e-12);
        // X (v × m) = (X v) × (X m).
        let v = Vector6::from_fn(|i, _| (i as f64 * 0.7).sin());
        let m = Vector6::from_fn(|i, _| (i as f64 * 1.3).cos());
        let x = plux(&e1, &r1);
        assert!((x * (crm(&v) * m) - crm(&(x * v)) * (x * m)).norm() < 1e-12);
        assert!((crf(&v) + crm(&v).transpose()).norm() == 0.0);
    }
}
