//! The catalog of functions a model emits: each a name, its inputs, and
//! output roots with a shape. The plan (`program::plan`), emission, operation
//! counts and the CLI all read this one list.
//!
//! A function marked [`Function::with_trig`] (one that takes `q` and sits on a
//! controller's hot path) is emitted twice: as `name(q, …, p)` and as
//! `name_with_trig(trig, …, p)`, which reads the sines and cosines from a
//! precomputed `JointTrig` instead of calling `sin_cos` (see `emit::trig`).

use crate::expr::ExprId;
use crate::model::{Model, StandardParameter};

/// How a function's output roots are arranged into a Rust value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// `[Vector3<f64>; n]`, 3 roots per vector.
    Vector3Array(usize),
    /// `[Matrix3<f64>; n]`, 9 row-major roots per matrix.
    Matrix3Array(usize),
    /// `[SMatrix<f64, rows, cols>; n]`, row-major roots per matrix.
    MatrixArray(usize, usize, usize),
    /// `SMatrix<f64, rows, cols>`, row-major roots.
    Matrix(usize, usize),
    /// `SVector<f64, n>`.
    Vector(usize),
    /// `Vector3<f64>`.
    Vector3,
    /// `f64`.
    Scalar,
}

/// One output of a function: a struct field name (or none for a single
/// return value), its shape and its roots.
#[derive(Debug, Clone)]
pub struct Output {
    /// Field name when the function returns a struct.
    pub field: Option<&'static str>,
    /// Arrangement of `roots`.
    pub shape: Shape,
    /// The expressions.
    pub roots: Vec<ExprId>,
}

/// Which arguments a function takes, in this order: `q`, `qd`, `qdd`,
/// `forces` (one ground-frame vector per interaction point), `lambda` (the
/// disturbance λ_u), then always the parameters `p`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Inputs {
    /// Joint coordinates.
    pub q: bool,
    /// Joint rates.
    pub qd: bool,
    /// Joint accelerations.
    pub qdd: bool,
    /// Interaction forces.
    pub forces: bool,
    /// Disturbance torques.
    pub disturbance: bool,
}

impl Inputs {
    /// `(q, p)`.
    pub const Q: Inputs = Inputs { q: true, qd: false, qdd: false, forces: false, disturbance: false };
    /// `(q, qd, p)`.
    pub const Q_QD: Inputs = Inputs { qd: true, ..Inputs::Q };
    /// `(q, qd, qdd, p)`.
    pub const Q_QD_QDD: Inputs = Inputs { qdd: true, ..Inputs::Q_QD };
    /// `(p)`.
    pub const PARAMS: Inputs = Inputs { q: false, qd: false, qdd: false, forces: false, disturbance: false };
}

/// One emitted function.
#[derive(Debug, Clone)]
pub struct Function {
    /// Its Rust name.
    pub name: &'static str,
    /// Its doc comment.
    pub doc: String,
    /// Its state arguments.
    pub inputs: Inputs,
    /// Name of the returned struct when there are several outputs.
    pub returns_struct: Option<&'static str>,
    /// Its outputs.
    pub outputs: Vec<Output>,
    /// Whether a twin [`Function::trig_name`] over a precomputed `JointTrig`
    /// is emitted too (only for functions that take `q`).
    pub with_trig: bool,
}

/// Suffix of the twin that takes a `JointTrig` instead of `q`.
pub const WITH_TRIG_SUFFIX: &str = "_with_trig";

impl Function {
    /// The twin's name, `name_with_trig`, when it is emitted.
    pub fn trig_name(&self) -> Option<String> {
        self.with_trig.then(|| format!("{}{WITH_TRIG_SUFFIX}", self.name))
    }

    /// Marks the function for a `_with_trig` twin.
    fn trig_twin(mut self) -> Function {
        assert!(self.inputs.q, "{}: a trig twin replaces q", self.name);
        self.with_trig = true;
        self
    }

    /// Every root of every output, in order.
    pub fn roots(&self) -> Vec<ExprId> {
        self.outputs.iter().flat_map(|o| o.roots.iter().copied()).collect()
    }
}

fn single(name: &'static str, doc: &str, inputs: Inputs, shape: Shape, roots: Vec<ExprId>) -> Function {
    Function {
        name,
        doc: doc.to_string(),
        inputs,
        returns_struct: None,
        outputs: vec![Output { field: None, shape, roots }],
        with_trig: false,
    }
}

