//! The `no_std` modules against the `std` ones of `modelgen-generated`:
//! `f64` bit for bit at seeded random states (every size preset), `f32`
//! within the README's bounds — for the paper's robot over its
//! rehabilitation exercise (`generated/exercises/upper_limb_rehab.yaml`),
//! for its serial twin over the same exercise and for the SCARA at random
//! states within its joint ranges.

use modelgen_nostd as ns;
use nalgebra::{SVector, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The bit patterns of a sequence of `f64`.
fn bits<'a>(xs: impl IntoIterator<Item = &'a f64>) -> Vec<u64> {
    xs.into_iter().map(|x| x.to_bits()).collect()
}

fn uniform<const N: usize>(rng: &mut ChaCha8Rng, range: f64) -> SVector<f64, N> {
    SVector::from_fn(|_, _| rng.gen_range(-range..range))
}

/// Every function the modules have (and the `_with_trig` twins), `f64`
/// `no_std` against `std`, compared by bits, at 150 random states per preset.
macro_rules! bit_for_bit {
    ($test:ident, $ns:ident, $std:ident) => {
        #[test]
        fn $test() {
            use modelgen_generated::$std as st;
            use ns::$ns as nm;
            const DOF: usize = st::DOF;
            let mut rng = ChaCha8Rng::seed_from_u64(0x5eed);
            let mut compared = 0;
            for (k, &size) in st::Size::ALL.iter().enumerate() {
                let (pn, ps) = (nm::Params::preset(nm::Size::ALL[k]), st::Params::preset(size));
                assert_eq!(nm::Size::ALL[k].name(), size.name());
                for _ in 0..150 {
                    let q = uniform::<DOF>(&mut rng, 3.0);
                    let qd = uniform::<DOF>(&mut rng, 2.0);
                    let qdd = uniform::<DOF>(&mut rng, 5.0);
                    let tau = uniform::<DOF>(&mut rng, 10.0);
                    let lambda = uniform::<DOF>(&mut rng, 1.0);
                    let forces: [Vector3<f64>; st::N_INTERACTION] =
                        std::array::from_fn(|_| uniform::<3>(&mut rng, 20.0));
                    let flat = |a: &[Vector3<f64>]| bits(a.iter().flat_map(|v| v.iter()));
                    assert_eq!(flat(&nm::positions(&q, &pn)), flat(&st::positions(&q, &ps)));
                    assert_eq!(flat(&nm::velocities(&q, &qd, &pn)), flat(&st::velocities(&q, &qd, &ps)));
                    assert_eq!(
                        flat(&nm::accelerations(&q, &qd, &qdd, &pn)),
                        flat(&st::accelerations(&q, &qd, &qdd, &ps))
                    );
                    assert_eq!(bits(&nm::end_jacobian(&q, &pn)), bits(&st::end_jacobian(&q, &ps)));
                    assert_eq!(bits(&nm::mass_matrix(&q, &pn)), bits(&st::mass_matrix(&q, &ps)));
                    assert_eq!(bits(&nm::coriolis_matrix(&q, &qd, &pn)), bits(&st::coriolis_matrix(&q, &qd, &ps)));
                    assert_eq!(bits(&nm::gravity_torque(&q, &pn)), bits(&st::gravity_torque(&q, &ps)));
                    assert_eq!(bits(&nm::friction_torque(&q, &qd, &pn)), bits(&st::friction_torque(&q, &qd, &ps)));
                    assert_eq!(
                        bits(&nm::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &pn)),
                        bits(&st::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &ps))
                    );
                    let (tn, kn) = (nm::JointTrig::new(&q), nm::Prepared::new(&pn));
                    let (ts, ks) = (st::JointTrig::new(&q), st::Prepared::new(&ps));
                    assert_eq!(bits(&tn.sin), bits(&ts.sin));
                    assert_eq!(bits(&tn.cos), bits(&ts.cos));
                    assert_eq!(
                        bits(&nm::inverse_dynamics_with_trig(&tn, &qd, &qdd, &forces, &lambda, &kn)),
                        bits(&st::inverse_dynamics_with_trig(&ts, &qd, &qdd, &forces, &lambda, &ks))
                    );
                    assert_eq!(bits(&nm::regressor(&q, &qd, &qdd, &pn)), bits(&st::regressor(&q, &qd, &qdd, &ps)));
                    assert_eq!(
                        bits(&nm::base_regressor(&q, &qd, &qdd, &pn)),
                        bits(&st::base_regressor(&q, &qd, &qdd, &ps))
                    );
                    assert_eq!(nm::kinetic_energy(&q, &qd, &pn).to_bits(), st::kinetic_energy(&q, &qd, &ps).to_bits());
                    let fn_ = nm::forward_dynamics(&q, &qd, &tau, &forces, &lambda, &pn).ok();
                    let fs = st::forward_dynamics(&q, &qd, &tau, &forces, &lambda, &ps).ok();
                    assert_eq!(fn_.map(|v| bits(&v)), fs.map(|v| bits(&v)));
                    let (sn, ss) = (
                        nm::step_rk4(&q, &qd, &tau, &forces, &lambda, 1e-3, &pn).ok(),
                        st::step_rk4(&q, &qd, &tau, &forces, &lambda, 1e-3, &ps).ok(),
                    );
                    assert_eq!(sn.map(|(a, b)| (bits(&a), bits(&b))), ss.map(|(a, b)| (bits(&a), bits(&b))));
                    compared += 1;
                }
            }
            assert!(compared >= 150);
        }
    };
}

