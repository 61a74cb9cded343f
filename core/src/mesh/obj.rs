//! Wavefront OBJ meshes, read with `tobj`: every object and group concatenated into one
//! [`Mesh`], polygons triangulated as fans, one vertex per distinct (v, vt, vn) triple.
//!
//! OBJ's texture coordinate v runs up the image; the mesh's t runs down it, so t = 1 − v.
//! Materials (`mtllib`) are not read. Before `tobj` sees the text, one pass checks what it
//! could trip on, naming the line: every `v`, `vt` and `vn` holds its numbers, every face
//! index is in range (relative indices included), and the faces make at most
//! [`MAX_TRIANGLES`] triangles, so a huge file is refused before its arrays are allocated.

use super::fault::Fault;
use super::triangle_mesh::{MAX_MESH_FILE, MAX_TRIANGLES, Mesh};
use super::{smooth_normals, tangents};
use crate::read::read_bounded;
use crate::{Error, Result};
use glam::{Vec2, Vec3};
use std::cell::Cell;
use std::collections::HashMap;
use std::path::Path;

/// Reads an OBJ file (at most [`MAX_MESH_FILE`] bytes) into a checked [`Mesh`].
pub fn load(path: &Path) -> Result<Mesh> {
    let bytes = read_bounded(path, MAX_MESH_FILE, "mesh")?;
    from_bytes(&bytes, path)
}

/// Reads an OBJ file's bytes into a checked [`Mesh`]; `path` names it in messages and gives
/// the mesh its name.
///
/// Without normals in the file the mesh gets area-weighted smooth normals; with texture
/// coordinates it gets MikkTSpace tangents (see [`tangents::generate`]). Each is noted.
pub fn from_bytes(bytes: &[u8], path: &Path) -> Result<Mesh> {
    let bad = |message: String| Error::MeshFile {
        path: path.to_path_buf(),
        message,
    };
    crate::memory::ensure(
        bytes.len() as u64 * crate::memory::per_cell::OBJ_BYTE,
        || format!("reading the mesh '{}'", path.display()),
    )?;
    let text = std::str::from_utf8(bytes).map_err(|e| {
        bad(format!(
            "it is not UTF-8 text (byte {} is not), and an OBJ file must be",
            e.valid_up_to()
        ))
    })?;
    prescan(text).map_err(|f| bad(f.to_string()))?;
    // tobj's optional features (merging, reordering) add fields: keep the update.
    #[allow(clippy::needless_update)]
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ignore_points: true,
        ignore_lines: true,
        ..Default::default()
    };
    let names_mtl = Cell::new(false);
    let (models, _) = tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| {
        names_mtl.set(true);
        Ok((Vec::new(), HashMap::new()))
    })
    .map_err(|e| bad(tobj_message(e)))?;
    let mut mesh = concatenate(&models);
    if names_mtl.get() {
        mesh.notes.push("materials (.mtl) are not read".into());
    }
    mesh.check(path)?;
    if mesh.normals.is_empty() {
        mesh.normals = smooth_normals::area_weighted(&mesh.positions, &mesh.triangles);
        mesh.notes
            .push("no normals: smooth (area-weighted) normals made".into());
    }
    if !mesh.uvs.is_empty() {
        tangents::generate(&mut mesh);
    }
    mesh.name = file_name(path);
    Ok(mesh)
}

/// The last component of `path`, for captions.
pub(crate) fn file_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// All of `tobj`'s models in one mesh: normals and texture coordinates only where every
/// vertex has them (a model where some faces give none loses them all, with a note).
fn concatenate(models: &[tobj::Model]) -> Mesh {
    let mut mesh = Mesh::default();
    let vertices: usize = models.iter().map(|m| m.mesh.positions.len() / 3).sum();
    let every = |f: fn(&tobj::Mesh) -> usize, per: usize| {
        models
            .iter()
            .all(|m| f(&m.mesh) == m.mesh.positions.len() / 3 * per)
    };
    let with_normals = every(|m| m.normals.len(), 3);
    let with_uvs = every(|m| m.texcoords.len(), 2);
    let any = |f: fn(&tobj::Mesh) -> usize| models.iter().any(|m| f(&m.mesh) > 0);
    if !with_normals && any(|m| m.normals.len()) {
        mesh.notes
            .push("some faces give no normals, so the file's normals are not used".into());
    }
    if !with_uvs && any(|m| m.texcoords.len()) {
        mesh.notes.push(
            "some faces give no texture coordinates, so the file's texture coordinates are \
             not used"
                .into(),
        );
    }
    mesh.positions.reserve(vertices);
    for model in models {
        let m = &model.mesh;
        let base = mesh.positions.len() as u32;
        let vec3 = |c: &[f32]| Vec3::new(c[0], c[1], c[2]);
        mesh.positions.extend(m.positions.chunks_exact(3).map(vec3));
        if with_normals {
            mesh.normals.extend(m.normals.chunks_exact(3).map(vec3));
        }
        if with_uvs {
            // OBJ's v runs up the image; the mesh's t runs down it.
            mesh.uvs.extend(
                m.texcoords
                    .chunks_exact(2)
                    .map(|c| Vec2::new(c[0], 1.0 - c[1])),
            );
        }
        mesh.triangles.extend(
            m.indices
                .chunks_exact(3)
                .map(|t| [t[0] + base, t[1] + base, t[2] + base]),
        );
    }
    mesh
}

