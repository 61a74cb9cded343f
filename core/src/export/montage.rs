//! Annotated figures: the Figure 1 montage of Deshmukh & Green 2020 (one heatmap per technique,
//! side by side, each labelled "(a) None" etc.), a single technique's heatmap, and the Compare
//! figure (A, B and A − B in a diverging map with its own colour bar). All have axis ticks in
//! multiples of π, axis titles, a caption naming the parameters and a colour bar.

use crate::canvas::Canvas;
use crate::colormap::Colormap;
use crate::expr::Clamped;
use crate::field::Field;
use crate::grid::{Grid, GridSize};
use crate::params::{Params, Quantity};
use crate::raster::text::{HAlign, VAlign, fit, line_height, text_width, wrap};
use crate::technique::Technique;
use crate::technique_ref::TechniqueRef;
use crate::ticks::{Tick, axis_ticks_in, pi_on_both, spread_ticks_within};
use crate::window::Window;
use crate::{Error, Result};
use image::{Rgb, RgbImage};

const WHITE: [u8; 3] = [255, 255, 255];
const INK: [u8; 3] = [20, 20, 20];
const MUTED: [u8; 3] = [90, 90, 90];
/// The x axis's title.
const X_TITLE: &str = "x = ∠(Ns, Ng)";

/// Whether the `k`-th of five evenly spaced labels is drawn along a side of `n` pixels.
fn labelled(k: usize, n: u32) -> bool {
    n >= 160 || (n >= 64 && k.is_multiple_of(2)) || k == 0 || k == 4
}

/// What joins the caption's parts, and where it may wrap.
pub const CAPTION_SEPARATOR: &str = "   ·   ";

/// The ticks of the window's axes, x then y, for panels of `n` pixels: up to five from 160 px,
/// three from 64 px, the two ends below (as the colour bar, see [`labelled`]), and fewer while
/// the x labels (long, in a deep zoom) would not fit side by side under the panel; in
/// multiples of π on both axes or on neither ([`pi_on_both`]), as the window labels them.
fn axes_ticks(window: Window, n: u32, f: f32) -> (Vec<Tick>, Vec<Tick>) {
    let pi = pi_on_both((window.x0, window.x1), (window.y0, window.y1));
    let most = if n >= 160 {
        5
    } else if n >= 64 {
        3
    } else {
        2
    };
    let mut x = axis_ticks_in(window.x0, window.x1, most, pi);
    // Each label's extent, as `label_centre` places it; neighbours keep half a letter apart.
    let span = |t: &Tick| {
        let at = ((t.value - window.x0) / window.width()) as f32 * n as f32;
        let half = text_width(&t.label, f) / 2.0;
        let c = label_centre(at, half, n as f32, f);
        (c - half, c + half)
    };
    let fits = |t: &[Tick]| {
        t.windows(2)
            .all(|p| span(&p[0]).1 + f * 0.5 <= span(&p[1]).0)
    };
    let mut max = most;
    while !fits(&x) && max > 2 {
        max -= 1;
        x = axis_ticks_in(window.x0, window.x1, max, pi);
    }
    // No set fits three (a deep zoom's long labels): three spread across the window from a
    // finer set, inset so that the end labels stay off the gap, with degrees and then in
    // radians alone.
    if most >= 3 && (!fits(&x) || x.len() < 3) {
        let px = n as f64 / window.width();
        let edge = f64::from(0.3 * (1.6 * f).round());
        let radians = |t: Tick| Tick {
            label: t.label.split(" (").next().unwrap_or_default().to_owned(),
            ..t
        };
        'spread: for short in [false, true] {
            for finer in [0, 1] {
                let shorten = |t: Vec<Tick>| -> Vec<Tick> {
                    if short {
                        t.into_iter().map(radians).collect()
                    } else {
                        t
                    }
                };
                let probe = shorten(spread_ticks_within(
                    window.x0, window.x1, window.x0, window.x1, finer,
                ));
                let half = probe
                    .iter()
                    .map(|t| f64::from(text_width(&t.label, f)) / 2.0)
                    .fold(0.0, f64::max);
                let inset = (half - edge).max(0.0) / px;
                let (a, b) = (window.x0 + inset, window.x1 - inset);
                let spread = shorten(spread_ticks_within(window.x0, window.x1, a, b, finer));
                if spread.len() == 3 && fits(&spread) {
                    x = spread;
                    break 'spread;
                }
            }
        }
    }
    // Two long labels on a narrow panel: the outermost pair, then the first alone, then none
    // that would reach past the gap beside the panel.
    if !fits(&x) && x.len() > 2 {
        x.drain(1..x.len() - 1);
    }
    if !fits(&x) {
        x.truncate(1);
    }
    let wide = |t: &Tick| text_width(&t.label, f) > n as f32 + 2.0 * 0.3 * (1.6 * f).round();
    x.retain(|t| !wide(t));
    let mut y = axis_ticks_in(window.y0, window.y1, most, pi);
    // Top to bottom, as the rows run.
    y.reverse();
    (x, y)
}

