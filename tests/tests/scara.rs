//! The paper's SCARA arm (RRPR) against its eq. 1 and the Jacobian of eq. 2.
//!
//! Eq. 1: `X = d2 cos(θ1 + θ2) + d1 cos θ1`, `Y = d2 sin(θ1 + θ2) + d1 sin θ1`,
//! `Z = P`. Eq. 2 maps `(θ̇1, θ̇2, Ṗ)` to `(Ẋ, Ẏ, Ż)` through J, whose columns are
//! the partial derivatives of eq. 1; θ4 turns the tool about z and moves no point.

use modelgen_generated::scara::{self, Params, Point, DOF};
use nalgebra::{Matrix3, SVector};
use rand::{Rng, SeedableRng};

fn eq1(p: &Params, q: &SVector<f64, DOF>) -> [f64; 3] {
    let (t1, t2, z) = (q[0], q[1], q[2]);
    [p.d2 * (t1 + t2).cos() + p.d1 * t1.cos(), p.d2 * (t1 + t2).sin() + p.d1 * t1.sin(), z]
}

fn eq2(p: &Params, q: &SVector<f64, DOF>) -> Matrix3<f64> {
    let (t1, t2) = (q[0], q[1]);
    let (s1, c1, s12, c12) = (t1.sin(), t1.cos(), (t1 + t2).sin(), (t1 + t2).cos());
    Matrix3::new(-p.d2 * s12 - p.d1 * s1, -p.d2 * s12, 0.0, p.d2 * c12 + p.d1 * c1, p.d2 * c12, 0.0, 0.0, 0.0, 1.0)
}

#[test]
fn scara_matches_eq_1_and_eq_2() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    for _ in 0..1000 {
        let mut p = Params::nominal();
        p.d1 = rng.gen_range(0.1..1.0);
        p.d2 = rng.gen_range(0.1..1.0);
        let q = SVector::<f64, DOF>::from_fn(
            |i, _| if i == 2 { rng.gen_range(-0.3..0.3) } else { rng.gen_range(-3.1..3.1) },
        );
        let x = scara::positions(&q, &p)[Point::E.index()];
        let want = eq1(&p, &q);
        for k in 0..3 {
            assert!((x[k] - want[k]).abs() < 1e-12, "eq. 1 axis {k}: {} vs {}", x[k], want[k]);
        }
        let j = scara::linear_jacobians(&q, &p)[Point::E.index()];
        let want = eq2(&p, &q);
        for r in 0..3 {
            for c in 0..3 {
                assert!((j[(r, c)] - want[(r, c)]).abs() < 1e-12, "eq. 2 J[{r},{c}]");
            }
            assert_eq!(j[(r, 3)], 0.0, "θ4 moves no point");
        }
        let full = scara::end_jacobian(&q, &p);
        assert_eq!(full.fixed_view::<3, 1>(3, 3), nalgebra::Vector3::z(), "θ4 turns the tool about z");
    }
}
