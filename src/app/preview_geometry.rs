//! What the preview renders from, whatever it shows: the sphere's cached normals
//! ([`Geometry`]) or the user's mesh's camera hits and shadow rays ([`MeshShot`]), behind one
//! type, [`PreviewGeometry`], that the spheres' textures, the pixel → heatmap link, the lit
//! pixels' points and density, and the changed pixels all read.
//!
//! A mesh's camera hits depend on the mesh, the orbit, the image size, the sample count and the
//! map and the renderer profile (whose pipeline builds the normals); its shadow rays on those
//! and the light and the geometry offset; the shading on the
//! rest. [`MeshShot::for_key`] re-traces, re-casts or reuses accordingly, so a light drag costs
//! shadow rays and shading, a technique's α only shading.

use super::user::TechniqueId;
use std::sync::Arc;
use terminator_core::mesh::linked;
use terminator_core::mesh::render::{MeshAsset, MeshGeometry, MeshView, Shadows};
use terminator_core::renderer::Renderer;
use terminator_core::shading::changes::{self, Changes};
use terminator_core::{Frame, Geometry, Light, Params, Point, Scene, SurfaceMap, TechniqueRef};
use terminator_core::{Technique, Vec3};

/// Samples per pixel of the refined images.
pub const REFINED_SPP: u32 = 16;

/// Everything the spheres' pixels depend on.
#[derive(Clone, Debug, PartialEq)]
pub struct PreviewKey {
    /// Surface, material, light, exposure, size.
    pub scene: Scene,
    /// α, δ and the options.
    pub params: Params,
    /// The spheres shown: where each goes, and the technique it shades with.
    pub techniques: Vec<(TechniqueId, TechniqueRef)>,
    /// The user's mesh and its view, when the preview shows it instead of the sphere.
    pub mesh: Option<MeshKey>,
}

impl PreviewKey {
    /// The samples per pixel the refinement reaches: [`REFINED_SPP`], or fewer for a mesh
    /// (see [`mesh_refined_spp`]).
    pub fn refined_spp(&self) -> u32 {
        match self.mesh {
            Some(_) => mesh_refined_spp(self.scene.size, REFINED_SPP),
            None => REFINED_SPP,
        }
    }
}

/// Bytes a refined mesh holds per sample: its camera hit and its shadow ray's verdict.
pub const MESH_SAMPLE_BYTES: u64 = 100;
/// The most bytes the refined mesh's samples may take.
pub const MESH_REFINED_BUDGET: u64 = 200_000_000;

/// The samples per pixel the mesh refines to at `size`: `wanted`, or fewer so that
/// size² · spp · [`MESH_SAMPLE_BYTES`] stays within [`MESH_REFINED_BUDGET`] (at least 1).
pub fn mesh_refined_spp(size: u32, wanted: u32) -> u32 {
    let per_spp = u64::from(size).pow(2).max(1) * MESH_SAMPLE_BYTES;
    let cap = (MESH_REFINED_BUDGET / per_spp).clamp(1, u64::from(u32::MAX)) as u32;
    wanted.clamp(1, cap)
}

/// The user's mesh as the preview's key names it: the loaded asset (compared by identity, a
/// new load is a new mesh) and the view it is seen with.
#[derive(Clone)]
pub struct MeshKey {
    /// The loaded mesh.
    pub asset: Arc<MeshAsset>,
    /// Orbit and geometry offset.
    pub view: MeshView,
    /// The profile whose pipeline builds the hits' normals.
    pub renderer: Renderer,
}

impl MeshKey {
    /// The key of `asset` seen with `view`, under `renderer`'s pipeline.
    pub fn new(asset: Arc<MeshAsset>, view: MeshView, renderer: Renderer) -> Self {
        Self {
            asset,
            view,
            renderer,
        }
    }
}

impl PartialEq for MeshKey {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.asset, &other.asset)
            && self.view == other.view
            && self.renderer == other.renderer
    }
}

impl std::fmt::Debug for MeshKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MeshKey")
            .field("asset", &self.asset)
            .field("view", &self.view)
            .field("renderer", &self.renderer)
            .finish()
    }
}

/// What a mesh's camera hits were traced with beside the view: the map and the bump strength
/// (a height map leans by it).
type HitInputs = (Option<SurfaceMap>, f32);

