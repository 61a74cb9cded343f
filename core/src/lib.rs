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

// The layers, lowest first. A module imports only from the groups above its own, never from
// its group or below, so no two modules depend on each other (`tests/layers.rs` checks it).
// Foundations: nothing from the crate.
pub mod expr_error;
pub mod framework;
pub mod raster;
#[cfg(test)]
mod test_rng;
pub mod text;
pub mod ticks;
// Figures as marks, drawn as pixels, SVG or PDF.
pub mod canvas;
// The error type, and the dot products profiles read.
pub mod dots;
pub mod error;
// Bounded reads, memory and threads asked for first, renderer ids, windows of the square.
pub mod memory;
pub mod profile;
pub mod read;
pub mod window;
// Grids of the square and the parameters.
pub mod grid;
pub mod params;
// The kernels' tables and the colour maps.
pub mod colormap;
pub mod tables;
// User expressions.
pub mod expr;
// Code bodies for snippets.
pub mod ir;
// One file per technique.
pub mod techniques;
// The registry.
pub mod technique;
// Renderer profiles.
pub mod renderer;
// The panel list, and a built-in or user technique under a profile.
pub mod panels;
pub mod technique_ref;
// Whole grids, the preview's shading, snippets and `eval`.
pub mod eval;
pub mod field;
pub mod shading;
pub mod snippet;
// A field's pixels, evaluated and coloured row by row.
pub mod pixels;
// Metrics over grids, and meshes.
pub mod mesh;
pub mod metrics;
// The talk's claims, checked with the metrics, and the lesson's numbers.
pub mod claims;
pub mod lesson;
// Files: images, CSV, EXR, figures.
pub mod export;
// The classroom handout: a lesson page and its figures.
pub mod handout;

pub use colormap::{Colormap, Lut};
pub use error::{Error, Result};
pub use expr::UserTechnique;
pub use field::Field;
pub use framework::{Cosines, Frame, Point};
pub use glam::Vec3;
pub use grid::{Grid, GridSize};
pub use panels::{panels, panels_under};
pub use params::{Params, Preset, Quantity};
pub use shading::{
    Geometry, Light, MapKind, Material, NormalMap, Scene, Surface, SurfaceKind, SurfaceMap,
    YConvention,
};
pub use technique::Technique;
pub use technique_ref::{TechniqueRef, UserRef};
pub use techniques::{Spec, Uses};
pub use window::Window;
