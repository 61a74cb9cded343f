//! The sphere preview: an orthographic camera looking down −z at the unit sphere, one directional
//! light, and per sample Ng, Ns and ωi, shaded as
//!   L = E · exposure · (ρ/π + f_GGX) · max(Ns·ωi, 0) · G(ng, ns, wi)
//! with the core's vector form of G (so light below the geometric horizon is culled exactly as
//! each technique defines), then the exact sRGB curve. E = π, so a white diffuse surface facing
//! the light has radiance ρ.
//!
//! [`Geometry`] caches what does not depend on the light or the technique (Ng and Ns for every
//! sample), so a change of light, α or δ re-shades without rebuilding the surface: the window's
//! path, whose memory grows with size² · spp (about 44 bytes a sample, more while it builds).
//! [`render_streamed`] and [`render_streamed_into`] are the export's path: the same bytes, with
//! memory bounded by the image (size² · 3 bytes a sphere) plus one span of at most
//! [`SPAN_SAMPLES`] samples per worker thread, whatever the sample count. Samples sit at pixel
//! centres for one sample per pixel and on the R2 low-discrepancy sequence beyond, so the same
//! settings give the same bytes.

use super::light::Light;
use super::material::Material;
use super::raw::Raw;
use super::srgb;
use super::surface::{Sampler, Surface, SurfaceKind, tilt, tilt_with};
use crate::framework::{Cosines, Frame, Point};
use crate::params::Params;
use crate::technique_ref::TechniqueRef;
use crate::{Error, Result};
use glam::{Vec2, Vec3};
use image::RgbImage;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::f32::consts::PI;
use std::sync::{Mutex, PoisonError};

/// The direction toward the camera.
pub const WO: Vec3 = Vec3::Z;
/// The radiance of the background, linear.
pub const BACKGROUND: f32 = 0.02;
/// The image plane spans [−FRAME, FRAME]², a little more than the sphere.
const FRAME: f32 = 1.06;
/// Pixels shaded together: their G is evaluated at once, and their buffers stay in cache.
const BLOCK_PIXELS: usize = 1024;
/// The most samples one worker of the streamed render holds at once (its span of pixels, with
/// their shading buffers): about 76 bytes each, so some 5 MB per rayon thread.
pub const SPAN_SAMPLES: usize = 1 << 16;

/// Everything the preview shows except the technique and its parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Scene {
    /// The surface.
    pub surface: Surface,
    /// The material.
    pub material: Material,
    /// The light.
    pub light: Light,
    /// Exposure in stops.
    pub exposure: f32,
    /// Image side in pixels.
    pub size: u32,
    /// Samples per pixel.
    pub spp: u32,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            surface: Surface::default(),
            material: Material::default(),
            light: Light::default(),
            exposure: 0.0,
            size: 256,
            spp: 1,
        }
    }
}

impl Scene {
    /// The range of image sizes.
    pub const SIZES: std::ops::RangeInclusive<u32> = 16..=4096;
    /// The range of samples per pixel.
    pub const SPP: std::ops::RangeInclusive<u32> = 1..=256;

    /// Checks every setting and names the first one out of range.
    pub fn validate(&self) -> Result<()> {
        self.surface.validate()?;
        self.light.validate()?;
        let r = self.material.roughness;
        if !(r.is_finite() && (0.01..=1.0).contains(&r)) {
            return Err(Error::OutOfRange {
                name: "roughness",
                value: r.to_string(),
                allowed: "0.01 to 1",
            });
        }
        if !(self.exposure.is_finite() && (-10.0..=10.0).contains(&self.exposure)) {
            let value = self.exposure.to_string();
            return Err(Error::OutOfRange {
                name: "exposure",
                value,
                allowed: "-10 to 10 stops",
            });
        }
        if !Self::SIZES.contains(&self.size) {
            let value = self.size.to_string();
            return Err(Error::OutOfRange {
                name: "size",
                value,
                allowed: "16 to 4096 pixels",
            });
        }
        if !Self::SPP.contains(&self.spp) {
            let value = self.spp.to_string();
            return Err(Error::OutOfRange {
                name: "spp",
                value,
                allowed: "1 to 256 samples per pixel",
            });
        }
        Ok(())
    }
}

