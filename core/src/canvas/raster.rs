//! A canvas as pixels: each mark drawn in order with the raster text and lines.

use super::{Canvas, Mark};
use crate::raster::text::{draw_text, draw_text_vertical};
use image::{Rgb, RgbImage};

/// Draws every mark of `canvas` over its background; a first mark that is an image of the
/// whole canvas becomes the image drawn on.
pub(super) fn draw(canvas: Canvas) -> RgbImage {
    let (width, height) = (canvas.width, canvas.height);
    let mut marks = canvas.marks.into_iter().peekable();
    let whole = matches!(marks.peek(), Some(Mark::Image { x: 0, y: 0, image })
        if image.dimensions() == (width, height));
    let mut img = match marks.next_if(|_| whole) {
        Some(Mark::Image { image, .. }) => image,
        _ => RgbImage::from_pixel(width, height, Rgb(canvas.background)),
    };
    for mark in marks {
        match mark {
            Mark::Fill { x, y, w, h, color } => {
                for dy in 0..i64::from(h) {
                    crate::raster::hline(&mut img, x, y + dy, i64::from(w), color);
                }
            }
            Mark::Text {
                text,
                at,
                px,
                align,
                color,
            } => draw_text(&mut img, &text, at, px, align, color),
            Mark::VerticalText {
                text,
                at,
                px,
                color,
            } => draw_text_vertical(&mut img, &text, at, px, color),
            Mark::Image { x, y, image } => image::imageops::replace(&mut img, &image, x, y),
        }
    }
    img
}
