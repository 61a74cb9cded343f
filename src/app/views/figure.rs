//! The Figure 1 view: the talk's panels (a)–(e) with linked axes, then (f)… and the user's
//! techniques, and one colour legend. One row of five as in the talk, or where the window is
//! tall enough for much larger panels, rows of fewer.

use super::ViewInputs;
use crate::app::axis_labels::AxesRoom;
use crate::app::heatmap::PlotEvents;
use egui::{Id, Ui, vec2};

/// The room between two panels, points: their edge labels (π/2, 0) meet there.
const GAP: f32 = 24.0;

/// The most panels a row holds: the talk's five, (a)–(e).
const MOST_A_ROW: usize = 5;

/// How much larger the panels must get to leave the talk's one row for two or more.
const WRAP_GAIN: f32 = 1.15;

/// The side of a plot area with `per_row` of `n` panels a row in `avail`, the axes taking
/// `axes` beside the first column and under each row.
fn side(n: usize, per_row: usize, avail: egui::Vec2, axes: egui::Vec2, aspect: f32) -> f32 {
    let rows = n.div_ceil(per_row) as f32;
    let w = (avail.x - ViewInputs::LEGEND_W - axes.x) / per_row as f32 - GAP;
    let h = (avail.y - 24.0 * rows) / rows - 4.0 - axes.y;
    w.min(h / aspect)
}

/// How many panels a row: the talk's one row of up to five, unless fewer a row (and more
/// rows) give panels at least [`WRAP_GAIN`] times larger, as a window much taller than a
/// row of five needs does (at 1360 × 860 a row of five is 100 points a panel, two rows of
/// three 180).
pub fn per_row(n: usize, avail: egui::Vec2, axes: egui::Vec2, aspect: f32) -> usize {
    let n = n.max(1);
    let one_row = n.min(MOST_A_ROW);
    let base = side(n, one_row, avail, axes, aspect);
    // On a tie, the more a row (max_by keeps the last of equals).
    (1..one_row)
        .map(|k| (k, side(n, k, avail, axes, aspect)))
        .filter(|&(_, s)| s >= WRAP_GAIN * base)
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(one_row, |(k, _)| k)
}

/// Figure 1's panels, linked.
#[derive(Default)]
pub struct FigureView;

impl FigureView {
    /// Draws the view into the space `ui` has left.
    pub fn ui(&mut self, ui: &mut Ui, v: &mut ViewInputs) -> PlotEvents {
        let avail = ui.available_size();
        let s = v.settings;
        let panels = s.figure_techniques();
        // One plot area for every panel, square (or at true angles): the first column also
        // holds the y axis, which the others share.
        let aspect = super::aspect(s.true_angle, v.window);
        let guess = super::axes_room(ui, v.window, avail, |r| avail - r.size()).size();
        let per_row = per_row(panels.len(), avail, guess, aspect);
        let rows = panels.len().div_ceil(per_row);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A wide, short view keeps the talk's one row; a view as tall as the default window's
    /// takes two rows of three, each panel far larger; the choice is the larger panel.
    #[test]
    fn panels_wrap_only_for_much_larger_panels() {
        let axes = vec2(98.0, 60.0);
        let wide = vec2(1800.0, 330.0);
        assert_eq!(per_row(5, wide, axes, 1.0), 5);
        // The central area of a 1360 × 860 window.
        let default = vec2(700.0, 560.0);
        let k = per_row(5, default, axes, 1.0);
        assert_eq!(k, 3);
        let (one, wrapped) = (
            side(5, 5, default, axes, 1.0),
            side(5, k, default, axes, 1.0),
        );
        assert!(wrapped >= WRAP_GAIN * one, "{one} → {wrapped}");
        // Whatever the view, no other count gives a larger panel than the one chosen by more
        // than the gain asked for leaving one row.
        for (w, h) in [
            (500.0, 900.0),
            (1300.0, 780.0),
            (900.0, 400.0),
            (2400.0, 1400.0),
        ] {
            let avail = vec2(w, h);
            for n in [1, 5, 9] {
                let k = per_row(n, avail, axes, 1.0);
                assert!(
                    (1..=MOST_A_ROW.min(n)).contains(&k),
                    "{n} panels in {avail:?}: {k}"
                );
                let chosen = side(n, k, avail, axes, 1.0);
                for other in 1..=MOST_A_ROW.min(n) {
                    assert!(
                        side(n, other, avail, axes, 1.0) <= chosen * WRAP_GAIN,
                        "{n} in {avail:?}"
                    );
                }
            }
        }
    }
}
