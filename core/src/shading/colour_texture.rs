//! A base colour texture (glTF's `baseColorTexture`, §3.9.2), sampled as Cycles samples the
//! Image Texture node that Blender's glTF importer wires to the same file's material, so that
//! a scene render's colours are the renderer's.
//!
//! Facts matched, each from its source:
//! - the importer (`io_scene_gltf2/blender/imp/texture.py`, shipped in `bpy` 4.5): the
//!   sampler's wrap modes become the node's extension (REPEAT, CLAMP_TO_EDGE as EXTEND,
//!   MIRRORED_REPEAT as MIRROR; glTF's default REPEAT), and its filters become the node's
//!   interpolation: *Closest* where both are NEAREST (mipmap variants as their base) or one is
//!   NEAREST and the other unset, *Linear* otherwise;
//! - Cycles 4.5 (`kernel/device/cpu/image.h`, `TextureInterpolator`): texel coordinates
//!   u · width and v · height with v = 1 − t (Blender's uvs run up, rows from the bottom),
//!   `frac` truncating toward zero then stepping down below 0, linear weights about texel
//!   centres (−0.5) in the order `(1−ty)(1−tx)·a + (1−ty)tx·b + ty(1−tx)·c + ty·tx·d`, and its
//!   `wrap_periodic`, `wrap_clamp` and `wrap_mirror`; an 8-bit channel read as c · (1/255);
//! - Cycles 4.5 (`scene/image.cpp`, `kernel/svm/image.h`): an sRGB image stays encoded, is
//!   filtered encoded, and is decoded afterwards (`NODE_IMAGE_COMPRESS_AS_SRGB`), with
//!   `color_srgb_to_linear` (`util/color.h`): c < 0.04045 → max(c, 0) / 12.92, else
//!   ((c + 0.055) / 1.055)^2.4, in single precision.
//!
//! A 16-bit texture is another path in Blender: its image loader reads anything deeper than 8
//! bits into a float buffer and converts it to scene linear at load, so Cycles filters linear
//! values. The tool does the same: each texel c · (1/65535) decoded first (through a table of
//! all 65 536 codes), then filtered. The parity suite renders both depths against Cycles.
//! Alpha is not read (the tool draws opaque surfaces); the loader notes a texture whose alpha
//! is below 1 anywhere.

use super::normal_map::decode_bounded;
use crate::Result;
use glam::{Vec2, Vec3};
use image::DynamicImage;
use std::fmt;
use std::path::Path;

/// How texture coordinates outside [0, 1) are read along one axis (glTF's sampler `wrapS` /
/// `wrapT`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Wrap {
    /// The texture repeats (glTF REPEAT, the default; Cycles' REPEAT).
    #[default]
    Repeat,
    /// The edge texels extend (glTF CLAMP_TO_EDGE; Cycles' EXTEND).
    Clamp,
    /// Every other repeat is mirrored (glTF MIRRORED_REPEAT; Cycles' MIRROR).
    Mirror,
}

impl Wrap {
    /// glTF's sampler wrap mode (§5.26: 10497 REPEAT, 33071 CLAMP_TO_EDGE, 33648
    /// MIRRORED_REPEAT).
    pub fn from_gltf(mode: gltf::texture::WrappingMode) -> Self {
        use gltf::texture::WrappingMode as M;
        match mode {
            M::Repeat => Wrap::Repeat,
            M::ClampToEdge => Wrap::Clamp,
            M::MirroredRepeat => Wrap::Mirror,
        }
    }

    /// Texel index `i` of an axis `n` texels long, wrapped: Cycles' `wrap_periodic`,
    /// `wrap_clamp` and `wrap_mirror`.
    fn index(self, i: i32, n: i32) -> usize {
        let j = match self {
            Wrap::Repeat => i.rem_euclid(n),
            Wrap::Clamp => i.clamp(0, n - 1),
            Wrap::Mirror => {
                let m = (i + i32::from(i < 0)).unsigned_abs() % (2 * n as u32);
                let m = m as i32;
                if m >= n { 2 * n - m - 1 } else { m }
            }
        };
        j as usize
    }
}

/// How texels are blended between their centres.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Filter {
    /// Bilinear (Cycles' Linear).
    #[default]
    Linear,
    /// The nearest texel (Cycles' Closest).
    Closest,
}

impl Filter {
    /// The interpolation Blender's importer picks for a glTF sampler's `minFilter` and
    /// `magFilter` (see the module).
    pub fn from_gltf(
        min: Option<gltf::texture::MinFilter>,
        mag: Option<gltf::texture::MagFilter>,
    ) -> Self {
        use gltf::texture::{MagFilter, MinFilter};
        let min_nearest = min.map(|m| {
            matches!(
                m,
                MinFilter::Nearest
                    | MinFilter::NearestMipmapNearest
                    | MinFilter::NearestMipmapLinear
            )
        });
        let mag_nearest = mag.map(|m| m == MagFilter::Nearest);
        match (min_nearest, mag_nearest) {
            (Some(true), Some(true)) | (Some(true), None) | (None, Some(true)) => Filter::Closest,
            _ => Filter::Linear,
        }
    }
}

