//! Bounds on the work one layout may cause, so that a hostile or mistaken file
//! (a YAML alias bomb, a 10 MB file, a 1,000-module chain, absurd expression
//! growth, an exercise of a million seconds) ends with a clear error within
//! seconds instead of exhausting memory or time.
//!
//! Each limit, when exceeded, gives its own [`Error`](crate::Error) variant
//! naming the file, the limit and how to raise it. Raise them through
//! [`Builder::limits`](crate::Builder::limits), [`Layout::from_yaml_with`],
//! [`Layout::load`] and [`Model::try_new`](crate::Model::try_new); the proc
//! macro and the CLI use the defaults.
//!
//! Parameter expressions have fixed bounds of their own (at most
//! [`MAX_EXPRESSION_OPERATORS`] operators and [`MAX_EXPRESSION_NESTING`] levels
//! of parentheses and signs each), and every number a layout writes must stay
//! within [`MAX_MAGNITUDE`] at every size preset.
//!
//! [`Layout::from_yaml_with`]: super::Layout::from_yaml_with
//! [`Layout::load`]: super::Layout::load

/// Largest operator count of one parameter expression (`a + b*c` has 2).
pub const MAX_EXPRESSION_OPERATORS: usize = 256;

/// Deepest nesting of parentheses and unary signs in one parameter expression.
pub const MAX_EXPRESSION_NESTING: usize = 32;

/// Largest magnitude of any number a layout writes or computes (a parameter
/// value, a vector component, a mass, …) at any size preset. Far beyond any
/// robot in SI units, and small enough that the products formed while
/// deriving the model stay finite.
pub const MAX_MAGNITUDE: f64 = 1e9;

/// Bounds on the work for one layout; [`Limits::default`] gives the documented defaults.
///
/// ```
/// let limits = modelgen::Limits { max_modules: 500, ..modelgen::Limits::default() };
/// assert_eq!(limits.max_file_bytes, 1 << 20);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Largest layout file, in bytes. Default 1 MiB (1,048,576); the shipped
    /// layouts are about 10 KB.
    pub max_file_bytes: usize,
    /// Most YAML nodes (scalars, sequences, mappings) in the document with every
    /// alias expanded, which is how the reader sees them; bounds alias bombs
    /// ("billion laughs"). Default 1,000,000, twice what a 1 MiB file can hold
    /// without aliases.
    pub max_yaml_nodes: usize,
    /// Most module instances in the chain. Default 32: emitting a 32-module
    /// chain of the heaviest kind (`modelgen synth --dof 32`: every module
    /// revolute with a full inertia tensor and friction, mixed axes) takes
    /// seconds and about 360 MB (BENCHMARKS.md, "Largest accepted layout");
    /// the paper's robot has 9 modules.
    pub max_modules: usize,
    /// Most entries of each other list or mapping: parameters, size presets,
    /// module types, extra points, bodies, contacts, interaction points.
    /// Default 1,000.
    pub max_entries: usize,
    /// Most distinct expression nodes of the derived model (kinematics and
    /// dynamics), checked by [`Model::try_new`](crate::Model::try_new) from an
    /// estimate before deriving and from the count after. Default 500,000
    /// (the paper's 7-DOF robot needs about 10,000, the 32-module synthetic
    /// chain 210,000; emitting 460,000 nodes takes about 750 MB, see
    /// BENCHMARKS.md).
    pub max_nodes: usize,
    /// Most integrator (control) steps of one simulation, `duration ×
    /// control_rate`, checked before it starts. Default 1,000,000 (1,000 s
    /// at 1 kHz; about a minute for the paper's 7-DOF robot in a dynamic mode).
    pub max_sim_steps: usize,
    /// Most written samples of one simulation, `duration × sample_rate`, per
    /// size preset. Default 200,000 (2,000 s at 100 Hz).
    pub max_samples: usize,
    /// Most bytes one `simulate` command may write (the CSV files of every
    /// size, estimated at 25 bytes a number before the work starts). Default
    /// 512 MiB (536,870,912).
    pub max_output_bytes: usize,
    /// Most points of one line in a figure; longer series are decimated
    /// (evenly, first and last kept) before drawing. Default 4,000.
    pub max_plot_points: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_file_bytes: 1 << 20,
            max_yaml_nodes: 1_000_000,
            max_modules: 32,
            max_entries: 1_000,
            max_nodes: 500_000,
            max_sim_steps: 1_000_000,
            max_samples: 200_000,
            max_output_bytes: 512 << 20,
            max_plot_points: 4_000,
        }
    }
}

impl Limits {
    /// No limit on anything (`usize::MAX` everywhere): for trusted input only.
    pub fn unlimited() -> Self {
        Limits {
            max_file_bytes: usize::MAX,
            max_yaml_nodes: usize::MAX,
            max_modules: usize::MAX,
            max_entries: usize::MAX,
            max_nodes: usize::MAX,
            max_sim_steps: usize::MAX,
            max_samples: usize::MAX,
            max_output_bytes: usize::MAX,
            max_plot_points: usize::MAX,
        }
    }
}
