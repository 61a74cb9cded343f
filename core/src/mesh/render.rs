//! The user's mesh, rendered as the sphere is: a pinhole camera on an [`Orbit`], one
//! directional light given in camera space, and per sample
//!   L = E · exposure · (ρ/π + f_GGX) · max(Ns·ωi, 0) · G(Ng, Ns, ωi) · V
//! where Ns is the interpolated vertex normal (tilted by a normal map through the tangent
//! frame the profile builds: MikkTSpace's, or Mitsuba's from the facet's ∂p/∂u), Ng the
//! reference normal the renderer profile's [`Pipeline`] names (the facet normal of the
//! triangle hit for the paper, the smooth interpolated normal for Cycles and Mitsuba), and V
//! the shadow ray's verdict.
//!
//! Shadow rays leave the surface as the profile's renderer casts them: as Cycles does
//! (`shadow_ray_offset`, `shadow_ray_setup` in its `kernel/light/sample.h`), from the hit
//! point itself toward the light, skipping the triangle they start on; or as Mitsuba does
//! (`offset_p`), from just off the facet on the light's side. A ray leaving a facet whose plane
//! faces away from the light enters the mesh and meets its far side, so a low-poly mesh with
//! smooth normals shows the faceted terminator without any explicit cut; the geometry offset
//! ([`super::offset`]) lifts the origin toward the smooth surface to remove it, and skips the
//! starting triangle only where the light is above the facet's plane. The techniques' G
//! multiplies on top, as in a renderer.
//!
//! [`MeshGeometry`] caches the camera's hits (what does not depend on the light), so a change
//! of light re-casts shadow rays and re-shades only: the window's path, `size² · spp` samples
//! of about 90 bytes. [`render_streamed_into`] is the export's: rows in parallel, each traced,
//! shadowed and shaded for every technique and dropped, so memory is the image plus a row of
//! samples per worker thread, whatever the sample count.

use super::bvh::MeshBvh;
use super::camera::{Camera, Orbit};
use super::lamp::{Lamp, Toward};
use super::light_bins::LightBins;
use super::offset;
use super::screen_bins::ScreenBins;
use super::stage::StagedCamera;
use super::triangle_mesh::Mesh;
use crate::framework::{Cosines, Frame, Point};
use crate::params::Params;
use crate::renderer::{Pipeline, ReferenceNormal, Renderer, TangentFrame};
use crate::shading::colour_texture::ColourTexture;
use crate::shading::preview::{
    BACKGROUND, Progress, SampleGeom, Scene, Ticker, sample_offsets, sample_shading,
};
use crate::shading::{NormalMap, srgb};
use crate::technique_ref::TechniqueRef;
use glam::{Vec2, Vec3};
use image::RgbImage;
use rayon::prelude::*;
use std::f32::consts::PI;
use std::sync::Arc;

/// Samples shaded together: their G is evaluated at once.
const BLOCK: usize = 1024;

/// A loaded mesh with its hierarchy and bounding sphere: everything that depends on the file
/// alone, built once.
pub struct MeshAsset {
    /// The mesh.
    pub mesh: Arc<Mesh>,
    /// Its triangles' hierarchy.
    pub bvh: MeshBvh,
    /// The centre of the bounding box.
    pub centre: Vec3,
    /// The radius of the sphere about `centre` that holds every vertex a triangle uses.
    pub radius: f32,
    /// Each triangle's unit facet normal ([`Mesh::facet_normal`]), worked out once.
    facets: Vec<Vec3>,
}

impl MeshAsset {
    /// Builds the hierarchy and the bounds.
    pub fn new(mesh: Mesh) -> Self {
        let (lo, hi) = mesh.bounds();
        let centre = (lo + hi) / 2.0;
        let radius = mesh
            .triangles
            .iter()
            .flatten()
            .map(|&i| mesh.positions[i as usize].distance(centre))
            .fold(0.0f32, f32::max);
        let bvh = MeshBvh::build(&mesh);
        let facets = (0..mesh.triangles.len())
            .map(|t| mesh.facet_normal(t))
            .collect();
        Self {
            centre,
            radius: radius.max(1e-6),
            bvh,
            facets,
            mesh: Arc::new(mesh),
        }
    }

    /// Loads `path` (see [`Mesh::load`]) and builds the hierarchy.
    pub fn load(path: &std::path::Path) -> crate::Result<Self> {
        Mesh::load(path).map(Self::new)
    }

