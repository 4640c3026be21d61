//! Base parameters as a person reads them, like SYMORO+ prints them:
//! `E.IxxR = E.Ixx - E.Izz + (l6 + l7)^2*(G.m + M.m + P.m + R.m) - …`.
//!
//! A combination (`BaseParameters::combinations`) is linear in the standard
//! parameters' atoms with coefficients polynomial in the layout's
//! parameters, but the pool holds it as the regrouping built it, with terms
//! that cancel (`(-l4^2 + l4^2 + l5^2)*…`) and like terms apart. Here it is
//! expanded ([`Pool::polynomial`](crate::expr::Pool::polynomial)) into
//! `Σ_k P_k(l) π_k` — one polynomial `P_k` per standard parameter, cancelled
//! terms dropped — and printed:
//! 1. the standard parameter the base parameter is named after (its column);
//! 2. the other standard parameters with coefficient ±1, in standard order;
//! 3. the rest grouped by equal coefficient up to sign, `P (±π_a ± π_b …)`,
//!    groups in the order of their first standard parameter. A coefficient
//!    prints with its common monomial and integer-ratio constant pulled out
//!    (`2*l2*(l5 + l6)`), as a square when it is one (`(l6 + l7)^2`), and its
//!    numbers as short decimals or small fractions (`0.01`, `1/12`) when
//!    those are within 1e-12 relative.
//!
//! Display only: computed when printing, never part of the model or the
//! emitted code. A combination not of that form (none on the shipped
//! layouts) prints as the pool's own display.

use super::{Model, StandardNames};
use crate::expr::{latex_identifier, Monomial, Polynomial, TextStyle, Var};
use crate::layout::LayoutNames;
use std::collections::BTreeMap;
use std::fmt::Write;

/// Largest intermediate polynomial the expansion builds before giving up.
const MAX_TERMS: usize = 20_000;
/// Relative tolerance for printed numbers and for equal coefficients.
const SAME: f64 = 1e-12;

/// One base parameter's combination in canonical form: `Σ_k P_k(l) π_k`.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseFormula {
    /// The standard parameter the base parameter is named after (its column).
    pub named: usize,
    /// Each standard parameter that enters, in standard order, with its
    /// coefficient: a nonzero polynomial in the layout's parameters
    /// (`Var::Param` only).
    pub terms: Vec<(usize, Polynomial)>,
}

impl BaseFormula {
    /// Base parameter `j` of `model` in canonical form; `None` without a
    /// regressor, for `j` out of range, or when the combination is not linear
    /// in the standard parameters with polynomial coefficients.
    pub fn new(model: &Model, j: usize) -> Option<Self> {
        let reg = model.regressor.as_ref()?;
        let e = *reg.base.combinations.get(j)?;
        let poly = model.pool.polynomial(e, MAX_TERMS)?;
        let atoms = reg.atom_base..reg.atom_base + reg.len() as u32;
        let mut per: BTreeMap<usize, Vec<(Monomial, f64)>> = BTreeMap::new();
        for (m, c) in poly.terms() {
            let mut atom = None;
            let mut rest = Monomial::one();
            for &(v, power) in m.factors() {
                match v {
                    Var::Ext(i) if atoms.contains(&i) && power == 1 && atom.is_none() => {
                        atom = Some((i - reg.atom_base) as usize);
                    }
                    Var::Param(_) => (0..power).for_each(|_| rest = rest.times(&Monomial::var(v))),
                    _ => return None,
                }
            }
            per.entry(atom?).or_default().push((rest, c));
        }
        let terms: Vec<(usize, Polynomial)> =
            per.into_iter().map(|(k, t)| (k, Polynomial::from_terms(t))).filter(|(_, p)| !p.is_empty()).collect();
        Some(BaseFormula { named: reg.base.columns[j], terms })
    }

    /// Its value at layout parameters `params` and standard parameters `standard`.
    pub fn eval(&self, params: &[f64], standard: &[f64]) -> f64 {
        let value = |v: Var| match v {
            Var::Param(i) => params[i as usize],
            other => unreachable!("{other:?} in a coefficient"),
        };
        self.terms.iter().map(|(k, p)| p.eval(&value) * standard[*k]).sum()
    }

