//! One expression → Rust tokens, reading bound nodes by their `let` name.
//!
//! Sums and products are flattened (down to bound nodes) and written with
//! their constant coefficient first; negated terms become subtractions. Sums
//! inside products are parenthesized; nothing else needs to be. Terms and
//! factors are listed by when they become available under the plan's latency
//! model ([`Timing`]), so that the left-to-right evaluation Rust fixes waits
//! least on the last one.
//!
//! With the opt-in `fma` (`EmitOptions::fma`), every term of a sum after the
//! first that is a product is fused into the partial sum before it:
//! `a + b c d` becomes `b.mul_add(c * d, a)` (one rounding for the product
//! and the addition), `a − b c` becomes `(-b).mul_add(c, a)` (negation is
//! exact). The first factor in timing order is the receiver, so a literal
//! coefficient is never one (its type would be ambiguous). The terms keep
//! their order, so the chain still waits least on the last one.

use super::code::{Atom, Code, Op};
use crate::expr::{ExprId, Func, Node, Pool, Var};
use crate::program::Timing;
use proc_macro2::{Ident, Literal, TokenStream};
use quote::ToTokens;

/// Writes expressions of one program.
pub(super) struct ExprWriter<'a> {
    pub(super) pool: &'a Pool,
    /// The names of the nodes read by name (`let`s, `Prepared` slots, batched `tanh`s).
    pub(super) names: &'a Names,
    /// Which nodes are read by name and when each is available: the order
    /// terms and factors are written in.
    pub(super) timing: &'a Timing,
    pub(super) params: &'a [Ident],
    /// Rust for each external atom.
    pub(super) ext: &'a [Atom],
    /// `x.tanh()` (libm, for self-contained snippets) instead of the emitted
    /// module's `tanh_fast(x)`.
    pub(super) libm: bool,
    /// `sqrt_core(x)` (the module's `core`-only square root) instead of `x.sqrt()`.
    pub(super) no_std: bool,
    /// Products fused into sums with `mul_add` (see the module docs).
    pub(super) fma: bool,
}

/// The Rust name of each node a function reads by name, dense by id.
#[derive(Debug, Clone)]
pub(super) struct Names(Vec<Option<Atom>>);

impl Names {
    /// No node named, over a pool of `len` nodes.
    pub(super) fn new(len: usize) -> Names {
        Names(vec![None; len])
    }

    /// Reads `id` as `name`.
    pub(super) fn bind(&mut self, id: ExprId, name: Atom) {
        self.0[id.index()] = Some(name);
    }

    /// The name `id` is read by, if bound.
    pub(super) fn get(&self, id: ExprId) -> Option<&Atom> {
        self.0[id.index()].as_ref()
    }
}

pub(super) fn literal(v: f64) -> TokenStream {
    literal_code(v).to_token_stream()
}

/// The literal `v`: a negative one is `-` before the literal of `|v|`.
fn literal_code(v: f64) -> Code {
    let lit: Code = Atom::Lit(Literal::f64_unsuffixed(v.abs())).into();
    if v < 0.0 {
        lit.neg()
    } else {
        lit
    }
}

