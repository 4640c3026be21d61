//! Printing a factored sum as text or LaTeX, and counting its operations.
//!
//! Numbers print as the layout wrote them: a coefficient is the nearest short
//! decimal (up to six significant digits) or small fraction (denominator up
//! to 1000) within 10⁻¹² relative — `0.0001` for `0.00009999999999999999`,
//! `d1^2*m1/12` — and as Rust's shortest round-trip form otherwise.
//!
//! Text: `2*d1*d2*m4*cos(theta2)`, `cos(theta2 + theta4)`, `sin(theta6)^2`,
//! rates `theta1_dot`; LaTeX: `\cos(\theta_2 + \theta_4)`, `\tfrac{1}{12}`,
//! `\dot{\theta}_1`, single-character subscripts without braces.

use super::factor::{Factor, Sum};
use super::{Angle, Atom, Trig};
use crate::expr::{latex_identifier, ExprId, Func, Names, Node, Pool, TextStyle};
use std::cell::RefCell;
use std::collections::HashMap;

/// Relative distance within which a printed number stands for a coefficient.
const EXACT: f64 = 1e-12;

/// A coefficient as it prints.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Number {
    /// A decimal (or integer) in its shortest form.
    Decimal(String),
    /// `p/q` with `q > 1`.
    Ratio(i64, i64),
    /// Neither: Rust's shortest round-trip form (`131.54817586529467`).
    Long(String),
}

/// `c ≥ 0` as a short decimal or small fraction (see the module documentation).
pub(crate) fn number(c: f64) -> Number {
    let close = |x: f64| (x - c).abs() <= EXACT * c.abs();
    for digits in 1..=6 {
        let text = format!("{c:.*e}", digits - 1);
        let x: f64 = text.parse().expect("a formatted float parses");
        if close(x) {
            return Number::Decimal(format!("{x}"));
        }
    }
    for q in 2..=1000_i64 {
        let p = (c * q as f64).round();
        if p != 0.0 && p.abs() < 1e12 && close(p / q as f64) {
            return Number::Ratio(p as i64, q);
        }
    }
    Number::Long(format!("{c}"))
}

/// Operations a coefficient adds to its product: none for ±1, one for a
/// decimal factor or a `/q`, two for `p*…/q`.
pub(crate) fn coefficient_cost(c: f64) -> usize {
    let a = c.abs();
    if (a - 1.0).abs() <= EXACT {
        return 0;
    }
    match number(a) {
        Number::Decimal(_) => 1,
        Number::Ratio(1, _) => 1,
        Number::Ratio(..) => 2,
        // Not an operation more, but a number nobody can check: avoid it.
        Number::Long(_) => 4,
    }
}

/// Operations in a text formula: each `+ - * / ^` (binary or unary) and each
/// function call — what `tools/trigsimp_fixtures.py` counts in SymPy's output.
pub fn operations(text: &str) -> usize {
    let mut n = 0;
    let mut previous = ' ';
    for ch in text.chars() {
        if "+-*/^".contains(ch) || (ch == '(' && (previous.is_alphanumeric() || previous == '_')) {
            n += 1;
        }
        previous = ch;
    }
    n
}

/// Prints factored sums of one pool's atoms.
pub(crate) struct Printer<'a> {
    pub(crate) pool: &'a Pool,
    pub(crate) names: &'a dyn Names,
    pub(crate) style: TextStyle,
    /// Nodes kept whole that print by a name `(text, LaTeX)`.
    pub(crate) named: &'a super::Named,
    /// Nodes kept whole, already printed (in this printer's style).
    pub(crate) kept: RefCell<HashMap<ExprId, String>>,
}

impl<'a> Printer<'a> {
    fn latex(&self) -> bool {
        self.style == TextStyle::Latex
    }