    /// The formula in `style`, with `model`'s names (see the module
    /// documentation). Panics when `model` has no regressor.
    pub fn display(&self, model: &Model, style: TextStyle) -> String {
        let reg = model.regressor.as_ref().expect("a base formula comes from a regressor");
        let f = Format { names: LayoutNames(&model.layout), standard: &reg.names, style };
        // (normalized coefficient, members with their signs)
        let mut groups: Vec<(Polynomial, Vec<(usize, bool)>)> = Vec::new();
        let mut pieces: Vec<(bool, String)> = Vec::new();
        let mut units: Vec<(bool, String)> = Vec::new();
        for (k, p) in &self.terms {
            let (negative, q) = normalized(p);
            if *k == self.named {
                pieces.push(f.term(negative, &q, &[(*k, false)]));
            } else if is_one(&q) {
                units.push((negative, f.standard(*k)));
            } else {
                match groups.iter_mut().find(|g| same(&g.0, &q)) {
                    Some(g) => g.1.push((*k, negative)),
                    None => groups.push((q, vec![(*k, negative)])),
                }
            }
        }
        pieces.extend(units);
        pieces.extend(groups.iter().map(|(q, members)| {
            let all_negative = members.iter().all(|m| m.1);
            let members: Vec<(usize, bool)> = members.iter().map(|&(k, n)| (k, n && !all_negative)).collect();
            f.term(all_negative, q, &members)
        }));
        let mut text = signed(&pieces);
        if text.is_empty() {
            text.push('0');
        }
        text
    }
}

/// Base parameter `j` of `model` as a readable combination of the standard
/// parameters (see the module documentation), in `style`; the pool's own
/// display where the combination has not the expected form.
///
/// Panics when `model` has no regressor or `j` is not a base parameter.
pub fn base_parameter_formula(model: &Model, j: usize, style: TextStyle) -> String {
    let reg = model.regressor.as_ref().expect("base parameters need a regressor");
    let e = reg.base.combinations[j];
    match BaseFormula::new(model, j) {
        Some(formula) => formula.display(model, style),
        None => model.pool.display(e, &StandardNames { layout: &model.layout, regressor: reg }, style),
    }
}

/// The terms of `p` in display order: higher degree first, then by variables
/// (`l6^2`, `l6*l7`, `l7^2`, …, constant last).
fn display_order(p: &Polynomial) -> Vec<(&Monomial, f64)> {
    let mut terms: Vec<(&Monomial, f64)> = p.terms().collect();
    let key = |m: &Monomial| {
        let vars: Vec<Var> = m.factors().iter().flat_map(|&(v, e)| std::iter::repeat_n(v, e as usize)).collect();
        (std::cmp::Reverse(m.degree()), vars)
    };
    terms.sort_by_key(|(m, _)| key(m));
    terms
}

/// `(negative, ±p)` with the first term in display order positive.
fn normalized(p: &Polynomial) -> (bool, Polynomial) {
    let negative = display_order(p).first().is_some_and(|t| t.1 < 0.0);
    let s = if negative { -1.0 } else { 1.0 };
    (negative, Polynomial::from_terms(p.terms().map(|(m, c)| (m.clone(), s * c))))
}

fn is_one(p: &Polynomial) -> bool {
    let mut t = p.terms();
    matches!((t.next(), t.next()), (Some((m, c)), None) if m.degree() == 0 && close(c, 1.0))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= SAME * a.abs().max(b.abs())
}

/// Equal monomials with coefficients equal within [`SAME`].
fn same(a: &Polynomial, b: &Polynomial) -> bool {
    a.len() == b.len() && a.terms().zip(b.terms()).all(|((ma, ca), (mb, cb))| ma == mb && close(ca, cb))
}

/// A printed number.
enum Number {
    /// A decimal of at most six significant digits.
    Short(String),
    /// A fraction `p/q`, `q ≤ 100`.
    Fraction(String, String),
    /// Every digit.
    Full(String),
}

fn is_short(c: f64) -> bool {
    !matches!(number(c), Number::Full(_))
}

/// `c` as a short decimal or a small fraction when one is within [`SAME`].
fn number(c: f64) -> Number {
    for digits in 1..=6 {
        let v: f64 = format!("{:.*e}", digits - 1, c).parse().expect("a formatted number");
        if close(v, c) {
            return Number::Short(format!("{v}"));
        }
    }
    for q in 2..=100_i64 {
        let p = (c * q as f64).round();
        if p != 0.0 && close(p / q as f64, c) {
            return Number::Fraction(format!("{p}"), format!("{q}"));
        }
    }
    Number::Full(format!("{c}"))
}

