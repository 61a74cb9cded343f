//! The sphere preview in the window: the selected technique's sphere with its close-up and its
//! controls, the (a)–(e) row, light dragging, and the link from a sphere pixel back to its
//! point (x, y).
//!
//! A change re-shades at one sample per pixel on the UI thread (the cached geometry makes that
//! a few milliseconds for all spheres); a worker thread then refines to 16 samples per pixel
//! and the sharper images replace the quick ones when they arrive, if nothing changed meanwhile.

use super::analysis::Analyses;
use super::map_panel::MapPanel;
use super::state::{PixelOverlay, PreviewSettings, Settings};
use super::ticks::rad_deg;
use super::user::TechniqueId;
use egui::{
    Color32, ColorImage, Context, Grid, Rect, RichText, Sense, Slider, TextureHandle,
    TextureOptions, Ui, pos2, vec2,
};
use std::collections::HashMap;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};
use terminator_core::shading::close_up;
use terminator_core::{Frame, Geometry, Light, Params, Point, Scene, SurfaceKind, TechniqueRef};

/// Samples per pixel of the refined images.
pub const REFINED_SPP: u32 = 16;

/// Everything the spheres' pixels depend on.
#[derive(Clone, Debug, PartialEq)]
pub struct PreviewKey {
    /// Surface, material, light, exposure, size.
    pub scene: Scene,
    /// α, δ and the options.
    pub params: Params,
    /// The spheres shown: where each goes, and the technique it shades with.
    pub techniques: Vec<(TechniqueId, TechniqueRef)>,
}

type JobResult = (Arc<Geometry>, Vec<(TechniqueId, ColorImage)>);

struct Job {
    key: PreviewKey,
    rx: Receiver<JobResult>,
}

/// Renders a set of spheres from one geometry.
fn render_all(geometry: &Geometry, key: &PreviewKey) -> Vec<(TechniqueId, ColorImage)> {
    key.techniques
        .iter()
        .map(|(id, t)| {
            let img = geometry.render(t, &key.params, &key.scene);
            let size = [img.width() as usize, img.height() as usize];
            (*id, ColorImage::from_rgb(size, img.as_raw()))
        })
        .collect()
}

/// The preview's textures and caches.
#[derive(Default)]
pub struct Previews {
    geometry: Option<Arc<Geometry>>,
    refined: Option<Arc<Geometry>>,
    shown: Option<(PreviewKey, u32)>,
    textures: HashMap<TechniqueId, TextureHandle>,
    job: Option<Job>,
    scatter: Option<(Scene, Vec<[f64; 2]>)>,
    /// How long the last one-sample re-shade of all spheres took.
    pub last_shade: Duration,
    /// Samples per pixel of what is on screen.
    pub shown_spp: u32,
    /// How many times the spheres were re-shaded on the UI thread (for tests).
    pub reshades: u64,
}

impl Previews {
    /// Makes the textures show `key`: a quick one-sample shade now, the refined one later.
    pub fn ensure(&mut self, ctx: &Context, key: PreviewKey) {
        self.poll(ctx, &key);
        let up_to_date = self.shown.as_ref().is_some_and(|(k, _)| *k == key);
        if !up_to_date {
            let surface = &key.scene.surface;
            let geometry = match &self.geometry {
                Some(g) if g.surface == *surface && g.size == key.scene.size => g.clone(),
                _ => {
                    let g = Arc::new(Geometry::build(surface, key.scene.size, 1));
                    self.geometry = Some(g.clone());
                    g
                }
            };
            let t0 = Instant::now();
            let images = render_all(&geometry, &key);
            self.last_shade = t0.elapsed();
            self.reshades += 1;
            self.upload(ctx, images);
            self.shown = Some((key.clone(), 1));
            self.shown_spp = 1;
        }
        if self.shown_spp == 1 && self.job.is_none() {
            self.spawn(ctx, key);
        }
    }