/// Sub-pixel sample offsets: a rank-1 lattice of n points, ((k + ½)/n, (σ(k) + ½)/n) with
/// σ(k) = k·p mod n, p the whole number coprime to n nearest n/φ² (φ the golden ratio; for n a
/// Fibonacci number this is the Fibonacci lattice). Every row and every column of the n × n
/// strata holds one point, so the points' mean is the pixel's centre exactly on both axes: the
/// pixel's box integral without the sub-pixel shift a sequence's first n points carry (the R2
/// sequence's first 16 averaged (0.41, 0.46), which moved every edge 0.09 px from where a
/// renderer's unbiased samples put it). One sample is the centre.
pub fn sample_offsets(spp: u32) -> Vec<Vec2> {
    let n = spp.max(1);
    let p = lattice_generator(n);
    (0..n)
        .map(|k| {
            let y = (u64::from(k) * u64::from(p) % u64::from(n)) as f32;
            Vec2::new((k as f32 + 0.5) / n as f32, (y + 0.5) / n as f32)
        })
        .collect()
}

/// The lattice's generator for `n` points: the whole number coprime to n nearest n/φ².
fn lattice_generator(n: u32) -> u32 {
    let gcd = |mut a: u32, mut b: u32| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    let target = f64::from(n) * (1.0 - 1.0 / 1.618_033_988_749_895);
    (1..n.max(2))
        .filter(|&p| gcd(p, n) == 1)
        .min_by(|&a, &b| {
            (f64::from(a) - target)
                .abs()
                .total_cmp(&(f64::from(b) - target).abs())
        })
        .unwrap_or(1)
}

/// Ng and Ns of one sample, with cos x and sin x; a zero Ng marks a sample off the sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleGeom {
    /// The geometric normal (zero off the sphere).
    pub ng: Vec3,
    /// The shading normal (for tilt, formed at shading time from Ng and the light).
    pub ns: Vec3,
    /// cos x = Ng·Ns, clamped as [`Cosines::from_vectors`] does.
    pub cos_x: f32,
    /// sin x = |Ng × Ns|.
    pub sin_x: f32,
    /// The unit direction Ns leans toward, t̂ (zero when Ns = Ng).
    pub t_hat: Vec3,
}

impl SampleGeom {
    pub(crate) const MISS: SampleGeom = SampleGeom {
        ng: Vec3::ZERO,
        ns: Vec3::ZERO,
        cos_x: 1.0,
        sin_x: 0.0,
        t_hat: Vec3::ZERO,
    };

    pub(crate) fn new(ng: Vec3, ns: Vec3) -> Self {
        let (cos_x, sin_x) = crate::framework::cos_sin_x(ng, ns).expect("unit normals");
        let t_hat = (ns - ng.dot(ns) * ng).try_normalize().unwrap_or(Vec3::ZERO);
        Self {
            ng,
            ns,
            cos_x,
            sin_x,
            t_hat,
        }
    }

    /// Whether the sample lies on the sphere.
    pub fn hit(&self) -> bool {
        self.ng != Vec3::ZERO
    }
}

/// Per-sample normals of a surface at one size and sample count.
pub struct Geometry {
    /// The surface they came from.
    pub surface: Surface,
    /// Image side in pixels.
    pub size: u32,
    /// Samples per pixel.
    pub spp: u32,
    /// `size² · spp` samples, pixel-major, row 0 on top.
    pub samples: Vec<SampleGeom>,
    sampler: Sampler,
    bump_scale: f32,
}

impl Geometry {
    /// Builds the normals of every sample (rows in parallel). It holds `size² · spp` samples
    /// (44 bytes each, and the surface's raw normals beside them while it builds): for the
    /// window's sizes; an export streams with [`render_streamed`] instead.
    pub fn build(surface: &Surface, size: u32, spp: u32) -> Self {
        let sampler = Sampler::new(surface);
        let offsets = sample_offsets(spp);
        let n = size as usize;
        let raws: Vec<Option<Raw>> = (0..n * n)
            .into_par_iter()
            .flat_map_iter(|p| {
                let (px, py) = ((p % n) as f32, (p / n) as f32);
                let sampler = &sampler;
                offsets
                    .iter()
                    .map(move |o| sampler.raw(image_to_plane(px + o.x, py + o.y, size)))
            })
            .collect();
        // Bumps: scale the gradient so the steepest sample leans exactly `strength` from Ng.
        let max_grad = raws
            .iter()
            .filter_map(|r| match r {
                Some(Raw::Gradient { grad_t, .. }) => Some(grad_t.length()),
                _ => None,
            })
            .fold(0.0f32, f32::max);
        let bump_scale = bump_scale(surface, max_grad);
        let samples = raws.into_iter().map(|r| finish(r, bump_scale)).collect();
        Self {
            surface: surface.clone(),
            size,
            spp,
            samples,
            sampler,
            bump_scale,
        }
    }