    /// Reads a file's contents (see [`Mesh::from_bytes`]) and builds the hierarchy.
    pub fn from_bytes(bytes: &[u8], name: &std::path::Path) -> crate::Result<Self> {
        Mesh::from_bytes(bytes, name).map(Self::new)
    }
}

impl std::fmt::Debug for MeshAsset {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.mesh.summary())
    }
}

/// How the mesh is seen and shadowed, beside the sphere's [`Scene`], whose material, light,
/// exposure, size and sample count it shares, and whose surface's map (a normal or height map
/// from the user, with its strength) replaces the mesh's own normal texture.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct MeshView {
    /// Where the camera is.
    pub orbit: Orbit,
    /// The geometry offset's cutoff, or `None` for plain shadow rays.
    pub geometry_offset: Option<f32>,
    /// Whether to look through the file's own first camera ([`super::stage::Stage`]) where
    /// it has one, instead of the orbit.
    pub file_camera: bool,
    /// What R, G and B multiply the grey radiance by: a scene's base colour and light
    /// ([`super::stage::Stage::tint`]); white otherwise. The background is not tinted.
    pub tint: [f32; 3],
    /// A point or spot light from the file in place of the scene's directional light: each
    /// shaded point's ωi toward it, its falloff and its cone ([`Lamp`]).
    #[serde(skip)]
    pub lamp: Option<Lamp>,
    /// Whether the surface's albedo is the file's base colour texture
    /// ([`Mesh::base_colour_texture`]) at each sample, R, G and B apart (a scene render, whose
    /// tint carries the factor); the texture's absence leaves the albedo 1.
    #[serde(skip)]
    pub albedo_texture: bool,
}

impl Default for MeshView {
    fn default() -> Self {
        Self {
            orbit: Orbit::default(),
            geometry_offset: None,
            file_camera: false,
            tint: [1.0; 3],
            lamp: None,
            albedo_texture: false,
        }
    }
}

impl MeshView {
    /// The camera this view looks through on `asset`: the file's first camera where
    /// [`Self::file_camera`] asks for it and the file has one, else the orbit's.
    pub fn camera(&self, asset: &MeshAsset) -> Camera {
        match self.staged_camera(asset) {
            Some(c) => c.camera,
            None => Camera::framing(self.orbit, asset.centre, asset.radius),
        }
    }

    /// The file's camera this view looks through, if it does.
    pub fn staged_camera<'a>(&self, asset: &'a MeshAsset) -> Option<&'a StagedCamera> {
        self.file_camera
            .then(|| asset.mesh.stage.camera())
            .flatten()
    }

    /// Checks the orbit, the cutoff and the tint.
    pub fn validate(&self) -> crate::Result<()> {
        self.orbit.validate()?;
        if !self.tint.iter().all(|t| t.is_finite() && *t >= 0.0) {
            return Err(crate::Error::OutOfRange {
                name: "tint",
                value: format!("{:?}", self.tint),
                allowed: "three finite factors, 0 or more",
            });
        }
        if let Some(c) = self.geometry_offset
            && !(c.is_finite() && offset::CUTOFF.contains(&c))
        {
            return Err(crate::Error::OutOfRange {
                name: "geometry offset cutoff",
                value: c.to_string(),
                allowed: "0.001 to 1 (Cycles' default is 0.1)",
            });
        }
        Ok(())
    }
}

/// One camera sample: its normals (as the sphere's samples hold them) and what its shadow ray
/// and the geometry offset need. A zero Ng marks a miss.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshSample {
    /// The reference normal (see [`Pipeline::reference`]), Ns and their cosines, both normals
    /// on the side the camera sees.
    pub geom: SampleGeom,
    /// The interpolated vertex normal before any map: the smooth normal.
    pub smooth: Vec3,
    /// The facet's geometric normal, on the side the camera sees.
    pub facet: Vec3,
    /// The hit point.
    pub p: Vec3,
    /// The unit direction toward the camera.
    pub wo: Vec3,
    /// The triangle hit.
    pub triangle: u32,
    /// Barycentric weights of its vertices.
    pub weights: Vec3,
}

impl MeshSample {
    const MISS: MeshSample = MeshSample {
        geom: SampleGeom::MISS,
        smooth: Vec3::ZERO,
        facet: Vec3::ZERO,
        p: Vec3::ZERO,
        wo: Vec3::Z,
        triangle: 0,
        weights: Vec3::ZERO,
    };

    /// Whether the sample hit the mesh.
    pub fn hit(&self) -> bool {
        self.geom.hit()
    }
}

/// The map a render applies: the texture, its lean and its tiles.
#[derive(Clone, Copy)]
struct MapUse<'a> {
    texture: &'a NormalMap,
    lean: f32,
    tiles: f32,
}

