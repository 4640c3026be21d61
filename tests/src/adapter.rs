//! Glue between what the integration tests compare.
//!
//! * [`chain_from_layout`] / [`point_from_layout`]: a validated modelgen
//!   [`Layout`] with numeric parameter values → the [`reference`](mod@crate::reference)'s data model.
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
    /// root order (`modelgen::program::catalog`): vectors x y z, matrices row-major,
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

// ---------------------------------------------------------------------------
// Dynamics
// ---------------------------------------------------------------------------

/// Combines rigidly attached mass items (mass, centre of mass, inertia about
/// their own centre of mass, all in one body frame) into the single body
/// inertia the reference stores: total mass, mass-weighted centre of mass, and
/// the inertia about that combined centre by the parallel-axis theorem,
/// `I = Σ I_k + m_k (|d_k|² E − d_k d_kᵀ)` with `d_k = c_k − c`.
pub fn combine_inertias(parts: &[reference::Inertia]) -> reference::Inertia {
    let mass: f64 = parts.iter().map(|p| p.mass).sum();
    if mass == 0.0 {
        return reference::Inertia::zero();
    }
    let com = parts.iter().map(|p| p.com * p.mass).sum::<Vector3<f64>>() / mass;
    let inertia = parts
        .iter()
        .map(|p| {
            let d = p.com - com;
            p.inertia + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * p.mass
        })
        .sum::<Matrix3<f64>>();
    reference::Inertia { mass, com, inertia: 0.5 * (inertia + inertia.transpose()) }
}

/// Every mass item of `layout` (`layout.inertias`, in order) as `(body, inertia)`;
/// `[xx, yy, zz, xy, xz, yz]` are the entries of the symmetric tensor
/// `[[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]` (the layout validator's reading).
pub fn mass_items(layout: &Layout, params: &[f64]) -> Vec<(usize, reference::Inertia)> {
    layout
        .inertias
        .iter()
        .map(|b| {
            let e = |k: usize| b.inertia[k].eval(params);
            let tensor = Matrix3::new(e(0), e(3), e(4), e(3), e(1), e(5), e(4), e(5), e(2));
            (b.body, reference::Inertia { mass: b.mass.eval(params), com: vector(&b.com, params), inertia: tensor })
        })
        .collect()
}

/// [`chain_from_layout`] with mass properties: one combined
/// ([`combine_inertias`]) inertia per body; gravity from `layout.gravity`.
pub fn dynamic_chain_from_layout(layout: &Layout, params: &[f64]) -> Chain {
    let mut chain = chain_from_layout(layout, params);
    let mut parts = vec![Vec::new(); chain.body_count()];
    for (body, item) in mass_items(layout, params) {
        parts[body].push(item);
    }
    chain.inertias = parts.iter().map(|p| combine_inertias(p)).collect();
    chain.validate().unwrap_or_else(|e| panic!("layout {}: invalid dynamic chain: {e}", layout.name));
    chain
}

/// The interaction points (`layout.interaction_points`, emitted `INTERACTION_POINTS` order).
pub fn interaction_points_from_layout(layout: &Layout, params: &[f64]) -> Vec<Point> {
    layout.interaction_points.iter().map(|&i| point_from_layout(layout, params, i)).collect()
}

/// Inputs of the dynamics functions beyond the joint state.
#[derive(Clone, Debug)]
pub struct DynamicsInput {
    /// `(q, q̇, q̈)`.
    pub state: State,
    /// One ground-frame force \[N\] per interaction point.
    pub forces: Vec<Vector3<f64>>,
    /// The disturbance λ.
    pub lambda: DVector<f64>,
    /// Applied generalized forces for `forward_dynamics`.
    pub tau: DVector<f64>,
}

impl std::fmt::Display for DynamicsInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let list = |v: &[f64]| v.iter().map(|x| format!("{x:.17}")).collect::<Vec<_>>();
        let forces: Vec<f64> = self.forces.iter().flat_map(|v| v.iter().copied()).collect();
        write!(
            f,
            "{}, forces = {:?}, lambda = {:?}, tau = {:?}",
            self.state,
            list(&forces),
            list(self.lambda.as_slice()),
            list(self.tau.as_slice())
        )
    }
}