impl ExprWriter<'_> {
    fn leaf_or_name(&self, id: ExprId) -> Option<Code> {
        if let Some(name) = self.names.get(id) {
            return Some(name.clone().into());
        }
        Some(match self.pool.node(id) {
            // Coefficients are pulled out of products and divisions by constants
            // become products, so a constant is only ever a term or a value:
            // a negative one needs no parentheses.
            Node::Const(bits) => literal_code(f64::from_bits(bits)),
            Node::Var(Var::Param(i)) => Atom::field(Atom::name("p"), self.params[i as usize].clone()).into(),
            Node::Var(Var::Q(i)) => Atom::index(Atom::name("q"), i as usize).into(),
            Node::Var(Var::Qd(i)) => Atom::index(Atom::name("qd"), i as usize).into(),
            Node::Var(Var::Qdd(i)) => Atom::index(Atom::name("qdd"), i as usize).into(),
            Node::Var(Var::Ext(i)) => self.ext[i as usize].clone().into(),
            Node::Sin(i) => Atom::name(&format!("s{i}")).into(),
            Node::Cos(i) => Atom::name(&format!("c{i}")).into(),
            _ => return None,
        })
    }

    /// `id` written in full (its own definition, not its name).
    pub(super) fn definition(&self, id: ExprId) -> TokenStream {
        self.definition_code(id).to_token_stream()
    }

    /// [`ExprWriter::definition`] before it becomes tokens.
    pub(super) fn definition_code(&self, id: ExprId) -> Code {
        match self.pool.node(id) {
            Node::Add(..) => self.sum(id),
            Node::Mul(..) => {
                let (c, factors) = self.timing.product_parts(self.pool, id);
                let body = self.product(c.abs(), &factors);
                if c < 0.0 {
                    body.neg()
                } else {
                    body
                }
            }
            Node::Div(a, b) => {
                let (x, y) = (self.operand(a), self.operand(b));
                Code::from(x).then(Op::Div, y.into())
            }
            Node::Call(f, a) => {
                let x = || self.operand(a);
                match f {
                    Func::Sqrt if self.no_std => Atom::call("sqrt_core", self.code_or_name(a)).into(),
                    Func::Sqrt => x().method("sqrt").into(),
                    Func::Tanh if self.libm => x().method("tanh").into(),
                    Func::Tanh => Atom::call("tanh_fast", self.code_or_name(a)).into(),
                    // f64::signum gives 1 at 0; the Coulomb law wants 0 there.
                    // `((x > 0.0) as i8 - (x < 0.0) as i8) as f64`
                    Func::Sign => {
                        let zero = || Code::from(Atom::Lit(Literal::f64_unsuffixed(0.0)));
                        let above = Atom::Paren(Box::new(Code::from(x()).then(Op::Gt, zero())));
                        let below = Atom::Paren(Box::new(Code::from(x()).then(Op::Lt, zero())));
                        let steps = Code::from(above).cast("i8").then(Op::Sub, Code::from(below).cast("i8"));
                        Code::from(Atom::Paren(Box::new(steps))).cast("f64")
                    }
                }
            }
            _ => self.leaf_or_name(id).expect("a leaf"),
        }
    }

    /// `id` as an operand of `*`, `/` or a method call: named, a leaf, or parenthesized.
    fn operand(&self, id: ExprId) -> Atom {
        match self.leaf_or_name(id) {
            Some(t) => t.into_operand(),
            None => Atom::Paren(Box::new(self.definition_code(id))),
        }
    }

    fn inline(&self, id: ExprId) -> bool {
        !self.timing.is_bound(id)
    }

    /// When `id`, as written here, becomes available (see [`Timing::ready`]).
    pub(super) fn ready(&self, id: ExprId) -> u32 {
        self.timing.ready(self.pool, id)
    }

    fn sum(&self, id: ExprId) -> Code {
        let mut terms = self.timing.sum_terms(self.pool, id);
        self.timing.by_ready(self.pool, &mut terms);
        let mut out: Option<Code> = None;
        for &t in &terms {
            let (c, mut factors) =
                if self.inline(t) { self.timing.product_parts(self.pool, t) } else { (1.0, vec![t]) };
            let negative = c < 0.0;
            let fused = factors.len() >= 2 || (factors.len() == 1 && c.abs() != 1.0);
            if let (true, true, Some(sum)) = (self.fma, fused, out.as_ref()) {
                // The partial sum + (±c · f0 · rest) as one fused operation.
                self.timing.by_ready(self.pool, &mut factors);
                let receiver = self.operand(factors[0]);
                let receiver = if negative { Atom::Neg(Box::new(receiver)) } else { receiver };
                let rest = self.product(c.abs(), &factors[1..]);
                out = Some(Atom::mul_add(receiver, rest, sum.clone()).into());
                continue;
            }
            let body = if factors.len() == 1 && c.abs() == 1.0 {
                let f = factors[0];
                if self.inline(f) && matches!(self.pool.node(f), Node::Add(..)) {
                    self.operand(f).into()
                } else {
                    self.code_or_name(f)
                }
            } else {
                self.product(c.abs(), &factors)
            };
            out = Some(match (out, negative) {
                (None, true) => body.neg(),
                (None, false) => body,
                (Some(acc), true) => acc.then(Op::Sub, body),
                (Some(acc), false) => acc.then(Op::Add, body),
            });
        }
        out.expect("a sum has terms")
    }

    /// `id` by name if bound, else written in full.
    pub(super) fn definition_or_name(&self, id: ExprId) -> TokenStream {
        self.code_or_name(id).to_token_stream()
    }

    /// [`ExprWriter::definition_or_name`] before it becomes tokens.
    pub(super) fn code_or_name(&self, id: ExprId) -> Code {
        self.leaf_or_name(id).unwrap_or_else(|| self.definition_code(id))
    }

    /// `c * f1 * f2 …` with `c ≥ 0` (omitted when 1).
    fn product(&self, c: f64, factors: &[ExprId]) -> Code {
        let mut factors = factors.to_vec();
        self.timing.by_ready(self.pool, &mut factors);
        let mut operands = factors.iter().map(|&f| self.operand(f));
        let mut out: Code =
            if c != 1.0 || factors.is_empty() { literal_code(c) } else { operands.next().expect("a factor").into() };
        for operand in operands {
            out = out.then(Op::Mul, operand.into());
        }
        out
    }
}

