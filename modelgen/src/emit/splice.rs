//! `let` statements kept out of the tokens, so that the bulk of a module is
//! never written as tokens, parsed and formatted again (that round trip was
//! most of a generation's time; see `code`):
//! - a statement that fits on one line (the indentation, `let t = …;` and
//!   prettyplease's margin of 89 columns) is written as that line of text
//!   ([`Code::render`]) and put into the formatted module ([`Lets::fill`]);
//! - a longer one, which prettyplease breaks over lines, is built as a syn
//!   statement ([`Code::let_statement`]) and put into the parsed module
//!   ([`Lets::splice`]) for prettyplease to format.
//!
//! Each run of either kind leaves a placeholder statement in the tokens,
//! `__modelgen_lets!(k);` or `__modelgen_text!(k);`, a statement-position
//! macro call syn parses as one `Stmt::Macro` and prettyplease writes on a
//! line of its own, at the block's indentation. The tokens the proc macro
//! expands to ([`Lets::Tokens`]) hold the statements themselves.

use super::code::Code;
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;
use std::cell::RefCell;

/// The placeholder of a run of syn statements (no emitted item has the name).
const STATEMENTS: &str = "__modelgen_lets";
/// The placeholder of a run of one-line statements.
const TEXT: &str = "__modelgen_text";
/// prettyplease's line width (`prettyplease::MARGIN`, not public).
const MARGIN: usize = 89;
/// The deepest indentation a matrix entry is measured at: the emitted
/// matrices sit at most 20 deep (a struct field's block in a dispatched
/// body), and [`Lets::fill`] checks that every line fits where it lands.
const ENTRY_INDENT: usize = 40;

/// Where the writer puts `let` statements.
pub(super) enum Lets {
    /// Into the tokens.
    Tokens,
    /// Aside, one run per placeholder, for [`Lets::splice`] and [`Lets::fill`].
    Aside(RefCell<Aside>),
}

/// The runs set aside.
#[derive(Default)]
pub(super) struct Aside {
    /// Runs of statements that prettyplease formats, until spliced in.
    statements: Vec<Option<Vec<syn::Stmt>>>,
    /// Runs of one-line statements: the length of their longest line and
    /// their lines (without indentation).
    texts: Vec<(usize, String)>,
}

impl Lets {
    /// Statements set aside, for a module that is parsed and formatted.
    pub(super) fn aside() -> Lets {
        Lets::Aside(RefCell::new(Aside::default()))
    }

