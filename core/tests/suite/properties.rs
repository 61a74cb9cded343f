//! Properties of every technique over the whole domain, against independent f64 transcriptions
//! of the papers' formulas, and against the vector form for rotated, scaled coplanar vectors.

use proptest::prelude::*;
use std::f64::consts::FRAC_PI_2;
use terminator_core::{Cosines, Field, GridSize, Params, Point, Preset, Quantity, Technique, Vec3};

/// The formulas as the papers write them, in angles and f64, with tangents where they use them.
mod reference {
    use super::*;

    fn visible(x: f64, y: f64) -> bool {
        (x + y).cos() > 0.0
    }

    /// Conty Estevez et al. 2019 / the talk's Eq. 2.
    pub fn estevez(x: f64, y: f64, clamp: bool) -> f64 {
        if !visible(x, y) {
            return 0.0;
        }
        let a2 = x.tan().powi(2) / 8.0;
        let a2 = if clamp { a2.clamp(0.0, 1.0) } else { a2 };
        2.0 / (1.0 + (1.0 + a2 * (x + y).tan().powi(2)).sqrt())
    }

    /// Chiang et al. 2019 / the talk's Eq. 1.
    pub fn chiang(x: f64, y: f64, smoothing: bool) -> f64 {
        if !visible(x, y) {
            return 0.0;
        }
        let g = ((x + y).cos() / (x.cos() * y.cos()))
            .min(1.0)
            .clamp(0.0, 1.0);
        if smoothing { -g.powi(3) + g * g + g } else { g }
    }

    /// MoonRay's sine compensation.
    pub fn sine(x: f64, y: f64, smoothing: bool) -> f64 {
        if !visible(x, y) {
            return 0.0;
        }
        let g = ((x + y).cos() / (y.cos().max(1e-9) * x.sin().max(1e-9)))
            .min(1.0)
            .clamp(0.0, 1.0);
        if smoothing { -g.powi(3) + g * g + g } else { g }
    }

    /// Deshmukh & Green 2020, Eq. 3 with the lerp threshold.
    pub fn dreamworks(x: f64, y: f64, alpha: f64, delta: f64) -> f64 {
        let lerp = |a: f64, b: f64, t: f64| a + (b - a) * t;
        let d = lerp((alpha + delta).sin(), alpha.sin(), x.cos());
        let t = ((x + y).cos() / d).clamp(0.0, 1.0);
        t * t * (3.0 - 2.0 * t)
    }

    /// Schüssler et al. 2017's G1p, transcribed in vector form (as appleseed writes it) on the
    /// coplanar vectors of (x, y): an independent check of the planar derivation.
    pub fn schussler(x: f64, y: f64) -> f64 {
        let (wg, wp) = ([0.0, 0.0, 1.0], [x.sin(), 0.0, x.cos()]);
        let wi = [(x + y).sin(), 0.0, (x + y).cos()];
        let wt = [-x.cos(), 0.0, x.sin()];
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let pos = |v: f64| v.max(0.0);
        if dot(wi, wp) <= 0.0 {
            return 0.0;
        }
        let ap = pos(dot(wi, wp)) / pos(dot(wp, wg));
        let at = pos(dot(wi, wt)) * (1.0 - pos(dot(wp, wg)).powi(2)).sqrt() / pos(dot(wp, wg));
        (pos(dot(wi, wg)) / (ap + at)).min(1.0)
    }

    /// The shading offset: V · max(cos(f y), 0) / cos y, f = 1 / (1 − 0.5 s).
    pub fn shading_offset(x: f64, y: f64, s: f64) -> f64 {
        if !visible(x, y) {
            return 0.0;
        }
        let f = 1.0 / (1.0 - 0.5 * s);
        ((f * y.abs()).cos().max(0.0) / y.cos()).min(1.0)
    }

