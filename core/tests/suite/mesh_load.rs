//! Loading the user's meshes: OBJ and glTF 2.0 (JSON and GLB, assembled here byte by byte)
//! into one checked `Mesh`, MikkTSpace tangents against the reference implementation, bad
//! files refused with one-line messages that name the bad value, and no input that panics.

// Test helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use glam::{Vec2, Vec3, Vec4};
use proptest::prelude::*;
use std::path::{Path, PathBuf};
use terminator_core::Error;
use terminator_core::mesh::gltf as gltf_loader;
use terminator_core::mesh::{Mesh, obj, tangents};

// ---------------------------------------------------------------------------------------
// Helpers

/// Writes `bytes` to `dir/name`.
fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

/// Loads OBJ text from memory.
fn obj_text(text: &str) -> terminator_core::Result<Mesh> {
    obj::from_bytes(text.as_bytes(), Path::new("test.obj"))
}

/// The message of a file error, checked to be one line and not a usage error.
fn file_error(result: terminator_core::Result<Mesh>) -> String {
    let e = match result {
        Ok(m) => panic!("expected an error, got {}", m.summary()),
        Err(e) => e,
    };
    assert!(!e.is_usage(), "a bad file is not a usage error: {e}");
    assert!(
        matches!(
            e,
            Error::MeshFile { .. }
                | Error::Read { .. }
                | Error::FileTooLarge { .. }
                | Error::NotARegularFile { .. }
        ),
        "unexpected kind: {e:?}"
    );
    let s = e.to_string();
    assert!(!s.contains('\n'), "one line: {s}");
    s
}

/// The vertex at position `p`.
fn vertex_at(mesh: &Mesh, p: Vec3) -> usize {
    mesh.positions
        .iter()
        .position(|q| q.distance(p) < 1e-5)
        .unwrap_or_else(|| panic!("no vertex at {p}"))
}

fn close(a: Vec3, b: Vec3, tol: f32) -> bool {
    (a - b).abs().max_element() <= tol
}

/// Standard base64 (for data: URIs in tests).
fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::new();
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// A PNG of `w`×`h` flat normal-map texels.
fn flat_png(w: u32, h: u32) -> Vec<u8> {
    let img = image::RgbImage::from_pixel(w, h, image::Rgb([128, 128, 255]));
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png).unwrap();
    out.into_inner()
}

/// Builds a glTF's binary buffer, its buffer views and accessors, and the GLB or JSON file.
#[derive(Default)]
struct Gltf {
    bin: Vec<u8>,
    views: Vec<String>,
    accessors: Vec<String>,
}

impl Gltf {
    /// Appends `bytes` as a buffer view (4-byte aligned); its index.
    fn view(&mut self, bytes: &[u8]) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        self.views.push(format!(
            r#"{{"buffer":0,"byteOffset":{},"byteLength":{}}}"#,
            self.bin.len(),
            bytes.len()
        ));
        self.bin.extend_from_slice(bytes);
        self.views.len() - 1
    }

    /// An accessor of `ty` ("VEC3", …) floats; its index.
    fn floats(&mut self, data: &[f32], ty: &str) -> usize {
        let per = match ty {
            "VEC2" => 2,
            "VEC3" => 3,
            "VEC4" => 4,
            _ => 1,
        };
        let bytes: Vec<u8> = data.iter().flat_map(|f| f.to_le_bytes()).collect();
        let view = self.view(&bytes);
        self.accessor(view, 5126, data.len() / per, ty)
    }

    /// An accessor of `u16` indices; its index.
    fn u16s(&mut self, data: &[u16]) -> usize {
        let bytes: Vec<u8> = data.iter().flat_map(|f| f.to_le_bytes()).collect();
        let view = self.view(&bytes);
        self.accessor(view, 5123, data.len(), "SCALAR")
    }

    /// An accessor over a view; its index.
    fn accessor(&mut self, view: usize, component: u32, count: usize, ty: &str) -> usize {
        self.accessors.push(format!(
            r#"{{"bufferView":{view},"componentType":{component},"count":{count},"type":"{ty}"}}"#
        ));
        self.accessors.len() - 1
    }

    /// The JSON, with `rest` (scenes, nodes, meshes, …) and the buffer's `uri` if any.
    fn json(&self, rest: &str, uri: Option<&str>) -> String {
        let uri = uri.map_or(String::new(), |u| format!(r#","uri":"{u}""#));
        format!(
            r#"{{"asset":{{"version":"2.0"}},"accessors":[{}],"bufferViews":[{}],"buffers":[{{"byteLength":{}{uri}}}],{rest}}}"#,
            self.accessors.join(","),
            self.views.join(","),
            self.bin.len()
        )
    }

    /// The GLB file: header, JSON chunk (space-padded), BIN chunk (zero-padded).
    fn glb(&self, rest: &str) -> Vec<u8> {
        glb_bytes(self.json(rest, None).as_bytes(), &self.bin)
    }

    /// The `.gltf` file with the buffer as a base64 data: URI.
    fn gltf_embedded(&self, rest: &str) -> String {
        let uri = format!("data:application/octet-stream;base64,{}", base64(&self.bin));
        self.json(rest, Some(&uri))
    }
}

/// A GLB container of `json` and `bin` (glTF 2.0 §4).
pub(crate) fn glb_bytes(json: &[u8], bin: &[u8]) -> Vec<u8> {
    let mut json = json.to_vec();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let mut bin = bin.to_vec();
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::new();
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin);
    out
}

/// A unit quad in the xy-plane (z = 0, facing +Z) with uvs (glTF's: s = x, t = 1 − y, so
/// the image's top is at y = 1), no normals, no tangents, and a normal texture: the GLB.
fn quad_glb(texture_scale: f32) -> Vec<u8> {
    let (json, bin) = quad_parts(texture_scale);
    glb_bytes(json.as_bytes(), &bin)
}

