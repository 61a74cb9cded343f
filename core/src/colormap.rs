//! Colour maps over the fixed range [0, 1], from the `colorous` crate (d3-scale-chromatic's
//! perceptual maps), tabulated to 4096 entries so colouring a grid is a table look-up.

use crate::grid::Grid;
use crate::{Error, Result};
use image::RgbImage;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;
use std::sync::OnceLock;

/// A colour map.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Colormap {
    /// Perceptually uniform blue–green–yellow (the default).
    #[default]
    Viridis,
    /// Black–purple–cream.
    Magma,
    /// Black–purple–yellow.
    Inferno,
    /// Blue–purple–yellow.
    Plasma,
    /// Viridis tuned for colour-vision deficiency.
    Cividis,
    /// Google's rainbow, for spotting small differences.
    Turbo,
    /// Black (0) to white (1).
    Greys,
}

impl Colormap {
    /// Every colour map, in menu order.
    pub const ALL: [Colormap; 7] = [
        Colormap::Viridis,
        Colormap::Magma,
        Colormap::Inferno,
        Colormap::Plasma,
        Colormap::Cividis,
        Colormap::Turbo,
        Colormap::Greys,
    ];

    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Colormap::Viridis => "viridis",
            Colormap::Magma => "magma",
            Colormap::Inferno => "inferno",
            Colormap::Plasma => "plasma",
            Colormap::Cividis => "cividis",
            Colormap::Turbo => "turbo",
            Colormap::Greys => "greys",
        }
    }

    /// The names, comma-separated, for error messages.
    pub fn name_list() -> String {
        Colormap::ALL.map(Colormap::name).join(", ")
    }

    /// The colour of a value in [0, 1] (values outside are clamped, NaN is 0), straight from the
    /// continuous gradient.
    pub fn eval(self, t: f32) -> [u8; 3] {
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) } as f64;
        let c = match self {
            Colormap::Viridis => colorous::VIRIDIS.eval_continuous(t),
            Colormap::Magma => colorous::MAGMA.eval_continuous(t),
            Colormap::Inferno => colorous::INFERNO.eval_continuous(t),
            Colormap::Plasma => colorous::PLASMA.eval_continuous(t),
            Colormap::Cividis => colorous::CIVIDIS.eval_continuous(t),
            Colormap::Turbo => colorous::TURBO.eval_continuous(t),
            // colorous's greys run light to dark; G = 0 should read as black.
            Colormap::Greys => colorous::GREYS.eval_continuous(1.0 - t),
        };
        [c.r, c.g, c.b]
    }

    /// The map's table (see [`Lut`]), tabulated on first use and kept.
    pub fn lut(self) -> &'static Lut {
        static TABLES: [OnceLock<Lut>; Colormap::ALL.len()] = [const { OnceLock::new() }; 7];
        let k = Colormap::ALL
            .iter()
            .position(|&c| c == self)
            .expect("every map is in ALL");
        TABLES[k].get_or_init(|| Lut::from_fn(|t| self.eval(t)))
    }
}

impl FromStr for Colormap {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        let key = s.trim().to_ascii_lowercase();
        let key = if key == "grays" {
            "greys".to_owned()
        } else {
            key
        };
        Colormap::ALL
            .into_iter()
            .find(|c| c.name() == key)
            .ok_or_else(|| Error::UnknownColormap {
                given: s.to_owned(),
                expected: Colormap::name_list(),
            })
    }
}

impl fmt::Display for Colormap {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The diverging map for differences: blue (0, most negative) through white to red (1, most
/// positive), colorous's red–blue reversed.
pub fn diverging_lut() -> &'static Lut {
    static TABLE: OnceLock<Lut> = OnceLock::new();
    TABLE.get_or_init(|| {
        Lut::from_fn(|t| {
            let c = colorous::RED_BLUE.eval_continuous(1.0 - f64::from(t));
            [c.r, c.g, c.b]
        })
    })
}

/// Values a colouring loop takes at a time: their table indices are worked out together, in
/// the vector lanes, and then looked up one by one (look-ups cannot be vectorised without
/// AVX2's gathers, which the default target lacks).
const BLOCK: usize = 64;

/// A colour map tabulated at [`Lut::LEVELS`] evenly spaced values, each entry the bytes
/// r, g, b, 255: the layout of egui's `Color32` and of an RGBA pixel, so that colouring writes
/// one 4-byte word a cell.
///
/// 4096 levels resolve the maps' three channels finer than 8-bit output can show a step in any
/// one of them, so a table look-up is indistinguishable from evaluating the gradient.
#[derive(Clone, PartialEq, Eq)]
pub struct Lut(Box<[[u8; 4]; Lut::LEVELS]>);

impl fmt::Debug for Lut {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Lut({} levels)", Self::LEVELS)
    }
}

