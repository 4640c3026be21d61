//! The regressor keys of `modelgen eval`'s JSON: `standard_parameters`
//! (`[{name, value}]`), `regressor` (DOF rows of N_STANDARD), `base_parameters`
//! (`[{name, value, expression}]`, the expression in the standard parameters'
//! names, as `show --quantity base-parameters` prints it) and `base_regressor` (DOF rows of N_BASE), for a model with a regressor.

use modelgen::expr::{ExprId, TextStyle};
use modelgen::model::base_parameter_formula;
use modelgen::Model;
use serde_json::{json, Value};

/// Adds the regressor keys to `out` (nothing without a regressor).
pub(super) fn insert(model: &Model, eval: &dyn Fn(&[ExprId]) -> Vec<f64>, out: &mut Value) {
    let Some(reg) = &model.regressor else { return };
    let rows = |m: &[Vec<ExprId>]| m.iter().map(|r| eval(r)).collect::<Vec<_>>();
    let standard: Vec<Value> =
        reg.names.iter().zip(eval(&reg.values)).map(|(n, v)| json!({"name": n, "value": v})).collect();
    let base = &reg.base;
    let base_parameters: Vec<Value> = base
        .names
        .iter()
        .zip(eval(&base.values))
        .enumerate()
        .map(|(j, (n, v))| json!({"name": n, "value": v, "expression": base_parameter_formula(model, j, TextStyle::Text)}))
        .collect();
    let o = out.as_object_mut().expect("an object");
    o.insert("standard_parameters".into(), json!(standard));
    o.insert("regressor".into(), json!(rows(&reg.rows)));
    o.insert("base_parameters".into(), json!(base_parameters));
    o.insert("base_regressor".into(), json!(rows(&base.rows)));
}
