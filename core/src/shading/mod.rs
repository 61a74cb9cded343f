//! A small CPU shader for the sphere preview: what each terminator does to a real surface, the
//! way the talk's Figure 3 shows it, with every pixel traceable to its point (x, y).

pub mod light;
pub mod material;
pub mod preview;
pub mod srgb;
pub mod surface;

pub use light::Light;
pub use material::Material;
pub use preview::{Geometry, Scene};
pub use surface::{Surface, SurfaceKind};
