//! The explorer window: menu bar, controls on the left, heatmaps in the centre, the
//! cross-section below them, and a status bar with the cost of the last refresh.

pub mod analysis;
pub mod axis_labels;
pub mod bottom_panel;
pub mod changes_table;
pub mod claims_panel;
pub mod clip;
pub mod commands;
pub mod controls;
pub mod cross_section;
pub mod export_dialog;
pub mod files;
pub mod framework_panel;
pub mod guide;
pub mod heatmap;
pub mod help;
pub mod jobs;
pub mod layout;
pub mod legend;
pub mod link;
pub mod map_panel;
pub mod mesh_panel;
pub mod metrics_table;
pub mod navigation;
pub mod opened;
pub mod palette;
pub mod point_source;
pub mod preview;
pub mod preview_geometry;
pub mod readout;
pub mod state;
pub mod status;
pub mod textures;
pub mod ticks;
pub mod tour;
pub mod user;
pub mod user_panel;
pub mod views;

use commands::Command;
use egui::{CentralPanel, Context, Panel, Ui};
use state::{PixelOverlay, STORAGE_KEY, Settings, View};
use terminator_core::{GridSize, Point, Window};
use textures::Heatmaps;
use user::TechniqueId;

/// How long the queued jobs may run after each frame in the browser (see [`jobs`]): one
/// heatmap panel or one refined preview pass, keeping about 30 frames a second while they run.
const JOB_SLICE: web_time::Duration = web_time::Duration::from_millis(25);

/// The three heatmap views.
#[derive(Default)]
struct Views {
    single: views::SingleView,
    figure: views::FigureView,
    compare: views::CompareView,
}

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
    /// The map controls' state (file dialog, thumbnail, the last failure's note).
    pub maps: map_panel::MapPanel,
    /// The mesh controls' state (the loaded mesh, a load under way, the last failure's note).
    pub meshes: mesh_panel::MeshPanel,
    /// The changed pixels, the density of lit pixels and the close-ups, worked out off the UI
    /// thread.
    pub analysis: analysis::Analyses,
    /// The status bar's messages: the ones showing and the last few.
    pub status: status::StatusLog,
    /// The window of the square every heatmap shows (the views share it); the whole square
    /// until the user zooms. Not saved: a new session starts on the whole square.
    pub window: Window,
    /// The size, in physical pixels, of the plot area of the view's heatmaps as last drawn:
    /// what their textures are evaluated at.
    pub panel_px: [u32; 2],
    /// The guided tour of the talk: its step, and the user's own settings to give back.
    pub tour: tour::Tour,
    /// Whether a text field had the keyboard at the end of the last frame.
    typing: bool,
    /// What the last Copy link did, for the status bar.
    pub link_note: Option<(status::Level, String)>,
    legend: legend::Legend,
    views: Views,
    bottom: bottom_panel::BottomPanel,
    hovered: Option<Point>,
    pinning: heatmap::Pinning,
    fonts_ready: bool,
}

impl Default for ExplorerApp {
    fn default() -> Self {
        Self::with_settings(Settings::default(), None)
    }
}

impl ExplorerApp {
    /// An app with the given settings and an optional note to show. A saved map is read
    /// again from its file; one that cannot be read falls back to the procedural bumps with a
    /// note. A saved mesh is read again on a worker thread; one that cannot be read falls
    /// back to the sphere with a note.
    pub fn with_settings(settings: Settings, note: Option<String>) -> Self {
        let mut app = Self {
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
            maps: Default::default(),
            meshes: Default::default(),
            analysis: Default::default(),
            status: Default::default(),
            window: Window::FULL,
            panel_px: [512, 512],
            tour: Default::default(),
            typing: false,
            link_note: None,
            legend: Default::default(),
            views: Views::default(),
            bottom: Default::default(),
            hovered: None,
            pinning: Default::default(),
            fonts_ready: false,
        };
        app.maps.restore(&mut app.settings.preview);
        app.meshes.restore(&app.settings.preview);
        app
    }

