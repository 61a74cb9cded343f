//! The preview's three surfaces on the unit sphere, each giving a geometric normal Ng and a
//! shading normal Ns at a point of the image plane.
//!
//! 1. **Bumps**: Ns from a seeded procedural height field h(P) = Σ sin(f_k d_k·P + φ_k) / f_k,
//!    Ns = normalize(Ng − k ∇ₜh), with k chosen so that the largest ∠(Ns, Ng) over the rendered
//!    samples is exactly the strength.
//! 2. **Tilt**: Ns tilted from Ng by one angle x toward the light, in the plane of Ng and ωi, so
//!    every pixel sits on the line x = const of the heatmap: the framework made visible. (Ns
//!    depends on the light here, so it is formed at shading time.)
//! 3. **Low-poly**: a UV sphere of `segments` × `segments / 2` facets, ray-cast facet by facet:
//!    Ng is the facet normal, Ns the interpolation of the vertex normals, as a renderer does.

use crate::{Error, Result};
use glam::{Vec2, Vec3};
use serde::{Deserialize, Serialize};
use std::f32::consts::PI;
use std::fmt;
use std::str::FromStr;

/// Which surface the preview shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SurfaceKind {
    /// A bump-mapped sphere.
    #[default]
    Bumps,
    /// A sphere whose Ns is tilted by one angle toward the light.
    Tilt,
    /// A coarse tessellated sphere with interpolated normals.
    LowPoly,
}

impl SurfaceKind {
    /// Every surface.
    pub const ALL: [SurfaceKind; 3] = [SurfaceKind::Bumps, SurfaceKind::Tilt, SurfaceKind::LowPoly];

    /// The id on the command line.
    pub fn id(self) -> &'static str {
        match self {
            SurfaceKind::Bumps => "bumps",
            SurfaceKind::Tilt => "tilt",
            SurfaceKind::LowPoly => "lowpoly",
        }
    }

    /// A label for menus.
    pub fn label(self) -> &'static str {
        match self {
            SurfaceKind::Bumps => "Bumps",
            SurfaceKind::Tilt => "Tilt (one x)",
            SurfaceKind::LowPoly => "Low-poly",
        }
    }
}

impl FromStr for SurfaceKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        let key = s.trim().to_ascii_lowercase().replace(['-', '_'], "");
        SurfaceKind::ALL
            .into_iter()
            .find(|k| k.id() == key)
            .ok_or_else(|| Error::UnknownSurface(s.to_owned()))
    }
}

impl fmt::Display for SurfaceKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

/// A surface and its settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Surface {
    /// Which surface.
    pub kind: SurfaceKind,
    /// Degrees: the largest ∠(Ns, Ng) for bumps, the fixed x for tilt (unused by low-poly).
    pub strength: f32,
    /// Facets around the equator for low-poly (the poles get half as many rings).
    pub segments: u32,
    /// Seed of the bump field.
    pub seed: u64,
}

impl Default for Surface {
    fn default() -> Self {
        Self {
            kind: SurfaceKind::Bumps,
            strength: 30.0,
            segments: 12,
            seed: 1,
        }
    }
}

impl Surface {
    /// The largest strength, degrees.
    pub const MAX_STRENGTH: f32 = 89.0;
    /// The range of segments.
    pub const SEGMENTS: std::ops::RangeInclusive<u32> = 3..=256;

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
        Ok(())
    }
}

/// What a surface gives at a point before the bump scale is known: Ng and either the
/// tangential height gradient (bumps) or the final Ns (tilt, low-poly).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Raw {
    Gradient { ng: Vec3, grad_t: Vec3 },
    Normals { ng: Vec3, ns: Vec3 },
}

/// A surface ready to be sampled: the bump waves or the mesh.
pub(crate) enum Sampler {
    Bumps(Vec<Wave>),
    Sphere,
    LowPoly(Mesh),
}

impl Sampler {
    pub(crate) fn new(surface: &Surface) -> Self {
        match surface.kind {
            SurfaceKind::Bumps => Sampler::Bumps(waves(surface.seed)),
            SurfaceKind::Tilt => Sampler::Sphere,
            SurfaceKind::LowPoly => Sampler::LowPoly(Mesh::uv_sphere(surface.segments)),
        }
    }

    /// The surface under image-plane point (u, v) ∈ [−1, 1]², seen along −z; `None` off it.
    pub(crate) fn raw(&self, uv: Vec2) -> Option<Raw> {
        match self {
            Sampler::Bumps(waves) => {
                let ng = sphere_point(uv)?;
                let grad = waves.iter().fold(Vec3::ZERO, |g, w| g + w.gradient(ng));
                Some(Raw::Gradient {
                    ng,
                    grad_t: grad - grad.dot(ng) * ng,
                })
            }
            Sampler::Sphere => sphere_point(uv).map(|ng| Raw::Normals { ng, ns: ng }),
            Sampler::LowPoly(mesh) => mesh.hit(uv),
        }
    }
}

/// The point of the unit sphere's front half under (u, v), which is also its normal.
fn sphere_point(uv: Vec2) -> Option<Vec3> {
    let r2 = uv.length_squared();
    (r2 < 1.0).then(|| Vec3::new(uv.x, uv.y, (1.0 - r2).sqrt()))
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

/// One sine wave of the bump field: sin(f d·P + φ) / f, whose gradient is cos(f d·P + φ) d.
pub(crate) struct Wave {
    dir: Vec3,
    freq: f32,
    phase: f32,
}

impl Wave {
    fn gradient(&self, p: Vec3) -> Vec3 {
        (self.freq * self.dir.dot(p) + self.phase).cos() * self.dir
    }
}

/// splitmix64: a tiny, well-mixed, reproducible generator for the bump field.
fn splitmix(state: &mut u64) -> f32 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 40) as f32 / (1u64 << 24) as f32
}

