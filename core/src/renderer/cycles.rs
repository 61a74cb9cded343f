//! Blender Cycles' terms, from `intern/cycles/kernel/closure/bsdf.h` (read on its main branch,
//! 2025) and `intern/cycles/util/math_fast.h`:
//!
//! - `bump_shadowing_term`: Cycles' "Ng" is the shader's smooth interpolated normal N (the
//!   framework's Ng) and its "N" the closure's bumped normal (the framework's Ns). It returns
//!   1 when the two are equal, 0 when (N·I)(N·Ns)(Ns·I) < 0 (the direction is below the smooth
//!   surface on the shading side), and for diffuse closures with Bump Map Correction on, the
//!   GGX shadowing of Conty Estevez et al. 2019 with α² = saturate((1/cos_d² − 1)/8),
//!   cos_i = |N·I|, cos_d = |N·Ns| (1 if either is ≥ 1, 0 if cos_i < 1e-6).
//! - Releases before 4.x used Chiang et al.'s term: g = (Ng·I)/((N·I)(Ng·N)) (safe division),
//!   1 if g ≥ 1, 0 if g < 0, else −g³ + g² + g.
//! - The shading offset (the object's Shadow Terminator "Shading Offset" s, from appleseed):
//!   `shift_cos_in(c, f) = max(cos(f · acos(min(c, 1))), 0) / c` with f = 1/(1 − s/2) and c the
//!   light direction against the closure's normal, acos by `fast_acosf`.

use super::Dots;
use std::f32::consts::FRAC_PI_2;

/// Cycles' `fast_acosf` (after a polynomial from pouet.net, as OpenImageIO has it): at most
/// 4.5e-5 from acos. Its constants as f32 (1.5707963267 is π/2 in f32).
pub fn fast_acosf(x: f32) -> f32 {
    let f = x.abs();
    // Clamp and crush denormals.
    let m = if f < 1.0 { 1.0 - (1.0 - f) } else { 1.0 };
    let a = (1.0 - m).sqrt()
        * (FRAC_PI_2 + m * (-0.213_300_99 + m * (0.077_980_48 + m * -0.021_640_95)));
    if x < 0.0 { std::f32::consts::PI - a } else { a }
}

/// The hemisphere test every closure gets: 0 when (N·I)(N·Ns)(Ns·I) < 0, else 1.
fn hemisphere(d: Dots) -> f32 {
    if d.ng_wi * d.ng_ns * d.ns_wi < 0.0 {
        0.0
    } else {
        1.0
    }
}

/// Bump Map Correction off: only the hemisphere test (the harsh cut, for a reflecting diffuse
/// closure).
pub fn uncorrected(d: Dots) -> f32 {
    if d.ng_ns >= 1.0 { 1.0 } else { hemisphere(d) }
}

/// `bump_shadowing_term` of a diffuse closure with Bump Map Correction on (Cycles 4.x).
pub fn bump_shadowing_term(d: Dots) -> f32 {
    // `isequal(sc->N, sd->N)`: for unit vectors, N·Ns ≥ 1 in f32.
    if d.ng_ns >= 1.0 {
        return 1.0;
    }
    if hemisphere(d) == 0.0 {
        return 0.0;
    }
    let cos_i = d.ng_wi.abs();
    let cos_d = d.ng_ns.abs();
    if cos_d >= 1.0 || cos_i >= 1.0 {
        return 1.0;
    }
    if cos_i < 1e-6 {
        return 0.0;
    }
    let tan2_d = 1.0 / (cos_d * cos_d) - 1.0;
    let alpha2 = (0.125 * tan2_d).clamp(0.0, 1.0);
    // bsdf_G<GGX>(α², cos_i) = 1 / (1 + Λ), Λ = (√(1 + α²(1/cos_i² − 1)) − 1) / 2.
    let lambda = ((1.0 + alpha2 * (1.0 / (cos_i * cos_i) - 1.0)).sqrt() - 1.0) * 0.5;
    let g = 1.0 / (1.0 + lambda);
    if g.is_nan() { 0.0 } else { g.clamp(0.0, 1.0) }
}

/// The term of Cycles before 4.x (Chiang et al. 2019): g = (Ng·I)/((N·I)(Ng·N)) with Ng
/// flipped when N·I < 0, 1 if g ≥ 1, 0 if g < 0 (and for a zero divisor, as `safe_divide`
/// gives 0), else −g³ + g² + g.
pub fn legacy_chiang(d: Dots) -> f32 {
    let flip = if d.ns_wi < 0.0 { -1.0 } else { 1.0 };
    let divisor = d.ns_wi * (flip * d.ng_ns);
    let g = if divisor != 0.0 {
        (flip * d.ng_wi) / divisor
    } else {
        0.0
    };
    if g >= 1.0 {
        return 1.0;
    }
    if g.is_nan() || g < 0.0 {
        return 0.0;
    }
    let g2 = g * g;
    -g2 * g + g2 + g
}

/// The shading offset: `shift_cos_in(Ns·wi, 1/(1 − s/2))`, 0 where the light is below Ns.
pub fn shift_cos_in(d: Dots, s: f32) -> f32 {
    let f = 1.0 / (1.0 - 0.5 * s);
    let c = d.ns_wi.min(1.0);
    if c.is_nan() || c <= 0.0 {
        return 0.0;
    }
    let v = (fast_acosf(c) * f).cos().max(0.0) / c;
    if v.is_finite() {
        v.clamp(0.0, 1.0)
    } else {
        0.0
    }
}
