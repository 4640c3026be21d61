//! Textual forms: s-expressions for tests, readable infix text and LaTeX for people.
//!
//! The s-expression form is `(+ a b)`, `(* a b)`, `(/ a b)`, `(sqrt a)`,
//! `(sin q0)`, `(cos q0)`, with atoms `p3` (parameter 3), `q0`, `qd0`, `qdd0` and
//! numbers; [`Pool::parse`] reads it back. The infix and LaTeX forms flatten
//! sums and products and use the layout's own names through [`Names`].

use super::{ExprId, Func, Node, Pool, Var};
use std::fmt::Write;

/// Names of the atoms, as the layout spells them.
pub trait Names {
    /// Name of parameter `i` (e.g. `l2`).
    fn parameter(&self, i: u32) -> String;
    /// Name of coordinate `i` (e.g. `theta1`).
    fn coordinate(&self, i: u32) -> String;
    /// Name of external input `i`.
    fn external(&self, i: u32) -> String {
        format!("u{i}")
    }
}

/// Index names: `p0`, `q0` — the s-expression atoms.
struct IndexNames;

impl Names for IndexNames {
    fn parameter(&self, i: u32) -> String {
        format!("p{i}")
    }
    fn coordinate(&self, i: u32) -> String {
        format!("q{i}")
    }
}

/// Which notation to print in.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum TextStyle {
    /// `l1 - l2*cos(theta1)`, rates as `theta1_dot`, accelerations as `theta1_ddot`.
    Text,
    /// `l_{1} - l_{2} \cos\theta_{1}`, rates as `\dot{\theta}_{1}`.
    Latex,
}

const GREEK: [&str; 17] = [
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu", "nu", "xi",
    "rho", "sigma", "phi",
];

/// LaTeX for an identifier: `theta1 → \theta_{1}`, `l12 → l_{12}`, `m_arm → m_{arm}`.
pub fn latex_identifier(name: &str) -> String {
    let (stem, sub) = match name.split_once('_') {
        Some((stem, sub)) => (stem, sub.replace('_', ",")),
        None => {
            let cut = name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
            (&name[..cut], name[cut..].to_string())
        }
    };
    let stem = if GREEK.contains(&stem) { format!("\\{stem}") } else { stem.to_string() };
    if sub.is_empty() {
        stem
    } else {
        format!("{stem}_{{{sub}}}")
    }
}

/// A printer for one pool in one style; `bound` names nodes printed by name.
pub struct Printer<'a> {
    pool: &'a Pool,
    names: &'a dyn Names,
    style: TextStyle,
    bound: &'a dyn Fn(ExprId) -> Option<String>,
}

#[derive(PartialEq, PartialOrd)]
enum Prec {
    Sum,
    Product,
    Atom,
}

impl<'a> Printer<'a> {
    /// A printer that expands every node (nothing bound).
    pub fn new(pool: &'a Pool, names: &'a dyn Names, style: TextStyle) -> Self {
        Printer { pool, names, style, bound: &|_| None }
    }

    /// The same printer, printing nodes for which `bound` answers by that name.
    pub fn with_bound(mut self, bound: &'a dyn Fn(ExprId) -> Option<String>) -> Self {
        self.bound = bound;
        self
    }

    /// `id` as text.
    pub fn print(&self, id: ExprId) -> String {
        self.expr(id, Prec::Sum, true)
    }