/// Where a tick label of half-width `half` at `at` along a panel of `n` pixels is centred: on
/// its tick, or moved inward just enough that it reaches no further than 30 % into the gap
/// beside the panel (the layout's gap is 1.6 f), so the end labels of neighbouring panels
/// never meet.
fn label_centre(at: f32, half: f32, n: f32, f: f32) -> f32 {
    let edge = 0.3 * (1.6 * f).round();
    at.max(half - edge).min(n + edge - half)
}

/// The grids of a montage (see [`Montage::grids`]).
#[derive(Clone, Debug, PartialEq)]
pub struct MontageGrids {
    /// One grid per panel, in panel order.
    pub panels: Vec<Grid>,
    /// Per panel, the cells a user expression needed clamped into [0, 1].
    pub clamped: Vec<Clamped>,
    /// A − B and its symmetric range m = max |A − B|, when the montage has a difference panel.
    pub difference: Option<(Grid, f32)>,
}

/// A row of labelled heatmap panels with a shared colour bar.
#[derive(Clone, Debug, PartialEq)]
pub struct Montage {
    /// The panels, left to right.
    pub techniques: Vec<TechniqueRef>,
    /// Parameters shared by all panels.
    pub params: Params,
    /// G or G · cos y.
    pub quantity: Quantity,
    /// The colour map.
    pub colormap: Colormap,
    /// Each panel's side in pixels; each panel is a grid of that many cells a side.
    pub panel_size: u32,
    /// An extra panel A − B after the others, in a diverging colour map over a symmetric range
    /// with its own colour bar (the Compare view).
    pub difference: Option<(TechniqueRef, TechniqueRef)>,
    /// The window of the square the panels show (the whole square unless zoomed; a grid of
    /// `panel_size` cells a side over it), its axes labelled for it.
    pub window: Window,
}

impl Montage {
    /// The smallest panel side accepted (the message of [`Montage::figure_1`] says so too).
    pub const MIN_PANEL: u32 = 32;
    /// The largest panel side accepted.
    pub const MAX_PANEL: u32 = 2048;

    /// Figure 1's panels (a)–(e), checked.
    pub fn figure_1(
        params: Params,
        quantity: Quantity,
        colormap: Colormap,
        panel_size: u32,
    ) -> Result<Self> {
        if !(Self::MIN_PANEL..=Self::MAX_PANEL).contains(&panel_size) {
            return Err(Error::OutOfRange {
                name: "panel size",
                value: panel_size.to_string(),
                allowed: "32 to 2048 pixels (and grid cells) a side",
            });
        }
        Ok(Self {
            techniques: Technique::FIGURE_1.map(TechniqueRef::from).to_vec(),
            params,
            quantity,
            colormap,
            panel_size,
            difference: None,
            window: Window::FULL,
        })
    }

    /// One technique's annotated heatmap.
    pub fn single(
        technique: impl Into<TechniqueRef>,
        params: Params,
        quantity: Quantity,
        colormap: Colormap,
        panel_size: u32,
    ) -> Result<Self> {
        Ok(Self {
            techniques: vec![technique.into()],
            ..Self::figure_1(params, quantity, colormap, panel_size)?
        })
    }

    /// Two techniques and their difference A − B (the Compare view).
    pub fn compare(
        a: impl Into<TechniqueRef>,
        b: impl Into<TechniqueRef>,
        params: Params,
        quantity: Quantity,
        colormap: Colormap,
        panel_size: u32,
    ) -> Result<Self> {
        let (a, b) = (a.into(), b.into());
        Ok(Self {
            techniques: vec![a.clone(), b.clone()],
            difference: Some((a, b)),
            ..Self::figure_1(params, quantity, colormap, panel_size)?
        })
    }