    /// Reads a mesh file now and shows it in the preview, as the dialog and a dropped file do
    /// on a worker thread (see [`mesh_panel::MeshPanel::load`]): `Err` is the one-line reason,
    /// also kept as the note, and the mesh loaded before stays.
    pub fn load_mesh(&mut self, path: &std::path::Path) -> Result<(), String> {
        self.meshes.load(&mut self.settings.preview, path)
    }

    /// Whether the preview waits for a mesh: the *Mesh* surface is chosen but none is loaded
    /// (or it is still being read).
    pub fn mesh_waiting(&self) -> bool {
        self.settings.preview.mesh.shown && self.meshes.loaded().is_none()
    }

    /// Loads a map file onto the preview's surface, as the dialog and a dropped file do (see
    /// [`map_panel::MapPanel::load`]): `Err` is the one-line reason, also kept as the note,
    /// and the surface is left as it was.
    pub fn load_map(
        &mut self,
        path: &std::path::Path,
        kind: terminator_core::MapKind,
    ) -> Result<(), String> {
        self.maps.load(&mut self.settings.preview, path, kind)
    }

    /// An app from saved state: defaults when there is none, defaults and a note when it is
    /// unreadable.
    pub fn from_saved(saved: Option<&str>) -> Self {
        match saved.map(Settings::from_json_noting) {
            None => Self::default(),
            Some(Ok((settings, note))) => Self::with_settings(settings, note),
            Some(Err(note)) => Self::with_settings(Settings::default(), Some(note)),
        }
    }

