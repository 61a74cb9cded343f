//! The panel under the heatmaps: a tab bar and the tab it selects. Each tab is its own panel
//! (cross-section, sphere row, metrics, claims, Figure 2, Expression); this struct picks one and says
//! what it reported back to the frame (a sphere pixel under the pointer, a metric's region).
//!
//! The panel is one height whatever the tab shows:
//! [`BOTTOM_DEFAULT_HEIGHT`](super::layout::BOTTOM_DEFAULT_HEIGHT) until the user drags its
//! edge, within [`BOTTOM_MIN_HEIGHT`](super::layout::BOTTOM_MIN_HEIGHT) and
//! [`BOTTOM_MAX_FRACTION`](super::layout::BOTTOM_MAX_FRACTION) of the room. A tab taller than
//! that
//! scrolls inside it, so the tab bar (and the heatmaps above it) never move on their own.

use super::metrics_table::{self, MetricsCache};
pub use super::point_source::PointSource;
use super::preview::{self, Previews};
use super::state::{BottomTab, Settings};
use super::textures::Heatmaps;
use super::user_panel::Editor;
use super::{claims_panel, cross_section, framework_panel};
use egui::{ScrollArea, Ui};
use std::f32::consts::FRAC_PI_4;
use terminator_core::Point;
use terminator_core::metrics::Region;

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

/// One tab of the bottom panel: its own struct in its panel's file, drawn with what the tabs
/// share, reporting into `events`.
pub trait Tab {
    /// Draws the tab.
    fn ui(
        &mut self,
        ui: &mut Ui,
        settings: &mut Settings,
        t: &mut TabInputs,
        events: &mut TabEvents,
    );
}

/// The cross-section tab (see [`cross_section::cross_section_ui`]).
pub struct CrossSectionTab;

impl Tab for CrossSectionTab {
    fn ui(&mut self, ui: &mut Ui, settings: &mut Settings, t: &mut TabInputs, _: &mut TabEvents) {
        let at = t.cursor.unwrap_or(Point::new(FRAC_PI_4, 0.0));
        let source = PointSource::of(t.cursor, t.pinned);
        cross_section::cross_section_ui(ui, settings, at, source);
    }
}

/// The sphere-row tab (see [`preview::sphere_row`]).
pub struct SphereRowTab;

impl Tab for SphereRowTab {
    fn ui(
        &mut self,
        ui: &mut Ui,
        settings: &mut Settings,
        t: &mut TabInputs,
        events: &mut TabEvents,
    ) {
        events.sphere = preview::sphere_row(ui, settings, t.previews, t.analysis);
    }
}

/// The metrics tab (see [`metrics_table::metrics_ui`]).
pub struct MetricsTab;

impl Tab for MetricsTab {
    fn ui(
        &mut self,
        ui: &mut Ui,
        settings: &mut Settings,
        t: &mut TabInputs,
        events: &mut TabEvents,
    ) {
        events.region = metrics_table::metrics_ui(ui, settings, t.metrics);
    }
}

/// The talk's claims, checked (see [`claims_panel::claims_ui`]).
pub struct ClaimsTab;

impl Tab for ClaimsTab {
    fn ui(
        &mut self,
        ui: &mut Ui,
        settings: &mut Settings,
        t: &mut TabInputs,
        events: &mut TabEvents,
    ) {
        events.region = claims_panel::claims_ui(ui, settings, t.metrics);
    }
}

/// The Figure 2 tab (see [`framework_panel::framework_ui`]).
pub struct FrameworkTab;

impl Tab for FrameworkTab {
    fn ui(&mut self, ui: &mut Ui, settings: &mut Settings, t: &mut TabInputs, _: &mut TabEvents) {
        let at = t.cursor.unwrap_or(Point::new(0.6, 0.5));
        let source = PointSource::of(t.cursor, t.pinned);
        framework_panel::framework_ui(ui, at, settings, source);
    }
}

/// The Expression tab (its state is the editor's, see [`Editor::ui`]).
pub struct ExpressionTab;

impl Tab for ExpressionTab {
    fn ui(&mut self, ui: &mut Ui, settings: &mut Settings, t: &mut TabInputs, _: &mut TabEvents) {
        t.editor.ui(ui, settings, t.heatmaps);
    }
}

/// The bottom panel: tab bar and tab.
pub struct BottomPanel {
    cross_section: CrossSectionTab,
    sphere_row: SphereRowTab,
    metrics: MetricsTab,
    claims: ClaimsTab,
    framework: FrameworkTab,
    expression: ExpressionTab,
}

impl Default for BottomPanel {
    fn default() -> Self {
        Self {
            cross_section: CrossSectionTab,
            sphere_row: SphereRowTab,
            metrics: MetricsTab,
            claims: ClaimsTab,
            framework: FrameworkTab,
            expression: ExpressionTab,
        }
    }
}

impl BottomPanel {
    /// Draws the tab bar and the selected tab, which fills the rest of the panel (scrolling
    /// when taller).
    pub fn ui(&mut self, ui: &mut Ui, settings: &mut Settings, mut t: TabInputs) -> TabEvents {
        // Wrapped, not cut: in a narrow window every tab stays reachable on a second row.
        ui.horizontal_wrapped(|ui| {
            for tab in BottomTab::ALL {
                ui.selectable_value(&mut settings.bottom_tab, tab, tab.label());
            }
        });
        let tab = settings.bottom_tab;
        let mut events = TabEvents::default();
        // Not shrunk to the contents: the panel's size is the user's, never the tab's.
        ScrollArea::vertical()
            .id_salt(("bottom-tab", tab.label()))
            .auto_shrink([false, false])
            .show(ui, |ui| {
                self.tab(tab).ui(ui, settings, &mut t, &mut events);
            });
        events
    }

    /// The struct that draws `tab`.
    fn tab(&mut self, tab: BottomTab) -> &mut dyn Tab {
        match tab {
            BottomTab::CrossSection => &mut self.cross_section,
            BottomTab::SphereRow => &mut self.sphere_row,
            BottomTab::Metrics => &mut self.metrics,
            BottomTab::Claims => &mut self.claims,
            BottomTab::Framework => &mut self.framework,
            BottomTab::Expression => &mut self.expression,
        }
    }
}
