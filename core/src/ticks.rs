//! Axis ticks for any window of the square: multiples of π/8 (down to π/64) while at least
//! three fit, then decimal radians at 1, 2, 2.5 or 5 × 10ᵏ with the angle in degrees beside them,
//! so a deep zoom is labelled as well as the whole square.

use std::f64::consts::PI;

/// One labelled tick.
#[derive(Clone, Debug, PartialEq)]
pub struct Tick {
    /// Where it is, radians.
    pub value: f64,
    /// Its label: "3π/8", or "0.5025 (28.79°)" in a deep zoom.
    pub label: String,
    /// The spacing of the set it belongs to, radians (π/8, 0.0025, …).
    pub step: f64,
}

/// Ticks over [lo, hi]: the finest evenly spaced set with 3 to `max` ticks (with `max` of 2 or
/// less, the outermost two of those for 3). Multiples of π/2ᵏ (k ≤ 6) are preferred while one of them
/// fits; below that, decimal steps of 1, 2, 2.5 or 5 × 10ᵏ. Where no step gives 3 to `max` (a jump
/// in a small `max`), the finest with at most `max`. Values within 1e-12 of zero are 0.
pub fn axis_ticks(lo: f64, hi: f64, max: usize) -> Vec<Tick> {
    axis_ticks_in(lo, hi, max, true)
}

/// The finest multiple of π the axes label: π/64.
const FINEST_PI: f64 = PI / 64.0;

/// Whether [lo, hi] holds three multiples of π/64, the finest π set [`axis_ticks`] labels.
pub fn pi_fits(lo: f64, hi: f64) -> bool {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    (hi / FINEST_PI + 1e-9).floor() - (lo / FINEST_PI - 1e-9).ceil() >= 2.0
}

/// Whether both axes of a window, x over `x` and y over `y`, may be labelled in multiples of
/// π: only where both hold three, so that the two axes of a plot never speak differently (x
/// in 0.74 (42.4°) beside y in 15π/64).
pub fn pi_on_both(x: (f64, f64), y: (f64, f64)) -> bool {
    pi_fits(x.0, x.1) && pi_fits(y.0, y.1)
}

/// [`axis_ticks`], with multiples of π only where `pi` allows them (see [`pi_on_both`]).
pub fn axis_ticks_in(lo: f64, hi: f64, max: usize, pi: bool) -> Vec<Tick> {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    if max <= 2 {
        // The two outermost of a set of three or so: the ends where they are multiples.
        let mut t = axis_ticks_in(lo, hi, 3, pi);
        if t.len() > 2 {
            t.drain(1..t.len() - 1);
        }
        return t;
    }
    let max = max as i64;
    let min = 3.min(max);
    let count = |step: f64| ((hi / step + 1e-9).floor() - (lo / step - 1e-9).ceil()) as i64 + 1;
    let pi_steps = (1..=6).map(|k| (PI / f64::from(1u32 << k), Some(1u64 << k)));
    let span = (hi - lo).max(1e-300);
    let top = span.log10().floor() as i32 + 1;
    let decimal_steps = (0..40).flat_map(|d| {
        let e = top - d;
        [5.0, 2.5, 2.0, 1.0].map(|m| (m * 10f64.powi(e), None))
    });
    // Coarse to fine within each family; the finest that fits wins, π first.
    let fits = |steps: &mut dyn Iterator<Item = (f64, Option<u64>)>, lo_count: i64| {
        steps
            .take_while(|&(step, _)| count(step) <= max)
            .filter(|&(step, _)| count(step) >= lo_count)
            .last()
    };
    let pi_set = if pi {
        fits(&mut pi_steps.clone(), min)
    } else {
        None
    };
    let chosen = pi_set
        .or_else(|| fits(&mut decimal_steps.clone(), min))
        .or_else(|| fits(&mut decimal_steps.clone(), 1));
    match chosen {
        Some((step, _)) => marks(lo, hi, step),
        None => Vec::new(),
    }
}