/// The functions emitted for `model`, in emission order.
pub fn catalog(model: &Model) -> Vec<Function> {
    let n = model.points.len();
    let nb = model.bodies.len();
    let dof = model.layout.dof();
    let pts =
        |f: fn(&crate::model::PointKinematics) -> [ExprId; 3]| model.points.iter().flat_map(f).collect::<Vec<_>>();
    let bod = |f: fn(&crate::model::BodyKinematics) -> [ExprId; 3]| model.bodies.iter().flat_map(f).collect::<Vec<_>>();
    let positions = pts(|p| p.position);
    let velocities = pts(|p| p.velocity);
    let accelerations = pts(|p| p.acceleration);
    let rotations: Vec<ExprId> =
        model.bodies.iter().flat_map(|b| b.rotation.iter().flatten().copied().collect::<Vec<_>>()).collect();
    let jacobians: Vec<ExprId> = model
        .linear_jacobians
        .iter()
        .flat_map(|cols| (0..3).flat_map(move |r| cols.iter().map(move |c| c[r])))
        .collect();
    let end_jacobian: Vec<ExprId> = (0..6).flat_map(|r| model.end_jacobian.iter().map(move |c| c[r])).collect();
    let field = |field, shape, roots| Output { field: Some(field), shape, roots };
    let mut out = vec![
        single("positions", "Positions of every named point \\[m\\], ground frame, indexed by [`Point`].", Inputs::Q, Shape::Vector3Array(n), positions.clone()),
        single("velocities", "Linear velocities of every named point \\[m/s\\], ground frame.", Inputs::Q_QD, Shape::Vector3Array(n), velocities.clone()),
        single("accelerations", "Linear accelerations of every named point \\[m/s²\\], ground frame.", Inputs::Q_QD_QDD, Shape::Vector3Array(n), accelerations.clone()),
        Function {
            name: "point_kinematics",
            doc: "Positions, velocities and accelerations of every named point in one pass, sharing every subexpression.".into(),
            inputs: Inputs::Q_QD_QDD,
            returns_struct: Some("PointKinematics"),
            outputs: vec![
                field("position", Shape::Vector3Array(n), positions),
                field("velocity", Shape::Vector3Array(n), velocities),
                field("acceleration", Shape::Vector3Array(n), accelerations),
            ],
            with_trig: false,
        }
        .trig_twin(),
        single("link_orientations", "Orientation of every body (body → ground rotation), indexed by body: ground first, then one per joint in [`BODY_NAMES`] order.", Inputs::Q, Shape::Matrix3Array(nb), rotations),
        single("link_angular_velocities", "Angular velocity of every body \\[rad/s\\], ground frame.", Inputs::Q_QD, Shape::Vector3Array(nb), bod(|b| b.angular_velocity)),
        single("link_angular_accelerations", "Angular acceleration of every body \\[rad/s²\\], ground frame.", Inputs::Q_QD_QDD, Shape::Vector3Array(nb), bod(|b| b.angular_acceleration)),
        single("linear_jacobians", "Linear Jacobian `∂v/∂q̇` of every named point: 3 × DOF, rows x y z (ground frame), columns in coordinate order.", Inputs::Q, Shape::MatrixArray(3, dof, n), jacobians),
        single("end_jacobian", "Geometric Jacobian of the end point, 6 × DOF: rows 0–2 its linear velocity, rows 3–5 its body's angular velocity, ground frame.", Inputs::Q, Shape::Matrix(6, dof), end_jacobian).trig_twin(),
        single("end_jacobian_dot_qd", "`J̇ q̇` of the end point (6 rows, same order as [`end_jacobian`]): its linear and angular acceleration at `q̈ = 0`.", Inputs::Q_QD, Shape::Vector(6), model.end_jacobian_dot_qd.to_vec()),
        single("gravity", "The gravity acceleration vector \\[m/s²\\], ground frame.", Inputs::PARAMS, Shape::Vector3, model.gravity.to_vec()),
    ];
    if !model.layout.inertias.is_empty() {
        out.extend(dynamics_functions(model));
    }
    out.extend(regressor_functions(model));
    out.extend(grasp_functions(model));
    out.extend(derivative_functions(model));
    out
}

