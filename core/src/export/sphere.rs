//! The sphere preview as a file: one technique's sphere, or a row of them labelled like the
//! talk's Figure 3, as PNG with the scene in text chunks.

use crate::Result;
use crate::params::Params;
use crate::raster::text::{HAlign, VAlign, draw_text, line_height};
use crate::shading::preview::BACKGROUND;
use crate::shading::{Geometry, Scene, srgb};
use crate::technique::Technique;
use crate::technique_ref::TechniqueRef;
use image::{Rgb, RgbImage};

/// Renders the preview — one technique's sphere, or a labelled row when given several — at the
/// scene's size and samples, and writes it as PNG with its settings in text chunks. Atomic.
/// Returns what was drawn, e.g. "chiang", "row (a)–(e)" or "row (a)–(e), mine".
pub fn export_sphere(
    path: &std::path::Path,
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
) -> Result<String> {
    super::require_png(path)?;
    params.validate()?;
    scene.validate()?;
    let geometry = Geometry::build(scene.surface, scene.size, scene.spp);
    let (image, what) = match techniques {
        [t] => (geometry.render(t, params, scene), t.id().to_owned()),
        row => (
            render_row(&geometry, row, params, scene),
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

/// A row of spheres, one per technique, labelled like Figure 3 of the talk.
pub fn render_row(
    geometry: &Geometry,
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
) -> RgbImage {
    let n = geometry.size;
    let px = (n as f32 / 14.0).clamp(11.0, 28.0);
    let label_h = (line_height(px) * 1.4).ceil() as u32;
    let gap = (n / 24).max(4);
    let count = techniques.len() as u32;
    let width = count * n + (count + 1) * gap;
    let height = n + label_h + 2 * gap;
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
