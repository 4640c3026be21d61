//! `model!("layouts/x.yaml")`: expands to the items modelgen emits for a
//! layout (its kinematics and, with mass data, its dynamics).
//!
//! ```ignore
//! pub mod upper_limb {
//!     modelgen_macros::model!("layouts/upper_limb.yaml");
//! }
//! ```
//!
//! The path is relative to `CARGO_MANIFEST_DIR`. Optional arguments after the
//! path: `side = "left"` (build the mirror image), `fold = "large"` (fold that
//! size preset's values into constants), `identified = "path"` (the
//! inertial and friction parameters of a `modelgen identify` file in place of
//! the layout's own; resolved and checked like the layout path, tracked too,
//! its errors at this literal), `nalgebra = "path"` (where
//! nalgebra is, default `::nalgebra`) and `cpu_dispatch = "off"` (no
//! run-time choice of AVX2 code for the functions and the sines and cosines,
//! hence no `unsafe` in the expansion, for crates that `forbid(unsafe_code)`);
//! for embedded targets `no_std = true` (only `core` and nalgebra with its
//! `libm` feature), `scalar = "f32"` (every value in single precision) and
//! `functions = ["inverse_dynamics", …]` (only those functions and what they
//! call); `fma = true` opts in to fused multiply–adds (`EmitOptions::fma`:
//! `mul_add` chains, the run-time copy for AVX2 + FMA). The layout file becomes a tracked
//! input, so editing it recompiles; every layout error becomes a
//! `compile_error!` at the path literal, with the file (as written in the
//! call), line and column. The layout is read within the default
//! `modelgen::Limits` (a build script's `Builder::limits` can raise them).
//! The path may not be absolute nor leave the crate's workspace. The macro
//! runs the library's one pipeline (`modelgen::Request`), as the build.rs
//! `Builder` and the CLI do.

use proc_macro::TokenStream;
use quote::quote;
use syn::parse::{Parse, ParseStream};
use syn::{LitStr, Token};

struct Args {
    path: LitStr,
    side: Option<LitStr>,
    nalgebra: Option<LitStr>,
    fold: Option<LitStr>,
    identified: Option<LitStr>,
    cpu_dispatch: Option<LitStr>,
    scalar: Option<LitStr>,
    no_std: Option<syn::LitBool>,
    fma: Option<syn::LitBool>,
    /// The `functions` key (for error spans) and its names.
    functions: Option<(syn::Ident, Vec<LitStr>)>,
}

impl Parse for Args {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let path: LitStr = input.parse().map_err(|e| {
            syn::Error::new(
                e.span(),
                "expected the layout path as a string literal, e.g. `model!(\"layouts/arm.yaml\")`\n  hint: the path is relative to CARGO_MANIFEST_DIR",
            )
        })?;
        let mut args = Args {
            path,
            side: None,
            nalgebra: None,
            fold: None,
            identified: None,
            cpu_dispatch: None,
            scalar: None,
            no_std: None,
            fma: None,
            functions: None,
        };
        while !input.is_empty() {
            input.parse::<Token![,]>()?;
            if input.is_empty() {
                break;
            }
            let key: syn::Ident = input.parse()?;
            input.parse::<Token![=]>()?;
            let twice = || syn::Error::new(key.span(), format!("`{key}` is given twice\n  hint: remove one"));
            match key.to_string().as_str() {
                "no_std" => {
                    let value: syn::LitBool = input.parse().map_err(|e| {
                        syn::Error::new(e.span(), "expected `true` or `false`\n  hint: write `no_std = true`")
                    })?;
                    if args.no_std.replace(value).is_some() {
                        return Err(twice());
                    }
                    continue;
                }
                "fma" => {
                    let value: syn::LitBool = input.parse().map_err(|e| {
                        syn::Error::new(e.span(), "expected `true` or `false`\n  hint: write `fma = true`")
                    })?;
                    if args.fma.replace(value).is_some() {
                        return Err(twice());
                    }
                    continue;
                }
                "functions" => {
                    let list;
                    syn::bracketed!(list in input);
                    let names = list.parse_terminated(<LitStr as Parse>::parse, Token![,]).map_err(|e| {
                        syn::Error::new(
                            e.span(),
                            "expected a list of function names\n  hint: write e.g. `functions = [\"inverse_dynamics\", \"forward_dynamics\"]`",
                        )
                    })?;
                    if args.functions.replace((key.clone(), names.into_iter().collect())).is_some() {
                        return Err(twice());
                    }
                    continue;
                }
                _ => {}
            }
            let value: LitStr = input.parse()?;
            let slot = match key.to_string().as_str() {
                "side" => &mut args.side,
                "nalgebra" => &mut args.nalgebra,
                "fold" => &mut args.fold,
                "identified" => &mut args.identified,
                "cpu_dispatch" => &mut args.cpu_dispatch,
                "scalar" => &mut args.scalar,
                other => return Err(unknown_argument(&key, other)),
            };
            if slot.is_some() {
                return Err(twice());
            }
            *slot = Some(value);
        }
        Ok(args)
    }
}

