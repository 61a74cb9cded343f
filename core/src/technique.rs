//! The catalogue of terminator techniques, their names, and dispatch to the one file each.

use crate::framework::{Cosines, Point};
use crate::params::{Params, Quantity};
use crate::techniques::{
    chiang, dreamworks, estevez, estevez_smooth, harsh, none, schussler, shading_offset, sine,
};
use crate::{Error, Result};
use glam::Vec3;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// A shadow-terminator technique: a factor G(Ng, Ns, ωi) in [0, 1] on the light's contribution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Technique {
    /// (a) G = 1: no culling, light leaks.
    None,
    /// (b) G = V: the hard geometric-horizon cut.
    Harsh,
    /// (c) Conty Estevez et al. 2019 (GGX shadowing).
    Estevez,
    /// (d) Chiang et al. 2019 (cosine compensation).
    Chiang,
    /// (e) Deshmukh & Green 2020 (targeted smoothstep).
    DreamWorks,
    /// MoonRay's sine compensation.
    Sine,
    /// Schüssler et al. 2017, the shadowing term G1p of microfacet-based normal mapping.
    Schussler,
    /// appleseed's / Cycles' shading offset.
    ShadingOffset,
    /// Cycles 4.5's Conty Estevez, measured from the smooth normal.
    EstevezSmooth,
}

impl Technique {
    /// Every technique, in the order menus and the `techniques` command list them.
    pub const ALL: [Technique; 9] = [
        Technique::None,
        Technique::Harsh,
        Technique::Estevez,
        Technique::Chiang,
        Technique::DreamWorks,
        Technique::Sine,
        Technique::Schussler,
        Technique::ShadingOffset,
        Technique::EstevezSmooth,
    ];

    /// The shipped techniques beyond Figure 1, shown as extra panels (f)–(i) after (e).
    pub const EXTRAS: [Technique; 4] = [
        Technique::Sine,
        Technique::Schussler,
        Technique::ShadingOffset,
        Technique::EstevezSmooth,
    ];

    /// The five panels (a)–(e) of Deshmukh & Green 2020, Figure 1, in the paper's order.
    pub const FIGURE_1: [Technique; 5] = [
        Technique::None,
        Technique::Harsh,
        Technique::Estevez,
        Technique::Chiang,
        Technique::DreamWorks,
    ];

