//! The Compare view: techniques A and B side by side, their legend, and A − B in a diverging
//! colour map over a symmetric range with its own legend. A's y axis serves its row; in one
//! row A, B and A − B, or where the window is tall enough for much larger panels, A and B
//! over A − B.

use super::ViewInputs;
use crate::app::axis_labels::AxesRoom;
use crate::app::heatmap::PlotEvents;
use egui::{Id, Ui, Vec2, vec2};

/// The room between A and B (and between the rows), points: their edge labels meet there.
const GAP: f32 = 24.0;

/// How much larger the panels must get to put A − B under A and B.
const WRAP_GAIN: f32 = 1.15;

/// The side of a plot area in `avail`, the axes taking `axes` beside each row's first panel
/// and under each panel: three panels and two legends in one row, or A, B and a legend over
/// A − B and its legend.
pub fn side(stacked: bool, avail: Vec2, axes: Vec2, aspect: f32) -> f32 {
    let legends = 2.0 * ViewInputs::LEGEND_W;
    let (w, h) = if stacked {
        let w = (avail.x - ViewInputs::LEGEND_W - axes.x - GAP) / 2.0;
        // Each row has its panels' titles (24 points) above it.
        (w, (avail.y - GAP) / 2.0 - 24.0 - axes.y)
    } else {
        (
            (avail.x - legends - axes.x - 2.0 * GAP) / 3.0,
            avail.y - 24.0 - axes.y,
        )
    };
    w.min(h / aspect)
}

/// Whether A − B goes under A and B: where that gives panels at least [`WRAP_GAIN`] larger.
pub fn stacked(avail: Vec2, axes: Vec2, aspect: f32) -> bool {
    side(true, avail, axes, aspect) >= WRAP_GAIN * side(false, avail, axes, aspect)
}

/// A, B and their difference.
#[derive(Default)]
pub struct CompareView;

impl CompareView {
    /// Draws the view into the space `ui` has left.
    pub fn ui(&mut self, ui: &mut Ui, v: &mut ViewInputs) -> PlotEvents {
        let avail = ui.available_size();
        let s = v.settings;
        let aspect = super::aspect(s.true_angle, v.window);
        let guess = super::axes_room(ui, v.window, avail, |r| avail - r.size()).size();
        let stacked = stacked(avail, guess, aspect);
        let area_of = |axes: AxesRoom| {
            let side = side(stacked, avail, axes.size(), aspect).max(40.0);
            vec2(side, side * aspect)
        };
        let axes = super::axes_room(ui, v.window, avail, area_of);
        let area = area_of(axes);
        let sizes = Sizes {
            first: area + axes.size(),
            others: area + axes.without_y().size(),
            axes,
        };
        let link = Id::new("compare-link");
        let (a, b) = (s.technique, s.compare_with);
        let mut events = PlotEvents::default();
        ui.horizontal_top(|ui| {
            for (k, tid) in [a, b].into_iter().enumerate() {
                let t = s.resolve(tid);
                let (size, room) = if k == 0 {
                    (sizes.first, axes)
                } else {
                    ui.add_space(GAP);
                    (sizes.others, axes.without_y())
                };
                ui.vertical(|ui| {
                    ui.set_width(size.x);
                    let label = format!("{} {}", ["A", "B"][k], t.panel_label());
                    let id = format!("compare-{k}");
                    let plot = (id.as_str(), t, v.texture(tid));
                    events = events.merge(v.plot(ui, label, plot, size, Some(link), room));
                });
            }
            v.legend.ui(ui, s.colormap, s.quantity, sizes.first.y);
            if !stacked {
                events = events.merge(difference(ui, v, &sizes, false, link));
            }
        });
        if stacked {
            ui.add_space(GAP);
            ui.horizontal_top(|ui| {
                events = events.merge(difference(ui, v, &sizes, true, link));
            });
        }
        events
    }
}

/// The panels' sizes: the first of a row (with the y axis) and the others, and the axes'
/// room.
struct Sizes {
    first: Vec2,
    others: Vec2,
    axes: AxesRoom,
}

/// The A − B panel and its legend: first in its row (with a y axis) when `stacked`.
fn difference(
    ui: &mut Ui,
    v: &mut ViewInputs,
    sizes: &Sizes,
    stacked: bool,
    link: Id,
) -> PlotEvents {
    let s = v.settings;
    let (ra, rb) = (s.resolve(s.technique), s.resolve(s.compare_with));
    let (size, room) = if stacked {
        (sizes.first, sizes.axes)
    } else {
        (sizes.others, sizes.axes.without_y())
    };
    let events = ui
        .vertical(|ui| {
            ui.set_width(size.x);
            let label = format!("A − B: {} − {}", ra.name(), rb.name());
            let texture = v
                .heatmaps
                .difference()
                .map(|d| (d.texture.id(), d.keys.0.size().window));
            let plot = ("compare-difference", ra.clone(), texture);
            // The lit pixels belong to the techniques' panels, not the difference.
            let lit = v.lit.take();
            let events = v.plot(ui, label, plot, size, Some(link), room);
            v.lit = lit;
            events
        })
        .inner;
    let m = v.heatmaps.difference().map_or(1.0, |d| d.range);
    v.legend.diverging_ui(ui, m, sizes.first.y);
    events
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default window's view (690 × 560 points) stacks A − B under A and B for panels
    /// far larger; a wide, short one keeps the one row.
    #[test]
    fn a_tall_view_stacks_the_difference() {
        let axes = vec2(98.0, 60.0);
        let default = vec2(690.0, 560.0);
        assert!(stacked(default, axes, 1.0));
        let (one, two) = (
            side(false, default, axes, 1.0),
            side(true, default, axes, 1.0),
        );
        assert!(two >= WRAP_GAIN * one, "{one} → {two}");
        assert!(!stacked(vec2(1600.0, 330.0), axes, 1.0));
    }
}
