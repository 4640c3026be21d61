//! Typed errors. Every layout error names the file, line and column, the YAML
//! key path, what was found, what was expected, and how to fix it.

use std::fmt;

/// Where in a layout file a problem is: `file:line:column` and the key path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Site {
    /// The file as the user named it.
    pub file: String,
    /// Line, from 1.
    pub line: usize,
    /// Column, from 1.
    pub column: usize,
    /// YAML key path such as `chain[2].axis` (empty for the whole document).
    pub path: String,
}

impl fmt::Display for Site {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.column)?;
        if !self.path.is_empty() {
            write!(f, ": at `{}`", self.path)?;
        }
        Ok(())
    }
}

/// Everything that can go wrong between a layout file and emitted code.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The layout file could not be read.
    #[error("{file}: cannot read the layout: {source}\n  hint: check the path; build.rs and macro paths are relative to CARGO_MANIFEST_DIR")]
    Read {
        /// The path as given.
        file: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The YAML reader rejected the file: a syntax error, a value of the wrong
    /// type, an unknown key or a missing required key.
    #[error("{site}: {message}\n  hint: {hint}")]
    Yaml {
        /// Where.
        site: Site,
        /// The reader's message.
        message: String,
        /// How to fix it.
        hint: String,
    },
    /// A value has the right YAML type but is not acceptable (a zero axis, a
    /// malformed expression, a name that is not a Rust identifier, …).
    #[error("{site}: expected {expected}, found {found}\n  hint: {hint}")]
    Invalid {
        /// Where.
        site: Site,
        /// What the key takes.
        expected: String,
        /// What the file says.
        found: String,
        /// How to fix it.
        hint: String,
    },
    /// Two things of one kind share a name.
    #[error("{site}: duplicate {what} `{name}`, already defined at line {first_line}\n  hint: give each {what} its own name")]
    Duplicate {
        /// Where the second definition is.
        site: Site,
        /// What kind of thing (point, coordinate, …).
        what: &'static str,
        /// The shared name.
        name: String,
        /// Line of the first definition.
        first_line: usize,
    },
    /// A reference to a name that is not defined.
    #[error("{site}: unknown {what} `{name}`; defined are: {known}\n  hint: {hint}")]
    Unknown {
        /// Where the reference is.
        site: Site,
        /// What kind of thing was looked for.
        what: &'static str,
        /// The name as written.
        name: String,
        /// The names that exist.
        known: String,
        /// A suggestion.
        hint: String,
    },
    /// The chain has no revolute or prismatic joint.
    #[error("{site}: the chain has no actuated joint, so the model would have no coordinate\n  hint: give at least one module type `kind: revolute` or `kind: prismatic`")]
    NoCoordinate {
        /// Where the chain is.
        site: Site,
    },
    /// A layout option that this entry point cannot honour.
    #[error("{site}: {message}\n  hint: {hint}")]
    Unsupported {
        /// Where.
        site: Site,
        /// What is not supported.
        message: String,
        /// What to do instead.
        hint: String,
    },
    /// An output file could not be written.
    #[error("{file}: cannot write: {source}")]
    Write {
        /// The output path.
        file: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
}

impl Error {
    /// The site of a layout error, when it has one.
    pub fn site(&self) -> Option<&Site> {
        match self {
            Error::Yaml { site, .. }
            | Error::Invalid { site, .. }
            | Error::Duplicate { site, .. }
            | Error::Unknown { site, .. }
            | Error::NoCoordinate { site }
            | Error::Unsupported { site, .. } => Some(site),
            Error::Read { .. } | Error::Write { .. } => None,
        }
    }
}

/// The closest of `known` to `name` by edit distance, if reasonably close.
pub(crate) fn closest<'a>(name: &str, known: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    known
        .into_iter()
        .map(|k| (edit_distance(name, k), k))
        .filter(|&(d, k)| d <= if k.len() >= 4 { 2.max(k.len() / 3) } else { 1 } && d < k.len().max(name.len()))
        .min()
        .map(|(_, k)| k)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
