//! The material's textures (§3.9): the normal texture, read as an OpenGL-convention normal
//! map, and the base colour texture, read as Blender's importer wires it for Cycles
//! ([`ColourTexture`]). Each image comes from a buffer view, a `data:` URI or a file beside
//! the glTF (§3.8.3), bounded as maps are. A texture that cannot be read is a note, not an
//! error: the mesh renders without it.

use super::{Instance, Msg, Notes, decode_data_uri, is_data_uri, relative_file, view_bytes};
use crate::mesh::fault::Fault;
use crate::mesh::obj::file_name;
use crate::mesh::triangle_mesh::MeshTexture;
use crate::read::read_bounded;
use crate::shading::colour_texture::{ColourTexture, Filter, Wrap};
use crate::shading::normal_map::MAX_MAP_FILE;
use crate::shading::{MapKind, NormalMap, YConvention};
use gltf::mesh::Mode;
use std::borrow::Cow;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The normal texture chosen for the mesh.
pub(super) struct TextureChoice {
    /// The texture's index.
    texture: usize,
    /// Its image's index.
    image: usize,
    /// `normalTexture.scale`.
    scale: f32,
    /// `normalTexture.texCoord`.
    pub(super) tex_coord: u32,
    /// How messages name it: the image's URI, or "image N".
    pub(super) label: String,
}

/// The first triangle primitive's normal texture (§3.9.3), noting primitives that name
/// another.
pub(super) fn choose_texture(
    doc: &gltf::Document,
    instances: &[Instance],
    notes: &mut Notes,
) -> Option<TextureChoice> {
    let mut choice: Option<TextureChoice> = None;
    for inst in instances {
        for prim in inst.mesh.primitives() {
            if prim.mode() != Mode::Triangles {
                continue;
            }
            let Some(nt) = prim.material().normal_texture() else {
                continue;
            };
            let texture = nt.texture();
            match &choice {
                None => {
                    let image = texture.source();
                    let label = image_label(doc, image.index());
                    choice = Some(TextureChoice {
                        texture: texture.index(),
                        image: image.index(),
                        scale: nt.scale(),
                        tex_coord: nt.tex_coord(),
                        label,
                    });
                }
                Some(c) if c.texture != texture.index() => notes.push(format!(
                    "mesh {} primitive {} names another normal texture (texture {}): only the \
                     first one named (texture {}) is used",
                    inst.mesh.index(),
                    prim.index(),
                    texture.index(),
                    c.texture
                )),
                Some(_) => {}
            }
        }
    }
    choice
}

/// An image's bytes (§3.8.3) from a buffer view, a `data:` URI or a file relative to
/// `base_dir`, and the path that names it: the file's, or for an embedded image "FILE image N"
/// beside the glTF, for captions.
fn image_bytes<'b>(
    doc: &gltf::Document,
    index: usize,
    buffers: &'b [Cow<[u8]>],
    path: &Path,
    base_dir: Option<&Path>,
) -> Msg<(Cow<'b, [u8]>, PathBuf)> {
    let image = doc
        .as_json()
        .images
        .get(index)
        .ok_or("the image is missing")?;
    let embedded = path.with_file_name(format!("{} image {index}", file_name(path)));
    if let Some(view) = image.buffer_view {
        let view = doc
            .views()
            .nth(view.value())
            .ok_or("its buffer view is missing")?;
        return Ok((Cow::Borrowed(view_bytes(&view, buffers)?), embedded));
    }
    let uri = image
        .uri
        .as_deref()
        .ok_or("the image has neither a uri nor a bufferView")?;
    if is_data_uri(uri) {
        return Ok((Cow::Owned(decode_data_uri(uri)?), embedded));
    }
    let dir = base_dir.ok_or("there is no folder to read it from")?;
    let file = dir.join(relative_file(uri)?);
    let bytes = read_bounded(&file, MAX_MAP_FILE, "texture")
        .map_err(|e| Fault::Malformed(e.to_string()))?;
    Ok((Cow::Owned(bytes), file))
}

