//! Renderer profiles: each technique exactly as a production renderer ships it — its
//! constants, guards, absolute values, early returns and hemisphere tests — beside the paper's
//! planar framework, which stays the default. A TD porting or checking a fix compares the
//! renderer's numbers with the framework's here.
//!
//! Profiles read the three unit vectors' dot products ([`Dots`]), so one profile serves the
//! heatmaps (coplanar vectors from a point (x, y)), the sphere, the mesh and `eval` (vectors a
//! renderer dumped).

pub mod cycles;
pub mod mitsuba;
pub mod moonray;
pub mod pipeline;

pub use crate::dots::Dots;
pub use crate::profile::Renderer;
pub use pipeline::{MapDecode, MapStrength, Pipeline, ReferenceNormal, ShadowStart, TangentFrame};

use crate::ir::Body;
use crate::params::Params;
use crate::technique::Technique;
use crate::techniques::Uses;
use crate::{Error, Result};

impl Renderer {
    /// The techniques the renderer ships, in the order of the tool's panels.
    pub fn ships(self) -> &'static [Technique] {
        match self {
            Renderer::Paper => &Technique::ALL,
            Renderer::MoonRay | Renderer::MoonRayScalar => &[
                Technique::None,
                Technique::Estevez,
                Technique::Chiang,
                Technique::DreamWorks,
                Technique::Sine,
            ],
            Renderer::Cycles => &[
                Technique::Harsh,
                Technique::Estevez,
                Technique::Chiang,
                Technique::ShadingOffset,
            ],
            Renderer::Mitsuba => &[Technique::Harsh, Technique::Estevez],
        }
    }

    /// Whether G of `t` comes from this renderer's own code: a renderer other than the paper
    /// that ships `t`. (A technique a renderer does not ship keeps the paper's formula; the
    /// command line refuses it with [`Renderer::check`].)
    pub fn ships_own(self, t: Technique) -> bool {
        self != Renderer::Paper && self.ships().contains(&t)
    }

    /// Which shared parameters G of `t` reads under this profile: the technique's own
    /// [`Uses`] where the paper's formula applies, and where the renderer's own code does, only
    /// what that code reads: Cycles' shading offset takes s from the command line or the
    /// window; every other shipped term has its constants built in.
    pub fn uses(self, t: Technique) -> Uses {
        if !self.ships_own(t) {
            return t.uses();
        }
        match (self, t) {
            (Renderer::Cycles, Technique::ShadingOffset) => Uses {
                offset: true,
                ..Uses::NOTHING
            },
            _ => Uses::NOTHING,
        }
    }

    /// Whether the profile shows `t` among its panels and in "all": every technique under the
    /// paper, what it ships under a renderer.
    pub fn shows(self, t: Technique) -> bool {
        self == Renderer::Paper || self.ships().contains(&t)
    }

    /// What the renderer calls each technique it ships, e.g. "shadow_terminator_fix = Custom".
    pub fn calls(self, t: Technique) -> Option<&'static str> {
        use Technique as T;
        Some(match (self, t) {
            (Renderer::MoonRay | Renderer::MoonRayScalar, T::None) => "shadow_terminator_fix = Off",
            (Renderer::MoonRay | Renderer::MoonRayScalar, T::DreamWorks) => {
                "shadow_terminator_fix = Custom"
            }
            (Renderer::MoonRay | Renderer::MoonRayScalar, T::Sine) => {
                "shadow_terminator_fix = Sine compensation"
            }
            (Renderer::MoonRay | Renderer::MoonRayScalar, T::Estevez) => {
                "shadow_terminator_fix = GGX"
            }
            (Renderer::MoonRay | Renderer::MoonRayScalar, T::Chiang) => {
                "shadow_terminator_fix = Cosine compensation"
            }
            (Renderer::Cycles, T::Harsh) => "bump_shadowing_term, Bump Map Correction off",
            (Renderer::Cycles, T::Estevez) => {
                "bump_shadowing_term, Bump Map Correction on (Blender 4.5 on)"
            }
            (Renderer::Cycles, T::Chiang) => "bump_shadowing_term before Blender 4.5",
            (Renderer::Cycles, T::ShadingOffset) => {
                "Shadow Terminator Shading Offset, Bump Map Correction off"
            }
            (Renderer::Mitsuba, T::Harsh) => "normalmap or bumpmap, use_shadowing_function = false",
            (Renderer::Mitsuba, T::Estevez) => {
                "normalmap or bumpmap, use_shadowing_function = true (the default)"
            }
            _ => return None,
        })
    }

    /// Checks that the renderer ships `t`; the error lists what it does ship, each with the
    /// renderer's name for it.
    pub fn check(self, t: Technique) -> Result<()> {
        if self.ships().contains(&t) {
            return Ok(());
        }
        // Each with the renderer's own name for it, so a TD finds the mode they know.
        let ids: Vec<String> = self
            .ships()
            .iter()
            .map(|&t| match self.calls(t) {
                Some(calls) => format!("{} ({calls})", t.id()),
                None => t.id().to_owned(),
            })
            .collect();
        let mut ships = ids.join(", ");
        let own = match self {
            Renderer::Cycles => Some("Cycles'"),
            Renderer::Mitsuba => Some("Mitsuba's"),
            _ => None,
        };
        if let Some(own) = own
            && t == Technique::EstevezSmooth
        {
            ships += &format!("; {own} own term is estevez here, its Ng being the smooth normal");
        }
        Err(Error::NotShipped {
            technique: t.id(),
            renderer: self.name(),
            ships,
        })
    }

    /// G as the renderer computes it, or `None` where the profile is the paper's own (the
    /// technique's formula) or the renderer does not ship the technique.
    pub fn g(self, t: Technique, d: Dots, p: &Params) -> Option<f32> {
        use Technique as T;
        let k = match self {
            Renderer::Paper => return None,
            Renderer::MoonRay => moonray::ISPC,
            Renderer::MoonRayScalar => moonray::SCALAR,
            Renderer::Cycles => {
                return match t {
                    T::Harsh => Some(cycles::uncorrected(d)),
                    T::Estevez => Some(cycles::bump_shadowing_term(d)),
                    T::Chiang => Some(cycles::legacy_chiang(d)),
                    T::ShadingOffset => Some(cycles::shift_cos_in(d, p.offset)),
                    _ => None,
                };
            }
            Renderer::Mitsuba => {
                return match t {
                    T::Harsh => Some(mitsuba::uncorrected(d)),
                    T::Estevez => Some(mitsuba::shadow_terminator(d)),
                    _ => None,
                };
            }
        };
        match t {
            T::None => Some(1.0),
            T::DreamWorks => Some(moonray::custom(d, k)),
            T::Sine => Some(moonray::sine(d, k)),
            T::Estevez => Some(moonray::ggx(d, k)),
            T::Chiang => Some(moonray::cosine(d, k)),
            _ => None,
        }
    }
}

