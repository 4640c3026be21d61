//! The symbolic model, evaluated by modelgen's own interpreter
//! (`Model::new` + `pool.eval`), against the emitted, scheduled straight-line
//! code of every shipped module, at `STATES` seeded random states per size
//! preset: every root of every emitted function must agree to 1e-12 relative
//! (`|a − b| ≤ 1e-12 · max(1, |b|)`). This checks scheduling, common
//! subexpressions, constant folding and formatting of the emitter, not the
//! kinematics themselves (see `kinematics_reference.rs` for those).
//!
//! The dynamics functions (`mass_matrix` … `mass_matrix_and_bias`) are checked
//! the same way; their roots also read external atoms `Var::Ext(i)`, whose
//! meaning is `model.dynamics.externals[i]`: the interpreter's `ext` slice is
//! filled with the same random interaction forces and disturbance λ that the
//! emitted functions receive (and the layout's gravity for gravity atoms).

use modelgen::expr::Env;
use modelgen::model::External;
use modelgen::{Layout, Model, Side};
use modelgen_tests::adapter::{self, DynamicsInput, DynamicsModule, Module, Worst};
use modelgen_tests::{emitted_dynamics, emitted_module};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Random states per size preset.
const STATES: usize = 50;
/// Relative tolerance between interpreter and emitted code.
const TOL: f64 = 1e-12;

/// The functions every module emits, in emission order (the kinematics, then
/// the dynamics: every shipped layout has mass data).
const FUNCTIONS: [&str; 26] = [
    "positions",
    "velocities",
    "accelerations",
    "point_kinematics",
    "link_orientations",
    "link_angular_velocities",
    "link_angular_accelerations",
    "linear_jacobians",
    "end_jacobian",
    "end_jacobian_dot_qd",
    "gravity",
    "mass_matrix",
    "coriolis_matrix",
    "coriolis",
    "gravity_torque",
    "inertial_torque",
    "friction_torque",
    "external_torque",
    "kinetic_energy",
    "potential_energy",
    "rigid_body_torque",
    "inverse_dynamics",
    "inverse_dynamics_breakdown",
    "dynamics_terms",
    "mass_matrix_and_bias",
    "mass_matrix_and_rigid_bias",
];

/// The functions that also get a `_with_trig` twin over a precomputed
/// `JointTrig` (each checked against its plain function in `dynamics_properties.rs`).
const WITH_TRIG: [&str; 9] = [
    "point_kinematics",
    "end_jacobian",
    "mass_matrix",
    "gravity_torque",
    "rigid_body_torque",
    "inverse_dynamics",
    "dynamics_terms",
    "mass_matrix_and_bias",
    "mass_matrix_and_rigid_bias",
];

/// The regressor functions, emitted after [`FUNCTIONS`]; checked against
/// the standard-parameter reference in `regressor_reference.rs`, not here.
const REGRESSOR: [&str; 5] =
    ["regressor", "rigid_body_regressor", "standard_parameters", "base_regressor", "base_parameters"];

/// The grasp functions, emitted last for a layout with `grasp:` (the SCARA);
/// checked against the interpreter and the reference in `grasp.rs`, not here.
const GRASP: [&str; 2] = ["grasp", "inverse_dynamics_with_object"];

/// The derivative functions, emitted after everything else; checked against
/// finite differences and the reference in `derivatives.rs`, not here.
const DERIVATIVES: [&str; 3] =
    ["rigid_body_torque_derivatives", "inverse_dynamics_derivatives", "interaction_velocity_derivatives"];

/// Number of kinematics functions at the head of [`FUNCTIONS`].
const KINEMATICS: usize = 11;

/// The interpreter's `ext` values for `input`, in `model.dynamics.externals` order.
fn externals(model: &Model, input: &DynamicsInput, gravity: &[f64; 3]) -> Vec<f64> {
    let ext = model.dynamics.externals.iter().map(|e| match *e {
        External::Gravity(axis) => gravity[axis],
        External::Force { point, axis } => input.forces[point][axis],
        External::Disturbance(i) => input.lambda[i],
    });
    ext.collect()
}

