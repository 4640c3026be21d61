//! The stacked base regressor of a trajectory and its condition number.
//!
//! `W` stacks `Y_B(q(t_j), q̇(t_j), q̈(t_j))` (DOF × N_BASE each, the model's
//! `regressor.base.rows`, evaluated through a compiled [`Tape`]) over the
//! instants `t_j`. Its condition number `σ_max / σ_min` is what the
//! identification's least squares amplifies noise by. [`condition_number`]
//! takes it from the singular values (what is reported); the optimizer uses
//! the cheaper [`Stack::log_condition`] from the eigenvalues of `Wᵀ W`.

use super::fourier::Fourier;
use crate::expr::{Env, Tape};
use crate::model::Model;
use nalgebra::DMatrix;

/// The base regressor of a model, compiled, at one parameter vector.
pub struct Stack {
    tape: Tape,
    params: Vec<f64>,
    dof: usize,
    columns: usize,
    buffer: Vec<f64>,
}

impl Stack {
    /// The compiled base regressor of `model` at `params`; `None` when the
    /// model has no regressor (no mass data) or no base parameter.
    pub fn new(model: &Model, params: Vec<f64>) -> Option<Stack> {
        let base = &model.regressor.as_ref()?.base;
        if base.is_empty() {
            return None;
        }
        let roots: Vec<_> = base.rows.iter().flatten().copied().collect();
        let tape = Tape::new(&model.pool, &roots);
        let dof = model.layout.dof();
        Some(Stack { tape, params, dof, columns: base.len(), buffer: vec![0.0; roots.len()] })
    }

    /// N_BASE, the number of columns.
    pub fn columns(&self) -> usize {
        self.columns
    }

    /// `W`, stacked over `times` \[s\] (rows `j·DOF + i`).
    pub fn matrix(&mut self, trajectory: &Fourier, times: &[f64]) -> DMatrix<f64> {
        let (dof, n) = (self.dof, self.columns);
        let mut w = DMatrix::zeros(times.len() * dof, n);
        let ext: [f64; 0] = [];
        for (j, &t) in times.iter().enumerate() {
            let (q, qd, qdd) = trajectory.eval(t);
            let env = Env { params: &self.params, q: &q, qd: &qd, qdd: &qdd, ext: &ext };
            self.tape.eval_into(&env, &mut self.buffer);
            for i in 0..dof {
                for k in 0..n {
                    w[(j * dof + i, k)] = self.buffer[i * n + k];
                }
            }
        }
        w
    }

    /// `ln(σ_max / σ_min)` of `W` from the eigenvalues of `Wᵀ W`, accumulated
    /// row by row (its lower triangle, skipping the regressor's structural
    /// zeros); a rank deficiency (or a non-finite entry) gives a large finite
    /// value, so an optimizer can still compare candidates.
    pub fn log_condition(&mut self, trajectory: &Fourier, times: &[f64]) -> f64 {
        let n = self.columns;
        let mut gram = DMatrix::<f64>::zeros(n, n);
        let g = gram.as_mut_slice();
        let ext: [f64; 0] = [];
        for &t in times {
            let (q, qd, qdd) = trajectory.eval(t);
            let env = Env { params: &self.params, q: &q, qd: &qd, qdd: &qdd, ext: &ext };
            self.tape.eval_into(&env, &mut self.buffer);
            if self.buffer.iter().any(|v| !v.is_finite()) {
                return f64::MAX;
            }
            for row in self.buffer.chunks_exact(n) {
                for (k, &rk) in row.iter().enumerate() {
                    if rk != 0.0 {
                        // Column k (column-major), rows k.. : the lower triangle.
                        for (gl, &rl) in g[k * n + k..(k + 1) * n].iter_mut().zip(&row[k..]) {
                            *gl += rk * rl;
                        }
                    }
                }
            }
        }
        // Reads only the lower triangle.
        let eigen = gram.symmetric_eigenvalues();
        let max = eigen.max();
        let min = eigen.min();
        if max.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return f64::MAX;
        }
        // Below ε² λ_max the smallest eigenvalue is rounding noise: a rank
        // deficiency, ranked by how far off (ln(1e16) ≈ 36.8).
        let floor = max * 1e-32;
        0.5 * (max.ln() - min.max(floor).ln())
    }
}

/// `σ_max / σ_min` of `w` from its singular values (∞ when rank-deficient).
pub fn condition_number(w: &DMatrix<f64>) -> f64 {
    let s = w.singular_values();
    let (max, min) = (s.max(), s.min());
    if min > 0.0 {
        max / min
    } else {
        f64::INFINITY
    }
}

/// Numeric rank of `w` (singular values above `max(rows, cols) · ε · σ_max`).
pub fn rank(w: &DMatrix<f64>) -> usize {
    let s = w.singular_values();
    let tol = s.max() * w.nrows().max(w.ncols()) as f64 * f64::EPSILON;
    s.iter().filter(|&&v| v > tol).count()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::excite::fourier::Series;

    #[test]
    fn the_gram_objective_is_the_log_of_the_condition_number() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated/layouts/scara.yaml");
        let layout = crate::Layout::from_file(path).unwrap();
        let model = Model::new(&layout);
        let mut stack = Stack::new(&model, layout.parameter_values(layout.default_size)).unwrap();
        let series = |k: f64| Series::at_rest(0.1 * k, &[0.3 * k, -0.2], &[0.1, 0.2 * k]);
        let trajectory = Fourier { period: 2.0, series: (1..=4).map(|k| series(k as f64)).collect() };
        let times: Vec<f64> = (0..30).map(|j| j as f64 / 15.0).collect();
        let direct = condition_number(&stack.matrix(&trajectory, &times)).ln();
        let gram = stack.log_condition(&trajectory, &times);
        assert!((direct - gram).abs() < 1e-6, "{direct} vs {gram}");
        assert_eq!(rank(&stack.matrix(&trajectory, &times)), stack.columns());
    }
}
