//! Every shipped generated module against the independent numeric reference
//! (`modelgen_tests::reference`), which shares no code with modelgen's symbolic
//! path: the layout is converted to a reference chain by
//! `modelgen_tests::adapter` and every emitted function is compared at seeded
//! random states, for every size preset.
//!
//! * Exact check (relative 1e-9, component-wise `|a − b| ≤ 1e-9 · max(1, |b|)`)
//!   at `STATES_PER_LAYOUT` states per layout: point positions, velocities,
//!   accelerations (and the same from `point_kinematics`), body orientations,
//!   angular velocities and accelerations, every point's linear Jacobian, the
//!   end point's geometric Jacobian, `J̇ q̇`, and gravity.
//! * Finite-difference check (relative 1e-6) on every `FD_EVERY`-th state: the
//!   emitted velocities, accelerations, ω, α, the end Jacobian and `J̇ q̇`
//!   against the reference's Richardson-extrapolated differences of poses.
//!
//! A failure names the layout, size preset, state (full precision), quantity,
//! point or body, component, both values and the error.

use modelgen::{Layout, Side};
use modelgen_tests::adapter::{self, Constants, Emitted, Module, State, Worst};
use modelgen_tests::emitted_module;
use modelgen_tests::reference::kinematics::{body_motions, point_acceleration_from, point_velocity_from};
use modelgen_tests::reference::{self, finite_difference as fd, Chain, Point};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Random states per layout, split evenly over its size presets.
const STATES_PER_LAYOUT: usize = 1200;
/// Every `FD_EVERY`-th state is also checked against finite differences.
const FD_EVERY: usize = 10;
/// Relative tolerance against the reference's analytic recursions.
const TOL: f64 = 1e-9;
/// Relative tolerance against the reference's finite differences.
const FD_TOL: f64 = 1e-6;

/// The module's constants describe `layout`: names, counts, end point, presets.
fn check_constants(c: &Constants, layout: &Layout) {
    let joints = layout.joints.iter().map(|j| j.name.as_str());
    let bodies: Vec<&str> = std::iter::once("ground").chain(joints).collect();
    let coordinates: Vec<&str> = layout.coordinates.iter().map(|c| c.name.as_str()).collect();
    let points: Vec<&str> = layout.points.iter().map(|p| p.name.as_str()).collect();
    let sizes: Vec<&str> = layout.sizes.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(c.name, layout.name);
    assert_eq!((c.dof, c.n_points, c.n_bodies), (layout.dof(), points.len(), layout.bodies()));
    assert_eq!(c.coordinates, coordinates, "{}: COORDINATES", layout.name);
    assert_eq!(c.point_names, points, "{}: POINT_NAMES", layout.name);
    assert_eq!(c.body_names, bodies, "{}: BODY_NAMES", layout.name);
    assert_eq!(c.end_point, layout.end_point, "{}: END_POINT", layout.name);
    assert_eq!(c.sizes, sizes, "{}: Size::ALL", layout.name);
    assert_eq!(c.default_size, layout.default_size, "{}: Size::DEFAULT", layout.name);
}

/// Compares the emitted values `e` at `s` with the reference's analytic recursions.
fn compare_exact(
    w: &mut Worst,
    chain: &Chain,
    points: &[Point],
    end: usize,
    s: &State,
    e: &Emitted,
    at: &dyn Fn(String) -> String,
) {
    let (q, qd, qdd) = (&s.q, &s.qd, &s.qdd);
    // One outward recursion gives every body's pose and motion (what the
    // reference's per-point functions compute one point at a time).
    let motions = body_motions(chain, q, qd, qdd);
    for (i, pt) in points.iter().enumerate() {
        let m = &motions[pt.body];
        let p = m.position + m.rotation * pt.offset;
        let v = point_velocity_from(m, &pt.offset);
        let a = point_acceleration_from(m, &pt.offset);
        let [pk_p, pk_v, pk_a] = &e.point_kinematics;
        w.check(e.positions[i].as_slice(), p.as_slice(), || at(format!("positions[{i}]")));
        w.check(e.velocities[i].as_slice(), v.as_slice(), || at(format!("velocities[{i}]")));
        w.check(e.accelerations[i].as_slice(), a.as_slice(), || at(format!("accelerations[{i}]")));
        w.check(pk_p[i].as_slice(), p.as_slice(), || at(format!("point_kinematics.position[{i}]")));
        w.check(pk_v[i].as_slice(), v.as_slice(), || at(format!("point_kinematics.velocity[{i}]")));
        w.check(pk_a[i].as_slice(), a.as_slice(), || at(format!("point_kinematics.acceleration[{i}]")));
        let j = reference::point_linear_jacobian(chain, pt, q);
        w.check(e.linear_jacobians[i].as_slice(), j.as_slice(), || at(format!("linear_jacobians[{i}] (column-major)")));
    }
    for (b, m) in motions.iter().enumerate() {
        w.check(e.orientations[b].as_slice(), m.rotation.as_slice(), || {
            at(format!("link_orientations[{b}] (column-major)"))
        });
        w.check(e.angular_velocities[b].as_slice(), m.omega.as_slice(), || at(format!("link_angular_velocities[{b}]")));
        w.check(e.angular_accelerations[b].as_slice(), m.alpha.as_slice(), || {
            at(format!("link_angular_accelerations[{b}]"))
        });
    }
    let jac = reference::geometric_jacobian(chain, &points[end], q);
    w.check(e.end_jacobian.as_slice(), jac.as_slice(), || at("end_jacobian (column-major)".into()));
    let jdqd = reference::jacobian_dot_qd(chain, &points[end], q, qd);
    w.check(e.end_jacobian_dot_qd.as_slice(), jdqd.as_slice(), || at("end_jacobian_dot_qd".into()));
    w.check(e.gravity.as_slice(), chain.gravity.as_slice(), || at("gravity".into()));
}