    fn expr(&self, id: ExprId, context: Prec, top: bool) -> String {
        if !top {
            if let Some(name) = (self.bound)(id) {
                return name;
            }
        }
        let (text, prec) = match self.pool.node(id) {
            Node::Add(..) => (self.sum(id), Prec::Sum),
            Node::Mul(..) => {
                let (c, factors) = self.product_parts(id);
                if c < 0.0 {
                    (format!("-{}", self.product(-c, &factors)), Prec::Sum)
                } else {
                    (self.product(c, &factors), Prec::Product)
                }
            }
            Node::Div(a, b) => match self.style {
                TextStyle::Text => (
                    format!("{}/{}", self.expr(a, Prec::Product, false), self.expr(b, Prec::Atom, false)),
                    Prec::Product,
                ),
                TextStyle::Latex => (
                    format!("\\frac{{{}}}{{{}}}", self.expr(a, Prec::Sum, false), self.expr(b, Prec::Sum, false)),
                    Prec::Atom,
                ),
            },
            Node::Call(f, a) => {
                let name = match (f, self.style) {
                    (Func::Sqrt, TextStyle::Latex) => {
                        return format!("\\sqrt{{{}}}", self.expr(a, Prec::Sum, false));
                    }
                    (Func::Sqrt, _) => "sqrt",
                    (Func::Tanh, TextStyle::Latex) => "\\tanh",
                    (Func::Tanh, _) => "tanh",
                    (Func::Sign, TextStyle::Latex) => "\\operatorname{sign}",
                    (Func::Sign, _) => "sign",
                };
                let arg = self.expr(a, Prec::Sum, false);
                match self.style {
                    TextStyle::Latex => (format!("{name}\\left({arg}\\right)"), Prec::Atom),
                    TextStyle::Text => (format!("{name}({arg})"), Prec::Atom),
                }
            }
            Node::Const(bits) => {
                let v = f64::from_bits(bits);
                (number(v), if v < 0.0 { Prec::Sum } else { Prec::Atom })
            }
            leaf => (self.atom(leaf), Prec::Atom),
        };
        if prec < context {
            match self.style {
                TextStyle::Text => format!("({text})"),
                TextStyle::Latex => format!("\\left({text}\\right)"),
            }
        } else {
            text
        }
    }

    fn atom(&self, node: Node) -> String {
        let latex = self.style == TextStyle::Latex;
        let coord = |i: u32| {
            let n = self.names.coordinate(i);
            if latex {
                latex_identifier(&n)
            } else {
                n
            }
        };
        match node {
            Node::Var(Var::Param(i)) => {
                let n = self.names.parameter(i);
                if latex {
                    latex_identifier(&n)
                } else {
                    n
                }
            }
            Node::Var(Var::Q(i)) => coord(i),
            Node::Var(Var::Ext(i)) => {
                let n = self.names.external(i);
                if latex {
                    latex_identifier(&n)
                } else {
                    n
                }
            }
            Node::Var(Var::Qd(i)) if latex => dotted(&coord(i), "\\dot"),
            Node::Var(Var::Qdd(i)) if latex => dotted(&coord(i), "\\ddot"),
            Node::Var(Var::Qd(i)) => format!("{}_dot", coord(i)),
            Node::Var(Var::Qdd(i)) => format!("{}_ddot", coord(i)),
            Node::Sin(i) if latex => format!("\\sin{}", braced(&coord(i))),
            Node::Cos(i) if latex => format!("\\cos{}", braced(&coord(i))),
            Node::Sin(i) => format!("sin({})", coord(i)),
            Node::Cos(i) => format!("cos({})", coord(i)),
            other => unreachable!("{other:?} is not an atom"),
        }
    }

    /// The terms of the sum `id`, each with `true` when it enters negated: a
    /// negated sum among them is spliced in term by term, so `a - (b + c)`
    /// reads `a - b - c` and `-(-a - b)` reads `a + b`.
    fn sum_terms(&self, id: ExprId, negated: bool, out: &mut Vec<(ExprId, bool)>) {
        let top = out.is_empty();
        match self.pool.node(id) {
            Node::Add(a, b) if top || (self.bound)(id).is_none() => {
                self.sum_terms(a, negated, out);
                self.sum_terms(b, negated, out);
            }
            Node::Mul(..) if (self.bound)(id).is_none() => match self.product_parts(id) {
                (c, f) if c == -1.0 && f.len() == 1 && self.is_open_sum(f[0]) => self.sum_terms(f[0], !negated, out),
                _ => out.push((id, negated)),
            },
            _ => out.push((id, negated)),
        }
    }

