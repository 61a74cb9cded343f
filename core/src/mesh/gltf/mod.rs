//! glTF 2.0 meshes (`.gltf` JSON or `.glb` binary): the triangles of the default scene, in
//! world space, as one [`Mesh`], with the first material's normal map.
//!
//! What is read, and where the specification says so:
//! - the container: a GLB's JSON and BIN chunks (§4, GLB File Format), or the JSON itself;
//! - buffers (§3.6.1): the BIN chunk (§3.6.1.2), base64 `data:` URIs, or files relative to the
//!   glTF's folder (§2.8: never an absolute path, another scheme or a `..` component), each read
//!   with [`read_bounded`]; every buffer must be there and hold its `byteLength`;
//! - accessors (§3.6.2): read here, not by the `gltf` crate's reader, so that every view and
//!   element is bounds-checked with overflow-free arithmetic and every count is held against
//!   the caps before anything is allocated; sparse accessors (§3.6.2.3) are refused;
//! - the scene (§3.5): the default scene, else the first, else every mesh untransformed; each
//!   node's world matrix (§3.5.3) moves positions, its inverse transpose moves normals, the
//!   matrix itself moves tangents (tangents are surface directions), and a negative
//!   determinant flips the winding and the tangents' handedness (§3.7.2.1);
//! - primitives (§3.7.2.1): `TRIANGLES` only (others are left out, with a note), with
//!   `POSITION`, `NORMAL`, `TEXCOORD_k` (k the normal texture's `texCoord`, else 0; glTF's t
//!   already runs down the image, as the mesh's does), `TANGENT` and indices of 8, 16 or 32
//!   bits, or none;
//! - the first primitive's material `normalTexture` (§3.9.3) with its `scale`, and its
//!   `baseColorTexture` (§3.9.2) with its sampler, for a scene render (`textures.rs`). A
//!   texture that cannot be read is a note, not an error: the mesh renders without it.
//!
//! Primitives without normals get smooth area-weighted ones; with texture coordinates but no
//! tangents, MikkTSpace tangents (see [`tangents`]); each is noted.

use super::fault::Fault;
use super::obj::file_name;
use super::triangle_mesh::{MAX_MESH_FILE, MAX_TRIANGLES, Mesh};
use super::{smooth_normals, tangents};
use crate::read::read_bounded;
use crate::{Error, Result};
use glam::{Mat3, Mat4, Quat, Vec2, Vec3, Vec4};
use gltf::accessor::{DataType, Dimensions};
use gltf::mesh::{Mode, Semantic};
use std::borrow::Cow;
use std::path::{Path, PathBuf};

mod stage;
mod textures;

/// The most vertices a mesh may gather: three a triangle.
const MAX_VERTICES: usize = 3 * MAX_TRIANGLES;
/// The most notes kept (a file with many instances could repeat one per node).
const MAX_NOTES: usize = 24;
/// The most JSON objects a file may hold (nodes, meshes, primitives, accessors, …, each
/// `{…}` one): each takes up to ~300 bytes once read, so this bounds the document at ~80 MB
/// whatever the file's size (12 M empty nodes in 36 MB would need 3.3 GB).
pub const MAX_JSON_OBJECTS: usize = 1 << 18;
/// The most values in the JSON's arrays, all together (indices of children and scene nodes,
/// weights, …): ~8 bytes each once read.
pub const MAX_JSON_VALUES: usize = 1 << 24;
/// The most bytes the JSON's strings may hold together, `data:` URIs included: a `.gltf`
/// whose buffers are embedded as base64 holds each twice while it is read (the text and the
/// parsed string) and once more decoded; more than this belongs in a `.glb` or a `.bin`.
pub const MAX_JSON_STRING_BYTES: usize = 256 << 20;
/// The most primitives the scene may place, counted over every instance of every mesh
/// before any is read.
pub const MAX_PRIMITIVES: usize = 1 << 16;
/// The most bytes all buffers together may declare (`byteLength`), checked before any is
/// read; each buffer reads only its declared bytes.
pub const MAX_BUFFER_BYTES: u64 = MAX_MESH_FILE;

/// A reader's result before the path is attached and a [`Fault`] becomes [`Error::MeshFile`].
type Msg<T> = std::result::Result<T, Fault>;

/// Reads a `.gltf` or `.glb` file (at most [`MAX_MESH_FILE`] bytes; external buffers and
/// images relative to its folder) into a checked [`Mesh`].
pub fn load(path: &Path) -> Result<Mesh> {
    let bytes = read_bounded(path, MAX_MESH_FILE, "mesh")?;
    from_bytes(&bytes, path, Some(path.parent().unwrap_or(Path::new(""))))
}