/// `tobj`'s error as a sentence (the checks before it catch most of them with a line number).
fn tobj_message(e: tobj::LoadError) -> String {
    use tobj::LoadError as E;
    match e {
        E::FaceVertexOutOfBounds | E::FaceTexCoordOutOfBounds | E::FaceNormalOutOfBounds => {
            format!("a face index is out of range ({e})")
        }
        E::ReadError | E::UnrecognizedCharacter => {
            format!("it is not OBJ text ({e})")
        }
        _ => format!("it is not an OBJ file this tool reads ({e})"),
    }
}

/// How many `v`, `vt` and `vn` lines the file has.
#[derive(Clone, Copy, Default)]
struct Counts {
    v: usize,
    vt: usize,
    vn: usize,
}

/// Checks what `tobj` could trip on (see the module), naming the line of the first problem.
fn prescan(text: &str) -> std::result::Result<(), Fault> {
    let mut total = Counts::default();
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        let (key, rest): (_, Vec<&str>) = (words.next(), words.collect());
        let numbers = |n: usize| rest.iter().take(n).all(|w| w.parse::<f32>().is_ok());
        let at = i + 1;
        match key {
            Some("v") => {
                let ok = numbers(3) && matches!(rest.len(), 3 | 4 | 6);
                let w_ok = rest.len() != 4 || rest[3].parse::<f32>().is_ok_and(|w| w != 0.0);
                if !ok || !w_ok {
                    return Err(Fault::Malformed(format!(
                        "line {at}: the vertex 'v {}' must be three numbers x y z (or x y z w \
                         with w ≠ 0, or x y z r g b)",
                        excerpt(&rest)
                    )));
                }
                total.v += 1;
            }
            Some("vt") if !(rest.len() >= 2 && numbers(2)) => {
                return Err(Fault::Malformed(format!(
                    "line {at}: the texture coordinate 'vt {}' must be two numbers u v",
                    excerpt(&rest)
                )));
            }
            Some("vt") => total.vt += 1,
            Some("vn") if !(rest.len() >= 3 && numbers(3)) => {
                return Err(Fault::Malformed(format!(
                    "line {at}: the normal 'vn {}' must be three numbers x y z",
                    excerpt(&rest)
                )));
            }
            Some("vn") => total.vn += 1,
            _ => {}
        }
    }
    check_faces(text, total)
}

/// Checks every face (`f`) and line (`l`) index against the file's counts, relative indices
/// against the counts before the line, and the number of triangles the faces make.
fn check_faces(text: &str, total: Counts) -> std::result::Result<(), Fault> {
    let mut before = Counts::default();
    let mut triangles = 0usize;
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        let key = words.next();
        match key {
            Some("v") => before.v += 1,
            Some("vt") => before.vt += 1,
            Some("vn") => before.vn += 1,
            Some("f" | "l") => {
                let mut corners = 0usize;
                for word in words {
                    check_corner(word, before, total)
                        .map_err(|m| m.within(format_args!("line {}", i + 1)))?;
                    corners += 1;
                }
                // tobj makes triangles of `l` lines with three or more corners too.
                if corners >= 3 {
                    triangles += corners - 2;
                }
                if triangles > MAX_TRIANGLES {
                    return Err(Fault::TooLarge(format!(
                        "its faces make more than {MAX_TRIANGLES} triangles (by line {}), and a \
                         mesh may have at most {MAX_TRIANGLES}",
                        i + 1
                    )));
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// Checks one face corner `v`, `v/vt`, `v//vn` or `v/vt/vn`.
fn check_corner(word: &str, before: Counts, total: Counts) -> std::result::Result<(), Fault> {
    let parts: Vec<&str> = word.split('/').collect();
    if parts.len() > 3 || parts[0].is_empty() {
        return Err(Fault::Malformed(format!(
            "the face corner '{word}' must be v, v/vt, v//vn or v/vt/vn (indices from 1, or \
             negative to count back)"
        )));
    }
    let kinds = [
        ("vertex", "vertices (v)", before.v, total.v),
        (
            "texture coordinate",
            "texture coordinates (vt)",
            before.vt,
            total.vt,
        ),
        ("normal", "normals (vn)", before.vn, total.vn),
    ];
    for (part, (what, list, before, total)) in parts.iter().zip(kinds) {
        if part.is_empty() {
            continue;
        }
        let Ok(index) = part.parse::<i64>() else {
            return Err(Fault::Malformed(format!(
                "the {what} index '{part}' in face corner '{word}' is not a whole number"
            )));
        };
        let ok = match index {
            0 => false,
            i if i > 0 => usize::try_from(i).is_ok_and(|i| i <= total),
            i => i
                .checked_neg()
                .and_then(|n| usize::try_from(n).ok())
                .is_some_and(|n| n <= before),
        };
        if !ok {
            let (n, when) = if index < 0 {
                (before, " before this line")
            } else {
                (total, "")
            };
            return Err(Fault::Inconsistent(format!(
                "the face corner '{word}' uses {what} {index}, but the file has {n} {list}{when} \
                 (indices run from 1, or back from -1)"
            )));
        }
    }
    Ok(())
}

/// The first few words of a line, for messages.
fn excerpt(words: &[&str]) -> String {
    let s = words.join(" ");
    if s.chars().count() > 40 {
        format!("{}…", s.chars().take(40).collect::<String>())
    } else {
        s
    }
}
