//! The sphere preview as a file: one technique's sphere, or a row of them labelled like the
//! talk's Figure 3, as PNG with the scene in text chunks; or one technique's sphere as OpenEXR
//! with the framework per pixel ([`crate::shading::channels`]).

use super::{Format, Output};
use crate::canvas::Canvas;
use crate::params::Params;
use crate::raster::text::{HAlign, VAlign, line_height};
use crate::shading::channels::render_channels;
use crate::shading::close_up;
pub use crate::shading::preview::no_progress;
use crate::shading::preview::{BACKGROUND, Progress, Stream, render_streamed, span_pixels};
use crate::shading::{Scene, srgb};
use crate::technique::Technique;
use crate::technique_ref::TechniqueRef;
use crate::{Error, Result};
use image::{Rgb, RgbImage};
use std::path::Path;

/// Renders the preview — one technique's sphere, or a labelled row when given several — at the
/// scene's size and samples, and writes it as PNG with its settings in text chunks, or (one
/// sphere, `.exr`) as linear float channels with the framework per pixel and the settings in
/// the header. Atomic. Returns what was drawn, e.g. "chiang", "row (a)–(e)" or
/// "row (a)–(e), mine".
///
/// The spheres are streamed ([`render_streamed_into`](crate::shading::preview::render_streamed_into)), so memory is the image (size² · 3
/// bytes a sphere, about 50 MB at 4096²) and its PNG encoding, plus about 5 MB a worker thread,
/// at any sample count.
pub fn export_sphere(
    path: &Path,
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
) -> Result<String> {
    let options = SphereOptions::default();
    export_sphere_with(
        &mut Output::File(path),
        techniques,
        params,
        scene,
        options,
        &no_progress,
    )
}

/// How a sphere file is drawn, beyond the scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SphereOptions {
    /// A row gets a second row of close-ups of the terminator band
    /// ([`crate::shading::close_up`]), and a square on each sphere where its close-up is.
    pub close_ups: bool,
}

impl Default for SphereOptions {
    fn default() -> Self {
        Self { close_ups: true }
    }
}

/// [`export_sphere`] with `options`, telling `progress` how far the render has got (see
/// [`render_streamed_into`](crate::shading::preview::render_streamed_into) for its steps); the file is written after the last step,
/// to `out` (a file or memory).
pub fn export_sphere_with(
    out: &mut Output<'_>,
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
    options: SphereOptions,
    progress: Progress,
) -> Result<String> {
    let format = sphere_format(out.path(), techniques.len())?;
    params.validate()?;
    scene.validate()?;
    let meta = metadata(techniques, params, scene);
    if let (Format::Exr, [t]) = (format, techniques) {
        let c = render_channels(t, params, scene, progress);
        let size = (c.size as usize, c.size as usize);
        let planes = c.into_exr_planes();
        super::exr::write_exr_planes(out, size, planes, &meta)?;
        return Ok(t.id().to_owned());
    }
    let (canvas, what) = match techniques {
        [t] => (
            Canvas::of_image(render_streamed(t, params, scene, progress)),
            t.id().to_owned(),
        ),
        row => {
            check_row_size(row.len(), scene.size, options.close_ups)?;
            (
                draw_row(row, params, scene, options.close_ups, progress),
                row_description(row),
            )
        }
    };
    super::figure::write_figure(out, format, canvas, &meta)?;
    Ok(what)
}

/// The most pixels a row's image may have: 256 megapixels, 768 MB as 8-bit RGB, so that the
/// export (the image, the PNG encoder's output and the worker threads) stays within 1 GB.
pub const MAX_ROW_PIXELS: u64 = 256 << 20;

/// Refuses a row of `count` spheres of `size` pixels whose image would pass
/// [`MAX_ROW_PIXELS`], naming the largest size that fits.
pub fn check_row_size(count: usize, size: u32, close_ups: bool) -> Result<()> {
    let count = count as u32;
    let pixels = |size: u32| {
        let l = RowLayout::new(size, count, close_ups);
        (l.width, l.height, u64::from(l.width) * u64::from(l.height))
    };
    let (width, height, n) = pixels(size);
    if n <= MAX_ROW_PIXELS {
        return Ok(());
    }
    let fits = (16..size)
        .rev()
        .find(|&s| pixels(s).2 <= MAX_ROW_PIXELS)
        .unwrap_or(16);
    Err(Error::RowTooLarge {
        width,
        height,
        fits,
    })
}