/// The texels as decoded, three channels each, rows from the top.
#[derive(Clone)]
enum Texels {
    /// sRGB-encoded, filtered encoded.
    U8(Vec<[u8; 3]>),
    /// sRGB-encoded, each decoded before filtering ([`linear_u16`]).
    U16(Vec<[u16; 3]>),
}

/// The linear value of every 16-bit code: [`srgb_to_linear`] of c · (1/65535).
fn linear_u16(c: u16) -> f32 {
    static TABLE: std::sync::OnceLock<Vec<f32>> = std::sync::OnceLock::new();
    let table = TABLE.get_or_init(|| {
        let f = 1.0 / 65535.0;
        (0..=u16::MAX)
            .map(|c| srgb_to_linear(f32::from(c) * f))
            .collect()
    });
    table[usize::from(c)]
}

/// A loaded base colour texture (see the module).
#[derive(Clone)]
pub struct ColourTexture {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// The file's name, or the image's in its glTF file.
    pub name: String,
    /// Along s and along t.
    pub wrap: [Wrap; 2],
    /// Between texels.
    pub filter: Filter,
    /// Whether some texel's alpha is below 1 (not read: see the module).
    pub translucent: bool,
    texels: Texels,
}

impl fmt::Debug for ColourTexture {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({}×{})", self.name, self.width, self.height)
    }
}

impl ColourTexture {
    /// Decodes an image file's bytes (bounded as maps are: [`super::normal_map`]); `path`
    /// names it in messages and gives the texture its name. Linear, repeating.
    pub fn from_bytes(bytes: &[u8], path: &Path) -> Result<Self> {
        let (image, name) = decode_bounded(bytes, path)?;
        Ok(Self::from_image(&image, name))
    }

    /// The texture of a decoded image: 16-bit layouts kept at 16 bits, every other as 8.
    pub fn from_image(image: &DynamicImage, name: String) -> Self {
        let (width, height) = (image.width(), image.height());
        let (texels, translucent) = match image {
            DynamicImage::ImageRgb16(_)
            | DynamicImage::ImageRgba16(_)
            | DynamicImage::ImageLuma16(_)
            | DynamicImage::ImageLumaA16(_) => {
                let rgba = image.to_rgba16();
                let translucent = rgba.pixels().any(|p| p[3] < u16::MAX);
                let t = rgba.pixels().map(|p| [p[0], p[1], p[2]]).collect();
                (Texels::U16(t), translucent)
            }
            _ => {
                let rgba = image.to_rgba8();
                let translucent = rgba.pixels().any(|p| p[3] < u8::MAX);
                let t = rgba.pixels().map(|p| [p[0], p[1], p[2]]).collect();
                (Texels::U8(t), translucent)
            }
        };
        Self {
            width,
            height,
            name,
            wrap: [Wrap::Repeat; 2],
            filter: Filter::Linear,
            translucent,
            texels,
        }
    }

    /// The texture read with `wrap` and `filter`.
    pub fn with_sampler(mut self, wrap: [Wrap; 2], filter: Filter) -> Self {
        self.wrap = wrap;
        self.filter = filter;
        self
    }

    /// The texture in words, for a caption or a message: "base colour texture 'wood.png'
    /// (1024×1024, linear)".
    pub fn describe(&self) -> String {
        let filter = match self.filter {
            Filter::Linear => "linear",
            Filter::Closest => "closest",
        };
        format!(
            "base colour texture '{}' ({}×{}, {filter})",
            self.name, self.width, self.height
        )
    }

    /// Bytes held by the texels.
    pub fn bytes(&self) -> usize {
        match &self.texels {
            Texels::U8(t) => t.len() * 3,
            Texels::U16(t) => t.len() * 6,
        }
    }

    /// The texel at column `x`, row `y` counted from the bottom, as it is filtered: an 8-bit
    /// one encoded, in [0, 1]; a 16-bit one linear.
    #[inline]
    fn read(&self, x: usize, y_up: usize) -> Vec3 {
        let i = (self.height as usize - 1 - y_up) * self.width as usize + x;
        match &self.texels {
            Texels::U8(t) => {
                let f = 1.0 / 255.0;
                Vec3::from_array(t[i].map(|c| f32::from(c) * f))
            }
            Texels::U16(t) => Vec3::from_array(t[i].map(linear_u16)),
        }
    }

