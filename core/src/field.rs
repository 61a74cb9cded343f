//! Evaluating a technique over a grid: [`Field`] is everything that decides a grid's values.
//!
//! A built-in runs its own fast kernel (see [`crate::tables`]): per column the
//! tables of cos x, sin x and the technique's hoisted factor, per row cos y and sin y, and the
//! technique's branch-free inner loop; rows are spread over threads with rayon. A user
//! technique runs its compiled expression row by row (see [`crate::expr`]).

use crate::expr::Clamped;
use crate::framework::Cosines;
use crate::grid::{Grid, GridSize};
use crate::params::{Params, Quantity};
use crate::renderer::Dots;
use crate::technique::Technique;
use crate::technique_ref::TechniqueRef;
use crate::techniques::{Columns, Row, Spec};
use rayon::prelude::*;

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
    /// A field of the quantity for `technique` (a [`crate::Technique`] or a [`TechniqueRef`]).
    pub fn new(technique: impl Into<TechniqueRef>, params: Params, quantity: Quantity) -> Self {
        Self {
            technique: technique.into(),
            params,
            quantity,
        }
    }

    /// Evaluates a renderer's own code cell by cell at the cell centres (a renderer's term has
    /// no grid kernel): the planar form of [`TechniqueRef::value_planar`]; in a zoomed window its
    /// dot products are taken in f64 from the centres' f64 angles, so that it stays exact.
    fn evaluate_cells(&self, t: Technique, size: GridSize, out: &mut [f32], parallel: bool) {
        let (p, q) = (&self.params, self.quantity);
        let full = size.window.is_full();
        let row = |(j, row): (usize, &mut [f32])| {
            let y = size.y64(j as u32);
            let cos_y = (y.cos() as f32).clamp(0.0, 1.0);
            for (i, v) in row.iter_mut().enumerate() {
                *v = if full {
                    let point = size.point(i as u32, j as u32);
                    let g = p.renderer.g(t, Dots::planar(point.clamped()), p);
                    q.apply(g.unwrap_or(0.0), Cosines::planar(point).cos_y)
                } else {
                    let d = Dots::planar64(size.x64(i as u32), y);
                    q.apply(p.renderer.g(t, d, p).unwrap_or(0.0), cos_y)
                };
            }
        };
        let width = size.width as usize;
        if parallel {
            out.par_chunks_mut(width).enumerate().for_each(row);
        } else {
            out.chunks_mut(width).enumerate().for_each(row);
        }
    }

    /// Fills row j with the built-in's kernel, then applies the quantity.
    fn fill_row(&self, spec: &dyn Spec, out: &mut [f32], cols: &Columns, size: GridSize, j: u32) {
        let row = Row::new(size, j);
        spec.fill_row(out, cols, row, &self.params);
        if self.quantity == Quantity::Shaded {
            let cos_y = row.cos_y.clamp(0.0, 1.0);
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
        if let Some(rows) = self.rows(size) {
            let width = size.width as usize;
            if parallel {
                out.par_chunks_mut(width)
                    .enumerate()
                    .for_each(|(j, row)| rows.fill(j as u32, row));
            } else {
                for (j, row) in out.chunks_mut(width).enumerate() {
                    rows.fill(j as u32, row);
                }
            }
            return Clamped::default();
        }
        match &self.technique {
            TechniqueRef::Builtin(t) => {
                self.evaluate_cells(*t, size, out, parallel);
                Clamped::default()
            }
            TechniqueRef::User(u) => u.technique.evaluate_into(
                size,
                out,
                &self.params,
                &u.values,
                self.quantity,
                parallel,
            ),
        }
    }

    /// The field's rows one at a time, for a built-in evaluated by its own kernel (not a user
    /// expression, nor a renderer's cell-by-cell code): the column tables are built once, and
    /// each row can then be filled on any thread, in any order.
    pub fn rows(&self, size: GridSize) -> Option<Rows<'_>> {
        let spec = match &self.technique {
            TechniqueRef::Builtin(t) if !self.params.renderer.ships_own(*t) => t.spec(),
            _ => return None,
        };
        let p = &self.params;
        let cols = Columns::new(size, |cos_x, sin_x| spec.column(cos_x, sin_x, p));
        Some(Rows {
            field: self,
            spec,
            cols,
            size,
        })
    }
}

/// A built-in field's grid, row by row (see [`Field::rows`]).
pub struct Rows<'a> {
    field: &'a Field,
    spec: &'static dyn Spec,
    cols: Columns,
    size: GridSize,
}

impl Rows<'_> {
    /// Fills row j (0 on top) of the grid.
    ///
    /// # Panics
    /// If `out` is not one row long.
    pub fn fill(&self, j: u32, out: &mut [f32]) {
        assert_eq!(out.len(), self.size.width as usize, "not one row");
        self.field
            .fill_row(self.spec, out, &self.cols, self.size, j);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framework::Cosines;
    use crate::technique::Technique;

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
        for size in sizes {
            for p in Params::spread() {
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
