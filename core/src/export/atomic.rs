//! Atomic file writes: the data goes to a temporary file beside the target, is flushed and
//! synced, and only then renamed over the target. On any failure the temporary file is removed,
//! so no partial file is ever left and a file already at the path is untouched.
//!
//! The temporaries being written are listed process-wide, so that
//! [`install_cleanup_on_signals`] can remove them when Ctrl-C or SIGTERM stops a long export.
//! An output path that is a symbolic link is written through: the file it points to is replaced
//! (atomically, beside it) and the link stays a link. Every error names the path asked for,
//! never the temporary.

use crate::{Error, Result};
use std::fs::File;
use std::io;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard, PoisonError};

/// Writes `path` atomically with `write`, which gets the open temporary file.
///
/// The new file takes the permissions of the file it replaces, or those the user's umask gives
/// a new file (`rw-r--r--` under the usual 022; temporaries stay private while written). When
/// `path` is a symbolic link, the file it points to is written instead; a link to a missing
/// file is refused, and so is anything that is not a regular file (a FIFO, a device, a
/// socket) or a stream such as `/dev/stdout`: it is never replaced by a file.
pub fn write_atomic<F>(path: &Path, write: F) -> Result<()>
where
    F: FnOnce(&mut File) -> io::Result<()>,
{
    let mut staged = Staged::default();
    staged.stage(path, write)?;
    staged.commit()
}

/// Files written beside their targets, whole and synced, and not yet swapped in: the first
/// half of [`write_atomic`], for a caller that must do something between the two halves (say
/// what it wrote, and keep the old file if it cannot) or swap several files in at once (a
/// handout). Dropped without [`Staged::commit`], every temporary is removed and no target is
/// touched.
#[derive(Default)]
pub struct Staged {
    /// Each temporary with the file it replaces.
    files: Vec<(Temporary, PathBuf)>,
}

impl std::fmt::Debug for Staged {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.paths()).finish()
    }
}

impl Staged {
    /// Writes the file for `path` with `write` into a temporary beside it, with every check
    /// of [`write_atomic`] made first; the target is not touched until [`Staged::commit`].
    pub fn stage<F>(&mut self, path: &Path, write: F) -> Result<()>
    where
        F: FnOnce(&mut File) -> io::Result<()>,
    {
        let io_err = |source: io::Error| Error::Io {
            path: path.to_path_buf(),
            source,
        };
        let (target, dir) = check_target(path).map_err(io_err)?;
        clean_stale(&dir);
        let name = target.file_name().map(|n| n.to_string_lossy().into_owned());
        let mut tmp =
            Temporary::create(&dir, name.as_deref().unwrap_or("export"), path).map_err(io_err)?;
        write(tmp.file()).map_err(io_err)?;
        tmp.file().sync_all().map_err(io_err)?;
        let fresh = tmp.fresh.clone();
        set_permissions(&target, tmp.file(), fresh).map_err(io_err)?;
        self.files.push((tmp, target));
        Ok(())
    }

    /// Renames every temporary over its target, in the order staged. A rename needs no space,
    /// so once the files are staged only the file system itself (an I/O error, a folder
    /// made in a file's place meanwhile) can stop one; then the files already renamed are put
    /// back as they were. For that, with more than one file, each existing target is first
    /// kept under a second name (a hard link, or a copy where the file system has no links);
    /// where one cannot be kept, nothing is replaced. The error names the first target that
    /// could not be written.
    pub fn commit(self) -> Result<()> {
        let several = self.files.len() > 1;
        // Each target: whether a file was there before, and where it is kept meanwhile.
        let mut kept: Vec<(bool, Option<PathBuf>)> = Vec::with_capacity(self.files.len());
        for (tmp, target) in &self.files {
            let existed = target.is_file();
            if !(several && existed) {
                kept.push((existed, None));
                continue;
            }
            match keep(target) {
                Ok(old) => kept.push((existed, Some(old))),
                Err(source) => {
                    for old in kept.iter().filter_map(|(_, k)| k.as_ref()) {
                        let _ = std::fs::remove_file(old);
                    }
                    return Err(Error::Io {
                        path: tmp.shown.clone(),
                        source: io::Error::new(
                            source.kind(),
                            format!(
                                "the earlier file could not be kept beside it while the others \
                                 are swapped in ({source}), so nothing was replaced"
                            ),
                        ),
                    });
                }
            }
        }
        let mut renamed = 0;
        let mut failed = None;
        let mut files = self.files.into_iter();
        let mut targets = Vec::new();
        for (tmp, target) in files.by_ref() {
            let shown = tmp.shown.clone();
            if let Err(source) = tmp.persist(&target) {
                failed = Some(Error::Io {
                    path: shown,
                    source,
                });
                break;
            }
            targets.push(target);
            renamed += 1;
        }
        // The temporaries not renamed are removed as they drop.
        drop(files.collect::<Vec<_>>());
        for (k, (existed, old)) in kept.iter().enumerate().rev() {
            let _ = match (&failed, old) {
                (Some(_), Some(old)) if k < renamed => std::fs::rename(old, &targets[k]),
                (Some(_), None) if k < renamed && !existed => std::fs::remove_file(&targets[k]),
                (_, Some(old)) => std::fs::remove_file(old),
                _ => Ok(()),
            };
        }
        failed.map_or(Ok(()), Err)
    }