/// The error for an argument `model!` does not take, with a guess at the meant one.
fn unknown_argument(key: &syn::Ident, other: &str) -> syn::Error {
    let hint = match other {
        "size" | "preset" | "folded" => "did you mean `fold`?",
        "arm" | "sides" => "did you mean `side`?",
        "dispatch" | "simd" | "portable" => "did you mean `cpu_dispatch`?",
        "identify" | "identification" | "parameters" => "did you mean `identified`?",
        "nostd" | "std" | "embedded" => "did you mean `no_std`?",
        "float" | "precision" | "real" | "f32" => "did you mean `scalar`?",
        "function" | "only" | "select" => "did you mean `functions`?",
        "fused" | "mul_add" | "fused_multiply_add" => "did you mean `fma`?",
        _ => "write e.g. `model!(\"layouts/arm.yaml\", side = \"left\", fold = \"large\")`",
    };
    let expected = "`side`, `fold`, `identified`, `nalgebra`, `cpu_dispatch`, `no_std`, `scalar`, `functions` or `fma`";
    syn::Error::new(key.span(), format!("unknown argument `{other}`; expected {expected}\n  hint: {hint}"))
}

/// Emits a layout's kinematics and dynamics module items at the call site.
#[proc_macro]
pub fn model(input: TokenStream) -> TokenStream {
    let args = syn::parse_macro_input!(input as Args);
    expand(&args).unwrap_or_else(|e| e.to_compile_error()).into()
}

fn expand(args: &Args) -> syn::Result<proc_macro2::TokenStream> {
    let relative = args.path.value();
    let root = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into());
    let full = contained_path(std::path::Path::new(&root), &relative, "layout")
        .map_err(|message| syn::Error::new(args.path.span(), message))?;
    // Messages name the file as written in the macro call, never the
    // machine-specific absolute path.
    let error = |e: modelgen::Error| syn::Error::new(args.path.span(), e.to_string());
    let side = match &args.side {
        Some(side) => {
            Some(side.value().parse().map_err(|e: modelgen::Error| syn::Error::new(side.span(), e.to_string()))?)
        }
        None => None,
    };
    let mut options = modelgen::emit::EmitOptions::default();
    if let Some(path) = &args.nalgebra {
        syn::parse_str::<syn::Path>(&path.value()).map_err(|_| {
            syn::Error::new(path.span(), "not a Rust path\n  hint: write e.g. `nalgebra = \"::my_crate::nalgebra\"`")
        })?;
        options.nalgebra = path.value();
    }
    if let Some(on) = &args.cpu_dispatch {
        options.cpu_dispatch = match on.value().as_str() {
            "on" => true,
            "off" => false,
            other => {
                return Err(syn::Error::new(
                    on.span(),
                    format!("cpu_dispatch must be \"on\" or \"off\", found \"{other}\"\n  hint: write `cpu_dispatch = \"off\"` to emit no `unsafe`"),
                ))
            }
        };
    }
    if let Some(value) = &args.no_std {
        options.no_std = value.value;
    }
    if let Some(value) = &args.fma {
        options.fma = value.value;
    }
    if let Some(lit) = &args.scalar {
        options.scalar =
            lit.value().parse().map_err(|e: modelgen::Error| syn::Error::new(lit.span(), e.to_string()))?;
    }
    if let Some((_, names)) = &args.functions {
        options.functions = Some(names.iter().map(LitStr::value).collect());
    }
    let identified = match &args.identified {
        Some(lit) => {
            let full = contained_path(std::path::Path::new(&root), &lit.value(), "identified")
                .map_err(|message| syn::Error::new(lit.span(), message))?;
            Some((full, lit.value()))
        }
        None => None,
    };
    let request = modelgen::Request::file(&full, relative.as_str())
        .side(side)
        .identified_named(identified.clone())
        .fold(args.fold.as_ref().map(LitStr::value));
    // An error of the identified file points at its literal, a fold error at
    // the `fold` argument, every other at the layout path.
    let layout = request.layout().map_err(|e| {
        let span = match (&e, &args.fold, &args.identified) {
            (modelgen::Error::UnknownFold { .. }, Some(fold), _) => fold.span(),
            (e, _, Some(lit)) if is_identified_error(e, &lit.value()) => lit.span(),
            _ => args.path.span(),
        };
        syn::Error::new(span, e.to_string())
    })?;
    let model = modelgen::Model::try_new(&layout, &modelgen::Limits::default()).map_err(error)?;
    // An unknown function is an error at the `functions` key.
    let items = modelgen::emit::try_emit_tokens(&model, &options).map_err(|e| {
        let span = match (&e, &args.functions) {
            (modelgen::Error::UnknownFunction { name, .. }, Some((key, names))) => {
                names.iter().find(|n| n.value() == *name).map_or(key.span(), LitStr::span)
            }
            _ => args.path.span(),
        };
        syn::Error::new(span, e.to_string())
    })?;
    let tracked = std::iter::once(full.display().to_string()).chain(identified.map(|(p, _)| p.display().to_string()));
    Ok(quote! {
        #(const _: &str = include_str!(#tracked);)*
        #items
    })
}

