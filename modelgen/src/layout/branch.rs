//! Trees: modules that hang from a named point, and limbs written once and
//! instanced on several branches.
//!
//! A module list (the layout's `chain`, or a limb's) expands in order; each
//! module's joint sits at the end of the previous module's connector, unless
//! the module names a `parent:` point defined above it, where its joint then
//! sits (on that point's body, at that point's offset plus the module's
//! `base:`, in that body's frame). Several modules naming one point are
//! several chains from one body.
//!
//! A limb (`limbs: { arm: { chain, end, points, bodies } }`) is a module list
//! written once for the layout's `written_for` side. Each entry of `branches:`
//! instances one limb: its first joint hangs from the branch's `parent` point
//! plus `base` (in the parent body's frame), every name of the limb gets the
//! branch's `suffix` (`A` → `A_left`, `theta1` → `theta1_left`; a default `q<k>`
//! coordinate name is already unique), and a branch whose `side` differs from
//! `written_for` is the mirror image: its joints, points and bodies are
//! reflected in the plane normal to `lateral_axis` exactly as a whole layout is
//! by [`Layout::with_side`] (vectors `v → S v`, revolute axes `a → −S a`),
//! `base` included, the parent point's offset not (it belongs to the trunk).
//!
//! Bodies are numbered in the order the joints are expanded (chain, then each
//! branch in order), so every parent body comes before its children, which is
//! all the model passes assume (they follow `Joint::parent`).

use super::checker::Checker;
use super::expand::{add3, extra_bodies, extra_points, module, zero3, Expanded};
use super::pexpr::ParamExpr;
use super::raw::{RawLayout, RawLimb, RawModule};
use super::*;
use crate::error::Error;

/// One module list being expanded.
pub(super) struct List<'a> {
    /// Its modules.
    pub(super) modules: &'a [RawModule],
    /// Its key path (`chain`, `limbs.arm.chain`).
    pub(super) path: String,
    /// Appended to each of its names.
    pub(super) suffix: &'a str,
    /// Index of its first point in `Expanded::points`: a `parent:` inside it
    /// names one of its own points (a limb's), or any point (the chain's).
    pub(super) first_point: usize,
}

/// `module` with its names renamed by `suffix`.
fn renamed(m: &RawModule, suffix: &str) -> RawModule {
    if suffix.is_empty() {
        return m.clone();
    }
    let mut m = m.clone();
    m.joint = format!("{}{suffix}", m.joint);
    m.fixed = m.fixed.map(|f| format!("{f}{suffix}"));
    m.coordinate = m.coordinate.map(|c| format!("{c}{suffix}"));
    m.parent = m.parent.map(|p| format!("{p}{suffix}"));
    m
}

/// Expands `list` into `out`, its first module hanging from `body` at
/// `pending` (an offset in that body's frame). Returns the body and offset of
/// the end of the last module's connector.
pub(super) fn expand_list(
    ctx: &Checker<'_>,
    raw: &RawLayout,
    out: &mut Expanded,
    list: &List<'_>,
    mut body: usize,
    mut pending: [ParamExpr; 3],
) -> Result<(usize, [ParamExpr; 3])> {
    let types: Vec<&str> = raw.module_types.0.iter().map(|(k, _)| k.as_str()).collect();
    for (k, written) in list.modules.iter().enumerate() {
        let path = format!("{}[{k}]", list.path);
        let Some((_, ty)) = raw.module_types.0.iter().find(|(n, _)| *n == written.module) else {
            return Err(ctx.unknown(&format!("{path}.module"), "module type", &written.module, &types));
        };
        if let Some(parent) = &written.parent {
            if k == 0 && list.first_point > 0 {
                return Err(ctx.invalid(
                    &format!("{path}.parent"),
                    "no `parent:` on a limb's first module (it hangs from its branch's `parent`)",
                    format!("`parent: {parent}`"),
                    "remove `parent:` here and set it (and `base:`) on each entry of `branches:`",
                ));
            }
            let name = format!("{parent}{}", list.suffix);
            match out.points[list.first_point..].iter().position(|p| p.name == name) {
                Some(i) => {
                    let point = &out.points[list.first_point + i];
                    body = point.body;
                    pending = match &written.base {
                        Some(v) => add3(point.offset.clone(), ctx.vector(&format!("{path}.base"), v)?),
                        None => point.offset.clone(),
                    };
                }
                None => return Err(missing_parent(ctx, raw, out, list, k, parent)),
            }
        }
        if written.base.is_some() && written.parent.is_none() {
            return Err(ctx.invalid(
                &format!("{path}.base"),
                "`base:` only beside `parent:` (the offset from the parent point to the joint)",
                "`base:` without `parent:`",
                "add `parent: <point>`, or put the offset in the previous module's `connector:`",
            ));
        }
        let m = renamed(written, list.suffix);
        body = module(ctx, out, &path, &m, ty, body, &mut pending)?;
    }
    Ok((body, pending))
}

