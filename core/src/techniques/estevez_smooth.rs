//! Blender Cycles 4.5's variant of Conty Estevez et al. 2019: both angles, the bump's and the
//! light's, are measured against the smooth (interpolated) normal N instead of the true
//! geometric normal Ng; the cull below Ng stays.
//!
//! In the planar framework there is no tessellation, N = Ng, and it is Conty Estevez exactly:
//!   α² = clamp(tan²x / 8, 0, 1),  G = V · 2 / (1 + sqrt(1 + α² tan²(x + y))).
//! With a smooth normal (see [`crate::Technique::g_vector_smooth`]) it is that formula with
//! x = ∠(Ns, N) and ∠(N, ωi) for x + y, times V = [Ng·ωi > 0]. On a tessellated surface without a
//! bump map Ns = N, so α² = 0 and G = V: it does nothing for faceting terminators, which the
//! preview's low-poly surface shows.

use super::estevez;
use super::{Columns, Info, Row, Spec, Uses};
use crate::framework::{Cosines, Point};
use crate::ir::Body;
use crate::params::Params;

/// Conty Estevez measured from the smooth normal.
pub struct EstevezSmooth;

static INFO: Info = Info {
    id: "estevez-smooth",
    aliases: &["cycles", "ggx-smooth"],
    name: "Estevez (smooth N)",
    formula: "Conty Estevez with x and ∠(N, ωi) measured from the smooth normal N (N = Ng in the plane); V from Ng",
    citation: "Blender Cycles 4.5's Conty Estevez et al. 2019, measured from the smooth normal",
    moonray: None,
    lesson: Some(
        "On a tessellated surface without a bump map it does nothing: see the Low-poly preview.",
    ),
    uses: Uses {
        clamp_alpha2: true,
        ..Uses::NOTHING
    },
    culls: true,
    colour: [240, 228, 66],
    introduces: &[],
};

impl Spec for EstevezSmooth {
    fn info(&self) -> &'static Info {
        &INFO
    }

    /// In the planar framework (N = Ng): Conty Estevez.
    fn g(&self, c: Cosines, p: &Params) -> f32 {
        estevez::g(c, p)
    }

    fn reads_smooth_normal(&self) -> bool {
        true
    }

    /// Conty Estevez on the cosines measured from the smooth normal, times the true visibility.
    fn g_smooth(&self, from_ng: Cosines, from_smooth: Cosines, p: &Params) -> f32 {
        if from_ng.visible() {
            estevez::g(from_smooth, p)
        } else {
            0.0
        }
    }

    /// As Conty Estevez: α² per column.
    fn column(&self, cos_x: f32, sin_x: f32, p: &Params) -> f32 {
        estevez::alpha2(cos_x, sin_x, p)
    }

    /// As Conty Estevez.
    fn fill_row(&self, out: &mut [f32], cols: &Columns, row: Row, _p: &Params) {
        estevez::fill_row(out, cols, row);
    }

    /// As Conty Estevez; the caller passes the smooth normal as `ng` (see the notes).
    fn body(&self, p: &Params) -> Body {
        estevez::body(p)
    }

    fn snippet_notes(&self) -> &'static [&'static str] {
        &[
            "For Cycles 4.5's behaviour pass the smooth (interpolated) normal as ng, and multiply by",
            "[dot(true Ng, wi) > 0] yourself: both angles are measured from the smooth normal.",
        ]
    }

    fn why(&self, _at: Point, c: Cosines, p: &Params) -> String {
        estevez::why(c, p)
    }
}