/// The sphere export's format: `.png`, `.svg` or `.pdf` (the labels as vector text), or
/// `.exr` for one sphere.
pub fn sphere_format(path: &Path, spheres: usize) -> Result<Format> {
    match (Format::from_path(path), spheres) {
        (Ok(f @ (Format::Png | Format::Svg | Format::Pdf)), _) => Ok(f),
        (Ok(Format::Exr), 1) => Ok(Format::Exr),
        (Ok(Format::Exr), _) => Err(Error::UnsupportedExtension {
            path: path.to_path_buf(),
            allowed: ".png, .svg or .pdf (a row has no .exr; .exr writes one sphere)",
        }),
        _ => Err(Error::UnsupportedExtension {
            path: path.to_path_buf(),
            allowed: ".png, .svg or .pdf, or .exr for one sphere",
        }),
    }
}

/// The settings a sphere file carries: software, techniques, parameters and scene.
pub fn row_metadata(
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
) -> super::Metadata {
    metadata(techniques, params, scene)
}

fn metadata(techniques: &[TechniqueRef], params: &Params, scene: &Scene) -> super::Metadata {
    let mut meta = technique_metadata(techniques, params);
    meta.push("Surface", &scene.surface.summary());
    let light = format!(
        "azimuth={} elevation={}",
        scene.light.azimuth, scene.light.elevation
    );
    meta.push("Light", &light);
    push_shading(&mut meta, scene);
    meta
}

/// What every rendered file says first: the software, what was drawn (one technique's id or
/// the row), each user technique's expression and values, and the parameters.
pub(crate) fn technique_metadata(techniques: &[TechniqueRef], params: &Params) -> super::Metadata {
    let mut meta = super::Metadata::software();
    let what = match techniques {
        [t] => t.id().to_owned(),
        row => row_description(row),
    };
    meta.push("Technique", &what);
    for u in techniques.iter().filter_map(|t| t.user()) {
        meta.push_user(u);
    }
    meta.push("Parameters", &params.summary());
    meta
}

/// What every rendered file says last: the material and the sampling.
pub(crate) fn push_shading(meta: &mut super::Metadata, scene: &Scene) {
    meta.push("Material", &scene.material.summary());
    let sampling = format!(
        "size={} spp={} exposure={}",
        scene.size, scene.spp, scene.exposure
    );
    meta.push("Sampling", &sampling);
}

