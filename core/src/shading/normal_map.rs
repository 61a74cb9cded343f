//! The user's own maps: a tangent-space normal map, or a height map read as a bump map, loaded
//! into one texture of tangent-space leans that the surfaces sample.
//!
//! A texel reads as (X, Y, Z) and a sample is Ns in tangent space n = normalize(a·X, a·Y, Z),
//! bilinearly filtered and repeating:
//! - **normal maps**: each integer channel c of b bits read as glTF 2.0 and every renderer here
//!   read it, 2c/(2^b − 1) − 1, so the byte 128 is +1/255 and a baker's "flat" texel
//!   (128, 128, 255) leans 0.3°; or, as an option ([`MapDecode::Symmetric`]), as
//!   (c − 2^(b−1)) / (2^(b−1) − 1), which reads 128 as exactly 0; float channels as 2c − 1,
//!   or as stored where a float file holds negative values (signed normals). Y is negated for DirectX-convention maps
//!   (green down) so that +Y always leans toward the top of the image, as OpenGL's convention
//!   has it. a is the map strength K: it scales the tangent-plane part.
//! - **height maps**: the luminance h, its gradient by central differences (texel units, the
//!   image's top row up), and (X, Y, Z) = (−∂h/∂s, −∂h/∂t, 1) / max|∇h|, so the steepest texel
//!   has a lean of 1. a = tan(strength) then makes that texel lean exactly `strength` from Ng,
//!   as the procedural bumps do.
//!
//! An 8- or 16-bit RGB(A) normal map is kept as decoded (3 to 8 bytes a texel) and its channels
//! read when sampled, so loading costs the decoding alone; float normal maps and height maps are
//! converted once, in parallel, to (X, Y, Z) quantised to i16 (6 bytes a texel).
//!
//! Everything read is bounded: the file by [`MAX_MAP_FILE`] bytes, the image by
//! [`MAX_MAP_SIDE`] and [`MAX_MAP_PIXELS`], checked from the header before anything is decoded
//! (so a decompression bomb is refused before it costs memory), and the decoder's allocations by
//! `image`'s limits.

use crate::read::read_bounded;
use crate::renderer::MapDecode;
use crate::{Error, Result};
use glam::{Vec2, Vec3};
use image::{DynamicImage, ImageReader};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::io::Cursor;
use std::path::Path;
use std::str::FromStr;

/// The largest map file read, bytes.
pub const MAX_MAP_FILE: u64 = 512 << 20;
/// The longest side of a map, pixels.
pub const MAX_MAP_SIDE: u32 = 16384;
/// The most pixels in a map (8192 × 8192); the texture holds 6 bytes a pixel.
pub const MAX_MAP_PIXELS: u64 = 1 << 26;

/// Which way a normal map's green channel points.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum YConvention {
    /// Green toward the top of the image (OpenGL, Blender, MoonRay).
    #[default]
    Gl,
    /// Green toward the bottom of the image (DirectX, Unreal).
    Dx,
}

impl YConvention {
    /// Both conventions.
    pub const ALL: [YConvention; 2] = [YConvention::Gl, YConvention::Dx];

    /// The id on the command line.
    pub fn id(self) -> &'static str {
        match self {
            YConvention::Gl => "gl",
            YConvention::Dx => "dx",
        }
    }
}

impl FromStr for YConvention {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "gl" | "opengl" => Ok(YConvention::Gl),
            "dx" | "directx" => Ok(YConvention::Dx),
            _ => Err(Error::UnknownChoice {
                name: "normal-y",
                value: s.to_owned(),
                allowed: "gl (OpenGL, green up) or dx (DirectX, green down)",
            }),
        }
    }
}

impl fmt::Display for YConvention {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

/// What a map file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MapKind {
    /// A tangent-space normal map.
    Normal(YConvention),
    /// A height map, read as a bump map.
    Height,
}

/// A loaded map: its leans, its size and where it came from.
#[derive(Clone)]
pub struct NormalMap {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// What the file held.
    pub kind: MapKind,
    /// The file's name (its last path component), for captions.
    pub name: String,
    texels: Texels,
    /// −1 for a DirectX map's Y, applied when read.
    y_sign: f32,
    /// How an integer texel is read (float maps are converted at load and ignore it).
    pub decode: MapDecode,
}

/// A map's texels as stored.
#[derive(Clone)]
enum Texels {
    /// 8-bit channels as decoded, `stride` (3 or 4) to a texel: a normal map.
    U8 { data: Vec<u8>, stride: usize },
    /// 16-bit channels as decoded, `stride` (3 or 4) to a texel: a normal map.
    U16 { data: Vec<u16>, stride: usize },
    /// (X, Y, Z) × [`Q`], converted at load.
    I16(Vec<[i16; 3]>),
}

