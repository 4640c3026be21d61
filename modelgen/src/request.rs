//! One pipeline for every front end: the [`Builder`](crate::Builder), the
//! `model!` proc macro and the `modelgen` CLI each describe what they want as
//! a [`Request`] and run the same stages — read and validate the layout
//! (within [`Limits`]), build the other [`Side`], put identified parameters
//! in place of the layout's own, fold a size preset, derive the [`Model`],
//! plan and write the module.

use crate::emit::{try_emit_file, try_emit_file_timed, try_emit_tokens, EmitOptions};
use crate::error::{Error, Result};
use crate::layout::{Layout, Limits, Side};
use crate::model::Model;
use crate::timings::Timings;
use proc_macro2::TokenStream;
use std::path::{Path, PathBuf};

/// Where a request's layout comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Source {
    /// A YAML file: the path to read and the name messages show for it.
    File { path: PathBuf, shown: String },
    /// The built-in upper-limb robot ([`Layout::default_layout`]).
    BuiltIn,
}

/// What to generate, and how: a layout, the arm to build, a preset to fold,
/// emitter options and limits. Each setter's doc gives its default.
#[derive(Debug, Clone)]
pub struct Request {
    source: Source,
    side: Option<Side>,
    identified: Option<(PathBuf, String)>,
    fold: Option<String>,
    emit: EmitOptions,
    limits: Limits,
}

impl Request {
    /// The layout in the file at `path`, named `shown` in every message (the
    /// path as the user wrote it, never a machine-specific absolute path).
    pub fn file(path: impl AsRef<Path>, shown: impl Into<String>) -> Request {
        Request::from_source(Source::File { path: path.as_ref().to_path_buf(), shown: shown.into() })
    }

    /// The built-in upper-limb robot of the paper.
    pub fn built_in() -> Request {
        Request::from_source(Source::BuiltIn)
    }

    fn from_source(source: Source) -> Request {
        Request {
            source,
            side: None,
            identified: None,
            fold: None,
            emit: EmitOptions::default(),
            limits: Limits::default(),
        }
    }

    /// Build this arm (mirrored when the layout was written for the other).
    /// Default: the side the layout names.
    pub fn side(mut self, side: Option<Side>) -> Request {
        self.side = side;
        self
    }

    /// Put the inertial and friction parameters of this identified file
    /// (what `modelgen identify` writes; see [`crate::identified`]) in place
    /// of the layout's own, after building the side and before folding.
    /// The path is read as given and named so in messages. Default: none.
    pub fn identified(self, path: Option<PathBuf>) -> Request {
        let shown = path.as_ref().map(|p| p.display().to_string());
        self.identified_named(path.zip(shown))
    }

    /// [`Request::identified`] with the name messages show for the file
    /// (e.g. the path as the user wrote it, before resolving it against a
    /// manifest directory): `(path, shown)`.
    pub fn identified_named(mut self, file: Option<(PathBuf, String)>) -> Request {
        self.identified = file;
        self
    }

    /// Fold the values of this size preset into the emitted code as
    /// constants. Default: none (parameters are read at run time).
    pub fn fold(mut self, size: Option<String>) -> Request {
        self.fold = size;
        self
    }

    /// Emitter options. Default: [`EmitOptions::default`].
    pub fn emit_options(mut self, options: EmitOptions) -> Request {
        self.emit = options;
        self
    }

    /// Bounds on the work. Default: [`Limits::default`].
    pub fn limits(mut self, limits: Limits) -> Request {
        self.limits = limits;
        self
    }

    /// The file this request reads, if any.
    pub fn path(&self) -> Option<&Path> {
        match &self.source {
            Source::File { path, .. } => Some(path),
            Source::BuiltIn => None,
        }
    }

    /// The layout: read, validated, built for the side, with the identified
    /// parameters and folded.
    pub fn layout(&self) -> Result<Layout> {
        let layout = match &self.source {
            Source::File { path, shown } => Layout::load(path, shown, &self.limits)?,
            Source::BuiltIn => Layout::default_layout(),
        };
        let layout = match self.side {
            Some(side) => layout.with_side(side),
            None => layout,
        };
        let layout = match &self.identified {
            Some((path, shown)) => {
                crate::identified::apply_file(&layout, path, shown, &self.limits, self.fold.as_deref())?
            }
            None => layout,
        };
        match &self.fold {
            Some(size) => fold(&layout, size),
            None => Ok(layout),
        }
    }

    /// The symbolic model of [`Request::layout`], within the request's limits.
    pub fn model(&self) -> Result<Model> {
        Model::try_new(&self.layout()?, &self.limits)
    }

    /// The module's items as tokens (what the proc macro expands to).
    pub fn tokens(&self) -> Result<TokenStream> {
        try_emit_tokens(&self.model()?, &self.emit)
    }

    /// The formatted module with its `// @generated` header.
    pub fn code(&self) -> Result<String> {
        try_emit_file(&self.model()?, &self.emit)
    }

    /// [`Request::code`], recording in `timings` the wall time of every
    /// stage: `layout` (read, validate, side, identified file, fold),
    /// `model` and its parts, `plan` and `write` (see [`Timings`]).
    pub fn code_with_timings(&self, timings: &mut Timings) -> Result<String> {
        let layout = timings.time("layout", || self.layout())?;
        let start = std::time::Instant::now();
        let mut parts = Timings::new();
        let model = Model::try_new_timed(&layout, &self.limits, &mut parts);
        timings.record("model", start.elapsed());
        for (name, elapsed) in parts.stages() {
            timings.record(name, *elapsed);
        }
        try_emit_file_timed(&model?, &self.emit, timings)
    }
}

/// `layout` with preset `size` folded in; an unknown preset is [`Error::UnknownFold`].
pub fn fold(layout: &Layout, size: &str) -> Result<Layout> {
    match layout.size(size) {
        Some(k) => Ok(layout.with_folded_parameters(k)),
        None => {
            let known: Vec<&str> = layout.sizes.iter().map(|s| s.name.as_str()).collect();
            let hint = match crate::error::closest(size, known.iter().copied()) {
                Some(k) => format!("did you mean `{k}`?"),
                None => "name one of the layout's size presets".into(),
            };
            Err(Error::UnknownFold { file: layout.file.clone(), name: size.to_string(), known: known.join(", "), hint })
        }
    }
}
