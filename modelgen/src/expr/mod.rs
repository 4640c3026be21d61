//! The symbolic core: one arena of hash-consed expression nodes.
//!
//! Every expression is a [`Node`] stored once in a [`Pool`] and referred to by a
//! `Copy` [`ExprId`]. Children always have smaller ids than their parents, so a
//! single forward pass over ids evaluates, counts or emits any set of roots.
//!
//! The constructors ([`Pool::add`], [`Pool::mul`], …) canonicalize locally before
//! hashing, so that equal terms meet in one node:
//! - constants fold (`2 * 3 → 6`, `x + 0 → x`, `x * 1 → x`, `x * 0 → 0`);
//! - a product carries at most one constant factor, in front (`c * x`), and
//!   constants are pulled out of nested products (`x * (c * y) → c * (x * y)`);
//! - like terms collect (`a*x + b*x → (a+b)*x`, `x − x → 0`);
//! - commutative operands are ordered (constant first, then by id).
//!
//! Rewrites that need search (trigonometric identities, factoring) are not done
//! here. The atoms are the layout's parameters, the joint coordinates `q`, their
//! rates `q̇` and accelerations `q̈`, and `sin q_i`, `cos q_i` — treated as
//! atoms so that `let (s, c) = q.sin_cos()` is computed once per joint.

mod collect;
mod derive;
mod eval;
mod parse;
mod polynomial;
mod subst;
mod tape;
mod text;

pub use eval::Env;
pub use polynomial::{Monomial, Polynomial, CANCELLED};
pub use tape::Tape;
pub use text::{latex_identifier, Names, Printer, TextStyle};

use std::collections::HashMap;

/// The pool's maps: keys are small and hashed often, so a fast fixed-seed
/// hasher (the maps are only looked up, never iterated, so the hasher
/// cannot reach the output).
type FastMap<K, V> = HashMap<K, V, foldhash::fast::FixedState>;

/// Index of a node in its [`Pool`]. Only meaningful for the pool that made it.
/// (`Default` is the first node's id, a placeholder for fields filled later.)
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ExprId(u32);

impl ExprId {
    /// The dense index of this node, for side tables keyed by id.
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// The id at dense index `i` (the inverse of [`ExprId::index`]).
    pub(crate) fn from_index(i: usize) -> ExprId {
        ExprId(i as u32)
    }
}

/// A variable that expressions can be differentiated with respect to.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Var {
    /// Joint coordinate `q_i` \[rad or m\].
    Q(u32),
    /// Joint rate `q̇_i` \[rad/s or m/s\].
    Qd(u32),
    /// Joint acceleration `q̈_i` \[rad/s² or m/s²\].
    Qdd(u32),
    /// Layout parameter number `i` (a length, a mass, …).
    Param(u32),
    /// External input number `i` (gravity components, interaction forces):
    /// time-invariant for `d/dt`, named by the model that uses it.
    Ext(u32),
}

/// One expression node. Children are ids of nodes created before this one.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A finite constant, stored as the bits of an `f64` (`-0.0` is stored as `0.0`).
    Const(u64),
    /// A variable: parameter, coordinate, rate or acceleration.
    Var(Var),
    /// `sin q_i`.
    Sin(u32),
    /// `cos q_i`.
    Cos(u32),
    /// `a + b`, with `a` ordered before `b`.
    Add(ExprId, ExprId),
    /// `a * b`, constant factor first, otherwise ordered by id.
    Mul(ExprId, ExprId),
    /// `a / b`, `b` never a constant (those become products).
    Div(ExprId, ExprId),
    /// A function of one argument.
    Call(Func, ExprId),
}

/// Functions of one argument.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Func {
    /// `√a`.
    Sqrt,
    /// `tanh a` (the smooth Coulomb friction law).
    Tanh,
    /// `sign a`: −1, 0 or 1 (the exact Coulomb law; its derivative is taken as 0).
    Sign,
}

impl Node {
    /// The children of this node, in order.
    pub fn children(&self) -> impl Iterator<Item = ExprId> {
        let (a, b) = match *self {
            Node::Add(a, b) | Node::Mul(a, b) | Node::Div(a, b) => (Some(a), Some(b)),
            Node::Call(_, a) => (Some(a), None),
            _ => (None, None),
        };
        a.into_iter().chain(b)
    }