bit_for_bit!(upper_limb_f64_is_the_std_module_bit_for_bit, upper_limb, upper_limb);
bit_for_bit!(serial_twin_f64_is_the_std_module_bit_for_bit, upper_limb_serial, upper_limb_serial);
bit_for_bit!(scara_f64_is_the_std_module_bit_for_bit, scara, scara);

/// The module with only a controller's functions computes them as the full
/// module does, in both scalars.
#[test]
fn controller_subset_is_the_full_module() {
    use ns::upper_limb as full;
    use ns::upper_limb_controller as sub;
    const DOF: usize = full::DOF;
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (pf, ps) = (full::Params::large(), sub::Params::large());
    for _ in 0..100 {
        let (q, qd, qdd) =
            (uniform::<DOF>(&mut rng, 2.0), uniform::<DOF>(&mut rng, 2.0), uniform::<DOF>(&mut rng, 4.0));
        let forces = [Vector3::new(1.0, -2.0, 3.0); full::N_INTERACTION];
        let lambda = SVector::zeros();
        let tau = full::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &pf);
        assert_eq!(bits(&sub::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &ps)), bits(&tau));
        let a = full::forward_dynamics(&q, &qd, &tau, &forces, &lambda, &pf).unwrap();
        assert_eq!(bits(&sub::forward_dynamics(&q, &qd, &tau, &forces, &lambda, &ps).unwrap()), bits(&a));
        let x = full::positions(&q, &pf);
        let y = sub::positions(&q, &ps);
        assert_eq!(bits(x.iter().flat_map(|v| v.iter())), bits(y.iter().flat_map(|v| v.iter())));
        let (q32, qd32, qdd32) = (q.cast::<f32>(), qd.cast::<f32>(), qdd.cast::<f32>());
        let forces32 = forces.map(|f| f.cast::<f32>());
        let lambda32 = SVector::<f32, DOF>::zeros();
        let macro_tau = ns::upper_limb_macro_f32::inverse_dynamics(
            &q32,
            &qd32,
            &qdd32,
            &forces32,
            &lambda32,
            &ns::upper_limb_macro_f32::Params::large(),
        );
        let f32_tau = ns::upper_limb_f32::inverse_dynamics(
            &q32,
            &qd32,
            &qdd32,
            &forces32,
            &lambda32,
            &ns::upper_limb_f32::Params::large(),
        );
        assert_eq!(macro_tau.map(f32::to_bits), f32_tau.map(f32::to_bits), "the macro's module is the builder's");
        let k = ns::upper_limb_controller_f32::Prepared::new(&ns::upper_limb_controller_f32::Params::large());
        let ff = ns::feedforward(&q32, &qd32, &qdd32, &k);
        let no_force = [Vector3::<f32>::zeros(); full::N_INTERACTION];
        let want = ns::upper_limb_f32::inverse_dynamics(
            &q32,
            &qd32,
            &qdd32,
            &no_force,
            &lambda32,
            &ns::upper_limb_f32::Params::large(),
        );
        assert_eq!(ff.map(f32::to_bits), want.map(f32::to_bits), "the README's feedforward");
        assert_eq!(
            ns::upper_limb_controller_f32::inverse_dynamics(
                &q32,
                &qd32,
                &qdd32,
                &forces32,
                &lambda32,
                &ns::upper_limb_controller_f32::Params::large()
            ),
            ns::upper_limb_f32::inverse_dynamics(
                &q32,
                &qd32,
                &qdd32,
                &forces32,
                &lambda32,
                &ns::upper_limb_f32::Params::large()
            )
        );
    }
}

