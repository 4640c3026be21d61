//! The build.rs entry point, after prost-build's `Config`.
//!
//! ```no_run
//! // build.rs
//! modelgen::Builder::new()
//!     .layout("layouts/upper_limb.yaml")
//!     .generate()
//!     .unwrap_or_else(|e| panic!("{e}"));
//! // src/lib.rs:
//! // pub mod upper_limb { include!(concat!(env!("OUT_DIR"), "/upper_limb.rs")); }
//! ```
//!
//! Relative layout paths are resolved against `CARGO_MANIFEST_DIR` when it is
//! set (as in build scripts), else against the working directory, and so is
//! the [`Builder::identified`] file. Every file read is announced with
//! `cargo:rerun-if-changed`.

use crate::emit::{try_emit_file, write_if_changed, EmitOptions, Scalar};
use crate::error::{Error, Result};
use crate::layout::{Layout, Limits, Side};
use crate::model::Model;
use crate::request::Request;
use std::path::{Path, PathBuf};

/// Configures and runs code generation for one or more layouts.
#[derive(Debug, Clone, Default)]
pub struct Builder {
    layouts: Vec<(PathBuf, Option<Side>, Option<String>)>,
    /// The identified file of each layout, by index in `layouts`.
    identified: Vec<Option<PathBuf>>,
    out_dir: Option<PathBuf>,
    emit: EmitOptions,
    quiet: bool,
    fold: Option<String>,
    limits: Limits,
}

impl Builder {
    /// A builder with no layouts, writing to `OUT_DIR`.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a layout, emitted as `<name>.rs` (`name` from the layout).
    pub fn layout(&mut self, path: impl AsRef<Path>) -> &mut Self {
        self.layouts.push((path.as_ref().to_path_buf(), None, None));
        self
    }

    /// Adds a layout built for `side` (mirrored if it was written for the other
    /// arm), emitted as `file_stem.rs`.
    pub fn layout_for_side(&mut self, path: impl AsRef<Path>, side: Side, file_stem: &str) -> &mut Self {
        self.layouts.push((path.as_ref().to_path_buf(), Some(side), Some(file_stem.to_string())));
        self
    }

    /// Output directory. Default: the `OUT_DIR` environment variable.
    pub fn out_dir(&mut self, dir: impl AsRef<Path>) -> &mut Self {
        self.out_dir = Some(dir.as_ref().to_path_buf());
        self
    }

    /// Path of nalgebra in the emitted code. Default: `::nalgebra`.
    pub fn nalgebra_path(&mut self, path: &str) -> &mut Self {
        self.emit.nalgebra = path.to_string();
        self
    }

    /// Whether every emitted function and `sin_cos_all` is also compiled for
    /// AVX2 and picks that copy at run time on x86-64 built for the baseline
    /// ISA (default `true`; the same bits either way). `false` emits no
    /// `unsafe`, for crates that `forbid(unsafe_code)`, and compiles each
    /// function once.
    pub fn cpu_dispatch(&mut self, on: bool) -> &mut Self {
        self.emit.cpu_dispatch = on;
        self
    }

    /// Emit a module for a `#![no_std]` crate (default `false`): only `core`
    /// and nalgebra, which the crate then takes with `default-features =
    /// false, features = ["libm"]` (for `sqrt` and the `sin_cos` of huge
    /// angles); `core::error::Error` (Rust 1.81); no run-time CPU dispatch
    /// (whatever [`Builder::cpu_dispatch`] says). In `f64` its results are
    /// the `std` module's, bit for bit, for finite `|q| < 1e5`.
    pub fn no_std(&mut self, on: bool) -> &mut Self {
        self.emit.no_std = on;
        self
    }

    /// Opt in to fused multiply–adds (default off): every sum of products is
    /// written as a `mul_add` chain and each function's run-time chosen copy
    /// is compiled for AVX2 + FMA (see [`EmitOptions::fma`]). Results differ
    /// from the default module's by a few ulp but are the same bits on every
    /// CPU; on a CPU without FMA each `mul_add` is a slow libm call. With
    /// [`Builder::no_std`] it is [`Error::FmaNeedsStd`].
    pub fn fused_multiply_add(&mut self, on: bool) -> &mut Self {
        self.emit.fma = on;
        self
    }

    /// The floating-point type of every value of the module (default
    /// [`Scalar::F64`]; [`Scalar::F32`] for a single-precision FPU: constants
    /// rounded once from their `f64` values, `sin`/`cos` within 1 ulp of 1
    /// and `tanh` within 3 ulp in `f32`; see the README for the accuracy of
    /// the dynamics).
    pub fn scalar(&mut self, scalar: Scalar) -> &mut Self {
        self.emit.scalar = scalar;
        self
    }

