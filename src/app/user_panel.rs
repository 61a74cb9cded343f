//! The Expression tab: write a technique of your own and see it next to the shipped ones.
//!
//! The editor always edits the selected technique (picking a user technique here selects it).
//! Every keystroke recompiles the draft; a draft that does not compile shows its error, with a
//! caret under the position, beside the editor, while the heatmaps, spheres and exports keep
//! the last version that compiled. Each declared parameter gets a slider, here and under α and
//! δ in the controls. Technique files (TOML) load by typed path or by dropping them on the
//! window, and save back the same way.

use super::files::Picker;
use super::opened::Opened;
use super::state::Settings;
use super::textures::{Heatmaps, Key};
use super::user::{TechniqueId, UserSource};
use egui::{Color32, Context, DragValue, RichText, Slider, TextEdit, Ui};
use std::path::Path;
use terminator_core::expr::program::{Program, VARIABLES};
use terminator_core::expr::{Clamped, ParamDecl, UserTechnique};
use terminator_core::read::MAX_TECHNIQUE_FILE;

/// The functions of the expression language, for the reference line.
const FUNCTIONS: &str = "sin cos tan asin acos atan sqrt exp ln abs min max pow clamp(v, lo, hi) \
    lerp(a, b, t) smoothstep(e0, e1, v) step(edge, v)";

/// The editor's own state: the technique-file path and what the last load or save did.
pub struct Editor {
    /// The path typed for loading or saving a technique file.
    pub path: String,
    /// The outcome of the last load or save.
    pub status: Option<Result<String, String>>,
    /// The last count evaluated here, behind the key it was evaluated for.
    clamped: Option<(Key, Clamped)>,
    /// The browser's file picker, once opened.
    picker: Option<Picker>,
}

impl Default for Editor {
    fn default() -> Self {
        Self {
            path: "technique.toml".to_owned(),
            status: None,
            clamped: None,
            picker: None,
        }
    }
}

/// One slider per declared parameter of a user technique (nothing for a built-in);
/// double-click one to reset it to its default.
pub fn value_sliders(ui: &mut Ui, settings: &mut Settings, id: TechniqueId) {
    let Some(entry) = settings.user_entry_mut(id) else {
        return;
    };
    let Some(t) = entry.compiled.clone() else {
        return;
    };
    for (k, p) in t.params.iter().enumerate() {
        let Some(v) = entry.values.get_mut(k) else {
            continue;
        };
        let r = ui
            .add(
                Slider::new(v, p.min..=p.max)
                    .text(&p.name)
                    .clamping(egui::SliderClamping::Always),
            )
            .on_hover_text(format!(
                "A parameter of {}: {} to {}. Double-click to reset to {}.",
                t.name, p.min, p.max, p.default
            ));
        if r.double_clicked() {
            *v = p.default;
        }
    }
}

impl Editor {
    /// Loads a technique file as a new user technique and selects it.
    pub fn load(&mut self, settings: &mut Settings, path: &Path) {
        self.open(settings, &Opened::Path(path.to_path_buf()));
    }

    /// Loads a technique file the user opened (a path, or the browser's bytes) as a new user
    /// technique and selects it.
    pub fn open(&mut self, settings: &mut Settings, file: &Opened) {
        let path = file.path();
        let read = match file {
            Opened::Path(path) => UserTechnique::load(path),
            Opened::Bytes { name, bytes } => match std::str::from_utf8(bytes) {
                Ok(text) => UserTechnique::from_toml(text, name),
                Err(_) => Err(terminator_core::Error::TechniqueFile {
                    path: name.clone(),
                    message: "not UTF-8 text".to_owned(),
                }),
            },
        };
        let result = read
            .map_err(|e| e.to_string())
            .and_then(|t| settings.add_user(UserSource::of(&t)).map(|_| t.name))
            .map(|name| format!("Loaded {name} from {}", path.display()));
        self.status = Some(result);
    }

    /// Saves the selected user technique's good version as a technique file (atomically).
    pub fn save(&mut self, settings: &Settings, path: &Path) {
        let result = match settings.user_entry(settings.technique) {
            None => Err("select a user technique to save".to_owned()),
            Some(entry) => match &entry.compiled {
                None => Err(format!("{} has no version that compiles", entry.draft.name)),
                Some(t) => {
                    let text = t.to_toml();
                    super::files::save(path, text.as_bytes())
                        .map(|()| format!("Saved {} to {}", t.name, path.display()))
                }
            },
        };
        self.status = Some(result);
    }