impl Texels {
    /// Texel `i` as (X, Y, Z) in [−1, 1], before the Y convention.
    #[inline]
    fn get(&self, i: usize, decode: MapDecode) -> Vec3 {
        match self {
            Texels::U8 { data, stride } => {
                let c = &data[i * stride..i * stride + 3];
                Vec3::new(decode.u8(c[0]), decode.u8(c[1]), decode.u8(c[2]))
            }
            Texels::U16 { data, stride } => {
                let c = &data[i * stride..i * stride + 3];
                Vec3::new(decode.u16(c[0]), decode.u16(c[1]), decode.u16(c[2]))
            }
            Texels::I16(t) => {
                let t = t[i];
                Vec3::new(f32::from(t[0]), f32::from(t[1]), f32::from(t[2])) / Q
            }
        }
    }

    fn bytes(&self) -> usize {
        match self {
            Texels::U8 { data, .. } => data.len(),
            Texels::U16 { data, .. } => data.len() * 2,
            Texels::I16(t) => t.len() * 6,
        }
    }
}

impl fmt::Debug for NormalMap {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({}×{})", self.name, self.width, self.height)
    }
}

/// i16 steps per unit.
const Q: f32 = i16::MAX as f32;

impl NormalMap {
    /// Reads a map file: PNG (8 or 16 bits), JPEG, TIFF or OpenEXR, bounded as the module says.
    pub fn load(path: &Path, kind: MapKind) -> Result<Self> {
        let bytes = read_bounded(path, MAX_MAP_FILE, "map")?;
        Self::from_bytes(&bytes, kind, path)
    }

    /// Decodes a map file's bytes; `path` names it in messages and gives the map its name.
    pub fn from_bytes(bytes: &[u8], kind: MapKind, path: &Path) -> Result<Self> {
        let (image, name) = decode_bounded(bytes, path)?;
        Ok(Self::from_image(image, kind, name))
    }

    /// The map of a decoded image (kept as it is where it can be: see the module).
    pub fn from_image(image: DynamicImage, kind: MapKind, name: String) -> Self {
        let (width, height) = (image.width(), image.height());
        let y_sign = if kind == MapKind::Normal(YConvention::Dx) {
            -1.0
        } else {
            1.0
        };
        let texels = match (kind, image) {
            (MapKind::Normal(_), DynamicImage::ImageRgb8(b)) => Texels::U8 {
                data: b.into_raw(),
                stride: 3,
            },
            (MapKind::Normal(_), DynamicImage::ImageRgba8(b)) => Texels::U8 {
                data: b.into_raw(),
                stride: 4,
            },
            (MapKind::Normal(_), DynamicImage::ImageRgb16(b)) => Texels::U16 {
                data: b.into_raw(),
                stride: 3,
            },
            (MapKind::Normal(_), DynamicImage::ImageRgba16(b)) => Texels::U16 {
                data: b.into_raw(),
                stride: 4,
            },
            (MapKind::Normal(_), image) => Texels::I16(normal_texels(&image)),
            (MapKind::Height, image) => Texels::I16(height_texels(&image)),
        };
        Self {
            width,
            height,
            kind,
            name,
            texels,
            y_sign,
            decode: MapDecode::default(),
        }
    }

    /// The map read with `decode` (see [`MapDecode`]).
    pub fn with_decode(mut self, decode: MapDecode) -> Self {
        self.decode = decode;
        self
    }

    /// The tangent-space shading normal at texture point `st` (texels span [0, 1) and repeat;
    /// t runs down the image), with lean `a` (see the module): bilinear, then normalised.
    /// Z is kept at least 1/64 so that a map never turns Ns below the surface.
    pub fn sample(&self, st: Vec2, a: f32) -> Vec3 {
        let v = self.texel(st);
        Vec3::new(a * v.x, a * v.y, v.z.max(1.0 / 64.0)).normalize()
    }