/// `a - b + c` from `[(false, a), (true, b), (false, c)]`.
fn signed(pieces: &[(bool, String)]) -> String {
    let mut text = String::new();
    for (i, (negative, body)) in pieces.iter().enumerate() {
        let sign = match (i, negative) {
            (0, true) => "-",
            (0, false) => "",
            (_, true) => " - ",
            (_, false) => " + ",
        };
        let _ = write!(text, "{sign}{body}");
    }
    text
}

struct Format<'a> {
    names: LayoutNames<'a>,
    standard: &'a [String],
    style: TextStyle,
}

impl Format<'_> {
    fn latex(&self) -> bool {
        self.style == TextStyle::Latex
    }

    fn paren(&self, s: &str) -> String {
        if self.latex() {
            format!("\\left({s}\\right)")
        } else {
            format!("({s})")
        }
    }

    fn standard(&self, k: usize) -> String {
        let name = &self.standard[k];
        if self.latex() {
            format!("\\mathrm{{{}}}", name.replace('_', "\\_"))
        } else {
            name.clone()
        }
    }

    fn parameter(&self, i: u32) -> String {
        use crate::expr::Names;
        let name = self.names.parameter(i);
        if self.latex() {
            latex_identifier(&name)
        } else {
            name
        }
    }

    fn power(&self, base: &str, e: u32) -> String {
        match (e, self.latex()) {
            (1, _) => base.to_string(),
            (e, false) => format!("{base}^{e}"),
            (e, true) => format!("{base}^{{{e}}}"),
        }
    }

    /// `c · m` for `c > 0` as factors (the `1` of `1 · m` left out unless `m = 1`).
    fn product(&self, c: f64, m: &Monomial) -> Vec<String> {
        let mut parts = Vec::new();
        if !close(c, 1.0) || m.degree() == 0 {
            parts.push(match number(c) {
                Number::Short(p) | Number::Full(p) => p,
                Number::Fraction(p, q) if self.latex() => format!("\\tfrac{{{p}}}{{{q}}}"),
                Number::Fraction(p, q) => format!("{p}/{q}"),
            });
        }
        for &(v, e) in m.factors() {
            let Var::Param(i) = v else { unreachable!("{v:?} in a coefficient") };
            parts.push(self.power(&self.parameter(i), e));
        }
        parts
    }

    fn join(&self, parts: &[String]) -> String {
        parts.join(if self.latex() { " " } else { "*" })
    }

    /// The terms of `p` as signed pieces, in display order.
    fn pieces(&self, p: &Polynomial) -> Vec<(bool, String)> {
        display_order(p).into_iter().map(|(m, c)| (c < 0.0, self.join(&self.product(c.abs(), m)))).collect()
    }

    /// `p` expanded, as a signed sum.
    fn sum(&self, p: &Polynomial) -> String {
        signed(&self.pieces(p))
    }

    /// The factors of a coefficient `q` whose first term is positive: `[]`
    /// for 1, else number, monomial and the remaining sum (squared when it is
    /// a square of a sum of parameters).
    fn coefficient(&self, q: &Polynomial) -> Vec<String> {
        let terms = display_order(q);
        if let [(m, c)] = terms[..] {
            return if m.degree() == 0 && close(c, 1.0) { Vec::new() } else { self.product(c, m) };
        }
        let g = terms.iter().skip(1).fold(terms[0].0.clone(), |g, t| g.gcd(t.0));
        let k0 = terms[0].1;
        let integral = terms.iter().all(|t| {
            let r = t.1 / k0;
            close(r, r.round())
        });
        let k = if integral { k0 } else { 1.0 };
        let rest = Polynomial::from_terms(
            terms.iter().map(|(m, c)| (m.divided_by(&g).expect("the gcd divides every term"), c / k)),
        );
        let mut parts = self.product(k, &g);
        if parts == ["1"] {
            parts.clear();
        }
        parts.push(match self.squares(&rest) {
            Some(pieces) if pieces.len() == 1 && !pieces[0].0 => pieces.into_iter().next().expect("one").1,
            Some(pieces) => self.paren(&signed(&pieces)),
            None => self.paren(&self.sum(&rest)),
        });
        parts
    }

    /// `(c, r)` with `c r² = p` when `p` is `c` times the square of a sum of
    /// at least two parameters whose coefficients (the first 1) are short
    /// numbers: `l6^2 + 2*l6*l7 + l7^2 = (l6 + l7)^2`.
    fn square_root(p: &Polynomial) -> Option<(f64, Polynomial)> {
        let terms: Vec<(&Monomial, f64)> = p.terms().collect();
        let squares: Vec<(Var, f64)> = terms
            .iter()
            .filter_map(|(m, c)| match m.factors() {
                [(v, 2)] => Some((*v, *c)),
                _ => None,
            })
            .collect();
        let n = squares.len();
        if n < 2 || terms.len() != n * (n + 1) / 2 {
            return None;
        }
        let cross = |a: Var, b: Var| {
            let m = Monomial::var(a).times(&Monomial::var(b));
            terms.iter().find(|t| *t.0 == m).map(|t| t.1)
        };
        let (v0, c) = squares[0];
        let mut root = vec![(Monomial::var(v0), 1.0)];
        for &(v, s) in &squares[1..] {
            let ratio = s / c;
            if ratio <= 0.0 || !is_short((ratio).sqrt()) {
                return None;
            }
            root.push((Monomial::var(v), (cross(v0, v)? / c).signum() * ratio.sqrt()));
        }
        let r = Polynomial::from_terms(root);
        let square: Vec<(Monomial, f64)> =
            r.terms().flat_map(|(ma, ca)| r.terms().map(move |(mb, cb)| (ma.times(mb), c * ca * cb))).collect();
        same(&Polynomial::from_terms(square), p).then_some((c, r))
    }

    /// A quadratic form `p` (every term of degree 2) as signed pieces, one per
    /// group of parameters that cross terms connect, when some group of two
    /// or more is a square: `l4^2 + l8^2 + 2*l8*l9 + l9^2 → l4^2 + (l8 + l9)^2`.
    fn squares(&self, p: &Polynomial) -> Option<Vec<(bool, String)>> {
        if p.terms().any(|(m, _)| m.degree() != 2) {
            return None;
        }
        // Connected groups of variables (each term joins its variables).
        let mut group: Vec<(Var, usize)> = Vec::new();
        for (m, _) in p.terms() {
            let ids: Vec<usize> = m
                .factors()
                .iter()
                .map(|&(v, _)| match group.iter().find(|g| g.0 == v) {
                    Some(g) => g.1,
                    None => {
                        group.push((v, group.len()));
                        group.len() - 1
                    }
                })
                .collect();
            let target = ids.iter().copied().min().expect("a degree-2 monomial has factors");
            for id in ids {
                group.iter_mut().filter(|g| g.1 == id).for_each(|g| g.1 = target);
            }
        }
        let group_of = |m: &Monomial| group.iter().find(|g| g.0 == m.factors()[0].0).expect("seen").1;
        let mut parts: BTreeMap<usize, Vec<(Monomial, f64)>> = BTreeMap::new();
        for (m, c) in p.terms() {
            parts.entry(group_of(m)).or_default().push((m.clone(), c));
        }
        let mut any = false;
        let mut pieces = Vec::new();
        for terms in parts.into_values() {
            let part = Polynomial::from_terms(terms);
            match Self::square_root(&part) {
                Some((c, r)) => {
                    any = true;
                    let mut factors = self.product(c.abs(), &Monomial::one());
                    if close(c.abs(), 1.0) {
                        factors.clear();
                    }
                    factors.push(self.power(&self.paren(&self.sum(&r)), 2));
                    pieces.push((c < 0.0, self.join(&factors)));
                }
                None => pieces.extend(self.pieces(&part)),
            }
        }
        any.then_some(pieces)
    }

    /// `(negative, text)` of `q · (±π_a ± π_b …)`.
    fn term(&self, negative: bool, q: &Polynomial, members: &[(usize, bool)]) -> (bool, String) {
        let inner: Vec<(bool, String)> = members.iter().map(|&(k, minus)| (minus, self.standard(k))).collect();
        let mut parts = self.coefficient(q);
        parts.push(if members.len() > 1 || members[0].1 { self.paren(&signed(&inner)) } else { signed(&inner) });
        (negative, self.join(&parts))
    }
}

#[cfg(test)]
#[path = "base_display_tests.rs"]
mod tests;