    /// The picker of technique files (the browser's), which also takes drops.
    fn picker(&mut self) -> &mut Picker {
        self.picker
            .get_or_insert_with(|| Picker::new("Technique files", &["toml"], MAX_TECHNIQUE_FILE))
    }

    /// Loads any technique files dropped on the window (images are maps, which
    /// [`super::map_panel::MapPanel::update`] takes).
    pub fn take_dropped_files(&mut self, ctx: &Context, settings: &mut Settings) {
        let technique = |p: &Path| {
            let other = super::map_panel::is_map_file(p) || super::mesh_panel::is_mesh_file(p);
            !p.as_os_str().is_empty() && !other
        };
        for arrived in self.picker().update(ctx, technique) {
            match arrived.file {
                Ok(file) => {
                    self.open(settings, &file);
                    settings.bottom_tab = super::state::BottomTab::Expression;
                }
                Err(message) => self.status = Some(Err(message)),
            }
        }
    }

    /// The clamped cells of the selected technique and the grid they were counted on: its
    /// heatmap's when that is of the current technique and values (the window in view, at the
    /// screen's pixels), else the export grid's, evaluated once per change.
    fn clamped(&mut self, settings: &Settings, heatmaps: &Heatmaps) -> (Clamped, usize) {
        let s = settings;
        let key = Key::new(s.selected(), s.params, s.quantity, s.colormap, s.resolution);
        let current = |h: &&super::textures::Heatmap| {
            (&h.key.technique, &h.key.params, h.key.quantity)
                == (&key.technique, &key.params, key.quantity)
        };
        if let Some(h) = heatmaps.get(s.technique).filter(current) {
            return (h.clamped, h.key.size().cells());
        }
        let cells = key.size().cells();
        match &self.clamped {
            Some((k, c)) if *k == key => (*c, cells),
            _ => {
                let c = key.technique.clamped_cells(key.size(), &key.params);
                self.clamped = Some((key, c));
                (c, cells)
            }
        }
    }

    /// Draws the tab.
    pub fn ui(&mut self, ui: &mut Ui, settings: &mut Settings, heatmaps: &Heatmaps) {
        self.toolbar(ui, settings);
        let id = settings.technique;
        if settings.user_entry(id).is_none() {
            ui.add_space(6.0);
            ui.label(
                "Write a shadow-terminator fix of your own as an expression and see it beside \
                 the shipped ones: heatmap, Figure 1 panel, cross-section, spheres, metrics, \
                 export and code. Press New, pick one of yours above, or drop a .toml technique \
                 file on the window.",
            );
            reference(ui);
            return;
        }
        let clamped = self.clamped(settings, heatmaps);
        ui.columns(2, |cols| {
            let changed = expression_column(&mut cols[0], settings, id, clamped);
            let changed = params_column(&mut cols[1], settings, id) || changed;
            if changed && let Some(entry) = settings.user_entry_mut(id) {
                entry.edited();
            }
        });
    }

