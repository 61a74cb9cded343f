//! Blender Cycles' terms, from `src/kernel/closure/bsdf.h` (`bump_shadowing_term`,
//! `shift_cos_in`, `bsdf_eval`) and `src/util/math_fast.h` of the Cycles repository (Blender's
//! `intern/cycles/`), read at blender/cycles 97dbe6f5 (2026-07-13):
//!
//! - `bump_shadowing_term`: Cycles' "Ns" (`sd->N`) is the shader's smooth interpolated normal
//!   (the framework's Ng) and its "N" (`sc->N`) the closure's bumped normal (the framework's
//!   Ns). It returns 1 when the two are equal (`isequal`), 0 when (N·I)(N·Ns)(Ns·I) < 0 (the
//!   direction is on the wrong side of the smooth surface), and for diffuse closures with Bump
//!   Map Correction on, the GGX shadowing of Conty Estevez et al. 2019 with
//!   α² = saturate((1/cos_d² − 1)/8), cos_i = |Ns·I|, cos_d = |Ns·N| (1 if either is ≥ 1, 0 if
//!   cos_i < 1e-6). `bsdf_eval` multiplies every closure by it.
//! - Before Cycles commit 11e282522 (2025-03-25, "Replace bump correction algorithm to better
//!   respect normal maps"; Blender 4.5), the term was Chiang et al.'s, applied to diffuse
//!   closures with Bump Map Correction on and N ≠ Ns: g = (Ns·I)/((N·I)(Ns·N)) with Ns flipped
//!   when N·I < 0 (safe division), 1 if g ≥ 1, 0 if g < 0, else −g³ + g² + g.
//! - The shading offset (the object's Shadow Terminator "Shading Offset" s, from appleseed):
//!   `bsdf_eval` multiplies by `shift_cos_in(c, f) = max(cos(f · acos(min(c, 1))), 0) / c` with
//!   f = 1/(1 − s/2) and c = N·I ≥ 0, acos by `fast_acosf`, on top of `bump_shadowing_term`.
//!
//! `isequal` compares the two normals exactly; from dot products it is |Ng × Ns| = 0 with
//! Ng·Ns > 0 ([`Dots::same_normals`]), what exactly equal vectors give.

use super::Dots;
use crate::expr::parse::Func;
use crate::ir::{Body, Expr, add, clamp, div, max, min, mul, num, select, sub, var};
use crate::technique::Technique;
use std::f32::consts::{FRAC_PI_2, PI};

/// Cycles' `fast_acosf` (after a polynomial from pouet.net, as OpenImageIO has it): at most
/// 4.5e-5 from acos. Its constants as f32 (1.5707963267 is π/2 in f32).
pub fn fast_acosf(x: f32) -> f32 {
    let f = x.abs();
    // Clamp and crush denormals.
    let m = if f < 1.0 { 1.0 - (1.0 - f) } else { 1.0 };
    let a = (1.0 - m).sqrt()
        * (FRAC_PI_2 + m * (-0.213_300_99 + m * (0.077_980_48 + m * -0.021_640_95)));
    if x < 0.0 { PI - a } else { a }
}

/// The hemisphere test every closure gets: 0 when (N·I)(N·Ns)(Ns·I) < 0, else 1.
fn hemisphere(d: Dots) -> f32 {
    if d.ng_wi * d.ng_ns * d.ns_wi < 0.0 {
        0.0
    } else {
        1.0
    }
}

/// `bump_shadowing_term` of a closure it does not soften (Bump Map Correction off): 1 for
/// equal normals, else the hemisphere test alone (the harsh cut, for a reflecting closure).
pub fn uncorrected(d: Dots) -> f32 {
    if d.same_normals() { 1.0 } else { hemisphere(d) }
}

