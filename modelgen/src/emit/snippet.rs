//! Rust for a chosen set of expressions, as `let` statements: what `modelgen
//! show --format rust` prints, with the same scheduling and writer as emission
//! but libm's `sin_cos` and `tanh`, so that it pastes anywhere.

use super::expr::{ExprWriter, Names};
use crate::expr::ExprId;
use crate::model::Model;
use crate::program::{Program, Timing};
use proc_macro2::{Ident, Span};
use quote::{format_ident, quote};

/// `let` statements computing each `(label, root)`; labels must be identifiers.
pub fn rust_snippet(model: &Model, labelled: &[(String, ExprId)]) -> String {
    let pool = &model.pool;
    let roots: Vec<ExprId> = labelled.iter().map(|(_, r)| *r).collect();
    let program = Program::schedule(pool, &roots);
    let params: Vec<Ident> = model.layout.parameters.iter().map(|p| Ident::new(&p.name, Span::call_site())).collect();
    let (mut names, mut timing) = (Names::new(pool.len()), Timing::new(pool.len()));
    let ext = super::module::external_atoms(model);
    let mut lines = Vec::new();
    lines.push(super::trig::prologue(super::trig::TrigSource::Libm, &program.trig));
    let label_of = |id: ExprId| labelled.iter().find(|(_, r)| *r == id).map(|(l, _)| l.clone());
    let mut k = 0usize;
    for &id in &program.lets {
        let writer = ExprWriter {
            pool,
            names: &names,
            timing: &timing,
            params: &params,
            ext: &ext,
            libm: true,
            no_std: false,
            fma: false,
        };
        let (value, ready) = (writer.definition(id), writer.ready(id));
        let name = match label_of(id) {
            Some(label) => Ident::new(&label, Span::call_site()),
            None => {
                k += 1;
                format_ident!("t{}", k - 1)
            }
        };
        lines.push(quote!(let #name = #value;));
        names.bind(id, super::code::Atom::Name(name.clone()));
        timing.bind(id, ready);
    }
    let writer = ExprWriter {
        pool,
        names: &names,
        timing: &timing,
        params: &params,
        ext: &ext,
        libm: true,
        no_std: false,
        fma: false,
    };
    for (label, root) in labelled {
        if !program.is_bound(*root) {
            let name = Ident::new(label, Span::call_site());
            let value = writer.definition_or_name(*root);
            lines.push(quote!(let #name = #value;));
        }
    }
    let file: syn::File = syn::parse2(quote!(fn snippet() { #(#lines)* })).expect("valid Rust");
    let text = prettyplease::unparse(&file);
    let body: Vec<&str> = text.lines().collect();
    body[1..body.len().saturating_sub(1)]
        .iter()
        .map(|l| l.strip_prefix("    ").unwrap_or(l))
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}
