//! One colour per technique for line plots and legends.

use super::user::TechniqueId;
use egui::Color32;
use terminator_core::Technique;

/// Colours of user techniques, in turn: saturated, apart from the built-ins' Okabe–Ito set.
const USER: [Color32; 4] = [
    Color32::from_rgb(255, 80, 160),
    Color32::from_rgb(150, 255, 90),
    Color32::from_rgb(255, 255, 255),
    Color32::from_rgb(180, 130, 255),
];

/// The line colour of a technique.
pub fn technique_color(t: TechniqueId) -> Color32 {
    match t {
        TechniqueId::Builtin(t) => builtin_color(t),
        TechniqueId::User { user } => USER[user as usize % USER.len()],
    }
}

/// The line colour of a built-in technique: its own (see [`Technique::colour`]).
pub fn builtin_color(t: Technique) -> Color32 {
    let [r, g, b] = t.colour();
    Color32::from_rgb(r, g, b)
}
