//! What a front end was given — the shared parameters, a user technique and its parameter
//! values — turned into [`Params`] and a [`UserRef`], with the checks every front end makes:
//! α + δ below π/2 as typed, a built-in the renderer profile does not ship refused, and an
//! option given that the technique would not read refused rather than ignored.
//!
//! The command line and the Python package both build on this, so they accept and refuse the
//! same things. The checks name a setting by [`Given`]; each front end says it in its own words
//! (`--alpha` on the command line, `alpha=` in Python) with [`Given::flag`] or its own table.

use crate::expr::UserTechnique;
use crate::params::{Params, Preset};
use crate::profile::Renderer;
use crate::technique::Technique;
use crate::technique_ref::{TechniqueRef, UserRef};
use crate::techniques::Uses;
use crate::{Error, Result};
use std::path::Path;

/// A shared setting a front end can give.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Given {
    /// α.
    Alpha,
    /// δ.
    Delta,
    /// A preset of α and δ.
    Preset,
    /// Chiang's smoothing on or off.
    Smoothing,
    /// Conty Estevez's α² clamp on or off.
    Clamp,
    /// The shading offset s.
    Offset,
}

impl Given {
    /// Every setting, in the order the checks name the first one given.
    pub const ALL: [Given; 6] = [
        Given::Alpha,
        Given::Delta,
        Given::Preset,
        Given::Smoothing,
        Given::Clamp,
        Given::Offset,
    ];

    /// The command line's option for it, e.g. `--alpha`.
    pub fn flag(self) -> &'static str {
        match self {
            Given::Alpha => "--alpha",
            Given::Delta => "--delta",
            Given::Preset => "--preset",
            Given::Smoothing => "--no-smoothing",
            Given::Clamp => "--no-clamp",
            Given::Offset => "--offset",
        }
    }

    /// Whether a technique that reads `uses` reads this setting.
    pub fn read_by(self, uses: Uses) -> bool {
        match self {
            Given::Alpha | Given::Delta | Given::Preset => uses.alpha_delta,
            Given::Smoothing => uses.smoothing,
            Given::Clamp => uses.clamp_alpha2,
            Given::Offset => uses.offset,
        }
    }

    /// Why a renderer's own code does not read it.
    fn why_not_under_renderer(self) -> &'static str {
        match self {
            Given::Alpha | Given::Delta | Given::Preset => {
                "the renderer's code has its constants built in (only a user technique reads α and δ)"
            }
            Given::Smoothing | Given::Clamp => "the renderer's code has no such option",
            Given::Offset => "only Cycles' shading-offset reads it",
        }
    }
}

/// The shared parameters as given: `None` for each one not given, which then
/// takes its default (or the preset's value).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GivenParams {
    /// α in radians, as typed (f64, so that the sum with δ is checked before rounding).
    pub alpha: Option<f64>,
    /// δ in radians, as typed.
    pub delta: Option<f64>,
    /// α and δ from a preset; `alpha` and `delta` override it.
    pub preset: Option<Preset>,
    /// Chiang's smoothing −g³ + g² + g (on as published; off gives the talk's Eq. 1).
    pub smoothing: Option<bool>,
    /// Conty Estevez's clamp of α² to [0, 1] (on as published; off gives the talk's Eq. 2).
    pub clamp_alpha2: Option<bool>,
    /// The shading offset s.
    pub offset: Option<f32>,
    /// The renderer profile.
    pub renderer: Option<Renderer>,
}

impl GivenParams {
    /// The parameters asked for, validated (α + δ < π/2 on the values as given: f32 rounding
    /// could carry a sum just above π/2 below it).
    pub fn params(&self) -> Result<Params> {
        let mut p = Params::default();
        if let Some(preset) = self.preset {
            p = p.with_preset(preset);
        }
        let alpha = self.alpha.unwrap_or(f64::from(p.alpha));
        let delta = self.delta.unwrap_or(f64::from(p.delta));
        if alpha + delta >= std::f64::consts::FRAC_PI_2 {
            return Err(Error::AngleSumTooLarge {
                sum: (alpha + delta).to_string(),
            });
        }
        p.alpha = alpha as f32;
        p.delta = delta as f32;
        p.smoothing = self.smoothing.unwrap_or(p.smoothing);
        p.clamp_alpha2 = self.clamp_alpha2.unwrap_or(p.clamp_alpha2);
        p.offset = self.offset.unwrap_or(p.offset);
        p.renderer = self.renderer.unwrap_or_default();
        p.validate()?;
        Ok(p)
    }

