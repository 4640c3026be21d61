//! The emitted `Grasp` struct: what the catalog's `grasp` function returns
//! (the formulas are in `model::grasp`).

use proc_macro2::TokenStream;
use quote::quote;

/// `Grasp` and `GRASP_POINT`, for a layout with a `grasp:` key.
pub(super) fn items(layout: &crate::Layout, na: &syn::Path) -> TokenStream {
    let Some(g) = &layout.grasp else { return TokenStream::new() };
    let point = proc_macro2::Ident::new(&layout.points[g.point].name, proc_macro2::Span::call_site());
    let axes = g.jaw_axes();
    let axis_doc = format!(
        " The jaw frame's axes in the frame of the grasp point's body: x (jaw normal) = `{:?}`, y = `{:?}`, z = `{:?}`.",
        axes[0].as_slice(),
        axes[1].as_slice(),
        axes[2].as_slice()
    );
    quote! {
        /// The point where the grasped object is held (the layout's `grasp.point`).
        pub const GRASP_POINT: Point = Point::#point;

        /// The grasped object at one state, from [`grasp`] (the paper's eqs. 7–8).
        /// The jaw frame moves with the grasp point's body: x is the jaw normal
        /// (the left jaw pushes the object along +x with N_L, the right jaw along
        /// −x with N_R), y and z complete a right-handed frame.
        #[doc = #axis_doc]
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct Grasp {
            /// The object's acceleration \[m/s²\], jaw frame (it moves with the grasp point).
            pub object_acceleration: #na::Vector3<f64>,
            /// `[F_y, F_z]` \[N\]: the tangential (friction) force each jaw supplies, jaw frame.
            pub friction_per_jaw: #na::SVector<f64, 2>,
            /// `N_L − N_R` \[N\] (eq. 8's first row: m a_x less gravity's x component).
            pub normal_force_difference: f64,
            /// `N_min = sqrt(F_y² + F_z²) / μ_min` \[N\]: the least normal force on the
            /// less loaded jaw that holds the object for every friction coefficient
            /// in the layout's range.
            pub normal_force_min: f64,
            /// `sqrt(F_y² + F_z²) / μ_max` \[N\]: with less, the object slips for every
            /// coefficient in the range.
            pub normal_force_slip: f64,
            /// `N_min / k` \[m\]: how far the contact spring (stiffness k) must be
            /// compressed on the less loaded jaw.
            pub squeeze_min: f64,
            /// `J_Gᵀ m (a_G − g)`: the joint torques the object's load adds to eq. (18) (eq. 7).
            pub joint_torque: #na::SVector<f64, DOF>,
        }
    }
}
