//! The `grasp:` key: an object held between two jaws at a point of the arm —
//! the paper's SCARA example (eqs. 7–8) for any layout.
//!
//! ## The jaw frame
//! The jaws close along the jaw normal `x_j` (the `axis:` key, a unit vector
//! in the frame of the grasp point's body, default that body's x). The left
//! jaw sits on the object's −x_j side and pushes it along +x_j with N_L, the
//! right jaw on its +x_j side and pushes along −x_j with N_R. The other two
//! axes complete a right-handed frame fixed on the same body: `z_j` is the
//! body's z made orthogonal to `x_j` (Gram–Schmidt), or the body's x when the
//! normal is along z, and `y_j = z_j × x_j`. For the shipped SCARA, whose
//! end body turns about the vertical only, that frame is the end body's own:
//! z_j vertical, so the weight acts along −z_j as in eq. (8).
//!
//! The object's mass, the stiffness and the friction range are parameter
//! expressions, so size presets, folding and `Params` overrides apply to
//! them as to any other number of the layout.

use super::checker::Checker;
use super::pexpr::ParamExpr;
use super::raw::RawGrasp;
use super::*;
use crate::error::Error;

/// An object held between two jaws (see the module docs for the frame).
#[derive(Debug, Clone, PartialEq)]
pub struct Grasp {
    /// The object's mass m \[kg\] (its weight w = m |g|).
    pub mass: ParamExpr,
    /// The jaw normal x_j, in the frame of the grasp point's body.
    pub axis: Unit<Vector3<f64>>,
    /// Each jaw's contact stiffness k \[N/m\]: a normal force N compresses the
    /// contact by N / k (the paper's linearly elastic contact).
    pub stiffness: ParamExpr,
    /// The friction coefficient's range `[μ_min, μ_max]`: the true
    /// coefficient is unknown within it (the paper's assumption 2).
    pub mu: [ParamExpr; 2],
    /// The point where the object is held (its index in `points`).
    pub point: usize,
}

impl Grasp {
    /// The jaw frame's axes `[x_j, y_j, z_j]` in the frame of the grasp
    /// point's body (see the module docs): orthonormal and right-handed.
    pub fn jaw_axes(&self) -> [Vector3<f64>; 3] {
        let x = self.axis.into_inner();
        let reference = if x.z.abs() > 1.0 - 1e-9 { Vector3::x() } else { Vector3::z() };
        let z = (reference - x * x.dot(&reference)).normalize();
        let y = z.cross(&x);
        [x, y, z]
    }
}

/// Reads and checks the `grasp:` key; `points` are the layout's named points.
pub(super) fn grasp(ctx: &Checker<'_>, raw: &RawGrasp, points: &[Point], end_point: usize) -> Result<Grasp> {
    let mass = ctx.positive(
        "grasp.mass",
        &raw.mass,
        "the object's mass is positive [kg]: write e.g. `mass: 0.3` or a parameter name such as `m_obj`",
    )?;
    let stiffness = ctx.positive(
        "grasp.stiffness",
        &raw.stiffness,
        "the contact stiffness is positive [N/m]: a jaw pressing with N newtons compresses the contact by N / stiffness",
    )?;
    if raw.mu.len() != 2 {
        return Err(ctx.invalid(
            "grasp.mu",
            "the friction coefficient range [min, max] (2 numbers)",
            format!("{} value{}", raw.mu.len(), if raw.mu.len() == 1 { "" } else { "s" }),
            "write e.g. `mu: [0.3, 0.6]`; for a known coefficient write it twice, `[0.5, 0.5]`",
        ));
    }
    let hint = "a friction coefficient is positive: with μ ≤ 0 no grip force holds the object";
    let mu = [ctx.positive("grasp.mu[0]", &raw.mu[0], hint)?, ctx.positive("grasp.mu[1]", &raw.mu[1], hint)?];
    for (k, values) in ctx.values.iter().enumerate() {
        let (lo, hi) = (mu[0].eval(values), mu[1].eval(values));
        if lo > hi {
            let size = if ctx.values.len() > 1 { format!(" for size `{}`", ctx.size_names[k]) } else { String::new() };
            return Err(Error::FrictionRange { site: ctx.site("grasp.mu"), min: lo, max: hi, size });
        }
    }
    let axis = match &raw.axis {
        Some(a) => ctx.axis("grasp.axis", a)?,
        None => Vector3::x_axis(),
    };
    let point = match &raw.point {
        None => end_point,
        Some(name) => points.iter().position(|p| &p.name == name).ok_or_else(|| {
            let known: Vec<&str> = points.iter().map(|p| p.name.as_str()).collect();
            ctx.unknown("grasp.point", "point", name, &known)
        })?,
    };
    if points[point].body == 0 {
        return Err(ctx.invalid(
            if raw.point.is_some() { "grasp.point" } else { "grasp" },
            "a point that moves with the arm (the jaws are on a moving body)",
            format!("`{}`, fixed on the ground", points[point].name),
            "name a point on the arm's last body, e.g. the `end:` point",
        ));
    }
    Ok(Grasp { mass, axis, stiffness, mu, point })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axes(a: [f64; 3]) -> [Vector3<f64>; 3] {
        let g = Grasp {
            mass: ParamExpr::Number(1.0),
            axis: Unit::new_normalize(Vector3::new(a[0], a[1], a[2])),
            stiffness: ParamExpr::Number(1.0),
            mu: [ParamExpr::Number(0.5), ParamExpr::Number(0.5)],
            point: 1,
        };
        g.jaw_axes()
    }

    /// The default normal gives the body's own frame; every normal gives an
    /// orthonormal right-handed frame with x_j the normal.
    #[test]
    fn jaw_axes_are_a_right_handed_frame() {
        let [x, y, z] = axes([1.0, 0.0, 0.0]);
        assert_eq!((x, y, z), (Vector3::x(), Vector3::y(), Vector3::z()));
        for a in [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 2.0, -0.5], [-1.0, 0.0, 0.0]] {
            let [x, y, z] = axes(a);
            let n = Vector3::new(a[0], a[1], a[2]).normalize();
            assert!((x - n).norm() < 1e-15);
            for (u, v) in [(x, y), (y, z), (z, x)] {
                assert!(u.dot(&v).abs() < 1e-15, "{a:?}");
            }
            assert!((x.cross(&y) - z).norm() < 1e-15, "{a:?}");
        }
    }
}