    /// The linear colour at texture point `st` (glTF's: s right, t down the image): an 8-bit
    /// texture filtered encoded and then decoded from sRGB, a 16-bit one decoded and then
    /// filtered, as the module says.
    pub fn sample(&self, st: Vec2) -> Vec3 {
        let (w, h) = (self.width as i32, self.height as i32);
        let (u, v) = (st.x, 1.0 - st.y);
        let [ws, wt] = self.wrap;
        let c = match self.filter {
            Filter::Closest => {
                let (ix, _) = frac(u * w as f32);
                let (iy, _) = frac(v * h as f32);
                self.read(ws.index(ix, w), wt.index(iy, h))
            }
            Filter::Linear => {
                let (ix, tx) = frac(u * w as f32 - 0.5);
                let (iy, ty) = frac(v * h as f32 - 0.5);
                let (x0, x1) = (ws.index(ix, w), ws.index(ix.saturating_add(1), w));
                let (y0, y1) = (wt.index(iy, h), wt.index(iy.saturating_add(1), h));
                (1.0 - ty) * (1.0 - tx) * self.read(x0, y0)
                    + (1.0 - ty) * tx * self.read(x1, y0)
                    + ty * (1.0 - tx) * self.read(x0, y1)
                    + ty * tx * self.read(x1, y1)
            }
        };
        match self.texels {
            Texels::U8(_) => Vec3::from_array(c.to_array().map(srgb_to_linear)),
            Texels::U16(_) => c,
        }
    }
}

/// Cycles' `frac`: the integer part (truncated, one less below 0; saturating far outside)
/// and what is left.
fn frac(x: f32) -> (i32, f32) {
    let x = if x.is_finite() { x } else { 0.0 };
    let i = (x as i32).saturating_sub(i32::from(x < 0.0));
    // Within [0, 1) wherever x is within i32's range; clamped beyond it.
    (i, (x - i as f32).clamp(0.0, 1.0))
}