/// How messages name image `index`: its URI, or "image N" where it is embedded.
fn image_label(doc: &gltf::Document, index: usize) -> String {
    // The JSON, not `image.source()`, which panics on an image with neither.
    let uri = doc
        .as_json()
        .images
        .get(index)
        .and_then(|i| i.uri.as_deref());
    match uri {
        Some(uri) if !is_data_uri(uri) => uri.into(),
        _ => format!("image {index}"),
    }
}

/// Loads the chosen normal texture's image; the error is the note's reason.
pub(super) fn load_texture(
    doc: &gltf::Document,
    choice: &TextureChoice,
    buffers: &[Cow<[u8]>],
    path: &Path,
    base_dir: Option<&Path>,
) -> Msg<MeshTexture> {
    let (bytes, name) = image_bytes(doc, choice.image, buffers, path, base_dir)?;
    let texture = NormalMap::from_bytes(&bytes, MapKind::Normal(YConvention::Gl), &name)
        .map_err(|e| Fault::Malformed(e.to_string()))?;
    Ok(MeshTexture {
        texture: Arc::new(texture),
        scale: choice.scale,
    })
}

/// The base colour texture of the first triangle primitive's material (the material whose
/// factor the stage reads), with its sampler, where the mesh holds the texture coordinates it
/// reads (`uv_set`, the set the mesh was read with); anything that keeps it from the render is
/// a note in `notes`, and the render keeps the factor alone.
pub(super) fn base_colour_texture(
    doc: &gltf::Document,
    instances: &[Instance],
    uv_set: u32,
    buffers: &[Cow<[u8]>],
    (path, base_dir): (&Path, Option<&Path>),
    notes: &mut Vec<String>,
) -> Option<Arc<ColourTexture>> {
    let prim = instances
        .iter()
        .flat_map(|i| i.mesh.primitives())
        .find(|p| p.mode() == Mode::Triangles)?;
    let info = prim
        .material()
        .pbr_metallic_roughness()
        .base_color_texture()?;
    let texture = info.texture();
    let index = texture.source().index();
    let label = image_label(doc, index);
    if info.tex_coord() != uv_set {
        notes.push(format!(
            "the base colour texture '{label}' reads TEXCOORD_{}, and the mesh was read with \
             TEXCOORD_{uv_set} (its normal texture's): the base colour factor alone colours a \
             scene render",
            info.tex_coord()
        ));
        return None;
    }
    if doc.extensions_used().any(|e| e == "KHR_texture_transform") {
        notes.push(format!(
            "KHR_texture_transform is not applied to the base colour texture '{label}'"
        ));
    }
    let sampler = texture.sampler();
    let wrap = [
        Wrap::from_gltf(sampler.wrap_s()),
        Wrap::from_gltf(sampler.wrap_t()),
    ];
    let filter = Filter::from_gltf(sampler.min_filter(), sampler.mag_filter());
    let loaded = image_bytes(doc, index, buffers, path, base_dir).and_then(|(bytes, name)| {
        ColourTexture::from_bytes(&bytes, &name).map_err(|e| Fault::Malformed(e.to_string()))
    });
    match loaded {
        Ok(t) => {
            if t.translucent {
                notes.push(format!(
                    "the base colour texture '{label}' has texels with alpha below 1: the tool \
                     draws opaque surfaces and reads its colour alone"
                ));
            }
            if wrap[0] != wrap[1] {
                notes.push(format!(
                    "the base colour texture '{label}' wraps differently along s and t: Blender's \
                     importer builds that from math nodes, which the tool reads as the two wraps \
                     themselves, so texels at the edges may differ"
                ));
            }
            Some(Arc::new(t.with_sampler(wrap, filter)))
        }
        Err(why) => {
            notes.push(format!(
                "the base colour texture '{label}' could not be read: {why}; its factor alone \
                 colours a scene render"
            ));
            None
        }
    }
}
