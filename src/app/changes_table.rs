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

/// The table's column headings, in words with their units.
pub const CHANGES_HEADINGS: [&str; 4] = [
    "technique",
    "changed\n(% of lit)",
    "reach\n(°)",
    "outside\nband (px)",
];

/// Draws the selected technique's changed pixels in words, the number an artist picks α by,
/// and every technique's in a table folded under it; says so while they are first worked out,
/// and marks numbers that are being brought up to date.
pub fn changes_ui(ui: &mut Ui, settings: &Settings, analysis: &Analyses) {
    let rows = analysis.changes();
    // While the numbers are worked out again, the title says so: the sentence under it keeps
    // its text, so the panel's height, and what is under it, stay put.
    let updating = if analysis.current() {
        ""
    } else {
        " · updating…"
    };
    let title = match rows.first() {
        Some((_, c)) => format!("Changed pixels (of {} lit){updating}", c.lit),
        None => "Changed pixels".to_owned(),
    };
    ui.label(RichText::new(title).strong());
    let sentence = match rows.iter().find(|(id, _)| *id == settings.technique) {
        Some((_, c)) => RichText::new(summary(settings.selected().name(), c)),
        None => RichText::new("working out the changed pixels…").weak(),
    };
    // Two rows kept for the sentence whatever its length, so choosing another technique
    // moves nothing under it.
    let top = ui.cursor().top();
    ui.label(sentence);
    let two_rows = 2.0 * ui.text_style_height(&egui::TextStyle::Body) + ui.spacing().item_spacing.y;
    let used = ui.cursor().top() - top;
    if used < two_rows {
        ui.add_space(two_rows - used);
    }
    egui::CollapsingHeader::new("Every technique")
        .id_salt("changed-pixels")
        .default_open(false)
        .show(ui, |ui| {
            if rows.is_empty() {
                ui.label(RichText::new("working out the changed pixels…").weak());
                return;
            }
            // Scrolled sideways rather than widening the panel (and so moving the heatmaps).
            egui::ScrollArea::horizontal()
                .id_salt("changes-scroll")
                .show(ui, |ui| changes_grid(ui, settings, rows));
            ui.label(RichText::new(NOTE).weak().small());
        });
}

/// What the table counts, under it.
const NOTE: &str = "Lit pixels (Ng·ωi > 0) whose shade moves by more than 1/255 against (b) \
                    Harsh, at one sample per pixel; reach: how far above the horizon the \
                    highest of them lies. (a) None differs from Harsh only below the horizon, \
                    which is not counted.";

/// The table's rows, a technique each.
fn changes_grid(ui: &mut Ui, settings: &Settings, rows: &[(super::user::TechniqueId, Changes)]) {
    Grid::new("changes")
        .num_columns(4)
        .striped(true)
        .show(ui, |ui| {
            for head in CHANGES_HEADINGS {
                ui.label(RichText::new(head).strong());
            }
            ui.end_row();
            for (id, c) in rows {
                let t = settings.resolve(*id);
                ui.label(t.panel_label())
                    .on_hover_text(summary(t.name(), c));
                ui.label(share_text(c));
                ui.label(format!("{:.1}°", c.reach_deg));
                ui.label(outside_text(c));
                ui.end_row();
            }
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
