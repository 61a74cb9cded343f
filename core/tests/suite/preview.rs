//! Physical properties of the sphere preview, not just pixel counts.

use terminator_core::shading::preview::BACKGROUND;
use terminator_core::{Geometry, Light, Material, Params, Scene, Surface, SurfaceKind, Technique};

const SIZE: u32 = 96;

fn scene(kind: SurfaceKind, strength: f32, light: Light) -> Scene {
    Scene {
        surface: Surface {
            kind,
            strength,
            segments: 10,
            seed: 3,
            map: None,
        },
        light,
        size: SIZE,
        ..Scene::default()
    }
}

fn lights() -> [Light; 4] {
    [
        Light::default(),
        Light {
            azimuth: -90.0,
            elevation: 0.0,
        },
        Light {
            azimuth: 150.0,
            elevation: 30.0,
        },
        Light {
            azimuth: 20.0,
            elevation: -60.0,
        },
    ]
}

#[test]
fn without_bumps_every_fix_but_dreamworks_is_the_harsh_cut() {
    let p = Params::default();
    for light in lights() {
        let s = scene(SurfaceKind::Bumps, 0.0, light);
        let g = Geometry::build(&s.surface, SIZE, 1);
        let harsh = g.shade(Technique::Harsh, &p, &s);
        for t in [
            Technique::None,
            Technique::Estevez,
            Technique::Chiang,
            Technique::Sine,
        ] {
            let other = g.shade(t, &p, &s);
            for (a, b) in harsh.iter().zip(&other) {
                assert!((a - b).abs() <= 1e-6 * a.max(1.0), "{t}: {a} vs {b}");
            }
        }
        // DreamWorks differs only inside the band Ng·ωi < d, d = sin α at x = 0.
        let dw = g.shade(Technique::DreamWorks, &p, &s);
        let wi = light.direction();
        for (n, (a, b)) in harsh.iter().zip(&dw).enumerate() {
            let c = g.centre(n as u32 % SIZE, n as u32 / SIZE);
            if c.hit() && c.ng.dot(wi) >= p.alpha.sin() * 1.0001 {
                assert!(
                    (a - b).abs() <= 1e-6,
                    "pixel {n} outside the band: {a} vs {b}"
                );
            }
        }
        assert!(
            harsh.iter().zip(&dw).any(|(a, b)| (a - b).abs() > 1e-4),
            "the band is visible"
        );
    }
}

#[test]
fn no_technique_brightens_beyond_none() {
    let p = Params::default();
    for kind in SurfaceKind::ALL {
        for light in lights() {
            let mut s = scene(kind, 35.0, light);
            s.material = Material {
                specular: true,
                ..Material::default()
            };
            let g = Geometry::build(&s.surface, SIZE, 1);
            let none = g.shade(Technique::None, &p, &s);
            for t in Technique::ALL {
                for (a, b) in g.shade(t, &p, &s).iter().zip(&none) {
                    assert!(a <= &(b + 1e-6), "{kind} {t}: {a} > none's {b}");
                }
            }
        }
    }
}

#[test]
fn every_fix_is_black_below_the_geometric_horizon() {
    let p = Params::default();
    for kind in SurfaceKind::ALL {
        for light in lights() {
            let s = scene(kind, 35.0, light);
            let g = Geometry::build(&s.surface, SIZE, 1);
            let wi = light.direction();
            let none = g.shade(Technique::None, &p, &s);
            let mut leaks = 0;
            for t in Technique::ALL.into_iter().filter(|&t| t != Technique::None) {
                let img = g.shade(t, &p, &s);
                for (n, v) in img.iter().enumerate() {
                    let c = g.centre(n as u32 % SIZE, n as u32 / SIZE);
                    if c.hit() && c.ng.dot(wi) <= 0.0 {
                        assert_eq!(*v, 0.0, "{kind} {t} pixel {n}");
                        leaks += (none[n] > 0.0) as usize;
                    }
                }
            }
            // Bumps and tilt leak light past the horizon without a fix; make sure the test saw it.
            // (The plane's one Ng is above or below the horizon for every pixel at once.)
            let leaky = matches!(kind, SurfaceKind::Bumps | SurfaceKind::Tilt);
            if leaky && light != lights()[3] {
                assert!(leaks > 0, "{kind}: no leak to cull under {light:?}");
            }
        }
    }
}