    /// The id used on the command line, in files and in saved settings.
    pub fn id(self) -> &'static str {
        match self {
            Technique::None => "none",
            Technique::Harsh => "harsh",
            Technique::Estevez => "estevez",
            Technique::Chiang => "chiang",
            Technique::DreamWorks => "dreamworks",
            Technique::Sine => "sine",
            Technique::Schussler => "schussler",
            Technique::ShadingOffset => "shading-offset",
            Technique::EstevezSmooth => "estevez-smooth",
        }
    }

    /// Other names accepted for the technique; they follow MoonRay's `shadow_terminator_fix`.
    pub fn aliases(self) -> &'static [&'static str] {
        match self {
            Technique::None => &[],
            Technique::Harsh => &["off"],
            Technique::Estevez => &["ggx"],
            Technique::Chiang => &["cosine", "cosine-compensation"],
            Technique::DreamWorks => &["targeted", "custom"],
            Technique::Sine => &["sine-compensation"],
            Technique::Schussler => &["g1p", "microfacet-normal-mapping"],
            Technique::ShadingOffset => &["offset", "appleseed"],
            Technique::EstevezSmooth => &["cycles", "ggx-smooth"],
        }
    }

    /// A display name.
    pub fn name(self) -> &'static str {
        match self {
            Technique::None => "None",
            Technique::Harsh => "Harsh",
            Technique::Estevez => "Conty Estevez",
            Technique::Chiang => "Chiang",
            Technique::DreamWorks => "DreamWorks",
            Technique::Sine => "Sine",
            Technique::Schussler => "Schüssler",
            Technique::ShadingOffset => "Shading offset",
            Technique::EstevezSmooth => "Estevez (smooth N)",
        }
    }

    /// The panel letter: (a)–(e) of Deshmukh & Green 2020, Figure 1, then (f)–(i) for the
    /// extra panels after it.
    pub fn figure_letter(self) -> char {
        let i = Technique::FIGURE_1
            .iter()
            .chain(&Technique::EXTRAS)
            .position(|&t| t == self)
            .expect("every technique has a panel");
        (b'a' + i as u8) as char
    }

    /// Whether the technique is one of Figure 1's panels (a)–(e).
    pub fn in_figure_1(self) -> bool {
        Technique::FIGURE_1.contains(&self)
    }

    /// The panel label, e.g. "(a) none" or "(g) schussler".
    pub fn panel_label(self) -> String {
        format!("({}) {}", self.figure_letter(), self.id())
    }

    /// The formula in one line of plain text.
    pub fn formula(self) -> &'static str {
        match self {
            Technique::None => "G = 1",
            Technique::Harsh => "G = V = [cos(x+y) > 0]",
            Technique::Estevez => {
                "α² = clamp(tan²x / 8, 0, 1); G = V · 2 / (1 + sqrt(1 + α² tan²(x+y)))"
            }
            Technique::Chiang => {
                "g = clamp(min(1, cos(x+y) / (cos x · cos y)), 0, 1); G = V · (−g³ + g² + g)"
            }
            Technique::DreamWorks => {
                "d = lerp(sin(α+δ), sin α, cos x); t = clamp(cos(x+y) / d, 0, 1); G = t²(3 − 2t)"
            }
            Technique::Sine => {
                "g = clamp(min(1, cos(x+y) / (max(ε, cos y) · max(ε, sin x))), 0, 1); G = V · (−g³ + g² + g)"
            }
            Technique::Schussler => {
                "G1p = H(cos y) · min(1, cos x · max(cos(x+y), 0) / (cos y + max(−sin y, 0) · sin x))"
            }
            Technique::ShadingOffset => {
                "f = 1 / (1 − 0.5 s); G = V · max(cos(f y), 0) / cos y (ignores x)"
            }
            Technique::EstevezSmooth => {
                "Conty Estevez with x and ∠(N, ωi) measured from the smooth normal N (N = Ng in the plane); V from Ng"
            }
        }
    }

    /// Where the technique comes from.
    pub fn citation(self) -> &'static str {
        match self {
            Technique::None => "No handling; Deshmukh & Green 2020, Figure 1(a)",
            Technique::Harsh => "Geometric-horizon cut; Deshmukh & Green 2020, Figure 1(b)",
            Technique::Estevez => {
                "Conty Estevez, Lecocq & Stein 2019, \"A Microfacet-Based Shadowing Function to Solve the Bump Terminator Problem\", Ray Tracing Gems ch. 12"
            }
            Technique::Chiang => {
                "Chiang, Li & Burley 2019, \"Taming the Shadow Terminator\", SIGGRAPH 2019 Talks"
            }
            Technique::DreamWorks => {
                "Deshmukh & Green 2020, \"Predictable and Targeted Softening of the Shadow Terminator\", SIGGRAPH 2020 Talks"
            }
            Technique::Sine => "MoonRay's sine compensation (Chiang 2019 with sin x for cos x)",
            Technique::Schussler => {
                "Schüssler, Hanika, Jung & Dachsbacher 2017, \"Microfacet-based Normal Mapping for Robust Monte Carlo Path Tracing\", ACM TOG 36(6); as appleseed implements it"
            }
            Technique::ShadingOffset => {
                "appleseed's terminator correction, shipped in Blender Cycles as \"Shading Offset\""
            }
            Technique::EstevezSmooth => {
                "Blender Cycles 4.5's Conty Estevez et al. 2019, measured from the smooth normal"
            }
        }
    }

    /// The value of MoonRay's `shadow_terminator_fix` that corresponds, if any.
    pub fn moonray_name(self) -> Option<&'static str> {
        match self {
            Technique::None => None,
            Technique::Harsh => Some("off"),
            Technique::Estevez => Some("GGX"),
            Technique::Chiang => Some("cosine compensation"),
            Technique::DreamWorks => Some("custom"),
            Technique::Sine => Some("sine compensation"),
            Technique::Schussler | Technique::ShadingOffset | Technique::EstevezSmooth => None,
        }
    }

    /// Which of the parameters the technique reads.
    pub fn uses(self) -> Uses {
        Uses {
            alpha_delta: self == Technique::DreamWorks,
            smoothing: matches!(self, Technique::Chiang | Technique::Sine),
            clamp_alpha2: matches!(self, Technique::Estevez | Technique::EstevezSmooth),
            offset: self == Technique::ShadingOffset,
        }
    }

    /// The ids, comma-separated, for error messages.
    pub fn id_list() -> String {
        Technique::ALL.map(Technique::id).join(", ")
    }

    /// G from the shared cosines.
    pub fn g(self, c: Cosines, p: &Params) -> f32 {
        match self {
            Technique::None => none::g(c, p),
            Technique::Harsh => harsh::g(c, p),
            Technique::Estevez => estevez::g(c, p),
            Technique::Chiang => chiang::g(c, p),
            Technique::DreamWorks => dreamworks::g(c, p),
            Technique::Sine => sine::g(c, p),
            Technique::Schussler => schussler::g(c, p),
            Technique::ShadingOffset => shading_offset::g(c, p),
            Technique::EstevezSmooth => estevez_smooth::g(c, p),
        }
    }

    /// The vector form with a smooth (interpolated) normal `n_smooth` beside Ng: only
    /// `estevez-smooth` reads it (its angles are measured from it; V still from Ng); every other
    /// technique is [`Technique::g_vector`].
    pub fn g_vector_smooth(self, ng: Vec3, n_smooth: Vec3, ns: Vec3, wi: Vec3, p: &Params) -> f32 {
        if self != Technique::EstevezSmooth {
            return self.g_vector(ng, ns, wi, p);
        }
        match (
            Cosines::from_vectors(ng, ns, wi),
            Cosines::from_vectors(n_smooth, ns, wi),
        ) {
            (Some(true_ng), Some(smooth)) => estevez_smooth::g_smooth(smooth, true_ng.visible(), p),
            (Some(true_ng), None) => self.g(true_ng, p),
            _ => 0.0,
        }
    }

    /// The planar form G(x, y); the point is clamped into the framework square first.
    pub fn g_planar(self, point: Point, p: &Params) -> f32 {
        self.g(Cosines::planar(point), p)
    }

    /// The vector form G(ng, ns, wi). Vectors need not be unit length. A degenerate Ng or ωi
    /// (zero or non-finite) gives 1 for `none` and 0 for every technique that culls; see
    /// [`Cosines::from_vectors`] for the other degenerate cases.
    pub fn g_vector(self, ng: Vec3, ns: Vec3, wi: Vec3, p: &Params) -> f32 {
        match Cosines::from_vectors(ng, ns, wi) {
            Some(c) => self.g(c, p),
            None if self == Technique::None => 1.0,
            None => 0.0,
        }
    }

    /// The technique with its parameters' constants computed once, for loops over many points.
    pub fn prepare(self, p: &Params) -> Prepared {
        Prepared {
            technique: self,
            params: *p,
            sin_alpha: p.sin_alpha(),
            sin_alpha_delta: p.sin_alpha_delta(),
        }
    }

    /// The chosen quantity at a planar point: G or G · cos y.
    pub fn value_planar(self, quantity: Quantity, point: Point, p: &Params) -> f32 {
        let c = Cosines::planar(point);
        quantity.apply(self.g(c, p), c.cos_y)
    }
}

