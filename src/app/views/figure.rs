//! The Figure 1 view: the talk's panels (a)–(e) with linked axes, then (f)… and the user's
//! techniques on a second row, and one colour legend.

use super::ViewInputs;
use crate::app::heatmap::PlotEvents;
use egui::{Id, Ui, vec2};
use terminator_core::Technique;

/// Figure 1's panels, linked.
#[derive(Default)]
pub struct FigureView;

impl FigureView {
    /// Draws the view into the space `ui` has left.
    pub fn ui(&mut self, ui: &mut Ui, v: &mut ViewInputs) -> PlotEvents {
        let avail = ui.available_size();
        let s = v.settings;
        // Up to five panels a row: (a)–(e), then (f)… below when the extras are on.
        let panels = s.figure_techniques();
        let per_row = panels.len().min(Technique::FIGURE_1.len());
        let rows = panels.len().div_ceil(per_row);
        let w = ((avail.x - ViewInputs::LEGEND_W) / per_row as f32 - 6.0).max(60.0);
        let h_each = ((avail.y - 24.0 * rows as f32) / rows as f32 - 4.0).max(100.0);
        let size = vec2(w, h_each);
        let link = Id::new("figure-1-link");
        let mut events = PlotEvents::default();
        ui.horizontal_top(|ui| {
            ui.vertical(|ui| {
                for row in panels.chunks(per_row) {
                    ui.horizontal_top(|ui| {
                        for &tid in row {
                            let t = s.resolve(tid);
                            ui.vertical(|ui| {
                                ui.set_width(w);
                                let id = format!("heatmap-{}", tid.key());
                                let label = t.panel_label();
                                let plot = (id.as_str(), t, v.texture(tid));
                                let e = v.plot(ui, label, plot, size, Some(link));
                                events = events.merge(e);
                            });
                        }
                    });
                }
            });
            let height = (h_each + 24.0) * rows as f32 - 24.0;
            v.legend.ui(ui, s.colormap, s.quantity, height);
        });
        events
    }
}
