//! Export from the window: a typed path (always available) and a file browser
//! (egui-file-dialog, drawn inside the window so it works wherever the window does). Writes go
//! through the core's atomic writer, so a failed export never leaves a partial file.

use super::state::{Settings, View};
use egui::{Context, RichText};
use egui_file_dialog::FileDialog;
use std::path::{Path, PathBuf};
use terminator_core::export::{self, Format, Montage};
use terminator_core::{Error, Field, GridSize, TechniqueRef};

/// What the export writes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ExportTarget {
    /// The heatmap view on screen (single heatmap or Figure 1).
    #[default]
    View,
    /// The selected technique's sphere.
    Sphere,
    /// The (a)–(e) row of spheres.
    SphereRow,
}

/// Writes the sphere preview (one sphere or the row) as PNG at the window's size, refined to
/// 16 samples per pixel, with the loaded map if there is one.
pub fn export_sphere(settings: &Settings, path: &Path, row: bool) -> Result<String, Error> {
    let mut scene = settings.preview.scene();
    scene.spp = super::preview::REFINED_SPP;
    let techniques: Vec<TechniqueRef> = if row {
        settings.figure_refs()
    } else {
        vec![settings.selected()]
    };
    let what = terminator_core::export::export_sphere(path, &techniques, &settings.params, &scene)?;
    Ok(format!("Exported the sphere {what} to {}", path.display()))
}

/// Writes the current view to `path`. Single: the heatmap as PNG (raw cells, or the annotated
/// figure with axes, colour bar and caption when `annotated`), CSV or EXR. Figure 1: the
/// annotated montage (PNG) or a CSV column per panel. Compare: the annotated A, B and A − B
/// figure (PNG) or CSV columns A, B and A − B. Returns a one-line summary.
pub fn export_current(settings: &Settings, path: &Path, annotated: bool) -> Result<String, Error> {
    settings.params.validate()?;
    let size = GridSize::square(settings.resolution)?;
    let panel = settings
        .resolution
        .clamp(Montage::MIN_PANEL, Montage::MAX_PANEL);
    let (p, q, c) = (settings.params, settings.quantity, settings.colormap);
    let format = Format::from_path(path)?;
    let selected = settings.selected();
    let shown = path.display();
    let csv = format == Format::Csv;
    match settings.view {
        View::Single if format == Format::Png && annotated => {
            export::export_montage(path, &Montage::single(&selected, p, q, c, panel)?)?;
            Ok(format!(
                "Exported the annotated {selected} figure to {shown}"
            ))
        }
        View::Single => {
            let field = Field::new(&selected, p, q);
            let (format, _) = export::export_grid(path, &field, size, c)?;
            Ok(format!(
                "Exported {selected} {format:?} ({size}) to {shown}"
            ))
        }
        View::Figure1 => {
            let mut m = Montage::figure_1(p, q, c, panel)?;
            m.techniques = settings.figure_refs();
            export::export_montage(path, &m)?;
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
            export::export_montage(path, &Montage::compare(&a, &b, p, q, c, panel)?)?;
            Ok(if csv {
                format!("Exported {a}, {b} and their difference as CSV columns to {shown}")
            } else {
                format!("Exported {a}, {b} and {a} − {b} to {shown}")
            })
        }
    }
}

/// The export window.
#[derive(Default)]
pub struct ExportDialog {
    /// Whether the window is shown.
    pub open: bool,
    /// The outcome of the last export, shown in the window and the status bar.
    pub status: Option<Result<String, String>>,
    /// What to export.
    pub target: ExportTarget,
    /// Single view PNG: the annotated figure instead of the raw cells.
    pub annotated: bool,
    browser: Option<FileDialog>,
}

impl ExportDialog {
    /// Runs an export and records its outcome.
    pub fn export(&mut self, settings: &Settings) {
        let path = PathBuf::from(settings.export_path.trim());
        let result = match self.target {
            ExportTarget::View => export_current(settings, &path, self.annotated),
            ExportTarget::Sphere => export_sphere(settings, &path, false),
            ExportTarget::SphereRow => export_sphere(settings, &path, true),
        };
        self.status = Some(result.map_err(|e| e.to_string()));
    }

