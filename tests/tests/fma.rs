//! The opt-in fused multiply–adds (`model!(…, fma = true)`,
//! `Builder::fused_multiply_add`) against the independent numeric reference,
//! serial and absolute conventions, at seeded random states over every size
//! preset:
//! - `regressor · standard_parameters` equals the reference's
//!   `M q̈ + C q̇ + g + τ_f` (`standard_torque::torque_reference`), and
//!   `rigid_body_regressor` times the inertial parameters its Newton–Euler
//!   torque;
//! - `rigid_body_torque` equals the reference's RNEA and `mass_matrix` its
//!   CRBA, relative `TOL`;
//! - each `_with_trig` twin gives the plain function's bits, and the module
//!   with `cpu_dispatch = "off"` (no AVX2 + FMA copy: `mul_add` through
//!   libm, correctly rounded like the instruction) gives the same bits as the
//!   dispatched one: one result on every CPU;
//! - the fused module really differs from the default one somewhere (a few
//!   ulp), so the option is not silently ignored.

use modelgen::Side;
use modelgen_tests::adapter::{self, Worst};
use modelgen_tests::standard_torque::{standard_reference, torque_reference};
use nalgebra::{DMatrix, DVector, SVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

mod serial_fma {
    modelgen_macros::model!(
        "../generated/layouts/upper_limb_serial.yaml",
        fma = true,
        functions = ["regressor", "rigid_body_regressor", "standard_parameters", "rigid_body_torque", "mass_matrix"]
    );
}
mod serial_fma_no_dispatch {
    modelgen_macros::model!(
        "../generated/layouts/upper_limb_serial.yaml",
        fma = true,
        cpu_dispatch = "off",
        functions = ["regressor", "rigid_body_regressor", "standard_parameters", "rigid_body_torque", "mass_matrix"]
    );
}
mod absolute_fma {
    modelgen_macros::model!(
        "../generated/layouts/upper_limb.yaml",
        fma = true,
        functions = ["regressor", "rigid_body_regressor", "standard_parameters", "rigid_body_torque", "mass_matrix"]
    );
}

/// Random states per layout, split over its size presets.
const STATES: usize = 1200;
/// Relative tolerance (scale-aware, see `Worst::check_scaled`).
const TOL: f64 = 1e-10;

/// One module's results at one preset and state, as dynamic matrices.
struct Results {
    regressor: DMatrix<f64>,
    regressor_with_trig: DMatrix<f64>,
    rigid_body_regressor: DMatrix<f64>,
    standard: DVector<f64>,
    torque: DVector<f64>,
    torque_with_trig: DVector<f64>,
    mass_matrix: DMatrix<f64>,
    mass_matrix_with_trig: DMatrix<f64>,
}

macro_rules! results {
    ($m:ident, $size:expr, $s:expr) => {{
        use $m as m;
        let p = m::Params::preset(m::Size::ALL[$size]);
        let v = |x: &DVector<f64>| SVector::<f64, { m::DOF }>::from_column_slice(x.as_slice());
        let (q, qd, qdd) = (v(&$s.q), v(&$s.qd), v(&$s.qdd));
        let (trig, k) = (m::JointTrig::new(&q), m::Prepared::new(&p));
        let dm = |x: &[f64], cols| DMatrix::from_column_slice(m::DOF, cols, x);
        Results {
            regressor: dm(m::regressor(&q, &qd, &qdd, &p).as_slice(), m::N_STANDARD),
            regressor_with_trig: dm(m::regressor_with_trig(&trig, &qd, &qdd, &k).as_slice(), m::N_STANDARD),
            rigid_body_regressor: dm(m::rigid_body_regressor(&q, &qd, &qdd, &p).as_slice(), m::N_INERTIAL),
            standard: DVector::from_column_slice(m::standard_parameters(&p).as_slice()),
            torque: DVector::from_column_slice(m::rigid_body_torque(&q, &qd, &qdd, &p).as_slice()),
            torque_with_trig: DVector::from_column_slice(
                m::rigid_body_torque_with_trig(&trig, &qd, &qdd, &k).as_slice(),
            ),
            mass_matrix: dm(m::mass_matrix(&q, &p).as_slice(), m::DOF),
            mass_matrix_with_trig: dm(m::mass_matrix_with_trig(&trig, &k).as_slice(), m::DOF),
        }
    }};
}

/// One module's results at a size preset (index) and state.
type Eval<'a> = &'a dyn Fn(usize, &adapter::State) -> Results;

/// Checks `fused` (with `twin`, the same module without its run-time copy,
/// if any) against the reference and `default` (the shipped module).
fn run(file: &str, seed: u64, fused: Eval, twin: Option<Eval>, default: Eval) {
    let layout = adapter::load_layout(file, Side::Right);
    let per_size = STATES.div_ceil(layout.sizes.len());
    let mut worst = [(); 4].map(|_| Worst::new(TOL));
    let mut differs = 0;
    for size in 0..layout.sizes.len() {
        let params = layout.parameter_values(size);
        let chain = adapter::dynamic_chain_from_layout(&layout, &params);
        let (columns, pi) = standard_reference(&layout, &params, &chain);
        let mut rng = ChaCha8Rng::seed_from_u64(seed + size as u64);
        for n in 0..per_size {
            let s = adapter::random_state(&mut rng, &layout);
            let at = || format!("{file}, size {}, state #{n} ({s})", layout.sizes[size].name);
            let e = fused(size, &s);
            let want = torque_reference(&layout, &params, &chain, &columns, &pi, &s);
            let floor = want.amax();
            worst[0].check_scaled((&e.regressor * &e.standard).as_slice(), want.as_slice(), floor, || {
                format!("{}: Y π", at())
            });
            let rigid = modelgen_tests::reference::rnea(&chain, &s.q, &s.qd, &s.qdd);
            let k = e.rigid_body_regressor.ncols();
            let got = &e.rigid_body_regressor * e.standard.rows(0, k);
            worst[0].check_scaled(got.as_slice(), rigid.as_slice(), floor, || format!("{}: rigid Y π", at()));
            worst[1].check_scaled(e.torque.as_slice(), rigid.as_slice(), rigid.amax(), || {
                format!("{}: rigid_body_torque", at())
            });
            let m_ref = modelgen_tests::reference::crba(&chain, &s.q);
            worst[2].check_scaled(e.mass_matrix.as_slice(), m_ref.as_slice(), m_ref.amax(), || {
                format!("{}: mass_matrix", at())
            });
            assert_eq!(e.regressor, e.regressor_with_trig, "{}: regressor_with_trig", at());
            assert_eq!(e.torque, e.torque_with_trig, "{}: rigid_body_torque_with_trig", at());
            assert_eq!(e.mass_matrix, e.mass_matrix_with_trig, "{}: mass_matrix_with_trig", at());
            if let Some(twin) = twin {
                let t = twin(size, &s);
                assert_eq!(e.regressor, t.regressor, "{}: regressor without the run-time copy", at());
                assert_eq!(e.torque, t.torque, "{}: rigid_body_torque without the run-time copy", at());
                assert_eq!(e.mass_matrix, t.mass_matrix, "{}: mass_matrix without the run-time copy", at());
            }
            let d = default(size, &s);
            worst[3].check_scaled(e.regressor.as_slice(), d.regressor.as_slice(), d.regressor.amax(), || {
                format!("{}: regressor vs the default module", at())
            });
            if e.regressor != d.regressor || e.torque != d.torque || e.mass_matrix != d.mass_matrix {
                differs += 1;
            }
        }
    }
    let names = ["Y π vs reference", "rigid_body_torque vs RNEA", "mass_matrix vs CRBA", "Y vs default module"];
    for (name, w) in names.iter().zip(&worst) {
        println!("{file}: {name}: {}", w.summary());
        w.assert_ok(&format!("{file}: {name}"));
    }
    assert!(differs > 0, "{file}: the fused module gave the default module's bits at every state");
}

#[test]
fn serial_fma_module_against_the_reference() {
    run(
        "upper_limb_serial.yaml",
        2100,
        &|size, s| results!(serial_fma, size, s),
        Some(&|size, s| results!(serial_fma_no_dispatch, size, s)),
        &|size, s| {
            use modelgen_generated::upper_limb_serial as shipped;
            results!(shipped, size, s)
        },
    );
}

#[test]
fn absolute_fma_module_against_the_reference() {
    run("upper_limb.yaml", 2200, &|size, s| results!(absolute_fma, size, s), None, &|size, s| {
        use modelgen_generated::upper_limb as shipped;
        results!(shipped, size, s)
    });
}

/// A `no_std` module cannot have `mul_add`: a typed error, not a module
/// that fails to compile.
#[test]
fn fma_with_no_std_is_a_typed_error() {
    let layout = adapter::load_layout("upper_limb_serial.yaml", Side::Right);
    let model = modelgen::Model::try_new(&layout, &modelgen::Limits::default()).expect("the shipped layout");
    let options = modelgen::emit::EmitOptions { fma: true, no_std: true, ..Default::default() };
    let e = modelgen::emit::try_emit_file(&model, &options).expect_err("fma with no_std");
    assert!(matches!(e, modelgen::Error::FmaNeedsStd { .. }), "{e}");
    assert!(e.to_string().contains("no_std") && e.to_string().contains("hint"), "{e}");
}
