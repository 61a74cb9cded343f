//! (b) Harsh: G = V, the plain geometric-horizon cut (Deshmukh & Green 2020, Figure 1(b)).
//!
//! Planar form: G(x, y) = [cos(x + y) > 0]. Vector form: G(ng, ns, wi) = [Ng·ωi > 0].
//!
//! This is what a renderer does with no terminator fix (MoonRay's `shadow_terminator_fix` set to
//! off still culls below Ng): the falloff of the shading normal is cut off with a hard black edge
//! along the horizon x + y = π/2.

use super::{CULLED, Columns, Info, Row, Spec, Uses};
use crate::framework::{Cosines, Point};
use crate::ir::{Body, cos_xy, num, select};
use crate::params::Params;

/// (b) Harsh.
pub struct Harsh;

static INFO: Info = Info {
    id: "harsh",
    aliases: &["off"],
    name: "Harsh",
    formula: "G = V = [cos(x+y) > 0]",
    citation: "Geometric-horizon cut; Deshmukh & Green 2020, Figure 1(b)",
    moonray: Some("off"),
    lesson: None,
    uses: Uses::NOTHING,
    culls: true,
    colour: [240, 240, 240],
    introduces: &[],
};

impl Spec for Harsh {
    fn info(&self) -> &'static Info {
        &INFO
    }

    /// G = V = [cos(x + y) > 0].
    fn g(&self, c: Cosines, _p: &Params) -> f32 {
        if c.visible() { 1.0 } else { 0.0 }
    }

    /// Fills one grid row: cos(x + y) = cos x cos y − sin x sin y from the tables.
    fn fill_row(&self, out: &mut [f32], cols: &Columns, row: Row, _p: &Params) {
        for ((o, &cu), &su) in out.iter_mut().zip(&cols.cos_u).zip(&cols.sin_u) {
            let c = row.cos_xy(cu, su);
            *o = if c > 0.0 { 1.0 } else { 0.0 };
        }
    }

    fn body(&self, _p: &Params) -> Body {
        Body::returning(select(cos_xy(), num(0.0), false, num(1.0), num(0.0)))
    }

    fn why(&self, _at: Point, c: Cosines, _p: &Params) -> String {
        if c.visible() {
            "above the horizon: untouched"
        } else {
            CULLED
        }
        .to_owned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cuts_exactly_at_the_horizon() {
        let p = Params::default();
        // x + y = π/2 − 0.01 is above the horizon, π/2 + 0.01 below.
        let half_pi = std::f32::consts::FRAC_PI_2;
        assert_eq!(
            Harsh.g(Cosines::planar(Point::new(1.0, half_pi - 1.01)), &p),
            1.0
        );
        assert_eq!(
            Harsh.g(Cosines::planar(Point::new(1.0, half_pi - 0.99)), &p),
            0.0
        );
        // At x = 0 it is 1 over the whole open shading hemisphere.
        assert_eq!(Harsh.g(Cosines::planar(Point::new(0.0, 1.5)), &p), 1.0);
    }
}
