//! [`Layout::with_identified`]: a layout with an identified file's values in
//! place of its own (see the module docs of [`crate::identified`] for what
//! each [`Only`] replaces).
//!
//! A moving body's *group* is the body a revolute or prismatic joint creates
//! and every body welded to it by fixed joints (their frames are parallel, so
//! a welded body's origin is the sum of the fixed joints' origins from the
//! moving body's). [`groups`] gives the root of each body's group; an inertia
//! is replaced when its body's root is a moving body and its
//! [`InertiaSource`] is one the mode replaces.

use super::{yaml, Identified, Only};
use crate::error::{closest, Error, Result, Site};
use crate::layout::locate::Locations;
use crate::layout::{Inertia, InertiaSource, JointKind, Layout, Limits, ParamExpr};
use std::collections::HashMap;
use std::path::Path;

/// The root of each body's rigid group: the moving body whose fixed
/// descendants it is among (itself for a moving body), 0 for the ground's.
pub(crate) fn groups(layout: &Layout) -> Vec<usize> {
    let mut root = vec![0; layout.bodies()];
    for (j, joint) in layout.joints.iter().enumerate() {
        root[j + 1] = match joint.kind {
            JointKind::Fixed => root[joint.parent],
            _ => j + 1,
        };
    }
    root
}

/// Whether an inertia of `source` is replaced in mode `only`.
pub(crate) fn replaced(only: Only, source: InertiaSource) -> bool {
    match only {
        Only::All => true,
        Only::Robot => source == InertiaSource::Module,
        Only::Patient => source == InertiaSource::Body,
    }
}

impl Layout {
    /// This layout with `identified`'s values in place of its own; `file`
    /// names the identified file in errors, whose lines and columns are those
    /// of [`Identified::to_yaml`] (the file as `modelgen identify` writes it).
    /// Use [`Layout::with_identified_file`] for a file as it is on disk.
    pub fn with_identified(&self, identified: &Identified, file: &str) -> Result<Layout> {
        let at = Locations::index(&identified.to_yaml());
        apply(self, identified, file, &at, None)
    }

    /// Reads the identified file at `path` (named `shown` in errors, within
    /// `limits`) and applies it as [`Layout::with_identified`] does, every
    /// error at its line and column in that file.
    pub fn with_identified_file(&self, path: &Path, shown: &str, limits: &Limits) -> Result<Layout> {
        apply_file(self, path, shown, limits, None)
    }
}

/// [`Layout::with_identified_file`] for a request that then folds size
/// preset `fold`: another size than the identified one is refused.
pub(crate) fn apply_file(
    layout: &Layout,
    path: &Path,
    shown: &str,
    limits: &Limits,
    fold: Option<&str>,
) -> Result<Layout> {
    let (identified, at) = yaml::load(path, shown, limits)?;
    apply(layout, &identified, shown, &at, fold.and_then(|f| layout.size(f)))
}

/// A did-you-mean hint among `known`, or `otherwise`.
pub(super) fn guess(name: &str, known: &[&str], otherwise: &str) -> String {
    match closest(name, known.iter().copied()) {
        Some(k) => format!("did you mean `{k}`?"),
        None => otherwise.to_string(),
    }
}

