//! MoonRay's sine compensation (`shadow_terminator_fix` = sine compensation): Chiang et al. 2019
//! with sin x in place of cos x, so that small deviations of Ns from Ng are penalised less.
//!
//! Planar form:
//!   g = clamp(min(1, cos(x + y) / (max(ε, cos y) · max(ε, sin x))), 0, 1),
//!   G = −g³ + g² + g (smoothing on) or G = g (off).
//! Vector form: cos(x + y) = Ng·ωi, cos y = Ns·ωi, sin x = |Ng × Ns|.
//!
//! ε = 1e-9 guards both factors as MoonRay guards its divisions. At x = 0 the guard makes the
//! ratio huge, so G = V: with no bump there is nothing to compensate.

use super::chiang::{fill, guarded_recip, smooth};
use crate::framework::Cosines;
use crate::grid::{Columns, Row};
use crate::params::Params;

/// The guard on both factors of the denominator.
pub const EPSILON: f32 = 1e-9;

/// G of MoonRay's sine compensation.
pub fn g(c: Cosines, p: &Params) -> f32 {
    let k = column(c.cos_x, c.sin_x, p);
    let ratio = c.cos_xy * k * guarded_recip(c.cos_y, EPSILON);
    let g = ratio.clamp(0.0, 1.0);
    if p.smoothing { smooth(g) } else { g }
}

/// The per-column factor 1 / max(ε, sin x).
pub(crate) fn column(_cos_x: f32, sin_x: f32, _p: &Params) -> f32 {
    guarded_recip(sin_x, EPSILON)
}

/// Fills one grid row; `cols.k` holds 1 / max(ε, sin x).
pub(crate) fn fill_row(out: &mut [f32], cols: &Columns, row: Row, smoothing: bool) {
    let inv_cos_y = guarded_recip(row.cos_y, EPSILON);
    if smoothing {
        fill::<true>(out, cols, row, inv_cos_y);
    } else {
        fill::<false>(out, cols, row, inv_cos_y);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framework::Point;
    use std::f32::consts::{FRAC_PI_3, FRAC_PI_6};

    const PI_12: f32 = std::f32::consts::PI / 12.0;

    #[test]
    fn hand_derived_values() {
        let on = Params::default();
        let off = Params {
            smoothing: false,
            ..on
        };
        // x = π/6 (sin x = 1/2), y = π/12: cos(π/4) / (cos(π/12) · 1/2) = 0.70711 / 0.48296
        // = 1.4641 > 1 → G = 1, where Chiang would give 0.70711 / (0.86603 · 0.96593) = 0.845.
        assert_eq!(g(Cosines::planar(Point::new(FRAC_PI_6, PI_12)), &on), 1.0);
        // x = π/3 (sin x = √3/2), y = π/12: cos(5π/12) / (cos(π/12) · √3/2)
        // = 0.2588190 / 0.8365163 = 0.3094011; smoothed: 0.3094011 + 0.0957290 − 0.0296187
        // = 0.3755114.
        let c = Cosines::planar(Point::new(FRAC_PI_3, PI_12));
        assert!((g(c, &off) - 0.309_401_1).abs() < 1e-6);
        assert!((g(c, &on) - 0.375_511_4).abs() < 1e-6);
        // x = 0: the guard gives G = V.
        assert_eq!(g(Cosines::planar(Point::new(0.0, 1.2)), &on), 1.0);
    }
}
