//! The `terminator-explorer` binary: with no command it opens the explorer window; `export`,
//! `figure` and `techniques` work headless.

fn main() -> std::process::ExitCode {
    terminator_explorer::main_with_args(std::env::args_os())
}
