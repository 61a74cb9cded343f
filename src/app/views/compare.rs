//! The Compare view: techniques A and B side by side, their legend, and A − B in a diverging
//! colour map over a symmetric range with its own legend; A's y axis serves all three.

use super::ViewInputs;
use crate::app::axis_labels::AxesRoom;
use crate::app::heatmap::PlotEvents;
use egui::{Id, Ui, vec2};

/// The room between A and B, points: their edge labels meet there.
const GAP: f32 = 24.0;

/// A, B and their difference.
#[derive(Default)]
pub struct CompareView;

impl CompareView {
    /// Draws the view into the space `ui` has left.
    pub fn ui(&mut self, ui: &mut Ui, v: &mut ViewInputs) -> PlotEvents {
        let avail = ui.available_size();
        let s = v.settings;
        // One plot area for the three panels, square (or at true angles); A's y axis serves
        // all three, as Figure 1's first panel does its row.
        let aspect = super::aspect(s.true_angle, v.window);
        let area_of = |axes: AxesRoom| {
            let room = axes.size();
            let w = (avail.x - 2.0 * ViewInputs::LEGEND_W - room.x - 2.0 * GAP) / 3.0;
            let h = avail.y - 24.0 - room.y;
            let side = w.min(h / aspect).max(40.0);
            vec2(side, side * aspect)
        };
        let axes = super::axes_room(ui, v.window, avail, area_of);
        let area = area_of(axes);
        let (first, others) = (area + axes.size(), area + axes.without_y().size());
        let link = Id::new("compare-link");
        let (a, b) = (s.technique, s.compare_with);
        let (ra, rb) = (s.resolve(a), s.resolve(b));
        let mut events = PlotEvents::default();
        ui.horizontal_top(|ui| {
            for (k, tid) in [a, b].into_iter().enumerate() {
                let t = s.resolve(tid);
                let (size, room) = if k == 0 {
                    (first, axes)
                } else {
                    ui.add_space(GAP);
                    (others, axes.without_y())
                };
                ui.vertical(|ui| {
                    ui.set_width(size.x);
                    let label = format!("{} {}", ["A", "B"][k], t.panel_label());
                    let id = format!("compare-{k}");
                    let plot = (id.as_str(), t, v.texture(tid));
                    events = events.merge(v.plot(ui, label, plot, size, Some(link), room));
                });
            }
            v.legend.ui(ui, s.colormap, s.quantity, first.y);
            ui.vertical(|ui| {
                ui.set_width(others.x);
                let label = format!("A − B: {} − {}", ra.id(), rb.id());
                let texture = v
                    .heatmaps
                    .difference()
                    .map(|d| (d.texture.id(), d.keys.0.size().window));
                let plot = ("compare-difference", ra.clone(), texture);
                // The lit pixels belong to the techniques' panels, not the difference.
                let lit = v.lit.take();
                let room = axes.without_y();
                events = events.merge(v.plot(ui, label, plot, others, Some(link), room));
                v.lit = lit;
            });
            let m = v.heatmaps.difference().map_or(1.0, |d| d.range);
            v.legend.diverging_ui(ui, m, first.y);
        });
        events
    }
}
