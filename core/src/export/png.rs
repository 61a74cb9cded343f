//! 8-bit sRGB PNG with text chunks, encoded on every core.
//!
//! The `png` crate writes the header and text chunks; the image data is made here in bands of
//! rows, each on its own thread and straight from its source rows (an image's, or a heatmap's
//! evaluated and coloured on the spot): each row filtered with the adaptive heuristic of the
//! PNG specification (ISO/IEC 15948, 12.8: the filter with the least sum of absolute values),
//! each band deflated by `flate2` (zlib-rs) at level 4, and the bands' streams joined into one
//! zlib stream as pigz does: every band but the last ends at a byte boundary with a sync
//! flush, and the Adler-32 checksums are combined as zlib's `adler32_combine` does. The whole
//! image is never held twice: memory is the compressed output and a band per thread.
//!
//! Against the `png` crate's own default (zlib level 6 on one thread), a 2048² heatmap is
//! written about five times faster and at most about a quarter larger (CONTRIBUTING.md, Speed).

use super::Output;
use super::metadata::Metadata;
use crate::Result;
use flate2::{Compress, Compression, FlushCompress, Status};
use image::RgbImage;
use rayon::prelude::*;
use std::io::{self, BufWriter, Write};

/// The deflate level: the lowest of zlib's lazy-matching levels. On 2048² heatmaps the files
/// are 6–26 % larger than the `png` crate's default (level 6 on one thread) writes, in about a
/// fifth of its time on two cores (CONTRIBUTING.md, Speed).
const LEVEL: u32 = 4;

/// Filtered bytes a band aims for: enough that joining bands costs nothing measurable in size
/// (each starts without its predecessor's window), small enough that a band stays in cache
/// and both cores have several.
const BAND_BYTES: usize = 1 << 20;

/// Writes an RGB image as an sRGB PNG, with each metadata entry as a text chunk (iTXt, so any
/// Unicode survives). Atomic.
pub fn write_png(out: &mut Output<'_>, image: &RgbImage, metadata: &Metadata) -> Result<()> {
    out.write(|file| {
        let mut out = BufWriter::new(file);
        encode_png(&mut out, image, metadata)?;
        out.flush()
    })
}

/// Writes a PNG of `width` × `height` whose RGB row j (0 on top, 3 bytes a pixel) `row(j,
/// buffer)` fills, called from any thread, each row once or twice (a band's first row is also
/// the row above the next band's). Atomic.
pub fn write_png_rows(
    out: &mut Output<'_>,
    (width, height): (u32, u32),
    metadata: &Metadata,
    row: impl Fn(u32, &mut [u8]) + Sync,
) -> Result<()> {
    out.write(|file| {
        let mut out = BufWriter::new(file);
        encode_png_rows(&mut out, (width, height), metadata, row)?;
        out.flush()
    })
}

/// Encodes an RGB image as PNG into any writer.
pub fn encode_png<W: Write>(out: W, image: &RgbImage, metadata: &Metadata) -> io::Result<()> {
    let stride = 3 * image.width() as usize;
    let raw = image.as_raw();
    encode_png_rows(out, image.dimensions(), metadata, |j, buf| {
        let start = j as usize * stride;
        buf.copy_from_slice(&raw[start..start + stride]);
    })
}

