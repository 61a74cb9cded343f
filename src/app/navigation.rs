//! Moving about the square as in an image or map viewer: the wheel (or a pinch) zooms about
//! the pointer, a drag pans, Home or a double-click shows the whole square again. The window
//! never leaves the square and never gets narrower than [`Window::MIN_SPAN`] on either axis,
//! so a plot is never empty and its values stay exact (the core evaluates any window in f64
//! cell centres).

use egui::{Pos2, Rect, Vec2};
use terminator_core::Window;
use terminator_core::ticks::label;

/// Points of wheel scrolling that halve or double the window: a notch of a mouse wheel (about
/// 50 points in egui) zooms by about a fifth.
pub const SCROLL_PER_DOUBLING: f64 = 150.0;

/// `w` scaled by `factor` about the point `at` (factor < 1 zooms in), kept inside the square:
/// the point under the pointer stays under it unless an edge of the square stops the window.
/// Both axes scale together, so the panel's shape is kept; the factor is limited so neither
/// side drops below [`Window::MIN_SPAN`] nor grows beyond the square.
pub fn zoomed(w: Window, at: [f64; 2], factor: f64) -> Window {
    let full = Window::FULL;
    if !factor.is_finite() || factor <= 0.0 {
        return w;
    }
    let least = (Window::MIN_SPAN / w.width()).max(Window::MIN_SPAN / w.height());
    let most = (full.width() / w.width()).min(full.height() / w.height());
    let f = factor.clamp(least.min(1.0), most.max(1.0));
    if f >= most * (1.0 - 1e-12) {
        return full;
    }
    let [ax, ay] = [at[0].clamp(w.x0, w.x1), at[1].clamp(w.y0, w.y1)];
    let x0 = ax - (ax - w.x0) * f;
    let y0 = ay - (ay - w.y0) * f;
    inside(x0, w.width() * f, y0, w.height() * f)
}

/// `w` moved by (dx, dy) radians, stopped at the square's edges.
pub fn panned(w: Window, dx: f64, dy: f64) -> Window {
    if !dx.is_finite() || !dy.is_finite() {
        return w;
    }
    inside(w.x0 + dx, w.width(), w.y0 + dy, w.height())
}

/// The window `width` × `height` from (x0, y0), shifted into the square.
fn inside(x0: f64, width: f64, y0: f64, height: f64) -> Window {
    let full = Window::FULL;
    let side = |a0: f64, span: f64, lo: f64, hi: f64| {
        let span = span.clamp(Window::MIN_SPAN, hi - lo);
        let a0 = a0.clamp(lo, hi - span);
        // The far edge is the square's own where it reaches it, never a rounding past it.
        (a0, (a0 + span).min(hi))
    };
    let (x0, x1) = side(x0, width, full.x0, full.x1);
    let (y0, y1) = side(y0, height, full.y0, full.y1);
    Window { x0, x1, y0, y1 }
}

/// The framework point at screen position `pos` of a plot whose `frame` shows `w` (x across,
/// y up).
pub fn point_at(w: Window, frame: Rect, pos: Pos2) -> [f64; 2] {
    let u = f64::from((pos.x - frame.left()) / frame.width().max(1.0));
    let v = f64::from((pos.y - frame.top()) / frame.height().max(1.0));
    [w.x0 + u * w.width(), w.y1 - v * w.height()]
}

/// A drag of `delta` points across `frame` as radians moved (the content follows the
/// pointer, so the window moves the other way).
pub fn drag_radians(w: Window, frame: Rect, delta: Vec2) -> (f64, f64) {
    let dx = -f64::from(delta.x / frame.width().max(1.0)) * w.width();
    let dy = f64::from(delta.y / frame.height().max(1.0)) * w.height();
    (dx, dy)
}

/// The zoom factor of a frame's input: `scroll` points of wheel (up zooms in) and egui's
/// pinch or Ctrl+wheel `zoom` (above 1 zooms in).
pub fn input_factor(scroll: f32, zoom: f32) -> f64 {
    let wheel = (-f64::from(scroll) / SCROLL_PER_DOUBLING).exp2();
    let pinch = if zoom > 0.0 {
        1.0 / f64::from(zoom)
    } else {
        1.0
    };
    wheel * pinch
}

/// The window for the status bar: "whole square", or each axis's range in radians and
/// degrees with as many digits as its width needs.
pub fn describe(w: Window) -> String {
    if w.is_full() {
        return "view: the whole square (double-click or Home resets a zoom)".to_owned();
    }
    let axis = |name: &str, a: f64, b: f64| {
        // Labels at a tenth of the width carry enough digits to tell the ends apart.
        let step = decimal_step((b - a) / 10.0);
        format!("{name} {} to {}", label(a, step), label(b, step))
    };
    format!(
        "view: {} · {} · {}",
        axis("x", w.x0, w.x1),
        axis("y", w.y0, w.y1),
        zoom_label(Window::FULL.width() / w.width())
    )
}

/// How far in a window is, as the status bar gives it: "×1.45" for one wheel click, "×542"
/// from ten on (two decimals below, less trailing zeros, so no zoom reads ×1).
pub fn zoom_label(factor: f64) -> String {
    if factor < 10.0 {
        let s = format!("{factor:.2}");
        format!("×{}", s.trim_end_matches('0').trim_end_matches('.'))
    } else {
        format!("×{factor:.0}")
    }
}

