//! What can go wrong in an identification: each measurement-file problem
//! names the file, line and column (1-based; line 1 is the header).

use std::fmt;

/// A place in a measurement CSV.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Place {
    /// The file as the user named it.
    pub file: String,
    /// Line, from 1 (the header).
    pub line: u64,
    /// Column, from 1.
    pub column: usize,
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.column)
    }
}

/// Everything that can go wrong between a measurement file and identified parameters.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DataError {
    /// The file could not be read.
    #[error("{file}: cannot read the measurements: {source}\n  hint: check the path")]
    Read {
        /// The path as given.
        file: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The file is larger than the limit.
    #[error("{file}: {bytes} bytes, more than the {limit} bytes accepted\n  hint: split the log into parts of at most that size and identify from one of them")]
    TooLarge {
        /// The path as given.
        file: String,
        /// Its size.
        bytes: u64,
        /// The limit.
        limit: u64,
    },
    /// The CSV reader rejected the file (bad quoting, invalid UTF-8).
    #[error("{at}: not valid CSV: {message}\n  hint: one header row, then comma-separated numbers")]
    Csv {
        /// Where.
        at: Place,
        /// The reader's message.
        message: String,
    },
    /// A header names no known column.
    #[error("{at}: unknown column `{name}`\n  hint: {hint}")]
    UnknownColumn {
        /// Where.
        at: Place,
        /// The header cell.
        name: String,
        /// How to fix it.
        hint: String,
    },
    /// Two header cells name the same column.
    #[error("{at}: duplicate column `{name}`, already column {first}\n  hint: keep one of them")]
    DuplicateColumn {
        /// Where the second one is.
        at: Place,
        /// The name.
        name: String,
        /// Column of the first one.
        first: usize,
    },
    /// A required column is missing.
    #[error("{at}: no column `{name}`\n  hint: the file needs `t`, and `q_c` and `tau_c` for every coordinate c (see `modelgen eval`'s `coordinates`)")]
    MissingColumn {
        /// The header line.
        at: Place,
        /// The missing column.
        name: String,
    },
    /// A row has a different number of cells than the header.
    #[error("{at}: {found} cells, but the header has {expected}\n  hint: every row needs one number per column")]
    RowLength {
        /// Where.
        at: Place,
        /// Cells in the row.
        found: usize,
        /// Cells in the header.
        expected: usize,
    },
    /// A cell is not a number.
    #[error("{at}: `{name}` is `{text}`, not a number\n  hint: write a decimal number such as 0.25 or -1e-3")]
    NotANumber {
        /// Where.
        at: Place,
        /// The column's name.
        name: String,
        /// The cell (at most 40 characters).
        text: String,
    },
    /// A cell is NaN or infinite.
    #[error("{at}: `{name}` is {value}, not a finite number\n  hint: remove the samples where the logger had no value, or fill them in")]
    NonFinite {
        /// Where.
        at: Place,
        /// The column's name.
        name: String,
        /// The value.
        value: f64,
    },
    /// Time does not increase.
    #[error("{at}: t = {value} does not increase (line {previous_line} has t = {previous})\n  hint: sort the samples by time and remove repeated ones")]
    TimeNotIncreasing {
        /// Where.
        at: Place,
        /// The time read.
        value: f64,
        /// The previous row's time.
        previous: f64,
        /// The previous row's line.
        previous_line: u64,
    },
    /// The samples are not equally spaced.
    #[error("{at}: the time step before this row is {step} s, but the median step is {median} s\n  hint: the filter needs one sampling rate: resample the log, or cut it where samples were dropped")]
    UnevenSampling {
        /// Where.
        at: Place,
        /// The step found.
        step: f64,
        /// The median step.
        median: f64,
    },
    /// Too few samples for the filter and the number of unknowns.
    #[error("{file}: {found} sample(s), but identification needs at least {needed}\n  hint: log a longer trajectory (see `modelgen excite`)")]
    TooFewSamples {
        /// The path as given.
        file: String,
        /// Samples read.
        found: usize,
        /// Samples needed.
        needed: usize,
    },
    /// The cut-off frequency does not fit the sampling rate.
    #[error("{file}: a cut-off of {cutoff} Hz needs a sampling rate above {needed} Hz, but the file is sampled at {rate} Hz\n  hint: lower --cutoff")]
    CutoffTooHigh {
        /// The path as given.
        file: String,
        /// The cut-off asked for \[Hz\].
        cutoff: f64,
        /// The file's rate \[Hz\].
        rate: f64,
        /// The lowest rate that works.
        needed: f64,
    },
    /// The trajectory does not excite some base parameters: the stacked base
    /// regressor is (numerically) rank-deficient.
    #[error("{file}: the trajectory does not excite {names} (condition number of the scaled base regressor {condition:.3e})\n  hint: log a richer trajectory (`modelgen excite` optimizes one), or identify less (--only)")]
    Unexcited {
        /// The path as given.
        file: String,
        /// The base parameters in the unexcited directions, comma-separated.
        names: String,
        /// The condition number found.
        condition: f64,
    },
    /// A value computed from the file is not finite.
    #[error("{file}: {what} is not finite\n  hint: check the file for huge values, and that its torques are in N m")]
    NotFiniteResult {
        /// The path as given.
        file: String,
        /// What.
        what: String,
    },
}
