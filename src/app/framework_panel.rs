//! The talk's Figure 2 for the point under the cursor (or pinned): Ng, Ns and ωi in the plane,
//! the angles x and y, the geometric horizon and the shading hemisphere, and a line for each
//! technique saying what it does there. The picture a lecturer draws on the board.

use super::palette::technique_color;
use super::state::Settings;
use egui::{
    Align2, Color32, FontId, Painter, Pos2, Rect, RichText, ScrollArea, Sense, Shape, Stroke, Ui,
    Vec2, Visuals, vec2,
};
use std::f32::consts::FRAC_PI_2;
use terminator_core::Point;

/// A unit direction at angle θ from straight up, positive to the right, in screen space.
fn dir(theta: f32) -> Vec2 {
    vec2(theta.sin(), -theta.cos())
}

/// Room between the panel's edge and the drawing, points.
const PAD: f32 = 4.0;
/// Room past the unit circle for the labels that sit on it (half a label at the largest font,
/// and a little), points.
const MARGIN: f32 = 14.0;
/// The drawing's half-width in units of its radius: the geometric horizon's line.
const HALF_WIDTH: f32 = 1.05;
/// How far along its vector a vector's label sits, in units of the radius.
const LABEL_RADIUS: f32 = 0.88;
/// The tallest the drawing gets, points.
const MAX_HEIGHT: f32 = 260.0;

/// Where the drawing sits in its rect: the origin of the three vectors and the radius.
///
/// Whatever the point, everything drawn lies within `r` of the origin (the red wedge reaches
/// straight down at x = π/2), plus the labels on the circle: so the rect must hold a circle
/// of `r + MARGIN` each way, and `HALF_WIDTH r + MARGIN` to the sides.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fit {
    /// Where Ng, Ns and ωi start.
    pub origin: Pos2,
    /// The unit length, points.
    pub r: f32,
}

impl Fit {
    /// The largest drawing that fits `rect`, centred in it.
    pub fn new(rect: Rect) -> Self {
        let room = rect.shrink(PAD + MARGIN);
        let r = (room.width() / (2.0 * HALF_WIDTH))
            .min(room.height() / 2.0)
            .max(0.0);
        Fit {
            origin: rect.center(),
            r,
        }
    }

    /// The size to allocate for the drawing in `available` room: as tall as the room (up to
    /// [`MAX_HEIGHT`]) and as wide as that height needs, but at most half the room's width.
    pub fn size(available: Vec2) -> Vec2 {
        let h = available.y.clamp(0.0, MAX_HEIGHT);
        let edge = 2.0 * (PAD + MARGIN);
        let r = ((h - edge) / 2.0).max(0.0);
        let w = 2.0 * HALF_WIDTH * r + edge;
        vec2(w.min(available.x * 0.5).max(0.0), h)
    }

    /// The font of the vector labels and the smaller one of the rest, shrunk with the drawing.
    fn fonts(self) -> (FontId, FontId) {
        let s = (self.r / 80.0).clamp(0.6, 1.0);
        (
            FontId::proportional(15.0 * s),
            FontId::proportional(13.0 * s),
        )
    }
}

/// A text shape anchored at `pos`, and its rect.
fn text(
    painter: &Painter,
    pos: Pos2,
    anchor: Align2,
    s: &str,
    font: FontId,
    color: Color32,
) -> (Shape, Rect) {
    let galley = painter.layout_no_wrap(s.to_owned(), font, color);
    let rect = anchor.anchor_size(pos, galley.size());
    (Shape::galley(rect.min, galley, color), rect)
}

fn arrow(shapes: &mut Vec<Shape>, from: Pos2, to: Pos2, stroke: Stroke, head: f32) {
    shapes.push(Shape::line_segment([from, to], stroke));
    let d = (to - from).normalized();
    let n = vec2(-d.y, d.x);
    shapes.push(Shape::convex_polygon(
        vec![
            to,
            to - d * head + n * head * 0.45,
            to - d * head - n * head * 0.45,
        ],
        stroke.color,
        Stroke::NONE,
    ));
}

