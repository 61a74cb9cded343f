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
    let ticker = Ticker::new(scene.size.into(), progress);
    c.par_rows()
        .zip(visibility.par_chunks_mut(size))
        .enumerate()
        .for_each_init(
            || (Vec::new(), Vec::new(), Vec::new(), Points::default()),
            |(samples, visible, sums, points), (py, (mut rows, v))| {
                tracer.samples(py, 0..size, samples);
                visible.clear();
                visible.extend(samples.iter().map(|s| lighting.visibility(s)));
                sums.clear();
                sums.resize_with(size, || (Sums::default(), 0.0f32));
                let mut k = 0;
                lighting.blocks(samples, visible, |block, lobe, gs, wis| {
                    points.of(block, wis);
                    let mut on = points.out.iter();
                    for (((s, &l), &gv), &wi) in block.iter().zip(lobe).zip(gs).zip(wis) {
                        let (p, seen): &mut (Sums, f32) = &mut sums[k / spp];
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
                    }
                });
                for (px, (p, seen)) in sums.iter().enumerate() {
                    p.write(&mut rows, px, spp);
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
    }
}
