//! One physically consistent standard parameter set for the identified base
//! parameters. *Consistent* means every body's pseudo-inertia
//! `J = [[Σ, h], [hᵀ, m]]`, `Σ = ∫ r rᵀ dm = ½ tr(I) 1 − I`, is positive
//! definite (a margin of 1e-9 of the prior mass) — which implies a positive
//! mass, a centre of mass inside the body's inertia ellipsoid and principal
//! moments satisfying the triangle inequalities (Wensing, Kim and Slotine
//! 2017) — and every friction coefficient is non-negative.
//!
//! Noisy data can ask for an inconsistent body (a light body's first moment
//! beyond what its mass allows), so the base parameters are not imposed
//! exactly: the set minimizes the weighted least-squares cost of moving the
//! base parameters away from their estimate, `½ ‖F (K_U π − γ̂)‖²` (`FᵀF` the
//! inverse covariance), plus a very small pull towards the layout's values
//! that only chooses among sets the data cannot tell apart, over the
//! consistent set — a convex problem solved by ADMM (Boyd et al. 2011) with
//! exact projections onto the consistent set (eigenvalues of each body's
//! `S J S` clipped, friction clipped at zero). `S = diag(1/L, 1/L, 1/L, 1)`
//! with `L` a length of the body, so masses, first moments over `L` and
//! inertias over `L²` weigh alike in the pull.

use nalgebra::{DMatrix, DVector, Matrix4};

const ITERATIONS: usize = 20_000;
/// Relative stopping tolerance of the splitting.
const TOLERANCE: f64 = 1e-8;
/// Weight of the distance to the layout's values against the fit (relative
/// to the largest curvature of the fit): it only chooses among parameter
/// sets the data cannot tell apart.
const PRIOR_WEIGHT: f64 = 1e-9;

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
    /// Whether the splitting met its tolerance (else it stopped at its
    /// iteration limit: the set is consistent, its distance a little high).
    pub converged: bool,
    /// Largest `|K_U π − γ| / σ` over the identified base parameters.
    pub max_deviation: f64,
    /// `‖F (K_U π − γ)‖`: the distance from the fit in its own uncertainty
    /// (about √(number of base parameters) for the truth).
    pub distance: f64,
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
/// `sigma`, information factor `information`, see
/// `least_squares::Fit::information`) of the base parameters with rows `k_u`
/// of `K`, nearest `prior` among equally good fits.
pub fn project(
    k_u: &[Vec<f64>],
    gamma: &[f64],
    sigma: &[f64],
    information: &DMatrix<f64>,
    prior: &[f64],
    unknowns: &Unknowns,
) -> Consistent {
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
    // γ(u) = A u.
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
    let fa = information * &a;
    let fb = information * DVector::from_column_slice(gamma);
    let u0 = DVector::from_vec(u0);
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
    let gram = fa.transpose() * &fa;
    let scale = gram.diagonal().max().max(1.0);
    let prior_weight = PRIOR_WEIGHT * scale;
    let linear = fa.transpose() * &fb + &u0 * prior_weight;
    let mut rho = scale.sqrt();
    let factor = |rho: f64| {
        let mut h = gram.clone();
        for i in 0..n_u {
            h[(i, i)] += prior_weight + rho;
        }
        h.cholesky().expect("a positive definite system")
    };
    let mut solver = factor(rho);
    let mut z = cone(&u0);
    let mut w = DVector::zeros(n_u);
    let mut iterations = 0;
    let mut converged = false;
    while iterations < ITERATIONS {
        iterations += 1;
        let u = solver.solve(&(&linear + (&z - &w) * rho));
        let previous = z.clone();
        z = cone(&(&u + &w));
        w += &u - &z;
        let primal = (&u - &z).norm();
        let dual = rho * (&z - &previous).norm();
        let size = 1.0 + z.norm();
        if primal <= TOLERANCE * size && dual <= TOLERANCE * size * rho.max(1.0) {
            converged = true;
            break;
        }
        // Residual balancing (Boyd et al. 2011, §3.4.1).
        if primal > 10.0 * dual || dual > 10.0 * primal {
            let change = if primal > dual { 2.0 } else { 0.5 };
            rho *= change;
            w /= change;
            solver = factor(rho);
        }
    }
    let gamma_z = &a * &z;
    let max_deviation =
        gamma_z.iter().zip(gamma).zip(sigma).map(|((g, e), s)| (g - e).abs() / s.max(1e-300)).fold(0.0, f64::max);
    let distance = (&fa * &z - &fb).norm();
    Consistent { standard: to_standard(z.as_slice()), iterations, converged, max_deviation, distance }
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
        let information = DMatrix::from_element(1, 1, 100.0);
        let c = project(&k, &[1.5], &[0.01], &information, &prior, &unknowns);
        assert!((c.standard[0] - 1.5).abs() < 1e-6, "{c:?}");
        assert!(c.max_deviation < 1e-6);
        // Asking for a negative mass gives the nearest consistent body and says how far it is.
        let c = project(&k, &[-1.0], &[0.01], &information, &prior, &unknowns);
        assert!(c.standard[0] > 0.0 && c.standard[0] < 1e-6 && c.max_deviation > 10.0, "{c:?}");
    }
}
