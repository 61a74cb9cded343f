//! (d) Chiang, Li & Burley 2019, "Taming the Shadow Terminator" (SIGGRAPH 2019 Talks);
//! Deshmukh & Green 2020, Eq. 1 and Figure 1(d). MoonRay: `cosine compensation`.
//!
//! Planar form:
//!   g = clamp(min(1, cos(x + y) / (cos x · cos y)), 0, 1),  G = −g³ + g² + g  (smoothing on)
//!   or G = g (smoothing off: the talk's Eq. 1 exactly).
//! Vector form: the same with cos(x + y) = Ng·ωi, cos x = Ng·Ns and cos y = Ns·ωi.
//!
//! The clamp gives V for free: g = 0 wherever cos(x + y) ≤ 0. For y ≤ 0 (light between Ns and
//! Ng) cos(x + y) ≥ cos x cos y, so G = 1 there. Where cos x · cos y = 0 and the light is
//! visible the ratio is taken as its limit +∞ (each factor is guarded by the smallest positive
//! normal f32), so G = 1.

use super::{CULLED, Columns, Info, OptionText, Row, Setting, Spec, Uses};
use crate::framework::{Cosines, Point};
use crate::ir::{Body, Expr, add, clamp, cos_xy, cos_y, div, max, mul, num, sub, var};
use crate::params::Params;

/// (d) Chiang et al. 2019.
pub struct Chiang;

static INFO: Info = Info {
    id: "chiang",
    aliases: &["cosine", "cosine-compensation"],
    name: "Chiang",
    formula: "g = clamp(min(1, cos(x+y) / (cos x · cos y)), 0, 1); G = V · (−g³ + g² + g)",
    citation: "Chiang, Li & Burley 2019, \"Taming the Shadow Terminator\", SIGGRAPH 2019 Talks",
    moonray: Some("cosine compensation"),
    lesson: None,
    uses: Uses {
        smoothing: true,
        ..Uses::NOTHING
    },
    culls: true,
    colour: [0, 158, 115],
    introduces: &[OptionText {
        setting: Setting::Smoothing,
        label: "Chiang smoothing",
        help: "−g³ + g² + g, as published. Off: the talk's Eq. 1.",
    }],
};

impl Spec for Chiang {
    fn info(&self) -> &'static Info {
        &INFO
    }

    fn g(&self, c: Cosines, p: &Params) -> f32 {
        g(c, p)
    }

    /// 1 / cos x.
    fn column(&self, cos_x: f32, _sin_x: f32, _p: &Params) -> f32 {
        guarded_recip(cos_x, f32::MIN_POSITIVE)
    }

    /// `cols.k` holds 1 / cos x.
    fn fill_row(&self, out: &mut [f32], cols: &Columns, row: Row, p: &Params) {
        fill_ratio_row(out, cols, row, f32::MIN_POSITIVE, p.smoothing);
    }

    fn body(&self, p: &Params) -> Body {
        let per_x = |lets: &mut Vec<_>| {
            lets.push(("cos_x", clamp(Expr::Dot("ng", "ns"), 0.0, 1.0)));
            var("cos_x")
        };
        ratio_body(per_x, f32::MIN_POSITIVE, p.smoothing)
    }

    fn why(&self, at: Point, c: Cosines, p: &Params) -> String {
        // y ≤ 0 gives a ratio of at least 1, up to rounding: say why, where G agrees.
        if c.visible() && at.y <= 0.0 && g(c, p) >= 1.0 {
            return "light on the Ng side of Ns (y ≤ 0): no dimming".to_owned();
        }
        why_ratio(c, c.cos_x, f32::MIN_POSITIVE, p.smoothing, "cos x")
    }
}

/// −g³ + g² + g, written g · (1 + g · (1 − g)): Chiang's smoothing, monotone on [0, 1] with
/// fixed points 0 and 1.
#[inline(always)]
fn smooth(g: f32) -> f32 {
    g * (1.0 + g * (1.0 - g))
}