    fn toolbar(&mut self, ui: &mut Ui, settings: &mut Settings) {
        ui.horizontal(|ui| {
            let current = settings
                .user_entry(settings.technique)
                .map(|e| e.good.name.clone());
            egui::ComboBox::from_id_salt("user-techniques")
                .selected_text(current.unwrap_or_else(|| "your techniques…".to_owned()))
                .show_ui(ui, |ui| {
                    let ids: Vec<(TechniqueId, String)> = settings
                        .user
                        .iter()
                        .map(|e| (TechniqueId::User { user: e.id }, e.good.name.clone()))
                        .collect();
                    for (id, name) in ids {
                        ui.selectable_value(&mut settings.technique, id, name);
                    }
                });
            if ui
                .button("New")
                .on_hover_text("A new technique, starting from the talk's Eq. 3")
                .clicked()
            {
                let _ = settings.add_user(UserSource::default());
            }
            let selected = settings.technique;
            if let Some(entry) = settings.user_entry(selected) {
                let copy = entry.good.clone();
                if ui.button("Duplicate").clicked() {
                    let _ = settings.add_user(UserSource {
                        name: format!("{} copy", copy.name),
                        ..copy
                    });
                }
                if ui.button("Delete").clicked() {
                    settings.remove_user(selected);
                }
            }
            ui.separator();
            ui.add(
                TextEdit::singleline(&mut self.path)
                    .desired_width(180.0)
                    .hint_text("file.toml"),
            )
            .on_hover_text("A technique file: name, expr, description and [[param]] tables");
            let path = std::path::PathBuf::from(self.path.trim());
            if cfg!(target_arch = "wasm32") {
                // The browser reads no typed path: its file picker opens the file.
                if ui.button("Open…").clicked() {
                    self.picker().open(ui.ctx(), "Open a technique file", None);
                }
            } else if ui.button("Load").clicked() {
                self.load(settings, &path);
            }
            if ui
                .add_enabled(
                    settings.user_entry(selected).is_some(),
                    egui::Button::new("Save"),
                )
                .clicked()
            {
                self.save(settings, &path);
            }
            match &self.status {
                Some(Ok(m)) => {
                    ui.label(RichText::new(m).weak());
                }
                Some(Err(m)) => {
                    ui.colored_label(ui.visuals().error_fg_color, m);
                }
                None => {}
            }
        });
    }
}

/// Name, expression, the error or the all-clear, and the clamped-cell count. Returns whether
/// the draft changed.
fn expression_column(
    ui: &mut Ui,
    settings: &mut Settings,
    id: TechniqueId,
    (clamped, cells): (Clamped, usize),
) -> bool {
    let Some(entry) = settings.user_entry_mut(id) else {
        return false;
    };
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label("Name");
        changed |= ui
            .add(TextEdit::singleline(&mut entry.draft.name).desired_width(f32::INFINITY))
            .changed();
    });
    ui.label("G =");
    let r = ui.add(
        TextEdit::multiline(&mut entry.draft.expr)
            .code_editor()
            .desired_rows(2)
            .desired_width(f32::INFINITY)
            .id_salt("user-expression"),
    );
    changed |= r.changed();
    match &entry.error {
        Some(error) => {
            let red = ui.visuals().error_fg_color;
            // A caret under the position when the expression itself is at fault.
            let names: Vec<String> = entry.draft.params.iter().map(|p| p.name.clone()).collect();
            if let Err(e) = Program::compile(&entry.draft.expr, &names) {
                let (excerpt, caret) = caret_excerpt(&entry.draft.expr, e.pos, 36);
                // One block, not wrapped, so the caret stays under its character (the excerpt is
                // short enough for the column).
                let text = RichText::new(format!("{excerpt}\n{caret}"))
                    .monospace()
                    .color(red);
                ui.add(egui::Label::new(text).wrap_mode(egui::TextWrapMode::Extend));
            }
            ui.colored_label(red, format!("✖ {error}"));
            ui.label(
                RichText::new(format!(
                    "Showing the last version that compiled: G = {}",
                    entry.good.expr
                ))
                .weak(),
            );
        }
        None => {
            ui.colored_label(
                Color32::from_rgb(110, 200, 120),
                "✔ compiles; shown everywhere",
            );
        }
    }
    let text = if clamped.total() == 0 {
        "No cell clamped: every value came out in [0, 1].".to_owned()
    } else {
        format!(
            "{} of {cells} cells clamped into [0, 1]: {} NaN or infinite, {} outside [0, 1].",
            clamped.total(),
            clamped.non_finite,
            clamped.out_of_range
        )
    };
    let color = if clamped.total() == 0 {
        ui.visuals().weak_text_color()
    } else {
        ui.visuals().warn_fg_color
    };
    ui.colored_label(color, text)
        .on_hover_text("Counted on the heatmap's grid before the values are clamped (NaN to 0).");
    ui.horizontal(|ui| {
        ui.label("Description");
        changed |= ui
            .add(TextEdit::singleline(&mut entry.draft.description).desired_width(f32::INFINITY))
            .changed();
    });
    reference(ui);
    changed
}

