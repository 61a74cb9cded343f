//! Files the user opens in the window, the same way on both platforms: picked in a file
//! dialog or dropped on the window. On the desktop a file is a path (the dialog is
//! egui-file-dialog, drawn inside the window); in the browser it is a name and its bytes,
//! handed over by the browser's own file picker or by a drop on the page (see
//! `crate::web::files`), as no file system is there to read.

pub use super::opened::Opened;
use std::path::Path;

/// Whether `path` ends in one of `extensions` (compared without case).
pub fn has_extension(path: &Path, extensions: &[&str]) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| extensions.iter().any(|m| e.eq_ignore_ascii_case(m)))
}

/// A file that arrived: read (or the one-line reason it could not be), and whether it was
/// picked in the dialog rather than dropped on the window.
#[derive(Debug)]
pub struct Arrived {
    /// The file, or why the browser could not hand it over.
    pub file: Result<Opened, String>,
    /// Picked in the dialog (not dropped).
    pub picked: bool,
}

/// A file picker for one kind of file: the desktop's dialog, or the browser's picker.
pub struct Picker {
    /// The filter's name, e.g. "Meshes (OBJ, glTF, GLB)".
    filter: &'static str,
    /// The extensions it offers, without the dot.
    extensions: &'static [&'static str],
    /// The largest file the browser hands over, bytes.
    #[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))]
    max_bytes: u64,
    #[cfg(not(target_arch = "wasm32"))]
    dialog: Option<egui_file_dialog::FileDialog>,
    /// Files the browser is still reading, in the order they were picked or dropped.
    #[cfg(target_arch = "wasm32")]
    pending: Vec<(std::sync::mpsc::Receiver<Result<Opened, String>>, bool)>,
}

impl Picker {
    /// A picker of files ending in `extensions`, at most `max_bytes` long where the browser
    /// reads them.
    pub fn new(filter: &'static str, extensions: &'static [&'static str], max_bytes: u64) -> Self {
        Self {
            filter,
            extensions,
            max_bytes,
            #[cfg(not(target_arch = "wasm32"))]
            dialog: None,
            #[cfg(target_arch = "wasm32")]
            pending: Vec::new(),
        }
    }

    /// Opens the picker titled `title`, in the folder of `from` where there is one (desktop).
    pub fn open(&mut self, ctx: &egui::Context, title: &str, from: Option<&Path>) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = ctx;
            let (filter, extensions) = (self.filter, self.extensions);
            let dialog = self.dialog.get_or_insert_with(|| {
                let accept = move |p: &Path| has_extension(p, extensions);
                let mut d = egui_file_dialog::FileDialog::new()
                    .add_file_filter(filter, egui_file_dialog::Filter::new(accept))
                    .default_file_filter(filter);
                if let Some(dir) = from.and_then(Path::parent) {
                    d = d.initial_directory(dir.to_path_buf());
                }
                d
            });
            dialog.config_mut().title = Some(title.to_owned());
            dialog.pick_file();
        }
        #[cfg(target_arch = "wasm32")]
        {
            let _ = (title, from, self.filter);
            let accept: Vec<String> = self.extensions.iter().map(|e| format!(".{e}")).collect();
            let picked = crate::web::files::pick(ctx, &accept.join(","), self.max_bytes);
            self.pending.extend(picked.map(|rx| (rx, true)));
        }
    }

    /// Draws the dialog (desktop) and gives, in order, the files that have arrived: the one
    /// picked and those dropped on the window whose names `accept` takes (a file from the
    /// browser arrives a frame or more later). A file the browser could not hand over is the
    /// one-line reason.
    pub fn update(&mut self, ctx: &egui::Context, accept: impl Fn(&Path) -> bool) -> Vec<Arrived> {
        let dropped = ctx.input(|i| {
            i.raw
                .dropped_files
                .iter()
                .filter(|f| accept(f.path()))
                .cloned()
                .collect::<Vec<_>>()
        });
        #[cfg(not(target_arch = "wasm32"))]
        {
            let picked = self.dialog.as_mut().and_then(|dialog| {
                dialog.update(ctx);
                dialog.take_picked()
            });
            let arrived = |path: std::path::PathBuf, picked| Arrived {
                file: Ok(Opened::Path(path)),
                picked,
            };
            let dropped = dropped
                .iter()
                .map(|f| arrived(f.path().to_path_buf(), false));
            picked
                .into_iter()
                .map(|p| arrived(p, true))
                .chain(dropped)
                .collect()
        }
        #[cfg(target_arch = "wasm32")]
        {
            for file in dropped.iter().filter_map(|f| f.web_file()) {
                let read = crate::web::files::read(ctx, file.clone(), self.max_bytes);
                self.pending.push((read, false));
            }
            let mut arrived = Vec::new();
            self.pending.retain(|(rx, picked)| match rx.try_recv() {
                Ok(file) => {
                    arrived.push(Arrived {
                        file,
                        picked: *picked,
                    });
                    false
                }
                Err(std::sync::mpsc::TryRecvError::Empty) => true,
                Err(std::sync::mpsc::TryRecvError::Disconnected) => false,
            });
            arrived
        }
    }
}

/// Where the window writes a file the user asked for at `path`: the file itself, replaced
/// atomically (desktop), or memory, to become a download (browser).
pub fn output(path: &Path) -> terminator_core::export::Output<'_> {
    if cfg!(target_arch = "wasm32") {
        terminator_core::export::Output::memory(path)
    } else {
        terminator_core::export::Output::File(path)
    }
}

/// Hands over what was written to [`output`]: nothing more for a file; in the browser, a
/// download of the bytes named as the path's file name. `Err` is one line.
pub fn deliver(out: terminator_core::export::Output<'_>) -> Result<(), String> {
    #[cfg(target_arch = "wasm32")]
    {
        let name = out.path().file_name().map_or_else(
            || "terminator-explorer".to_owned(),
            |n| n.to_string_lossy().into_owned(),
        );
        crate::web::files::download(&name, &out.into_bytes())
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = out;
        Ok(())
    }
}

/// Saves `bytes` as the file `path` (atomically) or, in the browser, as its download.
pub fn save(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let mut out = output(path);
    out.write(|w| w.write_all(bytes))
        .map_err(|e| e.to_string())?;
    deliver(out)
}
