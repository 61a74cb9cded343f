//! The sphere preview as a file: one technique's sphere, or a row of them labelled like the
//! talk's Figure 3, as PNG with the scene in text chunks.

use crate::Result;
use crate::params::Params;
use crate::raster::text::{HAlign, VAlign, draw_text, line_height};
use crate::shading::preview::{
    BACKGROUND, Progress, no_progress, render_streamed, render_streamed_into,
};
use crate::shading::{Scene, srgb};
use crate::technique::Technique;
use crate::technique_ref::TechniqueRef;
use image::{Rgb, RgbImage};

/// Renders the preview — one technique's sphere, or a labelled row when given several — at the
/// scene's size and samples, and writes it as PNG with its settings in text chunks. Atomic.
/// Returns what was drawn, e.g. "chiang", "row (a)–(e)" or "row (a)–(e), mine".
///
/// The spheres are streamed ([`render_streamed_into`]), so memory is the image (size² · 3
/// bytes a sphere, about 50 MB at 4096²) and its PNG encoding, plus about 5 MB a worker thread,
/// at any sample count.
pub fn export_sphere(
    path: &std::path::Path,
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
) -> Result<String> {
    export_sphere_with_progress(path, techniques, params, scene, &no_progress)
}

/// [`export_sphere`], telling `progress` how far the render has got (see
/// [`render_streamed_into`] for its steps); the PNG is written after the last step.
pub fn export_sphere_with_progress(
    path: &std::path::Path,
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
    progress: Progress,
) -> Result<String> {
    super::require_png(path)?;
    params.validate()?;
    scene.validate()?;
    let (image, what) = match techniques {
        [t] => (
            render_streamed(t, params, scene, progress),
            t.id().to_owned(),
        ),
        row => (
            render_row(row, params, scene, progress),
            row_description(row),
        ),
    };

    let mut meta = super::Metadata::software();
    meta.push("Technique", &what);
    for u in techniques.iter().filter_map(|t| t.user()) {
        meta.push_user(u);
    }
    meta.push("Parameters", &params.summary());
    meta.push("Surface", &format!("{:?}", scene.surface));
    let light = format!(
        "azimuth={} elevation={}",
        scene.light.azimuth, scene.light.elevation
    );
    meta.push("Light", &light);
    meta.push("Material", &format!("{:?}", scene.material));
    let sampling = format!(
        "size={} spp={} exposure={}",
        scene.size, scene.spp, scene.exposure
    );
    meta.push("Sampling", &sampling);
    super::png::write_png(path, &image, &meta)?;
    Ok(what)
}

/// What a row shows: "row (a)–(e)" for the figure's built-ins, then any user techniques by
/// name ("row (a)–(e), mine").
fn row_description(row: &[TechniqueRef]) -> String {
    let last = row
        .iter()
        .rev()
        .find_map(TechniqueRef::builtin)
        .map(Technique::figure_letter);
    let mut parts: Vec<String> = last.map(|l| format!("(a)–({l})")).into_iter().collect();
    parts.extend(
        row.iter()
            .filter_map(|t| t.user())
            .map(|u| u.technique.name.clone()),
    );
    format!("row {}", parts.join(", "))
}

/// A row of spheres, one per technique, labelled like Figure 3 of the talk, at the scene's
/// surface, size and samples. The spheres are streamed straight into the row
/// ([`render_streamed_into`]: each sampled once per span, shaded for every technique), so
/// memory is the row image plus about 5 MB a worker thread.
pub fn render_row(
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
    progress: Progress,
) -> RgbImage {
    let n = scene.size;
    let px = (n as f32 / 14.0).clamp(11.0, 28.0);
    let label_h = (line_height(px) * 1.4).ceil() as u32;
    let gap = (n / 24).max(4);
    let count = techniques.len() as u32;
    let width = count * n + (count + 1) * gap;
    let height = n + label_h + 2 * gap;
    let bg = srgb::encode_u8(BACKGROUND);
    let mut img = RgbImage::from_pixel(width, height, Rgb([bg; 3]));
    let lefts: Vec<u32> = (0..count).map(|k| gap + k * (n + gap)).collect();
    render_streamed_into(
        &mut img,
        gap + label_h,
        &lefts,
        techniques,
        params,
        scene,
        progress,
    );
    for (t, &x0) in techniques.iter().zip(&lefts) {
        let centre = (
            x0 as f32 + n as f32 / 2.0,
            gap as f32 + label_h as f32 / 2.0,
        );
        draw_text(
            &mut img,
            &t.panel_label(),
            centre,
            px,
            (HAlign::Center, VAlign::Middle),
            [230, 230, 230],
        );
    }
    img
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::{Geometry, Surface, SurfaceKind};
    use crate::{UserRef, UserTechnique};

    /// The row as it was drawn from the cached geometry: each sphere rendered whole, pasted,
    /// then its label.
    fn cached_row(techniques: &[TechniqueRef], params: &Params, scene: &Scene) -> RgbImage {
        let geometry = Geometry::build(scene.surface, scene.size, scene.spp);
        let n = scene.size;
        let px = (n as f32 / 14.0).clamp(11.0, 28.0);
        let label_h = (line_height(px) * 1.4).ceil() as u32;
        let gap = (n / 24).max(4);
        let count = techniques.len() as u32;
        let (width, height) = (count * n + (count + 1) * gap, n + label_h + 2 * gap);
        let bg = srgb::encode_u8(BACKGROUND);
        let mut img = RgbImage::from_pixel(width, height, Rgb([bg; 3]));
        for (k, t) in techniques.iter().enumerate() {
            let x0 = gap + k as u32 * (n + gap);
            let sphere = geometry.render(t, params, scene);
            image::imageops::replace(&mut img, &sphere, x0 as i64, (gap + label_h) as i64);
            let centre = (
                x0 as f32 + n as f32 / 2.0,
                gap as f32 + label_h as f32 / 2.0,
            );
            let align = (HAlign::Center, VAlign::Middle);
            draw_text(&mut img, &t.panel_label(), centre, px, align, [230; 3]);
        }
        img
    }

    #[test]
    fn the_streamed_row_is_the_cached_row() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../techniques");
        let user = UserTechnique::load(&dir.join("eq3.toml")).expect("the example loads");
        let mut row: Vec<TechniqueRef> = Technique::FIGURE_1.map(Into::into).to_vec();
        row.push(Technique::EstevezSmooth.into());
        row.push(UserRef::new(user).into());
        for kind in SurfaceKind::ALL {
            let scene = Scene {
                surface: Surface {
                    kind,
                    segments: 7,
                    ..Surface::default()
                },
                size: 40,
                spp: 3,
                ..Scene::default()
            };
            let p = Params::default();
            let streamed = render_row(&row, &p, &scene, &no_progress);
            assert_eq!(streamed, cached_row(&row, &p, &scene), "{kind}");
        }
    }
}
