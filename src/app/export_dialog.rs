//! Export from the window: a typed path (always available) and a file browser
//! (egui-file-dialog, drawn inside the window so it works wherever the window does). Writes go
//! through the core's atomic writer, so a failed export never leaves a partial file.

use super::state::{DEFAULT_EXPORT_PATH, Settings, View};
use super::user::TechniqueId;
use egui::{Context, RichText};
#[cfg(not(target_arch = "wasm32"))]
use egui_file_dialog::FileDialog;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use terminator_core::export::{self, Format, Montage, Output};
use terminator_core::mesh::render::MeshAsset;
use terminator_core::{Error, Field, GridSize, TechniqueRef};

/// The export button's word: in the browser the file is a download.
const EXPORT_BUTTON: &str = if cfg!(target_arch = "wasm32") {
    "Download"
} else {
    "Export"
};

/// What the export writes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ExportTarget {
    /// The heatmap view on screen (single heatmap or Figure 1).
    #[default]
    View,
    /// The selected technique's sphere (or mesh, when the preview shows one).
    Sphere,
    /// The (a)–(e) row of spheres (or of the mesh).
    SphereRow,
}

/// What a preview export renders: the preview's scene refined to 16 samples per pixel, and
/// the row's techniques or the selected one.
fn preview_export(settings: &Settings, row: bool) -> (terminator_core::Scene, Vec<TechniqueRef>) {
    let mut scene = settings.preview.scene();
    scene.spp = super::preview::REFINED_SPP;
    let techniques = if row {
        settings.exported_figure_refs()
    } else {
        vec![settings.selected()]
    };
    (scene, techniques)
}

/// Writes the mesh the preview shows (one technique or the row) as PNG, or one technique as
/// EXR, at the window's size, camera, light, offset and map, at 16 samples per pixel (the
/// export streams rows, so memory stays the image's).
pub fn export_mesh(
    settings: &Settings,
    asset: &MeshAsset,
    out: &mut Output<'_>,
    row: bool,
) -> Result<String, Error> {
    let path = out.path();
    let (_, techniques) = preview_export(settings, row);
    let (mut scene, view, _) = settings.preview.mesh_scene(asset);
    scene.spp = super::preview::REFINED_SPP;
    let progress = &export::sphere::no_progress;
    let what = export::mesh::export_mesh(
        out,
        asset,
        &techniques,
        &settings.params,
        (&scene, &view),
        progress,
    )?;
    Ok(format!(
        "Exported the mesh {what} ({}) to {}",
        asset.mesh.name,
        shown_path(path)
    ))
}

/// Writes the sphere preview (one sphere or the row) as PNG at the window's size, refined to
/// 16 samples per pixel, with the loaded map if there is one.
pub fn export_sphere(
    settings: &Settings,
    out: &mut Output<'_>,
    row: bool,
) -> Result<String, Error> {
    let path = out.path();
    let (scene, techniques) = preview_export(settings, row);
    let options = export::sphere::SphereOptions::default();
    let progress = &export::sphere::no_progress;
    let params = &settings.params;
    let what =
        export::sphere::export_sphere_with(out, &techniques, params, &scene, options, progress)?;
    Ok(format!(
        "Exported the sphere {what} to {}",
        shown_path(path)
    ))
}

