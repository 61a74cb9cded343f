//! The user's own mesh in the preview panel: an OBJ, glTF or GLB file opened by file dialog or
//! dropped on the window, read (and its hierarchy built) on a worker thread; its caption, the
//! loader's notes, the camera's orbit and the geometry offset's toggle and cutoff. A file that
//! cannot be read leaves the mesh that was loaded, with the one-line reason under the buttons
//! and in the status bar. The path is saved with the settings and read again at the next start.

use super::files::{Picker, has_extension};
use super::opened::Opened;
use super::state::{MeshSettings, PreviewSettings};
use egui::{Context, RichText, Slider, Ui};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::mpsc::{Receiver, TryRecvError, channel};
use terminator_core::mesh::camera::MAX_ELEVATION;
use terminator_core::mesh::offset;
use terminator_core::mesh::render::MeshAsset;
use terminator_core::mesh::staging::Staged;
use terminator_core::mesh::{MAX_MESH_FILE, MAX_TRIANGLES, Orbit};
use web_time::{Duration, Instant};

/// The file name extensions of the meshes the preview reads (compared without case).
pub const MESH_EXTENSIONS: [&str; 3] = ["obj", "gltf", "glb"];

/// Degrees the camera turns per point dragged.
pub const ORBIT_DEGREES_PER_POINT: f32 = 0.5;

/// How often the window looks for a mesh being read, while nothing else repaints it.
const POLL: Duration = Duration::from_millis(50);

/// Whether a file's name says it is a mesh the preview reads.
pub fn is_mesh_file(path: &Path) -> bool {
    has_extension(path, &MESH_EXTENSIONS)
}

/// A mesh that has been read, and what reading it cost.
#[derive(Clone)]
pub struct LoadedMesh {
    /// The mesh and its hierarchy.
    pub asset: Arc<MeshAsset>,
    /// The file (absolute where it could be made so).
    pub path: PathBuf,
    /// Reading the file and building the hierarchy.
    pub took: Duration,
}

impl LoadedMesh {
    /// Reads `path` and builds its hierarchy, timing both; `Err` is one line.
    pub fn read(path: &Path) -> Result<Self, String> {
        Self::open(&Opened::Path(path.to_path_buf()))
    }

    /// Reads a file the user opened (a path, or the browser's bytes) and builds its
    /// hierarchy, timing both; `Err` is one line.
    pub fn open(file: &Opened) -> Result<Self, String> {
        let t0 = Instant::now();
        let asset = match file {
            Opened::Path(path) => MeshAsset::load(path),
            Opened::Bytes { name, bytes } => MeshAsset::from_bytes(bytes, name),
        };
        let asset = asset.map_err(|e| e.to_string())?;
        let path = file.path();
        Ok(Self {
            asset: Arc::new(asset),
            path: std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf()),
            took: t0.elapsed(),
        })
    }

    /// The caption, with what the status bar shows: "icosphere-2.obj: 320 triangles, read
    /// in 12 ms".
    pub fn caption(&self) -> String {
        format!(
            "{}, read in {}",
            self.asset.mesh.summary(),
            milliseconds(self.took)
        )
    }
}

/// A duration as the status bar says it: "12 ms", "1.4 s".
fn milliseconds(d: Duration) -> String {
    let ms = d.as_secs_f64() * 1e3;
    if ms < 1000.0 {
        format!("{ms:.0} ms")
    } else {
        format!("{:.1} s", ms / 1e3)
    }
}

/// A mesh file being read on a worker thread.
struct Pending {
    path: PathBuf,
    /// Whether it is the saved mesh read again at start (a failure then falls back to the
    /// sphere).
    restoring: bool,
    rx: Receiver<Result<LoadedMesh, String>>,
}

