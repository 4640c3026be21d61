//! The grasp flags shared by `eval` and `simulate` (`--object-mass`, `--mu`)
//! and `eval`'s `"grasp"` JSON (the paper's eqs. 7–8, see `model::grasp`).

use super::Failure;
use modelgen::expr::ExprId;
use modelgen::layout::ParamExpr;
use modelgen::{Layout, Model};
use serde_json::{json, Value};

/// The grasp overrides of a command line.
#[derive(clap::Args, Debug, Clone, Default)]
pub(crate) struct GraspArgs {
    /// The grasped object's mass [kg], in place of the layout's `grasp.mass`
    /// (needs a layout with a `grasp:` key).
    #[arg(long, value_name = "KG", allow_hyphen_values = true)]
    pub(crate) object_mass: Option<String>,
    /// The friction coefficient range MIN,MAX, in place of the layout's
    /// `grasp.mu` (needs a layout with a `grasp:` key).
    #[arg(long, value_name = "MIN,MAX", allow_hyphen_values = true)]
    pub(crate) mu: Option<String>,
}

impl GraspArgs {
    /// Whether any grasp flag is given.
    pub(crate) fn any(&self) -> bool {
        self.object_mass.is_some() || self.mu.is_some()
    }
}

/// `layout` with the flags' mass and friction range in its grasp; an error
/// for a flag on a layout without `grasp:` or a value out of range.
pub(crate) fn apply(layout: &mut Layout, args: &GraspArgs) -> Result<(), Failure> {
    if !args.any() {
        return Ok(());
    }
    let Some(grasp) = &mut layout.grasp else {
        let flag = if args.object_mass.is_some() { "--object-mass" } else { "--mu" };
        return Err(Failure(format!(
            "error: {flag}: the layout `{}` has no `grasp:` key, so it holds no object\n  hint: add a `grasp:` section (mass, stiffness, mu; see docs/layout.md#grasp), e.g. as in generated/layouts/scara.yaml",
            layout.file
        )));
    };
    if let Some(text) = &args.object_mass {
        let m = super::finite::number("object-mass", text)?;
        if m <= 0.0 {
            return Err(Failure(format!(
                "error: --object-mass: expected a positive mass [kg], found {m}\n  hint: the object's mass is positive, e.g. --object-mass 0.3"
            )));
        }
        grasp.mass = ParamExpr::Number(m);
    }
    if let Some(text) = &args.mu {
        let mu = super::finite::numbers("mu", text, 2, "the friction coefficient range MIN,MAX")
            .map_err(|e| Failure(format!("{}\n  hint: write the range as MIN,MAX, e.g. --mu 0.3,0.6", e.0)))?;
        if mu[0] <= 0.0 || mu[1] <= 0.0 {
            return Err(Failure(format!(
                "error: --mu: expected positive friction coefficients, found {},{}\n  hint: with μ ≤ 0 no grip force holds the object; write e.g. --mu 0.3,0.6",
                mu[0], mu[1]
            )));
        }
        if mu[0] > mu[1] {
            return Err(Failure(format!(
                "error: --mu: expected MIN,MAX with MIN ≤ MAX, found min {} > max {}\n  hint: write the smaller coefficient first, e.g. --mu {},{}",
                mu[0], mu[1], mu[1], mu[0]
            )));
        }
        grasp.mu = [ParamExpr::Number(mu[0]), ParamExpr::Number(mu[1])];
    }
    Ok(())
}

/// `eval`'s `"grasp"` object, for a model with grasp terms.
pub(crate) fn json(model: &Model, params: &[f64], eval: &dyn Fn(&[ExprId]) -> Vec<f64>) -> Option<Value> {
    let (g, terms) = (model.layout.grasp.as_ref()?, model.grasp.as_ref()?);
    let one = |id: ExprId| eval(&[id])[0];
    let mut out = json!({
        "point": model.layout.points[g.point].name,
        "mass": g.mass.eval(params),
        "mu": [g.mu[0].eval(params), g.mu[1].eval(params)],
        "stiffness": g.stiffness.eval(params),
        "jaw_axes": g.jaw_axes().iter().map(|a| a.iter().copied().collect::<Vec<f64>>()).collect::<Vec<_>>(),
        "object_acceleration": eval(&terms.object_acceleration),
        "friction_per_jaw": eval(&terms.friction_per_jaw),
        "normal_force_difference": one(terms.normal_force_difference),
        "normal_force_min": one(terms.normal_force_min),
        "normal_force_slip": one(terms.normal_force_slip),
        "squeeze_min": one(terms.squeeze_min),
        "weight": one(terms.weight),
        "joint_torque": eval(&terms.joint_torque),
    });
    if !terms.inverse_dynamics_with_object.is_empty() {
        out.as_object_mut()
            .expect("an object")
            .insert("torque_with_object".into(), json!(eval(&terms.inverse_dynamics_with_object)));
    }
    Some(out)
}
