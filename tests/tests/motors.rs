//! Motors and gearboxes (a module's `motor:` block: rotor inertia `I_m`, gear
//! ratio `k`, motor-side friction) in the emitted code of
//! `tests/layouts/geared.yaml` (serial) and `geared_absolute.yaml`, against
//! the independent reference with the motors written here from their
//! definition, not from modelgen's model:
//! - the rotor turns at `ω_m = k q̇`, so its kinetic energy is `½ I_m k² q̇²`:
//!   `M = M_ref + diag(Σ k² I_m)`, `T = T_ref + ½ Σ k² I_m q̇²`;
//! - motor-side friction `b ω_m + f s(ω_m)` reaches the joint through the
//!   gear as `k (b k q̇ + f s(k q̇))`;
//! - so `inverse_dynamics = rnea + diag(k² I_m) q̈ + τ_r + τ_motor`, and
//!   `forward_dynamics` inverts it; `M` stays symmetric positive definite and
//!   the armature does no work against C (`Ṁ − 2C` skew, checked by
//!   `dynamics_properties` for the shipped layouts, here through `C q̇`
//!   unchanged by the motors);
//! - the regressor: `standard_parameters` lists `{joint}.Im`, `.motor_fv`,
//!   `.motor_fc` after the joint friction, `Y π` equals the reference at
//!   random states, and `N_BASE` is the numeric rank of `Y` stacked (the
//!   vertical base axis makes `A.Im` inseparable from `A.Izz`, and a motor's
//!   viscous coefficient from its joint's);
//! - `inverse_dynamics_derivatives` equals central differences of that
//!   reference torque (every tenth state, 1e-6).
//!
//! At `STATES` seeded random states per size preset, relative `TOL`.