    fn spawn(&mut self, ctx: &Context, key: PreviewKey) {
        let (tx, rx) = channel();
        let cached = self
            .refined
            .clone()
            .filter(|g| g.surface == key.scene.surface && g.size == key.scene.size);
        let (job_key, repaint) = (key.clone(), ctx.clone());
        std::thread::spawn(move || {
            let geometry = cached.unwrap_or_else(|| {
                Arc::new(Geometry::build(
                    &job_key.scene.surface,
                    job_key.scene.size,
                    REFINED_SPP,
                ))
            });
            let mut scene = job_key.scene;
            scene.spp = REFINED_SPP;
            let images = render_all(&geometry, &PreviewKey { scene, ..job_key });
            let _ = tx.send((geometry, images));
            repaint.request_repaint();
        });
        self.job = Some(Job { key, rx });
    }

    fn poll(&mut self, ctx: &Context, current: &PreviewKey) {
        let Some(job) = &self.job else { return };
        let Ok((geometry, images)) = job.rx.try_recv() else {
            return;
        };
        let fresh = job.key == *current;
        self.job = None;
        self.refined = Some(geometry);
        if fresh {
            self.upload(ctx, images);
            self.shown = Some((current.clone(), REFINED_SPP));
            self.shown_spp = REFINED_SPP;
        }
    }

    fn upload(&mut self, ctx: &Context, images: Vec<(TechniqueId, ColorImage)>) {
        for (t, image) in images {
            match self.textures.get_mut(&t) {
                Some(tex) => tex.set(image, TextureOptions::LINEAR),
                None => {
                    let name = format!("sphere-{}", t.key());
                    let tex = ctx.load_texture(name, image, TextureOptions::LINEAR);
                    self.textures.insert(t, tex);
                }
            }
        }
    }

    /// The texture of a technique's sphere.
    pub fn texture(&self, t: impl Into<TechniqueId>) -> Option<&TextureHandle> {
        self.textures.get(&t.into())
    }

    /// Drops the textures of techniques that no longer exist (a deleted user technique).
    pub fn retain(&mut self, keep: impl Fn(TechniqueId) -> bool) {
        self.textures.retain(|&id, _| keep(id));
    }

    /// Whether a refinement is running.
    pub fn refining(&self) -> bool {
        self.job.is_some()
    }

    /// The one-sample geometry on screen.
    pub fn geometry(&self) -> Option<&Geometry> {
        self.geometry.as_deref()
    }

    /// The one-sample geometry on screen, to share with a worker thread.
    pub fn shared_geometry(&self) -> Option<Arc<Geometry>> {
        self.geometry.clone()
    }

    /// The lit pixels' (x, y), every 4th pixel each way, cached by scene.
    pub fn scatter(&mut self, scene: &Scene) -> &[[f64; 2]] {
        let stale = self.scatter.as_ref().is_none_or(|(s, _)| s != scene);
        if stale && let Some(g) = &self.geometry {
            let pts = g
                .points(&scene.light, 4)
                .into_iter()
                .map(|p| [p.x as f64, p.y as f64])
                .collect();
            self.scatter = Some((scene.clone(), pts));
        }
        self.scatter
            .as_ref()
            .map(|(_, p)| p.as_slice())
            .unwrap_or(&[])
    }
}

/// What the pointer is doing over a sphere.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SphereHover {
    /// The configuration under the pointer, if it is on a sphere.
    pub frame: Option<Frame>,
}

/// The close-up's square on a sphere, as fractions of the image (0 to 1 across and down).
pub fn close_up_square(scene: &Scene) -> Rect {
    let size = scene.size.max(1);
    let (left, top, side) = close_up::pixel_square(close_up::window(scene), size);
    let s = size as f32;
    Rect::from_min_size(
        pos2(left as f32 / s, top as f32 / s),
        vec2(side as f32 / s, side as f32 / s),
    )
}

/// The colour of the close-up's square on the spheres.
const SQUARE: Color32 = Color32::from_rgb(110, 200, 255);

