//! The smooth surfaces under a bump field or a map, the sphere and the plane, each with its
//! tangent frame and texture coordinates at a point of the image plane.
//!
//! The frame (T, B, Ng) is right-handed, T along the texture's s (image right) and B toward the
//! image's top: on the sphere T points east and B north, with s = (φ/π + ½)·tiles around
//! (φ = atan2(x, z), so the visible half holds `tiles` copies) and t = (θ/π)·tiles down from the
//! north pole; on the plane s and t run across the tile.

use glam::{Vec2, Vec3};
use std::f32::consts::PI;

/// The angle between the plane's normal and the direction to the camera, degrees: the tile
/// recedes, its top edge farther away, as a floor seen from standing height.
pub const PLANE_TILT: f32 = 55.0;
/// Which way the plane's normal leans from straight up in the image, degrees (negative to the
/// left): turned so that the default light grazes it, Ng·ωi ≈ 0.1. That is just above
/// DreamWorks' band for all but the steepest bumps (at the paper's α and δ, d(x) > 0.1 only
/// beyond x ≈ 60°), and where Chiang and Conty Estevez already flatten the detail.
pub const PLANE_TURN: f32 = -15.0;

/// The smooth surface under a bump field or a map.
#[derive(Clone, Copy)]
pub(crate) enum Base {
    Sphere,
    Plane(Plane),
}

/// A point of a smooth surface with its tangent frame and texture coordinates.
pub(crate) struct TangentFrame {
    /// The point.
    pub p: Vec3,
    /// Ng.
    pub ng: Vec3,
    /// The tangent along s (image right).
    pub t: Vec3,
    /// The bitangent toward the image's top, Ng × T.
    pub b: Vec3,
    /// Texture coordinates, `tiles` copies across.
    pub st: Vec2,
}

impl Base {
    /// The surface under (u, v), if any.
    pub(crate) fn frame(self, uv: Vec2, tiles: f32) -> Option<TangentFrame> {
        match self {
            Base::Sphere => {
                let ng = sphere_point(uv)?;
                let phi = ng.x.atan2(ng.z);
                let theta = ng.y.clamp(-1.0, 1.0).acos();
                let t = Vec3::new(phi.cos(), 0.0, -phi.sin());
                Some(TangentFrame {
                    p: ng,
                    ng,
                    t,
                    b: ng.cross(t),
                    st: Vec2::new(phi / PI + 0.5, theta / PI) * tiles,
                })
            }
            Base::Plane(plane) => plane.frame(uv, tiles),
        }
    }
}

/// The square tile [−1, 1]² in its own (s, t), its normal leaning [`PLANE_TILT`] from the
/// camera toward [`PLANE_TURN`] (0 up, negative to the left), so Ng = (sin τ sin q, sin τ cos q,
/// cos τ); T is the image's x axis made tangent, B = Ng × T. Seen along −z, the ray through
/// (u, v) meets it at z = −(Ng.x u + Ng.y v) / Ng.z.
#[derive(Clone, Copy)]
pub(crate) struct Plane {
    ng: Vec3,
    t: Vec3,
    b: Vec3,
}

impl Plane {
    /// The preview's tile: [`PLANE_TILT`] from the camera, turned [`PLANE_TURN`].
    pub(crate) fn preview() -> Self {
        Self::new(PLANE_TILT, PLANE_TURN)
    }

    fn new(tilt_deg: f32, turn_deg: f32) -> Self {
        let (sin_tau, cos_tau) = tilt_deg.to_radians().sin_cos();
        let (sin_q, cos_q) = turn_deg.to_radians().sin_cos();
        let ng = Vec3::new(sin_tau * sin_q, sin_tau * cos_q, cos_tau);
        let t = (Vec3::X - ng.x * ng).normalize();
        Self {
            ng,
            t,
            b: ng.cross(t),
        }
    }

    fn frame(self, uv: Vec2, tiles: f32) -> Option<TangentFrame> {
        let z = -(self.ng.x * uv.x + self.ng.y * uv.y) / self.ng.z;
        let p = uv.extend(z);
        let (s, t) = (p.dot(self.t), p.dot(self.b));
        (s.abs() <= 1.0 && t.abs() <= 1.0).then(|| TangentFrame {
            p,
            ng: self.ng,
            t: self.t,
            b: self.b,
            st: Vec2::new((s + 1.0) * 0.5, (1.0 - t) * 0.5) * tiles,
        })
    }
}

/// The point of the unit sphere's front half under (u, v), which is also its normal.
pub(crate) fn sphere_point(uv: Vec2) -> Option<Vec3> {
    let r2 = uv.length_squared();
    (r2 < 1.0).then(|| Vec3::new(uv.x, uv.y, (1.0 - r2).sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tangent_frames_are_right_handed_and_orthonormal() {
        for base in [Base::Sphere, Base::Plane(Plane::preview())] {
            for uv in [
                Vec2::new(0.1, 0.2),
                Vec2::new(-0.6, 0.1),
                Vec2::new(0.4, -0.3),
            ] {
                let f = base.frame(uv, 1.0).expect("on the surface");
                assert!((f.t.cross(f.b) - f.ng).length() < 1e-5);
                assert!(f.t.dot(f.ng).abs() < 1e-5 && f.b.dot(f.t).abs() < 1e-5);
                assert!((f.t.length() - 1.0).abs() < 1e-5 && (f.b.length() - 1.0).abs() < 1e-5);
                // B points toward the image's top, T to its right.
                assert!(f.b.y > 0.0 && f.t.x > 0.0);
            }
        }
    }

    #[test]
    fn texture_coordinates_run_right_and_down() {
        let f = |uv: Vec2| Base::Sphere.frame(uv, 1.0).unwrap().st;
        assert!((f(Vec2::ZERO) - Vec2::splat(0.5)).length() < 1e-6);
        assert!(f(Vec2::new(0.5, 0.0)).x > 0.5 && f(Vec2::new(0.0, 0.5)).y < 0.5);
        let plane = Plane::preview();
        let g = |uv: Vec2| Base::Plane(plane).frame(uv, 2.0).unwrap().st;
        assert!((g(Vec2::ZERO) - Vec2::splat(1.0)).length() < 1e-6);
        // The images of the tile's corners (s, t) = (±1, ±1) are its texture's corners.
        let image_of = |s: f32, t: f32| (s * plane.t + t * plane.b).truncate() * 0.999;
        assert!((g(image_of(1.0, 1.0)) - Vec2::new(2.0, 0.0)).length() < 0.01);
        assert!((g(image_of(-1.0, -1.0)) - Vec2::new(0.0, 2.0)).length() < 0.01);
        let past_the_top = image_of(0.0, 1.1);
        assert!(Base::Plane(plane).frame(past_the_top, 1.0).is_none());
        // The default light grazes the tile.
        let grazing = plane.ng.dot(crate::shading::Light::default().direction());
        assert!((0.05..0.15).contains(&grazing), "Ng·ωi = {grazing}");
    }
}