    fn is_open_sum(&self, id: ExprId) -> bool {
        matches!(self.pool.node(id), Node::Add(..)) && (self.bound)(id).is_none()
    }

    fn sum(&self, id: ExprId) -> String {
        let mut terms = Vec::new();
        self.sum_terms(id, false, &mut terms);
        let mut text = String::new();
        for (k, (negative, body)) in self.grouped_terms(&terms).into_iter().enumerate() {
            match (k, negative) {
                (0, true) => write!(text, "-{body}"),
                (0, false) => write!(text, "{body}"),
                (_, true) => write!(text, " - {body}"),
                (_, false) => write!(text, " + {body}"),
            }
            .expect("writing to a String");
        }
        text
    }

    /// The terms of a sum as `(negative, text)`, with terms that share all but
    /// their parameter factors grouped the way the paper writes them:
    /// `l6*sin(theta3) + l7*sin(theta3)` → `(l6 + l7)*sin(theta3)`.
    fn grouped_terms(&self, terms: &[(ExprId, bool)]) -> Vec<(bool, String)> {
        struct Term {
            coefficient: f64,
            params: Vec<ExprId>,
            rest: Vec<ExprId>,
            id: ExprId,
            negated: bool,
        }
        let split: Vec<Term> = terms
            .iter()
            .map(|&(t, negated)| {
                if (self.bound)(t).is_some() {
                    let coefficient = if negated { -1.0 } else { 1.0 };
                    return Term { coefficient, params: Vec::new(), rest: vec![t], id: t, negated };
                }
                let (c, factors) = self.product_parts(t);
                let c = if negated { -c } else { c };
                let (params, mut rest): (Vec<ExprId>, Vec<ExprId>) =
                    factors.into_iter().partition(|&f| matches!(self.pool.node(f), Node::Var(Var::Param(_))));
                rest.sort();
                Term { coefficient: c, params, rest, id: t, negated }
            })
            .collect();
        let mut used = vec![false; split.len()];
        let mut out = Vec::new();
        for i in 0..split.len() {
            if used[i] {
                continue;
            }
            let t = &split[i];
            let members: Vec<usize> = (i..split.len())
                .filter(|&j| !used[j] && !t.rest.is_empty() && !split[j].params.is_empty() && split[j].rest == t.rest)
                .collect();
            if members.len() < 2 || t.params.is_empty() {
                used[i] = true;
                let body = match ((self.bound)(t.id).is_some(), t.negated) {
                    (true, negated) => (negated, self.expr(t.id, Prec::Sum, false)),
                    (false, negated) => {
                        let (c, factors) = self.product_parts(t.id);
                        let c = if negated { -c } else { c };
                        match (c < 0.0, negated) {
                            (true, _) => (true, self.product(-c, &factors)),
                            (false, false) => (false, self.expr(t.id, Prec::Sum, false)),
                            (false, true) => (false, self.product(c, &factors)),
                        }
                    }
                };
                out.push(body);
                continue;
            }
            let all_negative = members.iter().all(|&j| split[j].coefficient < 0.0);
            let mut inner = String::new();
            for (k, &j) in members.iter().enumerate() {
                used[j] = true;
                let c = if all_negative { -split[j].coefficient } else { split[j].coefficient };
                let part = self.product(c.abs(), &split[j].params);
                let sign = if c < 0.0 { "-" } else { "+" };
                match (k, sign) {
                    (0, "-") => write!(inner, "-{part}"),
                    (0, _) => write!(inner, "{part}"),
                    (_, s) => write!(inner, " {s} {part}"),
                }
                .expect("writing to a String");
            }
            let (open, close, sep) = match self.style {
                TextStyle::Text => ("(", ")", "*"),
                TextStyle::Latex => ("\\left(", "\\right)", " "),
            };
            let rest = self.product(1.0, &t.rest);
            out.push((all_negative, format!("{open}{inner}{close}{sep}{rest}")));
        }
        out
    }