/// Casts camera rays at the mesh and builds each hit's normals.
pub(crate) struct Tracer<'a> {
    asset: &'a MeshAsset,
    camera: Camera,
    /// The camera's near clipping distance: hits nearer along its axis are not seen.
    znear: f32,
    size: u32,
    offsets: Vec<Vec2>,
    map: Option<MapUse<'a>>,
    pipeline: Pipeline,
    /// The triangles each tile of the image can show, where that is quicker than the
    /// hierarchy ([`ScreenBins`]): the same hits either way.
    bins: Option<ScreenBins>,
}

impl<'a> Tracer<'a> {
    pub(crate) fn new(
        asset: &'a MeshAsset,
        view: &MeshView,
        scene: &'a Scene,
        renderer: Renderer,
    ) -> Self {
        let map = match (&scene.surface.map, &asset.mesh.normal_texture) {
            (Some(m), _) => Some(MapUse {
                texture: &m.texture,
                lean: m.lean(scene.surface.strength),
                tiles: m.tiles as f32,
            }),
            (None, Some(t)) => Some(MapUse {
                texture: &t.texture,
                lean: t.scale,
                tiles: 1.0,
            }),
            (None, None) => None,
        };
        let has_frame = !asset.mesh.tangents.is_empty() && !asset.mesh.uvs.is_empty();
        let camera = view.camera(asset);
        Self {
            asset,
            camera,
            znear: view.staged_camera(asset).map_or(0.0, |c| c.znear),
            bins: ScreenBins::build(&asset.bvh, &camera, scene.size),
            size: scene.size,
            offsets: sample_offsets(scene.spp),
            map: map.filter(|_| has_frame),
            pipeline: renderer.pipeline(),
        }
    }

    /// The sample through image point (x, y), pixels with y down.
    fn trace(&self, x: f32, y: f32) -> MeshSample {
        let (origin, dir) = self.camera.ray(x, y, self.size);
        let (bvh, camera) = (&self.asset.bvh, &self.camera);
        // The near plane cuts the ray at znear along the camera's axis, as Cycles' camera
        // rays start (`camera_sample_perspective`: nearclip / cos).
        let t_min = if self.znear > 0.0 {
            self.znear / dir.dot(-camera.back).max(f32::MIN_POSITIVE)
        } else {
            0.0
        };
        let hit = match &self.bins {
            Some(bins) => bins.closest(bvh, camera, (x, y), dir, t_min),
            None => bvh.closest(origin, dir, t_min),
        };
        let Some(hit) = hit else {
            return MeshSample::MISS;
        };
        let mesh = &*self.asset.mesh;
        let tri = mesh.triangles[hit.triangle as usize].map(|i| i as usize);
        let w = hit.weights;
        let p = blend(&mesh.positions, &tri, w);
        let wo = -dir;
        let mut ng = self.asset.facets[hit.triangle as usize];
        let n = blend(&mesh.normals, &tri, w);
        let Some(mut smooth) = n.try_normalize() else {
            return MeshSample::MISS;
        };
        if !ng.is_finite() || ng == Vec3::ZERO {
            return MeshSample::MISS;
        }
        // Ng on the side the vertex normals describe, then both toward the camera.
        if ng.dot(smooth) < 0.0 {
            ng = -ng;
        }
        let mut ns = self.mapped(n, smooth, &tri, w, wo).unwrap_or(smooth);
        if ng.dot(wo) < 0.0 {
            (ng, smooth, ns) = (-ng, -smooth, -ns);
        }
        let reference = match self.pipeline.reference {
            ReferenceNormal::Facet => ng,
            ReferenceNormal::Smooth => smooth,
        };
        MeshSample {
            geom: SampleGeom::new(reference, ns),
            smooth,
            facet: ng,
            p,
            wo,
            triangle: hit.triangle,
            weights: w,
        }
    }

