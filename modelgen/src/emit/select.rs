//! Which functions a module has ([`EmitOptions::functions`](super::EmitOptions)):
//! all of them by default, or only the named ones and what they call, so that
//! a controller's firmware carries only the code it runs.
//!
//! The names are those of the catalog (`program::catalog`: every symbolic
//! function, e.g. `inverse_dynamics`, `mass_matrix`) and of the hand-written
//! functions built on them ([`HAND_WRITTEN`], each with the functions it
//! calls); a `_with_trig` twin is named by its plain function (both are
//! emitted) and may be named as such. The types, constants, `JointTrig`,
//! `Prepared` and the elementary functions are always emitted (and a layout's
//! named hybrid masks, `hybrid_dynamics_<name>`, with `hybrid_dynamics`); `Prepared`
//! holds only the parameter-only values the selected twins read. A struct a
//! function returns is emitted with it.

use crate::error::{Error, Result};
use crate::model::Model;
use crate::program::{catalog, WITH_TRIG_SUFFIX};
use std::collections::BTreeSet;

/// The hand-written functions of a module with mass data, each with the
/// functions it calls (emitted with it).
pub const HAND_WRITTEN: &[(&str, &[&str])] = &[
    ("solve_mass_matrix", &[]),
    ("forward_dynamics", &["mass_matrix_and_bias", "solve_mass_matrix"]),
    ("rigid_body_forward_dynamics", &["mass_matrix_and_rigid_bias", "solve_mass_matrix"]),
    ("step_rk4", &["forward_dynamics"]),
    ("step_semi_implicit", &["forward_dynamics"]),
    ("hybrid_dynamics", &["inverse_dynamics", "mass_matrix_and_bias", "solve_mass_matrix"]),
    // `solve_mass_matrix` for the `SingularMassMatrix` error it comes with.
    ("invert_mass_matrix", &["solve_mass_matrix"]),
    ("mass_matrix_inverse", &["mass_matrix", "invert_mass_matrix"]),
    (
        "rigid_body_forward_dynamics_derivatives",
        &["mass_matrix_and_rigid_bias", "rigid_body_torque_derivatives", "invert_mass_matrix"],
    ),
    ("forward_dynamics_derivatives", &["mass_matrix_and_bias", "inverse_dynamics_derivatives", "invert_mass_matrix"]),
    ("step_implicit", &["forward_dynamics_derivatives"]),
];

/// The functions a module has: every one, or a closed set of names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Selection(Option<BTreeSet<String>>);

impl Selection {
    /// Every function (the default).
    pub(crate) fn all() -> Selection {
        Selection(None)
    }

    /// Whether function `name` (a plain name, not a twin's) is emitted.
    pub(crate) fn has(&self, name: &str) -> bool {
        self.0.as_ref().is_none_or(|set| set.contains(name))
    }
}

/// Every function name `model`'s module can have, in emission order of the catalog, then the hand-written ones.
pub fn available(model: &Model) -> Vec<&'static str> {
    let mut names: Vec<&'static str> = catalog(model).iter().map(|f| f.name).collect();
    if !model.layout.inertias.is_empty() {
        names.extend(HAND_WRITTEN.iter().map(|(n, _)| *n));
    }
    names
}

/// The selection `names` asks for (all when `None`), closed under what the
/// hand-written functions call; an unknown name is [`Error::UnknownFunction`].
pub(crate) fn select(model: &Model, names: Option<&[String]>) -> Result<Selection> {
    let Some(names) = names else { return Ok(Selection::all()) };
    let known = available(model);
    let mut set = BTreeSet::new();
    let mut todo: Vec<String> = Vec::new();
    for name in names {
        let plain = name.strip_suffix(WITH_TRIG_SUFFIX).filter(|p| known.contains(p)).unwrap_or(name);
        if !known.contains(&plain) {
            let hint = match crate::error::closest(plain, known.iter().copied()) {
                Some(k) => format!("did you mean `{k}`?"),
                None if model.layout.inertias.is_empty() => "this layout has no mass data, so its module has no \
                    dynamics functions (see docs/layout.md, \"Dynamics data\"); otherwise name functions of the list above"
                    .into(),
                None => "name functions of the list above, separated by commas".into(),
            };
            return Err(Error::UnknownFunction {
                file: model.layout.file.clone(),
                name: name.clone(),
                known: known.join(", "),
                hint,
            });
        }
        todo.push(plain.to_string());
    }
    while let Some(name) = todo.pop() {
        if let Some((_, calls)) = HAND_WRITTEN.iter().find(|(n, _)| *n == name) {
            todo.extend(calls.iter().map(|c| c.to_string()));
        }
        set.insert(name);
    }
    Ok(Selection(Some(set)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::Layout;

    #[test]
    fn a_selection_closes_over_calls_and_names_the_unknown() {
        let model = Model::new(&Layout::default_layout());
        let names = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let s = select(&model, Some(&names(&["step_rk4", "mass_matrix_with_trig"]))).unwrap();
        for name in ["step_rk4", "forward_dynamics", "mass_matrix_and_bias", "solve_mass_matrix", "mass_matrix"] {
            assert!(s.has(name), "{name}");
        }
        assert!(!s.has("inverse_dynamics") && !s.has("regressor"));
        assert!(select(&model, None).unwrap().has("regressor"));
        let e = select(&model, Some(&names(&["inverse_dynamic"]))).unwrap_err().to_string();
        assert!(e.contains("no function `inverse_dynamic`"), "{e}");
        assert!(e.contains("did you mean `inverse_dynamics`?"), "{e}");
        assert!(e.contains("positions, velocities") && e.contains("hybrid_dynamics"), "lists the valid names: {e}");
    }
}
