//! Files, the only place the core writes them: an atomic writer, PNG with text chunks, CSV,
//! EXR, the annotated figures (the Figure 1 montage, one technique, Compare) and the sphere
//! preview. [`export_grid`] and [`export_montage`] pick the format from the file's extension.

pub mod atomic;
pub mod csv;
pub mod exr;
pub mod figure;
pub mod mesh;
pub mod metadata;
pub mod montage;
pub mod output;
pub mod png;
pub mod sphere;

use crate::colormap::Colormap;
use crate::expr::Clamped;
use crate::field::Field;
use crate::grid::GridSize;
use crate::technique::Technique;
use crate::{Error, Result};
use std::path::Path;

pub use atomic::{Staged, write_atomic};
pub use metadata::Metadata;
pub use montage::Montage;
pub use output::Output;
pub use sphere::{export_sphere, render_row};

/// A file format, chosen by extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// 8-bit sRGB, colour-mapped.
    Png,
    /// `x,y,<quantity>` rows.
    Csv,
    /// 32-bit float values.
    Exr,
    /// An annotated figure with vector text and lines, its images embedded.
    Svg,
    /// An annotated figure as a one-page PDF, its text in embedded fonts.
    Pdf,
}

impl Format {
    /// Every format, images before values, as menus list them.
    pub const ALL: [Format; 5] = [
        Format::Png,
        Format::Svg,
        Format::Pdf,
        Format::Csv,
        Format::Exr,
    ];

    /// The allowed extensions of [`export_grid`], for messages.
    pub const GRID_EXTENSIONS: &'static str = ".png, .csv or .exr";
    /// The allowed extensions of [`export_montage`], for messages.
    pub const FIGURE_EXTENSIONS: &'static str =
        ".png, .svg or .pdf (the annotated figure) or .csv (a column per panel)";

    /// The format a path's extension names (case-insensitive), or an error naming the path.
    pub fn from_path(path: &Path) -> Result<Self> {
        match crate::read::extension_lowercase(path).as_deref() {
            Some("png") => Ok(Format::Png),
            Some("csv") => Ok(Format::Csv),
            Some("exr") => Ok(Format::Exr),
            Some("svg") => Ok(Format::Svg),
            Some("pdf") => Ok(Format::Pdf),
            _ => Err(Error::UnsupportedExtension {
                path: path.to_path_buf(),
                allowed: Self::GRID_EXTENSIONS,
            }),
        }
    }
}

impl std::fmt::Display for Format {
    /// The format's name as people write it: "PNG", "CSV", "EXR".
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Format::Png => "PNG",
            Format::Csv => "CSV",
            Format::Exr => "EXR",
            Format::Svg => "SVG",
            Format::Pdf => "PDF",
        })
    }
}

/// The format of an annotated figure's path: `.png` or `.csv`, or an error naming the path and
/// both (see [`export_montage`]).
pub fn figure_format(path: &Path) -> Result<Format> {
    match Format::from_path(path) {
        Ok(Format::Exr) | Err(_) => Err(Error::UnsupportedExtension {
            path: path.to_path_buf(),
            allowed: Format::FIGURE_EXTENSIONS,
        }),
        Ok(f) => Ok(f),
    }
}

/// Checks that a path ends in `.png`.
pub fn require_png(path: &Path) -> Result<()> {
    match Format::from_path(path) {
        Ok(Format::Png) => Ok(()),
        _ => Err(Error::UnsupportedExtension {
            path: path.to_path_buf(),
            allowed: ".png",
        }),
    }
}

/// Evaluates a field on a grid and writes it in the format the extension names. The extension
/// is checked before any work is done; the write is atomic. Also returns the cells a user
/// expression needed clamped into [0, 1] (none for a built-in).
pub fn export_grid(
    path: &Path,
    field: &Field,
    size: GridSize,
    colormap: Colormap,
) -> Result<(Format, Clamped)> {
    export_grid_to(&mut Output::File(path), field, size, colormap)
}

