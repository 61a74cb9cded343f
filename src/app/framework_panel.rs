//! The talk's Figure 2 for the point under the cursor (or pinned): Ng, Ns and ωi in the plane,
//! the angles x and y, the geometric horizon and the shading hemisphere, and a line for each
//! technique saying what it does there. The picture a lecturer draws on the board.

use super::palette::technique_color;
use super::state::Settings;
use egui::{
    Align2, Color32, FontId, Pos2, Rect, RichText, Sense, Shape, Stroke, Ui, Vec2, pos2, vec2,
};
use std::f32::consts::FRAC_PI_2;
use terminator_core::Point;

/// A unit direction at angle θ from straight up, positive to the right, in screen space.
fn dir(theta: f32) -> Vec2 {
    vec2(theta.sin(), -theta.cos())
}

fn arrow(painter: &egui::Painter, from: Pos2, to: Pos2, stroke: Stroke) {
    painter.line_segment([from, to], stroke);
    let d = (to - from).normalized();
    let n = vec2(-d.y, d.x);
    let head = 9.0;
    painter.add(Shape::convex_polygon(
        vec![
            to,
            to - d * head + n * head * 0.45,
            to - d * head - n * head * 0.45,
        ],
        stroke.color,
        Stroke::NONE,
    ));
}

fn arc(painter: &egui::Painter, centre: Pos2, r: f32, from: f32, to: f32, stroke: Stroke) {
    let n = 32;
    let pts: Vec<Pos2> = (0..=n)
        .map(|k| centre + dir(from + (to - from) * k as f32 / n as f32) * r)
        .collect();
    painter.add(Shape::line(pts, stroke));
}

/// Draws the diagram for `point` and the per-technique lines.
pub fn framework_ui(ui: &mut Ui, point: Point, settings: &Settings, pinned: bool) {
    let params = &settings.params;
    let p = point.clamped();
    ui.horizontal_top(|ui| {
        let side = ui.available_height().clamp(120.0, 260.0);
        let (rect, _) = ui.allocate_exact_size(vec2(side * 1.6, side), Sense::hover());
        draw(ui, rect, p);
        ui.vertical(|ui| {
            ui.label(
                RichText::new(format!(
                    "x = {:.1}°, y = {:.1}°, ∠(Ng, ωi) = x + y = {:.1}° ({})",
                    p.x.to_degrees(),
                    p.y.to_degrees(),
                    (p.x + p.y).to_degrees(),
                    if pinned { "pinned" } else { "under the cursor" }
                ))
                .strong(),
            );
            for id in settings.all_techniques() {
                let t = settings.resolve(id);
                ui.label(RichText::new(t.explain(p, params)).color(technique_color(id)));
            }
        });
    });
}

fn draw(ui: &Ui, rect: Rect, p: Point) {
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    painter.rect_filled(rect, 4.0, visuals.extreme_bg_color);
    let text = visuals.text_color();
    let o = pos2(rect.center().x, rect.bottom() - rect.height() * 0.36);
    let r = rect.height() * 0.56;
    let font = FontId::proportional(13.0);
    // The region lit through Ns but below the geometric horizon: where terminators live.
    let ns_angle = p.x;
    let wedge: Vec<Pos2> = std::iter::once(o)
        .chain((0..=24).map(|k| o + dir(FRAC_PI_2 + ns_angle * k as f32 / 24.0) * r))
        .collect();
    painter.add(Shape::convex_polygon(
        wedge,
        Color32::from_rgba_unmultiplied(220, 80, 60, 50),
        Stroke::NONE,
    ));
    // Geometric horizon (the tangent plane of Ng) and the shading hemisphere around Ns.
    painter.line_segment(
        [o - vec2(r * 1.05, 0.0), o + vec2(r * 1.05, 0.0)],
        Stroke::new(1.5, text),
    );
    painter.text(
        o + vec2(-r * 1.05, 4.0),
        Align2::LEFT_TOP,
        "geometric horizon",
        font.clone(),
        text,
    );
    arc(
        &painter,
        o,
        r * 0.95,
        ns_angle - FRAC_PI_2,
        ns_angle + FRAC_PI_2,
        Stroke::new(1.0, Color32::from_gray(140)),
    );
    let shading_horizon = [
        o + dir(ns_angle - FRAC_PI_2) * r * 0.95,
        o + dir(ns_angle + FRAC_PI_2) * r * 0.95,
    ];
    painter.add(Shape::dashed_line(
        &shading_horizon,
        Stroke::new(1.0, Color32::from_gray(150)),
        6.0,
        4.0,
    ));
    // The three vectors.
    let ng_c = Color32::from_rgb(120, 200, 255);
    let ns_c = Color32::from_rgb(120, 230, 140);
    let wi_c = Color32::from_rgb(255, 210, 90);
    let wi_angle = p.x + p.y;
    arrow(&painter, o, o + dir(0.0) * r * 0.8, Stroke::new(2.5, ng_c));
    arrow(
        &painter,
        o,
        o + dir(ns_angle) * r * 0.8,
        Stroke::new(2.5, ns_c),
    );
    arrow(
        &painter,
        o,
        o + dir(wi_angle) * r * 0.8,
        Stroke::new(2.5, wi_c),
    );
    let label = |angle: f32, s: &str, c: Color32| {
        painter.text(
            o + dir(angle) * r * 0.88,
            Align2::CENTER_CENTER,
            s,
            FontId::proportional(15.0),
            c,
        );
    };
    label(0.0, "Ng", ng_c);
    label(ns_angle, "Ns", ns_c);
    label(wi_angle, "ωi", wi_c);
    // Angle arcs.
    arc(&painter, o, r * 0.3, 0.0, ns_angle, Stroke::new(1.5, ns_c));
    painter.text(
        o + dir(ns_angle / 2.0) * r * 0.38,
        Align2::CENTER_CENTER,
        "x",
        font.clone(),
        ns_c,
    );
    arc(
        &painter,
        o,
        r * 0.45,
        ns_angle,
        wi_angle,
        Stroke::new(1.5, wi_c),
    );
    painter.text(
        o + dir(ns_angle + p.y / 2.0) * r * 0.53,
        Align2::CENTER_CENTER,
        "y",
        font,
        wi_c,
    );
}
