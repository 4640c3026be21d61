//! Glue between what the integration tests compare.
//!
//! * [`chain_from_layout`] / [`point_from_layout`]: a validated modelgen
//!   [`Layout`] with numeric parameter values → the [`reference`]'s data model.
//!   The two data models were written independently but agree on every
//!   convention (checked against `modelgen::layout`'s and `reference`'s docs):
//!   body 0 is the ground and joint `k` creates body `k + 1`, whose origin is
//!   the joint's pivot; every body frame is parallel to the ground at `q = 0`;
//!   joint origins and point offsets are in the parent / own body frame;
//!   axes are unit vectors in the parent frame, which for an absolute-convention
//!   revolute joint is read as the ground frame (the two coincide at `q = 0`,
//!   and the layout's absolute rule `R_child = Rot(axis, q)` is the reference's);
//!   a prismatic joint slides along `R_parent · axis` in both conventions.
//!   Mirroring (`Layout::with_side`) happens in the layout, so a left arm is
//!   just another layout here.
//! * [`random_state`]: seeded `(q, q̇, q̈)` for a layout.
//! * [`Emitted`], [`Module`] and [`emitted_module!`](crate::emitted_module):
//!   every emitted function of one generated module evaluated at a state,
//!   collected into dynamically sized nalgebra values, so that test bodies are
//!   ordinary functions rather than macros.
//! * [`Worst`]: component-wise comparison that remembers the worst case.

use std::f64::consts::PI;

use modelgen::layout::{JointKind as LayoutKind, ParamExpr};
use modelgen::Layout;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use rand::Rng;

use crate::reference::{self, Chain, Joint, JointKind, Point};

/// Range `[-PRISMATIC_RANGE, PRISMATIC_RANGE]` \[m\] of sampled prismatic coordinates.
pub const PRISMATIC_RANGE: f64 = 0.25;
/// Range `[-RATE_RANGE, RATE_RANGE]` of sampled rates and accelerations.
pub const RATE_RANGE: f64 = 3.0;

fn vector(v: &[ParamExpr; 3], params: &[f64]) -> Vector3<f64> {
    Vector3::new(v[0].eval(params), v[1].eval(params), v[2].eval(params))
}

/// The reference's name for a layout convention.
pub fn convention(c: modelgen::Convention) -> reference::Convention {
    match c {
        modelgen::Convention::Serial => reference::Convention::Serial,
        modelgen::Convention::Absolute => reference::Convention::Absolute,
    }
}

/// The reference chain of `layout` with parameter values `params` (layout
/// order, e.g. `layout.parameter_values(size)`); kinematics only, so no inertias.
pub fn chain_from_layout(layout: &Layout, params: &[f64]) -> Chain {
    assert_eq!(params.len(), layout.parameters.len(), "one value per parameter");
    let joints = layout
        .joints
        .iter()
        .enumerate()
        .map(|(k, j)| {
            assert!(j.parent <= k, "joint {k}: parent {} is not earlier", j.parent);
            if let Some(i) = j.coordinate {
                assert_eq!(layout.coordinates[i].joint, k, "coordinate {i} ↔ joint {k}");
            }
            let (kind, axis) = match j.kind {
                LayoutKind::Revolute { axis } => (JointKind::Revolute, axis.into_inner()),
                LayoutKind::Prismatic { axis } => (JointKind::Prismatic, axis.into_inner()),
                LayoutKind::Fixed => (JointKind::Fixed, Vector3::zeros()),
            };
            Joint { parent: j.parent, origin: vector(&j.origin, params), axis, kind, coordinate: j.coordinate }
        })
        .collect();
    let chain = Chain {
        convention: convention(layout.convention),
        dof: layout.dof(),
        joints,
        inertias: Vec::new(),
        gravity: vector(&layout.gravity, params),
    };
    chain.validate().unwrap_or_else(|e| panic!("layout {}: invalid reference chain: {e}", layout.name));
    chain
}

