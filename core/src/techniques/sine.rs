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

use super::chiang::{fill_ratio_row, guarded_recip, ratio_body, ratio_g, why_ratio};
use super::{Columns, Info, Row, Spec, Uses};
use crate::framework::{Cosines, Point};
use crate::ir::{Body, cos_sin_x, var};
use crate::params::Params;

/// The guard on both factors of the denominator.
pub const EPSILON: f32 = 1e-9;

/// MoonRay's sine compensation.
pub struct Sine;

static INFO: Info = Info {
    id: "sine",
    aliases: &["sine-compensation"],
    name: "Sine",
    formula: "g = clamp(min(1, cos(x+y) / (max(ε, cos y) · max(ε, sin x))), 0, 1); G = V · (−g³ + g² + g)",
    citation: "MoonRay's sine compensation (Chiang 2019 with sin x for cos x)",
    moonray: Some("sine compensation"),
    lesson: None,
    uses: Uses {
        smoothing: true,
        ..Uses::NOTHING
    },
    culls: true,
    colour: [204, 121, 167],
    introduces: &[],
};

impl Spec for Sine {
    fn info(&self) -> &'static Info {
        &INFO
    }

    fn g(&self, c: Cosines, p: &Params) -> f32 {
        g(c, p)
    }

    /// 1 / max(ε, sin x).
    fn column(&self, _cos_x: f32, sin_x: f32, _p: &Params) -> f32 {
        guarded_recip(sin_x, EPSILON)
    }

    /// `cols.k` holds 1 / max(ε, sin x).
    fn fill_row(&self, out: &mut [f32], cols: &Columns, row: Row, p: &Params) {
        fill_ratio_row(out, cols, row, EPSILON, p.smoothing);
    }

    fn body(&self, p: &Params) -> Body {
        let per_x = |lets: &mut Vec<_>| {
            cos_sin_x(lets);
            var("sin_x")
        };
        ratio_body(per_x, EPSILON, p.smoothing)
    }

    fn why(&self, _at: Point, c: Cosines, p: &Params) -> String {
        why_ratio(c, c.sin_x, EPSILON, p.smoothing, "sin x")
    }
}

/// G of MoonRay's sine compensation.
pub fn g(c: Cosines, p: &Params) -> f32 {
    ratio_g(c.sin_x, c, EPSILON, p.smoothing)
}

#[cfg(test)]
mod tests {
    use super::*;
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