    /// True for nodes without children (constants, variables, sin/cos atoms).
    pub fn is_leaf(&self) -> bool {
        self.children().next().is_none()
    }
}

/// The arena of hash-consed nodes. See the module documentation.
#[derive(Debug, Default, Clone)]
pub struct Pool {
    nodes: Vec<Node>,
    memo: FastMap<Node, ExprId>,
    time_derivative_memo: FastMap<ExprId, ExprId>,
    /// Per variable, `∂node/∂var` by node index (`u32::MAX`: not derived yet).
    partial_memo: FastMap<Var, Vec<u32>>,
}

impl Pool {
    /// An empty pool.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of distinct nodes made so far.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when no node was made yet.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node behind `id`.
    pub fn node(&self, id: ExprId) -> Node {
        self.nodes[id.index()]
    }

    fn intern(&mut self, node: Node) -> ExprId {
        if let Some(&id) = self.memo.get(&node) {
            return id;
        }
        let id = ExprId(u32::try_from(self.nodes.len()).expect("expression pool exceeds u32 ids"));
        debug_assert!(node.children().all(|c| c < id), "children must precede parents");
        self.nodes.push(node);
        self.memo.insert(node, id);
        id
    }

    /// The constant `value`. Panics on a non-finite value: layouts are validated first.
    pub fn constant(&mut self, value: f64) -> ExprId {
        assert!(value.is_finite(), "non-finite constant {value} in an expression");
        let value = if value == 0.0 { 0.0 } else { value };
        self.intern(Node::Const(value.to_bits()))
    }

    /// The constant value of `id`, if it is a constant.
    pub fn as_const(&self, id: ExprId) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    /// `0`.
    pub fn zero(&mut self) -> ExprId {
        self.constant(0.0)
    }

    /// `1`.
    pub fn one(&mut self) -> ExprId {
        self.constant(1.0)
    }

    /// True when `id` is the constant `value`.
    pub fn is_const(&self, id: ExprId, value: f64) -> bool {
        self.as_const(id) == Some(value)
    }

    /// A variable atom.
    pub fn var(&mut self, var: Var) -> ExprId {
        self.intern(Node::Var(var))
    }

    /// `sin q_i`.
    pub fn sin(&mut self, coordinate: u32) -> ExprId {
        self.intern(Node::Sin(coordinate))
    }

    /// `cos q_i`.
    pub fn cos(&mut self, coordinate: u32) -> ExprId {
        self.intern(Node::Cos(coordinate))
    }

    /// Splits `id` into `(coefficient, term)` with `id = coefficient * term`.
    fn split_coefficient(&self, id: ExprId) -> (f64, Option<ExprId>) {
        match self.node(id) {
            Node::Const(bits) => (f64::from_bits(bits), None),
            Node::Mul(a, b) => match self.as_const(a) {
                Some(c) => (c, Some(b)),
                None => (1.0, Some(id)),
            },
            _ => (1.0, Some(id)),
        }
    }

    /// `a + b`, canonicalized (see the module documentation).
    pub fn add(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let (ca, ta) = self.split_coefficient(a);
        let (cb, tb) = self.split_coefficient(b);
        match (ta, tb) {
            (None, None) => return self.constant(ca + cb),
            (None, _) if ca == 0.0 => return b,
            (_, None) if cb == 0.0 => return a,
            (Some(x), Some(y)) if x == y => {
                let c = self.constant(ca + cb);
                return self.mul(c, x);
            }
            _ => {}
        }
        let (first, second) = self.order(a, b);
        self.intern(Node::Add(first, second))
    }

    /// Constants first, then by id: the canonical order of commutative operands.
    fn order(&self, a: ExprId, b: ExprId) -> (ExprId, ExprId) {
        match (self.as_const(a).is_some(), self.as_const(b).is_some()) {
            (false, true) => (b, a),
            (true, false) => (a, b),
            _ if b < a => (b, a),
            _ => (a, b),
        }
    }

