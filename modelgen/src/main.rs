//! The `modelgen` command line: check, show, emit, eval and stats of a layout.
//! Without a LAYOUT argument every command uses the built-in default, the
//! paper's upper-limb robot. Exit status: 0 on success, 1 on an invalid layout
//! or invalid arguments.

mod cli;

fn main() {
    std::process::exit(cli::run());
}
