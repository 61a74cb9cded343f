//! (e) Deshmukh & Green 2020, "Predictable and Targeted Softening of the Shadow Terminator"
//! (SIGGRAPH 2020 Talks), Eq. 3 with the lerp threshold, Figure 1(e). Shipped in MoonRay as
//! `shadow_terminator_fix` = custom.
//!
//! Planar form:
//!   d = lerp(sin(α + δ), sin α, cos x) = (1 − cos x) · sin(α + δ) + cos x · sin α,
//!   t = clamp(cos(x + y) / d, 0, 1),   G = t² (3 − 2t)  (a smoothstep).
//! Vector form: cos x = Ng·Ns and cos(x + y) = Ng·ωi.
//!
//! Only a band of width d above the geometric horizon is touched: G = 1 wherever
//! cos(x + y) ≥ d, and G = 0 wherever cos(x + y) ≤ 0. With δ = 0 it is the talk's Eq. 3
//! (d = sin α everywhere). If d ≤ 0 (α = δ = 0) there is no band and G = V; d is guarded by the
//! smallest positive normal f32 to get that.

use super::{Columns, Info, OptionText, Row, Setting, Spec, Uses};
use crate::framework::{Cosines, Point};
use crate::ir::{Body, Expr, add, clamp, cos_xy, div, max, mul, num, sub, var};
use crate::params::Params;

/// (e) Deshmukh & Green 2020.
pub struct DreamWorks;

static INFO: Info = Info {
    id: "dreamworks",
    aliases: &["targeted", "custom"],
    name: "DreamWorks",
    formula: "d = lerp(sin(α+δ), sin α, cos x); t = clamp(cos(x+y) / d, 0, 1); G = t²(3 − 2t)",
    citation: "Deshmukh & Green 2020, \"Predictable and Targeted Softening of the Shadow Terminator\", SIGGRAPH 2020 Talks",
    moonray: Some("custom"),
    lesson: None,
    uses: Uses {
        alpha_delta: true,
        ..Uses::NOTHING
    },
    culls: true,
    colour: [230, 159, 0],
    introduces: &[
        OptionText {
            setting: Setting::Alpha,
            label: "α",
            help: "Softening width at x = 0: the smoothstep runs over cos(x + y) from 0 to sin α.",
        },
        OptionText {
            setting: Setting::Delta,
            label: "δ",
            help: "Lerp threshold: the width grows to α + δ as x → π/2.",
        },
    ],
};

impl Spec for DreamWorks {
    fn info(&self) -> &'static Info {
        &INFO
    }

    fn g(&self, c: Cosines, p: &Params) -> f32 {
        g(c, p)
    }

    /// sin α and sin(α + δ) once for all points.
    fn g_many(&self, c: &[Cosines], p: &Params, out: &mut [f32]) {
        let (sin_alpha, sin_alpha_delta) = (sin_alpha(p), sin_alpha_delta(p));
        for (o, &c) in out.iter_mut().zip(c) {
            *o = g_from_sines(c, sin_alpha, sin_alpha_delta);
        }
    }

    /// d(x): G = 1 wherever cos(x + y) ≥ d.
    fn band(&self, cos_x: f32, p: &Params) -> Option<f32> {
        Some(threshold(cos_x, p))
    }

    /// 1 / d.
    fn column(&self, cos_x: f32, _sin_x: f32, p: &Params) -> f32 {
        1.0 / threshold(cos_x, p).max(f32::MIN_POSITIVE)
    }

    /// `cols.k` holds 1 / d.
    fn fill_row(&self, out: &mut [f32], cols: &Columns, row: Row, _p: &Params) {
        let iter = out
            .iter_mut()
            .zip(&cols.cos_u)
            .zip(&cols.sin_u)
            .zip(&cols.k);
        for (((o, &cu), &su), &inv_d) in iter {
            let c = row.cos_xy(cu, su);
            *o = smoothstep(c, inv_d);
        }
    }

    fn body(&self, p: &Params) -> Body {
        let mut lets = vec![("cos_x", clamp(Expr::Dot("ng", "ns"), 0.0, 1.0))];
        let d = add(
            mul(sub(num(1.0), var("cos_x")), num(sin_alpha_delta(p))),
            mul(var("cos_x"), num(sin_alpha(p))),
        );
        lets.push(("d", d));
        let t = mul(
            cos_xy(),
            div(num(1.0), max(var("d"), num(f32::MIN_POSITIVE))),
        );
        lets.push(("t", clamp(t, 0.0, 1.0)));
        let result = mul(
            mul(var("t"), var("t")),
            sub(num(3.0), mul(num(2.0), var("t"))),
        );
        Body::new(lets, result)
    }

    fn why(&self, _at: Point, c: Cosines, p: &Params) -> String {
        if !c.visible() {
            return super::CULLED.to_owned();
        }
        let d = threshold(c.cos_x, p);
        let (verdict, what) = if c.cos_xy >= d {
            ("≥", "outside the band, untouched")
        } else {
            ("<", "inside the band, smoothstep")
        };
        format!("cos(x+y) = {:.3} {verdict} d = {d:.3}: {what}", c.cos_xy)
    }
}