/// Shows one sphere image; dragging it moves the light, hovering reports the pixel's frame.
/// `square` (fractions of the image, see [`close_up_square`]) is outlined on it.
pub fn sphere_image(
    ui: &mut Ui,
    previews: &Previews,
    technique: TechniqueId,
    preview: &mut PreviewSettings,
    (side, square): (f32, Option<Rect>),
) -> SphereHover {
    let Some(tex) = previews.texture(technique) else {
        ui.allocate_space(vec2(side, side));
        return SphereHover::default();
    };
    let response = ui
        .add(
            egui::Image::new(tex)
                .fit_to_exact_size(vec2(side, side))
                .sense(Sense::click_and_drag()),
        )
        .on_hover_text("Drag to move the light");
    if let Some(sq) = square {
        let r = response.rect;
        let at = |p: egui::Pos2| r.min + p.to_vec2() * r.size();
        let outline = Rect::from_min_max(at(sq.min), at(sq.max));
        let stroke = egui::Stroke::new(1.5, SQUARE);
        ui.painter()
            .rect_stroke(outline, 0.0, stroke, egui::StrokeKind::Middle);
    }
    let mut hover = SphereHover::default();
    if response.dragged() {
        let d = response.drag_delta();
        let light = &mut preview.scene.light;
        light.azimuth = wrap_degrees(light.azimuth + d.x * 0.5);
        light.elevation = (light.elevation - d.y * 0.5).clamp(-90.0, 90.0);
    }
    if let (Some(pos), Some(g)) = (response.hover_pos(), previews.geometry()) {
        let rel = (pos - response.rect.min) / response.rect.size();
        let px = (rel.x * g.size as f32).floor();
        let py = (rel.y * g.size as f32).floor();
        if px >= 0.0 && py >= 0.0 {
            hover.frame = g.frame_at(px as u32, py as u32, &preview.scene.light);
        }
    }
    hover
}

fn wrap_degrees(v: f32) -> f32 {
    (v + 180.0).rem_euclid(360.0) - 180.0
}

/// The readout of a sphere pixel: the dot products, both forms of G, and which one renders.
pub fn pixel_readout(ui: &mut Ui, settings: &Settings, frame: Option<Frame>) {
    let Some(f) = frame else {
        ui.label(RichText::new("Hover a sphere to trace a pixel to the heatmap.").weak());
        return;
    };
    let t = settings.selected();
    let p = &settings.params;
    let point = f.point();
    Grid::new("pixel")
        .num_columns(2)
        .striped(true)
        .show(ui, |ui| {
            for (name, v) in [
                ("Ng·Ns", f.ng.dot(f.ns)),
                ("Ns·ωi", f.ns.dot(f.wi)),
                ("Ng·ωi", f.ng.dot(f.wi)),
            ] {
                ui.label(name);
                ui.label(format!("{v:.4}"));
                ui.end_row();
            }
            if let Some(pt) = point {
                ui.label("x");
                ui.label(rad_deg(pt.x));
                ui.end_row();
                ui.label("y");
                ui.label(rad_deg(pt.y));
                ui.end_row();
                ui.label(format!("G(x, y) {}", t.id()));
                ui.label(format!("{:.4}", t.g_planar(pt, p)));
                ui.end_row();
            }
            let lowpoly = settings.preview.scene.surface.kind == SurfaceKind::LowPoly;
            if t.reads_smooth_normal() && lowpoly {
                let label = format!("G(ng, N = ns, ns, wi) {}", t.id());
                ui.label(RichText::new(label).strong());
                let g = t.g_vector_smooth(f.ng, f.ns, f.ns, f.wi, p);
                ui.label(RichText::new(format!("{g:.4}")).strong());
            } else {
                ui.label(RichText::new(format!("G(ng, ns, wi) {}", t.id())).strong());
                let g = t.g_vector(f.ng, f.ns, f.wi, p);
                ui.label(RichText::new(format!("{g:.4}")).strong());
            }
            ui.end_row();
        });
    ui.label(
        RichText::new(
            "The render uses the vector form G(ng, ns, wi). Real bumps are not coplanar, so the planar G(x, y) \
             of the projected point can differ.",
        )
        .weak()
        .small(),
    );
}

