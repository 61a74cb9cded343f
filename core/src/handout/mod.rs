//! The classroom handout: one self-contained lesson page on Deshmukh & Green 2020, written as
//! `index.html` with its figures beside it, for a teacher to hand out as it is or print to PDF
//! from the browser.
//!
//! The page walks the talk's argument: the framework (Figure 2), Figure 1 (a)–(e) as G and as
//! G · cos y, the three equations, the spheres with their close-ups, a cross-section, a
//! difference map and the talk's claims checked at the handout's parameters. Every figure and
//! number comes from this crate at those parameters ([`Handout::files`]): nothing is written
//! from memory of the talk. The page needs no network (MathML equations, no web fonts, no
//! scripts) and prints one topic a page.

mod diagram;
mod math;
mod page;
mod section;

use crate::claims::{self, Verdict};
use crate::export::atomic::Staged;
use crate::export::montage::Montage;
use crate::export::{montage_metadata, png::encode_png, sphere};
use crate::metrics::DEFAULT_GUARD;
use crate::shading::preview::Scene;
use crate::{Colormap, Error, GridSize, Params, Point, Quantity, Result, Technique, TechniqueRef};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The file names of a handout, in the page's order: the page, then its figures.
pub const FILES: [&str; 7] = [
    "index.html",
    "framework.svg",
    "figure-1.png",
    "figure-1-shaded.png",
    "spheres.png",
    "cross-section.svg",
    "difference.png",
];

/// The point the framework diagram draws: x = 30°, y = 45°, so ∠(Ng, ωi) = 75°.
pub const FRAMEWORK_POINT: Point =
    Point::new(std::f32::consts::FRAC_PI_6, std::f32::consts::FRAC_PI_4);

/// The x of the cross-section, radians: 30°, where the horizon lies at y = 60°.
pub const SECTION_X: f32 = std::f32::consts::FRAC_PI_6;

/// What a handout shows, and at which parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Handout {
    /// α, δ, the published options and the renderer whose numbers the techniques give.
    pub params: Params,
    /// The claims' guard band β, radians (see [`crate::metrics`]).
    pub guard: f32,
    /// The claims' metrics grid.
    pub grid: GridSize,
    /// Each Figure 1 panel's side, pixels.
    pub panel_size: u32,
    /// The spheres' scene (surface, light, size, samples).
    pub scene: Scene,
    /// The tool and its version, as the page states it ("terminator-explorer 0.1.0").
    pub software: String,
}

impl Handout {
    /// A handout at `params`: the metrics' default grid (512²) and guard band, 256-pixel
    /// panels and 192-pixel spheres at 16 samples a pixel.
    pub fn new(params: Params) -> Self {
        Self {
            params,
            guard: DEFAULT_GUARD,
            grid: GridSize::square(512).expect("512 is a valid grid side"),
            panel_size: 256,
            scene: Scene {
                size: 192,
                spp: 16,
                ..Scene::default()
            },
            software: concat!("terminator-explorer ", env!("CARGO_PKG_VERSION")).to_owned(),
        }
    }

    /// The panels the figures show: (a)–(e), less those the renderer does not ship.
    pub fn panels(&self) -> Vec<TechniqueRef> {
        crate::panels_under(
            self.params.renderer,
            false,
            std::iter::empty::<TechniqueRef>(),
        )
    }

    /// The pair the difference map shows, A − B: DreamWorks against Chiang (the talk's §2
    /// and §3 side by side), or under a renderer that ships only one of them, its last panel
    /// against the harsh cut; None where neither pair is shipped.
    pub fn difference_pair(&self) -> Option<(TechniqueRef, TechniqueRef)> {
        let panels = self.panels();
        let has = |t: Technique| panels.iter().any(|p| p.is(t));
        if has(Technique::DreamWorks) && has(Technique::Chiang) {
            return Some((Technique::DreamWorks.into(), Technique::Chiang.into()));
        }
        let last = panels.last()?;
        (has(Technique::Harsh) && !last.is(Technique::Harsh))
            .then(|| (last.clone(), Technique::Harsh.into()))
    }

    /// The talk's claims at the handout's parameters, as `metrics --claims` checks them.
    pub fn verdicts(&self) -> Vec<Verdict> {
        claims::judge_all(&self.params, self.grid, self.guard)
    }

