//! The expression writer's output: Rust expressions as the flat sequence of
//! operands and operators their tokens are, which becomes either those
//! tokens or the `syn` expression a parser would build from them, without
//! writing and parsing tokens.
//!
//! Why: the `let` statements are most of an emitted module, and turning
//! their tokens back into a syntax tree (`syn::parse2`) was most of a
//! generation's time. [`Code::to_syn`] builds the same tree directly, by the
//! precedence rules of Rust (and of syn's parser): `as` binds tighter than
//! `*` and `/`, which bind tighter than `+` and `-`, then `<` and `>`; every
//! binary operator associates to the left; a prefix `-` binds tighter than
//! all of them, so `-` written before `a * b` negates `a` ([`Code::neg`]).
//! The module test `parts_formatted_apart_are_the_whole_module` checks for
//! every shipped layout that the tree built here formats to the same text as
//! the parse of [`Code::to_tokens`].

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{quote, ToTokens, TokenStreamExt};
use syn::punctuated::Punctuated;

/// An operand: what binds tighter than every binary operator.
#[derive(Debug, Clone)]
pub(super) enum Atom {
    /// A literal token (a float, or an index).
    Lit(Literal),
    /// A single identifier: `t3`, `s1`.
    Name(Ident),
    /// `base.field`.
    Field(Box<Atom>, Ident),
    /// `base[index]`.
    Index(Box<Atom>, Literal),
    /// `(code)`.
    Paren(Box<Code>),
    /// `receiver.method()`.
    Method(Box<Atom>, Ident),
    /// `function(argument)`.
    Call(Ident, Box<Code>),
    /// `-operand`.
    Neg(Box<Atom>),
    /// `receiver.mul_add(factor, addend)`: `receiver · factor + addend` with
    /// one rounding (the opt-in fused mode, see `expr`).
    MulAdd(Box<Atom>, Box<Code>, Box<Code>),
}

/// A binary operator of the flat sequence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Op {
    /// `+`.
    Add,
    /// `-`.
    Sub,
    /// `*`.
    Mul,
    /// `/`.
    Div,
    /// `>`.
    Gt,
    /// `<`.
    Lt,
}

impl Op {
    /// Binding strength: higher binds tighter (`as` is 4).
    fn precedence(self) -> u8 {
        match self {
            Op::Mul | Op::Div => 3,
            Op::Add | Op::Sub => 2,
            Op::Gt | Op::Lt => 1,
        }
    }
}

/// What follows the first operand: an operator and its right operand, or a cast.
#[derive(Debug, Clone)]
enum Tail {
    Binary(Op, Atom),
    /// `as ty` (a primitive type name).
    Cast(Ident),
}

/// An expression as a flat sequence: `first (op operand | as ty)*`.
#[derive(Debug, Clone)]
pub(super) struct Code {
    first: Atom,
    rest: Vec<Tail>,
}

fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

impl Atom {
    /// The identifier `name`.
    pub(super) fn name(name: &str) -> Atom {
        Atom::Name(ident(name))
    }

    /// `base[index]`.
    pub(super) fn index(base: Atom, index: usize) -> Atom {
        Atom::Index(Box::new(base), Literal::usize_unsuffixed(index))
    }

    /// `base.field`.
    pub(super) fn field(base: Atom, field: Ident) -> Atom {
        Atom::Field(Box::new(base), field)
    }

    /// `self.method()`.
    pub(super) fn method(self, method: &str) -> Atom {
        Atom::Method(Box::new(self), ident(method))
    }

    /// `receiver.mul_add(factor, addend)`; a negated receiver is written
    /// `(-r)`, since a method call binds tighter than the prefix `-`.
    pub(super) fn mul_add(receiver: Atom, factor: Code, addend: Code) -> Atom {
        let receiver = match receiver {
            Atom::Neg(_) => Atom::Paren(Box::new(receiver.into())),
            other => other,
        };
        Atom::MulAdd(Box::new(receiver), Box::new(factor), Box::new(addend))
    }

    /// `function(argument)`.
    pub(super) fn call(function: &str, argument: Code) -> Atom {
        Atom::Call(ident(function), Box::new(argument))
    }