/// The derivatives of the inverse dynamics (`model::Derivatives`), emitted
/// with mass data; last, so that the other functions keep their order.
fn derivative_functions(model: &Model) -> Vec<Function> {
    let Some(d) = &model.derivatives else { return Vec::new() };
    let dof = model.layout.dof();
    let n = model.layout.interaction_points.len();
    let flat = |m: &[Vec<ExprId>]| m.iter().flatten().copied().collect::<Vec<_>>();
    let square =
        |field, m: &[Vec<ExprId>]| Output { field: Some(field), shape: Shape::Matrix(dof, dof), roots: flat(m) };
    let forces: Vec<ExprId> = d.total_dforces.iter().flat_map(|rows| rows.iter().flatten().copied()).collect();
    let all = Inputs { forces: true, disturbance: true, ..Inputs::Q_QD_QDD };
    vec![
        Function {
            name: "rigid_body_torque_derivatives",
            doc: "The partial derivatives of [`rigid_body_torque`] (M q̈ + C q̇ + g): `dtau_dq[(i, j)]` = ∂τ_i/∂q_j, `dtau_dqd[(i, j)]` = ∂τ_i/∂q̇_j (∂τ/∂q̈ is [`mass_matrix`]), what numeric libraries call the RNEA derivatives. Exact, from differentiating the Newton–Euler pass symbolically (forward mode over its intermediate vectors).".into(),
            inputs: Inputs::Q_QD_QDD,
            returns_struct: Some("TorqueDerivatives"),
            outputs: vec![square("dtau_dq", &d.rigid_dq), square("dtau_dqd", &d.rigid_dqd)],
            with_trig: false,
        }
        .trig_twin(),
        Function {
            name: "inverse_dynamics_derivatives",
            doc: "The partial derivatives of [`inverse_dynamics`] (the paper's complete eq. (18), friction and interaction forces included): `dtau_dq[(i, j)]` = ∂τ_i/∂q_j, `dtau_dqd[(i, j)]` = ∂τ_i/∂q̇_j, and `dtau_dforces[k]` = ∂τ/∂Γ_k = −J_kᵀ (DOF × 3, the linear Jacobian of interaction point k transposed, negated because eq. (18) subtracts Σ J_kᵀ Γ_k). ∂τ/∂q̈ is [`mass_matrix`] and ∂τ/∂λ_u is −1. The exact Coulomb law sign(q̇) counts as flat (derivative 0 away from q̇ = 0); the smooth law tanh(q̇/ε) is differentiated exactly.".into(),
            inputs: all,
            returns_struct: Some("InverseDynamicsDerivatives"),
            outputs: vec![
                square("dtau_dq", &d.total_dq),
                square("dtau_dqd", &d.total_dqd),
                Output { field: Some("dtau_dforces"), shape: Shape::MatrixArray(dof, 3, n), roots: forces },
            ],
            with_trig: false,
        }
        .trig_twin(),
        single(
            "interaction_velocity_derivatives",
            "The partial derivatives `∂v_k/∂q` of the ground-frame velocity of every interaction point k, in [`INTERACTION_POINTS`] order: 3 × DOF, rows x y z, `[(r, j)]` = ∂v_k,r/∂q_j \\[m/s per rad or per m\\]. (∂v_k/∂q̇ is the point's linear Jacobian, in [`linear_jacobians`].)",
            Inputs::Q_QD,
            Shape::MatrixArray(3, dof, n),
            d.interaction_velocity_dq.iter().flat_map(|rows| rows.iter().flatten().copied()).collect(),
        ),
    ]
}

/// The grasp functions (eqs. 7–8), emitted for a layout with a `grasp:` key;
/// `inverse_dynamics_with_object` only with mass data too.
fn grasp_functions(model: &Model) -> Vec<Function> {
    let Some(g) = &model.grasp else { return Vec::new() };
    let dof = model.layout.dof();
    let field = |field, shape, roots: Vec<ExprId>| Output { field: Some(field), shape, roots };
    let mut out = vec![Function {
        name: "grasp",
        doc: "The grasped object (the paper's eqs. 7–8) at a state: its acceleration in the jaw frame (x = jaw normal), the tangential force [F_y, F_z] each jaw supplies, N_L − N_R, the least normal force on the less loaded jaw that holds it for every friction coefficient in the layout's range (N_min = sqrt(F_y² + F_z²) / μ_min), the force below which it slips for every coefficient, the contact compression N_min / k, and the joint torques J_Gᵀ m (a_G − g) its load adds (eq. 7). See [`Grasp`].".into(),
        inputs: Inputs::Q_QD_QDD,
        returns_struct: Some("Grasp"),
        outputs: vec![
            field("object_acceleration", Shape::Vector3, g.object_acceleration.to_vec()),
            field("friction_per_jaw", Shape::Vector(2), g.friction_per_jaw.to_vec()),
            field("normal_force_difference", Shape::Scalar, vec![g.normal_force_difference]),
            field("normal_force_min", Shape::Scalar, vec![g.normal_force_min]),
            field("normal_force_slip", Shape::Scalar, vec![g.normal_force_slip]),
            field("squeeze_min", Shape::Scalar, vec![g.squeeze_min]),
            field("joint_torque", Shape::Vector(dof), g.joint_torque.clone()),
        ],
        with_trig: false,
    }];
    if !g.inverse_dynamics_with_object.is_empty() {
        let all = Inputs { forces: true, disturbance: true, ..Inputs::Q_QD_QDD };
        out.push(single(
            "inverse_dynamics_with_object",
            "Inverse dynamics of the arm holding the grasped object (the paper's eq. 7): [`inverse_dynamics`] plus the object's load J_Gᵀ m (a_G − g) at the grasp point, the object a point mass moving with the jaws.",
            all,
            Shape::Vector(dof),
            g.inverse_dynamics_with_object.clone(),
        ));
    }
    out
}

