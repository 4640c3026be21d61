//! The display simplifier: formulas a person can check (`show`, `doc`).
//!
//! The pool holds each quantity the way the recursions built it — shared,
//! CSE-friendly, with terms that cancel and like terms apart. This module
//! rewrites one root, for printing only, into a short closed form:
//! 1. `fourier.rs`: expand into a canonical sum of products `c · Π aᵉ · t`
//!    over atoms `a` (parameters, rates, accelerations, prismatic
//!    coordinates, and any node that is not a sum or product, kept whole)
//!    and at most one trigonometric factor `t = cos(k·q)` or `sin(k·q)` of an
//!    integer combination of joint angles. Products of sines and cosines
//!    become sums (`cos a cos b = ½ cos(a − b) + ½ cos(a + b)`), so like terms
//!    collect, `sin² + cos² = 1` and `cos θ2 cos θ4 − sin θ2 sin θ4 =
//!    cos(θ2 + θ4)` hold by construction, and what cancels is dropped.
//! 2. `trig.rs`: the same sum in other exact forms — powers of sines and
//!    cosines of single angles (`sin²θ6` rather than `cos 2θ6`), with the
//!    Pythagorean identity applied in whichever direction is shorter, and
//!    angle sums recombined where a pair of terms matches.
//! 3. `factor.rs`: each form factored (common factors, parameter groups such
//!    as `(l6 + l7)*sin(theta3)`, numeric content) and ordered like a
//!    textbook: constant terms first, then by trigonometric degree.
//! 4. `print.rs`: text or LaTeX, numbers as the short decimals or fractions
//!    the layout wrote (`0.0001`, `1/12`); the form with the fewest
//!    operations is shown.
//!
//! Nothing here builds pool nodes or touches emission: the emitted code keeps
//! its own form, and generating it does not run this module.

mod factor;
mod fourier;
mod lumped;
mod print;
mod trig;

#[cfg(test)]
mod tests;

use crate::expr::{ExprId, Names, Pool, TextStyle, Var};
pub use lumped::{Lumped, LumpedNames};
pub use print::operations;

/// An atom of a display term: a factor that is not trigonometric.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum Atom {
    /// Layout parameter `i`.
    Param(u32),
    /// External input `i`.
    Ext(u32),
    /// Coordinate `q_i` itself (a prismatic joint's travel).
    Q(u32),
    /// Rate `q̇_i`.
    Qd(u32),
    /// Acceleration `q̈_i`.
    Qdd(u32),
    /// A node kept whole (a quotient, `tanh`, `√`, …), its parts simplified
    /// on their own when printed.
    Opaque(ExprId),
}

impl Atom {
    fn of(var: Var) -> Atom {
        match var {
            Var::Param(i) => Atom::Param(i),
            Var::Ext(i) => Atom::Ext(i),
            Var::Q(i) => Atom::Q(i),
            Var::Qd(i) => Atom::Qd(i),
            Var::Qdd(i) => Atom::Qdd(i),
        }
    }
}

/// An integer combination `Σ k_i q_i` of joint angles, sorted by coordinate,
/// no zero coefficient; canonical when its first coefficient is positive.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) struct Angle(pub(crate) Vec<(u32, i32)>);

impl Angle {
    fn single(i: u32) -> Angle {
        Angle(vec![(i, 1)])
    }

    fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    /// `self + s · other`.
    fn plus(&self, other: &Angle, s: i32) -> Angle {
        let mut out: Vec<(u32, i32)> = self.0.clone();
        for &(i, k) in &other.0 {
            match out.iter_mut().find(|e| e.0 == i) {
                Some(e) => e.1 += s * k,
                None => out.push((i, s * k)),
            }
        }
        out.retain(|e| e.1 != 0);
        out.sort();
        Angle(out)
    }

    /// `(canonical, flipped)`: the angle with a positive first coefficient,
    /// and whether it is `-self`.
    fn canonical(self) -> (Angle, bool) {
        match self.0.first() {
            Some(&(_, k)) if k < 0 => (Angle(self.0.into_iter().map(|(i, k)| (i, -k)).collect()), true),
            _ => (self, false),
        }
    }
}

/// `sin(angle)` or `cos(angle)`.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) struct Trig {
    pub(crate) angle: Angle,
    pub(crate) sin: bool,
}

/// The non-numeric part of a term: `Π aᵉ · Π tᵏ`, both sorted, no zero exponent.
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) struct Key {
    pub(crate) atoms: Vec<(Atom, i32)>,
    pub(crate) trig: Vec<(Trig, u32)>,
}

impl Key {
    fn atom(a: Atom) -> Key {
        Key { atoms: vec![(a, 1)], trig: Vec::new() }
    }

