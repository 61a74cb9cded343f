//! A file the user opened: a path on the desktop, or a name and its contents from the
//! browser. Its own file, read by the pickers (desktop and browser) and by what opens files.

use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A file the user opened.
#[derive(Clone, Debug)]
pub enum Opened {
    /// A file on disk (desktop).
    Path(PathBuf),
    /// A file the browser handed over: its name and contents.
    Bytes {
        /// The file's name, which says its format by the extension.
        name: PathBuf,
        /// Its contents, already bounded by the picker's limit.
        bytes: Arc<[u8]>,
    },
}

impl Opened {
    /// The path, or the bare name of a file from the browser: what messages show and what the
    /// extension is read from.
    pub fn path(&self) -> &Path {
        match self {
            Self::Path(p) => p,
            Self::Bytes { name, .. } => name,
        }
    }
}
