//! Drawing into images for exported figures: text in egui's fonts ([`text`]) and one-pixel
//! lines and frames, clipped to the image. The montage and the sphere row both draw with it.

pub mod text;

use image::{Rgb, RgbImage};

/// Sets one pixel, if it lies inside the image.
pub fn put(img: &mut RgbImage, x: i64, y: i64, c: [u8; 3]) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        img.put_pixel(x as u32, y as u32, Rgb(c));
    }
}

/// A horizontal line of `len` pixels from (x, y), clipped to the image.
pub fn hline(img: &mut RgbImage, x: i64, y: i64, len: i64, c: [u8; 3]) {
    (0..len).for_each(|d| put(img, x + d, y, c));
}

/// A vertical line of `len` pixels from (x, y), clipped to the image.
pub fn vline(img: &mut RgbImage, x: i64, y: i64, len: i64, c: [u8; 3]) {
    (0..len).for_each(|d| put(img, x, y + d, c));
}

/// A one-pixel rectangle outline, clipped to the image.
pub fn frame(img: &mut RgbImage, x: i64, y: i64, w: u32, h: u32, c: [u8; 3]) {
    hline(img, x, y, w as i64, c);
    hline(img, x, y + h as i64 - 1, w as i64, c);
    vline(img, x, y, h as i64, c);
    vline(img, x + w as i64 - 1, y, h as i64, c);
}