    /// The product of the atom parts (trigonometric parts are the caller's).
    fn times_atoms(&self, other: &Key) -> Vec<(Atom, i32)> {
        let mut out = self.atoms.clone();
        for &(a, e) in &other.atoms {
            match out.iter_mut().find(|f| f.0 == a) {
                Some(f) => f.1 += e,
                None => out.push((a, e)),
            }
        }
        out.retain(|f| f.1 != 0);
        out.sort();
        out
    }

    /// `self · other` with the trigonometric parts multiplied as powers.
    pub(crate) fn times(&self, other: &Key) -> Key {
        let atoms = self.times_atoms(other);
        let mut trig = self.trig.clone();
        for (t, e) in &other.trig {
            match trig.iter_mut().find(|f| &f.0 == t) {
                Some(f) => f.1 += e,
                None => trig.push((t.clone(), *e)),
            }
        }
        trig.sort();
        Key { atoms, trig }
    }

    /// Total exponent of the trigonometric factors.
    pub(crate) fn trig_degree(&self) -> u32 {
        self.trig.iter().map(|t| t.1).sum()
    }
}

/// A sum of terms `c · key`, distinct keys, no zero coefficient.
pub(crate) type Terms = std::collections::BTreeMap<Key, f64>;

/// Largest number of terms an expansion may reach before the display falls
/// back to the pool's own form (a 7-DOF mass matrix entry stays far below).
const MAX_TERMS: usize = 20_000;

/// Names `(text, LaTeX)` for nodes kept whole (quotients, `√`, `tanh`):
/// where a long formula repeats one, a document defines it once.
pub type Named = std::collections::HashMap<ExprId, (String, String)>;

/// `id` simplified for reading (see the module documentation), in `style`
/// with `names`; `None` when its expansion passes the size limit, and the
/// caller prints the pool's own form.
pub fn formula(pool: &Pool, id: ExprId, names: &dyn Names, style: TextStyle) -> Option<String> {
    formula_named(pool, id, names, style, &Named::new())
}

/// [`formula`], with the nodes kept whole in `named` printed by their name.
pub fn formula_named(pool: &Pool, id: ExprId, names: &dyn Names, style: TextStyle, named: &Named) -> Option<String> {
    let tree = chosen(pool, id, names, named)?;
    Some(print::Printer::new(pool, names, style, named).print(&tree))
}

/// [`formula_named`] as text and as LaTeX, simplified once.
pub fn formula_text_and_latex(pool: &Pool, id: ExprId, names: &dyn Names, named: &Named) -> Option<(String, String)> {
    let tree = chosen(pool, id, names, named)?;
    let text = print::Printer::new(pool, names, TextStyle::Text, named).print(&tree);
    Some((text, print::Printer::new(pool, names, TextStyle::Latex, named).print(&tree)))
}

/// The nodes `roots` keep whole at their top (quotients other than `x/p`,
/// `√`, `tanh`, `sign`), in id order: what [`Named`] may name.
pub fn kept_whole(pool: &Pool, roots: &[ExprId]) -> Vec<ExprId> {
    let whole = |e: ExprId| match pool.node(e) {
        crate::expr::Node::Div(a, b) => {
            !(pool.as_const(a).is_some() && matches!(pool.node(b), crate::expr::Node::Var(_)))
        }
        crate::expr::Node::Call(..) => true,
        _ => false,
    };
    pool.reachable_above(roots.iter().copied(), &whole).into_iter().filter(|&e| whole(e)).collect()
}

/// A node kept whole as itself, `(text, LaTeX)` (`sqrt(…)` with its
/// argument simplified), other named nodes inside it by their names.
pub fn definition_text_and_latex(pool: &Pool, id: ExprId, names: &dyn Names, named: &Named) -> (String, String) {
    let text = print::Printer::new(pool, names, TextStyle::Text, named).opaque_uncached(id);
    (text, print::Printer::new(pool, names, TextStyle::Latex, named).opaque_uncached(id))
}

/// The factored form to print: the shortest of each strategy over the exact
/// forms, the grouped one unless it is clearly longer.
fn chosen(pool: &Pool, id: ExprId, names: &dyn Names, named: &Named) -> Option<factor::Sum> {
    let terms = fourier::expand(pool, id, MAX_TERMS)?;
    let text = print::Printer::new(pool, names, TextStyle::Text, named);
    let mut best: [Option<(usize, factor::Sum)>; 2] = [None, None];
    for form in trig::forms(&terms) {
        for (k, tree) in factor::trees(&form).into_iter().enumerate() {
            let ops = operations(&text.print(&tree));
            if best[k].as_ref().is_none_or(|b| ops < b.0) {
                best[k] = Some((ops, tree));
            }
        }
    }
    let [Some(grouped), Some(horner)] = best else { unreachable!("every form is factored both ways") };
    // The grouped form reads like a textbook; it is kept unless it is
    // clearly longer.
    Some(if grouped.0 <= horner.0 + (horner.0 / 10).max(2) { grouped.1 } else { horner.1 })
}