    /// The normals at the centre of pixel (px, py), whatever the sample count (at one sample
    /// per pixel, the cached sample itself: the same numbers, computed once).
    pub fn centre(&self, px: u32, py: u32) -> SampleGeom {
        if self.spp == 1 && px < self.size && py < self.size {
            return self.samples[(py * self.size + px) as usize];
        }
        let uv = image_to_plane(px as f32 + 0.5, py as f32 + 0.5, self.size);
        finish(self.sampler.raw(uv), self.bump_scale)
    }

    /// Ng, Ns and ωi at the centre of pixel (px, py) under `light`, if it is on the sphere.
    pub fn frame_at(&self, px: u32, py: u32, light: &Light) -> Option<Frame> {
        if px >= self.size || py >= self.size {
            return None;
        }
        let s = self.centre(px, py);
        s.hit().then(|| {
            let wi = light.direction();
            Frame {
                ng: s.ng,
                ns: self.shading_normal(s, wi),
                wi,
            }
        })
    }

    /// The framework points (x, y) of pixel centres lit from above the geometric horizon, every
    /// `stride`-th pixel along each axis.
    pub fn points(&self, light: &Light, stride: u32) -> Vec<Point> {
        let stride = stride.max(1) as usize;
        (0..self.size)
            .step_by(stride)
            .flat_map(|py| (0..self.size).step_by(stride).map(move |px| (px, py)))
            .filter_map(|(px, py)| self.frame_at(px, py, light))
            .filter(|f| f.ng.dot(f.wi) > 0.0)
            .filter_map(|f| f.point())
            .collect()
    }

    fn shading_normal(&self, s: SampleGeom, wi: Vec3) -> Vec3 {
        match self.surface.kind {
            SurfaceKind::Tilt => tilt(s.ng, wi, self.surface.strength.to_radians()),
            _ => s.ns,
        }
    }

    /// Linear radiance of every pixel (background included), row 0 on top.
    ///
    /// The smooth normal `estevez-smooth` measures from is Ns on the low-poly surface (the
    /// interpolated vertex normal) and Ng on the others.
    ///
    /// Per sample: cos y = Ns·ωi, cos(x + y) = Ng·ωi and |sin(x + y)| = sqrt(1 − cos²(x + y)),
    /// with cos x and sin x from the cache; then G for a block of whole pixels at once through
    /// [`TechniqueRef::g_many`] (a user expression runs an instruction at a time over the
    /// block): the same values as [`TechniqueRef::g_vector`] on the samples' vectors.
    pub fn shade(
        &self,
        technique: impl Into<TechniqueRef>,
        params: &Params,
        scene: &Scene,
    ) -> Vec<f32> {
        let mut out = Vec::with_capacity(self.samples.len() / self.spp.max(1) as usize);
        let technique = technique.into();
        let shading = Shading::new(&technique, params, scene, &self.surface, self.spp);
        shading.shade(&self.samples, &mut Scratch::default(), &mut out);
        out
    }

    /// The shaded sphere as an sRGB image.
    pub fn render(
        &self,
        technique: impl Into<TechniqueRef>,
        params: &Params,
        scene: &Scene,
    ) -> RgbImage {
        let radiance = self.shade(technique, params, scene);
        let bytes = radiance
            .iter()
            .flat_map(|&l| [srgb::encode_u8(l); 3])
            .collect();
        RgbImage::from_raw(self.size, self.size, bytes).expect("size² pixels")
    }
}

/// What shading needs beside the samples: the technique, and what depends on the light, the
/// material and the parameters alone, worked out once per shade.
pub(crate) struct Shading<'a> {
    technique: &'a TechniqueRef,
    params: &'a Params,
    material: Material,
    wi: Vec3,
    /// E · exposure.
    e: f32,
    /// sin x and cos x of the tilt surface's one x; `None` for the other surfaces.
    tilt: Option<(f32, f32)>,
    /// Whether G is measured from the smooth normal, which on the low-poly surface is Ns.
    smooth_reference: bool,
    spp: usize,
}

/// The buffers of one block of samples, reused from block to block and span to span.
#[derive(Default)]
pub(crate) struct Scratch {
    lobe: Vec<f32>,
    cosines: Vec<Cosines>,
    g: Vec<f32>,
}

impl<'a> Shading<'a> {
    pub(crate) fn new(
        technique: &'a TechniqueRef,
        params: &'a Params,
        scene: &Scene,
        surface: &Surface,
        spp: u32,
    ) -> Self {
        let tilted = surface.kind == SurfaceKind::Tilt;
        Self {
            technique,
            params,
            material: scene.material,
            wi: scene.light.direction(),
            e: PI * 2f32.powf(scene.exposure),
            tilt: tilted.then(|| surface.strength.to_radians().sin_cos()),
            smooth_reference: technique.reads_smooth_normal()
                && surface.kind == SurfaceKind::LowPoly,
            spp: spp as usize,
        }
    }

