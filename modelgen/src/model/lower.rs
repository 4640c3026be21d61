//! Layout parameter expressions → expression ids in the pool.

use super::vec3::V3;
use crate::expr::{ExprId, Pool, Var};
use crate::layout::ParamExpr;

/// Lowers a parameter expression into the pool.
pub(crate) fn lower(pool: &mut Pool, e: &ParamExpr) -> ExprId {
    match e {
        ParamExpr::Number(v) => pool.constant(*v),
        ParamExpr::Param(i) => pool.var(Var::Param(*i as u32)),
        ParamExpr::Neg(a) => {
            let a = lower(pool, a);
            pool.neg(a)
        }
        ParamExpr::Add(a, b) | ParamExpr::Sub(a, b) | ParamExpr::Mul(a, b) | ParamExpr::Div(a, b) => {
            let (x, y) = (lower(pool, a), lower(pool, b));
            match e {
                ParamExpr::Add(..) => pool.add(x, y),
                ParamExpr::Sub(..) => pool.sub(x, y),
                ParamExpr::Mul(..) => pool.mul(x, y),
                _ => pool.div(x, y),
            }
        }
    }
}

/// A layout vector of parameter expressions, lowered component by component.
pub(super) fn lower3(pool: &mut Pool, v: &[ParamExpr; 3]) -> V3 {
    [lower(pool, &v[0]), lower(pool, &v[1]), lower(pool, &v[2])]
}
