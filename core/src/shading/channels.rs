//! A render a TD can measure: one technique's sphere (or plane) as linear float channels with
//! the framework of every pixel beside its colour, so that any pixel of a render can be placed
//! on the heatmap's square in Nuke or numpy.
//!
//! Per pixel, over its samples:
//! - `R`, `G`, `B`: linear radiance, premultiplied by coverage (background contributes 0), the
//!   same radiance the PNG encodes;
//! - `A`: coverage, the share of the pixel's samples on the surface (0 background, 1 surface);
//! - `framework.x`, `framework.y`: the point (x, y) of [`crate::Frame::point`], radians;
//! - `framework.ng_wi`, `framework.ns_wi`: Ng·ωi and Ns·ωi (unclamped);
//! - `framework.g`: the technique's G;
//!
//! the framework channels averaged over the samples on the surface, and all 0 where A = 0.
//! Memory: the channels (7 × 4 bytes a pixel) plus the streamed render's spans.

use super::preview::{Progress, Scene, Scratch, Shading, Stream, span_pixels};
use crate::framework::{Frame, Point};
use crate::params::Params;
use crate::technique_ref::TechniqueRef;
use rayon::prelude::*;

/// The channels' names, in the order of [`Channels::planes`].
pub const CHANNEL_NAMES: [&str; 7] = [
    "R",
    "A",
    "framework.x",
    "framework.y",
    "framework.ng_wi",
    "framework.ns_wi",
    "framework.g",
];

/// One render's channels, each `size²` values, row 0 on top.
pub struct Channels {
    /// Image side in pixels.
    pub size: u32,
    /// Linear radiance, premultiplied (the material is grey, so R = G = B).
    pub radiance: Vec<f32>,
    /// Coverage.
    pub alpha: Vec<f32>,
    /// x, radians.
    pub x: Vec<f32>,
    /// y, radians.
    pub y: Vec<f32>,
    /// Ng·ωi.
    pub ng_wi: Vec<f32>,
    /// Ns·ωi.
    pub ns_wi: Vec<f32>,
    /// G.
    pub g: Vec<f32>,
}

impl Channels {
    /// The planes in the order of [`CHANNEL_NAMES`].
    pub fn planes(&self) -> [&[f32]; 7] {
        [
            &self.radiance,
            &self.alpha,
            &self.x,
            &self.y,
            &self.ng_wi,
            &self.ns_wi,
            &self.g,
        ]
    }

    /// The EXR's planes, named as [`CHANNEL_NAMES`] says with R copied to G and B (the
    /// material is grey): what the sphere's and the mesh's EXR write.
    pub fn into_exr_planes(self) -> Vec<(&'static str, Vec<f32>)> {
        self.into_tinted_exr_planes([1.0; 3])
    }

    /// [`Self::into_exr_planes`] with R, G and B the radiance times `tint`'s three factors
    /// (a scene's base colour and light; the premultiplied background is 0, so nothing else
    /// is tinted).
    pub fn into_tinted_exr_planes(self, tint: [f32; 3]) -> Vec<(&'static str, Vec<f32>)> {
        let channel = |t: f32| -> Vec<f32> {
            if t == 1.0 {
                self.radiance.clone()
            } else {
                self.radiance.iter().map(|r| r * t).collect()
            }
        };
        let (r, g, b) = (channel(tint[0]), channel(tint[1]), channel(tint[2]));
        vec![
            ("R", r),
            ("G", g),
            ("B", b),
            ("A", self.alpha),
            ("framework.x", self.x),
            ("framework.y", self.y),
            ("framework.ng_wi", self.ng_wi),
            ("framework.ns_wi", self.ns_wi),
            ("framework.g", self.g),
        ]
    }

    /// Seven planes of `size²` zeros.
    pub(crate) fn zeros(size: u32) -> Self {
        let n = size as usize * size as usize;
        let plane = || vec![0.0f32; n];
        Self {
            size,
            radiance: plane(),
            alpha: plane(),
            x: plane(),
            y: plane(),
            ng_wi: plane(),
            ns_wi: plane(),
            g: plane(),
        }
    }

    /// The seven planes as rows of `size` values each, in parallel, in the order of
    /// [`Channels::planes`].
    pub(crate) fn par_rows(&mut self) -> impl IndexedParallelIterator<Item = [&mut [f32]; 7]> {
        let size = self.size as usize;
        (
            self.radiance.par_chunks_mut(size),
            self.alpha.par_chunks_mut(size),
            self.x.par_chunks_mut(size),
            self.y.par_chunks_mut(size),
            self.ng_wi.par_chunks_mut(size),
            self.ns_wi.par_chunks_mut(size),
            self.g.par_chunks_mut(size),
        )
            .into_par_iter()
            .map(|(r, a, x, y, ng_wi, ns_wi, g)| [r, a, x, y, ng_wi, ns_wi, g])
    }
}

/// One pixel's sums over its samples, for the channels.
#[derive(Default)]
pub(crate) struct Sums {
    radiance: f32,
    hits: u32,
    framed: u32,
    x: f32,
    y: f32,
    ng_wi: f32,
    ns_wi: f32,
    g: f32,
}

impl Sums {
    /// Adds a sample on the surface: its radiance, and its frame's point and G where it has
    /// a point.
    pub(crate) fn add(&mut self, radiance: f32, frame: Frame, g: f32) {
        self.add_at(radiance, frame, frame.point(), g);
    }