/// 1 / max(v, floor): a reciprocal that is finite for v ≤ 0.
#[inline(always)]
pub(super) fn guarded_recip(v: f32, floor: f32) -> f32 {
    1.0 / v.max(floor)
}

/// G of Chiang et al. 2019 (Eq. 1, optionally smoothed).
pub fn g(c: Cosines, p: &Params) -> f32 {
    ratio_g(c.cos_x, c, f32::MIN_POSITIVE, p.smoothing)
}

/// G = smooth(clamp(cos(x + y) / (max(floor, per_x) · max(floor, cos y)), 0, 1)), the formula
/// shared with the sine technique (`per_x` is cos x here, sin x there).
#[inline(always)]
pub(super) fn ratio_g(per_x: f32, c: Cosines, floor: f32, smoothing: bool) -> f32 {
    let ratio = c.cos_xy * guarded_recip(per_x, floor) * guarded_recip(c.cos_y, floor);
    let g = ratio.clamp(0.0, 1.0);
    if smoothing { smooth(g) } else { g }
}

/// Fills one grid row of the ratio; `cols.k` holds the per-column reciprocal
/// 1 / max(floor, per_x).
pub(super) fn fill_ratio_row(out: &mut [f32], cols: &Columns, row: Row, floor: f32, smooth: bool) {
    let inv_cos_y = guarded_recip(row.cos_y, floor);
    if smooth {
        fill::<true>(out, cols, row, inv_cos_y);
    } else {
        fill::<false>(out, cols, row, inv_cos_y);
    }
}

