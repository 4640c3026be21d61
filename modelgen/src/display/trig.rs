//! Other exact forms of a canonical sum, for the shortest print.
//!
//! The canonical form of [`super::fourier`] writes `cos²θ6` as
//! `½ + ½ cos 2θ6`, which is short for a planar arm (SCARA's `cos(θ2 + θ4)`)
//! but long for a wrist, where a textbook writes powers of sines and cosines.
//! From it this file derives:
//! - the *power form*: every `cos(Σ kᵢ qᵢ)`, `sin(Σ kᵢ qᵢ)` multiplied out by
//!   the angle-addition formulas into powers of `cos qᵢ` and `sin qᵢ`, then
//!   reduced with `sin² = 1 − cos²` — or, per angle where that gives fewer
//!   terms, `cos² = 1 − sin²` (the reduction is a normal form, so like terms
//!   have met and cancelled);
//! - the *paired form*: the power form with angle sums recombined where two
//!   terms match exactly, `P cos a cos b ∓ P sin a sin b = P cos(a ± b)` and
//!   `P sin a cos b ± P cos a sin b = P sin(a ± b)`, repeatedly (so
//!   `cos(θ2 + θ3 + θ4)` can form), then reduced per angle again.
//!
//! All three are equal as functions; the caller prints each and keeps the
//! shortest.

use super::fourier::term;
use super::{Angle, Key, Terms, Trig};
use std::collections::BTreeSet;

/// A coefficient below this times the largest one is a rounding residue.
const RESIDUE: f64 = 1e-12;
/// Recombinations tried before the paired form stops (a bound, never reached
/// on the shipped layouts).
const MAX_PAIRS: usize = 10_000;

/// The canonical form, the power form and the paired form of `terms`.
pub(crate) fn forms(terms: &Terms) -> Vec<Terms> {
    if terms.keys().all(|k| k.trig.is_empty()) {
        return vec![terms.clone()];
    }
    let power = best_reduction(&powers(terms));
    let paired = best_reduction(&paired(&power));
    vec![terms.clone(), power, paired]
}

/// Adds `c · key` to `out`.
fn add(out: &mut Terms, key: Key, c: f64) {
    *out.entry(key).or_insert(0.0) += c;
}

/// Drops exact zeros and rounding residues.
fn clean(mut terms: Terms) -> Terms {
    let largest = terms.values().fold(0.0_f64, |m, c| m.max(c.abs()));
    terms.retain(|_, c| c.abs() > RESIDUE * largest);
    terms
}

/// A sum of products of single-angle factors: `(trig monomial, coefficient)`.
type TrigSum = Vec<(Vec<(Trig, u32)>, f64)>;

fn times(a: &TrigSum, b: &TrigSum) -> TrigSum {
    let mut out: Terms = Terms::new();
    for (ma, ca) in a {
        for (mb, cb) in b {
            let k = Key { atoms: Vec::new(), trig: ma.clone() }.times(&Key { atoms: Vec::new(), trig: mb.clone() });
            add(&mut out, k, ca * cb);
        }
    }
    out.into_iter().filter(|(_, c)| *c != 0.0).map(|(k, c)| (k.trig, c)).collect()
}

fn minus(a: &TrigSum, b: &TrigSum) -> TrigSum {
    a.iter().cloned().chain(b.iter().map(|(m, c)| (m.clone(), -c))).collect()
}

/// `(cos(Σ kᵢ qᵢ), sin(Σ kᵢ qᵢ))` in powers of single-angle factors.
fn expand_angle(angle: &Angle) -> (TrigSum, TrigSum) {
    let mut cos: TrigSum = vec![(Vec::new(), 1.0)];
    let mut sin: TrigSum = Vec::new();
    for &(i, k) in &angle.0 {
        let c1: TrigSum = vec![(vec![(Trig { angle: Angle::single(i), sin: false }, 1)], 1.0)];
        let s1: TrigSum = vec![(vec![(Trig { angle: Angle::single(i), sin: true }, 1)], 1.0)];
        // cos(n q), sin(n q) by cos(n q) = cos((n−1) q) cos q − sin((n−1) q) sin q, …
        let (mut ck, mut sk) = (c1.clone(), s1.clone());
        for _ in 1..k.unsigned_abs() {
            let next_c = minus(&times(&ck, &c1), &times(&sk, &s1));
            let next_s = [times(&sk, &c1), times(&ck, &s1)].concat();
            (ck, sk) = (next_c, next_s);
        }
        if k < 0 {
            sk = sk.into_iter().map(|(m, c)| (m, -c)).collect();
        }
        let next_cos = minus(&times(&cos, &ck), &times(&sin, &sk));
        let next_sin = [times(&sin, &ck), times(&cos, &sk)].concat();
        (cos, sin) = (next_cos, next_sin);
    }
    (cos, sin)
}

