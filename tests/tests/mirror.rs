//! The left upper limb (`upper_limb.yaml` built with `Side::Left`) is the mirror
//! image of the right one in the plane normal to the lateral axis y. With
//! `S = diag(1, −1, 1)` and the same `q, q̇, q̈`, every emitted function obeys:
//!
//! * polar vectors: positions, velocities, accelerations (also from
//!   `point_kinematics`), gravity, linear Jacobians and the linear rows of the
//!   end Jacobian and `J̇ q̇` map as `v_left = S v_right`;
//! * orientations: `R_left = S R_right S`;
//! * pseudovectors: angular velocities and accelerations and the angular rows
//!   of the end Jacobian and `J̇ q̇` map as `ω_left = −S ω_right`.
//!
//! This needs no reference: it ties the two emitted modules together directly.

use modelgen::Side;
use modelgen_tests::adapter::{self, Emitted, Worst};
use modelgen_tests::emitted_module;
use nalgebra::{DMatrix, Matrix3, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Random states per size preset.
const STATES: usize = 300;
/// Relative tolerance (the mirror only flips signs, so rounding is all that differs).
const TOL: f64 = 1e-12;

/// The reflection in the plane y = 0.
fn s() -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0))
}

/// The right arm's values mapped to what the left arm must return.
fn mirrored(right: &Emitted) -> Emitted {
    let s = s();
    let polar = |v: &[Vector3<f64>]| v.iter().map(|x| s * x).collect::<Vec<_>>();
    let pseudo = |v: &[Vector3<f64>]| v.iter().map(|x| -(s * x)).collect::<Vec<_>>();
    // 6-row quantities: linear rows S, angular rows −S.
    let mut s6 = DMatrix::zeros(6, 6);
    s6.view_mut((0, 0), (3, 3)).copy_from(&s);
    s6.view_mut((3, 3), (3, 3)).copy_from(&-s);
    let [pos, vel, acc] = &right.point_kinematics;
    Emitted {
        positions: polar(&right.positions),
        velocities: polar(&right.velocities),
        accelerations: polar(&right.accelerations),
        point_kinematics: [polar(pos), polar(vel), polar(acc)],
        orientations: right.orientations.iter().map(|r| s * r * s).collect(),
        angular_velocities: pseudo(&right.angular_velocities),
        angular_accelerations: pseudo(&right.angular_accelerations),
        linear_jacobians: right
            .linear_jacobians
            .iter()
            .map(|j| DMatrix::from_column_slice(3, 3, s.as_slice()) * j)
            .collect(),
        end_jacobian: &s6 * &right.end_jacobian,
        end_jacobian_dot_qd: &s6 * &right.end_jacobian_dot_qd,
        gravity: s * right.gravity,
    }
}

/// Left = mirrored right for every function, preset and state.
#[test]
fn left_arm_is_the_mirror_image_of_the_right() {
    let right = emitted_module!(modelgen_generated::upper_limb);
    let left = emitted_module!(modelgen_generated::upper_limb_left);
    assert_eq!(left.constants.point_names, right.constants.point_names);
    assert_eq!(left.constants.body_names, right.constants.body_names);
    assert_eq!(left.constants.presets, right.constants.presets);
    let layout = adapter::load_layout("upper_limb.yaml", Side::Right);
    assert_eq!(layout.lateral_axis, 1, "the mirror plane is y = 0");
    let mut worst = Worst::new(TOL);
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    let mut differs = 0;
    for size in 0..layout.sizes.len() {
        for n in 0..STATES {
            let state = adapter::random_state(&mut rng, &layout);
            let r = (right.eval)(size, &state);
            let l = (left.eval)(size, &state);
            let expected = mirrored(&r).functions();
            for ((name, got), (_, want)) in l.functions().iter().zip(&expected) {
                worst.check(got, want, || format!("size {size}, state #{n} ({state}): {name}"));
            }
            // The mirror is not the identity: the arms really differ.
            let end = right.constants.end_point;
            if (l.positions[end] - r.positions[end]).norm() > 1e-6 {
                differs += 1;
            }
        }
    }
    println!("mirror: {} states: {}", STATES * layout.sizes.len(), worst.summary());
    worst.assert_ok("upper_limb_left vs mirrored upper_limb");
    assert!(differs > STATES, "left and right end points coincide too often ({differs})");
}
