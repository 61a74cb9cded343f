//! The tables every grid evaluation reads: per-column and per-row values. They are the
//! interface of the techniques' fast grid kernels, and user expressions read them too.
//!
//! A grid evaluation hoists all trigonometry out of the inner loop: per column it tabulates
//! cos x, sin x and the one factor k the technique asks for (1 / cos x, α², 1 / d, …); per row it
//! takes cos y and sin y; each cell then forms cos(x + y) with a few multiplies. A technique's
//! `fill_row` is that inner loop, a branch-free zip over these slices that the compiler
//! vectorises.
//!
//! cos(x + y) is formed as cos(u + v) = cos u cos v − sin u sin v with u = x − x_ref and
//! v = y + x_ref (x_ref the window's [`Window::x_ref`]): u is small in a zoomed window, so its
//! sine keeps its relative precision, and cos v is tabulated from f64 angles, so the difference
//! stays exact near the horizon x + y = π/2 at any zoom (where cos x cos y − sin x sin y
//! cancels to an f32 ulp of 1). For the whole square x_ref = 0: u = x, v = y.
//!
//! [`Window::x_ref`]: crate::window::Window::x_ref

use crate::grid::GridSize;

/// Per-column tables for one evaluation: cos x, sin x, the technique's hoisted factor k, and
/// cos u, sin u of u = x − x_ref for cos(x + y).
pub struct Columns {
    /// cos x of each column's centre.
    pub cos_x: Vec<f32>,
    /// sin x of each column's centre.
    pub sin_x: Vec<f32>,
    /// The technique's per-column factor (see [`crate::techniques::Spec::column`]).
    pub k: Vec<f32>,
    /// cos u, u = x − x_ref (see the [module notes](self)).
    pub cos_u: Vec<f32>,
    /// sin u.
    pub sin_u: Vec<f32>,
}

impl Columns {
    /// The tables of a grid's columns, with `factor(cos x, sin x)` as k.
    pub fn new(size: GridSize, factor: impl Fn(f32, f32) -> f32) -> Self {
        let n = size.width as usize;
        let x_ref = size.window.x_ref();
        let mut cols = Self {
            cos_x: Vec::with_capacity(n),
            sin_x: Vec::with_capacity(n),
            k: Vec::with_capacity(n),
            cos_u: Vec::with_capacity(n),
            sin_u: Vec::with_capacity(n),
        };
        let full = size.window.is_full();
        for i in 0..size.width {
            let x = size.x64(i);
            // The whole square keeps the f32 tables it always had (u = x); a window takes its
            // trigonometry in f64.
            let (s, c, su, cu) = if full {
                let (s, c) = size.x(i).sin_cos();
                (s, c, s, c)
            } else {
                let (su, cu) = (x - x_ref).sin_cos();
                (x.sin() as f32, x.cos() as f32, su as f32, cu as f32)
            };
            cols.cos_x.push(c);
            cols.sin_x.push(s);
            cols.k.push(factor(c, s));
            cols.cos_u.push(cu);
            cols.sin_u.push(su);
        }
        cols
    }
}

/// Per-row values: cos y and sin y, and cos v, sin v of v = y + x_ref for cos(x + y).
#[derive(Clone, Copy, Debug)]
pub struct Row {
    /// cos y of the row's centre.
    pub cos_y: f32,
    /// sin y of the row's centre.
    pub sin_y: f32,
    /// cos v, v = y + x_ref.
    pub cos_v: f32,
    /// sin v.
    pub sin_v: f32,
}

impl Row {
    /// The values of row j of a grid.
    pub fn new(size: GridSize, j: u32) -> Self {
        if size.window.is_full() {
            let (sin_y, cos_y) = size.y(j).sin_cos();
            return Self {
                cos_y,
                sin_y,
                cos_v: cos_y,
                sin_v: sin_y,
            };
        }
        let y = size.y64(j);
        let (sv, cv) = (y + size.window.x_ref()).sin_cos();
        Self {
            cos_y: y.cos() as f32,
            sin_y: y.sin() as f32,
            cos_v: cv as f32,
            sin_v: sv as f32,
        }
    }

    /// cos(x + y) of the column with tables `cos_u`, `sin_u`.
    #[inline(always)]
    pub fn cos_xy(&self, cos_u: f32, sin_u: f32) -> f32 {
        cos_u * self.cos_v - sin_u * self.sin_v
    }

    /// sin(x + y) of the column with tables `cos_u`, `sin_u`.
    #[inline(always)]
    pub fn sin_xy(&self, cos_u: f32, sin_u: f32) -> f32 {
        sin_u * self.cos_v + cos_u * self.sin_v
    }
}
