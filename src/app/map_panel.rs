//! The user's own map in the preview panel: a normal map or a height (bump) map loaded by file
//! dialog or by dropping the image on the window, shown as a thumbnail with its name and size,
//! and its controls (green convention, strength K, tiles). A file that cannot be used leaves
//! the surface as it was and says why in one line. The map's path is saved with the window's
//! settings and the file is read again at the next start.

use super::files::{Opened, Picker, has_extension};
use super::state::{MapSource, PixelOverlay, PreviewSettings};
use egui::{Color32, ColorImage, Context, RichText, Slider, TextureHandle, TextureOptions, Ui};
use std::path::Path;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, TryRecvError, channel};
use terminator_core::shading::normal_map::MAX_MAP_FILE;
use terminator_core::{MapKind, NormalMap, SurfaceKind, SurfaceMap, Vec3, YConvention};

/// The file name extensions of the images a map may be (compared without case).
pub const MAP_EXTENSIONS: [&str; 6] = ["png", "jpg", "jpeg", "tif", "tiff", "exr"];

/// The longest side of a map's thumbnail, pixels.
pub const THUMBNAIL_SIDE: u32 = 96;

/// Whether a file's name says it is an image a map may be loaded from.
pub fn is_map_file(path: &Path) -> bool {
    has_extension(path, &MAP_EXTENSIONS)
}

/// Reads a map the user opened: a path through the core's bounded reader, or the browser's
/// bytes.
fn read_map(file: &Opened, kind: MapKind) -> Result<NormalMap, String> {
    match file {
        Opened::Path(path) => NormalMap::load(path, kind),
        Opened::Bytes { name, bytes } => NormalMap::from_bytes(bytes, kind, name),
    }
    .map_err(|e| e.to_string())
}

/// A small picture of a map as the surfaces read it: each pixel the shading normal of its
/// texel at strength 1, coloured as a normal map with green up, at most [`THUMBNAIL_SIDE`]
/// pixels a side (the map's aspect kept).
pub fn thumbnail(map: &NormalMap) -> ColorImage {
    let longest = map.width.max(map.height).max(1) as f32;
    let scale = (THUMBNAIL_SIDE as f32 / longest).min(1.0);
    let side = |n: u32| ((n as f32 * scale).round() as usize).max(1);
    let (w, h) = (side(map.width), side(map.height));
    let mut pixels = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let (s, t) = ((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32);
            // The core's vector types come through its `Vec3`: (s, t) is its x and y.
            let n = map.sample(Vec3::new(s, t, 0.0).truncate(), 1.0);
            let c = |v: f32| ((v * 0.5 + 0.5).clamp(0.0, 1.0) * 255.0).round() as u8;
            pixels.push(Color32::from_rgb(c(n.x), c(n.y), c(n.z)));
        }
    }
    ColorImage::new([w, h], pixels)
}

/// A map's caption: "rivets-normal.png, 512×512, normal (gl)".
pub fn caption(map: &NormalMap) -> String {
    let kind = match map.kind {
        MapKind::Normal(y) => format!("normal ({y})"),
        MapKind::Height => "bump (height)".to_owned(),
    };
    format!("{}, {}×{}, {kind}", map.name, map.width, map.height)
}

/// A thumbnail's texture and the load it shows.
struct Thumbnail {
    map: Arc<NormalMap>,
    texture: TextureHandle,
}

/// A map file being read on a worker thread.
struct Pending {
    file: Opened,
    kind: MapKind,
    rx: Receiver<Result<NormalMap, String>>,
}

/// The map controls' own state: the file dialog, the thumbnail, a load under way and the last
/// failure.
#[derive(Default)]
pub struct MapPanel {
    /// Why the last load failed, one line, until a load succeeds or the map is cleared.
    pub note: Option<String>,
    picker: Option<Picker>,
    /// The file of the map on the surface, read again when its green convention changes (a
    /// file from the browser is only there as these bytes).
    file: Option<Opened>,
    asked: Option<MapKind>,
    thumbnail: Option<Thumbnail>,
    pending: Option<Pending>,
}

impl MapPanel {
    /// Reads a map file and puts it on the surface (switching to the bumps if the surface
    /// takes no map), keeping the strength and tiles of the map it replaces; shows the density
    /// of lit pixels on the heatmaps. A file that cannot be used changes nothing but the note,
    /// and the one-line reason is returned.
    pub fn load(
        &mut self,
        preview: &mut PreviewSettings,
        path: &Path,
        kind: MapKind,
    ) -> Result<(), String> {
        let read = NormalMap::load(path, kind).map_err(|e| e.to_string());
        self.apply(preview, path, kind, read)
    }