    pub fn g(t: Technique, x: f64, y: f64, p: &Params) -> f64 {
        match t {
            Technique::None => 1.0,
            Technique::Harsh => visible(x, y) as u8 as f64,
            // In the plane the smooth normal is Ng: estevez-smooth is Conty Estevez.
            Technique::Estevez | Technique::EstevezSmooth => estevez(x, y, p.clamp_alpha2),
            Technique::Chiang => chiang(x, y, p.smoothing),
            Technique::DreamWorks => dreamworks(x, y, p.alpha as f64, p.delta as f64),
            Technique::Sine => sine(x, y, p.smoothing),
            Technique::Schussler => schussler(x, y),
            Technique::ShadingOffset => shading_offset(x, y, p.offset as f64),
        }
    }
}

/// The talk's listing for its targeted fix, transcribed as written there: the shading normal
/// N, geometric normal Ng and light L; cosX clamped to [0, 1]; the threshold lerped between
/// sin(α + δ) and sin α by cosX with α = 0.05 and δ = 0.1; a cubic Hermite smoothstep.
fn talk_snippet(n: Vec3, ng: Vec3, l: Vec3) -> f32 {
    let cos_x = n.dot(ng).clamp(0.0, 1.0);
    let sin_alpha = 0.05f32.sin();
    let sin_alpha_delta = (0.05f32 + 0.1).sin();
    let d = sin_alpha_delta * (1.0 - cos_x) + sin_alpha * cos_x;
    let t = (ng.dot(l) / d).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

fn params_strategy() -> impl Strategy<Value = Params> {
    (
        0.0f32..0.7,
        0.0f32..0.7,
        any::<bool>(),
        any::<bool>(),
        0.0f32..=1.0,
    )
        .prop_map(|(alpha, delta, s, c, offset)| Params {
            alpha,
            delta,
            smoothing: s,
            clamp_alpha2: c,
            offset,
            ..Params::default()
        })
}

fn technique_strategy() -> impl Strategy<Value = Technique> {
    prop::sample::select(Technique::ALL.to_vec())
}

/// Any f32 at all, weighted toward the awkward ones.
fn wild_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        3 => -4.0f32..4.0,
        1 => Just(0.0f32),
        1 => Just(-0.0f32),
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => Just(f32::NEG_INFINITY),
        1 => Just(f32::MIN_POSITIVE),
        1 => Just(f32::MAX),
        1 => Just(std::f32::consts::FRAC_PI_2),
        1 => any::<f32>(),
    ]
}

fn wild_vec() -> impl Strategy<Value = Vec3> {
    prop_oneof![
        4 => (wild_f32(), wild_f32(), wild_f32()).prop_map(|(a, b, c)| Vec3::new(a, b, c)),
        1 => Just(Vec3::ZERO),
        1 => Just(Vec3::Z),
        1 => Just(-Vec3::Z),
        1 => Just(Vec3::X),
    ]
}

fn in_unit(v: f32) -> bool {
    v.is_finite() && (0.0..=1.0).contains(&v)
}

