//! Expansion into the canonical trigonometric sum: `Σ c · Π aᵉ · t`, at most
//! one factor `t = cos(k·q)` or `sin(k·q)` per term (a Fourier sum over the
//! joint angles with monomial coefficients).
//!
//! Products of trigonometric factors become sums,
//! `cos a cos b = ½ [cos(a − b) + cos(a + b)]`,
//! `sin a sin b = ½ [cos(a − b) − cos(a + b)]`,
//! `sin a cos b = ½ [sin(a + b) + sin(a − b)]`,
//! with `cos(−x) = cos x`, `sin(−x) = −sin x`, `cos 0 = 1`, `sin 0 = 0`. The
//! functions `cos(k·q)`, `sin(k·q)` over canonical angles are linearly
//! independent, so this form is unique: every identity among sines and
//! cosines of the joint angles holds in it as an equality of coefficients.
//!
//! Cancellation, as in [`Pool::polynomial`]: each coefficient carries the
//! sum `|c|₊` of the magnitudes of the products that made it; a term with
//! `|c| ≤ 10⁻¹² · max(|c|₊, max |c|₊)` cancelled and is dropped.

use super::{Angle, Atom, Key, Terms, Trig};
use crate::expr::{ExprId, Node, Pool, CANCELLED};
use std::collections::{BTreeMap, HashMap};

/// Terms during expansion: coefficient and the magnitude that made it.
type Raw = BTreeMap<Key, (f64, f64)>;

/// `id` in canonical form, or `None` past `max_terms` terms.
pub(crate) fn expand(pool: &Pool, id: ExprId, max_terms: usize) -> Option<Terms> {
    let mut memo: HashMap<ExprId, Raw> = HashMap::new();
    // Nodes kept whole are not entered: their parts are simplified on their own.
    let opaque = |e: ExprId| matches!(pool.node(e), Node::Div(..) | Node::Call(..));
    for e in pool.reachable_above([id], &opaque) {
        let raw = match pool.node(e) {
            Node::Const(bits) => {
                let c = f64::from_bits(bits);
                Raw::from([(Key::default(), (c, c.abs()))])
            }
            Node::Var(v) => Raw::from([(Key::atom(Atom::of(v)), (1.0, 1.0))]),
            Node::Sin(i) | Node::Cos(i) => {
                let trig = Trig { angle: Angle::single(i), sin: matches!(pool.node(e), Node::Sin(_)) };
                Raw::from([(Key { atoms: Vec::new(), trig: vec![(trig, 1)] }, (1.0, 1.0))])
            }
            Node::Add(a, b) => {
                let mut s = memo[&a].clone();
                for (k, &(c, m)) in &memo[&b] {
                    let t = s.entry(k.clone()).or_insert((0.0, 0.0));
                    t.0 += c;
                    t.1 += m;
                }
                s
            }
            Node::Mul(a, b) => multiply(&memo[&a], &memo[&b]),
            Node::Div(a, b) => match (pool.as_const(a), pool.node(b)) {
                // 1/p: the pool writes x/p as x · (1/p).
                (Some(c), Node::Var(v)) => {
                    Raw::from([(Key { atoms: vec![(Atom::of(v), -1)], trig: Vec::new() }, (c, c.abs()))])
                }
                _ => Raw::from([(Key::atom(Atom::Opaque(e)), (1.0, 1.0))]),
            },
            Node::Call(..) => Raw::from([(Key::atom(Atom::Opaque(e)), (1.0, 1.0))]),
        };
        if raw.len() > max_terms {
            return None;
        }
        memo.insert(e, raw);
    }
    let raw = memo.remove(&id).expect("the root is reachable");
    Some(cancelled(raw))
}

/// The terms that did not cancel (see the module documentation).
fn cancelled(raw: Raw) -> Terms {
    let largest = raw.values().fold(0.0_f64, |m, t| m.max(t.1));
    raw.into_iter().filter(|(_, (c, s))| c.abs() > CANCELLED * s.max(largest)).map(|(k, (c, _))| (k, c)).collect()
}

/// `a · b`, trigonometric products turned into sums.
fn multiply(a: &Raw, b: &Raw) -> Raw {
    let mut out = Raw::new();
    for (ka, &(ca, sa)) in a {
        for (kb, &(cb, sb)) in b {
            let atoms = ka.times_atoms(kb);
            for (trig, factor) in product(ka.trig.first().map(|t| &t.0), kb.trig.first().map(|t| &t.0)) {
                let key = Key { atoms: atoms.clone(), trig: trig.into_iter().map(|t| (t, 1)).collect() };
                let e = out.entry(key).or_insert((0.0, 0.0));
                e.0 += factor * ca * cb;
                e.1 += factor.abs() * sa * sb;
            }
        }
    }
    out
}

/// `t` for the canonical form of `sin`/`cos` of `angle`, with its sign;
/// `None` for `sin 0`.
pub(crate) fn term(angle: Angle, sin: bool) -> Option<(Option<Trig>, f64)> {
    let (angle, flipped) = angle.canonical();
    match (angle.is_zero(), sin) {
        (true, true) => None,
        (true, false) => Some((None, 1.0)),
        (false, _) => Some((Some(Trig { angle, sin }), if sin && flipped { -1.0 } else { 1.0 })),
    }
}

/// The product of two optional trigonometric factors as a sum of canonical
/// ones (none meaning the factor 1).
fn product(a: Option<&Trig>, b: Option<&Trig>) -> Vec<(Option<Trig>, f64)> {
    let (a, b) = match (a, b) {
        (None, None) => return vec![(None, 1.0)],
        (Some(t), None) | (None, Some(t)) => return vec![(Some(t.clone()), 1.0)],
        (Some(a), Some(b)) => (a, b),
    };
    let sum = a.angle.plus(&b.angle, 1);
    let difference = a.angle.plus(&b.angle, -1);
    // (sin?, angle, weight) of the two halves.
    let halves: [(bool, Angle, f64); 2] = match (a.sin, b.sin) {
        (false, false) => [(false, difference, 0.5), (false, sum, 0.5)],
        (true, true) => [(false, difference, 0.5), (false, sum, -0.5)],
        (true, false) => [(true, sum, 0.5), (true, difference, 0.5)],
        (false, true) => [(true, sum, 0.5), (true, difference, -0.5)],
    };
    halves.into_iter().filter_map(|(sin, angle, w)| term(angle, sin).map(|(t, s)| (t, s * w))).collect()
}
