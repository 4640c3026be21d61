//! A compiled evaluator: the nodes reachable from a fixed set of roots,
//! flattened once into a straight-line tape of `f64` operations, so repeated
//! numeric evaluation (simulation, the CLI) costs no graph walk and no
//! allocation per call.

use super::eval::Env;
use super::{sign, ExprId, Func, Node, Pool, Var};

#[derive(Debug, Clone, Copy)]
enum Op {
    Const(f64),
    Var(Var),
    Sin(u32),
    Cos(u32),
    Add(u32, u32),
    Mul(u32, u32),
    Div(u32, u32),
    Call(Func, u32),
}

/// Straight-line evaluation of fixed roots; see the module documentation.
#[derive(Debug, Clone)]
pub struct Tape {
    ops: Vec<Op>,
    roots: Vec<u32>,
    slots: Vec<f64>,
}

impl Tape {
    /// Compiles `roots` of `pool`.
    pub fn new(pool: &Pool, roots: &[ExprId]) -> Tape {
        let order = pool.reachable(roots.iter().copied());
        let mut slot = vec![u32::MAX; pool.len()];
        let mut ops = Vec::with_capacity(order.len());
        for (k, &id) in order.iter().enumerate() {
            let s = |c: ExprId| slot[c.index()];
            ops.push(match pool.node(id) {
                Node::Const(bits) => Op::Const(f64::from_bits(bits)),
                Node::Var(v) => Op::Var(v),
                Node::Sin(i) => Op::Sin(i),
                Node::Cos(i) => Op::Cos(i),
                Node::Add(a, b) => Op::Add(s(a), s(b)),
                Node::Mul(a, b) => Op::Mul(s(a), s(b)),
                Node::Div(a, b) => Op::Div(s(a), s(b)),
                Node::Call(f, a) => Op::Call(f, s(a)),
            });
            slot[id.index()] = k as u32;
        }
        let roots = roots.iter().map(|r| slot[r.index()]).collect();
        Tape { slots: vec![0.0; ops.len()], ops, roots }
    }

    /// Number of roots.
    pub fn len(&self) -> usize {
        self.roots.len()
    }

    /// True when there are no roots.
    pub fn is_empty(&self) -> bool {
        self.roots.is_empty()
    }

    /// Evaluates every root into `out` (which must hold [`Tape::len`] values).
    pub fn eval_into(&mut self, env: &Env<'_>, out: &mut [f64]) {
        let at = |v: &[f64], i: u32| v.get(i as usize).copied().unwrap_or(0.0);
        for k in 0..self.ops.len() {
            let s = &self.slots;
            let value = match self.ops[k] {
                Op::Const(c) => c,
                Op::Var(Var::Param(i)) => at(env.params, i),
                Op::Var(Var::Q(i)) => at(env.q, i),
                Op::Var(Var::Qd(i)) => at(env.qd, i),
                Op::Var(Var::Qdd(i)) => at(env.qdd, i),
                Op::Var(Var::Ext(i)) => at(env.ext, i),
                Op::Sin(i) => at(env.q, i).sin(),
                Op::Cos(i) => at(env.q, i).cos(),
                Op::Add(a, b) => s[a as usize] + s[b as usize],
                Op::Mul(a, b) => s[a as usize] * s[b as usize],
                Op::Div(a, b) => s[a as usize] / s[b as usize],
                Op::Call(Func::Sqrt, a) => s[a as usize].sqrt(),
                Op::Call(Func::Tanh, a) => s[a as usize].tanh(),
                Op::Call(Func::Sign, a) => sign(s[a as usize]),
            };
            self.slots[k] = value;
        }
        for (o, &r) in out.iter_mut().zip(&self.roots) {
            *o = self.slots[r as usize];
        }
    }

    /// Evaluates every root.
    pub fn eval(&mut self, env: &Env<'_>) -> Vec<f64> {
        let mut out = vec![0.0; self.roots.len()];
        self.eval_into(env, &mut out);
        out
    }
}

#[cfg(test)]
mod tape_tests {
    use super::*;

    #[test]
    fn tape_equals_interpreter() {
        let mut pool = Pool::new();
        let e = pool.parse("(+ (* p0 (sin q0)) (/ (tanh qd0) (sqrt (+ 2 (cos q1)))))").unwrap();
        let f = pool.parse("(* u0 (sign qd1))").unwrap();
        let env = Env { params: &[1.5], q: &[0.3, -0.7], qd: &[0.2, -1.0], qdd: &[], ext: &[4.0] };
        let mut tape = Tape::new(&pool, &[e, f]);
        assert_eq!(tape.eval(&env), pool.eval(&[e, f], &env));
    }
}
