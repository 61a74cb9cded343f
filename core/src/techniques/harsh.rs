//! (b) Harsh: G = V, the plain geometric-horizon cut (Deshmukh & Green 2020, Figure 1(b)).
//!
//! Planar form: G(x, y) = [cos(x + y) > 0]. Vector form: G(ng, ns, wi) = [Ng·ωi > 0].
//!
//! This is what a renderer does with no terminator fix (MoonRay's `shadow_terminator_fix` set to
//! off still culls below Ng): the falloff of the shading normal is cut off with a hard black edge
//! along the horizon x + y = π/2.

use crate::framework::Cosines;
use crate::grid::{Columns, Row};
use crate::params::Params;

/// G = V = [cos(x + y) > 0].
pub fn g(c: Cosines, _p: &Params) -> f32 {
    if c.visible() { 1.0 } else { 0.0 }
}

/// Nothing varies per column.
pub(crate) fn column(_cos_x: f32, _sin_x: f32, _p: &Params) -> f32 {
    1.0
}

/// Fills one grid row: cos(x + y) = cos x cos y − sin x sin y from the tables.
pub(crate) fn fill_row(out: &mut [f32], cols: &Columns, row: Row) {
    for ((o, &cx), &sx) in out.iter_mut().zip(&cols.cos_x).zip(&cols.sin_x) {
        let c = cx * row.cos_y - sx * row.sin_y;
        *o = if c > 0.0 { 1.0 } else { 0.0 };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framework::Point;

    #[test]
    fn cuts_exactly_at_the_horizon() {
        let p = Params::default();
        // x + y = π/2 − 0.01 is above the horizon, π/2 + 0.01 below.
        let half_pi = std::f32::consts::FRAC_PI_2;
        assert_eq!(g(Cosines::planar(Point::new(1.0, half_pi - 1.01)), &p), 1.0);
        assert_eq!(g(Cosines::planar(Point::new(1.0, half_pi - 0.99)), &p), 0.0);
        // At x = 0 it is 1 over the whole open shading hemisphere.
        assert_eq!(g(Cosines::planar(Point::new(0.0, 1.5)), &p), 1.0);
    }
}
