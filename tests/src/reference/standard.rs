//! Inverse dynamics from **standard inertial parameters**: per body its mass
//! `m`, first moment `h = m c` and inertia `I_o` about its **origin**, all in
//! the body frame — the linear parameterization identification works with.
//! Unlike [`super::Inertia`] this admits any values (a first moment without
//! mass, an inertia that is not physical), which is what a regressor column
//! (one parameter set to one, the others zero) needs.
//!
//! * [`Convention::Serial`]: spatial RNEA (Featherstone §5.3) with the spatial
//!   inertia about the origin `[[I_o, S(h)], [S(h)ᵀ, m 1]]` (Featherstone
//!   eq. 2.63 with `m c` written as `h`).
//! * [`Convention::Absolute`]: d'Alembert about each body origin `o`, projected
//!   on the origin's geometric Jacobian: with `h_w = R h`, `I_w = R I_o Rᵀ`,
//!   `F = m (a_o − g) + α × h_w + ω × (ω × h_w)`,
//!   `N_o = h_w × (a_o − g) + I_w α + ω × (I_w ω)`,
//!   `τ = Σ_b J_v,oᵀ F + J_ωᵀ N_o`.

use nalgebra::{DVector, Matrix3, Matrix6, Vector3};

use super::jacobian::geometric_jacobian;
use super::kinematics::body_motions;
use super::rnea::spatial_rnea_with;
use super::rotation::skew;
use super::{Chain, Convention, Point};

/// Standard inertial parameters of one body (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StandardInertia {
    /// Mass \[kg\].
    pub mass: f64,
    /// First moment `m c` about the body origin, body frame \[kg m\].
    pub first_moment: Vector3<f64>,
    /// Inertia about the body origin, body frame \[kg m²\].
    pub inertia: Matrix3<f64>,
}

impl StandardInertia {
    /// All zero.
    pub fn zero() -> Self {
        StandardInertia { mass: 0.0, first_moment: Vector3::zeros(), inertia: Matrix3::zeros() }
    }

    /// From the ten values `[m, h_x, h_y, h_z, I_xx, I_yy, I_zz, I_xy, I_xz, I_yz]`
    /// (`I_xy` the tensor entry).
    pub fn from_ten(v: &[f64]) -> Self {
        let i = Matrix3::new(v[4], v[7], v[8], v[7], v[5], v[9], v[8], v[9], v[6]);
        StandardInertia { mass: v[0], first_moment: Vector3::new(v[1], v[2], v[3]), inertia: i }
    }

    /// The ten values, in [`StandardInertia::from_ten`] order.
    pub fn ten(&self) -> [f64; 10] {
        let (h, i) = (self.first_moment, self.inertia);
        [self.mass, h.x, h.y, h.z, i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)], i[(0, 2)], i[(1, 2)]]
    }

    /// Of a body with mass `m`, centre of mass `c` and inertia `i_c` about
    /// it, seen from a frame parallel to the body's whose origin is `−offset`
    /// from the body origin (the parallel-axis theorem: `h = m (c + offset)`,
    /// `I_o = I_c + m (|d|² 1 − d dᵀ)` with `d = c + offset`).
    pub fn from_com(m: f64, c: &Vector3<f64>, i_c: &Matrix3<f64>, offset: &Vector3<f64>) -> Self {
        let d = c + offset;
        StandardInertia {
            mass: m,
            first_moment: m * d,
            inertia: i_c + m * (Matrix3::identity() * d.norm_squared() - d * d.transpose()),
        }
    }
}

/// `τ = M q̈ + C q̇ + g` for standard parameters `params` (one per body,
/// entry 0 for the ground ignored), either convention.
pub fn standard_rnea(
    chain: &Chain,
    params: &[StandardInertia],
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> DVector<f64> {
    assert_eq!(params.len(), chain.body_count(), "one parameter set per body");
    match chain.convention {
        Convention::Serial => {
            let inertias: Vec<Matrix6<f64>> = params.iter().map(spatial_inertia).collect();
            spatial_rnea_with(chain, &inertias, q, qd, qdd)
        }
        Convention::Absolute => projected(chain, params, q, qd, qdd),
    }
}

/// Spatial inertia about the origin from standard parameters.
fn spatial_inertia(s: &StandardInertia) -> Matrix6<f64> {
    let hx = skew(&s.first_moment);
    let mut i = Matrix6::zeros();
    i.fixed_view_mut::<3, 3>(0, 0).copy_from(&s.inertia);
    i.fixed_view_mut::<3, 3>(0, 3).copy_from(&hx);
    i.fixed_view_mut::<3, 3>(3, 0).copy_from(&hx.transpose());
    i.fixed_view_mut::<3, 3>(3, 3).copy_from(&(s.mass * Matrix3::identity()));
    i
}

fn projected(
    chain: &Chain,
    params: &[StandardInertia],
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> DVector<f64> {
    let motions = body_motions(chain, q, qd, qdd);
    let mut tau = DVector::zeros(chain.dof);
    for (body, m) in motions.iter().enumerate().skip(1) {
        let s = &params[body];
        let j = geometric_jacobian(chain, &Point { body, offset: Vector3::zeros() }, q);
        let hw = m.rotation * s.first_moment;
        let iw = m.rotation * s.inertia * m.rotation.transpose();
        let a = m.acceleration - chain.gravity;
        let force = s.mass * a + m.alpha.cross(&hw) + m.omega.cross(&m.omega.cross(&hw));
        let moment = hw.cross(&a) + iw * m.alpha + m.omega.cross(&(iw * m.omega));
        tau += j.rows(0, 3).transpose() * force + j.rows(3, 3).transpose() * moment;
    }
    tau
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::{random_chain, random_state, rnea};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// Physical parameters written as standard ones give the reference's own
    /// RNEA / projected inverse dynamics, in both conventions.
    #[test]
    fn physical_standard_parameters_match_rnea() {
        let mut rng = ChaCha8Rng::seed_from_u64(31);
        for convention in [Convention::Serial, Convention::Absolute] {
            for _ in 0..20 {
                let chain = random_chain(&mut rng, 5, convention);
                let params: Vec<StandardInertia> = chain
                    .inertias
                    .iter()
                    .map(|i| StandardInertia::from_com(i.mass, &i.com, &i.inertia, &Vector3::zeros()))
                    .collect();
                let (q, qd, qdd) = random_state(&mut rng, chain.dof);
                let want = rnea(&chain, &q, &qd, &qdd);
                let got = standard_rnea(&chain, &params, &q, &qd, &qdd);
                assert!((&got - &want).amax() <= 1e-10 * want.amax().max(1.0), "{convention:?}: {got} vs {want}");
            }
        }
    }
}