impl Renderer {
    /// The snippet body of `t` as the renderer ships it, step for step as [`Renderer::g`]
    /// computes it; `None` where [`Renderer::g`] is `None`.
    pub fn body(self, t: Technique, p: &Params) -> Option<Body> {
        match self {
            Renderer::Paper => None,
            Renderer::MoonRay => moonray::body(t, moonray::ISPC),
            Renderer::MoonRayScalar => moonray::body(t, moonray::SCALAR),
            Renderer::Cycles => cycles::body(t, p.offset),
            Renderer::Mitsuba => mitsuba::body(t),
        }
    }

    /// What a snippet of `t` under this renderer says about it, one line each: the function
    /// it mirrors, the renderer's names for the three vectors, its constants and where the fix
    /// applies. Empty for the paper.
    pub fn snippet_notes(self, t: Technique, p: &Params) -> Vec<String> {
        let mut notes = Vec::new();
        let Some(calls) = self.calls(t) else {
            return notes;
        };
        match self {
            Renderer::Paper => {}
            Renderer::MoonRay | Renderer::MoonRayScalar => {
                let (function, k, eps) = if self == Renderer::MoonRay {
                    ("computeShadowTerminatorFix (ISPC)", moonray::ISPC, "1e-6")
                } else {
                    (
                        "BsdfSlice::computeShadowTerminatorFix",
                        moonray::SCALAR,
                        "FLT_EPSILON",
                    )
                };
                notes.push(format!("Mirrors {} ({function}): {calls}.", self.source()));
                notes.push(
                    "MoonRay's names: ng = Ng, ns = N (the lobe's shading normal), wi = wi."
                        .to_owned(),
                );
                match t {
                    Technique::DreamWorks => notes.push(format!(
                        "Constants of this path: width {} at cos x = 0, {} at cos x = 1.",
                        k.width_at_0,
                        moonray::WIDTH_AT_1
                    )),
                    Technique::None => {}
                    _ => notes.push(format!("Guard of this path: sEpsilon = {eps}.")),
                }
                if self == Renderer::MoonRayScalar && t == Technique::DreamWorks {
                    notes.push(
                        "The ISPC path, which renders run, uses 0.14944 (sin 0.15); this C++ path \
                         0.14922: up to 1.3e-3 apart in G."
                            .to_owned(),
                    );
                }
                if self == Renderer::MoonRayScalar && t == Technique::Estevez {
                    notes.push(
                        "The source takes this square root in double (sqrt(1.0 + ...)); here \
                         in float, within an ulp of G."
                            .to_owned(),
                    );
                }
                notes.push(
                    "MoonRay multiplies every lobe that calls it: Lambert (reflection), \
                     Oren-Nayar, flat diffuse, toon, retro-reflection, eye caustic, fabrics, \
                     Cook-Torrance, Ashikhmin-Shirley, Ward."
                        .to_owned(),
                );
            }
            Renderer::Cycles => {
                notes.push(format!("Mirrors {}: {calls}.", self.source()));
                if t == Technique::ShadingOffset {
                    notes.push(format!(
                        "shift_cos_in(dot(N, I), 1 / (1 - 0.5 * {})) with fast_acosf from \
                         src/util/math_fast.h, times bump_shadowing_term's hemisphere test \
                         (Bump Map Correction off).",
                        p.offset
                    ));
                    notes.push(
                        "Cycles' names: ng = sd->N (the smooth interpolated normal), ns = the \
                         closure's N, wi = I."
                            .to_owned(),
                    );
                } else {
                    notes.push(
                        "Cycles' names: ng = sd->N (the smooth interpolated normal), ns = the \
                         closure's N (bumped), wi = I."
                            .to_owned(),
                    );
                    notes.push(
                        "Cycles applies the softening to diffuse closures only; the hemisphere \
                         test to every closure."
                            .to_owned(),
                    );
                }
            }
            Renderer::Mitsuba => {
                notes.push(format!("Mirrors {} (v3.9.1): {calls}.", self.source()));
                notes.push(
                    "Mitsuba's names: ng = the unperturbed shading frame's n (the smooth \
                     interpolated normal), ns = the perturbed frame's n, wi = wo (the light)."
                        .to_owned(),
                );
                notes.push(
                    "The mask cos_theta(wo) * cos_theta(perturbed_wo) > 0 applies to every \
                     nested BSDF; eval_shadow_terminator multiplies it only with \
                     use_shadowing_function."
                        .to_owned(),
                );
            }
        }
        notes
    }
}