    /// Puts a read map on the surface as [`MapPanel::load`] says, or keeps the failure.
    fn apply(
        &mut self,
        preview: &mut PreviewSettings,
        path: &Path,
        kind: MapKind,
        read: Result<NormalMap, String>,
    ) -> Result<(), String> {
        let map = match read {
            Ok(map) => map,
            Err(message) => {
                self.note = Some(message.clone());
                return Err(message);
            }
        };
        let path = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
        let mut source = MapSource::new(path, kind);
        if let Some(old) = &preview.map {
            (source.strength, source.tiles) = (old.strength, old.tiles);
        }
        source.texture = Some(Arc::new(map));
        preview.map = Some(source);
        if !preview.scene.surface.kind.bumps() {
            preview.scene.surface.kind = SurfaceKind::Bumps;
        }
        preview.overlay = PixelOverlay::Density;
        self.note = None;
        Ok(())
    }

    /// Takes the map off the surface: the procedural bumps again (and forgets a load under
    /// way).
    pub fn clear(&mut self, preview: &mut PreviewSettings) {
        preview.map = None;
        self.note = None;
        self.pending = None;
    }

    /// The file being read, if a load is under way.
    pub fn loading(&self) -> Option<&Path> {
        self.pending.as_ref().map(|p| p.file.path())
    }

    /// Starts reading a map on a worker thread, so that a large file never freezes the window;
    /// [`MapPanel::update`] puts it on the surface when it arrives. A newer load replaces one
    /// under way.
    pub fn load_in_background(&mut self, ctx: &Context, file: Opened, kind: MapKind) {
        let (tx, rx) = channel();
        let (job, repaint) = (file.clone(), ctx.clone());
        super::jobs::spawn(move || {
            let _ = tx.send(read_map(&job, kind));
            repaint.request_repaint();
        });
        self.pending = Some(Pending { file, kind, rx });
    }

    /// Reads the saved map's file again (at start). A file that is gone or unreadable drops
    /// the map, so the surface falls back to the procedural bumps, and leaves a note.
    pub fn restore(&mut self, preview: &mut PreviewSettings) {
        let Some(source) = &mut preview.map else {
            return;
        };
        if source.texture.is_some() {
            return;
        }
        if cfg!(target_arch = "wasm32") {
            // The browser handed over the bytes, not a file to read again.
            self.note = Some(format!(
                "a map opened in the browser is not kept between visits: open {} again",
                source.path.display()
            ));
            preview.map = None;
            // The density the map's load turned on goes with it.
            if preview.overlay == PixelOverlay::Density {
                preview.overlay = PixelOverlay::Off;
            }
            return;
        }
        match NormalMap::load(&source.path, source.kind) {
            Ok(map) => source.texture = Some(Arc::new(map)),
            Err(e) => {
                self.note = Some(format!(
                    "the saved map could not be loaded ({e}); showing the procedural bumps"
                ));
                preview.map = None;
            }
        }
    }

    /// Runs the file dialog and loads what it picked, and loads map images dropped on the
    /// window (as normal maps, in the green convention of the map loaded, if any), each on a
    /// worker thread; puts a map that has been read on the surface.
    pub fn update(&mut self, ctx: &Context, preview: &mut PreviewSettings) {
        if let Some(p) = &self.pending {
            match p.rx.try_recv() {
                Ok(read) => {
                    let (file, kind) = (p.file.clone(), p.kind);
                    self.pending = None;
                    // A failure is kept in the note, which the panel and the status bar show.
                    if self.apply(preview, file.path(), kind, read).is_ok() {
                        self.file = Some(file);
                    }
                    ctx.request_repaint();
                }
                Err(TryRecvError::Disconnected) => self.pending = None,
                Err(TryRecvError::Empty) => {}
            }
        }
        let y = match preview.map.as_ref().map(|m| m.kind) {
            Some(MapKind::Normal(y)) => y,
            _ => YConvention::Gl,
        };
        // The last of several picked or dropped at once is the one that stays; a dropped map
        // is a normal map in the green convention of the one loaded.
        let Some(arrived) = self.picker().update(ctx, is_map_file).pop() else {
            return;
        };
        let kind = if arrived.picked {
            self.asked
                .take()
                .unwrap_or(MapKind::Normal(YConvention::Gl))
        } else {
            MapKind::Normal(y)
        };
        match arrived.file {
            Ok(file) => self.load_in_background(ctx, file, kind),
            Err(message) => self.note = Some(message),
        }
    }

    /// The picker of map images (desktop dialog or browser picker), which also takes drops.
    fn picker(&mut self) -> &mut Picker {
        self.picker.get_or_insert_with(|| {
            let images = "Images (PNG, JPEG, TIFF, OpenEXR)";
            Picker::new(images, &MAP_EXTENSIONS, MAX_MAP_FILE)
        })
    }

    fn open_dialog(&mut self, ctx: &Context, kind: MapKind, from: Option<&Path>) {
        let title = match kind {
            MapKind::Normal(_) => "Load a normal map",
            MapKind::Height => "Load a bump (height) map",
        };
        self.asked = Some(kind);
        self.picker().open(ctx, title, from);
    }

