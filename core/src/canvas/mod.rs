//! One layout, three outputs: an annotated figure is laid out once as a list of marks in pixel
//! coordinates (text, one-pixel lines and frames, embedded images), and each output draws the
//! same list: [`Canvas::to_image`] rasterises it for PNG exactly as the figure always looked,
//! [`svg::to_svg`] writes it as SVG (text and lines as vectors, images as embedded PNG) and
//! [`pdf::to_pdf`] as PDF (text in the embedded fonts, subset, so it can be searched and
//! copied). A figure for a paper is then the PNG's layout, to the pixel, at any zoom.

pub mod pdf;
mod raster;
pub mod svg;

pub use crate::raster::text::{HAlign, VAlign};
use image::RgbImage;

/// One thing drawn on a canvas, in pixel coordinates (x right, y down, origin top left).
#[derive(Clone, Debug, PartialEq)]
pub enum Mark {
    /// A filled axis-aligned rectangle of whole pixels: lines, ticks and frames.
    Fill {
        /// Left edge.
        x: i64,
        /// Top edge.
        y: i64,
        /// Width in pixels.
        w: u32,
        /// Height in pixels.
        h: u32,
        /// sRGB colour.
        color: [u8; 3],
    },
    /// A line of text in the figure's font, anchored at `at`.
    Text {
        /// The text.
        text: String,
        /// The anchor point.
        at: (f32, f32),
        /// Font size in pixels.
        px: f32,
        /// Which point of the line's box `at` is.
        align: (HAlign, VAlign),
        /// sRGB colour.
        color: [u8; 3],
    },
    /// A line of text turned 90° counter-clockwise (reading bottom to top), its box centred
    /// at `at`.
    VerticalText {
        /// The text.
        text: String,
        /// The centre of the line's box.
        at: (f32, f32),
        /// Font size in pixels.
        px: f32,
        /// sRGB colour.
        color: [u8; 3],
    },
    /// An image placed pixel for pixel with its top-left corner at (x, y): a heatmap at its
    /// full grid resolution, a colour bar, a row of spheres.
    Image {
        /// Left edge.
        x: i64,
        /// Top edge.
        y: i64,
        /// The pixels.
        image: RgbImage,
    },
}

/// A figure as marks on a background, drawn in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Canvas {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The colour under every mark.
    pub background: [u8; 3],
    /// The marks, bottom first.
    pub marks: Vec<Mark>,
}

impl Canvas {
    /// An empty canvas.
    pub fn new(width: u32, height: u32, background: [u8; 3]) -> Self {
        Self {
            width,
            height,
            background,
            marks: Vec::new(),
        }
    }

    /// A canvas of one image: its size, the image as its first mark.
    pub fn of_image(image: RgbImage) -> Self {
        let mut canvas = Self::new(image.width(), image.height(), [0; 3]);
        canvas.image(0, 0, image);
        canvas
    }

    /// A filled rectangle.
    pub fn fill(&mut self, x: i64, y: i64, w: u32, h: u32, color: [u8; 3]) {
        if w > 0 && h > 0 {
            self.marks.push(Mark::Fill { x, y, w, h, color });
        }
    }

    /// A horizontal line of `len` pixels from (x, y).
    pub fn hline(&mut self, x: i64, y: i64, len: i64, color: [u8; 3]) {
        self.fill(x, y, len.max(0) as u32, 1, color);
    }

    /// A vertical line of `len` pixels from (x, y).
    pub fn vline(&mut self, x: i64, y: i64, len: i64, color: [u8; 3]) {
        self.fill(x, y, 1, len.max(0) as u32, color);
    }

    /// A one-pixel rectangle outline, `w` × `h` pixels outside to outside.
    pub fn frame(&mut self, x: i64, y: i64, w: u32, h: u32, color: [u8; 3]) {
        self.hline(x, y, i64::from(w), color);
        self.hline(x, y + i64::from(h) - 1, i64::from(w), color);
        self.vline(x, y, i64::from(h), color);
        self.vline(x + i64::from(w) - 1, y, i64::from(h), color);
    }

    /// A line of text anchored at `at`.
    pub fn text(
        &mut self,
        text: &str,
        at: (f32, f32),
        px: f32,
        align: (HAlign, VAlign),
        color: [u8; 3],
    ) {
        self.marks.push(Mark::Text {
            text: text.to_owned(),
            at,
            px,
            align,
            color,
        });
    }

    /// A line of text reading bottom to top, centred at `at`.
    pub fn text_vertical(&mut self, text: &str, at: (f32, f32), px: f32, color: [u8; 3]) {
        self.marks.push(Mark::VerticalText {
            text: text.to_owned(),
            at,
            px,
            color,
        });
    }

    /// An image with its top-left corner at (x, y).
    pub fn image(&mut self, x: i64, y: i64, image: RgbImage) {
        self.marks.push(Mark::Image { x, y, image });
    }