    /// The paths staged, as the caller gave them.
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.files.iter().map(|(tmp, _)| tmp.shown.as_path())
    }
}

/// Keeps the file at `target` under a second name beside it, named as a temporary so that a
/// crash leaves nothing [`clean_stale`] would not remove: a hard link (no copy), or a copy
/// where the file system cannot link.
fn keep(target: &Path) -> io::Result<PathBuf> {
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = target
        .file_name()
        .map_or_else(|| "export".into(), |n| n.to_string_lossy().into_owned());
    let kept = dir.join(temporary_name(&name, &random_suffix()));
    if std::fs::hard_link(target, &kept).is_ok() {
        return Ok(kept);
    }
    match std::fs::copy(target, &kept) {
        Ok(_) => Ok(kept),
        Err(e) => {
            let _ = std::fs::remove_file(&kept);
            Err(e)
        }
    }
}

/// Checks that `path` may be replaced by a file and returns the file to replace (through any
/// symbolic link) and the folder it is in.
fn check_target(path: &Path) -> io::Result<(PathBuf, PathBuf)> {
    refuse_streams(path)?;
    let target = resolve_link(path)?;
    if target.is_dir() {
        return Err(io::Error::new(
            io::ErrorKind::IsADirectory,
            "it is a directory",
        ));
    }
    if std::fs::metadata(&target).is_ok_and(|m| !m.is_file()) {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            "it is not a regular file (a FIFO, device or socket), and only files are written",
        ));
    }
    refuse_unwritable(&target)?;
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    check_folder(&dir)?;
    Ok((target, dir))
}

/// Refuses to replace a file this process may not write: the rename would go through (it
/// needs only the folder's permission), but a file someone made read-only is one they meant
/// to keep, as `cp` and editors treat it. Opening it for writing, without truncating, asks the
/// system the same question they do (so a superuser may still replace it).
fn refuse_unwritable(target: &Path) -> io::Result<()> {
    if !target.is_file() {
        return Ok(());
    }
    match std::fs::OpenOptions::new().write(true).open(target) {
        Err(e) if e.kind() == io::ErrorKind::PermissionDenied => Err(io::Error::new(
            io::ErrorKind::PermissionDenied,
            "the file is read-only (permission denied), so it was left as it is",
        )),
        _ => Ok(()),
    }
}

/// Refuses a path that is, or links through, a stream rather than a file: `/dev/stdout` and
/// its kin, `/dev/fd/N` or `/proc/…/fd/N`. Writing beside such a link and renaming would
/// replace whatever file the shell had opened (`>> log` would lose the log).
fn refuse_streams(path: &Path) -> io::Result<()> {
    let stream = |p: &Path| {
        let s = p.to_string_lossy();
        s.starts_with("/dev/fd/")
            || matches!(
                &*s,
                "/dev/stdout" | "/dev/stderr" | "/dev/stdin" | "/dev/fd"
            )
            || (s.starts_with("/proc/") && s.contains("/fd/"))
    };
    let mut hop = path.to_path_buf();
    for _ in 0..40 {
        if stream(&hop) {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                "it is a stream (standard output or an open descriptor), not a file: give a \
                 file's path",
            ));
        }
        let Ok(to) = std::fs::read_link(&hop) else {
            return Ok(());
        };
        hop = match hop.parent() {
            Some(dir) if to.is_relative() => dir.join(to),
            _ => to,
        };
    }
    Ok(())
}

/// The file to write for `path`: `path` itself, or the file a symbolic link at `path` points to
/// (resolved fully). A link to a missing file is an error saying so.
fn resolve_link(path: &Path) -> io::Result<PathBuf> {
    let is_link = std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink());
    if !is_link {
        return Ok(path.to_path_buf());
    }
    std::fs::canonicalize(path).map_err(|e| {
        if e.kind() != io::ErrorKind::NotFound {
            return e;
        }
        let to = std::fs::read_link(path)
            .map(|t| format!(" ('{}')", t.display()))
            .unwrap_or_default();
        io::Error::new(
            io::ErrorKind::NotFound,
            format!("it is a symbolic link to a missing file{to}"),
        )
    })
}