/// Reads a glTF file's bytes (JSON or GLB) into a checked [`Mesh`]. `path` names it in
/// messages and gives the mesh its name; external buffers and images are read relative to
/// `base_dir` (with none, an external buffer is an error and an external image a note).
pub fn from_bytes(bytes: &[u8], path: &Path, base_dir: Option<&Path>) -> Result<Mesh> {
    let bad = |message: String| Error::MeshFile {
        path: path.to_path_buf(),
        message,
    };
    let (json, bin) = split_glb(bytes).map_err(|f| bad(f.to_string()))?;
    check_json_budget(json).map_err(|f| bad(f.to_string()))?;
    // The document once parsed holds its strings again, and the buffers decoded.
    crate::memory::ensure(json.len() as u64 * 2, || {
        format!("reading the glTF '{}'", file_name(path))
    })?;
    let root: gltf::json::Root = gltf::json::deserialize::from_slice(json)
        .map_err(|e| bad(format!("it is neither glTF 2.0 JSON nor a GLB file ({e})")))?;
    let mut notes = Notes::default();
    validate(&root, &mut notes).map_err(|f| bad(f.to_string()))?;
    let doc = gltf::Document::from_json_without_validation(root);
    let buffers = load_buffers(&doc, bin, path, base_dir)?;
    let (instances, placed) = instances(&doc).map_err(|f| bad(f.to_string()))?;
    let stage = stage::read(&doc, &placed, &instances);
    let triangles: u64 = instances
        .iter()
        .flat_map(|i| i.mesh.primitives())
        .filter_map(|p| {
            let n = p.get(&Semantic::Positions)?.count();
            Some(p.indices().map_or(n, |a| a.count()) as u64 / 3)
        })
        .sum();
    // The triangle cap is checked as the parts are read; the memory for what passes it, here.
    if triangles <= MAX_TRIANGLES as u64 {
        crate::memory::ensure(triangles * crate::memory::per_cell::MESH_TRIANGLE, || {
            format!("the mesh '{}' of {triangles} triangles", file_name(path))
        })?;
    }
    let choice = textures::choose_texture(&doc, &instances, &mut notes);
    let uv_set = choice.as_ref().map_or(0, |c| c.tex_coord);
    let parts =
        read_parts(&instances, &buffers, uv_set, &mut notes).map_err(|f| bad(f.to_string()))?;
    let mut built = assemble(parts, &mut notes);
    built.mesh.check(path)?;
    derive(&mut built);
    let mut mesh = built.mesh;
    if let Some(choice) = choice {
        match textures::load_texture(&doc, &choice, &buffers, path, base_dir) {
            Ok(texture) => mesh.normal_texture = Some(texture),
            Err(why) => notes.push(format!(
                "normal texture '{}' could not be read: {why}; rendered without",
                choice.label
            )),
        }
    }
    let mut all = notes.0;
    all.append(&mut mesh.notes);
    mesh.notes = all;
    mesh.name = file_name(path);
    let mut stage = stage;
    let files = (path, base_dir);
    mesh.base_colour_texture =
        textures::base_colour_texture(&doc, &instances, uv_set, &buffers, files, &mut stage.notes)
            .filter(|_| {
                let has_uvs = !mesh.uvs.is_empty();
                if !has_uvs {
                    stage.notes.push(
                        "the base colour texture is not drawn: the mesh has no texture \
                         coordinates"
                            .into(),
                    );
                }
                has_uvs
            });
    mesh.stage = stage;
    Ok(mesh)
}

/// Counts the JSON's objects and array values (by its braces and commas outside strings,
/// one pass, no allocation) against [`MAX_JSON_OBJECTS`] and [`MAX_JSON_VALUES`], before a
/// parser would allocate for them.
fn check_json_budget(json: &[u8]) -> Msg<()> {
    let (mut objects, mut commas, mut text) = (0usize, 0usize, 0usize);
    let (mut in_string, mut escaped) = (false, false);
    for &c in json {
        if in_string {
            text += 1;
            match c {
                _ if escaped => escaped = false,
                b'\\' => escaped = true,
                b'"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match c {
            b'"' => in_string = true,
            b'{' => objects += 1,
            b',' => commas += 1,
            _ => {}
        }
    }
    if objects > MAX_JSON_OBJECTS {
        return Err(Fault::TooLarge(format!(
            "its JSON holds {objects} objects, and a file may hold at most {MAX_JSON_OBJECTS} \
             (nodes, meshes, primitives, accessors and the rest together)"
        )));
    }
    if text > MAX_JSON_STRING_BYTES {
        return Err(Fault::TooLarge(format!(
            "its JSON's strings hold {text} bytes (embedded data: URIs among them), and a file \
             may hold at most {MAX_JSON_STRING_BYTES}: put the buffers in a .glb or a .bin \
             file beside it"
        )));
    }
    if commas > MAX_JSON_VALUES {
        return Err(Fault::TooLarge(format!(
            "its JSON holds {commas} values, and a file may hold at most {MAX_JSON_VALUES}"
        )));
    }
    Ok(())
}

/// Notes, each once, at most [`MAX_NOTES`].
#[derive(Default)]
struct Notes(Vec<String>);

impl Notes {
    fn push(&mut self, note: String) {
        if self.0.len() < MAX_NOTES && !self.0.contains(&note) {
            self.0.push(note);
        }
    }
}

/// Extensions without which the geometry cannot be read (§3.12: a required extension the
/// loader does not know means the asset cannot be loaded as intended).
const GEOMETRY_EXTENSIONS: [&str; 3] = [
    "KHR_draco_mesh_compression",
    "EXT_meshopt_compression",
    "KHR_mesh_quantization",
];

/// Validates the JSON as the `gltf` crate does (every index in range, every enum known:
/// what its wrappers rely on not to panic), forgiving a `POSITION` accessor's missing
/// `min`/`max` (the spec requires them, but many exporters leave them out and nothing here
/// reads them) and required extensions that change only the look (noted). Required geometry
/// extensions are refused. The error names at most three problems.
fn validate(root: &gltf::json::Root, notes: &mut Notes) -> Msg<()> {
    use gltf::json::validation::{Checked, Error as Problem, Validate};
    for ext in &root.extensions_required {
        if GEOMETRY_EXTENSIONS.contains(&ext.as_str()) {
            return Err(Fault::Unsupported(format!(
                "it requires the extension {ext}, and this tool reads only uncompressed, \
                 unquantized glTF 2.0 geometry"
            )));
        }
        notes.push(format!(
            "the file requires the extension {ext}, which is not read: ignored"
        ));
    }
    // gltf-json 1.4's primitive check indexes the accessors with POSITION's index unchecked:
    // check that one first.
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            let pos = prim.attributes.get(&Checked::Valid(Semantic::Positions));
            if let Some(i) = pos
                .map(|i| i.value())
                .filter(|&i| i >= root.accessors.len())
            {
                return Err(Fault::Inconsistent(format!(
                    "mesh {m} primitive {p}: POSITION is accessor {i}, but the file has {} accessors",
                    root.accessors.len()
                )));
            }
        }
    }
    let mut problems: Vec<String> = Vec::new();
    root.validate(root, gltf::json::Path::new, &mut |path, error| {
        let path = path();
        let bounds = path.as_str().ends_with(".min") || path.as_str().ends_with(".max");
        let forgiven = (bounds && matches!(error, Problem::Missing))
            || (path.as_str().starts_with("extensionsRequired")
                && matches!(error, Problem::Unsupported));
        if !forgiven {
            problems.push(format!("{path}: {error}"));
        }
    });
    if problems.is_empty() {
        return Ok(());
    }
    let more = problems.len().saturating_sub(3);
    problems.truncate(3);
    Err(Fault::Malformed(format!(
        "it is not valid glTF 2.0 ({}{})",
        problems.join("; "),
        if more > 0 {
            format!("; and {more} more")
        } else {
            String::new()
        }
    )))
}