    /// Whether setting `g` was given.
    fn has(&self, g: Given) -> bool {
        match g {
            Given::Alpha => self.alpha.is_some(),
            Given::Delta => self.delta.is_some(),
            Given::Preset => self.preset.is_some(),
            Given::Smoothing => self.smoothing.is_some(),
            Given::Clamp => self.clamp_alpha2.is_some(),
            Given::Offset => self.offset.is_some(),
        }
    }

    /// Under a renderer profile (`params.renderer`): refuses a built-in of `picked` that the
    /// renderer does not ship (the error lists what it does ship; a user technique is the
    /// user's own under any renderer), and returns the first setting given that none of
    /// `picked` reads there, with why. The renderers' code has its constants built in: only a
    /// user technique reads α and δ, and only Cycles' shading-offset reads the offset. Under
    /// the paper's profile every setting is allowed (several techniques are shown at once).
    pub fn unread_under_profile(
        &self,
        params: &Params,
        picked: &[&TechniqueRef],
    ) -> Result<Option<(Given, &'static str)>> {
        let r = params.renderer;
        if r == Renderer::Paper {
            return Ok(None);
        }
        for t in picked.iter().filter_map(|t| t.builtin()) {
            r.check(t)?;
        }
        Ok(self
            .unread_by_any(params, picked)
            .map(|g| (g, g.why_not_under_renderer())))
    }

    /// The first setting given that none of `picked` reads under `params`' renderer: the
    /// talk's claims, judged over several techniques, take a setting one of them reads.
    pub fn unread_by_any(&self, params: &Params, picked: &[&TechniqueRef]) -> Option<Given> {
        let r = params.renderer;
        Given::ALL
            .into_iter()
            .find(|&g| self.has(g) && !picked.iter().any(|t| g.read_by(t.uses_under(r))))
    }

    /// The first setting given that `technique` does not read under `params`' renderer: where
    /// one technique is evaluated (a snippet bakes the values it reads into its code, `g` of
    /// the Python package returns its numbers), an ignored setting would mislead.
    pub fn unread_by(&self, params: &Params, technique: &TechniqueRef) -> Option<Given> {
        let uses = technique.uses_under(params.renderer);
        Given::ALL
            .into_iter()
            .find(|&g| self.has(g) && !g.read_by(uses))
    }
}

/// The built-in technique `name` would be taken for (its id or an alias, in any case), if any:
/// a user technique of that name would stand beside it under the same label.
pub fn builtin_named(name: &str) -> Option<Technique> {
    name.parse().ok()
}

/// A user technique from an expression over the framework's variables, named `expr`. It
/// declares no parameters, so any of `values` is refused (see [`user_from_file`]).
pub fn user_from_expr(source: &str, values: &[(String, f32)]) -> Result<UserRef> {
    let t = UserTechnique::new("expr", source, vec![], "").map_err(|error| {
        Error::InvalidExpression {
            source_text: source.to_owned(),
            error,
        }
    })?;
    with_values(t, values)
}

/// A user technique from a TOML file (name, expr, description, `[[param]]`), with `values`
/// (name, value) set in place of its declared defaults: each name declared, once, its value
/// within the declared range. A file whose name is a built-in's is refused.
pub fn user_from_file(path: &Path, values: &[(String, f32)]) -> Result<UserRef> {
    let t = UserTechnique::load(path)?;
    if let Some(builtin) = builtin_named(&t.name) {
        return Err(Error::TechniqueFile {
            path: path.to_path_buf(),
            message: format!(
                "its name '{}' is the built-in {builtin}'s: give your technique a name of its own",
                t.name
            ),
        });
    }
    with_values(t, values)
}

