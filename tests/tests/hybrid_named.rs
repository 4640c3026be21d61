//! Named hybrid masks (the layout's `hybrid:` key): the emitted, unrolled
//! `hybrid_dynamics_<name>` against the run-time-mask `hybrid_dynamics` (bit
//! for bit: the same operations in the same order) and against the complete
//! eq. (18) plugged back (`inverse_dynamics` at the returned q̈ gives the
//! returned τ, and the given torques on the torque joints); and
//! `Err(SingularMassMatrix)`, not NaN, on a free block that really is singular.

use modelgen::Side;
use modelgen_generated::scara as m;
use modelgen_tests::adapter;
use nalgebra::{DVector, SVector, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

mod singular_block {
    modelgen_macros::model!("layouts/singular_block.yaml");
}

const STATES: usize = 500;

type Named = fn(
    &SVector<f64, { m::DOF }>,
    &SVector<f64, { m::DOF }>,
    &SVector<f64, { m::DOF }>,
    &[Vector3<f64>; m::N_INTERACTION],
    &SVector<f64, { m::DOF }>,
    &m::Params,
) -> Result<m::Hybrid, m::SingularMassMatrix>;

#[test]
fn named_masks_are_the_run_time_mask_bit_for_bit_and_satisfy_eq_18() {
    use m::Given::{Acceleration as A, Torque as T};
    let layout = adapter::load_layout("scara.yaml", Side::Right);
    assert_eq!(layout.hybrid_masks.len(), 2);
    let masks: [(&str, Named, [m::Given; m::DOF]); 2] = [
        ("passive_tool", m::hybrid_dynamics_passive_tool, [A, A, A, T]),
        ("free_arm", m::hybrid_dynamics_free_arm, [T, T, A, A]),
    ];
    for (name, given) in masks.iter().map(|(n, _, g)| (n, g)) {
        let mask = layout.hybrid_masks.iter().find(|x| x.name == **name).unwrap();
        assert_eq!(mask.torque, given.iter().map(|g| *g == T).collect::<Vec<_>>(), "{name}");
    }
    let mut rng = ChaCha8Rng::seed_from_u64(33);
    let p = m::Params::nominal();
    for n in 0..STATES {
        let input = adapter::random_dynamics_input(&mut rng, &layout, 20.0, 3.0);
        let s = |v: &DVector<f64>| SVector::<f64, { m::DOF }>::from_column_slice(v.as_slice());
        let (q, qd, qdd) = (s(&input.state.q), s(&input.state.qd), s(&input.state.qdd));
        let forces: [Vector3<f64>; m::N_INTERACTION] = std::array::from_fn(|j| input.forces[j]);
        let lambda = s(&input.lambda);
        let tau_true = m::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &p);
        for (name, named, given) in &masks {
            let known = SVector::<f64, { m::DOF }>::from_fn(|i, _| if given[i] == T { tau_true[i] } else { qdd[i] });
            let what = || format!("{name}, state {n}: {input}");
            let h = named(&q, &qd, &known, &forces, &lambda, &p).unwrap_or_else(|_| panic!("singular: {}", what()));
            let runtime = m::hybrid_dynamics(&q, &qd, &known, given, &forces, &lambda, &p).unwrap();
            assert_eq!(h, runtime, "{}", what());
            let back = m::inverse_dynamics(&q, &qd, &h.qdd, &forces, &lambda, &p);
            let scale = tau_true.amax().max(1.0);
            for i in 0..m::DOF {
                assert!((back[i] - h.tau[i]).abs() <= 1e-10 * scale, "τ[{i}] plugged back, {}", what());
                assert!((h.tau[i] - tau_true[i]).abs() <= 1e-10 * scale, "τ[{i}], {}", what());
                if given[i] == T {
                    assert_eq!(h.tau[i], known[i], "{}", what());
                } else {
                    assert_eq!(h.qdd[i], known[i], "{}", what());
                }
            }
        }
    }
}

/// The turntable of `tests/layouts/singular_block.yaml` has no rotational
/// inertia, so M's block of `phi` is exactly zero: solving for its q̈ is
/// `Err(SingularMassMatrix)` (run-time and named mask alike); prescribing
/// it and solving for the slider is fine.
#[test]
fn a_really_singular_free_block_is_an_error_not_nan() {
    use s::Given::{Acceleration as A, Torque as T};
    use singular_block as s;
    let p = s::Params::nominal();
    let (forces, lambda) = ([Vector3::zeros(); s::N_INTERACTION], SVector::<f64, { s::DOF }>::zeros());
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..50 {
        let q = SVector::<f64, { s::DOF }>::from_fn(|_, _| rng.gen_range(-1.0..1.0));
        let qd = SVector::<f64, { s::DOF }>::from_fn(|_, _| rng.gen_range(-1.0..1.0));
        let known = SVector::<f64, { s::DOF }>::from_fn(|_, _| rng.gen_range(-1.0..1.0));
        let m = s::mass_matrix(&q, &p);
        assert_eq!((m[(1, 1)], m[(0, 1)]), (0.0, 0.0), "phi has no inertia: {m}");
        assert_eq!(s::hybrid_dynamics(&q, &qd, &known, &[A, T], &forces, &lambda, &p), Err(s::SingularMassMatrix));
        assert_eq!(
            s::hybrid_dynamics_free_turntable(&q, &qd, &known, &forces, &lambda, &p),
            Err(s::SingularMassMatrix)
        );
        assert_eq!(s::hybrid_dynamics(&q, &qd, &known, &[T, T], &forces, &lambda, &p), Err(s::SingularMassMatrix));
        let ok = s::hybrid_dynamics_free_slider(&q, &qd, &known, &forces, &lambda, &p)
            .expect("the slider's block is 1.5 kg");
        assert_eq!(Ok(ok), s::hybrid_dynamics(&q, &qd, &known, &[T, A], &forces, &lambda, &p));
        assert!(ok.qdd.iter().chain(ok.tau.iter()).all(|x| x.is_finite()));
    }
}
