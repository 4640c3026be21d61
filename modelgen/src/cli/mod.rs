//! Argument parsing (clap) and dispatch; each command in its own module.

/// Prints to standard output; a closed pipe (`modelgen show | head`) ends the
/// program quietly instead of panicking as `print!` would.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::write_stdout(&format!($($arg)*))
    };
}

/// [`out!`] with a newline.
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::cli::write_stdout(&format!("{}\n", format!($($arg)*)))
    };
}

mod derivatives_json;
mod doc;
mod errata;
mod eval;
mod excite;
mod finite;
mod grasp;
mod identify;
mod plots;
mod regressor_json;
mod show;
mod simulate;
mod simulate_figures;
mod stats;
mod synth;

use clap::{Parser, Subcommand};
use modelgen::{Layout, Side};
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "modelgen",
    version,
    about = "Closed-form kinematics and dynamics of modular robot arms, from YAML to Rust"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Args)]
struct LayoutArgs {
    /// Layout YAML file (default: the built-in upper-limb robot).
    layout: Option<PathBuf>,
    /// Build the left or right arm (mirrors the layout when it differs).
    #[arg(long, value_enum)]
    side: Option<Side>,
    /// Fold this size preset's parameter values into constants.
    #[arg(long, value_name = "SIZE")]
    fold: Option<String>,
    /// Use the inertial and friction parameters of this identified file
    /// (`modelgen identify`'s `identified.yaml`) in place of the layout's own.
    #[arg(long, value_name = "FILE")]
    identified: Option<PathBuf>,
}

/// `emit --scalar`.
#[derive(Clone, Copy, clap::ValueEnum)]
enum ScalarArg {
    /// Double precision (the default).
    F64,
    /// Single precision, for a single-precision FPU.
    F32,
}

