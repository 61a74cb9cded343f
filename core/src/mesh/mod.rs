//! The user's own meshes: OBJ and glTF 2.0 loaded into one [`Mesh`], a BVH over its
//! triangles, an orbit camera, shadow rays cast as production renderers cast them, the
//! geometry offset of Hanika 2021, and the framework's techniques on every hit, with Ng the
//! facet normal and Ns the interpolated (and mapped) normal.

pub mod bvh;
pub mod camera;
pub mod channels;
pub mod fault;
pub mod gltf;
pub(crate) mod grid_lists;
pub mod lamp;
pub mod light_bins;
pub mod linked;
mod load;
pub mod obj;
pub mod offset;
pub mod render;
pub mod screen_bins;
pub mod shapes;
pub mod smooth_normals;
pub mod stage;
pub mod staging;
pub mod tangents;
pub mod triangle_mesh;

pub use camera::Orbit;
pub use triangle_mesh::{MAX_MESH_FILE, MAX_TRIANGLES, Mesh, MeshTexture};