/// [`quad_glb`]'s JSON and BIN chunk.
fn quad_parts(texture_scale: f32) -> (String, Vec<u8>) {
    let mut g = Gltf::default();
    let pos = g.floats(&[0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.], "VEC3");
    let uv = g.floats(&[0., 1., 1., 1., 1., 0., 0., 0.], "VEC2");
    let idx = g.u16s(&[0, 1, 2, 0, 2, 3]);
    let png = flat_png(4, 4);
    let image_view = g.view(&png);
    let rest = format!(
        r#""scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],
        "meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos},"TEXCOORD_0":{uv}}},"indices":{idx},"material":0}}]}}],
        "materials":[{{"normalTexture":{{"index":0,"scale":{texture_scale}}}}}],
        "textures":[{{"source":0}}],
        "images":[{{"bufferView":{image_view},"mimeType":"image/png"}}]"#
    );
    (g.json(&rest, None), g.bin)
}

/// A valid OBJ: a quad with normals and uvs.
const QUAD_OBJ: &str = "\
# a unit quad in the xy-plane
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 2/2/1 3/3/1 4/4/1
";

// ---------------------------------------------------------------------------------------
// OBJ

#[test]
fn obj_triangle_without_normals_gets_smooth_ones() {
    let mesh = obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert_eq!(mesh.triangles.len(), 1);
    assert_eq!(mesh.positions.len(), 3);
    assert!(mesh.uvs.is_empty() && mesh.tangents.is_empty());
    for n in &mesh.normals {
        assert!(close(*n, Vec3::Z, 1e-6), "{n}");
    }
    assert!(
        mesh.notes
            .iter()
            .any(|n| n == "no normals: smooth (area-weighted) normals made"),
        "{:?}",
        mesh.notes
    );
    assert_eq!(mesh.name, "test.obj");
}

#[test]
fn obj_quad_with_normals_and_uvs_flips_v_and_gets_tangents() {
    let mesh = obj_text(QUAD_OBJ).unwrap();
    assert_eq!(mesh.triangles.len(), 2);
    assert_eq!(mesh.positions.len(), 4);
    assert!(!mesh.notes.iter().any(|n| n.contains("no normals")));
    // OBJ's v runs up; the mesh's t runs down: t = 1 − v.
    let top_right = vertex_at(&mesh, Vec3::new(1.0, 1.0, 0.0));
    assert_eq!(mesh.uvs[top_right], Vec2::new(1.0, 0.0));
    let bottom_left = vertex_at(&mesh, Vec3::ZERO);
    assert_eq!(mesh.uvs[bottom_left], Vec2::new(0.0, 1.0));
    // uv = (x, y) with v up: T = +X and B = w (N × T) = +Y, toward the image's top.
    assert_eq!(mesh.tangents.len(), 4);
    for (v, t) in mesh.tangents.iter().enumerate() {
        assert!(close(t.truncate(), Vec3::X, 1e-5), "vertex {v}: {t}");
        let b = t.w * mesh.normals[v].cross(t.truncate());
        assert!(close(b, Vec3::Y, 1e-5), "vertex {v}: B = {b}");
    }
    for t in 0..mesh.triangles.len() {
        assert!(close(mesh.facet_normal(t), Vec3::Z, 1e-6));
    }
}

#[test]
fn obj_with_uvs_only_and_normals_only() {
    let uvs_only = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
    let mesh = obj_text(uvs_only).unwrap();
    assert_eq!(mesh.uvs.len(), 3);
    assert_eq!(mesh.tangents.len(), 3);
    assert!(mesh.notes.iter().any(|n| n.contains("no normals")));
    let normals_only = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nf 1//1 2//1 3//1\n";
    let mesh = obj_text(normals_only).unwrap();
    assert!(mesh.uvs.is_empty() && mesh.tangents.is_empty());
    // The file's normal is normalised.
    assert!(close(mesh.normals[0], Vec3::Z, 1e-6));
    assert!(mesh.notes.is_empty(), "{:?}", mesh.notes);
}

#[test]
fn obj_objects_are_concatenated_and_materials_noted() {
    let text = "mtllib scene.mtl\no a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n\
                o b\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf -3 -2 -1\n";
    let mesh = obj_text(text).unwrap();
    assert_eq!(mesh.triangles.len(), 2);
    assert_eq!(mesh.positions.len(), 6);
    let second = mesh.triangles[1].map(|i| mesh.positions[i as usize].z);
    assert_eq!(second, [1.0; 3], "relative indices and offsets");
    assert!(
        mesh.notes
            .iter()
            .any(|n| n == "materials (.mtl) are not read"),
        "{:?}",
        mesh.notes
    );
}

#[test]
fn obj_polygons_are_triangulated_and_partial_normals_dropped() {
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 1.5 0\nv 0 1 0\nvn 0 0 1\n\
                f 1//1 2//1 3//1 4//1 5//1\nv 2 0 0\nf 2 6 3\n";
    let mesh = obj_text(text).unwrap();
    assert_eq!(mesh.triangles.len(), 4);
    assert!(
        mesh.notes
            .iter()
            .any(|n| n.contains("some faces give no normals")),
        "{:?}",
        mesh.notes
    );
    assert_eq!(mesh.normals.len(), mesh.positions.len());
}

#[test]
fn obj_load_reads_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "quad.obj", QUAD_OBJ.as_bytes());
    let mesh = Mesh::load(&path).unwrap();
    assert_eq!(mesh.name, "quad.obj");
    assert_eq!(mesh.summary(), "quad.obj: 2 triangles");
}

// ---------------------------------------------------------------------------------------
// glTF