    /// Appends the linear radiance of the whole pixels in `samples` (`spp` each) to `out`,
    /// a block of [`BLOCK_PIXELS`] pixels at a time (see [`Geometry::shade`]).
    fn shade(&self, samples: &[SampleGeom], scratch: &mut Scratch, out: &mut Vec<f32>) {
        let spp = self.spp;
        let inv = 1.0 / spp as f32;
        self.blocks(samples, scratch, |_, lobe, g| {
            let radiance = |(&l, &g): (&f32, &f32)| if l.is_nan() { BACKGROUND } else { l * g };
            if spp == 1 {
                out.extend(lobe.iter().zip(g.iter()).map(radiance));
            } else {
                for (ls, gs) in lobe.chunks_exact(spp).zip(g.chunks_exact(spp)) {
                    out.push(ls.iter().zip(gs).map(radiance).sum::<f32>() * inv);
                }
            }
        });
    }

    /// Works through `samples` a block of [`BLOCK_PIXELS`] whole pixels at a time, handing
    /// `visit` each block's samples, their lit lobes e · f · cos (NaN for background) and their
    /// G, in order.
    pub(crate) fn blocks(
        &self,
        samples: &[SampleGeom],
        scratch: &mut Scratch,
        mut visit: impl FnMut(&[SampleGeom], &[f32], &[f32]),
    ) {
        let wi = self.wi;
        let miss = Cosines::planar(Point::new(0.0, 0.0));
        let block_len = (BLOCK_PIXELS * self.spp).min(samples.len()).max(1);
        if scratch.lobe.len() < block_len {
            scratch.lobe.resize(block_len, 0.0);
            scratch.cosines.resize(block_len, miss);
            scratch.g.resize(block_len, 0.0);
        }
        // Whole pixels per block, so that each pixel's samples stay together.
        for block in samples.chunks(block_len) {
            let n = block.len();
            let (lobe, cosines, g) = (
                &mut scratch.lobe[..n],
                &mut scratch.cosines[..n],
                &mut scratch.g[..n],
            );
            for ((s, l), c) in block.iter().zip(lobe.iter_mut()).zip(cosines.iter_mut()) {
                // The lit lobe e · f · cos of a hit, waiting for its G; NaN marks background.
                (*l, *c) = if s.hit() {
                    let (ns, n_l, c) = sample_shading(s, wi, self.tilt);
                    (self.e * self.material.brdf_cos_with(ns, wi, WO, n_l), c)
                } else {
                    (f32::NAN, miss)
                };
            }
            if self.smooth_reference {
                // No tilt on the low-poly surface: the shading normal is the smooth one.
                for (g, s) in g.iter_mut().zip(block) {
                    *g = self
                        .technique
                        .g_vector_smooth(s.ng, s.ns, s.ns, wi, self.params);
                }
            } else {
                self.technique.g_many(cosines, self.params, g);
            }
            visit(block, lobe, g);
        }
    }

    /// The shading normal of a sample that hits: its Ns, or on the tilt surface Ns formed from
    /// Ng and the light.
    pub(crate) fn normal(&self, s: &SampleGeom) -> Vec3 {
        match self.tilt {
            Some((sin_x, cos_x)) => tilt_with(s.ng, self.wi, sin_x, cos_x),
            None => s.ns,
        }
    }
}

/// The shading normal, Ns·ωi and the cosines of a sample that hits the sphere; `tilt` is
/// [`Shading::tilt`], computed once per shade.
#[inline(always)]
pub(crate) fn sample_shading(
    s: &SampleGeom,
    wi: Vec3,
    tilt: Option<(f32, f32)>,
) -> (Vec3, f32, Cosines) {
    let sin_xy_of = |c: f32| (1.0 - c * c).max(0.0).sqrt();
    let tilted = tilt.is_some();
    let (ns, cos_x, sin_x) = if let Some((sin_x, cos_x)) = tilt {
        (
            tilt_with(s.ng, wi, sin_x, cos_x),
            cos_x.max(0.0),
            sin_x.max(0.0),
        )
    } else {
        (s.ns, s.cos_x, s.sin_x)
    };
    let n_l = ns.dot(wi);
    let cos_xy = s.ng.dot(wi).clamp(-1.0, 1.0);
    let c = Cosines {
        cos_x,
        sin_x,
        cos_y: n_l.clamp(0.0, 1.0),
        cos_xy,
        sin_xy: sin_xy_of(cos_xy),
        // Tilt leans Ns toward ωi's tangential part, so ωi·t̂ = |sin(x + y)| there.
        wi_t: if tilted {
            sin_xy_of(cos_xy)
        } else {
            wi.dot(s.t_hat)
        },
    };
    (ns, n_l, c)
}

