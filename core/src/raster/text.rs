//! Text for exported figures, drawn without system fonts: the fonts egui ships (Ubuntu Light,
//! with Hack for any glyph it lacks), embedded through `epaint_default_fonts`, rasterised with
//! `ab_glyph`.

use ab_glyph::{Font, FontRef, Glyph, GlyphId, PxScale, ScaleFont, point};
use image::{GrayImage, Luma, Rgb, RgbImage};
use std::sync::OnceLock;

/// Horizontal anchor of a text run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HAlign {
    /// `x` is the left edge.
    Left,
    /// `x` is the centre.
    Center,
    /// `x` is the right edge.
    Right,
}

/// Vertical anchor of a text run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VAlign {
    /// `y` is the top of the line box.
    Top,
    /// `y` is the middle of the line box.
    Middle,
    /// `y` is the bottom of the line box.
    Bottom,
}

fn fonts() -> &'static [FontRef<'static>; 2] {
    static FONTS: OnceLock<[FontRef<'static>; 2]> = OnceLock::new();
    FONTS.get_or_init(|| {
        let load = |bytes: &'static [u8]| FontRef::try_from_slice(bytes).expect("embedded font");
        [
            load(epaint_default_fonts::UBUNTU_LIGHT),
            load(epaint_default_fonts::HACK_REGULAR),
        ]
    })
}

/// The font (index into [`fonts`]) and glyph that draw `c`.
fn glyph_for(c: char) -> (usize, GlyphId) {
    for (n, font) in fonts().iter().enumerate() {
        let id = font.glyph_id(c);
        if id.0 != 0 {
            return (n, id);
        }
    }
    (0, fonts()[0].glyph_id(c))
}

/// Whether every character of `text` has a glyph in the embedded fonts.
pub fn covers(text: &str) -> bool {
    text.chars()
        .all(|c| c.is_whitespace() || glyph_for(c).1.0 != 0)
}

/// The height of a line box at `px` pixels.
pub fn line_height(px: f32) -> f32 {
    fonts()[0].as_scaled(PxScale::from(px)).height()
}

/// The em size, in pixels, of font `font` (index into [`FONT_FILES`]) drawn at `px`: the raster
/// scales each font so that its ascent − descent is `px` (ab_glyph's `PxScale`), so its em is
/// smaller by that height's share of the em (Ubuntu Light: 1.121 em). What vector outputs give
/// as the font size.
pub fn em_px(font: usize, px: f32) -> f32 {
    let f = &fonts()[font];
    let height = f.ascent_unscaled() - f.descent_unscaled();
    px * f.units_per_em().unwrap_or(1000.0) / height
}

/// The distance from a line box's top to its baseline at `px` pixels.
pub fn ascent(px: f32) -> f32 {
    fonts()[0].as_scaled(PxScale::from(px)).ascent()
}

/// The embedded fonts' names and files, in the order text falls back through them: the
/// figures' text in vector outputs embeds these.
pub const FONT_FILES: [(&str, &[u8]); 2] = [
    ("Ubuntu-Light", epaint_default_fonts::UBUNTU_LIGHT),
    ("Hack-Regular", epaint_default_fonts::HACK_REGULAR),
];

/// One glyph of a laid-out line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlacedGlyph {
    /// The font (index into [`FONT_FILES`]).
    pub font: usize,
    /// The glyph's id in that font.
    pub id: u16,
    /// The character it draws.
    pub c: char,
    /// Its pen position from the line's start, in pixels (kerning included).
    pub x: f32,
    /// Its advance width, in pixels.
    pub advance: f32,
}

/// A line laid out as the raster draws it: each glyph's font, id and pen position at `px`.
pub fn placed_glyphs(text: &str, px: f32) -> Vec<PlacedGlyph> {
    let scale = PxScale::from(px);
    let (glyphs, _) = layout(text, px);
    glyphs
        .into_iter()
        .zip(text.chars())
        .map(|((font, g), c)| PlacedGlyph {
            font,
            id: g.id.0,
            c,
            x: g.position.x,
            advance: fonts()[font].as_scaled(scale).h_advance(g.id),
        })
        .collect()
}

/// A font's metrics in its own units: units per em, ascent, descent (negative), bounding box
/// (x0, y0, x1, y1), and each glyph's advance.
pub fn font_metrics(font: usize) -> (f32, f32, f32, [f32; 4]) {
    let f = &fonts()[font];
    let em = f.units_per_em().unwrap_or(1000.0);
    // ab_glyph gives no global box; the em square, ascent to descent, bounds every glyph the
    // figures use closely enough for a font descriptor (readers lay text out from the widths).
    let (ascent, descent) = (f.ascent_unscaled(), f.descent_unscaled());
    (em, ascent, descent, [0.0, descent, em, ascent])
}

