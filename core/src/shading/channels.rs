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
use crate::framework::Frame;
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
}

/// One pixel's sums over its samples.
#[derive(Default)]
struct Sums {
    radiance: f32,
    hits: u32,
    framed: u32,
    x: f32,
    y: f32,
    ng_wi: f32,
    ns_wi: f32,
    g: f32,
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
    let inv = 1.0 / spp as f32;
    let plane = || vec![0.0f32; size * size];
    let mut c = Channels {
        size: scene.size,
        radiance: plane(),
        alpha: plane(),
        x: plane(),
        y: plane(),
        ng_wi: plane(),
        ns_wi: plane(),
        g: plane(),
    };
    let rows = (
        c.radiance.par_chunks_mut(size),
        c.alpha.par_chunks_mut(size),
        c.x.par_chunks_mut(size),
        c.y.par_chunks_mut(size),
        c.ng_wi.par_chunks_mut(size),
        c.ns_wi.par_chunks_mut(size),
        c.g.par_chunks_mut(size),
    );
    rows.into_par_iter().enumerate().for_each_init(
        || (Vec::new(), Scratch::default(), Vec::new()),
        |(samples, scratch, sums), (py, (r, a, x, y, ng_wi, ns_wi, g))| {
            for x0 in (0..size).step_by(span) {
                let x1 = (x0 + span).min(size);
                stream.samples(py, x0..x1, samples);
                sums.clear();
                sums.resize_with(x1 - x0, Sums::default);
                let mut k = 0;
                shading.blocks(samples, scratch, |block, lobe, gs| {
                    for ((s, &l), &gv) in block.iter().zip(lobe).zip(gs) {
                        let p = &mut sums[k / spp];
                        k += 1;
                        if l.is_nan() {
                            continue;
                        }
                        p.radiance += l * gv;
                        p.hits += 1;
                        let ns = shading.normal(s);
                        let frame = Frame { ng: s.ng, ns, wi };
                        let Some(point) = frame.point() else { continue };
                        p.framed += 1;
                        p.x += point.x;
                        p.y += point.y;
                        p.ng_wi += s.ng.dot(wi);
                        p.ns_wi += ns.dot(wi);
                        p.g += gv;
                    }
                });
                for (i, p) in sums.iter().enumerate() {
                    let px = x0 + i;
                    r[px] = p.radiance * inv;
                    a[px] = p.hits as f32 * inv;
                    let mean = if p.framed > 0 {
                        1.0 / p.framed as f32
                    } else {
                        0.0
                    };
                    x[px] = p.x * mean;
                    y[px] = p.y * mean;
                    ng_wi[px] = p.ng_wi * mean;
                    ns_wi[px] = p.ns_wi * mean;
                    g[px] = p.g * mean;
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