    /// Draws the window (and the file browser when it is open).
    pub fn ui(&mut self, ctx: &Context, settings: &mut Settings) {
        if let Some(browser) = &mut self.browser {
            browser.update(ctx);
            if let Some(path) = browser.take_picked() {
                settings.export_path = path.display().to_string();
            }
        }
        if !self.open {
            return;
        }
        let mut open = self.open;
        egui::Window::new("Export")
            .open(&mut open)
            .resizable(false)
            .collapsible(false)
            .show(ctx, |ui| {
                ui.horizontal(|ui| {
                    ui.selectable_value(&mut self.target, ExportTarget::View, "Heatmap view");
                    ui.selectable_value(&mut self.target, ExportTarget::Sphere, "Sphere");
                    ui.selectable_value(&mut self.target, ExportTarget::SphereRow, "Sphere row");
                });
                let what = match (self.target, settings.view) {
                    (ExportTarget::Sphere, _) => format!(
                        "{} sphere, 16 samples per pixel: .png",
                        settings.selected().name()
                    ),
                    (ExportTarget::SphereRow, _) => {
                        "Spheres (a)–(e), 16 samples per pixel: .png".to_owned()
                    }
                    (ExportTarget::View, v) => match v {
                        View::Single => format!(
                            "{} heatmap, {}² cells: .png (colour-mapped), .csv or .exr",
                            settings.selected().name(),
                            settings.resolution
                        ),
                        View::Figure1 => {
                            "Figure 1 montage: .png, or .csv with one column per panel".to_owned()
                        }
                        View::Compare => format!(
                            "{} vs {} and their difference: .png (annotated) or .csv",
                            settings.selected().name(),
                            settings.resolve(settings.compare_with).name()
                        ),
                    },
                };
                ui.label(what);
                if self.target == ExportTarget::View && settings.view == View::Single {
                    ui.checkbox(
                        &mut self.annotated,
                        "Annotated figure (axes, colour bar, caption) for .png",
                    );
                }
                ui.horizontal(|ui| {
                    ui.label("File");
                    ui.add(
                        egui::TextEdit::singleline(&mut settings.export_path).desired_width(320.0),
                    )
                    .labelled_by(ui.label("path").id);
                    if ui.button("Browse…").clicked() {
                        let browser = self
                            .browser
                            .get_or_insert_with(|| FileDialog::new().title("Export to"));
                        browser.save_file();
                    }
                });
                ui.horizontal(|ui| {
                    for ext in ["png", "csv"] {
                        if ui.small_button(format!(".{ext}")).clicked() {
                            settings.export_path = with_extension(&settings.export_path, ext);
                        }
                    }
                });
                if ui.button(RichText::new("Export").strong()).clicked() {
                    self.export(settings);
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
            });
        self.open = open;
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
        let err = export_current(&s, &path, false).unwrap_err().to_string();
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
        export_current(&s, &png, false).unwrap();
        assert!(image::open(&png).unwrap().width() > 3 * 128);
        let csv = dir.path().join("cmp.csv");
        export_current(&s, &csv, false).unwrap();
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
        export_current(&s, &raw, false).unwrap();
        export_current(&s, &fig, true).unwrap();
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
        export_sphere(&s, &one, false).unwrap();
        export_sphere(&s, &row, true).unwrap();
        let a = image::open(&one).unwrap();
        let b = image::open(&row).unwrap();
        assert_eq!((a.width(), a.height()), (32, 32));
        assert!(b.width() > 5 * 32);
        let err = export_sphere(&s, &dir.path().join("s.csv"), false)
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
        export_sphere(&s, &plain, false).unwrap();
        let img = image::RgbImage::from_fn(8, 8, |x, _| image::Rgb([60 + 20 * x as u8, 128, 200]));
        let map = NormalMap::from_image(
            image::DynamicImage::ImageRgb8(img),
            MapKind::Normal(Default::default()),
            "m.png".into(),
        );
        let mut source = MapSource::new("m.png".into(), map.kind);
        source.texture = Some(std::sync::Arc::new(map));
        s.preview.map = Some(source);
        export_sphere(&s, &mapped, false).unwrap();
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
        export_current(&s, &path, false).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let mut lines = text.lines();
        assert_eq!(
            lines.next().unwrap(),
            "x,y,none,harsh,estevez,chiang,dreamworks"
        );
        assert_eq!(lines.count(), 128 * 128);
    }
}
