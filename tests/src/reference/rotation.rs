//! Elementary rotation helpers: the skew (cross-product) matrix, its inverse
//! `vee`, and Rodrigues' rotation formula.

use nalgebra::{Matrix3, Vector3};

/// The skew-symmetric matrix `[v]×` with `[v]× w = v × w`.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Inverse of [`skew`] applied to the skew-symmetric part of `m`:
/// returns `w` with `[w]× = (m − mᵀ)/2`.
pub fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    0.5 * Vector3::new(m[(2, 1)] - m[(1, 2)], m[(0, 2)] - m[(2, 0)], m[(1, 0)] - m[(0, 1)])
}

/// Rodrigues' formula: rotation by `angle` \[rad\] about the unit vector `axis`
/// (right-hand rule), `R = I + sin θ [a]× + (1 − cos θ) [a]×²`.
pub fn rodrigues(axis: &Vector3<f64>, angle: f64) -> Matrix3<f64> {
    let k = skew(axis);
    Matrix3::identity() + angle.sin() * k + (1.0 - angle.cos()) * k * k
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Unit};

    #[test]
    fn rodrigues_matches_nalgebra_and_vee_inverts_skew() {
        let axis = Vector3::new(0.3, -0.4, 0.866).normalize();
        let ours = rodrigues(&axis, 1.234);
        let theirs = Rotation3::from_axis_angle(&Unit::new_normalize(axis), 1.234);
        assert!((ours - theirs.matrix()).norm() < 1e-14);
        let v = Vector3::new(1.0, -2.0, 3.0);
        assert!((vee(&skew(&v)) - v).norm() < 1e-15);
        assert!((skew(&v) * axis - v.cross(&axis)).norm() < 1e-15);
    }
}
