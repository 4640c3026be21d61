//! Branching layouts (trees): what a tree has that a chain has not.
//!
//! * M's branch-induced zeros are structural: for every pair of coordinates
//!   whose joints lie on different branches (neither joint's body is an
//!   ancestor of the other's, by the layout's parent array), the model's
//!   `M[i][j]` is the constant 0 and the emitted `mass_matrix` returns exactly
//!   `0.0` there — for the shipped `bilateral.yaml` and the three-branch test
//!   layouts (serial and absolute convention); the bilateral's unrolled solve
//!   costs exactly twice a single arm's.
//! * The bilateral layout is the paper's arm twice: at `q = [q_arm, q_arm]`,
//!   with the left arm's interaction forces the mirror images `S F` of the
//!   right arm's, its right half is `upper_limb` moved to the right shoulder
//!   (positions shifted by the neck and shoulder offsets; `M`, inverse and
//!   forward dynamics equal) and its left half the mirror image of its right
//!   half (positions `S p`, the same torques). This ties the emitted modules
//!   to each other; the comparison with the independent reference is in
//!   `kinematics_reference.rs` and `dynamics_reference.rs`.

use modelgen::{Layout, Model};
use modelgen_generated::{bilateral, upper_limb};
use modelgen_tests::adapter::{self, Worst};
use nalgebra::{Matrix3, SVector, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Random states per size preset of the bilateral comparison.
const STATES: usize = 400;
/// Relative tolerance between two emitted modules (different schedules of
/// the same sums).
const TOL: f64 = 1e-11;

#[allow(dead_code, unreachable_pub, missing_docs)]
mod three_branch {
    modelgen_macros::model!("layouts/three_branch.yaml");
}

#[allow(dead_code, unreachable_pub, missing_docs)]
mod three_branch_absolute {
    modelgen_macros::model!("layouts/three_branch_absolute.yaml");
}

fn test_layout(file: &str) -> Layout {
    let path = format!("{}/layouts/{file}", env!("CARGO_MANIFEST_DIR"));
    Layout::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Whether body `a` is body `b` or one of its ancestors, by the parent array.
fn ancestor_or_self(layout: &Layout, a: usize, mut b: usize) -> bool {
    loop {
        if a == b {
            return true;
        }
        if b == 0 {
            return false;
        }
        b = layout.joints[b - 1].parent;
    }
}

/// The coordinate pairs `(i, j)` on different branches.
fn unrelated_pairs(layout: &Layout) -> Vec<(usize, usize)> {
    let body = |c: usize| layout.coordinates[c].joint + 1;
    let n = layout.dof();
    let mut out = Vec::new();
    for i in 0..n {
        for j in 0..n {
            if !ancestor_or_self(layout, body(i), body(j)) && !ancestor_or_self(layout, body(j), body(i)) {
                out.push((i, j));
            }
        }
    }
    out
}

/// Every cross-branch entry of the model's M is the constant 0; returns the pairs.
fn structural_zeros(layout: &Layout, expected_pairs: usize) -> Vec<(usize, usize)> {
    let pairs = unrelated_pairs(layout);
    assert_eq!(pairs.len(), expected_pairs, "{}: cross-branch pairs", layout.name);
    let model = Model::new(layout);
    for &(i, j) in &pairs {
        let c = (&layout.coordinates[i].name, &layout.coordinates[j].name);
        assert!(
            model.pool.is_const(model.dynamics.mass_matrix[i][j], 0.0),
            "{}: M[{}][{}] is not 0",
            layout.name,
            c.0,
            c.1
        );
    }
    pairs
}

/// `fn(q) -> M` of one emitted module, on dynamically sized vectors.
macro_rules! emitted_m {
    ($m:ident) => {
        |q: &[f64]| {
            let q = SVector::<f64, { $m::DOF }>::from_column_slice(q);
            let m = $m::mass_matrix(&q, &$m::Params::default());
            nalgebra::DMatrix::from_column_slice($m::DOF, $m::DOF, m.as_slice())
        }
    };
}

fn emitted_zeros(layout: &Layout, pairs: &[(usize, usize)], m: impl Fn(&[f64]) -> nalgebra::DMatrix<f64>, seed: u64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for n in 0..200 {
        let state = adapter::random_state(&mut rng, layout);
        let m = m(state.q.as_slice());
        for &(i, j) in pairs {
            assert_eq!(m[(i, j)], 0.0, "{}: emitted M[{i}][{j}] at state #{n}", layout.name);
        }
        assert!(m[(0, 0)] != 0.0);
    }
}

/// Bilateral: the two arms share no moving body, so all 2 · 7 · 7 cross
/// entries vanish, and the unrolled LDLᵀ skips them: it costs exactly two
/// single arms' (no fill-in across the branches).
#[test]
fn bilateral_branch_zeros_are_structural() {
    let layout = adapter::load_layout("bilateral.yaml", modelgen::Side::Right);
    let pairs = structural_zeros(&layout, 2 * 7 * 7);
    emitted_zeros(&layout, &pairs, emitted_m!(bilateral), 10);
    let single = adapter::load_layout("upper_limb.yaml", modelgen::Side::Right);
    let one = modelgen::emit::solve_cost(&Model::new(&single));
    let two = modelgen::emit::solve_cost(&Model::new(&layout));
    assert_eq!(two, one.map(|c| 2 * c), "solve_mass_matrix [add, mul, div]: bilateral vs upper_limb");
}

/// Three branches on a turning trunk: head (1 coordinate) and two arms (5 each)
/// are unrelated to each other (2 · (1·5 + 1·5 + 5·5) pairs), but the finger and
/// the wrist of one arm are siblings on the wrist mount too (2 · 2 more per arm).
#[test]
fn three_branch_zeros_are_structural_in_both_conventions() {
    let expected = 2 * (5 + 5 + 25) + 2 * 2;
    let serial = test_layout("three_branch.yaml");
    let pairs = structural_zeros(&serial, expected);
    emitted_zeros(&serial, &pairs, emitted_m!(three_branch), 20);
    let absolute = test_layout("three_branch_absolute.yaml");
    let pairs = structural_zeros(&absolute, expected);
    emitted_zeros(&absolute, &pairs, emitted_m!(three_branch_absolute), 30);
}

/// The reflection in the plane y = 0 (both layouts' lateral axis).
fn s() -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0))
}

