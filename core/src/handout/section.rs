//! A cross-section for print: G against y at one x for each panel, the geometric horizon
//! x + y = π/2 marked, the legend beside the plot (never over the curves). An SVG drawn with
//! the `svg` crate, in dark ink on white.

use crate::ticks::pi_label;
use crate::{Point, Quantity, Technique, TechniqueRef};
use std::f32::consts::{FRAC_PI_2, FRAC_PI_4};
use svg::Document;
use svg::node::element::{Line, Polyline, Text, Title};

/// The plot area and the room around it.
const LEFT: f32 = 52.0;
const TOP: f32 = 16.0;
const PW: f32 = 480.0;
const PH: f32 = 240.0;
const LEGEND: f32 = 150.0;
const W: f32 = LEFT + PW + 16.0 + LEGEND;
const H: f32 = TOP + PH + 52.0;
/// Samples along y.
const SAMPLES: usize = 481;
const INK: &str = "#222222";
/// The geometric horizon's colour, apart from every curve's.
const HORIZON: &str = "#c92a2a";

/// A panel's line: colour and dashes.
fn style(t: &TechniqueRef) -> (&'static str, &'static str) {
    match t.builtin() {
        Some(Technique::None) => ("#777777", "2 3"),
        Some(Technique::Harsh) => ("#222222", ""),
        Some(Technique::Estevez) => ("#1f5fa8", ""),
        Some(Technique::Chiang) => ("#2b8a3e", ""),
        Some(Technique::DreamWorks) => ("#d9480f", ""),
        _ => ("#7048e8", "6 3"),
    }
}

