//! (a) No handling: G = 1 everywhere (Deshmukh & Green 2020, Figure 1(a)).
//!
//! Planar form: G(x, y) = 1. Vector form: G(ng, ns, wi) = 1.
//!
//! Light below the geometric horizon is not culled, so it leaks; with the quantity G · cos y this
//! is the smooth cosine falloff of the shading normal that every fix tries to approach.

use super::{Columns, Info, Row, Spec, Uses};
use crate::framework::{Cosines, Point};
use crate::ir::{Body, num};
use crate::params::Params;

/// (a) None.
pub struct NoneSpec;

static INFO: Info = Info {
    id: "none",
    aliases: &[],
    name: "None",
    formula: "G = 1",
    citation: "No handling; Deshmukh & Green 2020, Figure 1(a)",
    moonray: None,
    lesson: None,
    uses: Uses::NOTHING,
    culls: false,
    colour: [153, 153, 153],
    introduces: &[],
};

impl Spec for NoneSpec {
    fn info(&self) -> &'static Info {
        &INFO
    }

    /// G = 1.
    fn g(&self, _c: Cosines, _p: &Params) -> f32 {
        1.0
    }

    /// Fills one grid row with G = 1.
    fn fill_row(&self, out: &mut [f32], _cols: &Columns, _row: Row, _p: &Params) {
        out.fill(1.0);
    }

    fn body(&self, _p: &Params) -> Body {
        Body::returning(num(1.0))
    }

    fn why(&self, _at: Point, c: Cosines, _p: &Params) -> String {
        if c.visible() {
            "no change"
        } else {
            "no culling: light below the geometric horizon leaks"
        }
        .to_owned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn is_one_even_below_the_horizon() {
        // x + y = 3.0 > π/2: culled by every other technique, but not here.
        let c = Cosines::planar(Point::new(1.5, 1.5));
        assert!(!c.visible());
        assert_eq!(NoneSpec.g(c, &Params::default()), 1.0);
    }
}
