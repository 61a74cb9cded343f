//! The sphere preview: an orthographic camera looking down −z at the unit sphere, one directional
//! light, and per sample Ng, Ns and ωi, shaded as
//!   L = E · exposure · (ρ/π + f_GGX) · max(Ns·ωi, 0) · G(ng, ns, wi)
//! with the core's vector form of G (so light below the geometric horizon is culled exactly as
//! each technique defines), then the exact sRGB curve. E = π, so a white diffuse surface facing
//! the light has radiance ρ.
//!
//! [`Geometry`] caches what does not depend on the light or the technique (Ng and Ns for every
//! sample), so a change of light, α or δ re-shades without rebuilding the surface. Samples sit at
//! pixel centres for one sample per pixel and on the R2 low-discrepancy sequence beyond, so the
//! same settings give the same bytes.

use super::light::Light;
use super::material::Material;
use super::srgb;
use super::surface::{Raw, Sampler, Surface, SurfaceKind, tilt, tilt_with};
use crate::framework::{Cosines, Frame, Point};
use crate::params::Params;
use crate::technique_ref::TechniqueRef;
use crate::{Error, Result};
use glam::{Vec2, Vec3};
use image::RgbImage;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::f32::consts::PI;

/// The direction toward the camera.
pub const WO: Vec3 = Vec3::Z;
/// The radiance of the background, linear.
pub const BACKGROUND: f32 = 0.02;
/// The image plane spans [−FRAME, FRAME]², a little more than the sphere.
const FRAME: f32 = 1.06;
/// Pixels shaded together: their G is evaluated at once, and their buffers stay in cache.
const BLOCK_PIXELS: usize = 1024;

/// Everything the preview shows except the technique and its parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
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

/// Sub-pixel sample offsets: the centre for one sample, the R2 sequence (Roberts 2018) beyond.
pub fn sample_offsets(spp: u32) -> Vec<Vec2> {
    if spp <= 1 {
        return vec![Vec2::splat(0.5)];
    }
    let g = 1.324_718; // the plastic number
    let a = Vec2::new(1.0 / g, 1.0 / (g * g));
    (0..spp)
        .map(|k| (Vec2::splat(0.5) + a * k as f32).fract())
        .collect()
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
    const MISS: SampleGeom = SampleGeom {
        ng: Vec3::ZERO,
        ns: Vec3::ZERO,
        cos_x: 1.0,
        sin_x: 0.0,
        t_hat: Vec3::ZERO,
    };

    fn new(ng: Vec3, ns: Vec3) -> Self {
        let c = Cosines::from_vectors(ng, ns, ng).expect("unit normals");
        let t_hat = (ns - ng.dot(ns) * ng).try_normalize().unwrap_or(Vec3::ZERO);
        Self {
            ng,
            ns,
            cos_x: c.cos_x,
            sin_x: c.sin_x,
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
    /// Builds the normals of every sample (rows in parallel).
    pub fn build(surface: Surface, size: u32, spp: u32) -> Self {
        let sampler = Sampler::new(&surface);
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
        let bump_scale = if max_grad > 0.0 {
            surface.strength.to_radians().tan() / max_grad
        } else {
            0.0
        };
        let samples = raws.into_iter().map(|r| finish(r, bump_scale)).collect();
        Self {
            surface,
            size,
            spp,
            samples,
            sampler,
            bump_scale,
        }
    }

    /// The normals at the centre of pixel (px, py), whatever the sample count.
    pub fn centre(&self, px: u32, py: u32) -> SampleGeom {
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
        let technique = technique.into();
        let wi = scene.light.direction();
        let e = PI * 2f32.powf(scene.exposure);
        let material = scene.material;
        let tilt = self.tilt();
        // Measured from the smooth normal, which on the low-poly surface is Ns itself.
        let smooth_reference =
            technique.reads_smooth_normal() && self.surface.kind == SurfaceKind::LowPoly;
        let miss = Cosines::planar(Point::new(0.0, 0.0));
        let spp = self.spp as usize;
        let inv = 1.0 / self.spp as f32;
        let mut out = Vec::with_capacity(self.samples.len() / spp);
        let block_len = BLOCK_PIXELS * spp;
        let (mut lobe, mut cosines, mut g) = (
            vec![0.0; block_len],
            vec![miss; block_len],
            vec![0.0; block_len],
        );
        // Whole pixels per block, so that each pixel's samples stay together.
        for block in self.samples.chunks(block_len) {
            let n = block.len();
            let (lobe, cosines, g) = (&mut lobe[..n], &mut cosines[..n], &mut g[..n]);
            for ((s, l), c) in block.iter().zip(lobe.iter_mut()).zip(cosines.iter_mut()) {
                // The lit lobe e · f · cos of a hit, waiting for its G; NaN marks background.
                (*l, *c) = if s.hit() {
                    let (ns, n_l, c) = self.sample_shading(s, wi, tilt);
                    (e * material.brdf_cos_with(ns, wi, WO, n_l), c)
                } else {
                    (f32::NAN, miss)
                };
            }
            if smooth_reference {
                // No tilt on the low-poly surface: the shading normal is the smooth one.
                for (g, s) in g.iter_mut().zip(block) {
                    *g = technique.g_vector_smooth(s.ng, s.ns, s.ns, wi, params);
                }
            } else {
                technique.g_many(cosines, params, g);
            }
            let radiance = |(&l, &g): (&f32, &f32)| if l.is_nan() { BACKGROUND } else { l * g };
            if spp == 1 {
                out.extend(lobe.iter().zip(g.iter()).map(radiance));
            } else {
                for (ls, gs) in lobe.chunks_exact(spp).zip(g.chunks_exact(spp)) {
                    out.push(ls.iter().zip(gs).map(radiance).sum::<f32>() * inv);
                }
            }
        }
        out
    }

    /// sin x and cos x of the tilt surface's one x, or `None` for the other surfaces.
    fn tilt(&self) -> Option<(f32, f32)> {
        (self.surface.kind == SurfaceKind::Tilt)
            .then(|| self.surface.strength.to_radians().sin_cos())
    }

    /// The shading normal, Ns·ωi and the cosines of a sample that hits the sphere; `tilt` is
    /// [`Geometry::tilt`], computed once per shade.
    #[inline(always)]
    fn sample_shading(
        &self,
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
        let g = Geometry::build(surface, 96, 1);
        let max = g
            .samples
            .iter()
            .filter(|s| s.hit())
            .map(|s| s.ng.dot(s.ns).clamp(-1.0, 1.0).acos().to_degrees())
            .fold(0.0f32, f32::max);
        assert!((max - 25.0).abs() < 0.01, "largest angle {max}");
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
