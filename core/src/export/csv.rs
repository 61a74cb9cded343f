//! CSV: a header `x,y,<quantity>` and one row per cell, x and y in radians.

use super::atomic::write_atomic;
use crate::Result;
use crate::grid::Grid;
use crate::params::Quantity;
use std::io::{BufWriter, Write};
use std::path::Path;

/// Writes a grid as CSV in row-major order (top row first). Values are printed with the
/// shortest decimal form that reads back to the same f32. Atomic.
pub fn write_csv(path: &Path, grid: &Grid, quantity: Quantity) -> Result<()> {
    write_atomic(path, |file| {
        let mut out = BufWriter::new(file);
        writeln!(out, "x,y,{}", quantity.id())?;
        for (x, y, v) in grid.cells() {
            writeln!(out, "{x},{y},{v}")?;
        }
        out.flush()
    })
}
