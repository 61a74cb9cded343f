//! OpenEXR: a grid as one 32-bit float channel `Y`, or any named float planes (the sphere's
//! render with its framework channels), metadata in the header.

use super::Output;
use super::metadata::Metadata;
use crate::Result;
use crate::grid::Grid;
use exr::prelude::*;
use std::io::{self, BufWriter, Write};

/// Writes a grid as a single-channel f32 EXR (row 0 on top, as the grid). The metadata entries
/// go into the layer's `comments` attribute, one `key: value` per line. Atomic.
pub fn write_exr(out: &mut Output<'_>, grid: &Grid, metadata: &Metadata) -> Result<()> {
    let size = (grid.size.width as usize, grid.size.height as usize);
    write_exr_planes(out, size, vec![("Y", grid.values.clone())], metadata)
}

/// Writes named f32 planes of `size` = (width, height) values each, row 0 on top, as one EXR
/// layer (channels sorted by name, as the format requires), metadata as [`write_exr`]. Atomic.
///
/// # Panics
/// If a plane does not hold width · height values.
pub fn write_exr_planes(
    out: &mut Output<'_>,
    size: (usize, usize),
    planes: Vec<(&str, Vec<f32>)>,
    metadata: &Metadata,
) -> Result<()> {
    let channels: Vec<AnyChannel<FlatSamples>> = planes
        .into_iter()
        .map(|(name, values)| {
            assert_eq!(
                values.len(),
                size.0 * size.1,
                "plane {name} has width · height values"
            );
            AnyChannel::new(name, FlatSamples::F32(values))
        })
        .collect();
    let mut attributes = LayerAttributes::named("terminator");
    let comments: Vec<String> = metadata
        .entries
        .iter()
        .map(|(k, v)| format!("{k}: {v}"))
        .collect();
    attributes.comments = Some(utf8_text(&comments.join("\n")));
    if let Some(software) = metadata.get("Software") {
        attributes.software_name = Some(utf8_text(software));
    }
    let layer = Layer::new(
        size,
        attributes,
        Encoding::SMALL_LOSSLESS,
        AnyChannels::sort(SmallVec::from_vec(channels)),
    );
    let image = Image::from_layer(layer);
    out.write(|file| {
        let mut out = BufWriter::new(file);
        image
            .write()
            .to_buffered(&mut out)
            .map_err(io::Error::other)?;
        out.flush()
    })
}

/// A header string as its UTF-8 bytes. (The `exr` crate's own conversion takes one byte a
/// character and panics on any beyond U+00FF, such as a user technique named "ω-fix"; OpenEXR
/// strings are bytes, and tools read them as UTF-8.)
fn utf8_text(s: &str) -> Text {
    Text::from_bytes_unchecked(SmallVec::from_slice(s.as_bytes()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::GridSize;

    #[test]
    fn any_text_goes_into_the_header_as_utf8() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("g.exr");
        let mut meta = Metadata::software();
        meta.push("Technique", "ω → fix, 20°");
        let grid = Grid {
            size: GridSize::new(2, 2).unwrap(),
            values: vec![0.0, 0.25, 0.5, 1.0],
        };
        write_exr(&mut Output::File(&path), &grid, &meta).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let needle = "Technique: ω → fix, 20°".as_bytes();
        assert!(bytes.windows(needle.len()).any(|w| w == needle));
        let image = read_first_flat_layer_from_file(&path).unwrap();
        let values: Vec<f32> = image.layer_data.channel_data.list[0]
            .sample_data
            .values_as_f32()
            .collect();
        assert_eq!(values, grid.values);
    }
}
