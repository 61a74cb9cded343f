//! Which of the core's ticks a heatmap's axes label, and the room their labels take.
//!
//! The core picks evenly spaced ticks for any window of the square
//! ([`terminator_core::ticks::axis_ticks`]): multiples of π, then decimal radians with degrees.
//! A deep zoom's labels are wide ("0.500010" over "(28.64846°)"), and a Figure 1 panel is
//! narrow, so the plot labels the densest set whose labels, as drawn, are their own size apart,
//! and keeps an end's label only where it reaches at most a small spill past the end of its
//! axis, so that it never runs into the next panel, the panel's title or the other axis's labels.
//! Where an end's tick cannot be labelled, the ticks are taken from the range less the labels'
//! half-size; where no set gives three (the core's steps jump up to 2.5× at a time), three
//! are spread across the range from a finer set ([`terminator_core::ticks::spread_ticks`]), so
//! that three show wherever three labels fit side by side.

use egui::{Color32, Ui, Vec2};
use egui_plot::{GridInput, GridMark};
use std::sync::{Arc, Mutex, PoisonError};
use terminator_core::ticks::{
    Tick, axis_ticks_in, label, pi_on_both, spread_ticks, spread_ticks_within,
};

/// An axis's labelled ticks: each grid mark with its label.
pub type Marks = Vec<(GridMark, String)>;

/// The size of a label as drawn, points.
pub type Extent<'a> = &'a dyn Fn(&str) -> Vec2;

/// The room an axis's title takes beside its tick labels, points (a line of body text and
/// egui_plot's gap).
pub const AXIS_TITLE: f32 = 26.0;
/// The least width of the y axis's tick labels, points: the widest label down to a window
/// 1e-4 rad tall, so that the panels keep their size while zooming until then.
pub const Y_LABELS_MIN_WIDTH: f32 = 72.0;
/// How far an x label may reach past its panel's side, points: half the gap between two
/// Figure 1 panels.
pub const X_SPILL: f64 = 12.0;
/// How far a y label may reach past its panel's top or bottom, points: half a line, so that a
/// one-line end label (π/2) sits at the end as in the talk.
pub const Y_SPILL: f64 = 9.0;
/// The widest y label that may spill past the top: a π label's.
const NARROW: f32 = 40.0;
/// An x label of a deep zoom, on its two lines: the tallest an x label gets.
const TWO_LINES: &str = "0.5\n(28.6°)";
/// The least room between two labels, points.
const PAD: f64 = 6.0;
/// The margin egui_plot adds each side of a y label, points.
const Y_LABEL_MARGIN: f32 = 4.0;
/// The most ticks an axis tries, and the fewest it wants.
const MOST: usize = 9;
const FEWEST: usize = 3;

/// A tick's label as the plot writes it: with π, or in decimal radians over the angle in
/// degrees (two lines, so that labels fit a narrow panel). A mark whose step is negative is
/// labelled in radians alone, for an axis too short for three two-line labels (the status bar
/// still gives the window in degrees).
pub fn tick_label(mark: GridMark) -> String {
    let full = label(mark.value, mark.step_size.abs());
    if mark.step_size < 0.0 {
        full.split(" (").next().unwrap_or_default().to_owned()
    } else {
        full.replacen(" (", "\n(", 1)
    }
}

/// The size of `text` in the plots' tick font (egui's body text), as `ui` draws it.
pub fn label_extent(ui: &Ui) -> impl Fn(&str) -> Vec2 + Clone + 'static {
    let ctx = ui.ctx().clone();
    let font = egui::TextStyle::Body.resolve(ui.style());
    move |text: &str| {
        ctx.fonts_mut(|f| {
            f.layout_no_wrap(text.to_owned(), font.clone(), Color32::WHITE)
                .size()
        })
    }
}