/// A progress report: `(done, total)` steps, called in order and never concurrently, though
/// from whichever thread finished a step. See [`render_streamed_into`] for what a step is.
pub type Progress<'a> = &'a (dyn Fn(u64, u64) + Sync);

/// A [`Progress`] that reports nothing.
pub fn no_progress(_done: u64, _total: u64) {}

/// Pixels of one row that one worker of the streamed render samples and shades at once: as
/// many as hold [`SPAN_SAMPLES`] samples at `spp`, at least one and at most the row. With
/// `spp` ≤ 256 that is at least 256 pixels, so a span still fills the shading's blocks.
pub fn span_pixels(size: u32, spp: u32) -> usize {
    (SPAN_SAMPLES / spp.max(1) as usize).clamp(1, size.max(1) as usize)
}

/// Renders one technique's sphere at the scene's surface, size and sample count, streamed (see
/// [`render_streamed_into`]): the same bytes as [`Geometry::build`] then [`Geometry::render`],
/// in size² · 3 bytes for the image plus one span per worker thread.
pub fn render_streamed(
    technique: impl Into<TechniqueRef>,
    params: &Params,
    scene: &Scene,
    progress: Progress,
) -> RgbImage {
    let mut image = RgbImage::new(scene.size, scene.size);
    let technique = [technique.into()];
    render_streamed_into(&mut image, 0, &[0], &technique, params, scene, progress);
    image
}

/// Renders one sphere per technique into `canvas`, sphere k's top-left corner at
/// (`lefts[k]`, `top`), each the same bytes as [`Geometry::build`] then [`Geometry::render`]
/// at the scene's surface, size and sample count, without ever holding every sample.
///
/// A first pass over all samples keeps only the largest bump gradient (bumps only), so the
/// bump scale is the cached path's. Then the image rows, in parallel over rayon's threads:
/// each row, a span of [`span_pixels`] at a time, is sampled once, shaded for every technique
/// and encoded straight into the canvas, and its samples dropped. Memory: the canvas (width ·
/// height · 3 bytes, size² · 3 per sphere) plus, per worker thread, one span of at most
/// [`SPAN_SAMPLES`] samples (44 bytes each) and its shading buffers (32 bytes a sample): about
/// 5 MB a thread, whatever the size and sample count.
///
/// `progress` hears a step per image row per pass: `size` steps, `2 · size` for bumps.
///
/// # Panics
/// If `lefts` and `techniques` differ in length, a sphere does not fit in the canvas, or the
/// scene has no samples per pixel.
pub fn render_streamed_into(
    canvas: &mut RgbImage,
    top: u32,
    lefts: &[u32],
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
    progress: Progress,
) {
    let span = span_pixels(scene.size, scene.spp);
    Stream::new(scene, progress).draw(canvas, (top, lefts), techniques, params, span);
}

/// The part of the image plane an image shows: the square `centre` ± `half`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    /// The centre, on the image plane.
    pub centre: Vec2,
    /// Half the side, on the image plane.
    pub half: f32,
}

impl Window {
    /// The whole frame: the preview's image.
    pub const FULL: Window = Window {
        centre: Vec2::ZERO,
        half: FRAME,
    };

    /// Image position (pixels of a `size`-pixel image, y down) to the image plane (y up).
    fn to_plane(self, px: f32, py: f32, size: u32) -> Vec2 {
        let s = size as f32;
        Vec2::new(
            (px / s * 2.0 - 1.0) * self.half + self.centre.x,
            (1.0 - py / s * 2.0) * self.half + self.centre.y,
        )
    }
}

/// The streamed render's state once the bump scale is known.
pub(crate) struct Stream<'a> {
    scene: Scene,
    sampler: Sampler,
    offsets: Vec<Vec2>,
    bump_scale: f32,
    ticker: Ticker<'a>,
    window: Window,
}

impl<'a> Stream<'a> {
    /// Runs the first pass: the largest bump gradient over all samples.
    pub(crate) fn new(scene: &Scene, progress: Progress<'a>) -> Self {
        Self::with_steps(scene, progress, 0)
    }