/// Whether `e` is about the identified file (named `shown` in messages)
/// rather than the layout.
fn is_identified_error(e: &modelgen::Error, shown: &str) -> bool {
    use modelgen::Error as E;
    match e {
        E::IdentifiedRead { .. }
        | E::IdentifiedTooLarge { .. }
        | E::IdentifiedLayout { .. }
        | E::IdentifiedSide { .. }
        | E::IdentifiedFoldSize { .. }
        | E::IdentifiedFixedJoint { .. }
        | E::IdentifiedNoFriction { .. }
        | E::IdentifiedNoContact { .. }
        | E::IdentifiedMissing { .. }
        | E::IdentifiedFrictionForPatient { .. } => true,
        // Reader and lookup errors carry the file they are in.
        _ => e.site().is_some_and(|site| site.file == shown),
    }
}

/// `relative` resolved against the crate root `root`, refused when it is
/// absolute or leaves the enclosing workspace (the topmost directory above
/// `root` whose `Cargo.toml` has a `[workspace]` table, else the crate): a
/// build must not depend on files outside the sources cargo knows about.
/// Paths to a sibling crate of the same workspace (`../layouts/arm.yaml`)
/// stay allowed.
fn contained_path(root: &std::path::Path, relative: &str, what: &str) -> Result<std::path::PathBuf, String> {
    use std::path::{Component, Path};
    let path = Path::new(relative);
    if path.has_root() || path.components().any(|c| matches!(c, Component::Prefix(_))) {
        return Err(format!(
            "the {what} path `{relative}` is absolute\n  hint: write it relative to the crate root (CARGO_MANIFEST_DIR), e.g. `layouts/arm.yaml`"
        ));
    }
    let boundary = root
        .ancestors()
        .filter(|dir| {
            std::fs::read_to_string(dir.join("Cargo.toml")).is_ok_and(|t| t.lines().any(|l| l.trim() == "[workspace]"))
        })
        .last()
        .unwrap_or(root);
    let depth_of_root = root.strip_prefix(boundary).map_or(0, |p| p.components().count());
    let mut depth = depth_of_root as isize;
    for c in path.components() {
        match c {
            Component::ParentDir => depth -= 1,
            Component::Normal(_) => depth += 1,
            _ => {}
        }
        if depth < 0 {
            return Err(format!(
                "the {what} path `{relative}` leaves the crate's workspace\n  hint: keep the layout inside the crate (or its workspace), e.g. `layouts/arm.yaml`"
            ));
        }
    }
    Ok(root.join(path))
}