/// Writes the current view to `path`. Single: the heatmap as PNG (raw cells, or the annotated
/// figure with axes, colour bar and caption when `annotated`), the annotated figure as SVG or
/// PDF, CSV or EXR. Figure 1: the annotated montage (PNG, SVG, PDF) or a CSV column per panel.
/// Compare: the annotated A, B and A − B figure (PNG, SVG, PDF) or CSV columns A, B and A − B.
/// Returns a one-line summary.
pub fn export_current(
    settings: &Settings,
    out: &mut Output<'_>,
    annotated: bool,
) -> Result<String, Error> {
    let path = out.path();
    settings.params.validate()?;
    let size = GridSize::square(settings.resolution)?;
    let panel = settings
        .resolution
        .clamp(Montage::MIN_PANEL, Montage::MAX_PANEL);
    let (p, q, c) = (settings.params, settings.quantity, settings.colormap);
    let format = Format::from_path(path)?;
    let selected = settings.selected();
    let shown = shown_path(path);
    let csv = format == Format::Csv;
    match settings.view {
        View::Single
            if matches!(format, Format::Svg | Format::Pdf)
                || (format == Format::Png && annotated) =>
        {
            export::export_montage_to(out, &Montage::single(&selected, p, q, c, panel)?)?;
            Ok(format!(
                "Exported the annotated {selected} figure to {shown}"
            ))
        }
        View::Single => {
            let field = Field::new(&selected, p, q);
            let (format, _) = export::export_grid_to(out, &field, size, c)?;
            Ok(format!("Exported {selected} {format} ({size}) to {shown}"))
        }
        View::Figure1 => {
            let mut m = Montage::figure_1(p, q, c, panel)?;
            m.techniques = settings.exported_figure_refs();
            export::export_montage_to(out, &m)?;
            Ok(if csv {
                format!(
                    "Exported the {} panels as CSV columns to {shown}",
                    m.techniques.len()
                )
            } else {
                format!("Exported the Figure 1 montage to {shown}")
            })
        }
        View::Compare => {
            let (a, b) = (selected.clone(), settings.resolve(settings.compare_with));
            export::export_montage_to(out, &Montage::compare(&a, &b, p, q, c, panel)?)?;
            Ok(if csv {
                format!("Exported {a}, {b} and their difference as CSV columns to {shown}")
            } else {
                format!("Exported {a}, {b} and {a} − {b} to {shown}")
            })
        }
    }
}

/// The formats `target` can write from `view`, PNG (the default) first: what the Browse button
/// offers and the quick buttons switch between. Asked of the core's own checks, so that the
/// window offers exactly what the export then accepts.
pub fn formats(target: ExportTarget, view: View) -> Vec<Format> {
    let writes = |f: Format| {
        let path = PathBuf::from(format!("terminator.{}", extension(f)));
        match (target, view) {
            (ExportTarget::View, View::Single) => Format::from_path(&path).is_ok(),
            (ExportTarget::View, View::Figure1 | View::Compare) => {
                export::figure_format(&path).is_ok()
            }
            (ExportTarget::Sphere, _) => export::sphere::sphere_format(&path, 1).is_ok(),
            (ExportTarget::SphereRow, _) => export::sphere::sphere_format(&path, 2).is_ok(),
        }
    };
    Format::ALL.into_iter().filter(|&f| writes(f)).collect()
}

/// The file extension of a format, without its dot.
pub fn extension(format: Format) -> &'static str {
    match format {
        Format::Png => "png",
        Format::Csv => "csv",
        Format::Exr => "exr",
        Format::Svg => "svg",
        Format::Pdf => "pdf",
    }
}

/// The format of a typed path when it is one of `formats`.
fn typed_format(path: &str, formats: &[Format]) -> Option<Format> {
    Format::from_path(Path::new(path.trim()))
        .ok()
        .filter(|f| formats.contains(f))
}

/// The extensions of `formats` in words, each followed by its `note` if it has one:
/// ".png (colour-mapped), .csv or .exr".
fn extension_list(formats: &[Format], note: impl Fn(Format) -> Option<&'static str>) -> String {
    let items: Vec<String> = formats
        .iter()
        .map(|&f| match note(f) {
            Some(n) => format!(".{} ({n})", extension(f)),
            None => format!(".{}", extension(f)),
        })
        .collect();
    match items.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// The file name the browser proposes for a typed `path`: its name when its extension is one of
/// `formats`, else its stem (or "terminator") with the first format's extension.
pub fn proposed_name(path: &str, formats: &[Format]) -> String {
    let typed = Path::new(path.trim());
    if typed_format(path, formats).is_some()
        && let Some(name) = typed.file_name()
    {
        return name.to_string_lossy().into_owned();
    }
    let stem = typed
        .file_stem()
        .map_or("terminator".into(), |s| s.to_string_lossy());
    let ext = formats.first().map_or("png", |f| extension(*f));
    format!("{stem}.{ext}")
}

/// A path picked in the browser, with `ext` added when it has no extension (the browser lets
/// one type a bare name), so that the export does not then fail on it.
pub fn completed(path: PathBuf, ext: &str) -> PathBuf {
    if path.extension().is_some() {
        path
    } else {
        path.with_extension(ext)
    }
}

/// What an export writes, for the name it proposes: the target, the view (for the heatmap
/// view), whether the preview shows the mesh (for the sphere targets), and the techniques its
/// name says (the selected one, and Compare's B), so that choosing another technique proposes
/// its own name rather than keeping the last one's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ExportKind {
    target: ExportTarget,
    view: Option<View>,
    mesh: bool,
    techniques: (Option<TechniqueId>, Option<TechniqueId>),
}

