//! The functions a model emits: each a name, its inputs, and output roots with
//! a shape. Emission, operation counts and the CLI all read this one list.

use crate::expr::ExprId;
use crate::model::Model;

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

/// Which state arguments a function takes (always `q` and the parameters).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Inputs {
    /// `(q, p)`.
    Q,
    /// `(q, qd, p)`.
    QQd,
    /// `(q, qd, qdd, p)`.
    QQdQdd,
    /// `(p)`.
    Params,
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
}

impl Function {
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
    }
}

/// The functions emitted for `model`, in emission order.
pub fn functions(model: &Model) -> Vec<Function> {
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
    vec![
        single("positions", "Positions of every named point [m], ground frame, indexed by [`Point`].", Inputs::Q, Shape::Vector3Array(n), positions.clone()),
        single("velocities", "Linear velocities of every named point [m/s], ground frame.", Inputs::QQd, Shape::Vector3Array(n), velocities.clone()),
        single("accelerations", "Linear accelerations of every named point [m/s²], ground frame.", Inputs::QQdQdd, Shape::Vector3Array(n), accelerations.clone()),
        Function {
            name: "point_kinematics",
            doc: "Positions, velocities and accelerations of every named point in one pass, sharing every subexpression.".into(),
            inputs: Inputs::QQdQdd,
            returns_struct: Some("PointKinematics"),
            outputs: vec![
                field("position", Shape::Vector3Array(n), positions),
                field("velocity", Shape::Vector3Array(n), velocities),
                field("acceleration", Shape::Vector3Array(n), accelerations),
            ],
        },
        single("link_orientations", "Orientation of every body (body → ground rotation), indexed by body: ground first, then one per joint in [`BODY_NAMES`] order.", Inputs::Q, Shape::Matrix3Array(nb), rotations),
        single("link_angular_velocities", "Angular velocity of every body [rad/s], ground frame.", Inputs::QQd, Shape::Vector3Array(nb), bod(|b| b.angular_velocity)),
        single("link_angular_accelerations", "Angular acceleration of every body [rad/s²], ground frame.", Inputs::QQdQdd, Shape::Vector3Array(nb), bod(|b| b.angular_acceleration)),
        single("linear_jacobians", "Linear Jacobian `∂v/∂q̇` of every named point: 3 × DOF, rows x y z (ground frame), columns in coordinate order.", Inputs::Q, Shape::MatrixArray(3, dof, n), jacobians),
        single("end_jacobian", "Geometric Jacobian of the end point, 6 × DOF: rows 0–2 its linear velocity, rows 3–5 its body's angular velocity, ground frame.", Inputs::Q, Shape::Matrix(6, dof), end_jacobian),
        single("end_jacobian_dot_qd", "`J̇ q̇` of the end point (6 rows, same order as [`end_jacobian`]): its linear and angular acceleration at `q̈ = 0`.", Inputs::QQd, Shape::Vector(6), model.end_jacobian_dot_qd.to_vec()),
        single("gravity", "The gravity acceleration vector [m/s²], ground frame.", Inputs::Params, Shape::Vector3, model.gravity.to_vec()),
    ]
}
