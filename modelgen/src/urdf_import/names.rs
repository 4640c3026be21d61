//! URDF names → names the layout's policy accepts (`crate::layout::names`),
//! deterministically: every character outside `[A-Za-z0-9_]` becomes `_`, a
//! leading digit gets an `n` before it, lower case where the policy wants it
//! (model and parameters), a Rust keyword gets a trailing `_`, and a reserved
//! name or one already given in the same namespace gets `_2`, `_3`, …
//! (first come, first served, in the order the importer asks: document order).

use crate::layout::names::{identifier_problem, GROUND, POINT_RESERVED};
use std::collections::BTreeSet;

/// `raw` made an identifier, lower-cased when `lower`.
pub(super) fn sanitize(raw: &str, lower: bool) -> String {
    let mut s: String = raw
        .chars()
        .take(64)
        .map(|c| if c.is_ascii_alphanumeric() || c == '_' { c } else { '_' })
        .map(|c| if lower { c.to_ascii_lowercase() } else { c })
        .collect();
    if s.is_empty() || s == "_" {
        s = "n_".into();
    }
    if s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, 'n');
    }
    if identifier_problem(&s).is_some() {
        s.push('_');
    }
    debug_assert!(identifier_problem(&s).is_none(), "{s}");
    s
}

/// One namespace of unique names.
#[derive(Debug, Default)]
pub(super) struct Namer {
    used: BTreeSet<String>,
    lower: bool,
}

impl Namer {
    /// A namespace whose names are lower case when `lower`.
    pub(super) fn new(lower: bool) -> Namer {
        Namer { used: BTreeSet::new(), lower }
    }

    /// Marks `name` as taken (a reserved or built-in name).
    pub(super) fn reserve(&mut self, name: &str) {
        self.used.insert(name.to_string());
    }

    /// A fresh name from `raw`, taken from now on.
    pub(super) fn fresh(&mut self, raw: &str) -> String {
        let base = sanitize(raw, self.lower);
        let mut name = base.clone();
        let mut k = 2;
        while self.used.contains(&name) {
            name = format!("{base}_{k}");
            k += 1;
        }
        self.used.insert(name.clone());
        name
    }
}

/// The namespace of points (URDF links): the items of the emitted `Point`,
/// the ground body's name and the URDF export's `base_link` are reserved.
pub(super) fn points() -> Namer {
    let mut n = Namer::new(false);
    for r in POINT_RESERVED.iter().chain(&[GROUND, "base_link"]) {
        n.reserve(r);
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_the_policy_and_stay_unique() {
        assert_eq!(sanitize("panda_joint1", false), "panda_joint1");
        assert_eq!(sanitize("base_link-base_fixed_joint", false), "base_link_base_fixed_joint");
        assert_eq!(sanitize("1st", false), "n1st");
        assert_eq!(sanitize("type", false), "type_");
        assert_eq!(sanitize("", false), "n_");
        assert_eq!(sanitize("Élan", true), "_lan");
        let mut p = points();
        assert_eq!(p.fresh("base_link"), "base_link_2");
        assert_eq!(p.fresh("a.b"), "a_b");
        assert_eq!(p.fresh("a-b"), "a_b_2");
        assert_eq!(p.fresh("name"), "name_2");
    }
}