impl Lut {
    /// Entries in a table.
    pub const LEVELS: usize = 4096;

    /// Tabulates `color(t)` at t = n / 4095 for n = 0..4096.
    pub fn from_fn(color: impl Fn(f32) -> [u8; 3]) -> Self {
        let mut table = Box::new([[0u8; 4]; Self::LEVELS]);
        for (n, entry) in table.iter_mut().enumerate() {
            let [r, g, b] = color(n as f32 / (Self::LEVELS - 1) as f32);
            *entry = [r, g, b, 255];
        }
        Self(table)
    }

    /// The table index of a value: round(4095 · clamp(v, 0, 1)), ties to even; NaN maps to 0.
    ///
    /// Branch-free and vectorisable: `f32::max` and `min` return the other operand for NaN,
    /// and adding 1.5 · 2²³ to a value in [0, 4095] leaves it rounded to an integer in the low
    /// bits of the sum's mantissa (floats in [2²³, 2²⁴) are spaced 1 apart).
    #[inline]
    pub fn index(v: f32) -> usize {
        const ROUND: f32 = 12_582_912.0; // 1.5 · 2²³
        // Not `clamp`, which returns NaN for NaN.
        #[allow(clippy::manual_clamp)]
        let t = v.max(0.0).min(1.0);
        ((t * (Self::LEVELS - 1) as f32 + ROUND).to_bits() & (Self::LEVELS as u32 - 1)) as usize
    }

    /// The table's entries, r, g, b, 255 each, entry n for the value n / 4095.
    pub fn entries(&self) -> &[[u8; 4]; Self::LEVELS] {
        &self.0
    }

    /// The colour of a value.
    #[inline]
    pub fn color(&self, v: f32) -> [u8; 3] {
        let [r, g, b, _] = self.0[Self::index(v)];
        [r, g, b]
    }

    /// Colours a slice of values into RGBA pixels, alpha 255 (egui's `Color32` layout).
    ///
    /// # Panics
    /// If the lengths differ.
    pub fn colorize_rgba(&self, values: &[f32], rgba: &mut [[u8; 4]]) {
        assert_eq!(rgba.len(), values.len(), "pixels do not match the values");
        let mut px = rgba.chunks_exact_mut(BLOCK);
        let mut vs = values.chunks_exact(BLOCK);
        let mut idx = [0u32; BLOCK];
        for (px, vs) in (&mut px).zip(&mut vs) {
            for (i, &v) in idx.iter_mut().zip(vs) {
                *i = Self::index(v) as u32;
            }
            // A block of one colour (most of a heatmap: G is 0 past the horizon and 1 well
            // inside it) is a fill, four pixels a vector store.
            let first = idx[0];
            if idx.iter().fold(true, |same, &i| same & (i == first)) {
                px.fill(self.0[first as usize]);
                continue;
            }
            for (p, &i) in px.iter_mut().zip(&idx) {
                *p = self.0[i as usize];
            }
        }
        for (p, &v) in px.into_remainder().iter_mut().zip(vs.remainder()) {
            *p = self.0[Self::index(v)];
        }
    }

    /// Colours a slice of values into packed RGB bytes (3 per value).
    ///
    /// # Panics
    /// If `rgb` is not three bytes a value.
    pub fn colorize_into(&self, values: &[f32], rgb: &mut [u8]) {
        assert_eq!(
            rgb.len(),
            values.len() * 3,
            "RGB buffer does not match the values"
        );
        let mut px = rgb.chunks_exact_mut(3 * BLOCK);
        let mut vs = values.chunks_exact(BLOCK);
        let mut idx = [0u32; BLOCK];
        for (px, vs) in (&mut px).zip(&mut vs) {
            for (i, &v) in idx.iter_mut().zip(vs) {
                *i = Self::index(v) as u32;
            }
            // Each pixel's four bytes written whole, its alpha then overwritten by the next
            // pixel's red; the block's last pixel gets its three.
            for (k, &i) in idx[..BLOCK - 1].iter().enumerate() {
                px[3 * k..3 * k + 4].copy_from_slice(&self.0[i as usize]);
            }
            px[3 * (BLOCK - 1)..].copy_from_slice(&self.0[idx[BLOCK - 1] as usize][..3]);
        }
        for (p, &v) in px.into_remainder().chunks_exact_mut(3).zip(vs.remainder()) {
            p.copy_from_slice(&self.0[Self::index(v)][..3]);
        }
    }

