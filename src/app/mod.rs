//! The explorer window: menu bar, controls on the left, heatmaps in the centre, the
//! cross-section below them, and a status bar with the cost of the last refresh.

pub mod controls;
pub mod cross_section;
pub mod export_dialog;
pub mod framework_panel;
pub mod heatmap;
pub mod help;
pub mod legend;
pub mod metrics_table;
pub mod palette;
pub mod preview;
pub mod readout;
pub mod state;
pub mod textures;
pub mod ticks;
pub mod user;
pub mod user_panel;

use egui::{
    CentralPanel, Context, Id, Key, KeyboardShortcut, Modifiers, Panel, RichText, Ui, vec2,
};
use state::{BottomTab, STORAGE_KEY, Settings, View};
use std::f32::consts::FRAC_PI_4;
use terminator_core::{Point, Technique};
use textures::Heatmaps;
use user::TechniqueId;

/// The application: settings (persisted) and the caches and windows built from them.
pub struct ExplorerApp {
    /// Everything the user chose; saved between runs.
    pub settings: Settings,
    /// Heatmap textures.
    pub heatmaps: Heatmaps,
    /// The export window.
    pub export: export_dialog::ExportDialog,
    /// The help windows.
    pub help: help::Help,
    /// A note for the user about loading saved state, if something went wrong.
    pub note: Option<String>,
    /// The sphere preview's textures.
    pub previews: preview::Previews,
    /// The framework point of the sphere pixel under the pointer, marked on the heatmaps.
    pub sphere_marker: Option<Point>,
    /// The metrics of every technique.
    pub metrics: metrics_table::MetricsCache,
    /// The region of the metric under the pointer, shaded on the heatmaps.
    pub metric_region: Option<terminator_core::metrics::Region>,
    /// The last snippet copied to the clipboard, and its language.
    pub copied: Option<(terminator_core::snippet::Lang, String)>,
    /// The expression editor's own state (file path, messages, clamped-cell counts).
    pub editor: user_panel::Editor,
    legend: legend::Legend,
    hovered: Option<Point>,
    fonts_ready: bool,
}

impl Default for ExplorerApp {
    fn default() -> Self {
        Self::with_settings(Settings::default(), None)
    }
}

impl ExplorerApp {
    /// An app with the given settings and an optional note to show.
    pub fn with_settings(settings: Settings, note: Option<String>) -> Self {
        Self {
            settings: settings.sanitized(),
            heatmaps: Heatmaps::default(),
            export: Default::default(),
            help: Default::default(),
            note,
            previews: Default::default(),
            sphere_marker: None,
            metrics: Default::default(),
            metric_region: None,
            copied: None,
            editor: Default::default(),
            legend: Default::default(),
            hovered: None,
            fonts_ready: false,
        }
    }

    /// An app from saved state: defaults when there is none, defaults and a note when it is
    /// unreadable.
    pub fn from_saved(saved: Option<&str>) -> Self {
        match saved.map(Settings::from_json) {
            None => Self::default(),
            Some(Ok(settings)) => Self::with_settings(settings, None),
            Some(Err(note)) => Self::with_settings(Settings::default(), Some(note)),
        }
    }

