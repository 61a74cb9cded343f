//! The left-hand controls: view, technique, α and δ, presets, options, quantity, colour map,
//! resolution, overlays, export and reset.

use super::commands::Command;
use super::state::{BottomTab, Settings, View};
use super::user::TechniqueId;
use egui::{ComboBox, DragValue, PointerButton, Response, RichText, Slider, Ui};
use terminator_core::techniques::Setting;
use terminator_core::{Colormap, Params, Preset, Quantity, Technique};

/// What the controls asked the app to do beyond editing settings.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ControlActions {
    /// Commands of the window's (see [`Command`]) clicked in the controls.
    pub commands: Vec<Command>,
    /// Copy the selected technique's code, in this language, to the clipboard.
    pub copy_code: Option<terminator_core::snippet::Lang>,
    /// The language whose snippet the user asked to download (in the browser).
    pub download_code: Option<terminator_core::snippet::Lang>,
}

/// The technique menus' width, points: "(c) Conty Estevez" and its arrow.
const COMBO_WIDTH: f32 = 128.0;

/// A combo box choosing one of every technique (built-ins, then user techniques).
fn technique_combo(ui: &mut Ui, label: &str, value: &mut TechniqueId, settings: &Settings) {
    let current = settings.resolve(*value);
    // One width whatever the name, so that choosing "(c) Conty Estevez" does not widen the
    // panel (and move the heatmaps).
    ComboBox::from_label(label)
        .width(COMBO_WIDTH)
        .truncate()
        .selected_text(current.panel_label())
        .show_ui(ui, |ui| {
            let renderer = settings.params.renderer;
            for id in settings.all_techniques() {
                let t = settings.resolve(id);
                // Under a renderer, what it does not ship is greyed (it keeps the paper's
                // formula).
                if t.builtin().is_some_and(|b| !renderer.ships().contains(&b)) {
                    let text =
                        RichText::new(format!("{} (not in {})", t.panel_label(), renderer.name()));
                    ui.selectable_value(value, id, text.weak())
                        .on_hover_text(format!("{}\n\nThe paper's formula.", t.tooltip()));
                } else {
                    ui.selectable_value(value, id, t.panel_label())
                        .on_hover_text(t.tooltip());
                }
            }
        })
        .response
        .on_hover_text(current.tooltip());
}

/// Degrees a point of drag moves the fine degree box (a tenth of it with Shift), and a press
/// of ↑ or ↓ while it edits.
pub const FINE_DEGREES_PER_POINT: f64 = 0.01;

/// An angle slider in radians (double-click resets it), and under it the same angle in
/// degrees in a box that tunes it finely: 0.01° a point of drag, 0.001° with Shift, 0.01° a
/// press of ↑ or ↓ while it edits, or typed.
fn angle_slider(ui: &mut Ui, value: &mut f32, default: f32, label: &str, hint: &str) {
    ui.horizontal(|ui| {
        let r = ui
            .add(
                Slider::new(value, Settings::ANGLE_RANGE)
                    .text(label)
                    // Display-only rounding: `max_decimals` would round the stored value too,
                    // and the presets' exact arcsines must survive.
                    .custom_formatter(|v, _| format!("{v:.4} rad"))
                    .custom_parser(|s| s.trim().trim_end_matches("rad").trim().parse().ok())
                    .clamping(egui::SliderClamping::Always),
            )
            .on_hover_text(format!("{hint}\nDouble-click to reset to {default} rad."));
        if reset_requested(ui, &r) {
            *value = default;
        }
    });
    ui.horizontal(|ui| {
        ui.label(RichText::new("=").weak());
        let max = f64::from(*Settings::ANGLE_RANGE.end()).to_degrees();
        let mut degrees = f64::from(*value).to_degrees();
        let name = format!("{label} in degrees");
        let r = ui
            .add(
                DragValue::new(&mut degrees)
                    .speed(FINE_DEGREES_PER_POINT)
                    .range(0.0..=max)
                    // Three decimals shown and kept: egui rounds a step to the decimals it
                    // shows, and with two a press of ↑ from 3.355° went to 3.37°.
                    .fixed_decimals(3)
                    .suffix("°"),
            )
            .on_hover_text(format!(
                "{label} in degrees, to tune finely: drag {FINE_DEGREES_PER_POINT}° a point \
                 (Shift: {}°), ↑ or ↓ {FINE_DEGREES_PER_POINT}° a press once clicked, or \
                 type a value",
                FINE_DEGREES_PER_POINT / 10.0
            ));
        r.widget_info(|| {
            let mut info = egui::WidgetInfo::drag_value(true, degrees);
            info.label = Some(name.clone());
            info
        });
        if r.changed() {
            *value = (degrees.to_radians() as f32)
                .clamp(*Settings::ANGLE_RANGE.start(), *Settings::ANGLE_RANGE.end());
        }
    });
}

