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

use crate::framework::Cosines;
use crate::grid::{Columns, Row};
use crate::params::Params;

/// −g³ + g² + g, written g · (1 + g · (1 − g)): Chiang's smoothing, monotone on [0, 1] with
/// fixed points 0 and 1.
#[inline(always)]
pub(crate) fn smooth(g: f32) -> f32 {
    g * (1.0 + g * (1.0 - g))
}

/// 1 / max(v, smallest positive normal f32): a reciprocal that is finite for v ≤ 0.
#[inline(always)]
pub(crate) fn guarded_recip(v: f32, floor: f32) -> f32 {
    1.0 / v.max(floor)
}

/// G of Chiang et al. 2019 (Eq. 1, optionally smoothed).
pub fn g(c: Cosines, p: &Params) -> f32 {
    let k = column(c.cos_x, c.sin_x, p);
    let ratio = c.cos_xy * k * guarded_recip(c.cos_y, f32::MIN_POSITIVE);
    let g = ratio.clamp(0.0, 1.0);
    if p.smoothing { smooth(g) } else { g }
}

/// The per-column factor 1 / cos x.
pub(crate) fn column(cos_x: f32, _sin_x: f32, _p: &Params) -> f32 {
    guarded_recip(cos_x, f32::MIN_POSITIVE)
}

/// Fills one grid row; `cols.k` holds 1 / cos x.
pub(crate) fn fill_row(out: &mut [f32], cols: &Columns, row: Row, smoothing: bool) {
    let inv_cos_y = guarded_recip(row.cos_y, f32::MIN_POSITIVE);
    if smoothing {
        fill::<true>(out, cols, row, inv_cos_y);
    } else {
        fill::<false>(out, cols, row, inv_cos_y);
    }
}

/// The ratio-and-clamp loop shared with the sine technique: `cols.k` holds the per-column
/// reciprocal, `inv_row` the per-row one.
#[inline(always)]
pub(crate) fn fill<const SMOOTH: bool>(out: &mut [f32], cols: &Columns, row: Row, inv_row: f32) {
    let iter = out
        .iter_mut()
        .zip(&cols.cos_x)
        .zip(&cols.sin_x)
        .zip(&cols.k);
    for (((o, &cx), &sx), &k) in iter {
        let c = cx * row.cos_y - sx * row.sin_y;
        let g = (c * k * inv_row).clamp(0.0, 1.0);
        *o = if SMOOTH { smooth(g) } else { g };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framework::Point;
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