fn hit_inputs(scene: &Scene) -> HitInputs {
    (scene.surface.map.clone(), scene.surface.strength)
}

/// A mesh's camera hits and shadow rays at one view, size, sample count, map and light.
pub struct MeshShot {
    /// The mesh.
    pub asset: Arc<MeshAsset>,
    /// The camera's hits.
    pub geometry: Arc<MeshGeometry>,
    /// The shadow rays' verdicts.
    pub shadows: Arc<Shadows>,
    inputs: HitInputs,
}

impl MeshShot {
    /// Whether the camera hits are those of `key` at `scene`'s size, `spp` and map: the same
    /// camera (the orbit, or the file's), and the same tint, point light and base colour
    /// texture, which the hits' view carries into their shading.
    pub fn hits_fit(&self, key: &MeshKey, scene: &Scene, spp: u32) -> bool {
        let g = &self.geometry;
        Arc::ptr_eq(&self.asset, &key.asset)
            && g.renderer == key.renderer
            && g.view.orbit == key.view.orbit
            && g.view.file_camera == key.view.file_camera
            && g.view.tint == key.view.tint
            && g.view.lamp == key.view.lamp
            && g.view.albedo_texture == key.view.albedo_texture
            && g.size == scene.size
            && g.spp == spp
            && self.inputs == hit_inputs(scene)
    }

    /// Whether the hits and the shadow rays are those of `key` at `scene` and `spp`.
    pub fn fits(&self, key: &MeshKey, scene: &Scene, spp: u32) -> bool {
        self.hits_fit(key, scene, spp)
            && self.shadows.light == scene.light
            && self.shadows.geometry_offset == key.view.geometry_offset
    }

    /// The shot of `key` at `scene` and `spp`: `cached` itself if it fits, its hits with new
    /// shadow rays if only the light or the offset changed, else traced anew.
    pub fn for_key(
        cached: Option<&Arc<Self>>,
        key: &MeshKey,
        scene: &Scene,
        spp: u32,
    ) -> Arc<Self> {
        let mut scene = scene.clone();
        scene.spp = spp;
        match cached {
            Some(c) if c.fits(key, &scene, spp) => c.clone(),
            Some(c) if c.hits_fit(key, &scene, spp) => Arc::new(Self {
                asset: c.asset.clone(),
                shadows: Arc::new(c.geometry.shadows(&key.asset, &scene, &key.view)),
                geometry: c.geometry.clone(),
                inputs: c.inputs.clone(),
            }),
            _ => {
                let geometry = MeshGeometry::build(&key.asset, &key.view, &scene, key.renderer);
                let shadows = geometry.shadows(&key.asset, &scene, &key.view);
                Arc::new(Self {
                    asset: key.asset.clone(),
                    geometry: Arc::new(geometry),
                    shadows: Arc::new(shadows),
                    inputs: hit_inputs(&scene),
                })
            }
        }
    }
}

/// What the preview renders from: the sphere's normals or the mesh's hits and shadows.
#[derive(Clone)]
pub enum PreviewGeometry {
    /// The sphere (or plane) surfaces.
    Sphere(Arc<Geometry>),
    /// The user's mesh.
    Mesh(Arc<MeshShot>),
}

/// What the pointer finds on a preview pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelFrame {
    /// Ng, Ns and ωi.
    pub frame: Frame,
    /// On a mesh, the interpolated vertex normal before any map (what `estevez-smooth`
    /// measures from).
    pub smooth: Option<Vec3>,
    /// On a mesh, whether the pixel's (first) shadow ray reached the light.
    pub visible: Option<bool>,
}

impl PreviewGeometry {
    /// Image side in pixels.
    pub fn size(&self) -> u32 {
        match self {
            PreviewGeometry::Sphere(g) => g.size,
            PreviewGeometry::Mesh(m) => m.geometry.size,
        }
    }

    /// Samples per pixel.
    pub fn spp(&self) -> u32 {
        match self {
            PreviewGeometry::Sphere(g) => g.spp,
            PreviewGeometry::Mesh(m) => m.geometry.spp,
        }
    }

    /// Whether both are the very same cached geometry.
    pub fn same(&self, other: &Self) -> bool {
        match (self, other) {
            (PreviewGeometry::Sphere(a), PreviewGeometry::Sphere(b)) => Arc::ptr_eq(a, b),
            (PreviewGeometry::Mesh(a), PreviewGeometry::Mesh(b)) => Arc::ptr_eq(a, b),
            _ => false,
        }
    }

