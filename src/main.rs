//! The `terminator-explorer` binary: with no command it opens the explorer window; `export`,
//! `figure` and `techniques` work headless. Built for the browser (`scripts/build-web.sh`), it
//! starts the same window on the page's canvas.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    // Ctrl-C or SIGTERM during a long export removes the unfinished temporary file and exits
    // with 130 or 143; a file past `ulimit -f` fails with one line instead of killing the
    // process. The window closes through eframe as before; a Ctrl-C to it just exits. Where
    // the watcher cannot start (no memory for its thread), nothing is said: a temporary an
    // interrupted write leaves is removed by the next write into its folder.
    let _ = terminator_core::export::atomic::install_cleanup_on_signals();
    terminator_explorer::main_with_args(std::env::args_os())
}

#[cfg(target_arch = "wasm32")]
fn main() {
    terminator_explorer::web::start();
}