    /// `sum` in the printer's style.
    pub(crate) fn print(&self, sum: &Sum) -> String {
        if sum.is_empty() {
            return "0".into();
        }
        let mut text = String::new();
        for (k, p) in sum.iter().enumerate() {
            let body = self.product(p.c.abs(), &p.factors);
            let sign = match (k, p.c < 0.0) {
                (0, true) => "-",
                (0, false) => "",
                (_, true) => " - ",
                (_, false) => " + ",
            };
            text.push_str(sign);
            text.push_str(&body);
        }
        text
    }

    /// A printer with nothing printed yet.
    pub(crate) fn new(pool: &'a Pool, names: &'a dyn Names, style: TextStyle, named: &'a super::Named) -> Self {
        Printer { pool, names, style, named, kept: RefCell::default() }
    }

    fn identifier(&self, name: String) -> String {
        if !self.latex() {
            return name;
        }
        let l = latex_identifier(&name);
        // `\theta_{2}` → `\theta_2`: braces only around longer subscripts.
        match l.split_once("_{") {
            Some((stem, sub)) if sub.chars().count() == 2 => format!("{stem}_{}", &sub[..sub.len() - 1]),
            _ => l,
        }
    }

    fn coordinate(&self, i: u32) -> String {
        self.identifier(self.names.coordinate(i))
    }

    fn dotted(&self, i: u32, accent: &str, suffix: &str) -> String {
        if !self.latex() {
            return format!("{}{suffix}", self.names.coordinate(i));
        }
        let c = self.coordinate(i);
        match c.split_once('_') {
            Some((stem, sub)) => format!("\\{accent}{{{stem}}}_{sub}"),
            None => format!("\\{accent}{{{c}}}"),
        }
    }

    fn atom(&self, a: Atom) -> String {
        match a {
            Atom::Param(i) => self.identifier(self.names.parameter(i)),
            Atom::Ext(i) => self.identifier(self.names.external(i)),
            Atom::Q(i) => self.coordinate(i),
            Atom::Qd(i) => self.dotted(i, "dot", "_dot"),
            Atom::Qdd(i) => self.dotted(i, "ddot", "_ddot"),
            Atom::Opaque(id) => self.opaque(id),
        }
    }

    /// A node kept whole, its parts simplified on their own (once).
    fn opaque(&self, id: ExprId) -> String {
        if let Some((text, latex)) = self.named.get(&id) {
            return if self.latex() { latex.clone() } else { text.clone() };
        }
        if let Some(text) = self.kept.borrow().get(&id) {
            return text.clone();
        }
        let text = self.opaque_uncached(id);
        self.kept.borrow_mut().insert(id, text.clone());
        text
    }

    /// A node kept whole, printed as itself even when it has a name.
    pub(crate) fn opaque_uncached(&self, id: ExprId) -> String {
        let part = |e| {
            super::formula_named(self.pool, e, self.names, self.style, self.named)
                .unwrap_or_else(|| self.pool.display(e, self.names, self.style))
        };
        let wrapped = |e| {
            let t = part(e);
            if operations(&t) > 0 && !self.latex() {
                format!("({t})")
            } else {
                t
            }
        };
        match (self.pool.node(id), self.latex()) {
            (Node::Div(a, b), false) => format!("{}/{}", wrapped(a), wrapped(b)),
            (Node::Div(a, b), true) => format!("\\frac{{{}}}{{{}}}", part(a), part(b)),
            (Node::Call(Func::Sqrt, a), true) => format!("\\sqrt{{{}}}", part(a)),
            (Node::Call(f, a), true) => {
                let name = match f {
                    Func::Tanh => "\\tanh",
                    Func::Sign => "\\operatorname{sign}",
                    Func::Sqrt => unreachable!("handled above"),
                };
                format!("{name}\\left({}\\right)", part(a))
            }
            (Node::Call(f, a), false) => format!("{}({})", format!("{f:?}").to_lowercase(), part(a)),
            (other, _) => unreachable!("{other:?} is not kept whole"),
        }
    }

