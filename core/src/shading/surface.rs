//! The preview's surfaces, each giving a geometric normal Ng and a shading normal Ns at a point
//! of the image plane.
//!
//! 1. **Bumps**: the unit sphere with a bump map: the seeded procedural field of
//!    [`super::bump_field`] (Ns = normalize(Ng − k ∇ₜh), with k chosen so that the largest
//!    ∠(Ns, Ng) over the rendered samples is exactly the strength), or the user's map.
//! 2. **Plane**: a flat square tile seen at [`super::tangent_frame::PLANE_TILT`] from the camera, the classic test card
//!    for a normal map, with the same bumps or map.
//! 3. **Tilt**: Ns tilted from Ng by one angle x toward the light, in the plane of Ng and ωi, so
//!    every pixel sits on the line x = const of the heatmap: the framework made visible. (Ns
//!    depends on the light here, so it is formed at shading time.)
//! 4. **Low-poly**: a UV sphere of `segments` × `segments / 2` facets, ray-cast facet by facet:
//!    Ng is the facet normal, Ns the interpolation of the vertex normals, as a renderer does
//!    ([`super::low_poly`]).
//!
//! A map is read in the surface's tangent frame ([`super::tangent_frame`]).

use super::bump_field::BumpField;
use super::low_poly::Mesh;
use super::normal_map::{MapKind, NormalMap};
use super::raw::Raw;
use super::tangent_frame::{Base, Plane, sphere_point};
use crate::{Error, Result};
use glam::{Vec2, Vec3};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;
use std::sync::Arc;

/// Which surface the preview shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SurfaceKind {
    /// A bump-mapped sphere.
    #[default]
    Bumps,
    /// A bump-mapped flat tile seen at an angle.
    Plane,
    /// A sphere whose Ns is tilted by one angle toward the light.
    Tilt,
    /// A coarse tessellated sphere with interpolated normals.
    LowPoly,
}

impl SurfaceKind {
    /// Every surface.
    pub const ALL: [SurfaceKind; 4] = [
        SurfaceKind::Bumps,
        SurfaceKind::Plane,
        SurfaceKind::Tilt,
        SurfaceKind::LowPoly,
    ];

    /// The id on the command line.
    pub fn id(self) -> &'static str {
        match self {
            SurfaceKind::Bumps => "bumps",
            SurfaceKind::Plane => "plane",
            SurfaceKind::Tilt => "tilt",
            SurfaceKind::LowPoly => "lowpoly",
        }
    }

    /// A label for menus.
    pub fn label(self) -> &'static str {
        match self {
            SurfaceKind::Bumps => "Bumps",
            SurfaceKind::Plane => "Plane",
            SurfaceKind::Tilt => "Tilt (one x)",
            SurfaceKind::LowPoly => "Low-poly",
        }
    }

    /// Whether the surface takes a bump field or a map (the sphere and the plane).
    pub fn bumps(self) -> bool {
        matches!(self, SurfaceKind::Bumps | SurfaceKind::Plane)
    }

    /// The ids, for messages: "bumps, plane, tilt, lowpoly".
    pub fn id_list() -> String {
        SurfaceKind::ALL.map(SurfaceKind::id).join(", ")
    }
}

impl FromStr for SurfaceKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        let key = s.trim().to_ascii_lowercase().replace(['-', '_'], "");
        SurfaceKind::ALL
            .into_iter()
            .find(|k| k.id() == key)
            .ok_or_else(|| Error::UnknownSurface {
                given: s.to_owned(),
                expected: SurfaceKind::id_list(),
            })
    }
}

impl fmt::Display for SurfaceKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

/// A loaded map as a surface uses it.
#[derive(Clone, Debug)]
pub struct SurfaceMap {
    /// The texture.
    pub texture: Arc<NormalMap>,
    /// K, the scale of a normal map's tangent-plane part (a height map's lean is the surface's
    /// strength instead).
    pub strength: f32,
    /// Copies across the visible half of the sphere, or across the plane.
    pub tiles: u32,
}

impl SurfaceMap {
    /// The range of the normal-map strength K.
    pub const STRENGTH: std::ops::RangeInclusive<f32> = 0.0..=8.0;
    /// The range of tiles.
    pub const TILES: std::ops::RangeInclusive<u32> = 1..=64;

    /// A map at strength 1, one tile.
    pub fn new(texture: Arc<NormalMap>) -> Self {
        Self {
            texture,
            strength: 1.0,
            tiles: 1,
        }
    }

    /// Checks strength and tiles.
    pub fn validate(&self) -> Result<()> {
        Self::check(self.strength, self.tiles)
    }

