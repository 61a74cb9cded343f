//! One colour per technique for line plots and legends.

use egui::Color32;
use terminator_core::Technique;

/// The line colour of a technique (Okabe–Ito, readable with colour-vision deficiency).
pub fn technique_color(t: Technique) -> Color32 {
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
