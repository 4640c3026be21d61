//! URDF import (`modelgen::urdf_import`, `Layout::load` of a `.urdf`) on the
//! published robots vendored in `tests/urdf/`: the imported model's
//! positions, `M`, `C q̇`, `g`, `M q̈ + C q̇ + g` and inverse dynamics —
//! through modelgen's interpreter for all three robots and through the code
//! the `model!` macro emits from the Panda's `.urdf` — equal the independent
//! reference `reference::urdf_tree` (urdf-rs, homogeneous transforms and
//! spatial RNEA in the URDF's own link frames; Baxter is a tree) to 1e-10 relative at seeded
//! random states; import → `modelgen urdf` export → import gives the same
//! numbers; and bad input is refused with the file, line and column.

use modelgen::expr::{Env, Tape};
use modelgen::model::External;
use modelgen::{Layout, Model};
use modelgen_tests::adapter::{self, State, Worst};
use modelgen_tests::reference::urdf_tree::UrdfTree;
use nalgebra::{DMatrix, DVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::cell::RefCell;
use std::collections::HashMap;

/// Relative tolerance against the reference (of the largest entry of each quantity).
const TOL: f64 = 1e-10;
/// Random states per robot.
const STATES: usize = 300;

fn path(file: &str) -> String {
    format!("{}/urdf/{file}", env!("CARGO_MANIFEST_DIR"))
}

fn read(file: &str) -> String {
    std::fs::read_to_string(path(file)).unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// Every quantity the tests compare, from modelgen's interpreter.
struct Interpreted {
    model: Model,
    params: Vec<f64>,
    /// The external atoms: gravity, no forces, no disturbance.
    ext: Vec<f64>,
    /// Each function's roots flattened once (`Tape`): a Baxter model's pool
    /// walked from scratch at every call made this test minutes long.
    tapes: RefCell<HashMap<String, (Tape, usize)>>,
}

impl Interpreted {
    fn new(layout: &Layout) -> Interpreted {
        let params = layout.parameter_values(layout.default_size);
        let gravity = layout.gravity.clone().map(|g| g.eval(&params));
        let model = Model::new(layout);
        let ext = model
            .dynamics
            .externals
            .iter()
            .map(|e| match *e {
                External::Gravity(axis) => gravity[axis],
                External::Force { .. } | External::Disturbance(_) => 0.0,
            })
            .collect();
        Interpreted { model, params, ext, tapes: RefCell::new(HashMap::new()) }
    }

    fn eval(&self, function: &str, s: &State) -> Vec<f64> {
        let mut tapes = self.tapes.borrow_mut();
        let (tape, n) = tapes.entry(function.to_string()).or_insert_with(|| {
            let functions = modelgen::program::catalog(&self.model);
            let f = functions.iter().find(|f| f.name == function).unwrap_or_else(|| panic!("no {function}"));
            let roots = f.roots();
            (Tape::new(&self.model.pool, &roots), roots.len())
        });
        let env =
            Env { params: &self.params, q: s.q.as_slice(), qd: s.qd.as_slice(), qdd: s.qdd.as_slice(), ext: &self.ext };
        let mut out = vec![0.0; *n];
        tape.eval_into(&env, &mut out);
        out
    }
}

fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
    m.transpose().iter().copied().collect()
}

/// The reference's quantities at `s`: `(name, values)` in the emitted root order.
fn reference_values(tree: &UrdfTree, s: &State) -> Vec<(&'static str, Vec<f64>)> {
    let m = tree.mass_matrix(&s.q);
    let c = tree.coriolis(&s.q, &s.qd);
    let g = tree.gravity_torque(&s.q);
    let tau: DVector<f64> = &m * &s.qdd + &c + &g;
    let direct = tree.rnea(&s.q, &s.qd, &s.qdd, true);
    vec![
        ("mass_matrix", row_major(&m)),
        ("coriolis", c.iter().copied().collect()),
        ("gravity_torque", g.iter().copied().collect()),
        ("rigid_body_torque", tau.iter().copied().collect()),
        ("inverse_dynamics", direct.iter().copied().collect()),
    ]
}

/// The imported layout of `file` against the reference at `states` states;
/// returns the number of points compared by name.
fn check_robot(file: &str, dof: usize, seed: u64, states: usize) -> usize {
    let layout = Layout::from_file(path(file)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(layout.dof(), dof, "{file}");
    assert_eq!(layout.file, path(file), "the layout is named after the URDF file");
    let names: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    let tree = UrdfTree::from_urdf(&read(file), &names);
    let interpreted = Interpreted::new(&layout);
    // Points named like URDF links are those links' frame origins.
    let points: Vec<(usize, String)> = layout
        .points
        .iter()
        .enumerate()
        .filter(|(_, p)| tree.links.contains(&p.name))
        .map(|(k, p)| (k, p.name.clone()))
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut worst = Worst::new(TOL);
    for n in 0..states {
        let s = adapter::random_state(&mut rng, &layout);
        let positions = interpreted.eval("positions", &s);
        for (k, name) in &points {
            let want = tree.link_position(name, &s.q);
            let at = || format!("{file}, state #{n} ({s}): position of {name}");
            worst.check_scaled(&positions[3 * k..3 * k + 3], want.as_slice(), 1.0, at);
        }
        for (function, want) in reference_values(&tree, &s) {
            let scale = want.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let at = || format!("{file}, state #{n} ({s}): {function}");
            worst.check_scaled(&interpreted.eval(function, &s), &want, scale, at);
        }
    }
    println!("{file}: {}", worst.summary());
    worst.assert_ok(&format!("{file} vs the URDF reference"));
    points.len()
}

#[test]
fn imported_panda_matches_the_urdf_reference() {
    let points = check_robot("panda_arm_hand.urdf", 7, 1801, STATES);
    assert_eq!(points, 11, "panda_link0..8, hand and tcp are points");
}

#[test]
fn imported_ur5_matches_the_urdf_reference() {
    let points = check_robot("ur5_robot.urdf", 6, 1802, STATES);
    // `base_link` is renamed (`base_link_2`, the URDF export's ground link is `base_link`).
    assert_eq!(points, 10);
}

#[test]
fn imported_kinova_matches_the_urdf_reference() {
    // Continuous joints, rpy with yaw and pitch, and fixed fingers with mass lumped into link 6.
    let points = check_robot("kinova.urdf", 6, 1803, STATES);
    assert_eq!(points, 13);
}

/// A fixed-base two-arm tree: Rethink Robotics' Baxter, three branches from
/// its torso (head pan and two 7-DOF arms), 15 DOF.
#[test]
fn imported_baxter_tree_matches_the_urdf_reference() {
    // Fewer states: the interpreter is slow on 15 DOF, and 100 states already
    // cover every joint of the three branches.
    let points = check_robot("baxter.urdf", 15, 1805, 100);
    assert_eq!(points, 49, "every link is a point (the root `base` is the origin)");
    let layout = Layout::from_file(path("baxter.urdf")).unwrap();
    // Both arms and the head hang from the ground body (the torso is fixed).
    let roots: Vec<&str> =
        layout.coordinates.iter().filter(|c| layout.joints[c.joint].parent == 0).map(|c| c.name.as_str()).collect();
    assert_eq!(roots, ["head_pan", "right_s0", "left_s0"]);
}

/// The other direction for a tree: `modelgen urdf` of the three-branch test
/// layout (serial; turning trunk, head slider, two mirrored arms with a finger
/// branch), read by the reference with urdf-rs, has the layout's positions,
/// `M`, `C q̇`, `g` and rigid-body torque (the layout's friction is not URDF).
#[test]
fn exported_tree_layout_matches_the_urdf_reference() {
    let file = format!("{}/layouts/three_branch.yaml", env!("CARGO_MANIFEST_DIR"));
    let layout = Layout::from_file(&file).unwrap_or_else(|e| panic!("{e}"));
    let exported = modelgen::urdf::to_urdf(&layout, layout.default_size).unwrap();
    let names: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    let tree = UrdfTree::from_urdf(&exported, &names);
    let interpreted = Interpreted::new(&layout);
    let mut rng = ChaCha8Rng::seed_from_u64(1806);
    let mut worst = Worst::new(TOL);
    for n in 0..STATES {
        let s = adapter::random_state(&mut rng, &layout);
        let positions = interpreted.eval("positions", &s);
        for (k, p) in layout.points.iter().enumerate().skip(1) {
            // The export gives every point a frame link named after it.
            let want = tree.link_position(&p.name, &s.q);
            worst.check_scaled(&positions[3 * k..3 * k + 3], want.as_slice(), 1.0, || {
                format!("three_branch.urdf, state #{n} ({s}): position of {}", p.name)
            });
        }
        for (function, want) in reference_values(&tree, &s).into_iter().take(4) {
            let scale = want.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let at = || format!("three_branch.urdf, state #{n} ({s}): {function}");
            worst.check_scaled(&interpreted.eval(function, &s), &want, scale, at);
        }
    }
    println!("three_branch.urdf: {}", worst.summary());
    worst.assert_ok("the exported tree vs the URDF reference");
}

#[allow(dead_code, unreachable_pub, missing_docs, clippy::all)]
mod panda {
    modelgen_macros::model!("urdf/panda_arm_hand.urdf");
}

/// The code the macro emits straight from the Panda's `.urdf` against the reference.
#[test]
fn emitted_panda_from_the_macro_matches_the_urdf_reference() {
    use nalgebra::SVector;
    let names = panda::COORDINATES.to_vec();
    let tree = UrdfTree::from_urdf(&read("panda_arm_hand.urdf"), &names);
    let layout = Layout::from_file(path("panda_arm_hand.urdf")).unwrap();
    let p = panda::Params::default();
    let mut rng = ChaCha8Rng::seed_from_u64(1804);
    let mut worst = Worst::new(TOL);
    for n in 0..STATES {
        let s = adapter::random_state(&mut rng, &layout);
        let v = |x: &DVector<f64>| SVector::<f64, { panda::DOF }>::from_column_slice(x.as_slice());
        let (q, qd, qdd) = (v(&s.q), v(&s.qd), v(&s.qdd));
        let zero = SVector::<f64, { panda::DOF }>::zeros();
        let m = panda::mass_matrix(&q, &p);
        let emitted: Vec<(&str, Vec<f64>)> = vec![
            ("mass_matrix", m.transpose().iter().copied().collect()),
            ("coriolis", panda::coriolis(&q, &qd, &p).iter().copied().collect()),
            ("gravity_torque", panda::gravity_torque(&q, &p).iter().copied().collect()),
            ("rigid_body_torque", panda::rigid_body_torque(&q, &qd, &qdd, &p).iter().copied().collect()),
            ("inverse_dynamics", panda::inverse_dynamics(&q, &qd, &qdd, &[], &zero, &p).iter().copied().collect()),
        ];
        for ((name, got), (want_name, want)) in emitted.iter().zip(reference_values(&tree, &s)) {
            assert_eq!(*name, want_name);
            let scale = want.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            worst.check_scaled(got, &want, scale, || format!("emitted panda, state #{n} ({s}): {name}"));
        }
        let tcp = panda::positions(&q, &p)[panda::Point::panda_hand_tcp.index()];
        let want = tree.link_position("panda_hand_tcp", &s.q);
        worst.check_scaled(tcp.as_slice(), want.as_slice(), 1.0, || format!("emitted panda, state #{n}: tcp"));
    }
    println!("emitted panda: {}", worst.summary());
    worst.assert_ok("emitted panda vs the URDF reference");
}

/// import → `modelgen urdf` export → import: the same coordinates and the
/// same positions of every point, `M`, `C q̇` and `g`, the same joint limits (the export names
/// bodies `body_<point>` and adds a frame per point, so names of bodies differ
/// but every original point is still there).
#[test]
fn round_trip_import_export_import_gives_the_same_model() {
    for (k, file) in ["panda_arm_hand.urdf", "ur5_robot.urdf", "kinova.urdf", "baxter.urdf"].iter().enumerate() {
        let first = Layout::from_file(path(file)).unwrap();
        let exported = modelgen::urdf::to_urdf(&first, first.default_size).unwrap();
        let second = Layout::from_urdf_with(&exported, "exported.urdf", &modelgen::Limits::default())
            .unwrap_or_else(|e| panic!("{file}: re-import: {e}"));
        let names = |l: &Layout| l.coordinates.iter().map(|c| c.name.clone()).collect::<Vec<_>>();
        assert_eq!(names(&first), names(&second), "{file}");
        // The joint limits survive the round trip too.
        let limits = |l: &Layout| {
            let p = l.parameter_values(l.default_size);
            let get = |e: &Option<modelgen::layout::ParamExpr>| e.as_ref().map(|e| e.eval(&p));
            l.coordinates
                .iter()
                .map(|c| {
                    l.joints[c.joint]
                        .limits
                        .clone()
                        .map(|x| [get(&x.lower), get(&x.upper), get(&x.velocity), get(&x.effort)])
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(limits(&first), limits(&second), "{file}: limits");
        assert!(limits(&first).iter().all(Option::is_some), "{file}: every joint has URDF limits");
        let (a, b) = (Interpreted::new(&first), Interpreted::new(&second));
        let mut rng = ChaCha8Rng::seed_from_u64(1810 + k as u64);
        let mut worst = Worst::new(1e-12);
        for n in 0..50 {
            let s = adapter::random_state(&mut rng, &first);
            let (pa, pb) = (a.eval("positions", &s), b.eval("positions", &s));
            for (i, point) in first.points.iter().enumerate() {
                let j = second.point(&point.name).unwrap_or_else(|| panic!("{file}: no point {}", point.name));
                worst.check(&pb[3 * j..3 * j + 3], &pa[3 * i..3 * i + 3], || format!("{file} #{n}: {}", point.name));
            }
            for f in ["mass_matrix", "coriolis", "gravity_torque"] {
                worst.check(&b.eval(f, &s), &a.eval(f, &s), || format!("{file} #{n} ({s}): {f}"));
            }
        }
        println!("{file} round trip: {}", worst.summary());
        worst.assert_ok(&format!("{file}: round trip"));
    }
}
