//! The shipped layouts emitted for a `#![no_std]` crate — the paper's
//! upper-limb robot, its serial twin and the SCARA, in `f64` and `f32`, and
//! the paper's robot with only a controller's functions — built by `cargo
//! test --workspace` on the host as a firmware crate would be built for a
//! microcontroller: this crate is `#![no_std]` and depends on nalgebra with
//! `default-features = false, features = ["libm"]` (see `build.rs` for the
//! builder options).
//!
//! The tests (`tests/against_std.rs`) compare the `f64` modules bit for bit
//! with the `std` modules of `modelgen-generated`, and the `f32` ones with
//! `f64` within the bounds the README documents.
//!
//! # nalgebra's features
//!
//! Cargo unifies a dependency's features over what one build needs. Built
//! alone (`cargo build -p modelgen-nostd`, or as a firmware's dependency),
//! the nalgebra this crate links has no `std` (`cargo tree -e
//! normal,features,no-proc-macro -p modelgen-nostd -i nalgebra` shows only
//! `libm`; the `std` copy the tree shows without `no-proc-macro` is the
//! host's, which the `model!` macro's modelgen runs on at compile time), so
//! this crate compiling proves the emitted modules need only `core` and libm. Built with
//! its tests, or with the whole workspace, other crates (the dev-dependency
//! `modelgen-generated`, modelgen) turn `std` on, and nalgebra's
//! `ComplexField::sqrt` is then `f64::sqrt`: the same correctly rounded
//! value as libm's.
#![no_std]

pub use nalgebra;

macro_rules! layout_module {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        pub mod $name {
            include!(concat!(env!("OUT_DIR"), "/", stringify!($name), ".rs"));
        }
    };
}

layout_module!(
    /// The paper's 7-DOF upper-limb robot, `f64`.
    upper_limb
);
layout_module!(
    /// The paper's robot as a serial (URDF-style) chain, `f64`.
    upper_limb_serial
);
layout_module!(
    /// The SCARA, `f64`.
    scara
);
layout_module!(
    /// The paper's 7-DOF upper-limb robot, `f32`.
    upper_limb_f32
);
layout_module!(
    /// The paper's robot as a serial chain, `f32`.
    upper_limb_serial_f32
);
layout_module!(
    /// The SCARA, `f32`.
    scara_f32
);
layout_module!(
    /// The paper's robot with only `inverse_dynamics`, `forward_dynamics` and
    /// `positions` (and what they call), `f64`.
    upper_limb_controller
);
layout_module!(
    /// [`upper_limb_controller`] in `f32`.
    upper_limb_controller_f32
);

/// The paper's robot's inverse dynamics in `f32` through the proc macro
/// (`model!(…, no_std = true, scalar = "f32", functions = ["inverse_dynamics"])`).
pub mod upper_limb_macro_f32 {
    modelgen_macros::model!(
        "../../generated/layouts/upper_limb.yaml",
        no_std = true,
        scalar = "f32",
        functions = ["inverse_dynamics"]
    );
}

/// The README's firmware example ("Embedded (no_std, f32)"), compiled:
/// computed-torque feedforward at one control tick, from the controller's
/// `f32` module and its parameter-only values `k` (`Prepared::new`, once).
pub fn feedforward(
    q: &nalgebra::SVector<f32, { upper_limb_controller_f32::DOF }>,
    qd: &nalgebra::SVector<f32, { upper_limb_controller_f32::DOF }>,
    qdd: &nalgebra::SVector<f32, { upper_limb_controller_f32::DOF }>,
    k: &upper_limb_controller_f32::Prepared,
) -> nalgebra::SVector<f32, { upper_limb_controller_f32::DOF }> {
    use upper_limb_controller_f32 as m;
    let no_force = [nalgebra::Vector3::zeros(); m::N_INTERACTION];
    m::inverse_dynamics_with_trig(&m::JointTrig::new(q), qd, qdd, &no_force, &nalgebra::SVector::zeros(), k)
}