    /// Checks a strength and a tile count before any map is loaded.
    pub fn check(strength: f32, tiles: u32) -> Result<()> {
        if !(strength.is_finite() && Self::STRENGTH.contains(&strength)) {
            return Err(Error::OutOfRange {
                name: "map strength",
                value: strength.to_string(),
                allowed: "0 to 8",
            });
        }
        if !Self::TILES.contains(&tiles) {
            return Err(Error::OutOfRange {
                name: "map tiles",
                value: tiles.to_string(),
                allowed: "1 to 64",
            });
        }
        Ok(())
    }

    /// The lean a (see [`super::normal_map`]): K for a normal map, tan(strength) for a height
    /// map.
    pub(crate) fn lean(&self, strength_deg: f32) -> f32 {
        match self.texture.kind {
            MapKind::Normal(_) => self.strength,
            MapKind::Height => strength_deg.to_radians().tan(),
        }
    }
}

impl PartialEq for SurfaceMap {
    /// The same texture (the same load, not equal texels) at the same settings.
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.texture, &other.texture)
            && self.strength == other.strength
            && self.tiles == other.tiles
    }
}

/// A surface and its settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Surface {
    /// Which surface.
    pub kind: SurfaceKind,
    /// Degrees: the largest ∠(Ns, Ng) for bumps and height maps, the fixed x for tilt (unused
    /// by low-poly and normal maps).
    pub strength: f32,
    /// Facets around the equator for low-poly (the poles get half as many rings).
    pub segments: u32,
    /// Seed of the bump field.
    pub seed: u64,
    /// The user's map in place of the procedural bumps (bumps and plane only). Not saved: the
    /// window keeps the file's path and loads it again.
    #[serde(skip)]
    pub map: Option<SurfaceMap>,
}

impl Default for Surface {
    /// The Figure 3 scene's surface: the hammered sphere, leaning up to 50°.
    fn default() -> Self {
        Self {
            kind: SurfaceKind::Bumps,
            strength: Self::DEFAULT_STRENGTH,
            segments: 12,
            seed: 1,
            map: None,
        }
    }
}

impl Surface {
    /// The default strength, degrees: the Figure 3 scene's bumps.
    pub const DEFAULT_STRENGTH: f32 = 40.0;
    /// The largest strength, degrees.
    pub const MAX_STRENGTH: f32 = 89.0;
    /// The range of segments.
    pub const SEGMENTS: std::ops::RangeInclusive<u32> = 3..=256;

    /// The surface in words, as the files' metadata give it, e.g. "bumps, strength 40°, seed 1",
    /// "sphere, normal map bricks.png (2048×2048, gl), strength 1, 2 tiles" (a map replaces the
    /// bumps, so the sphere is named as such) or "plane, bump map …".
    pub fn summary(&self) -> String {
        let kind = match (self.kind, &self.map) {
            (SurfaceKind::Bumps, Some(_)) => "sphere",
            _ => self.kind.id(),
        };
        match (self.kind, &self.map) {
            (SurfaceKind::Bumps | SurfaceKind::Plane, Some(m)) => {
                let t = &m.texture;
                let (what, strength) = match t.kind {
                    MapKind::Normal(y) => (
                        format!("normal map {} ({}×{}, {y})", t.name, t.width, t.height),
                        format!("strength {}", m.strength),
                    ),
                    MapKind::Height => (
                        format!("bump map {} ({}×{})", t.name, t.width, t.height),
                        format!("strength {}°", self.strength),
                    ),
                };
                let tiles = if m.tiles == 1 {
                    "1 tile".to_owned()
                } else {
                    format!("{} tiles", m.tiles)
                };
                format!("{kind}, {what}, {strength}, {tiles}")
            }
            (SurfaceKind::Bumps | SurfaceKind::Plane, None) => {
                format!("{kind}, strength {}°, seed {}", self.strength, self.seed)
            }
            (SurfaceKind::Tilt, _) => format!("{kind}, x {}°", self.strength),
            (SurfaceKind::LowPoly, _) => format!("{kind}, {} segments", self.segments),
        }
    }

    /// Checks strength and segments.
    pub fn validate(&self) -> Result<()> {
        if !(self.strength.is_finite() && (0.0..=Self::MAX_STRENGTH).contains(&self.strength)) {
            return Err(Error::OutOfRange {
                name: "strength",
                value: self.strength.to_string(),
                allowed: "0 to 89 degrees",
            });
        }
        if !Self::SEGMENTS.contains(&self.segments) {
            return Err(Error::OutOfRange {
                name: "segments",
                value: self.segments.to_string(),
                allowed: "3 to 256",
            });
        }
        if let Some(map) = &self.map {
            if !self.kind.bumps() {
                return Err(Error::OptionNotAllowed {
                    option: "map",
                    allowed: "a map only on the bumps or plane surface",
                });
            }
            map.validate()?;
        }
        Ok(())
    }
}

