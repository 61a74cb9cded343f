//! What the command line prints. Results go to standard output: code and tables as they are,
//! the "wrote …" lines as one clean line each. Notes and errors go to standard error, each one
//! line ([`message_line`]): whatever a file, a path or an option held, no control character,
//! escape sequence or direction override reaches the terminal, and no value prints at more
//! than a readable excerpt.
//!
//! A closed pipe (`| head`) ends the output quietly, as other Unix tools do; any other failure
//! to write (a full disk behind `> file`) is an error, exit 1.

use std::io::{ErrorKind, Write};
use std::path::Path;
use terminator_core::Error;
use terminator_core::export::Output;
use terminator_core::text::message_line;

/// Writes `text` to standard output as it is (code, tables, listings).
pub fn say(text: &str) -> Result<(), Error> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != ErrorKind::BrokenPipe => Err(Error::WriteStdout(e)),
        _ => Ok(()),
    }
}

/// Writes one message line to standard output (a "wrote …" line).
pub fn say_line(line: &str) -> Result<(), Error> {
    say(&format!("{}\n", message_line(line)))
}

/// Writes the file at `path` with `write`, says `line` of what it returned, and only then swaps
/// the file in: where the line cannot be written (standard output on a full disk), the error
/// is exit 1 and the file the path held is left as it was, never replaced by one the user was
/// not told of.
pub fn write_then_say<T>(
    path: &Path,
    write: impl FnOnce(&mut Output) -> Result<T, Error>,
    line: impl FnOnce(&T) -> String,
) -> Result<T, Error> {
    let mut out = Output::staged(path);
    let made = write(&mut out)?;
    say_line(&line(&made))?;
    out.commit()?;
    Ok(made)
}

/// Writes a note to standard error: "note: " and one line.
pub fn note(line: &str) {
    to_stderr(&format!("note: {}", message_line(line)));
}

/// Writes an error to standard error: "error: " and one line.
pub fn error(message: &str) {
    to_stderr(&format!("error: {}", message_line(message)));
}

/// Writes `line` and a newline to standard error. Where that fails (standard error on a full
/// disk or closed) there is nowhere left to say so: the line is dropped and the exit code
/// still tells (`eprintln!` would panic, and turn a 2 into a 101).
pub fn to_stderr(line: &str) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "{line}").and_then(|()| err.flush());
}
