//! One expression → Rust tokens, reading bound nodes by their `let` name.
//!
//! Sums and products are flattened (down to bound nodes) and written with
//! their constant coefficient first; negated terms become subtractions. Sums
//! inside products are parenthesized; nothing else needs to be. Terms and
//! factors are listed by when they become available (see [`latency`]), so
//! that the left-to-right evaluation Rust fixes waits least on the last one.

use super::latency;
use crate::expr::{ExprId, Func, Node, Pool, Var};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

/// Writes expressions of one program.
pub(super) struct ExprWriter<'a> {
    pub(super) pool: &'a Pool,
    /// The nodes read by name (`let`s, `Prepared` slots) and when each is available.
    pub(super) bound: &'a Bindings,
    pub(super) params: &'a [Ident],
    /// Rust for each external atom.
    pub(super) ext: &'a [TokenStream],
    /// `x.tanh()` (libm, for self-contained snippets) instead of the emitted
    /// module's `tanh_fast(x)`.
    pub(super) libm: bool,
}

/// How a function reads its bound (or hoisted) nodes, dense by id.
#[derive(Debug, Clone)]
pub(super) struct Bindings {
    /// A `let` name, or a `Prepared` slot.
    names: Vec<Option<TokenStream>>,
    /// When the node becomes available ([`latency`]); 0 for the values a
    /// function reads as given.
    ready: Vec<u32>,
}

impl Bindings {
    /// No node bound, over a pool of `len` nodes.
    pub(super) fn new(len: usize) -> Bindings {
        Bindings { names: vec![None; len], ready: vec![0; len] }
    }

    /// Reads `id` as `name`, available at `ready`.
    pub(super) fn bind(&mut self, id: ExprId, name: TokenStream, ready: u32) {
        self.names[id.index()] = Some(name);
        self.ready[id.index()] = ready;
    }

    /// Makes the bound `id` available at `ready`.
    pub(super) fn set_ready(&mut self, id: ExprId, ready: u32) {
        self.ready[id.index()] = ready;
    }

    /// The name `id` is read by, if bound.
    pub(super) fn name(&self, id: ExprId) -> Option<&TokenStream> {
        self.names[id.index()].as_ref()
    }
}