    /// The caption: quantity and parameters, parts joined by [`CAPTION_SEPARATOR`].
    pub fn caption(&self) -> String {
        let p = &self.params;
        let on = |b: bool| if b { "on" } else { "off" };
        let angles = format!("α = {} rad, δ = {} rad", trim(p.alpha), trim(p.delta));
        let mut caption = if p.renderer == crate::renderer::Renderer::Paper {
            // The published options only where a panel reads them (Chiang's smoothing also
            // reaches the sine technique).
            let reads = |f: fn(crate::techniques::Uses) -> bool| self.shown().any(|t| f(t.uses()));
            let mut c = format!("{}{CAPTION_SEPARATOR}{angles}", self.quantity.label());
            if reads(|u| u.smoothing) {
                c += &format!("{CAPTION_SEPARATOR}Chiang smoothing {}", on(p.smoothing));
            }
            if reads(|u| u.clamp_alpha2) {
                c += &format!("{CAPTION_SEPARATOR}Estevez α² clamp {}", on(p.clamp_alpha2));
            }
            c
        } else {
            // The renderer's code has its constants built in: α and δ only for user techniques.
            let mut c = format!(
                "{}{CAPTION_SEPARATOR}as {} ships it",
                self.quantity.label(),
                p.renderer.name()
            );
            let user_angles = self
                .shown()
                .any(|t| t.user().is_some_and(|u| u.technique.reads_alpha_delta()));
            if user_angles {
                c += &format!("{CAPTION_SEPARATOR}user techniques: {angles}");
            }
            c
        };
        if !self.window.is_full() {
            let w = self.window;
            let r = |v: f64| short(v);
            caption += &format!(
                "{CAPTION_SEPARATOR}window x {} to {}, y {} to {} rad",
                r(w.x0),
                r(w.x1),
                r(w.y0),
                r(w.y1)
            );
        }
        // The parameters only some panels read, each said once, in panel order.
        let mut parts: Vec<String> = Vec::new();
        for t in self.shown() {
            let part = match t {
                TechniqueRef::User(u) => {
                    let expr = caption_expr(&u.technique.expr);
                    let mut part = format!("{}: G = {expr}", u.technique.name);
                    if !u.technique.params.is_empty() {
                        part += &format!(" with {}", u.values_summary());
                    }
                    Some(part)
                }
                t if t.uses().offset => Some(format!("shading offset s = {}", trim(p.offset))),
                _ => None,
            };
            if let Some(part) = part.filter(|part| !parts.contains(part)) {
                parts.push(part);
            }
        }
        for part in parts {
            caption += &format!("{CAPTION_SEPARATOR}{part}");
        }
        caption
    }

    /// Every technique the figure shows: the panels, then A and B of the difference.
    fn shown(&self) -> impl Iterator<Item = &TechniqueRef> {
        self.techniques
            .iter()
            .chain(self.difference.iter().flat_map(|(a, b)| [a, b]))
    }

    /// The distinct user techniques the figure shows, in order.
    pub fn users(&self) -> Vec<&crate::UserRef> {
        let mut users: Vec<&crate::UserRef> = Vec::new();
        for u in self.shown().filter_map(TechniqueRef::user) {
            if !users.contains(&u) {
                users.push(u);
            }
        }
        users
    }

    /// The grids the montage shows, each `panel_size` cells a side: one per panel with the
    /// cells a user expression needed clamped, and A − B with its symmetric range, from the
    /// panels' grids where A and B are among them.
    pub fn grids(&self) -> MontageGrids {
        let size = GridSize::square(self.panel_size)
            .expect("panel size is within grid limits")
            .with_window(self.window);
        let (panels, clamped): (Vec<_>, Vec<_>) = self
            .techniques
            .iter()
            .map(|t| Field::new(t, self.params, self.quantity).evaluate_counted(size))
            .unzip();
        let difference = self.difference.as_ref().map(|(a, b)| {
            let grid_of = |t: &TechniqueRef| match self.techniques.iter().position(|u| u == t) {
                Some(k) => panels[k].clone(),
                None => Field::new(t, self.params, self.quantity).evaluate(size),
            };
            // Over a round range, as the window's bar: ±1 and ±0.5, not ±0.9984.
            let (d, largest) = grid_of(a).difference(&grid_of(b));
            (d, crate::ticks::bar_range(largest))
        });
        MontageGrids {
            panels,
            clamped,
            difference,
        }
    }

