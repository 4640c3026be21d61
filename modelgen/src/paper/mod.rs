//! The paper's printed appendix and its errata (see [`errata()`]).

pub mod errata;
mod formula;

pub use errata::{errata, Entry, Errata, FormPair, APPENDIX};