    /// Every file of the handout, made in memory, named as in [`FILES`] (the difference map
    /// left out where [`Handout::difference_pair`] has none).
    pub fn files(&self) -> Result<Vec<(&'static str, Vec<u8>)>> {
        self.params.validate()?;
        self.scene.validate()?;
        let p = self.params;
        let n = self.panel_size;
        let panels = self.panels();
        let montage = |quantity: Quantity| -> Result<Vec<u8>> {
            let mut m = Montage::figure_1(p, quantity, Colormap::Viridis, n)?;
            m.techniques = panels.clone();
            montage_png(&m)
        };
        let figure_1 = montage(Quantity::G)?;
        let shaded = montage(Quantity::Shaded)?;
        sphere::check_row_size(panels.len(), self.scene.size, true)?;
        let row = sphere::draw_row(&panels, &p, &self.scene, true, &sphere::no_progress);
        let mut spheres = Vec::new();
        let meta = sphere::row_metadata(&panels, &p, &self.scene);
        encode_png(&mut spheres, &row.into_image(), &meta).map_err(in_memory)?;
        let difference = match self.difference_pair() {
            Some((a, b)) => Some(montage_png(&Montage::compare(
                a,
                b,
                p,
                Quantity::G,
                Colormap::Viridis,
                n,
            )?)?),
            None => None,
        };
        let verdicts = self.verdicts();
        let html = page::page(self, &verdicts, difference.is_some());
        let mut files = vec![
            ("index.html", html.into_bytes()),
            (
                "framework.svg",
                diagram::framework_svg(FRAMEWORK_POINT).into_bytes(),
            ),
            ("figure-1.png", figure_1),
            ("figure-1-shaded.png", shaded),
            ("spheres.png", spheres),
            (
                "cross-section.svg",
                section::cross_section_svg(&panels, &p, SECTION_X).into_bytes(),
            ),
        ];
        if let Some(d) = difference {
            files.push(("difference.png", d));
        }
        Ok(files)
    }

    /// Makes the handout and writes it into `dir` (made if missing), returning the files
    /// written. Everything is made, and every file's place checked, before anything is
    /// written: bad parameters, a folder, FIFO or other non-file in a file's place, a
    /// read-only file or a folder holding files of the same names that are not an earlier
    /// handout's leave the folder as it was. The handout is then replaced whole or not at all:
    /// every file is written beside its place and synced ([`Staged`]), and only when all are
    /// written (a full disk stops it here) are they renamed in, with an earlier handout's
    /// figure this one no longer has removed. The folder is locked meanwhile, so a second
    /// handout into it at the same time is refused rather than mixed with this one.
    pub fn write(&self, dir: &Path) -> Result<Vec<PathBuf>> {
        self.stage(dir)?.commit()
    }

    /// The first half of [`Handout::write`]: every check made and every file written beside
    /// its place, with the folder locked, and nothing replaced until
    /// [`StagedHandout::commit`]; dropped uncommitted, the folder is as it was.
    pub fn stage(&self, dir: &Path) -> Result<StagedHandout> {
        let files = self.files()?;
        let io_err = |path: &Path, source: std::io::Error| Error::Io {
            path: path.to_path_buf(),
            source,
        };
        if dir.exists() && !dir.is_dir() {
            return Err(io_err(
                dir,
                std::io::Error::new(
                    std::io::ErrorKind::NotADirectory,
                    "it is a file: the handout is a folder (give a folder's path)",
                ),
            ));
        }
        let dangling = std::fs::symlink_metadata(dir).is_ok_and(|m| m.is_symlink());
        if dangling && !dir.exists() {
            let to = std::fs::read_link(dir)
                .map(|t| format!(" ('{}')", t.display()))
                .unwrap_or_default();
            return Err(io_err(
                dir,
                std::io::Error::new(
                    std::io::ErrorKind::NotFound,
                    format!(
                        "it is a symbolic link to a missing folder{to}: give a folder, or a \
                         link to one"
                    ),
                ),
            ));
        }
        let made = make_folders(dir).map_err(|e| io_err(dir, e))?;
        let mut out = StagedHandout {
            dir: dir.to_path_buf(),
            made: Vec::new(),
            lock: None,
            staged: Staged::default(),
            names: files.iter().map(|(n, _)| *n).collect(),
        };
        // Only the writer that holds the lock may take the folders away again: a second
        // handout refused here leaves the first one's folder, even one it made itself.
        out.lock = lock_folder(dir)?;
        out.made = made;
        check_places(dir, &files)?;
        for (name, bytes) in &files {
            out.staged.stage(&dir.join(name), |f| f.write_all(bytes))?;
        }
        Ok(out)
    }
}

/// A handout written beside its folder's files and not yet swapped in (see
/// [`Handout::stage`]).
#[derive(Debug)]
pub struct StagedHandout {
    /// The handout's folder.
    dir: PathBuf,
    /// The folders staging made, outermost first (removed again if the handout is dropped).
    made: Vec<PathBuf>,
    /// The folder's lock, held until the handout is swapped in or dropped.
    lock: Option<std::fs::File>,
    /// The files, written.
    staged: Staged,
    /// Their names.
    names: Vec<&'static str>,
}

impl StagedHandout {
    /// The files the handout will hold.
    pub fn paths(&self) -> Vec<PathBuf> {
        self.staged.paths().map(Path::to_path_buf).collect()
    }

    /// Renames every file in, removes an earlier handout's figure this one lacks, and
    /// returns the files written.
    pub fn commit(mut self) -> Result<Vec<PathBuf>> {
        let written = self.paths();
        std::mem::take(&mut self.staged).commit()?;
        remove_dropped(&self.dir, &self.names);
        self.made.clear();
        Ok(written)
    }
}

impl Drop for StagedHandout {
    /// Removes the staged files, and the folder where staging made it.
    fn drop(&mut self) {
        drop(std::mem::take(&mut self.staged));
        for folder in self.made.iter().rev() {
            let _ = std::fs::remove_dir(folder);
        }
        self.lock = None;
    }
}

