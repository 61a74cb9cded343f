//! Overlay lines cut to the window in view. A dashed or dotted line is drawn dash by dash
//! along its whole length on screen, so the horizon over the whole square, seen through a
//! window 1e-5 rad wide, would be some ten million dashes a frame; cut to the window (and a
//! margin, so that no end shows inside it) it is a few dozen.

use terminator_core::Window;

/// How far past the window a cut line runs, as a fraction of the window's size.
const MARGIN: f64 = 0.05;

/// The window grown by [`MARGIN`] on every side: the rectangle lines are cut to.
fn grown(w: Window) -> [f64; 4] {
    let (mx, my) = (MARGIN * w.width(), MARGIN * w.height());
    [w.x0 - mx, w.x1 + mx, w.y0 - my, w.y1 + my]
}

/// The part of the segment a–b inside the rectangle [x0, x1] × [y0, y1], by Liang and
/// Barsky's parametric clipping; None where it misses.
fn clip_segment(a: [f64; 2], b: [f64; 2], r: [f64; 4]) -> Option<([f64; 2], [f64; 2])> {
    let [x0, x1, y0, y1] = r;
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a[0] - x0),
        (dx, x1 - a[0]),
        (-dy, a[1] - y0),
        (dy, y1 - a[1]),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| [a[0] + t * dx, a[1] + t * dy];
    Some((at(t0), at(t1)))
}

/// The pieces of the polyline `points` inside `w` (grown by a margin), each a polyline of
/// its own, in order.
pub fn clip_polyline(points: &[[f64; 2]], w: Window) -> Vec<Vec<[f64; 2]>> {
    let r = grown(w);
    let mut pieces: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut open = false;
    for pair in points.windows(2) {
        match clip_segment(pair[0], pair[1], r) {
            Some((p, q)) => {
                match pieces.last_mut() {
                    // The segment goes on from where the last one left the piece.
                    Some(piece) if open && piece.last() == Some(&p) => piece.push(q),
                    _ => pieces.push(vec![p, q]),
                }
                // A segment cut short at its end leaves the rectangle there.
                open = q == pair[1];
            }
            None => open = false,
        }
    }
    pieces
}

/// The x range to sample a curve over for `w`: the window's, grown by the margin, within
/// [lo, hi].
pub fn x_range(w: Window, lo: f64, hi: f64) -> (f64, f64) {
    let [x0, x1, ..] = grown(w);
    (x0.max(lo), x1.min(hi).max(x0.max(lo)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    const HORIZON: [[f64; 2]; 2] = [[0.0, FRAC_PI_2], [FRAC_PI_2, 0.0]];

    fn window(x0: f64, x1: f64, y0: f64, y1: f64) -> Window {
        Window::new(x0, x1, y0, y1).expect("a window")
    }

    #[test]
    fn the_whole_square_keeps_the_whole_line() {
        let full = Window::FULL;
        let w = window(full.x0, full.x1, full.y0, full.y1);
        assert_eq!(clip_polyline(&HORIZON, w), vec![HORIZON.to_vec()]);
    }

    /// A deep zoom on the horizon keeps a piece about the window's size, on the line, that
    /// runs just past the window on both sides.
    #[test]
    fn a_deep_zoom_keeps_a_window_sized_piece_of_the_horizon() {
        let (x, y) = (0.9, FRAC_PI_2 - 0.9);
        let half = 5e-6;
        let w = window(x - half, x + half, y - half, y + half);
        let pieces = clip_polyline(&HORIZON, w);
        assert_eq!(pieces.len(), 1);
        let [p, q] = [pieces[0][0], pieces[0][1]];
        for e in [p, q] {
            assert!(
                (e[0] + e[1] - FRAC_PI_2).abs() < 1e-12,
                "{e:?} is on the line"
            );
        }
        let length = ((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2)).sqrt();
        let diagonal = 2.0 * half * 2.0f64.sqrt();
        assert!(length >= diagonal && length <= 1.2 * diagonal, "{length}");
    }

    #[test]
    fn a_window_off_the_line_keeps_nothing() {
        let w = window(0.1, 0.2, -1.0, -0.9);
        assert!(clip_polyline(&HORIZON, w).is_empty());
    }

    /// A polyline that leaves the window and comes back is two pieces; one that stays in it
    /// is one, its points kept.
    #[test]
    fn a_polyline_that_leaves_and_returns_is_two_pieces() {
        let w = window(0.0, 1.0, 0.0, 1.0);
        let zigzag = [[0.2, 0.5], [0.5, 3.0], [0.8, 0.5]];
        let pieces = clip_polyline(&zigzag, w);
        assert_eq!(pieces.len(), 2, "{pieces:?}");
        assert_eq!(pieces[0][0], [0.2, 0.5]);
        assert_eq!(pieces[1][1], [0.8, 0.5]);
        let inside = [[0.2, 0.2], [0.4, 0.3], [0.6, 0.5]];
        assert_eq!(clip_polyline(&inside, w), vec![inside.to_vec()]);
    }

    #[test]
    fn a_curve_is_sampled_over_the_window_in_view() {
        let w = window(0.5, 0.6, 0.0, 0.1);
        let (a, b) = x_range(w, 0.0, FRAC_PI_2);
        assert!((a - 0.495).abs() < 1e-12 && (b - 0.605).abs() < 1e-12);
        let edge = window(0.0, 1e-5, 0.0, 1e-5);
        assert_eq!(x_range(edge, 0.0, FRAC_PI_2).0, 0.0);
    }
}
