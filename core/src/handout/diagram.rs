//! The framework diagram for print (the talk's Figure 2): Ng, Ns and ωi in their plane, the
//! angles x = ∠(Ns, Ng) and y = ∠(Ns, ωi), the geometric horizon, the shading hemisphere about
//! Ns and the wedge lit through Ns but below the geometric horizon, where the terminator
//! lives. Dark ink on white, as an SVG drawn with the `svg` crate.

use crate::Point;
use std::f32::consts::FRAC_PI_2;
use svg::Document;
use svg::node::element::path::Data;
use svg::node::element::{Definitions, Line, Marker, Path, Polygon, Text, Title};

/// The drawing's unit length, its width, and where the vectors start.
const R: f32 = 150.0;
const W: f32 = 380.0;
const O: (f32, f32) = (W / 2.0, 190.0);

/// The drawing's height for a shading normal x from Ng: the wedge below the horizon reaches
/// R sin x down, and the caption goes under it.
fn height(x: f32) -> f32 {
    O.1 + R * x.sin().max(0.12) + 44.0
}

/// Ng, Ns and ωi's colours: blue, green and orange, distinct in print and to most colour
/// vision.
const NG: &str = "#1f5fa8";
const NS: &str = "#2b8a3e";
const WI: &str = "#c26a00";
const INK: &str = "#222222";

/// The point at angle θ from straight up (positive to the right) and distance `d` from the
/// origin.
fn at(theta: f32, d: f32) -> (f32, f32) {
    (O.0 + theta.sin() * d, O.1 - theta.cos() * d)
}