/// Checks that `dir` is a folder the file can go in, with a message that says what is wrong:
/// a folder that does not exist, or a file where a folder should be.
fn check_folder(dir: &Path) -> io::Result<()> {
    let missing = || {
        io::Error::new(
            io::ErrorKind::NotFound,
            format!(
                "No such file or directory: the folder '{}' does not exist",
                dir.display()
            ),
        )
    };
    let not_a_folder = |file: &Path| {
        io::Error::new(
            io::ErrorKind::NotADirectory,
            format!("'{}' is a file, not a folder", file.display()),
        )
    };
    match std::fs::metadata(dir) {
        Ok(meta) if meta.is_dir() => Ok(()),
        Ok(_) => Err(not_a_folder(dir)),
        Err(e) if e.kind() == io::ErrorKind::NotADirectory => {
            // Some folder on the way is a file: name the first one that exists.
            let file = dir
                .ancestors()
                .filter(|a| !a.as_os_str().is_empty())
                .find(|a| std::fs::metadata(a).is_ok_and(|m| !m.is_dir()));
            Err(file.map_or_else(missing, not_a_folder))
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => Err(missing()),
        Err(e) => Err(e),
    }
}

/// A temporary being written: where it is, and the path the user asked for, for the message.
struct InFlight {
    temporary: PathBuf,
    // Read by the signal handler, which only Unix has.
    #[cfg_attr(not(unix), allow(dead_code))]
    target: PathBuf,
}

/// The temporaries being written now, by any thread.
static IN_FLIGHT: Mutex<Vec<InFlight>> = Mutex::new(Vec::new());

/// The list of temporaries, locked (a panic elsewhere does not stop the clean-up).
fn in_flight() -> MutexGuard<'static, Vec<InFlight>> {
    IN_FLIGHT.lock().unwrap_or_else(PoisonError::into_inner)
}

/// A temporary file `.NAME.te-XXXXXX.tmp` (NAME cut short where the whole would pass
/// [`MAX_NAME`]), listed in [`IN_FLIGHT`] from its creation until it is renamed over the
/// target or removed, and locked (an advisory lock, which the system drops when the process
/// ends however it ends) so that a later write can tell a temporary still being written from
/// one a killed process left behind ([`clean_stale`]). Creation, renaming and removal happen
/// with the list locked, so the signal handler never sees a temporary that is not listed.
struct Temporary {
    path: PathBuf,
    file: Option<File>,
    /// The permissions the user's umask gives a new file, read off the temporary as created.
    fresh: std::fs::Permissions,
    /// The path the user asked for, which messages name.
    shown: PathBuf,
}

/// The longest file name the temporary may have: 255 bytes, what Linux, macOS and Windows
/// file systems allow.
const MAX_NAME: usize = 255;

/// What a temporary's name holds around the target's name: `.` before, `.te-XXXXXX.tmp` after.
const TEMPORARY_TAG: &str = ".te-";

/// The name of a temporary for the file `name` with the random `suffix`: the target's name
/// cut at a character boundary where the whole would pass [`MAX_NAME`] bytes.
fn temporary_name(name: &str, suffix: &str) -> String {
    let room = MAX_NAME - (1 + TEMPORARY_TAG.len() + suffix.len() + ".tmp".len());
    let mut end = name.len().min(room);
    while !name.is_char_boundary(end) {
        end -= 1;
    }
    format!(".{}{TEMPORARY_TAG}{suffix}.tmp", &name[..end])
}

/// Whether `name` is one of this tool's temporaries (as [`temporary_name`] makes them).
fn is_temporary_name(name: &str) -> bool {
    let Some(stem) = name.strip_suffix(".tmp") else {
        return false;
    };
    let Some(at) = stem.rfind(TEMPORARY_TAG) else {
        return false;
    };
    let suffix = &stem[at + TEMPORARY_TAG.len()..];
    name.starts_with('.') && suffix.len() == 6 && suffix.bytes().all(|c| c.is_ascii_alphanumeric())
}

/// How old an unlocked temporary must be before it counts as left behind: a writer locks its
/// temporary right after creating it, so only that instant is guarded.
const STALE_AFTER: std::time::Duration = std::time::Duration::from_secs(10);

