//! An annotated figure to a file: its one layout ([`Canvas`]) drawn as PNG, SVG or PDF, with
//! the settings that made it as readable text in each (PNG text chunks, SVG `<title>` and
//! `<desc>`, PDF document information).

use super::Format;
use super::Output;
use super::metadata::Metadata;
use crate::Result;
use crate::canvas::{Canvas, pdf, svg};

/// Writes `canvas` as `format` (PNG, SVG or PDF), atomically.
///
/// # Panics
/// If `format` is CSV or EXR, which hold values, not figures.
pub fn write_figure(
    out: &mut Output<'_>,
    format: Format,
    canvas: Canvas,
    meta: &Metadata,
) -> Result<()> {
    let title = title(meta);
    let bytes = match format {
        Format::Png => return super::png::write_png(out, &canvas.into_image(), meta),
        Format::Svg => svg::to_svg(&canvas, &title, &meta.entries).map(String::into_bytes),
        Format::Pdf => pdf::to_pdf(&canvas, &title, &meta.entries),
        Format::Csv | Format::Exr => panic!("{format} holds values, not a figure"),
    }
    .map_err(|source| crate::Error::Io {
        path: out.path().to_path_buf(),
        source,
    })?;
    out.write(|file| file.write_all(&bytes))
}

/// A figure's title: its own ("Deshmukh & Green 2020, Figure 1"), or what it shows.
fn title(meta: &Metadata) -> String {
    match (meta.get("Title"), meta.get("Technique")) {
        (Some(t), _) => t.to_owned(),
        (None, Some(t)) => format!("terminator-explorer: {t}"),
        (None, None) => "terminator-explorer".to_owned(),
    }
}
