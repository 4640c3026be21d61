//! Doc links to functions a selection left out (`EmitOptions::functions`):
//! the emitted docs cross-link functions (`[`regressor`]`, `[`solve_mass_matrix`]`),
//! and in a module with only some of them, rustdoc would warn on every link
//! to one that is not there. Such a link is written as plain code instead:
//! `` `name` ``.

use super::select::{available, Selection};
use crate::model::Model;
use crate::program::WITH_TRIG_SUFFIX;
use proc_macro2::{Delimiter, Group, Literal, TokenStream, TokenTree};

/// The names of `model`'s functions `selection` leaves out, twins included
/// (none for the full module).
pub(super) fn absent(model: &Model, selection: &Selection) -> Vec<String> {
    available(model)
        .into_iter()
        .filter(|name| !selection.has(name))
        .flat_map(|name| [name.to_string(), format!("{name}{WITH_TRIG_SUFFIX}")])
        .collect()
}

/// `tokens` with every doc-attribute link `[`name`]` to one of `absent`
/// written as `` `name` ``; unchanged when `absent` is empty.
pub(super) fn unlink(tokens: TokenStream, absent: &[String]) -> TokenStream {
    if absent.is_empty() {
        return tokens;
    }
    walk(tokens, absent)
}

fn walk(tokens: TokenStream, absent: &[String]) -> TokenStream {
    tokens
        .into_iter()
        .map(|tree| match tree {
            TokenTree::Group(g) => {
                let stream = if g.delimiter() == Delimiter::Bracket && is_doc(&g) {
                    doc_attribute(g.stream(), absent)
                } else {
                    walk(g.stream(), absent)
                };
                let mut out = Group::new(g.delimiter(), stream);
                out.set_span(g.span());
                TokenTree::Group(out)
            }
            other => other,
        })
        .collect()
}

/// Whether the bracket group is the inside of `#[doc = "…"]`.
fn is_doc(group: &Group) -> bool {
    let mut it = group.stream().into_iter();
    matches!((it.next(), it.next()), (Some(TokenTree::Ident(i)), Some(TokenTree::Punct(p))) if i == "doc" && p.as_char() == '=')
}

fn doc_attribute(stream: TokenStream, absent: &[String]) -> TokenStream {
    stream
        .into_iter()
        .map(|tree| match tree {
            TokenTree::Literal(l) => match syn::parse2::<syn::LitStr>(TokenTree::Literal(l.clone()).into()) {
                Ok(text) => {
                    let value = text.value();
                    let fixed = unlinked(&value, absent);
                    if fixed == value {
                        TokenTree::Literal(l)
                    } else {
                        let mut out = Literal::string(&fixed);
                        out.set_span(l.span());
                        TokenTree::Literal(out)
                    }
                }
                Err(_) => TokenTree::Literal(l),
            },
            other => other,
        })
        .collect()
}

fn unlinked(text: &str, absent: &[String]) -> String {
    let mut out = text.to_string();
    for name in absent {
        out = out.replace(&format!("[`{name}`]"), &format!("`{name}`"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn links_to_absent_functions_become_code() {
        let tokens = quote! {
            /// See [`regressor`] and [`mass_matrix`], and [`regressor_with_trig`].
            pub fn f() { let s = "[`regressor`]"; }
        };
        let out = unlink(tokens, &["regressor".into(), "regressor_with_trig".into()]).to_string();
        assert!(out.contains("See `regressor` and [`mass_matrix`], and `regressor_with_trig`."), "{out}");
        assert!(out.contains(r#""[`regressor`]""#), "code strings are left alone: {out}");
    }
}
