//! The emitted regressor and base parameters of every shipped layout with
//! mass data (both conventions, the left arm too) against the independent
//! numeric reference (`reference::standard`, spatial RNEA / projected
//! Newton–Euler from standard parameters; friction from the layout's data
//! and the reference's point Jacobians):
//! - `standard_parameters(p)` equals π built here from the layout's mass
//!   items (parallel-axis theorem onto each moving body's origin, welded
//!   bodies lumped) and friction coefficients, in the documented order;
//! - `rigid_body_regressor` times the inertial parameters equals the
//!   reference's Newton–Euler torque (no friction);
//! - `regressor · standard_parameters` equals the reference's
//!   `M q̈ + C q̇ + g + τ_f` at `STATES_PER_LAYOUT` seeded random states, split
//!   over the size presets (three sets of lengths), relative `TOL`, and so
//!   does `base_regressor · base_parameters`; `regressor_with_trig` gives the
//!   same bits as `regressor`;
//! - every `COLUMN_EVERY`-th state, each column of `regressor` equals the
//!   reference evaluated with that one standard parameter set to one;
//! - `N_BASE` is the numeric rank of the regressor stacked over `RANK_STATES`
//!   states, and the base regressor stacked has full column rank;
//! - through modelgen's interpreter, `Y_B β = Y π` at random parameter values
//!   (every layout parameter scaled by a random factor in [0.7, 1.3]), so the
//!   base parameters' length-dependent coefficients hold at run-time values.

use modelgen::Side;
use modelgen_tests::adapter::{self, State, Worst};
use modelgen_tests::standard_torque::{column_reference, standard_reference, torque_reference};
use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Random states per layout, split evenly over its size presets.
const STATES_PER_LAYOUT: usize = 1200;
/// Every `COLUMN_EVERY`-th state also checks each column on its own.
const COLUMN_EVERY: usize = 12;
/// States stacked for the rank.
const RANK_STATES: usize = 100;
/// Relative tolerance (scale-aware, see `Worst::check_scaled`).
const TOL: f64 = 1e-10;

/// One emitted module's regressor functions at one preset and state.
struct Emitted {
    regressor: DMatrix<f64>,
    rigid_body_regressor: DMatrix<f64>,
    regressor_with_trig: DMatrix<f64>,
    standard: DVector<f64>,
    base_regressor: DMatrix<f64>,
    base: DVector<f64>,
}

struct Module {
    names: Vec<&'static str>,
    n_base: usize,
    eval: fn(usize, &State) -> Emitted,
}

macro_rules! module {
    ($($m:ident)::+) => {{
        use $($m)::+ as m;
        Module {
            names: m::STANDARD_PARAMETER_NAMES.to_vec(),
            n_base: m::N_BASE,
            eval: |size, s| {
                use nalgebra::SVector;
                let p = m::Params::preset(m::Size::ALL[size]);
                let v = |x: &DVector<f64>| SVector::<f64, { m::DOF }>::from_column_slice(x.as_slice());
                let (q, qd, qdd) = (v(&s.q), v(&s.qd), v(&s.qdd));
                let dm = |x: &[f64], cols| DMatrix::from_column_slice(m::DOF, cols, x);
                let trig = m::JointTrig::new(&q);
                let prepared = m::Prepared::new(&p);
                Emitted {
                    regressor: dm(m::regressor(&q, &qd, &qdd, &p).as_slice(), m::N_STANDARD),
                    rigid_body_regressor: dm(m::rigid_body_regressor(&q, &qd, &qdd, &p).as_slice(), m::N_INERTIAL),
                    regressor_with_trig: dm(
                        m::regressor_with_trig(&trig, &qd, &qdd, &prepared).as_slice(),
                        m::N_STANDARD,
                    ),
                    standard: DVector::from_column_slice(m::standard_parameters(&p).as_slice()),
                    base_regressor: dm(m::base_regressor(&q, &qd, &qdd, &p).as_slice(), m::N_BASE),
                    base: DVector::from_column_slice(m::base_parameters(&p).as_slice()),
                }
            },
        }
    }};
}

