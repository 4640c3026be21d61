//! Expansion into a canonical polynomial, for display: an expression built
//! from constants, variables, `+` and `×` only is multiplied out into
//! `Σ c_m · m` over distinct monomials `m = Π v^e` (variables in `Var` order),
//! like terms collected exactly once, at the end.
//!
//! Cancellation: each coefficient carries, besides its value `c`, the sum `|c|₊`
//! of the magnitudes of every product of input constants that made it
//! (`|a + b|₊ = |a|₊ + |b|₊`, `|a b|₊ = |a|₊ |b|₊`) — a bound on what rounding
//! could leave behind. A term with `|c| ≤ CANCELLED · |c|₊` cancelled (e.g.
//! `−l4² + l4²`) and is dropped; so is one with `|c| ≤ CANCELLED · max |c|₊`
//! over all terms, the residue of a cancellation the pool's own constant
//! folding made before (`0.3 x − 0.1·3 x` arrives as `−5.6e−17 x`).
//!
//! A display pass only: nothing here builds pool nodes, and the emitted code
//! never sees it. Nodes other than constants, variables, sums and products
//! (`sin`, `/`, `√`, …) make the expansion fail (`None`), as does a
//! polynomial past a size limit, and callers fall back to [`Pool::display`].

use super::{ExprId, Node, Pool, Var};
use std::collections::{BTreeMap, HashMap};

/// A coefficient smaller than this times the magnitudes that made it has cancelled.
pub const CANCELLED: f64 = 1e-12;

/// A product of variables with positive exponents, sorted by variable (the
/// empty product is `1`).
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Monomial(Vec<(Var, u32)>);

impl Monomial {
    /// The monomial `1`.
    pub fn one() -> Self {
        Monomial(Vec::new())
    }

    /// The monomial `v`.
    pub fn var(v: Var) -> Self {
        Monomial(vec![(v, 1)])
    }

    /// Its factors `(variable, exponent)`, in variable order.
    pub fn factors(&self) -> &[(Var, u32)] {
        &self.0
    }

    /// Total degree.
    pub fn degree(&self) -> u32 {
        self.0.iter().map(|f| f.1).sum()
    }

    /// The exponent of `v` (0 when absent).
    pub fn exponent(&self, v: Var) -> u32 {
        self.0.iter().find(|f| f.0 == v).map_or(0, |f| f.1)
    }

    /// `self · other`.
    pub fn times(&self, other: &Monomial) -> Monomial {
        let mut out: Vec<(Var, u32)> = Vec::with_capacity(self.0.len() + other.0.len());
        let (mut a, mut b) = (self.0.iter().peekable(), other.0.iter().peekable());
        loop {
            match (a.peek(), b.peek()) {
                (Some(&&(va, ea)), Some(&&(vb, eb))) => {
                    if va == vb {
                        out.push((va, ea + eb));
                        a.next();
                        b.next();
                    } else if va < vb {
                        out.push((va, ea));
                        a.next();
                    } else {
                        out.push((vb, eb));
                        b.next();
                    }
                }
                (Some(&&f), None) => {
                    out.push(f);
                    a.next();
                }
                (None, Some(&&f)) => {
                    out.push(f);
                    b.next();
                }
                (None, None) => break,
            }
        }
        Monomial(out)
    }

    /// `self / other` when `other` divides it.
    pub fn divided_by(&self, other: &Monomial) -> Option<Monomial> {
        let mut out = Vec::new();
        for &(v, e) in &self.0 {
            let d = other.exponent(v);
            match e.checked_sub(d)? {
                0 => {}
                r => out.push((v, r)),
            }
        }
        other.0.iter().all(|&(v, _)| self.exponent(v) > 0).then_some(Monomial(out))
    }

    /// The greatest common divisor of `self` and `other`.
    pub fn gcd(&self, other: &Monomial) -> Monomial {
        Monomial(
            self.0
                .iter()
                .filter_map(|&(v, e)| match e.min(other.exponent(v)) {
                    0 => None,
                    m => Some((v, m)),
                })
                .collect(),
        )
    }

    /// Its value, with `value(v)` for each variable.
    pub fn eval(&self, value: &dyn Fn(Var) -> f64) -> f64 {
        self.0.iter().map(|&(v, e)| value(v).powi(e as i32)).product()
    }
}

/// A polynomial `Σ c_m · m` with distinct monomials and no zero coefficient.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Polynomial {
    terms: BTreeMap<Monomial, f64>,
}

impl Polynomial {
    /// The terms, in monomial order.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, f64)> {
        self.terms.iter().map(|(m, &c)| (m, c))
    }

    /// Number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// True for the zero polynomial.
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// A polynomial from terms (equal monomials added; zero coefficients dropped).
    pub fn from_terms(terms: impl IntoIterator<Item = (Monomial, f64)>) -> Self {
        let mut map: BTreeMap<Monomial, f64> = BTreeMap::new();
        for (m, c) in terms {
            *map.entry(m).or_insert(0.0) += c;
        }
        map.retain(|_, c| *c != 0.0);
        Polynomial { terms: map }
    }

    /// Its value, with `value(v)` for each variable.
    pub fn eval(&self, value: &dyn Fn(Var) -> f64) -> f64 {
        self.terms.iter().map(|(m, c)| c * m.eval(value)).sum()
    }
}

