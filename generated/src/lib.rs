//! The shipped layouts (`layouts/*.yaml`), emitted at build time by modelgen's
//! build.rs builder: one module per layout, each with `DOF`, `Point`, `Params`
//! (a constructor per size preset) and allocation-free kinematics functions
//! over nalgebra fixed-size types.
//!
//! ```
//! use modelgen_generated::upper_limb::{self, Params, Point};
//! use nalgebra::SVector;
//! let q = SVector::<f64, { upper_limb::DOF }>::zeros();
//! let x = upper_limb::positions(&q, &Params::large());
//! // At the zero pose the handle T sits at x = l1 - l2 + l5 + l8 + l9 + l12 - l15.
//! let p = Params::large();
//! let expected = p.l1 - p.l2 + p.l5 + p.l8 + p.l9 + p.l12 - p.l15;
//! assert!((x[Point::T.index()].x - expected).abs() < 1e-12);
//! ```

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
    /// The paper's 7-DOF upper-limb robot, absolute convention (eqs. 11–65), right arm.
    upper_limb
);
layout_module!(
    /// The same robot mirrored for the left arm.
    upper_limb_left
);
layout_module!(
    /// The same robot as a serial (URDF-style) chain.
    upper_limb_serial
);
layout_module!(
    /// The elbow module alone, 1 DOF.
    elbow
);
layout_module!(
    /// The three wrist modules, 3 DOF.
    wrist
);
layout_module!(
    /// Shoulder and elbow modules, 4 DOF.
    shoulder_elbow
);
layout_module!(
    /// The paper's SCARA arm, RRPR (eq. 1).
    scara
);
layout_module!(
    /// Two of the paper's arms on one trunk, the left mirrored from the right: a tree, 14 DOF.
    bilateral
);
