//! Folding a size preset into constants (`model!(…, fold = "large")`) changes
//! the operation count, not the values: the folded module equals the
//! parameterized one evaluated at that preset.

use modelgen_generated::{upper_limb, upper_limb_serial};
use nalgebra::{SVector, Vector3};
use rand::{Rng, SeedableRng};

mod folded_absolute {
    modelgen_macros::model!("../generated/layouts/upper_limb.yaml", fold = "large");
}
mod folded_serial {
    modelgen_macros::model!("../generated/layouts/upper_limb_serial.yaml", fold = "small");
}

fn close(a: &[f64], b: &[f64], what: &str) {
    let scale = b.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (x, y) in a.iter().zip(b) {
        assert!((x - y).abs() <= 1e-11 * scale, "{what}: folded {x} vs parameterized {y}");
    }
}

macro_rules! check {
    ($folded:ident, $module:ident, $preset:ident, $seed:expr) => {{
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64($seed);
        let (p, pf) = ($module::Params::$preset(), $folded::Params::default());
        for _ in 0..200 {
            let v = |rng: &mut rand_chacha::ChaCha8Rng, r: f64| SVector::<f64, 7>::from_fn(|_, _| rng.gen_range(-r..r));
            let (q, qd, qdd, lambda) = (v(&mut rng, 3.0), v(&mut rng, 2.0), v(&mut rng, 4.0), v(&mut rng, 1.0));
            let forces = [Vector3::new(1.0, -2.0, 3.0), Vector3::new(0.5, 0.0, -1.0), Vector3::new(-4.0, 2.0, 1.0)];
            close(
                $folded::positions(&q, &pf).iter().flat_map(|x| x.iter().copied()).collect::<Vec<_>>().as_slice(),
                $module::positions(&q, &p).iter().flat_map(|x| x.iter().copied()).collect::<Vec<_>>().as_slice(),
                "positions",
            );
            close($folded::mass_matrix(&q, &pf).as_slice(), $module::mass_matrix(&q, &p).as_slice(), "mass matrix");
            close(
                $folded::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &pf).as_slice(),
                $module::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &p).as_slice(),
                "inverse dynamics",
            );
            let tau = $module::inverse_dynamics(&q, &qd, &qdd, &forces, &lambda, &p);
            close(
                $folded::forward_dynamics(&q, &qd, &tau, &forces, &lambda, &pf).unwrap().as_slice(),
                qdd.as_slice(),
                "forward dynamics",
            );
        }
    }};
}

#[test]
fn folded_absolute_equals_the_large_preset() {
    check!(folded_absolute, upper_limb, large, 7);
}

#[test]
fn folded_serial_equals_the_small_preset() {
    check!(folded_serial, upper_limb_serial, small, 8);
}
