//! The validation context: where each YAML key sits in the file, the
//! parameters read so far, and the checks every value goes through (each
//! failed check an [`Error`] at its key's `file:line:col` with a hint).

use super::diagnostics::{describe, shorten};
use super::limits::MAX_MAGNITUDE;
use super::locate::Locations;
use super::names;
use super::pexpr::{self, ParamExpr, ParseProblem};
use super::raw::Scalar;
use super::*;
use crate::error::{closest, Error, Site};
use serde_yaml::Value;

/// Checks values of one layout file and builds errors at their sites.
pub(super) struct Checker<'a> {
    pub(super) file: &'a str,
    pub(super) at: Locations,
    pub(super) parameter_names: Vec<String>,
    /// Parameter values per size preset, and the presets' names, once read.
    pub(super) values: Vec<Vec<f64>>,
    pub(super) size_names: Vec<String>,
}

impl Checker<'_> {
    pub(super) fn site(&self, path: &str) -> Site {
        let (line, column) = self.at.find(path);
        Site { file: self.file.to_string(), line, column, path: path.to_string() }
    }

    pub(super) fn invalid(&self, path: &str, expected: &str, found: impl Into<String>, hint: &str) -> Error {
        Error::Invalid { site: self.site(path), expected: expected.into(), found: found.into(), hint: hint.into() }
    }

    pub(super) fn unknown(&self, path: &str, what: &'static str, name: &str, known: &[&str]) -> Error {
        let hint = match closest(name, known.iter().copied()) {
            Some(k) => format!("did you mean `{k}`?"),
            None => format!("define the {what} first, or use one of the names listed"),
        };
        Error::Unknown { site: self.site(path), what, name: shorten(name), known: known.join(", "), hint }
    }

    /// A number or parameter expression, finite and at most [`MAX_MAGNITUDE`]
    /// in size at every size preset.
    pub(super) fn scalar(&self, path: &str, value: &Scalar) -> Result<ParamExpr> {
        let e = self.parse_scalar(path, value)?;
        self.check_values(path, &e)?;
        Ok(e)
    }

    pub(super) fn parse_scalar(&self, path: &str, value: &Scalar) -> Result<ParamExpr> {
        let lookup = |n: &str| self.parameter_names.iter().position(|p| p == n);
        match value {
            Value::Number(n) => match n.as_f64() {
                Some(v) if v.is_finite() => Ok(ParamExpr::Number(v)),
                _ => Err(self.invalid(path, "a finite number", n.to_string(), "write a finite number such as 0.25")),
            },
            Value::String(text) => pexpr::parse(text, &lookup).map_err(|problem| match problem {
                ParseProblem::UnknownName(name) => {
                    let known: Vec<&str> = self.parameter_names.iter().map(String::as_str).collect();
                    self.unknown(path, "parameter", &name, &known)
                }
                ParseProblem::Syntax(why) => self.invalid(
                    path,
                    "a number or an expression over parameters such as `l6 + l7` or `-l2/2`",
                    format!("`{}` ({why})", shorten(text)),
                    "use + - * / ( ), numbers and parameter names",
                ),
            }),
            other => Err(self.invalid(
                path,
                "a number or a parameter expression",
                describe(other),
                "write e.g. 0.1 or \"l2\"",
            )),
        }
    }

    /// The value of `e` at each size preset, checked finite and within [`MAX_MAGNITUDE`].
    pub(super) fn check_values(&self, path: &str, e: &ParamExpr) -> Result<Vec<f64>> {
        let presets = if matches!(e, ParamExpr::Number(_)) { 1 } else { self.values.len() };
        let mut out = Vec::with_capacity(presets);
        for (k, values) in self.values.iter().enumerate().take(presets) {
            let v = e.eval(values);
            if !(v.is_finite() && v.abs() <= MAX_MAGNITUDE) {
                let found = if presets == 1 && self.values.len() > 1 || self.values.len() == 1 {
                    format!("{v}")
                } else {
                    format!("{v} for size `{}`", self.size_names[k])
                };
                return Err(self.invalid(
                    path,
                    &format!("a finite value of magnitude at most {MAX_MAGNITUDE:e}"),
                    found,
                    "check the expression and the parameter values (a division by a parameter that is zero?); lengths are in metres, masses in kilograms",
                ));
            }
            out.push(v);
        }
        Ok(out)
    }

    /// A scalar that must be positive at every size preset (a velocity scale).
    pub(super) fn positive(&self, path: &str, value: &Scalar, hint: &str) -> Result<ParamExpr> {
        self.at_least(path, value, false, hint)
    }

    /// A scalar that must be zero or positive at every size preset (a friction
    /// coefficient: a negative one would be an energy source).
    pub(super) fn non_negative(&self, path: &str, value: &Scalar, hint: &str) -> Result<ParamExpr> {
        self.at_least(path, value, true, hint)
    }

    /// A scalar above zero (or at least zero with `zero_ok`) at every size preset.
    pub(super) fn at_least(&self, path: &str, value: &Scalar, zero_ok: bool, hint: &str) -> Result<ParamExpr> {
        let e = self.scalar(path, value)?;
        let expected = if zero_ok { "a number at least 0" } else { "a positive number" };
        for (k, v) in self.check_values(path, &e)?.into_iter().enumerate() {
            if v < 0.0 || (v == 0.0 && !zero_ok) {
                let size = if self.size_names.len() > 1 && !matches!(e, ParamExpr::Number(_)) {
                    format!(" for size `{}`", self.size_names[k])
                } else {
                    String::new()
                };
                return Err(self.invalid(path, expected, format!("{v}{size}"), hint));
            }
        }
        Ok(e)
    }

    pub(super) fn vector(&self, path: &str, values: &[Scalar]) -> Result<[ParamExpr; 3]> {
        if values.len() != 3 {
            return Err(self.invalid(
                path,
                "a vector of 3 components [x, y, z]",
                format!("{} components", values.len()),
                "write e.g. [0, 0, l3]",
            ));
        }
        Ok([
            self.scalar(&format!("{path}[0]"), &values[0])?,
            self.scalar(&format!("{path}[1]"), &values[1])?,
            self.scalar(&format!("{path}[2]"), &values[2])?,
        ])
    }

    pub(super) fn axis(&self, path: &str, value: &Value) -> Result<Unit<Vector3<f64>>> {
        let hint = "write x, -y, +z, or a non-zero vector such as [0, 1, 1]";
        let v = match value {
            Value::String(s) => {
                let (sign, name) = match s.trim().strip_prefix('-') {
                    Some(rest) => (-1.0, rest),
                    None => (1.0, s.trim().trim_start_matches('+')),
                };
                let mut v = Vector3::zeros();
                match name {
                    "x" | "X" => v.x = sign,
                    "y" | "Y" => v.y = sign,
                    "z" | "Z" => v.z = sign,
                    _ => return Err(self.invalid(path, "an axis", format!("`{s}`"), hint)),
                }
                v
            }
            Value::Sequence(items) if items.len() == 3 => {
                let mut v = Vector3::zeros();
                for (i, item) in items.iter().enumerate() {
                    v[i] = match item.as_f64() {
                        Some(x) if x.is_finite() => x,
                        _ => {
                            return Err(self.invalid(&format!("{path}[{i}]"), "a finite number", describe(item), hint))
                        }
                    };
                }
                v
            }
            other => return Err(self.invalid(path, "an axis", describe(other), hint)),
        };
        let norm = v.norm();
        if !(norm > 1e-12 && norm.is_finite()) {
            return Err(self.invalid(path, "a non-zero axis", format!("{:?}", [v.x, v.y, v.z]), hint));
        }
        Ok(Unit::new_normalize(v))
    }

    /// `name` follows the name policy for any name (see [`super::names`]).
    pub(super) fn identifier(&self, path: &str, name: &str, what: &str) -> Result<()> {
        match names::identifier_problem(name) {
            None => Ok(()),
            Some(why) => Err(self.invalid(
                path,
                &format!("a {what} name that is a Rust identifier ({why})"),
                format!("`{}`", shorten(name)),
                "rename it, e.g. `l_arm` or `theta1`",
            )),
        }
    }

    /// [`Checker::identifier`], lower case too, for a name that becomes a module,
    /// a field or a function (`names`: what it names in the emitted code).
    pub(super) fn snake_identifier(&self, path: &str, name: &str, what: &str, names: &str) -> Result<()> {
        self.identifier(path, name, what)?;
        if name.chars().any(|c| c.is_ascii_uppercase()) {
            return Err(self.invalid(
                path,
                &format!("a {what} name in lower case (it names {names}, which rustc wants in snake_case)"),
                format!("`{}`", shorten(name)),
                &format!("rename it to `{}`", name.to_ascii_lowercase()),
            ));
        }
        Ok(())
    }

    /// `name` is none of `reserved` (the emitted items it would shadow).
    pub(super) fn not_reserved(
        &self,
        path: &str,
        name: &str,
        what: &str,
        reserved: &[&str],
        items: &str,
    ) -> Result<()> {
        if reserved.contains(&name) {
            return Err(self.invalid(
                path,
                &format!("a {what} name other than {} ({items})", reserved.join(", ")),
                format!("`{name}`"),
                &format!("rename it, e.g. `{name}_1`"),
            ));
        }
        Ok(())
    }
}