/// Makes `dir` and the folders above it that are missing, one at a time, and returns those
/// this call made, outermost first: a folder another process made meanwhile is taken as it
/// is, and is never this call's to remove.
fn make_folders(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    let missing: Vec<&Path> = dir
        .ancestors()
        .filter(|a| !a.as_os_str().is_empty())
        .take_while(|a| std::fs::symlink_metadata(a).is_err())
        .collect();
    let mut made = Vec::new();
    for folder in missing.into_iter().rev() {
        match std::fs::create_dir(folder) {
            Ok(()) => made.push(folder.to_path_buf()),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && folder.is_dir() => {}
            Err(e) => {
                for m in made.iter().rev() {
                    let _ = std::fs::remove_dir(m);
                }
                return Err(e);
            }
        }
    }
    Ok(made)
}

/// Locks `dir` against a second handout written into it at the same time (an advisory lock on
/// the folder itself, so nothing is left in it; the system drops it however the process ends).
/// Where the system has no such locks, the handout is written unlocked.
fn lock_folder(dir: &Path) -> Result<Option<std::fs::File>> {
    let Ok(folder) = std::fs::File::open(dir) else {
        return Ok(None);
    };
    match folder.try_lock() {
        Ok(()) => Ok(Some(folder)),
        Err(std::fs::TryLockError::WouldBlock) => Err(Error::Io {
            path: dir.to_path_buf(),
            source: std::io::Error::new(
                std::io::ErrorKind::WouldBlock,
                "another handout is being written into this folder now, so nothing was written \
                 (run it again when that one ends, or give another folder)",
            ),
        }),
        Err(std::fs::TryLockError::Error(_)) => Ok(None),
    }
}

/// Removes the files of [`FILES`] that an earlier handout in `dir` wrote and this one does not
/// (the difference map, under a renderer with no pair to compare), so the folder holds one
/// handout; [`check_places`] has made sure anything there is an earlier handout's file.
fn remove_dropped(dir: &Path, names: &[&'static str]) {
    for name in FILES {
        let path = dir.join(name);
        if !names.contains(&name) && std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_file()) {
            let _ = std::fs::remove_file(path);
        }
    }
}

/// How many bytes of an `index.html` are read to tell an earlier handout: its generator line
/// is in the page's head, well within them.
const HEAD_BYTES: u64 = 4096;

/// Whether `index` is an earlier handout's page: a regular file (never a FIFO, which would
/// block, nor a device such as `/dev/zero`) whose first [`HEAD_BYTES`] bytes name this tool
/// as generator.
fn is_earlier_handout(index: &Path) -> bool {
    use std::io::Read;
    if !std::fs::metadata(index).is_ok_and(|m| m.is_file()) {
        return false;
    }
    let mut head = Vec::new();
    std::fs::File::open(index)
        .and_then(|f| f.take(HEAD_BYTES).read_to_end(&mut head))
        .is_ok_and(|_| String::from_utf8_lossy(&head).contains(GENERATOR))
}

/// Refuses to write into `dir` where a file's place holds something else: a folder or other
/// non-file, a read-only file, or a file of the same name when the folder holds no earlier
/// handout (an `index.html` this tool wrote), which would be someone's own.
fn check_places(dir: &Path, files: &[(&'static str, Vec<u8>)]) -> Result<()> {
    let refuse = |path: PathBuf, why: String| Error::Io {
        path,
        source: std::io::Error::new(std::io::ErrorKind::AlreadyExists, why),
    };
    let earlier = is_earlier_handout(&dir.join("index.html"));
    for name in files.iter().map(|(n, _)| *n).chain(FILES) {
        let path = dir.join(name);
        let Ok(meta) = std::fs::symlink_metadata(&path) else {
            continue;
        };
        if !meta.is_file() {
            return Err(refuse(
                path,
                "it is in the way: a folder or other non-file where the handout writes a file \
                 (nothing was written)"
                    .into(),
            ));
        }
        if meta.permissions().readonly() {
            return Err(refuse(
                path,
                "the file is read-only, so it was left as it is (nothing was written)".into(),
            ));
        }
        if !earlier {
            return Err(refuse(
                path,
                "the folder already holds a file of this name and no earlier handout, so it was \
                 left as it is (nothing was written): give a new or empty folder"
                    .into(),
            ));
        }
    }
    Ok(())
}

/// What the page's generator line starts with: how an earlier handout is known.
pub const GENERATOR: &str = "<meta name=\"generator\" content=\"terminator-explorer";

/// A montage as PNG bytes, its settings in text chunks as `figure` writes them.
fn montage_png(m: &Montage) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    let (canvas, _) = m.draw_counted();
    encode_png(&mut out, &canvas.into_image(), &montage_metadata(m)).map_err(in_memory)?;
    Ok(out)
}

/// An encoder's error in memory (it has no file to name).
fn in_memory(source: std::io::Error) -> Error {
    Error::Io {
        path: PathBuf::from("(in memory)"),
        source,
    }
}

/// Text for HTML and SVG: `&`, `<`, `>` and quotes escaped.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests;
