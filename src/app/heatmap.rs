//! The heatmap plots: egui_plot with a `PlotImage` over the cached texture, axes labelled for
//! any window of the square (multiples of π, then decimal radians with degrees), navigation as
//! in an image viewer ([`super::navigation`]: the wheel zooms about the pointer, a drag pans,
//! a double-click shows the whole square), overlays and the hover position.
//!
//! The plot's own navigation is off: the window is the app's, shared by every panel, and each
//! frame sets the plot's bounds to it. A texture is placed at the window it was evaluated for,
//! so while a new one is on its way the last one shows stretched where it belongs.

use super::axis_labels::{AxesRoom, Labels, label_extent, marks};
use super::clip::clip_polyline;
use super::navigation::{drag_radians, input_factor, panned, point_at, zoomed};
use super::state::Settings;
use egui::{Color32, Id, PointerButton, Ui, Vec2};
use egui_plot::{
    AxisHints, HLine, Line, LineStyle, Plot, PlotImage, PlotPoint, PlotPoints, Points, VLine,
};
use std::f32::consts::FRAC_PI_2;
use terminator_core::techniques::dreamworks;
use terminator_core::{Point, Technique, TechniqueRef, Window};

/// What the user did on a plot this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlotEvents {
    /// The point under the pointer.
    pub hovered: Option<Point>,
    /// A point clicked (to pin it).
    pub clicked: Option<Point>,
    /// A plot was double-clicked (the view goes back to the whole square): the click before
    /// it was not meant to pin.
    pub double_clicked: bool,
    /// The window the user moved the view to (wheel, drag or double-click), if it changed.
    pub view: Option<Window>,
    /// The size of the plot area in physical pixels.
    pub frame_px: Option<[u32; 2]>,
}

impl PlotEvents {
    /// Combines the events of several plots.
    pub fn merge(self, other: PlotEvents) -> PlotEvents {
        PlotEvents {
            hovered: self.hovered.or(other.hovered),
            clicked: self.clicked.or(other.clicked),
            double_clicked: self.double_clicked || other.double_clicked,
            view: self.view.or(other.view),
            frame_px: self.frame_px.or(other.frame_px),
        }
    }
}

/// Pins the point a click on a heatmap chose, and takes that pin back when the click proves
/// to be the first of a double-click, which resets the plot's view and leaves the pin alone.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pinning {
    /// The input time of the last click that pinned, and the pin it replaced.
    undo: Option<(f64, Option<(f32, f32)>)>,
}

impl Pinning {
    /// Applies a frame's `events` to `pinned`. `clock` is the frame's input time and egui's
    /// double-click delay, seconds: only a click within that delay is taken back.
    pub fn apply(
        &mut self,
        events: &PlotEvents,
        (now, delay): (f64, f64),
        pinned: &mut Option<(f32, f32)>,
    ) {
        if events.double_clicked {
            // The second click pins nothing; the first is undone if it was on a heatmap.
            if let Some((at, before)) = self.undo.take()
                && now - at <= delay
            {
                *pinned = before;
            }
        } else if let Some(p) = events.clicked {
            self.undo = Some((now, *pinned));
            *pinned = Some((p.x, p.y));
        }
    }
}

/// Where G reaches 1 for `dreamworks`: y = acos(d(x)) − x, sampled across x.
pub fn full_curve(settings: &Settings, window: Window) -> Vec<[f64; 2]> {
    // Sampled across the window in view, so that a deep zoom sees the curve, not a chord.
    let (x0, x1) = super::clip::x_range(window, 0.0, f64::from(FRAC_PI_2));
    (0..=128)
        .map(|k| {
            let x = x0 + (x1 - x0) * f64::from(k) / 128.0;
            let d =
                f64::from(dreamworks::threshold(x.cos() as f32, &settings.params).clamp(0.0, 1.0));
            [x, d.acos() - x]
        })
        .collect()
}

