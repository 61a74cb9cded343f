//! The colour legend drawn beside the heatmaps: the colour map from 0 (bottom) to 1 (top).

use egui::{Color32, ColorImage, Rect, TextureHandle, TextureOptions, Ui, Vec2, pos2, vec2};
use terminator_core::{Colormap, Quantity};

/// A cached 1×256 gradient texture for the current colour map.
#[derive(Default)]
pub struct Legend {
    texture: Option<(Colormap, TextureHandle)>,
}

impl Legend {
    /// Width the legend takes.
    pub const WIDTH: f32 = 64.0;

    /// Draws the legend in a column of the given height.
    pub fn ui(&mut self, ui: &mut Ui, colormap: Colormap, quantity: Quantity, height: f32) {
        let texture = match &self.texture {
            Some((c, t)) if *c == colormap => t.clone(),
            _ => {
                let lut = colormap.lut();
                // Row 0 on top holds 1.
                let pixels = (0..256)
                    .map(|r| {
                        let [red, g, b] = lut.0[255 - r];
                        Color32::from_rgb(red, g, b)
                    })
                    .collect();
                let image = ColorImage::new([1, 256], pixels);
                let t = ui
                    .ctx()
                    .load_texture("legend", image, TextureOptions::LINEAR);
                self.texture = Some((colormap, t.clone()));
                t
            }
        };
        let (rect, _) = ui.allocate_exact_size(vec2(Self::WIDTH, height), egui::Sense::hover());
        let painter = ui.painter_at(rect);
        let text = ui.visuals().text_color();
        let font = egui::FontId::proportional(12.0);
        let bar = Rect::from_min_size(
            rect.min + vec2(4.0, 24.0),
            Vec2::new(16.0, (height - 48.0).max(20.0)),
        );
        painter.text(
            rect.min + vec2(4.0, 4.0),
            egui::Align2::LEFT_TOP,
            quantity.label(),
            font.clone(),
            text,
        );
        painter.image(
            texture.id(),
            bar,
            Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0)),
            Color32::WHITE,
        );
        painter.rect_stroke(
            bar,
            0.0,
            egui::Stroke::new(1.0, text),
            egui::StrokeKind::Outside,
        );
        for k in 0..=4 {
            let v = k as f32 / 4.0;
            let y = bar.bottom() - v * bar.height();
            painter.line_segment(
                [pos2(bar.right(), y), pos2(bar.right() + 4.0, y)],
                egui::Stroke::new(1.0, text),
            );
            painter.text(
                pos2(bar.right() + 6.0, y),
                egui::Align2::LEFT_CENTER,
                format!("{v}"),
                font.clone(),
                text,
            );
        }
    }
}
