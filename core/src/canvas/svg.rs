//! A canvas as SVG, written with the `svg` crate: text as `<text>` in the figure's font (Ubuntu
//! Light, falling back to the reader's sans-serif, each line held to the width the layout gave
//! it with `textLength`, so a stand-in font never runs into its neighbours), lines and frames
//! as `<rect>`s, each image
//! as an embedded PNG shown pixel for pixel (`image-rendering: pixelated`), and the figure's
//! settings as readable text in `<title>` and `<desc>`. One SVG pixel is one PNG pixel.

use super::{Canvas, HAlign, Mark, clean, text_origin};
use crate::raster::text::{em_px, text_width};
use base64::Engine;
use image::RgbImage;
use std::io;
use svg::Document;
use svg::node::element::{Description, Group, Image, Rectangle, Text, Title};

/// The font the figures' text asks for, and what stands in where it is not installed.
const FONT_FAMILY: &str = "'Ubuntu Light', Ubuntu, 'DejaVu Sans', sans-serif";

/// The canvas as an SVG document: `title` in `<title>` and each `(key, value)` of `entries`
/// as a `key: value` line of `<desc>`.
pub fn to_svg(canvas: &Canvas, title: &str, entries: &[(String, String)]) -> io::Result<String> {
    let (w, h) = (canvas.width, canvas.height);
    let desc: Vec<String> = entries
        .iter()
        .map(|(k, v)| format!("{k}: {}", clean(v)))
        .collect();
    let mut group = Group::new()
        .set("font-family", FONT_FAMILY)
        .set("font-weight", 300)
        .add(
            Rectangle::new()
                .set("width", w)
                .set("height", h)
                .set("fill", hex(canvas.background)),
        );
    for mark in &canvas.marks {
        group = match mark {
            Mark::Fill { x, y, w, h, color } => group.add(
                Rectangle::new()
                    .set("x", *x)
                    .set("y", *y)
                    .set("width", *w)
                    .set("height", *h)
                    .set("fill", hex(*color)),
            ),
            Mark::Text {
                text,
                at,
                px,
                align,
                color,
            } => {
                let (_, baseline) = text_origin(text, *at, *px, *align);
                let anchor = match align.0 {
                    HAlign::Left => "start",
                    HAlign::Center => "middle",
                    HAlign::Right => "end",
                };
                group.add(
                    Text::new(spaced(text))
                        .set("x", num(at.0))
                        .set("y", num(baseline))
                        .set("font-size", num(em_px(0, *px)))
                        .set("text-anchor", anchor)
                        .set("textLength", num(text_width(text, *px)))
                        .set("lengthAdjust", "spacingAndGlyphs")
                        .set("fill", hex(*color)),
                )
            }
            Mark::VerticalText {
                text,
                at,
                px,
                color,
            } => {
                // Centred on its box, as the raster turns it: the baseline lies (ascent − half
                // a line) to the right of the centre once turned.
                let below =
                    crate::raster::text::ascent(*px) - crate::raster::text::line_height(*px) / 2.0;
                let turn = format!("translate({} {}) rotate(-90)", num(at.0), num(at.1));
                group.add(
                    Text::new(spaced(text))
                        .set("transform", turn)
                        .set("y", num(below))
                        .set("font-size", num(em_px(0, *px)))
                        .set("text-anchor", "middle")
                        .set("textLength", num(text_width(text, *px)))
                        .set("lengthAdjust", "spacingAndGlyphs")
                        .set("fill", hex(*color)),
                )
            }
            Mark::Image { x, y, image } => group.add(
                Image::new()
                    .set("x", *x)
                    .set("y", *y)
                    .set("width", image.width())
                    .set("height", image.height())
                    .set("preserveAspectRatio", "none")
                    .set("style", "image-rendering:pixelated")
                    .set("xlink:href", png_data_uri(image)?),
            ),
        };
    }
    let document = Document::new()
        .set("xmlns:xlink", "http://www.w3.org/1999/xlink")
        .set("width", w)
        .set("height", h)
        .set("viewBox", (0, 0, w, h))
        .add(Title::new(clean(title)))
        .add(Description::new().add(svg::node::Text::new(desc.join("\n"))))
        .add(group);
    Ok(document.to_string())
}

/// `#rrggbb`.
fn hex([r, g, b]: [u8; 3]) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// A coordinate to two decimals, without trailing zeros.
fn num(v: f32) -> String {
    let s = format!("{v:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// A line for `<text>`: cleaned, and every space that follows another made a no-break space,
/// since SVG folds a run of spaces into one (the caption's separators are three wide).
fn spaced(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut last_space = false;
    for c in clean(text).chars() {
        let space = c == ' ';
        out.push(if space && last_space { '\u{a0}' } else { c });
        last_space = space;
    }
    out
}

/// An image as a `data:` URI of its PNG encoding.
fn png_data_uri(image: &RgbImage) -> io::Result<String> {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, image.width(), image.height());
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    encoder.set_compression(png::Compression::Fast);
    let mut writer = encoder.write_header().map_err(io::Error::other)?;
    writer
        .write_image_data(image.as_raw())
        .map_err(io::Error::other)?;
    writer.finish().map_err(io::Error::other)?;
    let b64 = base64::engine::general_purpose::STANDARD.encode(&bytes);
    Ok(format!("data:image/png;base64,{b64}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::canvas::VAlign;

    #[test]
    fn every_mark_is_in_the_document() {
        let (c, entries) = crate::canvas::test_canvas("a < b & c", "y = ∠(Ns, ωi)");
        let doc = to_svg(&c, "A figure", &entries).unwrap();
        assert!(doc.starts_with("<svg"), "{doc}");
        assert!(doc.contains("<title>A figure</title>"));
        assert!(doc.contains("Parameters: alpha=0.05 delta=0.1"));
        assert!(doc.contains("a &lt; b &amp; c"), "{doc}");
        assert!(doc.contains("y = ∠(Ns, ωi)"));
        assert!(doc.contains("rotate(-90)"));
        assert!(doc.contains(r#"text-anchor="middle""#));
        assert_eq!(
            doc.matches("<rect").count(),
            1 + 4,
            "background and the frame's sides"
        );
        assert!(doc.contains("data:image/png;base64,"));
        assert!(doc.contains(r#"width="7" height="8""#) || doc.contains(r#"height="8""#));
    }

    #[test]
    fn runs_of_spaces_survive() {
        assert_eq!(spaced("a   ·   b"), "a \u{a0}\u{a0}· \u{a0}\u{a0}b");
        assert_eq!(spaced("a b"), "a b");
    }

    #[test]
    fn control_characters_never_reach_the_document() {
        let mut c = Canvas::new(10, 10, [255; 3]);
        c.text(
            "a\u{1b}[31mb\u{0}",
            (0.0, 0.0),
            10.0,
            (HAlign::Left, VAlign::Top),
            [0; 3],
        );
        let doc = to_svg(&c, "t\u{7}", &[]).unwrap();
        assert!(
            !doc.chars().any(|ch| ch.is_control() && ch != '\n'),
            "{doc:?}"
        );
    }
}
