//! Schüssler, Hanika, Jung & Dachsbacher 2017, "Microfacet-based Normal Mapping for Robust Monte
//! Carlo Path Tracing" (ACM TOG 36(6), SIGGRAPH Asia), the shadowing term G1p of the perturbed
//! facet, as appleseed implements it.
//!
//! Vector form: with the perturbed normal ωp = Ns, the geometric normal ωg = Ng, the tangent facet
//! ωt (perpendicular to ωp, in the plane of ωg and ωp, leaning the other way) and
//! ⟨a, b⟩ = max(a·b, 0):
//!   ap = ⟨ωi, ωp⟩ / ⟨ωp, ωg⟩,  at = ⟨ωi, ωt⟩ · sqrt(1 − ⟨ωp, ωg⟩²) / ⟨ωp, ωg⟩,
//!   G1p = H(ωi·ωp) · min(1, ⟨ωi, ωg⟩ / (ap + at)).
//!
//! Planar form, derived: Ng = (0, 0, 1), Ns = (sin x, 0, cos x), ωi = (sin(x+y), 0, cos(x+y)) and
//! ωt = (−cos x, 0, sin x) (⊥ Ns, facing up). Then ⟨ωi, ωp⟩ = cos y, ⟨ωp, ωg⟩ = cos x,
//! sqrt(1 − cos²x) = sin x and ωi·ωt = sin x cos(x+y) − cos x sin(x+y) = sin(−y) = −sin y, so
//! ap = cos y / cos x and at = max(−sin y, 0) · sin x / cos x, and multiplying through by cos x:
//!   G1p = 1{cos y > 0} · min(1, cos x · max(cos(x+y), 0) / (cos y + max(−sin y, 0) · sin x)).
//! For y ≥ 0 that is min(1, cos x cos(x+y) / cos y): Chiang's ratio with cos x moved to the
//! numerator, so it dims much more. In the shared cosines ωi·ωt = sin x cos(x+y) − cos x (ωi·t̂),
//! which holds for any vectors, coplanar or not. A zero denominator (cos y = 0 with y > 0) is
//! guarded by the smallest positive f32; cos x = 0 gives 0, the limit.

use super::{CULLED, Columns, Info, Row, Spec, Uses};
use crate::framework::{Cosines, Point};
use crate::ir::{
    Body, Expr, add, clamp, cos_sin_x, cos_xy, cos_y, div, max, min, mul, num, select, sub, var,
};
use crate::params::Params;

/// Schüssler et al. 2017's G1p.
pub struct Schussler;

static INFO: Info = Info {
    id: "schussler",
    aliases: &["g1p", "microfacet-normal-mapping"],
    name: "Schüssler",
    formula: "G1p = H(cos y) · min(1, cos x · max(cos(x+y), 0) / (cos y + max(−sin y, 0) · sin x))",
    citation: "Schüssler, Hanika, Jung & Dachsbacher 2017, \"Microfacet-based Normal Mapping for Robust Monte Carlo Path Tracing\", ACM TOG 36(6); as appleseed implements it",
    moonray: None,
    lesson: None,
    uses: Uses::NOTHING,
    culls: true,
    colour: [213, 94, 0],
    introduces: &[],
};

impl Spec for Schussler {
    fn info(&self) -> &'static Info {
        &INFO
    }

    /// G1p of Schüssler et al. 2017.
    fn g(&self, c: Cosines, _p: &Params) -> f32 {
        g1p(c.cos_x, c.sin_x, c.cos_y, c.cos_xy, wi_wt(c))
    }

    /// Fills one grid row: ωi·ωt = −sin y.
    fn fill_row(&self, out: &mut [f32], cols: &Columns, row: Row, _p: &Params) {
        let wi_wt = -row.sin_y;
        let uv = cols.cos_u.iter().zip(&cols.sin_u);
        for (((o, &cx), &sx), (&cu, &su)) in
            out.iter_mut().zip(&cols.cos_x).zip(&cols.sin_x).zip(uv)
        {
            let c = row.cos_xy(cu, su);
            *o = g1p(cx, sx, row.cos_y, c, wi_wt);
        }
    }

    fn body(&self, _p: &Params) -> Body {
        body()
    }

    fn why(&self, _at: Point, c: Cosines, _p: &Params) -> String {
        if !c.visible() {
            return CULLED.to_owned();
        }
        format!(
            "the tangent facet takes ωi·ωt = {:.3}; shadowing by the perturbed facet dims it",
            wi_wt(c)
        )
    }
}

