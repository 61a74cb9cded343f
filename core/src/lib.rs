//! # terminator-core
//!
//! The UI-free heart of terminator-explorer: shadow-terminator techniques in the planar framework
//! of Deshmukh & Green 2020 and in vector form, fast cell-centre grids, colour maps, atomic
//! PNG/CSV/EXR export including the Figure 1 montage, and a CPU-shaded sphere preview.
//!
//! ```
//! use terminator_core::{Field, GridSize, Params, Point, Quantity, Technique};
//!
//! let p = Params::default(); // the talk's snippet: α = 0.05, δ = 0.1
//! // Planar form: x = ∠(Ns, Ng), y = signed ∠(Ns, ωi).
//! let g = Technique::DreamWorks.g_planar(Point::new(1.0, 0.5), &p);
//! assert!((0.0..=1.0).contains(&g));
//! // A whole heatmap, 512 × 512 cell centres.
//! let grid = Field::new(Technique::Chiang, p, Quantity::G).evaluate(GridSize::square(512).unwrap());
//! assert_eq!(grid.values.len(), 512 * 512);
//! ```

// The layers, lowest first; each module imports only from those above it in this list.
pub mod colormap;
pub mod error;
pub mod eval;
pub mod export;
pub mod expr;
pub mod field;
pub mod framework;
pub mod grid;
pub mod ir;
pub mod mesh;
pub mod metrics;
pub mod panels;
pub mod params;
pub mod raster;
pub mod read;
pub mod renderer;
pub mod shading;
pub mod snippet;
pub mod tables;
pub mod technique;
pub mod technique_ref;
pub mod techniques;
#[cfg(test)]
mod test_rng;
pub mod text;
pub mod ticks;
pub mod window;

pub use colormap::{Colormap, Lut};
pub use error::{Error, Result};
pub use expr::UserTechnique;
pub use field::Field;
pub use framework::{Cosines, Frame, Point};
pub use glam::Vec3;
pub use grid::{Grid, GridSize};
pub use panels::panels;
pub use params::{Params, Preset, Quantity};
pub use shading::{
    Geometry, Light, MapKind, Material, NormalMap, Scene, Surface, SurfaceKind, SurfaceMap,
    YConvention,
};
pub use technique::Technique;
pub use technique_ref::{TechniqueRef, UserRef};
pub use techniques::{Spec, Uses};
pub use window::Window;