/// Three ticks spread across [lo, hi], for an axis too short for three of [`axis_ticks`]'
/// sets (whose steps jump up to 2.5× at a time, so a long deep-zoom label can fit three times
/// across an axis that no set labels three times): multiples c − k s, c, c + k s of a fine
/// step s, c the one nearest the middle and k as large as the range allows. s is the
/// power of ten 10 to 100 times finer than the span, so the labels carry no more digits than
/// the fine set's; k is never a multiple of ten, so every label is written with the digits of
/// its spacing k s. Empty where the range holds no three (a span of zero).
pub fn spread_ticks(lo: f64, hi: f64) -> Vec<Tick> {
    spread_ticks_within(lo, hi, lo, hi, 0)
}

/// [`spread_ticks`] for [lo, hi] with the ticks inside [a, b], a part of it (the range less
/// room for the end labels), and the fine step `finer` (at most 2) powers of ten finer: the
/// step is the whole range's, so that the labels carry no more digits than there, or one more
/// where the part is too tight for three at that step.
pub fn spread_ticks_within(lo: f64, hi: f64, a: f64, b: f64, finer: u32) -> Vec<Tick> {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    let span = hi - lo;
    let (a, b) = (a.max(lo), b.min(hi));
    if !(span > 0.0 && span.is_finite() && b > a) {
        return Vec::new();
    }
    let (lo, hi) = (a, b);
    // A span a rounding below a power of ten counts as that power.
    let decade = (span.log10() + 1e-9).floor() as i32;
    let s = 10f64.powi(decade - 1 - finer.min(2) as i32);
    let room = |d: f64| (d / s + 1e-9).floor().max(0.0) as i64;
    // The middle tick nearest the middle: the spacings that fit about a tick are those that
    // fit about any tick nearer the middle, as the range is symmetric about it.
    let c = (0.5 * (lo + hi) / s).round() * s;
    let mut k = room(hi - c).min(room(c - lo));
    while k > 0 && k % 10 == 0 {
        k -= 1;
    }
    if k == 0 {
        return Vec::new();
    }
    let step = k as f64 * s;
    [c - step, c, c + step]
        .into_iter()
        .map(|v| {
            let value = if v.abs() < 1e-12 {
                0.0
            } else {
                v.clamp(lo, hi)
            };
            Tick {
                value,
                label: label(value, step),
                step,
            }
        })
        .collect()
}

/// The label of the tick at `value` in a set spaced `step` apart: with π where the step is
/// π/2ᵏ (k ≤ 6), else the decimal radians with the angle in degrees.
pub fn label(value: f64, step: f64) -> String {
    let den = PI / step;
    let k = den.round();
    if (den - k).abs() < 1e-6 * k.max(1.0)
        && (1.0..=64.0).contains(&k)
        && (k as u64).is_power_of_two()
    {
        pi_label(value, k as u64)
    } else {
        decimal_label(value, step)
    }
}

/// The multiples of `step` in [lo, hi], labelled.
fn marks(lo: f64, hi: f64, step: f64) -> Vec<Tick> {
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k as f64 * step;
            // Multiples a rounding outside the range are its ends.
            let value = if v.abs() < 1e-12 {
                0.0
            } else {
                v.clamp(lo, hi)
            };
            Tick {
                value,
                label: label(value, step),
                step,
            }
        })
        .collect()
}