fn num(v: f32) -> String {
    let s = format!("{v:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// Page position of (y, G).
fn to_page(y: f32, g: f32) -> (f32, f32) {
    (
        LEFT + (y + FRAC_PI_2) / std::f32::consts::PI * PW,
        TOP + (1.0 - g) * PH,
    )
}

fn text(s: &str, at: (f32, f32), anchor: &str) -> Text {
    Text::new(s)
        .set("x", num(at.0))
        .set("y", num(at.1))
        .set("font-size", 12)
        .set("text-anchor", anchor)
        .set("fill", INK)
}

fn line(a: (f32, f32), b: (f32, f32), color: &str) -> Line {
    Line::new()
        .set("x1", num(a.0))
        .set("y1", num(a.1))
        .set("x2", num(b.0))
        .set("y2", num(b.1))
        .set("stroke", color)
}

/// The value each of `panels` takes at (x, y) for `SAMPLES` y across [−π/2, π/2]: G, in
/// [0, 1].
pub fn samples(panels: &[TechniqueRef], p: &crate::Params, x: f32) -> Vec<Vec<(f32, f32)>> {
    panels
        .iter()
        .map(|t| {
            (0..SAMPLES)
                .map(|k| {
                    let y = -FRAC_PI_2 + std::f32::consts::PI * k as f32 / (SAMPLES - 1) as f32;
                    (y, t.value_planar(Quantity::G, Point::new(x, y), p))
                })
                .collect()
        })
        .collect()
}

/// G against y at `x` for each of `panels`, as an SVG document.
pub fn cross_section_svg(panels: &[TechniqueRef], p: &crate::Params, x: f32) -> String {
    let mut doc = Document::new()
        .set("viewBox", (0.0, 0.0, W, H))
        .set("width", W)
        .set("height", H)
        .set("font-family", "sans-serif")
        .add(Title::new(format!(
            "G against y at x = {:.0}° for {}",
            x.to_degrees(),
            panels
                .iter()
                .map(TechniqueRef::id)
                .collect::<Vec<_>>()
                .join(", ")
        )));
    // Axes, ticks and labels.
    doc = doc
        .add(line((LEFT, TOP + PH), (LEFT + PW, TOP + PH), INK))
        .add(line((LEFT, TOP), (LEFT, TOP + PH), INK));
    for k in -2..=2 {
        let y = k as f32 * FRAC_PI_4;
        let (u, v) = to_page(y, 0.0);
        doc = doc.add(line((u, v), (u, v + 5.0), INK)).add(text(
            &pi_label(f64::from(y), 4),
            (u, v + 19.0),
            "middle",
        ));
    }
    for k in 0..=4 {
        let g = k as f32 / 4.0;
        let (u, v) = to_page(-FRAC_PI_2, g);
        doc =
            doc.add(line((u - 5.0, v), (u, v), INK))
                .add(text(&num(g), (u - 8.0, v + 4.0), "end"));
    }
    doc = doc
        .add(text(
            "y = ∠(Ns, ωi)",
            (LEFT + PW / 2.0, TOP + PH + 40.0),
            "middle",
        ))
        .add(text("G", (14.0, TOP + PH / 2.0), "middle").set("font-style", "italic"));
    // The curves, and the legend beside the plot.
    for (k, (t, points)) in panels.iter().zip(samples(panels, p, x)).enumerate() {
        let (color, dash) = style(t);
        let pts: Vec<String> = points
            .iter()
            .map(|&(y, g)| {
                let (u, v) = to_page(y, g.clamp(0.0, 1.0));
                format!("{},{}", num(u), num(v))
            })
            .collect();
        let mut curve = Polyline::new()
            .set("points", pts.join(" "))
            .set("fill", "none")
            .set("stroke", color)
            .set("stroke-width", 2);
        if !dash.is_empty() {
            curve = curve.set("stroke-dasharray", dash);
        }
        doc = doc.add(curve);
        let ly = TOP + 10.0 + 20.0 * k as f32;
        let lx = LEFT + PW + 16.0;
        let mut key = line((lx, ly), (lx + 24.0, ly), color).set("stroke-width", 2);
        if !dash.is_empty() {
            key = key.set("stroke-dasharray", dash);
        }
        doc = doc
            .add(key)
            .add(text(&t.panel_label(), (lx + 30.0, ly + 4.0), "start"));
    }
    // The geometric horizon at y = π/2 − x, over the curves (harsh's drop lies on it), with
    // its own tick.
    let horizon = FRAC_PI_2 - x;
    let (hu, hv) = to_page(horizon, 0.0);
    let twelfths = f64::from(horizon) / (std::f64::consts::PI / 12.0);
    let name = if (twelfths - twelfths.round()).abs() < 1e-4 {
        pi_label(f64::from(horizon), 12)
    } else {
        format!("{horizon:.3}")
    };
    doc.add(
        line((hu, TOP), (hu, TOP + PH), HORIZON)
            .set("stroke-dasharray", "5 4")
            .set("stroke-width", 1.5),
    )
    .add(text("x + y = π/2", (hu + 6.0, TOP + PH / 2.0), "start").set("fill", HORIZON))
    .add(line((hu, hv), (hu, hv + 5.0), HORIZON))
    .add(text(&name, (hu, hv + 32.0), "middle").set("fill", HORIZON))
    .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Params;

    /// The curves are the techniques' values: harsh is 1 below the horizon and 0 past it,
    /// every value is in [0, 1], and the legend names every panel.
    #[test]
    fn the_curves_are_the_techniques_values() {
        let panels: Vec<TechniqueRef> = Technique::FIGURE_1.map(TechniqueRef::from).to_vec();
        let p = Params::default();
        let x = 0.5;
        let s = samples(&panels, &p, x);
        let harsh = &s[1];
        for &(y, g) in harsh {
            let expect = if (x + y).cos() > 1e-3 {
                1.0
            } else if (x + y).cos() < -1e-3 {
                0.0
            } else {
                g
            };
            assert_eq!(g, expect, "harsh at y = {y}");
        }
        assert!(s.iter().flatten().all(|&(_, g)| (0.0..=1.0).contains(&g)));
        let svg = cross_section_svg(&panels, &p, x);
        for t in &panels {
            assert!(svg.contains(&t.panel_label()), "{}", t.panel_label());
        }
        assert_eq!(svg.matches("<polyline").count(), panels.len());
        // The horizon at y = π/2 − x, named with its own tick, is drawn after (over) the curves.
        let at = |needle: &str| svg.rfind(needle).unwrap_or_else(|| panic!("{needle}"));
        assert!(at(HORIZON) > at("<polyline"), "the horizon under a curve");
        let svg_pi3 = cross_section_svg(&panels, &p, std::f32::consts::FRAC_PI_6);
        assert!(svg_pi3.contains("π/3"), "no tick at the horizon");
        // The legend's labels sit right of the plot area, never over the curves.
        for t in &panels {
            let label = t.panel_label();
            let end = svg.find(&label).expect("a legend label");
            let open = svg[..end].rfind("<text").expect("its element");
            let x: f32 = svg[open..end]
                .split("x=\"")
                .nth(1)
                .and_then(|r| r.split('"').next())
                .and_then(|v| v.parse().ok())
                .expect("its x");
            assert!(x > LEFT + PW, "{label} at x = {x}");
        }
    }
}