/// The mesh controls' own state: the loaded mesh, a load under way, the last failure and the
/// file dialog.
#[derive(Default)]
pub struct MeshPanel {
    /// Why the last load failed, one line, until a load succeeds.
    pub note: Option<String>,
    /// What the file's stage gives the preview, in words, or why it cannot (see
    /// [`PreviewSettings::mesh_scene`]); `None` for a file that stages nothing.
    staged: Option<Result<Staged, String>>,
    loaded: Option<LoadedMesh>,
    pending: Option<Pending>,
    picker: Option<Picker>,
}

impl MeshPanel {
    /// The mesh loaded, if any.
    pub fn loaded(&self) -> Option<&LoadedMesh> {
        self.loaded.as_ref()
    }

    /// The loaded mesh, to change (a snapshot test fixes its read time).
    pub fn loaded_mut(&mut self) -> Option<&mut LoadedMesh> {
        self.loaded.as_mut()
    }

    /// Whether the loaded file stages itself (a camera or a light of its own), so that the
    /// preview draws it in its base colour.
    pub fn stages(&self) -> bool {
        self.loaded.as_ref().is_some_and(|m| {
            let stage = &m.asset.mesh.stage;
            !(stage.cameras.is_empty() && stage.lights.is_empty())
        })
    }

    /// The loaded mesh's asset, if any.
    pub fn asset(&self) -> Option<Arc<MeshAsset>> {
        self.loaded.as_ref().map(|l| l.asset.clone())
    }

    /// The file being read, if a load is under way.
    pub fn loading(&self) -> Option<&Path> {
        self.pending.as_ref().map(|p| p.path.as_path())
    }

    /// Reads a mesh file now and shows it in the preview (the surface becomes *Mesh*). A file
    /// that cannot be read changes nothing but the note: the mesh loaded before stays, and the
    /// one-line reason is returned.
    pub fn load(&mut self, preview: &mut PreviewSettings, path: &Path) -> Result<(), String> {
        let read = LoadedMesh::read(path);
        self.apply(preview, read, false)
    }

    /// Starts reading a mesh on a worker thread, so that a large file never freezes the
    /// window; [`MeshPanel::update`] shows it when it arrives. A newer load replaces one under
    /// way.
    pub fn load_in_background(&mut self, ctx: Option<&Context>, file: Opened, restoring: bool) {
        let (tx, rx) = channel();
        let path = file.path().to_path_buf();
        let repaint = ctx.cloned();
        super::jobs::spawn(move || {
            // The window may have closed meanwhile; then nobody is waiting.
            let _ = tx.send(LoadedMesh::open(&file));
            if let Some(ctx) = repaint {
                ctx.request_repaint();
            }
        });
        self.pending = Some(Pending {
            path,
            restoring,
            rx,
        });
    }

    /// Reads the saved mesh's file again (at start), on a worker thread. A file that is gone
    /// or unreadable then drops it, so the preview falls back to the sphere, with a note.
    pub fn restore(&mut self, preview: &PreviewSettings) {
        if let Some(path) = &preview.mesh.path
            && self.loaded.is_none()
        {
            if cfg!(target_arch = "wasm32") {
                // The browser handed over the bytes, not a file to read again.
                self.note = Some(format!(
                    "a mesh opened in the browser is not kept between visits: open {} again",
                    path.display()
                ));
                return;
            }
            self.load_in_background(None, Opened::Path(path.clone()), true);
        }
    }

    /// Puts a read mesh in the preview, or keeps the failure in the note.
    fn apply(
        &mut self,
        preview: &mut PreviewSettings,
        read: Result<LoadedMesh, String>,
        restoring: bool,
    ) -> Result<(), String> {
        match read {
            Ok(mesh) => {
                preview.mesh.path = Some(mesh.path.clone());
                if !restoring {
                    preview.mesh.shown = true;
                    // A file that stages itself opens as it does in the renderer.
                    let stage = &mesh.asset.mesh.stage;
                    preview.mesh.file_camera = stage.camera().is_some();
                    preview.mesh.file_light = !stage.lights.is_empty();
                }
                self.loaded = Some(mesh);
                self.note = None;
                Ok(())
            }
            Err(message) if restoring => {
                self.note = Some(format!(
                    "the saved mesh could not be loaded ({message}); showing the sphere"
                ));
                preview.mesh.path = None;
                preview.mesh.shown = false;
                Err(message)
            }
            Err(message) => {
                self.note = Some(message.clone());
                Err(message)
            }
        }
    }