/// Splits a GLB (§4: a 12-byte header, a JSON chunk, an optional BIN chunk, unknown chunks
/// skipped) into its JSON and BIN chunks; anything else is taken as JSON.
fn split_glb(bytes: &[u8]) -> Msg<(&[u8], Option<&[u8]>)> {
    if !bytes.starts_with(b"glTF") {
        return Ok((bytes, None));
    }
    let word = |at: usize| {
        bytes
            .get(at..at + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    let (Some(version), Some(length)) = (word(4), word(8)) else {
        return Err(Fault::Malformed(format!(
            "its GLB header is cut short: it needs 12 bytes and the file has {}",
            bytes.len()
        )));
    };
    if version != 2 {
        return Err(Fault::Unsupported(format!(
            "it is GLB version {version}, and only version 2 (glTF 2.0) is read"
        )));
    }
    let length = length as usize;
    if length > bytes.len() || length < 12 {
        return Err(Fault::Inconsistent(format!(
            "its GLB header gives a length of {length} bytes but the file has {} (truncated?)",
            bytes.len()
        )));
    }
    let mut rest = &bytes[12..length];
    let (mut json, mut bin) = (None, None);
    let mut index = 0usize;
    while !rest.is_empty() {
        let header = rest.get(..8).ok_or_else(|| {
            Fault::Malformed(format!(
                "its GLB chunk {index} is cut short: a chunk header needs 8 bytes"
            ))
        })?;
        let len = u32::from_le_bytes([header[0], header[1], header[2], header[3]]) as usize;
        let kind = &header[4..8];
        let data = rest
            .get(8..8 + len.min(rest.len()))
            .filter(|d| d.len() == len);
        let Some(data) = data else {
            return Err(Fault::Malformed(format!(
                "its GLB chunk {index} claims {len} bytes but only {} remain (truncated?)",
                rest.len() - 8
            )));
        };
        match (index, kind) {
            (0, b"JSON") => json = Some(data),
            (0, _) => return Err("its first GLB chunk is not JSON, as GLB requires".into()),
            (_, b"BIN\0") if bin.is_none() => bin = Some(data),
            _ => {}
        }
        rest = &rest[8 + len..];
        index += 1;
    }
    let json = json.ok_or("its GLB has no JSON chunk")?;
    Ok((json, bin))
}

/// Every buffer's bytes (§3.6.1), cut to its `byteLength`.
fn load_buffers<'b>(
    doc: &gltf::Document,
    bin: Option<&'b [u8]>,
    path: &Path,
    base_dir: Option<&Path>,
) -> Result<Vec<Cow<'b, [u8]>>> {
    let bad = |message: String| Error::MeshFile {
        path: path.to_path_buf(),
        message,
    };
    let declared: u64 = doc.buffers().map(|b| b.length() as u64).sum();
    if declared > MAX_BUFFER_BYTES {
        return Err(bad(format!(
            "its {} buffers declare {declared} bytes together, and a file's buffers may hold \
             at most {MAX_BUFFER_BYTES}",
            doc.buffers().len()
        )));
    }
    let mut out = Vec::new();
    for buffer in doc.buffers() {
        let i = buffer.index();
        let mut data: Cow<'b, [u8]> = match buffer.source() {
            gltf::buffer::Source::Bin => Cow::Borrowed(bin.ok_or_else(|| {
                bad(format!(
                    "buffer {i} has no uri, so it is the GLB's BIN chunk, and the file has none"
                ))
            })?),
            gltf::buffer::Source::Uri(uri) if is_data_uri(uri) => {
                Cow::Owned(decode_data_uri(uri).map_err(|m| bad(format!("buffer {i}: {m}")))?)
            }
            gltf::buffer::Source::Uri(uri) => {
                let relative = relative_file(uri).map_err(|m| bad(format!("buffer {i}: {m}")))?;
                let dir = base_dir.ok_or_else(|| {
                    bad(format!(
                        "buffer {i} is the external file '{uri}', and there is no folder to \
                         read it from"
                    ))
                })?;
                let file = dir.join(relative);
                let data = read_prefix(&file, buffer.length()).map_err(|e| {
                    bad(format!(
                        "buffer {i} ('{uri}', read as '{}'): {e}",
                        file.display()
                    ))
                })?;
                Cow::Owned(data)
            }
        };
        let want = buffer.length();
        if data.len() < want {
            return Err(bad(format!(
                "buffer {i} holds {} bytes, but its byteLength is {want}",
                data.len()
            )));
        }
        match &mut data {
            Cow::Borrowed(b) => *b = &b[..want],
            Cow::Owned(v) => v.truncate(want),
        }
        out.push(data);
    }
    Ok(out)
}