/// A technique and its parameters, with sin α and sin(α + δ) computed once: the same values as
/// [`Technique::g`], without per-point trigonometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prepared {
    technique: Technique,
    params: Params,
    sin_alpha: f32,
    sin_alpha_delta: f32,
}

impl Prepared {
    /// G from the shared cosines.
    #[inline]
    pub fn g(&self, c: Cosines) -> f32 {
        match self.technique {
            Technique::DreamWorks => {
                dreamworks::g_from_sines(c, self.sin_alpha, self.sin_alpha_delta)
            }
            t => t.g(c, &self.params),
        }
    }
}

/// Which parameters a technique reads (so the window can grey out the others).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Uses {
    /// α and δ.
    pub alpha_delta: bool,
    /// Chiang's smoothing.
    pub smoothing: bool,
    /// Conty Estevez's α² clamp.
    pub clamp_alpha2: bool,
    /// The shading offset s.
    pub offset: bool,
}

impl FromStr for Technique {
    type Err = Error;

    /// Parses an id or alias, ignoring case and treating `_` and ` ` as `-`.
    fn from_str(s: &str) -> Result<Self> {
        let key = s.trim().to_ascii_lowercase().replace(['_', ' '], "-");
        Technique::ALL
            .into_iter()
            .find(|t| t.id() == key || t.aliases().contains(&key.as_str()))
            .ok_or_else(|| Error::UnknownTechnique(s.to_owned()))
    }
}