#[inline(always)]
fn g1p(cos_x: f32, sin_x: f32, cos_y: f32, cos_xy: f32, wi_wt: f32) -> f32 {
    let ratio = cos_x * cos_xy.max(0.0) / (cos_y + wi_wt.max(0.0) * sin_x).max(f32::MIN_POSITIVE);
    if cos_y > 0.0 { ratio.min(1.0) } else { 0.0 }
}

/// ωi·ωt for the tangent facet ωt = sin x · Ng − cos x · t̂: sin x cos(x+y) − cos x (ωi·t̂).
pub fn wi_wt(c: Cosines) -> f32 {
    c.sin_x * c.cos_xy - c.cos_x * c.wi_t
}

/// The snippet body: ωi·t̂ from the vectors, then ωi·ωt and G1p as [`g1p`] forms them.
fn body() -> Body {
    let mut lets = Vec::new();
    cos_sin_x(&mut lets);
    lets.push(("cos_y", cos_y()));
    lets.push(("cos_xy", cos_xy()));
    // ωi·t̂ with t̂ = (Ns − (Ng·Ns) Ng) / |Ng × Ns|, the direction Ns leans toward.
    lets.push(("lean", Expr::CrossLen("ng", "ns")));
    let along = sub(
        Expr::Dot("ns", "wi"),
        mul(var("dot_x"), Expr::Dot("ng", "wi")),
    );
    let wi_t = select(
        var("lean"),
        num(0.0),
        false,
        clamp(div(along, var("lean")), -1.0, 1.0),
        num(0.0),
    );
    lets.push(("wi_t", wi_t));
    // ωi·ωt for the tangent facet ωt = sin x · Ng − cos x · t̂.
    lets.push((
        "wi_wt",
        sub(
            mul(var("sin_x"), var("cos_xy")),
            mul(var("cos_x"), var("wi_t")),
        ),
    ));
    let den = max(
        add(var("cos_y"), mul(max(var("wi_wt"), num(0.0)), var("sin_x"))),
        num(f32::MIN_POSITIVE),
    );
    lets.push((
        "ratio",
        div(mul(var("cos_x"), max(var("cos_xy"), num(0.0))), den),
    ));
    let result = select(
        var("cos_y"),
        num(0.0),
        false,
        min(var("ratio"), num(1.0)),
        num(0.0),
    );
    Body::new(lets, result)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::{FRAC_PI_3, FRAC_PI_4, FRAC_PI_6};

    #[test]
    fn hand_derived_values() {
        let p = Params::default();
        // x = π/4, y = π/12: cos x cos(x+y) / cos y = 0.70711 · 0.5 / 0.96593 = 0.3660254
        // (= (√3 − 1)/2, since cos(π/12) = (√6 + √2)/4).
        let c = Cosines::planar(Point::new(FRAC_PI_4, std::f32::consts::PI / 12.0));
        assert!((Schussler.g(c, &p) - 0.366_025_4).abs() < 1e-6);
        // x = π/3, y = −π/6 (light between Ns and Ng, x + y = π/6):
        // cos x · cos(π/6) / (cos(π/6) + sin(π/6) · sin(π/3)) = 0.5 · 0.86603 / (0.86603 + 0.43301)
        // = 0.3333333.
        let c = Cosines::planar(Point::new(FRAC_PI_3, -FRAC_PI_6));
        assert!((Schussler.g(c, &p) - 1.0 / 3.0).abs() < 1e-6);
        // x = 0: no bump, G = V.
        assert_eq!(Schussler.g(Cosines::planar(Point::new(0.0, 1.2)), &p), 1.0);
        // Below the horizon: 0.
        assert_eq!(Schussler.g(Cosines::planar(Point::new(1.0, 0.8)), &p), 0.0);
    }
}
