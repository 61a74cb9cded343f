//! The left-hand controls: view, technique, α and δ, presets, options, quantity, colour map,
//! resolution, overlays, export and reset.

use super::state::{BottomTab, Settings, View};
use super::user::TechniqueId;
use egui::{ComboBox, RichText, Slider, Ui};
use terminator_core::{Colormap, Params, Preset, Quantity, Technique, TechniqueRef};

/// What the controls asked the app to do beyond editing settings.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ControlActions {
    /// Open the export dialog.
    pub export: bool,
    /// Restore every setting to its default.
    pub reset_all: bool,
    /// Copy the selected technique's code, in this language, to the clipboard.
    pub copy_code: Option<terminator_core::snippet::Lang>,
}

/// The hover text of any technique: a built-in's (see [`builtin_tooltip`]), or a user
/// technique's name, expression and description.
pub fn technique_tooltip(t: &TechniqueRef) -> String {
    match t {
        TechniqueRef::Builtin(t) => builtin_tooltip(*t),
        TechniqueRef::User(u) => {
            let t = &u.technique;
            let mut text = format!("{} (user-defined)\nG = {}", t.name, t.expr);
            if !t.description.is_empty() {
                text += &format!("\n{}", t.description);
            }
            if !t.params.is_empty() {
                text += &format!("\n{}", u.values_summary());
            }
            text + "\nEdit it in the Expression tab."
        }
    }
}

/// A combo box choosing one of every technique (built-ins, then user techniques).
fn technique_combo(ui: &mut Ui, label: &str, value: &mut TechniqueId, settings: &Settings) {
    let current = settings.resolve(*value);
    ComboBox::from_label(label)
        .selected_text(current.name())
        .show_ui(ui, |ui| {
            for id in settings.all_techniques() {
                let t = settings.resolve(id);
                ui.selectable_value(value, id, t.name())
                    .on_hover_text(technique_tooltip(&t));
            }
        })
        .response
        .on_hover_text(technique_tooltip(&current));
}

/// The hover text of a built-in technique: formula, citation and MoonRay name.
pub fn builtin_tooltip(t: Technique) -> String {
    let moonray = t
        .moonray_name()
        .map(|m| format!("\nMoonRay: shadow_terminator_fix = {m}"))
        .unwrap_or_default();
    let lesson = match t {
        Technique::ShadingOffset => {
            "\nIt ignores x — how far the bump leans — entirely: smooth and bumped surfaces darken alike."
        }
        Technique::EstevezSmooth => {
            "\nOn a tessellated surface without a bump map it does nothing: see the Low-poly preview."
        }
        _ => "",
    };
    format!(
        "{}\n{}\n{}{}{}",
        t.name(),
        t.formula(),
        t.citation(),
        moonray,
        lesson
    )
}

/// An angle slider in radians with its value in degrees beside it; double-click resets it.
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
        if r.double_clicked() {
            *value = default;
        }
    });
    ui.label(RichText::new(format!("= {:.2}°", value.to_degrees())).weak());
}

/// Draws the controls and applies edits to `settings`.
pub fn controls_ui(ui: &mut Ui, settings: &mut Settings) -> ControlActions {
    let mut actions = ControlActions::default();
    ui.heading("Shadow terminator");
    ui.add_space(4.0);

    ui.horizontal(|ui| {
        ui.label("View");
        for (view, label) in View::ALL {
            ui.selectable_value(&mut settings.view, view, label);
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

    ui.separator();
    let uses = settings.selected().uses();
    let d = Params::default();
    ui.add_enabled_ui(uses.alpha_delta || settings.view == View::Figure1, |ui| {
        angle_slider(
            ui,
            &mut settings.params.alpha,
            d.alpha,
            "α",
            "Softening width at x = 0 (DreamWorks).",
        );
        angle_slider(
            ui,
            &mut settings.params.delta,
            d.delta,
            "δ",
            "Lerp threshold: the width grows to α + δ as x → π/2.",
        );
    });
    let selected = settings.technique;
    super::user_panel::value_sliders(ui, settings, selected);
    ui.horizontal_wrapped(|ui| {
        ui.label("Preset");
        for preset in Preset::ALL {
            let active = preset.matches(&settings.params);
            let name = match preset {
                Preset::Paper => "Paper",
                Preset::MoonRay => "MoonRay shipped",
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
    ui.checkbox(&mut settings.params.smoothing, "Chiang smoothing")
        .on_hover_text("−g³ + g² + g, as published (chiang, sine). Off: the talk's Eq. 1.");
    let r = ui
        .add_enabled(
            uses.offset || settings.view != View::Single,
            Slider::new(&mut settings.params.offset, 0.0..=1.0).text("shading offset s"),
        )
        .on_hover_text("appleseed / Cycles: the cosine becomes cos(f θ), f = 1 / (1 − 0.5 s). Double-click to reset to 0.5.");
    if r.double_clicked() {
        settings.params.offset = Params::DEFAULT_OFFSET;
    }
    ui.checkbox(&mut settings.params.clamp_alpha2, "Estevez α² clamp")
        .on_hover_text(
            "Clamp α² = tan²x / 8 to [0, 1], as in Ray Tracing Gems. Off: the talk's Eq. 2.",
        );

    ui.separator();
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
                .text("grid")
                .logarithmic(true)
                .clamping(egui::SliderClamping::Always),
        )
        .on_hover_text("Cells per side of each heatmap. Double-click to reset to 512.");
    if r.double_clicked() {
        settings.resolution = Settings::DEFAULT_RESOLUTION;
    }

    ui.checkbox(&mut settings.extras, "Other shipped techniques as (f)–(i)")
        .on_hover_text("In the Figure 1 view and the sphere row: sine, schussler, shading-offset, estevez-smooth after (e).");
    ui.separator();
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
    if settings.pinned.is_some() && ui.button("Unpin point").clicked() {
        settings.pinned = None;
    }

    ui.separator();
    ui.horizontal(|ui| {
        if ui.button("Export…").on_hover_text("Ctrl+E").clicked() {
            actions.export = true;
        }
        if ui.button("Reset all").clicked() {
            actions.reset_all = true;
        }
        ui.menu_button("Copy code", |ui| {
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
        })
        .response
        .on_hover_text("A self-contained shadow_terminator(ng, ns, wi) for the selected technique");
    });
    actions
}