/// The labelled ticks of an axis over [lo, hi] that is `length` points long: the densest of
/// the core's sets (3 to 9 ticks) whose labels, sized by `extent`, are their own size apart,
/// less any end label that would reach past the axis's end by more than the spill. When that
/// leaves fewer than three, the ticks of the range less the labels' half-size; then the same
/// in radians alone; then three spread across the range from a finer set; where none gives
/// three (a panel narrower than three labels), the set that labels most. Multiples of π only
/// where `pi` allows them: where both axes of the window hold three
/// ([`terminator_core::ticks::pi_on_both`]).
pub fn axis_marks(
    (lo, hi): (f64, f64),
    length: f64,
    (x, pi): (bool, bool),
    extent: Extent<'_>,
) -> Vec<(GridMark, String)> {
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    let px = length / (hi - lo).max(1e-300);
    let along = |text: &str| {
        let e = extent(text);
        f64::from(if x { e.x } else { e.y })
    };
    // The spill past each end for a label: a y label wider than a π label reaches left under
    // the panel's title at the top, so there it may not spill.
    let spills = |text: &str| {
        if x {
            (X_SPILL, X_SPILL)
        } else if extent(text).x > NARROW {
            (Y_SPILL, 0.0)
        } else {
            (Y_SPILL, Y_SPILL)
        }
    };
    let spill = if x { X_SPILL } else { Y_SPILL };
    let mid = 0.5 * (lo + hi);
    // The labels of a set, less those that reach too far past an end; None where two would
    // be closer than their own size.
    let labelled = |ticks: &[Tick], short: bool| -> Option<Vec<(GridMark, String)>> {
        let step = ticks.first()?.step;
        let marks: Vec<(GridMark, String)> = ticks
            .iter()
            .map(|t| {
                let mark = mark_of(t, short);
                (mark, tick_label(mark))
            })
            .collect();
        let sizes: Vec<f64> = marks.iter().map(|(_, l)| along(l)).collect();
        let widest = sizes.iter().copied().fold(0.0, f64::max);
        if ticks_apart(step, px) < widest + PAD {
            return None;
        }
        let kept = marks
            .into_iter()
            .zip(sizes)
            .filter(|((m, l), size)| {
                let (spill_lo, spill_hi) = spills(l);
                let (to_lo, to_hi) = ((m.value - lo) * px, (hi - m.value) * px);
                to_lo + spill_lo >= 0.5 * size && to_hi + spill_hi >= 0.5 * size
            })
            .map(|(m, _)| m)
            .collect();
        Some(kept)
    };
    let mut best: Vec<(GridMark, String)> = Vec::new();
    for short in [false, true] {
        for most in (FEWEST..=MOST).rev() {
            let ticks = axis_ticks_in(lo, hi, most, pi);
            // A set too dense to label is skipped before its labels are laid out.
            if ticks
                .first()
                .is_none_or(|t| ticks_apart(t.step, px) < 2.0 * PAD)
            {
                continue;
            }
            let half = ticks
                .iter()
                .map(|t| 0.5 * along(&tick_label(mark_of(t, short))))
                .fold(0.0, f64::max);
            let inset = ((half - spill).max(0.0) / px).min(0.25 * (hi - lo));
            let inside = (inset > 0.0).then(|| axis_ticks_in(lo + inset, hi - inset, most, pi));
            for ticks in [Some(ticks), inside].iter().flatten() {
                if let Some(marks) = labelled(ticks, short) {
                    if marks.len() >= FEWEST {
                        return marks;
                    }
                    if marks.len() > best.len() {
                        best = marks;
                    }
                }
            }
        }
    }
    // No set labels three, as a deep zoom's long labels on a narrow panel: three spread across
    // the range from a finer set.
    if best.len() < FEWEST
        && let Some(marks) = spread_marks((lo, hi, px), &along, &spills, &labelled)
    {
        return marks;
    }
    // Still fewer than three: the middle tick in full and the two beside it as offsets from it
    // ("+4e−6"), short enough for a narrow panel at any zoom.
    if best.len() < FEWEST
        && let Some(marks) = relative_marks((lo, hi, px), &along, &spills)
    {
        return marks;
    }
    // A panel too narrow for two: the tick nearest the middle, alone, marked as spaced the
    // whole window apart so that the plot has room to draw its label.
    if best.is_empty()
        && let Some(t) = axis_ticks_in(lo, hi, FEWEST, pi)
            .into_iter()
            .min_by(|a, b| (a.value - mid).abs().total_cmp(&(b.value - mid).abs()))
    {
        for short in [false, true] {
            let mark = mark_of(&t, short);
            let text = tick_label(mark);
            if along(&text) + PAD <= length {
                let lone = GridMark {
                    value: mark.value,
                    step_size: (hi - lo).copysign(mark.step_size),
                };
                // Written as laid out (see `Labels`), with the digits of the core's own set.
                best = vec![(lone, text)];
                break;
            }
        }
    }
    best
}

