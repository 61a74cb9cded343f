//! A light at a point — a file's `KHR_lights_punctual` point or spot light — as Cycles lights
//! with it: ωi toward the light's position from each shaded point, the inverse-square falloff,
//! and a spot's smoothstep at the edge of its cone (Blender 4.5's Cycles,
//! `kernel/light/spot.h`: `smoothstep((cos θ − cos(angle / 2)) · spot_smooth)`,
//! `spot_smooth = 1 / ((1 − cos(angle / 2)) · blend)`; `scene/light.cpp`). Blender's glTF
//! importer makes a spot of `angle = 2 · outerConeAngle` and `blend = 1 − inner / outer`.
//!
//! The light's intensity and colour are not here: they multiply the whole image (the view's
//! tint, see [`super::stage::Stage::tint`]).

use glam::Vec3;

/// A point light, with a spot's cone where it has one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lamp {
    /// Where it is, in the world.
    pub position: Vec3,
    /// Its cone, for a spot light.
    pub spot: Option<Cone>,
}

/// A spot light's cone, as Cycles reads it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cone {
    /// The unit direction it shines along (the node's −z).
    pub axis: Vec3,
    /// cos(angle / 2), the outer cone's half angle.
    pub cos_half: f32,
    /// `1 / ((1 − cos_half) · blend)`: how fast the edge rises to full (infinite for a hard
    /// edge, blend 0).
    pub smooth: f32,
}

impl Cone {
    /// The cone of a glTF spot with `outer` and `inner` cone angles (radians), as Blender's
    /// importer and Cycles make it.
    pub fn from_gltf(axis: Vec3, outer: f32, inner: f32) -> Self {
        let angle = 2.0 * outer;
        let blend = 1.0 - inner / outer;
        let cos_half = (angle * 0.5).cos();
        Self {
            axis,
            cos_half,
            smooth: 1.0 / ((1.0 - cos_half) * blend),
        }
    }

    /// The cone's factor at unit direction `from_light` (from the light toward the point):
    /// Cycles' `smoothstepf` of `(cos θ − cos_half) · smooth`.
    pub fn attenuation(&self, from_light: Vec3) -> f32 {
        let f = (from_light.dot(self.axis) - self.cos_half) * self.smooth;
        if f.is_nan() || f <= 0.0 {
            0.0
        } else if f >= 1.0 {
            1.0
        } else {
            let ff = f * f;
            3.0 * ff - 2.0 * ff * f
        }
    }
}

/// The light as seen from one shaded point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Toward {
    /// ωi: unit, toward the light.
    pub wi: Vec3,
    /// How far the light is: a shadow ray stops there.
    pub distance: f32,
    /// 1 / d², times the cone's factor for a spot.
    pub falloff: f32,
}

impl Lamp {
    /// The light from point `p`, or `None` at the light itself (no direction).
    pub fn toward(&self, p: Vec3) -> Option<Toward> {
        let d = self.position - p;
        let distance = d.length();
        let wi = d.try_normalize()?;
        let cone = self.spot.map_or(1.0, |c| c.attenuation(-wi));
        Some(Toward {
            wi,
            distance,
            falloff: cone / (distance * distance),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_light_falls_off_as_the_inverse_square() {
        let lamp = Lamp {
            position: Vec3::new(0.0, 3.0, 0.0),
            spot: None,
        };
        let t = lamp.toward(Vec3::new(0.0, 1.0, 0.0)).unwrap();
        assert!((t.wi - Vec3::Y).length() < 1e-7);
        assert_eq!(t.distance, 2.0);
        assert_eq!(t.falloff, 0.25);
        assert_eq!(lamp.toward(lamp.position), None);
    }

    #[test]
    fn a_spot_is_full_inside_its_inner_cone_dark_outside_and_smooth_between() {
        // Outer 40°, inner 20°: full within 20°, dark past 40°.
        let (outer, inner) = (40f32.to_radians(), 20f32.to_radians());
        let cone = Cone::from_gltf(-Vec3::Y, outer, inner);
        let at = |deg: f32| {
            let r = deg.to_radians();
            cone.attenuation(Vec3::new(r.sin(), -r.cos(), 0.0))
        };
        assert_eq!(at(0.0), 1.0);
        assert_eq!(at(45.0), 0.0);
        assert_eq!(at(90.0), 0.0);
        // Cycles' blend is in cos θ over 1 − cos(outer): at cos θ = cos outer + blend·(1 −
        // cos outer) it reaches 1; halfway there, smoothstep(1/2) = 1/2.
        let blend = 1.0 - inner / outer;
        let full = (outer.cos() + blend * (1.0 - outer.cos()))
            .acos()
            .to_degrees();
        assert!((at(full - 0.01) - 1.0).abs() < 1e-3, "{}", at(full - 0.01));
        let half = (outer.cos() + 0.5 * blend * (1.0 - outer.cos()))
            .acos()
            .to_degrees();
        assert!((at(half) - 0.5).abs() < 1e-4, "{}", at(half));
        let mut last = 1.0;
        for deg in 0..=90 {
            let a = at(deg as f32);
            assert!((0.0..=1.0).contains(&a) && a <= last, "{deg}: {a}");
            last = a;
        }
        // A hard edge (inner = outer) is 1 inside, 0 outside, never NaN.
        let hard = Cone::from_gltf(-Vec3::Y, outer, outer);
        assert_eq!(hard.attenuation(-Vec3::Y), 1.0);
        assert_eq!(hard.attenuation(Vec3::X), 0.0);
        let edge = Vec3::new(outer.sin(), -outer.cos(), 0.0);
        assert!(hard.attenuation(edge).is_finite());
    }
}