/// The surface's own controls: for the bumps and the plane the map (see [`MapPanel`]), the
/// bump strength (the procedural bumps' and a height map's) and the seed; the tilt's x; the
/// low-poly's segments.
fn surface_controls(ui: &mut Ui, preview: &mut PreviewSettings, maps: &mut MapPanel) {
    match preview.scene.surface.kind {
        SurfaceKind::Bumps | SurfaceKind::Plane => {
            maps.ui(ui, preview);
            let kind = preview.texture().map(|m| m.kind);
            let surface = &mut preview.scene.surface;
            ui.add_enabled(
                !matches!(kind, Some(terminator_core::MapKind::Normal(_))),
                Slider::new(&mut surface.strength, 0.0..=89.0)
                    .text("bump strength")
                    .suffix("°"),
            )
            .on_hover_text("The largest angle between Ns and Ng (of the bumps or the height map).")
            .on_disabled_hover_text("A normal map leans by its strength K instead.");
            ui.add_enabled(
                kind.is_none(),
                egui::DragValue::new(&mut surface.seed).prefix("seed "),
            )
            .on_disabled_hover_text("The map replaces the procedural bumps.");
        }
        SurfaceKind::Tilt => {
            let strength = &mut preview.scene.surface.strength;
            ui.add(Slider::new(strength, 0.0..=89.0).text("tilt x").suffix("°"))
                .on_hover_text("Every Ns leans this far from Ng toward the light: one vertical line of the heatmap.");
        }
        SurfaceKind::LowPoly => {
            let segments = &mut preview.scene.surface.segments;
            ui.add(Slider::new(segments, 3..=64).text("segments"));
        }
    }
}

/// The controls of the preview: surface (and map), light, material, exposure, the lit pixels
/// on the heatmaps and the close-up.
pub fn preview_controls(ui: &mut Ui, preview: &mut PreviewSettings, maps: &mut MapPanel) {
    let kind = &mut preview.scene.surface.kind;
    egui::ComboBox::from_label("Surface")
        .selected_text(kind.label())
        .show_ui(ui, |ui| {
            for k in SurfaceKind::ALL {
                ui.selectable_value(kind, k, k.label());
            }
        });
    surface_controls(ui, preview, maps);
    let scene = &mut preview.scene;
    ui.add(
        Slider::new(&mut scene.light.azimuth, -180.0..=180.0)
            .text("light azimuth")
            .suffix("°"),
    )
    .on_hover_text("0 from the camera, +90 from the right, −90 from the left.");
    ui.add(
        Slider::new(&mut scene.light.elevation, -90.0..=90.0)
            .text("light elevation")
            .suffix("°"),
    );
    if ui.small_button("Grazing light").clicked() {
        scene.light = Light::default();
    }
    ui.checkbox(&mut scene.material.specular, "GGX specular");
    ui.add_enabled(
        scene.material.specular,
        Slider::new(&mut scene.material.roughness, 0.01..=1.0).text("roughness"),
    );
    ui.add(
        Slider::new(&mut scene.exposure, -4.0..=4.0)
            .text("exposure")
            .suffix(" EV"),
    );
    ui.horizontal(|ui| {
        ui.label("Lit pixels on the heatmaps");
        for o in PixelOverlay::ALL {
            ui.radio_value(&mut preview.overlay, o, o.label());
        }
    })
    .response
    .on_hover_text(
        "Where the preview's lit pixels fall on the square: a point each (every 4th pixel), \
         or how many fall in each part (brighter is more).",
    );
    ui.checkbox(&mut preview.close_up, "Close-up of the terminator band")
        .on_hover_text(format!(
            "Under the sphere, the square outlined on it rendered {}× finer.",
            close_up::MAGNIFICATION
        ));
}

/// What the preview panel reads and keeps besides the settings.
pub struct PanelInputs<'a> {
    /// The spheres' textures.
    pub previews: &'a Previews,
    /// The changed pixels and the close-ups.
    pub analysis: &'a Analyses,
    /// The map controls' state.
    pub maps: &'a mut MapPanel,
}

