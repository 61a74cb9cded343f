//! The mesh as a render a TD can measure: one technique's image as linear float channels with
//! the framework of every pixel beside its colour, the same channels as the sphere's
//! ([`crate::shading::channels`]), where Ng is the reference normal of the profile's pipeline
//! (the facet normal of the triangle hit, or Cycles' smooth normal) and ωi the
//! light in the world, and one more, `visibility`: the share of the pixel's samples on the mesh
//! whose shadow ray reached the light (a shadow ray is not cast where Ns faces away from the
//! light, which no technique lights: 0 there). Rows are traced, shadowed and shaded one at a
//! time, so memory is the channels (8 × 4 bytes a pixel) plus a row of samples per worker
//! thread.

use super::render::{Lighting, MeshAsset, MeshView, Tracer};
use crate::batch::{CosinesWork, Soa, points_soa};
use crate::framework::{Frame, Point};
use crate::params::Params;
use crate::shading::channels::{Channels, Sums};
use crate::shading::preview::{Progress, Scene, Ticker};
use crate::technique_ref::TechniqueRef;
use rayon::prelude::*;

/// About how many samples are traced, shadowed and summed together: a few pixels' worth,
/// whose samples (about 110 bytes each) stay in a core's cache between the steps.
const CHUNK_SAMPLES: usize = 2048;

/// The framework points of a block's hits, worked out together ([`points_soa`]).
#[derive(Default)]
struct Points {
    ng: Soa,
    ns: Soa,
    wi: Soa,
    work: CosinesWork,
    out: Vec<Option<Point>>,
}

impl Points {
    /// The points of `block`'s hits, sample k's light from `wis[k]`, in order, into
    /// `self.out`.
    fn of(&mut self, block: &[super::render::MeshSample], wis: &[glam::Vec3]) {
        for s in [&mut self.ng, &mut self.ns, &mut self.wi] {
            s.clear();
        }
        for (s, &wi) in block.iter().zip(wis).filter(|(s, _)| s.hit()) {
            self.ng.push(s.geom.ng);
            self.ns.push(s.geom.ns);
            self.wi.push(wi);
        }
        points_soa(&self.ng, &self.ns, &self.wi, &mut self.work, &mut self.out);
    }
}

/// The mesh's channels: the sphere's, and each pixel's shadow-ray visibility.
pub struct MeshChannels {
    /// Radiance, coverage and the framework, as on the sphere.
    pub channels: Channels,
    /// The share of the pixel's samples on the mesh whose shadow ray reached the light.
    pub visibility: Vec<f32>,
    /// Under a base colour texture, each pixel's R, G and B radiance (premultiplied, before
    /// the tint): the mean over its samples of each one's radiance times its own albedo,
    /// which is not the grey radiance times a mean albedo.
    pub colour: Option<Vec<[f32; 3]>>,
}

impl MeshChannels {
    /// The EXR's planes: R, G and B (the colour under a texture, else the grey radiance, each
    /// times `tint`), then the sphere's channels and `visibility`.
    pub fn into_exr_planes(self, tint: [f32; 3]) -> Vec<(&'static str, Vec<f32>)> {
        let colour = self.colour;
        let mut planes = self.channels.into_tinted_exr_planes(tint);
        if let Some(colour) = colour {
            for (c, (_, plane)) in planes.iter_mut().take(3).enumerate() {
                for (v, rgb) in plane.iter_mut().zip(&colour) {
                    *v = rgb[c] * tint[c];
                }
            }
        }
        planes.push(("visibility", self.visibility));
        planes
    }
}

/// Renders `technique` on the mesh into [`MeshChannels`]; `progress` hears one step a row.
pub fn render_channels(
    asset: &MeshAsset,
    technique: &TechniqueRef,
    params: &Params,
    scene: &Scene,
    view: &MeshView,
    progress: Progress,
) -> MeshChannels {
    let tracer = Tracer::new(asset, view, scene, params.renderer);
    let lighting = Lighting::new(asset, technique, params, scene, view);
    let (size, spp) = (scene.size as usize, scene.spp.max(1) as usize);
    let mut c = Channels::zeros(scene.size);
    let mut visibility = vec![0.0f32; size * size];
    let textured = lighting.textured();
    let mut colour = vec![[0.0f32; 3]; if textured { size * size } else { 0 }];
    let ticker = Ticker::new(scene.size.into(), progress);
    // Without a texture, no colour rows: each row's slice is empty.
    let colour_rows = colour.par_chunks_mut(size.max(1)).map(Some).chain(
        (0..if textured { 0 } else { size })
            .into_par_iter()
            .map(|_| None),
    );
    c.par_rows()
        .zip(visibility.par_chunks_mut(size))
        .zip(colour_rows)
        .enumerate()
        .for_each_init(
            || (Vec::new(), Vec::new(), Vec::new(), Points::default()),
            |(samples, visible, sums, points), (py, ((mut rows, v), mut rgb_row))| {
                sums.clear();
                sums.resize_with(size, || (Sums::default(), 0.0f32, [0.0f32; 3]));
                // A few pixels at a time, so that their samples stay in the core's cache
                // from the trace to the sums; the sums are the same, in the same order.
                let chunk = (CHUNK_SAMPLES / spp).max(1);
                for x0 in (0..size).step_by(chunk) {
                    tracer.samples(py, x0..(x0 + chunk).min(size), samples);
                    visible.clear();
                    visible.extend(samples.iter().map(|s| lighting.visibility(s)));
                    let mut k = 0;
                    lighting.blocks(samples, visible, |block, lobe, gs, wis| {
                        points.of(block, wis);
                        let mut on = points.out.iter();
                        for (((s, &l), &gv), &wi) in block.iter().zip(lobe).zip(gs).zip(wis) {
                            let (p, seen, rgb) = &mut sums[x0 + k / spp];
                            let ray = visible[k];
                            k += 1;
                            if !s.hit() {
                                continue;
                            }
                            let point = *on.next().expect("a point per hit");
                            if l.is_nan() {
                                continue;
                            }
                            let frame = Frame {
                                ng: s.geom.ng,
                                ns: s.geom.ns,
                                wi,
                            };
                            p.add_at(l * gv, frame, point, gv);
                            *seen += ray;
                            if textured {
                                let a = lighting.albedo(s);
                                for (c, a) in rgb.iter_mut().zip(a.to_array()) {
                                    *c += l * gv * a;
                                }
                            }
                        }
                    });
                }
                for (px, (p, seen, rgb)) in sums.iter().enumerate() {
                    p.write(&mut rows, px, spp);
                    if let Some(out) = rgb_row.as_deref_mut() {
                        out[px] = rgb.map(|c| c / spp as f32);
                    }
                    v[px] = if p.hits() > 0 {
                        seen / p.hits() as f32
                    } else {
                        0.0
                    };
                }
                ticker.tick();
            },
        );
    MeshChannels {
        channels: c,
        visibility,
        colour: textured.then_some(colour),
    }
}
