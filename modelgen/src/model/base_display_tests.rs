//! The readable base-parameter formulas against the combinations they show:
//! for every shipped layout and base parameter, the canonical form evaluates
//! to the combination's value, and the printed text — read back by a small
//! parser here, independent of the printer — to the canonical form's; no
//! standard parameter is printed twice and no coefficient is zero.

use super::{base_parameter_formula, BaseFormula};
use crate::expr::{Env, Tape, TextStyle, Var};
use crate::layout::Layout;
use crate::model::Model;
use std::collections::HashMap;

fn shipped() -> Vec<Layout> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../generated/layouts");
    let mut files: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    files.iter().filter(|p| p.extension().is_some_and(|e| e == "yaml")).map(|p| Layout::from_file(p).unwrap()).collect()
}

/// A fixed pseudo-random value in `[-1, 1)`.
fn noise(k: &mut u64) -> f64 {
    *k = k.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    ((*k >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

/// Reads the text style back: `+ - * / ^`, parentheses, numbers, names.
struct Reader<'a> {
    chars: Vec<char>,
    at: usize,
    values: &'a HashMap<String, f64>,
}

impl Reader<'_> {
    fn read(text: &str, values: &HashMap<String, f64>) -> f64 {
        let mut r = Reader { chars: text.chars().filter(|c| !c.is_whitespace()).collect(), at: 0, values };
        let v = r.sum();
        assert_eq!(r.at, r.chars.len(), "trailing text in {text}");
        v
    }

    fn peek(&self) -> Option<char> {
        self.chars.get(self.at).copied()
    }

    fn sum(&mut self) -> f64 {
        let mut v = if self.peek() == Some('-') {
            self.at += 1;
            -self.product()
        } else {
            self.product()
        };
        while let Some(op @ ('+' | '-')) = self.peek() {
            self.at += 1;
            let t = self.product();
            v += if op == '+' { t } else { -t };
        }
        v
    }

    fn product(&mut self) -> f64 {
        let mut v = self.power();
        while let Some(op @ ('*' | '/')) = self.peek() {
            self.at += 1;
            let f = self.power();
            v = if op == '*' { v * f } else { v / f };
        }
        v
    }

    fn power(&mut self) -> f64 {
        let base = self.atom();
        if self.peek() != Some('^') {
            return base;
        }
        self.at += 1;
        let e = self.atom();
        base.powi(e as i32)
    }

    fn atom(&mut self) -> f64 {
        let c = self.peek().expect("an atom");
        if c == '(' {
            self.at += 1;
            let v = self.sum();
            assert_eq!(self.peek(), Some(')'));
            self.at += 1;
            return v;
        }
        let start = self.at;
        while self.peek().is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '.') {
            self.at += 1;
        }
        let word: String = self.chars[start..self.at].iter().collect();
        assert!(!word.is_empty(), "unexpected `{c}`");
        if c.is_ascii_digit() {
            word.parse().unwrap()
        } else {
            *self.values.get(&word).unwrap_or_else(|| panic!("unknown name {word}"))
        }
    }
}

#[test]
fn every_shipped_base_parameter_prints_as_its_combination() {
    for layout in shipped().into_iter().filter(|l| !l.inertias.is_empty()) {
        let model = Model::new(&layout);
        let reg = model.regressor.as_ref().expect("a regressor");
        let n = reg.len();
        let mut tape = Tape::new(&model.pool, &reg.base.combinations);
        let mut seed = 11;
        let start = std::time::Instant::now();
        let formulas: Vec<BaseFormula> = (0..reg.base.len())
            .map(|j| BaseFormula::new(&model, j).unwrap_or_else(|| panic!("{}: {} not polynomial", layout.name, j)))
            .collect();
        let texts: Vec<String> =
            (0..reg.base.len()).map(|j| base_parameter_formula(&model, j, TextStyle::Text)).collect();
        println!("{}: {} base formulas built and printed in {:?}", layout.name, texts.len(), start.elapsed());
        for (j, (f, text)) in formulas.iter().zip(&texts).enumerate() {
            let name = &reg.base.names[j];
            // Canonical: the named parameter has coefficient 1, standard
            // parameters appear once each, no coefficient or term is zero.
            assert_eq!(reg.base.columns[j], f.named);
            let named = f.terms.iter().find(|t| t.0 == f.named).unwrap_or_else(|| panic!("{name}: {text}"));
            let one: Vec<_> = named.1.terms().map(|(m, c)| (m.degree(), c)).collect();
            assert_eq!(one, [(0, 1.0)], "{}: {name} = {text}", layout.name);
            assert!(f.terms.windows(2).all(|w| w[0].0 < w[1].0), "{name}: standard order");
            for (_, p) in &f.terms {
                assert!(!p.is_empty() && p.terms().all(|(_, c)| c != 0.0), "{name}: zero coefficient");
                let monomials: Vec<_> = p.terms().map(|t| t.0).collect();
                assert!(monomials.windows(2).all(|w| w[0] < w[1]), "{name}: repeated monomial");
            }
            // Printed: each standard parameter once, starting with the named one.
            assert!(text.starts_with(&reg.names[f.named]), "{name} = {text}");
            let words: Vec<&str> = text.split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '.')).collect();
            for (k, _) in &f.terms {
                let count = words.iter().filter(|w| **w == reg.names[*k]).count();
                assert_eq!(count, 1, "{}: {name} = {text} prints {} {count} times", layout.name, reg.names[*k]);
            }
        }
        for _ in 0..20 {
            let mut params = layout.parameter_values(layout.default_size);
            params.iter_mut().for_each(|v| *v *= 1.0 + 0.3 * noise(&mut seed));
            let standard: Vec<f64> = (0..n).map(|_| noise(&mut seed)).collect();
            let mut ext = vec![0.0; reg.atom_base as usize + n];
            ext[reg.atom_base as usize..].copy_from_slice(&standard);
            let want = tape.eval(&Env { params: &params, q: &[], qd: &[], qdd: &[], ext: &ext });
            let mut values: HashMap<String, f64> = reg.names.iter().cloned().zip(standard.iter().copied()).collect();
            values.extend(layout.parameters.iter().map(|p| p.name.clone()).zip(params.iter().copied()));
            let value = |v: Var| match v {
                Var::Param(i) => params[i as usize],
                other => unreachable!("{other:?}"),
            };
            for (j, f) in formulas.iter().enumerate() {
                let got = f.eval(&params, &standard);
                let scale = f
                    .terms
                    .iter()
                    .flat_map(|(k, p)| p.terms().map(|(m, c)| (c * m.eval(&value) * standard[*k]).abs()))
                    .sum::<f64>()
                    .max(1e-300);
                let name = &reg.base.names[j];
                assert!((got - want[j]).abs() <= 1e-12 * scale, "{}: {name}: {got} vs {}", layout.name, want[j]);
                let read = Reader::read(&texts[j], &values);
                assert!((read - got).abs() <= 1e-12 * scale, "{}: {name} = {}: {read} vs {got}", layout.name, texts[j]);
            }
        }
    }
}