/// Worst errors of an `f32` module against `f64` over a set of states.
#[derive(Debug, Default)]
struct Worst {
    /// max over states of ‖τ₃₂ − τ₆₄‖ / ‖τ₆₄‖ (inverse dynamics).
    tau_relative: f64,
    /// max over states of the worst point's |x₃₂ − x₆₄| \[mm\].
    position_mm: f64,
    /// max over states of ‖q̈₃₂ − q̈₆₄‖ / ‖q̈₆₄‖ (forward dynamics).
    qdd_relative: f64,
    states: usize,
}

/// Compares module `$f32` with `$f64` (both `no_std`) at the states `$states`
/// (an iterator of `(q, qd, qdd)` as `Vec<f64>`), every size preset, with
/// the force `$force` (`(point index, [N])`) at its interaction point.
macro_rules! f32_against_f64 {
    ($f32:ident, $f64:ident, $states:expr, $force:expr) => {{
        use ns::$f32 as s;
        use ns::$f64 as d;
        const DOF: usize = d::DOF;
        let mut worst = Worst::default();
        let force: Option<(usize, [f64; 3])> = $force;
        for (k, &size) in d::Size::ALL.iter().enumerate() {
            let (pd, ps) = (d::Params::preset(size), s::Params::preset(s::Size::ALL[k]));
            for (q, qd, qdd) in $states {
                let q = SVector::<f64, DOF>::from_column_slice(q);
                let qd = SVector::<f64, DOF>::from_column_slice(qd);
                let qdd = SVector::<f64, DOF>::from_column_slice(qdd);
                let mut forces = [Vector3::<f64>::zeros(); d::N_INTERACTION];
                if let Some((point, f)) = force {
                    if let Some(j) = d::INTERACTION_POINTS.iter().position(|p| p.index() == point) {
                        forces[j] = Vector3::from(f);
                    }
                }
                let lambda = SVector::<f64, DOF>::zeros();
                let tau = d::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &pd);
                let (q32, qd32, qdd32) = (q.cast::<f32>(), qd.cast::<f32>(), qdd.cast::<f32>());
                let forces32 = forces.map(|f| f.cast::<f32>());
                let lambda32 = lambda.cast::<f32>();
                let tau32 = s::inverse_dynamics(&q32, &qd32, &qdd32, &forces32, &lambda32, &ps).cast::<f64>();
                worst.tau_relative = worst.tau_relative.max((tau32 - tau).norm() / tau.norm());
                let (x, x32) = (d::positions(&q, &pd), s::positions(&q32, &ps));
                for (a, b) in x.iter().zip(&x32) {
                    worst.position_mm = worst.position_mm.max((b.cast::<f64>() - a).norm() * 1e3);
                }
                let a = d::forward_dynamics(&q, &qd, &tau, &forces, &lambda, &pd).unwrap();
                let a32 = s::forward_dynamics(&q32, &qd32, &tau.cast::<f32>(), &forces32, &lambda32, &ps).unwrap();
                worst.qdd_relative = worst.qdd_relative.max((a32.cast::<f64>() - a).norm() / a.norm().max(1.0));
                worst.states += 1;
            }
        }
        worst
    }};
}

/// States `(q, q̇, q̈)`.
type States = Vec<(Vec<f64>, Vec<f64>, Vec<f64>)>;