/// The first `want` bytes of the file at `path` (a buffer's `byteLength`; the file may be
/// longer, and the rest is never read).
fn read_prefix(path: &Path, want: usize) -> Result<Vec<u8>> {
    use std::io::Read;
    let read_err = |source: std::io::Error| Error::Read {
        path: path.to_path_buf(),
        source,
    };
    if !std::fs::metadata(path).map_err(read_err)?.is_file() {
        return Err(Error::NotARegularFile {
            path: path.to_path_buf(),
            what: "glTF buffer",
        });
    }
    let mut data = Vec::new();
    data.try_reserve_exact(want)
        .map_err(|_| Error::OutOfMemory {
            what: format!("reading '{}'", path.display()),
            mb: (want as u64).div_ceil(1_000_000),
        })?;
    std::fs::File::open(path)
        .map_err(read_err)?
        .take(want as u64)
        .read_to_end(&mut data)
        .map_err(read_err)?;
    Ok(data)
}

/// Whether `uri` is a `data:` URI (the scheme is case-insensitive).
fn is_data_uri(uri: &str) -> bool {
    uri.get(..5)
        .is_some_and(|s| s.eq_ignore_ascii_case("data:"))
}

/// The bytes of a `data:` URI (RFC 2397): base64 or percent-encoded.
fn decode_data_uri(uri: &str) -> Msg<Vec<u8>> {
    let (meta, data) = uri[5..]
        .split_once(',')
        .ok_or("its data: URI has no ',' before the data")?;
    if meta.to_ascii_lowercase().ends_with(";base64") {
        base64(data)
    } else {
        Ok(percent_decode(data))
    }
}

/// Decodes base64 (RFC 4648, standard or URL-safe alphabet, padding optional).
fn base64(text: &str) -> Msg<Vec<u8>> {
    let text = text.trim_end_matches('=');
    let mut out = Vec::with_capacity(text.len() / 4 * 3 + 3);
    let (mut acc, mut bits) = (0u32, 0u32);
    for (i, c) in text.bytes().enumerate() {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' | b'-' => 62,
            b'/' | b'_' => 63,
            _ => {
                return Err(Fault::Malformed(format!(
                    "its base64 data has '{}' at character {i}, and base64 allows only A–Z, \
                     a–z, 0–9, + and /",
                    char::from(c).escape_default()
                )));
            }
        };
        acc = (acc << 6) | u32::from(v);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    Ok(out)
}

/// Decodes %XX escapes (a malformed escape is kept as it is).
fn percent_decode(text: &str) -> Vec<u8> {
    let b = text.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let hex = |c: u8| char::from(c).to_digit(16);
        if b[i] == b'%'
            && let (Some(h), Some(l)) = (
                b.get(i + 1).and_then(|&c| hex(c)),
                b.get(i + 2).and_then(|&c| hex(c)),
            )
        {
            out.push((h * 16 + l) as u8);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    out
}

/// The relative file path a URI names (§2.8), refusing other schemes, absolute paths and
/// `..` components, which would leave the glTF's folder.
fn relative_file(uri: &str) -> Msg<PathBuf> {
    let refuse = |why: &str| {
        Err(Fault::Unsupported(format!(
            "its uri '{uri}' {why}: an external file must be a relative path inside the glTF's \
             folder (no absolute path, no '..', no scheme but data:)"
        )))
    };
    let Ok(decoded) = String::from_utf8(percent_decode(uri)) else {
        return refuse("is not UTF-8 once decoded");
    };
    if decoded.contains(':') {
        return refuse("has a scheme or a drive (':')");
    }
    if decoded.starts_with(['/', '\\']) {
        return refuse("is an absolute path");
    }
    let mut relative = PathBuf::new();
    for part in decoded.split(['/', '\\']) {
        match part {
            ".." => return refuse("has a '..' component"),
            "" | "." => {}
            p => relative.push(p),
        }
    }
    if relative.as_os_str().is_empty() {
        return refuse("names no file");
    }
    Ok(relative)
}

/// One placement of a mesh in the scene.
struct Instance<'a> {
    mesh: gltf::Mesh<'a>,
    world: Mat4,
}

/// A node that carries a camera or a light, with its world matrix.
pub(super) struct Placed<'a> {
    pub node: gltf::Node<'a>,
    pub world: Mat4,
}