/// The declared parameters: name, range and default, each with its value slider. Returns
/// whether the declarations changed.
fn params_column(ui: &mut Ui, settings: &mut Settings, id: TechniqueId) -> bool {
    let mut changed = false;
    ui.label(RichText::new("Parameters").strong())
        .on_hover_text("Each declared name can be used in the expression and gets a slider.");
    if let Some(entry) = settings.user_entry_mut(id) {
        let mut remove = None;
        egui::Grid::new("user-params")
            .num_columns(5)
            .show(ui, |ui| {
                ui.label("name");
                ui.label("min");
                ui.label("max");
                ui.label("default");
                ui.end_row();
                for (k, p) in entry.draft.params.iter_mut().enumerate() {
                    changed |= ui
                        .add(TextEdit::singleline(&mut p.name).desired_width(70.0))
                        .changed();
                    changed |= ui.add(DragValue::new(&mut p.min).speed(0.01)).changed();
                    changed |= ui.add(DragValue::new(&mut p.max).speed(0.01)).changed();
                    changed |= ui.add(DragValue::new(&mut p.default).speed(0.01)).changed();
                    if ui.small_button("✖").on_hover_text("Remove").clicked() {
                        remove = Some(k);
                    }
                    ui.end_row();
                }
            });
        if let Some(k) = remove {
            entry.draft.params.remove(k);
            changed = true;
        }
        if ui.button("+ Parameter").clicked() {
            let taken = |n: &str| entry.draft.params.iter().any(|p| p.name == n);
            let name = ["k", "a", "b", "c", "m", "n"]
                .into_iter()
                .find(|n| !taken(n))
                .map_or_else(|| format!("p{}", entry.draft.params.len()), str::to_owned);
            entry.draft.params.push(ParamDecl {
                name,
                min: 0.0,
                max: 1.0,
                default: 0.5,
            });
            changed = true;
        }
    }
    ui.separator();
    value_sliders(ui, settings, id);
    changed
}

/// At most `width` characters of the expression around character `pos` (newlines as spaces,
/// "…" where cut) and a line with a caret under `pos`.
pub fn caret_excerpt(expr: &str, pos: usize, width: usize) -> (String, String) {
    let chars: Vec<char> = expr
        .chars()
        .map(|c| if c.is_whitespace() { ' ' } else { c })
        .collect();
    let pos = pos.min(chars.len());
    let start = pos.saturating_sub(width.saturating_sub(8));
    let end = (start + width).min(chars.len());
    let mut excerpt: String = chars[start..end].iter().collect();
    let mut caret_at = pos - start;
    if start > 0 {
        excerpt.insert(0, '…');
        caret_at += 1;
    }
    if end < chars.len() {
        excerpt.push('…');
    }
    (excerpt, format!("{}^", " ".repeat(caret_at)))
}

/// The variables and functions, for reference: a row a variable, its name as typed beside
/// what it is, at the size of the text around it (folded away once read; egui keeps it so).
fn reference(ui: &mut Ui) {
    egui::CollapsingHeader::new("Variables and functions")
        .id_salt("expression-reference")
        .default_open(true)
        .show(ui, |ui| {
            egui::Grid::new("expression-variables")
                .num_columns(2)
                .striped(true)
                .show(ui, |ui| {
                    for (name, what) in VARIABLES.iter().chain(&[("pi", "π")]) {
                        ui.label(RichText::new(*name).monospace());
                        ui.label(*what);
                        ui.end_row();
                    }
                });
            ui.label(RichText::new(FUNCTIONS).monospace());
            ui.label(RichText::new("Results outside [0, 1] are clamped (NaN to 0).").weak());
        });
}

#[cfg(test)]
mod tests {
    use super::caret_excerpt;

    #[test]
    fn the_caret_sits_under_the_position() {
        assert_eq!(
            caret_excerpt("ng_wi +", 7, 36),
            ("ng_wi +".to_owned(), "       ^".to_owned())
        );
        let long = "a".repeat(50) + " + )";
        let (excerpt, caret) = caret_excerpt(&long, 53, 20);
        let under: char = excerpt.chars().nth(caret.len() - 1).unwrap();
        assert_eq!(under, ')');
        assert!(excerpt.starts_with('…'));
        // Past the end (an expression that stops too soon) and multi-byte text stay in bounds.
        let (e, c) = caret_excerpt("∠ +\n", 99, 36);
        assert_eq!(c.chars().count(), e.chars().count() + 1);
    }
}