/// Numeric rank by SVD: singular values above `1e-9` times the largest.
fn rank(m: &DMatrix<f64>) -> usize {
    let sv = m.clone().svd(false, false).singular_values;
    let max = sv.iter().fold(0.0_f64, |a, &b| a.max(b));
    sv.iter().filter(|&&x| x > 1e-9 * max).count()
}

fn run(module: Module, file: &str, side: Side, seed: u64) {
    let layout = adapter::load_layout(file, side);
    let label = format!("{} ({file}, {side:?})", layout.name);
    let per_size = STATES_PER_LAYOUT.div_ceil(layout.sizes.len());
    let mut worst = [(); 5].map(|_| Worst::new(TOL));
    let mut states = 0;
    for size in 0..layout.sizes.len() {
        let params = layout.parameter_values(size);
        let chain = adapter::dynamic_chain_from_layout(&layout, &params);
        let (columns, pi) = standard_reference(&layout, &params, &chain);
        assert_eq!(columns.len(), module.names.len(), "{label}: number of standard parameters");
        let mut rng = ChaCha8Rng::seed_from_u64(seed + size as u64);
        for n in 0..per_size {
            let s = adapter::random_state(&mut rng, &layout);
            let at = || format!("{label}, size {}, state #{n} ({s})", layout.sizes[size].name);
            let e = (module.eval)(size, &s);
            let floor = pi.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            worst[0].check_scaled(e.standard.as_slice(), &pi, floor, || format!("{}: standard_parameters", at()));
            let want = torque_reference(&layout, &params, &chain, &columns, &pi, &s);
            let floor = want.amax();
            let got = &e.regressor * &e.standard;
            worst[1].check_scaled(got.as_slice(), want.as_slice(), floor, || format!("{}: Y π", at()));
            let got = &e.base_regressor * &e.base;
            worst[2].check_scaled(got.as_slice(), want.as_slice(), floor, || format!("{}: Y_B β", at()));
            assert_eq!(e.regressor, e.regressor_with_trig, "{}: regressor_with_trig", at());
            // The rigid-body part: the reference's Newton–Euler pass, no friction.
            let k = e.rigid_body_regressor.ncols();
            let rigid = modelgen_tests::reference::rnea(&chain, &s.q, &s.qd, &s.qdd);
            let got = &e.rigid_body_regressor * e.standard.rows(0, k);
            worst[1].check_scaled(got.as_slice(), rigid.as_slice(), floor, || format!("{}: rigid Y π", at()));
            if n % COLUMN_EVERY == 0 {
                for (k, &c) in columns.iter().enumerate() {
                    let want = column_reference(&layout, &params, &chain, c, &s);
                    let got = e.regressor.column(k).into_owned();
                    let what = || format!("{}: column {k} ({})", at(), module.names[k]);
                    // Judged against the size of the whole matrix's entries in that column's units.
                    let floor = want.amax().max(e.regressor.column(k).amax()).max(1e-300);
                    worst[3].check_scaled(got.as_slice(), want.as_slice(), floor, what);
                }
            }
            states += 1;
        }
    }

    // Rank of the stacked regressor at the default preset.
    let mut rng = ChaCha8Rng::seed_from_u64(seed + 99);
    let dof = layout.dof();
    let (mut y, mut yb) =
        (DMatrix::zeros(RANK_STATES * dof, module.names.len()), DMatrix::zeros(RANK_STATES * dof, module.n_base));
    for n in 0..RANK_STATES {
        let s = adapter::random_state(&mut rng, &layout);
        let e = (module.eval)(layout.default_size, &s);
        y.rows_mut(n * dof, dof).copy_from(&e.regressor);
        yb.rows_mut(n * dof, dof).copy_from(&e.base_regressor);
    }
    let (r, rb) = (rank(&y), rank(&yb));
    println!("{label}: {states} states; N_STANDARD {}, N_BASE {}, rank {r}", module.names.len(), module.n_base);
    let names = ["standard_parameters", "Y π vs reference", "Y_B β vs reference", "columns vs reference"];
    for (name, w) in names.iter().zip(&worst) {
        println!("  {name}: {}", w.summary());
    }
    for (name, w) in names.iter().zip(&worst) {
        w.assert_ok(&format!("{label}: {name}"));
    }
    assert_eq!(module.n_base, r, "{label}: N_BASE vs the numeric rank of the stacked regressor");
    assert_eq!(rb, module.n_base, "{label}: the stacked base regressor is rank deficient");
}