/// The meshes the scene places (§3.5) and the nodes with a camera or a light: the default
/// scene, else the first, else every mesh untransformed (and no camera or light); nodes walked
/// depth-first without recursion, each at most once.
fn instances(doc: &gltf::Document) -> Msg<(Vec<Instance<'_>>, Vec<Placed<'_>>)> {
    let Some(scene) = doc.default_scene().or_else(|| doc.scenes().next()) else {
        let meshes = doc
            .meshes()
            .map(|mesh| Instance {
                mesh,
                world: Mat4::IDENTITY,
            })
            .collect();
        return Ok((meshes, Vec::new()));
    };
    let mut seen = vec![false; doc.nodes().len()];
    let mut stack: Vec<(gltf::Node, Mat4)> = scene.nodes().map(|n| (n, Mat4::IDENTITY)).collect();
    stack.reverse();
    let (mut out, mut placed) = (Vec::new(), Vec::new());
    while let Some((node, parent)) = stack.pop() {
        let i = node.index();
        match seen.get_mut(i) {
            Some(s) if !*s => *s = true,
            _ => {
                return Err(Fault::Inconsistent(format!(
                    "node {i} is reached twice from scene {}: the node hierarchy must be a set \
                     of disjoint trees (glTF 2.0 §3.5.2)",
                    scene.index()
                )));
            }
        }
        let world = parent * local_matrix(&node);
        if let Some(mesh) = node.mesh() {
            out.push(Instance { mesh, world });
        }
        if node.camera().is_some() || node.light().is_some() {
            placed.push(Placed {
                node: node.clone(),
                world,
            });
        }
        let children: Vec<gltf::Node> = node.children().collect();
        stack.extend(children.into_iter().rev().map(|c| (c, world)));
    }
    Ok((out, placed))
}

/// A node's local matrix (§3.5.3): its `matrix`, or T · R · S.
fn local_matrix(node: &gltf::Node) -> Mat4 {
    match node.transform() {
        gltf::scene::Transform::Matrix { matrix } => Mat4::from_cols_array_2d(&matrix),
        gltf::scene::Transform::Decomposed {
            translation,
            rotation,
            scale,
        } => {
            let q = Vec4::from_array(rotation)
                .try_normalize()
                .map_or(Quat::IDENTITY, Quat::from_vec4);
            Mat4::from_scale_rotation_translation(scale.into(), q, translation.into())
        }
    }
}

/// A buffer view's bytes, bounds-checked against its buffer (§3.6.1).
pub(super) fn view_bytes<'b>(view: &gltf::buffer::View, buffers: &'b [Cow<[u8]>]) -> Msg<&'b [u8]> {
    let b = view.buffer().index();
    let buffer = buffers.get(b).ok_or_else(|| {
        Fault::Inconsistent(format!(
            "buffer view {} names buffer {b}, which is missing",
            view.index()
        ))
    })?;
    let end = view.offset().checked_add(view.length());
    end.and_then(|end| buffer.get(view.offset()..end))
        .ok_or_else(|| {
            Fault::Inconsistent(format!(
                "buffer view {} covers bytes {}.. (+{}) of buffer {b}, which holds {} bytes",
                view.index(),
                view.offset(),
                view.length(),
                buffer.len()
            ))
        })
}

/// One triangle primitive in world space, its attributes as the file gave them.
struct Part {
    positions: Vec<Vec3>,
    normals: Option<Vec<Vec3>>,
    uvs: Option<Vec<Vec2>>,
    tangents: Option<Vec<Vec4>>,
    triangles: Vec<[u32; 3]>,
}

/// How much of the caps the parts read so far use.
#[derive(Default)]
struct Budget {
    vertices: usize,
    triangles: usize,
}

impl Budget {
    /// Takes `vertices` and `triangles` more, or says which cap they pass.
    fn take(&mut self, vertices: usize, triangles: usize, label: &str) -> Msg<()> {
        let v = self.vertices.saturating_add(vertices);
        let t = self.triangles.saturating_add(triangles);
        if t > MAX_TRIANGLES {
            return Err(Fault::TooLarge(format!(
                "{label} brings the mesh to {t} triangles, and a mesh may have at most \
                 {MAX_TRIANGLES}"
            )));
        }
        if v > MAX_VERTICES {
            return Err(Fault::TooLarge(format!(
                "{label} brings the mesh to {v} vertices, and a mesh may have at most \
                 {MAX_VERTICES}"
            )));
        }
        (self.vertices, self.triangles) = (v, t);
        Ok(())
    }
}

/// Reads every triangle primitive of every instance, in world space.
fn read_parts(
    instances: &[Instance],
    buffers: &[Cow<[u8]>],
    uv_set: u32,
    notes: &mut Notes,
) -> Msg<Vec<Part>> {
    let placed: usize = instances.iter().map(|i| i.mesh.primitives().len()).sum();
    if placed > MAX_PRIMITIVES {
        return Err(Fault::TooLarge(format!(
            "its scene places {placed} primitives ({} placements of meshes), and a mesh may \
             gather at most {MAX_PRIMITIVES}",
            instances.len()
        )));
    }
    let mut budget = Budget::default();
    let mut parts = Vec::new();
    for inst in instances {
        let det = Mat3::from_mat4(inst.world).determinant();
        if !det.is_normal() || !inst.world.is_finite() {
            notes.push(format!(
                "a node places mesh {} with a singular or non-finite transform (determinant \
                 {det}): that placement is left out",
                inst.mesh.index()
            ));
            continue;
        }
        for prim in inst.mesh.primitives() {
            let label = format!("mesh {} primitive {}", inst.mesh.index(), prim.index());
            if prim.mode() != Mode::Triangles {
                notes.push(format!(
                    "{label} is {}, not TRIANGLES: left out (only triangle lists are read)",
                    mode_name(prim.mode())
                ));
                continue;
            }
            let set = prim
                .material()
                .normal_texture()
                .map_or(uv_set, |nt| nt.tex_coord());
            match read_primitive(&prim, buffers, set, &label, &mut budget)? {
                Some(mut part) => {
                    transform(&mut part, inst.world);
                    parts.push(part);
                }
                None => notes.push(format!("{label} has no POSITION: left out")),
            }
        }
    }
    Ok(parts)
}