    /// `(coefficient, factors)` of a flattened product.
    fn product_parts(&self, id: ExprId) -> (f64, Vec<ExprId>) {
        let mut factors = Vec::new();
        let mut c = 1.0;
        let mut stack = vec![id];
        while let Some(e) = stack.pop() {
            match self.pool.node(e) {
                Node::Mul(a, b) if e == id || (self.bound)(e).is_none() => {
                    stack.push(b);
                    stack.push(a);
                }
                Node::Const(bits) => c *= f64::from_bits(bits),
                _ => factors.push(e),
            }
        }
        (c, factors)
    }

    fn product(&self, c: f64, factors: &[ExprId]) -> String {
        let sep = if self.style == TextStyle::Latex { " " } else { "*" };
        let mut parts: Vec<String> = Vec::new();
        if c != 1.0 || factors.is_empty() {
            parts.push(number(c));
        }
        // The paper's order: lengths, then rates, then trigonometric factors.
        let rank = |&f: &ExprId| match self.pool.node(f) {
            _ if (self.bound)(f).is_some() => 4,
            Node::Var(Var::Param(_)) => 0,
            Node::Var(Var::Qd(_) | Var::Qdd(_)) => 1,
            Node::Var(Var::Q(_)) => 2,
            Node::Sin(_) | Node::Cos(_) => 3,
            _ => 5,
        };
        let mut sorted = factors.to_vec();
        sorted.sort_by_key(rank);
        // Equal factors print as a power: `theta1_dot^2`.
        let mut k = 0;
        while k < sorted.len() {
            let run = sorted[k..].iter().take_while(|&&f| f == sorted[k]).count();
            let base = self.expr(sorted[k], if run > 1 { Prec::Atom } else { Prec::Product }, false);
            parts.push(match (run, self.style) {
                (1, _) => base,
                (n, TextStyle::Text) => format!("{base}^{n}"),
                (n, TextStyle::Latex) => format!("{base}^{{{n}}}"),
            });
            k += run;
        }
        parts.join(sep)
    }
}

fn number(v: f64) -> String {
    format!("{v}")
}

fn braced(s: &str) -> String {
    if s.chars().count() == 1 || s.starts_with('\\') {
        s.to_string()
    } else {
        format!("{{{s}}}")
    }
}

/// `\dot{\theta}_{1}` from `\theta_{1}`.
fn dotted(latex: &str, accent: &str) -> String {
    match latex.split_once('_') {
        Some((stem, sub)) => format!("{accent}{{{stem}}}_{sub}"),
        None => format!("{accent}{{{latex}}}"),
    }
}

impl Pool {
    /// The s-expression form of `id` (see the module documentation).
    pub fn sexpr(&self, id: ExprId) -> String {
        let names = IndexNames;
        match self.node(id) {
            Node::Const(bits) => number(f64::from_bits(bits)),
            Node::Var(Var::Param(i)) => names.parameter(i),
            Node::Var(Var::Q(i)) => names.coordinate(i),
            Node::Var(Var::Qd(i)) => format!("qd{i}"),
            Node::Var(Var::Qdd(i)) => format!("qdd{i}"),
            Node::Var(Var::Ext(i)) => format!("u{i}"),
            Node::Sin(i) => format!("(sin q{i})"),
            Node::Cos(i) => format!("(cos q{i})"),
            Node::Add(a, b) => format!("(+ {} {})", self.sexpr(a), self.sexpr(b)),
            Node::Mul(a, b) => format!("(* {} {})", self.sexpr(a), self.sexpr(b)),
            Node::Div(a, b) => format!("(/ {} {})", self.sexpr(a), self.sexpr(b)),
            Node::Call(f, a) => format!("({} {})", format!("{f:?}").to_lowercase(), self.sexpr(a)),
        }
    }

    /// `id` in readable infix text or LaTeX, with the layout's names.
    pub fn display(&self, id: ExprId, names: &dyn Names, style: TextStyle) -> String {
        Printer::new(self, names, style).print(id)
    }
}