    /// Takes in a mesh read on the worker thread, runs the file dialog and reads what it
    /// picked, and reads mesh files dropped on the window (the last of several).
    pub fn update(&mut self, ctx: &Context, preview: &mut PreviewSettings) {
        if let Some(p) = &self.pending {
            match p.rx.try_recv() {
                Ok(read) => {
                    let restoring = p.restoring;
                    self.pending = None;
                    // A failure is kept in the note, which the panel and the status bar show.
                    let _ = self.apply(preview, read, restoring);
                    ctx.request_repaint();
                }
                Err(TryRecvError::Disconnected) => self.pending = None,
                Err(TryRecvError::Empty) => ctx.request_repaint_after(POLL),
            }
        }
        self.follow_the_stage(preview);
        match self
            .picker()
            .update(ctx, is_mesh_file)
            .pop()
            .map(|a| a.file)
        {
            Some(Ok(file)) => self.load_in_background(Some(ctx), file, false),
            Some(Err(message)) => self.note = Some(message),
            None => {}
        }
    }

    /// Works out what the file's stage gives the preview, and while its light is used, keeps
    /// the preview's own light on it (in the camera's space), so that the light's controls
    /// show it and a drag moves on from it.
    fn follow_the_stage(&mut self, preview: &mut PreviewSettings) {
        self.staged = None;
        let Some(mesh) = self.loaded.as_ref().filter(|_| preview.mesh.shown) else {
            return;
        };
        let (scene, _, staged) = preview.mesh_scene(&mesh.asset);
        if matches!(&staged, Some(Ok(s)) if s.light.is_some()) {
            preview.scene.light = scene.light;
        }
        self.staged = staged;
    }

    /// The picker of meshes (desktop dialog or browser picker), which also takes drops.
    fn picker(&mut self) -> &mut Picker {
        let meshes = "Meshes (OBJ, glTF, GLB)";
        self.picker
            .get_or_insert_with(|| Picker::new(meshes, &MESH_EXTENSIONS, MAX_MESH_FILE))
    }

    fn open_dialog(&mut self, ctx: &Context, from: Option<&Path>) {
        self.picker().open(ctx, "Open a mesh", from);
    }

    /// Draws the mesh controls (for the *Mesh* surface): the open button, a load under way,
    /// the note, the mesh's caption and notes, the geometry offset and the camera.
    pub fn ui(&mut self, ui: &mut Ui, preview: &mut PreviewSettings) {
        let from = preview.mesh.path.clone();
        let open = ui.button("Open mesh…").on_hover_text(format!(
            "Read an OBJ, glTF or GLB file (at most {} M triangles) into the preview.",
            MAX_TRIANGLES >> 20
        ));
        if open.clicked() {
            self.open_dialog(ui.ctx(), from.as_deref());
        }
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
        match &self.loaded {
            Some(mesh) => {
                ui.add(egui::Label::new(mesh.caption()).wrap());
                for note in &mesh.asset.mesh.notes {
                    ui.label(RichText::new(note).weak().small());
                }
                if mesh.asset.mesh.uvs.is_empty() && preview.map.is_some() {
                    ui.label(
                        RichText::new("It has no texture coordinates, so the map cannot go on it.")
                            .weak()
                            .small(),
                    );
                }
            }
            None => {
                ui.label(
                    RichText::new("Or drop an .obj, .gltf or .glb file on the window.")
                        .weak()
                        .small(),
                );
            }
        }
        if let Some(mesh) = &self.loaded {
            stage_controls(ui, &mesh.asset, &mut preview.mesh, self.staged.as_ref());
        }
        offset_controls(ui, &mut preview.mesh);
        if orbit_controls(ui, &mut preview.mesh.orbit) {
            preview.mesh.file_camera = false;
        }
    }
}

