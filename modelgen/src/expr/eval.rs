//! The numeric interpreter: evaluates expressions in `f64` by one forward pass.

use super::{ExprId, Func, Node, Pool, Var};

/// Values of the atoms: parameters, coordinates, rates and accelerations.
///
/// Missing rates and accelerations read as zero, so positions can be evaluated
/// with `q` alone.
#[derive(Debug, Clone, Copy, Default)]
pub struct Env<'a> {
    /// Parameter values, in layout order.
    pub params: &'a [f64],
    /// Joint coordinates `q` \[rad or m\].
    pub q: &'a [f64],
    /// Joint rates `q̇`.
    pub qd: &'a [f64],
    /// Joint accelerations `q̈`.
    pub qdd: &'a [f64],
    /// External inputs (see [`Var::Ext`]).
    pub ext: &'a [f64],
}

impl Env<'_> {
    fn var(&self, var: Var) -> f64 {
        let at = |v: &[f64], i: u32| v.get(i as usize).copied().unwrap_or(0.0);
        match var {
            Var::Param(i) => at(self.params, i),
            Var::Q(i) => at(self.q, i),
            Var::Qd(i) => at(self.qd, i),
            Var::Qdd(i) => at(self.qdd, i),
            Var::Ext(i) => at(self.ext, i),
        }
    }
}

impl Pool {
    /// Evaluates every root in `roots` under `env`.
    pub fn eval(&self, roots: &[ExprId], env: &Env<'_>) -> Vec<f64> {
        let mut values = vec![0.0; self.len()];
        for id in self.reachable(roots.iter().copied()) {
            let v = |e: ExprId| values[e.index()];
            values[id.index()] = match self.node(id) {
                Node::Const(bits) => f64::from_bits(bits),
                Node::Var(var) => env.var(var),
                Node::Sin(i) => env.var(Var::Q(i)).sin(),
                Node::Cos(i) => env.var(Var::Q(i)).cos(),
                Node::Add(a, b) => v(a) + v(b),
                Node::Mul(a, b) => v(a) * v(b),
                Node::Div(a, b) => v(a) / v(b),
                Node::Call(Func::Sqrt, a) => v(a).sqrt(),
                Node::Call(Func::Tanh, a) => v(a).tanh(),
                Node::Call(Func::Sign, a) => super::sign(v(a)),
            };
        }
        roots.iter().map(|r| values[r.index()]).collect()
    }

    /// Evaluates one expression.
    pub fn eval_one(&self, root: ExprId, env: &Env<'_>) -> f64 {
        self.eval(&[root], env)[0]
    }
}