/// Encodes the rows `row` fills (see [`write_png_rows`]) as PNG into any writer.
pub fn encode_png_rows<W: Write>(
    out: W,
    (width, height): (u32, u32),
    metadata: &Metadata,
    row: impl Fn(u32, &mut [u8]) + Sync,
) -> io::Result<()> {
    let mut encoder = png::Encoder::new(out, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    for (key, value) in &metadata.entries {
        encoder
            .add_itxt_chunk(key.clone(), value.clone())
            .map_err(io::Error::other)?;
    }
    let mut writer = encoder.write_header().map_err(io::Error::other)?;
    let stride = 3 * width as usize;
    let rows = (BAND_BYTES / (stride + 1)).max(1) as u32;
    let bands: Vec<(u32, u32)> = (0..height)
        .step_by(rows as usize)
        .map(|s| (s, (s + rows).min(height)))
        .collect();
    let last = bands.len().saturating_sub(1);
    let parts = bands
        .par_iter()
        .enumerate()
        .map(|(k, &(start, end))| band(&row, stride, (start, end), k == last))
        .collect::<io::Result<Vec<Band>>>()?;
    // One zlib stream over the IDAT chunks: the header (deflate, 32K window, level 2–5 in
    // FLEVEL, RFC 1950) before the first band, the combined checksum after the last.
    const ZLIB_HEADER: [u8; 2] = [0x78, 0x5E];
    let mut adler = 1;
    for (k, part) in parts.iter().enumerate() {
        let data = if k == 0 {
            [&ZLIB_HEADER[..], &part.deflated].concat()
        } else {
            part.deflated.clone()
        };
        writer
            .write_chunk(png::chunk::IDAT, &data)
            .map_err(io::Error::other)?;
        adler = adler32_combine(adler, part.adler, part.len);
    }
    writer
        .write_chunk(png::chunk::IDAT, &adler.to_be_bytes())
        .map_err(io::Error::other)?;
    writer.finish().map_err(io::Error::other)
}

/// A band of rows, filtered and deflated.
struct Band {
    /// The raw deflate data: ends with a sync flush, or (the last band) the final block.
    deflated: Vec<u8>,
    /// The Adler-32 of the band's filtered bytes.
    adler: u32,
    /// How many filtered bytes it holds.
    len: u64,
}

/// Rows `start..end` filtered (each after the row above it, the image's first after zeros)
/// and deflated.
fn band(
    row: &(impl Fn(u32, &mut [u8]) + Sync),
    stride: usize,
    (start, end): (u32, u32),
    last: bool,
) -> io::Result<Band> {
    let mut above = vec![0u8; stride];
    if start > 0 {
        row(start - 1, &mut above);
    }
    let mut current = vec![0u8; stride];
    let mut scratch = Filters::new(stride);
    let mut filtered = Vec::with_capacity((end - start) as usize * (stride + 1));
    for j in start..end {
        row(j, &mut current);
        scratch.push_best(&above, &current, &mut filtered);
        std::mem::swap(&mut above, &mut current);
    }
    let adler = simd_adler32::adler32(&filtered.as_slice());
    let flush = if last {
        FlushCompress::Finish
    } else {
        FlushCompress::Sync
    };
    let deflated = deflate(&filtered, flush)?;
    Ok(Band {
        deflated,
        adler,
        len: filtered.len() as u64,
    })
}

/// Raw deflate of `data` at [`LEVEL`], ended by `flush` (a sync flush or the final block).
fn deflate(data: &[u8], flush: FlushCompress) -> io::Result<Vec<u8>> {
    let mut c = Compress::new(Compression::new(LEVEL), false);
    let mut out = Vec::with_capacity(data.len() / 4 + 1024);
    loop {
        if out.capacity() - out.len() < 1024 {
            out.reserve(out.capacity());
        }
        let consumed = c.total_in() as usize;
        let status = c
            .compress_vec(&data[consumed..], &mut out, flush)
            .map_err(io::Error::other)?;
        let all_in = c.total_in() as usize == data.len();
        match status {
            Status::StreamEnd => return Ok(out),
            // A sync flush is complete once all input is taken and output space is left over.
            _ if all_in && flush == FlushCompress::Sync && out.len() < out.capacity() => {
                return Ok(out);
            }
            _ => {}
        }
    }
}

/// The checksum of two pieces joined from theirs, `len_b` the second's length: zlib's
/// `adler32_combine` (RFC 1950's Adler-32: s1 = 1 + Σ bytes, s2 = Σ s1, both mod 65521).
fn adler32_combine(a: u32, b: u32, len_b: u64) -> u32 {
    const BASE: u64 = 65521;
    let rem = len_b % BASE;
    let (a1, a2) = (u64::from(a & 0xffff), u64::from(a >> 16));
    let (b1, b2) = (u64::from(b & 0xffff), u64::from(b >> 16));
    let s1 = (a1 + b1 + BASE - 1) % BASE;
    let s2 = (rem * a1 % BASE + a2 + b2 + BASE - rem) % BASE;
    (s1 | (s2 << 16)) as u32
}

/// The five filters of a row, tried in turn (3 bytes a pixel).
struct Filters {
    candidate: Vec<u8>,
    best: Vec<u8>,
}

impl Filters {
    fn new(stride: usize) -> Self {
        Self {
            candidate: vec![0; stride],
            best: vec![0; stride],
        }
    }

    /// Appends the filter type byte and the filtered row with the least sum of absolute
    /// values (the bytes read as signed), the first such filter on a tie.
    fn push_best(&mut self, above: &[u8], row: &[u8], out: &mut Vec<u8>) {
        let mut best = (u64::MAX, 0u8);
        for kind in 0..5u8 {
            filter(kind, above, row, &mut self.candidate);
            // At most 128 a byte: sums of 64 KiB chunks fit a u32 (and vectorise as such).
            let cost: u64 = self
                .candidate
                .chunks(1 << 16)
                .map(|chunk| {
                    let sum: u32 = chunk
                        .iter()
                        .map(|&v| u32::from((v as i8).unsigned_abs()))
                        .sum();
                    u64::from(sum)
                })
                .sum();
            if cost < best.0 {
                best = (cost, kind);
                std::mem::swap(&mut self.best, &mut self.candidate);
            }
        }
        out.push(best.1);
        out.extend_from_slice(&self.best);
    }
}

/// Filters `row` (after `above`) with PNG filter type `kind`: 0 none, 1 sub, 2 up, 3 average,
/// 4 Paeth (ISO/IEC 15948, 9.2), a pixel being 3 bytes. Written as loops over whole slices
/// (the first pixel, whose left neighbours are 0, apart), which the compiler vectorises.
fn filter(kind: u8, above: &[u8], row: &[u8], out: &mut [u8]) {
    const BPP: usize = 3;
    let n = row.len();
    let head = BPP.min(n);
    for i in 0..head {
        let (x, b) = (row[i], above[i]);
        // Left and upper left are 0 here: average predicts b / 2 and Paeth b.
        out[i] = match kind {
            0 | 1 => x,
            3 => x.wrapping_sub(b / 2),
            _ => x.wrapping_sub(b),
        };
    }
    if n <= BPP {
        return;
    }
    let (x, a) = (&row[BPP..], &row[..n - BPP]);
    let (b, c) = (&above[BPP..], &above[..n - BPP]);
    let out = &mut out[BPP..];
    match kind {
        0 => out.copy_from_slice(x),
        1 => {
            for ((o, &x), &a) in out.iter_mut().zip(x).zip(a) {
                *o = x.wrapping_sub(a);
            }
        }
        2 => {
            for ((o, &x), &b) in out.iter_mut().zip(x).zip(b) {
                *o = x.wrapping_sub(b);
            }
        }
        3 => {
            for (((o, &x), &a), &b) in out.iter_mut().zip(x).zip(a).zip(b) {
                *o = x.wrapping_sub(((u16::from(a) + u16::from(b)) >> 1) as u8);
            }
        }
        _ => {
            for ((((o, &x), &a), &b), &c) in out.iter_mut().zip(x).zip(a).zip(b).zip(c) {
                *o = x.wrapping_sub(paeth(a, b, c));
            }
        }
    }
}

/// The Paeth predictor: of left, above and upper left, the one nearest left + above − upper
/// left (ties to left, then above), as selects rather than branches.
#[inline(always)]
fn paeth(a: u8, b: u8, c: u8) -> u8 {
    let (a16, b16, c16) = (i16::from(a), i16::from(b), i16::from(c));
    // p − a = b − c, p − b = a − c, p − c = a + b − 2c.
    let pa = (b16 - c16).abs();
    let pb = (a16 - c16).abs();
    let pc = (a16 + b16 - 2 * c16).abs();
    let b_or_c = if pb <= pc { b } else { c };
    if pa <= pb && pa <= pc { a } else { b_or_c }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    fn decode(bytes: &[u8]) -> (png::Info<'static>, Vec<u8>) {
        let mut r = png::Decoder::new(io::Cursor::new(bytes))
            .read_info()
            .unwrap();
        let mut buf = vec![0; r.output_buffer_size().unwrap()];
        let frame = r.next_frame(&mut buf).unwrap();
        buf.truncate(frame.buffer_size());
        (r.info().clone(), buf)
    }

    /// The IDAT chunks' data joined: the zlib stream.
    fn zlib_stream(bytes: &[u8]) -> Vec<u8> {
        let mut at = 8;
        let mut stream = Vec::new();
        while at + 8 <= bytes.len() {
            let len = u32::from_be_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
            if &bytes[at + 4..at + 8] == b"IDAT" {
                stream.extend_from_slice(&bytes[at + 8..at + 8 + len]);
            }
            at += 12 + len;
        }
        stream
    }

    fn image(w: u32, h: u32, seed: u64) -> RgbImage {
        let mut rand = crate::test_rng::uniform(seed);
        RgbImage::from_fn(w, h, |x, y| {
            // Smooth like a heatmap in one half, noise in the other.
            if x < w / 2 {
                image::Rgb([(x * 3 + y) as u8, (y * 2) as u8, (x ^ y) as u8])
            } else {
                let mut v = || ((rand() + 1.0) * 127.5) as u8;
                image::Rgb([v(), v(), v()])
            }
        })
    }

    /// Decoded by the `png` crate and by zlib's own checks (flate2's zlib decoder verifies the
    /// joined stream's Adler-32), every size from one pixel to many bands round-trips.
    #[test]
    fn every_size_round_trips_through_independent_decoders() {
        let mut meta = Metadata::software();
        meta.push("Parameters", "alpha=0.05 delta=0.1");
        for (w, h) in [
            (1, 1),
            (1, 7),
            (7, 1),
            (5, 3),
            (333, 5),
            (2048, 300),
            (64, 9000),
        ] {
            let img = image(w, h, u64::from(w * 31 + h));
            let mut bytes = Vec::new();
            encode_png(&mut bytes, &img, &meta).unwrap();
            let (info, pixels) = decode(&bytes);
            assert_eq!((info.width, info.height), (w, h));
            assert_eq!(pixels, img.as_raw().as_slice(), "{w}×{h}");
            let mut inflated = Vec::new();
            flate2::read::ZlibDecoder::new(zlib_stream(&bytes).as_slice())
                .read_to_end(&mut inflated)
                .unwrap_or_else(|e| panic!("{w}×{h}: {e}"));
            assert_eq!(inflated.len(), h as usize * (3 * w as usize + 1));
            let text: Vec<_> = info.utf8_text.iter().map(|t| t.keyword.as_str()).collect();
            assert_eq!(text, ["Software", "Parameters"]);
        }
    }

    #[test]
    fn adler32_combines_as_computed_whole() {
        let mut rand = crate::test_rng::uniform(3);
        let data: Vec<u8> = (0..200_000)
            .map(|_| ((rand() + 1.0) * 127.5) as u8)
            .collect();
        let whole = simd_adler32::adler32(&data.as_slice());
        for cut in [0, 1, 5552, 65521, 65522, 100_000, 199_999, 200_000] {
            let (a, b) = data.split_at(cut);
            let joined = adler32_combine(
                simd_adler32::adler32(&a),
                simd_adler32::adler32(&b),
                b.len() as u64,
            );
            assert_eq!(joined, whole, "cut at {cut}");
        }
        // All 0xff over 2^17 bytes: both sums wrap many times.
        let ff = vec![0xffu8; 1 << 17];
        let (a, b) = ff.split_at(70_000);
        let joined = adler32_combine(
            simd_adler32::adler32(&a),
            simd_adler32::adler32(&b),
            b.len() as u64,
        );
        assert_eq!(joined, simd_adler32::adler32(&ff.as_slice()));
    }

    /// Each filter inverts as the specification's reconstruction does.
    #[test]
    fn filters_invert() {
        let mut rand = crate::test_rng::uniform(9);
        let mut v = || ((rand() + 1.0) * 127.5) as u8;
        let above: Vec<u8> = (0..30).map(|_| v()).collect();
        let row: Vec<u8> = (0..30).map(|_| v()).collect();
        for kind in 0..5 {
            let mut f = vec![0; 30];
            filter(kind, &above, &row, &mut f);
            let mut back = vec![0u8; 30];
            for i in 0..30 {
                let a = if i >= 3 { back[i - 3] } else { 0 };
                let c = if i >= 3 { above[i - 3] } else { 0 };
                let b = above[i];
                let pred = match kind {
                    0 => 0,
                    1 => a,
                    2 => b,
                    3 => ((u16::from(a) + u16::from(b)) / 2) as u8,
                    _ => paeth(a, b, c),
                };
                back[i] = f[i].wrapping_add(pred);
            }
            assert_eq!(back, row, "filter {kind}");
        }
    }
}
