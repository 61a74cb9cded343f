//! One triangle mesh, whatever file it came from: shared vertex arrays and one index triple per
//! triangle, checked once when loaded so that the renderer never meets a NaN, an index out of
//! range or a triangle without area.

use crate::shading::NormalMap;
use crate::{Error, Result};
use glam::{Vec2, Vec3, Vec4};
use std::path::Path;
use std::sync::Arc;

/// The largest mesh file read (a glTF's external buffers count separately, each bounded alike).
pub const MAX_MESH_FILE: u64 = 1 << 30;
/// The most triangles a mesh may have: 8 M, about 2 GB of vertex arrays (48 bytes a vertex,
/// three vertices a triangle at the worst) and BVH (64 bytes a triangle), far beyond the
/// meshes the tool is for.
pub const MAX_TRIANGLES: usize = 8 << 20;

/// The largest coordinate a mesh may have, in its file's units. Rays, bounds and the camera's
/// distance square and add coordinates in f32 (whose limit is 3.4e38); within ±1e15 every one
/// of those stays finite with room to spare, and any real scene (a city in millimetres is
/// about 1e7) fits.
pub const MAX_COORDINATE: f32 = 1e15;

/// A normal map that came with the mesh (glTF's `normalTexture`).
#[derive(Clone, Debug)]
pub struct MeshTexture {
    /// The texture, read as an OpenGL-convention (Y up) tangent-space normal map, as glTF
    /// specifies.
    pub texture: Arc<NormalMap>,
    /// glTF's `normalTexture.scale`: the scale of the tangent-plane part (X and Y).
    pub scale: f32,
}

/// A triangle mesh with smooth vertex normals.
///
/// Texture coordinates use the convention of the rest of the tool (and of glTF): s runs right
/// along the image and t runs down it. Tangents are MikkTSpace's (Mikkelsen 2008), from the
/// file (glTF's `TANGENT`) or generated: T along increasing s, and the bitangent
/// B = w · (N × T) toward the image's top, so a normal map's +Y (OpenGL convention) leans Ns
/// along B, as in the sphere's tangent frame.
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    /// A name for captions: the file's name.
    pub name: String,
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Unit vertex normals, one per vertex.
    pub normals: Vec<Vec3>,
    /// Texture coordinates (s, t), one per vertex, or empty.
    pub uvs: Vec<Vec2>,
    /// Unit tangents with handedness w = ±1, one per vertex, or empty (none without uvs).
    pub tangents: Vec<Vec4>,
    /// Vertex indices, three per triangle, counter-clockwise seen from the side normals face.
    pub triangles: Vec<[u32; 3]>,
    /// The mesh's own normal map, if its file names one and it could be read.
    pub normal_texture: Option<MeshTexture>,
    /// The base colour texture of its file's first material, if it has one that could be
    /// read: a scene render's albedo, times the stage's base colour factor.
    pub base_colour_texture: Option<Arc<crate::shading::colour_texture::ColourTexture>>,
    /// What loading found and did, one sentence each, e.g. "no normals: smooth
    /// (area-weighted) normals made".
    pub notes: Vec<String>,
    /// The cameras, lights and base colour its file stages (empty for an OBJ).
    pub stage: super::stage::Stage,
}

/// The first vertex with a coordinate beyond [`MAX_COORDINATE`], and that coordinate (signed).
fn beyond_range(positions: &[Vec3]) -> Option<(usize, f32)> {
    let i = positions
        .iter()
        .position(|p| p.abs().max_element() > MAX_COORDINATE)?;
    let p = positions[i];
    Some((i, p.to_array()[p.abs().max_position()]))
}

impl Mesh {
    /// Reads the mesh's own normal texture with `decode` (see
    /// [`crate::renderer::MapDecode`]; glTF's 2c − 1 when loaded).
    pub fn set_map_decode(&mut self, decode: crate::renderer::MapDecode) {
        if let Some(t) = &mut self.normal_texture
            && t.texture.decode != decode
        {
            Arc::make_mut(&mut t.texture).decode = decode;
        }
    }