    /// [`Self::add`] with the frame's point already worked out (`point` is `frame.point()`,
    /// e.g. from [`crate::batch::points_soa`]).
    pub(crate) fn add_at(&mut self, radiance: f32, frame: Frame, point: Option<Point>, g: f32) {
        self.radiance += radiance;
        self.hits += 1;
        let Some(point) = point else { return };
        self.framed += 1;
        self.x += point.x;
        self.y += point.y;
        self.ng_wi += frame.ng.dot(frame.wi);
        self.ns_wi += frame.ns.dot(frame.wi);
        self.g += g;
    }

    /// The samples on the surface so far.
    pub(crate) fn hits(&self) -> u32 {
        self.hits
    }

    /// Writes the pixel's values at `px` of `rows` (in the order of [`Channels::planes`]): the
    /// radiance and coverage over all `spp` samples, the framework averaged over the samples
    /// that have a point (0 where none has).
    pub(crate) fn write(&self, rows: &mut [&mut [f32]; 7], px: usize, spp: usize) {
        let inv = 1.0 / spp.max(1) as f32;
        let mean = if self.framed > 0 {
            1.0 / self.framed as f32
        } else {
            0.0
        };
        let values = [
            self.radiance * inv,
            self.hits as f32 * inv,
            self.x * mean,
            self.y * mean,
            self.ng_wi * mean,
            self.ns_wi * mean,
            self.g * mean,
        ];
        for (row, v) in rows.iter_mut().zip(values) {
            row[px] = v;
        }
    }
}

/// Renders `technique` at the scene's surface, size and samples into [`Channels`], streamed a
/// span at a time as [`super::preview::render_streamed`] is (its progress steps too).
pub fn render_channels(
    technique: &TechniqueRef,
    params: &Params,
    scene: &Scene,
    progress: Progress,
) -> Channels {
    let stream = Stream::new(scene, progress);
    let shading = Shading::new(technique, params, scene, &scene.surface, scene.spp);
    let (size, spp) = (scene.size as usize, scene.spp as usize);
    let span = span_pixels(scene.size, scene.spp);
    let wi = scene.light.direction();
    let mut c = Channels::zeros(scene.size);
    c.par_rows().enumerate().for_each_init(
        || (Vec::new(), Scratch::default(), Vec::new()),
        |(samples, scratch, sums), (py, mut rows)| {
            for x0 in (0..size).step_by(span) {
                let x1 = (x0 + span).min(size);
                stream.samples(py, x0..x1, samples);
                sums.clear();
                sums.resize_with(x1 - x0, Sums::default);
                let mut k = 0;
                shading.blocks(samples, scratch, |block, lobe, gs| {
                    for ((s, &l), &gv) in block.iter().zip(lobe).zip(gs) {
                        let p: &mut Sums = &mut sums[k / spp];
                        k += 1;
                        if !l.is_nan() {
                            let ns = shading.normal(s);
                            p.add(l * gv, Frame { ng: s.ng, ns, wi }, gv);
                        }
                    }
                });
                for (i, p) in sums.iter().enumerate() {
                    p.write(&mut rows, x0 + i, spp);
                }
            }
            stream.tick();
        },
    );
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::preview::{BACKGROUND, no_progress, render_streamed};
    use crate::shading::{Surface, SurfaceKind, srgb};
    use crate::technique::Technique;

    #[test]
    fn the_channels_are_the_png_and_the_framework() {
        let p = Params::default();
        for kind in SurfaceKind::ALL {
            let scene = Scene {
                surface: Surface {
                    kind,
                    ..Surface::default()
                },
                size: 40,
                spp: 3,
                ..Scene::default()
            };
            let t: TechniqueRef = Technique::Chiang.into();
            let c = render_channels(&t, &p, &scene, &no_progress);
            let png = render_streamed(&t, &p, &scene, &no_progress);
            for (k, px) in png.pixels().enumerate() {
                let (alpha, r) = (c.alpha[k], c.radiance[k]);
                assert!((0.0..=1.0).contains(&alpha));
                // The PNG composites over the background: L = R + (1 − A) · background.
                let over = r + (1.0 - alpha) * BACKGROUND;
                // (Sums in another order: at most one level apart.)
                let level = i16::from(srgb::encode_u8(over));
                assert!((level - i16::from(px[0])).abs() <= 1, "{kind} pixel {k}");
                if alpha == 0.0 {
                    assert!(c.planes()[2..].iter().all(|plane| plane[k] == 0.0));
                    continue;
                }
                // cos(x + y) is Ng·ωi when the pixel's samples agree (at full coverage on
                // the smooth surfaces, all samples lie close together).
                assert!((-1.0..=1.0).contains(&c.ng_wi[k]) && (0.0..=1.0).contains(&c.g[k]));
                assert!((0.0..=std::f32::consts::FRAC_PI_2 + 1e-4).contains(&c.x[k]));
                if alpha == 1.0 && kind == SurfaceKind::Tilt {
                    let x = c.x[k];
                    assert!((x.to_degrees() - scene.surface.strength).abs() < 0.05);
                }
            }
            assert!(c.alpha.contains(&1.0), "{kind}: some pixel covered");
            // Some covered pixels face the light (the plane is lit at grazing instead).
            let lit = c
                .ng_wi
                .iter()
                .zip(&c.alpha)
                .filter(|&(&d, &a)| a == 1.0 && d > 0.5);
            assert!(lit.count() > 0 || kind == SurfaceKind::Plane, "{kind}");
        }
    }
}
