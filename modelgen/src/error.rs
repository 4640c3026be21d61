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
    #[error("{site}: duplicate {what} `{name}`, already defined at line {first_line}\n  hint: {}", duplicate_hint(.what))]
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
    /// Two names of the layout give one name in an output (a URDF link or
    /// joint), or one gives the name of a built-in element such as `base_link`.
    #[error("{site}: `{name}` gives the {emitted}, which {other} also gives\n  hint: rename one of them; see the name policy in docs/layout.md")]
    NameClash {
        /// Where the later of the two names is.
        site: Site,
        /// The name as written.
        name: String,
        /// What it gives, e.g. "URDF link `body_A`".
        emitted: String,
        /// What else gives it, e.g. "the point at line 7" or "the ground (built in)".
        other: String,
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
    /// A module or branch names as its `parent` a point it defines itself.
    #[error("{site}: `{name}` is a point of this {what} itself, so it cannot hang from it\n  hint: name as `parent` a point on the body it is mounted on, defined above it (e.g. the fixed point at the end of the trunk)")]
    ParentIsSelf {
        /// Where the `parent` key is.
        site: Site,
        /// What names it (`module`, `branch`).
        what: &'static str,
        /// The point as written.
        name: String,
    },
    /// A module or branch hangs from a point that is defined further down,
    /// so the body it would hang from does not exist yet.
    #[error("{site}: the parent point `{name}` is defined later, at `{defined_at}` (line {line}); a module or branch hangs only from a point defined above it\n  hint: {hint}")]
    ParentDefinedLater {
        /// Where the `parent` key is.
        site: Site,
        /// The point as written.
        name: String,
        /// The key path of its definition.
        defined_at: String,
        /// The line of its definition.
        line: usize,
        /// How to reorder.
        hint: String,
    },
    /// Modules or branches hang from each other in a loop, which no tree does.
    #[error("{site}: the parents form a cycle: {cycle}\n  hint: a layout is a tree growing from the ground: let one of them hang from a point that does not depend on the others (e.g. the trunk's)")]
    ParentCycle {
        /// Where the first `parent` key of the loop is.
        site: Site,
        /// The loop, e.g. `chain[1] → chain[3] → chain[2] → chain[1]`.
        cycle: String,
    },
    /// A limb under `limbs:` that no entry of `branches:` instances.
    #[error("{site}: the limb `{name}` is not used by any branch\n  hint: add `branches: [{{ limb: {name}, parent: <point>, suffix: _r }}]`, or remove the limb")]
    UnusedLimb {
        /// Where the limb is defined.
        site: Site,
        /// Its name.
        name: String,
    },
    /// The `grasp:` friction coefficient range is reversed: μ_min > μ_max.
    #[error("{site}: expected the friction coefficient range [min, max] with min ≤ max, found min {min} > max {max}{size}\n  hint: write the smaller coefficient first, e.g. `mu: [0.3, 0.6]`")]
    FrictionRange {
        /// Where the range is.
        site: Site,
        /// The first entry's value.
        min: f64,
        /// The second entry's value.
        max: f64,
        /// ` for size `…`` when a preset's values are reversed, else empty.
        size: String,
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
    /// The layout file is larger than [`Limits::max_file_bytes`](crate::Limits::max_file_bytes).
    #[error("{file}: the layout file is {bytes} bytes, over the limit of {limit} bytes\n  hint: a layout is a few KB; if this one is meant to be this large, raise `Limits::max_file_bytes` (`Builder::limits`; the macro and the CLI use the defaults)")]
    FileTooLarge {
        /// The file as the user named it.
        file: String,
        /// Its size (at least; reading stops past the limit).
        bytes: u64,
        /// The limit.
        limit: usize,
    },
    /// The YAML document, with its aliases (`*name`) expanded, has more nodes
    /// than [`Limits::max_yaml_nodes`](crate::Limits::max_yaml_nodes): an alias bomb.
    #[error("{site}: the YAML expands to more than {limit} nodes once its aliases (`*name`) are expanded\n  hint: write repeated values out instead of nesting aliases, or raise `Limits::max_yaml_nodes` (`Builder::limits`; the macro and the CLI use the defaults)")]
    YamlTooLarge {
        /// Where the expansion passes the limit.
        site: Site,
        /// The limit.
        limit: usize,
    },
    /// The chain has more module instances than [`Limits::max_modules`](crate::Limits::max_modules).
    #[error("{site}: the chain has {count} modules, over the limit of {limit}\n  hint: split the robot into smaller layouts, or raise `Limits::max_modules` (`Builder::limits`; the macro and the CLI use the defaults)")]
    TooManyModules {
        /// Where the chain is.
        site: Site,
        /// How many modules it has.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// A list or mapping other than the chain has more entries than
    /// [`Limits::max_entries`](crate::Limits::max_entries).
    #[error("{site}: {count} {what}, over the limit of {limit}\n  hint: remove entries the model does not use, or raise `Limits::max_entries` (`Builder::limits`; the macro and the CLI use the defaults)")]
    TooManyEntries {
        /// Where the list or mapping is.
        site: Site,
        /// What it lists (parameters, points, …).
        what: &'static str,
        /// How many entries it has.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// The derived model needs more expression nodes than
    /// [`Limits::max_nodes`](crate::Limits::max_nodes), by an estimate made
    /// before deriving or by the count after.
    #[error("{file}: the model needs {}{nodes} expression nodes{}, over the limit of {limit}\n  hint: shorten the chain or drop mass data it does not need, or raise `Limits::max_nodes` (`Builder::limits`; the macro and the CLI use the defaults)", if *.estimated { "about " } else { "" }, if *.estimated { " (estimated before deriving)" } else { "" })]
    TooManyNodes {
        /// The layout file.
        file: String,
        /// The node count, or its estimate.
        nodes: usize,
        /// Whether `nodes` is the estimate made before deriving.
        estimated: bool,
        /// The limit.
        limit: usize,
    },
    /// A simulation would do more work than a [`Limits`](crate::Limits)
    /// field allows (integrator steps, written samples, output bytes);
    /// checked before it starts.
    #[error("{file}: the simulation needs {count} {what}, over the limit of {limit}\n  hint: shorten the exercise or lower its rates, or raise `Limits::{field}`")]
    TooMuchWork {
        /// The exercise file.
        file: String,
        /// What is counted ("integrator steps", …).
        what: &'static str,
        /// How many the exercise needs.
        count: u64,
        /// The limit.
        limit: usize,
        /// The `Limits` field that sets it.
        field: &'static str,
    },
    /// A number computed from the input is NaN or infinite (an overflowed
    /// position, a division by a zero parameter): `quantity` names it and
    /// `cause` the inputs it came from.
    #[error("{quantity} is {value}{at}\n  hint: {cause}")]
    NonFinite {
        /// The quantity, e.g. "`mass_matrix[0][1]`".
        quantity: String,
        /// Its value (NaN, inf or -inf).
        value: f64,
        /// Where or when, e.g. " at t = 0.120 s" (may be empty).
        at: String,
        /// The inputs it came from and what to check.
        cause: String,
    },
    /// A size preset to fold (`Builder::fold_parameters`, the macro's `fold`,
    /// the CLI's `--fold`) that the layout does not define.
    #[error("{file}: no size preset `{name}` to fold; the layout defines: {known}\n  hint: {hint}")]
    UnknownFold {
        /// The layout file.
        file: String,
        /// The preset asked for.
        name: String,
        /// The presets the layout defines.
        known: String,
        /// A suggestion.
        hint: String,
    },
    /// A floating-point type other than `f64` or `f32` (`emit --scalar`,
    /// `model!(…, scalar = …)`).
    #[error("scalar must be `f64` or `f32`, found `{found}`\n  hint: write `f32` for a single-precision FPU (Cortex-M4F/M7), `f64` otherwise")]
    UnknownScalar {
        /// What was asked for.
        found: String,
    },
    /// A function to emit (`Builder::functions`, the macro's `functions`, the
    /// CLI's `--functions`) that the layout's module does not have.
    #[error("{file}: the emitted module has no function `{name}`; it has: {known}\n  hint: {hint}")]
    UnknownFunction {
        /// The layout file.
        file: String,
        /// The name asked for.
        name: String,
        /// The functions the module can have, comma-separated.
        known: String,
        /// A suggestion.
        hint: String,
    },
    /// Fused multiply–adds asked for in a `no_std` module
    /// (`EmitOptions::fma` with `EmitOptions::no_std`): `f64::mul_add` is a
    /// `std` method.
    #[error("{file}: fused multiply-adds need `std` (`f64::mul_add`), but the module is `no_std`\n  hint: drop `fma` for the embedded build, or build with `std`")]
    FmaNeedsStd {
        /// The layout file.
        file: String,
    },
    /// A side named neither `left` nor `right` (CLI `--side`, `model!(…, side = …)`).
    #[error("side must be `left` or `right`, found `{found}`\n  hint: write `left` to build the mirror image of a layout written for the right arm")]
    UnknownSide {
        /// What was given.
        found: String,
    },
    /// An identified parameter file (`--identified`, `Builder::identified`,
    /// `model!(…, identified = …)`) could not be read.
    #[error("{file}: cannot read the identified parameters: {source}\n  hint: check the path; build.rs and macro paths are relative to CARGO_MANIFEST_DIR")]
    IdentifiedRead {
        /// The path as given.
        file: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// An identified parameter file is larger than [`Limits::max_file_bytes`](crate::Limits::max_file_bytes).
    #[error("{file}: the identified parameter file is over the limit of {limit} bytes\n  hint: such a file is a few KB: check that it is the one `modelgen identify` wrote")]
    IdentifiedTooLarge {
        /// The file as the user named it.
        file: String,
        /// The limit.
        limit: usize,
    },
    /// An identified file was made for another layout (its `identified.layout`).
    #[error("{site}: the parameters were identified for layout `{found}`, but `{layout_file}` is layout `{layout}`\n  hint: pass the layout the identification used, or identify `{layout}` itself")]
    IdentifiedLayout {
        /// Where the file names its layout.
        site: Site,
        /// The layout name in the file.
        found: String,
        /// The name of the layout it is applied to.
        layout: String,
        /// That layout's file.
        layout_file: String,
    },
    /// An identified file was made for the other arm (its `identified.side`).
    #[error("{site}: the parameters were identified on the {found} arm, but this build is the {building} arm\n  hint: build the {found} arm (`--side {found}`, `side = \"{found}\"`), or identify the {building} arm: a patient's two arms are not mirror images")]
    IdentifiedSide {
        /// Where the file names its side.
        site: Site,
        /// The side in the file.
        found: &'static str,
        /// The side being built.
        building: &'static str,
    },
    /// An identified file applied to a layout whose other size preset is folded
    /// (`--fold`): the identified values hold at the identified size's lengths.
    #[error("{site}: the parameters were identified at size `{size}`, but size `{fold}` is folded\n  hint: fold `{size}` (`--fold {size}`), or fold nothing")]
    IdentifiedFoldSize {
        /// Where the file names its size.
        site: Site,
        /// The size in the file.
        size: String,
        /// The size folded.
        fold: String,
    },
    /// An entry of an identified file names a fixed joint, which creates no
    /// moving body and has no friction.
    #[error("{site}: `{joint}` is a fixed joint: its body is welded to `{root}`'s and has no friction of its own\n  hint: put its mass into the entry of `{root}` (a body entry is a whole rigid group), or remove the entry")]
    IdentifiedFixedJoint {
        /// Where the entry names the joint.
        site: Site,
        /// The fixed joint.
        joint: String,
        /// The joint whose moving body it is welded to (`ground` for the ground).
        root: String,
    },
    /// An identified file gives friction for a joint that has none in the layout.
    #[error("{site}: joint `{joint}` has no friction in the layout, so there is nothing to replace\n  hint: remove the entry, or give the joint's module a `friction:` block in the layout")]
    IdentifiedNoFriction {
        /// Where the entry names the joint.
        site: Site,
        /// The joint.
        joint: String,
    },
    /// An identified file gives a motor for a joint that has none in the layout.
    #[error("{site}: joint `{joint}` has no motor in the layout, so there is nothing to replace\n  hint: remove the entry, or give the joint's module a `motor:` block in the layout")]
    IdentifiedNoMotor {
        /// Where the entry names the joint.
        site: Site,
        /// The joint.
        joint: String,
    },
    /// An identified file gives skin friction for a point with no contact in the layout.
    #[error("{site}: point `{point}` has no skin contact in the layout, so there is nothing to replace\n  hint: remove the entry, or add `- {{ point: {point} }}` to the layout's `contacts:`")]
    IdentifiedNoContact {
        /// Where the entry names the point.
        site: Site,
        /// The point.
        point: String,
    },
    /// An identified file lacks an entry the layout needs: a moving body, a
    /// joint with friction or a skin contact.
    #[error("{site}: no entry for the {what} `{name}` of the layout\n  hint: {hint}")]
    IdentifiedMissing {
        /// Where the list is.
        site: Site,
        /// What is missing ("moving body", …).
        what: &'static str,
        /// Its name.
        name: String,
        /// The entry to add.
        hint: String,
    },
    /// An identified file with `only: patient` lists friction, which only the
    /// robot has.
    #[error("{site}: `only: patient` identifies no friction, but `{key}` has entries\n  hint: remove the `{key}` entries, or write `only: all` if the friction was identified too")]
    IdentifiedFrictionForPatient {
        /// Where the first entry is.
        site: Site,
        /// The list (`joint_friction` or `skin_friction`).
        key: &'static str,
    },
    /// A URDF file (read by extension, `.urdf`) cannot be imported: see
    /// [`ImportError`](crate::urdf_import::ImportError) for each cause.
    #[error(transparent)]
    Urdf(#[from] crate::urdf_import::ImportError),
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
            | Error::NameClash { site, .. }
            | Error::Unknown { site, .. }
            | Error::ParentIsSelf { site, .. }
            | Error::ParentDefinedLater { site, .. }
            | Error::ParentCycle { site, .. }
            | Error::UnusedLimb { site, .. }
            | Error::FrictionRange { site, .. }
            | Error::NoCoordinate { site }
            | Error::Unsupported { site, .. }
            | Error::YamlTooLarge { site, .. }
            | Error::TooManyModules { site, .. }
            | Error::TooManyEntries { site, .. }
            | Error::IdentifiedLayout { site, .. }
            | Error::IdentifiedSide { site, .. }
            | Error::IdentifiedFoldSize { site, .. }
            | Error::IdentifiedFixedJoint { site, .. }
            | Error::IdentifiedNoFriction { site, .. }
            | Error::IdentifiedNoMotor { site, .. }
            | Error::IdentifiedNoContact { site, .. }
            | Error::IdentifiedMissing { site, .. }
            | Error::IdentifiedFrictionForPatient { site, .. } => Some(site),
            Error::Urdf(e) => Some(e.site()),
            Error::Read { .. }
            | Error::Write { .. }
            | Error::FileTooLarge { .. }
            | Error::TooManyNodes { .. }
            | Error::TooMuchWork { .. }
            | Error::NonFinite { .. }
            | Error::UnknownFold { .. }
            | Error::UnknownScalar { .. }
            | Error::UnknownFunction { .. }
            | Error::FmaNeedsStd { .. }
            | Error::UnknownSide { .. }
            | Error::IdentifiedRead { .. }
            | Error::IdentifiedTooLarge { .. } => None,
        }
    }
}

fn duplicate_hint(what: &str) -> String {
    if what == "key" {
        "a mapping lists each key once: remove one of the two, or merge them".into()
    } else {
        format!("give each {what} its own name")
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

/// Edit distance counting an exchange of two neighbouring characters as one
/// edit (`pni` → `pin`), as typos go (optimal string alignment).
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    // Three rows: i - 2, i - 1 and i.
    let mut before: Vec<usize> = vec![0; b.len() + 1];
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for i in 1..=a.len() {
        let mut row = vec![i; b.len() + 1];
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            row[j] = (prev[j - 1] + cost).min(prev[j] + 1).min(row[j - 1] + 1);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                row[j] = row[j].min(before[j - 2] + 1);
            }
        }
        before = std::mem::replace(&mut prev, row);
    }
    prev[b.len()]
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_close_names() {
        assert_eq!(edit_distance("pni", "pin"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(closest("pni", ["pin", "fixed"]), Some("pin"));
        assert_eq!(closest("chian", ["name", "chain"]), Some("chain"));
        assert_eq!(closest("zzz", ["pin", "fixed"]), None);
    }
}
