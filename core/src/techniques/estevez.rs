//! (c) Conty Estevez, Lecocq & Stein 2019, "A Microfacet-Based Shadowing Function to Solve the
//! Bump Terminator Problem" (Ray Tracing Gems, ch. 12); Deshmukh & Green 2020, Eq. 2 and
//! Figure 1(c). MoonRay: `GGX`.
//!
//! Planar form: the bump is read as a GGX roughness α² = tan²x / 8 (clamped to [0, 1] with
//! `clamp_alpha2`, as in Ray Tracing Gems and MoonRay; unclamped is the talk's Eq. 2 exactly),
//! and G is Smith's GGX masking of the light:
//!   G = V · 2 / (1 + sqrt(1 + α² tan²(x + y))).
//! Vector form: tan²x = |Ng × Ns|² / (Ng·Ns)², tan²(x + y) = |Ng × ωi|² / (Ng·ωi)².
//!
//! Evaluated as G = 2c / (c + sqrt(c² + α² s²)) with c = cos(x + y) > 0 and s = sin(x + y)
//! (multiply through by c): one square root and one division, no tangent, and no cancellation
//! near c = 1. α² is capped at the largest f32, so at x = π/2 unclamped G is 1 only for
//! ωi = Ng and vanishes (below 1e-18) elsewhere, following its limit.

use super::{CULLED, Columns, Info, OptionText, Row, Setting, Spec, Uses};
use crate::framework::{Cosines, Point};
use crate::ir::{Body, Expr, add, clamp, cos_sin_x, cos_xy, div, max, min, mul, num, select, var};
use crate::params::Params;

/// (c) Conty Estevez et al. 2019.
pub struct Estevez;

static INFO: Info = Info {
    id: "estevez",
    aliases: &["ggx"],
    name: "Conty Estevez",
    formula: "α² = clamp(tan²x / 8, 0, 1); G = V · 2 / (1 + sqrt(1 + α² tan²(x+y)))",
    citation: "Conty Estevez, Lecocq & Stein 2019, \"A Microfacet-Based Shadowing Function to Solve the Bump Terminator Problem\", Ray Tracing Gems ch. 12",
    moonray: Some("GGX"),
    lesson: None,
    uses: Uses {
        clamp_alpha2: true,
        ..Uses::NOTHING
    },
    culls: true,
    colour: [86, 180, 233],
    introduces: &[OptionText {
        setting: Setting::ClampAlpha2,
        label: "Estevez α² clamp",
        help: "Clamp α² = tan²x / 8 to [0, 1], as in Ray Tracing Gems. Off: the talk's Eq. 2.",
    }],
};

impl Spec for Estevez {
    fn info(&self) -> &'static Info {
        &INFO
    }

    fn g(&self, c: Cosines, p: &Params) -> f32 {
        g(c, p)
    }

    /// α² per column.
    fn column(&self, cos_x: f32, sin_x: f32, p: &Params) -> f32 {
        alpha2(cos_x, sin_x, p)
    }

    fn fill_row(&self, out: &mut [f32], cols: &Columns, row: Row, _p: &Params) {
        fill_row(out, cols, row);
    }

    fn body(&self, p: &Params) -> Body {
        body(p)
    }

    fn why(&self, _at: Point, c: Cosines, p: &Params) -> String {
        why(c, p)
    }
}

/// G of Conty Estevez et al. 2019.
pub fn g(c: Cosines, p: &Params) -> f32 {
    masking(alpha2(c.cos_x, c.sin_x, p), c.cos_xy, c.sin_xy)
}

/// Smith GGX masking 2c / (c + sqrt(c² + α² s²)) for c > 0, else 0.
#[inline(always)]
fn masking(alpha2: f32, c: f32, s: f32) -> f32 {
    // sqrt(c² + α² s²) ≥ c mathematically; the max keeps it so when c² underflows.
    let g = 2.0 * c / (c + (c * c + alpha2 * (s * s)).sqrt().max(c));
    if c > 0.0 { g } else { 0.0 }
}

/// The roughness the bump is read as: α² = tan²x / 8, clamped to [0, 1] when asked, and never
/// above the largest f32.
pub fn alpha2(cos_x: f32, sin_x: f32, p: &Params) -> f32 {
    let tan2 = if cos_x > 0.0 {
        (sin_x * sin_x) / (cos_x * cos_x)
    } else {
        f32::INFINITY
    };
    let alpha2 = (tan2 / 8.0).min(f32::MAX);
    if p.clamp_alpha2 {
        alpha2.clamp(0.0, 1.0)
    } else {
        alpha2
    }
}

