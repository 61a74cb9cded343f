//! A window of the framework square: the rectangle x0 ≤ x ≤ x1, y0 ≤ y ≤ y1 a grid samples, the
//! whole square [0, π/2] × [−π/2, π/2] by default.
//!
//! The corners are f64: a window of 1e-5 rad split into 2048 cells has cells 5e-9 rad apart,
//! below an f32's resolution near x = 1 (1.2e-7), so the cells' centres are placed in f64 and
//! the grid kernels read them through angles measured from the window's middle (see
//! [`Window::x_ref`] and [`crate::techniques::Columns`]).

use crate::framework::{X_MAX, Y_MAX, Y_MIN};
use crate::{Error, Result};
use std::fmt;
use std::hash::{Hash, Hasher};
use std::str::FromStr;

/// A rectangle of the framework square, in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    /// The left edge, x.
    pub x0: f64,
    /// The right edge, x.
    pub x1: f64,
    /// The bottom edge, y.
    pub y0: f64,
    /// The top edge, y.
    pub y1: f64,
}

impl Eq for Window {}

impl Hash for Window {
    fn hash<H: Hasher>(&self, state: &mut H) {
        for v in [self.x0, self.x1, self.y0, self.y1] {
            v.to_bits().hash(state);
        }
    }
}

impl Default for Window {
    fn default() -> Self {
        Self::FULL
    }
}

impl Window {
    /// The whole square, its corners at the f32 π/2 the framework uses ([`X_MAX`], [`Y_MAX`]).
    pub const FULL: Window = Window {
        x0: 0.0,
        x1: X_MAX as f64,
        y0: Y_MIN as f64,
        y1: Y_MAX as f64,
    };

    /// The narrowest window accepted on either axis, radians.
    pub const MIN_SPAN: f64 = 1e-5;

    /// A window, checked: finite corners inside the square, x0 < x1 and y0 < y1, each side at
    /// least [`Window::MIN_SPAN`].
    pub fn new(x0: f64, x1: f64, y0: f64, y1: f64) -> Result<Self> {
        // −0 is 0 (+ 0.0 turns it), so it never prints.
        let w = Self {
            x0: x0 + 0.0,
            x1: x1 + 0.0,
            y0: y0 + 0.0,
            y1: y1 + 0.0,
        };
        match w.fault() {
            None => Ok(w),
            Some(why) => Err(Error::InvalidWindow {
                window: w.to_string(),
                why,
            }),
        }
    }

    /// What is wrong with a window, if anything.
    fn fault(&self) -> Option<String> {
        let full = Self::FULL;
        let sides = [
            (
                "x",
                self.x0,
                self.x1,
                full.x0,
                full.x1,
                "0 to π/2 (1.5707963)",
            ),
            (
                "y",
                self.y0,
                self.y1,
                full.y0,
                full.y1,
                "−π/2 to π/2 (±1.5707963)",
            ),
        ];
        for (axis, a, b, lo, hi, range) in sides {
            if !a.is_finite() || !b.is_finite() {
                return Some(format!("{axis} must be finite numbers"));
            }
            // Checked in f64, the precision the cells are placed in: the square's f32 corner,
            // π/2 rounded up to 1.5707963705, is allowed as the whole square's own edge and
            // nothing else past π/2 (a window ending at 1.570796345 would place cells there).
            let past = |v: f64, edge: f64| v != edge && v.abs() > std::f64::consts::FRAC_PI_2;
            if a < lo || b > hi || past(a, lo) || past(b, hi) {
                return Some(format!("{axis} runs {range}"));
            }
            // A span written as 1e-5 may come out a rounding below it.
            if b - a < Self::MIN_SPAN * (1.0 - 1e-9) {
                return Some(format!(
                    "{axis}0 must be below {axis}1 by at least 1e-5 rad"
                ));
            }
        }
        None
    }

    /// The width in x.
    pub fn width(&self) -> f64 {
        self.x1 - self.x0
    }

    /// The height in y.
    pub fn height(&self) -> f64 {
        self.y1 - self.y0
    }

    /// Whether this is the whole square.
    pub fn is_full(&self) -> bool {
        *self == Self::FULL
    }

