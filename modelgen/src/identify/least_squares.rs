//! Ordinary and weighted least squares on the stacked base regressor, with
//! standard deviations, the condition number and a test for directions the
//! data do not excite.
//!
//! Rows are stacked sample by sample, coordinate within sample. The columns
//! are first scaled by a typical magnitude of each unknown (so a column of a
//! small inertia and one of a mass weigh alike); the solve is a Householder
//! QR of the scaled matrix augmented with the right-hand side, then an SVD of
//! the small triangular factor: its singular values give the scaled
//! condition number, the unexcited directions and the covariance
//! `σ² V S⁻² Vᵀ` without forming the normal equations.
//!
//! Weighted least squares (the default result) estimates each coordinate's
//! noise `σ_j` from the ordinary residuals, `σ_j² = ‖ρ_j‖² / (n − p / DOF)`,
//! and repeats the solve with its rows divided by `σ_j` (Gautier and Poignet
//! 2001).
//!
//! The residuals of filtered samples are not quite independent: the
//! standard deviations are multiplied by `√((1 + r) / (1 − r))`, `r` the
//! lag-one autocorrelation of the weighted residuals along time (clipped to
//! [0, 0.9]), the variance inflation of a first-order autoregressive noise.

use nalgebra::{DMatrix, DVector};

/// Directions with a singular value below this fraction of the largest are
/// numerically absent.
const SINGULAR: f64 = 1e-10;
/// Directions whose standard deviation (in units of the unknowns' typical
/// magnitudes) exceeds this are not excited by the data.
const UNEXCITED_STD: f64 = 10.0;

/// The result of one solve.
#[derive(Debug, Clone)]
pub struct Fit {
    /// The estimate of each unknown.
    pub value: Vec<f64>,
    /// Its standard deviation.
    pub std_dev: Vec<f64>,
    /// Residual RMS per coordinate (unweighted, in the torque's unit).
    pub residual_rms: Vec<f64>,
    /// The noise estimate per coordinate used as weight (1 for OLS).
    pub sigma: Vec<f64>,
    /// Unknowns that span directions the data do not excite (empty when all are).
    pub unexcited: Vec<usize>,
    /// Condition number of the scaled stacked matrix.
    pub scaled_condition: f64,
    /// `F` with `½ ‖F (x − x̂)‖²` the least-squares cost of moving the
    /// estimate to `x`, in standard deviations (`Fᵀ F` is the inverse covariance).
    pub information: DMatrix<f64>,
    /// The lag-one autocorrelation `r` of the residuals used for the inflation.
    pub autocorrelation: f64,
}

/// Solves `a x = y` for the stacked `a` (`rows × p`, `dof` rows per sample)
/// with unknowns of typical magnitudes `scale`, by ordinary then weighted
/// least squares (see the module docs); returns (OLS, WLS).
pub fn solve(a: &DMatrix<f64>, y: &DVector<f64>, dof: usize, scale: &[f64]) -> (Fit, Fit) {
    let ols = weighted(a, y, dof, scale, &vec![1.0; dof]);
    let samples = a.nrows() / dof;
    let p = a.ncols() as f64;
    let dof_per_coordinate = (samples as f64 - p / dof as f64).max(1.0);
    let residual = y - a * DVector::from_column_slice(&ols.value);
    let sigma: Vec<f64> = (0..dof)
        .map(|j| {
            let ss: f64 = (0..samples).map(|k| residual[k * dof + j].powi(2)).sum();
            (ss / dof_per_coordinate).sqrt()
        })
        .collect();
    let floor = sigma.iter().cloned().fold(0.0, f64::max) * 1e-6;
    let sigma: Vec<f64> = sigma.iter().map(|s| if *s > floor && *s > 0.0 { *s } else { floor.max(1e-300) }).collect();
    let wls = weighted(a, y, dof, scale, &sigma);
    (ols, wls)
}

/// The condition number (largest over smallest singular value) of `a` as it is.
pub fn condition_number(a: &DMatrix<f64>) -> f64 {
    let s = triangular(a).singular_values();
    let max = s.max();
    let min = s.min();
    if min > 0.0 {
        max / min
    } else {
        f64::INFINITY
    }
}

/// The `p × p` triangular factor of a Householder QR of `a` (fewer rows: `a` itself).
fn triangular(a: &DMatrix<f64>) -> DMatrix<f64> {
    if a.nrows() <= a.ncols() {
        return a.clone();
    }
    a.clone().qr().r()
}

