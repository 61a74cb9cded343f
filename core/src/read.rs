//! The one way the tool reads a file from outside: regular files only (never a FIFO, a device
//! or a directory, which could hang or never end), at most a given number of bytes, checked
//! before reading and while reading (a file may grow between the two).

use crate::{Error, Result};
use std::io::Read;
use std::path::Path;

/// The extension of `path`, lowercased, which names a file's type wherever the tool reads or
/// writes one (`.GLB` is a `.glb`); `None` without one, or where it is not Unicode.
pub fn extension_lowercase(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

/// The largest technique file accepted.
pub const MAX_TECHNIQUE_FILE: u64 = 1 << 20;

/// Reads all of `path`, which must be a regular file (a symbolic link to one is followed) of at
/// most `max` bytes. `what` names the kind of file in messages, e.g. "technique file".
pub fn read_bounded(path: &Path, max: u64, what: &'static str) -> Result<Vec<u8>> {
    let read_err = |source: std::io::Error| Error::Read {
        path: path.to_path_buf(),
        source,
    };
    let meta = std::fs::metadata(path).map_err(read_err)?;
    if !meta.is_file() {
        return Err(Error::NotARegularFile {
            path: path.to_path_buf(),
            what,
        });
    }
    let too_big = |size: u64| Error::FileTooLarge {
        path: path.to_path_buf(),
        what,
        size,
        max,
    };
    if meta.len() > max {
        return Err(too_big(meta.len()));
    }
    let file = std::fs::File::open(path).map_err(read_err)?;
    let mut bytes = Vec::new();
    bytes
        .try_reserve_exact(usize::try_from(meta.len()).unwrap_or(usize::MAX))
        .map_err(|_| Error::OutOfMemory {
            what: format!("reading '{}'", path.display()),
            mb: meta.len().div_ceil(1_000_000),
        })?;
    file.take(max + 1)
        .read_to_end(&mut bytes)
        .map_err(read_err)?;
    if bytes.len() as u64 > max {
        return Err(too_big(bytes.len() as u64));
    }
    Ok(bytes)
}

/// As [`read_bounded`], as UTF-8 text.
pub fn read_text_bounded(path: &Path, max: u64, what: &'static str) -> Result<String> {
    let bytes = read_bounded(path, max, what)?;
    String::from_utf8(bytes).map_err(|_| Error::Read {
        path: path.to_path_buf(),
        source: std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("the {what} is not UTF-8 text"),
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_small_regular_files_and_refuses_the_rest() {
        let dir = tempfile::tempdir().unwrap();
        let ok = dir.path().join("t.toml");
        std::fs::write(&ok, b"name = 'x'").unwrap();
        assert_eq!(read_bounded(&ok, 100, "file").unwrap(), b"name = 'x'");
        let err = read_bounded(&ok, 4, "technique file")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("t.toml") && err.contains("at most 4 bytes"),
            "{err}"
        );
        let err = read_bounded(dir.path(), 100, "technique file")
            .unwrap_err()
            .to_string();
        assert!(err.contains("not a regular file"), "{err}");
        let missing = read_bounded(&dir.path().join("none"), 100, "file").unwrap_err();
        assert!(!missing.is_usage());
        let bad = dir.path().join("b.toml");
        std::fs::write(&bad, [0xff, 0xfe]).unwrap();
        assert!(
            read_text_bounded(&bad, 100, "technique file")
                .unwrap_err()
                .to_string()
                .contains("UTF-8")
        );
    }

    #[cfg(unix)]
    #[test]
    fn devices_and_fifos_are_refused_without_reading() {
        for dev in ["/dev/zero", "/dev/urandom"] {
            let err = read_bounded(Path::new(dev), 1 << 20, "technique file").unwrap_err();
            assert!(err.to_string().contains("not a regular file"), "{err}");
        }
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if made.is_ok_and(|s| s.success()) {
            let err = read_bounded(&fifo, 100, "technique file").unwrap_err();
            assert!(err.to_string().contains("not a regular file"), "{err}");
        }
    }
}