    /// The app as eframe creates it, reading saved state.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let saved = cc.storage.and_then(|s| s.get_string(STORAGE_KEY));
        Self::from_saved(saved.as_deref())
    }

    /// The framework point under the pointer on a heatmap, if any.
    pub fn hovered(&self) -> Option<Point> {
        self.hovered
    }

    /// The techniques whose heatmaps the current view shows.
    pub fn visible_techniques(&self) -> Vec<TechniqueId> {
        match self.settings.view {
            View::Single => vec![self.settings.technique],
            View::Figure1 => self.settings.figure_techniques(),
            View::Compare => vec![self.settings.technique, self.settings.compare_with],
        }
    }

    /// The grid the visible heatmaps are evaluated on: the window of the square they show, at
    /// the plot area's size in physical pixels (one cell a pixel).
    pub fn heatmap_grid(&self) -> GridSize {
        let side = |px: u32| px.clamp(1, GridSize::MAX_SIDE);
        let [w, h] = self.panel_px;
        GridSize::new(side(w), side(h))
            .unwrap_or(GridSize::square(512).expect("in range"))
            .with_window(self.window)
    }

    /// Brings the visible heatmaps up to date with the settings and the view (no work if
    /// nothing changed).
    pub fn refresh(&mut self, ctx: &Context) {
        let s = &self.settings;
        let grid = self.heatmap_grid();
        let keys: Vec<_> = self
            .visible_techniques()
            .into_iter()
            .map(|t| {
                let key =
                    textures::Key::sized(s.resolve(t), s.params, s.quantity, s.colormap, grid);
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
        let preview = &self.settings.preview;
        let renderer = self.settings.params.renderer;
        let (scene, mesh) = match preview.mesh.shown.then(|| self.meshes.asset()).flatten() {
            Some(asset) => {
                let (scene, view, _) = preview.mesh_scene(&asset);
                (
                    scene,
                    Some(preview_geometry::MeshKey::new(asset, view, renderer)),
                )
            }
            None => (preview.scene(), None),
        };
        preview::PreviewKey {
            scene,
            params: self.settings.params,
            techniques: self.settings.resolved(techniques),
            mesh,
        }
    }

    /// What the analysis works out for the spheres of `preview`: the changes and density, and
    /// with the close-up on, the selected sphere's close-up and, while the sphere row shows,
    /// every sphere's. A mesh has no close-ups.
    pub fn analysis_key(&self, preview: preview::PreviewKey) -> analysis::AnalysisKey {
        let mut close_ups = Vec::new();
        if self.settings.preview.close_up && preview.mesh.is_none() {
            close_ups.push(self.settings.technique);
            if self.settings.bottom_tab == state::BottomTab::SphereRow {
                let row = self.settings.figure_techniques();
                close_ups.extend(row.into_iter().filter(|&t| t != self.settings.technique));
            }
        }
        analysis::AnalysisKey { preview, close_ups }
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

    /// Does what a command asks, wherever it came from (menu, button or shortcut).
    pub fn execute(&mut self, ctx: &Context, command: Command) {
        match command {
            Command::Export => {
                self.export.target = export_dialog::ExportTarget::View;
                self.export.open = true;
            }
            Command::ResetAll => {
                // Everything back to the defaults, the tour's borrowed settings included.
                self.tour.end();
                self.reset_all();
            }
            Command::CopyLink => self.copy_link(ctx),
            Command::Quit => ctx.send_viewport_cmd(egui::ViewportCommand::Close),
            Command::ViewSingle => self.settings.view = View::Single,
            Command::ViewFigure1 => self.settings.view = View::Figure1,
            Command::ViewCompare => self.settings.view = View::Compare,
            Command::ResetView => self.window = Window::FULL,
            Command::ToggleControls => {
                self.settings.panels.controls = !self.settings.panels.controls;
            }
            Command::TogglePreview => {
                self.settings.panels.preview = !self.settings.panels.preview;
            }
            Command::ToggleBottom => {
                self.settings.panels.bottom = !self.settings.panels.bottom;
            }
            Command::PreviousTechnique => self.cycle_technique(-1),
            Command::NextTechnique => self.cycle_technique(1),
            Command::Shortcuts => self.help.shortcuts = true,
            Command::About => self.help.about = true,
            Command::Tour => self.tour.start(&mut self.settings, &mut self.window),
            Command::Guide => {
                let now = ctx.input(|i| i.time);
                match guide::url(self.settings.view) {
                    Some(url) => {
                        // Said as well as opened: where no browser answers, the user can
                        // open the page from the status bar's words.
                        let text = format!("Opening the guide's page for this view: {url}");
                        self.status.push(now, status::Level::Info, text);
                        ctx.open_url(egui::OpenUrl::new_tab(url));
                    }
                    None => {
                        let text = guide::MISSING.to_owned();
                        self.status.push(now, status::Level::Warning, text);
                    }
                }
            }
            // The open windows answer Escape themselves (the file browser first).
            Command::CloseWindow => {}
        }
    }

    /// Does what the controls asked beyond their settings: commands, and a snippet copied to
    /// the clipboard or (in the browser) downloaded as a file.
    fn take_actions(&mut self, ui: &Ui, actions: controls::ControlActions) {
        for command in actions.commands {
            self.execute(ui.ctx(), command);
        }
        let now = ui.input(|i| i.time);
        let code = |lang| {
            let s = &self.settings;
            terminator_core::snippet::snippet(s.selected(), &s.params, lang)
        };
        if let Some(lang) = actions.copy_code {
            let code = code(lang);
            ui.ctx().copy_text(code.clone());
            let text = copied_message(lang, &code);
            self.status.push(now, status::Level::Info, text);
            self.copied = Some((lang, code));
        }
        if let Some(lang) = actions.download_code {
            let name = controls::snippet_file(lang);
            match files::save(std::path::Path::new(&name), code(lang).as_bytes()) {
                Ok(()) => {
                    let text = format!("Downloaded the {} snippet as {name}", lang.label());
                    self.status.push(now, status::Level::Info, text);
                }
                Err(e) => self.status.push(now, status::Level::Error, e),
            }
        }
    }

    /// Puts a link to this view on the clipboard: the page's address with the view's fragment
    /// (see [`link`]), and says so in the status bar.
    fn copy_link(&mut self, ctx: &Context) {
        let fragment = link::fragment(&self.settings, &self.window);
        #[cfg(target_arch = "wasm32")]
        let url = format!("{}#{fragment}", crate::web::page::address());
        #[cfg(not(target_arch = "wasm32"))]
        let url = format!("#{fragment}");
        ctx.copy_text(url.clone());
        self.link_note = Some(match link::leaves_out(&self.settings) {
            Some(why) => (
                status::Level::Warning,
                format!("Copied a link to this view: {why}"),
            ),
            None => (
                status::Level::Info,
                format!("Copied a link to this view: {url}"),
            ),
        });
    }

    /// Every setting back to its default, except the user's own techniques, which are theirs
    /// to delete (in the Expression tab).
    fn reset_all(&mut self) {
        let user = std::mem::take(&mut self.settings.user);
        self.settings = Settings {
            user,
            ..Settings::default()
        };
        self.note = None;
        self.maps.note = None;
        self.meshes.note = None;
        self.export.status = None;
    }

    /// Draws the whole window. Separate from eframe so tests can drive it headless.
    pub fn ui(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        if !self.fonts_ready {
            install_fonts(&ctx);
            // Dark on every system and in every browser: the technique colours (see
            // `palette`) are chosen against a dark background, where harsh's off-white shows.
            ctx.set_theme(egui::ThemePreference::Dark);
            self.fonts_ready = true;
        }
        for command in Command::pressed(&ctx) {
            self.execute(&ctx, command);
        }
        self.maps.update(&ctx, &mut self.settings.preview);
        self.meshes.update(&ctx, &mut self.settings.preview);
        self.menu_bar(ui);
        self.tour_bar(ui);
        self.status_bar(ui);
        let cursor = self.hovered.or(self.settings.pinned_point());
        let window = ctx.content_rect().size();
        let layout = layout::Layout::for_window(window.x, window.y, ui.available_height());
        let mut sphere = self.side_panels(ui, cursor, layout.folded);
        self.metric_region = None;
        if self.settings.panels.bottom {
            let row = self.bottom_panel(ui, cursor, layout.bottom_max);
            sphere.frame = sphere.frame.or(row.frame);
        }
        self.sphere_marker = preview::marker(&sphere);
        self.refresh(&ctx);
        CentralPanel::default().show(ui, |ui| self.heatmaps_ui(ui, cursor));
        self.editor.take_dropped_files(&ctx, &mut self.settings);
        self.drop_deleted();
        self.export
            .ui(&ctx, &mut self.settings, self.meshes.asset());
        self.help.ui(&ctx);
        // What this frame set (an export's outcome, a note) shows from the next one.
        if self.watch_messages(ctx.input(|i| i.time)) {
            ctx.request_repaint();
        }
        self.typing = ctx.egui_wants_keyboard_input();
        // In the browser, the work the frame queued runs now, a slice a frame.
        let held = ctx.input(|i| i.pointer.any_down());
        if jobs::run_queued(JOB_SLICE, held) {
            ctx.request_repaint();
        }
    }

    /// A deleted user technique's textures, spheres and analysis go with it.
    fn drop_deleted(&mut self) {
        let exists =
            |id: TechniqueId| id.builtin().is_some() || self.settings.user_entry(id).is_some();
        self.heatmaps.retain(exists);
        self.previews.retain(exists);
        self.analysis.retain(exists);
    }

    /// Brings the preview's images and their analysis up to date (nothing while the *Mesh*
    /// surface waits for a mesh).
    fn update_previews(&mut self, ctx: &Context) {
        if self.mesh_waiting() {
            return;
        }
        let key = self.preview_key();
        self.previews.ensure(ctx, key.clone());
        let wanted = self.analysis_key(key);
        self.analysis.ensure(ctx, self.previews.current(), wanted);
    }

    fn heatmaps_ui(&mut self, ui: &mut Ui, cursor: Option<Point>) {
        // No lit pixels while the mesh surface waits for a mesh: the sphere's would mislead.
        let overlay = if self.mesh_waiting() {
            PixelOverlay::Off
        } else {
            self.settings.preview.overlay
        };
        let points = (overlay == PixelOverlay::Points).then(|| {
            self.previews
                .scatter(&self.settings.preview.scene())
                .to_vec()
        });
        let lit = match overlay {
            PixelOverlay::Points => points.as_deref().map(heatmap::LitPixels::Points),
            PixelOverlay::Density => self
                .analysis
                .density_texture()
                .map(heatmap::LitPixels::Density),
            PixelOverlay::Off => None,
        };
        // A hovered metric or claim first, else the tour's step.
        let region: Option<Vec<[f32; 2]>> = self
            .metric_region
            .or(self.tour.region())
            .map(|r| r.polygon());
        let mut inputs = views::ViewInputs {
            settings: &self.settings,
            window: self.window,
            heatmaps: &self.heatmaps,
            legend: &mut self.legend,
            cursor,
            marker: self.sphere_marker,
            lit,
            region: region.as_deref(),
        };
        let events = match self.settings.view {
            View::Single => self.views.single.ui(ui, &mut inputs),
            View::Figure1 => self.views.figure.ui(ui, &mut inputs),
            View::Compare => self.views.compare.ui(ui, &mut inputs),
        };
        self.hovered = events.hovered;
        if let Some(w) = events.view {
            self.window = w;
            ui.ctx().request_repaint();
        }
        if let Some(px) = events.frame_px
            && px != self.panel_px
        {
            self.panel_px = px;
            ui.ctx().request_repaint();
        }
        let (now, delay) = (
            ui.input(|i| i.time),
            ui.ctx().options(|o| o.input_options.max_double_click_delay),
        );
        self.pinning
            .apply(&events, (now, delay), &mut self.settings.pinned);
    }

    /// The tour's bar under the menu while the tour is on; Esc leaves it when no other window
    /// is open to take the key.
    fn tour_bar(&mut self, ui: &mut Ui) {
        if self.tour.step().is_none() {
            return;
        }
        let mut action = None;
        Panel::top("tour").show(ui, |ui| {
            action = self.tour.ui(ui, &self.settings, &mut self.metrics);
        });
        // Esc in a text field (the α box) ends the edit, not the tour: egui drops the focus
        // as the key arrives, so whether a field had the keyboard is last frame's.
        let other_window = self.help.shortcuts || self.help.about || self.export.open;
        if !other_window && !self.typing && Command::CloseWindow.was_pressed(ui.ctx()) {
            action = Some(tour::TourAction::Leave);
        }
        if let Some(a) = action {
            self.tour.apply(a, &mut self.settings, &mut self.window);
            ui.ctx().request_repaint();
        }
    }

    /// The side panels the settings show: the controls on the left and the preview on the
    /// right, or, in a window narrower than [`layout::FOLD_BELOW_WIDTH`], both folded into one
    /// on the left with a tab each. Brings the previews up to date after the controls are
    /// drawn and before the preview is; returns what the pointer is on in its spheres.
    fn side_panels(
        &mut self,
        ui: &mut Ui,
        cursor: Option<Point>,
        folded: bool,
    ) -> preview::SphereHover {
        let panels = self.settings.panels;
        if folded && panels.controls && panels.preview {
            let mut sphere = preview::SphereHover::default();
            let tab = panels.folded;
            if tab == layout::FoldedTab::Preview {
                self.update_previews(ui.ctx());
            }
            Panel::left("folded")
                .resizable(true)
                .default_size(300.0)
                .show(ui, |ui| {
                    ui.horizontal(|ui| {
                        for t in layout::FoldedTab::ALL {
                            ui.selectable_value(&mut self.settings.panels.folded, t, t.label());
                        }
                    });
                    ui.separator();
                    match tab {
                        layout::FoldedTab::Controls => self.controls_ui(ui, cursor),
                        layout::FoldedTab::Preview => {
                            sphere = self.preview_ui(ui, egui::RectAlign::RIGHT_START, true);
                        }
                    }
                });
            if tab == layout::FoldedTab::Controls {
                self.update_previews(ui.ctx());
            }
            return sphere;
        }
        if panels.controls {
            Panel::left("controls")
                .resizable(true)
                .default_size(300.0)
                .show(ui, |ui| self.controls_ui(ui, cursor));
        }
        self.update_previews(ui.ctx());
        let mut sphere = preview::SphereHover::default();
        if panels.preview {
            Panel::right("preview")
                .resizable(true)
                .default_size(300.0)
                .show(ui, |ui| {
                    sphere = self.preview_ui(ui, egui::RectAlign::LEFT_START, false);
                });
        }
        sphere
    }

    /// The tabs under the heatmaps, at most `max` points high; returns what the pointer is on
    /// in the sphere row.
    fn bottom_panel(
        &mut self,
        ui: &mut Ui,
        cursor: Option<Point>,
        max: f32,
    ) -> preview::SphereHover {
        let mut sphere = preview::SphereHover::default();
        let pinned = self.shows_pinned();
        // One height, the user's to drag: the tabs scroll inside it rather than resize it, so the
        // tab bar never moves on its own.
        Panel::bottom("cross-section")
            .resizable(true)
            .default_size(layout::BOTTOM_DEFAULT_HEIGHT)
            .size_range(layout::BOTTOM_MIN_HEIGHT..=max)
            .show(ui, |ui| {
                let inputs = bottom_panel::TabInputs {
                    previews: &self.previews,
                    analysis: &self.analysis,
                    metrics: &mut self.metrics,
                    editor: &mut self.editor,
                    heatmaps: &self.heatmaps,
                    cursor,
                    pinned,
                };
                let events = self.bottom.ui(ui, &mut self.settings, inputs);
                sphere = events.sphere;
                self.metric_region = events.region;
            });
        sphere
    }

    /// Whether the point the readout and the tabs show is the pinned one: one is pinned and
    /// no heatmap is hovered.
    fn shows_pinned(&self) -> bool {
        self.hovered.is_none() && self.settings.pinned.is_some()
    }

    /// The controls, with the readout under them, scrolling in their panel.
    fn controls_ui(&mut self, ui: &mut Ui, cursor: Option<Point>) {
        // Its own scroll position, apart from the preview's when they share the folded panel.
        egui::ScrollArea::vertical()
            .id_salt("controls-scroll")
            .show(ui, |ui| {
                let actions = controls::controls_ui(ui, &mut self.settings);
                self.take_actions(ui, actions);
                ui.separator();
                let pinned = self.shows_pinned();
                let span = self.window.width().min(self.window.height());
                if readout::readout_ui(ui, &self.settings, cursor, pinned, span) {
                    self.settings.pinned = None;
                }
            });
    }

    /// The preview, scrolling in its panel (with α and δ over it where `tuning`: the folded
    /// panel's tab); the hovered pixel's numbers open at `readout` of the panel. Returns what
    /// the pointer is on in its spheres.
    fn preview_ui(
        &mut self,
        ui: &mut Ui,
        readout: egui::RectAlign,
        tuning: bool,
    ) -> preview::SphereHover {
        let mut sphere = preview::SphereHover::default();
        if tuning {
            controls::tuning_ui(ui, &mut self.settings);
            ui.separator();
        }
        let room = ui.available_height();
        egui::ScrollArea::vertical()
            .id_salt("preview-scroll")
            .show(ui, |ui| {
                let inputs = preview::PanelInputs {
                    previews: &self.previews,
                    analysis: &self.analysis,
                    maps: &mut self.maps,
                    meshes: &mut self.meshes,
                    readout,
                    room,
                };
                let (hover, export) = preview::preview_panel(ui, &mut self.settings, inputs);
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
        sphere
    }

    fn menu_bar(&mut self, ui: &mut Ui) {
        let view = self.settings.view;
        let mut clicked = Vec::new();
        Panel::top("menu").show(ui, |ui| {
            egui::MenuBar::new().ui(ui, |ui| {
                ui.menu_button("File", |ui| {
                    menu_entries(
                        ui,
                        &[
                            Command::Export,
                            Command::CopyLink,
                            Command::ResetAll,
                            Command::Quit,
                        ],
                        &mut clicked,
                    );
                });
                ui.menu_button("View", |ui| {
                    for v in View::ALL {
                        if v.command().selectable_entry(ui, view == v) {
                            clicked.push(v.command());
                        }
                    }
                    ui.separator();
                    let cycle = [Command::PreviousTechnique, Command::NextTechnique];
                    menu_entries(ui, &cycle, &mut clicked);
                    ui.separator();
                    menu_entries(ui, &[Command::ResetView], &mut clicked);
                    ui.separator();
                    let panels = self.settings.panels;
                    for (c, shown) in [
                        (Command::ToggleControls, panels.controls),
                        (Command::TogglePreview, panels.preview),
                        (Command::ToggleBottom, panels.bottom),
                    ] {
                        if c.selectable_entry(ui, shown) {
                            clicked.push(c);
                        }
                    }
                });
                ui.menu_button("Help", |ui| {
                    let entries = [
                        Command::Guide,
                        Command::Tour,
                        Command::Shortcuts,
                        Command::About,
                    ];
                    menu_entries(ui, &entries, &mut clicked);
                });
            });
        });
        let ctx = ui.ctx().clone();
        for command in clicked {
            self.execute(&ctx, command);
        }
    }

    /// Logs the messages other parts keep in their own state when they change: the note about
    /// saved state, the map controls' note, the export's outcome. Whether any was new.
    fn watch_messages(&mut self, now: f64) -> bool {
        use status::{Level, Source};
        let log = &mut self.status;
        let note = self.note.as_deref().map(|n| (Level::Warning, n));
        let map = self.maps.note.as_deref().map(|n| (Level::Warning, n));
        let mesh = self.meshes.note.as_deref().map(|n| (Level::Error, n));
        let loaded = self
            .meshes
            .loaded()
            .map(|m| format!("Loaded {}", m.caption()));
        let loaded = loaded.as_deref().map(|m| (Level::Info, m));
        let export = self.export.status.as_ref().map(|r| match r {
            Ok(m) => (Level::Info, m.as_str()),
            Err(m) => (Level::Error, m.as_str()),
        });
        let link = self.link_note.as_ref().map(|(l, m)| (*l, m.as_str()));
        let f = log.watch(now, Source::Link, link);
        let a = log.watch(now, Source::Note, note);
        let b = log.watch(now, Source::MapNote, map);
        let c = log.watch(now, Source::Export, export);
        let d = log.watch(now, Source::MeshNote, mesh);
        let e = log.watch(now, Source::MeshLoaded, loaded);
        a || b || c || d || e || f
    }

    /// The bar at the foot of the window: recent messages (they fade; clicking the text shows
    /// the last few), then the cost of the last refresh, on one line that elides at the edge.
    fn status_bar(&mut self, ui: &mut Ui) {
        let now = ui.input(|i| i.time);
        self.watch_messages(now);
        let t = self.heatmaps.last;
        let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
        let grid = self.heatmap_grid();
        let view = navigation::describe(self.window);
        let mesh = self
            .meshes
            .loaded()
            .filter(|_| self.settings.preview.mesh.shown)
            .map(|m| format!("mesh {} · ", m.caption()))
            .unwrap_or_default();
        let mut tail = format!(
            "{mesh}{view} · {}×{} cells · last refresh: {} panel(s), evaluate and colour {:.2} ms, upload {:.2} ms",
            grid.width,
            grid.height,
            t.panels,
            ms(t.evaluate),
            ms(t.upload)
        );
        let busy = self.heatmaps.busy();
        if busy {
            tail.push_str(" · rendering in the background…");
        }
        Panel::bottom("status").show(ui, |ui| {
            ui.horizontal(|ui| {
                if busy {
                    ui.spinner();
                }
                self.status.ui(ui, now, &tail);
            });
        });
        if let Some(secs) = self.status.next_change(now) {
            ui.ctx()
                .request_repaint_after(std::time::Duration::from_secs_f64(secs));
        }
    }
}

/// The status message for a snippet copied to the clipboard.
fn copied_message(lang: terminator_core::snippet::Lang, code: &str) -> String {
    format!(
        "Copied the {} snippet ({} lines) to the clipboard",
        lang.label(),
        code.lines().count()
    )
}

impl eframe::App for ExplorerApp {
    fn ui(&mut self, ui: &mut Ui, _frame: &mut eframe::Frame) {
        ExplorerApp::ui(self, ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        // Mid-tour, the user's own settings, not the step's.
        let own = self.tour.saved_settings().unwrap_or(&self.settings);
        storage.set_string(STORAGE_KEY, own.to_json());
    }
}

/// One menu entry per command; the clicked ones are added to `clicked` and close the menu.
fn menu_entries(ui: &mut Ui, commands: &[Command], clicked: &mut Vec<Command>) {
    for &c in commands.iter().filter(|c| c.available()) {
        if c.menu_entry(ui) {
            clicked.push(c);
            ui.close();
        }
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
#[cfg(not(target_arch = "wasm32"))]
pub fn run_window() -> Result<(), String> {
    if !display_available() {
        return Err(
            "no display found (neither DISPLAY nor WAYLAND_DISPLAY is set); \
             use `terminator-explorer export`, `figure` or `sphere` to render without a window"
                .to_owned(),
        );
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
