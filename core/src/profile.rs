//! Which renderer's numbers an evaluation gives: the paper's framework, the default, or a
//! production renderer's shipped code. This is the profile's identity (its id, name and the
//! sources it mirrors), low enough that [`crate::params::Params`] can hold it; what each
//! profile computes is [`crate::renderer`].

use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Whose numbers a technique gives.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Renderer {
    /// The paper's planar framework (Deshmukh & Green 2020) and the techniques' papers: the
    /// tool's own evaluation.
    #[default]
    Paper,
    /// MoonRay's vectorised (ISPC) path, what renders run.
    #[serde(rename = "moonray")]
    MoonRay,
    /// MoonRay's scalar C++ path.
    #[serde(rename = "moonray-scalar")]
    MoonRayScalar,
    /// Blender Cycles.
    Cycles,
    /// Mitsuba 3's `normalmap` and `bumpmap` BSDFs.
    Mitsuba,
}

impl Renderer {
    /// Every profile, the default first.
    pub const ALL: [Renderer; 5] = [
        Renderer::Paper,
        Renderer::MoonRay,
        Renderer::MoonRayScalar,
        Renderer::Cycles,
        Renderer::Mitsuba,
    ];

    /// The id on the command line and in saved settings.
    pub fn id(self) -> &'static str {
        match self {
            Renderer::Paper => "paper",
            Renderer::MoonRay => "moonray",
            Renderer::MoonRayScalar => "moonray-scalar",
            Renderer::Cycles => "cycles",
            Renderer::Mitsuba => "mitsuba",
        }
    }

    /// A name for menus and captions.
    pub fn name(self) -> &'static str {
        match self {
            Renderer::Paper => "The paper",
            Renderer::MoonRay => "MoonRay (ISPC)",
            Renderer::MoonRayScalar => "MoonRay (C++)",
            Renderer::Cycles => "Blender Cycles",
            Renderer::Mitsuba => "Mitsuba 3",
        }
    }

    /// The source files the profile mirrors.
    pub fn source(self) -> &'static str {
        match self {
            Renderer::Paper => "Deshmukh & Green 2020 and each technique's paper",
            Renderer::MoonRay => "moonray lib/rendering/shading/ispc/bsdf/BsdfSlice.ispc",
            Renderer::MoonRayScalar => "moonray lib/rendering/shading/bsdf/BsdfSlice.cc",
            Renderer::Cycles => "cycles src/kernel/closure/bsdf.h (Blender: intern/cycles/)",
            Renderer::Mitsuba => "mitsuba3 src/bsdfs/normalmap.cpp and normalmap_helpers.h",
        }
    }
}

impl fmt::Display for Renderer {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

impl FromStr for Renderer {
    type Err = Error;

    fn from_str(s: &str) -> Result<Self> {
        let s = s.trim();
        Renderer::ALL
            .into_iter()
            .find(|r| r.id().eq_ignore_ascii_case(s))
            .ok_or_else(|| Error::UnknownChoice {
                name: "renderer",
                value: s.to_owned(),
                allowed: "paper, moonray (the ISPC path), moonray-scalar (the C++ path), cycles or \
                          mitsuba",
            })
    }
}