    /// Ns tilted by the map in MikkTSpace's frame, built as the pipeline builds it
    /// ([`TangentFrame`]) from the interpolated normal `n` (unnormalised) and `unit` (it
    /// normalised), `wo` toward the camera: `None` without a map or where the frame
    /// degenerates.
    fn mapped(&self, n: Vec3, unit: Vec3, tri: &[usize; 3], w: Vec3, wo: Vec3) -> Option<Vec3> {
        let map = self.map?;
        let mesh = &*self.asset.mesh;
        let t4 = blend(&mesh.tangents, tri, w);
        let st = blend(&mesh.uvs, tri, w) * map.tiles;
        let mut m = self.pipeline.texel(map.texture.texel(st), map.lean);
        let (t, b, n) = match self.pipeline.frame {
            TangentFrame::Orthonormal => {
                let t = (t4.truncate() - unit * unit.dot(t4.truncate())).try_normalize()?;
                let sign = if mesh.tangents[tri[0]].w < 0.0 {
                    -1.0
                } else {
                    1.0
                };
                (t, unit.cross(t) * sign, unit)
            }
            // Cycles' svm_node_normal_map: the interpolated sign multiplies as it is.
            TangentFrame::Interpolated => (t4.truncate(), n.cross(t4.truncate()) * t4.w, n),
            TangentFrame::FacetUv => {
                let dp_du = facet_dp_du(mesh, tri);
                let t = (dp_du - unit * unit.dot(dp_du)).try_normalize()?;
                (t, unit.cross(t), unit)
            }
        };
        // Mitsuba's flip_invalid_normals: a texel facing away from the camera, measured in the
        // orthonormal frame, is mirrored about the normal.
        if self.pipeline.flip_invalid && wo.dot(n) * wo.dot(t * m.x + b * m.y + n * m.z) <= 0.0 {
            m = Vec3::new(-m.x, -m.y, m.z);
        }
        let m = match self.pipeline.frame {
            TangentFrame::Orthonormal | TangentFrame::FacetUv => m.try_normalize()?,
            TangentFrame::Interpolated => m,
        };
        (t * m.x + b * m.y + n * m.z).try_normalize()
    }

    /// Replaces `out` with the samples of pixels `xs` of row `py`, `spp` each.
    pub(crate) fn samples(&self, py: usize, xs: std::ops::Range<usize>, out: &mut Vec<MeshSample>) {
        out.clear();
        for px in xs {
            for o in &self.offsets {
                out.push(self.trace(px as f32 + o.x, py as f32 + o.y));
            }
        }
    }
}

/// A per-vertex attribute of triangle `tri` at barycentric weights `w`.
fn blend<T>(a: &[T], tri: &[usize; 3], w: Vec3) -> T
where
    T: Copy + std::ops::Mul<f32, Output = T> + std::ops::Add<Output = T>,
{
    a[tri[0]] * w.x + a[tri[1]] * w.y + a[tri[2]] * w.z
}

/// The facet's ∂p/∂u from its uvs, as Mitsuba's `compute_surface_interaction` has it; where
/// the uvs are degenerate (a zero determinant), the first vector of Mitsuba's
/// `coordinate_system` (Duff et al. 2017) of the facet's normal.
fn facet_dp_du(mesh: &Mesh, tri: &[usize; 3]) -> Vec3 {
    let [p0, p1, p2] = tri.map(|i| mesh.positions[i]);
    let [uv0, uv1, uv2] = tri.map(|i| mesh.uvs[i]);
    let (dp0, dp1) = (p1 - p0, p2 - p0);
    let (duv0, duv1) = (uv1 - uv0, uv2 - uv0);
    let det = duv0.x * duv1.y - duv0.y * duv1.x;
    if det != 0.0 {
        return (dp0 * duv1.y - dp1 * duv0.y) / det;
    }
    let n = dp0.cross(dp1).normalize_or_zero();
    let sign = 1f32.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    Vec3::new(sign * n.x * n.x * a + 1.0, sign * b, -sign * n.x)
}

/// What shading needs beside the samples, worked out once per light and technique.
pub(crate) struct Lighting<'a> {
    asset: &'a MeshAsset,
    technique: &'a TechniqueRef,
    params: &'a Params,
    scene: &'a Scene,
    /// ωi in the world.
    wi: Vec3,
    /// E · exposure.
    e: f32,
    cutoff: Option<f32>,
    pipeline: Pipeline,
    /// R, G and B's factors on the surface's radiance.
    tint: [f32; 3],
    /// A point or spot light in place of the directional ωi.
    lamp: Option<Lamp>,
    /// The base colour texture and the mesh's texture coordinates, where the view reads it.
    albedo: Option<(&'a ColourTexture, &'a [Vec2])>,
    /// The triangles along ωi by cell of the light's plane ([`LightBins`]), built at the first
    /// shadow ray (a re-shade casts none); `None` inside where the hierarchy is quicker.
    bins: std::sync::OnceLock<Option<LightBins>>,
}