    /// The montage as named columns of values, for CSV: each panel under its technique's id,
    /// then A − B as `A_minus_B`.
    pub fn columns<'a>(&self, grids: &'a MontageGrids) -> Vec<(String, &'a Grid)> {
        let mut columns: Vec<(String, &Grid)> = self
            .techniques
            .iter()
            .map(|t| t.id().to_owned())
            .zip(&grids.panels)
            .collect();
        if let (Some((a, b)), Some((diff, _))) = (&self.difference, &grids.difference) {
            columns.push((format!("{a}_minus_{b}"), diff));
        }
        columns
    }

    /// Draws the montage.
    pub fn render(&self) -> RgbImage {
        self.render_counted().0
    }

    /// Draws the montage, and says per panel how many cells a user expression needed clamped
    /// into [0, 1] (none for a built-in).
    pub fn render_counted(&self) -> (RgbImage, Vec<Clamped>) {
        let (canvas, clamped) = self.draw_counted();
        (canvas.into_image(), clamped)
    }

    /// Lays the montage out as marks on a canvas, the one layout its PNG, SVG and PDF all
    /// draw (see [`crate::canvas`]), with per panel the cells a user expression needed clamped.
    pub fn draw_counted(&self) -> (Canvas, Vec<Clamped>) {
        let MontageGrids {
            panels: grids,
            clamped,
            difference,
        } = self.grids();
        let n = self.panel_size;
        let l = Layout::new(self);
        let (nf, f, pad, tick, lh, top, gap, bar_w) =
            (l.n, l.f, l.pad, l.tick, l.lh, l.top, l.gap, l.bar_w);
        let left = l.left;
        let panels = self.techniques.len() as f32;
        let mut img = Canvas::new(l.width.ceil() as u32, l.height.ceil() as u32, WHITE);

        // Caption, top left, a line at a time.
        for (k, line) in l.caption.iter().enumerate() {
            let at = (left, pad + k as f32 * l.lh);
            img.text(line, at, f, (HAlign::Left, VAlign::Top), MUTED);
        }

        let lut = self.colormap.lut();
        let top_px = top.round();
        // Each panel's x title if it fits under its panel, or else one under the whole row.
        let titles_fit = text_width(X_TITLE, f) <= nf + gap * 0.8;
        for (p, (technique, grid)) in self.techniques.iter().zip(&grids).enumerate() {
            let x0 = (left + p as f32 * (nf + gap)).round();
            let panel = Panel {
                label: &technique.panel_label(),
                x_title: titles_fit,
                y_labels: p == 0,
            };
            panel.draw(&mut img, &l, lut.colorize(grid), (x0, top_px));
            if p == 0 {
                let cx = pad + lh / 2.0;
                img.text_vertical("y = ∠(Ns, ωi)", (cx, top_px + nf / 2.0), f, MUTED);
            }
        }

        if !titles_fit {
            let row = panels * nf + (panels - 1.0) * gap;
            let at = (left + row / 2.0, top_px + nf + tick + 3.0 + lh);
            img.text(X_TITLE, at, f, (HAlign::Center, VAlign::Top), MUTED);
        }

        // Shared colour bar: 1 at the top, 0 at the bottom.
        let bx = (left + panels * nf + (panels - 1.0) * gap + gap).round() as i64;
        let labels = ["0", "0.25", "0.5", "0.75", "1"].map(str::to_owned);
        colorbar(
            &mut img,
            &l,
            (bx, top_px as i64),
            |v| lut.color(v),
            &labels,
            self.quantity.label(),
        );

        // The difference panel and its own colour bar.
        if let (Some((a, b)), Some((diff, m))) = (&self.difference, difference) {
            let dl = crate::colormap::diverging_lut();
            let to_unit = |v: f32| 0.5 + 0.5 * v / m;
            let x0 =
                (bx + bar_w as i64 + l.bar_label_w.ceil() as i64 + tick as i64 + 8 + gap as i64)
                    as f32;
            let pixels: Vec<u8> = diff
                .values
                .iter()
                .flat_map(|&v| dl.color(to_unit(v)))
                .collect();
            let heat = RgbImage::from_raw(n, n, pixels).expect("n² pixels");
            let label = format!("{} − {}", a.name(), b.name());
            let panel = Panel {
                label: &label,
                x_title: false,
                y_labels: false,
            };
            panel.draw(&mut img, &l, heat, (x0, top_px));
            let dbx = (x0 + nf + gap).round() as i64;
            let labels = [-m, -m / 2.0, 0.0, m / 2.0, m].map(|v| bar_label(v, m));
            colorbar(
                &mut img,
                &l,
                (dbx, top_px as i64),
                |v| dl.color(v),
                &labels,
                "A − B",
            );
        }
        (img, clamped)
    }
}

