//! Validation of the dynamics data: mass properties, contacts, interaction
//! points. Masses must be positive and inertia tensors physically valid —
//! positive definite and obeying the triangle inequality — for every size
//! preset, since a parameterized body can be valid for one preset only.

use super::checker::Checker;
use super::raw::{RawBody, RawLayout};
use super::*;
use crate::error::Error;
use nalgebra::{Matrix3, SymmetricEigen};

fn vector_or_zero(ctx: &Checker<'_>, path: &str, v: &Option<Vec<raw::Scalar>>) -> Result<[ParamExpr; 3]> {
    match v {
        Some(v) => ctx.vector(path, v),
        None => Ok([ParamExpr::Number(0.0), ParamExpr::Number(0.0), ParamExpr::Number(0.0)]),
    }
}

/// Reads a body's mass properties (unchecked values: see [`check_inertias`]);
/// `source` says whether a module or the `bodies:` list gives it.
pub(super) fn inertia(
    ctx: &Checker<'_>,
    path: &str,
    name: &str,
    body: usize,
    raw: &RawBody,
    source: InertiaSource,
) -> Result<Inertia> {
    let mass = ctx.scalar(&format!("{path}.mass"), &raw.mass)?;
    let com = vector_or_zero(ctx, &format!("{path}.com"), &raw.com)?;
    let ipath = format!("{path}.inertia");
    let zero = ParamExpr::Number(0.0);
    let inertia = match &raw.inertia {
        None => [zero.clone(), zero.clone(), zero.clone(), zero.clone(), zero.clone(), zero],
        Some(items) if items.len() == 3 || items.len() == 6 => {
            let mut out: Vec<ParamExpr> = items
                .iter()
                .enumerate()
                .map(|(i, v)| ctx.scalar(&format!("{ipath}[{i}]"), v))
                .collect::<Result<_>>()?;
            out.resize(6, zero);
            [out[0].clone(), out[1].clone(), out[2].clone(), out[3].clone(), out[4].clone(), out[5].clone()]
        }
        Some(items) => {
            return Err(ctx.invalid(
                &ipath,
                "3 principal moments [ixx, iyy, izz] or 6 components [ixx, iyy, izz, ixy, ixz, iyz]",
                format!("{} components", items.len()),
                "write e.g. [0.01, 0.01, 0.002]",
            ))
        }
    };
    Ok(Inertia { name: name.to_string(), body, mass, com, inertia, source })
}

/// Checks every body at every size preset.
pub(super) fn check_inertias(
    ctx: &Checker<'_>,
    inertias: &[Inertia],
    paths: &[String],
    parameters: &[Parameter],
    sizes: &[SizePreset],
) -> Result<()> {
    for (size_index, size) in sizes.iter().enumerate() {
        let values: Vec<f64> = parameters.iter().map(|p| p.values[size_index]).collect();
        for (b, path) in inertias.iter().zip(paths) {
            let mass = b.mass.eval(&values);
            if !(mass > 0.0 && mass.is_finite()) {
                return Err(ctx.invalid(
                    &format!("{path}.mass"),
                    "a positive, finite mass [kg]",
                    format!("{mass} for size `{}`", size.name),
                    "check the parameter values of that size",
                ));
            }
            let i: Vec<f64> = b.inertia.iter().map(|e| e.eval(&values)).collect();
            if i.iter().all(|&v| v == 0.0) {
                continue; // a point mass
            }
            let m = Matrix3::new(i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2]);
            let eig = SymmetricEigen::new(m).eigenvalues;
            let (a, bb, c) = (eig[0], eig[1], eig[2]);
            let tol = 1e-12 * (a.abs() + bb.abs() + c.abs());
            let valid = eig.iter().all(|&e| e.is_finite() && e > 0.0)
                && a + bb + tol >= c
                && a + c + tol >= bb
                && bb + c + tol >= a;
            if !valid {
                return Err(ctx.invalid(
                    &format!("{path}.inertia"),
                    "an inertia tensor about the centre of mass that is positive definite and obeys the triangle inequality (each principal moment at most the sum of the other two)",
                    format!("principal moments {:.4e}, {:.4e}, {:.4e} for size `{}`", a, bb, c, size.name),
                    "check the moments and products of inertia; a slender rod along x has ixx ≈ 0 < iyy = izz = m L²/12",
                ));
            }
        }
    }
    Ok(())
}

/// Reads the skin-friction contacts and the interaction points.
pub(super) fn contacts(ctx: &Checker<'_>, raw: &RawLayout, points: &[Point]) -> Result<(Vec<Contact>, Vec<usize>)> {
    let known: Vec<&str> = points.iter().map(|p| p.name.as_str()).collect();
    let find = |path: &str, name: &str| {
        points.iter().position(|p| p.name == name).ok_or_else(|| ctx.unknown(path, "point", name, &known))
    };
    let mut contacts = Vec::new();
    for (k, c) in raw.contacts.iter().enumerate() {
        let path = format!("contacts[{k}]");
        let point = find(&format!("{path}.point"), &c.point)?;
        let get = |key: &str, v: &Option<raw::Scalar>, default: f64| {
            match v {
            Some(v) => ctx.non_negative(
                &format!("{path}.{key}"),
                v,
                "a skin-friction coefficient is zero or positive: a negative one would push the point along its velocity",
            ),
            None => Ok(ParamExpr::Number(default)),
        }
        };
        contacts.push(Contact {
            point,
            viscous: get("viscous", &c.viscous, 0.0)?,
            coulomb: get("coulomb", &c.coulomb, 0.0)?,
            smooth: match &c.smooth {
                Some(v) => ctx.positive(
                    &format!("{path}.smooth"),
                    v,
                    "the contact force divides by sqrt(|v|² + smooth²): give a small positive velocity such as 0.001",
                )?,
                None => ParamExpr::Number(1e-3),
            },
        });
    }
    let mut interaction = Vec::new();
    for (k, name) in raw.interaction_points.iter().enumerate() {
        let path = format!("interaction_points[{k}]");
        let p = find(&path, name)?;
        if let Some(first) = interaction.iter().position(|&q| q == p) {
            return Err(Error::Duplicate {
                site: ctx.site(&path),
                what: "interaction point",
                name: name.clone(),
                first_line: ctx.site(&format!("interaction_points[{first}]")).line,
            });
        }
        interaction.push(p);
    }
    Ok((contacts, interaction))
}
