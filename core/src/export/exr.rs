//! OpenEXR: one 32-bit float channel `Y` holding the grid's values, metadata in the header.

use super::atomic::write_atomic;
use super::metadata::Metadata;
use crate::Result;
use crate::grid::Grid;
use exr::prelude::*;
use std::io::{self, BufWriter, Write};
use std::path::Path;

/// Writes a grid as a single-channel f32 EXR (row 0 on top, as the grid). The metadata entries
/// go into the layer's `comments` attribute, one `key: value` per line. Atomic.
pub fn write_exr(path: &Path, grid: &Grid, metadata: &Metadata) -> Result<()> {
    let size = (grid.size.width as usize, grid.size.height as usize);
    let channel = AnyChannel::new("Y", FlatSamples::F32(grid.values.clone()));
    let mut attributes = LayerAttributes::named("terminator");
    let comments: Vec<String> = metadata
        .entries
        .iter()
        .map(|(k, v)| format!("{k}: {v}"))
        .collect();
    attributes.comments = Some(Text::from(comments.join("\n").as_str()));
    if let Some(software) = metadata.get("Software") {
        attributes.software_name = Some(Text::from(software));
    }
    let layer = Layer::new(
        size,
        attributes,
        Encoding::SMALL_LOSSLESS,
        AnyChannels::sort(SmallVec::from_vec(vec![channel])),
    );
    let image = Image::from_layer(layer);
    write_atomic(path, |file| {
        let mut out = BufWriter::new(file);
        image
            .write()
            .to_buffered(&mut out)
            .map_err(io::Error::other)?;
        out.flush()
    })
}