/// A multiple of π/`den` written with π: 0, π/8, 3π/8, −π/4, π/2, 5π/64, …
pub fn pi_label(value: f64, den: u64) -> String {
    let k = (value / (PI / den as f64)).round() as i64;
    if k == 0 {
        return "0".to_owned();
    }
    let sign = if k < 0 { "−" } else { "" };
    let n = k.unsigned_abs();
    let g = gcd(n, den);
    let (num, den) = (n / g, den / g);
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

/// A decimal tick: as many digits as the step needs, then the angle in degrees.
fn decimal_label(value: f64, step: f64) -> String {
    // The fewest digits that write every multiple of the step (2.5 × 10ᵏ needs one more): the
    // step in units of the last digit is a whole number of them, to a part in a million of
    // itself (a step a rounding below 10⁻⁶ still needs its six digits).
    let digits = (0..=20)
        .find(|&d| {
            let scaled = step * 10f64.powi(d);
            let whole = scaled.round();
            whole >= 1.0 && (scaled - whole).abs() < 1e-6 * scaled
        })
        .unwrap_or(20) as usize;
    let degrees = value.to_degrees();
    let deg_digits = digits.saturating_sub(1).min(12);
    let minus = |s: String| s.replacen('-', "−", 1);
    minus(format!(
        "{value:.digits$} ({})",
        minus(format!("{degrees:.deg_digits$}°"))
    ))
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// The range ±m a diverging colour bar spans for differences up to `largest` in magnitude:
/// the least of 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 × 10ᵏ at or above it, so that the bar's
/// five labels (±m, ±m/2, 0) read as round numbers (±1 and ±0.5, not ±0.9984 and ±0.4992) and
/// the largest difference takes at least three quarters of the bar's strongest colour (the
/// widest step, 1.5 to 2, is 4/3). At least 1e-6 (a
/// difference of zero, or NaN, spans ±1e-6).
pub fn bar_range(largest: f32) -> f32 {
    const STEPS: [f64; 11] = [1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0];
    let m = f64::from(largest.abs());
    if m.is_nan() || m <= 1e-6 {
        return 1e-6;
    }
    if m.is_infinite() {
        return f32::MAX;
    }
    let decade = 10f64.powi(m.log10().floor() as i32);
    let step = STEPS
        .iter()
        .map(|s| s * decade)
        // A rounding below a step counts as that step (0.3 is 0.30000001 in f32).
        .find(|&v| v >= m * (1.0 - 1e-6))
        .unwrap_or(10.0 * decade);
    step as f32
}

#[cfg(test)]
mod tests {
    /// Whether a tick set is in multiples of π/2ᵏ.
    fn in_pi(ticks: &[Tick]) -> bool {
        ticks
            .first()
            .is_some_and(|t| (1..=6).any(|k| (t.step - PI / f64::from(1u32 << k)).abs() < 1e-12))
    }

    #[test]
    fn both_axes_of_a_window_speak_in_pi_or_neither_does() {
        // The ×15 window that read 15π/64 up and 0.74 (42.4°) across: its x holds two
        // multiples of π/64, its y (twice as tall) five.
        let w = crate::Window::new(0.6876, 0.7923, 0.5953, 0.8047).unwrap();
        assert!(!pi_fits(w.x0, w.x1) && pi_fits(w.y0, w.y1));
        assert!(!pi_on_both((w.x0, w.x1), (w.y0, w.y1)));
        assert!(!in_pi(&axis_ticks_in(
            w.y0,
            w.y1,
            9,
            pi_on_both((w.x0, w.x1), (w.y0, w.y1))
        )));
        assert!(in_pi(&axis_ticks(w.y0, w.y1, 9)), "alone, y would be in π");
        // Across zooms and places: the two axes agree.
        for zoom in [1.0, 2.0, 4.0, 7.0, 15.0, 30.0, 60.0, 200.0] {
            for k in 0..40 {
                let (x, y) = (
                    0.05 + 1.4 * f64::from(k) / 40.0,
                    -1.2 + 2.4 * f64::from(k % 7) / 7.0,
                );
                let (hx, hy) = (0.25 * PI / zoom, 0.5 * PI / zoom);
                let Ok(w) = crate::Window::new(x - hx, x + hx, y - hy, y + hy) else {
                    continue;
                };
                let pi = pi_on_both((w.x0, w.x1), (w.y0, w.y1));
                let (tx, ty) = (
                    axis_ticks_in(w.x0, w.x1, 9, pi),
                    axis_ticks_in(w.y0, w.y1, 9, pi),
                );
                assert_eq!(
                    in_pi(&tx),
                    in_pi(&ty),
                    "×{zoom} at ({x:.2}, {y:.2}): {tx:?} / {ty:?}"
                );
                assert_eq!(in_pi(&tx), pi, "×{zoom} at ({x:.2}, {y:.2})");
            }
        }
        // The whole square is in π on both.
        assert!(pi_on_both((0.0, FRAC_PI_2), (-FRAC_PI_2, FRAC_PI_2)));
    }

    #[test]
    fn a_colour_bar_spans_the_next_round_range() {
        for (largest, m) in [
            (0.9984, 1.0),
            (0.9812, 1.0),
            (0.5, 0.5),
            (0.52, 0.6),
            (1.3e-5, 1.5e-5),
            (0.3, 0.3),
            (0.031, 0.04),
            (1.0, 1.0),
            (7.0, 8.0),
        ] {
            let got = bar_range(largest);
            assert!((got - m).abs() <= 1e-6 * m, "{largest} → {got}, not {m}");
        }
        // Never below the largest difference, never above it by more than the widest step
        // (1.5 to 2, 3 to 4, 6 to 8: 4/3), and at least 1e-6.
        let mut v = 1e-7f32;
        while v < 1e4 {
            let m = bar_range(v);
            assert!(
                m >= v * (1.0 - 1e-6) && m <= 1.3334 * v.max(1e-6),
                "{v} → {m}"
            );
            assert_eq!(bar_range(-v), m);
            v *= 1.013;
        }
        assert_eq!(bar_range(0.0), 1e-6);
        assert_eq!(bar_range(f32::NAN), 1e-6);
        assert!(bar_range(f32::INFINITY).is_finite());
    }

    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn labels(t: &[Tick]) -> Vec<&str> {
        t.iter().map(|t| t.label.as_str()).collect()
    }

    /// A step a rounding off a power of ten, as a window's width divided up gives, needs the
    /// digits of that power: never none (the status bar once read "x 1 (52°) to 1 (52°)").
    #[test]
    fn a_step_a_rounding_below_a_power_of_ten_keeps_its_digits() {
        for (step, digits) in [
            (1e-6, 6),
            (1e-6 * (1.0 - 1e-12), 6),
            (1e-6 * (1.0 + 1e-12), 6),
            (2.5e-7, 8),
            (0.1 * (1.0 - 1e-13), 1),
        ] {
            let l = label(0.901_234_567_8, step);
            let value = l.split(' ').next().unwrap_or_default();
            let got = value.split('.').nth(1).map_or(0, str::len);
            assert_eq!(got, digits, "{l} at step {step:e}");
        }
    }

    #[test]
    fn a_label_follows_from_its_value_and_step() {
        for t in axis_ticks(0.0, PI / 2.0, 5)
            .into_iter()
            .chain(axis_ticks(0.5012, 0.5041, 5))
            .chain(axis_ticks(-1e-4, 1e-4, 4))
        {
            assert_eq!(label(t.value, t.step), t.label, "{t:?}");
        }
        assert_eq!(label(3.0 * PI / 8.0, PI / 8.0), "3π/8");
        assert_eq!(label(0.5025, 0.0025), "0.5025 (28.791°)");
    }

    #[test]
    fn the_whole_square_is_labelled_in_eighths_of_pi() {
        let x = axis_ticks(0.0, PI / 2.0, 5);
        assert_eq!(labels(&x), ["0", "π/8", "π/4", "3π/8", "π/2"]);
        assert_eq!(labels(&axis_ticks(0.0, PI / 2.0, 3)), ["0", "π/4", "π/2"]);
        assert_eq!(labels(&axis_ticks(0.0, PI / 2.0, 2)), ["0", "π/2"]);
        let y = axis_ticks(-PI / 2.0, PI / 2.0, 5);
        assert_eq!(labels(&y), ["−π/2", "−π/4", "0", "π/4", "π/2"]);
    }

    #[test]
    fn zooming_in_goes_to_finer_multiples_of_pi_then_to_decimals() {
        let t = axis_ticks(0.3, 0.5, 5);
        assert_eq!(labels(&t), ["7π/64", "π/8", "9π/64", "5π/32"]);
        // Narrower than three π/64 steps: decimals with degrees.
        let t = axis_ticks(0.5, 0.52, 5);
        assert_eq!(labels(&t)[0], "0.500 (28.65°)");
        assert!(t.len() >= 3 && t.len() <= 5, "{t:?}");
        // A window of 1e-5 rad still has at least three labelled ticks, distinct.
        for lo in [0.0, 0.4, 1.0, 1.570786] {
            let t = axis_ticks(lo, lo + 1e-5, 5);
            assert!((3..=5).contains(&t.len()), "{lo}: {t:?}");
            for w in t.windows(2) {
                assert!(w[0].value < w[1].value && w[0].label != w[1].label, "{t:?}");
            }
            assert!(
                t.iter().all(|t| (lo..=lo + 1e-5).contains(&t.value)),
                "{t:?}"
            );
        }
        assert_eq!(axis_ticks(-0.2, -0.1, 5)[0].label, "−0.200 (−11.46°)");
    }

    /// Spread ticks: three, evenly spaced, inside the range and reaching at least 40 % of the
    /// way to each end, labelled with the fine step's digits, at every scale and place.
    #[test]
    fn spread_ticks_are_three_evenly_spaced_across_the_range() {
        let mut span = 3.0;
        while span > 1e-6 {
            for lo in [-1.5, -0.3, -0.5 * span, 0.0, PI / 4.0, PI / 2.0 - span] {
                let hi = lo + span;
                let t = spread_ticks(lo, hi);
                assert_eq!(t.len(), 3, "{lo} + {span}: {t:?}");
                let step = t[0].step;
                assert!(
                    (t[1].value - t[0].value - step).abs() < 1e-9 * span,
                    "{t:?}"
                );
                assert!(
                    (t[2].value - t[1].value - step).abs() < 1e-9 * span,
                    "{t:?}"
                );
                assert!(t.iter().all(|t| (lo..=hi).contains(&t.value)), "{t:?}");
                assert!(t[0].value - lo <= 0.6 * 0.5 * span, "{lo} + {span}: {t:?}");
                assert!(hi - t[2].value <= 0.6 * 0.5 * span, "{lo} + {span}: {t:?}");
                let fine = 10f64.powi((span.log10() + 1e-9).floor() as i32 - 1);
                for t in &t {
                    assert_eq!(t.label, label(t.value, fine), "{t:?}");
                    assert_eq!(t.label, label(t.value, t.step));
                }
            }
            span *= 0.77;
        }
        // A part 8.2 fine steps wide, its middle 0.2 steps off one: 3 steps apart, and one
        // power of ten finer, 39 of its steps.
        let (lo, hi) = (0.609_996_116_6, 0.610_006_116_6);
        let (a, b) = (lo + 0.9e-6, hi - 0.9e-6);
        let coarse = spread_ticks_within(lo, hi, a, b, 0);
        assert!((coarse[0].step - 3e-6).abs() < 1e-15, "{coarse:?}");
        assert_eq!(coarse[1].label, "0.610001 (34.95048°)");
        let fine = spread_ticks_within(lo, hi, a, b, 1);
        assert!((fine[0].step - 3.9e-6).abs() < 1e-15, "{fine:?}");
        assert_eq!(fine[0].label, "0.6099972 (34.950265°)");
        assert!(fine.iter().all(|t| (a..=b).contains(&t.value)), "{fine:?}");
        assert!(spread_ticks(0.5, 0.5).is_empty());
        assert!(spread_ticks(0.5, f64::NAN).is_empty());
        // Within a part of the range: the whole range's digits, the part's room.
        let t = spread_ticks_within(0.785_393, 0.785_403, 0.785_395, 0.785_401, 0);
        let l: Vec<&str> = t.iter().map(|t| t.label.as_str()).collect();
        assert_eq!(
            l,
            [
                "0.785395 (44.99982°)",
                "0.785398 (44.99999°)",
                "0.785401 (45.00016°)"
            ]
        );
        let t = spread_ticks(0.785_393, 0.785_403);
        let l: Vec<&str> = t.iter().map(|t| t.label.as_str()).collect();
        assert_eq!(
            l,
            [
                "0.785393 (44.99970°)",
                "0.785398 (44.99999°)",
                "0.785403 (45.00028°)"
            ]
        );
    }

    /// Three to `max` ticks at every scale for `max` ≥ 5 (consecutive steps are at most 2×
    /// apart); with `max` = 3 a jump can leave two.
    #[test]
    fn between_three_and_max_at_every_scale() {
        let mut span = PI;
        while span > 1e-6 {
            for lo in [-1.5, -0.3, 0.0, 0.77] {
                for max in [3, 5, 8] {
                    let t = axis_ticks(lo, lo + span, max);
                    let least = if max >= 5 { 3 } else { 2 };
                    assert!(
                        (least..=max).contains(&t.len()),
                        "{lo} + {span}, max {max}: {t:?}"
                    );
                }
            }
            span *= 0.83;
        }
    }
}