    /// `a * b`, canonicalized (see the module documentation).
    pub fn mul(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let (ca, ta) = self.split_coefficient(a);
        let (cb, tb) = self.split_coefficient(b);
        let c = ca * cb;
        if c == 0.0 {
            return self.zero();
        }
        let term = match (ta, tb) {
            (None, None) => return self.constant(c),
            (Some(x), None) | (None, Some(x)) => x,
            (Some(x), Some(y)) => {
                let (first, second) = self.order(x, y);
                self.intern(Node::Mul(first, second))
            }
        };
        if c == 1.0 {
            term
        } else {
            let c = self.constant(c);
            self.intern(Node::Mul(c, term))
        }
    }

    /// `-a`.
    pub fn neg(&mut self, a: ExprId) -> ExprId {
        let m1 = self.constant(-1.0);
        self.mul(m1, a)
    }

    /// `a - b`.
    pub fn sub(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let nb = self.neg(b);
        self.add(a, nb)
    }

    /// `a / b`. Division by a constant becomes a product; division by zero panics.
    pub fn div(&mut self, a: ExprId, b: ExprId) -> ExprId {
        if let Some(cb) = self.as_const(b) {
            assert!(cb != 0.0, "division by the constant zero");
            let inv = self.constant(1.0 / cb);
            return self.mul(inv, a);
        }
        if self.is_const(a, 0.0) {
            return a;
        }
        if a == b {
            return self.one();
        }
        // x / p → x · (1/p) for a parameter p, so every quotient by the same
        // parameter shares one division.
        if matches!(self.node(b), Node::Var(Var::Param(_))) && !self.is_const(a, 1.0) {
            let one = self.one();
            let inverse = self.intern(Node::Div(one, b));
            return self.mul(a, inverse);
        }
        self.intern(Node::Div(a, b))
    }

    /// `√a`, folding constants.
    pub fn sqrt(&mut self, a: ExprId) -> ExprId {
        if let Some(c) = self.as_const(a) {
            assert!(c >= 0.0, "square root of the negative constant {c}");
            return self.constant(c.sqrt());
        }
        self.intern(Node::Call(Func::Sqrt, a))
    }

    /// `tanh a`, folding constants.
    pub fn tanh(&mut self, a: ExprId) -> ExprId {
        match self.as_const(a) {
            Some(c) => self.constant(c.tanh()),
            None => self.intern(Node::Call(Func::Tanh, a)),
        }
    }

    /// `sign a` (−1, 0, 1), folding constants.
    pub fn sign(&mut self, a: ExprId) -> ExprId {
        match self.as_const(a) {
            Some(c) => self.constant(sign(c)),
            None => self.intern(Node::Call(Func::Sign, a)),
        }
    }

    /// Applies `f` to `a`.
    pub fn call(&mut self, f: Func, a: ExprId) -> ExprId {
        match f {
            Func::Sqrt => self.sqrt(a),
            Func::Tanh => self.tanh(a),
            Func::Sign => self.sign(a),
        }
    }

    /// Sum of many terms (0 for none).
    pub fn sum(&mut self, terms: impl IntoIterator<Item = ExprId>) -> ExprId {
        let mut acc = self.zero();
        for t in terms {
            acc = self.add(acc, t);
        }
        acc
    }

    /// The ids of every node reachable from `roots`, in increasing order.
    pub fn reachable(&self, roots: impl IntoIterator<Item = ExprId>) -> Vec<ExprId> {
        self.reachable_above(roots, &|_| false)
    }

    /// Nodes reachable from `roots` without going below a node where `stop`
    /// holds (such nodes are listed, their children not), in id order.
    pub fn reachable_above(
        &self,
        roots: impl IntoIterator<Item = ExprId>,
        stop: &dyn Fn(ExprId) -> bool,
    ) -> Vec<ExprId> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<ExprId> = roots.into_iter().collect();
        while let Some(id) = stack.pop() {
            if !std::mem::replace(&mut seen[id.index()], true) && !stop(id) {
                stack.extend(self.node(id).children());
            }
        }
        (0..self.nodes.len()).filter(|&i| seen[i]).map(|i| ExprId(i as u32)).collect()
    }

    /// Number of distinct nodes reachable from `roots` (the DAG size).
    pub fn dag_size(&self, roots: impl IntoIterator<Item = ExprId>) -> usize {
        self.reachable(roots).len()
    }
}

/// −1, 0 or 1 (unlike `f64::signum`, which gives 1 at 0).
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests;