impl ExportKind {
    /// The kind the window would export now.
    fn of(target: ExportTarget, settings: &Settings) -> Self {
        let (a, b) = (Some(settings.technique), Some(settings.compare_with));
        match target {
            ExportTarget::View => Self {
                target,
                view: Some(settings.view),
                mesh: false,
                techniques: match settings.view {
                    View::Figure1 => (None, None),
                    View::Single => (a, None),
                    View::Compare => (a, b),
                },
            },
            ExportTarget::Sphere => Self {
                target,
                view: None,
                mesh: settings.preview.mesh.shown,
                techniques: (a, None),
            },
            ExportTarget::SphereRow => Self {
                target,
                view: None,
                mesh: settings.preview.mesh.shown,
                techniques: (None, None),
            },
        }
    }

    /// A file name for it, without extension: "dreamworks-heatmap", "figure-1",
    /// "chiang-vs-harsh", "dreamworks-sphere", "sphere-row", "rivets-dreamworks", "rivets-row".
    fn stem(self, settings: &Settings) -> String {
        let id = |t: TechniqueRef| file_safe(t.id());
        let technique = id(settings.selected());
        let mesh = || {
            let path = settings.preview.mesh.path.as_deref().map(Path::new);
            let name = path.and_then(Path::file_stem).map(|s| s.to_string_lossy());
            file_safe(name.as_deref().unwrap_or("mesh"))
        };
        match (self.target, self.view, self.mesh) {
            (ExportTarget::View, Some(View::Figure1), _) => "figure-1".into(),
            (ExportTarget::View, Some(View::Compare), _) => {
                let b = id(settings.resolve(settings.compare_with));
                format!("{technique}-vs-{b}")
            }
            (ExportTarget::View, _, _) => format!("{technique}-heatmap"),
            (ExportTarget::Sphere, _, false) => format!("{technique}-sphere"),
            (ExportTarget::SphereRow, _, false) => "sphere-row".into(),
            (ExportTarget::Sphere, _, true) => format!("{}-{technique}", mesh()),
            (ExportTarget::SphereRow, _, true) => format!("{}-row", mesh()),
        }
    }
}

/// `name` with anything but letters, digits, '-' and '_' made '-'.
fn file_safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '-'
            }
        })
        .collect()
}

/// How a message names where the file went: its full path on the desktop; in the browser the
/// download's name.
fn shown_path(path: &Path) -> String {
    if cfg!(target_arch = "wasm32") {
        path.display().to_string()
    } else {
        full_path(path).display().to_string()
    }
}

/// `path` as the user will find it: made absolute against the working directory (a relative
/// path is written there).
pub fn full_path(path: &Path) -> PathBuf {
    std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf())
}