    /// The angle the kernels measure x from: 0 for the whole square (so its grids are what they
    /// always were), else the window's middle. With u = x − x_ref small and v = y + x_ref,
    /// cos(x + y) = cos u cos v − sin u sin v keeps its relative precision near the horizon,
    /// where cos x cos y − sin x sin y cancels to an f32 ulp of 1.
    pub fn x_ref(&self) -> f64 {
        if self.is_full() {
            0.0
        } else {
            0.5 * (self.x0 + self.x1)
        }
    }
}

impl fmt::Display for Window {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{},{}:{}", self.x0, self.x1, self.y0, self.y1)
    }
}

impl FromStr for Window {
    type Err = Error;

    /// Parses `X0:X1,Y0:Y1` in radians, e.g. `0.5:0.6,0.9:1.1`.
    fn from_str(s: &str) -> Result<Self> {
        let bad = || Error::InvalidWindow {
            window: crate::text::excerpt(s.trim(), 60),
            why: "write four numbers in radians as X0:X1,Y0:Y1 with ASCII digits and '-'".into(),
        };
        let (x, y) = s.split_once(',').ok_or_else(bad)?;
        let pair = |p: &str| -> Result<(f64, f64)> {
            let (a, b) = p.split_once(':').ok_or_else(bad)?;
            let num = |t: &str| t.trim().parse::<f64>().map_err(|_| bad());
            Ok((num(a)?, num(b)?))
        };
        let ((x0, x1), (y0, y1)) = (pair(x)?, pair(y)?);
        Self::new(x0, x1, y0, y1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_parse_and_reject() {
        let w: Window = " 0.5:0.6 , -0.1:0.25".parse().unwrap();
        assert_eq!(w, Window::new(0.5, 0.6, -0.1, 0.25).unwrap());
        assert!((w.x_ref() - 0.55).abs() < 1e-15);
        assert_eq!(Window::FULL.x_ref(), 0.0);
        assert_eq!(
            format!("{}", Window::FULL).parse::<Window>().unwrap(),
            Window::FULL
        );
        for bad in [
            "",
            "0.5:0.6",
            "0.6:0.5,0:1",
            "0:2,0:1",
            "0:1,-2:0",
            "0:1,0:1,0:1",
            "a:b,c:d",
            "0:NaN,0:1",
            "0.5:0.500001,0:1",
            "0:inf,0:1",
        ] {
            let e = bad.parse::<Window>().unwrap_err().to_string();
            assert!(
                e.contains("X0:X1,Y0:Y1") && e.contains("invalid window"),
                "{bad}: {e}"
            );
        }
        assert!(Window::new(0.5, 0.50001, 0.0, 0.00001).is_ok());
        // Each refusal says which rule failed.
        let why = |s: &str| s.parse::<Window>().unwrap_err().to_string();
        assert!(
            why("0:1.5708,0:1").contains("x runs 0 to π/2"),
            "{}",
            why("0:1.5708,0:1")
        );
        assert!(why("0.6:0.5,0:1").contains("x0 must be below x1"));
        assert!(why("0:1,0:NaN").contains("y must be finite"));
        assert!(why("0.1:0.2,−0.5:0.5").contains("ASCII"));
        assert_eq!(
            Window::new(-0.0, 0.5, -1.0, -0.0).unwrap().to_string(),
            "0:0.5,-1:0"
        );
    }

    #[test]
    fn a_corner_just_past_the_square_is_refused_in_f64() {
        let half_pi = std::f64::consts::FRAC_PI_2;
        for bad in [
            "0.5:1.570796345,0:1",
            "0.5:1.5707963268,0:1.570796345",
            "0.5:1,-1.570796345:0",
            "0:1.5707964,0:1",
        ] {
            assert!(bad.parse::<Window>().is_err(), "{bad}");
        }
        // π/2 itself, and the whole square's f32 corners, are inside.
        Window::new(0.5, half_pi, -half_pi, half_pi).unwrap();
        let full = Window::FULL;
        Window::new(full.x0, full.x1, full.y0, full.y1).unwrap();
        Window::new(0.5, full.x1, full.y0, 0.0).unwrap();
        let printed: Window = full.to_string().parse().unwrap();
        assert!(printed.is_full());
    }
}