/// What a row shows: "row (a)–(e)" for the figure's built-ins, then any user techniques by
/// name ("row (a)–(e), mine").
pub(crate) fn row_description(row: &[TechniqueRef]) -> String {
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
/// surface, size and samples; with `close_ups`, a second row beneath of each sphere's
/// close-up of the terminator band, whose square is outlined on the sphere. The spheres are
/// streamed straight into the row ([`render_streamed_into`](crate::shading::preview::render_streamed_into): each sampled once per span,
/// shaded for every technique), so memory is the row image plus about 5 MB a worker thread.
///
/// `progress` hears the spheres' steps, then `size` more for the close-ups.
pub fn render_row(
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
    close_ups: bool,
    progress: Progress,
) -> RgbImage {
    draw_row(techniques, params, scene, close_ups, progress).into_image()
}

/// [`render_row`] as marks: the spheres and close-ups as one image, the labels, squares and
/// caption over it (the one layout the row's PNG, SVG and PDF draw).
pub fn draw_row(
    techniques: &[TechniqueRef],
    params: &Params,
    scene: &Scene,
    close_ups: bool,
    progress: Progress,
) -> Canvas {
    let layout = RowLayout::new(scene.size, techniques.len() as u32, close_ups);
    let bg = srgb::encode_u8(BACKGROUND);
    let mut img = RgbImage::from_pixel(layout.width, layout.height, Rgb([bg; 3]));
    let extra = if close_ups { u64::from(scene.size) } else { 0 };
    let mut stream = Stream::with_steps(scene, progress, extra);
    let span = span_pixels(scene.size, scene.spp);
    let lefts = layout.lefts();
    stream.draw(&mut img, (layout.top, &lefts), techniques, params, span);
    if close_ups {
        let top = layout.close_up_top();
        close_up::draw_close_ups(
            &mut stream,
            &mut img,
            (top, &lefts),
            techniques,
            params,
            scene,
        );
    }
    let mut canvas = Canvas::of_image(img);
    for (t, &x0) in techniques.iter().zip(&lefts) {
        layout.label(&mut canvas, &t.panel_label(), x0, layout.gap);
    }
    if close_ups {
        let (x, y, side) = close_up::pixel_square(close_up::window(scene), scene.size);
        for &x0 in &lefts {
            let (x, y) = (i64::from(x0 + x), i64::from(layout.top + y));
            canvas.frame(x, y, side, side, SQUARE);
        }
        let caption = match scene.surface.kind {
            crate::shading::SurfaceKind::Plane => format!(
                "close-ups, {}× finer, of the squares on the tiles",
                close_up::MAGNIFICATION
            ),
            _ => format!(
                "close-ups, {}× finer, of the squares on the spheres: the terminator band",
                close_up::MAGNIFICATION
            ),
        };
        let centre = (
            layout.width as f32 / 2.0,
            (layout.top + scene.size + layout.gap) as f32 + layout.label_h as f32 / 2.0,
        );
        let align = (HAlign::Center, VAlign::Middle);
        canvas.text(&caption, centre, layout.px, align, [200; 3]);
    }
    canvas
}

/// The colour of the close-up squares on the spheres.
const SQUARE: [u8; 3] = [110, 200, 255];

/// Where a row's parts go: a label line, the spheres, and (with close-ups) a caption line and
/// the close-ups, `gap` apart.
pub(crate) struct RowLayout {
    size: u32,
    count: u32,
    px: f32,
    label_h: u32,
    pub(crate) gap: u32,
    pub(crate) top: u32,
    pub(crate) width: u32,
    pub(crate) height: u32,
}

impl RowLayout {
    pub(crate) fn new(size: u32, count: u32, close_ups: bool) -> Self {
        let px = (size as f32 / 14.0).clamp(11.0, 28.0);
        let label_h = (line_height(px) * 1.4).ceil() as u32;
        let gap = (size / 24).max(4);
        let rows = if close_ups { 2 } else { 1 };
        Self {
            size,
            count,
            px,
            label_h,
            gap,
            top: gap + label_h,
            width: count * size + (count + 1) * gap,
            height: rows * (size + label_h) + (rows + 1) * gap,
        }
    }

    pub(crate) fn lefts(&self) -> Vec<u32> {
        (0..self.count)
            .map(|k| self.gap + k * (self.size + self.gap))
            .collect()
    }

    fn close_up_top(&self) -> u32 {
        self.top + self.size + self.gap + self.label_h
    }

    /// A sphere's label, centred over it in the line starting at `y`.
    pub(crate) fn label(&self, canvas: &mut Canvas, text: &str, x0: u32, y: u32) {
        let centre = (
            x0 as f32 + self.size as f32 / 2.0,
            y as f32 + self.label_h as f32 / 2.0,
        );
        let align = (HAlign::Center, VAlign::Middle);
        canvas.text(text, centre, self.px, align, [230; 3]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::{Geometry, Surface, SurfaceKind};
    use crate::{UserRef, UserTechnique};

    /// The row as it was drawn from the cached geometry: each sphere rendered whole, pasted,
    /// then its label.
    fn cached_row(techniques: &[TechniqueRef], params: &Params, scene: &Scene) -> RgbImage {
        let geometry = Geometry::build(&scene.surface, scene.size, scene.spp);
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
            crate::raster::text::draw_text(&mut img, &t.panel_label(), centre, px, align, [230; 3]);
        }
        img
    }

    #[test]
    fn a_row_past_the_pixel_budget_is_refused_with_the_size_that_fits() {
        let nine = Technique::ALL.len();
        assert!(check_row_size(5, 4096, true).is_ok());
        assert!(check_row_size(nine, 4096, false).is_ok());
        let e = check_row_size(nine, 4096, true).unwrap_err().to_string();
        assert!(e.contains("256 megapixels"), "{e}");
        let Error::RowTooLarge { fits, .. } = check_row_size(nine, 4096, true).unwrap_err() else {
            panic!("{e}")
        };
        assert!(check_row_size(nine, fits, true).is_ok());
        assert!(check_row_size(nine, fits + 1, true).is_err());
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
            let streamed = render_row(&row, &p, &scene, false, &no_progress);
            assert_eq!(streamed, cached_row(&row, &p, &scene), "{kind}");
        }
    }
}
