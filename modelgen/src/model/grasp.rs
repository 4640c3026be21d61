//! The grasped object of a layout's `grasp:` key — the paper's SCARA example,
//! eqs. (7) and (8), derived here rather than copied (the printed eq. (8) has
//! a zero where the object's mass belongs; see `docs/errata.md`).
//!
//! # Math
//!
//! The object is rigid, held at the grasp point G without slipping and
//! without turning relative to the jaws (the paper's assumptions), so it
//! moves with G: its acceleration is G's, `a_G` (ground frame, from the
//! kinematics). Newton's law for it, written in the jaw frame (x_j the jaw
//! normal, see `layout::grasp`; `R` the body → ground rotation of G's body
//! and `E = [x_j y_j z_j]` the jaw axes in that body's frame):
//!
//! ```text
//! a = Eᵀ Rᵀ a_G,   γ = Eᵀ Rᵀ g            (jaw frame)
//! m a = [N_L − N_R, 2 F_y, 2 F_z]ᵀ + m γ    (eq. 8, every row with m)
//! ```
//!
//! With the jaw frame's z vertical (the SCARA), `m γ = [0, 0, −w]` and this is
//! eq. (8) row by row: `N_L − N_R = m a_x`, `2 F_y = m a_y`,
//! `2 F_z − w = m a_z`. Each jaw supplies the same tangential force
//! `(F_y, F_z)` (the paper's assumption 5, symmetric jaws); Coulomb's law on
//! the less loaded jaw, whose normal force is N, holds the object when
//! `sqrt(F_y² + F_z²) ≤ μ N`; for every μ in `[μ_min, μ_max]` that needs
//!
//! ```text
//! N ≥ N_min = sqrt(F_y² + F_z²) / μ_min,
//! ```
//!
//! and below `sqrt(F_y² + F_z²) / μ_max` the object slips whatever the
//! coefficient. With the contact a linear spring of stiffness k, N_min
//! compresses it by `N_min / k`.
//!
//! Eq. (7), the arm with the object: the jaws push the object with
//! `f = m (a_G − g)` (ground frame), so the object pushes the arm at G with
//! `−f`, and by eq. (18) (`τ = … − Σ Jᵀ Γ`) the joints need the extra torque
//! `J_Gᵀ f = J_Gᵀ m (a_G − g)` — the paper's `T − Jᵀ f_ext = M q̈ + H` with
//! `f_ext = f`. The object's own rotational inertia is neglected (a point
//! mass at G), as the paper's three-DOF object model does.

use super::Model;
use crate::expr::ExprId;
use crate::model::lower::lower;

/// The grasp quantities of a layout with a `grasp:` key, as expressions in
/// `q, q̇, q̈` and the parameters (see the module docs for the math).
#[derive(Debug, Clone)]
pub struct GraspTerms {
    /// The object's acceleration \[m/s²\] in the jaw frame (x = jaw normal).
    pub object_acceleration: [ExprId; 3],
    /// The tangential force each jaw supplies, `[F_y, F_z]` \[N\], jaw frame.
    pub friction_per_jaw: [ExprId; 2],
    /// `N_L − N_R` \[N\]: how much harder the left jaw pushes than the right.
    pub normal_force_difference: ExprId,
    /// `N_min = sqrt(F_y² + F_z²) / μ_min` \[N\]: the least normal force on
    /// the less loaded jaw that holds the object for every μ in the range.
    pub normal_force_min: ExprId,
    /// `sqrt(F_y² + F_z²) / μ_max` \[N\]: below it the object slips for every μ.
    pub normal_force_slip: ExprId,
    /// `N_min / k` \[m\]: the contact compression that N_min needs.
    pub squeeze_min: ExprId,
    /// `J_Gᵀ m (a_G − g)`: the joint torques the object's load adds (eq. 7).
    pub joint_torque: Vec<ExprId>,
    /// The object's weight `w = m |g|` \[N\].
    pub weight: ExprId,
    /// Eq. (18)'s τ plus [`GraspTerms::joint_torque`]: the arm's inverse
    /// dynamics holding the object (empty for a layout without mass data).
    pub inverse_dynamics_with_object: Vec<ExprId>,
}

