//! The parameters every technique reads, the named presets, and the quantity a grid shows.

use crate::profile::Renderer;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::f32::consts::FRAC_PI_2;
use std::fmt;
use std::str::FromStr;

/// Parameters of the techniques. Each technique reads only the fields it needs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Params {
    /// α of Deshmukh & Green 2020, Eq. 3 (radians): the softening width at x = 0.
    pub alpha: f32,
    /// δ, the lerp threshold (radians): the softening width grows to α + δ as x → π/2.
    pub delta: f32,
    /// Chiang et al. 2019's smoothing −g³ + g² + g (on as published; off gives the talk's Eq. 1).
    pub smoothing: bool,
    /// Clamp Conty Estevez et al. 2019's α² to [0, 1] (on as in Ray Tracing Gems and MoonRay;
    /// off gives the talk's Eq. 2).
    pub clamp_alpha2: bool,
    /// s of the shading offset (appleseed, Cycles "Shading Offset"), in [0, 1]: the cosine
    /// becomes cos(f θ) with f = 1 / (1 − 0.5 s).
    pub offset: f32,
    /// Whose numbers the techniques give: the paper's framework (the default) or a renderer's
    /// shipped code ([`crate::renderer`]).
    pub renderer: Renderer,
}

impl Default for Params {
    /// The `paper` preset with both published options on.
    fn default() -> Self {
        Self {
            alpha: Preset::Paper.alpha(),
            delta: Preset::Paper.delta(),
            smoothing: true,
            clamp_alpha2: true,
            offset: Self::DEFAULT_OFFSET,
            renderer: Renderer::Paper,
        }
    }
}

impl Params {
    /// The largest α + δ allowed (exclusive): π/2, where the softening band would span the
    /// whole hemisphere.
    pub const MAX_ALPHA_PLUS_DELTA: f32 = FRAC_PI_2;
    /// The default shading offset s (Cycles' default).
    pub const DEFAULT_OFFSET: f32 = 0.5;

    /// Every published option off (the talk's Eq. 1 and Eq. 2), with a wide band (α = 0.2,
    /// δ = 0.3) and the largest shading offset.
    pub fn options_off() -> Self {
        Self {
            alpha: 0.2,
            delta: 0.3,
            smoothing: false,
            clamp_alpha2: false,
            offset: 1.0,
            renderer: Renderer::Paper,
        }
    }

    /// Parameter sets that between them take every branch of every technique: the defaults,
    /// [`Params::options_off`], and a band of zero width (α = δ = 0) with the options off. The
    /// tests of every fast path against the scalar formulas run over these.
    pub fn spread() -> [Self; 3] {
        let off = Self::options_off();
        [
            Self::default(),
            off,
            Self {
                alpha: 0.0,
                delta: 0.0,
                ..off
            },
        ]
    }

    /// These parameters with α and δ taken from a preset.
    pub fn with_preset(self, preset: Preset) -> Self {
        Self {
            alpha: preset.alpha(),
            delta: preset.delta(),
            ..self
        }
    }

    /// Checks that α and δ are finite, non-negative and that α + δ < π/2.
    ///
    /// Every technique stays finite and in [0, 1] even for parameters that fail this check;
    /// the check is there so users get told rather than silently clamped.
    pub fn validate(&self) -> Result<()> {
        for (name, value) in [("alpha", self.alpha), ("delta", self.delta)] {
            if !value.is_finite() || value < 0.0 {
                return Err(Error::InvalidAngle { name, value });
            }
        }
        if !(self.offset.is_finite() && (0.0..=1.0).contains(&self.offset)) {
            return Err(Error::OutOfRange {
                name: "offset",
                value: self.offset.to_string(),
                allowed: "a shading offset from 0 to 1",
            });
        }
        if self.alpha + self.delta >= Self::MAX_ALPHA_PLUS_DELTA {
            return Err(Error::AngleSumTooLarge {
                sum: (self.alpha + self.delta).to_string(),
            });
        }
        Ok(())
    }

    /// A short human-readable summary, e.g.
    /// `alpha=0.05 delta=0.1 smoothing=on clamp_alpha2=on offset=0.5`. Under a renderer profile
    /// it starts `renderer=moonray` and says that the rest is what user techniques read (the
    /// renderer's code has its own constants), Cycles' offset apart.
    pub fn summary(&self) -> String {
        let on = |b: bool| if b { "on" } else { "off" };
        match self.renderer {
            Renderer::Paper => {}
            Renderer::Cycles => {
                return format!(
                    "renderer=cycles offset={} (user techniques: alpha={} delta={})",
                    self.offset, self.alpha, self.delta
                );
            }
            r => {
                return format!(
                    "renderer={r} (user techniques: alpha={} delta={})",
                    self.alpha, self.delta
                );
            }
        }
        format!(
            "alpha={} delta={} smoothing={} clamp_alpha2={} offset={}",
            self.alpha,
            self.delta,
            on(self.smoothing),
            on(self.clamp_alpha2),
            self.offset
        )
    }
}

/// Named (α, δ) pairs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Preset {
    /// The talk's code snippet: α = 0.05, δ = 0.1.
    Paper,
    /// MoonRay's vectorised (ISPC) path, what renders run: sin α = 0.01999 and
    /// sin(α + δ) = 0.14944, i.e. α ≈ 0.02 and δ ≈ 0.13 (stored as the exact arcsines so that
    /// the thresholds match MoonRay's).
    MoonRay,
    /// MoonRay's scalar C++ path: sin α = 0.01999 and sin(α + δ) = 0.14922 (its constant
    /// differs from the ISPC path's; see [`crate::renderer::moonray`]).
    #[serde(rename = "moonray-scalar")]
    MoonRayScalar,
    /// The talk's Eq. 3: α = 0.05 and no lerp (δ = 0).
    Eq3,
}

