//! CSV: a header `x,y,<quantity>` and one row per cell, x and y in radians: the shortest text
//! of their f32 over the whole square, of their f64 in a zoomed window (whose cells an f32
//! could not tell apart).

use super::Output;
use crate::Result;
use crate::grid::Grid;
use crate::params::Quantity;
use std::io::{BufWriter, Write};

/// Writes a grid as CSV in row-major order (top row first). Values are printed with the
/// shortest decimal form that reads back to the same f32. Atomic.
pub fn write_csv(out: &mut Output<'_>, grid: &Grid, quantity: Quantity) -> Result<()> {
    out.write(|file| {
        let mut out = BufWriter::new(file);
        writeln!(out, "x,y,{}", quantity.id())?;
        let size = grid.size;
        for j in 0..size.height {
            let y = coordinate(size, size.y64(j));
            for i in 0..size.width {
                let x = coordinate(size, size.x64(i));
                writeln!(out, "{x},{y},{}", grid.at(i, j))?;
            }
        }
        out.flush()
    })
}

/// A cell centre's coordinate as text: its f32 over the whole square, its f64 in a window.
fn coordinate(size: crate::GridSize, v: f64) -> String {
    if size.window.is_full() {
        (v as f32).to_string()
    } else {
        v.to_string()
    }
}

/// A header field as RFC 4180 writes it: quoted (with quotes doubled) when it holds a comma, a
/// quote or a line break, as a user technique's name may.
fn quoted(name: &str) -> String {
    if name.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", name.replace('"', "\"\""))
    } else {
        name.to_owned()
    }
}

/// Writes several grids of one size as CSV columns: header `x,y,<name>…`, one row per cell.
/// Atomic.
///
/// # Panics
/// If the grids differ in size or `columns` is empty.
pub fn write_csv_columns(out: &mut Output<'_>, columns: &[(&str, &Grid)]) -> Result<()> {
    let size = columns.first().expect("at least one column").1.size;
    assert!(
        columns.iter().all(|(_, g)| g.size == size),
        "grids differ in size"
    );
    out.write(|file| {
        let mut out = BufWriter::new(file);
        let names: Vec<String> = columns.iter().map(|(n, _)| quoted(n)).collect();
        writeln!(out, "x,y,{}", names.join(","))?;
        for j in 0..size.height {
            let y = coordinate(size, size.y64(j));
            for i in 0..size.width {
                write!(out, "{},{y}", coordinate(size, size.x64(i)))?;
                for (_, g) in columns {
                    write!(out, ",{}", g.at(i, j))?;
                }
                writeln!(out)?;
            }
        }
        out.flush()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_fields_are_quoted_when_they_must_be() {
        assert_eq!(quoted("dreamworks"), "dreamworks");
        assert_eq!(quoted("mine, v2"), "\"mine, v2\"");
        assert_eq!(quoted("the \"soft\" one"), "\"the \"\"soft\"\" one\"");
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("c.csv");
        let grid = crate::Field::new(crate::Technique::Harsh, Default::default(), Quantity::G)
            .evaluate(crate::GridSize::new(2, 2).unwrap());
        write_csv_columns(
            &mut Output::File(&path),
            &[("a,b", &grid), ("harsh", &grid)],
        )
        .unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.lines().next().unwrap(), "x,y,\"a,b\",harsh");
    }
}