    /// [`Stream::new`], its progress counting `extra` more steps for draws beyond the first.
    pub(crate) fn with_steps(scene: &Scene, progress: Progress<'a>, extra: u64) -> Self {
        assert!(scene.spp >= 1, "at least one sample per pixel");
        let sampler = Sampler::new(&scene.surface);
        let offsets = sample_offsets(scene.spp);
        let bumps = matches!(sampler, Sampler::Bumps(..));
        let passes = if bumps { 2 } else { 1 };
        let ticker = Ticker::new(passes * u64::from(scene.size) + extra, progress);
        let max_grad = if bumps {
            max_gradient(&sampler, &offsets, scene.size, &ticker)
        } else {
            0.0
        };
        Self {
            scene: scene.clone(),
            bump_scale: bump_scale(&scene.surface, max_grad),
            sampler,
            offsets,
            ticker,
            window: Window::FULL,
        }
    }

    /// Makes later draws show `window` of the image plane (the same surface and bump scale).
    pub(crate) fn set_window(&mut self, window: Window) {
        self.window = window;
    }

    /// The second pass: rows in parallel, `span` pixels of a row at a time, into the canvas
    /// at (`lefts[k]`, `top`) for technique k.
    pub(crate) fn draw(
        &self,
        canvas: &mut RgbImage,
        (top, lefts): (u32, &[u32]),
        techniques: &[TechniqueRef],
        params: &Params,
        span: usize,
    ) {
        let size = self.scene.size as usize;
        let width = canvas.width() as usize;
        assert_eq!(lefts.len(), techniques.len(), "one position per sphere");
        assert!(
            top as usize + size <= canvas.height() as usize
                && lefts.iter().all(|&l| l as usize + size <= width),
            "the spheres fit in the canvas"
        );
        let (surface, spp) = (&self.scene.surface, self.scene.spp);
        let shadings: Vec<(Shading, usize)> = techniques
            .iter()
            .zip(lefts)
            .map(|(t, &l)| {
                (
                    Shading::new(t, params, &self.scene, surface, spp),
                    l as usize,
                )
            })
            .collect();
        let span = span.clamp(1, size.max(1));
        canvas
            .par_chunks_exact_mut(width * 3)
            .skip(top as usize)
            .take(size)
            .enumerate()
            .for_each_init(
                || (Vec::new(), Scratch::default(), Vec::new()),
                |(samples, scratch, radiance), (py, line)| {
                    for x0 in (0..size).step_by(span) {
                        let x1 = (x0 + span).min(size);
                        self.samples(py, x0..x1, samples);
                        for (shading, left) in &shadings {
                            radiance.clear();
                            shading.shade(samples, scratch, radiance);
                            let out = &mut line[(left + x0) * 3..(left + x1) * 3];
                            for (px, &l) in out.chunks_exact_mut(3).zip(radiance.iter()) {
                                px.fill(srgb::encode_u8(l));
                            }
                        }
                    }
                    self.tick();
                },
            );
    }
}

impl Stream<'_> {
    /// Replaces `out` with the samples of pixels `xs` of row `py`, `spp` each.
    pub(crate) fn samples(&self, py: usize, xs: std::ops::Range<usize>, out: &mut Vec<SampleGeom>) {
        let (sampler, offsets, k) = (&self.sampler, &self.offsets, self.bump_scale);
        out.clear();
        out.extend(xs.flat_map(|px| {
            offsets.iter().map(move |o| {
                let uv = self
                    .window
                    .to_plane(px as f32 + o.x, py as f32 + o.y, self.scene.size);
                finish(sampler.raw(uv), k)
            })
        }));
    }

    /// Counts one row done.
    pub(crate) fn tick(&self) {
        self.ticker.tick();
    }
}

/// The largest |∇ₜh| over every sample of the image, rows in parallel, keeping only the
/// running maximum: what [`Geometry::build`] finds in its buffer of all samples.
fn max_gradient(sampler: &Sampler, offsets: &[Vec2], size: u32, ticker: &Ticker) -> f32 {
    (0..size)
        .into_par_iter()
        .map(|py| {
            let row = (0..size)
                .flat_map(|px| offsets.iter().map(move |o| (px, o)))
                .filter_map(|(px, o)| {
                    match sampler.raw(image_to_plane(px as f32 + o.x, py as f32 + o.y, size)) {
                        Some(Raw::Gradient { grad_t, .. }) => Some(grad_t.length()),
                        _ => None,
                    }
                })
                .fold(0.0f32, f32::max);
            ticker.tick();
            row
        })
        .reduce(|| 0.0, f32::max)
}

/// Counts steps and reports them in order.
pub(crate) struct Ticker<'a> {
    done: Mutex<u64>,
    total: u64,
    report: Progress<'a>,
}