/// `bump_shadowing_term` of a diffuse closure with Bump Map Correction on (Blender 4.5 on).
pub fn bump_shadowing_term(d: Dots) -> f32 {
    if d.same_normals() {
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

/// The term before Blender 4.5 (Chiang et al. 2019), skipped (1) for equal normals:
/// g = (Ng·I)/((N·I)(Ng·N)) with Ng flipped when N·I < 0, 1 if g ≥ 1, 0 if g < 0 (and for a
/// zero divisor, as `safe_divide` gives 0), else −g³ + g² + g.
pub fn legacy_chiang(d: Dots) -> f32 {
    if d.same_normals() {
        return 1.0;
    }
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

/// The shading offset's frequency multiplier 1/(1 − s/2) for the offset s.
pub fn frequency(s: f32) -> f32 {
    1.0 / (1.0 - 0.5 * s)
}

/// The shading offset with Bump Map Correction off, as `bsdf_eval` applies it: the hemisphere
/// test of [`uncorrected`] times `shift_cos_in(Ns·wi, 1/(1 − s/2))`, 0 where the light is
/// below Ns.
pub fn shift_cos_in(d: Dots, s: f32) -> f32 {
    let f = frequency(s);
    let c = d.ns_wi.min(1.0);
    if c.is_nan() || c <= 0.0 || uncorrected(d) == 0.0 {
        return 0.0;
    }
    let v = (fast_acosf(c) * f).cos().max(0.0) / c;
    if v.is_finite() {
        v.clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// The snippet body of each term Cycles ships, step for step as the functions above compute
/// it (`s` the shading offset, for [`Technique::ShadingOffset`]); `None` for a technique
/// Cycles does not ship.
pub fn body(t: Technique, s: f32) -> Option<Body> {
    Some(match t {
        Technique::Harsh => Body::new(dots(), equal_normals(hemisphere_test(num(1.0)))),
        Technique::Estevez => bump_shadowing_body(),
        Technique::Chiang => legacy_chiang_body(),
        Technique::ShadingOffset => shift_cos_in_body(s),
        _ => return None,
    })
}

/// |e|.
fn abs(e: Expr) -> Expr {
    Expr::Call(Func::Abs, vec![e])
}

/// `a < b ? then : otherwise`, written as the IR's `b > a`.
fn less(a: Expr, b: Expr, then: Expr, otherwise: Expr) -> Expr {
    select(b, a, false, then, otherwise)
}

/// The three dot products, as `let`s.
fn dots() -> Vec<(&'static str, Expr)> {
    vec![
        ("ng_ns", Expr::Dot("ng", "ns")),
        ("ng_wi", Expr::Dot("ng", "wi")),
        ("ns_wi", Expr::Dot("ns", "wi")),
    ]
}

/// The hemisphere test: 0 when (N·I)(N·Ns)(Ns·I) < 0, else `otherwise`.
fn hemisphere_test(otherwise: Expr) -> Expr {
    let product = mul(mul(var("ng_wi"), var("ng_ns")), var("ns_wi"));
    less(product, num(0.0), num(0.0), otherwise)
}

/// 1 when the two normals are equal (|Ng × Ns| = 0 with Ng·Ns > 0, as [`Dots::same_normals`]
/// reads `isequal`), else `otherwise`.
fn equal_normals(otherwise: Expr) -> Expr {
    equal_normals_or(num(1.0), otherwise)
}

/// `equal` when the two normals are equal (see [`equal_normals`]), else `otherwise`.
fn equal_normals_or(equal: Expr, otherwise: Expr) -> Expr {
    let parallel = select(var("ng_ns"), num(0.0), false, equal, otherwise.clone());
    select(
        Expr::CrossLen("ng", "ns"),
        num(0.0),
        false,
        otherwise,
        parallel,
    )
}

/// [`bump_shadowing_term`]'s body.
fn bump_shadowing_body() -> Body {
    let mut lets = dots();
    let recip_minus_1 = |c: &'static str| sub(div(num(1.0), mul(var(c), var(c))), num(1.0));
    let root = Expr::Sqrt(add(num(1.0), mul(var("alpha2"), recip_minus_1("cos_i"))).into());
    lets.extend([
        ("cos_i", abs(var("ng_wi"))),
        ("cos_d", abs(var("ng_ns"))),
        ("tan2_d", recip_minus_1("cos_d")),
        ("alpha2", clamp(mul(num(0.125), var("tan2_d")), 0.0, 1.0)),
        ("lambda", mul(sub(root, num(1.0)), num(0.5))),
        ("g", div(num(1.0), add(num(1.0), var("lambda")))),
    ]);
    let one_or = |c: &'static str, otherwise| select(var(c), num(1.0), true, num(1.0), otherwise);
    let shadowing = less(var("cos_i"), num(1e-6), num(0.0), clamp(var("g"), 0.0, 1.0));
    let result = equal_normals(hemisphere_test(one_or("cos_d", one_or("cos_i", shadowing))));
    Body::new(lets, result)
}

/// [`legacy_chiang`]'s body.
fn legacy_chiang_body() -> Body {
    let mut lets = dots();
    let ratio = div(mul(var("flip"), var("ng_wi")), var("divisor"));
    lets.extend([
        ("flip", less(var("ns_wi"), num(0.0), num(-1.0), num(1.0))),
        ("divisor", mul(var("ns_wi"), mul(var("flip"), var("ng_ns")))),
        // safe_divide: 0 for a zero divisor.
        (
            "g",
            select(abs(var("divisor")), num(0.0), false, ratio, num(0.0)),
        ),
        ("g2", mul(var("g"), var("g"))),
    ]);
    let smooth = add(
        add(mul(Expr::Neg(var("g2").into()), var("g")), var("g2")),
        var("g"),
    );
    let below = less(var("g"), num(0.0), num(0.0), smooth);
    let result = select(var("g"), num(1.0), true, num(1.0), below);
    Body::new(lets, equal_normals(result))
}

/// [`shift_cos_in`]'s body, with [`fast_acosf`] written out.
fn shift_cos_in_body(s: f32) -> Body {
    let m = || var("m");
    let poly = add(
        num(-0.213_300_99),
        mul(m(), add(num(0.077_980_48), mul(m(), num(-0.021_640_95)))),
    );
    let a = mul(
        Expr::Sqrt(sub(num(1.0), m()).into()),
        add(num(FRAC_PI_2), mul(m(), poly)),
    );
    let shifted = Expr::Cos(mul(var("angle"), num(frequency(s))).into());
    let mut lets = dots();
    lets.extend([
        ("c", min(var("ns_wi"), num(1.0))),
        ("f", abs(var("c"))),
        // Clamp and crush denormals, as fast_acosf does.
        (
            "m",
            less(
                var("f"),
                num(1.0),
                sub(num(1.0), sub(num(1.0), var("f"))),
                num(1.0),
            ),
        ),
        ("a", a),
        (
            "angle",
            less(var("c"), num(0.0), sub(num(PI), var("a")), var("a")),
        ),
        ("v", div(max(shifted, num(0.0)), var("c"))),
    ]);
    let offset = select(
        var("c"),
        num(0.0),
        false,
        clamp(var("v"), 0.0, 1.0),
        num(0.0),
    );
    // bump_shadowing_term (1 for equal normals, else the hemisphere test) times the offset.
    Body::new(
        lets,
        equal_normals_or(offset.clone(), hemisphere_test(offset)),
    )
}
