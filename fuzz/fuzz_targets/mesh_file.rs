//! Any bytes as an OBJ or a GLB mesh file: never a panic; what loads is a checked mesh (every
//! index in range, every position finite, unit normals) that renders without a NaN, and what
//! is refused says so in one line.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;
use terminator_core::renderer::Renderer;
use terminator_core::mesh::render::{MeshAsset, MeshGeometry, MeshView};
use terminator_core::mesh::{gltf, obj};
use terminator_core::{Params, Scene, Technique, TechniqueRef};

fuzz_target!(|data: &[u8]| {
    let loaded = if data.first().is_some_and(|b| b & 1 == 1) {
        gltf::from_bytes(data, Path::new("fuzz.glb"), None)
    } else {
        obj::from_bytes(data, Path::new("fuzz.obj"))
    };
    match loaded {
        Ok(mesh) => {
            let n = mesh.positions.len();
            assert!(mesh.triangles.iter().flatten().all(|&i| (i as usize) < n));
            assert!(mesh.positions.iter().all(|p| p.is_finite()));
            assert!(mesh.normals.iter().all(|v| (v.length() - 1.0).abs() < 1e-3));
            let asset = MeshAsset::new(mesh);
            let scene = Scene {
                size: 16,
                ..Scene::default()
            };
            let view = MeshView::default();
            let geometry = MeshGeometry::build(&asset, &view, &scene, Renderer::Paper);
            let shadows = geometry.shadows(&asset, &scene, &view);
            let t = TechniqueRef::from(Technique::DreamWorks);
            let radiance = geometry.shade(&asset, &t, &Params::default(), &scene, &shadows);
            assert!(radiance.iter().all(|l| l.is_finite() && *l >= 0.0));
        }
        Err(e) => assert_eq!(e.to_string().lines().count(), 1),
    }
});
