//! The registry of built-in techniques: [`Technique`] names each one, and [`Technique::spec`]
//! maps it to its file under `techniques/`, the only place that lists them. Everything else —
//! ids, names, formulas, kernels, snippets, colours — is read through the [`Spec`] it returns.

use crate::framework::{Cosines, Point};
use crate::params::{Params, Quantity};
use crate::techniques::{self as t, OptionText, Setting, Spec, Uses};
use crate::{Error, Result};
use glam::Vec3;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;
use std::str::FromStr;

/// Declares [`Technique`], [`Technique::ALL`] and [`Technique::spec`] from one list of
/// `Variant => spec` lines, so that a technique is registered in exactly one place.
macro_rules! registry {
    ($($(#[$doc:meta])* $variant:ident => $spec:expr,)*) => {
        /// A shadow-terminator technique: a factor G(Ng, Ns, ωi) in [0, 1] on the light's
        /// contribution.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Technique {
            $($(#[$doc])* $variant,)*
        }

        /// How many techniques are registered.
        const COUNT: usize = [$(stringify!($variant)),*].len();

        impl Technique {
            /// Every technique, in the order menus, panels and the `techniques` command list them.
            pub const ALL: [Technique; COUNT] = [$(Technique::$variant),*];

            /// The file that implements the technique.
            pub fn spec(self) -> &'static dyn Spec {
                match self {
                    $(Technique::$variant => &$spec,)*
                }
            }
        }
    };
}

registry! {
    /// (a) G = 1: no culling, light leaks.
    None => t::none::NoneSpec,
    /// (b) G = V: the hard geometric-horizon cut.
    Harsh => t::harsh::Harsh,
    /// (c) Conty Estevez et al. 2019 (GGX shadowing).
    Estevez => t::estevez::Estevez,
    /// (d) Chiang et al. 2019 (cosine compensation).
    Chiang => t::chiang::Chiang,
    /// (e) Deshmukh & Green 2020 (targeted smoothstep).
    DreamWorks => t::dreamworks::DreamWorks,
    /// MoonRay's sine compensation.
    Sine => t::sine::Sine,
    /// Schüssler et al. 2017, the shadowing term G1p of microfacet-based normal mapping.
    Schussler => t::schussler::Schussler,
    /// appleseed's / Cycles' shading offset.
    ShadingOffset => t::shading_offset::ShadingOffset,
    /// Cycles 4.5's Conty Estevez, measured from the smooth normal.
    EstevezSmooth => t::estevez_smooth::EstevezSmooth,
}

impl Technique {
    /// The five panels (a)–(e) of Deshmukh & Green 2020, Figure 1, in the paper's order.
    pub const FIGURE_1: [Technique; 5] = [
        Technique::None,
        Technique::Harsh,
        Technique::Estevez,
        Technique::Chiang,
        Technique::DreamWorks,
    ];

    /// The shipped techniques beyond Figure 1, in registry order: the extra panels (f), (g), …
    /// after (e).
    pub fn extras() -> impl Iterator<Item = Technique> {
        Technique::ALL.into_iter().filter(|t| !t.in_figure_1())
    }

    /// The id used on the command line, in files and in saved settings.
    pub fn id(self) -> &'static str {
        self.spec().info().id
    }

    /// Other names accepted for the technique; they follow MoonRay's `shadow_terminator_fix`.
    pub fn aliases(self) -> &'static [&'static str] {
        self.spec().info().aliases
    }

    /// A display name.
    pub fn name(self) -> &'static str {
        self.spec().info().name
    }

    /// The panel letter: (a)–(e) of Deshmukh & Green 2020, Figure 1, then (f)–(i) for the
    /// extra panels after it.
    pub fn figure_letter(self) -> char {
        let i = Technique::FIGURE_1
            .into_iter()
            .chain(Technique::extras())
            .position(|t| t == self)
            .expect("every technique has a panel");
        (b'a' + i as u8) as char
    }

    /// Whether the technique is one of Figure 1's panels (a)–(e).
    pub fn in_figure_1(self) -> bool {
        Technique::FIGURE_1.contains(&self)
    }

    /// The panel label, its one name wherever a person reads it: the panel letter and the
    /// display name, e.g. "(a) None" or "(g) Schüssler" (the id, `schussler`, is for the command
    /// line, files and code).
    pub fn panel_label(self) -> String {
        format!("({}) {}", self.figure_letter(), self.name())
    }

    /// The formula in one line of plain text.
    pub fn formula(self) -> &'static str {
        self.spec().info().formula
    }

    /// Where the technique comes from.
    pub fn citation(self) -> &'static str {
        self.spec().info().citation
    }

    /// The value of MoonRay's `shadow_terminator_fix` that corresponds, if any.
    pub fn moonray_name(self) -> Option<&'static str> {
        self.spec().info().moonray
    }

    /// Which of the parameters the technique reads.
    pub fn uses(self) -> Uses {
        self.spec().info().uses
    }

    /// Its line colour in plots and legends, sRGB.
    pub fn colour(self) -> [u8; 3] {
        self.spec().info().colour
    }

    /// The hover text of the technique: name, formula, citation, MoonRay name and what to
    /// notice about it.
    pub fn tooltip(self) -> String {
        let info = self.spec().info();
        let mut text = format!("{}\n{}\n{}", info.name, info.formula, info.citation);
        if let Some(m) = info.moonray {
            text += &format!("\nMoonRay: shadow_terminator_fix = {m}");
        }
        if let Some(lesson) = info.lesson {
            text += &format!("\n{lesson}");
        }
        text
    }

    /// A shared parameter's control text, from the technique that introduces it, with that
    /// technique.
    pub fn option_text(setting: Setting) -> (Technique, &'static OptionText) {
        Technique::ALL
            .into_iter()
            .find_map(|t| {
                let info = t.spec().info();
                info.introduces
                    .iter()
                    .find(|o| o.setting == setting)
                    .map(|o| (t, o))
            })
            .expect("every setting is introduced by a technique (tested)")
    }

    /// The ids of the techniques that read a shared parameter, comma-separated, e.g.
    /// "chiang, sine".
    pub fn readers(setting: Setting) -> String {
        let ids: Vec<&str> = Technique::ALL
            .into_iter()
            .filter(|t| setting.read_by(t.uses()))
            .map(Technique::id)
            .collect();
        ids.join(", ")
    }

    /// The ids, comma-separated, for error messages.
    pub fn id_list() -> String {
        Technique::ALL.map(Technique::id).join(", ")
    }

    /// G from the shared cosines, by the paper's formula (a renderer profile's own code is
    /// [`crate::TechniqueRef::g`]).
    pub fn g(self, c: Cosines, p: &Params) -> f32 {
        self.spec().g(c, p)
    }

    /// G for many configurations at once, into `out` (see [`Spec::g_many`]).
    pub fn g_many(self, c: &[Cosines], p: &Params, out: &mut [f32]) {
        self.spec().g_many(c, p, out);
    }

    /// G when no horizon can be judged (a degenerate Ng or ωi): 0 for a technique that culls,
    /// 1 for `none`.
    pub(crate) fn g_degenerate(self) -> f32 {
        if self.spec().info().culls { 0.0 } else { 1.0 }
    }

    /// The vector form with a smooth (interpolated) normal `n_smooth` beside Ng: only a
    /// technique that reads it (`estevez-smooth`: its angles are measured from it; V still from
    /// Ng) differs from [`Technique::g_vector`].
    pub fn g_vector_smooth(self, ng: Vec3, n_smooth: Vec3, ns: Vec3, wi: Vec3, p: &Params) -> f32 {
        let spec = self.spec();
        if !spec.reads_smooth_normal() {
            return self.g_vector(ng, ns, wi, p);
        }
        match (
            Cosines::from_vectors(ng, ns, wi),
            Cosines::from_vectors(n_smooth, ns, wi),
        ) {
            (Some(from_ng), Some(from_smooth)) => spec.g_smooth(from_ng, from_smooth, p),
            (Some(from_ng), None) => spec.g(from_ng, p),
            _ => self.g_degenerate(),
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
            None => self.g_degenerate(),
        }
    }

    /// The chosen quantity at a planar point: G or G · cos y.
    pub fn value_planar(self, quantity: Quantity, point: Point, p: &Params) -> f32 {
        let c = Cosines::planar(point);
        quantity.apply(self.g_planar(point, p), c.cos_y)
    }

    /// What the technique does at a point, in one line, e.g.
    /// "(b) Harsh: G = 0.000 — below the geometric horizon: culled" (the Figure 2 panel), under
    /// the technique's one name, its panel label.
    pub fn explain(self, point: Point, p: &Params) -> String {
        self.explain_value(point, p, self.g(Cosines::planar(point), p))
    }

    /// [`Technique::explain`] with G given (a renderer profile's value).
    pub(crate) fn explain_value(self, point: Point, p: &Params, g: f32) -> String {
        let why = self.spec().why(point, Cosines::planar(point), p);
        format!(
            "{}: G = {} — {why}",
            self.panel_label(),
            crate::text::g_text(g)
        )
    }
}

