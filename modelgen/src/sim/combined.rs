//! The combined (hybrid) dynamics of the paper's problem 3 on numeric values
//! of `M` and the bias `b` (τ at q̈ = 0): with `T` the joints whose torque is
//! given and `A` the others (acceleration given),
//! `M_TT q̈_T = τ_T − b_T − M_TA q̈_A`, then `τ_A = M_A· q̈ + b_A`; only the
//! `T` block is factored. Used by `modelgen eval --torque-joints` and by
//! `simulate --passive`'s computed-torque controller.

use nalgebra::{DMatrix, DVector};

/// `(q̈, τ)`, full vectors (the given entries copied), or `None` when the
/// `T` block of `m` is not positive definite. `given_torque[i]` selects
/// `tau[i]` as given, else `qdd[i]`.
pub fn solve(
    m: &DMatrix<f64>,
    bias: &DVector<f64>,
    given_torque: &[bool],
    tau: &[f64],
    qdd: &[f64],
) -> Option<(DVector<f64>, DVector<f64>)> {
    let n = given_torque.len();
    let free: Vec<usize> = (0..n).filter(|&i| given_torque[i]).collect();
    let mut acceleration = DVector::from_fn(n, |i, _| if given_torque[i] { 0.0 } else { qdd[i] });
    if !free.is_empty() {
        let k = free.len();
        let block = DMatrix::from_fn(k, k, |r, c| m[(free[r], free[c])]);
        let rhs = DVector::from_fn(k, |r, _| {
            let i = free[r];
            tau[i] - bias[i] - (0..n).filter(|&j| !given_torque[j]).map(|j| m[(i, j)] * acceleration[j]).sum::<f64>()
        });
        let solved = block.cholesky()?.solve(&rhs);
        for (r, &i) in free.iter().enumerate() {
            acceleration[i] = solved[r];
        }
    }
    let mut torque = m * &acceleration + bias;
    for &i in &free {
        torque[i] = tau[i];
    }
    Some((acceleration, torque))
}
