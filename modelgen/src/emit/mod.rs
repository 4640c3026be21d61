//! Emission: the writer of a [`Plan`] — a [`Model`]'s
//! planned functions → one Rust module's items, as tokens or as a formatted
//! file with a `// @generated` header.
//!
//! Every decision about what is computed and in which order (programs,
//! `Prepared` slots, `tanh` batches, latency order) is made by
//! [`program::plan`](crate::program::plan); this folder only writes it.
//! Output paths are fully qualified through the configurable nalgebra path
//! (default `::nalgebra`). Twinned functions are written twice, over `q` and
//! over a precomputed `JointTrig` (`trig`); forward dynamics solves with an
//! LDLᵀ factorization unrolled for the layout's mass matrix (`solve`).
//!
//! For embedded targets ([`EmitOptions::no_std`], [`EmitOptions::scalar`],
//! [`EmitOptions::functions`]): a module that needs only `core` and nalgebra
//! without default features (its `libm` feature for `sqrt`), in `f32`
//! (`scalar`), with only the functions a controller calls (`select`).

mod code;
mod derivatives;
mod dispatch;
mod elementary;
mod expr;
mod grasp;
mod hand_written;
mod hybrid;
mod inverse;
mod module;
mod regressor_items;
mod scalar;
mod select;
mod snippet;
mod solve;
mod splice;
mod tanh_batch;
mod trig;
mod unlink;
mod write;

pub use inverse::inverse_cost;
pub use scalar::Scalar;
pub use select::{available, HAND_WRITTEN};
pub use snippet::rust_snippet;
pub use solve::solve_cost;
pub use write::write_if_changed;

use crate::error::Result;
use crate::model::Model;
use crate::program::{plan_only, Plan};
use crate::timings::Timings;
use proc_macro2::TokenStream;
use select::Selection;
use splice::Lets;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Options of the emitter. The default emits every function in `f64` for a
/// `std` crate, with run-time CPU dispatch.
#[derive(Debug, Clone)]
pub struct EmitOptions {
    /// Path of the nalgebra crate in the emitted code (default `::nalgebra`).
    pub nalgebra: String,
    /// Whether every emitted function and `sin_cos_all` is also compiled for
    /// AVX2 and picks that copy at run time on x86-64 built for the baseline
    /// ISA (default `true`; same bits either way; see `dispatch`). It needs
    /// `unsafe` blocks; `false` emits a module without `unsafe`, for crates
    /// that `forbid(unsafe_code)`. Ignored (off) with [`EmitOptions::no_std`].
    pub cpu_dispatch: bool,
    /// Whether the module may use only `core` and nalgebra (default `false`):
    /// `core::error::Error` (Rust 1.81), no run-time CPU detection, and the
    /// square roots and the `sin_cos` fallback (`|q| ≥ 1e5` or non-finite)
    /// through nalgebra's `ComplexField`, so the crate depends on nalgebra
    /// with `default-features = false, features = ["libm"]`. In `f64`, the
    /// same bits as the `std` module for finite `|q| < 1e5` (`sqrt` is
    /// correctly rounded in both).
    pub no_std: bool,
    /// The floating-point type of every value (default [`Scalar::F64`]).
    pub scalar: Scalar,
    /// Emit only these functions and what they call (default `None`: all);
    /// see [`available`] for the names. An unknown name is
    /// [`Error::UnknownFunction`](crate::Error::UnknownFunction).
    pub functions: Option<Vec<String>>,
    /// Opt-in fused multiply–adds (default `false`): every sum of products
    /// is written as a chain of `mul_add`, one rounding per product–sum
    /// instead of two (see `expr`). `mul_add` is correctly rounded on every
    /// CPU, so the module still gives the same bits everywhere — but not the
    /// same bits as the default module (differences of a few ulp), and
    /// without a hardware FMA each `mul_add` is a slow libm call: with
    /// [`EmitOptions::cpu_dispatch`] each function is also compiled for
    /// AVX2 + FMA and that copy is taken at run time when the CPU has both.
    /// Needs `std` (`f64::mul_add`): with [`EmitOptions::no_std`] it is
    /// [`Error::FmaNeedsStd`](crate::Error::FmaNeedsStd).
    pub fma: bool,
}

impl Default for EmitOptions {
    fn default() -> Self {
        EmitOptions {
            nalgebra: "::nalgebra".into(),
            cpu_dispatch: true,
            no_std: false,
            scalar: Scalar::F64,
            functions: None,
            fma: false,
        }
    }
}

