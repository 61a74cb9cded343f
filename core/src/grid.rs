//! Cell-centre grids over the framework square, and their fast evaluation.
//!
//! A grid of W×H cells samples cell centres:
//!   x_i = (i + ½) · (π/2) / W,   y_j = π/2 − (j + ½) · π / H,
//! so row 0 is the top (largest y) and x grows to the right, as the paper's axes read.
//!
//! Evaluation hoists all trigonometry out of the inner loop: per column it tabulates cos x, sin x
//! and the one factor the technique needs (1 / cos x, α², 1 / d, …); per row it takes cos y and
//! sin y; each cell then forms cos(x + y) = cos x cos y − sin x sin y with a few multiplies. The
//! inner loops are branch-free zips over slices, which the compiler vectorises, and rows are
//! spread over threads with rayon.

use crate::expr::Clamped;
use crate::framework::{Point, X_MAX, Y_MAX};
use crate::params::{Params, Quantity};
use crate::technique::Technique;
use crate::technique_ref::TechniqueRef;
use crate::techniques::{
    chiang, dreamworks, estevez, estevez_smooth, harsh, none, schussler, shading_offset, sine,
};
use crate::{Error, Result};
use rayon::prelude::*;
use std::f32::consts::PI;
use std::fmt;
use std::str::FromStr;

/// The number of cells across and down.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct GridSize {
    /// Cells along x.
    pub width: u32,
    /// Cells along y.
    pub height: u32,
}

impl GridSize {
    /// The largest side accepted.
    pub const MAX_SIDE: u32 = 8192;

    /// A size, checked to be 1 to [`GridSize::MAX_SIDE`] on each side.
    pub fn new(width: u32, height: u32) -> Result<Self> {
        let ok = |v: u32| (1..=Self::MAX_SIDE).contains(&v);
        if ok(width) && ok(height) {
            Ok(Self { width, height })
        } else {
            Err(Error::InvalidSize(format!("{width}x{height}")))
        }
    }

    /// A square size.
    pub fn square(side: u32) -> Result<Self> {
        Self::new(side, side)
    }

    /// The number of cells.
    pub fn cells(self) -> usize {
        self.width as usize * self.height as usize
    }

    /// x at the centre of column i.
    pub fn x(self, i: u32) -> f32 {
        ((i as f64 + 0.5) * (X_MAX as f64) / self.width as f64) as f32
    }

    /// y at the centre of row j (row 0 is the top).
    pub fn y(self, j: u32) -> f32 {
        (Y_MAX as f64 - (j as f64 + 0.5) * std::f64::consts::PI / self.height as f64) as f32
    }

    /// The centre of cell (i, j).
    pub fn point(self, i: u32, j: u32) -> Point {
        Point::new(self.x(i), self.y(j))
    }

    /// The cell containing a point, if it lies in the square.
    pub fn cell_at(self, point: Point) -> Option<(u32, u32)> {
        let u = point.x / X_MAX;
        let v = (Y_MAX - point.y) / PI;
        if !(0.0..=1.0).contains(&u) || !(0.0..=1.0).contains(&v) {
            return None;
        }
        let i = ((u * self.width as f32) as u32).min(self.width - 1);
        let j = ((v * self.height as f32) as u32).min(self.height - 1);
        Some((i, j))
    }
}

impl FromStr for GridSize {
    type Err = Error;

    /// Parses `WxH` (also `W×H` or `W*H`) or a single `N` for a square.
    fn from_str(s: &str) -> Result<Self> {
        let bad = || Error::InvalidSize(s.to_owned());
        let text = s.trim().to_ascii_lowercase();
        let parts: Vec<&str> = text.split(['x', '×', '*']).collect();
        let side = |p: &str| p.trim().parse::<u32>().map_err(|_| bad());
        let (w, h) = match parts.as_slice() {
            [n] => (side(n)?, side(n)?),
            [w, h] => (side(w)?, side(h)?),
            _ => return Err(bad()),
        };
        Self::new(w, h).map_err(|_| bad())
    }
}

impl fmt::Display for GridSize {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}x{}", self.width, self.height)
    }
}

/// Per-column tables for one evaluation: cos x, sin x and the technique's hoisted factor k.
pub(crate) struct Columns {
    pub cos_x: Vec<f32>,
    pub sin_x: Vec<f32>,
    pub k: Vec<f32>,
}

/// Per-row values: cos y and sin y.
#[derive(Clone, Copy)]
pub(crate) struct Row {
    pub cos_y: f32,
    pub sin_y: f32,
}