impl fmt::Display for Technique {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_and_aliases_parse() {
        for t in Technique::ALL {
            assert_eq!(t.id().parse::<Technique>().unwrap(), t);
            for a in t.aliases() {
                assert_eq!(a.parse::<Technique>().unwrap(), t);
            }
        }
        assert_eq!("GGX".parse::<Technique>().unwrap(), Technique::Estevez);
        assert_eq!(
            "cosine_compensation".parse::<Technique>().unwrap(),
            Technique::Chiang
        );
        assert_eq!(
            "Sine Compensation".parse::<Technique>().unwrap(),
            Technique::Sine
        );
        let err = "phong".parse::<Technique>().unwrap_err().to_string();
        assert!(
            err.contains("'phong'") && err.contains("dreamworks"),
            "{err}"
        );
    }

    #[test]
    fn no_alias_is_shared() {
        let mut names: Vec<&str> = Technique::ALL.iter().map(|t| t.id()).collect();
        names.extend(
            Technique::ALL
                .iter()
                .flat_map(|t| t.aliases().iter().copied()),
        );
        let count = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), count);
    }

    #[test]
    fn figure_labels_follow_the_paper() {
        let labels: Vec<String> = Technique::FIGURE_1
            .iter()
            .map(|t| t.panel_label())
            .collect();
        assert_eq!(
            labels,
            [
                "(a) none",
                "(b) harsh",
                "(c) estevez",
                "(d) chiang",
                "(e) dreamworks"
            ]
        );
        assert_eq!(Technique::Sine.figure_letter(), 'f');
        assert_eq!(Technique::EstevezSmooth.panel_label(), "(i) estevez-smooth");
        assert!(!Technique::Sine.in_figure_1());
    }

    #[test]
    fn prepared_equals_unprepared() {
        let p = Params {
            alpha: 0.2,
            delta: 0.15,
            ..Params::default()
        };
        for t in Technique::ALL {
            let prepared = t.prepare(&p);
            for k in 0..200 {
                let pt = Point::new(k as f32 * 0.0078, 1.5 - k as f32 * 0.015);
                let c = Cosines::planar(pt);
                assert_eq!(prepared.g(c), t.g(c, &p), "{t} at {pt:?}");
            }
        }
    }

    #[test]
    fn degenerate_vectors_give_no_light_except_for_none() {
        let p = Params::default();
        for t in Technique::ALL {
            let v = t.g_vector(Vec3::ZERO, Vec3::Z, Vec3::Z, &p);
            assert_eq!(v, if t == Technique::None { 1.0 } else { 0.0 }, "{t}");
        }
    }
}