/// A random [`DynamicsInput`]: [`random_state`], forces in `±force` N per
/// component, λ and τ in `±torque`.
pub fn random_dynamics_input(rng: &mut impl Rng, layout: &Layout, force: f64, torque: f64) -> DynamicsInput {
    let state = random_state(rng, layout);
    let n = layout.dof();
    let forces =
        (0..layout.interaction_points.len()).map(|_| Vector3::from_fn(|_, _| rng.gen_range(-force..=force))).collect();
    let lambda = DVector::from_fn(n, |_, _| rng.gen_range(-torque..=torque));
    let tau = DVector::from_fn(n, |_, _| rng.gen_range(-torque..=torque));
    DynamicsInput { state, forces, lambda, tau }
}

/// Every emitted dynamics function of one module at one input (a sibling of
/// [`Emitted`], which stays kinematics-only).
#[derive(Clone, Debug, PartialEq)]
pub struct EmittedDynamics {
    /// `mass_matrix`.
    pub mass_matrix: DMatrix<f64>,
    /// `coriolis_matrix`.
    pub coriolis_matrix: DMatrix<f64>,
    /// `coriolis`, `gravity_torque`, `inertial_torque`, `friction_torque`, `external_torque`.
    pub torques: [DVector<f64>; 5],
    /// `kinetic_energy`, `potential_energy`.
    pub energies: [f64; 2],
    /// `rigid_body_torque` (M q̈ + C q̇ + g).
    pub rigid_body: DVector<f64>,
    /// `inverse_dynamics`.
    pub inverse_dynamics: DVector<f64>,
    /// `inverse_dynamics_breakdown`: inertial, coriolis, gravity, friction, external, total.
    pub breakdown: [DVector<f64>; 6],
    /// `dynamics_terms`: M, C q̇, g, end Jacobian (6 × DOF).
    pub terms: (DMatrix<f64>, DVector<f64>, DVector<f64>, DMatrix<f64>),
    /// `mass_matrix_and_bias`.
    pub mass_and_bias: (DMatrix<f64>, DVector<f64>),
    /// `forward_dynamics` at `tau` (`None` for `Err(SingularMassMatrix)`).
    pub forward_dynamics: Option<DVector<f64>>,
    /// `mass_matrix_and_rigid_bias`: M and C q̇ + g.
    pub mass_and_rigid_bias: (DMatrix<f64>, DVector<f64>),
    /// `rigid_body_forward_dynamics` at `tau` (`None` for `Err(SingularMassMatrix)`).
    pub rigid_body_forward_dynamics: Option<DVector<f64>>,
}

impl EmittedDynamics {
    /// Like [`Emitted::functions`], for the dynamics functions (without
    /// `forward_dynamics` and `rigid_body_forward_dynamics`, which are not root lists).
    pub fn functions(&self) -> Vec<(&'static str, Vec<f64>)> {
        fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
            m.transpose().iter().copied().collect()
        }
        let v = |x: &DVector<f64>| x.iter().copied().collect::<Vec<_>>();
        let [c, g, i, f, e] = &self.torques;
        vec![
            ("mass_matrix", row_major(&self.mass_matrix)),
            ("coriolis_matrix", row_major(&self.coriolis_matrix)),
            ("coriolis", v(c)),
            ("gravity_torque", v(g)),
            ("inertial_torque", v(i)),
            ("friction_torque", v(f)),
            ("external_torque", v(e)),
            ("kinetic_energy", vec![self.energies[0]]),
            ("potential_energy", vec![self.energies[1]]),
            ("rigid_body_torque", v(&self.rigid_body)),
            ("inverse_dynamics", v(&self.inverse_dynamics)),
            ("inverse_dynamics_breakdown", self.breakdown.iter().flat_map(v).collect()),
            (
                "dynamics_terms",
                [row_major(&self.terms.0), v(&self.terms.1), v(&self.terms.2), row_major(&self.terms.3)].concat(),
            ),
            ("mass_matrix_and_bias", [row_major(&self.mass_and_bias.0), v(&self.mass_and_bias.1)].concat()),
            (
                "mass_matrix_and_rigid_bias",
                [row_major(&self.mass_and_rigid_bias.0), v(&self.mass_and_rigid_bias.1)].concat(),
            ),
        ]
    }
}

/// A generated module's dynamics: `eval(size, frictionless, input)` evaluates
/// every dynamics function with `Params::preset(Size::ALL[size])`, with the
/// module's friction parameters set to 0 when `frictionless`.
pub struct DynamicsModule {
    /// Whether friction can be switched off through `Params` (some friction
    /// parameters were named); else `frictionless` is ignored.
    pub friction_params: bool,
    /// The evaluator.
    pub eval: fn(usize, bool, &DynamicsInput) -> EmittedDynamics,
}

