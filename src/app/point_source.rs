//! Where the point the bottom panel's tabs show comes from (the pointer on a heatmap, the
//! pinned point, or the tab's own default), and how their captions say so: its own file, read
//! by the panel and by the tabs it draws.

use super::state::Section;
use terminator_core::Point;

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
