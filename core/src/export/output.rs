//! Where an export's bytes go: a file on disk, written atomically (see [`write_atomic`]), or
//! memory, where the browser build takes them as a download. Every writer in [`super`] writes
//! through an [`Output`], so both end up with the same bytes.

use super::atomic::{Staged, write_atomic};
use crate::{Error, Result};
use std::io::{self, Cursor, Seek, Write};
use std::path::Path;

/// A writer that can also seek, as OpenEXR's needs; files and in-memory cursors are both.
pub trait WriteSeek: Write + Seek {}

impl<T: Write + Seek> WriteSeek for T {}

/// Where an export goes.
#[derive(Debug)]
pub enum Output<'a> {
    /// A file, replaced atomically: on any failure no partial file is left.
    File(&'a Path),
    /// A file written beside `path` and swapped in only by [`Output::commit`]: for a caller
    /// that must say what it wrote before the file it replaces is gone, and keep that file
    /// if it cannot. Dropped uncommitted, nothing is left.
    Staged {
        /// The file to replace.
        path: &'a Path,
        /// The temporary, once written.
        staged: Staged,
    },
    /// Memory: `bytes` becomes the whole file that `name` (whose extension says the format,
    /// and which messages name) would have held, and stays empty on failure.
    Memory {
        /// The file's name.
        name: &'a Path,
        /// The file's contents once written.
        bytes: Vec<u8>,
    },
}

impl<'a> Output<'a> {
    /// An output to memory under `name`.
    pub fn memory(name: &'a Path) -> Self {
        Self::Memory {
            name,
            bytes: Vec::new(),
        }
    }

    /// A file at `path` that [`Output::commit`] swaps in.
    pub fn staged(path: &'a Path) -> Self {
        Self::Staged {
            path,
            staged: Staged::default(),
        }
    }

    /// The path or name the export is known by.
    pub fn path(&self) -> &'a Path {
        match self {
            Self::File(path) | Self::Staged { path, .. } | Self::Memory { name: path, .. } => path,
        }
    }

    /// The bytes written to memory (none for a file).
    pub fn into_bytes(self) -> Vec<u8> {
        match self {
            Self::File(_) | Self::Staged { .. } => Vec::new(),
            Self::Memory { bytes, .. } => bytes,
        }
    }

    /// Swaps a staged file in (see [`Staged::commit`]); nothing to do for the others.
    pub fn commit(self) -> Result<()> {
        match self {
            Self::Staged { staged, .. } => staged.commit(),
            Self::File(_) | Self::Memory { .. } => Ok(()),
        }
    }

    /// Writes the whole file with `write`, which gets a writer that can seek.
    pub fn write<F>(&mut self, write: F) -> Result<()>
    where
        F: FnOnce(&mut dyn WriteSeek) -> io::Result<()>,
    {
        match self {
            Self::File(path) => write_atomic(path, |file| write(file)),
            Self::Staged { path, staged } => staged.stage(path, |file| write(file)),
            Self::Memory { name, bytes } => {
                let mut cursor = Cursor::new(Vec::new());
                write(&mut cursor).map_err(|source| Error::Io {
                    path: name.to_path_buf(),
                    source,
                })?;
                *bytes = cursor.into_inner();
                Ok(())
            }
        }
    }
}
