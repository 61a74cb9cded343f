//! What the browser build relies on, checked on the desktop:
//!
//! - It runs the core on one thread: the plain WebAssembly target cannot spawn threads, and
//!   rayon then falls back to the current thread alone. Every parallel path gives the same
//!   numbers and bytes there as on every core: checked by running each inside a one-thread
//!   pool against the default pool.
//! - Its exports are downloads written to memory: every writer gives the same bytes to memory
//!   as to a file.
#![allow(clippy::unwrap_used)]

use rayon::ThreadPoolBuilder;
use std::path::Path;
use terminator_core::export::{self, Montage, Output};
use terminator_core::shading::preview::no_progress;
use terminator_core::{
    Colormap, Field, GridSize, Params, Quantity, Scene, Technique, TechniqueRef,
};

fn one_thread<T: Send>(work: impl FnOnce() -> T + Send) -> T {
    ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(work)
}

fn bits(values: &[f32]) -> Vec<u32> {
    values.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn every_technique_gives_the_same_grid_on_one_thread() {
    let size = GridSize::new(301, 173).unwrap();
    let params = Params {
        alpha: 0.2,
        ..Params::default()
    };
    for t in Technique::ALL {
        for q in [Quantity::G, Quantity::Shaded] {
            let field = Field::new(t, params, q);
            let all = field.evaluate(size);
            let one = one_thread(|| field.evaluate(size));
            assert_eq!(bits(&all.values), bits(&one.values), "{t:?} {q:?}");
        }
    }
}

#[test]
fn the_sphere_row_is_the_same_on_one_thread() {
    let scene = Scene {
        size: 48,
        spp: 4,
        ..Scene::default()
    };
    let row: Vec<TechniqueRef> = Technique::ALL.into_iter().map(Into::into).collect();
    let params = Params::default();
    let render = || export::render_row(&row, &params, &scene, true, &no_progress);
    let all = render();
    let one = one_thread(render);
    assert_eq!(all.dimensions(), one.dimensions());
    assert!(all.as_raw() == one.as_raw());
}

/// Writes with `write` to a file and to memory, on every core and on one thread: the four must
/// be the same bytes.
fn same_bytes(name: &str, write: impl Fn(&mut Output<'_>) + Sync) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    write(&mut Output::File(&path));
    let file = std::fs::read(&path).unwrap();
    assert!(!file.is_empty(), "{name}");
    let memory = |w: &(dyn Fn(&mut Output<'_>) + Sync)| {
        let mut out = Output::memory(Path::new(name));
        w(&mut out);
        out.into_bytes()
    };
    assert!(
        memory(&write) == file,
        "{name}: memory differs from the file"
    );
    assert!(
        one_thread(|| memory(&write)) == file,
        "{name}: one thread differs"
    );
}

#[test]
fn every_export_writes_the_same_bytes_to_memory_as_to_a_file() {
    let size = GridSize::new(96, 64).unwrap();
    let field = Field::new(Technique::Chiang, Params::default(), Quantity::G);
    for name in ["grid.png", "grid.csv", "grid.exr"] {
        same_bytes(name, |out| {
            export::export_grid_to(out, &field, size, Colormap::Magma).unwrap();
        });
    }
    let p = Params::default();
    let figure = Montage::figure_1(p, Quantity::G, Colormap::Viridis, 64).unwrap();
    let compare = Montage::compare(
        Technique::DreamWorks,
        Technique::Chiang,
        p,
        Quantity::Shaded,
        Colormap::Viridis,
        64,
    )
    .unwrap();
    for name in ["figure.png", "figure.svg", "figure.pdf", "figure.csv"] {
        same_bytes(name, |out| {
            export::export_montage_to(out, &figure).unwrap();
        });
        same_bytes(&format!("compare-{name}"), |out| {
            export::export_montage_to(out, &compare).unwrap();
        });
    }
    let scene = Scene {
        size: 32,
        spp: 2,
        ..Scene::default()
    };
    let row: Vec<TechniqueRef> = [Technique::Harsh, Technique::DreamWorks]
        .into_iter()
        .map(Into::into)
        .collect();
    let options = export::sphere::SphereOptions::default();
    for (name, techniques) in [("row.png", &row[..]), ("one.exr", &row[1..])] {
        same_bytes(name, |out| {
            export::sphere::export_sphere_with(out, techniques, &p, &scene, options, &no_progress)
                .unwrap();
        });
    }
}

#[test]
fn a_failed_export_to_memory_holds_nothing_and_names_the_file() {
    let field = Field::new(Technique::Chiang, Params::default(), Quantity::G);
    let mut out = Output::memory(Path::new("view.svg"));
    let size = GridSize::square(8).unwrap();
    let err = export::export_grid_to(&mut out, &field, size, Colormap::Viridis).unwrap_err();
    assert!(err.to_string().contains("view.svg"), "{err}");
    assert!(out.into_bytes().is_empty());
}