    fn angle(&self, angle: &Angle) -> String {
        let mut text = String::new();
        for (k, &(i, n)) in angle.0.iter().enumerate() {
            let name = self.coordinate(i);
            let m = n.unsigned_abs();
            let body = match (m, self.latex()) {
                (1, _) => name,
                (_, false) => format!("{m}*{name}"),
                (_, true) => format!("{m} {name}"),
            };
            let sign = match (k, n < 0) {
                (0, true) => "-",
                (0, false) => "",
                (_, true) => " - ",
                (_, false) => " + ",
            };
            text.push_str(sign);
            text.push_str(&body);
        }
        text
    }

    fn trig(&self, t: &Trig, e: u32) -> String {
        let f = if t.sin { "sin" } else { "cos" };
        let arg = self.angle(&t.angle);
        match (self.latex(), e) {
            (false, 1) => format!("{f}({arg})"),
            (false, _) => format!("{f}({arg})^{e}"),
            (true, 1) => format!("\\{f}({arg})"),
            (true, _) => format!("\\{f}^{{{e}}}({arg})"),
        }
    }

    fn power(&self, base: String, e: u32) -> String {
        match (e, self.latex()) {
            (1, _) => base,
            (_, false) => format!("{base}^{e}"),
            (_, true) => format!("{base}^{{{e}}}"),
        }
    }

    fn factor(&self, f: &Factor) -> String {
        match f {
            Factor::Atom(a, e) => {
                let base = self.atom(*a);
                let base = if matches!(a, Atom::Opaque(_)) && operations(&base) > 0 && !self.latex() && *e != 1 {
                    format!("({base})")
                } else {
                    base
                };
                self.power(base, e.unsigned_abs())
            }
            Factor::Trig(t, e) => self.trig(t, *e),
            Factor::Sum(s) => match self.latex() {
                true => format!("\\left({}\\right)", self.print(s)),
                false => format!("({})", self.print(s)),
            },
        }
    }

    /// `c · factors` for `c > 0`: number, atoms, sums, then sines and cosines.
    fn product(&self, c: f64, factors: &[Factor]) -> String {
        let rank = |f: &Factor| match f {
            Factor::Atom(..) => 0,
            Factor::Sum(_) => 1,
            Factor::Trig(..) => 2,
        };
        let mut sorted: Vec<&Factor> = factors.iter().collect();
        sorted.sort_by_key(|f| rank(f));
        let mut numerator: Vec<String> = Vec::new();
        let mut denominator: Vec<String> = Vec::new();
        let one = (c - 1.0).abs() <= EXACT;
        let mut ratio = None;
        if !one {
            match number(c) {
                Number::Decimal(d) | Number::Long(d) => numerator.push(d),
                Number::Ratio(p, q) => ratio = Some((p, q)),
            }
        }
        if let (Some((p, q)), false) = (ratio, self.latex()) {
            if p != 1 {
                numerator.push(p.to_string());
            }
            denominator.push(q.to_string());
        }
        for f in sorted {
            match f {
                Factor::Atom(a, e) if *e < 0 => denominator.push(self.factor(&Factor::Atom(*a, -e))),
                _ => numerator.push(self.factor(f)),
            }
        }
        if self.latex() {
            if let (Some((p, q)), true, true) = (ratio, numerator.is_empty(), denominator.is_empty()) {
                return format!("\\tfrac{{{p}}}{{{q}}}");
            }
            let num = if numerator.is_empty() { "1".to_string() } else { numerator.join(" ") };
            let body =
                if denominator.is_empty() { num } else { format!("\\frac{{{num}}}{{{}}}", denominator.join(" ")) };
            return match ratio {
                Some((p, q)) => format!("\\tfrac{{{p}}}{{{q}}} {body}"),
                None => body,
            };
        }
        let num = if numerator.is_empty() { "1".to_string() } else { numerator.join("*") };
        match denominator.len() {
            0 => num,
            1 => format!("{num}/{}", denominator[0]),
            _ => format!("{num}/({})", denominator.join("*")),
        }
    }
}