/// Compares the emitted derivatives with the reference's finite differences of poses.
fn compare_fd(
    w: &mut Worst,
    chain: &Chain,
    points: &[Point],
    end: usize,
    s: &State,
    e: &Emitted,
    at: &dyn Fn(String) -> String,
) {
    let (q, qd, qdd) = (&s.q, &s.qd, &s.qdd);
    for (i, pt) in points.iter().enumerate() {
        let v = fd::fd_point_velocity(chain, pt, q, qd);
        let a = fd::fd_point_acceleration(chain, pt, q, qd, qdd);
        w.check(e.velocities[i].as_slice(), v.as_slice(), || at(format!("FD velocities[{i}]")));
        w.check(e.accelerations[i].as_slice(), a.as_slice(), || at(format!("FD accelerations[{i}]")));
    }
    for b in 0..chain.body_count() {
        let omega = fd::fd_body_angular_velocity(chain, b, q, qd);
        let alpha = fd::fd_body_angular_acceleration(chain, b, q, qd, qdd);
        w.check(e.angular_velocities[b].as_slice(), omega.as_slice(), || {
            at(format!("FD link_angular_velocities[{b}]"))
        });
        w.check(e.angular_accelerations[b].as_slice(), alpha.as_slice(), || {
            at(format!("FD link_angular_accelerations[{b}]"))
        });
    }
    let jac = fd::fd_geometric_jacobian(chain, &points[end], q);
    w.check(e.end_jacobian.as_slice(), jac.as_slice(), || at("FD end_jacobian".into()));
    let jdqd = fd::fd_jacobian_dot_qd(chain, &points[end], q, qd);
    w.check(e.end_jacobian_dot_qd.as_slice(), jdqd.as_slice(), || at("FD end_jacobian_dot_qd".into()));
}

/// Runs both comparisons for one module over all presets and prints the worst cases.
fn run(module: Module, file: &str, side: Side, seed: u64) {
    let layout = adapter::load_layout(file, side);
    run_layout(module, &layout, &format!("{} ({file}, {side:?})", layout.name), seed);
}

/// [`run`] for a layout given as such (a test layout under `tests/layouts/`).
fn run_layout(module: Module, layout: &Layout, label: &str, seed: u64) {
    let layout = layout.clone();
    check_constants(&module.constants, &layout);
    let per_size = STATES_PER_LAYOUT.div_ceil(layout.sizes.len());
    let (mut exact, mut finite) = (Worst::new(TOL), Worst::new(FD_TOL));
    let mut states = 0;
    for size in 0..layout.sizes.len() {
        let params = layout.parameter_values(size);
        let chain = adapter::chain_from_layout(&layout, &params);
        let points = adapter::points_from_layout(&layout, &params);
        let mut rng = ChaCha8Rng::seed_from_u64(seed + size as u64);
        for n in 0..per_size {
            let state = adapter::random_state(&mut rng, &layout);
            let e = (module.eval)(size, &state);
            let preset = &layout.sizes[size].name;
            let at = |what: String| format!("{label}, size {preset}, state #{n} ({state}): {what}");
            compare_exact(&mut exact, &chain, &points, layout.end_point, &state, &e, &at);
            if n % FD_EVERY == 0 {
                compare_fd(&mut finite, &chain, &points, layout.end_point, &state, &e, &at);
            }
            states += 1;
        }
    }
    println!("{label}: {states} states\n  exact: {}\n  finite differences: {}", exact.summary(), finite.summary());
    exact.assert_ok(&format!("{label} vs reference"));
    finite.assert_ok(&format!("{label} vs finite differences"));
}