/// [`export_grid`] to a file or to memory.
pub fn export_grid_to(
    out: &mut Output<'_>,
    field: &Field,
    size: GridSize,
    colormap: Colormap,
) -> Result<(Format, Clamped)> {
    let path = out.path();
    let format = Format::from_path(path)?;
    if matches!(format, Format::Svg | Format::Pdf) {
        return Err(Error::UnsupportedExtension {
            path: path.to_path_buf(),
            allowed: ".png, .csv or .exr (an annotated figure, `figure`, may also be .svg or .pdf)",
        });
    }
    field.params.validate()?;
    if format == Format::Png {
        let lut = colormap.lut();
        let meta = Metadata::for_field(field, size, Some(colormap));
        let clamped = match field.rows(size) {
            // A built-in: each band of the PNG evaluates and colours its own rows, on its own
            // thread, as it filters and compresses them; no image is held.
            Some(rows) => {
                let dims = (size.width, size.height);
                png::write_png_rows(out, dims, &meta, |j, rgb| {
                    let mut values = vec![0.0; size.width as usize];
                    rows.fill(j, &mut values);
                    lut.colorize_into(&values, rgb);
                })?;
                Clamped::default()
            }
            None => {
                let (image, clamped) = crate::pixels::rgb_image(field, size, lut);
                png::write_png(out, &image, &meta)?;
                clamped
            }
        };
        return Ok((format, clamped));
    }
    let (grid, clamped) = field.evaluate_counted(size);
    match format {
        Format::Csv => csv::write_csv(out, &grid, field.quantity)?,
        _ => exr::write_exr(out, &grid, &Metadata::for_field(field, size, None))?,
    }
    Ok((format, clamped))
}

/// Writes a montage as the extension says: `.png`, `.svg` or `.pdf`, the annotated figure with
/// the parameters as readable text (see [`figure::write_figure`]); `.csv`, a column per panel
/// (and A − B), see [`Montage::columns`]. Atomic.
/// Returns per panel the cells a user expression needed clamped (see [`Montage::grids`]).
pub fn export_montage(path: &Path, montage: &Montage) -> Result<Vec<Clamped>> {
    export_montage_to(&mut Output::File(path), montage)
}

/// [`export_montage`] to a file or to memory.
pub fn export_montage_to(out: &mut Output<'_>, montage: &Montage) -> Result<Vec<Clamped>> {
    let format = figure_format(out.path())?;
    montage.params.validate()?;
    if format == Format::Csv {
        let grids = montage.grids();
        let columns = montage.columns(&grids);
        let named: Vec<(&str, &crate::Grid)> =
            columns.iter().map(|(n, g)| (n.as_str(), *g)).collect();
        csv::write_csv_columns(out, &named)?;
        return Ok(grids.clamped);
    }
    let meta = montage_metadata(montage);
    let (canvas, clamped) = montage.draw_counted();
    figure::write_figure(out, format, canvas, &meta)?;
    Ok(clamped)
}

/// The settings a montage's file carries as readable text: software, techniques (and a user
/// technique's expression), parameters, quantity, colour map, window and difference.
pub fn montage_metadata(montage: &Montage) -> Metadata {
    let mut meta = Metadata::software();
    let ids: Vec<&str> = montage.techniques.iter().map(|t| t.id()).collect();
    meta.push("Technique", &ids.join(","));
    for u in montage.users() {
        meta.push_user(u);
    }
    meta.push("Parameters", &montage.params.summary());
    meta.push("Quantity", montage.quantity.id());
    meta.push("Colormap", montage.colormap.name());
    if !montage.window.is_full() {
        let w = montage.window;
        let window = format!("x {}:{}, y {}:{} (radians)", w.x0, w.x1, w.y0, w.y1);
        meta.push("Window", &window);
    }
    if let Some((a, b)) = &montage.difference {
        meta.push("Difference", &format!("{a} - {b}"));
    }
    let figure_1 = Technique::FIGURE_1.map(crate::TechniqueRef::from);
    if montage.techniques == figure_1 && montage.difference.is_none() {
        meta.push("Title", "Deshmukh & Green 2020, Figure 1");
    }
    meta
}
