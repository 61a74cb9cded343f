//! The three heatmap views of the centre panel, each its own struct with a `ui` method: Single
//! (one technique, large), Figure 1 (panels (a)–(e) and any extras, linked) and Compare (A, B and
//! A − B). They draw what [`super::textures::Heatmaps`] holds and report the pointer.

pub mod compare;
pub mod figure;
pub mod single;

use super::heatmap::{HeatmapPlot, LitPixels, PlotEvents};
use super::legend::Legend;
use super::state::Settings;
use super::textures::Heatmaps;
use super::user::TechniqueId;
use egui::{Id, RichText, Ui, Vec2};
use terminator_core::{Point, TechniqueRef};

pub use compare::CompareView;
pub use figure::FigureView;
pub use single::SingleView;

/// What every view draws from: the settings, the textures, and the marks laid over them.
pub struct ViewInputs<'a> {
    /// The window's settings.
    pub settings: &'a Settings,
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

impl ViewInputs<'_> {
    /// The width a colour legend takes beside the plots.
    pub const LEGEND_W: f32 = Legend::WIDTH + 8.0;

    /// One heatmap plot of `technique` showing `texture` (the technique's own unless given),
    /// with the shared marks; its label above it.
    fn plot(
        &self,
        ui: &mut Ui,
        label: String,
        (id, technique, texture): (&str, TechniqueRef, Option<egui::TextureId>),
        size: Vec2,
        link: Option<Id>,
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
        };
        plot.show(ui, texture, self.settings, self.cursor)
    }

    /// The texture of a technique's heatmap, if it is ready.
    fn texture(&self, id: TechniqueId) -> Option<egui::TextureId> {
        self.heatmaps.get(id).map(|h| h.texture.id())
    }
}
