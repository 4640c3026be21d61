//! The YAML reader's errors (syntax, types, unknown and missing keys) turned
//! into [`Error::Yaml`] with a place, the key path and a hint.

use super::locate::Locations;
use super::raw::RawLayout;
use super::*;
use crate::error::{closest, Error, Site};
use serde_yaml::Value;

/// `text`, cut to its first 60 characters for a message.
pub(super) fn shorten(text: &str) -> String {
    match text.char_indices().nth(60) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
}

pub(super) fn describe(v: &Value) -> String {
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

/// The words a YAML file format's reader errors are explained in: a layout's,
/// or another file's the crate reads (an identified parameter set).
pub(crate) struct Vocabulary {
    /// What serde's names for the format's structs stand for.
    pub(crate) struct_names: &'static [(&'static str, &'static str)],
    /// What the key at a path takes, for a value of the wrong type.
    pub(crate) key_hint: fn(&str) -> String,
    /// The document, with its article (`a layout`).
    pub(crate) document: &'static str,
    /// Where the format is documented (`docs/layout.md`).
    pub(crate) reference: &'static str,
}

/// The layout's vocabulary.
const LAYOUT: Vocabulary =
    Vocabulary { struct_names: &STRUCT_NAMES, key_hint, document: "a layout", reference: "docs/layout.md" };

/// Reads the YAML and turns reader errors into [`Error::Yaml`] with a place and a hint.
pub(super) fn read(text: &str, file: &str, at: &Locations) -> Result<RawLayout> {
    read_as(text, file, at, &LAYOUT)
}

/// [`read`] for any format: the document as a `T`, reader errors in `words`.
pub(crate) fn read_as<T: serde::de::DeserializeOwned>(
    text: &str,
    file: &str,
    at: &Locations,
    words: &Vocabulary,
) -> Result<T> {
    let de = serde_yaml::Deserializer::from_str(text);
    serde_path_to_error::deserialize::<_, T>(de).map_err(|err| {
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
        let (message, hint) = explain(&message, &path, source_line, words);
        Error::Yaml { site: Site { file: file.into(), line, column, path }, message, hint }
    })
}

/// What serde's names for the layout's structs stand for.
const STRUCT_NAMES: [(&str, &str); 10] = [
    ("struct RawLayout", "a layout: a mapping with `name`, `module_types`, `chain` and optional keys"),
    ("struct RawModuleType", "a module type: a mapping such as `{ kind: revolute, axis: z }`"),
    ("struct RawModule", "a module instance: a mapping such as `{ module: pin_motor, joint: A }`"),
    ("struct RawBody", "mass properties: a mapping such as `{ mass: 1.2, com: [0, 0, 0.1] }`"),
    ("struct RawExtraBody", "a body: a mapping such as `{ name: arm, on: B, mass: 2 }`"),
    ("struct RawFriction", "a friction law: a mapping such as `{ viscous: 0.1, coulomb: 0.2 }`"),
    ("struct RawContact", "a contact: a mapping such as `{ point: cuff, viscous: 0.5 }`"),
    ("struct RawPoint", "a point: a mapping such as `{ name: cuff, on: B, offset: [0, 0, 0.1] }`"),
    ("struct RawHybridMask", "a named mask: a mapping such as `{ name: passive_wrist, torque_joints: [theta4] }`"),
    ("struct RawGrasp", "a grasp: a mapping such as `{ mass: m_obj, stiffness: 5000, mu: [0.3, 0.6] }`"),
];

/// A reader message in the layout's words (`expected …, found …`) and a hint.
fn explain(message: &str, path: &str, source_line: &str, words: &Vocabulary) -> (String, String) {
    let mut message = message.to_string();
    for &(internal, readable) in words.struct_names {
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
                return (format!("expected {expected}, found {found}"), (words.key_hint)(path));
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
            None => format!("remove the key, or check its spelling against {}", words.reference),
        }
    } else if let Some(rest) = message.strip_prefix("missing required key `") {
        let key = rest.split('`').next().unwrap_or("");
        format!("add the required key `{key}` (see {})", words.reference)
    } else if message.starts_with("unknown value") {
        "write one of the values listed".into()
    } else if message.contains("more than one document") {
        format!(
            "{} is one YAML document: remove the `---` separator and what follows, or split it into files",
            words.document
        )
    } else if message.contains("recursion limit exceeded") {
        format!("the YAML nests too deeply; {} needs at most a few levels", words.document)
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
        "hybrid" => "write a list of named masks such as `- { name: passive_wrist, torque_joints: [theta4] }`",
        "torque_joints" => "write a list of coordinate names such as [theta3, theta4]",
        "grasp" => "write a grasp such as `{ mass: m_obj, stiffness: 5000, mu: [0.3, 0.6] }`",
        "mu" => "write the friction coefficient range [min, max] such as [0.3, 0.6]",
        "stiffness" | "mass" => "write a positive number or a parameter expression such as `m_obj`",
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

/// What a repeated key in the mapping at `map` names.
pub(super) fn duplicate_what(map: &str) -> &'static str {
    match map {
        "parameters" => "parameter",
        "module_types" => "module type",
        "sizes" => "size preset",
        _ => "key",
    }
}
