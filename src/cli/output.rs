//! What the command line prints. Results go to standard output: code and tables as they are,
//! the "wrote …" lines as one clean line each. Notes and errors go to standard error, each one
//! line ([`message_line`]): whatever a file, a path or an option held, no control character,
//! escape sequence or direction override reaches the terminal, and no value prints at more
//! than a readable excerpt.
//!
//! A closed pipe (`| head`) ends the output quietly, as other Unix tools do; any other failure
//! to write (a full disk behind `> file`) is an error, exit 1.

use std::io::{ErrorKind, Write};
use terminator_core::Error;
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

/// Writes a note to standard error: "note: " and one line.
pub fn note(line: &str) {
    eprintln!("note: {}", message_line(line));
}

/// Writes an error to standard error: "error: " and one line.
pub fn error(message: &str) {
    eprintln!("error: {}", message_line(message));
}
