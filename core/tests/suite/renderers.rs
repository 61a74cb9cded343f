//! The renderer profiles against independent f64 transcriptions of the renderers' sources, at
//! random and degenerate vectors (below either hemisphere, Ns = Ng, grazing, non-unit), and the
//! facts the README states: the MoonRay paths' disagreement, `fast_acosf`'s error, what each
//! renderer ships.

use glam::{DVec3, Vec3};
use proptest::prelude::*;
use terminator_core::renderer::{Dots, Renderer, cycles};
use terminator_core::{Params, Point, Technique};

/// The MoonRay terms in f64, from `BsdfSlice.cc` / `BsdfSlice.ispc`, on the vectors.
fn moonray_f64(t: Technique, ng: DVec3, n: DVec3, wi: DVec3, width: f64, eps: f64) -> f64 {
    let smooth = |g: f64| -(g * g * g) + g * g + g;
    match t {
        Technique::None => 1.0,
        Technique::DreamWorks => {
            let cos_x = n.dot(ng).clamp(0.0, 1.0);
            let d = width + (0.01999 - width) * cos_x;
            let t = (ng.dot(wi) / d).clamp(0.0, 1.0);
            t * t * (3.0 - 2.0 * t)
        }
        Technique::Chiang => {
            smooth((ng.dot(wi) / (n.dot(wi).max(eps) * ng.dot(n).max(eps))).clamp(0.0, 1.0))
        }
        Technique::Sine => smooth(
            (ng.dot(wi) / (n.dot(wi).max(eps) * ng.cross(n).length().max(eps))).clamp(0.0, 1.0),
        ),
        Technique::Estevez => {
            let cos_d = ng.dot(n).abs().min(1.0);
            let alpha2 = ((1.0 / (cos_d * cos_d) - 1.0) / 8.0).clamp(0.0, 1.0);
            let cos_i = ng.dot(wi).abs().max(eps);
            2.0 / (1.0 + (1.0 + alpha2 * (1.0 / (cos_i * cos_i) - 1.0)).sqrt())
        }
        _ => unreachable!("not shipped"),
    }
}

/// The Cycles terms in f64, from `bsdf.h`: smooth normal `ng` (Cycles' sd->N), bumped `n`.
fn cycles_f64(t: Technique, ng: DVec3, n: DVec3, wi: DVec3, s: f64) -> f64 {
    // `isequal(sc->N, sd->N)`: bump_shadowing_term is 1, and so the old term's caller skips it.
    let same = ng == n;
    let below = !same && ng.dot(wi) * ng.dot(n) * n.dot(wi) < 0.0;
    if same && t != Technique::ShadingOffset {
        return 1.0;
    }
    match t {
        Technique::Harsh => f64::from(u8::from(!below)),
        Technique::Estevez => {
            if below {
                return 0.0;
            }
            let (cos_i, cos_d) = (ng.dot(wi).abs(), ng.dot(n).abs());
            if cos_d >= 1.0 || cos_i >= 1.0 {
                return 1.0;
            }
            if cos_i < 1e-6 {
                return 0.0;
            }
            let alpha2 = ((1.0 / (cos_d * cos_d) - 1.0) * 0.125).clamp(0.0, 1.0);
            let lambda = ((1.0 + alpha2 * (1.0 / (cos_i * cos_i) - 1.0)).sqrt() - 1.0) / 2.0;
            1.0 / (1.0 + lambda)
        }
        Technique::Chiang => {
            let g = ng.dot(wi) / (n.dot(wi) * ng.dot(n));
            if g >= 1.0 {
                1.0
            } else if g.is_nan() || g < 0.0 {
                0.0
            } else {
                -g * g * g + g * g + g
            }
        }
        Technique::ShadingOffset => {
            let c = n.dot(wi).min(1.0);
            if c <= 0.0 || below {
                return 0.0;
            }
            let f = 1.0 / (1.0 - 0.5 * s);
            ((c.acos() * f).cos().max(0.0) / c).min(1.0)
        }
        _ => unreachable!("not shipped"),
    }
}