    /// Draws the map controls (for the bumps and plane surfaces): the load buttons, the note,
    /// and for a loaded map its thumbnail, caption and settings.
    pub fn ui(&mut self, ui: &mut Ui, preview: &mut PreviewSettings) {
        let current = preview.map.as_ref().map(|m| (m.path.clone(), m.kind));
        let y = match current.as_ref().map(|c| c.1) {
            Some(MapKind::Normal(y)) => y,
            _ => YConvention::Gl,
        };
        let from = current.as_ref().map(|c| c.0.as_path());
        ui.horizontal(|ui| {
            let normal = ui.button("Normal map…").on_hover_text(
                "Load a tangent-space normal map (PNG, JPEG, TIFF or OpenEXR) onto the surface.",
            );
            if normal.clicked() {
                self.open_dialog(ui.ctx(), MapKind::Normal(y), from);
            }
            let bump = ui.button("Bump map…").on_hover_text(
                "Load a height map (grey levels, white high): its slopes lean the normals.",
            );
            if bump.clicked() {
                self.open_dialog(ui.ctx(), MapKind::Height, from);
            }
            if ui
                .add_enabled(preview.map.is_some(), egui::Button::new("Clear"))
                .on_hover_text("Back to the procedural bumps.")
                .clicked()
            {
                self.clear(preview);
            }
        });
        if let Some(path) = self.loading() {
            let name = path.file_name().map_or_else(
                || path.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label(format!("reading {name}…"));
            });
        }
        if let Some(note) = &self.note {
            ui.colored_label(ui.visuals().warn_fg_color, note);
        }
        match preview.texture().cloned() {
            Some(map) => self.loaded_ui(ui, preview, &map),
            None => {
                ui.label(
                    RichText::new("Or drop an image on the window.")
                        .weak()
                        .small(),
                );
            }
        }
    }

    /// The loaded map: thumbnail and caption, then its settings.
    fn loaded_ui(&mut self, ui: &mut Ui, preview: &mut PreviewSettings, map: &Arc<NormalMap>) {
        let texture = self.thumbnail_texture(ui.ctx(), map);
        ui.horizontal(|ui| {
            let size = texture.size_vec2();
            ui.add(egui::Image::new(&texture).fit_to_exact_size(size))
                .on_hover_text("The map as the surface reads it (green up).");
            ui.add(egui::Label::new(caption(map)).wrap());
        });
        let Some(source) = preview.map.as_mut() else {
            return;
        };
        let mut reload = None;
        if let MapKind::Normal(y) = source.kind {
            ui.horizontal(|ui| {
                ui.label("green");
                for c in YConvention::ALL {
                    let text = match c {
                        YConvention::Gl => "gl (up)",
                        YConvention::Dx => "dx (down)",
                    };
                    if ui.radio(y == c, text).clicked() && y != c {
                        reload = Some(MapKind::Normal(c));
                    }
                }
            })
            .response
            .on_hover_text("Which way the map's green channel points: OpenGL and Blender up, DirectX and Unreal down. Changing it reads the file again.");
            ui.add(Slider::new(&mut source.strength, SurfaceMap::STRENGTH).text("map strength K"))
                .on_hover_text("Scales the map's lean: 0 is flat, 1 the map as painted.");
        }
        ui.add(Slider::new(&mut source.tiles, SurfaceMap::TILES).text("tiles"))
            .on_hover_text(
                "Copies of the map across the visible half of the sphere, or across the plane.",
            );
        if let Some(kind) = reload {
            let file = match &self.file {
                Some(f @ Opened::Bytes { name, .. }) if *name == source.path => f.clone(),
                _ => Opened::Path(source.path.clone()),
            };
            self.load_in_background(ui.ctx(), file, kind);
        }
    }

    /// The thumbnail of `map`, made and uploaded once per load.
    fn thumbnail_texture(&mut self, ctx: &Context, map: &Arc<NormalMap>) -> TextureHandle {
        match &self.thumbnail {
            Some(t) if Arc::ptr_eq(&t.map, map) => t.texture.clone(),
            _ => {
                let texture =
                    ctx.load_texture("map-thumbnail", thumbnail(map), TextureOptions::LINEAR);
                self.thumbnail = Some(Thumbnail {
                    map: map.clone(),
                    texture: texture.clone(),
                });
                texture
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn map_files_are_told_by_their_extension() {
        for ok in ["a.png", "b.JPG", "c.jpeg", "d.tif", "e.TIFF", "f.exr"] {
            assert!(is_map_file(Path::new(ok)), "{ok}");
        }
        for no in ["a.toml", "b", "c.png.toml", "d.gif"] {
            assert!(!is_map_file(Path::new(no)), "{no}");
        }
    }

    #[test]
    fn a_thumbnail_keeps_the_aspect_and_the_colours() {
        let img = image::RgbImage::from_pixel(300, 150, image::Rgb([128, 128, 255]));
        let map = NormalMap::from_image(
            image::DynamicImage::ImageRgb8(img),
            MapKind::Normal(YConvention::Gl),
            "flat.png".into(),
        );
        let t = thumbnail(&map);
        assert_eq!(t.size, [96, 48]);
        assert!(
            t.pixels
                .iter()
                .all(|c| c.b() == 255 && c.r().abs_diff(128) <= 1)
        );
        assert_eq!(caption(&map), "flat.png, 300×150, normal (gl)");
    }
}
