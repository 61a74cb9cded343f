//! The Single view: one technique's heatmap, large, with its colour legend.

use super::ViewInputs;
use crate::app::axis_labels::AxesRoom;
use crate::app::heatmap::PlotEvents;
use egui::{Ui, vec2};

/// One technique, large.
#[derive(Default)]
pub struct SingleView;

impl SingleView {
    /// Draws the view into the space `ui` has left.
    pub fn ui(&mut self, ui: &mut Ui, v: &mut ViewInputs) -> PlotEvents {
        let avail = ui.available_size();
        let s = v.settings;
        let id = s.technique;
        let t = s.resolve(id);
        let room = vec2(
            (avail.x - ViewInputs::LEGEND_W).max(100.0),
            (avail.y - 24.0).max(100.0),
        );
        // The labels' room for the largest the plot can be.
        let area_of = |axes: AxesRoom| super::fit(room, s.true_angle, v.window, axes) - axes.size();
        let axes = super::axes_room(ui, v.window, room, area_of);
        let size = super::fit(room, s.true_angle, v.window, axes);
        let mut events = PlotEvents::default();
        ui.horizontal_top(|ui| {
            ui.vertical(|ui| {
                let label = t.panel_label();
                let texture = v.texture(id);
                events = v.plot(ui, label, ("heatmap-single", t, texture), size, None, axes);
            });
            v.legend.ui(ui, s.colormap, s.quantity, size.y);
        });
        events
    }
}