/// Mitsuba's terms in f64 from the vectors, after `normalmap.cpp` and `normalmap_helpers.h`:
/// `ng` the unperturbed shading normal (the smooth one), `n` the perturbed one, tan² of a
/// direction's angle to `ng` from the cross product.
fn mitsuba_f64(t: Technique, ng: DVec3, n: DVec3, wi: DVec3) -> f64 {
    if ng.dot(wi) * n.dot(wi) <= 0.0 {
        return 0.0;
    }
    let tan2 = |v: DVec3| ng.cross(v).length_squared() / ng.dot(v).powi(2);
    match t {
        Technique::Harsh => 1.0,
        Technique::Estevez => {
            let alpha2 = (tan2(n) / 8.0).min(1.0);
            2.0 / (1.0 + (1.0 + alpha2 * tan2(wi)).sqrt())
        }
        _ => unreachable!("not shipped"),
    }
}

fn unit(v: [f32; 3]) -> Option<Vec3> {
    Vec3::from_array(v).try_normalize()
}

/// Whether a configuration sits within `eps` of a threshold the terms switch at, where f32 and
/// f64 may land on different sides.
fn near_a_switch(d: Dots) -> bool {
    let e = 2e-3;
    // Ns within 1e-5 of ±Ng: tan² of the deviation is 1 − cos² over cos², which an ulp of the
    // normalised vectors moves by its whole size.
    d.ng_wi.abs() < e || d.ns_wi.abs() < e || d.ng_ns.abs() < e || (1.0 - d.ng_ns.abs()) < 1e-5
}