/// Reads one triangle primitive's attributes and indices (§3.7.2.1), or None without
/// `POSITION`.
fn read_primitive(
    prim: &gltf::Primitive,
    buffers: &[Cow<[u8]>],
    uv_set: u32,
    label: &str,
    budget: &mut Budget,
) -> Msg<Option<Part>> {
    let Some(pos) = prim.get(&Semantic::Positions) else {
        return Ok(None);
    };
    let n = pos.count();
    let triangles_wanted = prim.indices().map_or(n / 3, |a| a.count() / 3);
    budget.take(n, triangles_wanted, label)?;
    let attribute = |semantic: Semantic| -> Msg<Option<gltf::Accessor>> {
        match prim.get(&semantic) {
            Some(a) if a.count() != n => Err(Fault::Inconsistent(format!(
                "{label}: its {} accessor has {} elements but POSITION has {n}, and a \
                 primitive's attributes must have the same count (glTF 2.0 §3.7.2.1)",
                semantic_name(&semantic),
                a.count()
            ))),
            other => Ok(other),
        }
    };
    let vec3 = |a: [f32; 3]| Vec3::from_array(a);
    let positions: Vec<Vec3> = read_floats::<3>(&pos, buffers, "POSITION", false, label)?
        .into_iter()
        .map(vec3)
        .collect();
    let normals = match attribute(Semantic::Normals)? {
        Some(a) => Some(read_floats::<3>(&a, buffers, "NORMAL", false, label)?),
        None => None,
    };
    let uvs = match attribute(Semantic::TexCoords(uv_set))? {
        Some(a) => Some(read_floats::<2>(&a, buffers, "TEXCOORD", true, label)?),
        None => None,
    };
    let tangents = match (&uvs, attribute(Semantic::Tangents)?) {
        (Some(_), Some(a)) => Some(read_floats::<4>(&a, buffers, "TANGENT", false, label)?),
        _ => None,
    };
    let triangles = match prim.indices() {
        Some(a) => {
            let indices = read_indices(&a, buffers, label)?;
            if let Some((k, &i)) = indices.iter().enumerate().find(|&(_, &i)| i as usize >= n) {
                return Err(Fault::Inconsistent(format!(
                    "{label}: index {k} is {i}, but the primitive has {n} vertices (indices run \
                     from 0 to {})",
                    n.saturating_sub(1)
                )));
            }
            indices
                .chunks_exact(3)
                .map(|t| [t[0], t[1], t[2]])
                .collect()
        }
        None => (0..n / 3)
            .map(|t| {
                let t = t as u32 * 3;
                [t, t + 1, t + 2]
            })
            .collect(),
    };
    Ok(Some(Part {
        positions,
        normals: normals.map(|v| v.into_iter().map(vec3).collect()),
        uvs: uvs.map(|v| v.into_iter().map(Vec2::from_array).collect()),
        tangents: tangents.map(|v| v.into_iter().map(Vec4::from_array).collect()),
        triangles,
    }))
}

/// A primitive mode as glTF spells it (§3.7.2.1).
fn mode_name(mode: Mode) -> &'static str {
    match mode {
        Mode::Points => "POINTS",
        Mode::Lines => "LINES",
        Mode::LineLoop => "LINE_LOOP",
        Mode::LineStrip => "LINE_STRIP",
        Mode::Triangles => "TRIANGLES",
        Mode::TriangleStrip => "TRIANGLE_STRIP",
        Mode::TriangleFan => "TRIANGLE_FAN",
    }
}

/// An accessor type as glTF spells it (§3.6.2.2).
fn type_name(t: Dimensions) -> &'static str {
    match t {
        Dimensions::Scalar => "SCALAR",
        Dimensions::Vec2 => "VEC2",
        Dimensions::Vec3 => "VEC3",
        Dimensions::Vec4 => "VEC4",
        Dimensions::Mat2 => "MAT2",
        Dimensions::Mat3 => "MAT3",
        Dimensions::Mat4 => "MAT4",
    }
}

/// A component type as glTF spells it (§3.6.2.2).
fn component_name(c: DataType) -> &'static str {
    match c {
        DataType::I8 => "BYTE",
        DataType::U8 => "UNSIGNED_BYTE",
        DataType::I16 => "SHORT",
        DataType::U16 => "UNSIGNED_SHORT",
        DataType::U32 => "UNSIGNED_INT",
        DataType::F32 => "FLOAT",
    }
}

/// The name of an attribute semantic, as glTF spells it.
fn semantic_name(s: &Semantic) -> String {
    match s {
        Semantic::Positions => "POSITION".into(),
        Semantic::Normals => "NORMAL".into(),
        Semantic::Tangents => "TANGENT".into(),
        Semantic::TexCoords(k) => format!("TEXCOORD_{k}"),
        other => format!("{other:?}"),
    }
}