#[derive(Subcommand)]
enum Command {
    /// Validate a layout: exit 0, or exit 1 with diagnostics.
    Check(LayoutArgs),
    /// Print closed-form formulas.
    Show(show::ShowArgs),
    /// Print (or write) the emitted Rust module.
    Emit {
        #[command(flatten)]
        layout: LayoutArgs,
        /// Output file (written only when changed); default: standard output.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Emit the functions and `sin_cos_all` without run-time AVX2
        /// detection (no `unsafe` in the module, for crates that
        /// `forbid(unsafe_code)`).
        #[arg(long)]
        no_cpu_dispatch: bool,
        /// Emit a module for a `#![no_std]` crate: only `core` and nalgebra
        /// (`default-features = false, features = ["libm"]`), no run-time CPU
        /// dispatch (see README, "Embedded").
        #[arg(long)]
        no_std: bool,
        /// The floating-point type of every value.
        #[arg(long, value_enum, default_value = "f64")]
        scalar: ScalarArg,
        /// Emit only these functions (comma-separated) and what they call,
        /// e.g. `inverse_dynamics,forward_dynamics`; default: all.
        #[arg(long, value_delimiter = ',', value_name = "NAMES")]
        functions: Option<Vec<String>>,
        /// Write sums of products as fused `mul_add` chains (opt-in; the same
        /// bits on every CPU, a few ulp from the default module; with CPU
        /// dispatch an AVX2 + FMA copy of each function; needs `std`).
        #[arg(long)]
        fma: bool,
        /// Print the wall time of every generation stage (read and validate,
        /// derive, plan, write: tokens, syn parse, prettyplease) and of the
        /// whole command to standard error.
        #[arg(long)]
        timings: bool,
    },
    /// Evaluate the model through the symbolic interpreter and print JSON.
    Eval(eval::EvalArgs),
    /// Operation counts of every emitted function, generation time, node counts.
    Stats(stats::StatsArgs),
    /// Every formula of a layout as a Markdown or LaTeX document.
    Doc(doc::DocArgs),
    /// The paper's printed appendix against the derivation (Markdown). It
    /// takes no layout: the appendix is the built-in upper-limb robot's.
    Errata {
        /// Output file (written atomically, only when changed); default: standard output.
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
    /// Simulate a rehabilitation exercise: CSV, summary JSON and figures.
    Simulate(simulate::SimulateArgs),
    /// Optimize an exciting trajectory for identification: CSV and exercise file.
    Excite(excite::ExciteArgs),
    /// Identify the base parameters from measured joint positions and
    /// torques (CSV): values, standard deviations, a consistent parameter set.
    Identify(identify::IdentifyArgs),
    /// Write a synthetic serial chain layout (mixed axes, generic inertia) for scaling studies.
    Synth(synth::SynthArgs),
    /// Import a URDF robot description as a layout YAML (see docs/urdf.md).
    Import {
        /// The URDF file.
        urdf: PathBuf,
        /// Output layout file (written atomically, only when changed); default: standard output.
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
    /// Write the URDF of a `serial` layout at one size preset.
    Urdf {
        #[command(flatten)]
        layout: LayoutArgs,
        /// Size preset (default: the layout's default size).
        #[arg(long)]
        size: Option<String>,
        /// Output file (written atomically, only when changed); default: standard output.
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
}

pub(crate) fn write_stdout(text: &str) {
    use std::io::Write;
    if let Err(e) = std::io::stdout().write_all(text.as_bytes()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to standard output: {e}");
        std::process::exit(1);
    }
}

/// A CLI failure: the message to print on standard error.
pub(crate) struct Failure(pub(crate) String);

impl From<modelgen::Error> for Failure {
    fn from(e: modelgen::Error) -> Self {
        Failure(format!("error: {e}"))
    }
}

impl LayoutArgs {
    /// The library's one pipeline ([`modelgen::Request`]) for these arguments.
    fn request(&self) -> modelgen::Request {
        let request = match &self.layout {
            Some(path) => modelgen::Request::file(path, path.display().to_string()),
            None => modelgen::Request::built_in(),
        };
        request.side(self.side).identified(self.identified.clone()).fold(self.fold.clone())
    }

    fn load(&self) -> Result<Layout, Failure> {
        Ok(self.request().layout()?)
    }
}

/// Runs the CLI; returns the exit status.
pub(crate) fn run() -> i32 {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Check(args) => args.load().map(|l| {
            outln!(
                "ok: {}: `{}`, {} DOF, {} named points, {} bodies, {} convention, {} arm",
                l.file,
                l.name,
                l.dof(),
                l.points.len(),
                l.bodies(),
                format!("{:?}", l.convention).to_lowercase(),
                format!("{:?}", l.side).to_lowercase()
            );
        }),
        Command::Show(args) => show::run(args),
        Command::Emit { layout, output, no_cpu_dispatch, no_std, scalar, functions, fma, timings } => {
            let options = modelgen::emit::EmitOptions {
                cpu_dispatch: !no_cpu_dispatch,
                no_std: *no_std,
                scalar: match scalar {
                    ScalarArg::F64 => modelgen::emit::Scalar::F64,
                    ScalarArg::F32 => modelgen::emit::Scalar::F32,
                },
                functions: functions.clone(),
                fma: *fma,
                ..Default::default()
            };
            emit(layout, output.as_ref(), options, *timings)
        }
        Command::Eval(args) => eval::run(args),
        Command::Stats(args) => stats::run(args),
        Command::Simulate(args) => simulate::run(args),
        Command::Identify(args) => identify::run(args),
        Command::Doc(args) => doc::run(args),
        Command::Synth(args) => synth::run(args),
        Command::Excite(args) => excite::run(args),
        Command::Errata { output } => errata::run(output.as_ref()),
        Command::Urdf { layout, size, output } => urdf(layout, size.as_deref(), output.as_ref()),
        Command::Import { urdf, output } => import(urdf, output.as_ref()),
    };
    match result {
        Ok(()) => 0,
        Err(Failure(message)) => {
            eprintln!("{message}");
            1
        }
    }
}

/// The index of size preset `name`, or the default; an unknown name is an error.
pub(crate) fn size_index(layout: &Layout, name: Option<&str>) -> Result<usize, Failure> {
    match name {
        None => Ok(layout.default_size),
        Some(s) => layout.size(s).ok_or_else(|| {
            let known: Vec<&str> = layout.sizes.iter().map(|s| s.name.as_str()).collect();
            Failure(format!("error: unknown size `{s}`; the layout's sizes are: {}", known.join(", ")))
        }),
    }
}

fn urdf(layout: &LayoutArgs, size: Option<&str>, output: Option<&PathBuf>) -> Result<(), Failure> {
    let layout = layout.load()?;
    let size = size_index(&layout, size)?;
    let text = modelgen::urdf::to_urdf(&layout, size)?;
    match output {
        Some(path) => {
            modelgen::emit::write_if_changed(path, text.as_bytes())?;
        }
        None => out!("{text}"),
    }
    Ok(())
}

fn import(urdf: &std::path::Path, output: Option<&PathBuf>) -> Result<(), Failure> {
    let shown = urdf.display().to_string();
    let yaml = modelgen::urdf_import::import_file(urdf, &shown, &modelgen::Limits::default())?;
    match output {
        Some(path) => {
            modelgen::emit::write_if_changed(path, yaml.as_bytes())?;
        }
        None => out!("{yaml}"),
    }
    Ok(())
}

fn emit(
    layout: &LayoutArgs,
    output: Option<&PathBuf>,
    options: modelgen::emit::EmitOptions,
    timed: bool,
) -> Result<(), Failure> {
    let start = std::time::Instant::now();
    let mut timings = if timed { modelgen::Timings::new() } else { modelgen::Timings::off() };
    let code = layout.request().emit_options(options).code_with_timings(&mut timings)?;
    let written = std::time::Instant::now();
    match output {
        Some(path) => {
            modelgen::emit::write_if_changed(path, code.as_bytes())?;
        }
        None => out!("{code}"),
    }
    timings.record("output", written.elapsed());
    if timed {
        timings.record("total", start.elapsed());
        eprint!("{timings}");
    }
    Ok(())
}