fn num(v: f32) -> String {
    let s = format!("{v:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// An arc of radius `d` about the origin from angle `from` to `to` (clockwise on the page).
fn arc(d: f32, from: f32, to: f32) -> Data {
    let (a, b) = (at(from, d), at(to, d));
    let large = u8::from((to - from).abs() > std::f32::consts::PI);
    let sweep = u8::from(to > from);
    Data::new()
        .move_to(a)
        .elliptical_arc_to((d, d, 0, large, sweep, b.0, b.1))
}

fn label(text: &str, p: (f32, f32), size: f32, color: &str) -> Text {
    Text::new(text)
        .set("x", num(p.0))
        .set("y", num(p.1))
        .set("font-size", num(size))
        .set("text-anchor", "middle")
        .set("dominant-baseline", "central")
        .set("fill", color)
}

/// The arrowheads of Ng, Ns and ωi, one marker each in its colour.
fn heads() -> Definitions {
    let heads = [("ng", NG), ("ns", NS), ("wi", WI)].map(|(id, color)| {
        Marker::new()
            .set("id", format!("head-{id}"))
            .set("viewBox", "0 0 10 10")
            .set("refX", 8)
            .set("refY", 5)
            .set("markerWidth", 7)
            .set("markerHeight", 7)
            .set("orient", "auto")
            .add(
                Path::new()
                    .set("d", "M0,0 L10,5 L0,10 z")
                    .set("fill", color),
            )
    });
    heads.into_iter().fold(Definitions::new(), Definitions::add)
}

/// The diagram for `point` (clamped into the square) as an SVG document.
pub fn framework_svg(point: Point) -> String {
    let p = point.clamped();
    let (x, wi) = (p.x, p.x + p.y);
    let defs = heads();
    // The wedge lit through Ns but below the geometric horizon.
    let wedge: Vec<String> = std::iter::once(O)
        .chain((0..=24).map(|k| at(FRAC_PI_2 + x * k as f32 / 24.0, 0.95 * R)))
        .map(|(a, b)| format!("{},{}", num(a), num(b)))
        .collect();
    let half = 1.1 * R;
    let h = height(x);
    let mut doc = Document::new()
        .set("viewBox", (0.0, 0.0, W, h.ceil()))
        .set("width", W)
        .set("height", h.ceil())
        .set("font-family", "sans-serif")
        .add(Title::new(format!(
            "The framework: x = {:.0}°, y = {:.0}°, so ∠(Ng, ωi) = x + y = {:.0}°",
            p.x.to_degrees(),
            p.y.to_degrees(),
            wi.to_degrees()
        )))
        .add(defs)
        .add(
            Polygon::new()
                .set("points", wedge.join(" "))
                .set("fill", "#e8554e")
                .set("fill-opacity", 0.22),
        )
        .add(
            Line::new()
                .set("x1", num(O.0 - half))
                .set("y1", num(O.1))
                .set("x2", num(O.0 + half))
                .set("y2", num(O.1))
                .set("stroke", INK)
                .set("stroke-width", 1.5),
        )
        .add(
            label(
                "geometric horizon",
                (O.0 - half + 62.0, O.1 + 14.0),
                12.0,
                INK,
            )
            .set("text-anchor", "middle"),
        )
        .add(
            Path::new()
                .set("d", arc(0.95 * R, x - FRAC_PI_2, x + FRAC_PI_2))
                .set("fill", "none")
                .set("stroke", "#888888"),
        );
    let (s0, s1) = (at(x - FRAC_PI_2, 0.95 * R), at(x + FRAC_PI_2, 0.95 * R));
    doc = doc.add(
        Line::new()
            .set("x1", num(s0.0))
            .set("y1", num(s0.1))
            .set("x2", num(s1.0))
            .set("y2", num(s1.1))
            .set("stroke", "#888888")
            .set("stroke-dasharray", "6 4"),
    );
    for (id, theta, color, name) in [
        ("ng", 0.0, NG, "Ng"),
        ("ns", x, NS, "Ns"),
        ("wi", wi, WI, "ωi"),
    ] {
        let tip = at(theta, 0.8 * R);
        doc = doc
            .add(
                Line::new()
                    .set("x1", num(O.0))
                    .set("y1", num(O.1))
                    .set("x2", num(tip.0))
                    .set("y2", num(tip.1))
                    .set("stroke", color)
                    .set("stroke-width", 2.5)
                    .set("marker-end", format!("url(#head-{id})")),
            )
            .add(label(name, at(theta, 0.9 * R), 15.0, color).set("font-weight", 600));
    }
    angles(doc, p, h).to_string()
}

/// The arcs of x and y with their names, and the caption with the angles in degrees.
fn angles(doc: Document, p: Point, h: f32) -> Document {
    let (x, wi) = (p.x, p.x + p.y);
    doc.add(
        Path::new()
            .set("d", arc(0.3 * R, 0.0, x))
            .set("fill", "none")
            .set("stroke", NS)
            .set("stroke-width", 1.5),
    )
    .add(label("x", at(x / 2.0, 0.38 * R), 14.0, NS).set("font-style", "italic"))
    .add(
        Path::new()
            .set("d", arc(0.5 * R, x, wi))
            .set("fill", "none")
            .set("stroke", WI)
            .set("stroke-width", 1.5),
    )
    .add(label("y", at(x + p.y / 2.0, 0.58 * R), 14.0, WI).set("font-style", "italic"))
    .add(label(
        &format!(
            "x = {:.0}°,  y = {:.0}°,  ∠(Ng, ωi) = x + y = {:.0}°",
            p.x.to_degrees(),
            p.y.to_degrees(),
            wi.to_degrees()
        ),
        (W / 2.0, h - 14.0),
        13.0,
        INK,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The vectors' tips lie at their angles: Ng straight up, Ns x to its right, ωi x + y.
    #[test]
    fn the_vectors_point_along_their_angles() {
        let p = Point::new(0.5, 0.6);
        let svg = framework_svg(p);
        for theta in [0.0, 0.5, 1.1f32] {
            let tip = at(theta, 0.8 * R);
            let needle = format!("x2=\"{}\" y1=\"190\" y2=\"{}\"", num(tip.0), num(tip.1));
            assert!(svg.contains(&needle), "{needle} in {svg}");
        }
        assert!(svg.contains("x + y = 63°"), "{svg}");
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    }

    /// Everything drawn stays inside the picture, for every point of the square.
    #[test]
    fn the_drawing_stays_inside_the_picture() {
        let q = FRAC_PI_2;
        for (x, y) in [(0.0, -q), (q, q), (q, -q), (0.0, q), (0.3, 0.2)] {
            let p = Point::new(x, y).clamped();
            for theta in [0.0, p.x, p.x + p.y, p.x - FRAC_PI_2, p.x + FRAC_PI_2] {
                let (a, b) = at(theta, R);
                let h = height(p.x) - 30.0;
                assert!(
                    (0.0..=W).contains(&a) && (0.0..=h).contains(&b),
                    "{x},{y}: {a},{b}"
                );
            }
        }
    }
}
