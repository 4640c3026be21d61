//! The linearly implicit step of the simulator (`--integrator implicit`):
//! one-stage Rosenbrock with `γ = ½` (the linearly implicit trapezoidal
//! rule) on the state `x = (q, q̇)`, `ẋ = f(x) = (q̇, q̈(q, q̇))`.
//!
//! # Math
//!
//! With `J = ∂f/∂x = [0 1; A_q A_v]`, `A_q = ∂q̈/∂q`, `A_v = ∂q̈/∂q̇` (the
//! forward-dynamics derivatives, `−M⁻¹ ∂τ/∂x` at `q̈ = q̈(x₀)`), the step
//! solves `(1 − (dt/2) J) Δx = dt f(x₀)`. Eliminating `Δq`:
//!
//! ```text
//! (1 − (dt/2) A_v − (dt²/4) A_q) Δv = dt q̈₀ + (dt²/2) A_q q̇₀
//! q̇₁ = q̇₀ + Δv,   q₁ = q₀ + (dt/2) (q̇₀ + q̇₁)
//! ```
//!
//! # Why this scheme
//!
//! - **A-stable**: a decaying mode `λ` (the smooth Coulomb law's slope
//!   `f_c / (ε M_ii)` near `q̇ = 0` is one, `10⁴ /s` for the wrist at
//!   `ε = 0.01 rad/s`) is multiplied by `(1 + dt λ / 2) / (1 − dt λ / 2)`,
//!   of modulus below 1 for every `dt` — where RK4 needs `|dt λ| < 2.8`.
//! - **Second order** (the Jacobian is exact), one derivative evaluation and
//!   one DOF × DOF solve per step.
//! - **Energy-consistent**: on a linear conservative system it *is* the
//!   trapezoidal rule, which conserves the quadratic energy exactly; in
//!   general the energy balance `ΔE = W_τ + W_Γ − W_f`, with the powers
//!   integrated by the trapezoidal rule over each step, holds to `O(dt²)`.

use nalgebra::{DMatrix, DVector};

/// `(q̈, ∂q̈/∂q, ∂q̈/∂q̇)` at a state.
pub(super) type Linearization = (DVector<f64>, DMatrix<f64>, DMatrix<f64>);

/// One step of length `dt` from `(q, qd)` given the linearization there;
/// `None` when the step's matrix is singular.
pub(super) fn step(
    q: &DVector<f64>,
    qd: &DVector<f64>,
    (qdd, a_q, a_v): &Linearization,
    dt: f64,
) -> Option<(DVector<f64>, DVector<f64>)> {
    let n = q.len();
    let h = dt / 2.0;
    let matrix = DMatrix::identity(n, n) - a_v * h - a_q * (h * h);
    let rhs = qdd * dt + a_q * qd * (dt * h);
    let dv = matrix.lu().solve(&rhs)?;
    let qd_next = qd + dv;
    let q_next = q + (qd + &qd_next) * h;
    Some((q_next, qd_next))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A harmonic oscillator `q̈ = −ω² q`: the step is the trapezoidal rule,
    /// which keeps `½ (q̇² + ω² q²)` to rounding at any step.
    #[test]
    fn a_linear_oscillator_keeps_its_energy() {
        let w2 = 1.0e4;
        let (mut q, mut qd) = (DVector::from_vec(vec![0.3]), DVector::from_vec(vec![-1.0]));
        let energy = |q: &DVector<f64>, qd: &DVector<f64>| 0.5 * (qd[0] * qd[0] + w2 * q[0] * q[0]);
        let e0 = energy(&q, &qd);
        for _ in 0..10_000 {
            let lin = (DVector::from_vec(vec![-w2 * q[0]]), DMatrix::from_element(1, 1, -w2), DMatrix::zeros(1, 1));
            (q, qd) = step(&q, &qd, &lin, 0.01).unwrap();
        }
        assert!((energy(&q, &qd) - e0).abs() < 1e-10 * e0, "{} vs {e0}", energy(&q, &qd));
    }

    /// A stiff decay `q̈ = −k q̇` with `dt k = 100` stays bounded and decays.
    #[test]
    fn a_stiff_decay_is_stable() {
        let k = 1.0e5;
        let (mut q, mut qd) = (DVector::from_vec(vec![0.0]), DVector::from_vec(vec![1.0]));
        for _ in 0..1000 {
            let lin = (DVector::from_vec(vec![-k * qd[0]]), DMatrix::zeros(1, 1), DMatrix::from_element(1, 1, -k));
            (q, qd) = step(&q, &qd, &lin, 1e-3).unwrap();
        }
        assert!(qd[0].abs() < 1e-3 && q[0].is_finite(), "q̇ = {}", qd[0]);
    }
}
