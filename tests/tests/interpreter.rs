//! The symbolic model, evaluated by modelgen's own interpreter
//! (`Model::new` + `pool.eval`), against the emitted, scheduled straight-line
//! code of every shipped module, at `STATES` seeded random states per size
//! preset: every root of every emitted function must agree to 1e-12 relative
//! (`|a − b| ≤ 1e-12 · max(1, |b|)`). This checks scheduling, common
//! subexpressions, constant folding and formatting of the emitter, not the
//! kinematics themselves (see `kinematics_reference.rs` for those).

use modelgen::expr::Env;
use modelgen::{Layout, Model, Side};
use modelgen_tests::adapter::{self, Module, Worst};
use modelgen_tests::emitted_module;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Random states per size preset.
const STATES: usize = 50;
/// Relative tolerance between interpreter and emitted code.
const TOL: f64 = 1e-12;

/// The functions every module emits, in emission order.
const FUNCTIONS: [&str; 11] = [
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
];

/// Compares the interpreter with `module` for the layout `file` built for `side`.
fn run(module: Module, file: &str, side: Side, seed: u64) {
    let path = format!("{}/../generated/layouts/{file}", env!("CARGO_MANIFEST_DIR"));
    let layout = Layout::from_file(&path).unwrap().with_side(side);
    let model = Model::new(&layout);
    let functions = modelgen::emit::functions(&model);
    let names: Vec<&str> = functions.iter().map(|f| f.name).collect();
    assert_eq!(names, FUNCTIONS, "{file}: the emitted function list changed");
    let label = format!("{} ({file}, {side:?})", layout.name);
    let mut worst = Worst::new(TOL);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for size in 0..layout.sizes.len() {
        let params = layout.parameter_values(size);
        for n in 0..STATES {
            let state = adapter::random_state(&mut rng, &layout);
            let env =
                Env { params: &params, q: state.q.as_slice(), qd: state.qd.as_slice(), qdd: state.qdd.as_slice(), ext: &[] };
            let emitted = (module.eval)(size, &state).functions();
            for (function, (name, values)) in functions.iter().zip(&emitted) {
                assert_eq!(function.name, *name);
                let interpreted = model.pool.eval(&function.roots(), &env);
                let preset = &layout.sizes[size].name;
                worst.check(values, &interpreted, || {
                    format!("{label}, size {preset}, state #{n} ({state}): {name} (root order)")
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
            run(emitted_module!(modelgen_generated::$module), $file, Side::$side, $seed);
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
    let covered =
        ["elbow.yaml", "scara.yaml", "shoulder_elbow.yaml", "upper_limb.yaml", "upper_limb_serial.yaml", "wrist.yaml"];
    assert_eq!(files, covered);
}
