//! The panel under the heatmaps: a tab bar and the tab it selects. Each tab is its own panel
//! (cross-section, sphere row, metrics, Figure 2, Expression); this struct picks one and says
//! what it reported back to the frame (a sphere pixel under the pointer, a metric's region).

use super::metrics_table::{self, MetricsCache};
use super::preview::{self, Previews};
use super::state::{BottomTab, Settings};
use super::textures::Heatmaps;
use super::user_panel::Editor;
use super::{cross_section, framework_panel};
use egui::Ui;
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

/// The bottom panel: tab bar and tab.
#[derive(Default)]
pub struct BottomPanel;

impl BottomPanel {
    /// Draws the tab bar and the selected tab.
    pub fn ui(&mut self, ui: &mut Ui, settings: &mut Settings, t: TabInputs) -> TabEvents {
        ui.horizontal(|ui| {
            for tab in BottomTab::ALL {
                ui.selectable_value(&mut settings.bottom_tab, tab, tab.label());
            }
        });
        let mut events = TabEvents::default();
        match settings.bottom_tab {
            BottomTab::CrossSection => {
                let at = t.cursor.unwrap_or(Point::new(FRAC_PI_4, 0.0));
                cross_section::cross_section_ui(ui, settings, at);
            }
            BottomTab::SphereRow => {
                events.sphere = preview::sphere_row(ui, settings, t.previews, t.analysis);
            }
            BottomTab::Metrics => {
                events.region = metrics_table::metrics_ui(ui, settings, t.metrics);
            }
            BottomTab::Framework => {
                let at = t.cursor.unwrap_or(Point::new(0.6, 0.5));
                framework_panel::framework_ui(ui, at, settings, t.pinned);
            }
            BottomTab::Expression => t.editor.ui(ui, settings, t.heatmaps),
        }
        events
    }
}