/// `emitted_dynamics!(path::to::module, [friction params…])` → a [`DynamicsModule`].
#[macro_export]
macro_rules! emitted_dynamics {
    ($($m:ident)::+, [$($friction:ident),*]) => {{
        use $($m)::+ as m;
        $crate::adapter::DynamicsModule {
            friction_params: false $(|| !stringify!($friction).is_empty())*,
            eval: |size, frictionless, input| {
                use ::nalgebra::{DMatrix, DVector, SVector};
                const N: usize = m::DOF;
                #[allow(unused_mut)]
                let mut p = m::Params::preset(m::Size::ALL[size]);
                if frictionless {
                    $(p.$friction = 0.0;)*
                }
                let s = |v: &DVector<f64>| SVector::<f64, N>::from_column_slice(v.as_slice());
                let d = |v: SVector<f64, N>| DVector::from_column_slice(v.as_slice());
                let dm = |x: ::nalgebra::SMatrix<f64, N, N>| DMatrix::from_column_slice(N, N, x.as_slice());
                let st = &input.state;
                let (q, qd, qdd) = (s(&st.q), s(&st.qd), s(&st.qdd));
                let (lambda, tau) = (s(&input.lambda), s(&input.tau));
                let forces: [::nalgebra::Vector3<f64>; m::N_INTERACTION] =
                    ::core::array::from_fn(|j| input.forces[j]);
                let b = m::inverse_dynamics_breakdown(&q, &qd, &qdd, &forces, &lambda, &p);
                let mb = m::mass_matrix_and_bias(&q, &qd, &forces, &lambda, &p);
                let t = m::dynamics_terms(&q, &qd, &p);
                let mr = m::mass_matrix_and_rigid_bias(&q, &qd, &p);
                $crate::adapter::EmittedDynamics {
                    mass_matrix: dm(m::mass_matrix(&q, &p)),
                    coriolis_matrix: dm(m::coriolis_matrix(&q, &qd, &p)),
                    torques: [
                        d(m::coriolis(&q, &qd, &p)),
                        d(m::gravity_torque(&q, &p)),
                        d(m::inertial_torque(&q, &qd, &qdd, &p)),
                        d(m::friction_torque(&q, &qd, &p)),
                        d(m::external_torque(&q, &forces, &p)),
                    ],
                    energies: [m::kinetic_energy(&q, &qd, &p), m::potential_energy(&q, &p)],
                    rigid_body: d(m::rigid_body_torque(&q, &qd, &qdd, &p)),
                    inverse_dynamics: d(m::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &p)),
                    breakdown: [d(b.inertial), d(b.coriolis), d(b.gravity), d(b.friction), d(b.external), d(b.total)],
                    terms: (
                        dm(t.mass_matrix),
                        d(t.coriolis),
                        d(t.gravity),
                        DMatrix::from_column_slice(6, N, t.end_jacobian.as_slice()),
                    ),
                    mass_and_bias: (dm(mb.mass_matrix), d(mb.bias)),
                    forward_dynamics: m::forward_dynamics(&q, &qd, &tau, &forces, &lambda, &p).ok().map(d),
                    mass_and_rigid_bias: (dm(mr.mass_matrix), d(mr.bias)),
                    rigid_body_forward_dynamics: m::rigid_body_forward_dynamics(&q, &qd, &tau, &p).ok().map(d),
                }
            },
        }
    }};
}

impl Worst {
    /// Like [`Worst::check`] with the allowance `tol · max(|want_i|, floor)`:
    /// scale-aware when `floor` is the quantity's own magnitude (e.g. its
    /// largest component), so that small quantities are not compared absolutely.
    pub fn check_scaled(&mut self, got: &[f64], want: &[f64], floor: f64, what: impl Fn() -> String) {
        assert_eq!(got.len(), want.len(), "{}: lengths differ", what());
        for (i, (&g, &w)) in got.iter().zip(want).enumerate() {
            self.checks += 1;
            let err = (g - w).abs();
            let allowance = self.tol * w.abs().max(floor);
            let ratio = if err.is_nan() {
                f64::INFINITY
            } else if err == 0.0 {
                0.0
            } else {
                err / allowance
            };
            self.max_abs = self.max_abs.max(err);
            if ratio > self.ratio || (ratio.is_infinite() && !self.ratio.is_infinite()) {
                self.ratio = ratio;
                self.detail = format!(
                    "{} [component {i}]: emitted {g:e}, expected {w:e}, |Δ| = {err:.3e}, scale {:.3e}",
                    what(),
                    w.abs().max(floor)
                );
            }
        }
    }
}
