//! The sphere preview in the window: the selected technique's sphere with its close-up and its
//! controls, the (a)–(e) row, light dragging, and the link from a sphere pixel back to its
//! point (x, y). With the *Mesh* surface the same images, row and links show the user's mesh
//! instead (see [`super::mesh_panel`]): dragging orbits the camera, shift-dragging moves the
//! light.
//!
//! A change re-shades at one sample per pixel on the UI thread (the cached geometry makes that
//! a few milliseconds for all spheres); a worker thread then refines to 16 samples per pixel
//! (fewer for a mesh whose samples would not fit
//! [`super::preview_geometry::MESH_REFINED_BUDGET`]) and the sharper
//! images replace the quick ones when they arrive, if nothing changed meanwhile.

use super::analysis::Analyses;
use super::map_panel::MapPanel;
use super::mesh_panel::{MeshPanel, ORBIT_DEGREES_PER_POINT};
use super::preview_geometry::{MeshShot, PreviewGeometry};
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
use terminator_core::renderer::Renderer;
use terminator_core::shading::close_up;
use terminator_core::{Frame, Geometry, Light, Point, Scene, SurfaceKind, Vec3};
use web_time::{Duration, Instant};

pub use super::preview_geometry::{PreviewKey, REFINED_SPP};

/// The samples per pixel of the next refinement from `shown` toward `target`: the target at
/// once `on_threads` (the desktop renders it on a worker thread); in the browser, where it
/// runs between frames, four times as many as shown (1, 4, 16), so that no pass holds a frame
/// long.
pub fn next_spp(shown: u32, target: u32, on_threads: bool) -> u32 {
    if on_threads {
        target
    } else {
        shown.saturating_mul(4).clamp(1, target)
    }
}

type JobResult = (PreviewGeometry, Vec<(TechniqueId, ColorImage)>);

struct Job {
    key: PreviewKey,
    rx: Receiver<JobResult>,
}

/// Renders a set of spheres (or meshes) from one geometry.
fn render_all(geometry: &PreviewGeometry, key: &PreviewKey) -> Vec<(TechniqueId, ColorImage)> {
    key.techniques
        .iter()
        .map(|(id, t)| (*id, geometry.render(t, &key.params, &key.scene)))
        .collect()
}

/// The geometry of `key` at `spp`: `cached` if it fits, else built (for a mesh, from the
/// cached hits where only the light or the offset changed).
fn geometry_for(cached: Option<&PreviewGeometry>, key: &PreviewKey, spp: u32) -> PreviewGeometry {
    let scene = &key.scene;
    match &key.mesh {
        Some(mesh) => {
            let shot = match cached {
                Some(PreviewGeometry::Mesh(m)) => Some(m),
                _ => None,
            };
            PreviewGeometry::Mesh(MeshShot::for_key(shot, mesh, scene, spp))
        }
        None => match cached {
            Some(g @ PreviewGeometry::Sphere(_)) if g.fits(scene, None, spp) => g.clone(),
            _ => {
                PreviewGeometry::Sphere(Arc::new(Geometry::build(&scene.surface, scene.size, spp)))
            }
        },
    }
}