    /// The texel (X, Y, Z) at texture point `st` (as [`Self::sample`]), bilinearly filtered
    /// as decoded, the Y convention applied, neither scaled nor normalised: what a renderer's
    /// normal-map node reads before its strength and tangent frame.
    pub fn texel(&self, st: Vec2) -> Vec3 {
        let (w, h) = (self.width as usize, self.height as usize);
        let fx = st.x.rem_euclid(1.0) * w as f32 - 0.5;
        let fy = st.y.rem_euclid(1.0) * h as f32 - 0.5;
        let (x0, y0) = (fx.floor(), fy.floor());
        let (tx, ty) = (fx - x0, fy - y0);
        let wrap = |v: f32, n: usize| (v as isize).rem_euclid(n as isize) as usize;
        let (xa, xb) = (wrap(x0, w), wrap(x0 + 1.0, w));
        let (ya, yb) = (wrap(y0, h), wrap(y0 + 1.0, h));
        let at = |x: usize, y: usize| self.texels.get(y * w + x, self.decode);
        let top = at(xa, ya).lerp(at(xb, ya), tx);
        let bottom = at(xa, yb).lerp(at(xb, yb), tx);
        top.lerp(bottom, ty) * Vec3::new(1.0, self.y_sign, 1.0)
    }

    /// Bytes held by the texture.
    pub fn bytes(&self) -> usize {
        self.texels.bytes()
    }
}

/// Decodes an image file's bytes as a map or texture is read, bounded as the module says
/// (the size from the header first, then the decoder's allocations), with the file's name for
/// captions; `path` names it in messages.
pub(crate) fn decode_bounded(bytes: &[u8], path: &Path) -> Result<(DynamicImage, String)> {
    let bad = |message: String| Error::MapFile {
        path: path.to_path_buf(),
        message: message.replace(['\n', '\r'], " "),
    };
    let reader = || {
        ImageReader::new(Cursor::new(bytes))
            .with_guessed_format()
            .map_err(|e| bad(e.to_string()))
    };
    let r = reader()?;
    if r.format().is_none() {
        return Err(bad(
            "not an image this tool reads (PNG, JPEG, TIFF or OpenEXR)".into(),
        ));
    }
    let (w, h) = r.into_dimensions().map_err(|e| bad(e.to_string()))?;
    check_size(w, h).map_err(|e| bad(e.to_string()))?;
    let mut r = reader()?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_MAP_SIDE);
    limits.max_image_height = Some(MAX_MAP_SIDE);
    // The decoded image at 16 bytes a pixel at most (RGBA float), and a little more.
    limits.max_alloc = Some(u64::from(w) * u64::from(h) * 16 + (64 << 20));
    r.limits(limits);
    let image = r.decode().map_err(|e| bad(e.to_string()))?;
    let name = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into(),
    );
    Ok((image, name))
}

/// Why an image's size cannot be a map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
enum SizeFault {
    /// No pixels.
    #[error("the image is {0}×{1}; a map needs at least one pixel")]
    Empty(u32, u32),
    /// Beyond [`MAX_MAP_SIDE`] a side or [`MAX_MAP_PIXELS`] in all.
    #[error(
        "the image is {0}×{1}; a map may be at most {MAX_MAP_SIDE} pixels a side and {mp} megapixels",
        mp = MAX_MAP_PIXELS >> 20
    )]
    TooLarge(u32, u32),
}

/// Refuses an empty or too large image.
fn check_size(w: u32, h: u32) -> std::result::Result<(), SizeFault> {
    if w == 0 || h == 0 {
        return Err(SizeFault::Empty(w, h));
    }
    if w > MAX_MAP_SIDE || h > MAX_MAP_SIDE || u64::from(w) * u64::from(h) > MAX_MAP_PIXELS {
        return Err(SizeFault::TooLarge(w, h));
    }
    Ok(())
}

fn quantise(v: Vec3) -> [i16; 3] {
    v.clamp(Vec3::NEG_ONE, Vec3::ONE)
        .to_array()
        .map(|c| (c * Q).round() as i16)
}

/// Every pixel as rgb through `f`, without a full-size float copy for the integer formats:
/// integers in [0, 1] by default, or with `signed` as (c − 2^(b−1)) / (2^(b−1) − 1) in
/// [−1, 1]; floats as stored.
fn for_each_rgb(image: &DynamicImage, signed: bool, mut f: impl FnMut([f32; 3])) {
    let n8 = |c: u8| {
        if signed {
            ((f32::from(c) - 128.0) / 127.0).max(-1.0)
        } else {
            f32::from(c) / 255.0
        }
    };
    let n16 = |c: u16| {
        if signed {
            ((f32::from(c) - 32768.0) / 32767.0).max(-1.0)
        } else {
            f32::from(c) / 65535.0
        }
    };
    match image {
        DynamicImage::ImageRgb8(b) => b.pixels().for_each(|p| f(p.0.map(n8))),
        DynamicImage::ImageRgba8(b) => b.pixels().for_each(|p| f([p[0], p[1], p[2]].map(n8))),
        DynamicImage::ImageLuma8(b) => b.pixels().for_each(|p| f([n8(p[0]); 3])),
        DynamicImage::ImageLumaA8(b) => b.pixels().for_each(|p| f([n8(p[0]); 3])),
        DynamicImage::ImageRgb16(b) => b.pixels().for_each(|p| f(p.0.map(n16))),
        DynamicImage::ImageRgba16(b) => b.pixels().for_each(|p| f([p[0], p[1], p[2]].map(n16))),
        DynamicImage::ImageLuma16(b) => b.pixels().for_each(|p| f([n16(p[0]); 3])),
        DynamicImage::ImageLumaA16(b) => b.pixels().for_each(|p| f([n16(p[0]); 3])),
        DynamicImage::ImageRgb32F(b) => b.pixels().for_each(|p| f(p.0)),
        DynamicImage::ImageRgba32F(b) => b.pixels().for_each(|p| f([p[0], p[1], p[2]])),
        // Other layouts (none of the decoders above gives one today) as floats.
        other => other.to_rgb32f().pixels().for_each(|p| f(p.0)),
    }
}