/// The snippet body of the ratio: cos(x + y) and cos y, then the `let`s `per_x` pushes and the
/// factor it returns (cos x or sin x), the clamped ratio as `g`, and the result (smoothed or
/// not).
pub(super) fn ratio_body(
    per_x: impl FnOnce(&mut Vec<(&'static str, Expr)>) -> Expr,
    floor: f32,
    smoothing: bool,
) -> Body {
    let mut lets = vec![("cos_xy", cos_xy()), ("cos_y", cos_y())];
    let per_x = per_x(&mut lets);
    let ratio = mul(
        mul(var("cos_xy"), div(num(1.0), max(per_x, num(floor)))),
        div(num(1.0), max(var("cos_y"), num(floor))),
    );
    lets.push(("g", clamp(ratio, 0.0, 1.0)));
    // −g³ + g² + g, written g (1 + g (1 − g)) as `smooth` does; or g alone.
    let result = if smoothing {
        mul(
            var("g"),
            add(num(1.0), mul(var("g"), sub(num(1.0), var("g")))),
        )
    } else {
        var("g")
    };
    Body::new(lets, result)
}

/// The Figure 2 line of a ratio technique: its ratio cos(x + y) · (1 / per_x) · (1 / cos y),
/// computed exactly as [`ratio_g`] computes it (the same guarded reciprocals), and the verdict
/// G itself gives: "untouched" exactly where G = V. The ratio is printed with as many decimals
/// as keep a dimmed one from reading 1 (a ratio beyond 10⁶, a guard at x = 0 for sine, reads
/// "≫ 1").
pub(super) fn why_ratio(c: Cosines, per_x: f32, floor: f32, smoothing: bool, name: &str) -> String {
    if !c.visible() {
        return CULLED.to_owned();
    }
    let ratio = c.cos_xy * guarded_recip(per_x, floor) * guarded_recip(c.cos_y, floor);
    let lhs = format!("cos(x+y) / ({name} · cos y)");
    if ratio_g(per_x, c, floor, smoothing) >= 1.0 {
        return if ratio > 1e6 {
            format!("{lhs} ≫ 1: untouched")
        } else {
            format!("{lhs} = {ratio:.3}, G = 1: untouched")
        };
    }
    let mut shown = format!("{ratio:.4}");
    if shown == "1.0000" {
        shown = format!("{ratio:.7}");
    }
    format!("{lhs} = {shown}: dimmed")
}

/// The ratio-and-clamp loop: `cols.k` holds the per-column reciprocal, `inv_row` the per-row
/// one.
#[inline(always)]
fn fill<const SMOOTH: bool>(out: &mut [f32], cols: &Columns, row: Row, inv_row: f32) {
    let iter = out
        .iter_mut()
        .zip(&cols.cos_u)
        .zip(&cols.sin_u)
        .zip(&cols.k);
    for (((o, &cu), &su), &k) in iter {
        let c = row.cos_xy(cu, su);
        let g = (c * k * inv_row).clamp(0.0, 1.0);
        *o = if SMOOTH { smooth(g) } else { g };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::framework::{X_MAX, Y_MAX, Y_MIN};

    /// The Figure 2 line agrees with G everywhere: "untouched" or "no dimming" exactly where
    /// G = V, "dimmed" exactly where G < V, and a dimmed ratio never prints as 1.
    #[test]
    fn the_verdict_is_the_one_g_gives() {
        for smoothing in [true, false] {
            let p = Params {
                smoothing,
                ..Params::default()
            };
            for i in 0..=90 {
                for j in 0..=180 {
                    let at = Point::new(
                        i as f32 / 90.0 * X_MAX,
                        Y_MIN + j as f32 / 180.0 * (Y_MAX - Y_MIN),
                    );
                    let c = Cosines::planar(at);
                    for (t, g) in [
                        (&Chiang as &dyn Spec, super::g(c, &p)),
                        (&super::super::sine::Sine, super::super::sine::g(c, &p)),
                    ] {
                        let why = t.why(at, c, &p);
                        let v = if c.visible() { 1.0 } else { 0.0 };
                        if g >= v {
                            assert!(!why.contains("dimmed"), "{at:?} G = {g}: {why}");
                        } else {
                            assert!(
                                why.contains("dimmed") && !why.contains("= 1.0000:"),
                                "{at:?} G = {g}: {why}"
                            );
                        }
                        assert!(why.len() < 120, "{why}");
                    }
                }
            }
        }
    }
    use std::f32::consts::{FRAC_PI_2, FRAC_PI_3, FRAC_PI_4};

    const PI_12: f32 = std::f32::consts::PI / 12.0;

    #[test]
    fn hand_derived_values() {
        let on = Params::default();
        let off = Params {
            smoothing: false,
            ..on
        };
        // x = π/4, y = π/12: cos(x + y) = cos(π/3) = 1/2, cos x cos y = (√2/2)(√6 + √2)/4
        // = (√3 + 1)/4, so g = 2/(√3 + 1) = √3 − 1 = 0.7320508.
        // Smoothed: −g³ + g² + g = −0.3923048 + 0.5358984 + 0.7320508 = 0.8756443.
        let c = Cosines::planar(Point::new(FRAC_PI_4, PI_12));
        assert!((g(c, &off) - 0.732_050_8).abs() < 1e-6);
        assert!((g(c, &on) - 0.875_644_3).abs() < 1e-6);
        // x = π/4, y = 0: cos(π/4) / (cos(π/4) · 1) = 1.
        assert!((g(Cosines::planar(Point::new(FRAC_PI_4, 0.0)), &on) - 1.0).abs() < 1e-6);
        // x = π/3, y = π/6: on the horizon, cos(π/2) = 0 → 0.
        assert!(
            g(
                Cosines::planar(Point::new(FRAC_PI_3, FRAC_PI_2 - FRAC_PI_3)),
                &on
            ) < 1e-6
        );
        // x = π/2: cos x = 0; for y < 0 the light is visible and G = 1 (the +∞ limit).
        assert_eq!(g(Cosines::planar(Point::new(FRAC_PI_2, -0.3)), &on), 1.0);
    }

    #[test]
    fn smoothing_is_monotone_and_fixes_the_ends() {
        assert_eq!(smooth(0.0), 0.0);
        assert_eq!(smooth(1.0), 1.0);
        let mut last = 0.0;
        for i in 1..=1000 {
            let v = smooth(i as f32 / 1000.0);
            assert!(v >= last && v <= 1.0);
            last = v;
        }
    }
}