/// The most entries of a folder [`clean_stale`] looks at, so that a huge folder costs a
/// write no more than that.
const STALE_SCAN: usize = 4096;

/// Removes the temporaries that an earlier run killed mid-write (`kill -9`, a power cut, an
/// allocation that aborted) left in `dir`: files of this tool's pattern that no process holds
/// locked and that are older than [`STALE_AFTER`]. Nothing else is touched, and any error
/// leaves the file where it is.
fn clean_stale(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.take(STALE_SCAN).flatten() {
        let name = entry.file_name();
        if !name.to_str().is_some_and(is_temporary_name) {
            continue;
        }
        let path = entry.path();
        let old = std::fs::symlink_metadata(&path).is_ok_and(|m| {
            m.is_file()
                && !m.permissions().readonly()
                && single_link(&m)
                && m.modified()
                    .ok()
                    .and_then(|t| t.elapsed().ok())
                    .is_some_and(|age| age > STALE_AFTER)
        });
        if !old {
            continue;
        }
        let Ok(file) = File::open(&path) else {
            continue;
        };
        if file.try_lock().is_ok() {
            let _ = std::fs::remove_file(&path);
        }
    }
}

/// Whether the file has no other name: a temporary being written has one; a kept old file
/// ([`keep`]) has two while its commit runs, and is left alone.
#[cfg(unix)]
fn single_link(m: &std::fs::Metadata) -> bool {
    std::os::unix::fs::MetadataExt::nlink(m) == 1
}

#[cfg(not(unix))]
fn single_link(_: &std::fs::Metadata) -> bool {
    true
}

impl Temporary {
    /// Creates a new private temporary in `dir` for the file `name`, listed as writing `shown`.
    fn create(dir: &Path, name: &str, shown: &Path) -> io::Result<Self> {
        let mut list = in_flight();
        let mut attempts = 0;
        loop {
            let path = dir.join(temporary_name(name, &random_suffix()));
            match open_new(&path) {
                Ok((file, fresh)) => {
                    // Where the system has no locks, a temporary is simply never taken for
                    // a stale one.
                    let _ = file.try_lock();
                    list.push(InFlight {
                        temporary: path.clone(),
                        target: shown.to_path_buf(),
                    });
                    return Ok(Self {
                        path,
                        file: Some(file),
                        fresh,
                        shown: shown.to_path_buf(),
                    });
                }
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists && attempts < 64 => {
                    attempts += 1;
                }
                Err(e) => return Err(e),
            }
        }
    }

    /// The open file.
    fn file(&mut self) -> &mut File {
        self.file
            .as_mut()
            .expect("the file is only taken by persist and drop, which consume the temporary")
    }

    /// Closes the file and renames it over `target`; on failure removes it.
    // The browser's `File` closes nothing (it has no file system), so dropping it is a no-op there.
    #[cfg_attr(target_arch = "wasm32", allow(clippy::drop_non_drop))]
    fn persist(mut self, target: &Path) -> io::Result<()> {
        let mut list = in_flight();
        drop(self.file.take());
        let renamed = std::fs::rename(&self.path, target);
        if renamed.is_err() {
            let _ = std::fs::remove_file(&self.path);
        }
        unlist(&mut list, &self.path);
        renamed
    }
}

impl Drop for Temporary {
    /// Removes the temporary when the write did not get to [`Temporary::persist`].
    #[cfg_attr(target_arch = "wasm32", allow(clippy::drop_non_drop))]
    fn drop(&mut self) {
        if let Some(file) = self.file.take() {
            let mut list = in_flight();
            drop(file);
            let _ = std::fs::remove_file(&self.path);
            unlist(&mut list, &self.path);
        }
    }
}

/// Takes `temporary` off the list.
fn unlist(list: &mut Vec<InFlight>, temporary: &Path) {
    list.retain(|f| f.temporary != temporary);
}

/// Opens a new file at `path`, failing if one exists, and makes it private (`rw-------`) on
/// Unix while it is written; also returns the permissions it was created with (`rw-rw-rw-`
/// less the user's umask), which a new output takes.
fn open_new(path: &Path) -> io::Result<(File, std::fs::Permissions)> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true).write(true).create_new(true);
    #[cfg(unix)]
    std::os::unix::fs::OpenOptionsExt::mode(&mut options, 0o666);
    let file = options.open(path)?;
    let fresh = file.metadata()?.permissions();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        if let Err(e) = file.set_permissions(std::fs::Permissions::from_mode(0o600)) {
            drop(file);
            let _ = std::fs::remove_file(path);
            return Err(e);
        }
    }
    Ok((file, fresh))
}

