//! The colour legend drawn beside the heatmaps: the colour map from 0 (bottom) to 1 (top).

use egui::{Color32, ColorImage, Rect, TextureHandle, TextureOptions, Ui, Vec2, pos2, vec2};
use terminator_core::{Colormap, Quantity};

/// A cached 1×256 gradient texture for the current colour map.
#[derive(Default)]
pub struct Legend {
    texture: Option<(Colormap, TextureHandle)>,
    diverging: Option<TextureHandle>,
}

impl Legend {
    /// Width the legend takes: the bar and its labels, up to seven characters ("−5.0e−7",
    /// "−0.9399") at 12 points.
    pub const WIDTH: f32 = 80.0;

    /// Draws the legend in a column of the given height.
    pub fn ui(&mut self, ui: &mut Ui, colormap: Colormap, quantity: Quantity, height: f32) {
        let texture = match &self.texture {
            Some((c, t)) if *c == colormap => t.clone(),
            _ => {
                let t = gradient_texture(ui, "legend", colormap.lut());
                self.texture = Some((colormap, t.clone()));
                t
            }
        };
        let labels = [0.0f32, 0.25, 0.5, 0.75, 1.0].map(|v| format!("{v}"));
        draw_bar(ui, &texture, quantity.label(), &labels, height);
    }

    /// Draws the diverging legend of a difference over [−m, m].
    pub fn diverging_ui(&mut self, ui: &mut Ui, m: f32, height: f32) {
        let texture = self
            .diverging
            .get_or_insert_with(|| {
                gradient_texture(
                    ui,
                    "legend-diverging",
                    terminator_core::colormap::diverging_lut(),
                )
            })
            .clone();
        // As the exported figures write them: 0.999 and 0.5 as they are, a tiny range in
        // scientific notation (a deep zoom's 1e-6 never reads 0.000 over −0.000).
        let labels = [-m, -m / 2.0, 0.0, m / 2.0, m]
            .map(|v| terminator_core::export::montage::bar_label(v, m));
        draw_bar(ui, &texture, "A − B", &labels, height);
    }
}

/// A 1×256 texture of a colour table (every sixteenth entry, ends included), 1 in the top
/// row and 0 in the bottom one: far more steps than the bar's height in points, and within any
/// GPU's texture size.
fn gradient_texture(ui: &Ui, name: &str, lut: &terminator_core::Lut) -> TextureHandle {
    let colors = super::textures::lut_colors(lut);
    let last = colors.len() - 1;
    let pixels: Vec<_> = (0..256).rev().map(|k| colors[k * last / 255]).collect();
    let image = ColorImage::new([1, pixels.len()], pixels);
    ui.ctx().load_texture(name, image, TextureOptions::LINEAR)
}

/// A vertical gradient bar with five labels from the bottom up and a title.
fn draw_bar(ui: &mut Ui, texture: &TextureHandle, title: &str, labels: &[String; 5], height: f32) {
    let (rect, _) = ui.allocate_exact_size(vec2(Legend::WIDTH, height), egui::Sense::hover());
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
        title,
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
    for (k, label) in labels.iter().enumerate() {
        let v = k as f32 / 4.0;
        let y = bar.bottom() - v * bar.height();
        painter.line_segment(
            [pos2(bar.right(), y), pos2(bar.right() + 4.0, y)],
            egui::Stroke::new(1.0, text),
        );
        painter.text(
            pos2(bar.right() + 6.0, y),
            egui::Align2::LEFT_CENTER,
            label,
            font.clone(),
            text,
        );
    }
}