/// Whether a slider was double-clicked, to reset it: on its rail (which senses drags only,
/// so its response never reports clicks) or on its number box. The box's first click began an
/// edit; the reset ends it, so that the box shows the default and not the stale text.
fn reset_requested(ui: &Ui, r: &Response) -> bool {
    let double = r.double_clicked()
        || (r.hovered() && ui.input(|i| i.pointer.button_double_clicked(PointerButton::Primary)));
    if double {
        // While the box edits, the slider's response carries the box's id.
        ui.memory_mut(|m| m.surrender_focus(r.id));
    }
    double
}

/// Draws the controls and applies edits to `settings`.
pub fn controls_ui(ui: &mut Ui, settings: &mut Settings) -> ControlActions {
    view_and_technique(ui, settings);
    ui.separator();
    parameters(ui, settings);
    ui.separator();
    display(ui, settings);
    ui.separator();
    overlays(ui, settings);
    ui.separator();
    actions(ui, settings)
}

/// The heading, the view and the technique (and B in the Compare view).
fn view_and_technique(ui: &mut Ui, settings: &mut Settings) {
    ui.heading("Shadow terminator");
    ui.add_space(4.0);

    ui.horizontal(|ui| {
        ui.label("View");
        for view in View::ALL {
            let c = view.command();
            ui.selectable_value(&mut settings.view, view, c.label())
                .on_hover_text(c.hover_text(ui.ctx()));
        }
    });

    let mut technique = settings.technique;
    ui.horizontal(|ui| {
        technique_combo(ui, "Technique", &mut technique, settings);
        if ui
            .small_button("✏ Write your own")
            .on_hover_text("A technique of your own, as an expression: opens the Expression tab")
            .clicked()
        {
            if settings.user.is_empty() {
                let _ = settings.add_user(Default::default());
                technique = settings.technique;
            }
            settings.bottom_tab = BottomTab::Expression;
        }
    });
    settings.technique = technique;
    if settings.view == View::Compare {
        let mut b = settings.compare_with;
        technique_combo(ui, "against (B)", &mut b, settings);
        settings.compare_with = b;
    }
}

/// A shared parameter's label, and its help with the techniques that read it, in the words of
/// the technique that introduces it.
fn option(setting: Setting) -> (String, String) {
    let (_, text) = Technique::option_text(setting);
    let readers = Technique::readers(setting);
    (
        text.label.to_owned(),
        format!("{} Read by {readers}.", text.help),
    )
}

/// What an artist tunes by eye: α and δ (with their degree boxes) and the user technique's own
/// values. The folded panel's Preview tab shows them too, over the sphere and its changed
/// pixels, so that a narrow window still has the slider and the number on one screen.
pub fn tuning_ui(ui: &mut Ui, settings: &mut Settings) {
    let uses = settings.selected().uses();
    let d = Params::default();
    ui.add_enabled_ui(uses.alpha_delta || settings.view == View::Figure1, |ui| {
        let (alpha, delta) = (option(Setting::Alpha), option(Setting::Delta));
        angle_slider(ui, &mut settings.params.alpha, d.alpha, &alpha.0, &alpha.1);
        angle_slider(ui, &mut settings.params.delta, d.delta, &delta.0, &delta.1);
    });
    let selected = settings.technique;
    super::user_panel::value_sliders(ui, settings, selected);
}

