//! MoonRay's shadow-terminator fixes, as its two code paths compute them:
//! `lib/rendering/shading/bsdf/BsdfSlice.cc` (`BsdfSlice::computeShadowTerminatorFix`, scalar
//! C++) and `lib/rendering/shading/ispc/bsdf/BsdfSlice.ispc` (the vectorised path), chosen by
//! the scene variable `shadow_terminator_fix` (Off, Custom, Sine compensation, GGX, Cosine
//! compensation). Read at dreamworksanimation/moonray 7330447a (2025-05-20).
//!
//! Every lobe that calls `computeShadowTerminatorFix` multiplies by it: the diffuse-type ones
//! (Lambert's reflection, Oren–Nayar, flat diffuse, toon, retro-reflection, eye caustic, the
//! DWA and Kajiya–Kay fabrics) and the microfacet ones (Cook–Torrance and its variants,
//! Ashikhmin–Shirley, Ward).
//!
//! The two paths differ in three places: the custom fix's width at x = 0 is 0.14922 in C++
//! and 0.14944 in ISPC (both comments say sin(0.15) = 0.14944, which is right); the guard
//! `sEpsilon` is the float machine epsilon (2⁻²³ ≈ 1.19e-7) in C++ and 1e-6 in ISPC; and
//! GGX's `sqrt(1.0 + …)` is a double root in C++ (`1.0` is a double there) and a float one in
//! ISPC (where an unsuffixed `1.0` is a float). They disagree by up to 1.3e-3 in the custom
//! fix's G.
//!
//! Every function takes the unit vectors' dot products ([`super::Dots`]) and computes in f32 in
//! the sources' order.

use super::Dots;
use crate::expr::parse::Func;
use crate::ir::{Body, Expr, add, clamp, div, max, min, mul, num, sub, var};
use crate::technique::Technique;

/// The constants that differ between MoonRay's two code paths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Constants {
    /// The custom fix's width d at cos x = 0 (and 0.01999 at cos x = 1).
    pub width_at_0: f32,
    /// `sEpsilon`, the guard of the denominators and of GGX's cos I.
    pub epsilon: f32,
    /// Whether GGX's square root is taken in double.
    pub double_root: bool,
}

/// The ISPC path (`BsdfSlice.ispc`, `scene_rdl2` `ispc/Constants.isph`): what renders run.
pub const ISPC: Constants = Constants {
    width_at_0: 0.14944,
    epsilon: 1e-6,
    double_root: false,
};

/// The scalar C++ path (`BsdfSlice.cc`, `scene_rdl2` `common/math/Constants.h`).
pub const SCALAR: Constants = Constants {
    width_at_0: 0.14922,
    epsilon: f32::EPSILON,
    double_root: true,
};

/// The width at cos x = 1, both paths.
pub const WIDTH_AT_1: f32 = 0.01999;

