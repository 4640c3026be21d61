//! What can go wrong in `modelgen excite`: one variant per cause, each naming
//! the flag (or file) it comes from, what was expected and how to fix it.

/// An `excite` failure.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExciteError {
    /// The layout has no mass data, so the model has no regressor to excite.
    #[error("{file}: the layout has no mass data, so it has no regressor (nothing to identify)\n  hint: give its modules `mass` and `inertia` (see docs/layout.md), or excite a layout that has them")]
    NoRegressor {
        /// The layout file.
        file: String,
    },
    /// `--harmonics` outside `2..=MAX_HARMONICS`.
    #[error("--harmonics: expected a whole number from 2 to {max}, found {found}\n  hint: the first harmonic is spent on starting at rest, so 2 is the least; 5 is usual")]
    Harmonics {
        /// What was given.
        found: usize,
        /// The largest accepted.
        max: usize,
    },
    /// `--period` not positive, not finite or too long.
    #[error("--period: expected a positive, finite period of at most {max} s, found {found}\n  hint: 10 s is usual; a longer period excites lower frequencies")]
    Period {
        /// What was given.
        found: f64,
        /// The longest accepted \[s\].
        max: f64,
    },
    /// `--rate` not positive, not finite or too high.
    #[error("--rate: expected a positive, finite rate of at most {max} Hz, found {found}\n  hint: the robot's controller rate, e.g. 1000")]
    Rate {
        /// What was given.
        found: f64,
        /// The highest accepted \[Hz\].
        max: f64,
    },
    /// `--rate` too low to sample the highest harmonic (Nyquist).
    #[error("--rate: {rate} Hz cannot sample the highest harmonic, {harmonics} / {period} s = {highest} Hz: expected a rate above {needed} Hz (twice that)\n  hint: raise --rate, lower --harmonics, or lengthen --period")]
    Nyquist {
        /// The rate \[Hz\].
        rate: f64,
        /// H.
        harmonics: usize,
        /// The period \[s\].
        period: f64,
        /// `H / period` \[Hz\].
        highest: f64,
        /// Twice that \[Hz\].
        needed: f64,
    },
    /// `--periods` zero or too many, or the CSV would be too long.
    #[error("--periods: {found} periods of {per_period} samples is {total} rows, expected 1 to {max} periods and at most {max_rows} rows\n  hint: fewer periods, or a lower --rate")]
    Periods {
        /// What was given.
        found: u32,
        /// Samples per period.
        per_period: u64,
        /// Total rows.
        total: u64,
        /// The most periods accepted.
        max: u32,
        /// The most rows accepted.
        max_rows: u64,
    },
    /// `--samples` too few to make the stacked regressor full rank, or too many.
    #[error("--samples: expected {min} to {max} instants per period for the condition number (DOF × samples ≥ N_BASE = {n_base}, and at least 2H + 1), found {found}\n  hint: 100 to 200 is usual")]
    Samples {
        /// What was given.
        found: usize,
        /// The fewest accepted.
        min: usize,
        /// The most accepted.
        max: usize,
        /// N_BASE.
        n_base: usize,
    },
    /// `--evaluations` zero or too many.
    #[error("--evaluations: expected 1 to {max} objective evaluations, found {found}\n  hint: the default is a few seconds' work for a 7-DOF arm in a release build")]
    Evaluations {
        /// What was given.
        found: usize,
        /// The most accepted.
        max: usize,
    },
    /// A coordinate name in a flag that the layout does not have.
    #[error("{flag}: unknown coordinate `{name}`; the layout's coordinates are: {known}\n  hint: {hint}")]
    UnknownCoordinate {
        /// The flag, e.g. `--range`.
        flag: &'static str,
        /// The name given.
        name: String,
        /// The layout's coordinates.
        known: String,
        /// A suggestion.
        hint: String,
    },
    /// A coordinate given two values by one flag.
    #[error("{flag}: coordinate `{name}` is given twice\n  hint: give each coordinate once")]
    Repeated {
        /// The flag.
        flag: &'static str,
        /// The coordinate.
        name: String,
    },
    /// A range (from `--range` or the exercise) outside the layout's joint limits.
    #[error("the range [{lo}, {hi}] of `{name}` lies outside the joint's limits [{lower}, {upper}] in the layout\n  hint: give a `--range` within the joint's `limits:`, or correct the limits in the layout")]
    OutsideJointLimits {
        /// The coordinate.
        name: String,
        /// The range asked for.
        lo: f64,
        /// Its upper bound.
        hi: f64,
        /// The joint's lower limit (−∞ without one).
        lower: f64,
        /// The joint's upper limit (+∞ without one).
        upper: f64,
    },
    /// A joint range with `min ≥ max`, or a bound not finite or too large.
    #[error("{flag}: the range of `{name}` must have min < max, both finite within ±{max_abs}, found [{lo}, {hi}]\n  hint: write e.g. --range {name}=-0.5,1.0 (radians, or metres for a prismatic joint)")]
    Range {
        /// Where it comes from (`--range`, or the exercise file).
        flag: String,
        /// The coordinate.
        name: String,
        /// Lower bound.
        lo: f64,
        /// Upper bound.
        hi: f64,
        /// Largest magnitude accepted.
        max_abs: f64,
    },
    /// A velocity or acceleration limit not positive, not finite or too large.
    #[error("{flag}: the limit of `{name}` must be positive and finite, found {found}\n  hint: in rad/s or rad/s² (m/s, m/s² for a prismatic joint), e.g. {flag} 1.0, or {flag} c=0.5 for one coordinate")]
    Limit {
        /// The flag.
        flag: &'static str,
        /// The coordinate (or `every coordinate`).
        name: String,
        /// What was given.
        found: f64,
    },
    /// The optimized trajectory breaks a limit at a written sample (a bug:
    /// the parametrization keeps every trajectory inside).
    #[error("the trajectory breaks the {what} limit of `{name}` at t = {t} s: {value} against {limit}\n  hint: this is a bug in modelgen excite; please report it with the command line")]
    LimitBroken {
        /// `range`, `velocity` or `acceleration`.
        what: &'static str,
        /// The coordinate.
        name: String,
        /// Time of the sample \[s\].
        t: f64,
        /// The value there.
        value: f64,
        /// The limit it breaks.
        limit: f64,
    },
    /// No trajectory tried makes the stacked base regressor full rank.
    #[error("no trajectory tried excites every base parameter: the stacked base regressor has rank {rank} of N_BASE = {n_base}\n  hint: widen the ranges (--range) and the velocity and acceleration limits, raise --harmonics or --samples")]
    Unexcited {
        /// The numeric rank reached.
        rank: usize,
        /// N_BASE.
        n_base: usize,
    },
}
