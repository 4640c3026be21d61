//! One physically consistent standard parameter set that reproduces the
//! identified base parameters: the point nearest the layout's own values
//! (the prior) of the intersection of
//! - the affine set `K_U π = γ` (the identified base parameters), and
//! - the convex set where every body's *pseudo-inertia*
//!   `J = [[Σ, h], [hᵀ, m]]`, `Σ = ∫ r rᵀ dm = ½ tr(I) 1 − I`, is positive
//!   definite (a margin of 1e-9 of the prior mass) — which implies a positive
//!   mass, a centre of mass inside the body's inertia ellipsoid and principal
//!   moments satisfying the triangle inequalities (Wensing, Kim and Slotine
//!   2017) — and every friction coefficient is non-negative,
//!
//! found by Dykstra's alternating projections. Distances are measured in the
//! Frobenius norm of `S J S`, `S = diag(1/L, 1/L, 1/L, 1)` with `L` a length of
//! the body (so masses, first moments over `L` and inertias over `L²` weigh
//! alike), and friction coefficients relative to their prior magnitude. If
//! the two sets do not meet (noisy data can ask for a negative friction), the
//! result is consistent and the largest mismatch of a base parameter, in its
//! standard deviations, is reported.

use nalgebra::{DMatrix, DVector, Matrix4};

const ITERATIONS: usize = 20_000;

/// The unknown standard parameters: which ones, their prior and their geometry.
pub struct Unknowns {
    /// Standard-parameter index of each free body's mass (its ten follow) and
    /// the body's length scale `L` \[m\].
    pub bodies: Vec<(usize, f64)>,
    /// Standard-parameter index of each free friction coefficient and its scale.
    pub friction: Vec<(usize, f64)>,
}

/// The projection's result.
#[derive(Debug, Clone)]
pub struct Consistent {
    /// The free standard parameters (zero elsewhere), full length.
    pub standard: Vec<f64>,
    /// Iterations used.
    pub iterations: usize,
    /// Largest `|K_U π − γ| / σ` over the identified base parameters.
    pub max_deviation: f64,
}

/// Coordinates of one body: the entries of `S J S`, off-diagonals × √2.
fn to_u(p: &[f64], l: f64) -> [f64; 10] {
    let (m, h) = (p[0], [p[1], p[2], p[3]]);
    let (ixx, iyy, izz, ixy, ixz, iyz) = (p[4], p[5], p[6], p[7], p[8], p[9]);
    let half = 0.5 * (ixx + iyy + izz);
    let (sxx, syy, szz) = (half - ixx, half - iyy, half - izz);
    let (sxy, sxz, syz) = (-ixy, -ixz, -iyz);
    let r2 = std::f64::consts::SQRT_2;
    let l2 = l * l;
    [
        sxx / l2,
        syy / l2,
        szz / l2,
        r2 * sxy / l2,
        r2 * sxz / l2,
        r2 * syz / l2,
        r2 * h[0] / l,
        r2 * h[1] / l,
        r2 * h[2] / l,
        m,
    ]
}

fn from_u(u: &[f64], l: f64) -> [f64; 10] {
    let r2 = std::f64::consts::SQRT_2;
    let l2 = l * l;
    let (sxx, syy, szz) = (u[0] * l2, u[1] * l2, u[2] * l2);
    let (sxy, sxz, syz) = (u[3] * l2 / r2, u[4] * l2 / r2, u[5] * l2 / r2);
    [u[9], u[6] * l / r2, u[7] * l / r2, u[8] * l / r2, syy + szz, sxx + szz, sxx + syy, -sxy, -sxz, -syz]
}

fn to_matrix(u: &[f64]) -> Matrix4<f64> {
    let r = std::f64::consts::FRAC_1_SQRT_2;
    Matrix4::new(
        u[0],
        u[3] * r,
        u[4] * r,
        u[6] * r,
        u[3] * r,
        u[1],
        u[5] * r,
        u[7] * r,
        u[4] * r,
        u[5] * r,
        u[2],
        u[8] * r,
        u[6] * r,
        u[7] * r,
        u[8] * r,
        u[9],
    )
}

fn from_matrix(j: &Matrix4<f64>, u: &mut [f64]) {
    let r2 = std::f64::consts::SQRT_2;
    let values = [j[(0, 0)], j[(1, 1)], j[(2, 2)], r2 * j[(0, 1)], r2 * j[(0, 2)], r2 * j[(1, 2)]];
    u[..6].copy_from_slice(&values);
    u[6..].copy_from_slice(&[r2 * j[(0, 3)], r2 * j[(1, 3)], r2 * j[(2, 3)], j[(3, 3)]]);
}

