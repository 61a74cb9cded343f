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

/// Writes several grids of one size as CSV columns: header `x,y,<name>…`, one row per cell.
/// Atomic.
///
/// # Panics
/// If the grids differ in size or `columns` is empty.
pub fn write_csv_columns(path: &Path, columns: &[(&str, &Grid)]) -> Result<()> {
    let size = columns.first().expect("at least one column").1.size;
    assert!(
        columns.iter().all(|(_, g)| g.size == size),
        "grids differ in size"
    );
    write_atomic(path, |file| {
        let mut out = BufWriter::new(file);
        let names: Vec<&str> = columns.iter().map(|(n, _)| *n).collect();
        writeln!(out, "x,y,{}", names.join(","))?;
        for j in 0..size.height {
            let y = size.y(j);
            for i in 0..size.width {
                write!(out, "{},{y}", size.x(i))?;
                for (_, g) in columns {
                    write!(out, ",{}", g.at(i, j))?;
                }
                writeln!(out)?;
            }
        }
        out.flush()
    })
}