/// The export window.
#[derive(Default)]
pub struct ExportDialog {
    /// Whether the window is shown.
    pub open: bool,
    /// Whether it was drawn last frame (so that a window just opened focuses its path).
    shown: bool,
    /// The outcome of the last export, shown in the window and the status bar.
    pub status: Option<Result<String, String>>,
    /// What to export.
    pub target: ExportTarget,
    /// Single view PNG: the annotated figure instead of the raw cells.
    pub annotated: bool,
    /// The file browser, and the extension a bare name picked in it gets (desktop: the
    /// browser build downloads instead).
    #[cfg(not(target_arch = "wasm32"))]
    browser: Option<(FileDialog, &'static str)>,
    /// What the typed path was last for, and each other kind's last path: a kind of export
    /// never proposes another's file (Figure 1 does not offer the heatmap's name).
    paths: (Option<ExportKind>, Vec<(ExportKind, String)>),
    /// A file that exists, which the user was asked about: the next export to it replaces it.
    replace: Option<PathBuf>,
}

impl ExportDialog {
    /// Runs an export and records its outcome. `mesh` is the loaded mesh, exported in place
    /// of the sphere while the preview shows it.
    pub fn export(&mut self, settings: &Settings, mesh: Option<&MeshAsset>) {
        let path = PathBuf::from(settings.export_path.trim());
        // An existing file is replaced only once the user has said so (the browser
        // downloads: nothing to replace there).
        if !cfg!(target_arch = "wasm32") && path.is_file() && self.replace.as_ref() != Some(&path) {
            self.replace = Some(path);
            self.status = None;
            return;
        }
        self.replace = None;
        let mut out = super::files::output(&path);
        let o = &mut out;
        let mesh = mesh.filter(|_| settings.preview.mesh.shown);
        let result = match (self.target, mesh) {
            (ExportTarget::View, _) => export_current(settings, o, self.annotated),
            (ExportTarget::Sphere, Some(m)) => export_mesh(settings, m, o, false),
            (ExportTarget::SphereRow, Some(m)) => export_mesh(settings, m, o, true),
            (ExportTarget::Sphere, None) => export_sphere(settings, o, false),
            (ExportTarget::SphereRow, None) => export_sphere(settings, o, true),
        };
        let result = result
            .map_err(|e| e.to_string())
            .and_then(|message| super::files::deliver(out).map(|()| message));
        self.status = Some(result);
    }

    /// Opens the file browser to save what the window would export: it proposes the typed
    /// path's name with an extension the target writes (see [`proposed_name`]), in the typed
    /// path's folder when there is one, and offers each format the target writes.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn browse(&mut self, settings: &Settings) {
        let formats = formats(self.target, settings.view);
        let name = proposed_name(&settings.export_path, &formats);
        let format = typed_format(&name, &formats).unwrap_or(Format::Png);
        let mut browser = FileDialog::new()
            .title("Export to")
            .default_file_name(&name);
        // Pinned folders and the like carry over from the last time it was open.
        if let Some((old, _)) = &mut self.browser {
            browser = browser.storage(old.storage_mut().clone());
        }
        for f in &formats {
            browser = browser.add_save_extension(&f.to_string(), extension(*f));
        }
        browser = browser.default_save_extension(&format.to_string());
        let folder = Path::new(settings.export_path.trim()).parent();
        if let Some(folder) = folder.filter(|f| f.is_dir()) {
            browser = browser.initial_directory(folder.to_path_buf());
        }
        browser.save_file();
        self.browser = Some((browser, extension(format)));
    }