/// "Custom" (Deshmukh & Green 2020): cosX = clamp(N·Ng, 0, 1),
/// d = A·(1 − cosX) + 0.01999·cosX, t = clamp(Ng·wi / d, 0, 1), G = t²(3 − 2t).
pub fn custom(d: Dots, k: Constants) -> f32 {
    let cos_x = d.ng_ns.clamp(0.0, 1.0);
    let width = k.width_at_0 * (1.0 - cos_x) + WIDTH_AT_1 * cos_x;
    let t = (d.ng_wi / width).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Chiang's g with its −g³ + g² + g smoothing; `deviation` is Ng·N (cosine compensation) or
/// |Ng × N| (sine compensation).
fn compensated(d: Dots, deviation: f32, k: Constants) -> f32 {
    let g = (d.ng_wi / (k.epsilon.max(d.ns_wi) * k.epsilon.max(deviation))).min(1.0);
    let g = if g.is_nan() { 0.0 } else { g.clamp(0.0, 1.0) };
    -(g * g * g) + g * g + g
}

/// "Cosine compensation" (Chiang et al. 2019):
/// G = clamp(min(1, Ng·wi / (max(ε, N·wi) · max(ε, Ng·N))), 0, 1), then −G³ + G² + G.
pub fn cosine(d: Dots, k: Constants) -> f32 {
    compensated(d, d.ng_ns, k)
}

/// "Sine compensation": the cosine compensation with |Ng × N| in place of Ng·N.
pub fn sine(d: Dots, k: Constants) -> f32 {
    compensated(d, d.sin_x, k)
}

/// "GGX" (Conty Estevez et al. 2019): cosD = min(|Ng·N|, 1), tan²D = (1 − cosD²)/cosD²,
/// α² = clamp(tan²D / 8, 0, 1), cosI = max(|Ng·wi|, ε), tan²I = (1 − cosI²)/cosI²,
/// G = 2 / (1 + √(1 + α² tan²I)), the root in double on the C++ path (see the module notes).
pub fn ggx(d: Dots, k: Constants) -> f32 {
    let cos_d = d.ng_ns.abs().min(1.0);
    let tan2_d = (1.0 - cos_d * cos_d) / (cos_d * cos_d);
    let alpha2 = (0.125 * tan2_d).clamp(0.0, 1.0);
    let cos_i = d.ng_wi.abs().max(k.epsilon);
    let tan2_i = (1.0 - cos_i * cos_i) / (cos_i * cos_i);
    let g = if k.double_root {
        (2.0 / (1.0 + (1.0 + f64::from(alpha2 * tan2_i)).sqrt())) as f32
    } else {
        2.0 / (1.0 + (1.0 + alpha2 * tan2_i).sqrt())
    };
    if g.is_nan() { 0.0 } else { g }
}

/// The snippet body of each fix MoonRay ships, step for step as the functions above compute it
/// (GGX's square root in f32 on both paths: the C++ path's double root differs by at most an
/// ulp of G).
/// `None` for a technique MoonRay does not ship.
pub fn body(t: Technique, k: Constants) -> Option<Body> {
    let dot = Expr::Dot;
    let compensated = |deviation: Expr| {
        let ratio = div(
            dot("ng", "wi"),
            mul(
                max(num(k.epsilon), dot("ns", "wi")),
                max(num(k.epsilon), deviation),
            ),
        );
        let lets = vec![("g", clamp(min(ratio, num(1.0)), 0.0, 1.0))];
        let g = || var("g");
        let result = add(
            add(Expr::Neg(mul(mul(g(), g()), g()).into()), mul(g(), g())),
            g(),
        );
        Body::new(lets, result)
    };
    Some(match t {
        Technique::None => Body::returning(num(1.0)),
        Technique::DreamWorks => {
            let lets = vec![
                ("cos_x", clamp(dot("ng", "ns"), 0.0, 1.0)),
                (
                    "d",
                    add(
                        mul(num(k.width_at_0), sub(num(1.0), var("cos_x"))),
                        mul(num(WIDTH_AT_1), var("cos_x")),
                    ),
                ),
                ("t", clamp(div(dot("ng", "wi"), var("d")), 0.0, 1.0)),
            ];
            let result = mul(
                mul(var("t"), var("t")),
                sub(num(3.0), mul(num(2.0), var("t"))),
            );
            Body::new(lets, result)
        }
        Technique::Chiang => compensated(dot("ng", "ns")),
        Technique::Sine => compensated(Expr::CrossLen("ng", "ns")),
        Technique::Estevez => {
            let abs = |e: Expr| Expr::Call(Func::Abs, vec![e]);
            let tan2 =
                |c: &'static str| div(sub(num(1.0), mul(var(c), var(c))), mul(var(c), var(c)));
            let lets = vec![
                ("cos_d", min(abs(dot("ng", "ns")), num(1.0))),
                ("tan2_d", tan2("cos_d")),
                ("alpha2", clamp(mul(num(0.125), var("tan2_d")), 0.0, 1.0)),
                ("cos_i", max(abs(dot("ng", "wi")), num(k.epsilon))),
                ("tan2_i", tan2("cos_i")),
            ];
            let root = Expr::Sqrt(add(num(1.0), mul(var("alpha2"), var("tan2_i"))).into());
            Body::new(lets, div(num(2.0), add(num(1.0), root)))
        }
        _ => return None,
    })
}