    /// Checks the arrays against each other and every value read from the file, and drops
    /// triangles without area (with a note). Errors name the file and the first bad value.
    pub fn check(&mut self, path: &Path) -> Result<()> {
        let bad = |message: String| Error::MeshFile {
            path: path.to_path_buf(),
            message,
        };
        if self.triangles.is_empty() {
            return Err(bad("it has no triangles".into()));
        }
        if self.triangles.len() > MAX_TRIANGLES {
            return Err(bad(format!(
                "it has {} triangles, and a mesh may have at most {MAX_TRIANGLES}",
                self.triangles.len()
            )));
        }
        let n = self.positions.len();
        if let Some(i) = self.positions.iter().position(|p| !p.is_finite()) {
            return Err(bad(format!(
                "vertex {i} has a position that is not a finite number ({:?})",
                self.positions[i].to_array()
            )));
        }
        if let Some((i, c)) = beyond_range(&self.positions) {
            return Err(bad(format!(
                "vertex {i} (counting from 0) has a coordinate of {c:e}, and coordinates must be \
                 within ±{MAX_COORDINATE:e} (scale the mesh down)"
            )));
        }
        for (name, len) in [
            ("normals", self.normals.len()),
            ("texture coordinates", self.uvs.len()),
            ("tangents", self.tangents.len()),
        ] {
            if len != 0 && len != n {
                return Err(bad(format!("it has {n} positions but {len} {name}")));
            }
        }
        if let Some((t, tri)) = self
            .triangles
            .iter()
            .enumerate()
            .find(|(_, tri)| tri.iter().any(|&i| i as usize >= n))
        {
            return Err(bad(format!(
                "triangle {t} uses vertex {} but there are only {n} vertices",
                tri.iter().copied().max().unwrap_or(0)
            )));
        }
        if let Some(i) = self.uvs.iter().position(|uv| !uv.is_finite()) {
            return Err(bad(format!(
                "vertex {i} has a texture coordinate that is not a finite number ({:?})",
                self.uvs[i].to_array()
            )));
        }
        let before = self.triangles.len();
        let positions = &self.positions;
        // In f64: a triangle with coordinates near f32's limits has an area f32 cannot hold.
        self.triangles.retain(|&[a, b, c]| {
            let at = |i: u32| positions[i as usize].as_dvec3();
            let (a, b, c) = (at(a), at(b), at(c));
            let area2 = (b - a).cross(c - a).length();
            area2.is_finite() && area2 > 0.0
        });
        let dropped = before - self.triangles.len();
        if self.triangles.is_empty() {
            return Err(bad(format!(
                "all of its {before} triangles are degenerate (no area)"
            )));
        }
        if dropped > 0 {
            self.notes.push(format!(
                "{dropped} degenerate triangle{} (no area) left out",
                if dropped == 1 { "" } else { "s" }
            ));
        }
        // Normals from the file may be zero, NaN or unnormalised: mend each from the faces.
        let mut mended = 0usize;
        for v in 0..self.normals.len() {
            match self.normals[v].try_normalize() {
                Some(n) => self.normals[v] = n,
                None => {
                    self.normals[v] = Vec3::ZERO;
                    mended += 1;
                }
            }
        }
        if mended > 0 {
            super::smooth_normals::fill_zero_normals(
                &self.positions,
                &self.triangles,
                &mut self.normals,
            );
            self.notes.push(format!(
                "{mended} vertex normal{} that could not be normalised made from the faces",
                if mended == 1 { "" } else { "s" }
            ));
        }
        for t in &mut self.tangents {
            let xyz = t.truncate().try_normalize().unwrap_or(Vec3::X);
            let w = if t.w < 0.0 { -1.0 } else { 1.0 };
            *t = xyz.extend(w);
        }
        Ok(())
    }

    /// Whether a normal or height map can go on the mesh: it has texture coordinates and
    /// tangents.
    pub fn takes_a_map(&self) -> bool {
        !self.uvs.is_empty() && !self.tangents.is_empty()
    }

    /// The smallest box that holds every vertex a triangle uses: (min, max).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for tri in &self.triangles {
            for &i in tri {
                let p = self.positions[i as usize];
                lo = lo.min(p);
                hi = hi.max(p);
            }
        }
        (lo, hi)
    }

    /// The unit facet normal of triangle `t`, counter-clockwise winding.
    pub fn facet_normal(&self, t: usize) -> Vec3 {
        // In f64, as the area check: tiny and huge triangles keep their normal.
        let [a, b, c] = self.triangles[t].map(|i| self.positions[i as usize].as_dvec3());
        (b - a).cross(c - a).normalize_or_zero().as_vec3()
    }

    /// A one-line summary for the status bar and the CLI, e.g. "rivets.glb: 81920 triangles,
    /// normal map 1024×1024".
    pub fn summary(&self) -> String {
        let mut s = format!(
            "{}: {} triangle{}",
            self.name,
            self.triangles.len(),
            if self.triangles.len() == 1 { "" } else { "s" }
        );
        if let Some(t) = &self.normal_texture {
            s.push_str(&format!(
                ", normal map {}×{}",
                t.texture.width, t.texture.height
            ));
        }
        s
    }
}