/// α, δ, the user technique's own values, presets and the published options.
fn parameters(ui: &mut Ui, settings: &mut Settings) {
    tuning_ui(ui, settings);
    let uses = settings.selected().uses();
    ui.horizontal_wrapped(|ui| {
        ui.label("Preset");
        for preset in Preset::ALL {
            let active = preset.matches(&settings.params);
            let name = match preset {
                Preset::Paper => "Paper",
                Preset::MoonRay => "MoonRay (ISPC)",
                Preset::MoonRayScalar => "MoonRay (C++)",
                Preset::Eq3 => "Eq. 3",
            };
            if ui
                .selectable_label(active, name)
                .on_hover_text(preset.label())
                .clicked()
            {
                settings.params = settings.params.with_preset(preset);
            }
        }
    });
    renderer_menu(ui, settings);
    // Under a renderer profile the shipped code fixes its own options.
    let paper = settings.params.renderer == terminator_core::renderer::Renderer::Paper;
    let fixed = "The renderer's code fixes this: it applies under the paper's framework only.";
    let (label, help) = option(Setting::Smoothing);
    ui.add_enabled(
        paper,
        egui::Checkbox::new(&mut settings.params.smoothing, label),
    )
    .on_hover_text(help)
    .on_disabled_hover_text(fixed);
    let (label, help) = option(Setting::Offset);
    let r = ui
        .add_enabled(
            uses.offset || settings.view != View::Single,
            Slider::new(&mut settings.params.offset, 0.0..=1.0).text(label),
        )
        .on_hover_text(format!(
            "{help}\nDouble-click to reset to {}.",
            Params::DEFAULT_OFFSET
        ));
    if reset_requested(ui, &r) {
        settings.params.offset = Params::DEFAULT_OFFSET;
    }
    let (label, help) = option(Setting::ClampAlpha2);
    ui.add_enabled(
        paper,
        egui::Checkbox::new(&mut settings.params.clamp_alpha2, label),
    )
    .on_hover_text(help)
    .on_disabled_hover_text(fixed);
}

/// Quantity, colour map, grid resolution and the extra panels.
fn display(ui: &mut Ui, settings: &mut Settings) {
    ui.horizontal(|ui| {
        ui.label("Quantity");
        for q in Quantity::ALL {
            ui.radio_value(&mut settings.quantity, q, q.label());
        }
    });
    ComboBox::from_label("Colour map")
        .selected_text(settings.colormap.name())
        .show_ui(ui, |ui| {
            for c in Colormap::ALL {
                ui.selectable_value(&mut settings.colormap, c, c.name());
            }
        });
    let r = ui
        .add(
            Slider::new(&mut settings.resolution, Settings::RESOLUTION_RANGE)
                .text("export grid")
                .logarithmic(true)
                .clamping(egui::SliderClamping::Always),
        )
        .on_hover_text(
            "Cells per side of an exported heatmap or figure panel, over the whole square. On \
             screen, heatmaps are evaluated at the screen's pixels over the window in view. \
             Double-click to reset to 512.",
        );
    if reset_requested(ui, &r) {
        settings.resolution = Settings::DEFAULT_RESOLUTION;
    }

    ui.checkbox(&mut settings.true_angle, "True angles")
        .on_hover_text(
            "x and y to one scale: the whole square is twice as tall as wide. Off: square \
             panels, as in the talk's Figure 1.",
        );

    let extras: Vec<Technique> = Technique::extras().collect();
    let last = extras.last().map_or('e', |t| t.figure_letter());
    let names: Vec<String> = extras.iter().map(|t| t.panel_label()).collect();
    ui.checkbox(
        &mut settings.extras,
        format!("Other shipped techniques as (f)–({last})"),
    )
    .on_hover_text(format!(
        "In the Figure 1 view and the sphere row: {} after (e).",
        names.join(", ")
    ));
}