/// The preview side panel: the selected sphere and its close-up, the pixel readout, the
/// changed pixels and the controls. Also returns `Some(row?)` when an export of the sphere
/// (false) or the row (true) was asked for.
pub fn preview_panel(
    ui: &mut Ui,
    settings: &mut Settings,
    inputs: PanelInputs<'_>,
) -> (SphereHover, Option<bool>) {
    let PanelInputs {
        previews,
        analysis,
        maps,
    } = inputs;
    ui.heading("Preview");
    let t = settings.technique;
    ui.label(RichText::new(settings.resolve(t).panel_label()).strong());
    let side = ui.available_width().min(280.0);
    let scene = settings.preview.scene();
    let square = settings.preview.close_up.then(|| close_up_square(&scene));
    let hover = sphere_image(ui, previews, t, &mut settings.preview, (side, square));
    let status = if previews.refining() {
        "1 sample per pixel, refining…".to_owned()
    } else {
        format!("{} samples per pixel", previews.shown_spp)
    };
    ui.label(
        RichText::new(format!(
            "{status} · re-shade {:.1} ms",
            previews.last_shade.as_secs_f64() * 1e3
        ))
        .weak()
        .small(),
    );
    let mut export = None;
    ui.horizontal(|ui| {
        if ui.button("Export sphere…").clicked() {
            export = Some(false);
        }
        if ui.button("Export row…").clicked() {
            export = Some(true);
        }
    });
    if settings.preview.close_up {
        close_up_image(ui, analysis, t, side);
    }
    ui.separator();
    pixel_readout(ui, settings, hover.frame);
    ui.separator();
    super::changes_table::changes_ui(ui, settings, analysis);
    ui.separator();
    preview_controls(ui, &mut settings.preview, maps);
    (hover, export)
}

/// A technique's close-up, `side` points square, with its caption; room for it while it is
/// first rendered.
pub fn close_up_image(ui: &mut Ui, analysis: &Analyses, technique: TechniqueId, side: f32) {
    match analysis.close_up(technique) {
        Some(tex) => {
            ui.add(egui::Image::new(tex).fit_to_exact_size(vec2(side, side)))
                .on_hover_text(format!(
                    "The square outlined on the sphere, rendered {}× finer: the terminator band.",
                    close_up::MAGNIFICATION
                ));
        }
        None => {
            let (rect, _) = ui.allocate_exact_size(vec2(side, side), Sense::hover());
            let c = ui.visuals().weak_text_color();
            let font = egui::FontId::proportional(12.0);
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "rendering the close-up…",
                font,
                c,
            );
        }
    }
}

/// The (a)–(e) row, filling the width it is given; with the close-up on, each sphere's
/// close-up under it.
pub fn sphere_row(
    ui: &mut Ui,
    settings: &mut Settings,
    previews: &Previews,
    analysis: &Analyses,
) -> SphereHover {
    let panels = settings.figure_techniques();
    let n = panels.len() as f32;
    let side = ((ui.available_width() - 8.0 * n) / n).clamp(32.0, 190.0);
    let close = settings.preview.close_up;
    let square = close.then(|| close_up_square(&settings.preview.scene()));
    let mut hover = SphereHover::default();
    egui::ScrollArea::vertical().show(ui, |ui| {
        ui.horizontal_top(|ui| {
            for t in panels {
                ui.vertical(|ui| {
                    ui.set_width(side);
                    let text = RichText::new(settings.resolve(t).panel_label())
                        .strong()
                        .color(Color32::LIGHT_GRAY);
                    ui.add(egui::Label::new(text).wrap_mode(egui::TextWrapMode::Truncate));
                    let h = sphere_image(ui, previews, t, &mut settings.preview, (side, square));
                    hover.frame = hover.frame.or(h.frame);
                    if close {
                        close_up_image(ui, analysis, t, side);
                    }
                });
            }
        });
    });
    hover
}

/// The marker a sphere pixel leaves on the heatmaps.
pub fn marker(hover: &SphereHover) -> Option<Point> {
    hover.frame.and_then(|f| f.point())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn azimuth_wraps() {
        assert_eq!(wrap_degrees(190.0), -170.0);
        assert_eq!(wrap_degrees(-190.0), 170.0);
        assert_eq!(wrap_degrees(45.0), 45.0);
    }
}
