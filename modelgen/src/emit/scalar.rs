//! The floating-point type of an emitted module: `f64` (the default) or
//! `f32`, for the single-precision FPUs of microcontrollers (Cortex-M4F/M7).
//!
//! The emitter writes every item in `f64`; an `f32` module is that token
//! stream retyped in one pass here: each `f64` identifier (types, `f64::INFINITY`,
//! `::core::f64::consts`, `as f64`) becomes `f32`, each floating-point literal
//! is parsed back to the `f64` it was written from and rounded once to the
//! nearest `f32`, and `f64` in doc strings reads `f32`. Doing it in one place
//! means no `f64` can leak into an `f32` module (a test checks that the
//! retyped module names no `f64`). The elementary functions are not retyped
//! but replaced by an `f32` source of their own (`verbatim/elementary_f32.rs`:
//! the reduction constants, polynomial degrees and bit tricks differ).

use proc_macro2::{Group, Literal, TokenStream, TokenTree};

/// The floating-point type of every value of an emitted module.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Scalar {
    /// `f64` (the default): the symbolic results to about 1e-15 relative.
    #[default]
    F64,
    /// `f32`: single precision, for microcontrollers with a single-precision
    /// FPU; constants rounded once from their `f64` values, `sin`/`cos` and
    /// `tanh` in `f32` (see `verbatim/elementary_f32.rs` for their bounds).
    F32,
}

impl Scalar {
    /// The Rust type's name, `"f64"` or `"f32"`.
    pub fn name(self) -> &'static str {
        match self {
            Scalar::F64 => "f64",
            Scalar::F32 => "f32",
        }
    }
}

impl std::str::FromStr for Scalar {
    type Err = crate::Error;

    /// `"f64"` or `"f32"`; anything else is [`Error::UnknownScalar`](crate::Error::UnknownScalar).
    fn from_str(s: &str) -> Result<Scalar, crate::Error> {
        match s {
            "f64" => Ok(Scalar::F64),
            "f32" => Ok(Scalar::F32),
            other => Err(crate::Error::UnknownScalar { found: other.to_string() }),
        }
    }
}

impl std::fmt::Display for Scalar {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// `tokens` written for `scalar`: unchanged for `f64`, retyped for `f32`.
pub(super) fn retype(tokens: TokenStream, scalar: Scalar) -> TokenStream {
    match scalar {
        Scalar::F64 => tokens,
        Scalar::F32 => to_f32(tokens),
    }
}

fn to_f32(tokens: TokenStream) -> TokenStream {
    tokens
        .into_iter()
        .map(|tree| match tree {
            TokenTree::Ident(i) if i == "f64" => TokenTree::Ident(proc_macro2::Ident::new("f32", i.span())),
            TokenTree::Literal(l) => TokenTree::Literal(literal_f32(l)),
            TokenTree::Group(g) => {
                let mut out = Group::new(g.delimiter(), to_f32(g.stream()));
                out.set_span(g.span());
                TokenTree::Group(out)
            }
            other => other,
        })
        .collect()
}

/// A float literal rounded once to `f32` (unsuffixed stays unsuffixed,
/// `f64`-suffixed becomes `f32`-suffixed); a string has `f64` read `f32`;
/// every other literal unchanged.
fn literal_f32(l: Literal) -> Literal {
    let text = l.to_string();
    if text.starts_with('"') || text.starts_with("r\"") || text.starts_with("r#") {
        return if text.contains("f64") { Literal::string(&unquote(&text).replace("f64", "f32")) } else { l };
    }
    let (digits, suffixed) = match text.strip_suffix("f64") {
        Some(d) => (d.trim_end_matches('_'), true),
        None => (text.as_str(), false),
    };
    let is_float = digits.starts_with(|c: char| c.is_ascii_digit())
        && !digits.starts_with("0x")
        && !digits.starts_with("0b")
        && !digits.starts_with("0o")
        && digits.chars().all(|c| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '-' | '+' | '_'))
        && (suffixed || digits.contains(['.', 'e', 'E']));
    if !is_float {
        return l;
    }
    let value: f64 = digits.replace('_', "").parse().expect("a float literal the emitter wrote");
    // `as` rounds to nearest, ties to even: the one rounding of the constant.
    let single = value as f32;
    if !single.is_finite() {
        // Beyond f32's range: left as written, rustc's `overflowing_literals` names it.
        return l;
    }
    let mut out = if suffixed { Literal::f32_suffixed(single) } else { Literal::f32_unsuffixed(single) };
    out.set_span(l.span());
    out
}

/// The text of a string literal the emitter wrote (`"…"` or raw, as doc comments are).
fn unquote(text: &str) -> String {
    let lit: syn::LitStr = syn::parse_str(text).expect("a string literal");
    lit.value()
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn f64_is_unchanged_and_f32_retypes_types_literals_and_docs() {
        let tokens = quote! {
            /// `f64` locals.
            pub fn f(x: f64, m: [f64; 3]) -> f64 {
                let z = [0.0f64; 3];
                x * 0.1 + 6755399441055744.0 + (m[0] < f64::INFINITY) as i8 as f64 + ::core::f64::consts::PI + 3
            }
        };
        assert_eq!(retype(tokens.clone(), Scalar::F64).to_string(), tokens.to_string());
        let single = retype(tokens, Scalar::F32).to_string();
        assert!(!single.contains("f64"), "{single}");
        for needle in
            ["x : f32", "[f32 ; 3]", "0.1 ", "0f32", "f32 :: INFINITY", "as f32", ":: core :: f32 :: consts", "+ 3"]
        {
            assert!(single.contains(needle), "{needle}: {single}");
        }
        assert!(single.contains("`f32` locals."), "{single}");
        // 1.5·2⁵² is exact in f32 too: written as f32's shortest repr, read back exactly.
        let big = single.split_whitespace().find(|t| t.starts_with("67553994")).expect("the constant");
        assert_eq!(big.parse::<f32>().unwrap(), 6755399441055744.0f32);
    }

    #[test]
    fn constants_are_rounded_once_from_their_f64_value() {
        // 0.1 in f64 rounds to the f32 nearest 0.1, not via any other path.
        let l = literal_f32(Literal::f64_unsuffixed(0.1));
        assert_eq!(l.to_string().parse::<f32>().unwrap(), 0.1f32);
        let v = 1.0 / 3.0;
        let l = literal_f32(Literal::f64_unsuffixed(v));
        assert_eq!(l.to_string().parse::<f32>().unwrap().to_bits(), (v as f32).to_bits());
        assert_eq!(literal_f32(Literal::usize_unsuffixed(7)).to_string(), "7");
        assert_eq!(literal_f32(Literal::string("l1")).to_string(), "\"l1\"");
    }

    #[test]
    fn scalar_names_parse() {
        assert_eq!("f32".parse::<Scalar>().unwrap(), Scalar::F32);
        assert_eq!("f64".parse::<Scalar>().unwrap(), Scalar::F64);
        let e = "double".parse::<Scalar>().unwrap_err().to_string();
        assert!(e.contains("`double`") && e.contains("f32"), "{e}");
    }
}