    /// The app as eframe creates it, reading saved state.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let saved = cc.storage.and_then(|s| s.get_string(STORAGE_KEY));
        Self::from_saved(saved.as_deref())
    }

    /// The techniques whose heatmaps the current view shows.
    pub fn visible_techniques(&self) -> Vec<TechniqueId> {
        match self.settings.view {
            View::Single => vec![self.settings.technique],
            View::Figure1 => self.settings.figure_techniques(),
            View::Compare => vec![self.settings.technique, self.settings.compare_with],
        }
    }

    /// Brings the visible heatmaps up to date with the settings (no work if nothing changed).
    pub fn refresh(&mut self, ctx: &Context) {
        let s = &self.settings;
        let keys: Vec<_> = self
            .visible_techniques()
            .into_iter()
            .map(|t| {
                let key = textures::Key::new(
                    s.resolve(t),
                    s.params,
                    s.quantity,
                    s.colormap,
                    s.resolution,
                );
                (t, key)
            })
            .collect();
        self.heatmaps.ensure(ctx, &keys);
        if s.view == View::Compare && keys.len() == 2 {
            self.heatmaps.ensure_difference(ctx, &keys[0].1, &keys[1].1);
        }
    }

    /// The spheres the preview shows: (a)–(e) and the selected technique.
    pub fn preview_key(&self) -> preview::PreviewKey {
        let mut techniques = self.settings.figure_techniques();
        if !techniques.contains(&self.settings.technique) {
            techniques.push(self.settings.technique);
        }
        preview::PreviewKey {
            scene: self.settings.preview.scene,
            params: self.settings.params,
            techniques: self.settings.resolved(techniques),
        }
    }

    fn cycle_technique(&mut self, step: isize) {
        let all = self.settings.all_techniques();
        let i = all
            .iter()
            .position(|&t| t == self.settings.technique)
            .unwrap_or(0) as isize;
        let n = all.len() as isize;
        self.settings.technique = all[((i + step).rem_euclid(n)) as usize];
    }

    fn shortcuts(&mut self, ctx: &Context) {
        let shortcut = |m, k| KeyboardShortcut::new(m, k);
        let pressed = |s: KeyboardShortcut| ctx.input_mut(|i| i.consume_shortcut(&s));
        if pressed(shortcut(Modifiers::COMMAND | Modifiers::SHIFT, Key::T)) {
            self.cycle_technique(-1);
        }
        if pressed(shortcut(Modifiers::COMMAND, Key::T)) {
            self.cycle_technique(1);
        }
        if pressed(shortcut(Modifiers::COMMAND, Key::E)) {
            self.export.target = export_dialog::ExportTarget::View;
            self.export.open = true;
        }
        if pressed(shortcut(Modifiers::COMMAND, Key::Num1)) {
            self.settings.view = View::Single;
        }
        if pressed(shortcut(Modifiers::COMMAND, Key::Num2)) {
            self.settings.view = View::Figure1;
        }
        if pressed(shortcut(Modifiers::COMMAND, Key::Num3)) {
            self.settings.view = View::Compare;
        }
        if pressed(shortcut(Modifiers::COMMAND, Key::Q)) {
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
        if pressed(shortcut(Modifiers::NONE, Key::F1)) {
            self.help.shortcuts = true;
        }
    }

    fn reset_all(&mut self) {
        self.settings = Settings::default();
        self.note = None;
        self.export.status = None;
    }

    /// Draws the whole window. Separate from eframe so tests can drive it headless.
    pub fn ui(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        if !self.fonts_ready {
            install_fonts(&ctx);
            self.fonts_ready = true;
        }
        self.shortcuts(&ctx);
        self.menu_bar(ui);
        self.status_bar(ui);
        let cursor = self.hovered.or(self.settings.pinned_point());
        Panel::left("controls")
            .resizable(true)
            .default_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    let actions = controls::controls_ui(ui, &mut self.settings);
                    if actions.export {
                        self.export.open = true;
                    }
                    if actions.reset_all {
                        self.reset_all();
                    }
                    if let Some(lang) = actions.copy_code {
                        let code = terminator_core::snippet::snippet(
                            self.settings.selected(),
                            &self.settings.params,
                            lang,
                        );
                        ui.ctx().copy_text(code.clone());
                        self.copied = Some((lang, code));
                    }
                    ui.separator();
                    let pinned = self.hovered.is_none() && self.settings.pinned.is_some();
                    readout::readout_ui(ui, &self.settings, cursor, pinned);
                });
            });
        self.previews.ensure(&ctx, self.preview_key());
        let mut sphere = preview::SphereHover::default();
        Panel::right("preview")
            .resizable(true)
            .default_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    let (hover, export) =
                        preview::preview_panel(ui, &mut self.settings, &self.previews);
                    sphere = hover;
                    if let Some(row) = export {
                        self.export.target = if row {
                            export_dialog::ExportTarget::SphereRow
                        } else {
                            export_dialog::ExportTarget::Sphere
                        };
                        self.export.open = true;
                    }
                });
            });
        Panel::bottom("cross-section")
            .resizable(true)
            .default_size(240.0)
            .min_size(210.0)
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    for (tab, label) in [
                        (BottomTab::CrossSection, "Cross-section"),
                        (BottomTab::SphereRow, "Spheres (a)–(e)"),
                        (BottomTab::Metrics, "Metrics"),
                        (BottomTab::Framework, "Framework (Figure 2)"),
                        (BottomTab::Expression, "Expression"),
                    ] {
                        ui.selectable_value(&mut self.settings.bottom_tab, tab, label);
                    }
                });
                let mut region = None;
                match self.settings.bottom_tab {
                    BottomTab::CrossSection => {
                        let at = cursor.unwrap_or(Point::new(FRAC_PI_4, 0.0));
                        cross_section::cross_section_ui(ui, &mut self.settings, at);
                    }
                    BottomTab::SphereRow => {
                        let h = preview::sphere_row(ui, &mut self.settings, &self.previews);
                        sphere.frame = sphere.frame.or(h.frame);
                    }
                    BottomTab::Metrics => {
                        region =
                            metrics_table::metrics_ui(ui, &mut self.settings, &mut self.metrics);
                    }
                    BottomTab::Framework => {
                        let at = cursor.unwrap_or(Point::new(0.6, 0.5));
                        let pinned = self.hovered.is_none() && self.settings.pinned.is_some();
                        framework_panel::framework_ui(ui, at, &self.settings, pinned);
                    }
                    BottomTab::Expression => {
                        self.editor.ui(ui, &mut self.settings, &self.heatmaps);
                    }
                }
                self.metric_region = region;
            });
        self.sphere_marker = preview::marker(&sphere);
        self.refresh(&ctx);
        CentralPanel::default().show(ui, |ui| self.heatmaps_ui(ui, cursor));
        self.editor.take_dropped_files(&ctx, &mut self.settings);
        // A deleted user technique's textures go with it.
        let exists =
            |id: TechniqueId| id.builtin().is_some() || self.settings.user_entry(id).is_some();
        self.heatmaps.retain(exists);
        self.previews.retain(exists);
        self.export.ui(&ctx, &mut self.settings);
        self.help.ui(&ctx);
    }

    fn heatmaps_ui(&mut self, ui: &mut Ui, cursor: Option<Point>) {
        let avail = ui.available_size();
        let legend_w = legend::Legend::WIDTH + 8.0;
        let mut events = heatmap::PlotEvents::default();
        let scatter = self
            .settings
            .preview
            .scatter
            .then(|| self.previews.scatter(&self.settings.preview.scene).to_vec());
        let marker = self.sphere_marker;
        let region: Option<Vec<[f32; 2]>> = self.metric_region.map(|r| r.polygon());
        let s = &self.settings;
        ui.horizontal_top(|ui| match s.view {
            View::Single => {
                let id = s.technique;
                let t = s.resolve(id);
                let size = vec2((avail.x - legend_w).max(100.0), (avail.y - 24.0).max(100.0));
                ui.vertical(|ui| {
                    ui.label(RichText::new(format!("{} — {}", t.panel_label(), t.name())).strong())
                        .on_hover_text(controls::technique_tooltip(&t));
                    let h = self.heatmaps.get(id);
                    let plot = heatmap::HeatmapPlot {
                        id: "heatmap-single",
                        technique: t.clone(),
                        size,
                        link: None,
                        marker,
                        scatter: scatter.as_deref(),
                        region: region.as_deref(),
                    };
                    events = plot.show(ui, h.map(|h| h.texture.id()), s, cursor);
                });
                self.legend.ui(ui, s.colormap, s.quantity, size.y);
            }
            View::Figure1 => {
                // Up to five panels a row: (a)–(e), then (f)–(i) below when the extras are on.
                let panels = s.figure_techniques();
                let per_row = panels.len().min(Technique::FIGURE_1.len());
                let rows = panels.len().div_ceil(per_row);
                let w = ((avail.x - legend_w) / per_row as f32 - 6.0).max(60.0);
                let h_each = ((avail.y - 24.0 * rows as f32) / rows as f32 - 4.0).max(100.0);
                let size = vec2(w, h_each);
                let link = Id::new("figure-1-link");
                ui.vertical(|ui| {
                    for row in panels.chunks(per_row) {
                        ui.horizontal_top(|ui| {
                            for &tid in row {
                                let t = s.resolve(tid);
                                ui.vertical(|ui| {
                                    ui.set_width(w);
                                    let label =
                                        egui::Label::new(RichText::new(t.panel_label()).strong())
                                            .wrap_mode(egui::TextWrapMode::Truncate);
                                    ui.add(label).on_hover_text(controls::technique_tooltip(&t));
                                    let h = self.heatmaps.get(tid);
                                    let id = format!("heatmap-{}", tid.key());
                                    let plot = heatmap::HeatmapPlot {
                                        id: &id,
                                        technique: t.clone(),
                                        size,
                                        link: Some(link),
                                        marker,
                                        scatter: scatter.as_deref(),
                                        region: region.as_deref(),
                                    };
                                    let e = plot.show(ui, h.map(|h| h.texture.id()), s, cursor);
                                    events = events.merge(e);
                                });
                            }
                        });
                    }
                });
                self.legend.ui(
                    ui,
                    s.colormap,
                    s.quantity,
                    (h_each + 24.0) * rows as f32 - 24.0,
                );
            }
            View::Compare => {
                let w = ((avail.x - 2.0 * legend_w) / 3.0 - 6.0).max(60.0);
                let size = vec2(w, (avail.y - 24.0).max(100.0));
                let link = Id::new("compare-link");
                let (a, b) = (s.technique, s.compare_with);
                let (ra, rb) = (s.resolve(a), s.resolve(b));
                for (k, tid) in [a, b].into_iter().enumerate() {
                    let t = s.resolve(tid);
                    ui.vertical(|ui| {
                        ui.set_width(w);
                        ui.label(
                            RichText::new(format!("{} {}", ["A", "B"][k], t.panel_label()))
                                .strong(),
                        )
                        .on_hover_text(controls::technique_tooltip(&t));
                        let plot = heatmap::HeatmapPlot {
                            id: &format!("compare-{k}"),
                            technique: t.clone(),
                            size,
                            link: Some(link),
                            marker,
                            scatter: scatter.as_deref(),
                            region: region.as_deref(),
                        };
                        let tex = self.heatmaps.get(tid).map(|h| h.texture.id());
                        events = events.merge(plot.show(ui, tex, s, cursor));
                    });
                }
                self.legend.ui(ui, s.colormap, s.quantity, size.y);
                ui.vertical(|ui| {
                    ui.set_width(w);
                    ui.label(RichText::new(format!("A − B: {} − {}", ra.id(), rb.id())).strong());
                    let plot = heatmap::HeatmapPlot {
                        id: "compare-difference",
                        technique: ra.clone(),
                        size,
                        link: Some(link),
                        marker,
                        scatter: None,
                        region: region.as_deref(),
                    };
                    let tex = self.heatmaps.difference().map(|d| d.texture.id());
                    events = events.merge(plot.show(ui, tex, s, cursor));
                });
                let m = self.heatmaps.difference().map_or(1.0, |d| d.range);
                self.legend.diverging_ui(ui, m, size.y);
            }
        });
        self.hovered = events.hovered;
        if let Some(p) = events.clicked {
            self.settings.pinned = Some((p.x, p.y));
        }
    }

    fn menu_bar(&mut self, ui: &mut Ui) {
        Panel::top("menu").show(ui, |ui| {
            egui::MenuBar::new().ui(ui, |ui| {
                ui.menu_button("File", |ui| {
                    if ui
                        .add(egui::Button::new("Export…").shortcut_text("Ctrl+E"))
                        .clicked()
                    {
                        self.export.target = export_dialog::ExportTarget::View;
                        self.export.open = true;
                    }
                    if ui.button("Reset all").clicked() {
                        self.reset_all();
                    }
                    if ui
                        .add(egui::Button::new("Quit").shortcut_text("Ctrl+Q"))
                        .clicked()
                    {
                        ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
                    }
                });
                ui.menu_button("View", |ui| {
                    for (view, label) in View::ALL {
                        ui.selectable_value(&mut self.settings.view, view, label);
                    }
                    if ui
                        .add(egui::Button::new("Next technique").shortcut_text("Ctrl+T"))
                        .clicked()
                    {
                        self.cycle_technique(1);
                    }
                });
                ui.menu_button("Help", |ui| {
                    if ui
                        .add(egui::Button::new("Keyboard shortcuts").shortcut_text("F1"))
                        .clicked()
                    {
                        self.help.shortcuts = true;
                    }
                    if ui.button("About").clicked() {
                        self.help.about = true;
                    }
                });
            });
        });
    }

    fn status_bar(&mut self, ui: &mut Ui) {
        Panel::bottom("status").show(ui, |ui| {
            ui.horizontal(|ui| {
                let t = self.heatmaps.last;
                let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
                let r = self.settings.resolution;
                ui.label(format!(
                    "grid {r}×{r} · last refresh: {} panel(s), evaluate {:.2} ms, colour {:.2} ms, upload {:.2} ms",
                    t.panels,
                    ms(t.evaluate),
                    ms(t.colorize),
                    ms(t.upload)
                ));
                if self.heatmaps.busy() {
                    ui.spinner();
                    ui.label("rendering in the background…");
                }
                if let Some(note) = &self.note {
                    ui.colored_label(ui.visuals().warn_fg_color, note);
                }
                if let Some((lang, code)) = &self.copied {
                    ui.label(format!("Copied the {} snippet ({} lines) to the clipboard", lang.label(), code.lines().count()));
                }
                match &self.export.status {
                    Some(Ok(msg)) => {
                        ui.label(msg);
                    }
                    Some(Err(msg)) => {
                        ui.colored_label(ui.visuals().error_fg_color, msg);
                    }
                    None => {}
                }
            });
        });
    }
}