/// The preview's lit pixels as a heatmap shows them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LitPixels<'a> {
    /// A point per pixel (of a subset), at its (x, y).
    Points(&'a [[f64; 2]]),
    /// Their density over the square, as a texture covering it (row 0 at y = π/2).
    Density(egui::TextureId),
}

/// One technique's heatmap plot: where it goes and what it is linked to.
pub struct HeatmapPlot<'a> {
    /// The plot's id.
    pub id: &'a str,
    /// The technique shown.
    pub technique: TechniqueRef,
    /// Size in points.
    pub size: Vec2,
    /// A group whose plots share axes and cursor (the Figure 1 view).
    pub link: Option<Id>,
    /// The point of the sphere pixel under the pointer, if any.
    pub marker: Option<Point>,
    /// The lit preview pixels, when their overlay is on.
    pub lit: Option<LitPixels<'a>>,
    /// The region a hovered metric sums over, shaded.
    pub region: Option<&'a [[f32; 2]]>,
    /// Whether the image is greyed (a technique the chosen renderer does not ship).
    pub dimmed: bool,
    /// The window of the square the plot shows.
    pub window: Window,
    /// The room its axes take, and whether it draws a y axis.
    pub axes: AxesRoom,
}

/// A texture with the window of the square it was evaluated for.
pub type Shown = (egui::TextureId, Window);

/// Where a texture of `w` goes in plot coordinates: its centre and size.
fn placed(w: Window) -> (PlotPoint, Vec2) {
    let centre = PlotPoint::new(0.5 * (w.x0 + w.x1), 0.5 * (w.y0 + w.y1));
    (centre, Vec2::new(w.width() as f32, w.height() as f32))
}

impl HeatmapPlot<'_> {
    /// Draws the plot over `heatmap`'s texture with the overlays `settings` ask for.
    pub fn show(
        self,
        ui: &mut Ui,
        texture: Option<Shown>,
        settings: &Settings,
        cursor: Option<Point>,
    ) -> PlotEvents {
        show_plot(self, ui, texture, settings, cursor)
    }
}

/// The window after this frame's input on a plot whose area is `frame`: a drag pans, the wheel
/// or a pinch zooms about the pointer, a double-click shows the whole square.
fn navigate(window: Window, response: &egui::Response, frame: egui::Rect) -> Window {
    if response.double_clicked() {
        return Window::FULL;
    }
    let mut next = window;
    if response.dragged_by(PointerButton::Primary) {
        let (dx, dy) = drag_radians(window, frame, response.drag_delta());
        next = panned(next, dx, dy);
    }
    if let Some(pos) = response.hover_pos() {
        let (scroll, zoom) = response
            .ctx
            .input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        if scroll != 0.0 || zoom != 1.0 {
            next = zoomed(
                next,
                point_at(window, frame, pos),
                input_factor(scroll, zoom),
            );
        }
    }
    next
}

fn show_plot(
    spec: HeatmapPlot<'_>,
    ui: &mut Ui,
    texture: Option<Shown>,
    settings: &Settings,
    cursor: Option<Point>,
) -> PlotEvents {
    let HeatmapPlot {
        id,
        technique,
        size,
        link,
        marker,
        lit,
        region,
        dimmed,
        window,
        axes: room,
    } = spec;
    let extent = label_extent(ui);
    let plot =
        axes(Plot::new(id), size, link, room, extent).show_axes([true, room.y_labels.is_some()]);
    let pinned = settings.pinned_point();
    let response = plot.show(ui, |plot_ui| {
        let frame = *plot_ui.transform().frame();
        let next = navigate(window, plot_ui.response(), frame);
        plot_ui.set_plot_bounds_x(next.x0..=next.x1);
        plot_ui.set_plot_bounds_y(next.y0..=next.y1);
        if let Some((texture, at)) = texture {
            let (centre, size) = placed(at);
            let image = PlotImage::new(technique.panel_label(), texture, centre, size);
            let image = if dimmed {
                image.tint(Color32::from_gray(90))
            } else {
                image
            };
            plot_ui.image(image);
        }
        let marks = Marks {
            technique: &technique,
            settings,
            cursor,
            region,
            lit,
            marker,
            pinned,
            window: next,
        };
        marks.draw(plot_ui);
        let pointer = plot_ui
            .pointer_coordinate()
            .filter(|_| plot_ui.response().hovered());
        let r = plot_ui.response();
        (pointer, r.clicked(), r.double_clicked(), next)
    });
    let (pointer, clicked, double_clicked, next) = response.inner;
    let ppp = ui.ctx().pixels_per_point();
    let area = response.transform.frame().size() * ppp;
    let frame_px = [
        area.x.round().max(1.0) as u32,
        area.y.round().max(1.0) as u32,
    ];
    let to_point = |p: PlotPoint| Point::new(p.x as f32, p.y as f32);
    let inside =
        |p: &Point| (0.0..=FRAC_PI_2).contains(&p.x) && (-FRAC_PI_2..=FRAC_PI_2).contains(&p.y);
    let hovered = pointer.map(to_point).filter(inside);
    PlotEvents {
        hovered,
        clicked: if clicked { hovered } else { None },
        double_clicked,
        view: (next != window).then_some(next),
        frame_px: Some(frame_px),
    }
}