impl Preset {
    /// Every preset, in menu order.
    pub const ALL: [Preset; 4] = [
        Preset::Paper,
        Preset::MoonRay,
        Preset::MoonRayScalar,
        Preset::Eq3,
    ];

    /// The id used on the command line.
    pub fn id(self) -> &'static str {
        match self {
            Preset::Paper => "paper",
            Preset::MoonRay => "moonray",
            Preset::MoonRayScalar => "moonray-scalar",
            Preset::Eq3 => "eq3",
        }
    }

    /// A label for menus.
    pub fn label(self) -> &'static str {
        match self {
            Preset::Paper => "Paper (α 0.05, δ 0.1)",
            Preset::MoonRay => "MoonRay (ISPC) (α 0.02, δ 0.1300)",
            Preset::MoonRayScalar => "MoonRay (C++) (α 0.02, δ 0.1298)",
            Preset::Eq3 => "Eq. 3 (α 0.05, δ 0)",
        }
    }

    /// α in radians.
    pub fn alpha(self) -> f32 {
        match self {
            Preset::Paper | Preset::Eq3 => 0.05,
            Preset::MoonRay | Preset::MoonRayScalar => 0.01999f32.asin(),
        }
    }

    /// δ in radians.
    pub fn delta(self) -> f32 {
        match self {
            Preset::Paper => 0.1,
            Preset::MoonRay => 0.14944f32.asin() - 0.01999f32.asin(),
            Preset::MoonRayScalar => 0.14922f32.asin() - 0.01999f32.asin(),
            Preset::Eq3 => 0.0,
        }
    }

    /// Whether `params` carry exactly this preset's α and δ.
    pub fn matches(self, params: &Params) -> bool {
        params.alpha == self.alpha() && params.delta == self.delta()
    }
}

impl FromStr for Preset {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Preset::ALL
            .into_iter()
            .find(|p| p.id().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| Error::UnknownPreset {
                given: s.to_owned(),
                expected: Preset::ALL.map(Preset::id).join(", "),
            })
    }
}

impl fmt::Display for Preset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

/// What a grid cell holds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    /// G itself.
    #[default]
    G,
    /// G · cos y: the falloff a Lambertian surface shows with its shading normal. With `none`
    /// it is Figure 1(a)'s smooth cosine falloff.
    Shaded,
}

impl Quantity {
    /// Both quantities.
    pub const ALL: [Quantity; 2] = [Quantity::G, Quantity::Shaded];

    /// The id used on the command line and as the CSV column name.
    pub fn id(self) -> &'static str {
        match self {
            Quantity::G => "g",
            Quantity::Shaded => "shaded",
        }
    }

    /// A label for legends.
    pub fn label(self) -> &'static str {
        match self {
            Quantity::G => "G",
            Quantity::Shaded => "G · cos y",
        }
    }

    /// Applies the quantity to a value of G at a point whose cos y is given.
    pub fn apply(self, g: f32, cos_y: f32) -> f32 {
        match self {
            Quantity::G => g,
            Quantity::Shaded => g * cos_y.clamp(0.0, 1.0),
        }
    }
}

impl FromStr for Quantity {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Quantity::ALL
            .into_iter()
            .find(|q| q.id().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| Error::UnknownQuantity(s.to_owned()))
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moonray_preset_reproduces_the_shipped_sines() {
        let p = Params::default().with_preset(Preset::MoonRay);
        assert!((p.alpha.sin() - 0.01999).abs() < 1e-7);
        assert!(((p.alpha + p.delta).sin() - 0.14944).abs() < 1e-7);
        // "i.e. α = 0.02, δ = 0.13"
        assert!((p.alpha - 0.02).abs() < 1e-4);
        assert!((p.delta - 0.13).abs() < 1e-4);
    }

    #[test]
    fn presets_set_both_angles() {
        let p = Params::default().with_preset(Preset::Eq3);
        assert_eq!((p.alpha, p.delta), (0.05, 0.0));
        assert!(Preset::Eq3.matches(&p));
        assert!(!Preset::Paper.matches(&p));
        assert_eq!("MoonRay".parse::<Preset>().unwrap(), Preset::MoonRay);
        assert!("moon".parse::<Preset>().is_err());
    }

    #[test]
    fn validate_rejects_bad_angles() {
        let ok = Params::default();
        assert!(ok.validate().is_ok());
        let bad = |alpha, delta| Params { alpha, delta, ..ok }.validate().unwrap_err();
        assert!(matches!(
            bad(-0.1, 0.1),
            Error::InvalidAngle { name: "alpha", .. }
        ));
        assert!(matches!(
            bad(0.1, f32::NAN),
            Error::InvalidAngle { name: "delta", .. }
        ));
        assert!(matches!(
            bad(f32::INFINITY, 0.0),
            Error::InvalidAngle { .. }
        ));
        assert!(matches!(bad(1.0, 0.6), Error::AngleSumTooLarge { .. }));
        assert!(matches!(
            bad(FRAC_PI_2, 0.0),
            Error::AngleSumTooLarge { .. }
        ));
        assert!(
            Params {
                alpha: 0.0,
                delta: 0.0,
                ..ok
            }
            .validate()
            .is_ok()
        );
        let msg = bad(1.0, 0.6).to_string();
        assert!(msg.contains("1.6") && msg.contains("π/2"), "{msg}");
    }

    #[test]
    fn shaded_multiplies_by_cos_y() {
        assert_eq!(Quantity::Shaded.apply(0.5, 0.5), 0.25);
        assert_eq!(Quantity::G.apply(0.5, 0.5), 0.5);
        assert_eq!(Quantity::Shaded.apply(1.0, -0.5), 0.0);
    }
}
