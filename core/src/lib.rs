#![doc = include_str!("../README.md")]

// The layers, lowest first. A module imports only from the groups above its own, never from
// its group or below, so no two modules depend on each other (`tests/suite/layers.rs` checks it).
// Foundations: nothing from the crate.
pub mod expr_error;
pub mod framework;
pub mod raster;
#[cfg(test)]
mod test_rng;
pub mod text;
pub mod ticks;
// The framework's cosines of many rows at once.
pub mod batch;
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
// What a front end was given, checked: parameters and a user technique.
pub mod given;
pub mod given_maps;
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