impl<'a> Lighting<'a> {
    pub(crate) fn new(
        asset: &'a MeshAsset,
        technique: &'a TechniqueRef,
        params: &'a Params,
        scene: &'a Scene,
        view: &MeshView,
    ) -> Self {
        let camera = view.camera(asset);
        Self {
            asset,
            technique,
            params,
            scene,
            wi: camera.to_world(scene.light.direction()),
            e: PI * 2f32.powf(scene.exposure),
            cutoff: view.geometry_offset,
            pipeline: params.renderer.pipeline(),
            tint: view.tint,
            lamp: view.lamp,
            albedo: asset
                .mesh
                .base_colour_texture
                .as_deref()
                .filter(|_| view.albedo_texture && !asset.mesh.uvs.is_empty())
                .map(|t| (t, asset.mesh.uvs.as_slice())),
            bins: std::sync::OnceLock::new(),
        }
    }

    /// Whether the albedo varies over the surface (a base colour texture).
    pub(crate) fn textured(&self) -> bool {
        self.albedo.is_some()
    }

    /// The albedo of sample `s`, R, G and B: the base colour texture at its texture
    /// coordinates ([`ColourTexture::sample`]), or 1 without one.
    pub(crate) fn albedo(&self, s: &MeshSample) -> Vec3 {
        let Some((texture, uvs)) = self.albedo else {
            return Vec3::ONE;
        };
        let tri = self.asset.mesh.triangles[s.triangle as usize].map(|i| i as usize);
        texture.sample(blend(uvs, &tri, s.weights))
    }

    /// The light from point `p`: the directional light's ωi, infinitely far, falloff 1; or a
    /// point or spot light's ([`Lamp::toward`]); `None` at the light itself.
    pub(crate) fn light_at(&self, p: Vec3) -> Option<Toward> {
        match &self.lamp {
            Some(lamp) => lamp.toward(p),
            None => Some(Toward {
                wi: self.wi,
                distance: f32::INFINITY,
                falloff: 1.0,
            }),
        }
    }

    /// The shadow ray's verdict for one sample: 1 if the light reaches it, 0 if not (and 0
    /// where the shading normal faces away, which no technique lights, and under a one-sided
    /// pipeline where the camera sees the surface from below its smooth normal). The ray
    /// leaves the surface as the pipeline's [`Pipeline::shadow`] says; where the geometry offset
    /// is on, it starts from the lifted point and skips the triangle it starts on except where
    /// the light is below the facet's plane: Cycles' `shadow_ray_offset` and
    /// `shadow_ray_setup`.
    pub(crate) fn visibility(&self, s: &MeshSample) -> f32 {
        if !s.hit() {
            return 0.0;
        }
        let Some(light) = self.light_at(s.p) else {
            return 0.0;
        };
        let wi = light.wi;
        if s.geom.ns.dot(wi) <= 0.0 || light.falloff <= 0.0 {
            return 0.0;
        }
        if self.pipeline.one_sided && !self.seen_from_front(s) {
            return 0.0;
        }
        let (origin, skip) = match self.lift(s, wi) {
            Some((lift, skip_self)) => (s.p + lift, skip_self.then_some(s.triangle)),
            None => self.pipeline.shadow.start(s.p, s.facet, wi, s.triangle),
        };
        let bvh = &self.asset.bvh;
        let occluded = if self.lamp.is_some() {
            // A ray toward a point stops at it: no light-plane bins.
            let reach = light.distance - (origin - s.p).length();
            bvh.occluded_except_within(origin, wi, skip, reach)
        } else {
            let bins = self.bins.get_or_init(|| LightBins::build(bvh, self.wi));
            match bins {
                Some(bins) => bins.occluded(bvh, origin, wi, skip),
                None => bvh.occluded_except(origin, wi, skip),
            }
        };
        if occluded { 0.0 } else { 1.0 }
    }

    /// Whether the camera sees the sample from above its interpolated vertex normal as the
    /// file orients it (the samples hold the normals turned to the camera).
    fn seen_from_front(&self, s: &MeshSample) -> bool {
        let mesh = &*self.asset.mesh;
        let tri = mesh.triangles[s.triangle as usize].map(|i| i as usize);
        blend(&mesh.normals, &tri, s.weights).dot(s.wo) > 0.0
    }

