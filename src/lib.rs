//! terminator-explorer: the explorer window and the command line, over `terminator-core`.

pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
mod house;
#[cfg(target_arch = "wasm32")]
pub mod web;

#[cfg(not(target_arch = "wasm32"))]
use std::ffi::OsString;
#[cfg(not(target_arch = "wasm32"))]
use std::process::ExitCode;

/// Parses the arguments and runs a command, or opens the window when there is none.
#[cfg(not(target_arch = "wasm32"))]
pub fn main_with_args<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    match cli::parse(args) {
        cli::Parsed::Exit(code) => code,
        cli::Parsed::Run(Some(command)) => cli::run(*command),
        cli::Parsed::Run(None) => match app::run_window() {
            Ok(()) => ExitCode::SUCCESS,
            Err(msg) => {
                cli::output::error(&msg);
                ExitCode::from(1)
            }
        },
    }
}
