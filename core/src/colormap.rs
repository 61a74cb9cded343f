//! Colour maps over the fixed range [0, 1], from the `colorous` crate (d3-scale-chromatic's
//! perceptual maps), tabulated to 256 entries so colouring a grid is a table look-up.

use crate::grid::Grid;
use crate::{Error, Result};
use image::RgbImage;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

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

    /// A 256-entry table: entry n is the colour of n / 255.
    pub fn lut(self) -> Lut {
        let mut table = [[0u8; 3]; 256];
        for (n, entry) in table.iter_mut().enumerate() {
            *entry = self.eval(n as f32 / 255.0);
        }
        Lut(table)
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
pub fn diverging_lut() -> Lut {
    let mut table = [[0u8; 3]; 256];
    for (n, entry) in table.iter_mut().enumerate() {
        let c = colorous::RED_BLUE.eval_continuous(1.0 - n as f64 / 255.0);
        *entry = [c.r, c.g, c.b];
    }
    Lut(table)
}

/// A colour map tabulated at 256 evenly spaced values.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Lut(pub [[u8; 3]; 256]);

impl Lut {
    /// The table index of a value: round(255 · clamp(v, 0, 1)); NaN maps to 0.
    #[inline]
    pub fn index(v: f32) -> usize {
        // `as` saturates and maps NaN to 0.
        (v.clamp(0.0, 1.0) * 255.0 + 0.5) as usize
    }

    /// The colour of a value.
    #[inline]
    pub fn color(&self, v: f32) -> [u8; 3] {
        self.0[Self::index(v).min(255)]
    }

    /// Colours a slice of values into packed RGB bytes (3 per value).
    pub fn colorize_into(&self, values: &[f32], rgb: &mut [u8]) {
        assert_eq!(
            rgb.len(),
            values.len() * 3,
            "RGB buffer does not match the values"
        );
        for (px, &v) in rgb.chunks_exact_mut(3).zip(values) {
            px.copy_from_slice(&self.color(v));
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
        assert_eq!(Lut::index(1.0), 255);
        assert_eq!(Lut::index(0.5), 128);
        assert_eq!(Lut::index(-3.0), 0);
        assert_eq!(Lut::index(f32::NAN), 0);
        assert_eq!(Lut::index(f32::INFINITY), 255);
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