/// Checks `id` against `layout` (and the size preset to fold next, if any)
/// and replaces the values (see [`Layout::with_identified`]).
fn apply(layout: &Layout, id: &Identified, file: &str, at: &Locations, fold: Option<usize>) -> Result<Layout> {
    let site = |path: &str| {
        let (line, column) = at.find(path);
        Site { file: file.to_string(), line, column, path: path.to_string() }
    };
    if id.layout != layout.name {
        return Err(Error::IdentifiedLayout {
            site: site("identified.layout"),
            found: id.layout.clone(),
            layout: layout.name.clone(),
            layout_file: layout.file.clone(),
        });
    }
    if id.side != layout.side {
        let word = |s| if s == crate::Side::Left { "left" } else { "right" };
        return Err(Error::IdentifiedSide {
            site: site("identified.side"),
            found: word(id.side),
            building: word(layout.side),
        });
    }
    let size_names: Vec<&str> = layout.sizes.iter().map(|s| s.name.as_str()).collect();
    let Some(size) = layout.size(&id.size) else {
        return Err(Error::Unknown {
            site: site("identified.size"),
            what: "size preset",
            name: id.size.clone(),
            known: size_names.join(", "),
            hint: guess(&id.size, &size_names, "write the size preset the identification used"),
        });
    };
    if let Some(folded) = fold.or(layout.folded) {
        if folded != size {
            return Err(Error::IdentifiedFoldSize {
                site: site("identified.size"),
                size: id.size.clone(),
                fold: layout.sizes[folded].name.clone(),
            });
        }
    }
    let root = groups(layout);
    let joint_names: Vec<&str> = layout.joints.iter().map(|j| j.name.as_str()).collect();
    let root_name = |body: usize| if body == 0 { "ground".to_string() } else { layout.joints[body - 1].name.clone() };
    let moving: Vec<usize> = (1..layout.bodies()).filter(|&b| root[b] == b).collect();
    let moving_names: Vec<&str> = moving.iter().map(|&b| joint_names[b - 1]).collect();

    // Bodies: one entry per moving body.
    let mut entry_of: HashMap<usize, usize> = HashMap::new();
    for (k, b) in id.bodies.iter().enumerate() {
        let path = format!("bodies[{k}].joint");
        let Some(j) = joint_names.iter().position(|n| *n == b.joint) else {
            return Err(Error::Unknown {
                site: site(&path),
                what: "joint",
                name: b.joint.clone(),
                known: moving_names.join(", "),
                hint: guess(&b.joint, &moving_names, "name the joint (revolute or prismatic) that creates the body"),
            });
        };
        if layout.joints[j].kind == JointKind::Fixed {
            return Err(Error::IdentifiedFixedJoint {
                site: site(&path),
                joint: b.joint.clone(),
                root: root_name(root[j + 1]),
            });
        }
        if let Some(first) = entry_of.insert(j + 1, k) {
            return Err(Error::Duplicate {
                site: site(&path),
                what: "body entry",
                name: b.joint.clone(),
                first_line: site(&format!("bodies[{first}].joint")).line,
            });
        }
    }
    // Every moving body needs an entry; with `only: patient`, every one that
    // carries a `bodies:` entry (on the others nothing is replaced).
    let carries_patient =
        |b: usize| layout.inertias.iter().any(|i| root[i.body] == b && i.source == InertiaSource::Body);
    let needed = |b: &&usize| id.only != Only::Patient || carries_patient(**b);
    if let Some(&b) = moving.iter().filter(needed).find(|b| !entry_of.contains_key(b)) {
        return Err(Error::IdentifiedMissing {
            site: site("bodies"),
            what: "moving body",
            name: joint_names[b - 1].to_string(),
            hint: match id.only {
                Only::Patient => format!(
                    "a `bodies:` entry of the layout is on it: add `- {{ joint: {}, mass: …, com: […], inertia: […] }}`, the patient's share",
                    joint_names[b - 1]
                ),
                _ => format!(
                    "add `- {{ joint: {}, mass: …, com: […], inertia: […] }}` (zeros when the group has nothing of this kind)",
                    joint_names[b - 1]
                ),
            },
        });
    }
    let mut out = layout.clone();
    // The values hold at that size's lengths: it is the default from now on.
    out.default_size = size;
    let what = layout.doc.trim_end().trim_end_matches('.');
    out.doc = format!(
        "{what}, with the parameters identified in `{file}` (`only: {}` at size `{}`)",
        id.only.as_str(),
        id.size
    );
    out.inertias.retain(|i| root[i.body] == 0 || !replaced(id.only, i.source));
    let number = ParamExpr::Number;
    for &b in &moving {
        let Some(&k) = entry_of.get(&b) else { continue };
        let e = &id.bodies[k];
        if e.mass == 0.0 && e.com.iter().chain(&e.inertia).all(|&v| v == 0.0) {
            continue;
        }
        let (suffix, source) = match id.only {
            Only::All => ("identified", InertiaSource::Identified),
            Only::Robot => ("identified_robot", InertiaSource::Module),
            Only::Patient => ("identified_patient", InertiaSource::Body),
        };
        out.inertias.push(Inertia {
            name: format!("{}.{suffix}", e.joint),
            body: b,
            mass: number(e.mass),
            com: e.com.map(number),
            inertia: e.inertia.map(number),
            source,
        });
    }

    // Friction: every joint with friction and every contact, unless only the patient was identified.
    if id.only == Only::Patient {
        for (key, count) in [
            ("joint_friction", id.joint_friction.len()),
            ("skin_friction", id.skin_friction.len()),
            ("motors", id.motors.len()),
        ] {
            if count > 0 {
                return Err(Error::IdentifiedFrictionForPatient { site: site(&format!("{key}[0]")), key });
            }
        }
        return Ok(out);
    }
    let with_friction: Vec<&str> =
        layout.joints.iter().filter(|j| j.friction.is_some()).map(|j| j.name.as_str()).collect();
    let mut seen: HashMap<usize, usize> = HashMap::new();
    for (k, f) in id.joint_friction.iter().enumerate() {
        let path = format!("joint_friction[{k}].joint");
        let Some(j) = joint_names.iter().position(|n| *n == f.joint) else {
            return Err(Error::Unknown {
                site: site(&path),
                what: "joint",
                name: f.joint.clone(),
                known: with_friction.join(", "),
                hint: guess(&f.joint, &with_friction, "name a joint whose module has `friction:`"),
            });
        };
        let joint = &mut out.joints[j];
        if joint.kind == JointKind::Fixed {
            return Err(Error::IdentifiedFixedJoint {
                site: site(&path),
                joint: f.joint.clone(),
                root: root_name(root[j + 1]),
            });
        }
        let Some(friction) = &mut joint.friction else {
            return Err(Error::IdentifiedNoFriction { site: site(&path), joint: f.joint.clone() });
        };
        if let Some(first) = seen.insert(j, k) {
            return Err(Error::Duplicate {
                site: site(&path),
                what: "friction entry",
                name: f.joint.clone(),
                first_line: site(&format!("joint_friction[{first}].joint")).line,
            });
        }
        friction.viscous = number(f.viscous);
        friction.coulomb = number(f.coulomb);
    }
    if let Some(name) = with_friction.iter().find(|n| !id.joint_friction.iter().any(|f| f.joint == **n)) {
        return Err(Error::IdentifiedMissing {
            site: site("joint_friction"),
            what: "joint with friction",
            name: name.to_string(),
            hint: format!("add `- {{ joint: {name}, viscous: …, coulomb: … }}`"),
        });
    }
    let point_name = |c: &crate::layout::Contact| layout.points[c.point].name.as_str();
    let contact_names: Vec<&str> = layout.contacts.iter().map(point_name).collect();
    let mut used = vec![false; layout.contacts.len()];
    for (k, s) in id.skin_friction.iter().enumerate() {
        let path = format!("skin_friction[{k}].point");
        if layout.point(&s.point).is_none() {
            return Err(Error::Unknown {
                site: site(&path),
                what: "skin contact point",
                name: s.point.clone(),
                known: contact_names.join(", "),
                hint: guess(&s.point, &contact_names, "name the point of one of the layout's `contacts:`"),
            });
        }
        // Entries match the contacts at a point in order (a point may have several).
        let Some(c) = (0..used.len()).find(|&c| !used[c] && contact_names[c] == s.point) else {
            return Err(match contact_names.contains(&s.point.as_str()) {
                true => Error::Duplicate {
                    site: site(&path),
                    what: "skin-friction entry",
                    name: s.point.clone(),
                    first_line: site(&format!(
                        "skin_friction[{}].point",
                        id.skin_friction.iter().position(|t| t.point == s.point).unwrap_or(k)
                    ))
                    .line,
                },
                false => Error::IdentifiedNoContact { site: site(&path), point: s.point.clone() },
            });
        };
        used[c] = true;
        out.contacts[c].viscous = number(s.viscous);
        out.contacts[c].coulomb = number(s.coulomb);
    }
    if let Some(c) = used.iter().position(|u| !u) {
        let name = contact_names[c];
        return Err(Error::IdentifiedMissing {
            site: site("skin_friction"),
            what: "skin contact",
            name: name.to_string(),
            hint: format!("add `- {{ point: {name}, viscous: …, coulomb: … }}`"),
        });
    }
    super::apply_motors::apply(&mut out, id, &site)?;
    Ok(out)
}
