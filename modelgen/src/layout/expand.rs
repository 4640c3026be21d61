//! Chain expansion: each module instance of the layout's `chain` → its
//! actuated joint, its fixed joint and connector, its points and mass items,
//! with offsets accumulated from the previous module (see the `layout` docs).

use super::branch;
use super::checker::Checker;
use super::names;
use super::pexpr::ParamExpr;
use super::raw::{RawBody, RawFriction, RawKind, RawLayout, RawModule, RawModuleType, Scalar};
use super::*;
use crate::error::Error;
use std::collections::HashMap;

#[derive(Default)]
pub(super) struct Expanded {
    pub(super) joints: Vec<Joint>,
    pub(super) coordinates: Vec<Coordinate>,
    pub(super) points: Vec<Point>,
    /// Name → (line of first definition).
    pub(super) names: HashMap<String, usize>,
    /// Key path of each point's name, in `points` order.
    pub(super) point_paths: Vec<String>,
    /// Key path of each coordinate's name (its module's, for a default name).
    pub(super) coordinate_paths: Vec<String>,
    pub(super) coordinate_names: HashMap<String, usize>,
    pub(super) end_point: usize,
    pub(super) inertias: Vec<Inertia>,
    /// Key path of each inertia, for errors found when checking its values.
    pub(super) inertia_paths: Vec<String>,
}

