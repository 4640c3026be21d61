//! `modelgen eval`: evaluates the model through the symbolic interpreter and
//! prints one JSON object (the contract scripts rely on; see the README).

use super::{Failure, LayoutArgs};
use clap::ValueEnum;
use modelgen::expr::{Env, ExprId};
use modelgen::Model;
use serde_json::{json, Map, Value};

#[derive(Copy, Clone, ValueEnum)]
pub(crate) enum Format {
    Json,
}

#[derive(clap::Args)]
pub(crate) struct EvalArgs {
    #[command(flatten)]
    layout: LayoutArgs,
    /// Size preset (default: the layout's default size).
    #[arg(long)]
    size: Option<String>,
    /// Override a parameter: NAME=VALUE (repeatable).
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
    /// Joint coordinates, comma-separated, in `coordinates` order [rad or m].
    #[arg(long, value_name = "a,b,...", allow_hyphen_values = true)]
    q: String,
    /// Joint rates (default: zeros).
    #[arg(long, value_name = "a,b,...", allow_hyphen_values = true)]
    qd: Option<String>,
    /// Joint accelerations (default: zeros).
    #[arg(long, value_name = "a,b,...", allow_hyphen_values = true)]
    qdd: Option<String>,
    /// Applied joint torques, for `forward_dynamics` (q̈) in the output.
    #[arg(long, value_name = "a,b,...", allow_hyphen_values = true)]
    tau: Option<String>,
    /// External force at an interaction point [N, ground frame] (repeatable).
    #[arg(long = "force", value_name = "POINT=fx,fy,fz", allow_hyphen_values = true)]
    forces: Vec<String>,
    /// The joint-space disturbance λ_u of eq. (18), one value per coordinate
    /// [N m, or N for a prismatic coordinate]: it acts alongside the actuators,
    /// so `torque.total` is lowered by it (default: zeros).
    #[arg(long, value_name = "a,b,...", allow_hyphen_values = true)]
    lambda: Option<String>,
    /// Combined (hybrid) dynamics, the paper's problem 3: these coordinates
    /// (comma-separated names) take their torque from `--tau`, the others
    /// their acceleration from `--qdd`; adds `hybrid_dynamics` {`qdd`, `tau`}
    /// (full vectors) to the output.
    #[arg(long, value_name = "c1,c2,...")]
    torque_joints: Option<String>,
    /// The grasped object (a layout with `grasp:`): adds `grasp` to the output.
    #[command(flatten)]
    grasp: super::grasp::GraspArgs,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    format: Format,
}

/// The values of a per-coordinate flag: one finite number per coordinate.
fn numbers(flag: &str, text: &str, dof: usize) -> Result<Vec<f64>, Failure> {
    super::finite::numbers(flag, text, dof, "one per coordinate, in `coordinates` order")
}