/// The reference point for `layout.points[index]`.
pub fn point_from_layout(layout: &Layout, params: &[f64], index: usize) -> Point {
    let p = &layout.points[index];
    Point { body: p.body, offset: vector(&p.offset, params) }
}

/// Every named point of `layout`, in layout (= emitted `Point`) order.
pub fn points_from_layout(layout: &Layout, params: &[f64]) -> Vec<Point> {
    (0..layout.points.len()).map(|i| point_from_layout(layout, params, i)).collect()
}

/// A shipped layout by file name (`"upper_limb.yaml"`), built for `side`.
pub fn load_layout(file: &str, side: modelgen::Side) -> Layout {
    let path = format!("{}/../generated/layouts/{file}", env!("CARGO_MANIFEST_DIR"));
    Layout::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}")).with_side(side)
}

/// A joint state `(q, q̇, q̈)`.
#[derive(Clone, Debug)]
pub struct State {
    /// Coordinates.
    pub q: DVector<f64>,
    /// Rates.
    pub qd: DVector<f64>,
    /// Accelerations.
    pub qdd: DVector<f64>,
}

impl std::fmt::Display for State {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let list = |v: &DVector<f64>| v.iter().map(|x| format!("{x:.17}")).collect::<Vec<_>>();
        write!(f, "q = {:?}, qd = {:?}, qdd = {:?}", list(&self.q), list(&self.qd), list(&self.qdd))
    }
}

/// A uniformly random state: revolute angles in `[-π, π]`, prismatic
/// coordinates in `±PRISMATIC_RANGE`, rates and accelerations in `±RATE_RANGE`.
pub fn random_state(rng: &mut impl Rng, layout: &Layout) -> State {
    let n = layout.dof();
    let q = layout
        .coordinates
        .iter()
        .map(|c| match layout.joints[c.joint].kind {
            LayoutKind::Prismatic { .. } => rng.gen_range(-PRISMATIC_RANGE..=PRISMATIC_RANGE),
            _ => rng.gen_range(-PI..=PI),
        })
        .collect::<Vec<_>>();
    let mut rates = || DVector::from_fn(n, |_, _| rng.gen_range(-RATE_RANGE..=RATE_RANGE));
    let (qd, qdd) = (rates(), rates());
    State { q: DVector::from_vec(q), qd, qdd }
}

/// Every emitted function of one module at one state and preset.
#[derive(Clone, Debug, PartialEq)]
pub struct Emitted {
    /// `positions`.
    pub positions: Vec<Vector3<f64>>,
    /// `velocities`.
    pub velocities: Vec<Vector3<f64>>,
    /// `accelerations`.
    pub accelerations: Vec<Vector3<f64>>,
    /// `point_kinematics`: position, velocity, acceleration fields.
    pub point_kinematics: [Vec<Vector3<f64>>; 3],
    /// `link_orientations`.
    pub orientations: Vec<Matrix3<f64>>,
    /// `link_angular_velocities`.
    pub angular_velocities: Vec<Vector3<f64>>,
    /// `link_angular_accelerations`.
    pub angular_accelerations: Vec<Vector3<f64>>,
    /// `linear_jacobians`, each 3 × DOF.
    pub linear_jacobians: Vec<DMatrix<f64>>,
    /// `end_jacobian`, 6 × DOF.
    pub end_jacobian: DMatrix<f64>,
    /// `end_jacobian_dot_qd`, 6 entries.
    pub end_jacobian_dot_qd: DVector<f64>,
    /// `gravity`.
    pub gravity: Vector3<f64>,
}

