//! 8-bit sRGB PNG with text chunks.

use super::atomic::write_atomic;
use super::metadata::Metadata;
use crate::Result;
use image::RgbImage;
use std::io::{self, BufWriter, Write};
use std::path::Path;

/// Writes an RGB image as an sRGB PNG, with each metadata entry as a text chunk (iTXt, so any
/// Unicode survives). Atomic.
pub fn write_png(path: &Path, image: &RgbImage, metadata: &Metadata) -> Result<()> {
    write_atomic(path, |file| {
        let mut out = BufWriter::new(file);
        encode_png(&mut out, image, metadata)?;
        out.flush()
    })
}

/// Encodes an RGB image as PNG into any writer.
pub fn encode_png<W: Write>(out: W, image: &RgbImage, metadata: &Metadata) -> io::Result<()> {
    let mut encoder = png::Encoder::new(out, image.width(), image.height());
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    for (key, value) in &metadata.entries {
        encoder
            .add_itxt_chunk(key.clone(), value.clone())
            .map_err(io::Error::other)?;
    }
    let mut writer = encoder.write_header().map_err(io::Error::other)?;
    writer
        .write_image_data(image.as_raw())
        .map_err(io::Error::other)?;
    writer.finish().map_err(io::Error::other)
}
