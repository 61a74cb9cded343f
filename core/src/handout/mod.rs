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
use crate::export::atomic::write_atomic;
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
    /// written: bad parameters, a folder in a file's place, a read-only file or a folder
    /// holding files of the same names that are not an earlier handout's leave the folder as
    /// it was. Each file is written atomically; if one still fails, the files this call
    /// created are removed again (those it replaced stay replaced).
    pub fn write(&self, dir: &Path) -> Result<Vec<PathBuf>> {
        let files = self.files()?;
        let io_err = |path: &Path, source: std::io::Error| Error::Io {
            path: path.to_path_buf(),
            source,
        };
        if dir.is_dir() {
            check_places(dir, &files)?;
        }
        if dir.exists() && !dir.is_dir() {
            return Err(io_err(
                dir,
                std::io::Error::new(
                    std::io::ErrorKind::NotADirectory,
                    "it is a file: the handout is a folder (give a folder's path)",
                ),
            ));
        }
        let made_dir = !dir.exists();
        std::fs::create_dir_all(dir).map_err(|e| io_err(dir, e))?;
        let mut written = Vec::new();
        let mut created = Vec::new();
        for (name, bytes) in &files {
            let path = dir.join(name);
            let fresh = !path.exists();
            if let Err(e) = write_atomic(&path, |f| f.write_all(bytes)) {
                for p in &created {
                    let _ = std::fs::remove_file(p);
                }
                if made_dir {
                    let _ = std::fs::remove_dir(dir);
                }
                return Err(e);
            }
            if fresh {
                created.push(path.clone());
            }
            written.push(path);
        }
        Ok(written)
    }
}

/// Refuses to write into `dir` where a file's place holds something else: a folder or other
/// non-file, a read-only file, or a file of the same name when the folder holds no earlier
/// handout (an `index.html` this tool wrote), which would be someone's own.
fn check_places(dir: &Path, files: &[(&'static str, Vec<u8>)]) -> Result<()> {
    let refuse = |path: PathBuf, why: String| Error::Io {
        path,
        source: std::io::Error::new(std::io::ErrorKind::AlreadyExists, why),
    };
    let index = dir.join("index.html");
    let earlier = std::fs::read(&index).is_ok_and(|b| {
        let head = &b[..b.len().min(4096)];
        String::from_utf8_lossy(head).contains(GENERATOR)
    });
    for (name, _) in files {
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
