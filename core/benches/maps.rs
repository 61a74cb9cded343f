//! The user's own maps: loading a 4096² normal map (8-bit PNG of fine noise-like detail, 8-bit
//! PNG of the rivets example tiled 8 × 8, 16-bit PNG and OpenEXR), and
//! re-shading five 256² spheres with a map at one sample per pixel on one core, as the window
//! does after a light or parameter change.
//!
//! `cargo bench -p terminator-core --bench maps`

// Test and benchmark helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use image::{DynamicImage, ImageBuffer, Rgb};
use std::hint::black_box;
use std::sync::Arc;
use terminator_core::{
    Geometry, MapKind, NormalMap, Params, Scene, SurfaceKind, SurfaceMap, Technique, YConvention,
};

/// A 4096² normal map with detail at every scale, like a baked one: leans from a few sines.
fn big_map() -> ImageBuffer<Rgb<f32>, Vec<f32>> {
    ImageBuffer::from_fn(4096, 4096, |x, y| {
        let (u, v) = (x as f32 / 4096.0, y as f32 / 4096.0);
        let a = 0.4 * (u * 97.0).sin() * (v * 53.0).cos() + 0.2 * ((u + v) * 611.0).sin();
        let b = 0.4 * (v * 89.0).sin() * (u * 41.0).cos() + 0.2 * ((u - v) * 577.0).cos();
        let z = (1.0 - a * a - b * b).max(0.0).sqrt();
        Rgb([a * 0.5 + 0.5, b * 0.5 + 0.5, z * 0.5 + 0.5])
    })
}

fn maps(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let float = DynamicImage::ImageRgb32F(big_map());
    let rivets = image::open(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../assets/rivets-normal.png"
    ))
    .unwrap()
    .to_rgb8();
    let tiled = ImageBuffer::from_fn(4096, 4096, |x, y| *rivets.get_pixel(x % 512, y % 512));
    let files = [
        ("png8", "m8.png", DynamicImage::ImageRgb8(float.to_rgb8())),
        ("png8-rivets", "r8.png", DynamicImage::ImageRgb8(tiled)),
        (
            "png16",
            "m16.png",
            DynamicImage::ImageRgb16(float.to_rgb16()),
        ),
        ("exr", "m.exr", float),
    ];
    let kind = MapKind::Normal(YConvention::Gl);
    let mut group = c.benchmark_group("map_4096");
    group.sample_size(10);
    for (name, file, img) in &files {
        let path = dir.path().join(file);
        img.save(&path).unwrap();
        group.bench_function(format!("load/{name}"), |b| {
            b.iter(|| black_box(NormalMap::load(&path, kind).unwrap()))
        });
    }
    group.finish();

    let texture = Arc::new(NormalMap::load(&dir.path().join("m8.png"), kind).unwrap());
    let mut group = c.benchmark_group("sphere_256_map");
    group.sample_size(20);
    for surface in [SurfaceKind::Bumps, SurfaceKind::Plane] {
        let mut scene = Scene::default();
        scene.surface.kind = surface;
        scene.surface.map = Some(SurfaceMap {
            tiles: 2,
            ..SurfaceMap::new(texture.clone())
        });
        let g1 = Geometry::build(&scene.surface, 256, 1);
        let mut k = 0u32;
        group.bench_function(format!("reshade_five_1spp/{surface}"), |b| {
            b.iter(|| {
                k = k.wrapping_add(1);
                scene.light.azimuth = 60.0 + (k % 40) as f32;
                for t in Technique::FIGURE_1 {
                    black_box(g1.shade(t, &Params::default(), &scene));
                }
            })
        });
        group.bench_function(format!("geometry_1spp/{surface}"), |b| {
            b.iter(|| Geometry::build(black_box(&scene.surface), 256, 1))
        });
    }
    group.finish();
}

criterion_group!(benches, maps);
criterion_main!(benches);