/// The regressor functions, emitted when the model has a regressor.
fn regressor_functions(model: &Model) -> Vec<Function> {
    let Some(reg) = &model.regressor else { return Vec::new() };
    let dof = model.layout.dof();
    let (n, nb) = (reg.len(), reg.base.len());
    let inertial = reg.parameters.iter().filter(|p| matches!(p, StandardParameter::Body { .. })).count();
    let flat = |rows: &[Vec<ExprId>]| rows.iter().flatten().copied().collect::<Vec<_>>();
    vec![
        single("regressor", "The regressor Y(q, q̇, q̈), DOF × N_STANDARD: `regressor(q, qd, qdd, p) * standard_parameters(p)` is M q̈ + C q̇ + g + τ_f (eq. (18) without the interaction forces and λ_u); columns in [`STANDARD_PARAMETER_NAMES`] order.", Inputs::Q_QD_QDD, Shape::Matrix(dof, n), flat(&reg.rows)).trig_twin(),
        single("rigid_body_regressor", "The rigid-body part of [`regressor`], DOF × N_INERTIAL: its first N_INERTIAL columns (ten per moving body, in [`STANDARD_PARAMETER_NAMES`] order), so that `rigid_body_regressor(q, qd, qdd, p)` times those parameters is M q̈ + C q̇ + g without friction — what a rigid-body library's joint-torque regressor returns.", Inputs::Q_QD_QDD, Shape::Matrix(dof, inertial), reg.rows.iter().flat_map(|r| r[..inertial].iter().copied()).collect()),
        single("standard_parameters", "The standard parameters π of `p`, in [`STANDARD_PARAMETER_NAMES`] order: per moving body m \\[kg\\], m c \\[kg·m\\] and the inertia about the body origin \\[kg·m²\\] (body frame), then the friction coefficients.", Inputs::PARAMS, Shape::Vector(n), reg.values.clone()),
        single("base_regressor", "The base regressor Y_B(q, q̇, q̈), DOF × N_BASE, of full column rank: `base_regressor(q, qd, qdd, p) * base_parameters(p)` equals `regressor(q, qd, qdd, p) * standard_parameters(p)`; columns in [`BASE_PARAMETER_NAMES`] order.", Inputs::Q_QD_QDD, Shape::Matrix(dof, nb), flat(&reg.base.rows)),
        single("base_parameters", "The base parameters of `p`, in [`BASE_PARAMETER_NAMES`] order: combinations of the standard parameters whose coefficients depend on the lengths in `p`.", Inputs::PARAMS, Shape::Vector(nb), reg.base.values.clone()),
    ]
}

