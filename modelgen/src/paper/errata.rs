//! The errata of the paper's printed appendix: each transcribed row
//! (`appendix.yaml`) against the derivation from the paper's layout.
//!
//! Both sides are expanded into monomials (products of atoms — parameters,
//! `sin`/`cos` of coordinates, rates, accelerations — with a coefficient) and
//! compared; the difference is explained term by term: a printed monomial that
//! differs from a derived one in a single atom is a *wrong index* (θ2 for θ1),
//! a *wrong length* (l4 for l2), *sin for cos*, a *dropped* or *extra square*;
//! the same monomial with the opposite coefficient is a *sign*; what is left
//! is a *missing* or *extra* term.
//!
//! Where the paper prints a line in two forms (eqs. 15, 16 and 64: first in
//! θ̇/θ̈, then in ω/α), each form is its own row (`form: 1`, `form: 2`),
//! compared with the derivation and with the other form: two forms that
//! agree term by term carry their typo from the derivation, not the
//! typesetting. A form printed cut off (`truncated: true`, eq. 64's first
//! `v_xS` stops at `l10 θ̇5 cos`) is itself an erratum: its complete terms are
//! compared, and the derived terms it lacks are named as not printed.

use super::formula;
use crate::expr::{ExprId, Node, Pool, Printer, TextStyle, Var};
use crate::layout::{Layout, LayoutNames};
use crate::model::Model;
use serde::Deserialize;
use std::collections::BTreeMap;

/// The transcription, shipped with the crate.
pub const APPENDIX: &str = include_str!("appendix.yaml");

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct Row {
    eq: u32,
    point: String,
    quantity: String,
    axis: String,
    printed: String,
    #[serde(default)]
    note: String,
    /// Which printed form of the line (1 = first), when the paper prints two.
    #[serde(default)]
    form: Option<u8>,
    /// The printed form stops mid-term (see `formula::split_truncated`).
    #[serde(default)]
    truncated: bool,
}

/// One compared row.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// Equation number in the paper.
    pub eq: u32,
    /// Point name.
    pub point: String,
    /// `position`, `velocity` or `acceleration`.
    pub quantity: String,
    /// `x`, `y` or `z`.
    pub axis: String,
    /// The printed formula, as transcribed.
    pub printed: String,
    /// The derived formula, in the same notation.
    pub derived: String,
    /// Empty when the row is right; else each difference, explained.
    pub causes: Vec<String>,
    /// A transcription note (labels, notation).
    pub note: String,
    /// Which of the line's printed forms this is (1 = first), when the paper
    /// prints more than one.
    pub form: Option<u8>,
    /// For a line printed cut off, the dangling fragment (`+ l10 thd5 cos`);
    /// `printed` is then the whole line as printed and the comparison uses
    /// the complete terms before the fragment.
    pub truncated: Option<String>,
}

/// Two printed forms of one line compared with each other.
#[derive(Debug, Clone, PartialEq)]
pub struct FormPair {
    /// Equation number in the paper.
    pub eq: u32,
    /// Point name.
    pub point: String,
    /// `position`, `velocity` or `acceleration`.
    pub quantity: String,
    /// `x`, `y` or `z`.
    pub axis: String,
    /// Empty when the forms agree term by term; else how the first differs
    /// from the second (an "extra term" is in the first only).
    pub differences: Vec<String>,
}

/// Every compared row, and every line printed in two forms.
#[derive(Debug, Clone, PartialEq)]
pub struct Errata {
    /// One per transcribed row, in the transcription's order.
    pub entries: Vec<Entry>,
    /// One per line the paper prints in two forms.
    pub forms: Vec<FormPair>,
}

type Monomial = Vec<ExprId>;