    /// `let name = code;` for each `(name, code)`, in a block indented by
    /// `indent` spaces in the formatted module: the statements, or the
    /// placeholders of their runs.
    pub(super) fn write(&self, statements: Vec<(Ident, Code)>, indent: usize) -> TokenStream {
        let aside = match self {
            Lets::Tokens => {
                let lets = statements.iter().map(|(name, code)| quote!(let #name = #code;));
                return quote!(#(#lets)*);
            }
            Lets::Aside(aside) => aside,
        };
        let mut aside = aside.borrow_mut();
        let mut out = TokenStream::new();
        let mut text = String::new();
        let mut long: Vec<syn::Stmt> = Vec::new();
        let mut line = String::new();
        for (name, code) in statements {
            line.clear();
            line.push_str("let ");
            line.push_str(&name.to_string());
            line.push_str(" = ");
            code.render(&mut line);
            line.push(';');
            if indent + line.len() <= MARGIN {
                if !long.is_empty() {
                    out.extend(aside.push_statements(std::mem::take(&mut long)));
                }
                text.push_str(&line);
                text.push('\n');
            } else {
                if !text.is_empty() {
                    out.extend(aside.push_text(std::mem::take(&mut text)));
                }
                long.push(code.let_statement(name));
            }
        }
        if !long.is_empty() {
            out.extend(aside.push_statements(long));
        }
        if !text.is_empty() {
            out.extend(aside.push_text(text));
        }
        out
    }

    /// `m[(i, j)] = code;` for each `(i, j, code)` (a matrix's entries, in a
    /// block at most [`ENTRY_INDENT`] deep): the statements, or the
    /// placeholders of their runs. An entry too long for one line at that
    /// depth stays in the tokens.
    pub(super) fn write_entries(&self, entries: Vec<(usize, usize, Code)>) -> TokenStream {
        let tokens = |i: usize, j: usize, code: &Code| {
            let (i, j) = (Literal::usize_unsuffixed(i), Literal::usize_unsuffixed(j));
            quote!(m[(#i, #j)] = #code;)
        };
        let aside = match self {
            Lets::Tokens => return entries.iter().map(|(i, j, code)| tokens(*i, *j, code)).collect(),
            Lets::Aside(aside) => aside,
        };
        let mut aside = aside.borrow_mut();
        let mut out = TokenStream::new();
        let mut text = String::new();
        let mut line = String::new();
        for (i, j, code) in entries {
            line.clear();
            line.push_str(&format!("m[({i}, {j})] = "));
            code.render(&mut line);
            line.push(';');
            if ENTRY_INDENT + line.len() <= MARGIN {
                text.push_str(&line);
                text.push('\n');
            } else {
                if !text.is_empty() {
                    out.extend(aside.push_text(std::mem::take(&mut text)));
                }
                out.extend(tokens(i, j, &code));
            }
        }
        if !text.is_empty() {
            out.extend(aside.push_text(text));
        }
        out
    }

    /// `file` with every statement placeholder replaced by its run.
    ///
    /// # Panics
    /// When a run's placeholder is not in a function body of `file` (a bug
    /// of the writer: the placeholders are written only there).
    pub(super) fn splice(&self, file: &mut syn::File) {
        let Lets::Aside(aside) = self else { return };
        let runs = &mut aside.borrow_mut().statements;
        for item in &mut file.items {
            splice_item(item, runs);
        }
        assert!(runs.iter().all(Option::is_none), "a run of `let`s without its placeholder in a function body");
    }

    /// The formatted module `text` with every text placeholder's line
    /// replaced by its run, each line at the placeholder's indentation.
    ///
    /// # Panics
    /// When a run's line does not fit on one line at its placeholder's
    /// indentation (a bug of the writer: it measured at a smaller one), or a
    /// run's placeholder is missing.
    pub(super) fn fill(self, text: String) -> String {
        let Lets::Aside(aside) = self else { return text };
        let texts = aside.into_inner().texts;
        let extra: usize = texts.iter().map(|(_, t)| t.len() + 24 * t.lines().count()).sum();
        let mut out = String::with_capacity(text.len() + extra);
        let mut used = 0;
        let marker = format!("{TEXT}!(");
        for line in text.split_inclusive('\n') {
            let trimmed = line.trim_start_matches(' ');
            let Some(rest) = trimmed.strip_prefix(&marker) else {
                out.push_str(line);
                continue;
            };
            let k: usize = rest.split(')').next().and_then(|k| k.parse().ok()).expect("a placeholder's index");
            let indent = line.len() - trimmed.len();
            let (longest, run) = &texts[k];
            assert!(indent + longest <= MARGIN, "a run of one-line statements too deep to fit on their lines");
            let spaces = &line[..indent];
            for statement in run.lines() {
                out.push_str(spaces);
                out.push_str(statement);
                out.push('\n');
            }
            used += 1;
        }
        assert_eq!(used, texts.len(), "a run of one-line `let`s without its placeholder");
        out
    }
}

impl Aside {
    fn push_statements(&mut self, run: Vec<syn::Stmt>) -> TokenStream {
        self.statements.push(Some(run));
        placeholder(STATEMENTS, self.statements.len() - 1)
    }

    fn push_text(&mut self, run: String) -> TokenStream {
        let longest = run.lines().map(str::len).max().unwrap_or(0);
        self.texts.push((longest, run));
        placeholder(TEXT, self.texts.len() - 1)
    }
}

fn placeholder(name: &str, k: usize) -> TokenStream {
    let name = Ident::new(name, Span::call_site());
    let k = Literal::usize_unsuffixed(k);
    quote!(#name!(#k);)
}

fn splice_item(item: &mut syn::Item, runs: &mut [Option<Vec<syn::Stmt>>]) {
    match item {
        syn::Item::Fn(f) => splice_block(&mut f.block, runs),
        syn::Item::Impl(i) => {
            for item in &mut i.items {
                if let syn::ImplItem::Fn(f) = item {
                    splice_block(&mut f.block, runs);
                }
            }
        }
        _ => {}
    }
}

fn splice_block(block: &mut syn::Block, runs: &mut [Option<Vec<syn::Stmt>>]) {
    let is_placeholder = |s: &syn::Stmt| matches!(s, syn::Stmt::Macro(m) if m.mac.path.is_ident(STATEMENTS));
    if !block.stmts.iter().any(|s| is_placeholder(s) || matches!(s, syn::Stmt::Item(_))) {
        return;
    }
    let stmts = std::mem::take(&mut block.stmts);
    for mut stmt in stmts {
        match &mut stmt {
            syn::Stmt::Macro(m) if m.mac.path.is_ident(STATEMENTS) => {
                let k: syn::LitInt = m.mac.parse_body().expect("a placeholder's index");
                let k: usize = k.base10_parse().expect("a placeholder's index");
                block.stmts.extend(runs[k].take().expect("each placeholder once"));
                continue;
            }
            // A nested function: the dispatched body (see `dispatch`).
            syn::Stmt::Item(item) => splice_item(item, runs),
            _ => {}
        }
        block.stmts.push(stmt);
    }
}