/// Fills one grid row; `cols.k` holds α². sin(x + y) = sin x cos y + cos x sin y.
pub(super) fn fill_row(out: &mut [f32], cols: &Columns, row: Row) {
    let iter = out
        .iter_mut()
        .zip(&cols.cos_u)
        .zip(&cols.sin_u)
        .zip(&cols.k);
    for (((o, &cu), &su), &alpha2) in iter {
        let c = row.cos_xy(cu, su);
        let s = row.sin_xy(cu, su);
        *o = masking(alpha2, c, s);
    }
}

/// The snippet body: α² from the vectors as [`alpha2`] forms it, then [`masking`].
pub(super) fn body(p: &Params) -> Body {
    let mut lets = Vec::new();
    cos_sin_x(&mut lets);
    let tan2_over_8 = div(
        div(
            mul(var("sin_x"), var("sin_x")),
            mul(var("cos_x"), var("cos_x")),
        ),
        num(8.0),
    );
    let alpha2 = select(
        var("cos_x"),
        num(0.0),
        false,
        min(tan2_over_8, num(f32::MAX)),
        num(f32::MAX),
    );
    let alpha2 = if p.clamp_alpha2 {
        clamp(alpha2, 0.0, 1.0)
    } else {
        alpha2
    };
    lets.push(("alpha2", alpha2));
    lets.push(("c", cos_xy()));
    lets.push(("s", min(Expr::CrossLen("ng", "wi"), num(1.0))));
    let root = Expr::Sqrt(
        add(
            mul(var("c"), var("c")),
            mul(var("alpha2"), mul(var("s"), var("s"))),
        )
        .into(),
    );
    lets.push((
        "g",
        div(mul(num(2.0), var("c")), add(var("c"), max(root, var("c")))),
    ));
    Body::new(lets, select(var("c"), num(0.0), false, var("g"), num(0.0)))
}

/// What the masking does at a point, for the Figure 2 panel.
pub(super) fn why(c: Cosines, p: &Params) -> String {
    if !c.visible() {
        return CULLED.to_owned();
    }
    let a2 = alpha2(c.cos_x, c.sin_x, p);
    format!("bump read as roughness α² = {a2:.3}; Smith masking of ωi dims it")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framework::Point;
    use std::f32::consts::{FRAC_PI_3, FRAC_PI_4};

    const PI_12: f32 = std::f32::consts::PI / 12.0;

    #[test]
    fn hand_derived_values() {
        let clamp = Params::default();
        let eq2 = Params {
            clamp_alpha2: false,
            ..clamp
        };
        // x = π/4: tan²x = 1, α² = 1/8. y = π/12: x + y = π/3, tan² = 3.
        // G = 2 / (1 + sqrt(1 + 3/8)) = 2 / 2.1726 = 0.9205543.
        let c = Cosines::planar(Point::new(FRAC_PI_4, PI_12));
        assert!((g(c, &clamp) - 0.920_554_3).abs() < 1e-6);
        // x = π/3: tan²x = 3, α² = 3/8. y = 0: tan²(π/3) = 3.
        // G = 2 / (1 + sqrt(1 + 9/8)) = 2 / 2.4577 = 0.8137564.
        let c = Cosines::planar(Point::new(FRAC_PI_3, 0.0));
        assert!((g(c, &clamp) - 0.813_756_4).abs() < 1e-6);
        // x = 1.4: tan²x / 8 = 33.6155 / 8 = 4.2019; x + y = π/4, tan² = 1.
        // Clamped, α² = 1: G = 2 / (1 + √2) = 0.8284271.
        // Unclamped (Eq. 2): G = 2 / (1 + sqrt(5.2019)) = 0.6096122.
        let c = Cosines::planar(Point::new(1.4, FRAC_PI_4 - 1.4));
        assert!((g(c, &clamp) - 0.828_427_1).abs() < 1e-5);
        assert!((g(c, &eq2) - 0.609_612_2).abs() < 1e-5);
        // At x = 0 there is no bump: α² = 0 and G = V.
        assert_eq!(g(Cosines::planar(Point::new(0.0, 1.5)), &clamp), 1.0);
    }

    #[test]
    fn tangent_plane_limit_without_clamp() {
        let eq2 = Params {
            clamp_alpha2: false,
            ..Params::default()
        };
        let toward_ng = Cosines {
            cos_x: 0.0,
            sin_x: 1.0,
            cos_y: 0.0,
            cos_xy: 1.0,
            sin_xy: 0.0,
            wi_t: 0.0,
        };
        assert_eq!(g(toward_ng, &eq2), 1.0);
        let off_ng = Cosines {
            cos_xy: 0.9,
            sin_xy: 0.435_889_9,
            ..toward_ng
        };
        assert!(g(off_ng, &eq2) < 1e-18);
    }
}