impl FromStr for Technique {
    type Err = Error;

    /// Parses an id or alias, ignoring case and treating `_` and ` ` as `-`.
    fn from_str(s: &str) -> Result<Self> {
        let key = s.trim().to_ascii_lowercase().replace(['_', ' '], "-");
        Technique::ALL
            .into_iter()
            .find(|t| t.id() == key || t.aliases().contains(&key.as_str()))
            .ok_or_else(|| Error::UnknownTechnique {
                given: s.to_owned(),
                expected: Technique::id_list(),
            })
    }
}

/// Saved as its id, the one the command line takes (`shading-offset`).
impl Serialize for Technique {
    fn serialize<S: Serializer>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error> {
        serializer.serialize_str(self.id())
    }
}

/// Read back from an id or alias, or from the variant's name in lower case, which settings
/// saved before they used ids (`shadingoffset`).
impl<'de> Deserialize<'de> for Technique {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> std::result::Result<Self, D::Error> {
        let s = String::deserialize(deserializer)?;
        s.parse().or_else(|e: Error| {
            Technique::ALL
                .into_iter()
                .find(|t| format!("{t:?}").eq_ignore_ascii_case(s.trim()))
                .ok_or_else(|| serde::de::Error::custom(e))
        })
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
    use std::f32::consts::FRAC_PI_2;