/// Every factor of `terms` multiplied out into single-angle powers.
fn powers(terms: &Terms) -> Terms {
    let mut out = Terms::new();
    for (key, &c) in terms {
        let mut sum: TrigSum = vec![(Vec::new(), 1.0)];
        for (t, e) in &key.trig {
            let (cos, sin) = expand_angle(&t.angle);
            let f = if t.sin { sin } else { cos };
            for _ in 0..*e {
                sum = times(&sum, &f);
            }
        }
        for (m, d) in sum {
            add(&mut out, Key { atoms: key.atoms.clone(), trig: m }, c * d);
        }
    }
    clean(out)
}

/// `terms` reduced: for an angle in `keep_sin`, `cos² → 1 − sin²`; for every
/// other, `sin² → 1 − cos²`.
fn reduce(terms: &Terms, keep_sin: &BTreeSet<Angle>) -> Terms {
    let mut out = Terms::new();
    let mut work: Vec<(Key, f64)> = terms.iter().map(|(k, &c)| (k.clone(), c)).collect();
    while let Some((key, c)) = work.pop() {
        let reducible = key.trig.iter().position(|(t, e)| *e >= 2 && t.sin != keep_sin.contains(&t.angle));
        let Some(at) = reducible else {
            add(&mut out, key, c);
            continue;
        };
        // x² = 1 − y²: the term once without the square, once with y² instead.
        let (t, e) = key.trig[at].clone();
        let mut without = key.clone();
        if e == 2 {
            without.trig.remove(at);
        } else {
            without.trig[at].1 = e - 2;
        }
        let other = Trig { angle: t.angle.clone(), sin: !t.sin };
        let with_other = without.times(&Key { atoms: Vec::new(), trig: vec![(other, 2)] });
        work.push((without, c));
        work.push((with_other, -c));
    }
    clean(out)
}

/// Size of a form: terms, then trigonometric factors.
fn size(terms: &Terms) -> (usize, u32) {
    (terms.len(), terms.keys().map(|k| k.trig_degree()).sum())
}

/// The reduction with the fewest terms, choosing the direction angle by
/// angle (greedily, in angle order).
fn best_reduction(terms: &Terms) -> Terms {
    let angles: BTreeSet<Angle> = terms.keys().flat_map(|k| k.trig.iter().map(|t| t.0.angle.clone())).collect();
    let mut keep_sin = BTreeSet::new();
    let mut best = reduce(terms, &keep_sin);
    for a in angles {
        keep_sin.insert(a.clone());
        let candidate = reduce(terms, &keep_sin);
        if size(&candidate) < size(&best) {
            best = candidate;
        } else {
            keep_sin.remove(&a);
        }
    }
    best
}

/// Two coefficients equal within rounding.
fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

/// `key` with one power of each of `x` and `y` removed.
fn without(key: &Key, x: &Trig, y: &Trig) -> Key {
    let mut k = key.clone();
    for t in [x, y] {
        let at = k.trig.iter().position(|f| &f.0 == t).expect("the factor is in the key");
        if k.trig[at].1 == 1 {
            k.trig.remove(at);
        } else {
            k.trig[at].1 -= 1;
        }
    }
    k
}

/// One recombination of a matching pair of terms, if there is one.
fn pair_once(terms: &Terms) -> Option<Terms> {
    for (key, &c) in terms {
        for (i, (x, _)) in key.trig.iter().enumerate() {
            for (y, _) in &key.trig[i + 1..] {
                if x.angle == y.angle {
                    continue;
                }
                // Partner: the same term with sin and cos of x and y swapped.
                let rest = without(key, x, y);
                let swap = |t: &Trig| Trig { angle: t.angle.clone(), sin: !t.sin };
                let partner = rest.times(&Key { atoms: Vec::new(), trig: vec![(swap(x), 1), (swap(y), 1)] });
                let Some(&d) = terms.get(&partner) else { continue };
                // (sin?, sign of y in the combined angle, coefficient)
                let combined = match (x.sin, y.sin) {
                    (false, false) if same(d, -c) => (false, 1, c),
                    (false, false) if same(d, c) => (false, -1, c),
                    (true, true) if same(c, -d) => (false, 1, d),
                    (true, true) if same(c, d) => (false, -1, d),
                    // sin x cos y (c) and cos x sin y (d).
                    (true, false) if same(d, c) => (true, 1, c),
                    (true, false) if same(d, -c) => (true, -1, c),
                    // cos x sin y (c) and sin x cos y (d).
                    (false, true) if same(d, c) => (true, 1, d),
                    (false, true) if same(d, -c) => (true, -1, d),
                    _ => continue,
                };
                let (sin, s, coefficient) = combined;
                let mut out = terms.clone();
                out.remove(key);
                out.remove(&partner);
                if let Some((t, sign)) = term(x.angle.plus(&y.angle, s), sin) {
                    let k = match t {
                        Some(t) => rest.times(&Key { atoms: Vec::new(), trig: vec![(t, 1)] }),
                        None => rest,
                    };
                    add(&mut out, k, sign * coefficient);
                }
                return Some(clean(out));
            }
        }
    }
    None
}

/// `terms` with every matching pair recombined into an angle sum.
fn paired(terms: &Terms) -> Terms {
    let mut t = terms.clone();
    for _ in 0..MAX_PAIRS {
        match pair_once(&t) {
            Some(next) => t = next,
            None => break,
        }
    }
    t
}
