//! The cross-section: the current quantity along one line of the square, every technique
//! overlaid in its own colour.

use super::palette::technique_color;
use super::state::{Section, Settings};
use super::ticks::{pi_label, pi_marks, rad_deg};
use egui::Ui;
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};
use std::f32::consts::FRAC_PI_2;
use terminator_core::{Point, TechniqueRef};

/// Samples per curve.
const SAMPLES: usize = 256;

/// The samples of one technique's curve through `at` along `section`: (coordinate, value).
pub fn curve(
    technique: &TechniqueRef,
    settings: &Settings,
    section: Section,
    at: Point,
) -> Vec<[f64; 2]> {
    (0..SAMPLES)
        .map(|k| {
            let u = (k as f32 + 0.5) / SAMPLES as f32;
            let (coord, point) = match section {
                Section::AlongY => {
                    let y = -FRAC_PI_2 + u * std::f32::consts::PI;
                    (y, Point::new(at.x, y))
                }
                Section::AlongX => {
                    let x = u * FRAC_PI_2;
                    (x, Point::new(x, at.y))
                }
            };
            let v = technique.value_planar(settings.quantity, point, &settings.params);
            [coord as f64, v as f64]
        })
        .collect()
}

/// Draws the cross-section through `at` (the hovered or pinned point).
pub fn cross_section_ui(ui: &mut Ui, settings: &mut Settings, at: Point) {
    ui.horizontal(|ui| {
        ui.selectable_value(&mut settings.section, Section::AlongY, "Against y");
        ui.selectable_value(&mut settings.section, Section::AlongX, "Against x");
        let what = match settings.section {
            Section::AlongY => format!("at x = {}", rad_deg(at.x)),
            Section::AlongX => format!("at y = {}", rad_deg(at.y)),
        };
        let source = if settings.pinned.is_some() {
            "pinned"
        } else {
            "under the cursor"
        };
        ui.label(format!("{} {what} ({source})", settings.quantity.label()));
    });
    let section = settings.section;
    let axis = match section {
        Section::AlongY => "y = ∠(Ns, ωi)",
        Section::AlongX => "x = ∠(Ns, Ng)",
    };
    Plot::new("cross-section")
        .legend(Legend::default())
        .x_axis_label(axis)
        .x_grid_spacer(pi_marks)
        .x_axis_formatter(|m, _| pi_label(m.value))
        .include_y(0.0)
        .include_y(1.0)
        .allow_scroll(false)
        .show(ui, |plot_ui| {
            for id in settings.all_techniques() {
                let t = settings.resolve(id);
                let width = if id == settings.technique { 3.0 } else { 1.5 };
                plot_ui.line(
                    Line::new(t.name(), PlotPoints::from(curve(&t, settings, section, at)))
                        .color(technique_color(id))
                        .width(width),
                );
            }
            // Where the horizon crosses the section.
            let horizon = match section {
                Section::AlongY => FRAC_PI_2 - at.x,
                Section::AlongX => FRAC_PI_2 - at.y,
            };
            plot_ui.vline(VLine::new("horizon", horizon as f64).color(egui::Color32::GRAY));
        });
}

#[cfg(test)]
mod tests {
    use super::*;
    use terminator_core::Technique;

    #[test]
    fn curves_span_the_axis_and_stay_in_range() {
        let s = Settings::default();
        for section in [Section::AlongY, Section::AlongX] {
            for t in Technique::ALL {
                let c = curve(&t.into(), &s, section, Point::new(0.7, 0.2));
                assert_eq!(c.len(), SAMPLES);
                assert!(c.iter().all(|p| (0.0..=1.0).contains(&p[1])));
                assert!(c.windows(2).all(|w| w[0][0] < w[1][0]));
            }
        }
        // Along y at x = 0.7, harsh is 1 below the horizon y = π/2 − 0.7 and 0 above.
        let c = curve(
            &Technique::Harsh.into(),
            &s,
            Section::AlongY,
            Point::new(0.7, 0.0),
        );
        for [y, v] in c {
            assert_eq!(
                v,
                if y < (FRAC_PI_2 - 0.7) as f64 {
                    1.0
                } else {
                    0.0
                },
                "y = {y}"
            );
        }
    }
}