/// The module of `modules` that defines point `name` (as `joint` or `fixed`).
fn defined_by(modules: &[RawModule], name: &str) -> Option<usize> {
    modules.iter().position(|m| m.joint == name || m.fixed.as_deref() == Some(name))
}

/// The error for module `k` of `list`, whose `parent` is not a point defined above it.
fn missing_parent(
    ctx: &Checker<'_>,
    raw: &RawLayout,
    out: &Expanded,
    list: &List<'_>,
    k: usize,
    parent: &str,
) -> Error {
    let path = format!("{}[{k}]", list.path);
    let site = ctx.site(&format!("{path}.parent"));
    let modules = list.modules;
    if defined_by(&modules[k..=k], parent).is_some() {
        return Error::ParentIsSelf { site, what: "module", name: parent.into() };
    }
    if let Some(j) = defined_by(modules, parent).filter(|&j| j > k) {
        // Module `j` hangs from the previous module or from its own parent:
        // follow that up; reaching `k` again is a loop.
        let mut walk = vec![k, j];
        let mut at = j;
        while walk.len() <= modules.len() + 1 {
            let up = match &modules[at].parent {
                Some(p) => defined_by(modules, p),
                None => at.checked_sub(1),
            };
            match up {
                Some(u) if u == k => {
                    walk.push(k);
                    let names: Vec<String> = walk.iter().map(|i| format!("{}[{i}]", list.path)).collect();
                    return Error::ParentCycle {
                        site,
                        cycle: format!("{} (each hangs from the next)", names.join(" → ")),
                    };
                }
                Some(u) => {
                    walk.push(u);
                    at = u;
                }
                None => break,
            }
        }
        let defined_at = format!("{}[{j}]", list.path);
        let line = ctx.site(&defined_at).line;
        return Error::ParentDefinedLater {
            site,
            name: parent.into(),
            defined_at,
            line,
            hint: format!("move this module below `{}[{j}]`, or hang it from a point above it", list.path),
        };
    }
    // Points placed after the module lists: the end point, extra points, branches.
    let (end, points) = if list.first_point == 0 {
        (raw.end.as_deref(), raw.points.as_slice())
    } else {
        let limb = limb_at(raw, &list.path);
        (limb.and_then(|l| l.end.as_deref()), limb.map_or(&[][..], |l| l.points.as_slice()))
    };
    let base = list.path.trim_end_matches(".chain").trim_end_matches("chain");
    let prefix = if base.is_empty() { String::new() } else { format!("{base}.") };
    let later = |defined_at: String, hint: &str| {
        let line = ctx.site(&defined_at).line;
        Error::ParentDefinedLater { site: site.clone(), name: parent.into(), defined_at, line, hint: hint.into() }
    };
    if end == Some(parent) {
        return later(
            format!("{prefix}end"),
            "the `end` point is placed after every module: hang the module from a joint or fixed point above it",
        );
    }
    if let Some(i) = points.iter().position(|p| p.name == parent) {
        return later(
            format!("{prefix}points[{i}].name"),
            "extra `points:` are placed after the modules: hang the module from a joint or fixed point (give the module above a `fixed:` point where it should hang)",
        );
    }
    if list.first_point == 0 {
        if let Some(b) = raw.branches.iter().position(|b| limb_names(raw, b).iter().any(|n| n == parent)) {
            return later(
                format!("branches[{b}]"),
                "the branches are placed after the chain: hang the module from a point of the chain, or put it in a limb",
            );
        }
    }
    let known: Vec<String> =
        out.points[list.first_point..].iter().map(|q| q.name[..q.name.len() - list.suffix.len()].to_string()).collect();
    let known: Vec<&str> = known.iter().map(String::as_str).collect();
    ctx.unknown(&format!("{path}.parent"), "parent point", parent, &known)
}