/// The plot's axes: π-labelled ticks over the framework square, linked to `link`'s group.
fn axes<'a>(
    plot: Plot<'a>,
    size: Vec2,
    link: Option<egui::Id>,
    room: AxesRoom,
    extent: impl Fn(&str) -> Vec2 + Clone + 'static,
) -> Plot<'a> {
    let x_extent = extent.clone();
    // The labels each axis's spacer lays out, for its formatter to write.
    let (x_labels, y_labels) = (Labels::default(), Labels::default());
    let (x_written, y_written) = (x_labels.clone(), y_labels.clone());
    // The axes' least thickness holds their labels and titles: exactly the room the view
    // laid out, so that the plot area has the size it planned.
    let pi = room.pi;
    let room = room.size();
    // egui_plot hides and fades labels closer than its label spacing; `axis_marks` has already
    // kept only labels that are their own size apart.
    let spacing = egui::Rangef::new(1.0, 2.0);
    let mut plot = plot
        .width(size.x)
        .height(size.y)
        // Labels two lines tall on x and the view's width on y, so the plot area keeps the
        // size (and the square) the view laid out.
        .custom_x_axes(vec![
            AxisHints::new_x()
                .label("x = ∠(Ns, Ng)")
                .formatter(move |m, _| x_written.label(m))
                .min_thickness(room.y)
                .label_spacing(spacing),
        ])
        .custom_y_axes(vec![
            AxisHints::new_y()
                .label("y = ∠(Ns, ωi)")
                .formatter(move |m, _| y_written.label(m))
                .min_thickness(room.x)
                .label_spacing(spacing),
        ])
        .x_grid_spacer(move |input| marks(input, (true, pi), &x_extent, &x_labels))
        .y_grid_spacer(move |input| marks(input, (false, pi), &extent, &y_labels))
        .default_x_bounds(0.0, FRAC_PI_2 as f64)
        .default_y_bounds(-FRAC_PI_2 as f64, FRAC_PI_2 as f64)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_drag(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .allow_axis_zoom_drag(false)
        .show_grid(false)
        .show_x(false)
        .show_y(false)
        .show_background(false);
    if let Some(group) = link {
        plot = plot.link_cursor(group, [true, true]);
    }
    plot
}

/// What is laid over a heatmap: the overlays the settings ask for and the marked points.
struct Marks<'a> {
    technique: &'a terminator_core::TechniqueRef,
    settings: &'a Settings,
    cursor: Option<Point>,
    region: Option<&'a [[f32; 2]]>,
    lit: Option<LitPixels<'a>>,
    marker: Option<Point>,
    pinned: Option<Point>,
    /// The window in view: the overlay lines are cut to it (see [`super::clip`]).
    window: Window,
}