pub(crate) fn run(args: &EvalArgs) -> Result<(), Failure> {
    let mut layout = args.layout.load()?;
    super::grasp::apply(&mut layout, &args.grasp)?;
    let dof = layout.dof();
    let size = super::size_index(&layout, args.size.as_deref())?;
    let mut params = layout.parameter_values(size);
    for assignment in &args.params {
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| Failure(format!("error: --param `{assignment}`: expected NAME=VALUE")))?;
        let index = layout.parameters.iter().position(|p| p.name == name.trim()).ok_or_else(|| {
            let known: Vec<&str> = layout.parameters.iter().map(|p| p.name.as_str()).collect();
            Failure(format!(
                "error: --param: unknown parameter `{name}`; the layout's parameters are: {}",
                known.join(", ")
            ))
        })?;
        params[index] = super::finite::numbers("param", value, 1, &format!("the value of `{}`", name.trim()))?[0];
    }
    let q = numbers("q", &args.q, dof)?;
    let zeros = vec![0.0; dof];
    let qd = match &args.qd {
        Some(t) => numbers("qd", t, dof)?,
        None => zeros.clone(),
    };
    let qdd = match &args.qdd {
        Some(t) => numbers("qdd", t, dof)?,
        None => zeros,
    };
    let model = Model::try_new(&layout, &modelgen::Limits::default())?;
    let mut ext = vec![0.0; model.dynamics.externals.len()];
    for assignment in &args.forces {
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| Failure(format!("error: --force `{assignment}`: expected POINT=fx,fy,fz")))?;
        let known: Vec<&str> = layout.interaction_points.iter().map(|&i| layout.points[i].name.as_str()).collect();
        let j = known.iter().position(|k| *k == name.trim()).ok_or_else(|| {
            Failure(format!(
                "error: --force: `{name}` is not an interaction point; the layout's are: {}",
                known.join(", ")
            ))
        })?;
        for (axis, v) in
            super::finite::numbers("force", value, 3, "force components fx,fy,fz [N]")?.into_iter().enumerate()
        {
            ext[model.dynamics.force_atom(j, axis).expect("an atom per interaction point")] = v;
        }
    }
    if let Some(text) = &args.lambda {
        if layout.inertias.is_empty() {
            return Err(Failure("error: --lambda: the layout has no mass data, so it has no dynamics".into()));
        }
        for (i, v) in numbers("lambda", text, dof)?.into_iter().enumerate() {
            let atom = model.dynamics.externals.iter().position(|e| *e == modelgen::model::External::Disturbance(i));
            ext[atom.expect("an atom per coordinate")] = v;
        }
    }
    let tau = args.tau.as_ref().map(|t| numbers("tau", t, dof)).transpose()?;
    let torque_joints = match &args.torque_joints {
        Some(text) => Some(torque_joints(&layout, text, tau.is_some())?),
        None => None,
    };
    let env = Env { params: &params, q: &q, qd: &qd, qdd: &qdd, ext: &ext };
    let eval = |ids: &[ExprId]| model.pool.eval(ids, &env);
    let mut points = Map::new();
    for (k, p) in layout.points.iter().enumerate() {
        let pk = &model.points[k];
        points.insert(
            p.name.clone(),
            json!({"position": eval(&pk.position), "velocity": eval(&pk.velocity), "acceleration": eval(&pk.acceleration)}),
        );
    }
    let mut links = Map::new();
    for (k, b) in model.bodies.iter().enumerate().skip(1) {
        let rows: Vec<Vec<f64>> = b.rotation.iter().map(|r| eval(r)).collect();
        links.insert(
            layout.joints[k - 1].name.clone(),
            json!({"orientation": rows, "angular_velocity": eval(&b.angular_velocity), "angular_acceleration": eval(&b.angular_acceleration)}),
        );
    }
    let jacobian: Vec<Vec<f64>> =
        (0..6).map(|r| model.end_jacobian.iter().map(|c| eval(&[c[r]])[0]).collect()).collect();
    let parameters: Map<String, Value> =
        layout.parameters.iter().zip(&params).map(|(p, v)| (p.name.clone(), json!(v))).collect();
    let out = json!({
        "layout": layout.name,
        "convention": format!("{:?}", layout.convention).to_lowercase(),
        "side": format!("{:?}", layout.side).to_lowercase(),
        "size": layout.sizes[size].name,
        "parameters": parameters,
        "coordinates": layout.coordinates.iter().map(|c| c.name.clone()).collect::<Vec<_>>(),
        "q": q, "qd": qd, "qdd": qdd,
        "gravity_vector": eval(&model.gravity),
        "points": points,
        "links": links,
        "end_point": layout.points[layout.end_point].name,
        "end_jacobian": jacobian,
        "end_jacobian_dot_qd": eval(&model.end_jacobian_dot_qd),
    });
    let mut out = out;
    if !layout.inertias.is_empty() {
        dynamics(&model, &eval, tau.as_deref(), &mut out)?;
        super::derivatives_json::insert(&model, &env, tau.as_deref(), &mut out)?;
        if let (Some(given), Some(tau)) = (&torque_joints, &tau) {
            hybrid(&model, &eval, given, tau, &qdd, &mut out)?;
        }
        super::regressor_json::insert(&model, &eval, &mut out);
    } else if tau.is_some() || torque_joints.is_some() {
        return Err(Failure("error: --tau/--torque-joints: the layout has no mass data, so it has no dynamics".into()));
    }
    if let Some(grasp) = super::grasp::json(&model, &params, &eval) {
        out.as_object_mut().expect("an object").insert("grasp".into(), grasp);
    }
    let Format::Json = args.format;
    let cause = "the state or a parameter overflowed it, or a parameter divides by zero: check the --q/--qd/--qdd/--tau/--force values and the --param overrides";
    outln!("{}", super::finite::json_text(&out, cause)?);
    Ok(())
}