use modelgen::layout::{Friction, Layout};
use modelgen_tests::adapter::{self, State, Worst};
use modelgen_tests::reference;
use modelgen_tests::standard_torque::{standard_reference, torque_reference};
use nalgebra::{DMatrix, DVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

mod geared {
    modelgen_macros::model!("layouts/geared.yaml");
}
mod geared_absolute {
    modelgen_macros::model!("layouts/geared_absolute.yaml");
}

const STATES: usize = 1000;
const TOL: f64 = 1e-10;

fn load(file: &str) -> Layout {
    let path = format!("{}/layouts/{file}", env!("CARGO_MANIFEST_DIR"));
    Layout::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// `s(v)`: `tanh(v / smooth)` or `sign(v)`.
fn law(v: f64, smooth: Option<f64>) -> f64 {
    match smooth {
        Some(e) => (v / e).tanh(),
        None if v == 0.0 => 0.0,
        None => v.signum(),
    }
}

/// Per coordinate: the reflected inertia and the joint plus motor friction torque.
fn motor_terms(layout: &Layout, params: &[f64], qd: &DVector<f64>) -> (DVector<f64>, DVector<f64>) {
    let n = layout.dof();
    let (mut armature, mut friction) = (DVector::zeros(n), DVector::zeros(n));
    let joint_side = |f: &Friction, v: f64| {
        f.viscous.eval(params) * v + f.coulomb.eval(params) * law(v, f.smooth.as_ref().map(|s| s.eval(params)))
    };
    for j in &layout.joints {
        let Some(i) = j.coordinate else { continue };
        if let Some(f) = &j.friction {
            friction[i] += joint_side(f, qd[i]);
        }
        if let Some(m) = &j.motor {
            let k = m.gear_ratio.eval(params);
            armature[i] += k * k * m.rotor_inertia.eval(params);
            if let Some(f) = &m.friction {
                friction[i] += k * joint_side(f, k * qd[i]);
            }
        }
    }
    (armature, friction)
}

struct Emitted {
    mass_matrix: DMatrix<f64>,
    inverse_dynamics: DVector<f64>,
    friction: DVector<f64>,
    coriolis: DVector<f64>,
    kinetic_energy: f64,
    forward_dynamics: DVector<f64>,
    regressor: DMatrix<f64>,
    standard: DVector<f64>,
    base_regressor: DMatrix<f64>,
    base: DVector<f64>,
    base_names: Vec<&'static str>,
    standard_names: Vec<&'static str>,
    /// `inverse_dynamics_derivatives`: ∂τ/∂q, ∂τ/∂q̇.
    id_derivatives: [DMatrix<f64>; 2],
}

macro_rules! module {
    ($m:ident) => {
        |size: usize, s: &State, tau: &DVector<f64>| -> Emitted {
            use nalgebra::{SVector, Vector3};
            use $m as m;
            let p = m::Params::preset(m::Size::ALL[size]);
            let v = |x: &DVector<f64>| SVector::<f64, { m::DOF }>::from_column_slice(x.as_slice());
            let d = |x: SVector<f64, { m::DOF }>| DVector::from_column_slice(x.as_slice());
            let (q, qd, qdd) = (v(&s.q), v(&s.qd), v(&s.qdd));
            let forces: [Vector3<f64>; 0] = [];
            let zero = SVector::<f64, { m::DOF }>::zeros();
            let dm = |x: &[f64], cols| DMatrix::from_column_slice(m::DOF, cols, x);
            Emitted {
                mass_matrix: dm(m::mass_matrix(&q, &p).as_slice(), m::DOF),
                inverse_dynamics: d(m::inverse_dynamics(&q, &qd, &qdd, &forces, &zero, &p)),
                friction: d(m::friction_torque(&q, &qd, &p)),
                coriolis: d(m::coriolis(&q, &qd, &p)),
                kinetic_energy: m::kinetic_energy(&q, &qd, &p),
                forward_dynamics: d(m::forward_dynamics(&q, &qd, &v(tau), &forces, &zero, &p).expect("M is SPD")),
                regressor: dm(m::regressor(&q, &qd, &qdd, &p).as_slice(), m::N_STANDARD),
                standard: DVector::from_column_slice(m::standard_parameters(&p).as_slice()),
                base_regressor: dm(m::base_regressor(&q, &qd, &qdd, &p).as_slice(), m::N_BASE),
                base: DVector::from_column_slice(m::base_parameters(&p).as_slice()),
                base_names: m::BASE_PARAMETER_NAMES.to_vec(),
                standard_names: m::STANDARD_PARAMETER_NAMES.to_vec(),
                id_derivatives: {
                    let dd = m::inverse_dynamics_derivatives(&q, &qd, &qdd, &forces, &zero, &p);
                    [dm(dd.dtau_dq.as_slice(), m::DOF), dm(dd.dtau_dqd.as_slice(), m::DOF)]
                },
            }
        }
    };
}

type Eval = fn(usize, &State, &DVector<f64>) -> Emitted;

fn rank(m: &DMatrix<f64>) -> usize {
    let sv = m.clone().svd(false, false).singular_values;
    let max = sv.iter().fold(0.0_f64, |a, &b| a.max(b));
    sv.iter().filter(|&&x| x > 1e-9 * max).count()
}

fn run(file: &str, eval: Eval, seed: u64) {
    let layout = load(file);
    let mut worst: Vec<Worst> = (0..8).map(|_| Worst::new(TOL)).collect();
    // Against central differences (step 1e-6), so a looser tolerance.
    worst.push(Worst::new(1e-6));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for size in 0..layout.sizes.len() {
        let params = layout.parameter_values(size);
        let chain = adapter::dynamic_chain_from_layout(&layout, &params);
        let (columns, pi) = standard_reference(&layout, &params, &chain);
        for n in 0..STATES {
            let s = adapter::random_state(&mut rng, &layout);
            let tau = adapter::random_dynamics_input(&mut rng, &layout, 0.0, 5.0).tau;
            let at = || format!("{file}, size {size}, state #{n} ({s})");
            let e = eval(size, &s, &tau);
            let (armature, friction) = motor_terms(&layout, &params, &s.qd);
            let m_ref = reference::crba(&chain, &s.q) + DMatrix::from_diagonal(&armature);
            let floor = m_ref.amax();
            worst[0].check_scaled(e.mass_matrix.as_slice(), m_ref.as_slice(), floor, || format!("{}: M", at()));
            let id_ref = reference::rnea(&chain, &s.q, &s.qd, &s.qdd) + armature.component_mul(&s.qdd) + &friction;
            let floor = id_ref.amax();
            worst[1].check_scaled(e.inverse_dynamics.as_slice(), id_ref.as_slice(), floor, || format!("{}: ID", at()));
            worst[2].check_scaled(e.friction.as_slice(), friction.as_slice(), friction.amax(), || {
                format!("{}: friction", at())
            });
            let c_ref = reference::coriolis_torque(&chain, &s.q, &s.qd);
            worst[3].check_scaled(e.coriolis.as_slice(), c_ref.as_slice(), c_ref.amax().max(1e-3), || {
                format!("{}: C q̇ (motors add none)", at())
            });
            let t_ref = reference::kinetic_energy(&chain, &s.q, &s.qd) + 0.5 * armature.dot(&s.qd.component_mul(&s.qd));
            worst[4].check_scaled(&[e.kinetic_energy], &[t_ref], t_ref, || format!("{}: T", at()));
            // Forward dynamics: the reference's M and bias with the motors, solved here.
            let bias = reference::rnea(&chain, &s.q, &s.qd, &DVector::zeros(layout.dof())) + &friction;
            let fd_ref = m_ref.clone().cholesky().expect("SPD").solve(&(&tau - bias));
            worst[5].check_scaled(e.forward_dynamics.as_slice(), fd_ref.as_slice(), fd_ref.amax(), || {
                format!("{}: forward dynamics", at())
            });
            // Regressor: π in the documented order, Y π and Y_B β against the reference.
            let floor = pi.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            worst[6].check_scaled(e.standard.as_slice(), &pi, floor, || format!("{}: π", at()));
            let want = torque_reference(&layout, &params, &chain, &columns, &pi, &s);
            assert!((&want - &id_ref).amax() <= 1e-9 * id_ref.amax(), "{}: the two references disagree", at());
            let floor = want.amax();
            let got = &e.regressor * &e.standard;
            worst[7].check_scaled(got.as_slice(), want.as_slice(), floor, || format!("{}: Y π", at()));
            let got = &e.base_regressor * &e.base;
            worst[7].check_scaled(got.as_slice(), want.as_slice(), floor, || format!("{}: Y_B β", at()));
            // The derivatives carry the motors too: central differences of the reference's torque.
            if n % 10 == 0 {
                let torque = |s: &State| {
                    let (_, f) = motor_terms(&layout, &params, &s.qd);
                    reference::rnea(&chain, &s.q, &s.qd, &s.qdd) + armature.component_mul(&s.qdd) + f
                };
                for (which, got) in e.id_derivatives.iter().enumerate() {
                    let h = 1e-6;
                    let mut fd = DMatrix::zeros(layout.dof(), layout.dof());
                    for j in 0..layout.dof() {
                        let (mut a, mut b) = (s.clone(), s.clone());
                        let (x, y) = if which == 0 { (&mut a.q, &mut b.q) } else { (&mut a.qd, &mut b.qd) };
                        x[j] += h;
                        y[j] -= h;
                        fd.set_column(j, &((torque(&a) - torque(&b)) / (2.0 * h)));
                    }
                    worst[8].check_scaled(got.as_slice(), fd.as_slice(), fd.amax(), || {
                        format!("{}: ∂τ/∂{}", at(), ["q", "q̇"][which])
                    });
                }
            }
        }
    }
    let names =
        ["M", "inverse dynamics", "friction", "C q̇", "T", "forward dynamics", "π", "Y π, Y_B β", "∂τ/∂q, ∂τ/∂q̇"];
    for (name, w) in names.iter().zip(&worst) {
        println!("{file}: {name}: {}", w.summary());
    }
    for (name, w) in names.iter().zip(&worst) {
        w.assert_ok(&format!("{file}: {name}"));
    }

    // Names and rank of the stacked regressor at the default preset.
    let s0 = adapter::random_state(&mut rng, &layout);
    let e0 = eval(layout.default_size, &s0, &DVector::zeros(layout.dof()));
    for want in ["A.Im", "A.motor_fv", "A.motor_fc", "B.Im", "B.motor_fv", "B.motor_fc", "C.Im", "D.Im"] {
        assert!(e0.standard_names.contains(&want), "{file}: {want} in {:?}", e0.standard_names);
    }
    assert!(!e0.standard_names.contains(&"D.motor_fv"), "D's motor has no friction");
    let dof = layout.dof();
    const RANK_STATES: usize = 100;
    let (mut y, mut yb) = (
        DMatrix::zeros(RANK_STATES * dof, e0.regressor.ncols()),
        DMatrix::zeros(RANK_STATES * dof, e0.base_regressor.ncols()),
    );
    for n in 0..RANK_STATES {
        let s = adapter::random_state(&mut rng, &layout);
        let e = eval(layout.default_size, &s, &DVector::zeros(dof));
        y.rows_mut(n * dof, dof).copy_from(&e.regressor);
        yb.rows_mut(n * dof, dof).copy_from(&e.base_regressor);
    }
    let n_base = e0.base_names.len();
    println!("{file}: N_STANDARD {}, N_BASE {n_base}: {:?}", e0.standard_names.len(), e0.base_names);
    assert_eq!(rank(&y), n_base, "{file}: N_BASE vs the numeric rank of the stacked regressor");
    assert_eq!(rank(&yb), n_base, "{file}: the stacked base regressor is rank deficient");
    // The base axis is vertical: A's rotor inertia only adds to A's Izz column.
    assert!(!e0.base_names.contains(&"A.Im"), "{file}: A.Im is not identifiable alone: {:?}", e0.base_names);
}

#[test]
fn serial_geared_arm_matches_the_reference_with_reflected_inertia_and_motor_friction() {
    run("geared.yaml", module!(geared), 71);
}

#[test]
fn absolute_geared_arm_matches_the_reference_with_reflected_inertia_and_motor_friction() {
    run("geared_absolute.yaml", module!(geared_absolute), 72);
}
