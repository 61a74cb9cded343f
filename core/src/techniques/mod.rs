//! One technique, one file. Each file holds everything specific to its technique, behind the
//! [`Spec`] trait: the facts ([`Info`]: ids, aliases, name, formula, citation, MoonRay name, the
//! parameters it reads, its display colour), the scalar formula `g` shared by the planar and
//! vector forms, the fast grid kernel (`column`, `fill_row`), the snippet body, and the line the
//! Figure 2 panel says about a point. [`crate::Technique`] is the registry that lists them.
//!
//! Adding a technique: a new file here with a unit struct that implements [`Spec`], its module
//! line below, and one line in the registry (`crate::technique`); see ARCHITECTURE.md's "Adding
//! a technique".

pub mod chiang;
pub mod dreamworks;
pub mod estevez;
pub mod estevez_smooth;
pub mod harsh;
pub mod none;
pub mod schussler;
pub mod shading_offset;
pub mod sine;

pub use crate::tables::{Columns, Row};

use crate::framework::{Cosines, Point};
use crate::ir::Body;
use crate::params::Params;

/// Which of the shared parameters a technique reads.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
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

impl Uses {
    /// Reads none of the shared parameters.
    pub const NOTHING: Uses = Uses {
        alpha_delta: false,
        smoothing: false,
        clamp_alpha2: false,
        offset: false,
    };

    /// `params` with every parameter this does not read set to its default, so that two
    /// parameter sets a technique cannot tell apart compare equal (a cache key for its
    /// heatmaps and metrics).
    pub fn mask(self, params: &Params) -> Params {
        let d = Params::default();
        let (ad, sm, cl, of) = (
            self.alpha_delta,
            self.smoothing,
            self.clamp_alpha2,
            self.offset,
        );
        Params {
            alpha: if ad { params.alpha } else { d.alpha },
            delta: if ad { params.delta } else { d.delta },
            smoothing: if sm { params.smoothing } else { d.smoothing },
            clamp_alpha2: if cl {
                params.clamp_alpha2
            } else {
                d.clamp_alpha2
            },
            offset: if of { params.offset } else { d.offset },
            // A renderer's code may read what the paper's formula does not (its own constants).
            renderer: params.renderer,
        }
    }

    /// The values of the parameters this reads, in words, for the comment of a snippet, e.g.
    /// `["smoothing on"]`.
    pub fn baked(self, p: &Params) -> Vec<String> {
        let on = |b: bool| if b { "on" } else { "off" };
        let mut baked = Vec::new();
        if self.alpha_delta {
            baked.push(format!(
                "alpha = {} rad, delta = {} rad (sin(alpha) = {}, sin(alpha + delta) = {})",
                p.alpha,
                p.delta,
                dreamworks::sin_alpha(p),
                dreamworks::sin_alpha_delta(p)
            ));
        }
        if self.smoothing {
            baked.push(format!("smoothing {}", on(p.smoothing)));
        }
        if self.clamp_alpha2 {
            baked.push(format!("alpha^2 clamp {}", on(p.clamp_alpha2)));
        }
        if self.offset {
            let f = shading_offset::frequency(p);
            baked.push(format!("shading offset s = {} (f = {f})", p.offset));
        }
        baked
    }
}

/// The facts about a technique: what the registry, menus, tooltips, listings and snippet
/// comments show.
#[derive(Clone, Copy, Debug)]
pub struct Info {
    /// The id used on the command line, in files and in saved settings.
    pub id: &'static str,
    /// Other names accepted for it (MoonRay's `shadow_terminator_fix` values among them).
    pub aliases: &'static [&'static str],
    /// A display name.
    pub name: &'static str,
    /// The formula in one line of plain text.
    pub formula: &'static str,
    /// Where it comes from.
    pub citation: &'static str,
    /// The value of MoonRay's `shadow_terminator_fix` that selects it, if any.
    pub moonray: Option<&'static str>,
    /// A sentence for its tooltip on what to notice, if any.
    pub lesson: Option<&'static str>,
    /// Which shared parameters it reads.
    pub uses: Uses,
    /// Whether it culls light below the geometric horizon (every technique but `none`): when no
    /// horizon can be judged (a degenerate Ng or ωi) such a technique gives 0, the others 1.
    pub culls: bool,
    /// Its line colour in plots and legends, sRGB.
    pub colour: [u8; 3],
    /// The shared parameters its paper introduces, with the words their controls show (α and
    /// δ are DreamWorks', the smoothing Chiang's, the α² clamp Conty Estevez's, s the shading
    /// offset's). Every parameter is introduced by exactly one technique.
    pub introduces: &'static [OptionText],
}