    /// Whether it is the geometry of `scene` (and of `mesh`, when the mesh is shown) at `spp`.
    pub fn fits(&self, scene: &Scene, mesh: Option<&MeshKey>, spp: u32) -> bool {
        match (self, mesh) {
            (PreviewGeometry::Sphere(g), None) => {
                g.surface == scene.surface && g.size == scene.size && g.spp == spp
            }
            (PreviewGeometry::Mesh(m), Some(key)) => m.fits(key, scene, spp),
            _ => false,
        }
    }

    /// The frame of pixel (px, py) under `light`, if it shows the surface.
    pub fn pixel(&self, px: u32, py: u32, light: &Light) -> Option<PixelFrame> {
        match self {
            PreviewGeometry::Sphere(g) => g.frame_at(px, py, light).map(|frame| PixelFrame {
                frame,
                smooth: None,
                visible: None,
            }),
            PreviewGeometry::Mesh(m) => {
                let g = &m.geometry;
                let frame = g.frame_at(&m.asset, px, py, light)?;
                let smooth = g.sample_at(px, py).map(|s| s.smooth);
                let first = (py as usize * g.size as usize + px as usize) * g.spp.max(1) as usize;
                let visible = m.shadows.visibility.get(first).map(|&v| v > 0.0);
                Some(PixelFrame {
                    frame,
                    smooth,
                    visible,
                })
            }
        }
    }

    /// The framework points of the pixels lit from above the geometric horizon, every
    /// `stride`-th pixel each way.
    pub fn points(&self, light: &Light, stride: u32) -> Vec<Point> {
        match self {
            PreviewGeometry::Sphere(g) => g.points(light, stride),
            PreviewGeometry::Mesh(m) => m.geometry.points(&m.asset, light, stride),
        }
    }

    /// Linear radiance of every pixel, row 0 on top.
    pub fn shade(&self, t: &TechniqueRef, params: &Params, scene: &Scene) -> Vec<f32> {
        match self {
            PreviewGeometry::Sphere(g) => g.shade(t, params, scene),
            PreviewGeometry::Mesh(m) => m.geometry.shade(&m.asset, t, params, scene, &m.shadows),
        }
    }

    /// The shaded image, sRGB, as the window uploads it.
    pub fn render(&self, t: &TechniqueRef, params: &Params, scene: &Scene) -> egui::ColorImage {
        let img = match self {
            PreviewGeometry::Sphere(g) => g.render(t, params, scene),
            PreviewGeometry::Mesh(m) => m.geometry.render(&m.asset, t, params, scene, &m.shadows),
        };
        let size = [img.width() as usize, img.height() as usize];
        egui::ColorImage::from_rgb(size, img.as_raw())
    }

    /// The radiance of `harsh`, what [`PreviewGeometry::changes`] compares with.
    pub fn baseline(&self, params: &Params, scene: &Scene) -> Vec<f32> {
        self.shade(&Technique::Harsh.into(), params, scene)
    }

    /// What `radiance` (the technique's [`PreviewGeometry::shade`]) changes against `harsh`.
    pub fn changes(
        &self,
        t: &TechniqueRef,
        (params, scene): (&Params, &Scene),
        radiance: &[f32],
        harsh: &[f32],
    ) -> Changes {
        match self {
            PreviewGeometry::Sphere(g) => changes::changes(g, t, params, scene, radiance, harsh),
            PreviewGeometry::Mesh(m) => {
                let on = (&*m.geometry, &*m.asset);
                linked::changes(on, t, params, scene, radiance, harsh)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_refined_mesh_stays_within_its_memory_budget() {
        assert_eq!(mesh_refined_spp(256, 16), 16);
        assert_eq!(mesh_refined_spp(64, 16), 16);
        let at_1024 = mesh_refined_spp(1024, 16);
        assert!((1..16).contains(&at_1024));
        for size in [256, 512, 1024, 2048] {
            let spp = mesh_refined_spp(size, 16);
            let bytes = u64::from(size).pow(2) * u64::from(spp) * MESH_SAMPLE_BYTES;
            assert!(spp == 1 || bytes <= MESH_REFINED_BUDGET, "{size}: {spp}");
        }
        assert_eq!(mesh_refined_spp(8192, 16), 1);
    }
}