impl Emitted {
    /// Each emitted function's name and its outputs flattened in the emitter's
    /// root order (`modelgen::emit::functions`): vectors x y z, matrices row-major,
    /// arrays element by element, `point_kinematics` fields in order.
    pub fn functions(&self) -> Vec<(&'static str, Vec<f64>)> {
        fn vecs(v: &[Vector3<f64>]) -> Vec<f64> {
            v.iter().flat_map(|x| x.iter().copied()).collect()
        }
        fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
            m.transpose().iter().copied().collect()
        }
        let [pos, vel, acc] = &self.point_kinematics;
        vec![
            ("positions", vecs(&self.positions)),
            ("velocities", vecs(&self.velocities)),
            ("accelerations", vecs(&self.accelerations)),
            ("point_kinematics", [vecs(pos), vecs(vel), vecs(acc)].concat()),
            (
                "link_orientations",
                self.orientations.iter().flat_map(|r| r.transpose().iter().copied().collect::<Vec<_>>()).collect(),
            ),
            ("link_angular_velocities", vecs(&self.angular_velocities)),
            ("link_angular_accelerations", vecs(&self.angular_accelerations)),
            ("linear_jacobians", self.linear_jacobians.iter().flat_map(row_major).collect()),
            ("end_jacobian", row_major(&self.end_jacobian)),
            ("end_jacobian_dot_qd", self.end_jacobian_dot_qd.iter().copied().collect()),
            ("gravity", self.gravity.iter().copied().collect()),
        ]
    }
}

/// A generated module's constants, as plain values.
#[derive(Clone, Debug, PartialEq)]
pub struct Constants {
    /// `NAME`.
    pub name: &'static str,
    /// `DOF`.
    pub dof: usize,
    /// `N_POINTS`.
    pub n_points: usize,
    /// `N_BODIES`.
    pub n_bodies: usize,
    /// `COORDINATES`.
    pub coordinates: Vec<&'static str>,
    /// `POINT_NAMES`, also checked against `Point::ALL[i].name()`.
    pub point_names: Vec<&'static str>,
    /// `BODY_NAMES`.
    pub body_names: Vec<&'static str>,
    /// `END_POINT.index()`.
    pub end_point: usize,
    /// `Size::ALL[i].name()`.
    pub sizes: Vec<&'static str>,
    /// Index of `Size::DEFAULT` in `Size::ALL`.
    pub default_size: usize,
    /// `Params::preset(size)` of each size, `Debug`-formatted.
    pub presets: Vec<String>,
}

/// A generated module: its constants and its functions at `(size index, state)`.
pub struct Module {
    /// The constants.
    pub constants: Constants,
    /// Evaluates every function with `Params::preset(Size::ALL[size])`.
    pub eval: fn(usize, &State) -> Emitted,
}

/// `emitted_module!(path::to::module)` → a [`Module`] for a module emitted by
/// modelgen (by build.rs or by `modelgen_macros::model!`).
#[macro_export]
macro_rules! emitted_module {
    ($($m:ident)::+) => {{
        use $($m)::+ as m;
        $crate::adapter::Module {
            constants: $crate::adapter::Constants {
                name: m::NAME,
                dof: m::DOF,
                n_points: m::N_POINTS,
                n_bodies: m::N_BODIES,
                coordinates: m::COORDINATES.to_vec(),
                point_names: m::Point::ALL.iter().map(|p| {
                    assert_eq!(p.name(), m::POINT_NAMES[p.index()]);
                    p.name()
                }).collect(),
                body_names: m::BODY_NAMES.to_vec(),
                end_point: m::END_POINT.index(),
                sizes: m::Size::ALL.iter().map(|s| s.name()).collect(),
                default_size: m::Size::ALL.iter().position(|&s| s == m::Size::DEFAULT).unwrap(),
                presets: m::Size::ALL.iter().map(|&s| format!("{:?}", m::Params::preset(s))).collect(),
            },
            eval: |size, state| {
                use ::nalgebra::{DMatrix, DVector, SVector};
                const N: usize = m::DOF;
                let p = m::Params::preset(m::Size::ALL[size]);
                let s = |v: &DVector<f64>| SVector::<f64, N>::from_column_slice(v.as_slice());
                let (q, qd, qdd) = (s(&state.q), s(&state.qd), s(&state.qdd));
                let pk = m::point_kinematics(&q, &qd, &qdd, &p);
                $crate::adapter::Emitted {
                    positions: m::positions(&q, &p).to_vec(),
                    velocities: m::velocities(&q, &qd, &p).to_vec(),
                    accelerations: m::accelerations(&q, &qd, &qdd, &p).to_vec(),
                    point_kinematics: [
                        pk.position.to_vec(),
                        pk.velocity.to_vec(),
                        pk.acceleration.to_vec(),
                    ],
                    orientations: m::link_orientations(&q, &p).to_vec(),
                    angular_velocities: m::link_angular_velocities(&q, &qd, &p).to_vec(),
                    angular_accelerations: m::link_angular_accelerations(&q, &qd, &qdd, &p).to_vec(),
                    linear_jacobians: m::linear_jacobians(&q, &p)
                        .iter()
                        .map(|j| DMatrix::from_column_slice(3, N, j.as_slice()))
                        .collect(),
                    end_jacobian: DMatrix::from_column_slice(6, N, m::end_jacobian(&q, &p).as_slice()),
                    end_jacobian_dot_qd: DVector::from_column_slice(
                        m::end_jacobian_dot_qd(&q, &qd, &p).as_slice(),
                    ),
                    gravity: m::gravity(&p),
                }
            },
        }
    }};
}

