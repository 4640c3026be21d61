//! Joint limits (the hardware's, not an exercise's range of motion): the
//! position range `[lower, upper]` \[rad or m\], the speed limit `velocity`
//! \[rad/s or m/s\] and the torque or force limit `effort` \[N·m or N\] of a
//! revolute or prismatic module, each optional and each a number or an
//! expression over parameters (so a value per size preset). Checked at every
//! preset: `lower ≤ upper`, `velocity > 0`, `effort > 0`. The URDF export
//! writes them in `<limit>`, `simulate` reports samples beyond them.

use super::checker::Checker;
use super::raw::RawJointLimits;
use super::{JointLimits, ParamExpr};
use crate::error::Result;

/// Reads the `limits:` block at `path`.
pub(super) fn read(ctx: &Checker<'_>, path: &str, raw: &RawJointLimits) -> Result<JointLimits> {
    let scalar = |key: &str, v: &Option<super::raw::Scalar>| {
        v.as_ref().map(|v| ctx.scalar(&format!("{path}.{key}"), v)).transpose()
    };
    let positive = |key: &str, v: &Option<super::raw::Scalar>, hint: &str| {
        v.as_ref().map(|v| ctx.positive(&format!("{path}.{key}"), v, hint)).transpose()
    };
    let limits = JointLimits {
        lower: scalar("lower", &raw.lower)?,
        upper: scalar("upper", &raw.upper)?,
        velocity: positive("velocity", &raw.velocity, "a speed limit is positive [rad/s or m/s]")?,
        effort: positive("effort", &raw.effort, "an effort limit is positive [N·m or N]")?,
    };
    if let (Some(lo), Some(hi)) = (&limits.lower, &limits.upper) {
        for (k, values) in ctx.values.iter().enumerate() {
            let (a, b) = (lo.eval(values), hi.eval(values));
            if a > b {
                return Err(ctx.invalid(
                    &format!("{path}.upper"),
                    "`upper` at least `lower`",
                    format!("lower {a} > upper {b} for size `{}`", ctx.size_names[k]),
                    "swap them, or check the parameter values of that size",
                ));
            }
        }
    }
    Ok(limits)
}

impl JointLimits {
    /// The limits with `f` applied to each expression given.
    pub(super) fn map(&self, f: impl Fn(&ParamExpr) -> ParamExpr) -> JointLimits {
        JointLimits {
            lower: self.lower.as_ref().map(&f),
            upper: self.upper.as_ref().map(&f),
            velocity: self.velocity.as_ref().map(&f),
            effort: self.effort.as_ref().map(&f),
        }
    }
}