/// One framed heatmap with its label above, x ticks and labels below and y ticks at its left.
struct Panel<'a> {
    label: &'a str,
    /// Draw the x axis title under the tick labels.
    x_title: bool,
    /// Label the y ticks (the leftmost panel).
    y_labels: bool,
}

impl Panel<'_> {
    fn draw(&self, img: &mut Canvas, l: &Layout, heat: RgbImage, (x0, y0): (f32, f32)) {
        let (n, nf, f, tick) = (l.n as u32, l.n, l.f, l.tick);
        img.image(x0 as i64, y0 as i64, heat);
        img.frame(x0 as i64 - 1, y0 as i64 - 1, n + 2, n + 2, INK);
        let above = (x0 + nf / 2.0, y0 - l.pad * 0.3);
        // A label wider than its panel and the gap beside it shrinks to fit, so that labels
        // never run into each other.
        let px = fit(self.label, l.fl, nf + l.gap * 0.8, 6.0);
        img.text(self.label, above, px, (HAlign::Center, VAlign::Bottom), INK);
        let w = l.window;
        for t in &l.x_ticks {
            let along = ((t.value - w.x0) / w.width()) as f32;
            let u = (x0 + along * (nf - 1.0)).round() as i64;
            img.vline(u, y0 as i64 + n as i64 + 1, tick as i64, INK);
            let half = text_width(&t.label, f) / 2.0;
            let centre = x0 + label_centre(u as f32 - x0, half, nf, f);
            let at = (centre, y0 + nf + tick + 3.0);
            img.text(&t.label, at, f, (HAlign::Center, VAlign::Top), INK);
        }
        if self.x_title {
            let at = (x0 + nf / 2.0, y0 + nf + tick + 3.0 + l.lh);
            img.text(X_TITLE, at, f, (HAlign::Center, VAlign::Top), MUTED);
        }
        for t in &l.y_ticks {
            let down = ((w.y1 - t.value) / w.height()) as f32;
            let v = (y0 + down * (nf - 1.0)).round() as i64;
            img.hline(x0 as i64 - 1 - tick as i64, v, tick as i64, INK);
            if self.y_labels {
                let at = (x0 - tick - 4.0, v as f32);
                img.text(&t.label, at, f, (HAlign::Right, VAlign::Middle), INK);
            }
        }
    }
}

/// A vertical colour bar at (x, y): `color(t)` for t from 1 (top) to 0, with five labels from
/// the bottom up and a title above.
fn colorbar(
    img: &mut Canvas,
    l: &Layout,
    (bx, by): (i64, i64),
    color: impl Fn(f32) -> [u8; 3],
    labels: &[String; 5],
    title: &str,
) {
    let n = l.n as u32;
    let bar_w = l.bar_w as i64;
    let bar = RgbImage::from_fn(bar_w as u32, n, |_, r| {
        Rgb(color(1.0 - r as f32 / (l.n - 1.0)))
    });
    img.image(bx, by, bar);
    img.frame(bx - 1, by - 1, bar_w as u32 + 2, n + 2, INK);
    // As the axes: see `labelled`.
    for (k, label) in labels.iter().enumerate() {
        if !labelled(k, n) {
            continue;
        }
        let v = k as f32 / 4.0;
        let row = by + ((1.0 - v) * (l.n - 1.0)).round() as i64;
        img.hline(bx + bar_w + 1, row, l.tick as i64, INK);
        let tx = (bx + bar_w + 1 + l.tick as i64 + 3) as f32;
        img.text(
            label,
            (tx, row as f32),
            l.f,
            (HAlign::Left, VAlign::Middle),
            INK,
        );
    }
    let centre = bx as f32 + l.bar_w / 2.0;
    img.text(
        title,
        (centre, l.top - l.pad * 0.3),
        l.fl,
        (HAlign::Center, VAlign::Bottom),
        INK,
    );
}

/// A number without trailing zeros, at most 4 decimals.
/// The longest expression a caption writes out whole, characters; a longer one is cut there
/// with an ellipsis (the figure's metadata holds it whole).
const CAPTION_EXPR_CHARS: usize = 80;

