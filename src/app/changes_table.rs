//! The changed-pixels table of the preview panel: per technique of the spheres, what share of
//! the lit pixels it changes by more than 1/255 against `harsh`, how far above the geometric
//! horizon the changes reach, and how many fall outside the technique's own band — the numbers
//! an artist picks α by ("α = 0.05 changes 0.8 % of lit pixels, all within 3° of the horizon").

use super::analysis::Analyses;
use super::state::Settings;
use egui::{Grid, RichText, Ui};
use terminator_core::shading::changes::Changes;

/// The changed share as the table shows it: "0.8 %", "0.04 %" below a tenth of a percent,
/// "0 %" for none.
pub fn share_text(c: &Changes) -> String {
    let pct = 100.0 * c.share();
    if c.changed == 0 {
        "0 %".to_owned()
    } else if pct < 0.1 {
        format!("{pct:.2} %")
    } else {
        format!("{pct:.1} %")
    }
}

/// The changes outside the technique's band: a count, or "—" for a technique with no band.
pub fn outside_text(c: &Changes) -> String {
    c.outside_band
        .map_or_else(|| "—".to_owned(), |n| n.to_string())
}

/// One technique's row in words: "dreamworks changes 0.8 % of lit pixels, all within 3.0° of
/// the horizon, 0 outside its band".
pub fn summary(name: &str, c: &Changes) -> String {
    let mut s = format!("{name} changes {} of lit pixels", share_text(c));
    if c.changed > 0 {
        s += &format!(", all within {:.1}° of the horizon", c.reach_deg);
    }
    match c.outside_band {
        Some(n) => s + &format!(", {n} outside its band"),
        None => s + " (it declares no band)",
    }
}

/// Draws the table from the latest analysis; says so while it is first worked out, and marks
/// numbers that are being brought up to date.
pub fn changes_ui(ui: &mut Ui, settings: &Settings, analysis: &Analyses) {
    let rows = analysis.changes();
    // While the numbers are worked out again, the title says so: the note under the table
    // keeps its text, so the panel's height, and what is under it, stay put.
    let updating = if analysis.current() {
        ""
    } else {
        " · updating…"
    };
    let title = match rows.first() {
        Some((_, c)) => format!("Changed pixels (of {} lit){updating}", c.lit),
        None => "Changed pixels".to_owned(),
    };
    egui::CollapsingHeader::new(title)
        .id_salt("changed-pixels")
        .default_open(true)
        .show(ui, |ui| {
            if rows.is_empty() {
                ui.label(RichText::new("working out the changed pixels…").weak());
                return;
            }
            Grid::new("changes")
                .num_columns(4)
                .striped(true)
                .show(ui, |ui| {
                    for head in ["technique", "changes", "reach", "outside band"] {
                        ui.label(RichText::new(head).strong());
                    }
                    ui.end_row();
                    for (id, c) in rows {
                        let t = settings.resolve(*id);
                        ui.label(t.panel_label()).on_hover_text(summary(t.id(), c));
                        ui.label(share_text(c));
                        ui.label(format!("{:.1}°", c.reach_deg));
                        ui.label(outside_text(c));
                        ui.end_row();
                    }
                });
            if let Some((_, c)) = rows.iter().find(|(id, _)| *id == settings.technique) {
                ui.label(summary(settings.selected().id(), c));
            }
            let note = "Lit pixels (Ng·ωi > 0) whose shade moves by more than 1/255 against (b) \
                        harsh, at one sample per pixel; reach: how far above the horizon the \
                        highest of them lies. (a) none differs from harsh only below the \
                        horizon, which is not counted.";
            ui.label(RichText::new(note).weak().small());
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_read_as_the_artist_says_them() {
        let c = Changes {
            lit: 1000,
            changed: 8,
            outside_band: Some(0),
            reach_deg: 3.04,
        };
        assert_eq!(
            summary("dreamworks", &c),
            "dreamworks changes 0.8 % of lit pixels, all within 3.0° of the horizon, 0 outside its band"
        );
        let none = Changes {
            changed: 0,
            outside_band: None,
            reach_deg: 0.0,
            ..c
        };
        assert_eq!(share_text(&none), "0 %");
        assert_eq!(outside_text(&none), "—");
        assert_eq!(
            share_text(&Changes {
                lit: 10_000,
                changed: 4,
                ..c
            }),
            "0.04 %"
        );
    }
}