/// The overlays on the heatmaps.
fn overlays(ui: &mut Ui, settings: &mut Settings) {
    ui.label("Overlays");
    ui.checkbox(
        &mut settings.overlays.horizon,
        "Geometric horizon x + y = π/2",
    );
    ui.checkbox(
        &mut settings.overlays.full_curve,
        "DreamWorks: where G reaches 1",
    );
    ui.checkbox(&mut settings.overlays.cursor, "Cursor cross");
}

/// The name a downloaded snippet gets: `shadow_terminator.glsl`.
pub fn snippet_file(lang: terminator_core::snippet::Lang) -> String {
    format!("shadow_terminator.{}", lang.extension())
}

/// Export, reset and copy-code buttons.
fn actions(ui: &mut Ui, settings: &Settings) -> ControlActions {
    let mut actions = ControlActions::default();
    ui.horizontal(|ui| {
        if Command::Export.button(ui) {
            actions.commands.push(Command::Export);
        }
        if Command::ResetAll.button(ui) {
            actions.commands.push(Command::ResetAll);
        }
        let t = settings.selected();
        // What the snippet bakes in, said before it is copied.
        let baked = match terminator_core::snippet::baked_in(&t, &settings.params) {
            Some(b) => format!("{}, baked in: {b}", t.panel_label()),
            None => format!("{}: it reads no parameter", t.panel_label()),
        };
        ui.menu_button("Copy code", |ui| {
            ui.label(RichText::new(&baked).weak());
            ui.separator();
            for lang in terminator_core::snippet::Lang::ALL {
                if ui
                    .button(lang.label())
                    .on_hover_text("shadow_terminator(ng, ns, wi) with these parameters")
                    .clicked()
                {
                    actions.copy_code = Some(lang);
                    ui.close();
                }
            }
            // In the browser a snippet can also be a file: a download.
            if cfg!(target_arch = "wasm32") {
                ui.separator();
                ui.label("Download as a file");
                for lang in terminator_core::snippet::Lang::ALL {
                    let name = snippet_file(lang);
                    if ui.button(&name).clicked() {
                        actions.download_code = Some(lang);
                        ui.close();
                    }
                }
            }
        })
        .response
        .on_hover_text(format!(
            "A self-contained shadow_terminator(ng, ns, wi): {baked}"
        ));
    });
    actions
}

/// Whose numbers the techniques give: the paper's framework, or a renderer's shipped code
/// ([`terminator_core::renderer`]). A technique the renderer does not ship keeps the paper's
/// formula, and the menu says which those are.
fn renderer_menu(ui: &mut Ui, settings: &mut Settings) {
    use terminator_core::renderer::Renderer;
    ui.horizontal(|ui| {
        let current = settings.params.renderer;
        ComboBox::from_id_salt("renderer")
            .selected_text(current.name())
            .show_ui(ui, |ui| {
                for r in Renderer::ALL {
                    ui.selectable_value(&mut settings.params.renderer, r, r.name())
                        .on_hover_text(r.source());
                }
            });
        ui.label("Renderer");
    });
    let r = settings.params.renderer;
    if r != Renderer::Paper {
        let ships: Vec<&str> = r.ships().iter().map(|t| t.name()).collect();
        ui.label(
            RichText::new(format!(
                "As {} ships it ({}): {}, its constants built in (α and δ move user \
                 techniques only). Other techniques keep the paper's formula.",
                r.name(),
                r.source(),
                ships.join(", ")
            ))
            .weak()
            .small(),
        );
    }
}