/// One `#[test]` per generated module: `name: module, layout file, side, seed;`.
macro_rules! reference_tests {
    ($($test:ident: $module:ident, $file:literal, $side:ident, $seed:literal;)*) => {$(
        #[test]
        #[doc = concat!("`modelgen_generated::", stringify!($module), "` (", $file, ", ", stringify!($side), ") against the reference.")]
        fn $test() {
            run(emitted_module!(modelgen_generated::$module), $file, Side::$side, $seed);
        }
    )*};
}

reference_tests! {
    upper_limb_matches_reference: upper_limb, "upper_limb.yaml", Right, 1000;
    upper_limb_left_matches_reference: upper_limb_left, "upper_limb.yaml", Left, 2000;
    upper_limb_serial_matches_reference: upper_limb_serial, "upper_limb_serial.yaml", Right, 3000;
    elbow_matches_reference: elbow, "elbow.yaml", Right, 4000;
    wrist_matches_reference: wrist, "wrist.yaml", Right, 5000;
    shoulder_elbow_matches_reference: shoulder_elbow, "shoulder_elbow.yaml", Right, 6000;
    scara_matches_reference: scara, "scara.yaml", Right, 7000;
    bilateral_matches_reference: bilateral, "bilateral.yaml", Right, 8000;
}

#[allow(dead_code, unreachable_pub, missing_docs)]
mod three_branch {
    modelgen_macros::model!("layouts/three_branch.yaml");
}

#[allow(dead_code, unreachable_pub, missing_docs)]
mod three_branch_absolute {
    modelgen_macros::model!("layouts/three_branch_absolute.yaml");
}

/// A test layout under `tests/layouts/`.
fn test_layout(file: &str) -> Layout {
    let path = format!("{}/layouts/{file}", env!("CARGO_MANIFEST_DIR"));
    Layout::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// A tree with three branches from a turning trunk, serial convention.
#[test]
fn three_branch_matches_reference() {
    run_layout(emitted_module!(three_branch), &test_layout("three_branch.yaml"), "three_branch (serial)", 8100);
}

/// The same tree in the absolute convention.
#[test]
fn three_branch_absolute_matches_reference() {
    let layout = test_layout("three_branch_absolute.yaml");
    run_layout(emitted_module!(three_branch_absolute), &layout, "three_branch (absolute)", 8200);
}

/// The emitted `Params::preset` of every module holds the layout's values, in
/// layout order (so comparing against `layout.parameter_values(size)` above
/// also tests the presets).
#[test]
fn presets_are_the_layout_values() {
    let modules = [
        (emitted_module!(modelgen_generated::upper_limb), "upper_limb.yaml", Side::Right),
        (emitted_module!(modelgen_generated::upper_limb_left), "upper_limb.yaml", Side::Left),
        (emitted_module!(modelgen_generated::upper_limb_serial), "upper_limb_serial.yaml", Side::Right),
        (emitted_module!(modelgen_generated::elbow), "elbow.yaml", Side::Right),
        (emitted_module!(modelgen_generated::wrist), "wrist.yaml", Side::Right),
        (emitted_module!(modelgen_generated::shoulder_elbow), "shoulder_elbow.yaml", Side::Right),
        (emitted_module!(modelgen_generated::scara), "scara.yaml", Side::Right),
        (emitted_module!(modelgen_generated::bilateral), "bilateral.yaml", Side::Right),
    ];
    for (module, file, side) in modules {
        let layout = adapter::load_layout(file, side);
        assert_eq!(module.constants.presets.len(), layout.sizes.len());
        for (size, text) in module.constants.presets.iter().enumerate() {
            let inner = text.strip_prefix("Params { ").and_then(|t| t.strip_suffix(" }"));
            let fields: Vec<&str> = inner.expect(text).split(", ").collect();
            let expected: Vec<String> = (layout.parameters.iter().zip(layout.parameter_values(size)))
                .map(|(param, value)| format!("{}: {value:?}", param.name))
                .collect();
            assert_eq!(fields, expected, "{file} preset {size}");
        }
    }
}