fn check(
    r: Renderer,
    ng: Vec3,
    ns: Vec3,
    wi: Vec3,
    p: &Params,
) -> std::result::Result<(), TestCaseError> {
    let d = Dots::of(ng, ns, wi).expect("non-zero vectors");
    let (a, b, c) = (
        ng.as_dvec3().normalize(),
        ns.as_dvec3().normalize(),
        wi.as_dvec3().normalize(),
    );
    for &t in r.ships() {
        let g = r.g(t, d, p).expect("shipped");
        prop_assert!((0.0..=1.0).contains(&g), "{r} {t:?}: {g}");
        if near_a_switch(d) {
            continue;
        }
        let want = match r {
            Renderer::MoonRay => moonray_f64(t, a, b, c, 0.14944, 1e-6),
            Renderer::MoonRayScalar => moonray_f64(t, a, b, c, 0.14922, f64::from(f32::EPSILON)),
            Renderer::Cycles => cycles_f64(t, a, b, c, f64::from(p.offset)),
            Renderer::Mitsuba => mitsuba_f64(t, a, b, c),
            Renderer::Paper => unreachable!(),
        };
        // Cycles' fast_acosf is within 4.5e-5 of acos, which the f64 form uses: an error the
        // division by cos y = Ns·ωi magnifies.
        let tol = if t == Technique::ShadingOffset {
            let f = 1.0 / (1.0 - 0.5 * f64::from(p.offset));
            5e-5 * f / f64::from(d.ns_wi).max(1e-3) + 1e-5
        } else {
            2e-4 * (1.0 + want)
        };
        prop_assert!(
            (f64::from(g) - want).abs() < tol,
            "{r} {t:?}: {g} vs {want} at {d:?}"
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn every_profile_matches_its_source_at_random_vectors(
        ng in prop::array::uniform3(-1.0f32..1.0),
        ns in prop::array::uniform3(-1.0f32..1.0),
        wi in prop::array::uniform3(-1.0f32..1.0),
        scale in 0.01f32..100.0,
        offset in 0.0f32..1.0,
    ) {
        let (Some(ng), Some(ns), Some(wi)) = (unit(ng), unit(ns), unit(wi)) else { return Ok(()) };
        let p = Params { offset, ..Params::default() };
        for r in [Renderer::MoonRay, Renderer::MoonRayScalar, Renderer::Cycles, Renderer::Mitsuba] {
            // Non-unit input gives the same G: the vectors are normalised first.
            check(r, ng * scale, ns, wi * (1.0 / scale), &p)?;
            let d1 = Dots::of(ng * scale, ns, wi).unwrap();
            let d2 = Dots::of(ng, ns, wi).unwrap();
            if near_a_switch(d2) {
                continue;
            }
            // The tolerance of `check`: at grazing light an ulp of the normalised vectors moves
            // GGX's tan² terms (3.5e-5 in G where Ns is 1° from −Ng and ωi 0.45° from the
            // horizon).
            for &t in r.ships() {
                let (g1, g2) = (r.g(t, d1, &p).unwrap(), r.g(t, d2, &p).unwrap());
                prop_assert!((g1 - g2).abs() < 2e-4, "{r} {t:?}: {g1} vs {g2} at {d2:?}");
            }
        }
    }

    #[test]
    fn every_profile_matches_its_source_over_the_square(x in 0.0f32..1.57, y in -1.57f32..1.57) {
        let d = Dots::planar(Point::new(x, y));
        let ng = Vec3::Y;
        let ns = Vec3::new(x.sin(), x.cos(), 0.0);
        let wi = Vec3::new((x + y).sin(), (x + y).cos(), 0.0);
        let v = Dots::of(ng, ns, wi).unwrap();
        prop_assert!((d.ng_ns - v.ng_ns).abs() < 1e-5 && (d.ng_wi - v.ng_wi).abs() < 1e-5);
        prop_assert!((d.ns_wi - v.ns_wi).abs() < 1e-5 && (d.sin_x - v.sin_x).abs() < 1e-5);
        for r in [Renderer::MoonRay, Renderer::MoonRayScalar, Renderer::Cycles, Renderer::Mitsuba] {
            check(r, ng, ns, wi, &Params::default())?;
        }
    }
}

#[test]
fn cycles_equal_normals_skip_the_term_as_isequal_does() {
    // Bit-identical normals whose f32 self-dot is 0.99999994, the light perpendicular to them:
    // Cycles' isequal returns 1 before any cosine is looked at.
    let n = Vec3::new(0.6, 0.8, 0.1);
    let wi = Vec3::new(0.8, -0.6, 0.0);
    let d = Dots::of(n, n, wi).unwrap();
    assert!(d.same_normals());
    let p = Params::default();
    for t in [Technique::Harsh, Technique::Estevez, Technique::Chiang] {
        assert_eq!(Renderer::Cycles.g(t, d, &p), Some(1.0), "{t:?}");
    }
    // The smallest tilt is a different normal: the terms apply again.
    let tilted = Dots::of(n, Vec3::new(0.6, 0.8, 0.1001), wi).unwrap();
    assert!(!tilted.same_normals());
    assert_eq!(
        Renderer::Cycles.g(Technique::Estevez, tilted, &p),
        Some(0.0),
        "cos_i < 1e-6"
    );
    // The shading offset keeps the hemisphere test of bump_shadowing_term: no light leaks
    // below the smooth surface (Ns tilted 0.46 rad, light 0.05 below the smooth horizon).
    let below = Dots::of(
        Vec3::Z,
        Vec3::new(0.5, 0.0, 1.0),
        Vec3::new(1.0, 0.0, -0.05),
    )
    .unwrap();
    assert_eq!(
        Renderer::Cycles.g(Technique::ShadingOffset, below, &p),
        Some(0.0)
    );
    assert_eq!(Renderer::Paper.g(Technique::ShadingOffset, below, &p), None);
}

#[test]
fn degenerate_configurations_stay_in_range() {
    let p = Params::default();
    let up = Vec3::Z;
    let cases = [
        (up, up, up),                             // Ns = Ng, light overhead
        (up, up, Vec3::X),                        // grazing
        (up, up, -up),                            // from below
        (up, Vec3::X, Vec3::X),                   // Ns at 90°
        (up, -up, up),                            // Ns flipped
        (up, Vec3::new(1.0, 0.0, 1e-7), Vec3::X), // Ns nearly in the plane
        (up, up, Vec3::new(1.0, 0.0, -1e-7)),     // just below the horizon
    ];
    for (ng, ns, wi) in cases {
        let d = Dots::of(ng, ns, wi).unwrap();
        for r in [
            Renderer::MoonRay,
            Renderer::MoonRayScalar,
            Renderer::Cycles,
            Renderer::Mitsuba,
        ] {
            for &t in r.ships() {
                let g = r.g(t, d, &p).unwrap();
                assert!((0.0..=1.0).contains(&g), "{r} {t:?} at {d:?}: {g}");
            }
        }
    }
    assert!(Dots::of(Vec3::ZERO, up, up).is_none());
    assert!(Dots::of(up, Vec3::splat(f32::NAN), up).is_none());
    assert!(Dots::of(up, up, Vec3::splat(f32::INFINITY)).is_none());
}

#[test]
fn moonrays_two_paths_disagree_by_up_to_1_3e_3_in_the_custom_fix() {
    let p = Params::default();
    let mut worst = 0.0f32;
    for i in 0..=400 {
        for j in 0..=400 {
            let x = i as f32 / 400.0 * std::f32::consts::FRAC_PI_2;
            let ng_wi = j as f32 / 400.0 * 0.2;
            let d = Dots {
                ng_ns: x.cos(),
                ng_wi,
                ns_wi: 0.5,
                sin_x: x.sin(),
            };
            let a = Renderer::MoonRay.g(Technique::DreamWorks, d, &p).unwrap();
            let b = Renderer::MoonRayScalar
                .g(Technique::DreamWorks, d, &p)
                .unwrap();
            worst = worst.max((a - b).abs());
        }
    }
    // At cos x = 0 the widths differ by Δ = 0.00022; G = t²(3 − 2t), t = c/d, moves by
    // |dG/dd|·Δ = 6t²(1 − t)·Δ/d, at most (8/9)·Δ/d at t = 2/3: 1.309e-3.
    let analytic = 8.0 / 9.0 * 0.00022 / 0.14933;
    assert!((worst - analytic).abs() < 1e-5, "{worst} vs {analytic}");
}

#[test]
fn cycles_fast_acosf_is_within_4_6e_5_of_acos() {
    let mut worst = 0.0f64;
    for i in 0..=20_000 {
        let x = i as f32 / 10_000.0 - 1.0;
        worst = worst.max((f64::from(cycles::fast_acosf(x)) - f64::from(x).acos()).abs());
    }
    assert!(worst < 4.6e-5 && worst > 1e-6, "{worst}");
}

#[test]
fn a_technique_a_renderer_does_not_ship_is_an_error_listing_what_it_ships() {
    let e = Renderer::Cycles.check(Technique::DreamWorks).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("Blender Cycles does not ship dreamworks"),
        "{msg}"
    );
    // Each shipped id, in order, with Cycles' name for it.
    let ids: Vec<&str> = msg
        .split(": it ships ")
        .nth(1)
        .unwrap()
        .split("), ")
        .map(|part| part.split(" (").next().unwrap())
        .collect();
    assert_eq!(
        ids,
        ["harsh", "estevez", "chiang", "shading-offset"],
        "{msg}"
    );
    assert!(
        msg.contains("estevez (bump_shadowing_term, Bump Map Correction on"),
        "{msg}"
    );
    assert!(e.is_usage());
    assert!(Renderer::MoonRay.check(Technique::Schussler).is_err());
    for r in Renderer::ALL {
        for &t in r.ships() {
            assert!(r.check(t).is_ok());
            assert_eq!(r.calls(t).is_some(), r != Renderer::Paper, "{r} {t:?}");
        }
    }
    assert_eq!(
        "MoonRay-Scalar".parse::<Renderer>().unwrap(),
        Renderer::MoonRayScalar
    );
    let e = "arnold".parse::<Renderer>().unwrap_err().to_string();
    assert!(
        e.contains("'arnold'") && e.contains("moonray-scalar"),
        "{e}"
    );
}
