//! Axis ticks at multiples of π/8, labelled with π, for the heatmap and cross-section plots.

use egui_plot::{GridInput, GridMark};
use std::f64::consts::PI;

/// A multiple of π/8 written with π: 0, π/8, π/4, 3π/8, π/2, −π/4, π, …
pub fn pi_label(value: f64) -> String {
    let eighths = (value / (PI / 8.0)).round() as i64;
    if ((eighths as f64) * PI / 8.0 - value).abs() > 1e-9 {
        return format!("{value:.3}");
    }
    if eighths == 0 {
        return "0".to_owned();
    }
    let sign = if eighths < 0 { "−" } else { "" };
    let n = eighths.unsigned_abs();
    let g = gcd(n, 8);
    let (num, den) = (n / g, 8 / g);
    let num = if num == 1 {
        String::new()
    } else {
        num.to_string()
    };
    if den == 1 {
        format!("{sign}{num}π")
    } else {
        format!("{sign}{num}π/{den}")
    }
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// Grid marks at multiples of π/8 (major at π/4) over the visible range, finer when zoomed in.
pub fn pi_marks(input: GridInput) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    let span = (hi - lo).abs().max(1e-9);
    // Choose a step of π/8 · 2^k so that about 4–10 marks are visible.
    let mut step = PI / 8.0;
    while span / step > 10.0 {
        step *= 2.0;
    }
    while span / step < 4.0 && step > PI / 64.0 {
        step /= 2.0;
    }
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last)
        .map(|k| GridMark {
            value: k as f64 * step,
            step_size: if (k as f64 * step / (PI / 4.0)).fract().abs() < 1e-9 {
                PI / 4.0
            } else {
                step
            },
        })
        .collect()
}

/// An angle in radians and degrees, e.g. "0.785 rad (45.0°)".
pub fn rad_deg(v: f32) -> String {
    rad_deg_within(v, std::f64::consts::FRAC_PI_2)
}

/// An angle in radians and degrees with the digits a window `span` radians wide needs to tell
/// its points apart: three decimals over the whole square, up to seven (what an f32 angle
/// holds) in a 1e-5 rad window, the degrees two fewer.
pub fn rad_deg_within(v: f32, span: f64) -> String {
    let digits = ((-span.max(1e-12).log10()).ceil() as i64 + 2).clamp(3, 7) as usize;
    let deg = digits - 2;
    format!("{v:.digits$} rad ({:.deg$}°)", v.to_degrees())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The readout's digits follow the zoom: three over the whole square, seven at 1e-5 rad,
    /// so that neighbouring pixels of a deep zoom read differently.
    #[test]
    fn a_deep_zoom_reads_with_more_digits() {
        let quarter = std::f32::consts::FRAC_PI_4;
        assert_eq!(rad_deg(quarter), "0.785 rad (45.0°)");
        assert_eq!(rad_deg_within(quarter, 0.1), "0.785 rad (45.0°)");
        assert_eq!(rad_deg_within(quarter, 0.01), "0.7854 rad (45.00°)");
        let deep = 1e-5;
        let (a, b) = (0.901_2f32, 0.901_2f32 + 3e-7);
        assert_ne!(rad_deg_within(a, deep), rad_deg_within(b, deep));
        assert_eq!(rad_deg_within(a, deep), "0.9012000 rad (51.63496°)");
    }

    #[test]
    fn labels_reduce_fractions() {
        assert_eq!(pi_label(0.0), "0");
        assert_eq!(pi_label(PI / 8.0), "π/8");
        assert_eq!(pi_label(PI / 4.0), "π/4");
        assert_eq!(pi_label(3.0 * PI / 8.0), "3π/8");
        assert_eq!(pi_label(PI / 2.0), "π/2");
        assert_eq!(pi_label(-PI / 2.0), "−π/2");
        assert_eq!(pi_label(PI), "π");
        assert_eq!(pi_label(-3.0 * PI / 4.0), "−3π/4");
        assert_eq!(pi_label(0.1), "0.100");
    }

    #[test]
    fn marks_cover_the_square() {
        let marks = pi_marks(GridInput {
            bounds: (0.0, PI / 2.0),
            base_step_size: 0.01,
        });
        let values: Vec<String> = marks.iter().map(|m| pi_label(m.value)).collect();
        assert_eq!(values, ["0", "π/8", "π/4", "3π/8", "π/2"]);
        let marks = pi_marks(GridInput {
            bounds: (-PI / 2.0, PI / 2.0),
            base_step_size: 0.01,
        });
        assert_eq!(marks.len(), 9);
    }
}