/// Compares the interpreter with `module` and `dynamics` for the layout `file` built for `side`.
fn run(module: Module, dynamics: DynamicsModule, file: &str, side: Side, seed: u64) {
    let path = format!("{}/../generated/layouts/{file}", env!("CARGO_MANIFEST_DIR"));
    let layout = Layout::from_file(&path).unwrap().with_side(side);
    let model = Model::new(&layout);
    let mut functions = modelgen::program::catalog(&model);
    let names: Vec<&str> = functions.iter().map(|f| f.name).collect();
    let grasp: &[&str] = if layout.grasp.is_some() { &GRASP } else { &[] };
    let expected = [&FUNCTIONS[..], &REGRESSOR[..], grasp, &DERIVATIVES[..]].concat();
    assert_eq!(names, expected, "{file}: the emitted function list changed");
    functions.retain(|f| !REGRESSOR.contains(&f.name) && !GRASP.contains(&f.name) && !DERIVATIVES.contains(&f.name));
    let twins: Vec<&str> = functions.iter().filter(|f| f.with_trig).map(|f| f.name).collect();
    assert_eq!(twins, WITH_TRIG, "{file}: the list of _with_trig twins changed");
    let label = format!("{} ({file}, {side:?})", layout.name);
    let mut worst = Worst::new(TOL);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for size in 0..layout.sizes.len() {
        let params = layout.parameter_values(size);
        for n in 0..STATES {
            let input = adapter::random_dynamics_input(&mut rng, &layout, 50.0, 5.0);
            let state = input.state.clone();
            let gravity = layout.gravity.clone().map(|g| g.eval(&params));
            let ext = externals(&model, &input, &gravity);
            let env = Env {
                params: &params,
                q: state.q.as_slice(),
                qd: state.qd.as_slice(),
                qdd: state.qdd.as_slice(),
                ext: &ext,
            };
            let mut emitted = (module.eval)(size, &state).functions();
            emitted.extend((dynamics.eval)(size, false, &input).functions());
            assert_eq!(emitted.len(), functions.len());
            for (k, (function, (name, values))) in functions.iter().zip(&emitted).enumerate() {
                let shown = || if k < KINEMATICS { state.to_string() } else { input.to_string() };
                assert_eq!(function.name, *name);
                let interpreted = model.pool.eval(&function.roots(), &env);
                let preset = &layout.sizes[size].name;
                worst.check(values, &interpreted, || {
                    format!("{label}, size {preset}, state #{n} ({}): {name} (root order)", shown())
                });
            }
        }
    }
    println!("{label}: {} states: {}", STATES * layout.sizes.len(), worst.summary());
    worst.assert_ok(&format!("{label}: emitted vs interpreter"));
}

/// One `#[test]` per module: `name: module, layout file, side, seed;`.
macro_rules! interpreter_tests {
    ($($test:ident: $module:ident, $file:literal, $side:ident, $seed:literal;)*) => {$(
        #[test]
        #[doc = concat!("Interpreter vs `modelgen_generated::", stringify!($module), "`.")]
        fn $test() {
            let dynamics = emitted_dynamics!(modelgen_generated::$module, []);
            run(emitted_module!(modelgen_generated::$module), dynamics, $file, Side::$side, $seed);
        }
    )*};
}

interpreter_tests! {
    upper_limb_interpreter: upper_limb, "upper_limb.yaml", Right, 11;
    upper_limb_left_interpreter: upper_limb_left, "upper_limb.yaml", Left, 12;
    upper_limb_serial_interpreter: upper_limb_serial, "upper_limb_serial.yaml", Right, 13;
    elbow_interpreter: elbow, "elbow.yaml", Right, 14;
    wrist_interpreter: wrist, "wrist.yaml", Right, 15;
    shoulder_elbow_interpreter: shoulder_elbow, "shoulder_elbow.yaml", Right, 16;
    scara_interpreter: scara, "scara.yaml", Right, 17;
    bilateral_interpreter: bilateral, "bilateral.yaml", Right, 18;
}

/// Every shipped layout file is covered by a test above (a new layout must be added).
#[test]
fn every_shipped_layout_is_covered() {
    let dir = format!("{}/../generated/layouts", env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|f| f.ends_with(".yaml"))
        .collect();
    files.sort();
    let covered = [
        "bilateral.yaml",
        "elbow.yaml",
        "scara.yaml",
        "shoulder_elbow.yaml",
        "upper_limb.yaml",
        "upper_limb_serial.yaml",
        "wrist.yaml",
    ];
    assert_eq!(files, covered);
}