/// The dynamics keys of the JSON output.
fn dynamics(
    model: &Model,
    eval: &dyn Fn(&[ExprId]) -> Vec<f64>,
    tau: Option<&[f64]>,
    out: &mut Value,
) -> Result<(), Failure> {
    let d = &model.dynamics;
    let rows = |m: &[Vec<ExprId>]| m.iter().map(|r| eval(r)).collect::<Vec<_>>();
    let mass = rows(&d.mass_matrix);
    let o = out.as_object_mut().expect("an object");
    o.insert("mass_matrix".into(), json!(mass));
    o.insert("coriolis_matrix".into(), json!(rows(&d.coriolis_matrix)));
    o.insert("coriolis".into(), json!(eval(&d.coriolis)));
    o.insert("gravity".into(), json!(eval(&d.gravity)));
    o.insert("friction".into(), json!(eval(&d.friction)));
    o.insert("kinetic_energy".into(), json!(eval(&[d.kinetic_energy])[0]));
    o.insert("potential_energy".into(), json!(eval(&[d.potential_energy])[0]));
    o.insert(
        "torque".into(),
        json!({
            "inertial": eval(&d.inertial),
            "coriolis": eval(&d.coriolis),
            "gravity": eval(&d.gravity),
            "friction": eval(&d.friction),
            "external": eval(&d.external),
            "total": eval(&d.total),
        }),
    );
    if let Some(tau) = tau {
        let n = tau.len();
        let m = nalgebra::DMatrix::from_fn(n, n, |i, j| mass[i][j]);
        let bias = eval(&d.bias);
        let rhs = nalgebra::DVector::from_fn(n, |i, _| tau[i] - bias[i]);
        if let Some(path) = super::finite::first_null(&json!([mass, bias])) {
            let what = if path.starts_with("[0]") { "mass_matrix" } else { "bias torque" };
            return Err(Failure(format!(
                "error: forward_dynamics: the {what} entry {} is not finite (NaN or infinite), so q̈ cannot be solved for\n  hint: check the --q/--qd/--force values and the --param overrides",
                &path[3..]
            )));
        }
        let chol = m
            .cholesky()
            .ok_or_else(|| Failure("error: the mass matrix is not positive definite at this state".into()))?;
        o.insert("forward_dynamics".into(), json!(chol.solve(&rhs).iter().copied().collect::<Vec<f64>>()));
    }
    Ok(())
}

/// The coordinates `--torque-joints` names, as a mask (true: torque given).
fn torque_joints(layout: &modelgen::Layout, text: &str, have_tau: bool) -> Result<Vec<bool>, Failure> {
    let names: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    let mut mask = vec![false; names.len()];
    for name in text.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        let Some(i) = names.iter().position(|n| *n == name) else {
            return Err(Failure(format!(
                "error: --torque-joints: `{name}` is not a coordinate; the layout's coordinates are: {}",
                names.join(", ")
            )));
        };
        mask[i] = true;
    }
    if !have_tau {
        return Err(Failure(
            "error: --torque-joints needs --tau: the torques of those coordinates (one value per coordinate; the others' entries are not used)".into(),
        ));
    }
    Ok(mask)
}

/// `hybrid_dynamics` on the whole eq. (18) (see `modelgen::sim::combined`).
fn hybrid(
    model: &Model,
    eval: &dyn Fn(&[ExprId]) -> Vec<f64>,
    given_torque: &[bool],
    tau: &[f64],
    qdd_given: &[f64],
    out: &mut Value,
) -> Result<(), Failure> {
    let d = &model.dynamics;
    let n = given_torque.len();
    let mass: Vec<f64> = d.mass_matrix.iter().flat_map(|r| eval(r)).collect();
    let m = nalgebra::DMatrix::from_row_slice(n, n, &mass);
    let bias = nalgebra::DVector::from_vec(eval(&d.bias));
    let (qdd, torque) = modelgen::sim::combined::solve(&m, &bias, given_torque, tau, qdd_given).ok_or_else(|| {
        let names: Vec<&str> =
            (0..n).filter(|&i| given_torque[i]).map(|i| model.layout.coordinates[i].name.as_str()).collect();
        Failure(format!(
            "error: hybrid_dynamics: the mass matrix block of {} is singular (or not positive definite) at this state, so their accelerations are not determined\n  hint: give those coordinates' accelerations instead (leave them out of --torque-joints)",
            names.join(", ")
        ))
    })?;
    let json_vec = |v: &nalgebra::DVector<f64>| v.iter().copied().collect::<Vec<f64>>();
    out.as_object_mut()
        .expect("an object")
        .insert("hybrid_dynamics".into(), json!({"qdd": json_vec(&qdd), "tau": json_vec(&torque)}));
    Ok(())
}
