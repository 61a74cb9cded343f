//! The user's own meshes: loading a 81 920-triangle OBJ (an icosphere at subdivision 6, smooth
//! normals) and building its BVH; camera rays (a 256² view at 1 spp); and what the window
//! redoes after a light change — shadow rays from the cached hits, plain and with the geometry
//! offset, and shading five techniques — on every core; and a light change on a 100 352-triangle
//! terrain (shadow rays and one image).
//!
//! `cargo bench -p terminator-core --bench mesh`

// Test and benchmark helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::fmt::Write as _;
use std::hint::black_box;
use terminator_core::Vec3;
use terminator_core::mesh::Mesh;
use terminator_core::mesh::bvh::MeshBvh;
use terminator_core::mesh::render::{MeshAsset, MeshGeometry, MeshView};
use terminator_core::mesh::shapes::icosphere;
use terminator_core::mesh::smooth_normals::area_weighted;
use terminator_core::renderer::Renderer;
use terminator_core::{Params, Scene, Technique, TechniqueRef};

/// The mesh as an OBJ file's text: positions, normals and faces.
fn obj_text(mesh: &Mesh) -> String {
    let mut s = String::new();
    for p in &mesh.positions {
        writeln!(s, "v {} {} {}", p.x, p.y, p.z).unwrap();
    }
    for n in &mesh.normals {
        writeln!(s, "vn {} {} {}", n.x, n.y, n.z).unwrap();
    }
    for [a, b, c] in &mesh.triangles {
        let (a, b, c) = (a + 1, b + 1, c + 1);
        writeln!(s, "f {a}//{a} {b}//{b} {c}//{c}").unwrap();
    }
    s
}

/// A 100 352-triangle terrain: a 225 × 225-vertex grid over [−1, 1]², heights from two waves,
/// smooth normals from the faces.
fn terrain() -> Mesh {
    let n = 225u32;
    let at = |i: u32| i as f32 / (n - 1) as f32 * 2.0 - 1.0;
    let mut positions = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (x, z) = (at(i), at(j));
            positions.push(Vec3::new(x, 0.15 * (4.0 * x).sin() * (3.0 * z).cos(), z));
        }
    }
    let mut triangles = Vec::new();
    for j in 0..n - 1 {
        for i in 0..n - 1 {
            let v = j * n + i;
            triangles.push([v, v + n, v + 1]);
            triangles.push([v + 1, v + n, v + n + 1]);
        }
    }
    let normals = area_weighted(&positions, &triangles);
    Mesh {
        name: "terrain".into(),
        positions,
        normals,
        triangles,
        ..Mesh::default()
    }
}

fn relight_100k(c: &mut Criterion) {
    let asset = MeshAsset::new(terrain());
    assert_eq!(asset.mesh.triangles.len(), 100_352);
    let scene = Scene::default();
    let view = MeshView::default();
    let geometry = MeshGeometry::build(&asset, &view, &scene, Renderer::Paper);
    let p = Params::default();
    let t: TechniqueRef = Technique::DreamWorks.into();
    let mut group = c.benchmark_group("mesh_100352");
    group.sample_size(20);
    group.bench_function("relight_256", |b| {
        b.iter(|| {
            let s = geometry.shadows(&asset, &scene, &view);
            black_box(geometry.shade(&asset, &t, &p, &scene, &s))
        })
    });
    group.finish();
}

fn mesh(c: &mut Criterion) {
    let sphere = icosphere(6);
    assert_eq!(sphere.triangles.len(), 81_920);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("icosphere-6.obj");
    std::fs::write(&path, obj_text(&sphere)).unwrap();
    let mut group = c.benchmark_group("mesh_81920");
    group.sample_size(10);
    group.bench_function("load_obj", |b| {
        b.iter(|| black_box(Mesh::load(&path).unwrap()))
    });
    group.bench_function("bvh_build", |b| {
        b.iter(|| black_box(MeshBvh::build(&sphere)))
    });
    let asset = MeshAsset::new(sphere);
    let scene = Scene::default(); // 256², 1 spp, the grazing light
    let plain = MeshView::default();
    let offset = MeshView {
        geometry_offset: Some(0.1),
        ..plain
    };
    group.bench_function("camera_rays_256", |b| {
        b.iter(|| black_box(MeshGeometry::build(&asset, &plain, &scene, Renderer::Paper)))
    });
    let geometry = MeshGeometry::build(&asset, &plain, &scene, Renderer::Paper);
    group.bench_function("shadow_rays_256", |b| {
        b.iter(|| black_box(geometry.shadows(&asset, &scene, &plain)))
    });
    group.bench_function("shadow_rays_256_offset", |b| {
        b.iter(|| black_box(geometry.shadows(&asset, &scene, &offset)))
    });
    let shadows = geometry.shadows(&asset, &scene, &plain);
    let row: Vec<TechniqueRef> = terminator_core::panels(false, None);
    assert_eq!(row.len(), 5);
    let p = Params::default();
    group.bench_function("shade_row_256", |b| {
        b.iter(|| {
            for t in &row {
                black_box(geometry.shade(&asset, t, &p, &scene, &shadows));
            }
        })
    });
    group.bench_function("relight_256", |b| {
        // What a light drag costs: shadow rays, then the selected technique's image.
        let t: TechniqueRef = Technique::DreamWorks.into();
        b.iter(|| {
            let s = geometry.shadows(&asset, &scene, &plain);
            black_box(geometry.shade(&asset, &t, &p, &scene, &s))
        })
    });
    group.finish();
}

criterion_group!(benches, mesh, relight_100k);
criterion_main!(benches);
