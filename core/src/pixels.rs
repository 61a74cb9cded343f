//! A field's heatmap as pixels, evaluated and coloured row by row.
//!
//! A built-in's row is evaluated into a scratch row of one row's values and coloured from it
//! at once, while both are in cache, so a heatmap is one pass over its pixels rather than a
//! grid of values written out and read back. A user expression or a renderer's cell-by-cell
//! code (which evaluate whole grids) is evaluated first and coloured after, on the same
//! threads.
//!
//! The window's textures use [`rgba`] (egui's `Color32` layout) and the PNG export [`rgb`]:
//! the same values and the same table, so the two show the same colours.

use crate::colormap::Lut;
use crate::expr::Clamped;
use crate::field::Field;
use crate::grid::GridSize;
use rayon::prelude::*;

/// Evaluates `field` on `size` and colours it through `lut` into RGBA pixels, row 0 on top,
/// alpha 255. Returns the cells a user expression needed clamped into [0, 1].
///
/// # Panics
/// If `out.len() != size.cells()`.
pub fn rgba(
    field: &Field,
    size: GridSize,
    lut: &Lut,
    out: &mut [[u8; 4]],
    parallel: bool,
) -> Clamped {
    assert_eq!(out.len(), size.cells(), "pixels do not match the grid size");
    by_rows(field, size, out, 1, parallel, |values, px| {
        lut.colorize_rgba(values, px);
    })
}

/// Evaluates `field` on `size` and colours it through `lut` into packed RGB bytes, row 0 on
/// top (three bytes a cell). Returns the cells a user expression needed clamped into [0, 1].
///
/// # Panics
/// If `out.len() != 3 · size.cells()`.
pub fn rgb(field: &Field, size: GridSize, lut: &Lut, out: &mut [u8], parallel: bool) -> Clamped {
    assert_eq!(
        out.len(),
        3 * size.cells(),
        "bytes do not match the grid size"
    );
    by_rows(field, size, out, 3, parallel, |values, px| {
        lut.colorize_into(values, px);
    })
}

/// The field's image as an 8-bit RGB image through `lut`, evaluated on both cores.
pub fn rgb_image(field: &Field, size: GridSize, lut: &Lut) -> (image::RgbImage, Clamped) {
    let mut bytes = vec![0u8; 3 * size.cells()];
    let clamped = rgb(field, size, lut, &mut bytes, true);
    let image =
        image::RgbImage::from_raw(size.width, size.height, bytes).expect("three bytes a cell");
    (image, clamped)
}

/// Fills `out`, `per_cell` elements a cell, a row at a time: `colour(values, pixels)` turns a
/// row of values into that row's pixels.
fn by_rows<P: Send>(
    field: &Field,
    size: GridSize,
    out: &mut [P],
    per_cell: usize,
    parallel: bool,
    colour: impl Fn(&[f32], &mut [P]) + Sync,
) -> Clamped {
    let width = size.width as usize;
    let row_len = width * per_cell;
    if let Some(rows) = field.rows(size) {
        let fill = |scratch: &mut Vec<f32>, (j, px): (usize, &mut [P])| {
            rows.fill(j as u32, scratch);
            colour(scratch, px);
        };
        if parallel {
            out.par_chunks_mut(row_len)
                .enumerate()
                .for_each_init(|| vec![0.0; width], fill);
        } else {
            let mut scratch = vec![0.0; width];
            out.chunks_mut(row_len)
                .enumerate()
                .for_each(|row| fill(&mut scratch, row));
        }
        return Clamped::default();
    }
    let mut values = vec![0.0; size.cells()];
    let clamped = field.evaluate_into(size, &mut values, parallel);
    if parallel {
        out.par_chunks_mut(row_len)
            .zip(values.par_chunks(width))
            .for_each(|(px, v)| colour(v, px));
    } else {
        for (px, v) in out.chunks_mut(row_len).zip(values.chunks(width)) {
            colour(v, px);
        }
    }
    clamped
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colormap::Colormap;
    use crate::params::{Params, Quantity};
    use crate::renderer::Renderer;
    use crate::technique::Technique;
    use crate::window::Window;

    /// Row by row, in parallel or not, the pixels are the colours of the evaluated grid, for
    /// built-ins, a renderer's own code and a zoomed window.
    #[test]
    fn pixels_are_the_colours_of_the_grid() {
        let lut = Colormap::Inferno.lut();
        let window = Window::new(1.0, 1.001, 0.57, 0.571).unwrap();
        let sizes = [
            GridSize::new(37, 19).unwrap(),
            GridSize::new(64, 64).unwrap().with_window(window),
        ];
        let moonray = Params {
            renderer: Renderer::MoonRay,
            ..Params::default()
        };
        for size in sizes {
            for p in [Params::default(), moonray] {
                for t in Technique::ALL {
                    for q in Quantity::ALL {
                        let field = Field::new(t, p, q);
                        let grid = field.evaluate(size);
                        let want = lut.colorize(&grid);
                        for parallel in [true, false] {
                            let mut bytes = vec![0u8; 3 * size.cells()];
                            rgb(&field, size, lut, &mut bytes, parallel);
                            assert_eq!(bytes, want.as_raw().as_slice(), "{t} {q} {p:?}");
                            let mut px = vec![[0u8; 4]; size.cells()];
                            rgba(&field, size, lut, &mut px, parallel);
                            let rgb_of: Vec<u8> =
                                px.iter().flat_map(|p| [p[0], p[1], p[2]]).collect();
                            assert_eq!(rgb_of, bytes, "{t} {q}");
                            assert!(px.iter().all(|p| p[3] == 255));
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_user_expression_is_coloured_and_counted() {
        let t = crate::expr::UserTechnique::new("over", "2 * ng_wi", Vec::new(), "").unwrap();
        let field = Field::new(crate::UserRef::new(t), Params::default(), Quantity::G);
        let size = GridSize::square(16).unwrap();
        let lut = Colormap::Greys.lut();
        let mut px = vec![[0u8; 4]; size.cells()];
        let clamped = rgba(&field, size, lut, &mut px, true);
        assert!(clamped.out_of_range > 0, "2 · Ng·ωi exceeds 1 somewhere");
        let want = lut.colorize(&field.evaluate(size));
        let got: Vec<u8> = px.iter().flat_map(|p| [p[0], p[1], p[2]]).collect();
        assert_eq!(got, want.as_raw().as_slice());
    }
}