impl Marks<'_> {
    fn draw(&self, plot_ui: &mut egui_plot::PlotUi<'_>) {
        let overlays = self.settings.overlays;
        let (technique, settings, cursor) = (self.technique, self.settings, self.cursor);
        let (region, marker, pinned) = (self.region, self.marker, self.pinned);
        if let Some(LitPixels::Density(texture)) = self.lit {
            let (centre, size) = placed(Window::FULL);
            plot_ui.image(PlotImage::new(
                "lit preview pixels (density)",
                texture,
                centre,
                size,
            ));
        }
        if overlays.horizon {
            let ends = [[0.0, FRAC_PI_2 as f64], [FRAC_PI_2 as f64, 0.0]];
            for piece in clip_polyline(&ends, self.window) {
                plot_ui.line(
                    Line::new("horizon x + y = π/2", PlotPoints::from(piece))
                        .color(Color32::WHITE)
                        .style(LineStyle::dashed_loose())
                        .width(1.5),
                );
            }
        }
        if overlays.full_curve && technique.is(Technique::DreamWorks) {
            for piece in clip_polyline(&full_curve(settings, self.window), self.window) {
                plot_ui.line(
                    Line::new("G = 1 from here down", PlotPoints::from(piece))
                        .color(Color32::from_rgb(255, 120, 80))
                        .style(LineStyle::dotted_dense())
                        .width(1.5),
                );
            }
        }
        if overlays.cursor
            && let Some(p) = cursor
        {
            let c = Color32::from_white_alpha(200);
            plot_ui.vline(VLine::new("cursor x", p.x as f64).color(c).width(1.0));
            plot_ui.hline(HLine::new("cursor y", p.y as f64).color(c).width(1.0));
        }
        if let Some(poly) = region {
            let pts: Vec<[f64; 2]> = poly.iter().map(|p| [p[0] as f64, p[1] as f64]).collect();
            plot_ui.polygon(
                egui_plot::Polygon::new("metric region", PlotPoints::from(pts))
                    .fill_color(Color32::from_rgba_unmultiplied(255, 255, 255, 60))
                    .stroke(egui::Stroke::new(1.5, Color32::WHITE)),
            );
        }
        if let Some(LitPixels::Points(pts)) = self.lit {
            plot_ui.points(
                Points::new("lit preview pixels", pts.to_vec())
                    .radius(1.2)
                    .color(Color32::from_rgba_unmultiplied(255, 255, 255, 110)),
            );
        }
        if let Some(p) = marker {
            plot_ui.points(
                Points::new("sphere pixel", vec![[p.x as f64, p.y as f64]])
                    .radius(6.0)
                    .shape(egui_plot::MarkerShape::Cross)
                    .color(Color32::from_rgb(80, 220, 255)),
            );
        }
        if let Some(p) = pinned {
            plot_ui.points(
                Points::new("pinned", vec![[p.x as f64, p.y as f64]])
                    .radius(4.0)
                    .color(Color32::from_rgb(255, 80, 80)),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn click(x: f32) -> PlotEvents {
        PlotEvents {
            clicked: Some(Point::new(x, 0.0)),
            ..PlotEvents::default()
        }
    }

    #[test]
    fn a_double_click_takes_back_its_first_click() {
        let mut pin = Pinning::default();
        let mut pinned = None;
        pin.apply(&click(0.1), (1.0, 0.3), &mut pinned);
        assert_eq!(pinned, Some((0.1, 0.0)));
        // The two clicks of a double-click: the first pins, the second takes it back.
        pin.apply(&click(0.5), (5.0, 0.3), &mut pinned);
        let double = PlotEvents {
            double_clicked: true,
            ..click(0.5)
        };
        pin.apply(&double, (5.2, 0.3), &mut pinned);
        assert_eq!(pinned, Some((0.1, 0.0)));
        // A double-click whose first click was not on a heatmap, long after the last one that
        // was, changes nothing.
        pin.apply(&click(0.7), (8.0, 0.3), &mut pinned);
        pin.apply(&double, (20.0, 0.3), &mut pinned);
        assert_eq!(pinned, Some((0.7, 0.0)));
    }
}
