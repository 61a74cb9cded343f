//! The panel under the heatmaps: a tab bar and the tab it selects. Each tab is its own panel
//! (cross-section, sphere row, metrics, Figure 2, Expression); this struct picks one and says
//! what it reported back to the frame (a sphere pixel under the pointer, a metric's region).
//!
//! The panel is one height whatever the tab shows: [`DEFAULT_HEIGHT`] until the user drags its
//! edge, within [`MIN_HEIGHT`] and [`MAX_FRACTION`] of the room. A tab taller than that
//! scrolls inside it, so the tab bar (and the heatmaps above it) never move on their own.

use super::metrics_table::{self, MetricsCache};
use super::preview::{self, Previews};
use super::state::Section;
use super::state::{BottomTab, Settings};
use super::textures::Heatmaps;
use super::user_panel::Editor;
use super::{cross_section, framework_panel};
use egui::{ScrollArea, Ui};
use std::f32::consts::FRAC_PI_4;
use terminator_core::Point;
use terminator_core::metrics::Region;

/// The panel's height until the user drags it, points.
pub const DEFAULT_HEIGHT: f32 = 240.0;
/// The least height the panel can be dragged to: the tab bar and a usable plot.
pub const MIN_HEIGHT: f32 = 160.0;
/// The most of the room under the menu the panel can be dragged to take.
pub const MAX_FRACTION: f32 = 0.7;

/// Where the point the tabs show comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointSource {
    /// The point under the cursor on a heatmap.
    Hovered,
    /// The pinned point (nothing hovered).
    Pinned,
    /// Neither: the tab's default point.
    Default,
}

impl PointSource {
    /// Where `cursor` (the hovered point, else the pinned one) comes from; `pinned` says it is
    /// the pinned one.
    pub fn of(cursor: Option<Point>, pinned: bool) -> Self {
        match (cursor, pinned) {
            (None, _) => PointSource::Default,
            (Some(_), true) => PointSource::Pinned,
            (Some(_), false) => PointSource::Hovered,
        }
    }

    /// The Figure 2 panel's caption for it: "pinned", "under the cursor" or "default point".
    pub fn point_caption(self) -> &'static str {
        match self {
            PointSource::Pinned => "pinned",
            PointSource::Hovered => "under the cursor",
            PointSource::Default => "default point",
        }
    }

    /// The cross-section's caption for it, the words in its parentheses: the default cuts at a
    /// default x (along y) or y (along x).
    pub fn caption(self, section: Section) -> &'static str {
        match (self, section) {
            (PointSource::Pinned, _) => "pinned",
            (PointSource::Hovered, _) => "under the cursor",
            (PointSource::Default, Section::AlongY) => "default x",
            (PointSource::Default, Section::AlongX) => "default y",
        }
    }
}

/// What the tabs read and keep besides the settings.
pub struct TabInputs<'a> {
    /// The sphere preview's textures (the sphere-row tab).
    pub previews: &'a Previews,
    /// The spheres' close-ups (the sphere-row tab).
    pub analysis: &'a super::analysis::Analyses,
    /// The metrics of every technique (the metrics tab's cache).
    pub metrics: &'a mut MetricsCache,
    /// The expression editor's state.
    pub editor: &'a mut Editor,
    /// The heatmap textures (the editor reads their clamped-cell counts).
    pub heatmaps: &'a Heatmaps,
    /// The point under the cursor, or the pinned one.
    pub cursor: Option<Point>,
    /// Whether `cursor` is the pinned point.
    pub pinned: bool,
}

/// What the selected tab reported.
#[derive(Default)]
pub struct TabEvents {
    /// The sphere pixel under the pointer in the sphere row.
    pub sphere: preview::SphereHover,
    /// The region of the metric whose header is under the pointer.
    pub region: Option<Region>,
}

/// The bottom panel: tab bar and tab.
#[derive(Default)]
pub struct BottomPanel;

impl BottomPanel {
    /// Draws the tab bar and the selected tab, which fills the rest of the panel (scrolling
    /// when taller).
    pub fn ui(&mut self, ui: &mut Ui, settings: &mut Settings, t: TabInputs) -> TabEvents {
        ui.horizontal(|ui| {
            for tab in BottomTab::ALL {
                ui.selectable_value(&mut settings.bottom_tab, tab, tab.label());
            }
        });
        let tab = settings.bottom_tab;
        // Not shrunk to the contents: the panel's size is the user's, never the tab's.
        ScrollArea::vertical()
            .id_salt(("bottom-tab", tab.label()))
            .auto_shrink([false, false])
            .show(ui, |ui| Self::tab_ui(ui, tab, settings, t))
            .inner
    }

    fn tab_ui(ui: &mut Ui, tab: BottomTab, settings: &mut Settings, t: TabInputs) -> TabEvents {
        let mut events = TabEvents::default();
        match tab {
            BottomTab::CrossSection => {
                let at = t.cursor.unwrap_or(Point::new(FRAC_PI_4, 0.0));
                let source = PointSource::of(t.cursor, t.pinned);
                cross_section::cross_section_ui(ui, settings, at, source);
            }
            BottomTab::SphereRow => {
                events.sphere = preview::sphere_row(ui, settings, t.previews, t.analysis);
            }
            BottomTab::Metrics => {
                events.region = metrics_table::metrics_ui(ui, settings, t.metrics);
            }
            BottomTab::Framework => {
                let at = t.cursor.unwrap_or(Point::new(0.6, 0.5));
                let source = PointSource::of(t.cursor, t.pinned);
                framework_panel::framework_ui(ui, at, settings, source);
            }
            BottomTab::Expression => t.editor.ui(ui, settings, t.heatmaps),
        }
        events
    }
}
