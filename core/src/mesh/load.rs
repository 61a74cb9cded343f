//! Reading a mesh file by its type: OBJ or glTF 2.0 (`.gltf`, `.glb`), from a path or from a
//! file's contents. Its own file, apart from the [`Mesh`] it makes, so that the mesh type never
//! reads the readers that build it.

use super::triangle_mesh::{MAX_MESH_FILE, Mesh};
use crate::read::extension_lowercase;
use crate::{Error, Result};
use std::path::Path;

impl Mesh {
    /// Loads an OBJ (`.obj`) or glTF 2.0 (`.gltf`, `.glb`) file, chosen by its extension.
    pub fn load(path: &Path) -> Result<Self> {
        match extension_lowercase(path).as_deref() {
            Some("obj") => super::obj::load(path),
            Some("gltf" | "glb") => super::gltf::load(path),
            _ => Err(unknown_type(path)),
        }
    }

    /// Reads a mesh from a file's contents, the type from `name`'s extension as
    /// [`Mesh::load`] does: what a browser hands over, with no folder beside it, so a `.gltf`
    /// whose buffers are separate files is refused (a `.glb` carries its own).
    pub fn from_bytes(bytes: &[u8], name: &Path) -> Result<Self> {
        if bytes.len() as u64 > MAX_MESH_FILE {
            return Err(Error::FileTooLarge {
                path: name.to_path_buf(),
                what: "mesh",
                size: bytes.len() as u64,
                max: MAX_MESH_FILE,
            });
        }
        match extension_lowercase(name).as_deref() {
            Some("obj") => super::obj::from_bytes(bytes, name),
            Some("gltf" | "glb") => super::gltf::from_bytes(bytes, name, None),
            _ => Err(unknown_type(name)),
        }
    }
}

/// The error for a file whose extension names no mesh type.
fn unknown_type(path: &Path) -> Error {
    Error::UnknownChoice {
        name: "mesh file type",
        value: path.display().to_string(),
        allowed: ".obj, .gltf or .glb",
    }
}