macro_rules! regressor_tests {
    ($($test:ident: $module:ident, $file:literal, $side:ident, $seed:literal;)*) => {$(
        #[test]
        #[doc = concat!("`modelgen_generated::", stringify!($module), "` regressor (", $file, ") against the reference.")]
        fn $test() {
            run(module!(modelgen_generated::$module), $file, Side::$side, $seed);
        }
    )*};
}

regressor_tests! {
    upper_limb_regressor: upper_limb, "upper_limb.yaml", Right, 1100;
    upper_limb_left_regressor: upper_limb_left, "upper_limb.yaml", Left, 1200;
    upper_limb_serial_regressor: upper_limb_serial, "upper_limb_serial.yaml", Right, 1300;
    elbow_regressor: elbow, "elbow.yaml", Right, 1400;
    wrist_regressor: wrist, "wrist.yaml", Right, 1500;
    shoulder_elbow_regressor: shoulder_elbow, "shoulder_elbow.yaml", Right, 1600;
    scara_regressor: scara, "scara.yaml", Right, 1700;
    bilateral_regressor: bilateral, "bilateral.yaml", Right, 1800;
}

/// Through modelgen's interpreter (which the emitted code equals, see
/// `interpreter.rs`): `Y_B β = Y π` at random parameter values, both
/// conventions, so the base parameters' length-dependent coefficients are
/// right for run-time `Params`, not just the presets.
#[test]
fn base_parameters_hold_at_random_parameter_values() {
    let mut rng = ChaCha8Rng::seed_from_u64(1900);
    let mut worst = Worst::new(TOL);
    for file in [
        "upper_limb.yaml",
        "upper_limb_serial.yaml",
        "shoulder_elbow.yaml",
        "scara.yaml",
        "wrist.yaml",
        "bilateral.yaml",
    ] {
        let layout = adapter::load_layout(file, Side::Right);
        let model = modelgen::Model::new(&layout);
        let reg = model.regressor.as_ref().expect("a regressor");
        let (n, nb) = (reg.len(), reg.base.len());
        let mut roots: Vec<_> = reg.rows.iter().flatten().copied().collect();
        roots.extend(&reg.values);
        roots.extend(reg.base.rows.iter().flatten());
        roots.extend(&reg.base.values);
        let mut tape = modelgen::expr::Tape::new(&model.pool, &roots);
        for k in 0..300 {
            let params: Vec<f64> =
                layout.parameter_values(layout.default_size).iter().map(|v| v * rng.gen_range(0.7..1.3)).collect();
            let s = adapter::random_state(&mut rng, &layout);
            let env = modelgen::expr::Env {
                params: &params,
                q: s.q.as_slice(),
                qd: s.qd.as_slice(),
                qdd: s.qdd.as_slice(),
                ext: &[],
            };
            let v = tape.eval(&env);
            let dof = layout.dof();
            let (y, rest) = v.split_at(dof * n);
            let (pi, rest) = rest.split_at(n);
            let (yb, beta) = rest.split_at(dof * nb);
            let want: Vec<f64> = (0..dof).map(|i| (0..n).map(|c| y[i * n + c] * pi[c]).sum()).collect();
            let got: Vec<f64> = (0..dof).map(|i| (0..nb).map(|c| yb[i * nb + c] * beta[c]).sum()).collect();
            let floor = want.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            worst.check_scaled(&got, &want, floor, || format!("{file} #{k} at {params:?}, {s}"));
        }
    }
    println!("Y_B β vs Y π at random parameters: {}", worst.summary());
    worst.assert_ok("base parameters at random parameter values");
}