impl Expanded {
    pub(super) fn name_point(
        &mut self,
        ctx: &Checker<'_>,
        path: &str,
        name: &str,
        body: usize,
        offset: [ParamExpr; 3],
    ) -> Result<()> {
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

pub(super) fn zero3() -> [ParamExpr; 3] {
    [ParamExpr::Number(0.0), ParamExpr::Number(0.0), ParamExpr::Number(0.0)]
}

pub(super) fn add3(a: [ParamExpr; 3], b: [ParamExpr; 3]) -> [ParamExpr; 3] {
    let add = |x: ParamExpr, y: ParamExpr| match (&x, &y) {
        (ParamExpr::Number(p), _) if *p == 0.0 => y,
        (_, ParamExpr::Number(q)) if *q == 0.0 => x,
        _ => ParamExpr::Add(Box::new(x), Box::new(y)),
    };
    let [a0, a1, a2] = a;
    let [b0, b1, b2] = b;
    [add(a0, b0), add(a1, b1), add(a2, b2)]
}

pub(super) fn expand(ctx: &Checker<'_>, raw: &RawLayout) -> Result<Expanded> {
    let mut out = Expanded::default();
    let origin = raw.origin.clone().unwrap_or_else(|| "O".into());
    out.name_point(ctx, "origin", &origin, 0, zero3())?;
    let pending = match &raw.base {
        Some(b) => ctx.vector("base", b)?,
        None => zero3(),
    };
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
    let chain = branch::List { modules: &raw.chain, path: "chain".into(), suffix: "", first_point: 0 };
    let (body, pending) = branch::expand_list(ctx, raw, &mut out, &chain, 0, pending)?;
    if let Some(end) = &raw.end {
        out.name_point(ctx, "end", end, body, pending)?;
    }
    out.end_point = out.points.len() - 1;
    branch::branches(ctx, raw, &mut out)?;
    extra_points(ctx, &mut out, &raw.points, "points", "", 0)?;
    extra_bodies(ctx, &mut out, &raw.bodies, "bodies", "", 0)?;
    if let Some(name) = &raw.end_effector {
        let Some(i) = out.points.iter().position(|p| &p.name == name) else {
            let known: Vec<&str> = out.points.iter().map(|p| p.name.as_str()).collect();
            return Err(ctx.unknown("end_effector", "point", name, &known));
        };
        out.end_point = i;
    }
    Ok(out)
}

/// The points `on` which an extra point or body may sit: those from
/// `first` on, renamed by `suffix` (a limb's own, or all of them).
fn find_on(ctx: &Checker<'_>, out: &Expanded, path: &str, on: &str, suffix: &str, first: usize) -> Result<usize> {
    let name = format!("{on}{suffix}");
    match out.points[first..].iter().position(|q| q.name == name) {
        Some(i) => Ok(first + i),
        None => {
            let known: Vec<String> =
                out.points[first..].iter().map(|q| q.name[..q.name.len() - suffix.len()].to_string()).collect();
            let known: Vec<&str> = known.iter().map(String::as_str).collect();
            Err(ctx.unknown(&format!("{path}.on"), "point", on, &known))
        }
    }
}

/// The `points:` entries at `path` (the layout's, or a limb's with its
/// names renamed by `suffix` and `on:` among its own points from `first`).
pub(super) fn extra_points(
    ctx: &Checker<'_>,
    out: &mut Expanded,
    points: &[super::raw::RawPoint],
    path: &str,
    suffix: &str,
    first: usize,
) -> Result<()> {
    for (k, p) in points.iter().enumerate() {
        let path = format!("{path}[{k}]");
        let on = find_on(ctx, out, &path, &p.on, suffix, first)?;
        let base = out.points[on].clone();
        let offset = add3(base.offset, ctx.vector(&format!("{path}.offset"), &p.offset)?);
        out.name_point(ctx, &format!("{path}.name"), &format!("{}{suffix}", p.name), base.body, offset)?;
    }
    Ok(())
}

/// The `bodies:` entries at `path`, as [`extra_points`].
pub(super) fn extra_bodies(
    ctx: &Checker<'_>,
    out: &mut Expanded,
    bodies: &[super::raw::RawExtraBody],
    path: &str,
    suffix: &str,
    first: usize,
) -> Result<()> {
    for (k, b) in bodies.iter().enumerate() {
        let path = format!("{path}[{k}]");
        let on = find_on(ctx, out, &path, &b.on, suffix, first)?;
        let name = format!("{}{suffix}", b.name);
        if let Some(i) = out.inertias.iter().position(|i| i.name == name) {
            let first_line = ctx.site(&out.inertia_paths[i]).line;
            return Err(Error::Duplicate { site: ctx.site(&format!("{path}.name")), what: "body", name, first_line });
        }
        let base = out.points[on].clone();
        let raw_body = RawBody { mass: b.mass.clone(), com: b.com.clone(), inertia: b.inertia.clone() };
        let mut inertia = super::dynamics_data::inertia(ctx, &path, &name, base.body, &raw_body, InertiaSource::Body)?;
        inertia.com = add3(base.offset, inertia.com);
        out.inertias.push(inertia);
        out.inertia_paths.push(path);
    }
    Ok(())
}

/// A key a module instance shares with its type (`raw::with_module_keys`):
/// the instance's value with its YAML path, else the type's, else `None`.
fn inherited<'a, T>(
    path: &str,
    m: &RawModule,
    own: &'a Option<T>,
    default: &'a Option<T>,
    key: &str,
) -> Option<(String, &'a T)> {
    match (own, default) {
        (Some(v), _) => Some((format!("{path}.{key}"), v)),
        (None, Some(v)) => Some((format!("module_types.{}.{key}", m.module), v)),
        (None, None) => None,
    }
}

/// Expands one module instance; returns the body its connector is fixed on.
pub(super) fn module(
    ctx: &Checker<'_>,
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
            let Some((apath, value)) = inherited(path, m, &m.axis, &ty.axis, "axis") else {
                return Err(ctx.invalid(
                    path,
                    "an `axis:` for this joint (or a default on its module type)",
                    "none",
                    "add e.g. `axis: z`",
                ));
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
            match inherited(path, m, own, default, key) {
                Some((vpath, v)) => ctx.vector(&vpath, v),
                None => Ok(zero3()),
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
    let friction = match inherited(path, m, &m.friction, &ty.friction, "friction") {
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
    let limits = match &m.limits {
        Some(_) if kind == JointKind::Fixed => {
            return Err(ctx.invalid(
                &format!("{path}.limits"),
                "no limits on a fixed module",
                "a limits block",
                "remove `limits:`",
            ))
        }
        Some(l) => Some(super::joint_limits::read(ctx, &format!("{path}.limits"), l)?),
        None => None,
    };
    let motor = match inherited(path, m, &m.motor, &ty.motor, "motor") {
        Some((mpath, _)) if kind == JointKind::Fixed => {
            return Err(ctx.invalid(&mpath, "no motor on a fixed module", "a motor block", "remove `motor:`"))
        }
        Some((mpath, r)) => Some(super::motor::read(ctx, &mpath, r)?),
        None => None,
    };
    out.joints.push(Joint {
        name: m.joint.clone(),
        parent,
        origin: std::mem::replace(pending, zero3()),
        kind,
        coordinate,
        friction,
        limits,
        motor,
    });
    let moved = joint_index + 1;
    out.name_point(ctx, &format!("{path}.joint"), &m.joint, moved, zero3())?;
    if let Some((bpath, b)) = inherited(path, m, &m.link_body, &ty.link_body, "link_body") {
        out.inertias.push(super::dynamics_data::inertia(
            ctx,
            &bpath,
            &format!("{}.link", m.joint),
            moved,
            b,
            InertiaSource::Module,
        )?);
        out.inertia_paths.push(bpath);
    }
    let connector_body = inherited(path, m, &m.connector_body, &ty.connector_body, "connector_body");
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
                limits: None,
                motor: None,
            });
            out.name_point(ctx, &format!("{path}.fixed"), fixed, fixed_index + 1, zero3())?;
            if let Some((bpath, b)) = connector_body {
                let name = format!("{fixed}.connector");
                out.inertias.push(super::dynamics_data::inertia(
                    ctx,
                    &bpath,
                    &name,
                    fixed_index + 1,
                    b,
                    InertiaSource::Module,
                )?);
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

pub(super) fn friction_of(ctx: &Checker<'_>, path: &str, f: &RawFriction) -> Result<Friction> {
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