/// A user technique's expression as a caption writes it: on one line, its runs of white space
/// one space each, cut at [`CAPTION_EXPR_CHARS`].
fn caption_expr(expr: &str) -> String {
    let one_line = expr.split_whitespace().collect::<Vec<_>>().join(" ");
    if one_line.chars().count() <= CAPTION_EXPR_CHARS {
        one_line
    } else {
        let cut: String = one_line.chars().take(CAPTION_EXPR_CHARS - 1).collect();
        format!("{}…", cut.trim_end())
    }
}

/// A window corner for the caption: at most 8 significant digits (enough for any window a
/// figure can show), a typographic minus sign.
fn short(v: f64) -> String {
    let digits = (8 - (v.abs().max(1e-300).log10().floor() as i32 + 1)).clamp(0, 15) as usize;
    let s = format!("{v:.digits$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
    };
    s.replace('-', "−")
}

/// A label of the difference's colour bar, its range ±`m`: four decimals, or for a range
/// below 0.001 the value in scientific notation (1.5e-5), so a tiny difference never reads 0.
/// The signs are typographic minus signs; zero is "0".
pub fn bar_label(v: f32, m: f32) -> String {
    let text = if v == 0.0 {
        "0".to_owned()
    } else if m < 1e-3 {
        format!("{v:.1e}")
    } else {
        trim(v)
    };
    text.replace('-', "−")
}