impl EmitOptions {
    /// Whether functions are compiled twice and chosen at run time.
    fn dispatch(&self) -> bool {
        self.cpu_dispatch && !self.no_std
    }
}

/// The module items for `model`, as tokens (what the proc macro expands to).
///
/// # Panics
/// When `options.functions` names a function the module does not have:
/// [`try_emit_tokens`] returns that error.
pub fn emit_tokens(model: &Model, options: &EmitOptions) -> TokenStream {
    try_emit_tokens(model, options).unwrap_or_else(|e| panic!("{e}"))
}

/// [`emit_tokens`], or the error of an unknown function in `options.functions`.
pub fn try_emit_tokens(model: &Model, options: &EmitOptions) -> Result<TokenStream> {
    let selection = select::select(model, options.functions.as_deref())?;
    let plan = plan_only(model, |name| selection.has(name));
    let absent = unlink::absent(model, &selection);
    Ok(unlink::unlink(module::items(model, options, &selection, &plan), &absent))
}

/// The formatted file for `model`, with the `// @generated` header.
///
/// The module is written in units, the prelude and then each function with
/// its twin, each built, parsed and formatted on its own by two threads that
/// take the next unit as they finish one (the text is concatenated in unit
/// order, so it does not depend on which thread wrote what). prettyplease
/// formats items one by one, so the concatenation is the text of the whole
/// module formatted at once (tested).
///
/// # Panics
/// When `options.functions` names a function the module does not have:
/// [`try_emit_file`] returns that error.
pub fn emit_file(model: &Model, options: &EmitOptions) -> String {
    try_emit_file(model, options).unwrap_or_else(|e| panic!("{e}"))
}

/// [`emit_file`], or the error of an unknown function in `options.functions`.
pub fn try_emit_file(model: &Model, options: &EmitOptions) -> Result<String> {
    try_emit_file_timed(model, options, &mut Timings::off())
}

/// [`try_emit_file`], recording the time of each stage in `timings`: `plan`,
/// then `write` (wall time) and, per thread, its time to build tokens, parse
/// them with syn and format them with prettyplease (`write.thread1.tokens`,
/// …; the two threads run at once).
pub fn try_emit_file_timed(model: &Model, options: &EmitOptions, timings: &mut Timings) -> Result<String> {
    if options.fma && options.no_std {
        return Err(crate::Error::FmaNeedsStd { file: model.layout.file.clone() });
    }
    let selection = select::select(model, options.functions.as_deref())?;
    let plan = timings.time("plan", || plan_only(model, |name| selection.has(name)));
    let start = Instant::now();
    let (text, threads) = write_file(model, options, &selection, &plan);
    timings.record("write", start.elapsed());
    for (k, thread) in threads.iter().enumerate() {
        for (stage, elapsed) in ["tokens", "parse", "format"].iter().zip(thread) {
            timings.record(&format!("write.thread{}.{stage}", k + 1), *elapsed);
        }
    }
    Ok(text)
}

/// The times of one thread's units: tokens, parse, format.
type StageTimes = [Duration; 3];