#[test]
fn gltf_node_transform_moves_positions_and_normals() {
    // One triangle whose normal is not along a scale axis, so only the inverse transpose
    // keeps it perpendicular under non-uniform scale.
    let mut g = Gltf::default();
    let pos = g.floats(&[0., 0., 0., 1., -1., 0., 0., 0., 1.], "VEC3");
    let s = std::f32::consts::FRAC_1_SQRT_2;
    let nrm = g.floats(&[-s, -s, 0., -s, -s, 0., -s, -s, 0.], "VEC3");
    // T(1, 2, 3) · R(90° about Z) · S(2, 1, 1), under a parent that does nothing.
    let rest = format!(
        r#""scene":0,"scenes":[{{"nodes":[0]}}],
        "nodes":[{{"children":[1]}},{{"mesh":0,"translation":[1,2,3],"rotation":[0,0,{s},{s}],"scale":[2,1,1]}}],
        "meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos},"NORMAL":{nrm}}}}}]}}]"#
    );
    let mesh = gltf_loader::from_bytes(&g.glb(&rest), Path::new("t.glb"), None).unwrap();
    assert_eq!(mesh.triangles.len(), 1);
    // By hand: S then R: (x, y, z) → (−y, x, z), then T.
    let want = [
        Vec3::new(1.0, 2.0, 3.0),
        Vec3::new(2.0, 4.0, 3.0),
        Vec3::new(1.0, 2.0, 4.0),
    ];
    for (p, w) in mesh.positions.iter().zip(want) {
        assert!(close(*p, w, 1e-5), "{p} vs {w}");
    }
    let n_want = Vec3::new(2.0, -1.0, 0.0).normalize();
    for n in &mesh.normals {
        assert!(close(*n, n_want, 1e-5), "{n} vs {n_want}");
    }
    assert!(close(mesh.facet_normal(0), n_want, 1e-5));
    assert_eq!(mesh.name, "t.glb");
    assert!(mesh.notes.is_empty(), "{:?}", mesh.notes);
}

#[test]
fn gltf_mirroring_node_flips_winding_and_handedness() {
    let mut g = Gltf::default();
    let pos = g.floats(&[0., 0., 0., 1., 0., 0., 0., 1., 0.], "VEC3");
    let nrm = g.floats(&[0., 0., 1., 0., 0., 1., 0., 0., 1.], "VEC3");
    let uv = g.floats(&[0., 1., 1., 1., 0., 0.], "VEC2");
    let tan = g.floats(&[1., 0., 0., 1., 1., 0., 0., 1., 1., 0., 0., 1.], "VEC4");
    let rest = format!(
        r#""scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0,"scale":[-1,1,1]}}],
        "meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos},"NORMAL":{nrm},"TEXCOORD_0":{uv},"TANGENT":{tan}}}}}]}}]"#
    );
    let mesh = gltf_loader::from_bytes(&g.glb(&rest), Path::new("m.glb"), None).unwrap();
    // Still counter-clockwise seen from the side the normals face.
    assert!(mesh.facet_normal(0).dot(mesh.normals[0]) > 0.99);
    for t in &mesh.tangents {
        assert!(close(t.truncate(), -Vec3::X, 1e-6), "{t}");
        assert_eq!(t.w, -1.0);
    }
    // The frame still has B toward the image's top (+Y here).
    let b = mesh.tangents[0].w * mesh.normals[0].cross(mesh.tangents[0].truncate());
    assert!(close(b, Vec3::Y, 1e-6), "{b}");
}

#[test]
fn glb_with_embedded_png_normal_texture_and_generated_tangents() {
    let mesh = gltf_loader::from_bytes(&quad_glb(0.5), Path::new("quad.glb"), None).unwrap();
    assert_eq!(mesh.triangles.len(), 2);
    let tex = mesh.normal_texture.as_ref().expect("the normal texture");
    assert_eq!(tex.scale, 0.5);
    assert_eq!((tex.texture.width, tex.texture.height), (4, 4));
    assert_eq!(mesh.summary(), "quad.glb: 2 triangles, normal map 4×4");
    for note in [
        "no normals: smooth (area-weighted) normals made",
        "no tangents: MikkTSpace tangents generated",
    ] {
        assert!(mesh.notes.iter().any(|n| n == note), "{:?}", mesh.notes);
    }
    // glTF's t already runs down the image: kept. T = +X, B toward the image's top (+Y).
    let top_left = vertex_at(&mesh, Vec3::new(0.0, 1.0, 0.0));
    assert_eq!(mesh.uvs[top_left], Vec2::ZERO);
    for (v, t) in mesh.tangents.iter().enumerate() {
        assert!(close(t.truncate(), Vec3::X, 1e-5), "{t}");
        let b = t.w * mesh.normals[v].cross(t.truncate());
        assert!(close(b, Vec3::Y, 1e-5), "{b}");
    }
}

#[test]
fn gltf_with_external_buffer_and_missing_texture_loads_with_a_note() {
    let dir = tempfile::tempdir().unwrap();
    let mut g = Gltf::default();
    let pos = g.floats(&[0., 0., 0., 1., 0., 0., 0., 1., 0.], "VEC3");
    let uv = g.floats(&[0., 0., 1., 0., 0., 1.], "VEC2");
    write(dir.path(), "my mesh.bin", &g.bin);
    let rest = format!(
        r#""meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos},"TEXCOORD_0":{uv}}},"material":0}}]}}],
        "materials":[{{"normalTexture":{{"index":0}}}}],"textures":[{{"source":0}}],
        "images":[{{"uri":"missing.png"}}]"#
    );
    let json = g.json(&rest, Some("my%20mesh.bin"));
    let path = write(dir.path(), "scene.gltf", json.as_bytes());
    let mesh = Mesh::load(&path).unwrap();
    assert_eq!(mesh.triangles.len(), 1);
    assert!(mesh.normal_texture.is_none());
    let note = mesh
        .notes
        .iter()
        .find(|n| n.starts_with("normal texture 'missing.png' could not be read"))
        .unwrap_or_else(|| panic!("{:?}", mesh.notes));
    assert!(note.ends_with("; rendered without"), "{note}");
    // The texture present: it is read, relative to the glTF's folder.
    write(dir.path(), "missing.png", &flat_png(2, 2));
    let mesh = Mesh::load(&path).unwrap();
    assert_eq!(mesh.normal_texture.as_ref().map(|t| t.scale), Some(1.0));
    // The buffer missing: an error that names it.
    std::fs::remove_file(dir.path().join("my mesh.bin")).unwrap();
    let e = file_error(Mesh::load(&path));
    assert!(e.contains("my mesh.bin"), "{e}");
}

