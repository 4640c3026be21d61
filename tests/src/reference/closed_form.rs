//! Textbook closed forms: the simple pendulum, a vertical slider and the
//! planar two-link arm (Spong, Hutchinson & Vidyasagar, *Robot Modeling and
//! Control*, §7.4), in both conventions.

use nalgebra::{DMatrix, DVector, Matrix2, Matrix3, Vector2, Vector3};

use super::dynamics::{crba, rnea};
use super::{Chain, Convention, Inertia, Joint, JointKind};

fn joint(parent: usize, origin: Vector3<f64>, axis: Vector3<f64>, kind: JointKind, coordinate: usize) -> Joint {
    Joint { parent, origin, axis, kind, coordinate: Some(coordinate) }
}

fn body(mass: f64, com: Vector3<f64>, diag: Vector3<f64>) -> Inertia {
    Inertia { mass, com, inertia: Matrix3::from_diagonal(&diag) }
}

#[test]
fn pendulum_and_slider() {
    let (m, l, i0, g) = (1.7, 0.6, 0.02, 9.81);
    for convention in [Convention::Serial, Convention::Absolute] {
        // Pendulum about +x with the centre of mass hanging at −l z:
        // τ = (m l² + I) q̈ + m g l sin q.
        let pendulum = Chain {
            convention,
            dof: 1,
            joints: vec![joint(0, Vector3::zeros(), Vector3::x(), JointKind::Revolute, 0)],
            inertias: vec![Inertia::zero(), body(m, Vector3::new(0.0, 0.0, -l), Vector3::repeat(i0))],
            gravity: Vector3::new(0.0, 0.0, -g),
        };
        for (q, qd, qdd) in [(0.3, -1.2, 2.5), (-2.0, 0.7, -0.4), (3.0, 2.0, 0.0)] {
            let tau = rnea(
                &pendulum,
                &DVector::from_element(1, q),
                &DVector::from_element(1, qd),
                &DVector::from_element(1, qdd),
            );
            let expected = (m * l * l + i0) * qdd + m * g * l * q.sin();
            assert!((tau[0] - expected).abs() < 1e-12, "{convention:?} pendulum");
        }
        // Vertical slider: τ = m (q̈ + g).
        let slider = Chain {
            joints: vec![joint(0, Vector3::new(0.1, 0.2, 0.3), Vector3::z(), JointKind::Prismatic, 0)],
            ..pendulum.clone()
        };
        let tau = rnea(
            &slider,
            &DVector::from_element(1, 0.4),
            &DVector::from_element(1, 1.1),
            &DVector::from_element(1, -0.8),
        );
        assert!((tau[0] - m * (-0.8 + g)).abs() < 1e-12, "{convention:?} slider");
    }
}

/// Closed-form `(M, τ)` of the planar two-link arm with relative angles.
fn two_link(p: [f64; 7], g: f64, q: Vector2<f64>, qd: Vector2<f64>, qdd: Vector2<f64>) -> (Matrix2<f64>, Vector2<f64>) {
    let [m1, m2, l1, lc1, lc2, i1, i2] = p;
    let (c2, s2) = (q[1].cos(), q[1].sin());
    let m11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2) + i1 + i2;
    let m12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
    let m22 = m2 * lc2 * lc2 + i2;
    let mass = Matrix2::new(m11, m12, m12, m22);
    let h = m2 * l1 * lc2 * s2;
    let coriolis = Vector2::new(-h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0]);
    let c12 = (q[0] + q[1]).cos();
    let gravity = Vector2::new((m1 * lc1 + m2 * l1) * g * q[0].cos() + m2 * lc2 * g * c12, m2 * lc2 * g * c12);
    (mass, mass * qdd + coriolis + gravity)
}

#[test]
fn planar_two_link_arm() {
    // Parameters [m1, m2, l1, lc1, lc2, I1, I2] (I = inertia about z at the com).
    let p = [2.0, 1.3, 0.8, 0.35, 0.4, 0.05, 0.03];
    let [m1, m2, l1, lc1, lc2, i1, i2] = p;
    let g = 9.81;
    // Links along +x in the x–y plane, joints about +z, gravity along −y.
    let serial = Chain {
        convention: Convention::Serial,
        dof: 2,
        joints: vec![
            joint(0, Vector3::zeros(), Vector3::z(), JointKind::Revolute, 0),
            joint(1, Vector3::new(l1, 0.0, 0.0), Vector3::z(), JointKind::Revolute, 1),
        ],
        inertias: vec![
            Inertia::zero(),
            body(m1, Vector3::new(lc1, 0.0, 0.0), Vector3::new(0.6 * i1, 0.7 * i1, i1)),
            body(m2, Vector3::new(lc2, 0.0, 0.0), Vector3::new(0.5 * i2, 0.8 * i2, i2)),
        ],
        gravity: Vector3::new(0.0, -g, 0.0),
    };
    let absolute = Chain { convention: Convention::Absolute, ..serial.clone() };
    // Absolute angles θ = T q with θ₁ = q₁, θ₂ = q₁ + q₂; τ_rel = Tᵀ τ_abs.
    let t = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 1.0, 1.0]);
    for (q, qd, qdd) in [
        ([0.3, -0.9], [1.1, -0.4], [0.5, 2.0]),
        ([-2.2, 1.7], [-0.6, 1.9], [-1.5, 0.3]),
        ([0.0, 0.0], [0.0, 0.0], [0.0, 0.0]),
    ] {
        let (q, qd, qdd) = (Vector2::from(q), Vector2::from(qd), Vector2::from(qdd));
        let (mass, tau) = two_link(p, g, q, qd, qdd);
        let dv = |v: Vector2<f64>| DVector::from_column_slice(v.as_slice());
        let (q, qd, qdd) = (dv(q), dv(qd), dv(qdd));
        let mass = DMatrix::from_column_slice(2, 2, mass.as_slice());
        let tau = dv(tau);

        assert!((rnea(&serial, &q, &qd, &qdd) - &tau).norm() < 1e-11);
        assert!((crba(&serial, &q) - &mass).norm() < 1e-12);
        let tau_abs = rnea(&absolute, &(&t * &q), &(&t * &qd), &(&t * &qdd));
        assert!((t.transpose() * tau_abs - &tau).norm() < 1e-11);
        let m_abs = crba(&absolute, &(&t * &q));
        assert!((t.transpose() * m_abs * &t - &mass).norm() < 1e-12);
    }
}
