//! Factoring a sum of terms into a short printed form.
//!
//! Two strategies, both exact rearrangements of the same terms:
//! - *by trigonometric part* (the paper's grouping): terms with the same
//!   product of sines and cosines share one coefficient, `(l6 + l7)*sin(theta3)`,
//!   each coefficient then factored as below;
//! - *greedy Horner*: pull out what every term shares (a monomial, a numeric
//!   content such as `9.81`), then the factor that most terms contain,
//!   `S = f·Q + R`, and recurse on `Q` and `R`.
//!
//! Sums are ordered like a textbook: terms without sines and cosines first,
//! then by trigonometric degree and angle, then by parameters.

use super::print::coefficient_cost;
use super::{Atom, Key, Terms, Trig};

/// A factor of a printed product.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Factor {
    /// `aᵉ` (`e` may be negative: a divisor).
    Atom(Atom, i32),
    /// `sinᵉ`/`cosᵉ` of an angle.
    Trig(Trig, u32),
    /// A parenthesized sum.
    Sum(Vec<Product>),
}

/// `c · Π factors`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Product {
    pub(crate) c: f64,
    pub(crate) factors: Vec<Factor>,
}

/// A printed sum (empty: zero).
pub(crate) type Sum = Vec<Product>;

/// Terms being factored: `(key, coefficient)`.
type List = Vec<(Key, f64)>;

/// The factored forms of `terms`: grouped by trigonometric part (the
/// paper's and textbooks' form), then by greedy Horner.
pub(crate) fn trees(terms: &Terms) -> [Sum; 2] {
    let list: Vec<(Key, f64)> = terms.iter().map(|(k, &c)| (k.clone(), c)).collect();
    [order(by_trig(&list)), order(horner(&list, true))]
}

fn key_factors(key: &Key) -> Vec<Factor> {
    let mut f: Vec<Factor> = key.atoms.iter().map(|&(a, e)| Factor::Atom(a, e)).collect();
    f.extend(key.trig.iter().map(|(t, e)| Factor::Trig(t.clone(), *e)));
    f
}

/// `factors` with equal atoms and equal trigonometric factors merged into
/// powers (`l14*l14 → l14^2`).
fn merged(factors: Vec<Factor>) -> Vec<Factor> {
    let mut out: Vec<Factor> = Vec::new();
    for f in factors {
        let same = out.iter_mut().find_map(|g| match (g, &f) {
            (Factor::Atom(a, e), Factor::Atom(b, d)) if a == b && e.signum() == d.signum() => Some(e),
            _ => None,
        });
        if let (Some(e), Factor::Atom(_, d)) = (same, &f) {
            *e += d;
            continue;
        }
        let same = out.iter_mut().find_map(|g| match (g, &f) {
            (Factor::Trig(a, e), Factor::Trig(b, _)) if a == b => Some(e),
            _ => None,
        });
        if let (Some(e), Factor::Trig(_, d)) = (same, &f) {
            *e += d;
            continue;
        }
        out.push(f);
    }
    out
}

/// `c · factors · inner`, merged into one product when `inner` has one term.
fn product_of(c: f64, mut factors: Vec<Factor>, inner: Sum) -> Sum {
    match inner.len() {
        0 => Vec::new(),
        1 => {
            let p = inner.into_iter().next().expect("one term");
            factors.extend(p.factors);
            vec![Product { c: c * p.c, factors: merged(factors) }]
        }
        _ => {
            factors.push(Factor::Sum(inner));
            vec![Product { c, factors }]
        }
    }
}

/// Grouped by trigonometric part, each coefficient factored by [`horner`].
fn by_trig(terms: &[(Key, f64)]) -> Sum {
    let mut groups: Vec<(Vec<(Trig, u32)>, List)> = Vec::new();
    for (k, c) in terms {
        let atoms = Key { atoms: k.atoms.clone(), trig: Vec::new() };
        match groups.iter_mut().find(|g| g.0 == k.trig) {
            Some(g) => g.1.push((atoms, *c)),
            None => groups.push((k.trig.clone(), vec![(atoms, *c)])),
        }
    }
    let mut out = Sum::new();
    for (trig, members) in groups {
        let inner = horner(&members, false);
        let trig: Vec<Factor> = trig.into_iter().map(|(t, e)| Factor::Trig(t, e)).collect();
        // The coefficient first, then the sines and cosines: `(l6 + l7)*sin(theta3)`.
        let mut p = product_of(1.0, Vec::new(), inner);
        if let Some(last) = p.first_mut() {
            last.factors.extend(trig);
        }
        out.extend(p);
    }
    out
}

/// A factor of a key that can be pulled out: an atom with the sign of its
/// exponent, or a trigonometric factor.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Pull {
    Atom(Atom, i32),
    Trig(Trig),
}

