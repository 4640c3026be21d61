//! The `modelgen_macros::model!` proc macro and the build.rs builder
//! (`modelgen_generated`) emit the same module: equal constants (name, DOF,
//! counts, coordinate, point and body names, end point, size presets and
//! their parameter values) and bit-identical results of every function at
//! `STATES` seeded random states per size preset.

use modelgen::Side;
use modelgen_tests::adapter::{self, Module};
use modelgen_tests::emitted_module;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Random states per size preset.
const STATES: usize = 100;

mod macro_upper_limb {
    modelgen_macros::model!("../generated/layouts/upper_limb.yaml");
}
mod macro_upper_limb_left {
    modelgen_macros::model!("../generated/layouts/upper_limb.yaml", side = "left");
}
mod macro_upper_limb_serial {
    modelgen_macros::model!("../generated/layouts/upper_limb_serial.yaml");
}
mod macro_scara {
    modelgen_macros::model!("../generated/layouts/scara.yaml");
}
/// Without run-time CPU detection the expansion has no `unsafe`.
#[forbid(unsafe_code)]
mod macro_upper_limb_serial_portable {
    modelgen_macros::model!("../generated/layouts/upper_limb_serial.yaml", cpu_dispatch = "off");
}

/// Same constants, and the same bits from every function (`-0.0` ≠ `0.0`).
fn same(from_macro: Module, from_build: Module, file: &str, side: Side, seed: u64) {
    assert_eq!(from_macro.constants, from_build.constants, "{file}: constants");
    let layout = adapter::load_layout(file, side);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut compared = 0;
    for size in 0..layout.sizes.len() {
        for n in 0..STATES {
            let state = adapter::random_state(&mut rng, &layout);
            let a = (from_macro.eval)(size, &state).functions();
            let b = (from_build.eval)(size, &state).functions();
            for ((name, x), (_, y)) in a.iter().zip(&b) {
                for (i, (u, v)) in x.iter().zip(y).enumerate() {
                    assert!(
                        u.to_bits() == v.to_bits(),
                        "{file} {side:?}, size {size}, state #{n} ({state}): {name}[{i}]: macro {u:e} ≠ build {v:e}"
                    );
                    compared += 1;
                }
            }
        }
    }
    println!("{file} {side:?}: {compared} values bit-identical");
}

/// `model!("upper_limb.yaml")` = `modelgen_generated::upper_limb`.
#[test]
fn upper_limb_macro_equals_build() {
    let (m, b) = (emitted_module!(macro_upper_limb), emitted_module!(modelgen_generated::upper_limb));
    same(m, b, "upper_limb.yaml", Side::Right, 41);
}

/// `model!("upper_limb.yaml", side = "left")` = `modelgen_generated::upper_limb_left`.
#[test]
fn upper_limb_left_macro_equals_build() {
    let (m, b) = (emitted_module!(macro_upper_limb_left), emitted_module!(modelgen_generated::upper_limb_left));
    same(m, b, "upper_limb.yaml", Side::Left, 42);
}

/// `model!("upper_limb_serial.yaml")` = `modelgen_generated::upper_limb_serial`.
#[test]
fn upper_limb_serial_macro_equals_build() {
    let (m, b) = (emitted_module!(macro_upper_limb_serial), emitted_module!(modelgen_generated::upper_limb_serial));
    same(m, b, "upper_limb_serial.yaml", Side::Right, 43);
}

/// `model!(…, cpu_dispatch = "off")` (every function and the sines and
/// cosines for the ISA the crate is built for only, no `unsafe`) gives the
/// same bits as the build's module, which picks AVX2 code where this CPU has it.
#[test]
fn portable_module_gives_the_dispatched_bits() {
    let (m, b) =
        (emitted_module!(macro_upper_limb_serial_portable), emitted_module!(modelgen_generated::upper_limb_serial));
    same(m, b, "upper_limb_serial.yaml", Side::Right, 45);
}

/// `model!("scara.yaml")` = `modelgen_generated::scara` (prismatic joint, one preset).
#[test]
fn scara_macro_equals_build() {
    let (m, b) = (emitted_module!(macro_scara), emitted_module!(modelgen_generated::scara));
    same(m, b, "scara.yaml", Side::Right, 44);
}

/// The macro's items are the build's, type for type: the same `Params` presets
/// and `Point`/`Size` variants, and `PointKinematics` with the same fields.
#[test]
fn macro_items_have_the_build_shapes() {
    use macro_upper_limb as m;
    use modelgen_generated::upper_limb as b;
    assert_eq!(format!("{:?}", m::Params::default()), format!("{:?}", b::Params::default()));
    assert_eq!(format!("{:?}", m::Point::ALL), format!("{:?}", b::Point::ALL));
    assert_eq!(format!("{:?}", m::Size::ALL), format!("{:?}", b::Size::ALL));
    assert_eq!(m::END_POINT.name(), b::END_POINT.name());
    let q = nalgebra::SVector::<f64, { m::DOF }>::from_fn(|i, _| 0.1 * i as f64);
    let (pm, pb) = (m::Params::large(), b::Params::large());
    let (km, kb) = (m::point_kinematics(&q, &q, &q, &pm), b::point_kinematics(&q, &q, &q, &pb));
    assert_eq!(format!("{km:?}"), format!("{kb:?}"));
}