/// Rust for each external atom: `forces[j][k]`, `lambda[i]`.
pub(super) fn index_atom(name: &str, indices: &[usize]) -> Atom {
    indices.iter().fold(Atom::name(name), |base, &i| Atom::index(base, i))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::program::Program;

    /// The writer lists a sum's terms as the plan's timing orders them: the
    /// product created first but ready last joins the chain at its end.
    #[test]
    fn the_latest_term_is_written_last() {
        let mut pool = Pool::default();
        let (sum, _) = crate::program::latency::late_term_sum(&mut pool);
        assert_eq!(Program::schedule(&pool, &[sum]).lets, vec![sum]);
        let (names, timing) = (Names::new(pool.len()), Timing::new(pool.len()));
        let w = ExprWriter {
            pool: &pool,
            names: &names,
            timing: &timing,
            params: &[],
            ext: &[],
            libm: false,
            no_std: false,
            fma: false,
        };
        let text = w.definition(sum).to_string().replace(' ', "");
        assert!(text.ends_with("qd[1]*qd[2]*qd[3]*qd[4]"), "{text}");
    }

    /// With `fma`, each product after the first term is fused into the
    /// partial sum, negated products through a negated receiver, and a bare
    /// term is still added.
    #[test]
    fn fma_fuses_products_into_the_sum_before_them() {
        let mut pool = Pool::default();
        let v = |pool: &mut Pool, k| pool.var(Var::Qd(k));
        let (a, b, c, d, e) = (v(&mut pool, 0), v(&mut pool, 1), v(&mut pool, 2), v(&mut pool, 3), v(&mut pool, 4));
        let bc = pool.mul(b, c);
        let de = pool.mul(d, e);
        let minus = pool.constant(-2.0);
        let mde = pool.mul(minus, de);
        let s = pool.add(a, bc);
        let sum = pool.add(s, mde);
        let (names, timing) = (Names::new(pool.len()), Timing::new(pool.len()));
        let writer = |fma| ExprWriter {
            pool: &pool,
            names: &names,
            timing: &timing,
            params: &[],
            ext: &[],
            libm: false,
            no_std: false,
            fma,
        };
        let plain = writer(false).definition(sum).to_string().replace(' ', "");
        assert!(!plain.contains("mul_add"), "{plain}");
        let fused = writer(true).definition(sum).to_string().replace(' ', "");
        // a + b c − 2 d e: the partial sum `a` fused with `b c`, that with `−d · 2 e`.
        assert_eq!(fused, "(-qd[3]).mul_add(2.0*qd[4],qd[1].mul_add(qd[2],qd[0]))");
    }
}