#[test]
fn a_light_from_the_left_lights_the_left_side() {
    let s = scene(
        SurfaceKind::Bumps,
        20.0,
        Light {
            azimuth: -90.0,
            elevation: 0.0,
        },
    );
    let g = Geometry::build(&s.surface, SIZE, 1);
    for t in Technique::ALL {
        let img = g.shade(t, &Params::default(), &s);
        let half = |left: bool| -> f32 {
            img.iter()
                .enumerate()
                .filter(|(n, _)| ((*n as u32 % SIZE) < SIZE / 2) == left)
                .map(|(_, v)| v)
                .sum()
        };
        assert!(
            half(true) > 10.0 * half(false),
            "{t}: left {} right {}",
            half(true),
            half(false)
        );
    }
    // And from above lights the top.
    let s = scene(
        SurfaceKind::LowPoly,
        0.0,
        Light {
            azimuth: 0.0,
            elevation: 80.0,
        },
    );
    let g = Geometry::build(&s.surface, SIZE, 1);
    let img = g.shade(Technique::Harsh, &Params::default(), &s);
    let row = |r: u32| -> f32 {
        img[(r * SIZE) as usize..((r + 1) * SIZE) as usize]
            .iter()
            .sum()
    };
    assert!(row(SIZE / 4) > row(3 * SIZE / 4));
}

#[test]
fn the_tilt_surface_maps_every_pixel_to_one_x() {
    for strength in [5.0f32, 30.0, 70.0] {
        for light in lights() {
            let s = scene(SurfaceKind::Tilt, strength, light);
            let g = Geometry::build(&s.surface, SIZE, 1);
            let points = g.points(&light, 1);
            assert!(points.len() > 100);
            for p in points {
                assert!(
                    (p.x.to_degrees() - strength).abs() < 0.05,
                    "x = {}°",
                    p.x.to_degrees()
                );
            }
        }
    }
}

#[test]
fn renders_are_byte_identical_across_runs() {
    let p = Params::default();
    for kind in SurfaceKind::ALL {
        let mut s = scene(kind, 30.0, Light::default());
        s.spp = 4;
        let a = Geometry::build(&s.surface, SIZE, 4).render(Technique::DreamWorks, &p, &s);
        let b = Geometry::build(&s.surface, SIZE, 4).render(Technique::DreamWorks, &p, &s);
        assert_eq!(a.as_raw(), b.as_raw(), "{kind}");
    }
}

