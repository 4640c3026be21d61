//! The `modelgen` command line over a layout: `check`, `show`, `emit`, `eval`,
//! `stats`, `doc`, `errata` (the paper's appendix, no layout), `simulate`,
//! `synth` (writes a layout) and `urdf`. Without a LAYOUT argument every
//! command that takes one uses the built-in default, the paper's upper-limb
//! robot. Exit status: 0 on success, 1 on an invalid layout
//! or invalid arguments.

mod cli;

fn main() {
    std::process::exit(cli::run());
}