/// A glyph's advance in its font's units.
pub fn advance_units(font: usize, id: u16) -> f32 {
    fonts()[font].h_advance_unscaled(GlyphId(id))
}

/// Lays out a single line: glyphs positioned from a baseline at y = ascent, x = 0.
fn layout(text: &str, px: f32) -> (Vec<(usize, Glyph)>, f32) {
    let scale = PxScale::from(px);
    let ascent = fonts()[0].as_scaled(scale).ascent();
    let mut x = 0.0;
    let mut last: Option<(usize, GlyphId)> = None;
    let mut glyphs = Vec::with_capacity(text.len());
    for c in text.chars() {
        let (n, id) = glyph_for(c);
        let font = fonts()[n].as_scaled(scale);
        if let Some((ln, lid)) = last
            && ln == n
        {
            x += font.kern(lid, id);
        }
        glyphs.push((n, id.with_scale_and_position(scale, point(x, ascent))));
        x += font.h_advance(id);
        last = Some((n, id));
    }
    (glyphs, x)
}

/// The advance width of a line of text at `px` pixels.
pub fn text_width(text: &str, px: f32) -> f32 {
    layout(text, px).1
}

/// Breaks `text` into lines of at most `max_width` pixels at `px`: at its `separator`s first
/// (kept at the end of the line they close), then at spaces; a word wider than the line gets a
/// line of its own, whole (text is never cut).
pub fn wrap(text: &str, px: f32, max_width: f32, separator: &str) -> Vec<String> {
    let mut pieces: Vec<String> = Vec::new();
    let parts: Vec<&str> = text.split(separator).collect();
    for (k, part) in parts.iter().enumerate() {
        let sep = if k + 1 < parts.len() {
            separator.trim_end()
        } else {
            ""
        };
        pieces.push(format!("{part}{sep}"));
    }
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for piece in pieces {
        let joined = if line.is_empty() {
            piece.clone()
        } else {
            format!("{line}{}{piece}", &separator[separator.trim_end().len()..])
        };
        if text_width(&joined, px) <= max_width {
            line = joined;
            continue;
        }
        if !line.is_empty() {
            lines.push(std::mem::take(&mut line));
        }
        // The piece alone: at spaces if it is still too wide.
        for word in piece.split(' ').filter(|w| !w.is_empty()) {
            let joined = if line.is_empty() {
                word.to_owned()
            } else {
                format!("{line} {word}")
            };
            if text_width(&joined, px) <= max_width || line.is_empty() {
                line = joined;
            } else {
                lines.push(std::mem::replace(&mut line, word.to_owned()));
            }
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// The largest size up to `px` (and at least `min_px`) at which `text` fits in `max_width`.
pub fn fit(text: &str, px: f32, max_width: f32, min_px: f32) -> f32 {
    let w = text_width(text, px);
    if w <= max_width || w <= 0.0 {
        px
    } else {
        (px * max_width / w).floor().max(min_px)
    }
}

/// Renders a line of text as coverage in a grey image just big enough to hold it.
pub fn render_mask(text: &str, px: f32) -> GrayImage {
    let (glyphs, width) = layout(text, px);
    let w = width.ceil().max(1.0) as u32 + 2;
    let h = line_height(px).ceil().max(1.0) as u32 + 2;
    let mut mask = GrayImage::new(w, h);
    for (n, glyph) in glyphs {
        if let Some(outlined) = fonts()[n].outline_glyph(glyph) {
            let b = outlined.px_bounds();
            outlined.draw(|gx, gy, cov| {
                let x = b.min.x as i64 + gx as i64 + 1;
                let y = b.min.y as i64 + gy as i64 + 1;
                if x >= 0 && y >= 0 && (x as u32) < w && (y as u32) < h {
                    let p = mask.get_pixel_mut(x as u32, y as u32);
                    let v = (p.0[0] as f32 + cov * 255.0).min(255.0);
                    *p = Luma([v as u8]);
                }
            });
        }
    }
    mask
}

/// Blends a coverage mask onto an image with its top-left corner at (x, y).
pub fn blend_mask(image: &mut RgbImage, mask: &GrayImage, x: i64, y: i64, color: [u8; 3]) {
    for (mx, my, cov) in mask.enumerate_pixels() {
        let (px, py) = (x + mx as i64, y + my as i64);
        if cov.0[0] == 0 || px < 0 || py < 0 {
            continue;
        }
        let (px, py) = (px as u32, py as u32);
        if px >= image.width() || py >= image.height() {
            continue;
        }
        let a = cov.0[0] as f32 / 255.0;
        let dst = image.get_pixel_mut(px, py);
        let mut out = [0u8; 3];
        for k in 0..3 {
            out[k] = (dst.0[k] as f32 * (1.0 - a) + color[k] as f32 * a).round() as u8;
        }
        *dst = Rgb(out);
    }
}

/// Draws a line of text anchored at (x, y).
pub fn draw_text(
    image: &mut RgbImage,
    text: &str,
    (x, y): (f32, f32),
    px: f32,
    (h, v): (HAlign, VAlign),
    color: [u8; 3],
) {
    let mask = render_mask(text, px);
    let (w, ht) = (mask.width() as f32, mask.height() as f32);
    let left = match h {
        HAlign::Left => x - 1.0,
        HAlign::Center => x - w / 2.0,
        HAlign::Right => x - w + 1.0,
    };
    let top = match v {
        VAlign::Top => y - 1.0,
        VAlign::Middle => y - ht / 2.0,
        VAlign::Bottom => y - ht + 1.0,
    };
    blend_mask(image, &mask, left.round() as i64, top.round() as i64, color);
}

/// Draws a line of text turned 90° counter-clockwise (reading bottom to top), centred at (x, y).
pub fn draw_text_vertical(
    image: &mut RgbImage,
    text: &str,
    (x, y): (f32, f32),
    px: f32,
    color: [u8; 3],
) {
    let mask = image::imageops::rotate270(&render_mask(text, px));
    let left = x - mask.width() as f32 / 2.0;
    let top = y - mask.height() as f32 / 2.0;
    blend_mask(image, &mask, left.round() as i64, top.round() as i64, color);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_keeps_every_word_and_fits_the_width() {
        let sep = "   ·   ";
        let text =
            "G   ·   α = 0.05 rad, δ = 0.1 rad   ·   Chiang smoothing on   ·   Estevez α² clamp on";
        let px = 14.0;
        // Wide enough: one line, unchanged.
        assert_eq!(wrap(text, px, 10_000.0, sep), vec![text.to_owned()]);
        for width in [120.0, 200.0, 300.0] {
            let lines = wrap(text, px, width, sep);
            assert!(lines.len() > 1, "{width}: {lines:?}");
            // Every line fits (no single word here is wider than 120 px).
            assert!(
                lines.iter().all(|l| text_width(l, px) <= width),
                "{width}: {lines:?}"
            );
            // Nothing lost: the words, in order, are the text's.
            let words = |s: &str| {
                s.split_whitespace()
                    .filter(|w| *w != "·")
                    .map(str::to_owned)
                    .collect::<Vec<_>>()
            };
            assert_eq!(words(&lines.join(" ")), words(text), "{width}");
        }
        // A word wider than the line stands whole on its own line.
        let lines = wrap("a verylongwordindeed b", px, 30.0, sep);
        assert!(
            lines.contains(&"verylongwordindeed".to_owned()),
            "{lines:?}"
        );
    }

    #[test]
    fn fitting_shrinks_only_what_is_too_wide() {
        assert_eq!(fit("(a) None", 14.0, 1000.0, 6.0), 14.0);
        let px = fit("(e) DreamWorks", 14.0, 40.0, 6.0);
        assert!(px < 14.0 && (text_width("(e) DreamWorks", px) <= 40.0 || px == 6.0));
        assert_eq!(fit("(e) DreamWorks", 14.0, 1.0, 6.0), 6.0);
    }

    #[test]
    fn embedded_fonts_cover_the_figure_labels() {
        for s in [
            "(a) None",
            "−π/2",
            "3π/8",
            "x = ∠(Ns, Ng)",
            "y = ∠(Ns, ωi)",
            "α δ · ²",
        ] {
            assert!(covers(s), "no glyph for some character of {s:?}");
        }
    }

    #[test]
    fn text_draws_ink_where_asked() {
        let mut img = RgbImage::from_pixel(100, 40, Rgb([255, 255, 255]));
        draw_text(
            &mut img,
            "Hi",
            (10.0, 10.0),
            16.0,
            (HAlign::Left, VAlign::Top),
            [0, 0, 0],
        );
        let dark = img.pixels().filter(|p| p.0[0] < 128).count();
        assert!(dark > 20, "only {dark} dark pixels");
        // Nothing left of the anchor or far to the right.
        for y in 0..40 {
            for x in (0..8).chain(40..100) {
                assert_eq!(img.get_pixel(x, y).0, [255, 255, 255], "ink at ({x},{y})");
            }
        }
        assert!(text_width("Hi", 16.0) > 10.0);
    }
}