/// `(q, q̇, q̈)` of the exercise every `1 / sample_rate` seconds, for
/// `layout`, and the exercise's patient force.
fn exercise_states(layout: &str, file: &str) -> (States, Option<(usize, [f64; 3])>) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../generated");
    let text = std::fs::read_to_string(format!("{dir}/layouts/{layout}")).unwrap();
    let layout = modelgen::Layout::from_yaml(&text, layout).unwrap();
    let text = std::fs::read_to_string(format!("{dir}/exercises/{file}")).unwrap();
    let exercise = modelgen::sim::Exercise::from_yaml(&text, file, &layout).unwrap();
    let n = (exercise.duration() * exercise.sample_rate).round() as usize;
    let states = (0..=n)
        .map(|i| {
            let d = exercise.desired(i as f64 / exercise.sample_rate);
            (d.q, d.qd, d.qdd)
        })
        .collect();
    (states, exercise.patient_force)
}

/// The bound: the paper's robot in `f32`, inverse dynamics within
/// 1e-4 relative of `f64` over the exercise (every sample, every preset,
/// with the exercise's patient force), positions within 1 µm.
#[test]
fn paper_robot_f32_within_1e_4_over_the_exercise() {
    let (states, force) = exercise_states("upper_limb.yaml", "upper_limb_rehab.yaml");
    let w = f32_against_f64!(upper_limb_f32, upper_limb, states.iter(), force);
    eprintln!(
        "upper_limb f32 over upper_limb_rehab ({} states): inverse dynamics {:.2e} relative, positions {:.2e} mm, forward dynamics {:.2e} relative",
        w.states, w.tau_relative, w.position_mm, w.qdd_relative
    );
    assert!(w.states > 1000, "{w:?}");
    assert!(w.tau_relative <= 1e-4, "{w:?}");
    assert!(w.position_mm <= 1e-3, "{w:?}");
    assert!(w.qdd_relative <= 1e-3, "{w:?}");
}

/// The serial twin over the same exercise (its coordinates are the same).
#[test]
fn serial_twin_f32_within_1e_4_over_the_exercise() {
    let (states, force) = exercise_states("upper_limb_serial.yaml", "upper_limb_rehab.yaml");
    let w = f32_against_f64!(upper_limb_serial_f32, upper_limb_serial, states.iter(), force);
    eprintln!(
        "upper_limb_serial f32 over upper_limb_rehab ({} states): inverse dynamics {:.2e} relative, positions {:.2e} mm, forward dynamics {:.2e} relative",
        w.states, w.tau_relative, w.position_mm, w.qdd_relative
    );
    assert!(w.tau_relative <= 1e-4, "{w:?}");
    assert!(w.position_mm <= 1e-3, "{w:?}");
    assert!(w.qdd_relative <= 1e-3, "{w:?}");
}

/// The SCARA at random states: joints within ±π (the prismatic one within
/// ±0.1 m), rates within ±2, accelerations within ±5.
#[test]
fn scara_f32_within_1e_4_at_random_states() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let dof = ns::scara::DOF;
    let prismatic: Vec<bool> = ns::scara::COORDINATES.iter().map(|c| *c == "P").collect(); // the quill
    let states: Vec<_> = (0..500)
        .map(|_| {
            let q = (0..dof).map(|i| if prismatic[i] { rng.gen_range(-0.1..0.1) } else { rng.gen_range(-3.1..3.1) });
            let q: Vec<f64> = q.collect();
            let qd: Vec<f64> = (0..dof).map(|_| rng.gen_range(-2.0..2.0)).collect();
            let qdd: Vec<f64> = (0..dof).map(|_| rng.gen_range(-5.0..5.0)).collect();
            (q, qd, qdd)
        })
        .collect();
    let w = f32_against_f64!(scara_f32, scara, states.iter(), None);
    eprintln!(
        "scara f32 at {} random states: inverse dynamics {:.2e} relative, positions {:.2e} mm, forward dynamics {:.2e} relative",
        w.states, w.tau_relative, w.position_mm, w.qdd_relative
    );
    assert!(w.tau_relative <= 1e-4, "{w:?}");
    assert!(w.position_mm <= 1e-3, "{w:?}");
    assert!(w.qdd_relative <= 1e-3, "{w:?}");
}
