//! The angle convention matters, and each shipped module follows its own.
//! `upper_limb` (absolute) and `upper_limb_serial` (serial) share their
//! geometry: at `q = 0` they agree, at random `q` they differ, and against the
//! reference each matches its own convention and not the other's.

use modelgen::Side;
use modelgen_tests::adapter::{self, Emitted, Worst};
use modelgen_tests::emitted_module;
use modelgen_tests::reference::{self, Chain, Convention, Point};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Random states per size preset.
const STATES: usize = 200;

/// The two layouts differ only in name, doc, file and convention.
#[test]
fn serial_twin_has_the_same_geometry() {
    let absolute = adapter::load_layout("upper_limb.yaml", Side::Right);
    let serial = adapter::load_layout("upper_limb_serial.yaml", Side::Right);
    assert_eq!(absolute.convention, modelgen::Convention::Absolute);
    assert_eq!(serial.convention, modelgen::Convention::Serial);
    let same_but_convention = modelgen::Layout {
        name: absolute.name.clone(),
        doc: absolute.doc.clone(),
        file: absolute.file.clone(),
        convention: absolute.convention,
        ..serial
    };
    assert_eq!(same_but_convention, absolute);
}

/// At `q = 0` every body frame is parallel to the ground in both conventions,
/// so positions and orientations agree (to rounding) for every preset, and
/// the zero pose is not degenerate (the arm has extent in x, y and z).
#[test]
fn conventions_agree_at_zero() {
    let absolute = emitted_module!(modelgen_generated::upper_limb);
    let serial = emitted_module!(modelgen_generated::upper_limb_serial);
    let layout = adapter::load_layout("upper_limb.yaml", Side::Right);
    let mut worst = Worst::new(1e-15);
    let mut rng = ChaCha8Rng::seed_from_u64(51);
    for size in 0..layout.sizes.len() {
        let mut state = adapter::random_state(&mut rng, &layout);
        state.q.fill(0.0);
        let (a, s) = ((absolute.eval)(size, &state), (serial.eval)(size, &state));
        for (i, (pa, ps)) in a.positions.iter().zip(&s.positions).enumerate() {
            worst.check(pa.as_slice(), ps.as_slice(), || format!("size {size}: positions[{i}]"));
        }
        for (b, (ra, rs)) in a.orientations.iter().zip(&s.orientations).enumerate() {
            worst.check(ra.as_slice(), rs.as_slice(), || format!("size {size}: link_orientations[{b}]"));
            assert_eq!(*ra, nalgebra::Matrix3::identity(), "size {size}: body {b} rotated at q = 0");
        }
        let end = a.positions[absolute.constants.end_point];
        assert!(end.iter().all(|c| c.abs() > 1e-3), "degenerate zero pose: {end:?}");
    }
    println!("q = 0: {}", worst.summary());
    worst.assert_ok("absolute vs serial at q = 0");
}

/// Largest component-wise difference of positions and orientations.
fn pose_gap(a: &Emitted, b: &Emitted) -> f64 {
    let p = a.positions.iter().zip(&b.positions).map(|(x, y)| (x - y).amax());
    let r = a.orientations.iter().zip(&b.orientations).map(|(x, y)| (x - y).amax());
    p.chain(r).fold(0.0, f64::max)
}

/// Largest difference between `e`'s end-point position / orientation and the
/// reference `chain`'s at `q`.
fn gap_to_reference(e: &Emitted, chain: &Chain, points: &[Point], end: usize, q: &nalgebra::DVector<f64>) -> f64 {
    let poses = reference::body_poses(chain, q);
    let p = reference::point_position(chain, &points[end], q);
    let r = poses[points[end].body].0;
    let dp = (e.positions[end] - p).amax();
    let dr = (e.orientations[points[end].body] - r).amax();
    dp.max(dr)
}

/// At random `q` the two modules give different poses (the convention is not
/// a no-op), and each equals the reference chain of its own convention (to
/// 1e-9) but is far (> 1e-3) from the reference with the other convention.
#[test]
fn each_module_follows_its_own_convention() {
    let absolute = emitted_module!(modelgen_generated::upper_limb);
    let serial = emitted_module!(modelgen_generated::upper_limb_serial);
    let layout = adapter::load_layout("upper_limb.yaml", Side::Right);
    let end = layout.end_point;
    let mut rng = ChaCha8Rng::seed_from_u64(52);
    let (mut min_gap, mut max_own, mut min_other) = (f64::INFINITY, 0.0_f64, f64::INFINITY);
    for size in 0..layout.sizes.len() {
        let params = layout.parameter_values(size);
        let points = adapter::points_from_layout(&layout, &params);
        let chain_abs = adapter::chain_from_layout(&layout, &params);
        assert_eq!(chain_abs.convention, Convention::Absolute);
        let chain_ser = Chain { convention: Convention::Serial, ..chain_abs.clone() };
        for n in 0..STATES {
            let state = adapter::random_state(&mut rng, &layout);
            let (a, s) = ((absolute.eval)(size, &state), (serial.eval)(size, &state));
            let what = format!("size {size}, state #{n} ({state})");
            let gap = pose_gap(&a, &s);
            assert!(gap > 1e-3, "{what}: conventions give the same pose (gap {gap:e})");
            min_gap = min_gap.min(gap);
            let q = &state.q;
            let own =
                [gap_to_reference(&a, &chain_abs, &points, end, q), gap_to_reference(&s, &chain_ser, &points, end, q)];
            let other =
                [gap_to_reference(&a, &chain_ser, &points, end, q), gap_to_reference(&s, &chain_abs, &points, end, q)];
            assert!(own.iter().all(|&g| g < 1e-9), "{what}: a module misses its own convention: {own:?}");
            assert!(other.iter().all(|&g| g > 1e-3), "{what}: a module matches the other convention: {other:?}");
            max_own = max_own.max(own[0]).max(own[1]);
            min_other = min_other.min(other[0]).min(other[1]);
        }
    }
    println!("random q: min gap between modules {min_gap:.3e}, max gap to own convention {max_own:.3e}, min gap to the other {min_other:.3e}");
}
