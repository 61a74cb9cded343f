//! The interface of the techniques' fast grid kernels: per-column tables and per-row values.
//!
//! A grid evaluation hoists all trigonometry out of the inner loop: per column it tabulates
//! cos x, sin x and the one factor k the technique asks for (1 / cos x, α², 1 / d, …); per row it
//! takes cos y and sin y; each cell then forms cos(x + y) = cos x cos y − sin x sin y with a few
//! multiplies. A technique's `fill_row` is that inner loop, a branch-free zip over these slices
//! that the compiler vectorises.

use crate::grid::GridSize;

/// Per-column tables for one evaluation: cos x, sin x and the technique's hoisted factor k.
pub struct Columns {
    /// cos x of each column's centre.
    pub cos_x: Vec<f32>,
    /// sin x of each column's centre.
    pub sin_x: Vec<f32>,
    /// The technique's per-column factor (see [`crate::techniques::Spec::column`]).
    pub k: Vec<f32>,
}

impl Columns {
    /// The tables of a grid's columns, with `factor(cos x, sin x)` as k.
    pub fn new(size: GridSize, factor: impl Fn(f32, f32) -> f32) -> Self {
        let n = size.width as usize;
        let (mut cos_x, mut sin_x, mut k) = (
            Vec::with_capacity(n),
            Vec::with_capacity(n),
            Vec::with_capacity(n),
        );
        for i in 0..size.width {
            let (s, c) = size.x(i).sin_cos();
            cos_x.push(c);
            sin_x.push(s);
            k.push(factor(c, s));
        }
        Self { cos_x, sin_x, k }
    }
}

/// Per-row values: cos y and sin y.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    /// cos y of the row's centre.
    pub cos_y: f32,
    /// sin y of the row's centre.
    pub sin_y: f32,
}

impl Row {
    /// The values of row j of a grid.
    pub fn new(size: GridSize, j: u32) -> Self {
        let (sin_y, cos_y) = size.y(j).sin_cos();
        Self { cos_y, sin_y }
    }
}