/// Expands `id` into monomials `atoms → coefficient` (atoms sorted by id).
fn monomials(pool: &Pool, id: ExprId) -> BTreeMap<Monomial, f64> {
    let mut out = BTreeMap::new();
    match pool.node(id) {
        Node::Const(bits) => {
            out.insert(Vec::new(), f64::from_bits(bits));
        }
        Node::Add(a, b) => {
            out = monomials(pool, a);
            for (m, c) in monomials(pool, b) {
                *out.entry(m).or_insert(0.0) += c;
            }
        }
        Node::Mul(a, b) => {
            let (x, y) = (monomials(pool, a), monomials(pool, b));
            for (ma, ca) in &x {
                for (mb, cb) in &y {
                    let mut m: Monomial = ma.iter().chain(mb).copied().collect();
                    m.sort();
                    *out.entry(m).or_insert(0.0) += ca * cb;
                }
            }
        }
        _ => {
            out.insert(vec![id], 1.0);
        }
    }
    out.retain(|_, c| c.abs() > 1e-12);
    out
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

/// Names an atom difference between two monomials that differ in one place.
fn one_atom_cause(pool: &Pool, names: &Namer<'_>, printed: ExprId, derived: ExprId) -> String {
    let (p, d) = (pool.node(printed), pool.node(derived));
    let shown = |id| names(pool, id);
    match (p, d) {
        (Node::Sin(i), Node::Cos(j)) | (Node::Cos(i), Node::Sin(j)) if i == j => {
            format!("{} printed for {}", shown(printed), shown(derived))
        }
        (Node::Sin(_), Node::Sin(_))
        | (Node::Cos(_), Node::Cos(_))
        | (Node::Var(Var::Qd(_)), Node::Var(Var::Qd(_)))
        | (Node::Var(Var::Qdd(_)), Node::Var(Var::Qdd(_))) => {
            format!("wrong index: {} printed for {}", shown(printed), shown(derived))
        }
        (Node::Var(Var::Param(_)), Node::Var(Var::Param(_))) => {
            format!("wrong length: {} printed for {}", shown(printed), shown(derived))
        }
        (Node::Var(Var::Ext(_)), _) => format!("unknown symbol {} printed for {}", shown(printed), shown(derived)),
        _ => format!("{} printed for {}", shown(printed), shown(derived)),
    }
}

/// Explains `derived − printed` monomial by monomial.
/// Prints an expression in the errata's notation.
type Namer<'a> = dyn Fn(&Pool, ExprId) -> String + 'a;

/// `missing` labels a derived term the printed side lacks ("missing term",
/// or "not printed after the cut" for a truncated line).
fn explain(pool: &mut Pool, names: &Namer<'_>, printed: ExprId, derived: ExprId, missing_label: &str) -> Vec<String> {
    let (p, d) = (monomials(pool, printed), monomials(pool, derived));
    let mut extra: Vec<(Monomial, f64)> = p
        .iter()
        .filter(|(m, c)| !d.get(*m).is_some_and(|x| close(*x, **c)))
        .map(|(m, c)| (m.clone(), *c - d.get(m).copied().unwrap_or(0.0)))
        .collect();
    let mut missing: Vec<(Monomial, f64)> = d
        .iter()
        .filter(|(m, c)| !p.get(*m).is_some_and(|x| close(*x, **c)))
        .map(|(m, c)| (m.clone(), *c - p.get(m).copied().unwrap_or(0.0)))
        .collect();
    // A monomial in both with different coefficients shows up on both sides: a sign or a factor.
    let mut causes = Vec::new();
    let term = |pool: &mut Pool, m: &Monomial, c: f64| {
        let mut e = pool.constant(c);
        for &a in m {
            e = pool.mul(e, a);
        }
        e
    };
    let show = |pool: &mut Pool, m: &Monomial, c: f64| {
        let e = term(pool, m, c);
        names(pool, e)
    };
    // Passes from the most to the least specific explanation, so that a
    // monomial is paired with its likeliest counterpart.
    for pass in 0..4 {
        let mut k = 0;
        while k < extra.len() {
            let (pm, pc) = extra[k].clone();
            let pairs = |m: &Monomial, c: f64| match pass {
                0 => close(c, pc) && differ_by_one(&pm, m).is_some(),
                1 => close(c, pc) && square_difference(&pm, m).is_some(),
                2 => *m == pm && close(c, -pc),
                _ => close(c, -pc) && differ_by_one(&pm, m).is_some(),
            };
            let Some(j) = missing.iter().position(|(m, c)| pairs(m, *c)) else {
                k += 1;
                continue;
            };
            let (dm, dc) = missing.remove(j);
            extra.remove(k);
            let change = format!("(in {} → {})", show(pool, &pm, pc), show(pool, &dm, dc));
            causes.push(match pass {
                0 => {
                    let (a, b) = differ_by_one(&pm, &dm).expect("paired on it");
                    format!("{} {change}", one_atom_cause(pool, names, a, b))
                }
                1 => {
                    let (atom, dropped) = square_difference(&pm, &dm).expect("paired on it");
                    let n = names(pool, atom);
                    if dropped {
                        format!("dropped square: {n} printed for {n}^2 {change}")
                    } else {
                        format!("extra factor {n} {change}")
                    }
                }
                2 => format!("sign {change}"),
                _ => {
                    let (a, b) = differ_by_one(&pm, &dm).expect("paired on it");
                    format!("{}, and the sign {change}", one_atom_cause(pool, names, a, b))
                }
            });
        }
    }
    for (m, c) in &extra {
        causes.push(format!("extra term {}", show(pool, m, *c)));
    }
    for (m, c) in &missing {
        causes.push(format!("{missing_label} {}", show(pool, m, *c)));
    }
    causes
}

/// If `a` and `b` have one atom each that differs (same length), those atoms.
fn differ_by_one(a: &Monomial, b: &Monomial) -> Option<(ExprId, ExprId)> {
    if a.len() != b.len() {
        return None;
    }
    let only_a: Vec<ExprId> = multiset_minus(a, b);
    let only_b: Vec<ExprId> = multiset_minus(b, a);
    match (only_a.as_slice(), only_b.as_slice()) {
        ([x], [y]) => Some((*x, *y)),
        // The same wrong atom squared: `ω4²` printed for `ω2²`.
        ([x1, x2], [y1, y2]) if x1 == x2 && y1 == y2 => Some((*x1, *y1)),
        _ => None,
    }
}

/// If `b` is `a` with one repeated atom more (`true`: a dropped square) or less.
fn square_difference(a: &Monomial, b: &Monomial) -> Option<(ExprId, bool)> {
    let (longer, shorter, dropped) = if b.len() == a.len() + 1 {
        (b, a, true)
    } else if a.len() == b.len() + 1 {
        (a, b, false)
    } else {
        return None;
    };
    match multiset_minus(longer, shorter).as_slice() {
        [x] if shorter.contains(x) => Some((*x, dropped)),
        _ => None,
    }
}

fn multiset_minus(a: &Monomial, b: &Monomial) -> Vec<ExprId> {
    let mut rest = b.clone();
    let mut out = Vec::new();
    for x in a {
        match rest.iter().position(|y| y == x) {
            Some(i) => {
                rest.remove(i);
            }
            None => out.push(*x),
        }
    }
    out
}

/// The layout's names, and `l_theta` for an unknown printed symbol.
struct PaperNames<'a>(&'a Layout);