fn pulls(key: &Key, with_trig: bool) -> Vec<Pull> {
    let mut v: Vec<Pull> = key.atoms.iter().map(|&(a, e)| Pull::Atom(a, e.signum())).collect();
    if with_trig {
        v.extend(key.trig.iter().map(|(t, _)| Pull::Trig(t.clone())));
    }
    v
}

/// `key / f` for a factor `f` of `key`.
fn divide(key: &Key, f: &Pull) -> Key {
    let mut k = key.clone();
    match f {
        Pull::Atom(a, s) => {
            let at = k.atoms.iter().position(|x| x.0 == *a).expect("the atom is in the key");
            k.atoms[at].1 -= s;
            if k.atoms[at].1 == 0 {
                k.atoms.remove(at);
            }
        }
        Pull::Trig(t) => {
            let at = k.trig.iter().position(|x| &x.0 == t).expect("the factor is in the key");
            k.trig[at].1 -= 1;
            if k.trig[at].1 == 0 {
                k.trig.remove(at);
            }
        }
    }
    k
}

fn pull_factor(f: &Pull) -> Factor {
    match f {
        Pull::Atom(a, s) => Factor::Atom(*a, *s),
        Pull::Trig(t) => Factor::Trig(t.clone(), 1),
    }
}

/// The numeric content worth pulling out of `terms`: the magnitude (with the
/// sign most terms have) of which every coefficient is an integer multiple
/// and that leaves the cheapest coefficients, if cheaper than none.
fn content(terms: &[(Key, f64)]) -> Option<f64> {
    let cost = |c: f64| -> usize { terms.iter().map(|t| coefficient_cost(t.1 / c)).sum() };
    let negative = terms.iter().filter(|t| t.1 < 0.0).count() * 2 > terms.len();
    let sign = if negative { -1.0 } else { 1.0 };
    let mut best = (cost(1.0), 1.0);
    let mut seen: Vec<f64> = Vec::new();
    for t in terms.iter().take(32) {
        let c = sign * t.1.abs();
        if seen.iter().any(|s| (s - c).abs() <= 1e-12 * c.abs()) {
            continue;
        }
        seen.push(c);
        // Only a true common factor: every coefficient an integer multiple
        // (`9.81*(m3 + m4)`, not `2*(0.5*a + b)`).
        let integer = |x: f64| (x - x.round()).abs() <= 1e-12 * x.abs().max(1.0);
        if !terms.iter().all(|t| integer(t.1 / c)) {
            continue;
        }
        let total = cost(c) + coefficient_cost(c);
        if total < best.0 {
            best = (total, c);
        }
    }
    if best.1 == 1.0 && terms.iter().all(|t| t.1 < 0.0) {
        // `-l12*(0.5*m_motor + m_conn)` rather than `l12*(-0.5*m_motor - m_conn)`.
        best.1 = -1.0;
    }
    (best.1 != 1.0).then_some(best.1)
}

/// Greedy multivariate Horner (see the module documentation).
fn horner(terms: &[(Key, f64)], with_trig: bool) -> Sum {
    if terms.len() <= 1 {
        return terms.iter().map(|(k, c)| Product { c: *c, factors: key_factors(k) }).collect();
    }
    // What every term shares.
    let mut common = terms[0].0.clone();
    if !with_trig {
        common.trig.clear();
    }
    for (k, _) in &terms[1..] {
        common.atoms.retain_mut(|(a, e)| match k.atoms.iter().find(|x| x.0 == *a) {
            Some(&(_, f)) if f.signum() == e.signum() => {
                *e = e.signum() * e.abs().min(f.abs());
                true
            }
            _ => false,
        });
        common.trig.retain_mut(|(t, e)| match k.trig.iter().find(|x| &x.0 == t) {
            Some(&(_, f)) => {
                *e = (*e).min(f);
                true
            }
            None => false,
        });
    }
    if common != Key::default() {
        let rest: Vec<(Key, f64)> = terms
            .iter()
            .map(|(k, c)| {
                let mut q = k.clone();
                for &(a, e) in &common.atoms {
                    let at = q.atoms.iter().position(|x| x.0 == a).expect("common atom");
                    q.atoms[at].1 -= e;
                }
                q.atoms.retain(|x| x.1 != 0);
                for (t, e) in &common.trig {
                    let at = q.trig.iter().position(|x| &x.0 == t).expect("common factor");
                    q.trig[at].1 -= e;
                }
                q.trig.retain(|x| x.1 != 0);
                (q, *c)
            })
            .collect();
        return product_of(1.0, key_factors(&common), horner(&rest, with_trig));
    }
    if let Some(c) = content(terms) {
        let rest: Vec<(Key, f64)> = terms.iter().map(|(k, d)| (k.clone(), d / c)).collect();
        return product_of(c, Vec::new(), horner(&rest, with_trig));
    }
    // The factor most terms contain (the first in order on a tie).
    let mut counts: std::collections::BTreeMap<Pull, usize> = Default::default();
    for (k, _) in terms {
        for p in pulls(k, with_trig) {
            *counts.entry(p).or_insert(0) += 1;
        }
    }
    let best = counts.iter().filter(|e| *e.1 >= 2).max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)));
    let Some((f, _)) = best else {
        return terms.iter().map(|(k, c)| Product { c: *c, factors: key_factors(k) }).collect();
    };
    let (with, r): (List, List) = terms.iter().cloned().partition(|(k, _)| pulls(k, with_trig).contains(f));
    let q: List = with.iter().map(|(k, c)| (divide(k, f), *c)).collect();
    let mut out = horner(&r, with_trig);
    out.extend(product_of(1.0, vec![pull_factor(f)], horner(&q, with_trig)));
    out
}