/// Everything that decides a grid's values.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    /// The technique: a built-in or a user expression with its parameter values.
    pub technique: TechniqueRef,
    /// Its parameters.
    pub params: Params,
    /// G or G · cos y.
    pub quantity: Quantity,
}

impl Field {
    /// A field of the quantity for `technique` (a [`Technique`] or a [`TechniqueRef`]).
    pub fn new(technique: impl Into<TechniqueRef>, params: Params, quantity: Quantity) -> Self {
        Self {
            technique: technique.into(),
            params,
            quantity,
        }
    }

    fn columns(technique: Technique, params: &Params, size: GridSize) -> Columns {
        let factor = match technique {
            Technique::None => none::column,
            Technique::Harsh => harsh::column,
            Technique::Estevez => estevez::column,
            Technique::Chiang => chiang::column,
            Technique::DreamWorks => dreamworks::column,
            Technique::Sine => sine::column,
            Technique::Schussler => schussler::column,
            Technique::ShadingOffset => shading_offset::column,
            Technique::EstevezSmooth => estevez_smooth::column,
        };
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
            k.push(factor(c, s, params));
        }
        Columns { cos_x, sin_x, k }
    }

    fn fill_row(&self, t: Technique, out: &mut [f32], cols: &Columns, size: GridSize, j: u32) {
        let (sin_y, cos_y) = size.y(j).sin_cos();
        let row = Row { cos_y, sin_y };
        let p = &self.params;
        match t {
            Technique::None => none::fill_row(out, cols, row),
            Technique::Harsh => harsh::fill_row(out, cols, row),
            Technique::Estevez => estevez::fill_row(out, cols, row),
            Technique::Chiang => chiang::fill_row(out, cols, row, p.smoothing),
            Technique::DreamWorks => dreamworks::fill_row(out, cols, row),
            Technique::Sine => sine::fill_row(out, cols, row, p.smoothing),
            Technique::Schussler => schussler::fill_row(out, cols, row),
            Technique::ShadingOffset => shading_offset::fill_row(out, cols, row, p),
            Technique::EstevezSmooth => estevez_smooth::fill_row(out, cols, row),
        }
        if self.quantity == Quantity::Shaded {
            let cos_y = cos_y.clamp(0.0, 1.0);
            out.iter_mut().for_each(|v| *v *= cos_y);
        }
    }

    /// Evaluates the field on a grid, spreading rows over rayon's threads.
    pub fn evaluate(&self, size: GridSize) -> Grid {
        let mut values = vec![0.0; size.cells()];
        self.evaluate_into(size, &mut values, true);
        Grid { size, values }
    }

    /// Evaluates the field on a grid on the calling thread alone.
    pub fn evaluate_serial(&self, size: GridSize) -> Grid {
        let mut values = vec![0.0; size.cells()];
        self.evaluate_into(size, &mut values, false);
        Grid { size, values }
    }

    /// Evaluates on a grid, also returning how many cells a user expression produced NaN,
    /// infinite or outside [0, 1] before they were clamped (none for a built-in).
    pub fn evaluate_counted(&self, size: GridSize) -> (Grid, Clamped) {
        let mut values = vec![0.0; size.cells()];
        let clamped = self.evaluate_into(size, &mut values, true);
        (Grid { size, values }, clamped)
    }

    /// Evaluates into a caller's buffer of `size.cells()` values (row-major, row 0 on top) and
    /// returns the cells clamped into [0, 1] (only a user expression can need that).
    ///
    /// # Panics
    /// If `out.len() != size.cells()`.
    pub fn evaluate_into(&self, size: GridSize, out: &mut [f32], parallel: bool) -> Clamped {
        assert_eq!(
            out.len(),
            size.cells(),
            "buffer does not match the grid size"
        );
        let t = match &self.technique {
            TechniqueRef::Builtin(t) => *t,
            TechniqueRef::User(u) => {
                return u.technique.evaluate_into(
                    size,
                    out,
                    &self.params,
                    &u.values,
                    self.quantity,
                    parallel,
                );
            }
        };
        let cols = Self::columns(t, &self.params, size);
        let width = size.width as usize;
        if parallel {
            out.par_chunks_mut(width)
                .enumerate()
                .for_each(|(j, row)| self.fill_row(t, row, &cols, size, j as u32));
        } else {
            for (j, row) in out.chunks_mut(width).enumerate() {
                self.fill_row(t, row, &cols, size, j as u32);
            }
        }
        Clamped::default()
    }
}

