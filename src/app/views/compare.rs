//! The Compare view: techniques A and B side by side, their legend, and A − B in a diverging
//! colour map over a symmetric range with its own legend.

use super::ViewInputs;
use crate::app::axis_labels::AxesRoom;
use crate::app::heatmap::PlotEvents;
use egui::{Id, Ui, vec2};

/// A, B and their difference.
#[derive(Default)]
pub struct CompareView;

impl CompareView {
    /// Draws the view into the space `ui` has left.
    pub fn ui(&mut self, ui: &mut Ui, v: &mut ViewInputs) -> PlotEvents {
        let avail = ui.available_size();
        let s = v.settings;
        let w = ((avail.x - 2.0 * ViewInputs::LEGEND_W) / 3.0 - 6.0).max(60.0);
        let room = vec2(w, (avail.y - 24.0).max(100.0));
        let area_of = |axes: AxesRoom| super::fit(room, s.true_angle, v.window, axes) - axes.size();
        let axes = super::axes_room(ui, v.window, room, area_of);
        let size = super::fit(room, s.true_angle, v.window, axes);
        let w = size.x;
        let link = Id::new("compare-link");
        let (a, b) = (s.technique, s.compare_with);
        let (ra, rb) = (s.resolve(a), s.resolve(b));
        let mut events = PlotEvents::default();
        ui.horizontal_top(|ui| {
            for (k, tid) in [a, b].into_iter().enumerate() {
                let t = s.resolve(tid);
                ui.vertical(|ui| {
                    ui.set_width(w);
                    let label = format!("{} {}", ["A", "B"][k], t.panel_label());
                    let id = format!("compare-{k}");
                    let plot = (id.as_str(), t, v.texture(tid));
                    events = events.merge(v.plot(ui, label, plot, size, Some(link), axes));
                });
            }
            v.legend.ui(ui, s.colormap, s.quantity, size.y);
            ui.vertical(|ui| {
                ui.set_width(w);
                let label = format!("A − B: {} − {}", ra.id(), rb.id());
                let texture = v
                    .heatmaps
                    .difference()
                    .map(|d| (d.texture.id(), d.keys.0.size().window));
                let plot = ("compare-difference", ra.clone(), texture);
                // The lit pixels belong to the techniques' panels, not the difference.
                let lit = v.lit.take();
                events = events.merge(v.plot(ui, label, plot, size, Some(link), axes));
                v.lit = lit;
            });
            let m = v.heatmaps.difference().map_or(1.0, |d| d.range);
            v.legend.diverging_ui(ui, m, size.y);
        });
        events
    }
}
