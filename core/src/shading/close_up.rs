//! The close-up of the terminator band: a square of the image plane around the band, rendered
//! again at [`MAGNIFICATION`] times the resolution (not enlarged pixels), so that the fringe of
//! `harsh`, the detail `estevez` and `chiang` lose and the detail DreamWorks keeps are seen at
//! a glance, as the talk's Figure 3 insets show them.
//!
//! On the spheres the square is centred on the point of the band's middle, Ng·ωi =
//! [`BAND_MIDDLE`], nearest the camera: n = c ωi + √(1 − c²) û, û the unit part of the view
//! direction ẑ perpendicular to ωi. On the plane, whose Ng·ωi is one value, it is the tile's
//! middle. The close-up shows the same surface with the same bump scale as the full image.

use super::SurfaceKind;
use super::preview::{Progress, Scene, Stream, Window, plane_to_image, span_pixels};
use crate::params::Params;
use crate::technique_ref::TechniqueRef;
use glam::{Vec2, Vec3};
use image::RgbImage;

/// How much the close-up magnifies.
pub const MAGNIFICATION: u32 = 3;
/// The Ng·ωi the close-up centres on: between the edges of DreamWorks' band at the paper's
/// parameters (d runs from sin α ≈ 0.05 at x = 0 to sin(α + δ) ≈ 0.149), with the fringe below
/// it and the lit bumps above it in the square.
pub const BAND_MIDDLE: f32 = 0.08;

/// The window of the close-up for a scene.
pub fn window(scene: &Scene) -> Window {
    let half = Window::FULL.half / MAGNIFICATION as f32;
    let centre = match scene.surface.kind {
        SurfaceKind::Plane => Vec2::ZERO,
        _ => band_point(scene.light.direction()).truncate(),
    };
    Window { centre, half }
}

/// The point of the unit sphere with n·ωi = [`BAND_MIDDLE`] nearest the camera, pulled inside
/// the disc so that the square is mostly surface.
fn band_point(wi: Vec3) -> Vec3 {
    let c = BAND_MIDDLE;
    let u = (Vec3::Z - wi.z * wi)
        .try_normalize()
        .unwrap_or_else(|| wi.any_orthonormal_vector());
    let n = c * wi + (1.0 - c * c).sqrt() * u;
    // Keep the centre at most 0.8 from the disc's centre.
    let p = n.truncate();
    let r = p.length();
    if r > 0.8 {
        (p * (0.8 / r)).extend(0.0)
    } else {
        n
    }
}

/// The close-up's square in pixels of the `size`-pixel full image: (left, top, side).
pub fn pixel_square(window: Window, size: u32) -> (u32, u32, u32) {
    let top_left = window.centre + Vec2::new(-window.half, window.half);
    let side = (size as f32 * window.half / Window::FULL.half).round() as u32;
    let (x, y) = plane_to_image(top_left, size).unwrap_or((0, 0));
    (x, y, side.min(size))
}

/// Renders the close-up of each technique into `canvas` (technique k's at (`lefts[k]`,
/// `top`), `scene.size` square), streamed as [`super::preview::render_streamed_into`] is.
pub(crate) fn draw_close_ups(
    stream: &mut Stream<'_>,
    canvas: &mut RgbImage,
    (top, lefts): (u32, &[u32]),
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
) {
    stream.set_window(window(scene));
    let span = span_pixels(scene.size, scene.spp);
    stream.draw(canvas, (top, lefts), techniques, params, span);
}

/// One technique's close-up as an image of the scene's size.
pub fn render_close_up(
    technique: &TechniqueRef,
    params: &Params,
    scene: &Scene,
    progress: Progress,
) -> RgbImage {
    let mut image = RgbImage::new(scene.size, scene.size);
    let mut stream = Stream::with_steps(scene, progress, u64::from(scene.size));
    let techniques = [technique.clone()];
    draw_close_ups(
        &mut stream,
        &mut image,
        (0, &[0]),
        &techniques,
        params,
        scene,
    );
    image
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::preview::no_progress;
    use crate::shading::{Geometry, Light, Surface};
    use crate::technique::Technique;

    #[test]
    fn the_close_up_centres_on_the_band() {
        for light in [
            Light::default(),
            Light {
                azimuth: -60.0,
                elevation: 30.0,
            },
        ] {
            let wi = light.direction();
            let n = band_point(wi);
            assert!((n.dot(wi) - BAND_MIDDLE).abs() < 1e-4 && n.z > 0.0, "{n}");
        }
        // A light behind the sphere: the band is at the silhouette, pulled inside.
        let behind = band_point(Vec3::new(0.0, 0.0, -1.0));
        assert!(behind.truncate().length() <= 0.8 + 1e-6);
    }

    /// A window on the middle third of the image is the middle of a render three times the
    /// size: the window maps pixels to the image plane as the full image does.
    #[test]
    fn a_window_is_a_finer_render_of_its_square() {
        let p = Params::default();
        let t: TechniqueRef = Technique::Chiang.into();
        for kind in [SurfaceKind::Tilt, SurfaceKind::LowPoly] {
            let scene = Scene {
                surface: Surface {
                    kind,
                    ..Surface::default()
                },
                size: 40,
                spp: 1,
                ..Scene::default()
            };
            let mut close = RgbImage::new(40, 40);
            let mut stream = Stream::new(&scene, &no_progress);
            stream.set_window(Window {
                centre: Vec2::ZERO,
                half: Window::FULL.half / 3.0,
            });
            stream.draw(&mut close, (0, &[0]), std::slice::from_ref(&t), &p, 40);
            let big = Scene {
                size: 120,
                ..scene.clone()
            };
            let full = Geometry::build(&big.surface, big.size, 1).render(&t, &p, &big);
            let mut off = 0;
            for (x, y, px) in close.enumerate_pixels() {
                let want = full.get_pixel(40 + x, 40 + y)[0];
                assert!(
                    px[0].abs_diff(want) <= 1 || kind == SurfaceKind::LowPoly,
                    "{kind}"
                );
                off += usize::from(px[0].abs_diff(want) > 1);
            }
            // Facet edges may fall either side of a rounding.
            assert!(off <= 8, "{kind}: {off} pixels differ");
        }
    }

    #[test]
    fn the_close_up_shows_the_band_in_detail() {
        let scene = Scene {
            size: 64,
            ..Scene::default()
        };
        let p = Params::default();
        let t: TechniqueRef = Technique::None.into();
        let close = render_close_up(&t, &p, &scene, &no_progress);
        // Mostly surface, with dark and lit pixels both: the band, not the lit side.
        let lit = close.pixels().filter(|px| px[0] > 60).count();
        let dark = close.pixels().filter(|px| px[0] < 20).count();
        let n = 64 * 64;
        assert!(lit > n / 5 && dark > n / 10, "lit {lit}, dark {dark}");
        // And its square sits inside the full image.
        let (x, y, side) = pixel_square(window(&scene), scene.size);
        assert!(
            x + side <= scene.size && y + side <= scene.size && side == 21,
            "{x} {y} {side}"
        );
    }
}
