//! (a) No handling: G = 1 everywhere (Deshmukh & Green 2020, Figure 1(a)).
//!
//! Planar form: G(x, y) = 1. Vector form: G(ng, ns, wi) = 1.
//!
//! Light below the geometric horizon is not culled, so it leaks; with the quantity G · cos y this
//! is the smooth cosine falloff of the shading normal that every fix tries to approach.

use crate::framework::Cosines;
use crate::grid::{Columns, Row};
use crate::params::Params;

/// G = 1.
pub fn g(_c: Cosines, _p: &Params) -> f32 {
    1.0
}

/// Nothing varies per column.
pub(crate) fn column(_cos_x: f32, _sin_x: f32, _p: &Params) -> f32 {
    1.0
}

/// Fills one grid row with G = 1.
pub(crate) fn fill_row(out: &mut [f32], _cols: &Columns, _row: Row) {
    out.fill(1.0);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framework::Point;

    #[test]
    fn is_one_even_below_the_horizon() {
        // x + y = 3.0 > π/2: culled by every other technique, but not here.
        let c = Cosines::planar(Point::new(1.5, 1.5));
        assert!(!c.visible());
        assert_eq!(g(c, &Params::default()), 1.0);
    }
}