/// Moves a part into world space (§3.5.3): positions by `world`, normals by its inverse
/// transpose, tangents by its 3 × 3 part (tangents lie in the surface, so they move as
/// position differences do; the inverse transpose would tilt them off the moved surface under
/// non-uniform scale). A mirroring transform flips the winding and the tangents' w.
fn transform(part: &mut Part, world: Mat4) {
    if world == Mat4::IDENTITY {
        return;
    }
    let m = Mat3::from_mat4(world);
    let normal_m = m.inverse().transpose();
    let flip = m.determinant() < 0.0;
    for p in &mut part.positions {
        *p = world.transform_point3(*p);
    }
    for n in part.normals.iter_mut().flatten() {
        // A zero normal stays zero: `Mesh::check` makes it from the faces.
        *n = (normal_m * *n).try_normalize().unwrap_or(Vec3::ZERO);
    }
    for t in part.tangents.iter_mut().flatten() {
        let xyz = (m * t.truncate()).try_normalize().unwrap_or(Vec3::ZERO);
        let w = if t.w < 0.0 { -1.0 } else { 1.0 };
        *t = xyz.extend(if flip { -w } else { w });
    }
    if flip {
        for tri in &mut part.triangles {
            tri.swap(1, 2);
        }
    }
}

/// An accessor's elements as raw bytes, bounds-checked (§3.6.2).
struct Raw<'b> {
    data: &'b [u8],
    stride: usize,
    count: usize,
    component: DataType,
    normalized: bool,
}

impl Raw<'_> {
    /// Element `i`'s bytes.
    fn element(&self, i: usize) -> &[u8] {
        &self.data[i * self.stride..]
    }
}

/// Locates an accessor's `dims`-component elements in its buffer view, checking every bound.
fn raw<'b>(
    acc: &gltf::Accessor,
    buffers: &'b [Cow<[u8]>],
    what: &str,
    dims: usize,
    label: &str,
) -> Msg<Raw<'b>> {
    let i = acc.index();
    let at = || format!("{label}: accessor {i} ({what})");
    if acc.sparse().is_some() {
        return Err(Fault::Unsupported(format!(
            "{} is sparse, which this tool does not read",
            at()
        )));
    }
    if acc.dimensions().multiplicity() != dims || matches!(acc.dimensions(), Dimensions::Mat2) {
        return Err(Fault::Malformed(format!(
            "{} is {}, and {what} must have {dims} component{}",
            at(),
            type_name(acc.dimensions()),
            if dims == 1 { "" } else { "s" }
        )));
    }
    let view = acc
        .view()
        .ok_or_else(|| Fault::Malformed(format!("{} has no buffer view", at())))?;
    let bytes = view_bytes(&view, buffers).map_err(|m| m.within(at()))?;
    let elem = acc.data_type().size() * dims;
    let stride = view.stride().unwrap_or(elem);
    if stride < elem {
        return Err(Fault::Inconsistent(format!(
            "{}: its buffer view's byteStride {stride} is less than the {elem} bytes of an element",
            at()
        )));
    }
    let count = acc.count();
    let span = match count {
        0 => Some(0),
        c => (c - 1)
            .checked_mul(stride)
            .and_then(|s| s.checked_add(elem)),
    };
    let data = span
        .and_then(|s| acc.offset().checked_add(s))
        .and_then(|end| bytes.get(acc.offset()..end))
        .ok_or_else(|| {
            Fault::Inconsistent(format!(
                "{} reaches past the end of buffer view {} ({count} elements of {elem} bytes, \
                 {stride} apart, from byte {}; the view has {} bytes)",
                at(),
                view.index(),
                acc.offset(),
                bytes.len()
            ))
        })?;
    Ok(Raw {
        data,
        stride,
        count,
        component: acc.data_type(),
        normalized: acc.normalized(),
    })
}

/// Reads an accessor of `N` float components (or, with `ints`, normalized unsigned bytes or
/// shorts, as `TEXCOORD_n` allows: §3.7.2.1).
fn read_floats<const N: usize>(
    acc: &gltf::Accessor,
    buffers: &[Cow<[u8]>],
    what: &str,
    ints: bool,
    label: &str,
) -> Msg<Vec<[f32; N]>> {
    let raw = raw(acc, buffers, what, N, label)?;
    let read: fn(&[u8]) -> f32 = match (raw.component, raw.normalized && ints) {
        (DataType::F32, _) => |b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]),
        (DataType::U8, true) => |b| f32::from(b[0]) / 255.0,
        (DataType::U16, true) => |b| f32::from(u16::from_le_bytes([b[0], b[1]])) / 65535.0,
        (c, _) => {
            return Err(Fault::Unsupported(format!(
                "{label}: accessor {} ({what}) holds {}{} components, and {what} must be \
                 FLOAT{}",
                acc.index(),
                component_name(c),
                if raw.normalized { " normalized" } else { "" },
                if ints {
                    " or normalized UNSIGNED_BYTE or UNSIGNED_SHORT"
                } else {
                    ""
                }
            )));
        }
    };
    let size = raw.component.size();
    Ok((0..raw.count)
        .map(|i| {
            let e = raw.element(i);
            std::array::from_fn(|c| read(&e[c * size..]))
        })
        .collect())
}