/// `t` with `values` set: see [`user_from_file`]. A name given twice is refused before any
/// name is looked up.
fn with_values(t: UserTechnique, values: &[(String, f32)]) -> Result<UserRef> {
    for (k, (name, _)) in values.iter().enumerate() {
        if values[..k].iter().any(|(n, _)| n == name) {
            return Err(Error::RepeatedParameter { name: name.clone() });
        }
    }
    let mut set = t.defaults();
    for (name, v) in values {
        let Some(at) = t.params.iter().position(|p| &p.name == name) else {
            let names: Vec<&str> = t.params.iter().map(|p| p.name.as_str()).collect();
            return Err(Error::UnknownParameter {
                name: crate::text::excerpt(name, 40),
                allowed: if names.is_empty() {
                    "none: this technique declares no parameters".to_owned()
                } else {
                    format!("one of those the technique declares: {}", names.join(", "))
                },
            });
        };
        let d = &t.params[at];
        if !(d.min..=d.max).contains(v) {
            return Err(Error::ParameterOutOfRange {
                assignment: format!("{}={v}", crate::text::excerpt(name, 40)),
            });
        }
        set[at] = *v;
    }
    Ok(UserRef::new(t).with_values(set))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cosine_power() -> UserTechnique {
        UserTechnique::from_toml(
            "name = \"cosine-power\"\nexpr = \"pow(max(ng_wi, 0), k)\"\n\
             [[param]]\nname = \"k\"\ndefault = 2\nmin = 1\nmax = 8\n",
            Path::new("t.toml"),
        )
        .expect("a valid technique file")
    }

    #[test]
    fn alpha_plus_delta_is_checked_before_rounding() {
        let just_over = GivenParams {
            alpha: Some(1.0),
            delta: Some(std::f64::consts::FRAC_PI_2 - 1.0 + 1e-12),
            ..GivenParams::default()
        };
        assert!(matches!(
            just_over.params(),
            Err(Error::AngleSumTooLarge { .. })
        ));
        let preset = GivenParams {
            preset: Some(Preset::MoonRay),
            alpha: Some(0.3),
            ..GivenParams::default()
        };
        let p = preset.params().expect("valid");
        assert_eq!((p.alpha, p.delta), (0.3, Preset::MoonRay.delta()));
    }

    #[test]
    fn a_setting_the_technique_does_not_read_is_named() {
        let p = Params::default();
        let alpha = GivenParams {
            alpha: Some(0.1),
            ..GivenParams::default()
        };
        assert_eq!(
            alpha.unread_by(&p, &Technique::Harsh.into()),
            Some(Given::Alpha)
        );
        assert_eq!(alpha.unread_by(&p, &Technique::DreamWorks.into()), None);
        let offset = GivenParams {
            offset: Some(0.2),
            ..GivenParams::default()
        };
        assert_eq!(
            offset.unread_by(&p, &Technique::Chiang.into()),
            Some(Given::Offset)
        );
    }

    #[test]
    fn under_a_renderer_its_constants_are_its_own() {
        let given = GivenParams {
            alpha: Some(0.1),
            renderer: Some(Renderer::Cycles),
            ..GivenParams::default()
        };
        let p = given.params().expect("valid");
        let estevez: TechniqueRef = Technique::Estevez.into();
        let (g, why) = given
            .unread_under_profile(&p, &[&estevez])
            .expect("Cycles ships estevez")
            .expect("α is not read by Cycles' code");
        assert_eq!(g, Given::Alpha);
        assert!(why.contains("constants"), "{why}");
        let dreamworks: TechniqueRef = Technique::DreamWorks.into();
        assert!(given.unread_under_profile(&p, &[&dreamworks]).is_err());
    }

    #[test]
    fn a_user_technique_s_values_are_checked() {
        let ok = with_values(cosine_power(), &[("k".into(), 3.0)]).expect("in range");
        assert_eq!(ok.values, vec![3.0]);
        let cases: [(&[(String, f32)], &str); 3] = [
            (&[("k".into(), 9.0)], "k=9"),
            (
                &[("q".into(), 1.0)],
                "one of those the technique declares: k",
            ),
            (&[("k".into(), 2.0), ("k".into(), 3.0)], "set twice"),
        ];
        for (values, says) in cases {
            let e = with_values(cosine_power(), values).expect_err("refused");
            assert!(e.to_string().contains(says), "{e}");
        }
        // A name given twice is named as such even where it is not declared.
        let twice = [("q".into(), 1.0), ("q".into(), 2.0)];
        let e = with_values(cosine_power(), &twice).expect_err("refused");
        assert!(matches!(e, Error::RepeatedParameter { .. }), "{e}");
        let e = user_from_expr("ng_wi +", &[]).expect_err("does not compile");
        assert!(matches!(e, Error::InvalidExpression { .. }), "{e}");
        // An expression declares no parameters: a value for one is refused, not ignored.
        let e = user_from_expr("ng_wi", &[("k".into(), 2.0)]).expect_err("refused");
        assert!(e.to_string().contains("declares no parameters"), "{e}");
    }
}