/// Three ticks spread across [lo, hi] from a finer set ([`spread_ticks_within`]), inset so
/// that the end labels reach no further than the spill, in full and then in radians alone, at
/// the range's own digits and then one more; None where none labels three.
fn spread_marks(
    (lo, hi, px): (f64, f64, f64),
    along: &dyn Fn(&str) -> f64,
    spills: &dyn Fn(&str) -> (f64, f64),
    labelled: &dyn Fn(&[Tick], bool) -> Option<Marks>,
) -> Option<Marks> {
    // At the range's own digits, then one more where that leaves no room.
    for (short, finer) in [(false, 0), (false, 1), (true, 0), (true, 1)] {
        let widest = spread_ticks_within(lo, hi, lo, hi, finer)
            .iter()
            .map(|t| tick_label(mark_of(t, short)))
            .max_by(|a, b| along(a).total_cmp(&along(b)));
        let Some(widest) = widest else { break };
        let (spill_lo, spill_hi) = spills(&widest);
        let half = 0.5 * along(&widest);
        let inset = |spill: f64| (half - spill).max(0.0) / px;
        let (a, b) = (lo + inset(spill_lo), hi - inset(spill_hi));
        let ticks = spread_ticks_within(lo, hi, a, b, finer);
        if let Some(marks) = labelled(&ticks, short)
            && marks.len() >= FEWEST
        {
            return Some(marks);
        }
    }
    None
}

/// An offset from the middle tick as the outer labels of [`relative_marks`] write it: the
/// sign, then the offset in scientific notation with the digits it needs ("+4e−6",
/// "−2.5e−5").
pub fn offset_label(d: f64) -> String {
    let e = d.abs().log10().floor() as i32;
    let m = d.abs() / 10f64.powi(e);
    let m = format!("{m:.2}");
    let m = m.trim_end_matches('0').trim_end_matches('.');
    let sign = if d < 0.0 { "−" } else { "+" };
    format!("{sign}{m}e{}", e.to_string().replacen('-', "−", 1))
}

/// Three ticks labelled the short way: the middle one, a multiple of a step 10 to 100 times
/// finer than the range nearest its middle, in radians, and one each side at a round offset
/// from it (one significant digit: 4e−6), labelled as that offset ([`offset_label`]); each
/// offset the smallest that keeps the labels their own width plus the pad apart, within the
/// spill of its end. The two offsets may differ, as each label says its own. None where even
/// these do not fit.
fn relative_marks(
    (lo, hi, px): (f64, f64, f64),
    along: &dyn Fn(&str) -> f64,
    spills: &dyn Fn(&str) -> (f64, f64),
) -> Option<Marks> {
    let top = (hi - lo).log10().floor() as i32 + 1;
    // The middle: the multiple of the range's own power of ten nearest its middle (a digit
    // shorter), else the finer set's.
    let decade = 10f64.powi(top - 1);
    let coarse = ((0.5 * (lo + hi) / decade).round() * decade, decade);
    let fine = spread_ticks(lo, hi).get(1).map(|t| (t.value, t.step));
    [Some(coarse), fine]
        .into_iter()
        .flatten()
        .filter(|&(c, _)| (lo..=hi).contains(&c))
        .find_map(|(c, step)| around(c, step, (lo, hi, px), along, spills, top))
}