/// A random rotation and positive scales applied to a coplanar frame.
fn rotated(point: Point, axis: Vec3, angle: f32, scales: [f32; 3]) -> (Vec3, Vec3, Vec3) {
    let f = point.frame();
    let q = glam::Quat::from_axis_angle(axis.try_normalize().unwrap_or(Vec3::Y), angle);
    (
        q * f.ng * scales[0],
        q * f.ns * scales[1],
        q * f.wi * scales[2],
    )
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 2000,
        max_global_rejects: 1_000_000,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn planar_form_matches_the_papers(
        t in technique_strategy(),
        x in 0.0f64..FRAC_PI_2,
        y in -FRAC_PI_2..FRAC_PI_2,
        p in params_strategy(),
    ) {
        let c = (x + y).cos();
        // The harsh cut, Eq. 3 with α = δ ≈ 0 and the shading offset jump at the horizon; f32
        // and f64 may disagree in a sliver around it (and at the shading horizon, cos y → 0).
        prop_assume!(c.abs() > 1e-5 && y.cos() > 1e-4);
        let got = t.g_planar(Point::new(x as f32, y as f32), &p) as f64;
        let want = reference::g(t, x, y, &p);
        // Unclamped α² near x = π/2 grows without bound, and so does the sensitivity to x.
        let tol = if t == Technique::Estevez && !p.clamp_alpha2 { 2e-3 } else { 2e-4 };
        prop_assert!((got - want).abs() < tol, "{t} at ({x}, {y}) with {p:?}: {got} vs {want}");
    }

    #[test]
    fn vector_form_equals_planar_for_coplanar_vectors(
        t in technique_strategy(),
        x in 0.0f32..std::f32::consts::FRAC_PI_2,
        y in -std::f32::consts::FRAC_PI_2..std::f32::consts::FRAC_PI_2,
        p in params_strategy(),
        axis in prop::array::uniform3(-1.0f32..1.0),
        angle in -3.2f32..3.2,
        scales in prop::array::uniform3(0.01f32..100.0),
    ) {
        let point = Point::new(x, y);
        prop_assume!(Cosines::planar(point).cos_xy.abs() > 1e-4);
        let (ng, ns, wi) = rotated(point, Vec3::from(axis), angle, scales);
        let planar = t.g_planar(point, &p);
        let vector = t.g_vector(ng, ns, wi, &p);
        let tol = if t == Technique::Estevez && !p.clamp_alpha2 { 5e-3 } else { 5e-4 };
        prop_assert!((planar - vector).abs() < tol, "{t} at {point:?}: planar {planar} vector {vector}");
    }

    #[test]
    fn every_result_is_finite_and_in_unit_range(
        t in technique_strategy(),
        x in wild_f32(),
        y in wild_f32(),
        alpha in wild_f32(),
        delta in wild_f32(),
        smoothing in any::<bool>(),
        clamp_alpha2 in any::<bool>(),
        ng in wild_vec(),
        ns in wild_vec(),
        wi in wild_vec(),
    ) {
        let p = Params { alpha, delta, smoothing, clamp_alpha2, offset: alpha, ..Params::default() };
        let planar = t.g_planar(Point::new(x, y), &p);
        prop_assert!(in_unit(planar), "{t} planar ({x}, {y}) {p:?} = {planar}");
        let vector = t.g_vector(ng, ns, wi, &p);
        prop_assert!(in_unit(vector), "{t} vector {ng} {ns} {wi} {p:?} = {vector}");
        for q in Quantity::ALL {
            prop_assert!(in_unit(t.value_planar(q, Point::new(x, y), &p)));
        }
    }

    #[test]
    fn everything_but_none_is_dark_beyond_the_horizon(
        t in technique_strategy(),
        x in 0.0f32..std::f32::consts::FRAC_PI_2,
        y in -std::f32::consts::FRAC_PI_2..std::f32::consts::FRAC_PI_2,
        p in params_strategy(),
    ) {
        let point = Point::new(x, y);
        prop_assume!(!point.is_visible() && t != Technique::None);
        prop_assert_eq!(t.g_planar(point, &p), 0.0);
        let f = point.frame();
        prop_assert_eq!(t.g_vector(f.ng, f.ns, f.wi, &p), 0.0);
    }

    #[test]
    fn chiang_is_one_on_the_ng_side(
        x in 0.0f32..std::f32::consts::FRAC_PI_2,
        y in -std::f32::consts::FRAC_PI_2..=0.0,
        smoothing in any::<bool>(),
    ) {
        // y ≤ 0: cos(x + y) = cos x cos y − sin x sin y ≥ cos x cos y.
        prop_assume!(x + y > -std::f32::consts::FRAC_PI_2 + 1e-3);
        let p = Params { smoothing, ..Params::default() };
        let g = Technique::Chiang.g_planar(Point::new(x, y), &p);
        prop_assert!(g >= 1.0 - 1e-5, "({x}, {y}) = {g}");
    }

    #[test]
    fn dreamworks_is_one_where_cos_x_plus_y_reaches_d(
        x in 0.0f32..std::f32::consts::FRAC_PI_2,
        y in -std::f32::consts::FRAC_PI_2..std::f32::consts::FRAC_PI_2,
        p in params_strategy(),
    ) {
        let c = Cosines::planar(Point::new(x, y));
        let d = terminator_core::techniques::dreamworks::threshold(c.cos_x, &p);
        prop_assume!(c.cos_xy >= d * (1.0 + 1e-5));
        prop_assert_eq!(Technique::DreamWorks.g_planar(Point::new(x, y), &p), 1.0);
    }

    /// A technique that declares a band (`Spec::band`) is `harsh` at and above it: the
    /// changes table's "outside its band" counts on it.
    #[test]
    fn a_declared_band_holds_every_change(
        t in technique_strategy(),
        x in 0.0f32..std::f32::consts::FRAC_PI_2,
        y in -std::f32::consts::FRAC_PI_2..std::f32::consts::FRAC_PI_2,
        p in params_strategy(),
    ) {
        let c = Cosines::planar(Point::new(x, y));
        let t = terminator_core::TechniqueRef::from(t);
        if let Some(band) = t.band(c.cos_x, &p) {
            prop_assume!(c.cos_xy >= band * (1.0 + 1e-5));
            prop_assert_eq!(t.g(c, &p), Technique::Harsh.g(c, &p));
        }
    }

    #[test]
    fn dreamworks_paper_preset_matches_the_talk_snippet(
        x in 0.0f32..std::f32::consts::FRAC_PI_2,
        y in -std::f32::consts::FRAC_PI_2..std::f32::consts::FRAC_PI_2,
        axis in prop::array::uniform3(-1.0f32..1.0),
        angle in -3.2f32..3.2,
    ) {
        let p = Params::default().with_preset(Preset::Paper);
        let (ng, ns, wi) = rotated(Point::new(x, y), Vec3::from(axis), angle, [1.0; 3]);
        let ours = Technique::DreamWorks.g_vector(ng, ns, wi, &p);
        let theirs = talk_snippet(ns, ng, wi);
        prop_assert!((ours - theirs).abs() < 1e-4, "{ours} vs {theirs}");
    }

    #[test]
    fn no_technique_exceeds_the_unculled_light(
        t in technique_strategy(),
        x in 0.0f32..std::f32::consts::FRAC_PI_2,
        y in -std::f32::consts::FRAC_PI_2..std::f32::consts::FRAC_PI_2,
        p in params_strategy(),
    ) {
        let pt = Point::new(x, y);
        let none = Technique::None.value_planar(Quantity::Shaded, pt, &p);
        prop_assert!(t.value_planar(Quantity::Shaded, pt, &p) <= none);
    }
}