#[test]
fn the_serial_upper_limb_reads_like_symoro() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../generated/layouts/upper_limb_serial.yaml");
    let model = Model::new(&Layout::from_file(dir).unwrap());
    let reg = model.regressor.as_ref().unwrap();
    let shown = |name: &str, style| {
        let j = reg.base.names.iter().position(|n| n == name).unwrap();
        base_parameter_formula(&model, j, style)
    };
    assert_eq!(shown("E.IxxR", TextStyle::Text), "E.Ixx - E.Izz + (l6 + l7)^2*(G.m + M.m + P.m + R.m)");
    assert_eq!(
        shown("E.IxxR", TextStyle::Latex),
        "\\mathrm{E.Ixx} - \\mathrm{E.Izz} + \\left(l_{6} + l_{7}\\right)^{2} \\left(\\mathrm{G.m} + \\mathrm{M.m} + \\mathrm{P.m} + \\mathrm{R.m}\\right)"
    );
}

#[test]
fn numbers_print_short() {
    use super::{number, Number};
    let shown = |c: f64| match number(c) {
        Number::Short(s) | Number::Full(s) => s,
        Number::Fraction(p, q) => format!("{p}/{q}"),
    };
    assert_eq!(shown(0.1 * 0.1), "0.01");
    assert_eq!(shown(0.1 + 0.2), "0.3");
    assert_eq!(shown(1.0 / 12.0), "1/12");
    assert_eq!(shown(2.0), "2");
    assert_eq!(shown(std::f64::consts::PI), "3.141592653589793");
}

#[test]
fn squares_of_sums_are_found() {
    use super::Format;
    use crate::expr::{Monomial, Polynomial};
    let (a, b) = (Var::Param(0), Var::Param(1));
    let m = |v: &[Var]| v.iter().fold(Monomial::one(), |m, &v| m.times(&Monomial::var(v)));
    // 3 (a − 2 b)² = 3 a² − 12 a b + 12 b²
    let p = Polynomial::from_terms([(m(&[a, a]), 3.0), (m(&[a, b]), -12.0), (m(&[b, b]), 12.0)]);
    let (c, r) = Format::square_root(&p).unwrap();
    assert_eq!(c, 3.0);
    assert_eq!(r.terms().map(|t| t.1).collect::<Vec<_>>(), [1.0, -2.0]);
    // a² + a b + b² is not a square.
    let q = Polynomial::from_terms([(m(&[a, a]), 1.0), (m(&[a, b]), 1.0), (m(&[b, b]), 1.0)]);
    assert!(Format::square_root(&q).is_none());
}

#[test]
fn a_combination_that_is_no_polynomial_prints_as_before() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../generated/layouts/elbow.yaml");
    let mut model = Model::new(&Layout::from_file(dir).unwrap());
    let e = model.regressor.as_ref().unwrap().base.combinations[0];
    let s = model.pool.sin(0);
    let odd = model.pool.mul(s, e);
    model.regressor.as_mut().unwrap().base.combinations[0] = odd;
    assert!(BaseFormula::new(&model, 0).is_none());
    let reg = model.regressor.as_ref().unwrap();
    let names = crate::model::StandardNames { layout: &model.layout, regressor: reg };
    let shown = base_parameter_formula(&model, 0, TextStyle::Text);
    assert_eq!(shown, model.pool.display(odd, &names, TextStyle::Text));
    assert!(shown.starts_with("sin("), "{shown}");
}