impl eframe::App for ExplorerApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        ExplorerApp::ui(self, ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(STORAGE_KEY, self.settings.to_json());
    }
}

/// Adds egui's bundled Hack font as a fallback of the proportional family, for the symbols the
/// framework's labels use (∠, ω, ·) that Ubuntu Light lacks.
pub fn install_fonts(ctx: &Context) {
    let mut fonts = egui::FontDefinitions::default();
    if let Some(list) = fonts.families.get_mut(&egui::FontFamily::Proportional)
        && !list.iter().any(|f| f == "Hack")
    {
        list.push("Hack".to_owned());
    }
    ctx.set_fonts(fonts);
}

/// Whether a display server is reachable through the environment.
pub fn display_available() -> bool {
    if !cfg!(target_os = "linux") {
        return true;
    }
    let set = |k: &str| std::env::var_os(k).is_some_and(|v| !v.is_empty());
    set("DISPLAY") || set("WAYLAND_DISPLAY")
}

/// Opens the window. Returns a one-line error when no window can be opened.
pub fn run_window() -> Result<(), String> {
    if !display_available() {
        return Err("no display found (neither DISPLAY nor WAYLAND_DISPLAY is set); \
             use `terminator-explorer export` or `terminator-explorer figure` to render without a window"
            .to_owned());
    }
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("terminator-explorer")
            .with_inner_size([1360.0, 860.0])
            .with_min_inner_size([800.0, 560.0]),
        ..Default::default()
    };
    eframe::run_native(
        "terminator-explorer",
        options,
        Box::new(|cc| Ok(Box::new(ExplorerApp::new(cc)))),
    )
    .map_err(|e| format!("cannot open the window: {e}"))
}