/// Values of a field at the cell centres of a grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// The grid's size.
    pub size: GridSize,
    /// Row-major values, row 0 on top; `values[j * width + i]` is cell (i, j).
    pub values: Vec<f32>,
}

impl Grid {
    /// The value of cell (i, j).
    pub fn at(&self, i: u32, j: u32) -> f32 {
        self.values[j as usize * self.size.width as usize + i as usize]
    }

    /// Iterates over (x, y, value) in row-major order.
    pub fn cells(&self) -> impl Iterator<Item = (f32, f32, f32)> + '_ {
        let size = self.size;
        (0..size.height)
            .flat_map(move |j| (0..size.width).map(move |i| (size.x(i), size.y(j), self.at(i, j))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framework::{Cosines, Point};

    #[test]
    fn cell_centres_follow_the_convention() {
        let s = GridSize::new(4, 2).unwrap();
        // x_i = (i + ½)(π/2)/4: π/16, 3π/16, …; y_j = π/2 − (j + ½)π/2: π/4, −π/4.
        assert!((s.x(0) - PI / 16.0).abs() < 1e-7);
        assert!((s.x(3) - 7.0 * PI / 16.0).abs() < 1e-7);
        assert!((s.y(0) - PI / 4.0).abs() < 1e-7);
        assert!((s.y(1) + PI / 4.0).abs() < 1e-7);
        assert_eq!(s.cell_at(Point::new(0.01, 1.5)), Some((0, 0)));
        assert_eq!(s.cell_at(Point::new(1.5, -1.5)), Some((3, 1)));
        assert_eq!(s.cell_at(Point::new(-0.1, 0.0)), None);
    }

    #[test]
    fn sizes_parse_and_reject() {
        assert_eq!(
            "512x256".parse::<GridSize>().unwrap(),
            GridSize::new(512, 256).unwrap()
        );
        assert_eq!(
            "64".parse::<GridSize>().unwrap(),
            GridSize::square(64).unwrap()
        );
        assert_eq!(
            " 3×4 ".parse::<GridSize>().unwrap(),
            GridSize::new(3, 4).unwrap()
        );
        for bad in [
            "0x5", "5x0", "8193x1", "x", "", "ax3", "-1x4", "1x2x3", "1.5x2",
        ] {
            let err = bad.parse::<GridSize>().unwrap_err().to_string();
            assert!(
                err.contains(&format!("'{bad}'")) && err.contains("8192"),
                "{err}"
            );
        }
    }

    #[test]
    fn top_row_is_largest_y() {
        // In the top row y ≈ π/2, so at large x harsh is 0; in the bottom row y ≈ −π/2, lit.
        let f = Field::new(Technique::Harsh, Params::default(), Quantity::G);
        let g = f.evaluate(GridSize::square(8).unwrap());
        assert_eq!(g.at(7, 0), 0.0);
        assert_eq!(g.at(7, 7), 1.0);
    }

    /// Every cell of the fast grid equals the scalar planar form at the cell centre.
    #[test]
    fn grid_matches_scalar_form_everywhere() {
        let sizes = [
            GridSize::new(37, 53).unwrap(),
            GridSize::new(64, 128).unwrap(),
        ];
        let variants = [
            Params::default(),
            Params {
                smoothing: false,
                clamp_alpha2: false,
                alpha: 0.2,
                delta: 0.3,
                offset: 1.0,
            },
            Params {
                alpha: 0.0,
                delta: 0.0,
                ..Params::default()
            },
        ];
        for size in sizes {
            for p in variants {
                for t in Technique::ALL {
                    for q in Quantity::ALL {
                        let field = Field::new(t, p, q);
                        let (par, ser) = (field.evaluate(size), field.evaluate_serial(size));
                        assert_eq!(par, ser);
                        for j in 0..size.height {
                            for i in 0..size.width {
                                let pt = size.point(i, j);
                                let want = t.value_planar(q, pt, &p);
                                let got = par.at(i, j);
                                // The harsh cut may flip in cells that sit on the horizon.
                                let on_horizon = Cosines::planar(pt).cos_xy.abs() < 1e-5;
                                let tol = if t == Technique::Estevez && !p.clamp_alpha2 {
                                    1e-3
                                } else {
                                    2e-5
                                };
                                assert!(
                                    (got - want).abs() <= tol || on_horizon,
                                    "{t} {q} {p:?} at ({i},{j}) = {pt:?}: grid {got}, scalar {want}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}