fn arc(centre: Pos2, r: f32, from: f32, to: f32, stroke: Stroke) -> Shape {
    let n = 32;
    let pts: Vec<Pos2> = (0..=n)
        .map(|k| centre + dir(from + (to - from) * k as f32 / n as f32) * r)
        .collect();
    Shape::line(pts, stroke)
}

/// Turns of a label around the origin tried in turn when it overlaps one placed before.
const LABEL_STEP: f32 = 2.0 * std::f32::consts::PI / 180.0;
const LABEL_TRIES: usize = 90;

/// The rects of the labels of vectors at `angles` (Ng, Ns, ωi), of `sizes`: each centred
/// [`LABEL_RADIUS`] `r` along its vector, or, if that overlaps a label placed before it, turned
/// around the origin a couple of degrees at a time, away from the nearest label first, then
/// the other way, to the nearest place that overlaps none (the least overlap if none is free).
pub fn place_labels(origin: Pos2, r: f32, angles: [f32; 3], sizes: [Vec2; 3]) -> [Rect; 3] {
    let mut placed: Vec<(f32, Rect)> = Vec::with_capacity(3);
    for (angle, size) in angles.into_iter().zip(sizes) {
        let at = |theta: f32| Rect::from_center_size(origin + dir(theta) * r * LABEL_RADIUS, size);
        let overlap = |rect: Rect| -> f32 {
            placed
                .iter()
                .map(|(_, p)| {
                    let i = p.expand(1.0).intersect(rect);
                    if i.is_positive() { i.area() } else { 0.0 }
                })
                .sum()
        };
        // Away from the nearest label placed before, clockwise when level with it.
        let nearest = placed
            .iter()
            .map(|&(a, _)| a)
            .min_by(|a, b| (a - angle).abs().total_cmp(&(b - angle).abs()));
        let away = match nearest {
            Some(a) if angle < a => -1.0,
            _ => 1.0,
        };
        let turns = (0..=LABEL_TRIES).flat_map(|k| [away * k as f32, -away * k as f32]);
        let mut best = (f32::INFINITY, angle);
        for turn in turns {
            let theta = angle + turn * LABEL_STEP;
            let o = overlap(at(theta));
            if o < best.0 {
                best = (o, theta);
            }
            if o == 0.0 {
                break;
            }
        }
        placed.push((best.1, at(best.1)));
    }
    [placed[0].1, placed[1].1, placed[2].1]
}

/// The colours of Ng, Ns and ωi.
const NG: Color32 = Color32::from_rgb(120, 200, 255);
const NS: Color32 = Color32::from_rgb(120, 230, 140);
const WI: Color32 = Color32::from_rgb(255, 210, 90);

/// Draws the diagram for `point` and the per-technique lines. Returns the drawing's rect.
pub fn framework_ui(
    ui: &mut Ui,
    point: Point,
    settings: &Settings,
    source: super::point_source::PointSource,
) -> Rect {
    let params = &settings.params;
    let p = point.clamped();
    ui.horizontal_top(|ui| {
        let (rect, _) = ui.allocate_exact_size(Fit::size(ui.available_size()), Sense::hover());
        let shapes = diagram(ui.painter(), ui.visuals(), rect, p);
        ui.painter_at(rect).extend(shapes);
        ScrollArea::vertical()
            .id_salt("framework-lines")
            .auto_shrink([false, false])
            .show(ui, |ui| {
                ui.vertical(|ui| {
                    ui.label(
                        RichText::new(format!(
                            "x = {:.1}°, y = {:.1}°, ∠(Ng, ωi) = x + y = {:.1}° ({})",
                            p.x.to_degrees(),
                            p.y.to_degrees(),
                            (p.x + p.y).to_degrees(),
                            source.point_caption()
                        ))
                        .strong(),
                    );
                    for id in settings.listed_techniques() {
                        let line = settings.resolve(id).explain(p, params);
                        ui.label(RichText::new(line).color(technique_color(id)));
                    }
                });
            });
        rect
    })
    .inner
}

