//! Raw YAML → validated [`Layout`]: every check, each error at its key's place.

use super::limits::{Limits, MAX_MAGNITUDE};
use super::locate::{Locations, MAX_YAML_DEPTH};
use super::names;
use super::pexpr::{self, ParamExpr, ParseProblem};
use super::raw::{RawBody, RawFriction, RawKind, RawLayout, RawModule, RawModuleType, Scalar};
use super::*;
use crate::error::{closest, Error, Site};
use serde_yaml::Value;
use std::collections::HashMap;

pub(super) struct Ctx<'a> {
    file: &'a str,
    at: Locations,
    parameter_names: Vec<String>,
    /// Parameter values per size preset, and the presets' names, once read.
    values: Vec<Vec<f64>>,
    size_names: Vec<String>,
}

impl Ctx<'_> {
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

    fn parse_scalar(&self, path: &str, value: &Scalar) -> Result<ParamExpr> {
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
    fn check_values(&self, path: &str, e: &ParamExpr) -> Result<Vec<f64>> {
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
    fn at_least(&self, path: &str, value: &Scalar, zero_ok: bool, hint: &str) -> Result<ParamExpr> {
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

    fn axis(&self, path: &str, value: &Value) -> Result<Unit<Vector3<f64>>> {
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
    fn identifier(&self, path: &str, name: &str, what: &str) -> Result<()> {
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

    /// [`Ctx::identifier`], lower case too, for a name that becomes a module,
    /// a field or a function (`names`: what it names in the emitted code).
    fn snake_identifier(&self, path: &str, name: &str, what: &str, names: &str) -> Result<()> {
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
    fn not_reserved(&self, path: &str, name: &str, what: &str, reserved: &[&str], items: &str) -> Result<()> {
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

/// `text`, cut to its first 60 characters for a message.
fn shorten(text: &str) -> String {
    match text.char_indices().nth(60) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
}

fn describe(v: &Value) -> String {
    match v {
        Value::Null => "nothing (null)".into(),
        Value::Bool(b) => format!("the boolean `{b}`"),
        Value::Number(n) => format!("the number {n}"),
        Value::String(s) => format!("the text `{}`", shorten(s)),
        Value::Sequence(s) if s.len() == 1 => "a list of 1 item".into(),
        Value::Sequence(s) => format!("a list of {} items", s.len()),
        Value::Mapping(_) => "a mapping".into(),
        Value::Tagged(t) => format!("a value tagged {}", t.tag),
    }
}

/// Reads the YAML and turns reader errors into [`Error::Yaml`] with a place and a hint.
fn read(text: &str, file: &str, at: &Locations) -> Result<RawLayout> {
    let de = serde_yaml::Deserializer::from_str(text);
    serde_path_to_error::deserialize::<_, RawLayout>(de).map_err(|err| {
        let path = err.path().to_string();
        // serde_path_to_error writes `?` for a segment it could not name.
        let path = path.trim_end_matches(".?").trim_end_matches('?');
        let path = if path == "." { String::new() } else { path.to_string() };
        let inner = err.into_inner();
        let (line, column) = match inner.location() {
            Some(loc) => (loc.line(), loc.column()),
            None => at.find(&path),
        };
        let message = inner.to_string();
        let message = message.split(" at line ").next().unwrap_or(&message).to_string();
        // serde_yaml prefixes nested errors with their path, which the site already names.
        let message = match message.split_once(": ") {
            Some((head, rest)) if !head.contains(' ') && !head.is_empty() => rest.to_string(),
            _ => message,
        };
        let (line, column) = if inner.to_string().contains("more than one document") {
            // Point at the second document's `---`, not at the first line.
            let starts = text.lines().enumerate().filter(|(_, l)| l.starts_with("---")).map(|(i, _)| i + 1);
            let content_before = |n: usize| {
                text.lines().take(n - 1).any(|l| !l.trim().is_empty() && !l.starts_with('#') && !l.starts_with("---"))
            };
            starts.into_iter().find(|&n| content_before(n)).map_or((line, column), |n| (n, 1))
        } else {
            (line, column)
        };
        let source_line = text.lines().nth(line.saturating_sub(1)).unwrap_or("");
        let (message, hint) = explain(&message, &path, source_line);
        Error::Yaml { site: Site { file: file.into(), line, column, path }, message, hint }
    })
}

/// What serde's names for the layout's structs stand for.
const STRUCT_NAMES: [(&str, &str); 8] = [
    ("struct RawLayout", "a layout: a mapping with `name`, `module_types`, `chain` and optional keys"),
    ("struct RawModuleType", "a module type: a mapping such as `{ kind: revolute, axis: z }`"),
    ("struct RawModule", "a module instance: a mapping such as `{ module: pin_motor, joint: A }`"),
    ("struct RawBody", "mass properties: a mapping such as `{ mass: 1.2, com: [0, 0, 0.1] }`"),
    ("struct RawExtraBody", "a body: a mapping such as `{ name: arm, on: B, mass: 2 }`"),
    ("struct RawFriction", "a friction law: a mapping such as `{ viscous: 0.1, coulomb: 0.2 }`"),
    ("struct RawContact", "a contact: a mapping such as `{ point: cuff, viscous: 0.5 }`"),
    ("struct RawPoint", "a point: a mapping such as `{ name: cuff, on: B, offset: [0, 0, 0.1] }`"),
];

/// A reader message in the layout's words (`expected …, found …`) and a hint.
fn explain(message: &str, path: &str, source_line: &str) -> (String, String) {
    let mut message = message.to_string();
    for (internal, readable) in STRUCT_NAMES {
        message = message.replace(internal, readable);
    }
    // serde: "invalid type: sequence, expected a string" (also "invalid value").
    for kind in ["invalid type: ", "invalid value: ", "invalid length "] {
        if let Some(rest) = message.strip_prefix(kind) {
            if let Some((found, expected)) = rest.split_once(", expected ") {
                let found = match found {
                    "sequence" => "a list".to_string(),
                    "map" => "a mapping".to_string(),
                    "unit value" => "nothing (null)".to_string(),
                    other => other.to_string(),
                };
                let found = if kind == "invalid length " { format!("{found} entries") } else { found };
                let expected = match expected {
                    "a sequence" => "a list",
                    "a map" => "a mapping",
                    other => other,
                };
                return (format!("expected {expected}, found {found}"), key_hint(path));
            }
        }
    }
    // In the layout's words: keys and values, not fields and variants.
    for (serde, ours) in [
        ("unknown field `", "unknown key `"),
        ("missing field `", "missing required key `"),
        ("duplicate field `", "duplicate key `"),
        ("unknown variant `", "unknown value `"),
    ] {
        if let Some(rest) = message.strip_prefix(serde) {
            message = format!("{ours}{rest}");
        }
    }
    let hint = if let Some(rest) = message.strip_prefix("unknown key `") {
        let found = rest.split('`').next().unwrap_or("");
        let expected: Vec<&str> = rest
            .split("expected ")
            .nth(1)
            .unwrap_or("")
            .split(['`', ',', ' '])
            .filter(|s| !s.is_empty() && *s != "one" && *s != "of" && *s != "or")
            .collect();
        match closest(found, expected.iter().copied()) {
            Some(k) => format!("did you mean `{k}`?"),
            None => "remove the key, or check its spelling against docs/layout.md".into(),
        }
    } else if let Some(rest) = message.strip_prefix("missing required key `") {
        format!("add the required key `{}` (see docs/layout.md)", rest.split('`').next().unwrap_or(""))
    } else if message.starts_with("unknown value") {
        "write one of the values listed".into()
    } else if message.contains("more than one document") {
        "a layout is one YAML document: remove the `---` separator and what follows, or split it into files".into()
    } else if message.contains("recursion limit exceeded") {
        "the YAML nests too deeply; a layout needs at most a few levels".into()
    } else if message.contains("repetition limit exceeded") {
        "the YAML expands its aliases too often; write the repeated values out".into()
    } else if source_line.contains('\t') {
        "YAML indents with spaces, never tabs: replace the tabs on this line".into()
    } else {
        "check the YAML syntax near this place (indentation, colons, brackets, quotes)".into()
    };
    (message, hint)
}

/// What the key at `path` takes, for a value of the wrong type.
fn key_hint(path: &str) -> String {
    let key = path.rsplit('.').next().unwrap_or("");
    let key = key.split('[').next().unwrap_or(key);
    let what = match key {
        "" => "a layout is a mapping with at least `name`, `module_types` and `chain` (see docs/layout.md)",
        "name" if !path.contains('.') => "write a Rust identifier such as `my_arm`",
        "name" | "joint" | "fixed" | "end" | "origin" | "on" | "point" => "write a point name such as `A`",
        "module" => "write the name of one of the `module_types`",
        "coordinate" => "write a coordinate name such as `theta1`",
        "link" | "connector" | "base" | "com" | "offset" | "gravity" => {
            "write a vector of 3 components such as [0, 0, l3]"
        }
        "inertia" => "write [ixx, iyy, izz] or [ixx, iyy, izz, ixy, ixz, iyz]",
        "chain" => "write a list of module instances such as `- { module: pin_motor, joint: A }`",
        "module_types" => "write a mapping of names to module types such as `pin_motor: { kind: revolute, axis: z }`",
        "sizes" => "write a mapping of preset names to descriptions such as `{ small: child, large: adult }`",
        "parameters" => "write a mapping of names to values such as `{ l1: 0.3, l2: 0.25 }`",
        "points" => "write a list such as `- { name: cuff, on: B, offset: [0, 0, 0.1] }`",
        "bodies" => "write a list such as `- { name: arm, on: B, mass: 2 }`",
        "contacts" => "write a list such as `- { point: cuff, viscous: 0.5 }`",
        "interaction_points" => "write a list of point names such as [cuff, T]",
        "link_body" | "connector_body" => "write mass properties such as `{ mass: 1.2, com: [0, 0, 0.1] }`",
        "friction" => "write a friction law such as `{ viscous: 0.1, coulomb: 0.2, smooth: 0.01 }`",
        "doc" | "unit" => "write text; quote it if it contains `: ` or starts with a symbol",
        "convention" | "side" | "written_for" | "lateral_axis" | "default_size" | "kind" => {
            "write one of the words docs/layout.md lists for this key"
        }
        other => return format!("see docs/layout.md for what `{other}` takes"),
    };
    what.to_string()
}

/// A file that is not UTF-8, as a YAML error at the first bad byte.
pub(super) fn not_utf8(file: &str, e: std::string::FromUtf8Error) -> Error {
    let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
    let line = good.iter().filter(|&&b| b == b'\n').count() + 1;
    let column = good.iter().rev().take_while(|&&b| b != b'\n').count() + 1;
    Error::Yaml {
        site: Site { file: file.into(), line, column, path: String::new() },
        message: "the file is not valid UTF-8 text".into(),
        hint: "save the layout as UTF-8".into(),
    }
}

/// `text` without a leading UTF-8 byte-order mark, which some editors write and
/// YAML readers would take as part of the first key. Editors do not show it, so
/// columns on the first line are counted without it too.
pub(crate) fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// What a repeated key in the mapping at `map` names.
fn duplicate_what(map: &str) -> &'static str {
    match map {
        "parameters" => "parameter",
        "module_types" => "module type",
        "sizes" => "size preset",
        _ => "key",
    }
}

/// The limits that can be checked on the raw file, before expanding it.
fn check_counts(ctx: &Ctx<'_>, raw: &RawLayout, limits: &Limits) -> Result<()> {
    if raw.chain.len() > limits.max_modules {
        return Err(Error::TooManyModules {
            site: ctx.site("chain"),
            count: raw.chain.len(),
            limit: limits.max_modules,
        });
    }
    let sizes = raw.sizes.as_ref().map_or(0, |s| s.0.len());
    for (path, what, count) in [
        ("parameters", "parameters", raw.parameters.0.len()),
        ("sizes", "size presets", sizes),
        ("module_types", "module types", raw.module_types.0.len()),
        ("points", "points", raw.points.len()),
        ("bodies", "bodies", raw.bodies.len()),
        ("contacts", "contacts", raw.contacts.len()),
        ("interaction_points", "interaction points", raw.interaction_points.len()),
    ] {
        if count > limits.max_entries {
            return Err(Error::TooManyEntries { site: ctx.site(path), what, count, limit: limits.max_entries });
        }
    }
    Ok(())
}

/// Checks `text` within `limits` and expands it into a [`Layout`].
pub(super) fn validate(text: &str, file: &str, limits: &Limits) -> Result<Layout> {
    let text = strip_bom(text);
    if text.len() > limits.max_file_bytes {
        return Err(Error::FileTooLarge { file: file.into(), bytes: text.len() as u64, limit: limits.max_file_bytes });
    }
    let at = Locations::scan(text, limits.max_yaml_nodes);
    if let Some((line, column, path)) = &at.too_large_at {
        let site = Site { file: file.into(), line: *line, column: *column, path: path.clone() };
        return Err(Error::YamlTooLarge { site, limit: limits.max_yaml_nodes });
    }
    if let Some((line, column, path)) = &at.too_deep_at {
        return Err(Error::Yaml {
            site: Site { file: file.into(), line: *line, column: *column, path: path.clone() },
            message: format!("the YAML nests deeper than {MAX_YAML_DEPTH} levels"),
            hint: "a layout needs about 5 levels: check the brackets and the indentation".into(),
        });
    }
    if let Some(d) = &at.duplicate {
        let path = if d.map.is_empty() { d.key.clone() } else { format!("{}.{}", d.map, d.key) };
        return Err(Error::Duplicate {
            site: Site { file: file.into(), line: d.at.0, column: d.at.1, path },
            what: duplicate_what(&d.map),
            name: d.key.clone(),
            first_line: d.first_line,
        });
    }
    if text.trim().is_empty() || text.lines().all(|l| l.trim().is_empty() || l.trim_start().starts_with('#')) {
        return Err(Error::Invalid {
            site: Site { file: file.into(), line: 1, column: 1, path: String::new() },
            expected: "a layout: a mapping with at least `name`, `module_types` and `chain`".into(),
            found: "an empty file".into(),
            hint: "start from one of the layouts in generated/layouts/ or the example in docs/layout.md".into(),
        });
    }
    let raw = read(text, file, &at)?;
    let mut ctx = Ctx { file, at, parameter_names: Vec::new(), values: vec![Vec::new()], size_names: Vec::new() };
    check_counts(&ctx, &raw, limits)?;
    ctx.snake_identifier("name", &raw.name, "model", "the module users put the emitted code in")?;

    let choice = |path: &str, value: &Option<String>, options: &[&str], default: &str| -> Result<String> {
        let v = value.clone().unwrap_or_else(|| default.to_string());
        if options.contains(&v.as_str()) {
            Ok(v)
        } else {
            Err(ctx.invalid(
                path,
                &format!("one of {}", options.join(", ")),
                format!("`{v}`"),
                &format!("write `{}:` followed by one of {}", path, options.join(", ")),
            ))
        }
    };
    let convention = match choice("convention", &raw.convention, &["serial", "absolute"], "serial")?.as_str() {
        "absolute" => Convention::Absolute,
        _ => Convention::Serial,
    };
    let side_of = |s: String| if s == "left" { Side::Left } else { Side::Right };
    let side = side_of(choice("side", &raw.side, &["left", "right"], "right")?);
    let written_for = side_of(choice("written_for", &raw.written_for, &["left", "right"], "right")?);
    let lateral = choice("lateral_axis", &raw.lateral_axis, &["x", "y", "z"], "y")?;
    let lateral_axis = ["x", "y", "z"].iter().position(|a| *a == lateral).unwrap_or(1);

    let sizes = sizes(&ctx, &raw)?;
    let default_size = match &raw.default_size {
        None => sizes.iter().position(|s| s.name == "medium").unwrap_or(0),
        Some(name) => sizes.iter().position(|s| &s.name == name).ok_or_else(|| {
            let known: Vec<&str> = sizes.iter().map(|s| s.name.as_str()).collect();
            ctx.unknown("default_size", "size preset", name, &known)
        })?,
    };
    ctx.parameter_names = raw.parameters.0.iter().map(|(k, _)| k.clone()).collect();
    let parameters = parameters(&ctx, &raw, &sizes)?;
    ctx.values = (0..sizes.len()).map(|k| parameters.iter().map(|p| p.values[k]).collect()).collect();
    ctx.size_names = sizes.iter().map(|s| s.name.clone()).collect();
    let gravity = match &raw.gravity {
        Some(g) => ctx.vector("gravity", g)?,
        None => [ParamExpr::Number(0.0), ParamExpr::Number(0.0), ParamExpr::Number(-9.81)],
    };

    let mut expanded = expand(&ctx, &raw)?;
    if expanded.coordinates.is_empty() {
        return Err(Error::NoCoordinate { site: ctx.site("chain") });
    }
    check_urdf_names(&ctx, &expanded)?;
    super::dynamics_data::check_inertias(&ctx, &expanded.inertias, &expanded.inertia_paths, &parameters, &sizes)?;
    let (contacts, interaction_points) = super::dynamics_data::contacts(&ctx, &raw, &expanded.points)?;
    let layout = Layout {
        name: raw.name.clone(),
        doc: raw.doc.clone(),
        file: file.to_string(),
        convention,
        side: written_for,
        lateral_axis,
        gravity,
        sizes,
        default_size,
        parameters,
        joints: std::mem::take(&mut expanded.joints),
        coordinates: std::mem::take(&mut expanded.coordinates),
        points: std::mem::take(&mut expanded.points),
        end_point: expanded.end_point,
        inertias: std::mem::take(&mut expanded.inertias),
        contacts,
        interaction_points,
        folded: None,
    };
    Ok(layout.with_side(side))
}

/// Every URDF link and joint name derived from the layout's names is unique
/// (see [`super::names`]); the error names the later of two that coincide.
fn check_urdf_names(ctx: &Ctx<'_>, e: &Expanded) -> Result<()> {
    use names::UrdfName;
    let named = |urdf: String, element, source: &str, path: &str| UrdfName {
        urdf,
        element,
        source: source.to_string(),
        path: path.to_string(),
    };
    let point_path = |name: &str| e.points.iter().position(|p| p.name == name).map_or("", |k| &e.point_paths[k]);
    let mut all = vec![named("base_link".into(), "link", "", "")];
    for j in &e.joints {
        all.push(named(format!("body_{}", j.name), "link", &j.name, point_path(&j.name)));
    }
    for (p, path) in e.points.iter().zip(&e.point_paths) {
        all.push(named(p.name.clone(), "link", &p.name, path));
    }
    for j in &e.joints {
        all.push(match j.coordinate {
            Some(i) => {
                let c = &e.coordinates[i].name;
                named(c.clone(), "joint", c, &e.coordinate_paths[i])
            }
            None => named(j.name.clone(), "joint", &j.name, point_path(&j.name)),
        });
    }
    for (p, path) in e.points.iter().zip(&e.point_paths) {
        all.push(named(format!("{}_frame", p.name), "joint", &p.name, path));
    }
    let Some((first, second)) = names::urdf_clash(&all) else { return Ok(()) };
    let other = if first.path.is_empty() {
        "the ground body (built in)".to_string()
    } else {
        format!("`{}` at `{}` (line {})", first.source, first.path, ctx.site(&first.path).line)
    };
    Err(Error::NameClash {
        site: ctx.site(&second.path),
        name: second.source.clone(),
        emitted: format!("URDF {} `{}`", second.element, second.urdf),
        other,
    })
}

fn sizes(ctx: &Ctx<'_>, raw: &RawLayout) -> Result<Vec<SizePreset>> {
    let Some(list) = &raw.sizes else {
        return Ok(vec![SizePreset { name: "nominal".into(), doc: "the layout's only size".into() }]);
    };
    if list.0.is_empty() {
        return Err(ctx.invalid(
            "sizes",
            "at least one size preset",
            "an empty mapping",
            "write e.g. `sizes: { small: child, medium: teen, large: adult }`",
        ));
    }
    // Each preset is also a `Size` variant, its name in CamelCase, and a
    // constructor `Params::<name>()` beside `Params::preset`.
    let mut variants: HashMap<String, usize> = HashMap::new();
    list.0
        .iter()
        .map(|(name, doc)| {
            let path = format!("sizes.{name}");
            ctx.snake_identifier(&path, name, "size preset", "a `Params` constructor")?;
            ctx.not_reserved(&path, name, "size preset", names::SIZE_RESERVED, "items of the emitted `Params`")?;
            let variant = camel_case(name);
            let variant_ok =
                variant.starts_with(|c: char| c.is_ascii_alphabetic()) && names::identifier_problem(&variant).is_none();
            if !variant_ok {
                return Err(ctx.invalid(
                    &path,
                    "a size preset name that starts with a letter (it names the `Size` variant in CamelCase and a `Params` constructor)",
                    format!("`{}`", shorten(name)),
                    "rename it, e.g. `small` or `adult_tall`",
                ));
            }
            let site = ctx.site(&path);
            if let Some(&first_line) = variants.get(&variant) {
                return Err(Error::Duplicate { site, what: "size preset in CamelCase", name: variant, first_line });
            }
            variants.insert(variant, site.line);
            Ok(SizePreset { name: name.clone(), doc: doc.clone() })
        })
        .collect()
}

/// `adult_tall` → `AdultTall`: how the emitted `Size` enum names a preset.
pub(crate) fn camel_case(name: &str) -> String {
    let mut out = String::new();
    for part in name.split('_').filter(|s| !s.is_empty()) {
        let mut chars = part.chars();
        if let Some(first) = chars.next() {
            out.extend(first.to_uppercase());
            out.push_str(chars.as_str());
        }
    }
    out
}

fn parameters(ctx: &Ctx<'_>, raw: &RawLayout, sizes: &[SizePreset]) -> Result<Vec<Parameter>> {
    let mut out = Vec::new();
    let size_names: std::collections::HashSet<&str> = sizes.iter().map(|s| s.name.as_str()).collect();
    for (name, value) in &raw.parameters.0 {
        let path = format!("parameters.{name}");
        ctx.snake_identifier(&path, name, "parameter", "a `Params` field")?;
        let finite = |path: &str, v: &Value| match v.as_f64() {
            Some(x) if x.is_finite() && x.abs() <= MAX_MAGNITUDE => Ok(x),
            Some(x) if x.is_finite() => Err(ctx.invalid(
                path,
                &format!("a number of magnitude at most {MAX_MAGNITUDE:e}"),
                describe(v),
                "lengths are in metres, masses in kilograms",
            )),
            _ => Err(ctx.invalid(path, "a finite number", describe(v), "write a number such as 0.25")),
        };
        let (doc, unit, values) = match value {
            Value::Mapping(map) => {
                let mut doc = String::new();
                let mut unit = String::new();
                let mut fallback = None;
                let mut per_size: HashMap<String, f64> = HashMap::new();
                for (k, v) in map {
                    let key = k.as_str().unwrap_or("").to_string();
                    let kpath = format!("{path}.{key}");
                    match key.as_str() {
                        "doc" => doc = v.as_str().unwrap_or("").to_string(),
                        "unit" => unit = v.as_str().unwrap_or("").to_string(),
                        "value" => fallback = Some(finite(&kpath, v)?),
                        size if size_names.contains(size) => {
                            per_size.insert(key.clone(), finite(&kpath, v)?);
                        }
                        other => {
                            let mut known = vec!["doc", "unit", "value"];
                            known.extend(sizes.iter().map(|s| s.name.as_str()));
                            return Err(ctx.unknown(&kpath, "parameter key or size preset", other, &known));
                        }
                    }
                }
                let mut values = Vec::new();
                for s in sizes {
                    match per_size.get(&s.name).copied().or(fallback) {
                        Some(v) => values.push(v),
                        None => {
                            return Err(ctx.invalid(
                                &path,
                                &format!("a value for size `{}`", s.name),
                                "none",
                                &format!("add `{}: <number>` or a `value:` used for every size", s.name),
                            ))
                        }
                    }
                }
                (doc, unit, values)
            }
            Value::Number(_) => (String::new(), String::new(), vec![finite(&path, value)?; sizes.len()]),
            other => {
                return Err(ctx.invalid(
                    &path,
                    "a number, or a mapping of size presets to numbers",
                    describe(other),
                    "write e.g. `l1: 0.3` or `l1: { small: 0.25, large: 0.3, unit: m }`",
                ))
            }
        };
        out.push(Parameter { name: name.clone(), doc, unit, values });
    }
    Ok(out)
}

#[derive(Default)]
struct Expanded {
    joints: Vec<Joint>,
    coordinates: Vec<Coordinate>,
    points: Vec<Point>,
    /// Name → (line of first definition).
    names: HashMap<String, usize>,
    /// Key path of each point's name, in `points` order.
    point_paths: Vec<String>,
    /// Key path of each coordinate's name (its module's, for a default name).
    coordinate_paths: Vec<String>,
    coordinate_names: HashMap<String, usize>,
    end_point: usize,
    pub(super) inertias: Vec<Inertia>,
    /// Key path of each inertia, for errors found when checking its values.
    pub(super) inertia_paths: Vec<String>,
}

impl Expanded {
    fn name_point(&mut self, ctx: &Ctx<'_>, path: &str, name: &str, body: usize, offset: [ParamExpr; 3]) -> Result<()> {
        ctx.identifier(path, name, "point")?;
        ctx.not_reserved(path, name, "point", names::POINT_RESERVED, "items of the emitted `Point`")?;
        let site = ctx.site(path);
        if let Some(&first_line) = self.names.get(name) {
            return Err(Error::Duplicate { site, what: "point", name: name.into(), first_line });
        }
        self.names.insert(name.to_string(), site.line);
        self.points.push(Point { name: name.into(), body, offset });
        self.point_paths.push(path.to_string());
        Ok(())
    }
}

fn zero3() -> [ParamExpr; 3] {
    [ParamExpr::Number(0.0), ParamExpr::Number(0.0), ParamExpr::Number(0.0)]
}

fn add3(a: [ParamExpr; 3], b: [ParamExpr; 3]) -> [ParamExpr; 3] {
    let add = |x: ParamExpr, y: ParamExpr| match (&x, &y) {
        (ParamExpr::Number(p), _) if *p == 0.0 => y,
        (_, ParamExpr::Number(q)) if *q == 0.0 => x,
        _ => ParamExpr::Add(Box::new(x), Box::new(y)),
    };
    let [a0, a1, a2] = a;
    let [b0, b1, b2] = b;
    [add(a0, b0), add(a1, b1), add(a2, b2)]
}

fn expand(ctx: &Ctx<'_>, raw: &RawLayout) -> Result<Expanded> {
    let mut out = Expanded::default();
    let origin = raw.origin.clone().unwrap_or_else(|| "O".into());
    out.name_point(ctx, "origin", &origin, 0, zero3())?;
    let mut pending = match &raw.base {
        Some(b) => ctx.vector("base", b)?,
        None => zero3(),
    };
    let types: Vec<&str> = raw.module_types.0.iter().map(|(k, _)| k.as_str()).collect();
    for (name, ty) in &raw.module_types.0 {
        let path = format!("module_types.{name}");
        ctx.identifier(&path, name, "module type")?;
        if ty.kind == RawKind::Fixed && ty.axis.is_some() {
            return Err(ctx.invalid(
                &format!("{path}.axis"),
                "no axis on a fixed module type",
                "an axis",
                "remove `axis:`, or make the kind revolute or prismatic",
            ));
        }
    }
    if raw.chain.is_empty() {
        return Err(Error::NoCoordinate { site: ctx.site("chain") });
    }
    let mut body = 0;
    for (k, m) in raw.chain.iter().enumerate() {
        let path = format!("chain[{k}]");
        let Some((_, ty)) = raw.module_types.0.iter().find(|(n, _)| *n == m.module) else {
            return Err(ctx.unknown(&format!("{path}.module"), "module type", &m.module, &types));
        };
        body = module(ctx, &mut out, &path, m, ty, body, &mut pending)?;
    }
    if let Some(end) = &raw.end {
        out.name_point(ctx, "end", end, body, pending)?;
    }
    out.end_point = out.points.len() - 1;
    for (k, p) in raw.points.iter().enumerate() {
        let path = format!("points[{k}]");
        let Some(on) = out.points.iter().position(|q| q.name == p.on) else {
            let known: Vec<String> = out.points.iter().map(|q| q.name.clone()).collect();
            let known: Vec<&str> = known.iter().map(String::as_str).collect();
            return Err(ctx.unknown(&format!("{path}.on"), "point", &p.on, &known));
        };
        let base = out.points[on].clone();
        let offset = add3(base.offset, ctx.vector(&format!("{path}.offset"), &p.offset)?);
        out.name_point(ctx, &format!("{path}.name"), &p.name, base.body, offset)?;
    }
    for (k, b) in raw.bodies.iter().enumerate() {
        let path = format!("bodies[{k}]");
        let Some(on) = out.points.iter().position(|q| q.name == b.on) else {
            let known: Vec<String> = out.points.iter().map(|q| q.name.clone()).collect();
            let known: Vec<&str> = known.iter().map(String::as_str).collect();
            return Err(ctx.unknown(&format!("{path}.on"), "point", &b.on, &known));
        };
        if let Some(i) = out.inertias.iter().position(|i| i.name == b.name) {
            let first_line = ctx.site(&out.inertia_paths[i]).line;
            return Err(Error::Duplicate {
                site: ctx.site(&format!("{path}.name")),
                what: "body",
                name: b.name.clone(),
                first_line,
            });
        }
        let base = out.points[on].clone();
        let raw_body = RawBody { mass: b.mass.clone(), com: b.com.clone(), inertia: b.inertia.clone() };
        let mut inertia = super::dynamics_data::inertia(ctx, &path, &b.name, base.body, &raw_body)?;
        inertia.com = add3(base.offset, inertia.com);
        out.inertias.push(inertia);
        out.inertia_paths.push(path);
    }
    Ok(out)
}

/// Expands one module instance; returns the body its connector is fixed on.
fn module(
    ctx: &Ctx<'_>,
    out: &mut Expanded,
    path: &str,
    m: &RawModule,
    ty: &RawModuleType,
    parent: usize,
    pending: &mut [ParamExpr; 3],
) -> Result<usize> {
    let kind = match ty.kind {
        RawKind::Fixed => {
            if m.axis.is_some() {
                return Err(ctx.invalid(
                    &format!("{path}.axis"),
                    "no axis on a fixed module",
                    "an axis",
                    "remove `axis:`",
                ));
            }
            if m.coordinate.is_some() {
                return Err(ctx.invalid(
                    &format!("{path}.coordinate"),
                    "no coordinate on a fixed module",
                    "a coordinate",
                    "remove `coordinate:`",
                ));
            }
            JointKind::Fixed
        }
        kind => {
            let (apath, value) = match (&m.axis, &ty.axis) {
                (Some(a), _) => (format!("{path}.axis"), a),
                (None, Some(a)) => (format!("module_types.{}.axis", m.module), a),
                (None, None) => {
                    return Err(ctx.invalid(
                        path,
                        "an `axis:` for this joint (or a default on its module type)",
                        "none",
                        "add e.g. `axis: z`",
                    ))
                }
            };
            let axis = ctx.axis(&apath, value)?;
            if kind == RawKind::Revolute {
                JointKind::Revolute { axis }
            } else {
                JointKind::Prismatic { axis }
            }
        }
    };
    let vector_or_zero =
        |own: &Option<Vec<Scalar>>, default: &Option<Vec<Scalar>>, key: &str| -> Result<[ParamExpr; 3]> {
            match (own, default) {
                (Some(v), _) => ctx.vector(&format!("{path}.{key}"), v),
                (None, Some(v)) => ctx.vector(&format!("module_types.{}.{key}", m.module), v),
                (None, None) => Ok(zero3()),
            }
        };
    let link = vector_or_zero(&m.link, &ty.link, "link")?;
    let connector = vector_or_zero(&m.connector, &ty.connector, "connector")?;

    let joint_index = out.joints.len();
    let coordinate = if kind == JointKind::Fixed {
        None
    } else {
        let index = out.coordinates.len();
        let name = m.coordinate.clone().unwrap_or_else(|| format!("q{}", index + 1));
        let cpath = format!("{path}.coordinate");
        ctx.identifier(&cpath, &name, "coordinate")?;
        let site = ctx.site(&cpath);
        if let Some(&first_line) = out.coordinate_names.get(&name) {
            return Err(Error::Duplicate { site, what: "coordinate", name, first_line });
        }
        out.coordinate_names.insert(name.clone(), site.line);
        out.coordinate_paths.push(if m.coordinate.is_some() { cpath } else { path.to_string() });
        out.coordinates.push(Coordinate { name, joint: joint_index });
        Some(index)
    };
    let friction = match (&m.friction, &ty.friction) {
        (Some(f), _) => Some((format!("{path}.friction"), f)),
        (None, Some(f)) => Some((format!("module_types.{}.friction", m.module), f)),
        (None, None) => None,
    };
    let friction = match friction {
        Some((fpath, _)) if kind == JointKind::Fixed => {
            return Err(ctx.invalid(&fpath, "no friction on a fixed module", "a friction block", "remove `friction:`"))
        }
        Some((fpath, f)) => Some(friction_of(ctx, &fpath, f)?),
        None => None,
    };
    for (key, name) in std::iter::once(("joint", &m.joint)).chain(m.fixed.iter().map(|f| ("fixed", f))) {
        if name == names::GROUND {
            return Err(ctx.invalid(
                &format!("{path}.{key}"),
                "a joint name other than `ground` (the built-in body's name)",
                format!("`{name}`"),
                "rename the joint, e.g. `base`",
            ));
        }
    }
    out.joints.push(Joint {
        name: m.joint.clone(),
        parent,
        origin: std::mem::replace(pending, zero3()),
        kind,
        coordinate,
        friction,
    });
    let moved = joint_index + 1;
    out.name_point(ctx, &format!("{path}.joint"), &m.joint, moved, zero3())?;
    let body_of = |own: &Option<RawBody>, default: &Option<RawBody>, key: &str| match (own, default) {
        (Some(b), _) => Some((format!("{path}.{key}"), b.clone())),
        (None, Some(b)) => Some((format!("module_types.{}.{key}", m.module), b.clone())),
        (None, None) => None,
    };
    if let Some((bpath, b)) = body_of(&m.link_body, &ty.link_body, "link_body") {
        out.inertias.push(super::dynamics_data::inertia(ctx, &bpath, &format!("{}.link", m.joint), moved, &b)?);
        out.inertia_paths.push(bpath);
    }
    let connector_body = body_of(&m.connector_body, &ty.connector_body, "connector_body");
    match &m.fixed {
        Some(fixed) => {
            let fixed_index = out.joints.len();
            out.joints.push(Joint {
                name: fixed.clone(),
                parent: moved,
                origin: link,
                kind: JointKind::Fixed,
                coordinate: None,
                friction: None,
            });
            out.name_point(ctx, &format!("{path}.fixed"), fixed, fixed_index + 1, zero3())?;
            if let Some((bpath, b)) = connector_body {
                let name = format!("{fixed}.connector");
                out.inertias.push(super::dynamics_data::inertia(ctx, &bpath, &name, fixed_index + 1, &b)?);
                out.inertia_paths.push(bpath);
            }
            *pending = connector;
            Ok(fixed_index + 1)
        }
        None => {
            if let Some((bpath, _)) = connector_body {
                return Err(ctx.invalid(
                    &bpath,
                    "a `fixed:` point for the connector body to sit on",
                    "none",
                    "name the fixed joint with `fixed:`, or put the mass in `link_body`",
                ));
            }
            *pending = add3(link, connector);
            Ok(moved)
        }
    }
}

fn friction_of(ctx: &Ctx<'_>, path: &str, f: &RawFriction) -> Result<Friction> {
    let zero = ParamExpr::Number(0.0);
    let hint = "a friction coefficient is zero or positive: a negative one would feed energy into the arm";
    let get = |key: &str, v: &Option<Scalar>| {
        v.as_ref().map(|v| ctx.non_negative(&format!("{path}.{key}"), v, hint)).transpose()
    };
    let smooth = f
        .smooth
        .as_ref()
        .map(|v| {
            ctx.positive(
                &format!("{path}.smooth"),
                v,
                "the smooth law divides q̇ by `smooth`: give a small positive velocity such as 0.01, or remove it for sign(q̇)",
            )
        })
        .transpose()?;
    Ok(Friction {
        viscous: get("viscous", &f.viscous)?.unwrap_or(zero.clone()),
        coulomb: get("coulomb", &f.coulomb)?.unwrap_or(zero),
        smooth,
    })
}