    /// The canvas as pixels: the PNG figure.
    pub fn to_image(&self) -> RgbImage {
        raster::draw(self.clone())
    }

    /// The canvas as pixels, drawing over its first mark where that is an image of the whole
    /// canvas (a row of spheres) instead of copying it: memory stays one image.
    pub fn into_image(self) -> RgbImage {
        raster::draw(self)
    }

    /// Every text mark's text, in order (what a reader of the SVG or PDF can search).
    pub fn texts(&self) -> impl Iterator<Item = &str> {
        self.marks.iter().filter_map(|m| match m {
            Mark::Text { text, .. } | Mark::VerticalText { text, .. } => Some(text.as_str()),
            _ => None,
        })
    }
}

/// Where a line of text at `px` anchored at `at` with `align` starts and where its baseline
/// lies, in pixels: the same placement the raster text uses (its box is the font's line box,
/// the baseline the font's ascent below the box's top), so vector text sits where the PNG's
/// pixels are.
pub fn text_origin(text: &str, at: (f32, f32), px: f32, align: (HAlign, VAlign)) -> (f32, f32) {
    use crate::raster::text::{ascent, line_height, text_width};
    let w = text_width(text, px);
    let x = match align.0 {
        HAlign::Left => at.0,
        HAlign::Center => at.0 - w / 2.0,
        HAlign::Right => at.0 - w,
    };
    let top = match align.1 {
        VAlign::Top => at.1,
        VAlign::Middle => at.1 - line_height(px) / 2.0,
        VAlign::Bottom => at.1 - line_height(px),
    };
    (x, top + ascent(px))
}

/// Text as the vector outputs hold it: control characters (which no XML 1.0 document and no
/// sensible PDF string may hold) become spaces.
pub(crate) fn clean(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

/// The canvas the outputs' tests draw: an image, its frame, a centred line `text` and a
/// vertical line `vertical`, with one setting.
#[cfg(test)]
pub(crate) fn test_canvas(text: &str, vertical: &str) -> (Canvas, [(String, String); 1]) {
    let mut c = Canvas::new(100, 50, [255; 3]);
    c.image(5, 6, RgbImage::from_pixel(7, 8, image::Rgb([1, 2, 3])));
    c.frame(4, 5, 9, 10, [20; 3]);
    let centred = (HAlign::Center, VAlign::Top);
    c.text(text, (50.0, 10.0), 12.0, centred, [0; 3]);
    c.text_vertical(vertical, (5.0, 25.0), 12.0, [90; 3]);
    let entries = [("Parameters".to_owned(), "alpha=0.05 delta=0.1".to_owned())];
    (c, entries)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Canvas {
        let mut c = Canvas::new(120, 80, [255; 3]);
        c.image(
            10,
            10,
            RgbImage::from_pixel(40, 30, image::Rgb([200, 20, 20])),
        );
        c.frame(9, 9, 42, 32, [20; 3]);
        c.text(
            "x = 1",
            (60.0, 20.0),
            14.0,
            (HAlign::Left, VAlign::Top),
            [0; 3],
        );
        c.text_vertical("y", (5.0, 40.0), 12.0, [0; 3]);
        c
    }

    #[test]
    fn the_raster_draws_every_mark() {
        let img = sample().to_image();
        assert_eq!(img.dimensions(), (120, 80));
        assert_eq!(img.get_pixel(30, 25).0, [200, 20, 20], "the image");
        assert_eq!(img.get_pixel(9, 30).0, [20; 3], "the frame");
        assert_eq!(img.get_pixel(100, 70).0, [255; 3], "the background");
        let inked = |x0: u32, x1: u32, y0: u32, y1: u32| {
            (x0..x1).any(|x| (y0..y1).any(|y| img.get_pixel(x, y).0[0] < 128))
        };
        assert!(inked(60, 100, 20, 40), "the text");
        assert!(inked(0, 12, 30, 50), "the vertical text");
    }

    #[test]
    fn text_origin_follows_the_anchor() {
        let px = 20.0;
        let w = crate::raster::text::text_width("abc", px);
        let (l, _) = text_origin("abc", (100.0, 0.0), px, (HAlign::Left, VAlign::Top));
        let (c, _) = text_origin("abc", (100.0, 0.0), px, (HAlign::Center, VAlign::Top));
        let (r, _) = text_origin("abc", (100.0, 0.0), px, (HAlign::Right, VAlign::Top));
        assert_eq!((l, c, r), (100.0, 100.0 - w / 2.0, 100.0 - w));
        let (_, top) = text_origin("abc", (0.0, 50.0), px, (HAlign::Left, VAlign::Top));
        let (_, mid) = text_origin("abc", (0.0, 50.0), px, (HAlign::Left, VAlign::Middle));
        let (_, bottom) = text_origin("abc", (0.0, 50.0), px, (HAlign::Left, VAlign::Bottom));
        assert!(
            top > 50.0 && mid < top && bottom < mid,
            "{top} {mid} {bottom}"
        );
    }
}
