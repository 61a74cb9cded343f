//! A small CPU shader for the sphere preview: what each terminator does to a real surface, the
//! way the talk's Figure 3 shows it, with every pixel traceable to its point (x, y).

pub mod bump_field;
pub mod changes;
pub mod channels;
pub mod close_up;
pub mod colour_texture;
pub mod density;
pub mod light;
pub mod low_poly;
pub mod material;
pub mod normal_map;
pub mod preview;
mod raw;
pub mod srgb;
pub mod surface;
pub mod tangent_frame;

pub use light::Light;
pub use material::Material;
pub use normal_map::{MapKind, NormalMap, YConvention};
pub use preview::{Geometry, Scene};
pub use surface::{Surface, SurfaceKind, SurfaceMap};