    /// The geometry offset's lift for this sample's shadow ray, and whether the ray skips the
    /// triangle it starts on; `None` where the offset is off or lifts nothing. As Cycles has
    /// it, the ramp reads the smooth normal's |N·ωi| and the facet's Ng·ωi, Ng turned to the
    /// light's side of the smooth surface.
    fn lift(&self, s: &MeshSample, wi: Vec3) -> Option<(Vec3, bool)> {
        let cutoff = self.cutoff?;
        let n_wi = s.smooth.dot(wi);
        let ng = if n_wi < 0.0 { -s.facet } else { s.facet };
        let ng_wi = ng.dot(wi);
        let amount = offset::amount(n_wi.abs(), ng_wi, cutoff);
        if amount <= 0.0 {
            return None;
        }
        let mesh = &*self.asset.mesh;
        let tri = mesh.triangles[s.triangle as usize].map(|i| i as usize);
        // The vertex normals on the side the sample's normals were turned to.
        let side = if s
            .smooth
            .dot(tri.iter().map(|&i| mesh.normals[i]).sum::<Vec3>())
            < 0.0
        {
            -1.0
        } else {
            1.0
        };
        let v = tri.map(|i| mesh.positions[i]);
        let n = tri.map(|i| mesh.normals[i] * side);
        Some((offset::lift(v, n, s.weights, ng) * amount, ng_wi > 0.0))
    }

    /// Works through `samples` a block at a time, handing `visit` each block's samples, their
    /// lobes e · f · cos · V (NaN for background) and their G.
    pub(crate) fn blocks(
        &self,
        samples: &[MeshSample],
        visibility: &[f32],
        mut visit: impl FnMut(&[MeshSample], &[f32], &[f32], &[Vec3]),
    ) {
        let miss = Cosines::planar(Point::new(0.0, 0.0));
        let (mut lobe, mut cosines, mut g, mut wis) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let smooth = self.technique.reads_smooth_normal();
        let material = self.scene.material;
        for (block, vis) in samples.chunks(BLOCK).zip(visibility.chunks(BLOCK)) {
            lobe.clear();
            cosines.clear();
            wis.clear();
            for (s, &v) in block.iter().zip(vis) {
                if !s.hit() {
                    lobe.push(f32::NAN);
                    cosines.push(miss);
                    wis.push(self.wi);
                    continue;
                }
                // At a point light itself: no direction, no light.
                let light = self.light_at(s.p).unwrap_or(Toward {
                    wi: self.wi,
                    distance: 0.0,
                    falloff: 0.0,
                });
                let (ns, n_l, c) = sample_shading(&s.geom, light.wi, None);
                let f = material.brdf_cos_with(ns, light.wi, s.wo, n_l);
                lobe.push(self.e * f * v * light.falloff);
                cosines.push(c);
                wis.push(light.wi);
            }
            g.resize(block.len(), 0.0);
            if smooth {
                for ((g, s), &wi) in g.iter_mut().zip(block).zip(&wis) {
                    *g = if s.hit() {
                        let t = self.technique;
                        t.g_vector_smooth(s.geom.ng, s.smooth, s.geom.ns, wi, self.params)
                    } else {
                        0.0
                    };
                }
            } else {
                self.technique.g_many(&cosines, self.params, &mut g);
            }
            visit(block, &lobe, &g, &wis);
        }
    }

    /// Appends the linear radiance of the whole pixels in `samples` (`spp` each) to `out`:
    /// grey, untinted (what the analyses compare).
    pub(crate) fn shade(&self, samples: &[MeshSample], visibility: &[f32], out: &mut Vec<f32>) {
        let spp = self.scene.spp.max(1) as usize;
        let mut pixel = (0.0f32, 0usize);
        self.blocks(samples, visibility, |_, lobe, g, _| {
            for (&l, &g) in lobe.iter().zip(g) {
                pixel.0 += if l.is_nan() { BACKGROUND } else { l * g };
                pixel.1 += 1;
                if pixel.1 == spp {
                    out.push(pixel.0 / spp as f32);
                    pixel = (0.0, 0);
                }
            }
        });
    }

    /// Appends the sRGB bytes of the whole pixels in `samples` to `out`: each channel the
    /// surface's radiance times the view's tint and the sample's albedo ([`Self::albedo`]),
    /// the background untinted. With a white tint and no texture each channel is
    /// [`Self::shade`]'s value to the bit (the same sums in the same order).
    pub(crate) fn shade_srgb(
        &self,
        samples: &[MeshSample],
        visibility: &[f32],
        out: &mut Vec<[u8; 3]>,
    ) {
        let spp = self.scene.spp.max(1) as usize;
        let tint = self.tint;
        let textured = self.textured();
        let (mut sum, mut n) = ([0.0f32; 3], 0usize);
        self.blocks(samples, visibility, |block, lobe, g, _| {
            for ((s, &l), &g) in block.iter().zip(lobe).zip(g) {
                let albedo = if textured && !l.is_nan() {
                    self.albedo(s).to_array()
                } else {
                    [1.0; 3]
                };
                for ((c, t), a) in sum.iter_mut().zip(tint).zip(albedo) {
                    *c += if l.is_nan() {
                        BACKGROUND
                    } else {
                        l * g * t * a
                    };
                }
                n += 1;
                if n == spp {
                    out.push(sum.map(|c| srgb::encode_u8(c / spp as f32)));
                    (sum, n) = ([0.0; 3], 0);
                }
            }
        });
    }
}

