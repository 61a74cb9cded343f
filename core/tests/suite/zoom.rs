//! Grids over a window of the square: cells placed in f64, and cos(x + y) exact near the
//! horizon down to windows of 1e-5 rad, against each technique's scalar formula on cosines
//! computed in f64 and rounded once.

// Test helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use std::f64::consts::FRAC_PI_2;
use terminator_core::renderer::Renderer;
use terminator_core::{
    Cosines, Field, GridSize, Params, Quantity, Technique, TechniqueRef, UserRef, UserTechnique,
    Window,
};

/// Windows 1e-5 rad a side centred on the horizon x + y = π/2 at several x.
fn horizon_windows() -> Vec<Window> {
    [0.02, 0.4, 1.0, 1.55]
        .into_iter()
        .map(|x: f64| {
            let y = FRAC_PI_2 - x;
            Window::new(x - 5e-6, x + 5e-6, y - 5e-6, y + 5e-6).unwrap()
        })
        .collect()
}

#[test]
fn a_window_of_1e_5_rad_on_the_horizon_is_exact() {
    let size = GridSize::square(64).unwrap();
    for w in horizon_windows() {
        let size = size.with_window(w);
        for p in Params::spread() {
            for t in Technique::ALL {
                let grid = Field::new(t, p, Quantity::G).evaluate(size);
                for j in 0..size.height {
                    for i in 0..size.width {
                        let (x, y) = (size.x64(i), size.y64(j));
                        let want = t.g(Cosines::planar64(x, y), &p);
                        let got = grid.at(i, j);
                        // Estevez' unclamped α² makes G steep in x near x = π/2.
                        let tol = if t == Technique::Estevez && !p.clamp_alpha2 {
                            1e-3
                        } else {
                            2e-5
                        };
                        let on = (x + y - FRAC_PI_2).abs() < 1e-10;
                        assert!(
                            (got - want).abs() <= tol || on,
                            "{t} {p:?} in {w} at ({x}, {y}): grid {got}, f64 cosines {want}"
                        );
                    }
                }
            }
        }
    }
}

/// The harsh cut falls exactly on the horizon in a deep window, where the plain
/// cos x cos y − sin x sin y in f32 misplaces it: the test above could fail.
#[test]
fn the_cut_falls_on_the_horizon_where_the_plain_product_would_miss_it() {
    // 512 cells over 1e-5 rad: 2e-8 apart, below what the f32 product resolves.
    let size = GridSize::square(512).unwrap();
    let (mut plain_wrong, mut cells) = (0, 0);
    for w in horizon_windows() {
        let size = size.with_window(w);
        let grid = Field::new(Technique::Harsh, Params::default(), Quantity::G).evaluate(size);
        for j in 0..size.height {
            for i in 0..size.width {
                let (x, y) = (size.x64(i), size.y64(j));
                let above = x + y < FRAC_PI_2;
                if (x + y - FRAC_PI_2).abs() < 1e-12 {
                    continue;
                }
                cells += 1;
                assert_eq!(grid.at(i, j) == 1.0, above, "({x}, {y}) in {w}");
                let (xf, yf) = (x as f32, y as f32);
                let plain = xf.cos() * yf.cos() - xf.sin() * yf.sin();
                plain_wrong += usize::from((plain > 0.0) != above);
            }
        }
    }
    assert!(plain_wrong > 100, "{plain_wrong} of {cells}");
}

#[test]
fn user_expressions_and_renderers_are_exact_in_a_window_too() {
    let size = GridSize::square(48).unwrap();
    let step = UserTechnique::new("cut", "step(0, ng_wi)", vec![], "").unwrap();
    let step: TechniqueRef = UserRef::new(step).into();
    let p = Params::default();
    for w in horizon_windows() {
        let size = size.with_window(w);
        let harsh = Field::new(Technique::Harsh, p, Quantity::G).evaluate(size);
        let user = Field::new(step.clone(), p, Quantity::G).evaluate(size);
        for j in 0..size.height {
            for i in 0..size.width {
                let (x, y) = (size.x64(i), size.y64(j));
                if (x + y - FRAC_PI_2).abs() < 1e-12 {
                    continue;
                }
                assert_eq!(user.at(i, j), harsh.at(i, j), "({x}, {y})");
            }
        }
        // MoonRay's custom fix, cell by cell from f64 dot products: 0 below the horizon.
        let moonray = Params {
            renderer: Renderer::MoonRay,
            ..p
        };
        let g = Field::new(Technique::DreamWorks, moonray, Quantity::G).evaluate(size);
        for j in 0..size.height {
            for i in 0..size.width {
                let (x, y) = (size.x64(i), size.y64(j));
                if x + y > FRAC_PI_2 + 1e-12 {
                    assert_eq!(g.at(i, j), 0.0, "({x}, {y})");
                } else if x + y < FRAC_PI_2 - 1e-12 {
                    assert!(g.at(i, j) > 0.0, "({x}, {y})");
                }
            }
        }
    }
}

/// A window's cells are the whole square's cells where they coincide: zooming changes where
/// the grid samples, not what a cell holds.
#[test]
fn a_window_agrees_with_the_whole_square_where_their_cells_coincide() {
    // 64 columns over [0, π/2]; a window of columns 16..32 and rows 8..24 of a 64² grid.
    let full = GridSize::square(64).unwrap();
    let (dx, dy) = (FRAC_PI_2 / 64.0, std::f64::consts::PI / 64.0);
    let w = Window::new(
        16.0 * dx,
        32.0 * dx,
        FRAC_PI_2 - 24.0 * dy,
        FRAC_PI_2 - 8.0 * dy,
    )
    .unwrap();
    let part = GridSize::square(16).unwrap().with_window(w);
    for t in Technique::ALL {
        let p = Params::default();
        let a = Field::new(t, p, Quantity::Shaded).evaluate(full);
        let b = Field::new(t, p, Quantity::Shaded).evaluate(part);
        for j in 0..16 {
            for i in 0..16 {
                let (va, vb) = (a.at(i + 16, j + 8), b.at(i, j));
                assert!((va - vb).abs() < 2e-5, "{t} ({i}, {j}): {va} vs {vb}");
            }
        }
    }
}