/// Twelve waves with directions uniform on the sphere and frequencies from 10 to 26.
fn waves(seed: u64) -> Vec<Wave> {
    let mut s = seed;
    (0..12)
        .map(|_| {
            let z = 2.0 * splitmix(&mut s) - 1.0;
            let phi = 2.0 * PI * splitmix(&mut s);
            let r = (1.0 - z * z).max(0.0).sqrt();
            Wave {
                dir: Vec3::new(r * phi.cos(), r * phi.sin(), z),
                freq: 10.0 + 16.0 * splitmix(&mut s),
                phase: 2.0 * PI * splitmix(&mut s),
            }
        })
        .collect()
}

/// A triangle of the low-poly sphere: vertices, vertex normals and the facet normal.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Triangle {
    p: [Vec3; 3],
    n: [Vec3; 3],
    face: Vec3,
}

/// The front-facing triangles of a UV sphere, binned over the image plane for ray casting.
pub(crate) struct Mesh {
    tris: Vec<Triangle>,
    bins: Vec<Vec<u32>>,
}

const BINS: usize = 64;

fn bin_of(v: f32) -> usize {
    (((v + 1.0) * 0.5 * BINS as f32) as isize).clamp(0, BINS as isize - 1) as usize
}

impl Mesh {
    /// A UV sphere with `segments` facets around and `segments / 2` (at least 2) rings.
    pub(crate) fn uv_sphere(segments: u32) -> Self {
        let lon = segments.max(3) as usize;
        let lat = (segments / 2).max(2) as usize;
        let vertex = |i: usize, j: usize| {
            let theta = PI * j as f32 / lat as f32;
            let phi = 2.0 * PI * i as f32 / lon as f32;
            Vec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            )
        };
        let mut tris = Vec::new();
        for j in 0..lat {
            for i in 0..lon {
                let (a, b) = (vertex(i, j), vertex(i + 1, j));
                let (c, d) = (vertex(i, j + 1), vertex(i + 1, j + 1));
                for p in [[a, c, b], [b, c, d]] {
                    let cross = (p[1] - p[0]).cross(p[2] - p[0]);
                    if cross.length() < 1e-9 {
                        continue; // the collapsed half of a polar quad
                    }
                    let centroid = (p[0] + p[1] + p[2]) / 3.0;
                    let face = if cross.dot(centroid) < 0.0 {
                        -cross
                    } else {
                        cross
                    }
                    .normalize();
                    if face.z > 0.0 {
                        tris.push(Triangle { p, n: p, face });
                    }
                }
            }
        }
        let mut bins = vec![Vec::new(); BINS * BINS];
        for (k, t) in tris.iter().enumerate() {
            let (lo, hi) =
                t.p.iter()
                    .fold((Vec2::splat(1.0), Vec2::splat(-1.0)), |(lo, hi), p| {
                        (lo.min(p.truncate()), hi.max(p.truncate()))
                    });
            for by in bin_of(lo.y)..=bin_of(hi.y) {
                for bx in bin_of(lo.x)..=bin_of(hi.x) {
                    bins[by * BINS + bx].push(k as u32);
                }
            }
        }
        Self { tris, bins }
    }

    /// The facet under (u, v). The mesh is convex, so exactly one front-facing facet covers each
    /// point of its silhouette and no depth test is needed.
    fn hit(&self, uv: Vec2) -> Option<Raw> {
        for &k in &self.bins[bin_of(uv.y) * BINS + bin_of(uv.x)] {
            let t = &self.tris[k as usize];
            let [a, b, c] = t.p.map(|p| p.truncate());
            let det = (b - a).perp_dot(c - a);
            if det.abs() < 1e-12 {
                continue;
            }
            let w1 = (uv - a).perp_dot(c - a) / det;
            let w2 = (b - a).perp_dot(uv - a) / det;
            let w0 = 1.0 - w1 - w2;
            let eps = -1e-6;
            if w0 >= eps && w1 >= eps && w2 >= eps {
                let ns = (w0 * t.n[0] + w1 * t.n[1] + w2 * t.n[2]).normalize();
                return Some(Raw::Normals { ng: t.face, ns });
            }
        }
        None
    }

    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.tris.len()
    }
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

    #[test]
    fn low_poly_facets_cover_the_disc_without_gaps() {
        let mesh = Mesh::uv_sphere(8);
        assert!(mesh.len() > 8);
        let mut misses_inside = 0;
        for j in 0..200 {
            for i in 0..200 {
                let uv = Vec2::new(i as f32 / 100.0 - 0.995, j as f32 / 100.0 - 0.995);
                // Inside the inscribed polygon's silhouette (radius cos(π/8) at worst) we must hit.
                if uv.length() < 0.9 && mesh.hit(uv).is_none() {
                    misses_inside += 1;
                }
                if uv.length() > 1.0 {
                    assert!(mesh.hit(uv).is_none(), "hit outside the sphere at {uv}");
                }
            }
        }
        assert_eq!(misses_inside, 0);
    }

    #[test]
    fn bump_waves_are_reproducible() {
        let a = waves(7);
        let b = waves(7);
        let c = waves(8);
        assert!(
            a.iter()
                .zip(&b)
                .all(|(x, y)| x.dir == y.dir && x.freq == y.freq)
        );
        assert!(a.iter().zip(&c).any(|(x, y)| x.dir != y.dir));
    }
}
