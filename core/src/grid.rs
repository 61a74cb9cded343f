//! Cell-centre grids over the framework square: their shape ([`GridSize`]) and their values
//! ([`Grid`]). Evaluating a technique on one is [`crate::Field`]'s work.
//!
//! A grid of W×H cells over a window [x0, x1] × [y0, y1] of the square (the whole square
//! [0, π/2] × [−π/2, π/2] unless it says otherwise, see [`Window`]) samples cell centres:
//!   x_i = x0 + (i + ½) · (x1 − x0) / W,   y_j = y1 − (j + ½) · (y1 − y0) / H,
//! so row 0 is the top (largest y) and x grows to the right, as the paper's axes read.

use crate::framework::Point;
use crate::window::Window;
use crate::{Error, Result};
use std::fmt;
use std::str::FromStr;

/// The number of cells across and down, and the window of the square they cover.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct GridSize {
    /// Cells along x.
    pub width: u32,
    /// Cells along y.
    pub height: u32,
    /// The rectangle of the square the cells cover: the whole square unless a grid zooms in.
    pub window: Window,
}

impl GridSize {
    /// The largest side accepted.
    pub const MAX_SIDE: u32 = 8192;

    /// A size, checked to be 1 to [`GridSize::MAX_SIDE`] on each side.
    pub fn new(width: u32, height: u32) -> Result<Self> {
        let ok = |v: u32| (1..=Self::MAX_SIDE).contains(&v);
        if ok(width) && ok(height) {
            Ok(Self {
                width,
                height,
                window: Window::FULL,
            })
        } else {
            Err(Error::InvalidSize {
                given: format!("{width}x{height}"),
                max: Self::MAX_SIDE,
            })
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

    /// The same cells over `window`.
    pub fn with_window(self, window: Window) -> Self {
        Self { window, ..self }
    }

    /// x at the centre of column i, in f64 (what the kernels' tables start from).
    pub fn x64(self, i: u32) -> f64 {
        let w = self.window;
        w.x0 + (i as f64 + 0.5) * w.width() / self.width as f64
    }

    /// y at the centre of row j (row 0 is the top), in f64.
    pub fn y64(self, j: u32) -> f64 {
        let w = self.window;
        w.y1 - (j as f64 + 0.5) * w.height() / self.height as f64
    }

    /// x at the centre of column i.
    pub fn x(self, i: u32) -> f32 {
        self.x64(i) as f32
    }

    /// y at the centre of row j (row 0 is the top).
    pub fn y(self, j: u32) -> f32 {
        self.y64(j) as f32
    }

    /// The centre of cell (i, j).
    pub fn point(self, i: u32, j: u32) -> Point {
        Point::new(self.x(i), self.y(j))
    }

    /// The cell containing a point, if it lies in the window.
    pub fn cell_at(self, point: Point) -> Option<(u32, u32)> {
        let w = self.window;
        let u = ((f64::from(point.x) - w.x0) / w.width()) as f32;
        let v = ((w.y1 - f64::from(point.y)) / w.height()) as f32;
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
        let bad = || Error::InvalidSize {
            given: s.to_owned(),
            max: Self::MAX_SIDE,
        };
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

    /// A − B cell by cell (over the same cells), and the symmetric range m = max |A − B| (at least 1e-6) to show it
    /// over.
    ///
    /// # Panics
    /// If the grids differ in size.
    pub fn difference(&self, b: &Grid) -> (Grid, f32) {
        assert_eq!(self.size, b.size, "grids differ in size");
        let values: Vec<f32> = self
            .values
            .iter()
            .zip(&b.values)
            .map(|(x, y)| x - y)
            .collect();
        let m = values.iter().fold(0.0f32, |m, v| m.max(v.abs())).max(1e-6);
        let size = self.size;
        (Grid { size, values }, m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::PI;

    #[test]
    fn differences_are_cell_by_cell_with_their_largest_magnitude() {
        use crate::{Field, Params, Quantity, Technique};
        let size = GridSize::square(16).unwrap();
        let a = Field::new(Technique::None, Params::default(), Quantity::G).evaluate(size);
        let b = Field::new(Technique::Harsh, Params::default(), Quantity::G).evaluate(size);
        let (d, m) = a.difference(&b);
        assert_eq!(m, 1.0);
        assert!(d.values.iter().all(|v| *v == 0.0 || *v == 1.0));
        let (back, m2) = b.difference(&a);
        assert_eq!(m2, m);
        assert!(back.values.iter().zip(&d.values).all(|(x, y)| *x == -*y));
    }

    #[test]
    fn a_window_places_its_cells_inside_it() {
        let w = Window::new(1.0, 1.00001, 0.5, 0.50002).unwrap();
        let s = GridSize::new(4, 2).unwrap().with_window(w);
        assert!((s.x64(0) - (1.0 + 0.125e-5)).abs() < 1e-15);
        assert!((s.x64(3) - (1.0 + 0.875e-5)).abs() < 1e-15);
        assert!((s.y64(0) - (0.5 + 1.5e-5)).abs() < 1e-15);
        assert!((s.y64(1) - (0.5 + 0.5e-5)).abs() < 1e-15);
        assert_eq!(s.cell_at(Point::new(1.000009, 0.500001)), Some((3, 1)));
        assert_eq!(s.cell_at(Point::new(0.9, 0.5)), None);
        assert_ne!(
            s,
            GridSize::new(4, 2).unwrap(),
            "the window is part of the grid"
        );
    }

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
}