/// [`emit_file`] of an already planned model, and the times of its two threads.
fn write_file(model: &Model, options: &EmitOptions, selection: &Selection, plan: &Plan) -> (String, [StageTimes; 2]) {
    let all = &plan.functions;
    let absent = unlink::absent(model, selection);
    // Unit 0 is the prelude, unit k the function all[k - 1].
    let units = 1 + all.len();
    let next = AtomicUsize::new(0);
    // Build a unit's tokens, parse them, format them, timing each step. In
    // f64, the `let`s are kept out of the tokens: written as formatted
    // lines, or built as syn statements and spliced into the parsed tokens
    // (see `splice`); `f32` retypes tokens, so they stay in.
    let unit = |k: usize, times: &mut StageTimes| {
        let start = Instant::now();
        let lets = if options.scalar == Scalar::F64 { Lets::aside() } else { Lets::Tokens };
        let tokens = match k {
            0 => module::prelude(model, options, selection, plan, &lets),
            k => module::function_items(model, options, plan, &all[k - 1..k], &lets),
        };
        let tokens = unlink::unlink(tokens, &absent);
        let built = Instant::now();
        let mut file: syn::File = syn::parse2(tokens).expect("the emitter produces valid Rust");
        lets.splice(&mut file);
        let parsed = Instant::now();
        let text = lets.fill(prettyplease::unparse(&file));
        let formatted = Instant::now();
        for (total, step) in times.iter_mut().zip([built - start, parsed - built, formatted - parsed]) {
            *total += step;
        }
        text
    };
    let worker = || {
        let (mut done, mut times) = (Vec::new(), StageTimes::default());
        loop {
            let k = next.fetch_add(1, Ordering::Relaxed);
            if k >= units {
                return (done, times);
            }
            done.push((k, unit(k, &mut times)));
        }
    };
    let ((mut texts, t1), (other, t2)) = std::thread::scope(|s| {
        let second = s.spawn(worker);
        let first = worker();
        (first, second.join().expect("writing on the second thread"))
    });
    texts.extend(other);
    texts.sort_unstable_by_key(|&(k, _)| k);
    let mut text = format!(
        "// @generated by modelgen {} from {}. Do not edit: change the layout and regenerate.\n\n",
        env!("CARGO_PKG_VERSION"),
        crate::escape::rust_comment(&model.layout.file),
    );
    text.reserve(texts.iter().map(|(_, t)| t.len()).sum());
    for (_, t) in &texts {
        text.push_str(t);
    }
    (text, [t1, t2])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::Layout;

    /// The units formatted apart on two threads, with their `let`s written as
    /// lines or spliced in (see `splice`), are the whole module's tokens
    /// parsed and formatted at once (what the proc macro's tokens give), for
    /// every shipped layout.
    #[test]
    fn parts_formatted_apart_are_the_whole_module() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../generated/layouts");
        let mut seen = 0;
        for entry in std::fs::read_dir(dir).expect("the shipped layouts") {
            let path = entry.expect("a directory entry").path();
            if path.extension().is_none_or(|e| e != "yaml") {
                continue;
            }
            let text = std::fs::read_to_string(&path).expect("a layout file");
            let layout = Layout::from_yaml(&text, &path.display().to_string()).expect("a valid layout");
            let model = Model::new(&layout);
            let options = EmitOptions::default();
            let file: syn::File = syn::parse2(emit_tokens(&model, &options)).expect("valid Rust");
            let whole = prettyplease::unparse(&file);
            let emitted = emit_file(&model, &options);
            let body = emitted.split_once("\n\n").expect("the header").1;
            assert_eq!(body, whole, "{}", path.display());
            seen += 1;
        }
        assert!(seen >= 5, "only {seen} layouts");
    }

    /// A `no_std` module names no `std` path, no run-time detection and no
    /// libm method; in `f32` it names no `f64` at all.
    #[test]
    fn no_std_f32_modules_name_neither_std_nor_f64() {
        let model = Model::new(&Layout::default_layout());
        for scalar in [Scalar::F64, Scalar::F32] {
            let options = EmitOptions { no_std: true, scalar, ..Default::default() };
            let text = emit_file(&model, &options);
            for needle in ["::std::", "is_x86_feature_detected", ".sqrt()", ".sin_cos()", ".tanh()", "unsafe"] {
                assert!(!text.contains(needle), "{scalar}: {needle}");
            }
            assert!(text.contains("impl ::core::error::Error for SingularMassMatrix"), "{scalar}");
            assert!(text.contains("sqrt_core("), "{scalar}: the paper's robot has square roots");
            if scalar == Scalar::F32 {
                assert!(!text.contains("f64"), "an f64 left in the f32 module");
                assert!(text.contains("pub fn inverse_dynamics(") && text.contains("[f32; DOF]"));
            }
        }
    }

    /// `functions` keeps the named functions, their twins and what they
    /// call, and nothing else; an unknown name is a typed error.
    #[test]
    fn a_selection_emits_only_what_it_needs() {
        let model = Model::new(&Layout::default_layout());
        let names = ["forward_dynamics".to_string()];
        let options = EmitOptions { functions: Some(names.to_vec()), ..Default::default() };
        let text = emit_file(&model, &options);
        for kept in [
            "fn forward_dynamics(",
            "fn forward_dynamics_with_trig(",
            "fn mass_matrix_and_bias(",
            "fn solve_mass_matrix(",
        ] {
            assert!(text.contains(kept), "{kept}");
        }
        for gone in
            ["fn inverse_dynamics(", "fn regressor(", "fn step_rk4(", "fn hybrid_dynamics(", "struct TorqueBreakdown"]
        {
            assert!(!text.contains(gone), "{gone}");
        }
        assert!(text.len() * 4 < emit_file(&model, &EmitOptions::default()).len());
        let bad = EmitOptions { functions: Some(vec!["mass_matrx".into()]), ..Default::default() };
        let e = try_emit_file(&model, &bad).unwrap_err();
        assert!(matches!(e, crate::Error::UnknownFunction { .. }), "{e}");
        assert!(e.to_string().contains("did you mean `mass_matrix`?"), "{e}");
    }
}