impl crate::expr::Names for PaperNames<'_> {
    fn parameter(&self, i: u32) -> String {
        LayoutNames(self.0).parameter(i)
    }
    fn coordinate(&self, i: u32) -> String {
        LayoutNames(self.0).coordinate(i)
    }
    fn external(&self, _: u32) -> String {
        "l_theta".into()
    }
}

/// A printed line: `(eq, point, quantity, axis)`.
type LineKey = (u32, String, String, String);
/// One printed form of a line: `(form, printed, truncated)`.
type PrintedForm = (u8, ExprId, bool);

/// Compares every transcribed row with `layout` (the paper's robot), and
/// the two printed forms of a line with each other.
pub fn errata(layout: &Layout) -> Result<Errata, String> {
    let rows: Vec<Row> = serde_yaml::from_str(APPENDIX).map_err(|e| format!("appendix.yaml: {e}"))?;
    let mut model = Model::new(layout);
    let params: Vec<String> = layout.parameters.iter().map(|p| p.name.clone()).collect();
    let lookup = |n: &str| params.iter().position(|p| p == n);
    let mut unknowns: Vec<String> = Vec::new();
    let paper_names = PaperNames(layout);
    let names = |pool: &Pool, id: ExprId| Printer::new(pool, &paper_names, TextStyle::Text).print(id);
    let mut entries = Vec::new();
    // (eq, point, quantity, axis) → (form, printed id) of each printed form.
    let mut forms: BTreeMap<LineKey, Vec<PrintedForm>> = BTreeMap::new();
    for row in rows {
        let point = layout.point(&row.point).ok_or_else(|| format!("eq. {}: no point {}", row.eq, row.point))?;
        let axis = ["x", "y", "z"]
            .iter()
            .position(|a| *a == row.axis)
            .ok_or_else(|| format!("eq. {}: axis {}", row.eq, row.axis))?;
        let k = model.points[point];
        let derived = match row.quantity.as_str() {
            "position" => k.position[axis],
            "velocity" => k.velocity[axis],
            "acceleration" => k.acceleration[axis],
            q => return Err(format!("eq. {}: quantity {q}", row.eq)),
        };
        let (complete, fragment) = if row.truncated {
            let (complete, fragment) = formula::split_truncated(&row.printed)
                .ok_or_else(|| format!("eq. {}: a truncated row needs a complete term before the cut", row.eq))?;
            (complete, Some(fragment.to_string()))
        } else {
            (row.printed.as_str(), None)
        };
        let printed = formula::parse(&mut model.pool, complete, &lookup, &mut |pool, name| {
            let i = unknowns.iter().position(|u| u == name).unwrap_or_else(|| {
                unknowns.push(name.to_string());
                unknowns.len() - 1
            });
            pool.var(Var::Ext(i as u32))
        })
        .map_err(|e| format!("eq. {}: {e}", row.eq))?;
        let derived_text = names(&model.pool, derived);
        let causes = match &fragment {
            Some(cut) => {
                let mut causes = vec![format!("truncated: the printed line stops at `{cut}`")];
                causes.extend(explain(&mut model.pool, &names, printed, derived, "not printed after the cut:"));
                causes
            }
            None if printed == derived => Vec::new(),
            None => explain(&mut model.pool, &names, printed, derived, "missing term"),
        };
        if let Some(form) = row.form {
            let key = (row.eq, row.point.clone(), row.quantity.clone(), row.axis.clone());
            forms.entry(key).or_default().push((form, printed, fragment.is_some()));
        }
        entries.push(Entry {
            eq: row.eq,
            point: row.point,
            quantity: row.quantity,
            axis: row.axis,
            printed: row.printed,
            derived: derived_text,
            causes,
            note: row.note,
            form: row.form,
            truncated: fragment,
        });
    }
    let mut pairs = Vec::new();
    for ((eq, point, quantity, axis), mut printed) in forms {
        printed.sort_by_key(|(form, _, _)| *form);
        let [(1, first, cut), (2, second, _)] = printed[..] else {
            return Err(format!("eq. {eq} {quantity} {axis} of {point}: `form:` needs exactly forms 1 and 2"));
        };
        let only_second = if cut { "cut off from the first form:" } else { "only in the second form:" };
        let differences =
            if first == second { Vec::new() } else { explain(&mut model.pool, &names, first, second, only_second) };
        pairs.push(FormPair { eq, point, quantity, axis, differences });
    }
    Ok(Errata { entries, forms: pairs })
}