/// Component-wise comparison `|got − want| ≤ tol · max(1, |want|)` that keeps
/// the worst case (largest error relative to its allowance) for the report.
#[derive(Clone, Debug)]
pub struct Worst {
    /// The relative tolerance.
    pub tol: f64,
    /// Number of components compared.
    pub checks: usize,
    /// Largest `|Δ| / (tol · max(1, |want|))` seen (∞ for NaN); ≤ 1 passes.
    pub ratio: f64,
    /// Largest plain `|Δ|` seen.
    pub max_abs: f64,
    /// Where the worst ratio occurred.
    pub detail: String,
}

impl Worst {
    /// An empty record with relative tolerance `tol`.
    pub fn new(tol: f64) -> Worst {
        Worst { tol, checks: 0, ratio: 0.0, max_abs: 0.0, detail: String::from("(nothing compared)") }
    }

    /// Compares `got` with `want` component-wise; `what` describes them
    /// (called only when a new worst case is found).
    pub fn check(&mut self, got: &[f64], want: &[f64], what: impl Fn() -> String) {
        assert_eq!(got.len(), want.len(), "{}: lengths differ", what());
        for (i, (&g, &w)) in got.iter().zip(want).enumerate() {
            self.checks += 1;
            let err = (g - w).abs();
            let ratio = if err.is_nan() { f64::INFINITY } else { err / (self.tol * w.abs().max(1.0)) };
            self.max_abs = self.max_abs.max(err);
            if ratio > self.ratio || (ratio.is_infinite() && !self.ratio.is_infinite()) {
                self.ratio = ratio;
                self.detail = format!("{} [component {i}]: emitted {g:e}, expected {w:e}, |Δ| = {err:.3e}", what());
            }
        }
    }

    /// One line: checks, largest |Δ| and the worst case.
    pub fn summary(&self) -> String {
        let (n, max, tol) = (self.checks, self.max_abs, self.tol);
        if n > 0 && self.ratio == 0.0 {
            return format!("{n} components, all equal exactly (tolerance {tol:e})");
        }
        format!(
            "{n} components, max |Δ| = {max:.3e}, worst = {:.3e} × tolerance {tol:e} at {}",
            self.ratio, self.detail
        )
    }

    /// Panics with the worst case unless every comparison passed.
    pub fn assert_ok(&self, label: &str) {
        assert!(self.checks > 0, "{label}: nothing compared");
        assert!(self.ratio <= 1.0, "{label}: FAILED: {}", self.summary());
    }
}