/// A surface ready to be sampled: the bump field, the map or the mesh.
pub(crate) enum Sampler {
    Bumps(Base, BumpField),
    Mapped(Base, Mapped),
    Sphere,
    LowPoly(Mesh),
}

/// A map with its lean and tiles.
pub(crate) struct Mapped {
    texture: Arc<NormalMap>,
    lean: f32,
    tiles: f32,
}

impl Sampler {
    pub(crate) fn new(surface: &Surface) -> Self {
        let base = if surface.kind == SurfaceKind::Plane {
            Base::Plane(Plane::preview())
        } else {
            Base::Sphere
        };
        match (surface.kind, &surface.map) {
            (SurfaceKind::Bumps | SurfaceKind::Plane, Some(map)) => Sampler::Mapped(
                base,
                Mapped {
                    texture: map.texture.clone(),
                    lean: map.lean(surface.strength),
                    tiles: map.tiles as f32,
                },
            ),
            (SurfaceKind::Bumps | SurfaceKind::Plane, None) => {
                Sampler::Bumps(base, BumpField::new(surface.seed))
            }
            (SurfaceKind::Tilt, _) => Sampler::Sphere,
            (SurfaceKind::LowPoly, _) => Sampler::LowPoly(Mesh::uv_sphere(surface.segments)),
        }
    }

    /// The surface under image-plane point (u, v) ∈ [−1, 1]², seen along −z; `None` off it.
    pub(crate) fn raw(&self, uv: Vec2) -> Option<Raw> {
        match self {
            Sampler::Bumps(base, field) => {
                let frame = base.frame(uv, 1.0)?;
                let grad = field.gradient(frame.p);
                let ng = frame.ng;
                Some(Raw::Gradient {
                    ng,
                    grad_t: grad - grad.dot(ng) * ng,
                })
            }
            Sampler::Mapped(base, m) => {
                let f = base.frame(uv, m.tiles)?;
                let n = m.texture.sample(f.st, m.lean);
                let ns = (n.x * f.t + n.y * f.b + n.z * f.ng).normalize();
                Some(Raw::Normals { ng: f.ng, ns })
            }
            Sampler::Sphere => sphere_point(uv).map(|ng| Raw::Normals { ng, ns: ng }),
            Sampler::LowPoly(mesh) => mesh.hit(uv),
        }
    }
}

/// Ns tilted from Ng by x toward ωi, in their plane: cos x Ng + sin x t̂, t̂ the direction of
/// ωi's part tangent to Ng (any tangent when ωi ∥ Ng).
pub fn tilt(ng: Vec3, wi: Vec3, x_rad: f32) -> Vec3 {
    let (sin_x, cos_x) = x_rad.sin_cos();
    tilt_with(ng, wi, sin_x, cos_x)
}

/// [`tilt`] with sin x and cos x given.
#[inline]
pub fn tilt_with(ng: Vec3, wi: Vec3, sin_x: f32, cos_x: f32) -> Vec3 {
    let t = wi - wi.dot(ng) * ng;
    let t = t
        .try_normalize()
        .unwrap_or_else(|| ng.any_orthonormal_vector());
    (cos_x * ng + sin_x * t).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn surfaces_parse() {
        assert_eq!(
            "low-poly".parse::<SurfaceKind>().unwrap(),
            SurfaceKind::LowPoly
        );
        assert_eq!("Tilt".parse::<SurfaceKind>().unwrap(), SurfaceKind::Tilt);
        let err = "cube".parse::<SurfaceKind>().unwrap_err().to_string();
        assert!(err.contains("'cube'") && err.contains("lowpoly"), "{err}");
    }

    #[test]
    fn tilt_has_the_asked_angle_and_leans_toward_the_light() {
        let ng = Vec3::new(0.3, 0.2, 0.9).normalize();
        let wi = Vec3::new(1.0, 0.0, 0.2).normalize();
        let ns = tilt(ng, wi, 0.4);
        assert!((ns.dot(ng).acos() - 0.4).abs() < 1e-4);
        assert!(ns.dot(wi) > ng.dot(wi));
        // In the plane of Ng and ωi.
        assert!(ng.cross(wi).dot(ns).abs() < 1e-5);
    }
}