/// The preview's textures and caches.
#[derive(Default)]
pub struct Previews {
    geometry: Option<Arc<Geometry>>,
    mesh: Option<Arc<MeshShot>>,
    current: Option<PreviewGeometry>,
    refined: Option<PreviewGeometry>,
    shown: Option<(PreviewKey, u32)>,
    textures: HashMap<TechniqueId, TextureHandle>,
    job: Option<Job>,
    scatter: Option<(Scene, PreviewGeometry, Vec<[f64; 2]>)>,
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
            let geometry = self.one_sample(&key);
            let t0 = Instant::now();
            let images = render_all(&geometry, &key);
            self.last_shade = t0.elapsed();
            self.reshades += 1;
            self.upload(ctx, images);
            self.shown = Some((key.clone(), 1));
            self.shown_spp = 1;
        }
        if self.shown_spp < key.refined_spp() && self.job.is_none() {
            self.spawn(ctx, key);
        }
    }

    /// The one-sample geometry of `key`, from the caches where it fits; it becomes current.
    fn one_sample(&mut self, key: &PreviewKey) -> PreviewGeometry {
        let geometry = if key.mesh.is_some() {
            let cached = self.mesh.clone().map(PreviewGeometry::Mesh);
            let g = geometry_for(cached.as_ref(), key, 1);
            if let PreviewGeometry::Mesh(m) = &g {
                self.mesh = Some(m.clone());
            }
            g
        } else {
            let cached = self.geometry.clone().map(PreviewGeometry::Sphere);
            let g = geometry_for(cached.as_ref(), key, 1);
            if let PreviewGeometry::Sphere(s) = &g {
                self.geometry = Some(s.clone());
            }
            g
        };
        self.current = Some(geometry.clone());
        geometry
    }

    fn spawn(&mut self, ctx: &Context, key: PreviewKey) {
        let (tx, rx) = channel();
        let threads = cfg!(not(target_arch = "wasm32"));
        let spp = next_spp(self.shown_spp, key.refined_spp(), threads);
        // A refined mesh whose hits cannot be reused is dropped now: two would not fit the
        // memory budget.
        let cached = self.refined.take().filter(|g| match (g, &key.mesh) {
            (PreviewGeometry::Mesh(m), Some(k)) => m.hits_fit(k, &key.scene, spp),
            (PreviewGeometry::Sphere(_), None) => g.fits(&key.scene, None, spp),
            _ => false,
        });
        self.refined = cached.clone();
        let (job_key, repaint) = (key.clone(), ctx.clone());
        super::jobs::spawn(move || {
            let geometry = geometry_for(cached.as_ref(), &job_key, spp);
            drop(cached);
            let mut scene = job_key.scene;
            scene.spp = spp;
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
        let spp = geometry.spp();
        self.refined = Some(geometry);
        if fresh {
            self.upload(ctx, images);
            self.shown = Some((current.clone(), spp));
            self.shown_spp = spp;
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

    /// Whether the textures show the user's mesh (rather than the sphere).
    pub fn shows_mesh(&self) -> bool {
        self.shown.as_ref().is_some_and(|(k, _)| k.mesh.is_some())
    }

    /// The sphere's one-sample geometry (the last one built, even while a mesh shows).
    pub fn geometry(&self) -> Option<&Geometry> {
        self.geometry.as_deref()
    }

    /// The mesh's one-sample hits and shadows (the last ones built).
    pub fn mesh_shot(&self) -> Option<&MeshShot> {
        self.mesh.as_deref()
    }

    /// The one-sample geometry on screen, sphere or mesh, to share with a worker thread.
    pub fn current(&self) -> Option<PreviewGeometry> {
        self.current.clone()
    }

    /// The lit pixels' (x, y), every 4th pixel each way, cached by scene and geometry.
    pub fn scatter(&mut self, scene: &Scene) -> &[[f64; 2]] {
        let stale = self.scatter.as_ref().is_none_or(|(s, g, _)| {
            s != scene || !self.current.as_ref().is_some_and(|c| c.same(g))
        });
        if stale && let Some(g) = &self.current {
            let pts = g
                .points(&scene.light, 4)
                .into_iter()
                .map(|p| [p.x as f64, p.y as f64])
                .collect();
            self.scatter = Some((scene.clone(), g.clone(), pts));
        }
        self.scatter
            .as_ref()
            .map(|(_, _, p)| p.as_slice())
            .unwrap_or(&[])
    }
}

/// What the pointer is doing over a sphere.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SphereHover {
    /// The configuration under the pointer, if it is on a sphere.
    pub frame: Option<Frame>,
    /// On a mesh, the pixel's interpolated vertex normal before any map.
    pub smooth: Option<Vec3>,
    /// On a mesh, whether the pixel's shadow ray reached the light.
    pub visible: Option<bool>,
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

/// The accessible name of the preview's sphere image.
pub const SPHERE_IMAGE: &str = "The sphere, shaded by the selected technique";
/// The accessible name of the preview's mesh image.
pub const MESH_IMAGE: &str = "The mesh, shaded by the selected technique";

/// The colour of the close-up's square on the spheres.
const SQUARE: Color32 = Color32::from_rgb(110, 200, 255);

/// Shows one sphere image; dragging it moves the light, hovering reports the pixel's frame.
/// `square` (fractions of the image, see [`close_up_square`]) is outlined on it. On the mesh,
/// dragging orbits the camera and shift-dragging moves the light.
pub fn sphere_image(
    ui: &mut Ui,
    previews: &Previews,
    technique: TechniqueId,
    preview: &mut PreviewSettings,
    (side, square): (f32, Option<Rect>),
) -> SphereHover {
    let mesh = preview.mesh.shown;
    let tex = previews
        .texture(technique)
        .filter(|_| previews.shows_mesh() == mesh);
    let Some(tex) = tex else {
        let (rect, _) = ui.allocate_exact_size(vec2(side, side), Sense::hover());
        if mesh {
            let c = ui.visuals().weak_text_color();
            let font = egui::FontId::proportional(12.0);
            let text = "No mesh yet:\nopen or drop an\n.obj, .gltf or .glb";
            ui.painter()
                .text(rect.center(), egui::Align2::CENTER_CENTER, text, font, c);
        }
        return SphereHover::default();
    };
    let tip = if mesh {
        "Drag to orbit the camera, Shift-drag to move the light"
    } else {
        "Drag to move the light"
    };
    let response = ui
        .add(
            egui::Image::new(tex)
                .fit_to_exact_size(vec2(side, side))
                .sense(Sense::click_and_drag()),
        )
        .on_hover_text(tip);
    // Named for screen readers (and the UI tests): the picture the drag acts on.
    let name = if mesh { MESH_IMAGE } else { SPHERE_IMAGE };
    response.widget_info(|| egui::WidgetInfo::labeled(egui::WidgetType::Image, true, name));
    if let Some(sq) = square.filter(|_| !mesh) {
        let r = response.rect;
        let at = |p: egui::Pos2| r.min + p.to_vec2() * r.size();
        let outline = Rect::from_min_max(at(sq.min), at(sq.max));
        let stroke = egui::Stroke::new(1.5, SQUARE);
        ui.painter()
            .rect_stroke(outline, 0.0, stroke, egui::StrokeKind::Middle);
    }
    if response.dragged() {
        let d = response.drag_delta();
        if mesh && !ui.input(|i| i.modifiers.shift) {
            let k = ORBIT_DEGREES_PER_POINT;
            // The core's vector types come through its `Vec3`: the turn is its x and y.
            let turn = Vec3::new(-d.x * k, d.y * k, 0.0).truncate();
            preview.mesh.orbit = preview.mesh.orbit.dragged(turn);
            preview.mesh.file_camera = false;
        } else {
            preview.mesh.file_light = false;
            let light = &mut preview.scene.light;
            light.azimuth = wrap_degrees(light.azimuth + d.x * 0.5);
            light.elevation = (light.elevation - d.y * 0.5).clamp(-90.0, 90.0);
        }
    }
    let mut hover = SphereHover::default();
    if let (Some(pos), Some(g)) = (response.hover_pos(), previews.current.as_ref()) {
        let rel = (pos - response.rect.min) / response.rect.size();
        let px = (rel.x * g.size() as f32).floor();
        let py = (rel.y * g.size() as f32).floor();
        if px >= 0.0 && py >= 0.0 {
            let pixel = g.pixel(px as u32, py as u32, &preview.scene.light);
            hover.frame = pixel.map(|p| p.frame);
            hover.smooth = pixel.and_then(|p| p.smooth);
            hover.visible = pixel.and_then(|p| p.visible);
        }
    }
    hover
}

fn wrap_degrees(v: f32) -> f32 {
    (v + 180.0).rem_euclid(360.0) - 180.0
}

/// The panel's one row about the readout: how to get it, or where it is while the pointer is
/// on the image.
pub fn pixel_hint(ui: &mut Ui, settings: &Settings, hovering: bool) {
    let text = match (hovering, settings.preview.mesh.shown) {
        (true, _) => "◀ The pixel under the pointer, beside the panel.",
        (false, true) => "Hover the mesh to trace a pixel to the heatmap.",
        (false, false) => "Hover a sphere to trace a pixel to the heatmap.",
    };
    ui.label(RichText::new(text).weak());
}

/// The readout of a sphere (or mesh) pixel: the dot products, both forms of G, and which one
/// renders; nothing off the image.
pub fn pixel_readout(ui: &mut Ui, settings: &Settings, hover: &SphereHover) {
    let Some(f) = hover.frame else {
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
                ui.label(format!("G(x, y) {}", t.name()));
                ui.label(format!("{:.4}", t.g_planar(pt, p)));
                ui.end_row();
            }
            let lowpoly = settings.preview.scene.surface.kind == SurfaceKind::LowPoly;
            if let (true, Some(n)) = (t.reads_smooth_normal(), hover.smooth) {
                let label = format!("G(ng, N, ns, wi) {}", t.name());
                ui.label(RichText::new(label).strong());
                let g = t.g_vector_smooth(f.ng, n, f.ns, f.wi, p);
                ui.label(RichText::new(format!("{g:.4}")).strong());
            } else if t.reads_smooth_normal() && lowpoly {
                let label = format!("G(ng, N = ns, ns, wi) {}", t.name());
                ui.label(RichText::new(label).strong());
                let g = t.g_vector_smooth(f.ng, f.ns, f.ns, f.wi, p);
                ui.label(RichText::new(format!("{g:.4}")).strong());
            } else {
                ui.label(RichText::new(format!("G(ng, ns, wi) {}", t.name())).strong());
                let g = t.g_vector(f.ng, f.ns, f.wi, p);
                ui.label(RichText::new(format!("{g:.4}")).strong());
            }
            ui.end_row();
            if let Some(visible) = hover.visible {
                ui.label("shadow ray");
                ui.label(if f.ns.dot(f.wi) <= 0.0 {
                    "not cast (Ns faces away)"
                } else if visible {
                    "reaches the light"
                } else {
                    "blocked: the pixel is dark"
                });
                ui.end_row();
            }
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

/// The mesh's controls (see [`MeshPanel`]), then the map that replaces its own normal texture
/// and, for a height map, the bump strength.
fn mesh_controls(
    ui: &mut Ui,
    preview: &mut PreviewSettings,
    renderer: Renderer,
    (maps, meshes): (&mut MapPanel, &mut MeshPanel),
) {
    meshes.ui(ui, preview);
    let offset = preview.mesh.view().geometry_offset.is_some();
    ui.label(
        RichText::new(pipeline_caption(renderer, offset))
            .weak()
            .small(),
    )
    .on_hover_text(renderer.pipeline().describe());
    ui.label(
        RichText::new("A map here replaces the mesh's own normal texture.")
            .weak()
            .small(),
    );
    maps.ui(ui, preview);
    let height = matches!(
        preview.texture().map(|m| m.kind),
        Some(terminator_core::MapKind::Height)
    );
    ui.add_enabled(
        height,
        Slider::new(&mut preview.scene.surface.strength, 0.0..=89.0)
            .text("bump strength")
            .suffix("°"),
    )
    .on_hover_text("The largest angle between Ns and Ng the height map makes.")
    .on_disabled_hover_text("Only a height (bump) map leans by the bump strength.");
}

/// What the mesh preview is under `renderer`'s pipeline, with the geometry offset on or off:
/// "as Blender 4.5 LTS's Cycles renders it" only where the parity suite has shown it
/// ([`Renderer::render_checked`]).
pub fn pipeline_caption(renderer: Renderer, geometry_offset: bool) -> String {
    match renderer.render_checked(geometry_offset) {
        Some(checked) => format!("The mesh {checked}: pixel for pixel, in the parity suite."),
        None if renderer == Renderer::Mitsuba => "The mesh under Mitsuba 3 with the tool's \
             geometry offset, which Mitsuba has not: no renderer's render is checked against \
             this."
            .to_owned(),
        None => format!(
            "The mesh under {}: Ng the facet normal, as the framework has it; no renderer's \
             render is checked against this.",
            renderer.name()
        ),
    }
}

/// The label of the surface menu's mesh entry.
pub const MESH_SURFACE: &str = "Mesh";

/// The surface menu: the sphere's surfaces, then the user's mesh.
fn surface_menu(ui: &mut Ui, preview: &mut PreviewSettings) {
    let mesh = preview.mesh.shown;
    let kind = preview.scene.surface.kind;
    let selected = if mesh { MESH_SURFACE } else { kind.label() };
    egui::ComboBox::from_label("Surface")
        .selected_text(selected)
        .show_ui(ui, |ui| {
            for k in SurfaceKind::ALL {
                if ui.selectable_label(!mesh && kind == k, k.label()).clicked() {
                    preview.scene.surface.kind = k;
                    preview.mesh.shown = false;
                }
            }
            let entry = ui
                .selectable_label(mesh, MESH_SURFACE)
                .on_hover_text("Your own OBJ, glTF or GLB mesh, ray traced with shadow rays.");
            if entry.clicked() {
                preview.mesh.shown = true;
            }
        });
}

/// The controls of the preview: surface (and map, or mesh), light, material, exposure, the lit
/// pixels on the heatmaps and the close-up.
pub fn preview_controls(
    ui: &mut Ui,
    preview: &mut PreviewSettings,
    renderer: Renderer,
    (maps, meshes): (&mut MapPanel, &mut MeshPanel),
) {
    surface_menu(ui, preview);
    if preview.mesh.shown {
        mesh_controls(ui, preview, renderer, (maps, meshes));
    } else {
        surface_controls(ui, preview, maps);
    }
    let staged = preview.mesh.shown && meshes.stages();
    let scene = &mut preview.scene;
    let az = ui
        .add(
            Slider::new(&mut scene.light.azimuth, -180.0..=180.0)
                .text("light azimuth")
                .suffix("°"),
        )
        .on_hover_text("0 from the camera, +90 from the right, −90 from the left.");
    let el = ui.add(
        Slider::new(&mut scene.light.elevation, -90.0..=90.0)
            .text("light elevation")
            .suffix("°"),
    );
    let grazing = ui.small_button("Grazing light").clicked();
    if grazing {
        scene.light = Light::default();
    }
    if az.changed() || el.changed() || grazing {
        preview.mesh.file_light = false;
    }
    let scene = &mut preview.scene;
    ui.add_enabled(
        !staged,
        egui::Checkbox::new(&mut scene.material.specular, "GGX specular"),
    )
    .on_disabled_hover_text("A file's scene is drawn in its base colour, diffuse.");
    ui.add_enabled(
        scene.material.specular,
        Slider::new(&mut scene.material.roughness, 0.01..=1.0).text("roughness"),
    );
    ui.add(
        Slider::new(&mut scene.exposure, -4.0..=4.0)
            .text("exposure")
            .suffix(" EV"),
    );
    // Wrapped, so that the panel keeps its width (a narrow one would grow to hold the row).
    ui.horizontal_wrapped(|ui| {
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
    let sphere = !preview.mesh.shown;
    ui.add_enabled(
        sphere,
        egui::Checkbox::new(&mut preview.close_up, "Close-up of the terminator band"),
    )
    .on_hover_text(format!(
        "Under the sphere, the square outlined on it rendered {}× finer.",
        close_up::MAGNIFICATION
    ))
    .on_disabled_hover_text(NO_MESH_CLOSE_UP);
}

/// The greyed note where a close-up would go on the mesh.
pub const NO_MESH_CLOSE_UP: &str = "Close-ups are drawn on the sphere only, not on a mesh.";

/// What the preview panel reads and keeps besides the settings.
pub struct PanelInputs<'a> {
    /// The spheres' textures.
    pub previews: &'a Previews,
    /// The changed pixels and the close-ups.
    pub analysis: &'a Analyses,
    /// The map controls' state.
    pub maps: &'a mut MapPanel,
    /// The mesh controls' state.
    pub meshes: &'a mut MeshPanel,
    /// Where the hovered pixel's numbers open against the panel: beside it, over the
    /// heatmaps' edge.
    pub readout: egui::RectAlign,
    /// The panel's height, points: the images shrink (to [`MIN_IMAGE_SIDE`]) so that what
    /// is under them fits it.
    pub room: f32,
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
        meshes,
        readout,
        room,
    } = inputs;
    // The technique is the heatmap's title and the sentence's subject: not said again here.
    ui.heading("Preview");
    let t = settings.technique;
    let mesh = settings.preview.mesh.shown;
    // The close-up beside the sphere, not under it: the images, their controls and the
    // selected technique's changed pixels then fit one screen at 1360×860.
    let beside = settings.preview.close_up && !mesh;
    // What is under the images took `rest` points last frame: the images take what is left.
    let rest_id = egui::Id::new("preview-below-images");
    let rest = ui.data(|d| d.get_temp::<f32>(rest_id)).unwrap_or(0.0);
    let top = ui.min_rect().top();
    let side = image_side(ui.available_width(), ui.spacing().item_spacing.x, beside)
        .min((room - rest).max(MIN_IMAGE_SIDE));
    let scene = settings.preview.scene();
    let square = settings.preview.close_up.then(|| close_up_square(&scene));
    let mut hover = SphereHover::default();
    ui.horizontal_top(|ui| {
        hover = sphere_image(ui, previews, t, &mut settings.preview, (side, square));
        if beside {
            close_up_image(ui, analysis, t, side);
        }
    });
    let status = if previews.refining() {
        "1 sample per pixel, refining…".to_owned()
    } else {
        format!("{} samples per pixel", previews.shown_spp)
    };
    // While the mesh surface waits for a mesh, the sphere's numbers would mislead.
    if previews.shows_mesh() == settings.preview.mesh.shown {
        ui.label(
            RichText::new(format!(
                "{status} · re-shade {:.1} ms",
                previews.last_shade.as_secs_f64() * 1e3
            ))
            .weak()
            .small(),
        );
    }
    let mut export = None;
    ui.horizontal(|ui| {
        let one = if mesh {
            "Export mesh…"
        } else {
            "Export sphere…"
        };
        let ready = !mesh || previews.shows_mesh();
        let waiting = "No mesh is loaded yet.";
        let sphere = ui
            .add_enabled(ready, egui::Button::new(one))
            .on_disabled_hover_text(waiting);
        if sphere.clicked() {
            export = Some(false);
        }
        let row = ui
            .add_enabled(ready, egui::Button::new("Export row…"))
            .on_disabled_hover_text(waiting);
        if row.clicked() {
            export = Some(true);
        }
    });
    if settings.preview.close_up && mesh {
        ui.label(RichText::new(NO_MESH_CLOSE_UP).weak().small());
    }
    ui.separator();
    // The hovered pixel's numbers open beside the panel, over the heatmaps' edge, level with
    // the sphere: they never push what is under the sphere (the hint keeps its one row).
    pixel_hint(ui, settings, hover.frame.is_some());
    if hover.frame.is_some() {
        let beside = egui::PopupAnchor::ParentRect(ui.min_rect());
        egui::Popup::new(
            egui::Id::new("pixel readout"),
            ui.ctx().clone(),
            beside,
            ui.layer_id(),
        )
        .kind(egui::PopupKind::Tooltip)
        .align(readout)
        .gap(8.0)
        .open(true)
        .show(|ui| pixel_readout(ui, settings, &hover));
    }
    ui.separator();
    // While the mesh surface waits for a mesh, the sphere's numbers would mislead.
    if previews.shows_mesh() == mesh {
        super::changes_table::changes_ui(ui, settings, analysis);
        ui.separator();
    }
    let renderer = settings.params.renderer;
    preview_controls(ui, &mut settings.preview, renderer, (maps, meshes));
    let below = ui.min_rect().bottom() - top - side;
    ui.data_mut(|d| d.insert_temp(rest_id, below));
    (hover, export)
}

/// The side of the panel's images in points, `width` wide with `gap` between two: each half
/// the width where the close-up sits beside the sphere, never over 280 (the sphere's 256
/// pixels and a little).
pub fn image_side(width: f32, gap: f32, beside: bool) -> f32 {
    let each = if beside { (width - gap) / 2.0 } else { width };
    each.clamp(0.0, MAX_IMAGE_SIDE)
}

/// The largest side of the panel's images, in points.
pub const MAX_IMAGE_SIDE: f32 = 280.0;

/// The least side the panel's images shrink to so that what is under them fits, in points.
pub const MIN_IMAGE_SIDE: f32 = 140.0;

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
    let close = settings.preview.close_up && !settings.preview.mesh.shown;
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
                    if hover.frame.is_none() {
                        hover = h;
                    }
                    if close {
                        close_up_image(ui, analysis, t, side);
                    }
                });
            }
        });
        if settings.preview.close_up && settings.preview.mesh.shown {
            ui.label(RichText::new(NO_MESH_CLOSE_UP).weak().small());
        }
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
    fn refinement_goes_to_the_target_at_once_on_threads_and_by_fours_between_frames() {
        assert_eq!(next_spp(1, REFINED_SPP, true), REFINED_SPP);
        let mut spp = vec![1];
        while *spp.last().unwrap() < REFINED_SPP {
            spp.push(next_spp(*spp.last().unwrap(), REFINED_SPP, false));
        }
        assert_eq!(spp, [1, 4, 16]);
        // A mesh's smaller target is reached, never passed.
        assert_eq!(next_spp(4, 6, false), 6);
        assert_eq!(next_spp(0, 6, false), 1);
    }

    #[test]
    fn azimuth_wraps() {
        assert_eq!(wrap_degrees(190.0), -170.0);
        assert_eq!(wrap_degrees(-190.0), 170.0);
        assert_eq!(wrap_degrees(45.0), 45.0);
    }
}