/// The camera's hits of every sample at one view, map, size and sample count (see the
/// module).
pub struct MeshGeometry {
    /// The view they were traced for (its orbit; the offset is applied by [`Self::shadows`]).
    pub view: MeshView,
    /// The profile whose pipeline built their normals.
    pub renderer: Renderer,
    /// Image side in pixels.
    pub size: u32,
    /// Samples per pixel.
    pub spp: u32,
    /// `size² · spp` samples, pixel-major, row 0 on top.
    pub samples: Vec<MeshSample>,
}

/// The shadow rays' verdicts for a [`MeshGeometry`] under one light and offset.
pub struct Shadows {
    /// One per sample, 0 or 1.
    pub visibility: Vec<f32>,
    /// The light they were cast toward.
    pub light: crate::Light,
    /// The offset's cutoff they used.
    pub geometry_offset: Option<f32>,
}

impl MeshGeometry {
    /// Traces every sample at the scene's size, sample count and map (rows in parallel), with
    /// the normals `renderer`'s pipeline builds ([`Renderer::pipeline`]).
    pub fn build(asset: &MeshAsset, view: &MeshView, scene: &Scene, renderer: Renderer) -> Self {
        let tracer = Tracer::new(asset, view, scene, renderer);
        let n = scene.size as usize;
        let samples = (0..n)
            .into_par_iter()
            .flat_map_iter(|py| {
                let mut row = Vec::new();
                tracer.samples(py, 0..n, &mut row);
                row
            })
            .collect();
        Self {
            view: *view,
            renderer,
            size: scene.size,
            spp: scene.spp,
            samples,
        }
    }

    /// Casts every sample's shadow ray toward the scene's light with `view`'s offset, leaving
    /// the surface as the geometry's profile does ([`Pipeline::shadow`]).
    pub fn shadows(&self, asset: &MeshAsset, scene: &Scene, view: &MeshView) -> Shadows {
        let t = TechniqueRef::from(crate::Technique::None);
        let params = Params {
            renderer: self.renderer,
            ..Params::default()
        };
        let lighting = Lighting::new(asset, &t, &params, scene, view);
        let visibility = self
            .samples
            .par_chunks(BLOCK)
            .flat_map_iter(|block| {
                block
                    .iter()
                    .map(|s| lighting.visibility(s))
                    .collect::<Vec<_>>()
            })
            .collect();
        Shadows {
            visibility,
            light: scene.light,
            geometry_offset: view.geometry_offset,
        }
    }

    /// Linear radiance of every pixel (background included), row 0 on top.
    pub fn shade(
        &self,
        asset: &MeshAsset,
        technique: &TechniqueRef,
        params: &Params,
        scene: &Scene,
        shadows: &Shadows,
    ) -> Vec<f32> {
        let lighting = Lighting::new(asset, technique, params, scene, &self.view);
        let spp = self.spp.max(1) as usize;
        let chunk = BLOCK * spp;
        self.samples
            .par_chunks(chunk)
            .zip(shadows.visibility.par_chunks(chunk))
            .flat_map_iter(|(s, v)| {
                let mut out = Vec::with_capacity(s.len() / spp);
                lighting.shade(s, v, &mut out);
                out
            })
            .collect()
    }

    /// The shaded mesh as an sRGB image.
    pub fn render(
        &self,
        asset: &MeshAsset,
        technique: &TechniqueRef,
        params: &Params,
        scene: &Scene,
        shadows: &Shadows,
    ) -> RgbImage {
        let lighting = Lighting::new(asset, technique, params, scene, &self.view);
        let chunk = BLOCK * self.spp.max(1) as usize;
        let bytes = self
            .samples
            .par_chunks(chunk)
            .zip(shadows.visibility.par_chunks(chunk))
            .flat_map_iter(|(s, v)| {
                let mut out = Vec::with_capacity(s.len());
                lighting.shade_srgb(s, v, &mut out);
                out.into_iter().flatten()
            })
            .collect();
        RgbImage::from_raw(self.size, self.size, bytes).expect("size² pixels")
    }

