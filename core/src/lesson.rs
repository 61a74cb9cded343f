//! The numbers a lesson on the talk reads off the techniques: how wide a targeted technique's
//! band is at a column, and the "Now you" task that ends the window's tour — "make the band 5°
//! wide at x = 30° without dimming any light more than 15° from the horizon" — checked from
//! the technique itself, never from text.
//!
//! A targeted technique declares its band ([`crate::techniques::Spec::band`]): the largest
//! cos(x + y) = d at which it changes anything. Above the horizon x + y = π/2 that is an
//! angle of asin d (cos(x + y) = d at x + y = π/2 − asin d); for DreamWorks' listing,
//! d = lerp(sin(α + δ), sin α, cos x), so the band is α wide at x = 0 and α + δ at x = π/2
//! (Deshmukh & Green 2020, §3).

use crate::{Field, GridSize, Params, Quantity, Technique, TechniqueRef};

/// The width of a targeted technique's band at column `x` (radians), in radians: the angle
/// from the geometric horizon down to where the technique stops changing light, asin of its
/// declared band. None for a technique that declares none.
pub fn band_width(technique: &TechniqueRef, x: f32, p: &Params) -> Option<f32> {
    let d = technique.band(x.cos(), p)?;
    Some(d.clamp(0.0, 1.0).asin())
}

/// A task on DreamWorks' band: its width at one column, and a region far from the horizon it
/// must leave alone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Task {
    /// The column, radians.
    pub x: f32,
    /// The band's width asked for there, degrees.
    pub band_deg: f32,
    /// How close counts, degrees.
    pub tolerance_deg: f32,
    /// Light further than this from the horizon (degrees) must keep G = 1.
    pub far_deg: f32,
}

/// The tour's last step: a 5° band at x = 30°, within a quarter degree, and nothing dimmed
/// more than 15° from the horizon.
pub const NOW_YOU: Task = Task {
    x: std::f32::consts::FRAC_PI_6,
    band_deg: 5.0,
    tolerance_deg: 0.25,
    far_deg: 15.0,
};

/// How a task stands at some parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskCheck {
    /// The band's width at the task's column, degrees.
    pub band_deg: f32,
    /// The most any cell further than the limit from the horizon is dimmed: max 1 − G there.
    pub far_loss: f32,
    /// The width is within the tolerance.
    pub band_ok: bool,
    /// Nothing far from the horizon is dimmed (by more than 1e-4).
    pub far_ok: bool,
}

impl TaskCheck {
    /// Both parts met.
    pub fn met(&self) -> bool {
        self.band_ok && self.far_ok
    }
}

impl Task {
    /// The task checked for DreamWorks at `p`: the band from the technique's own declaration,
    /// the far region over every cell of a `size` grid with |x + y| ≤ π/2 − the limit (the
    /// light at least that far from the horizon, on either side of Ng).
    pub fn check(&self, p: &Params, size: GridSize) -> TaskCheck {
        let dw = TechniqueRef::from(Technique::DreamWorks);
        let band_deg = band_width(&dw, self.x, p).map_or(0.0, f32::to_degrees);
        let grid = Field::new(dw, *p, Quantity::G).evaluate(size);
        let limit = std::f32::consts::FRAC_PI_2 - self.far_deg.to_radians();
        let far_loss = (0..size.height)
            .flat_map(|j| (0..size.width).map(move |i| (i, j)))
            .filter(|&(i, j)| (size.x(i) + size.y(j)).abs() <= limit)
            .map(|(i, j)| 1.0 - grid.at(i, j))
            .fold(0.0f32, f32::max);
        TaskCheck {
            band_deg,
            far_loss,
            band_ok: (band_deg - self.band_deg).abs() <= self.tolerance_deg,
            far_ok: far_loss <= 1e-4,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Point;

    /// The band's width is where G reaches 1, found by walking down from the horizon in the
    /// technique itself: at x = 0 it is α, at x → π/2 it is α + δ, as the talk's listing says.
    #[test]
    fn the_band_is_where_g_reaches_one() {
        let dw = TechniqueRef::from(Technique::DreamWorks);
        for (alpha, delta) in [(0.05, 0.1), (0.02, 0.13), (0.2, 0.0), (0.3, 0.25)] {
            let p = Params {
                alpha,
                delta,
                ..Params::default()
            };
            for x in [0.0, 0.3, std::f32::consts::FRAC_PI_6, 1.0, 1.5] {
                let width = band_width(&dw, x, &p).unwrap();
                // Walk down from the horizon until G is 1.
                let horizon = std::f32::consts::FRAC_PI_2 - x;
                let step = 1e-5;
                let mut y = horizon - step;
                while dw.g_planar(Point::new(x, y), &p) < 1.0 - 1e-6 {
                    y -= step;
                }
                let walked = horizon - y;
                assert!(
                    (walked - width).abs() < 2e-3,
                    "α {alpha} δ {delta} x {x}: {walked} vs {width}"
                );
            }
            let at0 = band_width(&dw, 0.0, &p).unwrap();
            assert!((at0 - alpha).abs() < 1e-5, "{at0} vs α = {alpha}");
            let at_edge = band_width(&dw, std::f32::consts::FRAC_PI_2, &p).unwrap();
            assert!((at_edge - (alpha + delta)).abs() < 1e-4, "{at_edge}");
        }
        assert_eq!(
            band_width(&Technique::Chiang.into(), 0.5, &Params::default()),
            None
        );
    }

    /// The talk's parameters give a band too narrow at x = 30° (3.6°);
    /// parameters worked out by hand meet the task; a band as wide as it asks but with
    /// α + δ past 15° dims light too far from the horizon.
    #[test]
    fn now_you_turns_green_only_when_both_parts_are_met() {
        let size = GridSize::square(256).unwrap();
        let at = |alpha: f32, delta: f32| {
            NOW_YOU.check(
                &Params {
                    alpha,
                    delta,
                    ..Params::default()
                },
                size,
            )
        };
        // At x = 30°, d = (1 − cos 30°) sin(α + δ) + cos 30° sin α. With δ = 0 the band is α
        // wide everywhere: α = 5° meets the task.
        let five = 5f32.to_radians();
        let met = at(five, 0.0);
        assert!(met.met(), "{met:?}");
        assert!((met.band_deg - 5.0).abs() < 1e-3, "{met:?}");
        // The talk's own: α = 2.86°, δ = 5.73°, so 3.6° at 30°: too narrow.
        let paper = at(0.05, 0.1);
        assert!(!paper.band_ok && paper.far_ok, "{paper:?}");
        // A 5° band at 30° from a small α and a huge δ: the band reaches α + δ = 25° at
        // x → π/2, dimming light far from the horizon there.
        let cos30 = std::f32::consts::FRAC_PI_6.cos();
        let alpha = 2f32.to_radians();
        // Solve (1 − c) sin(α + δ) + c sin α = sin 5° for δ.
        let s = (five.sin() - cos30 * alpha.sin()) / (1.0 - cos30);
        let delta = s.asin() - alpha;
        let wide = at(alpha, delta);
        assert!(wide.band_ok, "{wide:?}");
        assert!(!wide.far_ok && wide.far_loss > 0.1, "{wide:?}");
        assert!(!wide.met());
    }
}