/// The limb whose chain is at `path` (`limbs.<name>.chain`).
fn limb_at<'a>(raw: &'a RawLayout, path: &str) -> Option<&'a RawLimb> {
    let name = path.strip_prefix("limbs.")?.strip_suffix(".chain")?;
    raw.limbs.0.iter().find(|(n, _)| n == name).map(|(_, l)| l)
}

/// Every point name branch `b` defines, renamed by its suffix.
fn limb_names(raw: &RawLayout, b: &super::raw::RawBranch) -> Vec<String> {
    let Some((_, limb)) = raw.limbs.0.iter().find(|(n, _)| *n == b.limb) else { return Vec::new() };
    let s = &b.suffix;
    let mut names = Vec::new();
    for m in &limb.chain {
        names.push(format!("{}{s}", m.joint));
        names.extend(m.fixed.iter().map(|f| format!("{f}{s}")));
    }
    names.extend(limb.end.iter().map(|e| format!("{e}{s}")));
    names.extend(limb.points.iter().map(|p| format!("{}{s}", p.name)));
    names
}

/// Expands every entry of `branches:` in order, then checks that each limb is used.
pub(super) fn branches(ctx: &Checker<'_>, raw: &RawLayout, out: &mut Expanded) -> Result<()> {
    let limbs: Vec<&str> = raw.limbs.0.iter().map(|(k, _)| k.as_str()).collect();
    let written_for = raw.written_for.as_deref().unwrap_or("right");
    let lateral = ["x", "y", "z"].iter().position(|a| Some(*a) == raw.lateral_axis.as_deref()).unwrap_or(1);
    for (name, limb) in &raw.limbs.0 {
        let path = format!("limbs.{name}");
        ctx.identifier(&path, name, "limb")?;
        if limb.chain.is_empty() {
            return Err(ctx.invalid(
                &format!("{path}.chain"),
                "at least one module",
                "an empty list",
                "list the limb's modules from its root outwards, as in `chain:`",
            ));
        }
        if raw.branches.iter().all(|b| b.limb != *name) {
            return Err(Error::UnusedLimb { site: ctx.site(&path), name: name.clone() });
        }
    }
    for (b, branch) in raw.branches.iter().enumerate() {
        let path = format!("branches[{b}]");
        let Some((_, limb)) = raw.limbs.0.iter().find(|(n, _)| *n == branch.limb) else {
            return Err(ctx.unknown(&format!("{path}.limb"), "limb", &branch.limb, &limbs));
        };
        if let Some(c) = raw.branches[..b].iter().position(|c| c.limb == branch.limb && c.suffix == branch.suffix) {
            return Err(Error::Duplicate {
                site: ctx.site(&format!("{path}.suffix")),
                what: "branch suffix (of one limb)",
                name: branch.suffix.clone(),
                first_line: ctx.site(&format!("branches[{c}].suffix")).line,
            });
        }
        let side = branch.side.as_deref().unwrap_or(written_for);
        if side != "left" && side != "right" {
            return Err(ctx.invalid(
                &format!("{path}.side"),
                "one of left, right",
                format!("`{side}`"),
                "write `side: left` or `side: right` (the side `written_for` is built as written, the other mirrored)",
            ));
        }
        let Some(on) = out.points.iter().position(|p| p.name == branch.parent) else {
            return Err(missing_branch_parent(ctx, raw, out, b));
        };
        let parent = out.points[on].clone();
        let base = match &branch.base {
            Some(v) => ctx.vector(&format!("{path}.base"), v)?,
            None => zero3(),
        };
        let (joints, points, inertias) = (out.joints.len(), out.points.len(), out.inertias.len());
        let lpath = format!("limbs.{}", branch.limb);
        let list =
            List { modules: &limb.chain, path: format!("{lpath}.chain"), suffix: &branch.suffix, first_point: points };
        let (body, pending) = expand_list(ctx, raw, out, &list, parent.body, base)?;
        if let Some(end) = &limb.end {
            out.name_point(ctx, &format!("{lpath}.end"), &format!("{end}{}", branch.suffix), body, pending)?;
        }
        extra_points(ctx, out, &limb.points, &format!("{lpath}.points"), &branch.suffix, points)?;
        extra_bodies(ctx, out, &limb.bodies, &format!("{lpath}.bodies"), &branch.suffix, points)?;
        if side != written_for {
            out.joints[joints..].iter_mut().for_each(|j| mirror_joint(j, lateral));
            out.points[points..].iter_mut().for_each(|p| mirror_vector(&mut p.offset, lateral));
            out.inertias[inertias..].iter_mut().for_each(|i| mirror_inertia(i, lateral));
        }
        let first = &mut out.joints[joints];
        first.origin = add3(parent.offset, std::mem::replace(&mut first.origin, zero3()));
    }
    Ok(())
}