    /// The first sample of pixel (px, py).
    pub fn sample_at(&self, px: u32, py: u32) -> Option<&MeshSample> {
        if px >= self.size || py >= self.size {
            return None;
        }
        let i = (py * self.size + px) as usize * self.spp.max(1) as usize;
        self.samples.get(i).filter(|s| s.hit())
    }

    /// Ng, Ns and ωi (in the world) of pixel (px, py)'s first sample, if it hit the mesh: ωi
    /// toward the view's point light where it has one, else `light`'s direction.
    pub fn frame_at(
        &self,
        asset: &MeshAsset,
        px: u32,
        py: u32,
        light: &crate::Light,
    ) -> Option<Frame> {
        let s = self.sample_at(px, py)?;
        let wi = match &self.view.lamp {
            Some(lamp) => lamp.toward(s.p)?.wi,
            None => self.view.camera(asset).to_world(light.direction()),
        };
        Some(Frame {
            ng: s.geom.ng,
            ns: s.geom.ns,
            wi,
        })
    }

    /// The framework points (x, y) of pixels lit from above the geometric horizon, every
    /// `stride`-th pixel along each axis.
    pub fn points(&self, asset: &MeshAsset, light: &crate::Light, stride: u32) -> Vec<Point> {
        let stride = stride.max(1) as usize;
        (0..self.size)
            .step_by(stride)
            .flat_map(|py| (0..self.size).step_by(stride).map(move |px| (px, py)))
            .filter_map(|(px, py)| self.frame_at(asset, px, py, light))
            .filter(|f| f.ng.dot(f.wi) > 0.0)
            .filter_map(|f| f.point())
            .collect()
    }
}

/// Renders one mesh image per technique into `canvas`, image k's top-left corner at
/// (`lefts[k]`, `top`), each the same bytes as [`MeshGeometry::build`], `shadows` and
/// [`MeshGeometry::render`], rows in parallel: each row is traced once, its shadow rays cast
/// once, shaded for every technique and dropped. Memory: the canvas plus a row of samples
/// (about 90 bytes each) per worker thread. `progress` hears one step per row.
///
/// # Panics
/// If `lefts` and `techniques` differ in length or an image does not fit in the canvas.
#[allow(clippy::too_many_arguments)]
pub fn render_streamed_into(
    canvas: &mut RgbImage,
    (top, lefts): (u32, &[u32]),
    asset: &MeshAsset,
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
    view: &MeshView,
    progress: Progress,
) {
    let size = scene.size as usize;
    let width = canvas.width() as usize;
    assert_eq!(lefts.len(), techniques.len(), "one position per image");
    assert!(
        top as usize + size <= canvas.height() as usize
            && lefts.iter().all(|&l| l as usize + size <= width),
        "the images fit in the canvas"
    );
    let tracer = Tracer::new(asset, view, scene, params.renderer);
    let lightings: Vec<(Lighting, usize)> = techniques
        .iter()
        .zip(lefts)
        .map(|(t, &l)| (Lighting::new(asset, t, params, scene, view), l as usize))
        .collect();
    let ticker = Ticker::new(scene.size.into(), progress);
    canvas
        .par_chunks_exact_mut(width * 3)
        .skip(top as usize)
        .take(size)
        .enumerate()
        .for_each_init(
            || (Vec::new(), Vec::new(), Vec::new()),
            |(samples, visibility, pixels), (py, line)| {
                tracer.samples(py, 0..size, samples);
                let first = &lightings[0].0;
                visibility.clear();
                visibility.extend(samples.iter().map(|s| first.visibility(s)));
                for (lighting, left) in &lightings {
                    pixels.clear();
                    lighting.shade_srgb(samples, visibility, pixels);
                    let out = &mut line[left * 3..(left + size) * 3];
                    for (px, rgb) in out.chunks_exact_mut(3).zip(pixels.iter()) {
                        px.copy_from_slice(rgb);
                    }
                }
                ticker.tick();
            },
        );
}

/// One technique's mesh image, streamed (see [`render_streamed_into`]).
pub fn render_streamed(
    asset: &MeshAsset,
    technique: &TechniqueRef,
    params: &Params,
    scene: &Scene,
    view: &MeshView,
    progress: Progress,
) -> RgbImage {
    let mut image = RgbImage::new(scene.size, scene.size);
    let t = std::slice::from_ref(technique);
    render_streamed_into(
        &mut image,
        (0, &[0]),
        asset,
        t,
        params,
        scene,
        view,
        progress,
    );
    image
}