/// The texels of a normal map in a layout not kept as decoded (floats, grey, grey-alpha).
fn normal_texels(image: &DynamicImage) -> Vec<[i16; 3]> {
    let texel = |p: [f32; 3]| {
        let v = Vec3::from_array(p);
        quantise(if v.is_finite() { v } else { Vec3::Z })
    };
    // Floats are signed as stored, or 2c − 1 (rows in parallel: the common EXR case).
    let floats = match image {
        DynamicImage::ImageRgb32F(b) => Some((b.as_raw(), 3)),
        DynamicImage::ImageRgba32F(b) => Some((b.as_raw(), 4)),
        _ => None,
    };
    if let Some((raw, stride)) = floats {
        let signed = raw.par_iter().any(|&c| c < 0.0);
        return raw
            .par_chunks_exact(stride)
            .map(|c| {
                let p = [c[0], c[1], c[2]];
                texel(if signed { p } else { p.map(|c| 2.0 * c - 1.0) })
            })
            .collect();
    }
    // Integer layouts, read signed by `for_each_rgb`.
    let mut out = Vec::with_capacity(image.width() as usize * image.height() as usize);
    for_each_rgb(image, true, |p| out.push(texel(p)));
    out
}

fn height_texels(image: &DynamicImage) -> Vec<[i16; 3]> {
    let (w, h) = (image.width() as usize, image.height() as usize);
    let mut heights = Vec::with_capacity(w * h);
    for_each_rgb(image, false, |p| {
        let l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        heights.push(if l.is_finite() { l } else { 0.0 });
    });
    let at = |x: usize, y: usize| heights[y * w + x];
    // ∂h/∂s to the right, ∂h/∂t toward the top of the image; both repeat like the texture.
    let slopes: Vec<Vec2> = (0..w * h)
        .into_par_iter()
        .map(|i| {
            let (x, y) = (i % w, i / w);
            let (l, r) = ((x + w - 1) % w, (x + 1) % w);
            let (up, down) = ((y + h - 1) % h, (y + 1) % h);
            Vec2::new(at(r, y) - at(l, y), at(x, up) - at(x, down)) * 0.5
        })
        .collect();
    let max = slopes
        .par_iter()
        .map(|s| s.length())
        .reduce(|| 0.0, f32::max);
    let scale = if max > 0.0 { 1.0 / max } else { 0.0 };
    slopes
        .into_par_iter()
        .map(|s| quantise((-s * scale).extend(1.0)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::{Rgb, RgbImage};

    fn uniform(rgb: [u8; 3]) -> DynamicImage {
        DynamicImage::ImageRgb8(RgbImage::from_pixel(4, 4, Rgb(rgb)))
    }

    #[test]
    fn a_flat_map_is_within_a_third_of_a_degree_of_the_geometric_normal() {
        let m = NormalMap::from_image(
            uniform([128, 128, 255]),
            MapKind::Normal(YConvention::Gl),
            "flat".into(),
        );
        for st in [Vec2::ZERO, Vec2::new(0.37, 0.81), Vec2::new(-3.2, 7.9)] {
            let n = m.sample(st, 1.0);
            assert!((n - Vec3::Z).length() < 0.01, "{n}");
        }
    }

    /// glTF 2.0 §3.9.3 and Cycles' `svm_node_normal_map` read a byte as 2c/255 − 1: the
    /// "flat" texel (128, 128, 255) is (1, 1, 255)/255, 0.318° from Z, leaning toward +X and
    /// +Y; read symmetrically it is Z exactly. 16-bit: 32768 is 1/65535.
    #[test]
    fn texels_decode_as_gltf_unless_asked_to_be_symmetric() {
        let flat = || uniform([128, 128, 255]);
        let kind = MapKind::Normal(YConvention::Gl);
        let gltf = NormalMap::from_image(flat(), kind, "flat".into());
        let t = gltf.texel(Vec2::splat(0.5));
        assert!(
            (t - Vec3::new(1.0 / 255.0, 1.0 / 255.0, 1.0)).length() < 1e-6,
            "{t}"
        );
        let lean = gltf.sample(Vec2::splat(0.5), 1.0).z.acos().to_degrees();
        assert!((lean - 0.3177).abs() < 1e-3, "{lean}°");
        let symmetric =
            NormalMap::from_image(flat(), kind, "flat".into()).with_decode(MapDecode::Symmetric);
        assert_eq!(symmetric.sample(Vec2::splat(0.5), 1.0), Vec3::Z);
        let wide = image::ImageBuffer::from_pixel(2, 2, image::Rgb([32768u16, 32768, 65535]));
        let m = NormalMap::from_image(DynamicImage::ImageRgb16(wide), kind, "16".into());
        assert!((m.texel(Vec2::ZERO).x - 1.0 / 65535.0).abs() < 1e-7);
    }

    #[test]
    fn green_up_and_green_down_lean_the_same_way_once_read() {
        // Values 8 bits hold exactly, either sign: c = 128 + 127 v.
        let lean = Vec3::new(0.0, 64.0 / 127.0, 110.0 / 127.0);
        let enc = |v: f32| (128.0 + 127.0 * v).round() as u8;
        let gl = uniform([enc(lean.x), enc(lean.y), enc(lean.z)]);
        let dx = uniform([enc(lean.x), enc(-lean.y), enc(lean.z)]);
        // Read symmetrically, where 128 ± 64 are mirror images (under glTF's 2c − 1 they
        // differ by 1/255).
        let read = |image, y, name: &str| {
            NormalMap::from_image(image, MapKind::Normal(y), name.into())
                .with_decode(MapDecode::Symmetric)
        };
        let a = read(gl, YConvention::Gl, "gl");
        let b = read(dx, YConvention::Dx, "dx");
        let (na, nb) = (
            a.sample(Vec2::splat(0.5), 1.0),
            b.sample(Vec2::splat(0.5), 1.0),
        );
        assert!((na - nb).length() < 1e-3 && na.y > 0.45, "{na} {nb}");
    }

    #[test]
    fn strength_scales_the_tangent_part() {
        let lean = uniform([200, 128, 220]);
        let m = NormalMap::from_image(lean, MapKind::Normal(YConvention::Gl), "m".into());
        let angle = |a: f32| m.sample(Vec2::ZERO, a).z.acos();
        assert!(angle(0.0) < 1e-4);
        assert!(angle(0.5) < angle(1.0) && angle(1.0) < angle(2.0));
    }

    #[test]
    fn a_height_map_leans_against_its_slope() {
        // h = sin(2π x / 64): steepest, and rising to the right, at texel 0, so Ns leans left
        // (−X) there with a lean of 1; flat along t.
        let wave = image::ImageBuffer::from_fn(64, 4, |x, _| {
            let h = (2.0 * std::f32::consts::PI * x as f32 / 64.0).sin();
            image::Luma([((0.5 + 0.45 * h) * 65535.0).round() as u16])
        });
        let m = NormalMap::from_image(DynamicImage::ImageLuma16(wave), MapKind::Height, "w".into());
        let centre_of_texel_0 = Vec2::new(0.5 / 64.0, 0.5);
        let n = m.sample(centre_of_texel_0, 1.0);
        assert!(
            (n.x + 0.5f32.sqrt()).abs() < 1e-3 && n.y.abs() < 1e-3,
            "{n}"
        );
        let strength = 30f32.to_radians();
        let n = m.sample(centre_of_texel_0, strength.tan());
        assert!((n.z.acos() - strength).abs() < 1e-3, "{}", n.z.acos());
        // Where the wave peaks (texel 16) the surface is flat.
        let n = m.sample(Vec2::new(16.5 / 64.0, 0.5), 1.0);
        assert!((n - Vec3::Z).length() < 0.01, "{n}");
    }

    #[test]
    fn sizes_are_checked_before_decoding() {
        assert!(check_size(0, 10).is_err());
        assert!(check_size(MAX_MAP_SIDE + 1, 1).is_err());
        assert!(check_size(MAX_MAP_SIDE, MAX_MAP_SIDE).is_err());
        assert!(check_size(4096, 4096).is_ok());
    }
}