#[test]
fn gltf_embedded_buffer_u8_indices_non_indexed_and_skipped_modes() {
    let mut g = Gltf::default();
    let pos = g.floats(&[0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.], "VEC3");
    let idx_view = g.view(&[0, 1, 2, 0, 2, 3]);
    let idx = g.accessor(idx_view, 5121, 6, "SCALAR");
    let rest = format!(
        r#""meshes":[{{"primitives":[
            {{"attributes":{{"POSITION":{pos}}},"indices":{idx}}},
            {{"attributes":{{"POSITION":{pos}}}}},
            {{"attributes":{{"POSITION":{pos}}},"mode":1}}]}}]"#
    );
    let json = g.gltf_embedded(&rest);
    let mesh = gltf_loader::from_bytes(json.as_bytes(), Path::new("e.gltf"), None).unwrap();
    // Two from the u8 indices, one from the first three of the non-indexed four.
    assert_eq!(mesh.triangles.len(), 3);
    assert!(
        mesh.notes
            .iter()
            .any(|n| n.contains("is LINES, not TRIANGLES")),
        "{:?}",
        mesh.notes
    );
}

// ---------------------------------------------------------------------------------------
// Bad files

#[test]
fn bad_files_are_refused_naming_the_bad_value() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // Empty files.
    let e = file_error(Mesh::load(&write(d, "empty.obj", b"")));
    assert!(e.contains("empty.obj") && e.contains("no triangles"), "{e}");
    let e = file_error(Mesh::load(&write(d, "empty.glb", b"")));
    assert!(e.contains("empty.glb") && e.contains("neither glTF"), "{e}");
    // A truncated GLB.
    let glb = quad_glb(1.0);
    let e = file_error(Mesh::load(&write(d, "cut.glb", &glb[..glb.len() / 2])));
    assert!(
        e.contains("truncated") && e.contains(&glb.len().to_string()),
        "{e}"
    );
    let e = file_error(Mesh::load(&write(d, "head.glb", &glb[..7])));
    assert!(e.contains("GLB header"), "{e}");
    // Garbage.
    let garbage: Vec<u8> = (0..200u32).map(|i| (i * 7919 % 251) as u8 | 0x80).collect();
    let e = file_error(Mesh::load(&write(d, "garbage.obj", &garbage)));
    assert!(e.contains("UTF-8"), "{e}");
    let e = file_error(Mesh::load(&write(d, "garbage.glb", &garbage)));
    assert!(e.contains("neither glTF"), "{e}");
    // Not a regular file.
    std::fs::create_dir(d.join("a.obj")).unwrap();
    let e = file_error(Mesh::load(&d.join("a.obj")));
    assert!(e.contains("not a regular file"), "{e}");
    let e = file_error(Mesh::load(&d.join("none.glb")));
    assert!(e.contains("none.glb"), "{e}");
}

#[test]
fn bad_obj_values_are_named() {
    for (text, want) in [
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "vertex 9"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "vertex -4"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "vertex 0"),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n",
            "texture coordinate 2",
        ),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3//-9223372036854775808\n",
            "normal -9223372036854775808",
        ),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "'x'"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/4/5/6\n", "'3/4/5/6'"),
        ("v 0 zero 0\n", "line 1"),
        ("v 0 0 0\nvn 1 1\n", "line 2"),
        (
            "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
            "not a finite number",
        ),
        (
            "v 1e25 0 0\nv 0 1e25 0\nv 0 0 1e25\nf 1 2 3\n",
            "vertex 0 (counting from 0) has a coordinate of 1e25, and coordinates must be within ±1e15",
        ),
        (
            "v 0 0 0\nv 1 0 0\nv 0 -3e38 0\nf 1 2 3\n",
            "vertex 2 (counting from 0) has a coordinate of -3e38",
        ),
        (
            "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\nf 1 1 2\n",
            "all of its 2 triangles are degenerate",
        ),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no triangles"),
    ] {
        let e = file_error(obj_text(text));
        assert!(e.contains(want), "{text:?}: {e}");
        assert!(e.contains("test.obj"), "{e}");
    }
}