/// The file's own camera and light, where it has them: a toggle for each, what they are, and
/// why the stage cannot be drawn where it cannot.
fn stage_controls(
    ui: &mut Ui,
    asset: &MeshAsset,
    mesh: &mut MeshSettings,
    staged: Option<&Result<Staged, String>>,
) {
    let stage = &asset.mesh.stage;
    if let Some(camera) = stage.camera() {
        ui.checkbox(
            &mut mesh.file_camera,
            format!("Through the file's camera '{}'", camera.name),
        )
        .on_hover_text(
            "Look through the glTF's own first camera, as Blender's importer sets it up              (render --scene). Orbiting the preview goes back to the orbit camera.",
        );
    }
    if let Some(light) = stage.lights.first() {
        ui.checkbox(
            &mut mesh.file_light,
            format!("Lit by the file's light '{}'", light.name),
        )
        .on_hover_text(
            "Light the mesh with the glTF's own first light, in its colour and intensity, and              draw it in its base colour (render --scene). Moving the light goes back to your              own.",
        );
    }
    match staged {
        Some(Ok(s)) => {
            ui.label(RichText::new(s.summary()).small());
            for note in &s.notes {
                ui.label(RichText::new(note).weak().small());
            }
        }
        Some(Err(why)) => {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("Not the file's scene: {why}"),
            );
        }
        None => {}
    }
}

/// The geometry offset's toggle and its cutoff.
fn offset_controls(ui: &mut Ui, mesh: &mut MeshSettings) {
    ui.checkbox(&mut mesh.offset, "Geometry offset")
        .on_hover_text(
            "Shadow rays leave from a point lifted off the facet toward the smooth surface the \
         vertex normals describe (Hanika 2021, Cycles' Shadow Terminator Geometry Offset): the \
         faceted terminator of a low-poly mesh goes. Shading is unchanged.",
        );
    let c = offset::CUTOFF;
    ui.add_enabled(
        mesh.offset,
        Slider::new(&mut mesh.cutoff, *c.start()..=*c.end())
            .logarithmic(true)
            .text("offset cutoff"),
    )
    .on_hover_text(format!(
        "How close to the terminator a shadow ray must start to be lifted (Cycles' default \
         is {}).",
        offset::DEFAULT_CUTOFF
    ));
}

/// The camera's orbit: azimuth and elevation, and a reset; whether the user moved it.
fn orbit_controls(ui: &mut Ui, orbit: &mut Orbit) -> bool {
    let az = ui
        .add(
            Slider::new(&mut orbit.azimuth, -180.0..=180.0)
                .text("camera azimuth")
                .suffix("°"),
        )
        .on_hover_text("Or drag the preview. The light turns with the camera.");
    let el = ui.add(
        Slider::new(&mut orbit.elevation, -MAX_ELEVATION..=MAX_ELEVATION)
            .text("camera elevation")
            .suffix("°"),
    );
    let reset = ui.small_button("Reset camera").clicked();
    if reset {
        *orbit = Orbit::default();
    }
    az.changed() || el.changed() || reset
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mesh_files_are_told_by_their_extension() {
        for ok in ["a.obj", "b.OBJ", "c.gltf", "d.glb"] {
            assert!(is_mesh_file(Path::new(ok)), "{ok}");
        }
        for no in ["a.png", "b", "c.obj.toml", "d.fbx"] {
            assert!(!is_mesh_file(Path::new(no)), "{no}");
        }
    }

    #[test]
    fn durations_read_in_milliseconds_then_seconds() {
        assert_eq!(milliseconds(Duration::from_micros(12_400)), "12 ms");
        assert_eq!(milliseconds(Duration::from_millis(1400)), "1.4 s");
    }
}
