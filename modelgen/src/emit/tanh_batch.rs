//! The statement that computes a function's batched `tanh` calls (which
//! ones: `program::tanh_batch`) in one `tanh_all`.

use super::code::Atom;
use super::expr::ExprWriter;
use crate::expr::ExprId;
use crate::program::tanh_batch::arguments;
use proc_macro2::TokenStream;
use quote::quote;

/// `let tanh = tanh_all([…]);` over `batch`: each node is then read as `tanh[k]`.
pub(super) fn statement(writer: &ExprWriter<'_>, batch: &[ExprId]) -> TokenStream {
    let values = arguments(writer.pool, batch).into_iter().map(|a| writer.definition_or_name(a));
    quote!(let tanh = tanh_all([#(#values),*]);)
}

/// The name of the batch's `k`-th value.
pub(super) fn name(k: usize) -> Atom {
    super::expr::index_atom("tanh", &[k])
}
