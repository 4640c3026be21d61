//! Raw YAML → validated [`Layout`]: every check, each error at its key's place.

use super::checker::Checker;
use super::diagnostics::{describe, duplicate_what, read, shorten};
use super::expand::{expand, Expanded};
use super::limits::{Limits, MAX_MAGNITUDE};
use super::locate::{Locations, MAX_YAML_DEPTH};
use super::names;
use super::pexpr::ParamExpr;
use super::raw::RawLayout;
use super::*;
use crate::error::{Error, Site};
use serde_yaml::Value;
use std::collections::HashMap;

/// `text` without a leading UTF-8 byte-order mark, which some editors write and
/// YAML readers would take as part of the first key. Editors do not show it, so
/// columns on the first line are counted without it too.
pub(crate) fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// The limits that can be checked on the raw file, before expanding it.
fn check_counts(ctx: &Checker<'_>, raw: &RawLayout, limits: &Limits) -> Result<()> {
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
        ("hybrid", "named hybrid masks", raw.hybrid.len()),
        ("limbs", "limbs", raw.limbs.0.len()),
        ("branches", "branches", raw.branches.len()),
    ] {
        if count > limits.max_entries {
            return Err(Error::TooManyEntries { site: ctx.site(path), what, count, limit: limits.max_entries });
        }
    }
    // Every limb's modules are expanded once per branch using it.
    let uses = |name: &str| raw.branches.iter().filter(|b| b.limb == name).count();
    let modules = raw.chain.len() + raw.limbs.0.iter().map(|(n, l)| l.chain.len() * uses(n)).sum::<usize>();
    if modules > limits.max_modules {
        return Err(Error::TooManyModules { site: ctx.site("branches"), count: modules, limit: limits.max_modules });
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
    let mut ctx = Checker { file, at, parameter_names: Vec::new(), values: vec![Vec::new()], size_names: Vec::new() };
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
    if !raw.hybrid.is_empty() && expanded.inertias.is_empty() {
        return Err(ctx.invalid(
            "hybrid",
            "a layout with mass data (a named mask solves the dynamics)",
            "a layout without any `link_body`, `connector_body` or `bodies:`",
            "add mass properties (see docs/layout.md#dynamics-data), or remove `hybrid:`",
        ));
    }
    let hybrid_masks = hybrid_masks(&ctx, &raw, &expanded.coordinates)?;
    let grasp = match &raw.grasp {
        Some(g) => Some(super::grasp::grasp(&ctx, g, &expanded.points, expanded.end_point)?),
        None => None,
    };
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
        grasp,
        hybrid_masks,
    };
    Ok(layout.with_side(side))
}

/// The `hybrid:` list: unique snake-case names, known coordinates, each listed once.
fn hybrid_masks(ctx: &Checker<'_>, raw: &RawLayout, coordinates: &[Coordinate]) -> Result<Vec<HybridMask>> {
    let names: Vec<&str> = coordinates.iter().map(|c| c.name.as_str()).collect();
    let mut out: Vec<HybridMask> = Vec::new();
    for (k, m) in raw.hybrid.iter().enumerate() {
        let path = format!("hybrid[{k}]");
        ctx.snake_identifier(&format!("{path}.name"), &m.name, "mask", "the function `hybrid_dynamics_<name>`")?;
        // `hybrid_dynamics_with_trig` is the run-time mask's twin.
        ctx.not_reserved(
            &format!("{path}.name"),
            &m.name,
            "mask",
            &["with_trig"],
            "the emitted `hybrid_dynamics_with_trig`",
        )?;
        if let Some(first) = out.iter().position(|o| o.name == m.name) {
            return Err(Error::Duplicate {
                site: ctx.site(&format!("{path}.name")),
                what: "hybrid mask",
                name: m.name.clone(),
                first_line: ctx.site(&format!("hybrid[{first}].name")).line,
            });
        }
        let mut torque = vec![false; coordinates.len()];
        for (j, c) in m.torque_joints.iter().enumerate() {
            let cpath = format!("{path}.torque_joints[{j}]");
            let Some(i) = names.iter().position(|n| *n == c.as_str()) else {
                return Err(ctx.unknown(&cpath, "coordinate", c, &names));
            };
            if torque[i] {
                let first = m.torque_joints.iter().position(|x| x == c).unwrap_or(0);
                return Err(Error::Duplicate {
                    site: ctx.site(&cpath),
                    what: "torque joint",
                    name: c.clone(),
                    first_line: ctx.site(&format!("{path}.torque_joints[{first}]")).line,
                });
            }
            torque[i] = true;
        }
        out.push(HybridMask { name: m.name.clone(), doc: m.doc.clone(), torque });
    }
    Ok(out)
}

/// Every URDF link and joint name derived from the layout's names is unique
/// (see [`super::names`]); the error names the later of two that coincide.
fn check_urdf_names(ctx: &Checker<'_>, e: &Expanded) -> Result<()> {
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

fn sizes(ctx: &Checker<'_>, raw: &RawLayout) -> Result<Vec<SizePreset>> {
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

fn parameters(ctx: &Checker<'_>, raw: &RawLayout, sizes: &[SizePreset]) -> Result<Vec<Parameter>> {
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