/// Terms during expansion: coefficient and the magnitude that made it.
type Raw = BTreeMap<Monomial, (f64, f64)>;

fn add_into(acc: &mut Raw, other: &Raw) {
    for (m, &(c, s)) in other {
        let e = acc.entry(m.clone()).or_insert((0.0, 0.0));
        e.0 += c;
        e.1 += s;
    }
}

fn multiply(a: &Raw, b: &Raw) -> Raw {
    let mut out = Raw::new();
    for (ma, &(ca, sa)) in a {
        for (mb, &(cb, sb)) in b {
            let e = out.entry(ma.times(mb)).or_insert((0.0, 0.0));
            e.0 += ca * cb;
            e.1 += sa * sb;
        }
    }
    out
}

impl Pool {
    /// `id` multiplied out into a [`Polynomial`] over its variables, cancelled
    /// terms dropped (see the module documentation); `None` when `id` is not a
    /// polynomial or some intermediate has more than `max_terms` terms.
    pub fn polynomial(&self, id: ExprId, max_terms: usize) -> Option<Polynomial> {
        let mut memo: HashMap<ExprId, Raw> = HashMap::new();
        for e in self.reachable([id]) {
            let raw = match self.node(e) {
                Node::Const(bits) => {
                    let c = f64::from_bits(bits);
                    Raw::from([(Monomial::one(), (c, c.abs()))])
                }
                Node::Var(v) => Raw::from([(Monomial::var(v), (1.0, 1.0))]),
                Node::Add(a, b) => {
                    let mut s = memo[&a].clone();
                    add_into(&mut s, &memo[&b]);
                    s
                }
                Node::Mul(a, b) => multiply(&memo[&a], &memo[&b]),
                _ => return None,
            };
            if raw.len() > max_terms {
                return None;
            }
            memo.insert(e, raw);
        }
        let raw = memo.remove(&id).expect("the root is reachable");
        let largest = raw.values().fold(0.0_f64, |m, t| m.max(t.1));
        let terms =
            raw.into_iter().filter(|(_, (c, s))| c.abs() > CANCELLED * s.max(largest)).map(|(m, (c, _))| (m, c));
        Some(Polynomial { terms: terms.collect() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expands_collects_and_cancels() {
        let mut p = Pool::new();
        // (a + b)² − a² − 2 a b + 0.1·0.2·a → b² + 0.02 a (with 0.1·0.2 ≠ 0.02 in binary).
        let e = p
            .parse("(+ (* (+ p0 p1) (+ p0 p1)) (* -1 p0 p0) (* -2 p0 p1) (* 0.1 (+ p0 p2) 0.2) (* -0.02 p2))")
            .unwrap();
        let poly = p.polynomial(e, 100).unwrap();
        let terms: Vec<(String, f64)> = poly.terms().map(|(m, c)| (format!("{:?}", m.factors()), c)).collect();
        assert_eq!(terms.len(), 2, "{terms:?}");
        let value = |v: Var| match v {
            Var::Param(0) => 3.0,
            Var::Param(1) => 5.0,
            _ => unreachable!(),
        };
        assert!((poly.eval(&value) - (25.0 + 0.06)).abs() < 1e-12);
        // Cancellations that rounding leaves behind are dropped too: in the
        // expansion, and in the pool's own folding (0.3 − 0.1·3 = −5.6e−17).
        let f = p.parse("(+ (* 0.1 (+ p0 p1) 3) (* -0.3 p0) (* -0.3 p1))").unwrap();
        assert!(p.polynomial(f, 100).unwrap().is_empty());
        let g = p.parse("(+ p1 (+ (* 0.3 (+ p0 p2)) (* -0.1 (* 3 (+ p0 p2)))))").unwrap();
        assert_eq!(p.polynomial(g, 100).unwrap().len(), 1);
    }

    #[test]
    fn refuses_what_is_not_a_polynomial() {
        let mut p = Pool::new();
        let e = p.parse("(+ p0 (sin q0))").unwrap();
        assert!(p.polynomial(e, 100).is_none());
        let big = p.parse("(* (+ p0 p1) (+ p2 p3))").unwrap();
        assert!(p.polynomial(big, 3).is_none());
    }

    #[test]
    fn monomial_arithmetic() {
        let (a, b) = (Var::Param(0), Var::Param(1));
        let ab2 = Monomial::var(a).times(&Monomial::var(b)).times(&Monomial::var(b));
        assert_eq!(ab2.degree(), 3);
        assert_eq!(ab2.divided_by(&Monomial::var(b)), Some(Monomial::var(a).times(&Monomial::var(b))));
        assert_eq!(Monomial::var(a).divided_by(&Monomial::var(b)), None);
        assert_eq!(ab2.gcd(&Monomial::var(b).times(&Monomial::var(b))).degree(), 2);
    }
}
