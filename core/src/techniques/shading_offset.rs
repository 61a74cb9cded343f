//! appleseed's terminator correction, shipped in Blender Cycles as "Shading Offset": the shading
//! cosine is replaced by max(cos(f θ), 0) with θ = ∠(Ns, ωi) and f = 1 / (1 − 0.5 s), s ∈ [0, 1]
//! (default 0.5, so f = 4/3): the falloff is squeezed so it reaches 0 before the shading horizon.
//!
//! As a factor on cos y (planar and vector form alike, θ = |y| = acos(Ns·ωi)):
//!   G = V · max(cos(f y), 0) / cos y,  and 0 where cos y = 0.
//! It ignores x — how far the bump leans — entirely: the same squeeze darkens smooth and bumped
//! surfaces alike. That is its lesson. V is kept (the renderer culls below Ng regardless). Since
//! f ≥ 1 and cos is decreasing on [0, π/2], cos(f y) ≤ cos y and G ≤ 1.

use super::{CULLED, Columns, Info, OptionText, Row, Setting, Spec, Uses};
use crate::framework::{Cosines, Point};
use crate::ir::{Body, Expr, cos_xy, cos_y, div, max, min, mul, num, select, var};
use crate::params::Params;

/// The shading offset.
pub struct ShadingOffset;

static INFO: Info = Info {
    id: "shading-offset",
    aliases: &["offset", "appleseed"],
    name: "Shading offset",
    formula: "f = 1 / (1 − 0.5 s); G = V · max(cos(f y), 0) / cos y (ignores x)",
    citation: "appleseed's terminator correction, shipped in Blender Cycles as \"Shading Offset\"",
    moonray: None,
    lesson: Some(
        "It ignores x — how far the bump leans — entirely: smooth and bumped surfaces darken alike.",
    ),
    uses: Uses {
        offset: true,
        ..Uses::NOTHING
    },
    culls: true,
    colour: [0, 114, 178],
    introduces: &[OptionText {
        setting: Setting::Offset,
        label: "shading offset s",
        help: "appleseed / Cycles: the cosine becomes cos(f θ), f = 1 / (1 − 0.5 s).",
    }],
};

impl Spec for ShadingOffset {
    fn info(&self) -> &'static Info {
        &INFO
    }

    fn g(&self, c: Cosines, p: &Params) -> f32 {
        g(c, p)
    }

    /// Fills one grid row: the squeeze is one number per row, the horizon cut per cell.
    fn fill_row(&self, out: &mut [f32], cols: &Columns, row: Row, p: &Params) {
        let k = squeeze(row.cos_y, frequency(p));
        for ((o, &cu), &su) in out.iter_mut().zip(&cols.cos_u).zip(&cols.sin_u) {
            let c = row.cos_xy(cu, su);
            *o = if c > 0.0 { k } else { 0.0 };
        }
    }

    fn body(&self, p: &Params) -> Body {
        let f = frequency(p);
        let mut lets = vec![("cos_y", cos_y())];
        let squeezed =
            Expr::Cos(mul(num(f), Expr::Acos(min(var("cos_y"), num(1.0)).into())).into());
        let k = min(div(max(squeezed, num(0.0)), var("cos_y")), num(1.0));
        lets.push(("k", select(var("cos_y"), num(0.0), false, k, num(0.0))));
        Body::new(lets, select(cos_xy(), num(0.0), false, var("k"), num(0.0)))
    }

    fn why(&self, _at: Point, c: Cosines, p: &Params) -> String {
        if !c.visible() {
            return CULLED.to_owned();
        }
        format!("cosine squeezed to cos({:.3} y), whatever x", frequency(p))
    }
}

/// f = 1 / (1 − 0.5 s), with s clamped to [0, 1].
pub fn frequency(p: &Params) -> f32 {
    let s = if p.offset.is_nan() {
        0.0
    } else {
        p.offset.clamp(0.0, 1.0)
    };
    1.0 / (1.0 - 0.5 * s)
}

/// max(cos(f y), 0) / cos y for cos y > 0, else 0.
#[inline(always)]
fn squeeze(cos_y: f32, f: f32) -> f32 {
    if cos_y > 0.0 {
        ((f * cos_y.min(1.0).acos()).cos().max(0.0) / cos_y).min(1.0)
    } else {
        0.0
    }
}

/// G of the shading offset.
pub fn g(c: Cosines, p: &Params) -> f32 {
    if c.visible() {
        squeeze(c.cos_y, frequency(p))
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::{FRAC_PI_3, FRAC_PI_4};

    #[test]
    fn hand_derived_values() {
        let p = Params::default(); // s = 0.5, f = 4/3
        assert!((frequency(&p) - 4.0 / 3.0).abs() < 1e-6);
        // y = π/4: cos(π/3) / cos(π/4) = 0.5 / 0.70711 = 0.7071068, whatever x (while visible).
        for x in [0.0, 0.3, 0.6] {
            let c = Cosines::planar(Point::new(x, FRAC_PI_4));
            assert!(
                (g(c, &p) - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-5,
                "x = {x}"
            );
        }
        // y = −π/3 (toward Ng): cos(4π/9) / cos(π/3) = 0.1736482 / 0.5 = 0.3472964.
        let c = Cosines::planar(Point::new(0.2, -FRAC_PI_3));
        assert!((g(c, &p) - 0.347_296_4).abs() < 1e-5);
        // |y| ≥ 3π/8: f|y| ≥ π/2 and the light is gone.
        assert_eq!(g(Cosines::planar(Point::new(0.0, 1.2)), &p), 0.0);
        // s = 0: f = 1, no change.
        let off = Params { offset: 0.0, ..p };
        assert!((g(Cosines::planar(Point::new(0.5, 0.7)), &off) - 1.0).abs() < 1e-5);
    }
}