/// The dynamics functions, emitted when the layout has mass data.
fn dynamics_functions(model: &Model) -> Vec<Function> {
    let d = &model.dynamics;
    let dof = model.layout.dof();
    let matrix = |m: &[Vec<ExprId>]| m.iter().flatten().copied().collect::<Vec<_>>();
    let all = Inputs { forces: true, disturbance: true, ..Inputs::Q_QD_QDD };
    let vector = Shape::Vector(dof);
    let field =
        |field, roots: &[ExprId]| Output { field: Some(field), shape: Shape::Vector(dof), roots: roots.to_vec() };
    vec![
        single("mass_matrix", "The mass matrix M(q) \\[kg·m² / kg·m / kg\\], symmetric positive definite.", Inputs::Q, Shape::Matrix(dof, dof), matrix(&d.mass_matrix)).trig_twin(),
        single("coriolis_matrix", "The Coriolis/centrifugal matrix C(q, q̇) from the Christoffel symbols of M (so Ṁ − 2C is skew-symmetric).", Inputs::Q_QD, Shape::Matrix(dof, dof), matrix(&d.coriolis_matrix)),
        single("coriolis", "Coriolis and centrifugal torques C(q, q̇) q̇ (the paper's V(θ, θ̇)).", Inputs::Q_QD, vector, d.coriolis.clone()),
        single("gravity_torque", "Gravity torques g(q): the joint torques that hold the arm still.", Inputs::Q, vector, d.gravity.clone()).trig_twin(),
        single("inertial_torque", "Inertial torques M(q) q̈.", Inputs::Q_QD_QDD, vector, d.inertial.clone()),
        single("friction_torque", "Friction τ_f = τ_r (joints: viscous + Coulomb) + τ_s (link skin at the contact points), the torque that overcomes it.", Inputs::Q_QD, vector, d.friction.clone()),
        single("external_torque", "Interaction torques Σ_j J_jᵀ Γ_j of the forces `forces[j]` \\[N, ground frame\\] at the interaction points, in [`INTERACTION_POINTS`] order.", Inputs { forces: true, ..Inputs::Q }, vector, d.external.clone()),
        single("kinetic_energy", "Kinetic energy T = ½ q̇ᵀ M q̇ \\[J\\].", Inputs::Q_QD, Shape::Scalar, vec![d.kinetic_energy]),
        single("potential_energy", "Gravitational potential energy V = −Σ m gᵀ p_c \\[J\\] (zero at the origin's height).", Inputs::Q, Shape::Scalar, vec![d.potential_energy]),
        single("rigid_body_torque", "Rigid-body inverse dynamics M q̈ + C q̇ + g (no friction, no external forces) in one Newton–Euler pass: what numeric libraries call RNEA.", Inputs::Q_QD_QDD, vector, d.rigid_body.clone()).trig_twin(),
        single("inverse_dynamics", "Inverse dynamics, the paper's eq. (18): τ = M q̈ + C q̇ + g + τ_f − Σ_j J_jᵀ Γ_j − λ_u, in one Newton–Euler pass.", all, vector, d.total.clone()).trig_twin(),
        Function {
            name: "inverse_dynamics_breakdown",
            doc: "Inverse dynamics with the paper's torque breakdown (Fig. 23): inertial M q̈, Coriolis C q̇, gravity g, friction τ_f, external Σ JᵀΓ (+ λ_u), total τ.".into(),
            inputs: all,
            returns_struct: Some("TorqueBreakdown"),
            outputs: vec![
                field("inertial", &d.inertial),
                field("coriolis", &d.coriolis),
                field("gravity", &d.gravity),
                field("friction", &d.friction),
                field("external", &d.external),
                field("total", &d.total),
            ],
            with_trig: false,
        },
        Function {
            name: "dynamics_terms",
            doc: "M(q), C(q, q̇) q̇, g(q) and the end point's geometric Jacobian in one pass, sharing trigonometry and every subexpression (for controllers that need them together).".into(),
            inputs: Inputs::Q_QD,
            returns_struct: Some("DynamicsTerms"),
            outputs: vec![
                Output { field: Some("mass_matrix"), shape: Shape::Matrix(dof, dof), roots: matrix(&d.mass_matrix) },
                field("coriolis", &d.coriolis),
                field("gravity", &d.gravity),
                Output { field: Some("end_jacobian"), shape: Shape::Matrix(6, dof), roots: (0..6).flat_map(|r| model.end_jacobian.iter().map(move |c| c[r])).collect() },
            ],
            with_trig: false,
        }
        .trig_twin(),
        Function {
            name: "mass_matrix_and_bias",
            doc: "M(q) and the bias τ(q̈ = 0) = C q̇ + g + τ_f − Σ JᵀΓ − λ_u in one pass, sharing trigonometry: what [`forward_dynamics`] solves with.".into(),
            inputs: Inputs { qdd: false, ..all },
            returns_struct: Some("MassAndBias"),
            outputs: vec![
                Output { field: Some("mass_matrix"), shape: Shape::Matrix(dof, dof), roots: matrix(&d.mass_matrix) },
                field("bias", &d.bias),
            ],
            with_trig: false,
        }
        .trig_twin(),
        Function {
            name: "mass_matrix_and_rigid_bias",
            doc: "M(q) and the rigid-body bias C q̇ + g (no friction, no external forces) in one Newton–Euler pass at q̈ = 0, sharing trigonometry and subexpressions: what [`rigid_body_forward_dynamics`] solves with.".into(),
            inputs: Inputs::Q_QD,
            returns_struct: Some("MassAndRigidBias"),
            outputs: vec![
                Output { field: Some("mass_matrix"), shape: Shape::Matrix(dof, dof), roots: matrix(&d.mass_matrix) },
                field("bias", &d.rigid_bias),
            ],
            with_trig: false,
        }
        .trig_twin(),
    ]
}