impl<'a> Ticker<'a> {
    /// Reports (0, total) at once.
    pub(crate) fn new(total: u64, report: Progress<'a>) -> Self {
        report(0, total);
        Self {
            done: Mutex::new(0),
            total,
            report,
        }
    }

    pub(crate) fn tick(&self) {
        let mut done = self.done.lock().unwrap_or_else(PoisonError::into_inner);
        *done += 1;
        (self.report)(*done, self.total);
    }
}

/// The bump scale k that makes the steepest gradient, `max_grad`, lean exactly `strength`
/// from Ng (0 with no gradient).
fn bump_scale(surface: &Surface, max_grad: f32) -> f32 {
    if max_grad > 0.0 {
        surface.strength.to_radians().tan() / max_grad
    } else {
        0.0
    }
}

/// Applies the bump scale: Ns = normalize(Ng − k ∇ₜh).
fn finish(raw: Option<Raw>, bump_scale: f32) -> SampleGeom {
    match raw {
        None => SampleGeom::MISS,
        Some(Raw::Normals { ng, ns }) => SampleGeom::new(ng, ns),
        Some(Raw::Gradient { ng, grad_t }) => {
            let ns = (ng - bump_scale * grad_t).try_normalize().unwrap_or(ng);
            SampleGeom::new(ng, ns)
        }
    }
}

/// Image position (pixels, y down) to the image plane (y up), spanning [−FRAME, FRAME].
fn image_to_plane(px: f32, py: f32, size: u32) -> Vec2 {
    let s = size as f32;
    Vec2::new((px / s * 2.0 - 1.0) * FRAME, (1.0 - py / s * 2.0) * FRAME)
}