    /// Emit only these functions and what they call (e.g.
    /// `["inverse_dynamics", "forward_dynamics"]`: the latter brings
    /// `mass_matrix_and_bias` and `solve_mass_matrix`); a plain name brings
    /// its `_with_trig` twin too. Types, constants, `JointTrig` and `Prepared`
    /// are always emitted. Default: every function. A name the module does
    /// not have is [`Error::UnknownFunction`] from [`Builder::generate`],
    /// listing the valid ones ([`crate::emit::available`]).
    pub fn functions<S: Into<String>>(&mut self, names: impl IntoIterator<Item = S>) -> &mut Self {
        self.emit.functions = Some(names.into_iter().map(Into::into).collect());
        self
    }

    /// Fold the values of size preset `size` into the emitted code as constants
    /// (fewer operations; the functions then serve that size only). Default: no
    /// folding, parameters are read from `Params` at run time.
    pub fn fold_parameters(&mut self, size: &str) -> &mut Self {
        self.fold = Some(size.to_string());
        self
    }

    /// Put the inertial and friction parameters of this identified file
    /// (`DIR/identified.yaml` of `modelgen identify`; see
    /// [`crate::identified`]) in place of the own values of the layout added
    /// last (`.layout("arm.yaml").identified("arm_identified.yaml")`). The
    /// file names the layout, arm and size it was identified for: a mismatch
    /// is an error naming its line. Default: none, the layout's own values.
    ///
    /// # Panics
    /// When no layout was added before.
    pub fn identified(&mut self, path: impl AsRef<Path>) -> &mut Self {
        assert!(!self.layouts.is_empty(), "Builder::identified applies to the layout added last: call layout() first");
        self.identified.resize(self.layouts.len(), None);
        self.identified[self.layouts.len() - 1] = Some(path.as_ref().to_path_buf());
        self
    }

    /// Bounds on the work per layout (file size, chain length, expression
    /// nodes, …). Default: [`Limits::default`], whose fields document their
    /// defaults; a layout over a limit is an error naming the limit.
    pub fn limits(&mut self, limits: Limits) -> &mut Self {
        self.limits = limits;
        self
    }

    /// Do not print `cargo:rerun-if-changed` lines (for use outside build scripts).
    /// Default: print them.
    pub fn quiet(&mut self, quiet: bool) -> &mut Self {
        self.quiet = quiet;
        self
    }

    fn resolve(path: &Path) -> PathBuf {
        match std::env::var_os("CARGO_MANIFEST_DIR") {
            Some(dir) if path.is_relative() => Path::new(&dir).join(path),
            _ => path.to_path_buf(),
        }
    }

    /// The request of each layout, announcing each file to cargo unless quiet.
    fn requests(&self) -> Vec<Request> {
        self.layouts
            .iter()
            .enumerate()
            .map(|(k, (path, side, _))| {
                let full = Self::resolve(path);
                let identified = self.identified.get(k).cloned().flatten();
                let identified = identified.map(|p| (Self::resolve(&p), p.display().to_string()));
                if !self.quiet {
                    println!("cargo:rerun-if-changed={}", full.display());
                    if let Some((full, _)) = &identified {
                        println!("cargo:rerun-if-changed={}", full.display());
                    }
                }
                Request::file(full, path.display().to_string())
                    .side(*side)
                    .identified_named(identified)
                    .fold(self.fold.clone())
                    .emit_options(self.emit.clone())
                    .limits(self.limits)
            })
            .collect()
    }

    /// Reads and validates every layout, without writing anything.
    pub fn load(&self) -> Result<Vec<Layout>> {
        self.requests().iter().map(Request::layout).collect()
    }

    /// Generates every layout; returns the paths of the files (written only when changed).
    pub fn generate(&self) -> Result<Vec<PathBuf>> {
        let out_dir = match &self.out_dir {
            Some(d) => d.clone(),
            None => PathBuf::from(std::env::var_os("OUT_DIR").ok_or_else(|| Error::Write {
                file: "OUT_DIR".into(),
                source: std::io::Error::other("OUT_DIR is not set: call out_dir() outside build scripts"),
            })?),
        };
        // Every layout is read and validated before any file is written.
        let requests = self.requests();
        let layouts: Vec<Layout> = requests.iter().map(Request::layout).collect::<Result<_>>()?;
        // … and emitted (an unknown function is an error of the emitter).
        let mut files = Vec::new();
        for (layout, (_, _, stem)) in layouts.iter().zip(&self.layouts) {
            let code = try_emit_file(&Model::try_new(layout, &self.limits)?, &self.emit)?;
            files.push((out_dir.join(format!("{}.rs", stem.as_deref().unwrap_or(&layout.name))), code));
        }
        let mut written = Vec::new();
        for (path, code) in files {
            write_if_changed(&path, code.as_bytes())?;
            written.push(path);
        }
        Ok(written)
    }
}

/// One-call shortcut: generates `layout` into `OUT_DIR` from a build script.
pub fn generate(layout: impl AsRef<Path>) -> Result<PathBuf> {
    Ok(Builder::new().layout(layout).generate()?.remove(0))
}

pub use crate::request::fold;