/// The power of ten at or below `span`.
fn decimal_step(span: f64) -> f64 {
    10f64.powf(span.max(1e-15).log10().floor())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn within_square(w: Window) -> bool {
        let f = Window::FULL;
        w.x0 >= f.x0 && w.x1 <= f.x1 && w.y0 >= f.y0 && w.y1 <= f.y1 && w.x0 < w.x1 && w.y0 < w.y1
    }

    #[test]
    fn zooming_keeps_the_point_under_the_pointer() {
        let at = [0.5, 0.3];
        let w = zoomed(Window::FULL, at, 0.25);
        assert!((w.width() - Window::FULL.width() * 0.25).abs() < 1e-12);
        assert!((w.height() - Window::FULL.height() * 0.25).abs() < 1e-12);
        // `at` sits at the same fraction of the window as it did of the square.
        let fx = |w: Window| (at[0] - w.x0) / w.width();
        let fy = |w: Window| (at[1] - w.y0) / w.height();
        assert!((fx(w) - fx(Window::FULL)).abs() < 1e-12);
        assert!((fy(w) - fy(Window::FULL)).abs() < 1e-12);
        // Zooming back out by the inverse returns the whole square exactly.
        assert_eq!(zoomed(w, at, 4.0), Window::FULL);
        assert!(zoomed(w, at, 4.0).is_full());
    }

    #[test]
    fn zoom_stops_at_the_narrowest_window_and_at_the_square() {
        let mut w = Window::FULL;
        for _ in 0..200 {
            w = zoomed(w, [1.2, -0.4], 0.5);
            assert!(within_square(w), "{w:?}");
        }
        assert!((w.width() - Window::MIN_SPAN).abs() < 1e-15, "{w:?}");
        assert!(Window::new(w.x0, w.x1, w.y0, w.y1).is_ok(), "{w:?}");
        for _ in 0..200 {
            w = zoomed(w, [0.0, 1.5], 3.0);
            assert!(within_square(w), "{w:?}");
        }
        assert_eq!(w, Window::FULL);
        assert_eq!(zoomed(w, [0.1, 0.1], f64::NAN), w);
        assert_eq!(zoomed(w, [0.1, 0.1], 0.0), w);
    }

    #[test]
    fn panning_never_leaves_the_square() {
        let w = zoomed(Window::FULL, [0.7, 0.0], 0.1);
        for (dx, dy) in [
            (10.0, 0.0),
            (-10.0, 0.0),
            (0.0, 10.0),
            (0.0, -10.0),
            (1e-3, -2e-3),
        ] {
            let p = panned(w, dx, dy);
            assert!(within_square(p), "{p:?}");
            assert!((p.width() - w.width()).abs() < 1e-12);
            assert!((p.height() - w.height()).abs() < 1e-12);
        }
        let right = panned(w, 10.0, 0.0);
        assert_eq!(right.x1, Window::FULL.x1);
        let small = panned(w, 1e-3, -2e-3);
        assert!((small.x0 - w.x0 - 1e-3).abs() < 1e-12);
        assert!((small.y0 - w.y0 + 2e-3).abs() < 1e-12);
        // The whole square cannot move.
        assert_eq!(panned(Window::FULL, 0.3, 0.3), Window::FULL);
        assert_eq!(panned(w, f64::INFINITY, 0.0), w);
    }

    #[test]
    fn screen_positions_map_to_the_window() {
        let frame = Rect::from_min_size(Pos2::new(100.0, 50.0), Vec2::new(200.0, 400.0));
        let w = Window::FULL;
        let [x, y] = point_at(w, frame, frame.left_top());
        assert!((x - w.x0).abs() < 1e-9 && (y - w.y1).abs() < 1e-9);
        let [x, y] = point_at(w, frame, frame.right_bottom());
        assert!((x - w.x1).abs() < 1e-6 && (y - w.y0).abs() < 1e-6);
        // Dragging right by half the frame moves the window left by half its width.
        let (dx, dy) = drag_radians(w, frame, Vec2::new(100.0, 0.0));
        assert!((dx + w.width() / 2.0).abs() < 1e-9 && dy == 0.0);
        // Wheel up zooms in, a notch by about a fifth; a pinch out zooms in.
        assert!(input_factor(50.0, 1.0) < 0.8 && input_factor(50.0, 1.0) > 0.75);
        assert!(input_factor(0.0, 2.0) == 0.5);
        assert_eq!(input_factor(0.0, 1.0), 1.0);
    }

    #[test]
    fn the_status_names_the_window_in_radians_and_degrees() {
        assert!(describe(Window::FULL).contains("whole square"));
        let w = Window::new(0.5012, 0.5041, -0.01, 0.02).unwrap();
        let d = describe(w);
        assert!(d.contains("x 0.5012"), "{d}");
        assert!(d.contains('°'), "{d}");
        assert!(d.contains("×542"), "{d}");
        // One wheel click in: not ×1.
        let one = zoomed(Window::FULL, [0.5, 0.5], 1.0 / 1.45);
        assert!(describe(one).ends_with("×1.45"), "{}", describe(one));
        assert_eq!(zoom_label(2.0), "×2");
        assert_eq!(zoom_label(9.996), "×10");
        assert_eq!(zoom_label(137_271.4), "×137271");
    }
}
