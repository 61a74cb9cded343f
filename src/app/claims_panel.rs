//! The Claims tab: the talk's claims checked at the current parameters (see
//! [`terminator_core::claims`]), each with ✓ or ✗, the number behind it and what it is held
//! against, from the Metrics tab's numbers (its grid and guard band). Hovering a claim shades
//! the region its metric sums over on the heatmaps, as hovering a metric's header does.

use super::metrics_table::{METRICS_SIZE, MetricsCache};
use super::state::Settings;
use super::user::TechniqueId;
use egui::text::{LayoutJob, TextFormat};
use egui::{Color32, Grid, RichText, Ui};
use terminator_core::claims::{self, CLAIMS, Verdict, trim};
use terminator_core::metrics::Region;
use terminator_core::renderer::Renderer;
use terminator_core::{Technique, TechniqueRef};

/// The colour of a claim that holds.
const HOLDS: Color32 = Color32::from_rgb(110, 200, 120);
/// The colour of a claim that fails.
const FAILS: Color32 = Color32::from_rgb(235, 110, 100);

/// The claims checked at `settings`' parameters, from `cache` (computing what it lacks).
pub fn verdicts(settings: &Settings, cache: &mut MetricsCache) -> Vec<Verdict> {
    let techniques: Vec<(TechniqueId, TechniqueRef)> = claims::TECHNIQUES
        .iter()
        .map(|&t| (t.into(), t.into()))
        .collect();
    let metrics = cache.get(&techniques, &settings.params, settings.metrics.guard);
    claims::judge_with(|t: Technique| {
        metrics
            .iter()
            .find(|(id, _)| *id == TechniqueId::from(t))
            .map(|(_, m)| *m)
            .unwrap_or_default()
    })
}

/// The marks of a claim that holds and one that fails. (egui's fonts have the heavy check
/// and cross, not the light ✓ and ✗ the CLI prints.)
pub const MARKS: [&str; 2] = ["✔", "✖"];

/// A claim's line as the tab writes it: its mark, then the claim.
pub fn claim_line(holds: bool, statement: &str) -> String {
    format!("{} {statement}", MARKS[usize::from(!holds)])
}

/// Draws the tab; returns the region of the claim under the pointer.
pub fn claims_ui(ui: &mut Ui, settings: &Settings, cache: &mut MetricsCache) -> Option<Region> {
    let verdicts = verdicts(settings, cache);
    let hold = verdicts.iter().filter(|v| v.holds).count();
    let p = &settings.params;
    let at = if p.renderer == Renderer::Paper {
        format!("α = {:.4} rad, δ = {:.4} rad", p.alpha, p.delta)
    } else {
        format!("the techniques as {} ships them", p.renderer.name())
    };
    ui.label(
        RichText::new(format!(
            "{hold} of {} of the talk's claims hold at {at} (on a {METRICS_SIZE}² grid, guard band β = {} rad, as in the Metrics tab); hover one for the talk's words and its region",
            verdicts.len(),
            settings.metrics.guard
        ))
        .weak(),
    );
    let mut hovered = None;
    let body = ui.style().text_styles[&egui::TextStyle::Body].clone();
    let text = ui.visuals().text_color();
    egui::ScrollArea::horizontal().show(ui, |ui| {
        Grid::new("claims")
            .striped(true)
            .num_columns(3)
            .show(ui, |ui| {
                for (v, claim) in verdicts.iter().zip(CLAIMS.iter()) {
                    let mut job = LayoutJob::default();
                    let colour = if v.holds { HOLDS } else { FAILS };
                    let mark = MARKS[usize::from(!v.holds)];
                    job.append(mark, 0.0, TextFormat::simple(body.clone(), colour));
                    job.append(" ", 0.0, TextFormat::simple(body.clone(), text));
                    job.append(v.statement, 0.0, TextFormat::simple(body.clone(), text));
                    let r = ui.label(job);
                    // The number, and what it is held against (another technique's number where
                    // the claim names one; the tooltip says whose).
                    let value = ui.label(RichText::new(format!("{:.6}", v.value)).monospace());
                    let threshold = ui.label(
                        RichText::new(format!("{} {}", v.relation, trim(v.threshold)))
                            .monospace()
                            .weak(),
                    );
                    let tip = format!(
                        "{}\n\n{}\n{}: {}",
                        claim.source,
                        v.check(),
                        v.metric,
                        claim.metric.description()
                    );
                    let r = r.union(value).union(threshold).on_hover_text(tip);
                    if r.hovered() {
                        hovered = claim.metric.region(settings.metrics.guard);
                    }
                    ui.end_row();
                }
            });
    });
    hovered
}