    /// Colours a whole grid into an image of the grid's size, row 0 on top.
    pub fn colorize(&self, grid: &Grid) -> RgbImage {
        let mut rgb = vec![0u8; grid.values.len() * 3];
        self.colorize_into(&grid.values, &mut rgb);
        RgbImage::from_raw(grid.size.width, grid.size.height, rgb)
            .expect("buffer length matches the grid")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_of_the_maps() {
        assert_eq!(Colormap::Greys.eval(0.0), [0, 0, 0]);
        assert_eq!(Colormap::Greys.eval(1.0), [255, 255, 255]);
        // Viridis runs from dark purple (68, 1, 84) to yellow (253, 231, 37).
        assert_eq!(Colormap::Viridis.eval(0.0), [68, 1, 84]);
        assert_eq!(Colormap::Viridis.eval(1.0), [253, 231, 37]);
        assert_eq!(
            Colormap::Viridis.eval(f32::NAN),
            Colormap::Viridis.eval(0.0)
        );
        assert_eq!(Colormap::Viridis.eval(7.0), Colormap::Viridis.eval(1.0));
    }

    #[test]
    fn lut_index_rounds_and_clamps() {
        assert_eq!(Lut::index(0.0), 0);
        assert_eq!(Lut::index(1.0), 4095);
        // 0.5 · 4095 = 2047.5: ties go to the even index.
        assert_eq!(Lut::index(0.5), 2048);
        assert_eq!(Lut::index(-3.0), 0);
        assert_eq!(Lut::index(-0.0), 0);
        assert_eq!(Lut::index(f32::NAN), 0);
        assert_eq!(Lut::index(f32::INFINITY), 4095);
        assert_eq!(Lut::index(f32::NEG_INFINITY), 0);
        assert_eq!(Lut::index(f32::MIN_POSITIVE), 0);
    }

    /// The bit trick rounds as `f64::round` does, up to ties, at every level and between them.
    #[test]
    fn lut_index_is_the_nearest_level() {
        let mut rand = crate::test_rng::uniform(7);
        let check = |v: f32| {
            let exact = f64::from(v.clamp(0.0, 1.0)) * 4095.0;
            let got = Lut::index(v) as f64;
            assert!((got - exact).abs() <= 0.5 + 1e-3, "{v}: {got} for {exact}");
        };
        for n in 0..=4095 {
            let t = n as f32 / 4095.0;
            assert_eq!(Lut::index(t), n, "level {n}");
            check(t + 0.4 / 4095.0);
            check(t - 0.4 / 4095.0);
        }
        for _ in 0..100_000 {
            check(0.5 + rand());
        }
    }

    /// Every table entry is the gradient's own colour at its level, and a look-up between two
    /// levels is never further from the gradient than the step between them.
    #[test]
    fn lut_entries_are_the_gradient() {
        for map in Colormap::ALL {
            let lut = map.lut();
            for (n, e) in lut.entries().iter().enumerate() {
                let rgb = map.eval(n as f32 / 4095.0);
                assert_eq!(e, &[rgb[0], rgb[1], rgb[2], 255], "{map} entry {n}");
            }
            for k in 0..1000 {
                let v = k as f32 / 999.0;
                let (got, want) = (lut.color(v), map.eval(v));
                for c in 0..3 {
                    assert!(
                        got[c].abs_diff(want[c]) <= 1,
                        "{map} at {v}: {got:?} vs {want:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn rgb_and_rgba_agree() {
        let lut = Colormap::Turbo.lut();
        let values: Vec<f32> = (0..999).map(|k| k as f32 / 500.0 - 0.5).collect();
        let mut rgb = vec![0u8; values.len() * 3];
        let mut rgba = vec![[0u8; 4]; values.len()];
        lut.colorize_into(&values, &mut rgb);
        lut.colorize_rgba(&values, &mut rgba);
        for (k, (a, b)) in rgb.chunks_exact(3).zip(&rgba).enumerate() {
            assert_eq!(a, &b[..3], "value {}", values[k]);
            assert_eq!(b[3], 255);
        }
    }

    #[test]
    fn the_difference_map_diverges_from_white() {
        let lut = diverging_lut();
        let mid = lut.color(0.5);
        assert!(mid.iter().all(|&c| c > 230), "white in the middle: {mid:?}");
        assert!(lut.color(0.0)[2] > lut.color(0.0)[0], "blue for negative");
        assert!(lut.color(1.0)[0] > lut.color(1.0)[2], "red for positive");
    }

    #[test]
    fn names_parse() {
        for c in Colormap::ALL {
            assert_eq!(c.name().parse::<Colormap>().unwrap(), c);
        }
        assert_eq!("GRAYS".parse::<Colormap>().unwrap(), Colormap::Greys);
        let err = "jet".parse::<Colormap>().unwrap_err().to_string();
        assert!(err.contains("'jet'") && err.contains("viridis"), "{err}");
    }
}