#[test]
fn techniques_are_monotone_in_the_light_angle() {
    // Moving the light toward the horizon (larger y at fixed x, once ωi is past Ng so that
    // ∠(Ng, ωi) = x + y ≥ 0 grows) never brightens G. The shading offset ignores Ng and is
    // symmetric in y (it dims light toward Ng too, its lesson), so it is monotone for y ≥ 0.
    let size = GridSize::new(64, 256).unwrap();
    for t in Technique::ALL {
        let g = Field::new(t, Params::default(), Quantity::G).evaluate(size);
        let from_y = if t == Technique::ShadingOffset {
            0.0
        } else {
            f32::NEG_INFINITY
        };
        for i in 0..size.width {
            let rows =
                (1..size.height).filter(|&j| size.x(i) + size.y(j) >= 0.0 && size.y(j) >= from_y);
            for j in rows {
                // Row j − 1 has the larger y.
                assert!(
                    g.at(i, j - 1) <= g.at(i, j) + 1e-6,
                    "{t} column {i} rows {}/{j}",
                    j - 1
                );
            }
        }
    }
}

#[test]
fn grids_are_finite_and_in_range_at_the_size_limits() {
    for size in [
        GridSize::new(1, 1).unwrap(),
        GridSize::new(8192, 2).unwrap(),
        GridSize::new(2, 8192).unwrap(),
    ] {
        for t in Technique::ALL {
            // The defaults, and a band of zero width with the options off.
            for p in [Params::default(), Params::spread()[2]] {
                let g = Field::new(t, p, Quantity::G).evaluate(size);
                assert!(g.values.iter().all(|&v| in_unit(v)), "{t} {size}");
            }
        }
    }
}