#[test]
fn no_nan_anywhere() {
    // The defaults, and a band of zero width with the options off.
    let params = [Params::default(), Params::spread()[2]];
    for kind in SurfaceKind::ALL {
        for strength in [0.0, 45.0, 89.0] {
            let surface = Surface {
                kind,
                strength,
                segments: 3,
                seed: 9,
                map: None,
            };
            for spp in [1, 3] {
                let g = Geometry::build(&surface, 48, spp);
                for light in lights() {
                    for specular in [false, true] {
                        let s = Scene {
                            surface: surface.clone(),
                            light,
                            size: 48,
                            spp,
                            material: Material {
                                specular,
                                roughness: 0.01,
                                ..Material::default()
                            },
                            ..Scene::default()
                        };
                        for t in Technique::ALL {
                            for p in &params {
                                let img = g.shade(t, p, &s);
                                assert!(
                                    img.iter().all(|v| v.is_finite() && *v >= 0.0),
                                    "{kind} {t}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn the_background_is_left_alone() {
    let s = scene(SurfaceKind::Bumps, 30.0, Light::default());
    let g = Geometry::build(&s.surface, SIZE, 1);
    let img = g.shade(Technique::DreamWorks, &Params::default(), &s);
    assert_eq!(img[0], BACKGROUND);
    assert_eq!(img[(SIZE * SIZE - 1) as usize], BACKGROUND);
}

#[test]
fn estevez_smooth_does_nothing_for_facets_and_equals_estevez_elsewhere() {
    let p = Params::default();
    let low = scene(SurfaceKind::LowPoly, 0.0, Light::default());
    let g = Geometry::build(&low.surface, SIZE, 1);
    let smooth = g.shade(Technique::EstevezSmooth, &p, &low);
    let harsh = g.shade(Technique::Harsh, &p, &low);
    let estevez = g.shade(Technique::Estevez, &p, &low);
    for (a, b) in smooth.iter().zip(&harsh) {
        assert!(
            (a - b).abs() < 1e-5,
            "smooth-normal Estevez on facets is the harsh cut: {a} vs {b}"
        );
    }
    assert!(
        smooth
            .iter()
            .zip(&estevez)
            .any(|(a, b)| (a - b).abs() > 1e-3),
        "and true-Ng Estevez differs"
    );
    let bumps = scene(SurfaceKind::Bumps, 30.0, Light::default());
    let g = Geometry::build(&bumps.surface, SIZE, 1);
    assert_eq!(
        g.shade(Technique::EstevezSmooth, &p, &bumps),
        g.shade(Technique::Estevez, &p, &bumps)
    );
}

/// A user expression written to equal a built-in shades as the built-in does: the preview
/// feeds it the same cosines, whichever side of Ng the light is on. Eq. 3 reads only Ng·ωi and
/// Ng·Ns, so it matches on every surface; the Schüssler file is the planar form (it reads y), so
/// it matches where Ns, Ng and ωi are coplanar: the tilt surface.
#[test]
fn user_techniques_shade_like_their_built_in_twins() {
    use terminator_core::{TechniqueRef, UserRef, UserTechnique};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../techniques");
    let eq3 = Params {
        delta: 0.0,
        ..Params::default()
    };
    let twins = [
        (
            "eq3.toml",
            Technique::DreamWorks,
            eq3,
            SurfaceKind::ALL.to_vec(),
        ),
        (
            "schussler.toml",
            Technique::Schussler,
            Params::default(),
            vec![SurfaceKind::Tilt],
        ),
    ];
    for (file, builtin, p, kinds) in twins {
        let user: TechniqueRef = UserRef::new(UserTechnique::load(&dir.join(file)).unwrap()).into();
        for kind in kinds {
            for light in lights() {
                let s = Scene {
                    spp: 2,
                    ..scene(kind, 30.0, light)
                };
                let g = Geometry::build(&s.surface, SIZE, s.spp);
                let (a, b) = (g.shade(&user, &p, &s), g.shade(builtin, &p, &s));
                let worst = a
                    .iter()
                    .zip(&b)
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, f32::max);
                assert!(
                    worst < 1e-3,
                    "{file} on {kind} lit {light:?}: off by {worst}"
                );
            }
        }
    }
}

/// The export's streamed render is the window's cached render, byte for byte: every surface,
/// built-ins (the smooth-normal one on facets included) and user expressions, two lights.
#[test]
fn streamed_renders_equal_the_cached_render_byte_for_byte() {
    use terminator_core::shading::preview::{no_progress, render_streamed};
    use terminator_core::{TechniqueRef, UserRef, UserTechnique};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../techniques");
    let user = |file: &str| -> TechniqueRef {
        UserRef::new(UserTechnique::load(&dir.join(file)).unwrap()).into()
    };
    let techniques: Vec<TechniqueRef> = vec![
        Technique::DreamWorks.into(),
        Technique::Chiang.into(),
        Technique::EstevezSmooth.into(),
        Technique::None.into(),
        user("eq3.toml"),
        user("cosine-power.toml"),
    ];
    let p = Params::default();
    for kind in SurfaceKind::ALL {
        for light in [lights()[0], lights()[2]] {
            let s = Scene {
                size: 48,
                spp: 4,
                ..scene(kind, 30.0, light)
            };
            let g = Geometry::build(&s.surface, s.size, s.spp);
            for t in &techniques {
                let cached = g.render(t, &p, &s);
                let streamed = render_streamed(t, &p, &s, &no_progress);
                assert!(cached == streamed, "{kind} {t} under {light:?}");
            }
        }
    }
}

/// Progress comes a row at a time, in order, from (0, total) to (total, total): one pass for
/// tilt and low-poly, two for bumps (the largest gradient first).
#[test]
fn streamed_progress_counts_every_row_in_order() {
    use std::sync::Mutex;
    use terminator_core::shading::preview::render_streamed;
    for kind in SurfaceKind::ALL {
        let s = Scene {
            size: 40,
            spp: 2,
            ..scene(kind, 30.0, Light::default())
        };
        let calls = Mutex::new(Vec::new());
        let report = |done, total| calls.lock().unwrap().push((done, total));
        render_streamed(Technique::DreamWorks, &Params::default(), &s, &report);
        let calls = calls.into_inner().unwrap();
        // The procedural bumps take a first pass for their steepest gradient.
        let total = if kind.bumps() { 80 } else { 40 };
        let want: Vec<(u64, u64)> = (0..=total).map(|d| (d, total)).collect();
        assert_eq!(calls, want, "{kind}");
    }
}