    #[test]
    fn every_shared_parameter_is_introduced_once_by_a_technique_that_reads_it() {
        for setting in Setting::ALL {
            let introducers: Vec<Technique> = Technique::ALL
                .into_iter()
                .filter(|t| {
                    t.spec()
                        .info()
                        .introduces
                        .iter()
                        .any(|o| o.setting == setting)
                })
                .collect();
            assert_eq!(introducers.len(), 1, "{setting:?}: {introducers:?}");
            let (t, text) = Technique::option_text(setting);
            assert!(
                setting.read_by(t.uses()),
                "{t} introduces {setting:?} but does not read it"
            );
            assert!(!text.label.is_empty() && !text.help.is_empty());
            assert!(Technique::readers(setting).contains(t.id()));
        }
        assert_eq!(Technique::readers(Setting::Smoothing), "chiang, sine");
    }

    #[test]
    fn saved_as_the_id_and_read_back_from_old_names_too() {
        for t in Technique::ALL {
            let json = serde_json::to_string(&t).unwrap();
            assert_eq!(json, format!("\"{}\"", t.id()));
            assert_eq!(serde_json::from_str::<Technique>(&json).unwrap(), t);
            let old = format!("\"{}\"", format!("{t:?}").to_lowercase());
            assert_eq!(serde_json::from_str::<Technique>(&old).unwrap(), t, "{old}");
        }
        assert_eq!(
            serde_json::to_string(&Technique::ShadingOffset).unwrap(),
            "\"shading-offset\""
        );
        let e = serde_json::from_str::<Technique>("\"nope\"").unwrap_err();
        assert!(e.to_string().contains("unknown technique 'nope'"), "{e}");
    }