fn trim(v: f32) -> String {
    let s = format!("{v:.4}");
    s.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// Where each part of a montage goes, in pixels.
struct Layout {
    /// The caption, broken into lines that fit the figure.
    caption: Vec<String>,
    n: f32,
    f: f32,
    fl: f32,
    pad: f32,
    tick: f32,
    lh: f32,
    left: f32,
    top: f32,
    gap: f32,
    bar_w: f32,
    bar_label_w: f32,
    width: f32,
    height: f32,
    /// The window the panels show, and its axes' ticks (y top to bottom).
    window: Window,
    x_ticks: Vec<Tick>,
    y_ticks: Vec<Tick>,
}

impl Layout {
    fn new(m: &Montage) -> Self {
        let n = m.panel_size as f32;
        let f = (n / 14.0).clamp(11.0, 28.0); // tick-label size
        let fl = f * 1.2; // panel-label size
        let pad = f;
        let tick = (f * 0.4).round().max(3.0);
        let lh = line_height(f);
        let (x_ticks, y_ticks) = axes_ticks(m.window, m.panel_size, f);
        let y_label_w = y_ticks
            .iter()
            .map(|t| text_width(&t.label, f))
            .fold(0.0, f32::max);
        let left = pad + lh + pad * 0.5 + y_label_w + tick + 4.0;
        let gap = (pad * 1.6).round();
        let bar_w = (f * 1.1).round();
        let panels = m.techniques.len() as f32;
        let bar_label_w = text_width("−0.125", f);
        let mut width = left + panels * n + panels * gap + bar_w + tick + 4.0 + bar_label_w + pad;
        if m.difference.is_some() {
            width += gap + 4.0 + n + gap + bar_w + tick + 4.0 + bar_label_w + pad;
        }
        // The caption wraps at its "·" separators to the figure's width, and the figure grows
        // by a line for each line it needs: text is never cut.
        let caption = wrap(&m.caption(), f, width - left - pad, CAPTION_SEPARATOR);
        let lines = caption.len().max(1) as f32;
        let top = pad + lines * lh + pad * 0.6 + line_height(fl) + pad * 0.4;
        let height = top + n + tick + 4.0 + lh * 2.1 + pad;
        Self {
            window: m.window,
            x_ticks,
            y_ticks,
            caption,
            n,
            f,
            fl,
            pad,
            tick,
            lh,
            left,
            top,
            gap,
            bar_w,
            bar_label_w,
            width,
            height,
        }
    }
}

/// The top-left pixel of panel `p`'s heatmap in a rendered montage.
pub fn panel_origin(m: &Montage, p: usize) -> (u32, u32) {
    let l = Layout::new(m);
    (
        (l.left + p as f32 * (l.n + l.gap)).round() as u32,
        l.top.round() as u32,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panels_hold_the_exported_pixels() {
        let m = Montage::figure_1(Params::default(), Quantity::G, Colormap::Viridis, 64).unwrap();
        let img = m.render();
        let lut = m.colormap.lut();
        let size = GridSize::square(64).unwrap();
        for (p, t) in m.techniques.iter().enumerate() {
            let grid = Field::new(t, m.params, m.quantity).evaluate(size);
            let (x0, y0) = panel_origin(&m, p);
            for (i, j) in [(0, 0), (10, 50), (63, 63), (32, 5)] {
                let want = lut.color(grid.at(i, j));
                assert_eq!(
                    img.get_pixel(x0 + i, y0 + j).0,
                    want,
                    "panel {p} cell ({i},{j})"
                );
            }
        }
    }

    #[test]
    fn single_and_compare_figures() {
        let p = Params::default();
        let single = Montage::single(Technique::Chiang, p, Quantity::G, Colormap::Viridis, 64)
            .unwrap()
            .render();
        let compare = Montage::compare(
            Technique::DreamWorks,
            Technique::Chiang,
            p,
            Quantity::G,
            Colormap::Viridis,
            64,
        )
        .unwrap();
        let img = compare.render();
        assert!(img.width() > single.width() + 2 * 64);
        // The first panel of the compare figure is the DreamWorks heatmap.
        let (x0, y0) = panel_origin(&compare, 0);
        let grid = Field::new(Technique::DreamWorks, p, Quantity::G)
            .evaluate(GridSize::square(64).unwrap());
        assert_eq!(
            img.get_pixel(x0 + 5, y0 + 60).0,
            Colormap::Viridis.lut().color(grid.at(5, 60))
        );
    }

    /// The caption is never cut: a figure too narrow for it on one line wraps it and grows.
    #[test]
    fn a_narrow_figure_wraps_its_caption() {
        let p = Params::default();
        let single =
            Montage::single(Technique::Chiang, p, Quantity::G, Colormap::Viridis, 64).unwrap();
        let l = Layout::new(&single);
        assert!(l.caption.len() > 1, "{:?}", l.caption);
        assert!(
            l.caption
                .iter()
                .all(|line| text_width(line, l.f) <= l.width - l.left - l.pad)
        );
        assert_eq!(
            l.caption
                .join(" ")
                .split_whitespace()
                .filter(|w| *w != "·")
                .count(),
            single
                .caption()
                .split_whitespace()
                .filter(|w| *w != "·")
                .count()
        );
        // The panels move down by the extra lines (against a wider figure at the same size).
        let wide = Montage::figure_1(p, Quantity::G, Colormap::Viridis, 64).unwrap();
        let lw = Layout::new(&wide);
        let extra = (l.caption.len() - lw.caption.len()) as f32;
        assert!(extra >= 1.0 && (l.top - lw.top - extra * l.lh).abs() < 1e-3);
        let img = single.render();
        assert_eq!(img.height(), l.height.ceil() as u32);
    }

    /// At the smallest panels the labels shrink and the axis title is said once, so no text
    /// runs into its neighbour.
    #[test]
    fn small_panels_keep_their_text_apart() {
        let count = |n| axes_ticks(Window::FULL, n, 14.0);
        assert_eq!(count(256).0.len(), 5);
        assert_eq!(count(100).0.len(), 3);
        assert_eq!(count(32).1.len(), 2);
        let m = Montage::figure_1(Params::default(), Quantity::G, Colormap::Viridis, 32).unwrap();
        let l = Layout::new(&m);
        assert!(
            text_width(X_TITLE, l.f) > l.n + l.gap * 0.8,
            "the title must not fit here"
        );
        // Two tick labels at the ends of a 32-pixel panel do not touch.
        let ends = crate::ticks::axis_ticks(0.0, std::f64::consts::FRAC_PI_2, 5);
        let (a, b) = (
            text_width(&ends[0].label, l.f),
            text_width(&ends[4].label, l.f),
        );
        assert!(a / 2.0 + b / 2.0 < l.n);
        let img = m.render();
        assert_eq!(img.height(), l.height.ceil() as u32);
    }

    /// A deep zoom's long x labels still come three to a panel from 160 pixels, apart, inside
    /// the window and off the gap beside the panel (the core's own sets gave one or two).
    #[test]
    fn deep_windows_label_three_x_ticks() {
        let quarter = std::f64::consts::FRAC_PI_4;
        for x0 in [0.0, 0.3, quarter, std::f64::consts::FRAC_PI_2 - 8e-5] {
            for width in [2e-5, 1e-5, 3.3e-5, 7e-5] {
                let window = Window::new(x0, x0 + width, 0.1, 0.1 + width).unwrap();
                for n in [160, 256, 512] {
                    let f = (n as f32 / 14.0).clamp(11.0, 28.0);
                    let (x, _) = axes_ticks(window, n, f);
                    assert!(x.len() >= 3, "{x0} + {width} at {n} px: {x:?}");
                    let edge = 0.3 * (1.6 * f).round();
                    let mut last = f32::NEG_INFINITY;
                    for t in &x {
                        assert!((window.x0..=window.x1).contains(&t.value), "{t:?}");
                        let at = ((t.value - window.x0) / width) as f32 * n as f32;
                        let half = text_width(&t.label, f) / 2.0;
                        let c = label_centre(at, half, n as f32, f);
                        assert!((c - at).abs() < 0.5, "{t:?} moved off its tick at {n} px");
                        assert!(c - half >= -edge && c + half <= n as f32 + edge, "{t:?}");
                        assert!(c - half >= last + f * 0.5, "{x:?} touch at {n} px");
                        last = c + half;
                    }
                }
            }
        }
    }

    #[test]
    fn rejects_bad_panel_sizes() {
        for n in [0, 31, 2049] {
            let err = Montage::figure_1(Params::default(), Quantity::G, Colormap::Viridis, n)
                .unwrap_err();
            assert!(err.to_string().contains(&n.to_string()), "{err}");
        }
    }

    #[test]
    fn caption_says_each_panel_only_parameter_once() {
        let decl = crate::expr::ParamDecl {
            name: "k".into(),
            min: 0.0,
            max: 4.0,
            default: 2.0,
        };
        let t = crate::UserTechnique::new("mine", "ng_wi * k", vec![decl], "").unwrap();
        let mine = TechniqueRef::from(crate::UserRef::new(t));
        let m = Montage::compare(
            mine.clone(),
            Technique::ShadingOffset,
            Params::default(),
            Quantity::G,
            Colormap::Viridis,
            64,
        )
        .unwrap();
        let c = m.caption();
        let part = "mine: G = ng_wi * k with k=2";
        assert_eq!(c.matches(part).count(), 1, "{c}");
        assert_eq!(c.matches("shading offset s = 0.5").count(), 1, "{c}");
        assert!(c.find(part) < c.find("shading offset"), "panel order: {c}");
        assert_eq!(m.users().len(), 1);
    }

    /// A user technique's caption writes its expression, on one line and cut when long, so
    /// that the figure says what it plots.
    #[test]
    fn caption_writes_a_user_expression() {
        let t = crate::UserTechnique::new("--expr", "max(ng_wi,\n   0) ^ 2", vec![], "").unwrap();
        let m = Montage::single(
            crate::UserRef::new(t),
            Params::default(),
            Quantity::G,
            Colormap::Viridis,
            64,
        )
        .unwrap();
        assert!(
            m.caption().contains("--expr: G = max(ng_wi, 0) ^ 2"),
            "{}",
            m.caption()
        );
        let long = format!("ng_wi{}", " + 0 * ng_wi".repeat(20));
        let t = crate::UserTechnique::new("long", &long, vec![], "").unwrap();
        let m = Montage::single(
            crate::UserRef::new(t),
            Params::default(),
            Quantity::G,
            Colormap::Viridis,
            64,
        )
        .unwrap();
        let c = m.caption();
        let part = c
            .split(CAPTION_SEPARATOR)
            .find(|p| p.starts_with("long"))
            .unwrap();
        assert!(part.ends_with('…'), "{part}");
        assert!(
            part.chars().count() <= "long: G = ".len() + CAPTION_EXPR_CHARS,
            "{part}"
        );
    }

    /// A figure names the published options its panels read, and only those.
    #[test]
    fn caption_names_only_the_options_its_panels_read() {
        let one = |t: Technique| {
            Montage::single(t, Params::default(), Quantity::G, Colormap::Viridis, 64)
                .unwrap()
                .caption()
        };
        let dw = one(Technique::DreamWorks);
        assert!(!dw.contains("smoothing") && !dw.contains("clamp"), "{dw}");
        assert!(one(Technique::Chiang).contains("Chiang smoothing on"));
        assert!(!one(Technique::Chiang).contains("clamp"));
        assert!(one(Technique::Estevez).contains("Estevez α² clamp on"));
    }

    #[test]
    fn caption_names_the_parameters() {
        let m =
            Montage::figure_1(Params::default(), Quantity::Shaded, Colormap::Magma, 64).unwrap();
        let c = m.caption();
        assert!(
            c.contains("α = 0.05 rad") && c.contains("δ = 0.1 rad") && c.contains("cos y"),
            "{c}"
        );
    }
}