/// The shapes of the diagram for `p` in `rect`, all inside it (see [`Fit`]).
fn diagram(painter: &Painter, visuals: &Visuals, rect: Rect, p: Point) -> Vec<Shape> {
    let fit = Fit::new(rect);
    let (o, r) = (fit.origin, fit.r);
    let (label_font, font) = fit.fonts();
    let text_color = visuals.text_color();
    let mut shapes = vec![Shape::rect_filled(rect, 4.0, visuals.extreme_bg_color)];
    // The region lit through Ns but below the geometric horizon: where terminators live.
    let ns_angle = p.x;
    let wedge: Vec<Pos2> = std::iter::once(o)
        .chain((0..=24).map(|k| o + dir(FRAC_PI_2 + ns_angle * k as f32 / 24.0) * r))
        .collect();
    shapes.push(Shape::convex_polygon(
        wedge,
        Color32::from_rgba_unmultiplied(220, 80, 60, 50),
        Stroke::NONE,
    ));
    // Geometric horizon (the tangent plane of Ng) and the shading hemisphere around Ns.
    let half = HALF_WIDTH * r;
    shapes.push(Shape::line_segment(
        [o - vec2(half, 0.0), o + vec2(half, 0.0)],
        Stroke::new(1.5, text_color),
    ));
    // Its name, shortened or left out where the drawing is too small for it.
    for name in ["geometric horizon", "horizon"] {
        let (shape, at) = text(
            painter,
            o + vec2(-half, 4.0),
            Align2::LEFT_TOP,
            name,
            font.clone(),
            text_color,
        );
        if rect.shrink(PAD).contains_rect(at) {
            shapes.push(shape);
            break;
        }
    }
    let grey = |g: u8| Stroke::new(1.0, Color32::from_gray(g));
    shapes.push(arc(
        o,
        r * 0.95,
        ns_angle - FRAC_PI_2,
        ns_angle + FRAC_PI_2,
        grey(140),
    ));
    let shading_horizon = [
        o + dir(ns_angle - FRAC_PI_2) * r * 0.95,
        o + dir(ns_angle + FRAC_PI_2) * r * 0.95,
    ];
    shapes.extend(Shape::dashed_line(&shading_horizon, grey(150), 6.0, 4.0));
    // The three vectors and their labels, kept apart when two directions nearly agree.
    let wi_angle = p.x + p.y;
    let angles = [0.0, ns_angle, wi_angle];
    let head = (r * 0.1).clamp(4.0, 9.0);
    let names = [("Ng", NG), ("Ns", NS), ("ωi", WI)];
    for (angle, (_, c)) in angles.into_iter().zip(names) {
        arrow(
            &mut shapes,
            o,
            o + dir(angle) * r * 0.8,
            Stroke::new(2.5, c),
            head,
        );
    }
    let galleys = names.map(|(s, c)| painter.layout_no_wrap(s.to_owned(), label_font.clone(), c));
    let rects = place_labels(o, r, angles, galleys.clone().map(|g| g.size()));
    for ((galley, at), (_, c)) in galleys.into_iter().zip(rects).zip(names) {
        shapes.push(Shape::galley(at.min, galley, c));
    }
    // Angle arcs.
    shapes.push(arc(o, r * 0.3, 0.0, ns_angle, Stroke::new(1.5, NS)));
    let x_at = o + dir(ns_angle / 2.0) * r * 0.38;
    shapes.push(text(painter, x_at, Align2::CENTER_CENTER, "x", font.clone(), NS).0);
    shapes.push(arc(o, r * 0.45, ns_angle, wi_angle, Stroke::new(1.5, WI)));
    let y_at = o + dir(ns_angle + p.y / 2.0) * r * 0.53;
    shapes.push(text(painter, y_at, Align2::CENTER_CENTER, "y", font, WI).0);
    shapes
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::pos2;

    fn apart(rects: &[Rect]) -> bool {
        rects
            .iter()
            .enumerate()
            .all(|(i, a)| rects[i + 1..].iter().all(|b| !a.intersects(*b)))
    }

    #[test]
    fn labels_of_nearly_equal_directions_are_kept_apart() {
        let o = pos2(200.0, 150.0);
        let sizes = [vec2(19.0, 18.0), vec2(18.0, 18.0), vec2(15.0, 18.0)];
        for r in [30.0, 60.0, 110.0] {
            // y ≈ 0: Ns and ωi agree; x ≈ 0 too: all three do.
            for (x, y) in [
                (0.6, 0.0),
                (0.6, 0.01),
                (0.6, -0.03),
                (0.0, 0.0),
                (0.02, 0.0),
            ] {
                let rects = place_labels(o, r, [0.0, x, x + y], sizes);
                assert!(apart(&rects), "r = {r}, x = {x}, y = {y}: {rects:?}");
                // Still beside their arrows: within a label's size of where they would sit.
                for (rect, angle) in rects.iter().zip([0.0, x, x + y]) {
                    let home = o + dir(angle) * r * LABEL_RADIUS;
                    assert!(rect.center().distance(home) < 45.0, "{rect:?}");
                }
            }
        }
        // Directions far apart: every label where it would be without the others.
        let rects = place_labels(o, 100.0, [0.0, 0.8, 1.9], sizes);
        for (rect, angle) in rects.iter().zip([0.0, 0.8, 1.9]) {
            assert_eq!(rect.center(), o + dir(angle) * 100.0 * LABEL_RADIUS);
        }
    }

    /// Runs `f` with a painter that has fonts.
    fn with_painter(f: impl Fn(&Painter, &Visuals)) {
        let ctx = egui::Context::default();
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
            f(ui.painter(), ui.visuals());
        });
        out.textures_delta.clear();
    }

    #[test]
    fn the_drawing_stays_inside_its_rect_however_small() {
        let points = [
            Point::new(FRAC_PI_2, FRAC_PI_2),
            Point::new(FRAC_PI_2, -FRAC_PI_2),
            Point::new(0.0, FRAC_PI_2),
            Point::new(0.0, 0.0),
            Point::new(0.6, 0.5),
            Point::new(0.6, 0.0),
            Point::new(1.2, 0.9),
        ];
        with_painter(|painter, visuals| {
            for h in [40.0, 60.0, 90.0, 130.0, 200.0, 400.0] {
                for w in [120.0, 300.0, 1200.0] {
                    let size = Fit::size(vec2(w, h));
                    assert!(size.x <= w * 0.5 && size.y <= h, "{size:?} in {w} × {h}");
                    let rect = Rect::from_min_size(pos2(10.0, 20.0), size);
                    for p in points {
                        for shape in diagram(painter, visuals, rect, p) {
                            let b = shape.visual_bounding_rect();
                            assert!(
                                rect.expand(0.01).contains_rect(b),
                                "{w} × {h} at {p:?}: {b:?} outside {rect:?}"
                            );
                        }
                    }
                }
            }
        });
    }

    #[test]
    fn the_drawing_takes_the_room_it_is_given() {
        // The radius grows with the height until the width limits it.
        let r = |w: f32, h: f32| Fit::new(Rect::from_min_size(Pos2::ZERO, vec2(w, h))).r;
        assert!(r(1000.0, 100.0) < r(1000.0, 200.0));
        assert!(r(100.0, 400.0) < r(300.0, 400.0));
        let edge = 2.0 * (PAD + MARGIN);
        assert_eq!(r(1000.0, 200.0), (200.0 - edge) / 2.0);
        // The default panel (about 210 points for the tab) draws as large as the old fixed
        // layout's unclipped part.
        assert!(r(1000.0, 210.0) > 80.0);
    }
}