#[test]
fn bad_gltf_values_are_named() {
    let tri = |indices: &[u16]| {
        let mut g = Gltf::default();
        let pos = g.floats(&[0., 0., 0., 1., 0., 0., 0., 1., 0.], "VEC3");
        let idx = g.u16s(indices);
        (g, pos, idx)
    };
    // An index out of range.
    let (g, pos, idx) = tri(&[0, 1, 7]);
    let rest = format!(
        r#""meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}},"indices":{idx}}}]}}]"#
    );
    let e = file_error(gltf_loader::from_bytes(
        &g.glb(&rest),
        Path::new("i.glb"),
        None,
    ));
    assert!(e.contains("is 7") && e.contains("3 vertices"), "{e}");
    // A NaN position.
    let mut g = Gltf::default();
    let pos = g.floats(&[0., 0., 0., f32::NAN, 0., 0., 0., 1., 0.], "VEC3");
    let rest = format!(r#""meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}}}}]}}]"#);
    let e = file_error(gltf_loader::from_bytes(
        &g.glb(&rest),
        Path::new("n.glb"),
        None,
    ));
    assert!(e.contains("vertex 1") && e.contains("NaN"), "{e}");
    // An accessor past its view.
    let mut g = Gltf::default();
    let view = g.view(&[0; 24]);
    let pos = g.accessor(view, 5126, 3, "VEC3");
    let rest = format!(r#""meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}}}}]}}]"#);
    let e = file_error(gltf_loader::from_bytes(
        &g.glb(&rest),
        Path::new("v.glb"),
        None,
    ));
    assert!(e.contains("past the end") && e.contains("24 bytes"), "{e}");
    // Positions of the wrong type.
    let mut g = Gltf::default();
    let view = g.view(&[0; 36]);
    let pos = g.accessor(view, 5126, 3, "VEC4");
    let rest = format!(r#""meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}}}}]}}]"#);
    let e = file_error(gltf_loader::from_bytes(
        &g.glb(&rest),
        Path::new("w.glb"),
        None,
    ));
    assert!(e.contains("is VEC4") && e.contains("POSITION"), "{e}");
    // Indices of the wrong component type.
    let mut g = Gltf::default();
    let pos = g.floats(&[0., 0., 0., 1., 0., 0., 0., 1., 0.], "VEC3");
    let idx = g.floats(&[0., 1., 2.], "SCALAR");
    let rest = format!(
        r#""meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}},"indices":{idx}}}]}}]"#
    );
    let e = file_error(gltf_loader::from_bytes(
        &g.glb(&rest),
        Path::new("w.glb"),
        None,
    ));
    assert!(
        e.contains("holds FLOAT") && e.contains("UNSIGNED_INT"),
        "{e}"
    );
}

#[test]
fn bad_gltf_buffers_and_structure_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let tri = |indices: &[u16]| {
        let mut g = Gltf::default();
        let pos = g.floats(&[0., 0., 0., 1., 0., 0., 0., 1., 0.], "VEC3");
        let idx = g.u16s(indices);
        (g, pos, idx)
    };
    // `..` and absolute paths in a buffer's URI, and external files without a folder.
    let (g, pos, idx) = tri(&[0, 1, 2]);
    let rest = format!(
        r#""meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}},"indices":{idx}}}]}}]"#
    );
    for (uri, want) in [
        ("../x.bin", "'..'"),
        ("sub/../../x.bin", "'..'"),
        ("/etc/x.bin", "absolute"),
        ("file:///etc/x.bin", "scheme"),
        ("C:/x.bin", "drive"),
    ] {
        let path = write(dir.path(), "u.gltf", g.json(&rest, Some(uri)).as_bytes());
        let e = file_error(Mesh::load(&path));
        assert!(e.contains(&format!("'{uri}'")) && e.contains(want), "{e}");
    }
    let e = file_error(gltf_loader::from_bytes(
        g.json(&rest, Some("x.bin")).as_bytes(),
        Path::new("f.gltf"),
        None,
    ));
    assert!(e.contains("'x.bin'") && e.contains("no folder"), "{e}");
    // A GLB buffer without a BIN chunk, and a short data: URI.
    let json = g.json(&rest, None);
    let e = file_error(gltf_loader::from_bytes(
        json.as_bytes(),
        Path::new("b.gltf"),
        None,
    ));
    assert!(e.contains("BIN chunk"), "{e}");
    let json = g.json(&rest, Some("data:application/octet-stream;base64,AAAA"));
    let e = file_error(gltf_loader::from_bytes(
        json.as_bytes(),
        Path::new("s.gltf"),
        None,
    ));
    assert!(e.contains("3 bytes") && e.contains("byteLength"), "{e}");
    let json = g.json(&rest, Some("data:application/octet-stream;base64,AA*A"));
    let e = file_error(gltf_loader::from_bytes(
        json.as_bytes(),
        Path::new("s.gltf"),
        None,
    ));
    assert!(e.contains("'*'"), "{e}");
    // Invalid glTF: a reference to a missing accessor.
    let json = g.json(
        r#""meshes":[{"primitives":[{"attributes":{"POSITION":9}}]}]"#,
        None,
    );
    let e = file_error(gltf_loader::from_bytes(
        json.as_bytes(),
        Path::new("r.gltf"),
        None,
    ));
    assert!(e.contains("POSITION is accessor 9"), "{e}");
    let json = g.json(
        r#""meshes":[{"primitives":[{"attributes":{"NORMAL":9}}]}]"#,
        None,
    );
    let e = file_error(gltf_loader::from_bytes(
        json.as_bytes(),
        Path::new("r.gltf"),
        None,
    ));
    assert!(e.contains("NORMAL") && e.contains("not valid glTF"), "{e}");
    // Required extensions: geometry ones refused, others noted.
    let json = g.gltf_embedded(&format!(
        r#""extensionsRequired":["KHR_draco_mesh_compression"],{rest}"#
    ));
    let e = file_error(gltf_loader::from_bytes(
        json.as_bytes(),
        Path::new("x.gltf"),
        None,
    ));
    assert!(e.contains("KHR_draco_mesh_compression"), "{e}");
    let json = g.gltf_embedded(&format!(
        r#""extensionsUsed":["KHR_materials_sheen"],"extensionsRequired":["KHR_materials_sheen"],{rest}"#
    ));
    let mesh = gltf_loader::from_bytes(json.as_bytes(), Path::new("x.gltf"), None).unwrap();
    assert!(
        mesh.notes.iter().any(|n| n.contains("KHR_materials_sheen")),
        "{:?}",
        mesh.notes
    );
    // A node cycle.
    let json = g.gltf_embedded(
        r#""scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"children":[1]},{"children":[0]}]"#,
    );
    let e = file_error(gltf_loader::from_bytes(
        json.as_bytes(),
        Path::new("c.gltf"),
        None,
    ));
    assert!(e.contains("node 0") && e.contains("twice"), "{e}");
}

#[test]
fn an_unknown_extension_names_the_file_and_the_types_read() {
    let e = Mesh::load(Path::new("model.stl")).unwrap_err();
    let s = e.to_string();
    assert!(
        s.contains("model.stl") && s.contains(".obj, .gltf or .glb"),
        "{s}"
    );
    // Choosing a file type the tool does not read is a usage error (exit code 2).
    assert!(e.is_usage());
}

// ---------------------------------------------------------------------------------------
// Tangents against the reference

/// The reference file: the mesh and MikkTSpace's tangent at each corner.
fn reference() -> (Mesh, Vec<(usize, usize, Vec4)>) {
    let text = include_str!("../data/mikktspace-reference.txt");
    let mut mesh = Mesh::default();
    let mut corners = Vec::new();
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
    {
        let mut w = line.split_whitespace();
        let key = w.next().unwrap();
        let nums: Vec<f32> = w.map(|x| x.parse().unwrap()).collect();
        match key {
            "v" => {
                mesh.positions.push(Vec3::new(nums[0], nums[1], nums[2]));
                mesh.normals.push(Vec3::new(nums[3], nums[4], nums[5]));
                mesh.uvs.push(Vec2::new(nums[6], nums[7]));
            }
            "f" => mesh
                .triangles
                .push([nums[0] as u32, nums[1] as u32, nums[2] as u32]),
            "t" => corners.push((
                nums[0] as usize,
                nums[1] as usize,
                Vec4::new(nums[2], nums[3], nums[4], nums[5]),
            )),
            other => panic!("unknown line {other}"),
        }
    }
    (mesh, corners)
}

#[test]
fn tangents_match_the_reference_mikktspace() {
    let (mut mesh, corners) = reference();
    assert_eq!(mesh.triangles.len(), 48);
    assert_eq!(corners.len(), 144);
    assert!(tangents::generate(&mut mesh));
    let mut mirrored = 0;
    for (f, c, want) in corners {
        let v = mesh.triangles[f][c] as usize;
        let got = mesh.tangents[v];
        assert!(
            close(got.truncate(), want.truncate(), 1e-4),
            "face {f} corner {c}: {got} vs {want}"
        );
        assert_eq!(got.w, want.w, "face {f} corner {c}: handedness");
        mirrored += usize::from(want.w < 0.0);
    }
    assert_eq!(mirrored, 72, "half the corners are mirrored");
    // Four pole vertices no triangle uses got the fallback, perpendicular to their normals,
    // without a note (no corner went without).
    for v in [4, 24, 29, 49] {
        let t = mesh.tangents[v];
        assert!(
            t.truncate().dot(mesh.normals[v]).abs() < 1e-6 && t.w == 1.0,
            "{t}"
        );
    }
    assert!(mesh.notes.is_empty(), "{:?}", mesh.notes);
}

#[test]
fn tangents_need_uvs_and_fitting_arrays() {
    let mut mesh = obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert!(!tangents::generate(&mut mesh));
    assert!(mesh.tangents.is_empty());
    mesh.uvs = vec![Vec2::ZERO; 3];
    mesh.triangles[0][2] = 5;
    assert!(!tangents::generate(&mut mesh));
}

// ---------------------------------------------------------------------------------------
// The example assets

#[test]
fn the_example_assets_load() {
    let assets = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets");
    let ico = Mesh::load(&assets.join("icosphere-2.obj")).unwrap();
    assert_eq!(ico.triangles.len(), 320);
    assert_eq!(ico.positions.len(), 162);
    assert!(ico.notes.is_empty(), "{:?}", ico.notes);
    for (p, n) in ico.positions.iter().zip(&ico.normals) {
        assert!((p.length() - 1.0).abs() < 1e-5 && close(*p, *n, 1e-5));
    }
    for t in 0..ico.triangles.len() {
        let [a, ..] = ico.triangles[t];
        assert!(
            ico.facet_normal(t).dot(ico.positions[a as usize]) > 0.9,
            "outward"
        );
    }
    let boxy = Mesh::load(&assets.join("box-on-plane.obj")).unwrap();
    assert_eq!(boxy.triangles.len(), 12);
    assert_eq!(boxy.positions.len(), 24);
    assert_eq!(boxy.tangents.len(), 24);
    assert_eq!(
        boxy.bounds(),
        (Vec3::new(-3.0, 0.0, -3.0), Vec3::new(3.0, 1.0, 3.0))
    );
    for t in 0..boxy.triangles.len() {
        let [a, b, c] = boxy.triangles[t].map(|i| boxy.normals[i as usize]);
        assert!(
            a == b && b == c && close(boxy.facet_normal(t), a, 1e-6),
            "flat normals"
        );
    }
    let sphere = Mesh::load(&assets.join("rivets-sphere.glb")).unwrap();
    assert_eq!(sphere.triangles.len(), 960);
    // 33 × 17, less the two pole copies no triangle uses.
    assert_eq!(sphere.positions.len(), 33 * 17 - 2);
    assert_eq!(sphere.tangents.len(), sphere.positions.len());
    assert!(
        sphere
            .notes
            .iter()
            .any(|n| n == "no tangents: MikkTSpace tangents generated"),
        "{:?}",
        sphere.notes
    );
    let tex = sphere
        .normal_texture
        .as_ref()
        .expect("the rivets normal map");
    assert_eq!(
        (tex.texture.width, tex.texture.height, tex.scale),
        (512, 512, 1.0)
    );
    // Tangents run along increasing s (eastward), and B toward the north pole (the image's
    // top), away from the poles.
    for (v, t) in sphere.tangents.iter().enumerate() {
        let (p, n) = (sphere.positions[v], sphere.normals[v]);
        if p.y.abs() > 0.9 {
            continue;
        }
        assert!((t.truncate().dot(n)).abs() < 1e-3);
        let east = Vec3::Y.cross(p).normalize();
        assert!(t.truncate().dot(east) > 0.99, "vertex {v}: {t}");
        let b = t.w * n.cross(t.truncate());
        assert!(b.y > 0.0, "vertex {v}: B = {b}");
    }
}

// ---------------------------------------------------------------------------------------
// No input panics

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..512)) {
        let _ = obj::from_bytes(&bytes, Path::new("p.obj"));
        let _ = gltf_loader::from_bytes(&bytes, Path::new("p.glb"), None);
        let mut glb = b"glTF".to_vec();
        glb.extend_from_slice(&bytes);
        let _ = gltf_loader::from_bytes(&glb, Path::new("p.glb"), None);
    }

    #[test]
    fn truncated_and_mutated_files_never_panic(
        cut in 0usize..10_000,
        flips in proptest::collection::vec((0usize..10_000, any::<u8>()), 0..4),
    ) {
        let glb = quad_glb(1.0);
        let _ = gltf_loader::from_bytes(&glb[..cut.min(glb.len())], Path::new("p.glb"), None);
        let mut mutated = glb.clone();
        for &(at, b) in &flips {
            let i = at % mutated.len();
            mutated[i] = b;
        }
        let _ = gltf_loader::from_bytes(&mutated, Path::new("p.glb"), None);
        let text = QUAD_OBJ.as_bytes();
        let _ = obj::from_bytes(&text[..cut.min(text.len())], Path::new("p.obj"));
        let mut mutated = text.to_vec();
        for &(at, b) in &flips {
            let i = at % mutated.len();
            mutated[i] = b;
        }
        let _ = obj::from_bytes(&mutated, Path::new("p.obj"));
    }

    #[test]
    fn glb_with_arbitrary_numbers_never_panics(
        changes in proptest::collection::vec((0usize..200, 0usize..8), 1..4),
    ) {
        // Every number in the JSON (offsets, lengths, counts, indices, component types, modes,
        // strides-to-be) is a place to put a bad value.
        const VALUES: [&str; 8] = ["0", "1", "3", "7", "5121", "4294967295", "18446744073709551615", "-1"];
        let (json, bin) = quad_parts(1.0);
        let mut pieces: Vec<String> = Vec::new();
        let mut number = String::new();
        for c in json.chars() {
            if c.is_ascii_digit() {
                number.push(c);
            } else {
                if !number.is_empty() {
                    pieces.push(std::mem::take(&mut number));
                }
                pieces.push(c.to_string());
            }
        }
        let numbers: Vec<usize> = (0..pieces.len())
            .filter(|&i| pieces[i].starts_with(|c: char| c.is_ascii_digit()))
            .collect();
        for &(which, value) in &changes {
            pieces[numbers[which % numbers.len()]] = VALUES[value].into();
        }
        let _ = gltf_loader::from_bytes(&glb_bytes(pieces.concat().as_bytes(), &bin), Path::new("p.glb"), None);
    }

    #[test]
    fn mikktspace_never_panics(
        corners in proptest::collection::vec((0usize..6, 0usize..6, 0usize..4), 1..24),
    ) {
        // Few distinct values, so that vertices weld, triangles degenerate and uvs collapse.
        const P: [f32; 6] = [0.0, 1.0, -1.0, 1e30, -1e-30, 0.5];
        let mut mesh = Mesh::default();
        for (k, &(a, b, u)) in corners.iter().enumerate() {
            mesh.positions.push(Vec3::new(P[a], P[b], P[(a + b) % 6]));
            mesh.normals.push(Vec3::new(P[b], 1.0, P[a]).normalize_or_zero());
            mesh.uvs.push(Vec2::new(P[u] * 0.5, P[(u + k) % 4]));
        }
        let n = mesh.positions.len() as u32;
        mesh.triangles = (0..n).map(|i| [i, (i * 7 + 1) % n, (i * 3 + 2) % n]).collect();
        prop_assert!(tangents::generate(&mut mesh));
        prop_assert!(mesh.tangents.iter().all(|t| t.is_finite() && t.w.abs() == 1.0));
    }

    #[test]
    fn arbitrary_obj_lines_never_panic(
        lines in proptest::collection::vec(
            prop_oneof![
                "v( -?[0-9]{1,3}(\\.[0-9])?){3}",
                "vt( -?[0-9]\\.[0-9]){2}",
                "vn( -?[0-9]){3}",
                "f( -?[0-9]{1,2}(/-?[0-9]{0,2}){0,2}){1,6}",
                "(o|g|usemtl|mtllib|l|s) [a-z0-9 ]{0,8}",
            ],
            0..24,
        )
    ) {
        let _ = obj::from_bytes(lines.join("\n").as_bytes(), Path::new("p.obj"));
    }
}

