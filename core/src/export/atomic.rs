//! Atomic file writes: the data goes to a temporary file beside the target, is flushed and
//! synced, and only then renamed over the target. On any failure the temporary file is removed,
//! so no partial file is ever left and a file already at the path is untouched.

use crate::{Error, Result};
use std::fs::File;
use std::io;
use std::path::Path;

/// Writes `path` atomically with `write`, which gets the open temporary file.
///
/// The new file takes the permissions of the file it replaces, or `rw-r--r--` if there was none
/// (temporary files are created private).
pub fn write_atomic<F>(path: &Path, write: F) -> Result<()>
where
    F: FnOnce(&mut File) -> io::Result<()>,
{
    let io_err = |source: io::Error| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    if path.is_dir() {
        return Err(io_err(io::Error::new(
            io::ErrorKind::IsADirectory,
            "it is a directory",
        )));
    }
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(io_err(io::Error::new(
            io::ErrorKind::NotFound,
            format!(
                "No such file or directory: the folder '{}' does not exist",
                dir.display()
            ),
        )));
    }
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
    let prefix = format!(".{}.", name.as_deref().unwrap_or("export"));
    let mut tmp = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(".tmp")
        .tempfile_in(dir)
        .map_err(|e| io_err(plain(e)))?;
    write(tmp.as_file_mut()).map_err(io_err)?;
    tmp.as_file().sync_all().map_err(io_err)?;
    set_permissions(path, tmp.as_file()).map_err(io_err)?;
    tmp.persist(path).map_err(|e| io_err(e.error))?;
    Ok(())
}

/// The operating system's own error without the temporary path tempfile adds to it: the user
/// asked for `path`, not for the temporary beside it.
fn plain(e: io::Error) -> io::Error {
    e.raw_os_error()
        .map(io::Error::from_raw_os_error)
        .unwrap_or(e)
}

#[cfg(unix)]
fn set_permissions(target: &Path, file: &File) -> io::Result<()> {
    use std::os::unix::fs::PermissionsExt;
    let perms = match std::fs::metadata(target) {
        Ok(meta) => meta.permissions(),
        Err(_) => std::fs::Permissions::from_mode(0o644),
    };
    file.set_permissions(perms)
}

#[cfg(not(unix))]
fn set_permissions(_target: &Path, _file: &File) -> io::Result<()> {
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn leftovers(dir: &Path) -> Vec<String> {
        std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".tmp"))
            .collect()
    }

    #[test]
    fn writes_and_replaces() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.txt");
        write_atomic(&path, |f| f.write_all(b"one")).unwrap();
        write_atomic(&path, |f| f.write_all(b"two")).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"two");
        assert!(leftovers(dir.path()).is_empty());
    }

    #[test]
    fn failure_leaves_the_old_file_and_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.txt");
        std::fs::write(&path, b"keep me").unwrap();
        let err = write_atomic(&path, |f| {
            f.write_all(b"partial")?;
            Err(io::Error::other("encoder gave up"))
        })
        .unwrap_err();
        assert!(err.to_string().contains("encoder gave up"), "{err}");
        assert_eq!(std::fs::read(&path).unwrap(), b"keep me");
        assert!(leftovers(dir.path()).is_empty());
    }

    #[test]
    fn missing_directory_is_an_io_error_naming_the_path() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("no/such/dir/out.png");
        let err = write_atomic(&path, |f| f.write_all(b"x")).unwrap_err();
        assert!(!err.is_usage());
        let msg = err.to_string();
        assert!(
            msg.contains("no/such/dir/out.png") && !msg.contains(".out.png."),
            "{msg}"
        );
    }

    #[test]
    fn a_directory_is_not_overwritten() {
        let dir = tempfile::tempdir().unwrap();
        let err = write_atomic(dir.path(), |f| f.write_all(b"x")).unwrap_err();
        assert!(err.to_string().contains("directory"), "{err}");
        assert!(dir.path().is_dir());
    }
}