/// Six random letters and digits for a temporary's name.
fn random_suffix() -> String {
    use std::hash::{BuildHasher, Hasher};
    use std::sync::atomic::{AtomicU64, Ordering};
    const ALPHABET: &[u8] = b"abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let mut hasher = std::collections::hash_map::RandomState::new().build_hasher();
    hasher.write_u64(COUNTER.fetch_add(1, Ordering::Relaxed));
    hasher.write_u32(std::process::id());
    let mut n = hasher.finish();
    (0..6)
        .map(|_| {
            let c = ALPHABET[(n % ALPHABET.len() as u64) as usize];
            n /= ALPHABET.len() as u64;
            char::from(c)
        })
        .collect()
}

/// The line printed when a signal stops the process: which unfinished files were removed.
#[cfg_attr(not(unix), allow(dead_code))]
fn interrupted_message(targets: &[&Path]) -> String {
    if targets.is_empty() {
        return "interrupted: no file was being written".to_owned();
    }
    let names: Vec<String> = targets
        .iter()
        .map(|t| format!("'{}'", t.display()))
        .collect();
    format!("interrupted: removed the unfinished {}", names.join(", "))
}

/// Makes Ctrl-C (SIGINT), Ctrl-\\ (SIGQUIT), SIGTERM and SIGHUP remove the temporaries of the
/// writes in progress, print one line saying so, and exit with 128 + the signal's number (130
/// for SIGINT, 143 for SIGTERM). SIGXFSZ (a file past `ulimit -f`) no longer kills the process:
/// the write fails with "File too large" and its error path removes the temporary. Call it once
/// from a binary; later calls do nothing. Does nothing off Unix.
#[cfg(unix)]
pub fn install_cleanup_on_signals() -> io::Result<()> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGXFSZ};
    use std::sync::atomic::{AtomicBool, Ordering};
    static INSTALLED: AtomicBool = AtomicBool::new(false);
    if INSTALLED.swap(true, Ordering::SeqCst) {
        return Ok(());
    }
    let installed =
        signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGXFSZ]).and_then(
            |mut signals| {
                std::thread::Builder::new()
                    .name("cleanup-on-signals".to_owned())
                    .spawn(move || {
                        for signal in signals.forever() {
                            if signal != SIGXFSZ {
                                clean_up_and_exit(signal);
                            }
                        }
                    })
            },
        );
    if installed.is_err() {
        INSTALLED.store(false, Ordering::SeqCst);
    }
    installed.map(drop)
}

/// Does nothing: signals are only handled on Unix.
#[cfg(not(unix))]
pub fn install_cleanup_on_signals() -> io::Result<()> {
    Ok(())
}

/// Removes every listed temporary, says which files were left unwritten, and exits with
/// 128 + `signal`. The list stays locked, so no write starts or finishes meanwhile.
#[cfg(unix)]
fn clean_up_and_exit(signal: i32) -> ! {
    let list = in_flight();
    let targets: Vec<&Path> = list
        .iter()
        .map(|f| {
            let _ = std::fs::remove_file(&f.temporary);
            f.target.as_path()
        })
        .collect();
    eprintln!("{}", interrupted_message(&targets));
    std::process::exit(128 + signal)
}

/// Gives the written file the permissions of the file it replaces, or `fresh` (what the umask
/// gives a new file) when there is none.
#[cfg(unix)]
fn set_permissions(target: &Path, file: &File, fresh: std::fs::Permissions) -> io::Result<()> {
    let perms = match std::fs::metadata(target) {
        Ok(meta) => meta.permissions(),
        Err(_) => fresh,
    };
    file.set_permissions(perms)
}