pub(super) fn literal(v: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(v.abs());
    if v < 0.0 {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

impl ExprWriter<'_> {
    fn leaf_or_name(&self, id: ExprId) -> Option<TokenStream> {
        if let Some(name) = self.bound.name(id) {
            return Some(name.clone());
        }
        Some(match self.pool.node(id) {
            // Coefficients are pulled out of products and divisions by constants
            // become products, so a constant is only ever a term or a value:
            // a negative one needs no parentheses.
            Node::Const(bits) => literal(f64::from_bits(bits)),
            Node::Var(Var::Param(i)) => {
                let f = &self.params[i as usize];
                quote!(p.#f)
            }
            Node::Var(Var::Q(i)) => index("q", i),
            Node::Var(Var::Qd(i)) => index("qd", i),
            Node::Var(Var::Qdd(i)) => index("qdd", i),
            Node::Var(Var::Ext(i)) => self.ext[i as usize].clone(),
            Node::Sin(i) => {
                let s = format_ident!("s{}", i);
                quote!(#s)
            }
            Node::Cos(i) => {
                let c = format_ident!("c{}", i);
                quote!(#c)
            }
            _ => return None,
        })
    }

    /// `id` written in full (its own definition, not its name).
    pub(super) fn definition(&self, id: ExprId) -> TokenStream {
        match self.pool.node(id) {
            Node::Add(..) => self.sum(id),
            Node::Mul(..) => {
                let (c, factors) = self.product_parts(id);
                let body = self.product(c.abs(), &factors);
                if c < 0.0 {
                    quote!(-#body)
                } else {
                    body
                }
            }
            Node::Div(a, b) => {
                let (x, y) = (self.operand(a), self.operand(b));
                quote!(#x / #y)
            }
            Node::Call(f, a) => {
                let x = self.operand(a);
                match f {
                    Func::Sqrt => quote!(#x.sqrt()),
                    Func::Tanh if self.libm => quote!(#x.tanh()),
                    Func::Tanh => {
                        let x = self.definition_or_name(a);
                        quote!(tanh_fast(#x))
                    }
                    // f64::signum gives 1 at 0; the Coulomb law wants 0 there.
                    Func::Sign => quote!(((#x > 0.0) as i8 - (#x < 0.0) as i8) as f64),
                }
            }
            _ => self.leaf_or_name(id).expect("a leaf"),
        }
    }

    /// `id` as an operand of `*`, `/` or a method call: named, a leaf, or parenthesized.
    fn operand(&self, id: ExprId) -> TokenStream {
        match self.leaf_or_name(id) {
            Some(t) => t,
            None => {
                let d = self.definition(id);
                quote!((#d))
            }
        }
    }

    fn inline(&self, id: ExprId) -> bool {
        self.bound.name(id).is_none()
    }

    /// When `id`, as this writer writes it, becomes available: recorded for
    /// a bound node, computed over the written operations for an inline one.
    pub(super) fn ready(&self, id: ExprId) -> u32 {
        if !self.inline(id) {
            return self.bound.ready[id.index()];
        }
        match self.pool.node(id) {
            Node::Add(..) => {
                let mut times: Vec<u32> = self.sum_terms(id).into_iter().map(|t| self.ready(t)).collect();
                times.sort_unstable();
                latency::chain(times, latency::ADD)
            }
            Node::Mul(..) => {
                let (c, factors) = self.product_parts(id);
                let mut times: Vec<u32> = factors.into_iter().map(|f| self.ready(f)).collect();
                times.sort_unstable();
                if c.abs() != 1.0 {
                    times.insert(0, 0);
                }
                latency::chain(times, latency::MUL)
            }
            Node::Div(a, b) => self.ready(a).max(self.ready(b)) + latency::DIV,
            Node::Call(f, a) => self.ready(a) + latency::call(f),
            _ => 0,
        }
    }

    /// `items` stably sorted by when they become available, earliest first.
    fn by_ready(&self, items: &mut [ExprId]) {
        items.sort_by_cached_key(|&t| self.ready(t));
    }

    /// The terms of the flattened sum `id` (down to bound nodes), in pool order.
    fn sum_terms(&self, id: ExprId) -> Vec<ExprId> {
        let mut terms = Vec::new();
        let mut stack = vec![id];
        while let Some(e) = stack.pop() {
            match self.pool.node(e) {
                Node::Add(a, b) if e == id || self.inline(e) => {
                    stack.push(b);
                    stack.push(a);
                }
                _ => terms.push(e),
            }
        }
        terms
    }

    fn sum(&self, id: ExprId) -> TokenStream {
        let mut terms = self.sum_terms(id);
        self.by_ready(&mut terms);
        let mut out = TokenStream::new();
        for (k, &t) in terms.iter().enumerate() {
            let (c, factors) = if self.inline(t) { self.product_parts(t) } else { (1.0, vec![t]) };
            let negative = c < 0.0;
            let body = if factors.len() == 1 && c.abs() == 1.0 {
                let f = factors[0];
                if self.inline(f) && matches!(self.pool.node(f), Node::Add(..)) {
                    self.operand(f)
                } else {
                    self.definition_or_name(f)
                }
            } else {
                self.product(c.abs(), &factors)
            };
            out.extend(match (k, negative) {
                (0, true) => quote!(-#body),
                (0, false) => body,
                (_, true) => quote!(- #body),
                (_, false) => quote!(+ #body),
            });
        }
        out
    }

    /// `id` by name if bound, else written in full.
    pub(super) fn definition_or_name_pub(&self, id: ExprId) -> TokenStream {
        self.definition_or_name(id)
    }

    fn definition_or_name(&self, id: ExprId) -> TokenStream {
        self.leaf_or_name(id).unwrap_or_else(|| self.definition(id))
    }

    /// Coefficient and factors of a flattened product (a non-product is `1 · id`).
    fn product_parts(&self, id: ExprId) -> (f64, Vec<ExprId>) {
        let mut factors = Vec::new();
        let mut c = 1.0;
        let mut stack = vec![id];
        while let Some(e) = stack.pop() {
            match self.pool.node(e) {
                Node::Mul(a, b) if e == id || self.inline(e) => {
                    stack.push(b);
                    stack.push(a);
                }
                Node::Const(bits) if self.inline(e) => c *= f64::from_bits(bits),
                _ => factors.push(e),
            }
        }
        (c, factors)
    }

    /// `c * f1 * f2 …` with `c ≥ 0` (omitted when 1).
    fn product(&self, c: f64, factors: &[ExprId]) -> TokenStream {
        let mut parts: Vec<TokenStream> = Vec::new();
        if c != 1.0 || factors.is_empty() {
            parts.push(literal(c));
        }
        let mut factors = factors.to_vec();
        self.by_ready(&mut factors);
        parts.extend(factors.iter().map(|&f| self.operand(f)));
        let mut ts = TokenStream::new();
        for (k, part) in parts.into_iter().enumerate() {
            if k > 0 {
                ts.extend(quote!(*));
            }
            ts.extend(part);
        }
        ts
    }
}

fn index(name: &str, i: u32) -> TokenStream {
    let v = Ident::new(name, Span::call_site());
    let i = Literal::usize_unsuffixed(i as usize);
    quote!(#v[#i])
}