/// One of the shared parameters of [`Params`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Setting {
    /// α, the softening width at x = 0.
    Alpha,
    /// δ, the growth of the width toward x = π/2.
    Delta,
    /// Chiang's published smoothing.
    Smoothing,
    /// Conty Estevez's clamp of α².
    ClampAlpha2,
    /// The shading offset s.
    Offset,
}

impl Setting {
    /// Every shared parameter, in the order the controls show them.
    pub const ALL: [Setting; 5] = [
        Setting::Alpha,
        Setting::Delta,
        Setting::Smoothing,
        Setting::ClampAlpha2,
        Setting::Offset,
    ];

    /// Whether a technique that reads `uses` reads this parameter.
    pub fn read_by(self, uses: Uses) -> bool {
        match self {
            Setting::Alpha | Setting::Delta => uses.alpha_delta,
            Setting::Smoothing => uses.smoothing,
            Setting::ClampAlpha2 => uses.clamp_alpha2,
            Setting::Offset => uses.offset,
        }
    }
}

/// A shared parameter's control as the technique that introduces it words it.
#[derive(Clone, Copy, Debug)]
pub struct OptionText {
    /// The parameter.
    pub setting: Setting,
    /// The control's label, e.g. "Chiang smoothing".
    pub label: &'static str,
    /// Its hover text: what it does, in the paper's terms.
    pub help: &'static str,
}

/// Everything specific to one technique. Implemented by a unit struct in each file of this
/// folder; the registry ([`crate::Technique::spec`]) hands out `&'static dyn Spec`.
pub trait Spec: Sync {
    /// The technique's facts.
    fn info(&self) -> &'static Info;

    /// G from the shared cosines: the one formula of the planar and vector forms.
    fn g(&self, c: Cosines, p: &Params) -> f32;

    /// G for many configurations at once, into `out` (as long as `c`): the same values as
    /// [`Spec::g`], with whatever depends on the parameters alone computed once.
    fn g_many(&self, c: &[Cosines], p: &Params, out: &mut [f32]) {
        for (o, &c) in out.iter_mut().zip(c) {
            *o = self.g(c, p);
        }
    }

    /// Whether G reads a smooth (interpolated) normal beside Ng; then [`Spec::g_smooth`] is
    /// its vector form on a tessellated surface.
    fn reads_smooth_normal(&self) -> bool {
        false
    }

    /// G given the cosines measured from the geometric normal (`from_ng`) and from the smooth
    /// normal (`from_smooth`). Only a technique that [`Spec::reads_smooth_normal`] reads the
    /// second.
    fn g_smooth(&self, from_ng: Cosines, _from_smooth: Cosines, p: &Params) -> f32 {
        self.g(from_ng, p)
    }

    /// A targeted technique's band at a column: the largest cos(x + y) = Ng·ωi at which it may
    /// change anything against `harsh` (G = V at and above it). `None` for a technique that
    /// declares no band, whose reach can then only be measured.
    fn band(&self, _cos_x: f32, _p: &Params) -> Option<f32> {
        None
    }

    /// The per-column factor k the grid kernel hoists out of its inner loop (see
    /// [`Columns`]); 1 when nothing beyond cos x and sin x varies per column.
    fn column(&self, _cos_x: f32, _sin_x: f32, _p: &Params) -> f32 {
        1.0
    }

    /// The grid's inner loop over one row: G at every column, `cols.k` holding
    /// [`Spec::column`]'s factor.
    fn fill_row(&self, out: &mut [f32], cols: &Columns, row: Row, p: &Params);

    /// The snippet body with the parameters baked in, step for step as [`Spec::g`] evaluates
    /// it from unit vectors.
    fn body(&self, p: &Params) -> Body;

    /// Extra lines for the snippet's comment, if the caller must know something to use it.
    fn snippet_notes(&self) -> &'static [&'static str] {
        &[]
    }

    /// What the technique does at a point of the square, in a few words (the Figure 2 panel's
    /// "why"): e.g. "below the geometric horizon: culled".
    fn why(&self, at: Point, c: Cosines, p: &Params) -> String;
}

/// The reason every culling technique gives below the geometric horizon.
pub(crate) const CULLED: &str = "below the geometric horizon: culled";
