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

/// The line colour of a built-in technique (Okabe–Ito, readable with colour-vision deficiency).
pub fn builtin_color(t: Technique) -> Color32 {
    match t {
        Technique::None => Color32::from_rgb(160, 160, 160),
        Technique::Harsh => Color32::from_rgb(230, 159, 0),
        Technique::Estevez => Color32::from_rgb(86, 180, 233),
        Technique::Chiang => Color32::from_rgb(0, 158, 115),
        Technique::DreamWorks => Color32::from_rgb(240, 228, 66),
        Technique::Sine => Color32::from_rgb(204, 121, 167),
        Technique::Schussler => Color32::from_rgb(213, 94, 0),
        Technique::ShadingOffset => Color32::from_rgb(0, 114, 178),
        Technique::EstevezSmooth => Color32::from_rgb(120, 200, 255),
    }
}
