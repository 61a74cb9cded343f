//! Sphere preview speed: re-shading five 256² spheres (the (a)–(e) row) at one sample per pixel
//! after a light or parameter change, on one core; building the cached geometry; and the full
//! 16-sample refinement the window runs in the background; and one user technique's sphere.
//! Beside the refinement, the same five spheres streamed as the export renders them (a span of
//! samples at a time, never the whole geometry).
//!
//! `cargo bench -p terminator-core --bench preview`

// Test and benchmark helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use terminator_core::shading::preview::{no_progress, render_streamed_into};
use terminator_core::{
    Geometry, Params, Scene, SurfaceKind, Technique, TechniqueRef, UserRef, UserTechnique,
};

fn preview(c: &mut Criterion) {
    let mut group = c.benchmark_group("sphere_256");
    group.sample_size(20);
    for kind in SurfaceKind::ALL {
        let mut scene = Scene::default();
        scene.surface.kind = kind;
        let g1 = Geometry::build(&scene.surface, 256, 1);
        let mut k = 0u32;
        group.bench_function(format!("reshade_five_1spp/{kind}"), |b| {
            b.iter(|| {
                k = k.wrapping_add(1);
                scene.light.azimuth = 60.0 + (k % 40) as f32;
                for t in Technique::FIGURE_1 {
                    black_box(g1.shade(t, &Params::default(), &scene));
                }
            })
        });
        group.bench_function(format!("geometry_1spp/{kind}"), |b| {
            b.iter(|| Geometry::build(black_box(&scene.surface), 256, 1))
        });
    }
    let scene = Scene::default();
    // One user technique's sphere (an expression, evaluated per sample) beside one built-in's.
    let g1 = Geometry::build(&scene.surface, 256, 1);
    let examples = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../techniques");
    let power: TechniqueRef =
        UserRef::new(UserTechnique::load(&examples.join("cosine-power.toml")).unwrap()).into();
    group.bench_function("reshade_one_1spp/user-cosine-power", |b| {
        b.iter(|| black_box(g1.shade(&power, &Params::default(), &scene)))
    });
    group.bench_function("reshade_one_1spp/dreamworks", |b| {
        b.iter(|| black_box(g1.shade(Technique::DreamWorks, &Params::default(), &scene)))
    });
    group.bench_function("refine_five_16spp/bumps", |b| {
        b.iter(|| {
            let g = Geometry::build(&scene.surface, 256, 16);
            for t in Technique::FIGURE_1 {
                black_box(g.render(t, &Params::default(), &scene));
            }
        })
    });
    group.bench_function("stream_five_16spp/bumps", |b| {
        let scene = Scene {
            spp: 16,
            ..scene.clone()
        };
        let five = Technique::FIGURE_1.map(TechniqueRef::from);
        let lefts = [0, 256, 512, 768, 1024];
        b.iter(|| {
            let mut canvas = image::RgbImage::new(5 * 256, 256);
            let p = Params::default();
            render_streamed_into(&mut canvas, 0, &lefts, &five, &p, &scene, &no_progress);
            black_box(canvas)
        })
    });
    group.finish();
}

criterion_group!(benches, preview);
criterion_main!(benches);