    fn to_syn(&self) -> syn::Expr {
        match self {
            Atom::Lit(l) => syn::Expr::Lit(syn::ExprLit { attrs: Vec::new(), lit: syn::Lit::new(l.clone()) }),
            Atom::Name(n) => path(n.clone()),
            Atom::Field(base, field) => syn::Expr::Field(syn::ExprField {
                attrs: Vec::new(),
                base: Box::new(base.to_syn()),
                dot_token: Default::default(),
                member: syn::Member::Named(field.clone()),
            }),
            Atom::Index(base, index) => syn::Expr::Index(syn::ExprIndex {
                attrs: Vec::new(),
                expr: Box::new(base.to_syn()),
                bracket_token: Default::default(),
                index: Box::new(Atom::Lit(index.clone()).to_syn()),
            }),
            Atom::Paren(code) => syn::Expr::Paren(syn::ExprParen {
                attrs: Vec::new(),
                paren_token: Default::default(),
                expr: Box::new(code.to_syn()),
            }),
            Atom::Method(receiver, method) => syn::Expr::MethodCall(syn::ExprMethodCall {
                attrs: Vec::new(),
                receiver: Box::new(receiver.to_syn()),
                dot_token: Default::default(),
                method: method.clone(),
                turbofish: None,
                paren_token: Default::default(),
                args: Punctuated::new(),
            }),
            Atom::Call(function, argument) => {
                let mut args = Punctuated::new();
                args.push(argument.to_syn());
                syn::Expr::Call(syn::ExprCall {
                    attrs: Vec::new(),
                    func: Box::new(path(function.clone())),
                    paren_token: Default::default(),
                    args,
                })
            }
            Atom::Neg(operand) => syn::Expr::Unary(syn::ExprUnary {
                attrs: Vec::new(),
                op: syn::UnOp::Neg(Default::default()),
                expr: Box::new(operand.to_syn()),
            }),
            Atom::MulAdd(receiver, factor, addend) => {
                let mut args = Punctuated::new();
                args.push(factor.to_syn());
                args.push(addend.to_syn());
                syn::Expr::MethodCall(syn::ExprMethodCall {
                    attrs: Vec::new(),
                    receiver: Box::new(receiver.to_syn()),
                    dot_token: Default::default(),
                    method: ident("mul_add"),
                    turbofish: None,
                    paren_token: Default::default(),
                    args,
                })
            }
        }
    }
}

impl Atom {
    /// Appends the one-line text prettyplease writes for this operand.
    fn render(&self, out: &mut String) {
        use std::fmt::Write;
        match self {
            Atom::Lit(l) => write!(out, "{l}").expect("a String"),
            Atom::Name(n) => write!(out, "{n}").expect("a String"),
            Atom::Field(base, field) => {
                base.render(out);
                write!(out, ".{field}").expect("a String");
            }
            Atom::Index(base, index) => {
                base.render(out);
                write!(out, "[{index}]").expect("a String");
            }
            Atom::Paren(code) => {
                out.push('(');
                code.render(out);
                out.push(')');
            }
            Atom::Method(receiver, method) => {
                receiver.render(out);
                write!(out, ".{method}()").expect("a String");
            }
            Atom::Call(function, argument) => {
                write!(out, "{function}(").expect("a String");
                argument.render(out);
                out.push(')');
            }
            Atom::Neg(operand) => {
                out.push('-');
                operand.render(out);
            }
            Atom::MulAdd(receiver, factor, addend) => {
                receiver.render(out);
                out.push_str(".mul_add(");
                factor.render(out);
                out.push_str(", ");
                addend.render(out);
                out.push(')');
            }
        }
    }
}

/// The one-segment path expression `name`.
fn path(name: Ident) -> syn::Expr {
    syn::Expr::Path(syn::ExprPath { attrs: Vec::new(), qself: None, path: syn::Path::from(name) })
}

