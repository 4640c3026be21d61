//! The name policy: which names a layout may give, so that every identifier
//! the emitted Rust and the URDF derive from them is valid and unique.
//!
//! - Every name (model, parameter, size preset, module type, point,
//!   coordinate) is an ASCII identifier `[A-Za-z_][A-Za-z0-9_]*`, not `_`, and
//!   not a keyword of any Rust edition 2015–2024, reserved ones included
//!   ([`RUST_KEYWORDS`]; `gen` is reserved from 2024). Raw identifiers
//!   (`r#type`) are not used because `self`, `Self`, `super` and `crate` have
//!   none.
//! - The model, parameter and size-preset names are lower case: they name a
//!   module, `Params` fields and `Params` constructors, which rustc wants in
//!   snake case (`-D warnings` would fail the user's build otherwise).
//! - Names may not shadow the emitted API in the namespace they land in:
//!   a point is not `ALL`, `index` or `name` ([`POINT_RESERVED`], items of the
//!   emitted `Point`); a size preset is not `preset`, `default` or a method of
//!   the traits `Params` derives ([`SIZE_RESERVED`]). Size presets must differ
//!   in CamelCase (`Size` variants), which validation checks where it reads them.
//! - A joint (actuated or fixed) is not named `ground`, the built-in body's
//!   name in `BODY_NAMES`.
//! - The URDF names are unique: links `base_link`, `body_<joint>` and one per
//!   point; joints named after each coordinate, each fixed joint and
//!   `<point>_frame` (`urdf_clash`).

/// Keywords of Rust editions 2015 to 2024: strict, reserved, and the 2018
/// (`async`, `await`, `dyn`, `try`) and 2024 (`gen`) additions. None can be an
/// identifier in every edition.
pub const RUST_KEYWORDS: &[&str] = &[
    "as", "break", "const", "continue", "crate", "else", "enum", "extern", "false", "fn", "for", "if", "impl", "in",
    "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "self", "Self", "static", "struct", "super",
    "trait", "true", "type", "unsafe", "use", "where", "while", "async", "await", "dyn", "abstract", "become", "box",
    "do", "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield", "try", "gen",
];

/// Names a point may not have: the associated items of the emitted `Point`.
pub const POINT_RESERVED: &[&str] = &["ALL", "index", "name"];

/// Names a size preset may not have: the emitted `Params` constructors' neighbours
/// (`Params::preset`, `Default::default`) and the methods of the traits
/// `Params` derives.
pub const SIZE_RESERVED: &[&str] = &["preset", "default", "clone", "clone_from", "eq", "ne", "fmt"];

/// The name of the ground body, which no joint may take.
pub const GROUND: &str = "ground";

/// Why `name` is not an identifier every edition accepts, if it is not.
pub(crate) fn identifier_problem(name: &str) -> Option<&'static str> {
    let shaped = name.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !shaped {
        Some("letters, digits and _, not starting with a digit")
    } else if name == "_" {
        Some("not `_` alone")
    } else if RUST_KEYWORDS.contains(&name) {
        Some("not a keyword of any Rust edition 2015–2024")
    } else {
        None
    }
}

/// One name the URDF export derives, with the key path of the layout name it comes from.
pub(super) struct UrdfName {
    /// The URDF element's name.
    pub(super) urdf: String,
    /// `link` or `joint`.
    pub(super) element: &'static str,
    /// The layout name it is derived from, and that name's key path (empty for a built-in).
    pub(super) source: String,
    /// See `source`.
    pub(super) path: String,
}

/// The first two URDF names of one element kind that coincide, in definition order.
pub(super) fn urdf_clash(names: &[UrdfName]) -> Option<(&UrdfName, &UrdfName)> {
    let mut seen: std::collections::BTreeMap<(&str, &str), &UrdfName> = std::collections::BTreeMap::new();
    for n in names {
        if let Some(first) = seen.get(&(n.element, n.urdf.as_str())) {
            return Some((first, n));
        }
        seen.insert((n.element, &n.urdf), n);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_keyword_is_refused_and_plain_names_pass() {
        for k in RUST_KEYWORDS {
            assert!(identifier_problem(k).is_some(), "{k}");
            // syn agrees that each is no plain identifier, except `gen` (reserved from 2024 on).
            assert!(*k == "gen" || syn::parse_str::<syn::Ident>(k).is_err(), "{k}");
        }
        for ok in ["theta1", "_x", "A", "l_arm", "union", "raw", "safe", "macro_rules", "r"] {
            assert_eq!(identifier_problem(ok), None, "{ok}");
        }
        for bad in ["", "_", "1a", "a-b", "é", "a b", "r#type"] {
            assert!(identifier_problem(bad).is_some(), "{bad:?}");
        }
    }
}
