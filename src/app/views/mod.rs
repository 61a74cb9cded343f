//! The three heatmap views of the centre panel, each its own struct with a `ui` method: Single
//! (one technique, large), Figure 1 (panels (a)–(e) and any extras, linked) and Compare (A, B and
//! A − B). They draw what [`super::textures::Heatmaps`] holds and report the pointer.

pub mod compare;
pub mod figure;
pub mod single;

use super::axis_labels::{AxesRoom, label_extent};
use super::heatmap::{HeatmapPlot, LitPixels, PlotEvents, Shown};
use super::legend::Legend;
use super::state::Settings;
use super::textures::Heatmaps;
use super::user::TechniqueId;
use egui::{Id, RichText, Ui, Vec2};
use terminator_core::{Point, TechniqueRef, Window};

pub use compare::CompareView;
pub use figure::FigureView;
pub use single::SingleView;

/// What every view draws from: the settings, the textures, and the marks laid over them.
pub struct ViewInputs<'a> {
    /// The window's settings.
    pub settings: &'a Settings,
    /// The window of the square the heatmaps show.
    pub window: Window,
    /// The heatmap textures.
    pub heatmaps: &'a Heatmaps,
    /// The colour legends.
    pub legend: &'a mut Legend,
    /// The point under the cursor, or the pinned one.
    pub cursor: Option<Point>,
    /// The framework point of the sphere pixel under the pointer.
    pub marker: Option<Point>,
    /// The lit sphere pixels, when their overlay is on (the techniques' panels only).
    pub lit: Option<LitPixels<'a>>,
    /// The region of the metric under the pointer, as a polygon.
    pub region: Option<&'a [[f32; 2]]>,
}

/// The room the axes of a heatmap showing `window` take, on a plot area at most `area`.
pub fn axes_room(
    ui: &Ui,
    window: Window,
    area: Vec2,
    area_of: impl Fn(AxesRoom) -> Vec2,
) -> AxesRoom {
    AxesRoom::settled(window, area, area_of, &label_extent(ui))
}

/// A plot area's height over its width: 1 for the talk's square panels, or with `true_angle`
/// the window's own (x and y to one scale).
pub fn aspect(true_angle: bool, window: Window) -> f32 {
    if true_angle {
        (window.height() / window.width()) as f32
    } else {
        1.0
    }
}

/// The size of a heatmap widget that fits `room`: its plot area square, as the talk draws
/// Figure 1, or with `true_angle` as tall for its width as the window it shows (x and y to one
/// scale), as large as fits.
pub fn fit(room: Vec2, true_angle: bool, window: Window, axes: AxesRoom) -> Vec2 {
    let aspect = aspect(true_angle, window);
    let axes = axes.size();
    let area = (room - axes).max(Vec2::splat(40.0));
    let w = area.x.min(area.y / aspect);
    Vec2::new(w, w * aspect) + axes
}

impl ViewInputs<'_> {
    /// The width a colour legend takes beside the plots.
    pub const LEGEND_W: f32 = Legend::WIDTH + 8.0;

    /// One heatmap plot of `technique` showing `texture` (the technique's own unless given),
    /// with the shared marks; its label above it.
    fn plot(
        &self,
        ui: &mut Ui,
        label: String,
        (id, technique, texture): (&str, TechniqueRef, Option<Shown>),
        size: Vec2,
        link: Option<Id>,
        axes: AxesRoom,
    ) -> PlotEvents {
        // Under a renderer, a built-in it does not ship keeps the paper's formula: greyed, and
        // its label says so.
        let renderer = self.settings.params.renderer;
        let unshipped = technique
            .builtin()
            .is_some_and(|t| !renderer.ships().contains(&t));
        let (text, tooltip) = if unshipped {
            let note = format!("{} does not ship it: the paper's formula", renderer.name());
            (
                RichText::new(format!("{label} · paper")).weak(),
                format!("{}\n\n{note}.", technique.tooltip()),
            )
        } else {
            (RichText::new(label).strong(), technique.tooltip())
        };
        let label = egui::Label::new(text).wrap_mode(egui::TextWrapMode::Truncate);
        ui.add(label).on_hover_text(tooltip);
        let plot = HeatmapPlot {
            dimmed: unshipped,
            id,
            technique,
            size,
            link,
            marker: self.marker,
            lit: self.lit,
            region: self.region,
            window: self.window,
            axes,
        };
        plot.show(ui, texture, self.settings, self.cursor)
    }

    /// The texture of a technique's heatmap, if one is ready, with the window it covers.
    fn texture(&self, id: TechniqueId) -> Option<Shown> {
        self.heatmaps
            .get(id)
            .map(|h| (h.texture.id(), h.key.size().window))
    }
}