/// Cycles' `color_srgb_to_linear`, in single precision.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c < 0.04045 {
        c.max(0.0) * (1.0 / 12.92)
    } else {
        ((c + 0.055) * (1.0 / 1.055)).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::srgb;
    use image::{Rgb, RgbImage, Rgba, RgbaImage};

    /// A 2×2 texture: red, green on top; blue, white below.
    fn quad() -> ColourTexture {
        let mut img = RgbImage::new(2, 2);
        img.put_pixel(0, 0, Rgb([255, 0, 0]));
        img.put_pixel(1, 0, Rgb([0, 255, 0]));
        img.put_pixel(0, 1, Rgb([0, 0, 255]));
        img.put_pixel(1, 1, Rgb([255, 255, 255]));
        ColourTexture::from_image(&DynamicImage::ImageRgb8(img), "quad".into())
    }

    #[test]
    fn the_decode_is_the_srgb_curve() {
        for k in 0..=255u8 {
            let c = f32::from(k) / 255.0;
            let exact = srgb::decode(f64::from(c)) as f32;
            assert!(
                (srgb_to_linear(c) - exact).abs() <= 2e-6 * exact.max(1e-3),
                "{k}"
            );
        }
        assert_eq!(srgb_to_linear(-0.5), 0.0);
        assert_eq!(srgb_to_linear(1.0), 1.0);
    }

    #[test]
    fn texel_centres_read_their_own_colour_with_t_down_the_image() {
        let t = quad();
        for filter in [Filter::Linear, Filter::Closest] {
            let t = t.clone().with_sampler([Wrap::Repeat; 2], filter);
            assert_eq!(t.sample(Vec2::new(0.25, 0.25)), Vec3::X, "{filter:?}");
            assert_eq!(t.sample(Vec2::new(0.75, 0.25)), Vec3::Y);
            assert_eq!(t.sample(Vec2::new(0.25, 0.75)), Vec3::Z);
            assert_eq!(t.sample(Vec2::new(0.75, 0.75)), Vec3::ONE);
        }
    }

    #[test]
    fn linear_filtering_blends_encoded_values_then_decodes() {
        let t = quad();
        // Midway between red and green: each channel encoded 0.5, decoded once.
        let c = t.sample(Vec2::new(0.5, 0.25));
        let half = srgb_to_linear(0.5);
        assert!(
            (c - Vec3::new(half, half, 0.0)).abs().max_element() < 1e-6,
            "{c}"
        );
        // Not the mean of the linear values (which would be 0.5).
        assert!(half < 0.25);
        // Closest picks one texel.
        let closest = t.with_sampler([Wrap::Repeat; 2], Filter::Closest);
        assert_eq!(closest.sample(Vec2::new(0.49, 0.25)), Vec3::X);
        assert_eq!(closest.sample(Vec2::new(0.51, 0.25)), Vec3::Y);
    }

    #[test]
    fn each_wrap_reads_outside_the_square_as_its_renderer_does() {
        let t = quad();
        let at = |wrap, s: f32| {
            t.clone()
                .with_sampler([wrap, Wrap::Repeat], Filter::Closest)
                .sample(Vec2::new(s, 0.25))
        };
        // Texel columns: 0 red, 1 green. s = 1.25 is column 2; s = −0.25 column −1.
        assert_eq!(at(Wrap::Repeat, 1.25), Vec3::X);
        assert_eq!(at(Wrap::Repeat, -0.25), Vec3::Y);
        assert_eq!(at(Wrap::Clamp, 1.25), Vec3::Y);
        assert_eq!(at(Wrap::Clamp, -0.25), Vec3::X);
        assert_eq!(at(Wrap::Mirror, 1.25), Vec3::Y);
        assert_eq!(at(Wrap::Mirror, 1.75), Vec3::X);
        assert_eq!(at(Wrap::Mirror, -0.25), Vec3::X);
        assert_eq!(at(Wrap::Mirror, -0.75), Vec3::Y);
        // Cycles' wrap_mirror, written as its source has it, over a wide range.
        let cycles = |x: i32, n: i32| {
            let m = (x + i32::from(x < 0)).abs() % (2 * n);
            if m >= n { 2 * n - m - 1 } else { m }
        };
        for n in 1..6 {
            for x in -40..40 {
                assert_eq!(
                    Wrap::Mirror.index(x, n),
                    cycles(x, n) as usize,
                    "{x} of {n}"
                );
                assert!(Wrap::Repeat.index(x, n) < n as usize);
                assert!(Wrap::Clamp.index(x, n) < n as usize);
            }
        }
    }

    #[test]
    fn any_coordinate_reads_a_colour_in_the_unit_cube() {
        let t = quad();
        let mut rng = crate::test_rng::uniform(7);
        for wrap in [Wrap::Repeat, Wrap::Clamp, Wrap::Mirror] {
            for filter in [Filter::Linear, Filter::Closest] {
                let t = t.clone().with_sampler([wrap; 2], filter);
                for _ in 0..2000 {
                    let st = Vec2::new(rng() * 40.0, rng() * 40.0);
                    let c = t.sample(st);
                    assert!(c.is_finite() && c.min_element() >= 0.0 && c.max_element() <= 1.0);
                }
                for s in [f32::NAN, f32::INFINITY, -1e30, 1e30, f32::MAX] {
                    let c = t.sample(Vec2::new(s, s));
                    assert!(c.is_finite() && c.min_element() >= 0.0 && c.max_element() <= 1.0);
                }
            }
        }
    }

    #[test]
    fn sixteen_bit_texels_are_decoded_before_they_are_filtered_and_alpha_is_noted() {
        // Two texels, codes 0 and 65535 in red: midway, the mean of their linear values.
        let mut img = image::ImageBuffer::<image::Rgb<u16>, _>::new(2, 1);
        img.put_pixel(0, 0, image::Rgb([0, 32768, 65535]));
        img.put_pixel(1, 0, image::Rgb([65535, 32768, 65535]));
        let t = ColourTexture::from_image(&DynamicImage::ImageRgb16(img), "deep".into());
        let c = t.sample(Vec2::new(0.5, 0.5));
        assert!((c.x - 0.5).abs() < 1e-6, "{c}");
        assert!((c.y - srgb_to_linear(32768.0 / 65535.0)).abs() < 1e-6);
        assert_eq!(c.z, 1.0);
        assert!(!t.translucent);
        for code in [0u16, 1, 2650, 2651, 32768, 65534, 65535] {
            assert_eq!(
                linear_u16(code),
                srgb_to_linear(f32::from(code) / 65535.0),
                "{code}"
            );
        }
        let see_through = RgbaImage::from_pixel(1, 1, Rgba([10, 20, 30, 128]));
        let t = ColourTexture::from_image(&DynamicImage::ImageRgba8(see_through), "a".into());
        assert!(t.translucent);
    }

    #[test]
    fn the_samplers_filters_are_read_as_blenders_importer_reads_them() {
        use gltf::texture::{MagFilter as Mag, MinFilter as Min};
        assert_eq!(Filter::from_gltf(None, None), Filter::Linear);
        assert_eq!(
            Filter::from_gltf(Some(Min::Nearest), Some(Mag::Nearest)),
            Filter::Closest
        );
        assert_eq!(
            Filter::from_gltf(Some(Min::NearestMipmapLinear), None),
            Filter::Closest
        );
        assert_eq!(Filter::from_gltf(None, Some(Mag::Nearest)), Filter::Closest);
        assert_eq!(
            Filter::from_gltf(Some(Min::Linear), Some(Mag::Nearest)),
            Filter::Linear
        );
        assert_eq!(
            Filter::from_gltf(Some(Min::Nearest), Some(Mag::Linear)),
            Filter::Linear
        );
    }
}