/// Reads an index accessor: scalars of 8, 16 or 32 unsigned bits (§3.7.2.1).
fn read_indices(acc: &gltf::Accessor, buffers: &[Cow<[u8]>], label: &str) -> Msg<Vec<u32>> {
    let raw = raw(acc, buffers, "indices", 1, label)?;
    let read: fn(&[u8]) -> u32 = match raw.component {
        DataType::U8 => |b| u32::from(b[0]),
        DataType::U16 => |b| u32::from(u16::from_le_bytes([b[0], b[1]])),
        DataType::U32 => |b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]),
        c => {
            return Err(Fault::Unsupported(format!(
                "{label}: accessor {} (indices) holds {} components, and indices must be \
                 UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT",
                acc.index(),
                component_name(c)
            )));
        }
    };
    Ok((0..raw.count).map(|i| read(raw.element(i))).collect())
}

/// What a vertex's tangent is to be once the mesh is checked.
#[derive(Clone, Copy, PartialEq, Eq)]
enum TangentFrom {
    /// The file's.
    File,
    /// MikkTSpace's.
    MikkTSpace,
    /// Perpendicular to the normal (the primitive has no texture coordinates).
    Perpendicular,
}

/// The parts in one mesh, with what is still to be made for which vertices.
struct Built {
    mesh: Mesh,
    /// Per vertex: whether its normal is to be made from the faces (empty: none is).
    make_normal: Vec<bool>,
    /// Per vertex: where its tangent comes from (empty without texture coordinates).
    tangent_from: Vec<TangentFrom>,
}

/// Concatenates the parts; an attribute some parts lack gets placeholders there, which
/// [`derive`] fills once [`Mesh::check`] has passed.
fn assemble(parts: Vec<Part>, notes: &mut Notes) -> Built {
    let any_normals = parts.iter().any(|p| p.normals.is_some());
    let all_normals = parts.iter().all(|p| p.normals.is_some());
    let any_uvs = parts.iter().any(|p| p.uvs.is_some());
    let mikk = parts
        .iter()
        .any(|p| p.uvs.is_some() && p.tangents.is_none());
    let mut b = Built {
        mesh: Mesh::default(),
        make_normal: Vec::new(),
        tangent_from: Vec::new(),
    };
    let mut without_uvs = 0usize;
    for part in parts {
        let base = b.mesh.positions.len() as u32;
        let n = part.positions.len();
        b.mesh.positions.extend(part.positions);
        b.make_normal
            .extend(std::iter::repeat_n(part.normals.is_none(), n));
        if any_normals {
            // Placeholders are unit, so `check` leaves them for `derive`.
            let normals = part.normals.unwrap_or_else(|| vec![Vec3::Z; n]);
            b.mesh.normals.extend(normals);
        }
        if any_uvs {
            let from = match (&part.uvs, &part.tangents) {
                (None, _) => TangentFrom::Perpendicular,
                (Some(_), None) => TangentFrom::MikkTSpace,
                (Some(_), Some(_)) => TangentFrom::File,
            };
            without_uvs += usize::from(part.uvs.is_none());
            b.tangent_from.extend(std::iter::repeat_n(from, n));
            b.mesh
                .uvs
                .extend(part.uvs.unwrap_or_else(|| vec![Vec2::ZERO; n]));
            b.mesh.tangents.extend(
                part.tangents
                    .unwrap_or_else(|| vec![Vec4::new(1.0, 0.0, 0.0, 1.0); n]),
            );
        }
        b.mesh
            .triangles
            .extend(part.triangles.into_iter().map(|t| t.map(|i| i + base)));
    }
    if !b.make_normal.contains(&true) {
        b.make_normal.clear();
    }
    match (any_normals, all_normals) {
        (false, _) => notes.push("no normals: smooth (area-weighted) normals made".into()),
        (true, false) => notes.push(
            "some primitives have no normals: smooth (area-weighted) normals made for them".into(),
        ),
        (true, true) => {}
    }
    if mikk {
        notes.push("no tangents: MikkTSpace tangents generated".into());
    }
    if without_uvs > 0 {
        notes.push(format!(
            "{without_uvs} primitive placement{} without texture coordinates got (0, 0) and \
             tangents perpendicular to the normals: the normal map is flat there",
            if without_uvs == 1 { "" } else { "s" }
        ));
    }
    b
}

/// Makes the normals and tangents the file did not give (see [`assemble`]), on the checked
/// mesh.
fn derive(b: &mut Built) {
    let mesh = &mut b.mesh;
    if !b.make_normal.is_empty() {
        let made = smooth_normals::area_weighted(&mesh.positions, &mesh.triangles);
        if mesh.normals.is_empty() {
            mesh.normals = made;
        } else {
            for ((n, m), &make) in mesh.normals.iter_mut().zip(made).zip(&b.make_normal) {
                if make {
                    *n = m;
                }
            }
        }
    }
    if b.tangent_from.is_empty() {
        return;
    }
    let from = &b.tangent_from;
    let wanted: Vec<[u32; 3]> = mesh
        .triangles
        .iter()
        .filter(|t| from[t[0] as usize] == TangentFrom::MikkTSpace)
        .copied()
        .collect();
    let made = tangents::mikktspace(mesh, &wanted);
    let (missing, conflicts) = (made.missing, made.conflicts);
    for (v, made) in made.tangents.into_iter().enumerate() {
        mesh.tangents[v] = match (from[v], made) {
            (TangentFrom::File, _) => continue,
            (TangentFrom::MikkTSpace, Some(t)) => t,
            _ => tangents::perpendicular(mesh.normals[v]),
        };
    }
    tangents::note_outcome(mesh, missing, conflicts);
}