    /// Draws the window (and the file browser when it is open); `mesh` as in
    /// [`ExportDialog::export`].
    pub fn ui(&mut self, ctx: &Context, settings: &mut Settings, mesh: Option<Arc<MeshAsset>>) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some((browser, ext)) = &mut self.browser {
            browser.update(ctx);
            if let Some(path) = browser.take_picked() {
                settings.export_path = completed(path, ext).display().to_string();
            }
        }
        if !self.open {
            self.shown = false;
            return;
        }
        // Escape closes the window (the file browser, when open, takes it first).
        #[cfg(not(target_arch = "wasm32"))]
        let browsing = self
            .browser
            .as_ref()
            .is_some_and(|(b, _)| *b.state() == egui_file_dialog::DialogState::Open);
        #[cfg(target_arch = "wasm32")]
        let browsing = false;
        if !browsing && super::commands::Command::CloseWindow.was_pressed(ctx) {
            self.open = false;
            return;
        }
        let mut open = self.open;
        egui::Window::new("Export")
            .open(&mut open)
            .resizable(false)
            .collapsible(false)
            .show(ctx, |ui| self.window_ui(ui, settings, mesh.as_deref()));
        self.open = open;
        self.shown = open;
    }

    /// Gives the typed path to the kind the window now exports: the path stays where the
    /// kind is the one it was for (or the first the window sees); else it is saved as the old
    /// kind's, and the new kind gets its own last path, or its proposed name
    /// ([`ExportKind::stem`]) in the same folder with an extension it writes.
    fn follow_kind(&mut self, settings: &mut Settings) {
        let kind = ExportKind::of(self.target, settings);
        let (last, saved) = &mut self.paths;
        match *last {
            Some(k) if k == kind => return,
            // The first the window sees keeps a path the user chose (saved from an earlier
            // run); the default gets the kind's own name.
            None if settings.export_path != DEFAULT_EXPORT_PATH => {
                *last = Some(kind);
                return;
            }
            None => {}
            Some(k) => {
                saved.retain(|(other, _)| *other != k);
                saved.push((k, settings.export_path.clone()));
            }
        }
        *last = Some(kind);
        settings.export_path = match saved.iter().find(|(k, _)| *k == kind) {
            Some((_, path)) => path.clone(),
            None => {
                let formats = formats(self.target, settings.view);
                let ext = typed_format(&settings.export_path, &formats)
                    .or(formats.first().copied())
                    .map_or("png", extension);
                let name = format!("{}.{ext}", kind.stem(settings));
                let folder = Path::new(settings.export_path.trim()).parent();
                folder
                    .map_or(PathBuf::from(&name), |f| f.join(&name))
                    .display()
                    .to_string()
            }
        };
    }

    /// What the window shows, under its title bar.
    fn window_ui(&mut self, ui: &mut egui::Ui, settings: &mut Settings, mesh: Option<&MeshAsset>) {
        let on_mesh = settings.preview.mesh.shown;
        let (one, row) = if on_mesh {
            ("Mesh", "Mesh row")
        } else {
            ("Sphere", "Sphere row")
        };
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.target, ExportTarget::View, "Heatmap view");
            ui.selectable_value(&mut self.target, ExportTarget::Sphere, one);
            ui.selectable_value(&mut self.target, ExportTarget::SphereRow, row);
        });
        self.follow_kind(settings);
        let formats = formats(self.target, settings.view);
        let list = extension_list(&formats, |f| self.note(settings.view, f));
        ui.label(format!("{}: {list}", self.description(settings)));
        if self.target == ExportTarget::View && settings.view == View::Single {
            ui.checkbox(
                &mut self.annotated,
                "Annotated figure (axes, colour bar, caption) for .png",
            );
        }
        let typed = ui.horizontal(|ui| {
            // In the browser the file is a download, named by the path's file name.
            let web = cfg!(target_arch = "wasm32");
            let label = ui.label(if web { "file name" } else { "path" });
            let path = ui
                .add(egui::TextEdit::singleline(&mut settings.export_path).desired_width(320.0))
                .labelled_by(label.id);
            // Opened, the window gives the path box the keyboard: type a name, press Enter.
            if !self.shown {
                path.request_focus();
            }
            #[cfg(not(target_arch = "wasm32"))]
            if ui.button("Browse…").clicked() {
                self.browse(settings);
            }
            path
        });
        // Where the file goes, in full: a relative path is the working directory's.
        let target = full_path(Path::new(settings.export_path.trim()));
        if !cfg!(target_arch = "wasm32") {
            let folder = target.parent().unwrap_or(Path::new(""));
            ui.label(RichText::new(format!("in {}", folder.display())).weak());
        }
        ui.horizontal(|ui| {
            let typed = typed_format(&settings.export_path, &formats);
            for &f in &formats {
                let ext = extension(f);
                if ui
                    .selectable_label(typed == Some(f), format!(".{ext}"))
                    .on_hover_text(format!("Export as {f}"))
                    .clicked()
                {
                    settings.export_path = with_extension(&settings.export_path, ext);
                }
            }
        });
        let waiting = on_mesh && mesh.is_none() && self.target != ExportTarget::View;
        let button = ui
            .add_enabled(
                !waiting,
                egui::Button::new(RichText::new(EXPORT_BUTTON).strong()),
            )
            .on_disabled_hover_text("No mesh is loaded yet.")
            .on_hover_text("Or press Enter");
        // Enter exports: in the path box, or with no other field taking the key.
        let enter = ui.input(|i| i.key_pressed(egui::Key::Enter));
        let free = typed.inner.lost_focus() || ui.memory(|m| m.focused().is_none());
        // The question stands for the file it asked about, not for another path typed since.
        if self.replace.as_deref() != Some(Path::new(settings.export_path.trim())) {
            self.replace = None;
        }
        if let Some(existing) = self.replace.clone() {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("{} exists. Replace it?", full_path(&existing).display()),
            );
            ui.horizontal(|ui| {
                if ui.button("Replace").clicked() {
                    self.export(settings, mesh);
                }
                if ui.button("Keep it").clicked() || ui.input(|i| i.key_pressed(egui::Key::Escape))
                {
                    self.replace = None;
                }
            });
        } else if button.clicked() || (enter && free && !waiting) {
            self.export(settings, mesh);
        }
        match &self.status {
            Some(Ok(msg)) => {
                ui.colored_label(ui.visuals().hyperlink_color, msg);
            }
            Some(Err(msg)) => {
                ui.colored_label(ui.visuals().error_fg_color, msg);
            }
            None => {}
        }
    }

    /// What the target writes from the current view, in words.
    fn description(&self, settings: &Settings) -> String {
        let name = settings.selected().name().to_owned();
        let on_mesh = settings.preview.mesh.shown;
        match (self.target, settings.view) {
            (ExportTarget::Sphere, _) if on_mesh => {
                format!("{name} on the mesh, 16 samples per pixel")
            }
            (ExportTarget::SphereRow, _) if on_mesh => {
                "The mesh (a)–(e), 16 samples per pixel".to_owned()
            }
            (ExportTarget::Sphere, _) => format!("{name} sphere, 16 samples per pixel"),
            (ExportTarget::SphereRow, _) => "Spheres (a)–(e), 16 samples per pixel".to_owned(),
            (ExportTarget::View, View::Single) => {
                format!("{name} heatmap, {}² cells", settings.resolution)
            }
            (ExportTarget::View, View::Figure1) => "Figure 1 montage".to_owned(),
            (ExportTarget::View, View::Compare) => format!(
                "{name} vs {} and their difference",
                settings.resolve(settings.compare_with).name()
            ),
        }
    }

    /// What a format holds for the target and view, where that needs saying.
    fn note(&self, view: View, format: Format) -> Option<&'static str> {
        match (self.target, view, format) {
            (ExportTarget::View, View::Single, Format::Png) if self.annotated => Some("annotated"),
            (ExportTarget::View, View::Single, Format::Png) => Some("colour-mapped"),
            (ExportTarget::View, View::Single, Format::Exr) => Some("32-bit values"),
            (ExportTarget::View, _, Format::Svg | Format::Pdf) => Some("annotated, vector text"),
            (ExportTarget::View, View::Figure1, Format::Csv) => Some("a column per panel"),
            (ExportTarget::View, View::Compare, Format::Png) => Some("annotated"),
            (ExportTarget::Sphere, _, Format::Exr) => Some("radiance and the framework per pixel"),
            _ => None,
        }
    }
}