/// Sort key of a product: trigonometric degree (nested sums counted by
/// their largest), its factors, then its atoms.
fn rank(p: &Product) -> (u32, Vec<Trig>, Vec<(Atom, i32)>) {
    let mut degree = 0;
    let mut trig = Vec::new();
    let mut atoms = Vec::new();
    for f in &p.factors {
        match f {
            Factor::Atom(a, e) => atoms.push((*a, -*e)),
            Factor::Trig(t, e) => {
                degree += e;
                trig.push(t.clone());
            }
            Factor::Sum(s) => degree += s.iter().map(|q| rank(q).0).max().unwrap_or(0),
        }
    }
    (degree, trig, atoms)
}

/// Textbook order, recursively (see the module documentation); a term that
/// is only `±(sum)` is spliced into its parent.
fn order(sum: Sum) -> Sum {
    let mut out = Sum::new();
    for mut p in sum {
        let mut factors = Vec::new();
        for f in std::mem::take(&mut p.factors) {
            match f {
                Factor::Sum(s) => {
                    let mut s = order(s);
                    // A sum that merged into one product is a product.
                    if s.len() == 1 {
                        let q = s.pop().expect("one term");
                        p.c *= q.c;
                        factors.extend(q.factors);
                    } else {
                        factors.push(Factor::Sum(s));
                    }
                }
                f => factors.push(f),
            }
        }
        p.factors = merged(factors);
        match p.factors.as_slice() {
            [Factor::Sum(inner)] if p.c.abs() == 1.0 => {
                out.extend(inner.iter().map(|q| Product { c: p.c * q.c, factors: q.factors.clone() }))
            }
            _ => out.push(p),
        }
    }
    let mut sum = common_groups(out);
    sum.sort_by_key(rank);
    sum
}

/// Equal as multisets.
fn same_factors(a: &[Factor], b: &[Factor]) -> bool {
    let mut used = vec![false; b.len()];
    a.len() == b.len()
        && a.iter().all(|f| match (0..b.len()).find(|&k| !used[k] && &b[k] == f) {
            Some(k) => {
                used[k] = true;
                true
            }
            None => false,
        })
}

/// Products that differ in one atom only merge into a parameter group:
/// `l10*X + l13*X → (l10 + l13)*X`, so `l14*(l10*(m_motor + 2*m_conn) +
/// l13*(m_motor + 2*m_conn))` prints `l14*(l10 + l13)*(m_motor + 2*m_conn)`
/// (`X` printed once: never more operations).
fn common_groups(mut sum: Sum) -> Sum {
    'again: loop {
        for i in 0..sum.len() {
            for (at, f) in sum[i].factors.iter().enumerate() {
                let Factor::Atom(..) = f else { continue };
                let mut rest = sum[i].factors.clone();
                let atom = rest.remove(at);
                if rest.is_empty() {
                    continue;
                }
                // Every other product that is `c · atom' · rest`.
                let mut members = vec![(i, Product { c: sum[i].c, factors: vec![atom] })];
                for (j, q) in sum.iter().enumerate().skip(i + 1) {
                    let found = q.factors.iter().enumerate().find_map(|(k, g)| {
                        let Factor::Atom(..) = g else { return None };
                        let mut others = q.factors.clone();
                        let a = others.remove(k);
                        same_factors(&others, &rest).then_some(a)
                    });
                    if let Some(a) = found {
                        members.push((j, Product { c: q.c, factors: vec![a] }));
                    }
                }
                if members.len() < 2 {
                    continue;
                }
                let drop: Vec<usize> = members.iter().map(|m| m.0).collect();
                let mut group: Sum = members.into_iter().map(|m| m.1).collect();
                group.sort_by_key(rank);
                let negative = group.iter().all(|p| p.c < 0.0);
                let c = if negative { -1.0 } else { 1.0 };
                for p in &mut group {
                    p.c *= c;
                }
                rest.push(Factor::Sum(group));
                let merged = Product { c, factors: rest };
                sum = sum.into_iter().enumerate().filter(|(k, _)| !drop.contains(k)).map(|(_, p)| p).collect();
                sum.push(merged);
                continue 'again;
            }
        }
        return sum;
    }
}