#[test]
fn bilateral_is_upper_limb_twice_mirrored() {
    let single = adapter::load_layout("upper_limb.yaml", modelgen::Side::Right);
    let both = adapter::load_layout("bilateral.yaml", modelgen::Side::Right);
    assert_eq!(both.dof(), 2 * single.dof());
    for (k, c) in single.coordinates.iter().enumerate() {
        assert_eq!(both.coordinates[k].name, format!("{}_r", c.name));
        assert_eq!(both.coordinates[k + 7].name, format!("{}_l", c.name));
    }
    assert_eq!(bilateral::POINT_NAMES[bilateral::END_POINT.index()], "T_r");
    let names: Vec<&str> = bilateral::POINT_NAMES.to_vec();
    let find = |n: String| names.iter().position(|x| *x == n).unwrap_or_else(|| panic!("no point {n}"));
    let s = s();
    let mut worst = Worst::new(TOL);
    for (size, preset) in upper_limb::Size::ALL.iter().enumerate() {
        let p1 = upper_limb::Params::preset(*preset);
        let p2 = bilateral::Params::preset(bilateral::Size::ALL[size]);
        let shift = Vector3::new(0.0, p2.w_shoulder, p2.h_trunk);
        let mut rng = ChaCha8Rng::seed_from_u64(40 + size as u64);
        for n in 0..STATES {
            let st = adapter::random_state(&mut rng, &single);
            let at = |what: &str| format!("size {size}, state #{n} ({st}): {what}");
            let one = |v: &nalgebra::DVector<f64>| SVector::<f64, 7>::from_column_slice(v.as_slice());
            let two = |v: &nalgebra::DVector<f64>| SVector::<f64, 14>::from_iterator(v.iter().chain(v.iter()).copied());
            let (q1, qd1, qdd1) = (one(&st.q), one(&st.qd), one(&st.qdd));
            let (q2, qd2, qdd2) = (two(&st.q), two(&st.qd), two(&st.qdd));
            let f: [Vector3<f64>; 3] = std::array::from_fn(|_| Vector3::from_fn(|_, _| rng.gen_range(-50.0..50.0)));
            let lambda1 = SVector::<f64, 7>::from_fn(|_, _| rng.gen_range(-5.0..5.0));
            let lambda2 = SVector::<f64, 14>::from_iterator(lambda1.iter().chain(lambda1.iter()).copied());
            let f2 = [f[0], f[1], f[2], s * f[0], s * f[1], s * f[2]];

            let x1 = upper_limb::positions(&q1, &p1);
            let x2 = bilateral::positions(&q2, &p2);
            for (k, name) in upper_limb::POINT_NAMES.iter().enumerate().skip(1) {
                let right = x2[find(format!("{name}_r"))];
                let left = x2[find(format!("{name}_l"))];
                worst.check((right - shift).as_slice(), x1[k].as_slice(), || at(&format!("{name}_r")));
                worst.check(left.as_slice(), (s * right).as_slice(), || at(&format!("{name}_l")));
            }
            let m1 = upper_limb::mass_matrix(&q1, &p1);
            let m2 = bilateral::mass_matrix(&q2, &p2);
            for (r, c) in [(0, 0), (7, 7)] {
                let block = m2.fixed_view::<7, 7>(r, c).into_owned();
                worst.check(block.as_slice(), m1.as_slice(), || at(&format!("M block at {r}")));
            }
            let tau1 = upper_limb::inverse_dynamics(&q1, &qd1, &qdd1, &f, &lambda1, &p1);
            let tau2 = bilateral::inverse_dynamics(&q2, &qd2, &qdd2, &f2, &lambda2, &p2);
            let twice = |v: SVector<f64, 7>| SVector::<f64, 14>::from_iterator(v.iter().chain(v.iter()).copied());
            worst.check(tau2.as_slice(), twice(tau1).as_slice(), || at("inverse_dynamics"));
            let a1 = upper_limb::forward_dynamics(&q1, &qd1, &tau1, &f, &lambda1, &p1).expect("M > 0");
            let a2 = bilateral::forward_dynamics(&q2, &qd2, &twice(tau1), &f2, &lambda2, &p2).expect("M > 0");
            worst.check(a2.as_slice(), twice(a1).as_slice(), || at("forward_dynamics"));
            let j1 = upper_limb::end_jacobian(&q1, &p1);
            let j2 = bilateral::end_jacobian(&q2, &p2);
            worst.check(j2.fixed_view::<6, 7>(0, 0).into_owned().as_slice(), j1.as_slice(), || at("end_jacobian"));
            assert!(
                j2.fixed_view::<6, 7>(0, 7).iter().all(|&x| x == 0.0),
                "{}",
                at("the right hand's Jacobian in the left arm")
            );
        }
    }
    println!("bilateral vs upper_limb: {}", worst.summary());
    worst.assert_ok("bilateral vs upper_limb twice");
}