/// [`relative_marks`] about the middle tick at `c`, labelled for a set `step` apart.
fn around(
    c: f64,
    step: f64,
    (lo, hi, px): (f64, f64, f64),
    along: &dyn Fn(&str) -> f64,
    spills: &dyn Fn(&str) -> (f64, f64),
    top: i32,
) -> Option<Marks> {
    let mid_mark = GridMark {
        value: c,
        step_size: -step,
    };
    let mid_label = tick_label(mid_mark);
    // Offsets of one significant digit, then of two (1.2e−4: a longer label, but a finer
    // choice), smallest first.
    let round = |digits: u32| {
        let (first, last) = (10u32.pow(digits - 1), 10u32.pow(digits) - 1);
        (0..12).flat_map(move |k| {
            (first..=last).map(move |m| f64::from(m) * 10f64.powi(top - 11 - digits as i32 + k))
        })
    };
    // The offset on one side (-1 left, +1 right): the smallest round one that fits.
    let side = |sign: f64| -> Option<(GridMark, String)> {
        round(1).chain(round(2)).find_map(|d| {
            let label = offset_label(sign * d);
            let need = 0.5 * (along(&mid_label) + along(&label)) + PAD;
            let value = c + sign * d;
            let (spill_lo, spill_hi) = spills(&label);
            let (to_end, spill) = if sign < 0.0 {
                (value - lo, spill_lo)
            } else {
                (hi - value, spill_hi)
            };
            let fits = d * px >= need && to_end * px + spill >= 0.5 * along(&label);
            let mark = GridMark {
                value,
                step_size: -d,
            };
            (fits && to_end >= 0.0).then_some((mark, label))
        })
    };
    let (left, right) = (side(-1.0)?, side(1.0)?);
    Some(vec![left, (mid_mark, mid_label), right])
}

/// How far apart, in points, ticks `step` apart are drawn at `px` points a radian.
fn ticks_apart(step: f64, px: f64) -> f64 {
    step * px
}

/// A core tick as the plot's grid mark, its step negative for a label in radians alone (see
/// [`tick_label`]).
fn mark_of(t: &Tick, short: bool) -> GridMark {
    GridMark {
        value: t.value,
        step_size: if short { -t.step } else { t.step },
    }
}

/// The labels of an axis's marks as last laid out, shared by its grid spacer (which lays
/// them out) and its formatter (which writes them), so that a label is the one the layout
/// measured: most are [`tick_label`]'s, but an offset from the middle tick is known only to
/// the layout.
#[derive(Clone, Default)]
pub struct Labels(Arc<Mutex<Vec<(f64, String)>>>);

impl Labels {
    /// The label of `mark`: the one laid out at its value, else [`tick_label`]'s.
    pub fn label(&self, mark: GridMark) -> String {
        let laid_out = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        laid_out
            .iter()
            .find(|(v, _)| *v == mark.value)
            .map_or_else(|| tick_label(mark), |(_, l)| l.clone())
    }

    fn keep(&self, marks: &Marks) {
        let mut laid_out = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        *laid_out = marks.iter().map(|(m, l)| (m.value, l.clone())).collect();
    }
}

/// The plot's grid marks for an axis (see [`axis_marks`]; `axis` is whether it is x and
/// whether π is allowed), their labels kept in `labels` for the axis's formatter.
pub fn marks(
    input: GridInput,
    axis: (bool, bool),
    extent: Extent<'_>,
    labels: &Labels,
) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    // egui_plot's base step is the value spanned by its least grid spacing, 8 points.
    let length = (hi - lo).abs() / input.base_step_size.max(1e-300) * 8.0;
    let marks = axis_marks((lo, hi), length, axis, extent);
    labels.keep(&marks);
    marks.into_iter().map(|(m, _)| m).collect()
}

/// The room a heatmap's axes take beside its plot area, points: their tick labels and titles.
///
/// The plot is given exactly this room (as its axes' least thickness), and the views lay the
/// panels out with it, so that a plot area has the size the view planned: square in the
/// talk's panels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxesRoom {
    /// The width of the y axis's tick labels, or None for a plot without a y axis (a Figure 1
    /// panel after the first shares the first's).
    pub y_labels: Option<f32>,
    /// The height of the x axis's tick labels.
    pub x_labels: f32,
    /// Whether the axes may be labelled in multiples of π: both or neither
    /// ([`terminator_core::ticks::pi_on_both`]).
    pub pi: bool,
}

impl AxesRoom {
    /// The room the labels of `window` take on a plot area at most `area` points: the
    /// widest y label and tallest x label the axes can show there, and at least the two lines
    /// of a deep zoom's x label (radians over degrees), so that the panels keep their size
    /// from the whole square to the deepest zoom. A smaller area takes coarser ticks, whose
    /// labels are no larger.
    pub fn for_window(window: terminator_core::Window, area: Vec2, extent: Extent<'_>) -> Self {
        let (w, h) = (f64::from(area.x.max(1.0)), f64::from(area.y.max(1.0)));
        let pi = pi_on_both((window.x0, window.x1), (window.y0, window.y1));
        let x_labels = axis_marks((window.x0, window.x1), w, (true, pi), extent)
            .iter()
            .map(|(_, l)| extent(l).y)
            .fold(extent(TWO_LINES).y, f32::max)
            .ceil();
        Self {
            y_labels: Some(y_labels_width((window.y0, window.y1), h, pi, extent)),
            x_labels,
            pi,
        }
    }