/// The path with its extension replaced.
fn with_extension(path: &str, ext: &str) -> String {
    let p = PathBuf::from(if path.trim().is_empty() {
        "terminator"
    } else {
        path.trim()
    });
    p.with_extension(ext).display().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_browser_proposes_a_name_the_view_can_write() {
        let single = &formats(ExportTarget::View, View::Single);
        let figure = &formats(ExportTarget::View, View::Figure1);
        assert_eq!(proposed_name("out/fig.csv", figure), "fig.csv");
        assert_eq!(proposed_name("out/fig.EXR", single), "fig.EXR");
        // An extension the view cannot write, or none, gives way to the view's first format.
        assert_eq!(proposed_name("out/fig.exr", figure), "fig.png");
        assert_eq!(proposed_name("out/fig", single), "fig.png");
        assert_eq!(proposed_name("", single), "terminator.png");
        assert_eq!(proposed_name("  ", figure), "terminator.png");
        let row = &formats(ExportTarget::SphereRow, View::Single);
        assert_eq!(proposed_name("x.exr", row), "x.png");
        for f in single {
            let name = proposed_name("a/b", &[*f]);
            assert_eq!(Format::from_path(Path::new(&name)).unwrap(), *f);
        }
    }

    #[test]
    fn a_bare_name_picked_in_the_browser_gets_the_extension() {
        assert_eq!(
            completed(PathBuf::from("/tmp/out/fig"), "csv"),
            PathBuf::from("/tmp/out/fig.csv")
        );
        assert_eq!(
            completed(PathBuf::from("/tmp/out/fig.png"), "csv"),
            PathBuf::from("/tmp/out/fig.png")
        );
    }

    #[test]
    fn the_extensions_in_words() {
        let list = |t, v| extension_list(&formats(t, v), |_| None);
        let all = ".png, .svg, .pdf, .csv or .exr";
        assert_eq!(list(ExportTarget::View, View::Single), all);
        assert_eq!(
            list(ExportTarget::View, View::Figure1),
            ".png, .svg, .pdf or .csv"
        );
        assert_eq!(
            list(ExportTarget::View, View::Compare),
            ".png, .svg, .pdf or .csv"
        );
        assert_eq!(
            list(ExportTarget::Sphere, View::Compare),
            ".png, .svg, .pdf or .exr"
        );
        assert_eq!(
            list(ExportTarget::SphereRow, View::Figure1),
            ".png, .svg or .pdf"
        );
        let dialog = ExportDialog::default();
        let notes = extension_list(&formats(ExportTarget::View, View::Single), |f| {
            dialog.note(View::Single, f)
        });
        assert_eq!(
            notes,
            ".png (colour-mapped), .svg (annotated, vector text), .pdf (annotated, vector text), \
             .csv or .exr (32-bit values)"
        );
    }

    #[test]
    fn every_format_offered_exports_and_no_other_does() {
        let dir = tempfile::tempdir().unwrap();
        for view in View::ALL {
            let s = Settings {
                view,
                resolution: 64,
                ..Settings::default()
            };
            let offered = formats(ExportTarget::View, view);
            assert_eq!(offered[0], Format::Png);
            for f in Format::ALL {
                let path = dir.path().join(format!("{view:?}.{}", extension(f)));
                let result = export_current(&s, &mut Output::File(&path), false);
                assert_eq!(
                    result.is_ok(),
                    offered.contains(&f),
                    "{view:?} {f}: {result:?}"
                );
                assert_eq!(path.exists(), offered.contains(&f));
            }
        }
        let mut s = Settings::default();
        s.preview.scene.size = 16;
        for (target, row) in [
            (ExportTarget::Sphere, false),
            (ExportTarget::SphereRow, true),
        ] {
            let offered = formats(target, View::Single);
            assert_eq!(offered[0], Format::Png);
            for f in Format::ALL {
                let path = dir.path().join(format!("{target:?}.{}", extension(f)));
                let result = export_sphere(&s, &mut Output::File(&path), row);
                assert_eq!(
                    result.is_ok(),
                    offered.contains(&f),
                    "{target:?} {f}: {result:?}"
                );
            }
        }
    }

    #[test]
    fn extension_buttons_replace_the_extension() {
        assert_eq!(with_extension("out/a.png", "csv"), "out/a.csv");
        assert_eq!(with_extension("", "png"), "terminator.png");
    }

    #[test]
    fn figure_view_refuses_exr_without_writing() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.exr");
        let s = Settings {
            view: View::Figure1,
            ..Settings::default()
        };
        let err = export_current(&s, &mut Output::File(&path), false)
            .unwrap_err()
            .to_string();
        assert!(err.contains("f.exr") && err.contains(".png"), "{err}");
        assert!(!path.exists());
    }

    #[test]
    fn compare_and_annotated_exports() {
        let dir = tempfile::tempdir().unwrap();
        let mut s = Settings {
            view: View::Compare,
            resolution: 128,
            ..Settings::default()
        };
        let png = dir.path().join("cmp.png");
        export_current(&s, &mut Output::File(&png), false).unwrap();
        assert!(image::open(&png).unwrap().width() > 3 * 128);
        let csv = dir.path().join("cmp.csv");
        export_current(&s, &mut Output::File(&csv), false).unwrap();
        let text = std::fs::read_to_string(&csv).unwrap();
        assert_eq!(
            text.lines().next().unwrap(),
            "x,y,dreamworks,chiang,dreamworks_minus_chiang"
        );
        for line in text.lines().skip(1).take(500) {
            let v: Vec<f32> = line.split(',').map(|x| x.parse().unwrap()).collect();
            assert!((v[2] - v[3] - v[4]).abs() < 1e-6, "{line}");
        }
        s.view = View::Single;
        let raw = dir.path().join("raw.png");
        let fig = dir.path().join("fig.png");
        export_current(&s, &mut Output::File(&raw), false).unwrap();
        export_current(&s, &mut Output::File(&fig), true).unwrap();
        assert_eq!(image::open(&raw).unwrap().width(), 128);
        assert!(image::open(&fig).unwrap().width() > 128 + 60);
    }

    #[test]
    fn sphere_exports_decode() {
        let dir = tempfile::tempdir().unwrap();
        let one = dir.path().join("s.png");
        let row = dir.path().join("row.png");
        let mut s = Settings::default();
        s.preview.scene.size = 32;
        export_sphere(&s, &mut Output::File(&one), false).unwrap();
        export_sphere(&s, &mut Output::File(&row), true).unwrap();
        let a = image::open(&one).unwrap();
        let b = image::open(&row).unwrap();
        assert_eq!((a.width(), a.height()), (32, 32));
        assert!(b.width() > 5 * 32);
        let err = export_sphere(&s, &mut Output::File(&dir.path().join("s.csv")), false)
            .unwrap_err()
            .to_string();
        assert!(err.contains(".png"), "{err}");
    }

    #[test]
    fn the_sphere_export_uses_the_loaded_map() {
        use crate::app::state::MapSource;
        use terminator_core::{MapKind, NormalMap};
        let dir = tempfile::tempdir().unwrap();
        let (plain, mapped) = (dir.path().join("plain.png"), dir.path().join("mapped.png"));
        let mut s = Settings::default();
        s.preview.scene.size = 32;
        export_sphere(&s, &mut Output::File(&plain), false).unwrap();
        let img = image::RgbImage::from_fn(8, 8, |x, _| image::Rgb([60 + 20 * x as u8, 128, 200]));
        let map = NormalMap::from_image(
            image::DynamicImage::ImageRgb8(img),
            MapKind::Normal(Default::default()),
            "m.png".into(),
        );
        let mut source = MapSource::new("m.png".into(), map.kind);
        source.texture = Some(std::sync::Arc::new(map));
        s.preview.map = Some(source);
        export_sphere(&s, &mut Output::File(&mapped), false).unwrap();
        let (a, b) = (image::open(&plain).unwrap(), image::open(&mapped).unwrap());
        assert_eq!((a.width(), a.height()), (b.width(), b.height()));
        assert_ne!(a.as_bytes(), b.as_bytes());
    }

    #[test]
    fn figure_view_csv_has_a_column_per_panel() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.csv");
        let s = Settings {
            view: View::Figure1,
            resolution: 128,
            ..Settings::default()
        };
        export_current(&s, &mut Output::File(&path), false).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let mut lines = text.lines();
        assert_eq!(
            lines.next().unwrap(),
            "x,y,none,harsh,estevez,chiang,dreamworks"
        );
        assert_eq!(lines.count(), 128 * 128);
    }
}