// ---------------------------------------------------------------------------------------
// Budgets: every count the format can multiply is checked before anything is allocated for it

/// 12 M empty nodes in a 36 MB file once needed 3.3 GB: the objects are counted first.
#[test]
fn a_file_of_millions_of_empty_objects_is_refused_before_it_is_parsed() {
    let n = gltf_loader::MAX_JSON_OBJECTS + 1;
    let nodes = vec!["{}"; n].join(",");
    let json = format!(r#"{{"asset":{{"version":"2.0"}},"nodes":[{nodes}]}}"#);
    let e = file_error(gltf_loader::from_bytes(
        json.as_bytes(),
        Path::new("n.gltf"),
        None,
    ));
    assert!(
        e.contains("objects") && e.contains(&gltf_loader::MAX_JSON_OBJECTS.to_string()),
        "{e}"
    );
    // Braces and commas inside strings are not counted.
    let names = format!(r#""{}""#, "{,".repeat(n));
    let json = format!(r#"{{"asset":{{"version":"2.0","generator":{names}}}}}"#);
    let e = gltf_loader::from_bytes(json.as_bytes(), Path::new("s.gltf"), None).unwrap_err();
    assert!(!e.to_string().contains("objects"), "{e}");
    // Nor are array values past the budget allowed.
    let values = vec!["0"; gltf_loader::MAX_JSON_VALUES + 2].join(",");
    let json = format!(r#"{{"asset":{{"version":"2.0"}},"scenes":[{{"nodes":[{values}]}}]}}"#);
    let e = file_error(gltf_loader::from_bytes(
        json.as_bytes(),
        Path::new("v.gltf"),
        None,
    ));
    assert!(e.contains("values"), "{e}");
}

/// A 510-byte file naming one large file as six buffers read it six times: the declared
/// lengths are summed first, and each buffer reads only its own length.
#[test]
fn buffers_are_budgeted_by_their_declared_lengths_before_any_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let big = std::fs::File::create(dir.path().join("big.bin")).unwrap();
    big.set_len(512 << 20).unwrap();
    let buffer = format!(r#"{{"uri":"big.bin","byteLength":{}}}"#, 512u64 << 20);
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"buffers":[{}]}}"#,
        vec![buffer; 6].join(",")
    );
    let path = write(dir.path(), "six.gltf", json.as_bytes());
    let e = file_error(Mesh::load(&path));
    assert!(
        e.contains("6 buffers declare 3221225472 bytes") && e.contains("1073741824"),
        "{e}"
    );
    // A buffer that declares 36 bytes of a 512 MiB file reads 36 of them.
    let mut g = Gltf::default();
    let pos = g.floats(&[0., 0., 0., 1., 0., 0., 0., 1., 0.], "VEC3");
    let mut bin = g.bin.clone();
    bin.resize(bin.len() + 4096, 0);
    write(dir.path(), "long.bin", &bin);
    let long = std::fs::OpenOptions::new()
        .write(true)
        .open(dir.path().join("long.bin"))
        .unwrap();
    long.set_len(512 << 20).unwrap();
    let rest = format!(r#""meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}}}}]}}]"#);
    let path = write(
        dir.path(),
        "one.gltf",
        g.json(&rest, Some("long.bin")).as_bytes(),
    );
    assert_eq!(Mesh::load(&path).unwrap().triangles.len(), 1);
}

/// 20 000 nodes each placing a mesh of 1 000 empty primitives reached 1.9 GB: the placed
/// primitives are counted over the node graph before any is read.
#[test]
fn primitives_placed_through_the_node_graph_are_budgeted() {
    let mut g = Gltf::default();
    let pos = g.floats(&[0., 0., 0., 1., 0., 0., 0., 1., 0.], "VEC3");
    let prims = vec![format!(r#"{{"attributes":{{"POSITION":{pos}}}}}"#); 100].join(",");
    let placements = gltf_loader::MAX_PRIMITIVES / 100 + 1;
    let nodes = vec![r#"{"mesh":0}"#; placements].join(",");
    let roots: Vec<String> = (0..placements).map(|i| i.to_string()).collect();
    let rest = format!(
        r#""meshes":[{{"primitives":[{prims}]}}],"nodes":[{nodes}],"scenes":[{{"nodes":[{}]}}]"#,
        roots.join(",")
    );
    let e = file_error(gltf_loader::from_bytes(
        &g.glb(&rest),
        Path::new("p.glb"),
        None,
    ));
    assert!(
        e.contains(&format!("places {} primitives", placements * 100))
            && e.contains(&gltf_loader::MAX_PRIMITIVES.to_string()),
        "{e}"
    );
    // Within the budget, every placement is read.
    let rest = r#""meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0},{"mesh":0,"translation":[2,0,0]}],"scenes":[{"nodes":[0,1]}]"#;
    let mesh = gltf_loader::from_bytes(&g.glb(rest), Path::new("q.glb"), None).unwrap();
    assert_eq!(mesh.triangles.len(), 2);
}

/// Buffers embedded as base64 past the strings' budget are refused before they are parsed or
/// decoded (700 URIs of 1 MiB each, under the file and buffer caps, took 2.6 GB).
#[test]
fn embedded_buffers_past_the_strings_budget_are_refused() {
    let chunk = "A".repeat(1 << 20);
    let n = gltf_loader::MAX_JSON_STRING_BYTES / (1 << 20) + 1;
    let buffer =
        format!(r#"{{"uri":"data:application/octet-stream;base64,{chunk}","byteLength":16}}"#);
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"buffers":[{}]}}"#,
        vec![buffer; n].join(",")
    );
    let e = file_error(gltf_loader::from_bytes(
        json.as_bytes(),
        Path::new("b.gltf"),
        None,
    ));
    assert!(e.contains("strings hold") && e.contains(".glb"), "{e}");
}

/// `extras` may be any JSON value (glTF 2.0 §5.27): arrays, strings and numbers there are read
/// past, not taken for a file that is not glTF.
#[test]
fn extras_of_any_kind_are_read_past() {
    let mut g = Gltf::default();
    let pos = g.floats(&[0., 0., 0., 1., 0., 0., 0., 1., 0.], "VEC3");
    for extras in ["[1]", r#""hi""#, "3", r#"{"a":1}"#] {
        let rest = format!(
            r#""meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}}}}],"extras":{extras}}}],"extras":{extras}"#
        );
        let mesh = gltf_loader::from_bytes(&g.glb(&rest), Path::new("x.glb"), None)
            .unwrap_or_else(|e| panic!("{extras}: {e}"));
        assert_eq!(mesh.triangles.len(), 1);
    }
}