    /// The room that holds the labels of the plot area it leaves: the room for `largest` (the
    /// largest area a panel can have), widened while the area `area_of` lays out with it asks
    /// for more. A smaller area usually takes coarser ticks with labels no larger, but three
    /// ticks spread from a finer step can carry a digit more; a room wider than its labels
    /// leaves the plot area as laid out (the axes take at least their room), a narrower one
    /// would not.
    pub fn settled(
        window: terminator_core::Window,
        largest: Vec2,
        area_of: impl Fn(Self) -> Vec2,
        extent: Extent<'_>,
    ) -> Self {
        let mut room = Self::for_window(window, largest, extent);
        for _ in 0..4 {
            let need = Self::for_window(window, area_of(room), extent);
            if need.x_labels <= room.x_labels && need.y_labels <= room.y_labels {
                break;
            }
            room = Self {
                y_labels: match (room.y_labels, need.y_labels) {
                    (Some(a), Some(b)) => Some(a.max(b)),
                    (a, b) => a.or(b),
                },
                x_labels: room.x_labels.max(need.x_labels),
                pi: room.pi,
            };
        }
        room
    }

    /// The same room without the y axis.
    pub fn without_y(self) -> Self {
        Self {
            y_labels: None,
            ..self
        }
    }

    /// The room left of the plot area and below it.
    pub fn size(self) -> Vec2 {
        let left = self.y_labels.map_or(0.0, |w| w + AXIS_TITLE);
        Vec2::new(left, self.x_labels + AXIS_TITLE)
    }
}

