//! How the window shares its room between the heatmaps and the panels around them. Wide
//! windows keep the controls on the left and the preview on the right; below
//! [`FOLD_BELOW_WIDTH`] the two fold into one panel with a tab for each, so the heatmap keeps
//! its room; below [`SHORT_BELOW_HEIGHT`] the bottom panel can take less of the height (at
//! 1024 × 700, 196 points of its default 240).

use serde::{Deserialize, Serialize};

/// The window width, in points, below which both side panels fold into one with tabs: two
/// 300-point panels would leave the heatmaps under 500.
pub const FOLD_BELOW_WIDTH: f32 = 1100.0;
/// The window height, in points, below which the bottom panel is held to
/// [`SHORT_BOTTOM_FRACTION`] of the room.
pub const SHORT_BELOW_HEIGHT: f32 = 760.0;
/// The most of a short window's room under the menu the bottom panel can take.
pub const SHORT_BOTTOM_FRACTION: f32 = 0.3;
/// The bottom panel's height until the user drags it, points.
pub const BOTTOM_DEFAULT_HEIGHT: f32 = 240.0;
/// The least height the bottom panel can be dragged to: the tab bar and a usable plot.
pub const BOTTOM_MIN_HEIGHT: f32 = 160.0;
/// The most of the room under the menu the bottom panel can be dragged to take.
pub const BOTTOM_MAX_FRACTION: f32 = 0.7;

/// Which of the folded panel's tabs shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum FoldedTab {
    /// The controls (α, δ, the technique, the overlays) and the readout.
    #[default]
    Controls,
    /// The sphere, its close-up, the changed pixels and the preview's controls.
    Preview,
}

impl FoldedTab {
    /// Both tabs, in the bar's order.
    pub const ALL: [FoldedTab; 2] = [FoldedTab::Controls, FoldedTab::Preview];

    /// The tab's name in its bar.
    pub fn label(self) -> &'static str {
        match self {
            FoldedTab::Controls => "Controls",
            FoldedTab::Preview => "Preview",
        }
    }
}

/// The arrangement for one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layout {
    /// Whether the side panels fold into one with tabs.
    pub folded: bool,
    /// The most height the bottom panel can be dragged to, points.
    pub bottom_max: f32,
}

impl Layout {
    /// The arrangement for a window of `width` × `height` points with `room` points of height
    /// under its menu, tour and status bars.
    pub fn for_window(width: f32, height: f32, room: f32) -> Self {
        let fraction = if height < SHORT_BELOW_HEIGHT {
            SHORT_BOTTOM_FRACTION
        } else {
            BOTTOM_MAX_FRACTION
        };
        Self {
            folded: width < FOLD_BELOW_WIDTH,
            bottom_max: (room * fraction).max(BOTTOM_MIN_HEIGHT),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panels_fold_below_the_width_and_the_bottom_shrinks_below_the_height() {
        let wide = Layout::for_window(1360.0, 860.0, 812.0);
        assert!(!wide.folded);
        assert_eq!(wide.bottom_max, 812.0 * BOTTOM_MAX_FRACTION);
        let laptop = Layout::for_window(1024.0, 700.0, 652.0);
        assert!(laptop.folded);
        assert_eq!(laptop.bottom_max, 652.0 * SHORT_BOTTOM_FRACTION);
        let small = Layout::for_window(800.0, 560.0, 512.0);
        assert!(small.folded);
        assert_eq!(small.bottom_max, BOTTOM_MIN_HEIGHT);
        assert!(!Layout::for_window(FOLD_BELOW_WIDTH, 900.0, 850.0).folded);
        // Never less than the bottom panel's least height, however short the window.
        assert_eq!(
            Layout::for_window(600.0, 100.0, 50.0).bottom_max,
            BOTTOM_MIN_HEIGHT
        );
    }
}