/// The smoothstep t² (3 − 2t) of t = clamp(cos(x + y) / d, 0, 1), given 1 / d.
#[inline(always)]
fn smoothstep(cos_xy: f32, inv_d: f32) -> f32 {
    let t = (cos_xy * inv_d).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The threshold d = (1 − cos x) · sin(α + δ) + cos x · sin α.
pub fn threshold(cos_x: f32, p: &Params) -> f32 {
    threshold_from_sines(cos_x, sin_alpha(p), sin_alpha_delta(p))
}

/// sin α, the threshold at x = 0.
pub fn sin_alpha(p: &Params) -> f32 {
    p.alpha.sin()
}

/// sin(α + δ), the threshold at x = π/2.
pub fn sin_alpha_delta(p: &Params) -> f32 {
    (p.alpha + p.delta).sin()
}

/// The threshold from precomputed sin α and sin(α + δ).
pub fn threshold_from_sines(cos_x: f32, sin_alpha: f32, sin_alpha_delta: f32) -> f32 {
    let cos_x = cos_x.clamp(0.0, 1.0);
    (1.0 - cos_x) * sin_alpha_delta + cos_x * sin_alpha
}

/// G of Deshmukh & Green 2020.
pub fn g(c: Cosines, p: &Params) -> f32 {
    g_from_sines(c, sin_alpha(p), sin_alpha_delta(p))
}

/// G from precomputed sin α and sin(α + δ), for hot loops (see [`Spec::g_many`]).
pub fn g_from_sines(c: Cosines, sin_alpha: f32, sin_alpha_delta: f32) -> f32 {
    let d = threshold_from_sines(c.cos_x, sin_alpha, sin_alpha_delta);
    smoothstep(c.cos_xy, 1.0 / d.max(f32::MIN_POSITIVE))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::{FRAC_PI_2, FRAC_PI_3, FRAC_PI_6};

    #[test]
    fn hand_derived_values() {
        let p = Params::default(); // α = 0.05, δ = 0.1
        // d at x = 0 is sin 0.05 = 0.0499792; at x = π/2 it is sin 0.15 = 0.1494381;
        // at x = π/3 (cos x = 1/2) it is their mean, 0.0997087.
        assert!((threshold(1.0, &p) - 0.049_979_2).abs() < 1e-6);
        assert!((threshold(0.0, &p) - 0.149_438_1).abs() < 1e-6);
        assert!((threshold(0.5, &p) - 0.099_708_7).abs() < 1e-6);
        // x = π/3, y = π/6 − 0.05: cos(x + y) = cos(π/2 − 0.05) = sin 0.05 = 0.0499792,
        // t = 0.0499792 / 0.0997087 = 0.5012521, G = t²(3 − 2t) = 0.5018781.
        let c = Cosines::planar(Point::new(FRAC_PI_3, FRAC_PI_6 - 0.05));
        assert!((g(c, &p) - 0.501_878_1).abs() < 1e-5);
        // x = π/3, y = 0: cos(π/3) = 0.5 ≥ d → G = 1.
        assert_eq!(g(Cosines::planar(Point::new(FRAC_PI_3, 0.0)), &p), 1.0);
        // Below the horizon: 0.
        assert_eq!(
            g(Cosines::planar(Point::new(FRAC_PI_3, FRAC_PI_2)), &p),
            0.0
        );
    }

    #[test]
    fn zero_width_band_is_the_harsh_cut() {
        let p = Params {
            alpha: 0.0,
            delta: 0.0,
            ..Params::default()
        };
        assert_eq!(g(Cosines::planar(Point::new(1.0, 0.57)), &p), 1.0); // cos(1.57) = 8e-4 > 0
        assert_eq!(g(Cosines::planar(Point::new(1.0, 0.58)), &p), 0.0);
    }
}
