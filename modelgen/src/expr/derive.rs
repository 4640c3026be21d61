//! Exact derivatives, memoized per node so shared subterms are differentiated once.
//!
//! - Total time derivative `d/dt` along a trajectory `q(t)`:
//!   `d q_i/dt = q̇_i`, `d q̇_i/dt = q̈_i`, `d sin q_i/dt = cos q_i · q̇_i`,
//!   `d cos q_i/dt = −sin q_i · q̇_i`; parameters and constants are time-invariant.
//!   `q̈` has no derivative here (the model never needs jerk): asking for one panics.
//! - Partial derivative `∂/∂v` for a [`Var`], with `∂ sin q_i/∂q_i = cos q_i` and
//!   `∂ cos q_i/∂q_i = −sin q_i`.
//!
//! Both use the sum, product, quotient and chain rules through the smart
//! constructors, so results come out canonical.

use super::{ExprId, Func, Node, Pool, Var};

/// A partial-derivative memo's entry for a node not derived yet.
const NOT_YET: u32 = u32::MAX;

impl Pool {
    /// The total time derivative of `id` (see the module documentation).
    pub fn time_derivative(&mut self, id: ExprId) -> ExprId {
        if let Some(&d) = self.time_derivative_memo.get(&id) {
            return d;
        }
        let d = match self.node(id) {
            Node::Const(_) | Node::Var(Var::Param(_) | Var::Ext(_)) => self.zero(),
            Node::Var(Var::Q(i)) => self.var(Var::Qd(i)),
            Node::Var(Var::Qd(i)) => self.var(Var::Qdd(i)),
            Node::Var(Var::Qdd(i)) => panic!("time derivative of q̈_{i} (jerk) is not modelled"),
            Node::Sin(i) => {
                let (c, qd) = (self.cos(i), self.var(Var::Qd(i)));
                self.mul(c, qd)
            }
            Node::Cos(i) => {
                let (s, qd) = (self.sin(i), self.var(Var::Qd(i)));
                let sq = self.mul(s, qd);
                self.neg(sq)
            }
            node => {
                let (da, db) = self.child_derivatives(node, Self::time_derivative);
                self.chain_rule(node, da, db)
            }
        };
        self.time_derivative_memo.insert(id, d);
        d
    }

    /// The partial derivative of `id` with respect to `var`.
    pub fn partial(&mut self, id: ExprId, var: Var) -> ExprId {
        // One dense memo per variable, indexed by node id: a lookup is an
        // index, not a hash, and the table leaves the map while it is used.
        let mut memo = self.partial_memo.remove(&var).unwrap_or_default();
        let d = self.partial_with(id, var, &mut memo);
        self.partial_memo.insert(var, memo);
        d
    }

    /// [`Pool::partial`] with `var`'s memo (`NOT_YET` where not derived yet).
    fn partial_with(&mut self, id: ExprId, var: Var, memo: &mut Vec<u32>) -> ExprId {
        if let Some(&d) = memo.get(id.index()).filter(|&&d| d != NOT_YET) {
            return ExprId::from_index(d as usize);
        }
        let d = match self.node(id) {
            Node::Const(_) => self.zero(),
            Node::Var(v) => self.constant(if v == var { 1.0 } else { 0.0 }),
            Node::Sin(i) if var == Var::Q(i) => self.cos(i),
            Node::Cos(i) if var == Var::Q(i) => {
                let s = self.sin(i);
                self.neg(s)
            }
            Node::Sin(_) | Node::Cos(_) => self.zero(),
            node => {
                let (da, db) = self.child_derivatives(node, |p, c| p.partial_with(c, var, memo));
                self.chain_rule(node, da, db)
            }
        };
        if memo.len() <= id.index() {
            memo.resize(self.len().max(id.index() + 1), NOT_YET);
        }
        memo[id.index()] = d.index() as u32;
        d
    }

    fn child_derivatives(
        &mut self,
        node: Node,
        mut derive: impl FnMut(&mut Self, ExprId) -> ExprId,
    ) -> (ExprId, ExprId) {
        let mut children = node.children();
        let da = children.next().map(|c| derive(self, c));
        let db = children.next().map(|c| derive(self, c));
        let zero = self.zero();
        (da.unwrap_or(zero), db.unwrap_or(zero))
    }

    /// Derivative of a composite `node` given its children's derivatives `da`, `db`.
    fn chain_rule(&mut self, node: Node, da: ExprId, db: ExprId) -> ExprId {
        match node {
            Node::Add(..) => self.add(da, db),
            Node::Mul(a, b) => {
                let (x, y) = (self.mul(da, b), self.mul(a, db));
                self.add(x, y)
            }
            Node::Div(a, b) => {
                // (a/b)' = a'/b − a b' / b²
                let first = self.div(da, b);
                let ab = self.mul(a, db);
                let bb = self.mul(b, b);
                let second = self.div(ab, bb);
                self.sub(first, second)
            }
            Node::Call(Func::Sqrt, _) => {
                // (√a)' = a' / (2 √a)
                let me = self.intern(node);
                let two = self.constant(2.0);
                let den = self.mul(two, me);
                self.div(da, den)
            }
            Node::Call(Func::Tanh, _) => {
                // (tanh a)' = a' (1 − tanh² a)
                let me = self.intern(node);
                let sq = self.mul(me, me);
                let one = self.one();
                let factor = self.sub(one, sq);
                self.mul(da, factor)
            }
            Node::Call(Func::Sign, _) => self.zero(),
            leaf => unreachable!("leaf {leaf:?} has no chain rule"),
        }
    }
}