#[cfg(not(unix))]
fn set_permissions(_target: &Path, _file: &File, _fresh: std::fs::Permissions) -> io::Result<()> {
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

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    fn listed(target: &Path) -> Vec<PathBuf> {
        in_flight()
            .iter()
            .filter(|f| f.target == target)
            .map(|f| f.temporary.clone())
            .collect()
    }

    #[test]
    fn a_write_in_progress_is_listed_until_it_ends() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("listed.txt");
        write_atomic(&path, |f| {
            let temporaries = listed(&path);
            assert_eq!(temporaries.len(), 1, "{temporaries:?}");
            let tmp = &temporaries[0];
            assert!(tmp.exists(), "{}", tmp.display());
            assert_eq!(tmp.parent(), Some(dir.path()));
            let name = tmp.file_name().unwrap().to_string_lossy().into_owned();
            assert!(
                name.starts_with(".listed.txt.te-") && name.ends_with(".tmp"),
                "{name}"
            );
            f.write_all(b"x")
        })
        .unwrap();
        assert!(listed(&path).is_empty());

        let failed = dir.path().join("failed.txt");
        write_atomic(&failed, |_| Err(io::Error::other("no"))).unwrap_err();
        assert!(listed(&failed).is_empty());
        assert_eq!(names(dir.path()), ["listed.txt"]);
    }

    #[test]
    fn the_interrupted_line_names_the_targets() {
        assert_eq!(
            interrupted_message(&[]),
            "interrupted: no file was being written"
        );
        assert_eq!(
            interrupted_message(&[Path::new("out/big.exr")]),
            "interrupted: removed the unfinished 'out/big.exr'"
        );
        assert_eq!(
            interrupted_message(&[Path::new("a.png"), Path::new("b.csv")]),
            "interrupted: removed the unfinished 'a.png', 'b.csv'"
        );
    }

    #[test]
    fn temporaries_get_distinct_names() {
        let a: std::collections::HashSet<String> = (0..1000).map(|_| random_suffix()).collect();
        assert_eq!(a.len(), 1000);
        assert!(
            a.iter()
                .all(|s| s.len() == 6 && s.chars().all(|c| c.is_ascii_alphanumeric()))
        );
    }

    #[test]
    fn a_file_in_place_of_the_folder_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let pf = dir.path().join("pf");
        std::fs::write(&pf, b"a file").unwrap();
        for path in [pf.join("x.png"), pf.join("sub/deeper/x.png")] {
            let err = write_atomic(&path, |f| f.write_all(b"x")).unwrap_err();
            assert!(!err.is_usage());
            let msg = err.to_string();
            let want = format!("'{}' is a file, not a folder", pf.display());
            assert!(msg.contains(&want), "{msg}");
            assert!(msg.contains(&path.display().to_string()), "{msg}");
            assert!(!msg.contains("does not exist"), "{msg}");
        }
        assert_eq!(std::fs::read(&pf).unwrap(), b"a file");
        assert_eq!(names(dir.path()), ["pf"]);
    }

    #[test]
    fn a_missing_folder_below_a_real_one_is_still_missing() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("none/x.png");
        let msg = write_atomic(&path, |f| f.write_all(b"x"))
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains("does not exist") && !msg.contains("not a folder"),
            "{msg}"
        );
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn errors_name_the_target_and_never_the_temporary() {
        for path in ["/proc/x.png", "/proc/self/x.csv", "/sys/x.png"] {
            let path = Path::new(path);
            let err = write_atomic(path, |f| f.write_all(b"x")).unwrap_err();
            let msg = err.to_string();
            assert!(msg.contains(&format!("'{}'", path.display())), "{msg}");
            assert!(!msg.contains(".tmp") && !msg.contains("at path"), "{msg}");
            assert!(listed(path).is_empty());
        }
    }

    #[cfg(unix)]
    #[cfg(unix)]
    #[test]
    fn streams_and_special_files_are_never_replaced() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe");
        assert!(
            std::process::Command::new("mkfifo")
                .arg(&fifo)
                .status()
                .unwrap()
                .success()
        );
        let e = write_atomic(&fifo, |f| f.write_all(b"x"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("not a regular file"), "{e}");
        use std::os::unix::fs::FileTypeExt;
        assert!(
            std::fs::symlink_metadata(&fifo)
                .unwrap()
                .file_type()
                .is_fifo()
        );
        let link = dir.path().join("out.txt");
        std::os::unix::fs::symlink("/dev/stdout", &link).unwrap();
        for p in [
            Path::new("/dev/stdout"),
            link.as_path(),
            Path::new("/proc/self/fd/1"),
        ] {
            let e = write_atomic(p, |f| f.write_all(b"x"))
                .unwrap_err()
                .to_string();
            assert!(e.contains("a stream"), "{}: {e}", p.display());
        }
        assert_eq!(leftovers(dir.path()), Vec::<String>::new());
    }

    #[cfg(unix)]
    #[test]
    fn a_new_file_takes_the_umask_s_permissions() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("new.txt");
        write_atomic(&path, |f| f.write_all(b"x")).unwrap();
        // What the umask gives any new file here, as the kernel applies it.
        let probe = dir.path().join("probe");
        let made = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&probe)
            .unwrap();
        let want = made.metadata().unwrap().permissions().mode() & 0o777;
        let got = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
        assert_eq!(got, want);
    }

    #[test]
    fn a_symlink_is_written_through_and_stays_a_link() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let real_dir = dir.path().join("real");
        std::fs::create_dir(&real_dir).unwrap();
        let target = real_dir.join("target.txt");
        std::fs::write(&target, b"old").unwrap();
        std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o600)).unwrap();
        let link = dir.path().join("link.txt");
        std::os::unix::fs::symlink("real/target.txt", &link).unwrap();
        let chain = dir.path().join("chain.txt");
        std::os::unix::fs::symlink("link.txt", &chain).unwrap();

        write_atomic(&link, |f| f.write_all(b"new")).unwrap();
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(
            std::fs::read_link(&link).unwrap(),
            Path::new("real/target.txt")
        );
        assert_eq!(std::fs::read(&target).unwrap(), b"new");
        let mode = std::fs::metadata(&target).unwrap().permissions().mode();
        assert_eq!(mode & 0o777, 0o600);

        write_atomic(&chain, |f| f.write_all(b"newer")).unwrap();
        assert!(
            std::fs::symlink_metadata(&chain)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read(&target).unwrap(), b"newer");
        assert_eq!(names(dir.path()), ["chain.txt", "link.txt", "real"]);
        assert_eq!(names(&real_dir), ["target.txt"]);
    }

    #[cfg(unix)]
    #[test]
    fn a_dangling_symlink_is_refused_and_nothing_created() {
        let dir = tempfile::tempdir().unwrap();
        let link = dir.path().join("out.png");
        std::os::unix::fs::symlink("missing.png", &link).unwrap();
        let err = write_atomic(&link, |f| f.write_all(b"x")).unwrap_err();
        assert!(!err.is_usage());
        let msg = err.to_string();
        assert!(msg.contains(&format!("'{}'", link.display())), "{msg}");
        assert!(msg.contains("symbolic link to a missing file"), "{msg}");
        assert!(msg.contains("missing.png"), "{msg}");
        assert_eq!(names(dir.path()), ["out.png"]);
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_to_a_directory_is_not_overwritten() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("d")).unwrap();
        let link = dir.path().join("l");
        std::os::unix::fs::symlink("d", &link).unwrap();
        let msg = write_atomic(&link, |f| f.write_all(b"x"))
            .unwrap_err()
            .to_string();
        assert!(msg.contains("directory"), "{msg}");
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
    }

    #[cfg(unix)]
    #[test]
    fn a_new_file_is_rw_r_r_and_a_replaced_one_keeps_its_mode() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("m.txt");
        write_atomic(&path, |f| f.write_all(b"x")).unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&path), 0o644);
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o640)).unwrap();
        write_atomic(&path, |f| f.write_all(b"y")).unwrap();
        assert_eq!(mode(&path), 0o640);
    }

    #[test]
    fn a_panicking_writer_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.txt");
        let result = std::panic::catch_unwind(|| {
            let _ = write_atomic(&path, |_| panic!("writer panicked"));
        });
        assert!(result.is_err());
        assert!(names(dir.path()).is_empty());
        assert!(listed(&path).is_empty());
    }

    #[test]
    fn a_name_of_any_legal_length_is_written() {
        let dir = tempfile::tempdir().unwrap();
        for len in [5, 200, 243, 244, 250, 255] {
            let name = format!("{}.png", "n".repeat(len - 4));
            let path = dir.path().join(&name);
            write_atomic(&path, |f| f.write_all(b"x")).unwrap_or_else(|e| panic!("{len}: {e}"));
            assert_eq!(std::fs::read(&path).unwrap(), b"x");
        }
        // Multi-byte characters are cut at a boundary, never inside one.
        let name = "é".repeat(127);
        write_atomic(&dir.path().join(&name), |f| f.write_all(b"y")).unwrap();
        assert!(leftovers(dir.path()).is_empty());
        for len in [1, 243, 255] {
            let t = temporary_name(&"a".repeat(len), "abcdef");
            assert!(t.len() <= MAX_NAME && is_temporary_name(&t), "{t}");
        }
    }

    #[test]
    fn temporaries_are_known_by_their_pattern_alone() {
        for ours in [
            ".a.png.te-abc123.tmp",
            ".x.te-ZZZZZZ.tmp",
            ". .te-000000.tmp",
        ] {
            assert!(is_temporary_name(ours), "{ours}");
        }
        for theirs in [
            "a.png",
            ".a.png.tmp",
            ".a.png.abc123.tmp",
            "a.png.te-abc123.tmp",
            ".a.te-abc12.tmp",
            ".a.te-abc12!.tmp",
            ".a.te-abc123.tmp~",
        ] {
            assert!(!is_temporary_name(theirs), "{theirs}");
        }
    }

    /// Ages `path` past [`STALE_AFTER`].
    fn age(path: &Path) {
        let old = std::time::SystemTime::now() - 2 * STALE_AFTER;
        File::options()
            .write(true)
            .open(path)
            .unwrap()
            .set_modified(old)
            .unwrap();
    }

    #[test]
    fn a_killed_write_s_temporary_is_cleaned_up_by_the_next_write_there() {
        let dir = tempfile::tempdir().unwrap();
        let stale = dir.path().join(".k.csv.te-AbC123.tmp");
        let fresh = dir.path().join(".k.csv.te-Fresh1.tmp");
        let held = dir.path().join(".k.csv.te-Held12.tmp");
        let someone_s = dir.path().join(".k.csv.abcdef.tmp");
        for p in [&stale, &fresh, &held, &someone_s] {
            std::fs::write(p, b"partial").unwrap();
        }
        for p in [&stale, &held, &someone_s] {
            age(p);
        }
        // A writer still at work holds its temporary locked.
        let writer = File::open(&held).unwrap();
        writer.lock().unwrap();
        write_atomic(&dir.path().join("other.txt"), |f| f.write_all(b"x")).unwrap();
        assert!(
            !stale.exists(),
            "an unlocked old temporary of ours is removed"
        );
        assert!(
            fresh.exists(),
            "a new one may be a writer that has not locked it yet"
        );
        assert!(held.exists(), "a locked one is being written");
        assert!(
            someone_s.exists(),
            "another program's file is not ours to remove"
        );
        drop(writer);
    }

    #[test]
    fn staged_files_touch_nothing_until_committed() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a.txt"), dir.path().join("b.txt"));
        std::fs::write(&a, b"old a").unwrap();
        let mut staged = Staged::default();
        staged.stage(&a, |f| f.write_all(b"new a")).unwrap();
        staged.stage(&b, |f| f.write_all(b"new b")).unwrap();
        assert_eq!(
            staged.paths().collect::<Vec<_>>(),
            [a.as_path(), b.as_path()]
        );
        assert_eq!(std::fs::read(&a).unwrap(), b"old a");
        assert!(!b.exists());
        assert_eq!(leftovers(dir.path()).len(), 2);
        drop(staged);
        assert_eq!(std::fs::read(&a).unwrap(), b"old a");
        assert!(!b.exists() && leftovers(dir.path()).is_empty());

        let mut staged = Staged::default();
        staged.stage(&a, |f| f.write_all(b"new a")).unwrap();
        staged.stage(&b, |f| f.write_all(b"new b")).unwrap();
        staged.commit().unwrap();
        assert_eq!(std::fs::read(&a).unwrap(), b"new a");
        assert_eq!(std::fs::read(&b).unwrap(), b"new b");
        assert!(leftovers(dir.path()).is_empty());
    }

    #[test]
    fn a_commit_that_fails_part_way_puts_back_what_it_had_renamed() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b, c) = (
            dir.path().join("a.txt"),
            dir.path().join("b.txt"),
            dir.path().join("c.txt"),
        );
        std::fs::write(&a, b"old a").unwrap();
        let mut staged = Staged::default();
        for (p, bytes) in [(&a, b"new a"), (&c, b"new c"), (&b, b"new b")] {
            staged.stage(p, |f| f.write_all(bytes)).unwrap();
        }
        // A folder (not empty) where b goes: its rename fails after a and c are in.
        std::fs::create_dir(&b).unwrap();
        std::fs::write(b.join("inside"), b"x").unwrap();
        let err = staged.commit().unwrap_err().to_string();
        assert!(err.contains("b.txt"), "{err}");
        assert_eq!(std::fs::read(&a).unwrap(), b"old a");
        assert!(!c.exists(), "a new file is taken away again");
        assert!(
            leftovers(dir.path()).is_empty(),
            "{:?}",
            leftovers(dir.path())
        );
    }

    #[cfg(unix)]
    #[test]
    fn files_of_the_pattern_that_are_not_ours_to_remove_are_kept() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let read_only = dir.path().join(".r.csv.te-AAAAAA.tmp");
        let linked = dir.path().join(".l.csv.te-BBBBBB.tmp");
        std::fs::write(&read_only, b"x").unwrap();
        std::fs::write(&linked, b"x").unwrap();
        std::fs::hard_link(&linked, dir.path().join("other-name")).unwrap();
        for p in [&read_only, &linked] {
            age(p);
        }
        std::fs::set_permissions(&read_only, std::fs::Permissions::from_mode(0o444)).unwrap();
        write_atomic(&dir.path().join("k.csv"), |f| f.write_all(b"x")).unwrap();
        assert!(read_only.exists() && linked.exists());
    }
}
