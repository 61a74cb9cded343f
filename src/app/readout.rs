//! The hover readout: the point in radians and degrees and every technique's value there (under
//! a renderer profile, the paper's value beside the renderer's where they differ).

use super::palette::technique_color;
use super::state::Settings;
use super::ticks::rad_deg_within;
use egui::{Grid, RichText, Ui};
use terminator_core::renderer::Renderer;
use terminator_core::{Params, Point};

/// Draws the readout for `at`, or a hint when there is no point; its angles carry the digits
/// the window in view needs (`span`, radians, its narrower side). With a point pinned, its
/// title row offers to unpin it (on that row, so pinning moves nothing): returns whether that
/// was clicked.
pub fn readout_ui(
    ui: &mut Ui,
    settings: &Settings,
    at: Option<Point>,
    pinned: bool,
    span: f64,
) -> bool {
    let rad_deg = |v: f32| rad_deg_within(v, span);
    let mut unpin = false;
    ui.horizontal(|ui| {
        let title = if pinned {
            "Pinned point"
        } else {
            "Under the cursor"
        };
        ui.label(RichText::new(title).strong());
        if settings.pinned.is_some() {
            unpin = ui.small_button("Unpin point").clicked();
        }
    });
    let Some(p) = at else {
        ui.label(RichText::new("Hover a heatmap; click to pin a point.").weak());
        return unpin;
    };
    Grid::new("readout")
        .num_columns(2)
        .striped(true)
        .show(ui, |ui| {
            ui.label("x");
            ui.label(rad_deg(p.x));
            ui.end_row();
            ui.label("y");
            ui.label(rad_deg(p.y));
            ui.end_row();
            ui.label("x + y");
            ui.label(rad_deg(p.x + p.y));
            ui.end_row();
            let params = &settings.params;
            let paper = Params {
                renderer: Renderer::Paper,
                ..*params
            };
            for id in settings.listed_techniques() {
                let t = settings.resolve(id);
                let v = t.value_planar(settings.quantity, p, params);
                ui.label(RichText::new(t.panel_label()).color(technique_color(id)));
                // Under a renderer, the paper's value beside the renderer's where they differ.
                let own = t.builtin().is_some_and(|b| params.renderer.ships_own(b));
                let w = t.value_planar(settings.quantity, p, &paper);
                if own && (v - w).abs() >= 5e-5 {
                    ui.label(format!("{v:.4} (paper {w:.4})"))
                        .on_hover_text(format!(
                            "{} as {} ships it; the paper's formula gives {w:.6}",
                            t.panel_label(),
                            params.renderer.name()
                        ));
                } else {
                    ui.label(format!("{v:.4}"));
                }
                ui.end_row();
            }
        });
    unpin
}