/// The width the y axis's tick labels take over [lo, hi] on an axis at most `length` points
/// long, points, with egui_plot's margins: the widest label it can show there, and at least
/// [`Y_LABELS_MIN_WIDTH`]. A shorter axis takes coarser ticks, whose labels are no wider.
pub fn y_labels_width((lo, hi): (f64, f64), length: f64, pi: bool, extent: Extent<'_>) -> f32 {
    let widest = axis_marks((lo, hi), length, (false, pi), extent)
        .iter()
        .map(|(_, l)| extent(l).x)
        .fold(0.0, f32::max);
    (widest + 2.0 * Y_LABEL_MARGIN)
        .max(Y_LABELS_MIN_WIDTH)
        .ceil()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Labels sized as Ubuntu Light at 14 points sets them, near enough: 7.5 points a
    /// character and 17 a line.
    fn extent(text: &str) -> Vec2 {
        let lines = text.lines().count().max(1);
        let widest = text.lines().map(|l| l.chars().count()).max().unwrap_or(0);
        Vec2::new(7.5 * widest as f32, 17.0 * lines as f32)
    }

    fn levels() -> Vec<terminator_core::Window> {
        let mut w = terminator_core::Window::FULL;
        let mut levels = Vec::new();
        for k in 0..40 {
            if k % 8 == 0 {
                levels.push(w);
            }
            w = crate::app::navigation::zoomed(w, [0.61, 0.9], 0.5);
        }
        levels.push(w);
        assert!(levels.len() >= 5 && (w.width() - terminator_core::Window::MIN_SPAN).abs() < 1e-12);
        levels
    }

    /// Ticks at every zoom, from the whole square to the narrowest window: at least three on
    /// each axis, even across a narrow panel at the deepest zooms, inside the range, in order,
    /// each label its own.
    /// At ×15, where x holds two multiples of π/64 and y five, both axes read in radians
    /// with degrees (y read 15π/64 beside x's 0.74 (42.4°)); at the whole square both in π.
    #[test]
    fn the_two_axes_label_in_one_way() {
        let zoomed = terminator_core::Window::new(0.6876, 0.7923, 0.5953, 0.8047).unwrap();
        for (w, pi) in [(zoomed, false), (terminator_core::Window::FULL, true)] {
            let room = AxesRoom::for_window(w, Vec2::splat(480.0), &extent);
            assert_eq!(room.pi, pi, "{w:?}");
            let x = axis_marks((w.x0, w.x1), 480.0, (true, room.pi), &extent);
            let y = axis_marks((w.y0, w.y1), 480.0, (false, room.pi), &extent);
            assert!(x.len() >= 3 && y.len() >= 3, "{x:?} {y:?}");
            for (_, l) in x.iter().chain(&y) {
                assert_eq!(l.contains('π') || l == "0", pi, "{w:?}: {l:?}");
            }
        }
    }

    #[test]
    fn every_zoom_has_three_labelled_ticks_an_axis() {
        for w in levels() {
            for (lo, hi, x) in [(w.x0, w.x1, true), (w.y0, w.y1, false)] {
                for length in [200.0, 400.0, 900.0] {
                    let marks = axis_marks((lo, hi), length, (x, true), &extent);
                    assert!(marks.len() >= 3, "{lo}..{hi} over {length}: {marks:?}");
                    let labels: Vec<&String> = marks.iter().map(|(_, l)| l).collect();
                    for (i, (m, l)) in marks.iter().enumerate() {
                        assert!((lo..=hi).contains(&m.value), "{l} outside {lo}..{hi}");
                        assert!(!labels[i + 1..].contains(&l), "{l} twice in {labels:?}");
                        assert!(m.step_size != 0.0);
                    }
                    if w.is_full() {
                        assert!(labels.iter().any(|l| l.contains('π')), "{labels:?}");
                    }
                    // Deep: decimals, with degrees where the axis has room for them.
                    if w.width() < 1e-3 && length >= 900.0 {
                        assert!(labels.iter().all(|l| l.contains('°')), "{labels:?}");
                    }
                }
            }
        }
    }

    /// No two labels overlap, and none reaches past its axis's end by more than the spill, at
    /// every zoom and on axes from a narrow Figure 1 panel's to a large one's.
    #[test]
    fn labels_stay_apart_and_within_their_axis() {
        for w in levels() {
            for (lo, hi, x) in [(w.x0, w.x1, true), (w.y0, w.y1, false)] {
                for length in [90.0, 140.0, 200.0, 400.0, 900.0] {
                    let px = length / (hi - lo);
                    let spill = if x { X_SPILL } else { Y_SPILL };
                    let spans: Vec<(f64, f64)> = axis_marks((lo, hi), length, (x, true), &extent)
                        .iter()
                        .map(|(m, l)| {
                            let e = extent(l);
                            let half = 0.5 * f64::from(if x { e.x } else { e.y });
                            let at = (m.value - lo) * px;
                            (at - half, at + half)
                        })
                        .collect();
                    for (a, b) in spans.iter().zip(spans.iter().skip(1)) {
                        assert!(a.1 <= b.0, "{lo}..{hi} over {length}: {spans:?} overlap");
                    }
                    for &(s0, s1) in &spans {
                        assert!(
                            s0 >= -spill - 1e-9 && s1 <= length + spill + 1e-9,
                            "{lo}..{hi} over {length}: {s0}..{s1} past the ends"
                        );
                    }
                }
            }
        }
    }

    /// An axis too short for two labels still labels one, near its middle, and spaces it so
    /// that the plot draws it (egui_plot skips a label wider than its mark's spacing).
    /// Deep windows on a 150-point panel (Figure 1's in the default window): three labels,
    /// the middle one a value in the window and the outer ones offsets from it that say where
    /// their ticks are.
    #[test]
    fn narrow_panels_label_three_with_offsets_from_the_middle() {
        let mut relative = 0;
        for span in [1e-3, 1e-4, 5e-5, 2e-5, 1e-5] {
            for lo in [0.0, 0.123_456_7, 0.702_625, 1.2, 1.570_786 - span] {
                let hi = lo + span;
                let marks = axis_marks((lo, hi), 150.0, (true, true), &extent);
                assert!(marks.len() >= 3, "{lo} + {span}: {marks:?}");
                if !marks[0].1.starts_with('−') {
                    continue;
                }
                relative += 1;
                let (mid, mid_label) = (&marks[1].0, &marks[1].1);
                let value: f64 = mid_label.parse().expect("the middle is a number");
                assert!(
                    (value - mid.value).abs() < 0.51 * mid.step_size.abs(),
                    "{mid_label}"
                );
                assert!((lo..=hi).contains(&mid.value));
                for (m, l) in [&marks[0], &marks[2]] {
                    let offset: f64 = l.replace('−', "-").parse().expect("an offset");
                    assert!(
                        (mid.value + offset - m.value).abs() < 1e-12,
                        "{l} at {}",
                        m.value
                    );
                    assert!((lo..=hi).contains(&m.value), "{l}");
                }
            }
        }
        assert!(relative >= 5, "the offsets were never needed: {relative}");
    }

    /// The plot writes the labels the layout measured, offsets included.
    #[test]
    fn the_formatter_writes_the_labels_laid_out() {
        let labels = Labels::default();
        let (lo, hi) = (0.702_625, 0.702_635);
        let laid_out = axis_marks((lo, hi), 150.0, (true, true), &extent);
        labels.keep(&laid_out);
        for (m, l) in &laid_out {
            assert_eq!(&labels.label(*m), l);
        }
        assert!(
            laid_out.iter().any(|(_, l)| l.starts_with('+')),
            "{laid_out:?}"
        );
        // A mark it did not lay out gets the core's label.
        let other = GridMark {
            value: 0.5,
            step_size: 0.1,
        };
        assert_eq!(labels.label(other), tick_label(other));
        assert_eq!(offset_label(4e-6), "+4e−6");
        assert_eq!(offset_label(-1.2e-5), "−1.2e−5");
    }

    #[test]
    fn a_narrow_panel_labels_its_middle() {
        let (lo, hi) = (0.497, 0.503);
        let marks = axis_marks((lo, hi), 60.0, (true, true), &extent);
        assert_eq!(marks.len(), 1, "{marks:?}");
        let (m, l) = &marks[0];
        assert!((m.value - 0.5).abs() < 1e-12, "{l}");
        let room = m.step_size.abs() * 60.0 / (hi - lo);
        assert!(room >= f64::from(extent(l).x), "{l} in {room}");
    }

    /// A wide y label never reaches above the plot, where the panel's title is.
    #[test]
    fn wide_y_labels_stay_below_the_top() {
        for w in levels().into_iter().filter(|w| !w.is_full()) {
            for length in [90.0, 200.0, 600.0] {
                let px = length / (w.y1 - w.y0);
                for (m, l) in axis_marks((w.y0, w.y1), length, (false, true), &extent) {
                    let to_top = (w.y1 - m.value) * px;
                    if extent(&l).x > NARROW {
                        assert!(to_top >= 0.5 * f64::from(extent(&l).y) - 1e-9, "{l}");
                    }
                }
            }
        }
    }

    /// The whole square keeps its ends labelled, 0 and π/2 across, −π/2 and π/2 up, as the
    /// talk's Figure 1 does.
    #[test]
    fn the_whole_square_labels_its_ends() {
        let w = terminator_core::Window::FULL;
        for (lo, hi, x, ends) in [
            (w.x0, w.x1, true, ["0", "π/2"]),
            (w.y0, w.y1, false, ["−π/2", "π/2"]),
        ] {
            for length in [140.0, 400.0] {
                let marks = axis_marks((lo, hi), length, (x, true), &extent);
                let labels: Vec<&str> = marks.iter().map(|(_, l)| l.as_str()).collect();
                assert_eq!(labels.first(), Some(&ends[0]), "{labels:?}");
                assert_eq!(labels.last(), Some(&ends[1]), "{labels:?}");
            }
        }
    }

    /// The y labels' room is the widest label shown, and never less than the panels' usual
    /// room; a deep zoom's labels take more.
    #[test]
    fn the_y_labels_room_fits_the_widest_label() {
        for w in levels() {
            let room = y_labels_width((w.y0, w.y1), 600.0, true, &extent);
            assert!(room >= Y_LABELS_MIN_WIDTH);
            for (_, l) in axis_marks((w.y0, w.y1), 600.0, (false, true), &extent) {
                assert!(extent(&l).x + 2.0 * Y_LABEL_MARGIN <= room, "{l} in {room}");
            }
        }
        let deep = levels().pop().expect("a level");
        assert!(y_labels_width((deep.y0, deep.y1), 600.0, true, &extent) > Y_LABELS_MIN_WIDTH);
    }
}