/// The pixel under a point of the image plane, if inside the image (for mapping pointers back).
pub fn plane_to_image(uv: Vec2, size: u32) -> Option<(u32, u32)> {
    let s = size as f32;
    let px = (uv.x / FRAME + 1.0) * 0.5 * s;
    let py = (1.0 - uv.y / FRAME) * 0.5 * s;
    ((0.0..s).contains(&px) && (0.0..s).contains(&py)).then_some((px as u32, py as u32))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::technique::Technique;

    #[test]
    fn offsets_are_inside_the_pixel_and_distinct() {
        let o = sample_offsets(16);
        assert_eq!(o.len(), 16);
        assert!(
            o.iter()
                .all(|v| (0.0..1.0).contains(&v.x) && (0.0..1.0).contains(&v.y))
        );
        for (i, a) in o.iter().enumerate() {
            assert!(o[i + 1..].iter().all(|b| (*a - *b).length() > 0.05));
        }
        assert_eq!(sample_offsets(1), vec![Vec2::splat(0.5)]);
    }

    /// Every count the tool renders with: one point per row and column stratum, so the mean
    /// is the centre (to rounding), and the points spread (none closer than half a stratum's
    /// diagonal would put them for n ≥ 4).
    #[test]
    fn offsets_stratify_rows_and_columns_and_average_to_the_centre() {
        for n in 1..=256u32 {
            let o = sample_offsets(n);
            assert_eq!(o.len(), n as usize);
            let mean = o.iter().copied().sum::<Vec2>() / n as f32;
            assert!(
                (mean - Vec2::splat(0.5)).abs().max_element() < 1e-5,
                "{n}: {mean}"
            );
            for axis in 0..2 {
                let mut strata: Vec<u32> = o
                    .iter()
                    .map(|v| (v.to_array()[axis] * n as f32).floor() as u32)
                    .collect();
                strata.sort_unstable();
                assert_eq!(strata, (0..n).collect::<Vec<_>>(), "{n}, axis {axis}");
            }
        }
        // The 16- and 64-sample lattices, by hand: generators 7 (16/φ² ≈ 6.1, 6 is even) and
        // 25 (64/φ² ≈ 24.4, 24 is even).
        assert_eq!(lattice_generator(16), 7);
        assert_eq!(lattice_generator(64), 25);
    }

    /// At one sample per pixel the cached sample is the pixel centre's, as computed afresh.
    #[test]
    fn the_cached_centre_is_the_computed_centre() {
        for kind in SurfaceKind::ALL {
            let surface = Surface {
                kind,
                ..Surface::default()
            };
            let g = Geometry::build(&surface, 40, 1);
            for (px, py) in [(0, 0), (20, 20), (13, 31), (39, 5)] {
                let uv = image_to_plane(px as f32 + 0.5, py as f32 + 0.5, 40);
                let fresh = finish(g.sampler.raw(uv), g.bump_scale);
                assert_eq!(g.centre(px, py), fresh, "{kind} ({px}, {py})");
            }
        }
    }

    #[test]
    fn plane_and_image_round_trip() {
        let size = 64;
        for (px, py) in [(0, 0), (10, 50), (63, 63)] {
            let uv = image_to_plane(px as f32 + 0.5, py as f32 + 0.5, size);
            assert_eq!(plane_to_image(uv, size), Some((px, py)));
        }
        assert_eq!(plane_to_image(Vec2::new(2.0, 0.0), size), None);
    }

    #[test]
    fn bump_strength_is_the_largest_angle() {
        let surface = Surface {
            strength: 25.0,
            ..Surface::default()
        };
        let g = Geometry::build(&surface, 96, 1);
        let max = g
            .samples
            .iter()
            .filter(|s| s.hit())
            .map(|s| s.ng.dot(s.ns).clamp(-1.0, 1.0).acos().to_degrees())
            .fold(0.0f32, f32::max);
        assert!((max - 25.0).abs() < 0.01, "largest angle {max}");
    }

    #[test]
    fn a_span_holds_at_most_span_samples_and_fills_them() {
        for size in [
            *Scene::SIZES.start(),
            48,
            255,
            256,
            257,
            1000,
            *Scene::SIZES.end(),
        ] {
            for spp in Scene::SPP {
                let span = span_pixels(size, spp);
                let spp = spp as usize;
                assert!((1..=size as usize).contains(&span), "{size} {spp}: {span}");
                assert!(span * spp <= SPAN_SAMPLES, "{size} {spp}: {span}");
                // As wide as allowed: the whole row, or one more pixel would overflow.
                assert!(
                    span == size as usize || (span + 1) * spp > SPAN_SAMPLES,
                    "{size} {spp}: {span}"
                );
            }
        }
    }

    /// The documented bound: 44 bytes a sample, 32 of shading buffers, and at the largest
    /// settings, even with 16 worker threads, the image and the spans stay under 1 GB.
    #[test]
    fn the_streamed_render_fits_in_a_gigabyte() {
        let sample = std::mem::size_of::<SampleGeom>();
        let buffers = std::mem::size_of::<Cosines>() + 2 * std::mem::size_of::<f32>();
        assert_eq!((sample, buffers), (44, 32));
        let size = *Scene::SIZES.end() as usize;
        let per_thread = SPAN_SAMPLES * (sample + buffers) + 4 * size;
        let image = size * size * 3;
        assert!(image + 16 * per_thread < 1 << 30);
        assert!(per_thread < 6 << 20);
    }

    /// Spans of any width, dividing the row or not, give the cached path's bytes.
    #[test]
    fn streamed_spans_of_any_width_match_the_cache() {
        let p = Params::default();
        for kind in SurfaceKind::ALL {
            let scene = Scene {
                surface: Surface {
                    kind,
                    ..Surface::default()
                },
                size: 48,
                spp: 4,
                ..Scene::default()
            };
            let techniques = [
                Technique::DreamWorks.into(),
                Technique::EstevezSmooth.into(),
            ];
            let g = Geometry::build(&scene.surface, scene.size, scene.spp);
            let want: Vec<RgbImage> = techniques.iter().map(|t| g.render(t, &p, &scene)).collect();
            for span in [1, 5, 48, 1000] {
                // Both spheres side by side, a pixel apart, below one spare row.
                let mut canvas = RgbImage::new(97, 49);
                let stream = Stream::new(&scene, &no_progress);
                stream.draw(&mut canvas, (1, &[0, 49]), &techniques, &p, span);
                for (k, want) in want.iter().enumerate() {
                    let got = image::imageops::crop_imm(&canvas, 49 * k as u32, 1, 48, 48);
                    assert_eq!(&got.to_image(), want, "{kind} span {span} sphere {k}");
                }
            }
        }
    }

    #[test]
    fn validate_names_the_bad_setting() {
        let bad = |f: fn(&mut Scene)| {
            let mut s = Scene::default();
            f(&mut s);
            s.validate().unwrap_err().to_string()
        };
        assert!(bad(|s| s.surface.strength = 95.0).contains("strength 95"));
        assert!(bad(|s| s.material.roughness = 0.0).contains("roughness 0"));
        assert!(bad(|s| s.spp = 0).contains("spp 0"));
        assert!(bad(|s| s.size = 8).contains("size 8"));
        assert!(bad(|s| s.surface.segments = 2).contains("segments 2"));
        assert!(bad(|s| s.light.elevation = 120.0).contains("120"));
        assert!(Scene::default().validate().is_ok());
    }
}