fn weighted(a: &DMatrix<f64>, y: &DVector<f64>, dof: usize, scale: &[f64], sigma: &[f64]) -> Fit {
    let (rows, p) = a.shape();
    let mut m = DMatrix::zeros(rows, p + 1);
    for i in 0..rows {
        let w = 1.0 / sigma[i % dof];
        for c in 0..p {
            m[(i, c)] = a[(i, c)] * scale[c] * w;
        }
        m[(i, p)] = y[i] * w;
    }
    let r = triangular(&m);
    let rhs = DVector::from_fn(p, |i, _| r[(i, p)]);
    let rss_weighted = if r.nrows() > p { r[(p, p)].powi(2) } else { 0.0 };
    let svd = r.view((0, 0), (p, p)).into_owned().svd(true, true);
    let (u, vt) = (svd.u.expect("U"), svd.v_t.expect("Vᵀ"));
    let s = &svd.singular_values;
    let max = s.max();
    let utb = u.transpose() * rhs;
    let mut z = DVector::zeros(p);
    for i in 0..p {
        if s[i] > SINGULAR * max {
            z += vt.row(i).transpose() * (utb[i] / s[i]);
        }
    }
    let variance = rss_weighted / ((rows as f64 - p as f64).max(1.0));
    let mut std_dev = vec![0.0; p];
    // Each unknown's share of the unexcited subspace: the length of its row
    // of the unexcited right singular vectors (1 for a column of zeros).
    let mut share = vec![0.0; p];
    for i in 0..p {
        let direction_std = if s[i] > SINGULAR * max { variance.sqrt() / s[i] } else { f64::INFINITY };
        if direction_std > UNEXCITED_STD {
            for c in 0..p {
                share[c] += vt[(i, c)].powi(2);
            }
        }
        for c in 0..p {
            std_dev[c] +=
                if s[i] > SINGULAR * max { (vt[(i, c)] * variance.sqrt() / s[i]).powi(2) } else { f64::INFINITY };
        }
    }
    let unexcited: Vec<usize> = (0..p).filter(|&c| share[c] >= 0.1).collect();
    let value: Vec<f64> = (0..p).map(|c| z[c] * scale[c]).collect();
    let residual = y - a * DVector::from_column_slice(&value);
    let samples = rows / dof;
    let autocorrelation = lag_one(&residual, dof, sigma);
    let inflation = ((1.0 + autocorrelation) / (1.0 - autocorrelation)).sqrt();
    let std_dev: Vec<f64> = (0..p).map(|c| std_dev[c].sqrt() * scale[c] * inflation).collect();
    let deviation = variance.sqrt() * inflation;
    let information = DMatrix::from_fn(p, p, |i, c| {
        if s[i] > SINGULAR * max && deviation > 0.0 {
            s[i] * vt[(i, c)] / scale[c] / deviation
        } else {
            0.0
        }
    });
    let residual_rms = (0..dof)
        .map(|j| ((0..samples).map(|k| residual[k * dof + j].powi(2)).sum::<f64>() / samples as f64).sqrt())
        .collect();
    let min = s.min();
    Fit {
        value,
        std_dev,
        residual_rms,
        sigma: sigma.to_vec(),
        unexcited,
        scaled_condition: if min > 0.0 { max / min } else { f64::INFINITY },
        information,
        autocorrelation,
    }
}

/// The lag-one autocorrelation of `residual` (stacked `dof` per sample, each
/// coordinate divided by its `sigma`) along time, clipped to [0, 0.9].
fn lag_one(residual: &DVector<f64>, dof: usize, sigma: &[f64]) -> f64 {
    let samples = residual.len() / dof;
    let (mut lagged, mut square) = (0.0, 0.0);
    for j in 0..dof {
        let e = |k: usize| residual[k * dof + j] / sigma[j];
        for k in 0..samples {
            square += e(k) * e(k);
            if k + 1 < samples {
                lagged += e(k) * e(k + 1);
            }
        }
    }
    if square > 0.0 {
        (lagged / square).clamp(0.0, 0.9)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_a_line_and_its_uncertainty() {
        // y = 2 x0 + 3 x1 + noise of a known size, two "coordinates".
        let n = 400;
        let a =
            DMatrix::from_fn(2 * n, 2, |i, c| if c == 0 { (i as f64 * 0.37).sin() } else { (i as f64 * 0.11).cos() });
        let noise = |i: usize| 0.01 * ((i as f64 * 12.9898).sin() * 43758.5453).fract();
        let y = DVector::from_fn(2 * n, |i, _| 2.0 * a[(i, 0)] + 3.0 * a[(i, 1)] + noise(i));
        let (ols, wls) = solve(&a, &y, 2, &[1.0, 1.0]);
        for fit in [&ols, &wls] {
            assert!((fit.value[0] - 2.0).abs() < 4.0 * fit.std_dev[0] + 1e-3, "{fit:?}");
            assert!((fit.value[1] - 3.0).abs() < 4.0 * fit.std_dev[1] + 1e-3, "{fit:?}");
            assert!(fit.unexcited.is_empty());
        }
    }

    #[test]
    fn names_what_the_data_do_not_excite() {
        let n = 100;
        // Column 2 is column 0 again: only their sum is seen.
        let a = DMatrix::from_fn(n, 3, |i, c| match c {
            0 | 2 => (i as f64).sin(),
            _ => (i as f64 * 0.3).cos(),
        });
        let y = DVector::from_fn(n, |i, _| a[(i, 0)] + a[(i, 1)]);
        let (_, wls) = solve(&a, &y, 1, &[1.0, 1.0, 1.0]);
        assert_eq!(wls.unexcited, vec![0, 2]);
        assert!(condition_number(&a) > 1e10);
    }
}
