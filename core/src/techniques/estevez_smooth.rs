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
use crate::framework::Cosines;
use crate::grid::{Columns, Row};
use crate::params::Params;

/// G in the planar framework (N = Ng): Conty Estevez.
pub fn g(c: Cosines, p: &Params) -> f32 {
    estevez::g(c, p)
}

/// G given the cosines measured from the smooth normal and the true visibility.
pub fn g_smooth(from_smooth: Cosines, visible: bool, p: &Params) -> f32 {
    if visible {
        estevez::g(from_smooth, p)
    } else {
        0.0
    }
}

/// As Conty Estevez: α² per column.
pub(crate) fn column(cos_x: f32, sin_x: f32, p: &Params) -> f32 {
    estevez::column(cos_x, sin_x, p)
}

/// As Conty Estevez.
pub(crate) fn fill_row(out: &mut [f32], cols: &Columns, row: Row) {
    estevez::fill_row(out, cols, row);
}
