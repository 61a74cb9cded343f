//! Mitsuba 3's terms, from `src/bsdfs/normalmap.cpp`, `src/bsdfs/bumpmap.cpp` and
//! `src/bsdfs/normalmap_helpers.h` of mitsuba-renderer/mitsuba3 at v3.9.1:
//!
//! - The `normalmap` and `bumpmap` BSDFs wrap a nested BSDF and evaluate it in the perturbed
//!   frame. Both first mask the direction: `cos_theta(wo) · cos_theta(perturbed_wo) > 0`, wo
//!   measured from the unperturbed shading normal (the smooth interpolated normal, the
//!   framework's Ng under this profile) and from the perturbed one (Ns). Where the light lies
//!   between the two horizons the response is 0: the harsh cut, taken at the smooth normal.
//! - With `use_shadowing_function` (on by default) they multiply by
//!   `eval_shadow_terminator(perturbed_n, wo)`, Conty Estevez et al. 2019's GGX shadowing:
//!   α² = min(0.125 · tan²θ(Ns), 1), G = 2 / (1 + √(1 + α² · tan²θ(ωi))), both angles from the
//!   unperturbed normal, `Frame3f::tan_theta_2(v) = max(1 − v_z², 0) / v_z²`. Unlike Cycles'
//!   form there is no early return for equal normals and no guard at a grazing ωi: the mask
//!   takes ωi on the horizon (its product is 0, not above it).

use super::Dots;
use crate::ir::{Body, Expr, add, clamp, div, max, min, mul, num, select, sub, var};
use crate::technique::Technique;

/// `Frame3f::tan_theta_2` of a unit vector whose cosine to the frame's normal is `c`:
/// max(1 − c², 0) / c² (+∞ on the horizon).
pub fn tan_theta_2(c: f32) -> f32 {
    (1.0 - c * c).max(0.0) / (c * c)
}

/// The mask `normalmap` and `bumpmap` put on every direction: ωi on the same side of the
/// smooth normal and of Ns.
fn same_side(d: Dots) -> bool {
    d.ng_wi * d.ns_wi > 0.0
}

/// `use_shadowing_function = false`: the mask alone.
pub fn uncorrected(d: Dots) -> f32 {
    if same_side(d) { 1.0 } else { 0.0 }
}

/// `use_shadowing_function = true`: the mask times `eval_shadow_terminator`.
pub fn shadow_terminator(d: Dots) -> f32 {
    if !same_side(d) {
        return 0.0;
    }
    let alpha2 = (0.125 * tan_theta_2(d.ng_ns)).min(1.0);
    let g = 2.0 / (1.0 + (1.0 + alpha2 * tan_theta_2(d.ng_wi)).sqrt());
    if g.is_nan() { 0.0 } else { g.clamp(0.0, 1.0) }
}

/// The snippet body of each term Mitsuba ships, step for step as the functions above compute
/// it; `None` for a technique it does not ship.
pub fn body(t: Technique) -> Option<Body> {
    let mut lets = vec![
        ("ng_wi", Expr::Dot("ng", "wi")),
        ("ns_wi", Expr::Dot("ns", "wi")),
    ];
    let mask = |then: Expr| {
        select(
            mul(var("ng_wi"), var("ns_wi")),
            num(0.0),
            false,
            then,
            num(0.0),
        )
    };
    let tan2 = |c: &'static str| {
        div(
            max(sub(num(1.0), mul(var(c), var(c))), num(0.0)),
            mul(var(c), var(c)),
        )
    };
    Some(match t {
        Technique::Harsh => Body::new(lets, mask(num(1.0))),
        Technique::Estevez => {
            lets.extend([
                ("ng_ns", Expr::Dot("ng", "ns")),
                ("alpha2", min(mul(num(0.125), tan2("ng_ns")), num(1.0))),
                (
                    "g",
                    div(
                        num(2.0),
                        add(
                            num(1.0),
                            Expr::Sqrt(add(num(1.0), mul(var("alpha2"), tan2("ng_wi"))).into()),
                        ),
                    ),
                ),
            ]);
            Body::new(lets, mask(clamp(var("g"), 0.0, 1.0)))
        }
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framework::Point;

    #[test]
    fn values_derived_by_hand() {
        // Equal normals: tan²(0) = 0, so α² = 0 and G = 2 / (1 + 1) = 1 wherever the light is
        // above; Mitsuba has no early return, the formula itself gives 1.
        let d = Dots::planar(Point::new(0.0, 1.2));
        assert_eq!(shadow_terminator(d), 1.0);
        // x = 60°: tan² = 3, α² = 0.375; ωi at 30° from Ng: tan² = 1/3, so
        // G = 2 / (1 + √(1 + 0.125)) = 0.970_8...
        let d = Dots::planar(Point::new(60f32.to_radians(), -30f32.to_radians()));
        let want = 2.0 / (1.0 + (1.125f64).sqrt());
        assert!((f64::from(shadow_terminator(d)) - want).abs() < 1e-6);
        // x = 80°: tan² = 32.2, α² clamps to 1; ωi at 85° from Ng: tan² = 130.6,
        // G = 2 / (1 + √131.6) = 0.160_3...
        let d = Dots::planar(Point::new(80f32.to_radians(), 5f32.to_radians()));
        let t = 85f64.to_radians().tan().powi(2);
        let want = 2.0 / (1.0 + (1.0 + t).sqrt());
        assert!((f64::from(shadow_terminator(d)) - want).abs() < 1e-5);
    }

    #[test]
    fn the_mask_cuts_at_the_smooth_normal_s_horizon() {
        // Light just below Ng's horizon, above Ns's: the product of the cosines is negative.
        let d = Dots::planar(Point::new(0.3, 1.3));
        assert!(d.ng_wi < 0.0 && d.ns_wi > 0.0);
        assert_eq!(uncorrected(d), 0.0);
        assert_eq!(shadow_terminator(d), 0.0);
        // On the horizon exactly: the product is 0, not above it.
        let on = Dots {
            ng_ns: 0.9,
            ng_wi: 0.0,
            ns_wi: 0.4,
            sin_x: 0.43,
        };
        assert_eq!(shadow_terminator(on), 0.0);
        // Below both: the mask lets it through; the nested BSDF's own cosine is what darkens.
        let below = Dots {
            ng_ns: 0.9,
            ng_wi: -0.2,
            ns_wi: -0.1,
            sin_x: 0.43,
        };
        assert_eq!(uncorrected(below), 1.0);
    }

    #[test]
    fn degenerate_input_stays_in_range() {
        for d in [
            Dots {
                ng_ns: 0.0,
                ng_wi: 0.5,
                ns_wi: 0.5,
                sin_x: 1.0,
            },
            Dots {
                ng_ns: f32::NAN,
                ng_wi: 0.5,
                ns_wi: 0.5,
                sin_x: 1.0,
            },
            Dots {
                ng_ns: 1.0,
                ng_wi: 1e-30,
                ns_wi: 1e-30,
                sin_x: 0.0,
            },
        ] {
            let g = shadow_terminator(d);
            assert!((0.0..=1.0).contains(&g), "{d:?}: {g}");
        }
    }
}