/// The error for branch `b`, whose `parent` is not a point defined above it.
fn missing_branch_parent(ctx: &Checker<'_>, raw: &RawLayout, out: &Expanded, b: usize) -> Error {
    let branch = &raw.branches[b];
    let site = ctx.site(&format!("branches[{b}].parent"));
    let parent = branch.parent.as_str();
    let defining = |name: &str| raw.branches.iter().position(|c| limb_names(raw, c).iter().any(|n| n == name));
    if limb_names(raw, branch).iter().any(|n| n == parent) {
        return Error::ParentIsSelf { site, what: "branch", name: parent.into() };
    }
    if let Some(c) = defining(parent).filter(|&c| c > b) {
        let mut walk = vec![b, c];
        let mut at = c;
        while walk.len() <= raw.branches.len() + 1 {
            match defining(&raw.branches[at].parent) {
                Some(u) if u == b => {
                    walk.push(b);
                    let names: Vec<String> = walk.iter().map(|i| format!("branches[{i}]")).collect();
                    return Error::ParentCycle {
                        site,
                        cycle: format!("{} (each hangs from the next)", names.join(" → ")),
                    };
                }
                Some(u) if u != at => {
                    walk.push(u);
                    at = u;
                }
                _ => break,
            }
        }
        let defined_at = format!("branches[{c}]");
        let line = ctx.site(&defined_at).line;
        return Error::ParentDefinedLater {
            site,
            name: parent.into(),
            defined_at,
            line,
            hint: format!("move this branch below `branches[{c}]`, which defines `{parent}`"),
        };
    }
    if let Some(i) = raw.points.iter().position(|p| p.name == parent) {
        let defined_at = format!("points[{i}].name");
        let line = ctx.site(&defined_at).line;
        return Error::ParentDefinedLater {
            site,
            name: parent.into(),
            defined_at,
            line,
            hint: "extra `points:` are placed after the branches: hang the branch from a joint or fixed point, and put the offset in the branch's `base:`".into(),
        };
    }
    let known: Vec<&str> = out.points.iter().map(|p| p.name.as_str()).collect();
    ctx.unknown(&format!("branches[{b}].parent"), "parent point", parent, &known)
}