impl ToTokens for Atom {
    fn to_tokens(&self, tokens: &mut TokenStream) {
        match self {
            Atom::Lit(l) => tokens.append(l.clone()),
            Atom::Name(n) => tokens.append(n.clone()),
            Atom::Field(base, field) => tokens.extend(quote!(#base.#field)),
            Atom::Index(base, index) => tokens.extend(quote!(#base[#index])),
            Atom::Paren(code) => tokens.extend(quote!((#code))),
            Atom::Method(receiver, method) => tokens.extend(quote!(#receiver.#method())),
            Atom::Call(function, argument) => tokens.extend(quote!(#function(#argument))),
            Atom::Neg(operand) => tokens.extend(quote!(-#operand)),
            Atom::MulAdd(receiver, factor, addend) => tokens.extend(quote!(#receiver.mul_add(#factor, #addend))),
        }
    }
}

impl From<Atom> for Code {
    fn from(first: Atom) -> Code {
        Code { first, rest: Vec::new() }
    }
}

impl Code {
    /// `self op right`, the sequences joined.
    pub(super) fn then(mut self, op: Op, right: Code) -> Code {
        self.rest.push(Tail::Binary(op, right.first));
        self.rest.extend(right.rest);
        self
    }

    /// `self as ty`.
    pub(super) fn cast(mut self, ty: &str) -> Code {
        self.rest.push(Tail::Cast(ident(ty)));
        self
    }

    /// `-` written before the sequence: it negates the first operand only.
    pub(super) fn neg(mut self) -> Code {
        let first = std::mem::replace(&mut self.first, Atom::Name(ident("_")));
        self.first = Atom::Neg(Box::new(first));
        self
    }

    /// The sequence as an operand: itself when it is one, else `(self)`.
    pub(super) fn into_operand(self) -> Atom {
        if self.rest.is_empty() {
            self.first
        } else {
            Atom::Paren(Box::new(self))
        }
    }

    /// The tree syn's parser builds from [`Code::to_tokens`] (see the module
    /// documentation): operator precedence, left to right.
    pub(super) fn to_syn(&self) -> syn::Expr {
        // Operator precedence parsing: operands wait on a stack while the
        // operators after them bind tighter.
        let mut operands = vec![self.first.to_syn()];
        let mut ops: Vec<Op> = Vec::new();
        fn reduce(operands: &mut Vec<syn::Expr>, op: Op) {
            let right = operands.pop().expect("a right operand");
            let left = operands.pop().expect("a left operand");
            operands.push(syn::Expr::Binary(syn::ExprBinary {
                attrs: Vec::new(),
                left: Box::new(left),
                op: match op {
                    Op::Add => syn::BinOp::Add(Default::default()),
                    Op::Sub => syn::BinOp::Sub(Default::default()),
                    Op::Mul => syn::BinOp::Mul(Default::default()),
                    Op::Div => syn::BinOp::Div(Default::default()),
                    Op::Gt => syn::BinOp::Gt(Default::default()),
                    Op::Lt => syn::BinOp::Lt(Default::default()),
                },
                right: Box::new(right),
            }));
        }
        for tail in &self.rest {
            match tail {
                Tail::Binary(op, operand) => {
                    while ops.last().is_some_and(|top| top.precedence() >= op.precedence()) {
                        let top = ops.pop().expect("checked");
                        reduce(&mut operands, top);
                    }
                    ops.push(*op);
                    operands.push(operand.to_syn());
                }
                // `as` binds tighter than every binary operator: it takes
                // the last operand alone.
                Tail::Cast(ty) => {
                    let expr = operands.pop().expect("an operand");
                    operands.push(syn::Expr::Cast(syn::ExprCast {
                        attrs: Vec::new(),
                        expr: Box::new(expr),
                        as_token: Default::default(),
                        ty: Box::new(syn::Type::Path(syn::TypePath { qself: None, path: syn::Path::from(ty.clone()) })),
                    }));
                }
            }
        }
        while let Some(op) = ops.pop() {
            reduce(&mut operands, op);
        }
        operands.pop().expect("one expression")
    }

    /// Appends the text prettyplease writes for this expression when it fits
    /// on one line: every binary operator and `as` between single spaces,
    /// nothing around unary minus, postfix operators and parentheses (the
    /// tree is the parser's, so prettyplease adds no parentheses of its own).
    pub(super) fn render(&self, out: &mut String) {
        self.first.render(out);
        for tail in &self.rest {
            match tail {
                Tail::Binary(op, operand) => {
                    out.push_str(match op {
                        Op::Add => " + ",
                        Op::Sub => " - ",
                        Op::Mul => " * ",
                        Op::Div => " / ",
                        Op::Gt => " > ",
                        Op::Lt => " < ",
                    });
                    operand.render(out);
                }
                Tail::Cast(ty) => {
                    out.push_str(" as ");
                    out.push_str(&ty.to_string());
                }
            }
        }
    }

    /// `let name = self;`, as syn's parser builds it.
    pub(super) fn let_statement(&self, name: Ident) -> syn::Stmt {
        syn::Stmt::Local(syn::Local {
            attrs: Vec::new(),
            let_token: Default::default(),
            pat: syn::Pat::Ident(syn::PatIdent {
                attrs: Vec::new(),
                by_ref: None,
                mutability: None,
                ident: name,
                subpat: None,
            }),
            init: Some(syn::LocalInit { eq_token: Default::default(), expr: Box::new(self.to_syn()), diverge: None }),
            semi_token: Default::default(),
        })
    }
}

impl ToTokens for Code {
    fn to_tokens(&self, tokens: &mut TokenStream) {
        self.first.to_tokens(tokens);
        for tail in &self.rest {
            match tail {
                Tail::Binary(op, operand) => {
                    tokens.extend(match op {
                        Op::Add => quote!(+),
                        Op::Sub => quote!(-),
                        Op::Mul => quote!(*),
                        Op::Div => quote!(/),
                        Op::Gt => quote!(>),
                        Op::Lt => quote!(<),
                    });
                    operand.to_tokens(tokens);
                }
                Tail::Cast(ty) => tokens.extend(quote!(as #ty)),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lit(v: f64) -> Code {
        Atom::Lit(Literal::f64_unsuffixed(v)).into()
    }

    fn name(n: &str) -> Code {
        Atom::name(n).into()
    }

    /// The tree built directly is the tree syn parses from the tokens, for
    /// sequences that mix every operator, a leading minus and casts.
    #[test]
    fn the_direct_tree_is_the_parsed_tree() {
        let product = lit(2.0).then(Op::Mul, name("a")).then(Op::Mul, Atom::name("b").method("sqrt").into());
        let sum = name("x").then(Op::Add, product.clone().neg()).then(Op::Sub, name("y").then(Op::Div, name("z")));
        let sign = Atom::Paren(Box::new(name("x").then(Op::Gt, lit(0.0))))
            .into_code()
            .cast("i8")
            .then(Op::Sub, Atom::Paren(Box::new(name("x").then(Op::Lt, lit(0.0)))).into_code().cast("i8"));
        let sign = sign.into_operand().into_code().cast("f64");
        let call = Atom::call("tanh_fast", sum.clone()).into_code().then(Op::Mul, sum.clone().into_operand().into());
        let field = Atom::index(Atom::field(Atom::name("p"), ident("m1")), 3).into_code();
        let fused = Atom::mul_add(name("a").neg().into_operand(), product.clone(), sum.clone()).into_code();
        let fused = fused.then(Op::Add, Atom::mul_add(Atom::name("b"), lit(2.0), name("c")).into());
        for code in
            [product.clone(), product.neg(), sum.clone(), sum.neg(), sign.clone(), sign.neg(), call, field, fused]
        {
            let tokens = code.to_token_stream();
            let parsed: syn::Stmt = syn::parse2(quote!(let t0 = #tokens;)).expect("valid Rust");
            // prettyplease writes the parentheses a tree needs, so equal
            // text is an equal tree (syn's trees compare only with its
            // `extra-traits` feature).
            let text = formatted(parsed);
            assert_eq!(formatted(code.let_statement(ident("t0"))), text, "{tokens}");
            let mut line = String::from("    let t0 = ");
            code.render(&mut line);
            line.push(';');
            // One line exactly when it fits in prettyplease's margin of 89.
            let one_line = format!("fn f() {{\n{line}\n}}\n");
            assert_eq!(text == one_line, line.len() <= 89, "{tokens}\n{text}");
        }
        // At the margin: 89 columns stay on one line, 90 are broken.
        for (width, one_line) in [(89, true), (90, false)] {
            // `    let t0 = a + xx…x;`: 18 columns and the long name.
            let code = name("a").then(Op::Add, name(&"x".repeat(width - 18)));
            let mut line = String::from("    let t0 = ");
            code.render(&mut line);
            line.push(';');
            assert_eq!(line.len(), width, "{line}");
            let text = formatted(code.let_statement(ident("t0")));
            assert_eq!(text == format!("fn f() {{\n{line}\n}}\n"), one_line, "{text}");
        }
    }

    fn formatted(statement: syn::Stmt) -> String {
        let mut file: syn::File = syn::parse2(quote!(
            fn f() {}
        ))
        .expect("valid Rust");
        match &mut file.items[0] {
            syn::Item::Fn(f) => f.block.stmts.push(statement),
            _ => unreachable!("a function"),
        }
        prettyplease::unparse(&file)
    }

    impl Atom {
        fn into_code(self) -> Code {
            self.into()
        }
    }
}
