//! Self-tests of the dynamics reference: independent algorithms against each
//! other, structural properties, and energy balance.

use super::*;
use crate::reference::kinematics::point_velocity;
use crate::reference::projected::{projected_inverse_dynamics, projected_mass_matrix};
use crate::reference::random::{random_chain, random_parallel_axis_chain, random_point, random_state, random_vector};
use crate::reference::Chain;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn assert_close(a: &DMatrix<f64>, b: &DMatrix<f64>, tol: f64, what: &str) {
    let err = (a - b).abs().max();
    let scale = 1.0 + b.abs().max();
    assert!(err < tol * scale, "{what}: error {err:e}\n{a}\n{b}");
}

fn vclose(a: &DVector<f64>, b: &DVector<f64>, tol: f64, what: &str) {
    assert_close(
        &DMatrix::from_column_slice(a.len(), 1, a.as_slice()),
        &DMatrix::from_column_slice(b.len(), 1, b.as_slice()),
        tol,
        what,
    );
}

/// A chain with a state `(q, q̇, q̈)`.
type Case = (Chain, DVector<f64>, DVector<f64>, DVector<f64>);

/// Random chains and states of the given conventions.
fn cases(seed: u64, conventions: &[Convention]) -> Vec<Case> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::new();
    for &convention in conventions {
        for trial in 0..25 {
            let chain = random_chain(&mut rng, 1 + trial % 7, convention);
            chain.validate().unwrap();
            let (q, qd, qdd) = random_state(&mut rng, chain.dof);
            out.push((chain, q, qd, qdd));
        }
    }
    out
}

const BOTH: [Convention; 2] = [Convention::Serial, Convention::Absolute];

#[test]
fn spatial_rnea_equals_projected_form_on_serial_chains() {
    for (c, q, qd, qdd) in cases(21, &[Convention::Serial]) {
        vclose(&rnea(&c, &q, &qd, &qdd), &projected_inverse_dynamics(&c, &q, &qd, &qdd), 1e-10, "RNEA vs projected");
    }
}

#[test]
fn crba_equals_jacobian_form_on_serial_chains() {
    for (c, q, _, _) in cases(22, &[Convention::Serial]) {
        assert_close(&crba(&c, &q), &projected_mass_matrix(&c, &q), 1e-10, "CRBA vs Jacobian form");
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_and_gives_kinetic_energy() {
    for (c, q, qd, _) in cases(23, &BOTH) {
        let m = crba(&c, &q);
        assert_close(&m, &m.transpose(), 1e-12, "symmetry");
        assert!(m.clone().cholesky().is_some(), "M not positive definite");
        let t = 0.5 * qd.dot(&(&m * &qd));
        assert!((t - kinetic_energy(&c, &q, &qd)).abs() < 1e-10 * (1.0 + t));
    }
}

#[test]
fn inverse_dynamics_splits_into_mass_coriolis_gravity() {
    for (c, q, qd, qdd) in cases(24, &BOTH) {
        let split = crba(&c, &q) * &qdd + coriolis_torque(&c, &q, &qd) + gravity_torque(&c, &q);
        vclose(&rnea(&c, &q, &qd, &qdd), &split, 1e-10, "τ = M q̈ + C q̇ + g");
    }
}

#[test]
fn forward_dynamics_inverts_inverse_dynamics() {
    for (c, q, qd, qdd) in cases(25, &BOTH) {
        let tau = rnea(&c, &q, &qd, &qdd);
        vclose(&forward_dynamics(&c, &q, &qd, &tau), &qdd, 1e-8, "forward ∘ inverse");
    }
}

#[test]
fn christoffel_coriolis_matrix_is_consistent_and_skew() {
    for (c, q, qd, _) in cases(26, &BOTH) {
        let cm = coriolis_matrix_fd(&c, &q, &qd);
        vclose(&(&cm * &qd), &coriolis_torque(&c, &q, &qd), 1e-6, "C q̇");
        let dm = mass_matrix_derivatives_fd(&c, &q);
        let m_dot = dm.iter().enumerate().fold(DMatrix::zeros(c.dof, c.dof), |acc, (k, d)| acc + d * qd[k]);
        let n = &m_dot - 2.0 * &cm;
        assert_close(&n, &(-n.transpose()), 1e-6, "Ṁ − 2C skew");
    }
}

#[test]
fn gravity_torque_is_gradient_of_potential_energy() {
    let h = 1e-6;
    for (c, q, _, _) in cases(27, &BOTH) {
        let grad = DVector::from_fn(c.dof, |k, _| {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[k] += h;
            qm[k] -= h;
            (potential_energy(&c, &qp) - potential_energy(&c, &qm)) / (2.0 * h)
        });
        vclose(&gravity_torque(&c, &q), &grad, 1e-7, "g = ∂V/∂q");
    }
}

#[test]
fn energy_balance_along_a_trajectory() {
    // Along q(t) = q + q̇ t + ½ q̈ t²: dT/dt = q̇ᵀ(τ − g) and d(T + V)/dt = q̇ᵀ τ.
    let h = 1e-5;
    for (c, q, qd, qdd) in cases(28, &BOTH) {
        let tau = rnea(&c, &q, &qd, &qdd);
        let state = |t: f64| (&q + &qd * t + &qdd * (0.5 * t * t), &qd + &qdd * t);
        let energy = |t: f64, with_v: bool| {
            let (qt, qdt) = state(t);
            kinetic_energy(&c, &qt, &qdt) + if with_v { potential_energy(&c, &qt) } else { 0.0 }
        };
        let t_dot = (energy(h, false) - energy(-h, false)) / (2.0 * h);
        let e_dot = (energy(h, true) - energy(-h, true)) / (2.0 * h);
        let power = qd.dot(&tau);
        let scale = 1.0 + power.abs();
        assert!((t_dot - qd.dot(&(&tau - gravity_torque(&c, &q)))).abs() < 1e-6 * scale, "dT/dt");
        assert!((e_dot - power).abs() < 1e-6 * scale, "dE/dt");
    }
}

#[test]
fn external_torque_does_the_same_power_as_the_force() {
    let mut rng = ChaCha8Rng::seed_from_u64(29);
    for (c, q, qd, _) in cases(29, &BOTH) {
        let point = random_point(&mut rng, &c);
        let force = random_vector(&mut rng, 10.0);
        let tau = external_torque(&c, &point, &q, force);
        let power = force.dot(&point_velocity(&c, &point, &q, &qd));
        assert!((tau.dot(&qd) - power).abs() < 1e-10 * (1.0 + power.abs()));
    }
}

#[test]
fn absolute_dynamics_equals_transformed_serial_dynamics_for_parallel_axes() {
    let mut rng = ChaCha8Rng::seed_from_u64(30);
    for dof in 1..8 {
        let (serial, t) = random_parallel_axis_chain(&mut rng, dof);
        let absolute = Chain { convention: Convention::Absolute, ..serial.clone() };
        let (q, qd, qdd) = random_state(&mut rng, dof);
        let tau_abs = rnea(&absolute, &(&t * &q), &(&t * &qd), &(&t * &qdd));
        vclose(&rnea(&serial, &q, &qd, &qdd), &(t.transpose() * tau_abs), 1e-10, "τ_s = Tᵀ τ_a");
        let m_abs = crba(&absolute, &(&t * &q));
        assert_close(&crba(&serial, &q), &(t.transpose() * m_abs * &t), 1e-10, "M_s = Tᵀ M_a T");
    }
}