/// The grasp terms of `model`, or `None` for a layout without `grasp:`.
pub(super) fn derive(model: &mut Model) -> Option<GraspTerms> {
    let grasp = model.layout.grasp.clone()?;
    let p = &mut model.pool;
    let g_point = &model.points[grasp.point];
    let body = model.layout.points[grasp.point].body;
    let rotation = model.bodies[body].rotation;
    let axes = grasp.jaw_axes();
    // Jaw-frame components: v_k = e_k · (Rᵀ v) = Σ_r (R e_k)_r v_r.
    let jaw_axes_ground: Vec<[ExprId; 3]> = axes
        .iter()
        .map(|e| {
            std::array::from_fn(|r| {
                let mut s = p.zero();
                for c in 0..3 {
                    let w = p.constant(e[c]);
                    let t = p.mul(rotation[r][c], w);
                    s = p.add(s, t);
                }
                s
            })
        })
        .collect();
    let in_jaw = |p: &mut crate::expr::Pool, v: [ExprId; 3]| -> [ExprId; 3] {
        std::array::from_fn(|k| {
            let mut s = p.zero();
            for r in 0..3 {
                let t = p.mul(jaw_axes_ground[k][r], v[r]);
                s = p.add(s, t);
            }
            s
        })
    };
    let m = lower(p, &grasp.mass);
    let a = in_jaw(p, g_point.acceleration);
    let gravity = model.gravity;
    let gamma = in_jaw(p, gravity);
    // m (a − γ): the jaws' total force on the object, jaw frame.
    let force: [ExprId; 3] = std::array::from_fn(|k| {
        let d = p.sub(a[k], gamma[k]);
        p.mul(m, d)
    });
    let half = p.constant(0.5);
    let friction_per_jaw = [p.mul(half, force[1]), p.mul(half, force[2])];
    let squares = {
        let (y, z) = (p.mul(friction_per_jaw[0], friction_per_jaw[0]), p.mul(friction_per_jaw[1], friction_per_jaw[1]));
        p.add(y, z)
    };
    let tangential = p.sqrt(squares);
    let (mu_min, mu_max) = (lower(p, &grasp.mu[0]), lower(p, &grasp.mu[1]));
    let normal_force_min = p.div(tangential, mu_min);
    let normal_force_slip = p.div(tangential, mu_max);
    let stiffness = lower(p, &grasp.stiffness);
    let squeeze_min = p.div(normal_force_min, stiffness);
    // J_Gᵀ m (a_G − g), ground frame.
    let f_ground: [ExprId; 3] = std::array::from_fn(|r| {
        let d = p.sub(g_point.acceleration[r], gravity[r]);
        p.mul(m, d)
    });
    let joint_torque: Vec<ExprId> = model.linear_jacobians[grasp.point]
        .iter()
        .map(|column| {
            let mut s = p.zero();
            for r in 0..3 {
                let t = p.mul(column[r], f_ground[r]);
                s = p.add(s, t);
            }
            s
        })
        .collect();
    let g2 = {
        let mut s = p.zero();
        for g in gravity {
            let t = p.mul(g, g);
            s = p.add(s, t);
        }
        s
    };
    let g_norm = p.sqrt(g2);
    let weight = p.mul(m, g_norm);
    let inverse_dynamics_with_object = if model.layout.inertias.is_empty() {
        Vec::new()
    } else {
        model.dynamics.total.iter().zip(&joint_torque).map(|(&t, &l)| p.add(t, l)).collect()
    };
    Some(GraspTerms {
        object_acceleration: a,
        friction_per_jaw,
        normal_force_difference: force[0],
        normal_force_min,
        normal_force_slip,
        squeeze_min,
        joint_torque,
        weight,
        inverse_dynamics_with_object,
    })
}

#[cfg(test)]
mod tests {
    use crate::expr::Env;
    use crate::{Layout, Model};

    /// `inverse_dynamics_with_object` (eq. 18 plus `J_Gᵀ m (a_G − g)`) is the
    /// inverse dynamics of the arm with the object lumped into the grasp
    /// point's body as a point mass ([`Layout::with_grasped_object`], what
    /// `simulate` runs): the two ways of writing eq. (7) agree.
    #[test]
    fn the_load_is_the_object_as_a_point_mass() {
        let text = include_str!("../../../generated/layouts/scara.yaml");
        let layout = Layout::from_yaml(text, "scara.yaml").unwrap();
        let model = Model::new(&layout);
        let carried = Model::new(&layout.with_grasped_object());
        let terms = model.grasp.as_ref().unwrap();
        let params = layout.parameter_values(0);
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
        };
        for _ in 0..200 {
            let v = |next: &mut dyn FnMut() -> f64| (0..layout.dof()).map(|_| next()).collect::<Vec<f64>>();
            let (q, qd, qdd) = (v(&mut next), v(&mut next), v(&mut next));
            let ext: Vec<f64> = (0..model.dynamics.externals.len()).map(|_| next()).collect();
            let env = Env { params: &params, q: &q, qd: &qd, qdd: &qdd, ext: &ext };
            let got = model.pool.eval(&terms.inverse_dynamics_with_object, &env);
            let want = carried.pool.eval(&carried.dynamics.total, &env);
            for (a, b) in got.iter().zip(&want) {
                assert!((a - b).abs() <= 1e-12 * (1.0 + b.abs()), "{got:?} vs {want:?} at q = {q:?}");
            }
        }
    }
}
