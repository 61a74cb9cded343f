//! The Figure 1 view: the talk's panels (a)–(e) with linked axes, then (f)… and the user's
//! techniques on a second row, and one colour legend.

use super::ViewInputs;
use crate::app::axis_labels::AxesRoom;
use crate::app::heatmap::PlotEvents;
use egui::{Id, Ui, vec2};
use terminator_core::Technique;

/// The room between two panels, points: their edge labels (π/2, 0) meet there.
const GAP: f32 = 24.0;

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
        // One plot area for every panel, square (or at true angles): the first column also
        // holds the y axis, which the others share.
        let aspect = super::aspect(s.true_angle, v.window);
        let room_h = (avail.y - 24.0 * rows as f32) / rows as f32 - 4.0;
        let room_w = (avail.x - ViewInputs::LEGEND_W) / per_row as f32 - GAP;
        // The plot area a panel has beside the labels' room.
        let area_of = |room: AxesRoom| {
            let axes = room.size();
            let room_w = (avail.x - ViewInputs::LEGEND_W - axes.x) / per_row as f32 - GAP;
            let side = room_w.min((room_h - axes.y) / aspect).max(40.0);
            vec2(side, side * aspect)
        };
        // The labels' room for the largest a panel can be, then for the panel it leaves.
        let room = super::axes_room(ui, v.window, vec2(room_w, room_h), area_of);
        let axes = room.size();
        let area = area_of(room);
        let h_each = area.y + axes.y;
        let link = Id::new("figure-1-link");
        let mut events = PlotEvents::default();
        ui.horizontal_top(|ui| {
            ui.vertical(|ui| {
                for row in panels.chunks(per_row) {
                    ui.horizontal_top(|ui| {
                        for (k, &tid) in row.iter().enumerate() {
                            let t = s.resolve(tid);
                            let first = k == 0;
                            let size = if first {
                                area + axes
                            } else {
                                // Room for the edge labels of both panels between them.
                                ui.add_space(GAP);
                                vec2(area.x, h_each)
                            };
                            ui.vertical(|ui| {
                                ui.set_width(size.x);
                                let id = format!("heatmap-{}", tid.key());
                                let label = t.panel_label();
                                let plot = (id.as_str(), t, v.texture(tid));
                                let axes = if first { room } else { room.without_y() };
                                let e = v.plot(ui, label, plot, size, Some(link), axes);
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
