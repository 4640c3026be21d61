//! The derivative keys of `modelgen eval`'s JSON, from the symbolic
//! interpreter (rows = torques or accelerations, columns = coordinates):
//!
//! - `rigid_body_torque_derivatives` and `inverse_dynamics_derivatives`:
//!   `{"dtau_dq": rows, "dtau_dqd": rows}` at the given `q̈`; the latter
//!   (eq. (18) complete) also `"dtau_dforces": {point: DOF rows of 3}`,
//!   `∂τ/∂Γ = −Jᵀ` per interaction point;
//! - with `--tau`: `forward_dynamics_derivatives`
//!   `{"dqdd_dq", "dqdd_dqd", "dqdd_dtau"}` of the complete eq. (18) forward
//!   dynamics that `forward_dynamics` reports, at its q̈ (`∂q̈/∂x = −M⁻¹ ∂τ/∂x`,
//!   `∂q̈/∂τ = M⁻¹`), and `mass_matrix_inverse`.

use super::Failure;
use modelgen::expr::{Env, ExprId};
use modelgen::Model;
use nalgebra::{DMatrix, DVector};
use serde_json::{json, Map, Value};

/// Row-major rows of `m`.
fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

/// Adds the derivative keys to `out` (a model with mass data); `env` is the
/// state of the other keys, `tau` the `--tau` torques.
pub(super) fn insert(model: &Model, env: &Env<'_>, tau: Option<&[f64]>, out: &mut Value) -> Result<(), Failure> {
    let Some(d) = &model.derivatives else { return Ok(()) };
    let n = model.layout.dof();
    let matrix = |env: &Env<'_>, m: &[Vec<ExprId>]| {
        let ids: Vec<ExprId> = m.iter().flatten().copied().collect();
        DMatrix::from_row_slice(m.len(), m.first().map_or(0, Vec::len), &model.pool.eval(&ids, env))
    };
    let o = out.as_object_mut().expect("an object");
    o.insert(
        "rigid_body_torque_derivatives".into(),
        json!({"dtau_dq": rows(&matrix(env, &d.rigid_dq)), "dtau_dqd": rows(&matrix(env, &d.rigid_dqd))}),
    );
    let mut forces = Map::new();
    for (j, per_point) in d.total_dforces.iter().enumerate() {
        let m: Vec<Vec<ExprId>> = per_point.iter().map(|r| r.to_vec()).collect();
        let name = &model.layout.points[model.layout.interaction_points[j]].name;
        forces.insert(name.clone(), json!(rows(&matrix(env, &m))));
    }
    o.insert(
        "inverse_dynamics_derivatives".into(),
        json!({
            "dtau_dq": rows(&matrix(env, &d.total_dq)),
            "dtau_dqd": rows(&matrix(env, &d.total_dqd)),
            "dtau_dforces": forces,
        }),
    );
    let Some(tau) = tau else { return Ok(()) };
    let dyn_ = &model.dynamics;
    let m = matrix(env, &dyn_.mass_matrix);
    let bias = DVector::from_vec(model.pool.eval(&dyn_.bias, env));
    let not_finite = || {
        Failure(
            "error: forward_dynamics_derivatives: the mass matrix or the bias torque is not finite (NaN or infinite)\n  hint: check the --q/--qd/--force values and the --param overrides"
                .into(),
        )
    };
    if !m.iter().chain(bias.iter()).all(|v| v.is_finite()) {
        return Err(not_finite());
    }
    let chol =
        m.cholesky().ok_or_else(|| Failure("error: the mass matrix is not positive definite at this state".into()))?;
    let qdd = chol.solve(&(DVector::from_column_slice(tau) - bias));
    let minv = chol.inverse();
    let at_qdd = Env { qdd: qdd.as_slice(), ..*env };
    let (dq, dqd) = (matrix(&at_qdd, &d.total_dq), matrix(&at_qdd, &d.total_dqd));
    debug_assert_eq!(minv.nrows(), n);
    o.insert(
        "forward_dynamics_derivatives".into(),
        json!({
            "dqdd_dq": rows(&-(&minv * dq)),
            "dqdd_dqd": rows(&-(&minv * dqd)),
            "dqdd_dtau": rows(&minv),
        }),
    );
    o.insert("mass_matrix_inverse".into(), json!(rows(&minv)));
    Ok(())
}
