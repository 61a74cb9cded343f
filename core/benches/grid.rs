//! Grid evaluation speed for every technique at 1024×1024: single-threaded and over rayon's
//! threads, reported in cells per second. Also colouring a grid through a colour-map table, and
//! the shipped user-defined techniques (expressions) at 512², one core.
//!
//! `cargo bench -p terminator-core --bench grid`

// Test and benchmark helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use terminator_core::{Colormap, Field, GridSize, Params, Quantity, Technique};

fn evaluate(c: &mut Criterion) {
    let size = GridSize::square(1024).unwrap();
    let mut out = vec![0.0f32; size.cells()];
    let mut group = c.benchmark_group("grid_1024");
    group.throughput(Throughput::Elements(size.cells() as u64));
    for technique in Technique::ALL {
        let field = Field::new(technique, Params::default(), Quantity::G);
        group.bench_function(BenchmarkId::new("serial", technique.id()), |b| {
            b.iter(|| field.evaluate_into(size, black_box(&mut out), false))
        });
        group.bench_function(BenchmarkId::new("parallel", technique.id()), |b| {
            b.iter(|| field.evaluate_into(size, black_box(&mut out), true))
        });
    }
    group.finish();
}

fn colorize(c: &mut Criterion) {
    let size = GridSize::square(1024).unwrap();
    let grid = Field::new(Technique::DreamWorks, Params::default(), Quantity::G).evaluate(size);
    let lut = Colormap::Viridis.lut();
    let mut rgb = vec![0u8; size.cells() * 3];
    let mut group = c.benchmark_group("colorize_1024");
    group.throughput(Throughput::Elements(size.cells() as u64));
    group.bench_function("viridis_rgb", |b| {
        b.iter(|| lut.colorize_into(black_box(&grid.values), &mut rgb))
    });
    let mut rgba = vec![[0u8; 4]; size.cells()];
    group.bench_function("viridis_rgba", |b| {
        b.iter(|| lut.colorize_rgba(black_box(&grid.values), &mut rgba))
    });
    group.finish();

    // One row of a 1024² grid at a time, as the fused path colours it: values and pixels in
    // the first-level cache, so this is the colouring itself, not the memory it streams.
    let mut group = c.benchmark_group("colorize_row_1024");
    group.throughput(Throughput::Elements(1024));
    let row = &grid.values[600 * 1024..601 * 1024];
    let mut px = vec![[0u8; 4]; 1024];
    group.bench_function("viridis_rgba", |b| {
        b.iter(|| lut.colorize_rgba(black_box(row), &mut px))
    });
    // A row where every value differs (a gradient): no block is one colour.
    let gradient: Vec<f32> = (0..1024).map(|i| i as f32 / 1023.0).collect();
    group.bench_function("viridis_rgba_gradient", |b| {
        b.iter(|| lut.colorize_rgba(black_box(&gradient), &mut px))
    });
    let mut rgb_row = vec![0u8; 3 * 1024];
    group.bench_function("viridis_rgb", |b| {
        b.iter(|| lut.colorize_into(black_box(row), &mut rgb_row))
    });
    group.finish();

    // Evaluate and colour, row by row, as the window's textures and the PNG export do.
    let mut group = c.benchmark_group("pixels_1024");
    group.throughput(Throughput::Elements(size.cells() as u64));
    for t in [Technique::Chiang, Technique::DreamWorks] {
        let field = Field::new(t, Params::default(), Quantity::G);
        for (name, parallel) in [("serial", false), ("parallel", true)] {
            group.bench_function(BenchmarkId::new(name, t.id()), |b| {
                b.iter(|| {
                    terminator_core::pixels::rgba(&field, size, lut, black_box(&mut rgba), parallel)
                })
            });
        }
    }
    group.finish();
}

fn user_expressions(c: &mut Criterion) {
    let size = GridSize::square(512).unwrap();
    let mut group = c.benchmark_group("user_expression_512");
    group.throughput(Throughput::Elements(size.cells() as u64));
    let examples = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../techniques");
    for file in ["eq3.toml", "cosine-power.toml", "schussler.toml"] {
        let t = terminator_core::expr::UserTechnique::load(&examples.join(file)).unwrap();
        let values = t.defaults();
        group.bench_function(
            BenchmarkId::new("serial", file.trim_end_matches(".toml")),
            |b| b.iter(|| t.evaluate(size, &Params::default(), black_box(&values))),
        );
        // The same through a Field, on every thread, as the window's large grids and exports
        // evaluate it.
        let field = terminator_core::Field::new(
            terminator_core::UserRef::new(t.clone()),
            Params::default(),
            terminator_core::Quantity::G,
        );
        group.bench_function(
            BenchmarkId::new("field_parallel", file.trim_end_matches(".toml")),
            |b| b.iter(|| black_box(&field).evaluate(size)),
        );
    }
    group.finish();
}

criterion_group!(benches, evaluate, colorize, user_expressions);
criterion_main!(benches);
