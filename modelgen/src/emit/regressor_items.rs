//! The constants that go with the emitted `regressor` and `base_regressor`:
//! the numbers and names of the standard and base parameters (see
//! `model::regressor` and `model::base_parameters` for their order and frames).

use crate::model::{Model, StandardParameter};
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// `N_STANDARD`, `STANDARD_PARAMETER_NAMES`, `N_INERTIAL`, `N_BASE`, `BASE_PARAMETER_NAMES`
/// (nothing for a model without a regressor).
pub(super) fn items(model: &Model) -> TokenStream {
    let Some(reg) = &model.regressor else { return TokenStream::new() };
    let (n, nb) = (Literal::usize_unsuffixed(reg.len()), Literal::usize_unsuffixed(reg.base.len()));
    let inertial = reg.parameters.iter().filter(|p| matches!(p, StandardParameter::Body { .. })).count();
    let inertial = Literal::usize_unsuffixed(inertial);
    let names = reg.names.iter().map(|s| s.as_str());
    let base_names = reg.base.names.iter().map(|s| s.as_str());
    quote! {
        /// Number of standard parameters π: ten per moving body (`m`, `m c_x`,
        /// `m c_y`, `m c_z`, `I_xx`, `I_yy`, `I_zz`, `I_xy`, `I_xz`, `I_yz` of its
        /// rigid group about the body origin, body frame), then a viscous and a
        /// Coulomb coefficient per joint with friction and per skin contact.
        pub const N_STANDARD: usize = #n;
        /// Names of the standard parameters, in [`standard_parameters`] order.
        pub const STANDARD_PARAMETER_NAMES: [&str; N_STANDARD] = [#(#names),*];
        /// Number of inertial standard parameters (ten per moving body): the
        /// first ones, the columns of [`rigid_body_regressor`].
        pub const N_INERTIAL: usize = #inertial;
        /// Number of base parameters: the rank of the regressor.
        pub const N_BASE: usize = #nb;
        /// Names of the base parameters, in [`base_parameters`] order; a trailing
        /// `R` marks a regrouped combination (`modelgen show --quantity base-parameters`).
        pub const BASE_PARAMETER_NAMES: [&str; N_BASE] = [#(#base_names),*];
    }
}