    #[test]
    fn a_dimmed_verdict_never_sits_beside_a_printed_one() {
        // x = 0.1, y = 0.07: cos(x+y) / (cos x · cos y) = 0.993, dimmed; Chiang's smoothing
        // takes G to 0.9999, which three decimals print as 1.000.
        let p = Point::new(0.1, 0.07);
        let params = Params {
            smoothing: true,
            ..Params::default()
        };
        let line = Technique::Chiang.explain(p, &params);
        assert!(line.contains("0.9930: dimmed"), "{line}");
        assert!(line.contains("G = 0.9999 "), "{line}");
        // Everywhere, for every technique: a verdict that changes G comes with a printed G
        // short of 1, and "untouched" with exactly 1.
        for smoothing in [false, true] {
            let params = Params {
                smoothing,
                ..Params::default()
            };
            for i in 0..=60 {
                for j in 0..=120 {
                    let p = Point::new(
                        i as f32 * FRAC_PI_2 / 60.0,
                        (j as f32 / 60.0 - 1.0) * FRAC_PI_2,
                    );
                    for t in Technique::ALL {
                        let line = t.explain(p, &params);
                        let g = t.g(Cosines::planar(p), &params);
                        let one = line.contains("G = 1.000 ");
                        // Beyond the last bits of an f32: where the core's ratio and its G
                        // round differently the verdict can go either way.
                        let short = 1.0 - f64::from(g) >= crate::text::ONE_WITHIN;
                        assert_eq!(one, !short, "{line}");
                        if line.contains("dimmed") || line.contains("smoothstep") {
                            assert!(!one || !short, "{line}");
                        }
                        if line.contains("untouched") {
                            assert!(one, "{line}");
                        }
                    }
                }
            }
        }
    }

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
                "(a) None",
                "(b) Harsh",
                "(c) Conty Estevez",
                "(d) Chiang",
                "(e) DreamWorks"
            ]
        );
        assert_eq!(Technique::Sine.figure_letter(), 'f');
        assert_eq!(
            Technique::EstevezSmooth.panel_label(),
            "(i) Estevez (smooth N)"
        );
        assert!(!Technique::Sine.in_figure_1());
    }

    #[test]
    fn many_at_once_equals_one_at_a_time() {
        let p = Params {
            alpha: 0.2,
            delta: 0.15,
            ..Params::default()
        };
        for t in Technique::ALL {
            let points: Vec<Point> = (0..200)
                .map(|k| Point::new(k as f32 * 0.0078, 1.5 - k as f32 * 0.015))
                .collect();
            let cosines: Vec<Cosines> = points.iter().map(|&pt| Cosines::planar(pt)).collect();
            let mut many = vec![f32::NAN; cosines.len()];
            t.g_many(&cosines, &p, &mut many);
            for ((pt, &c), g) in points.iter().zip(&cosines).zip(many) {
                assert_eq!(g, t.g(c, &p), "{t} at {pt:?}");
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

    #[test]
    fn explanations_follow_the_math() {
        let p = Params::default();
        let below = Point::new(1.0, 0.8);
        assert!(Technique::Harsh.explain(below, &p).contains("culled"));
        assert!(Technique::None.explain(below, &p).contains("leaks"));
        assert!(
            Technique::Chiang
                .explain(Point::new(0.5, -0.2), &p)
                .contains("no dimming")
        );
        assert!(
            Technique::DreamWorks
                .explain(Point::new(0.5, 0.0), &p)
                .contains("untouched")
        );
        let band = Point::new(0.5, std::f32::consts::FRAC_PI_2 - 0.5 - 0.02);
        assert!(
            Technique::DreamWorks
                .explain(band, &p)
                .contains("inside the band")
        );
        assert!(
            Technique::Estevez
                .explain(Point::new(1.0, 0.0), &p)
                .contains("α²")
        );
        for t in Technique::ALL {
            assert!(t.explain(band, &p).starts_with(&t.panel_label()));
        }
    }
}