/// The consistent set for identified values `gamma` (standard deviations
/// `sigma`) of the base parameters with rows `k_u` of `K`, nearest `prior`.
pub fn project(k_u: &[Vec<f64>], gamma: &[f64], sigma: &[f64], prior: &[f64], unknowns: &Unknowns) -> Consistent {
    let n_u = 10 * unknowns.bodies.len() + unknowns.friction.len();
    // π = T u, column by column.
    let to_standard = |u: &[f64]| {
        let mut p = vec![0.0; prior.len()];
        for (b, &(start, l)) in unknowns.bodies.iter().enumerate() {
            p[start..start + 10].copy_from_slice(&from_u(&u[10 * b..10 * b + 10], l));
        }
        for (f, &(k, s)) in unknowns.friction.iter().enumerate() {
            p[k] = u[10 * unknowns.bodies.len() + f] * s;
        }
        p
    };
    let mut u0 = vec![0.0; n_u];
    for (b, &(start, l)) in unknowns.bodies.iter().enumerate() {
        u0[10 * b..10 * b + 10].copy_from_slice(&to_u(&prior[start..start + 10], l));
    }
    for (f, &(k, s)) in unknowns.friction.iter().enumerate() {
        u0[10 * unknowns.bodies.len() + f] = prior[k] / s;
    }
    let rows = k_u.len();
    let mut a: DMatrix<f64> = DMatrix::zeros(rows, n_u);
    let mut unit = vec![0.0; n_u];
    for c in 0..n_u {
        unit[c] = 1.0;
        let p = to_standard(&unit);
        for r in 0..rows {
            a[(r, c)] = k_u[r].iter().zip(&p).map(|(x, y)| x * y).sum();
        }
        unit[c] = 0.0;
    }
    let b = DVector::from_column_slice(gamma);
    let gram = (&a * a.transpose()).pseudo_inverse(1e-14).unwrap_or_else(|_| DMatrix::zeros(rows, rows));
    let affine = |x: &DVector<f64>| x - a.transpose() * (&gram * (&a * x - &b));
    let margins: Vec<f64> = unknowns.bodies.iter().map(|&(start, _)| 1e-9 * prior[start].abs().max(1e-6)).collect();
    let cone = |x: &DVector<f64>| {
        let mut y = x.clone();
        for (body, margin) in margins.iter().enumerate() {
            let slice = &mut y.as_mut_slice()[10 * body..10 * body + 10];
            let eigen = to_matrix(slice).symmetric_eigen();
            let clipped = eigen.eigenvalues.map(|l| l.max(*margin));
            let j = eigen.eigenvectors * Matrix4::from_diagonal(&clipped) * eigen.eigenvectors.transpose();
            from_matrix(&j, slice);
        }
        for f in 10 * margins.len()..y.len() {
            y[f] = y[f].max(0.0);
        }
        y
    };
    let mut x = DVector::from_vec(u0);
    let (mut p, mut q) = (DVector::zeros(n_u), DVector::zeros(n_u));
    let mut iterations = 0;
    while iterations < ITERATIONS {
        iterations += 1;
        let y = affine(&(&x + &p));
        p = &x + &p - &y;
        let next = cone(&(&y + &q));
        q = &y + &q - &next;
        let change = (&next - &x).norm();
        x = next;
        if change <= 1e-13 * (1.0 + x.norm()) {
            break;
        }
    }
    let residual = &a * &x - &b;
    let max_deviation = residual.iter().zip(sigma).map(|(r, s)| r.abs() / s.max(1e-300)).fold(0.0, f64::max);
    Consistent { standard: to_standard(x.as_slice()), iterations, max_deviation }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_round_trip() {
        let p = [2.0, 0.1, -0.2, 0.3, 0.05, 0.06, 0.07, 0.001, -0.002, 0.003];
        let back = from_u(&to_u(&p, 0.3), 0.3);
        for a in 0..10 {
            assert!((back[a] - p[a]).abs() < 1e-15, "{a}");
        }
        let mut u = [0.0; 10];
        from_matrix(&to_matrix(&to_u(&p, 0.3)), &mut u);
        assert!(u.iter().zip(to_u(&p, 0.3)).all(|(a, b)| (a - b).abs() < 1e-15));
    }

    #[test]
    fn keeps_a_consistent_answer_and_repairs_an_inconsistent_one() {
        // One body; the data fix only its mass (K = e_0ᵀ).
        let mut k = vec![vec![0.0; 10]];
        k[0][0] = 1.0;
        let prior = [1.0, 0.0, 0.0, -0.1, 0.02, 0.02, 0.001, 0.0, 0.0, 0.0];
        let unknowns = Unknowns { bodies: vec![(0, 0.2)], friction: vec![] };
        let c = project(&k, &[1.5], &[0.01], &prior, &unknowns);
        assert!((c.standard[0] - 1.5).abs() < 1e-9, "{c:?}");
        assert!(c.max_deviation < 1e-6);
        // Asking for a negative mass gives the nearest consistent body and says how far it is.
        let c = project(&k, &[-1.0], &[0.01], &prior, &unknowns);
        assert!(c.standard[0] > 0.0 && c.max_deviation > 10.0, "{c:?}");
    }
}
