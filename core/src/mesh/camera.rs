//! The orbit camera: a pinhole camera circling the mesh's bounding sphere, azimuth about the
//! vertical (+y) axis and elevation above the horizontal plane, always looking at the centre
//! and framed so the whole sphere fits.
//!
//! At azimuth 0 and elevation 0 the camera sits on +z looking down −z, y up: the sphere
//! preview's camera space. The light is given in camera space (as on the sphere, see
//! [`crate::Light`]), so orbiting keeps the same light on what the camera sees and the
//! terminator stays in view.
//!
//! A file's own camera ([`Camera::from_node`]) is placed by its node instead, and may be
//! orthographic: glTF 2.0 §3.10 (cameras look down their local −z with +y up).

use crate::{Error, Result};
use glam::{Mat4, Vec2, Vec3};
use serde::{Deserialize, Serialize};
use std::str::FromStr;

/// The vertical field of view, degrees.
pub const FOV_Y: f32 = 30.0;
/// The largest elevation, degrees: at ±90 the view's up vector would be undefined.
pub const MAX_ELEVATION: f32 = 89.0;

/// Where the camera is, around the mesh.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Orbit {
    /// Degrees about the vertical axis: 0 on +z, +90 on +x.
    pub azimuth: f32,
    /// Degrees above the horizontal plane.
    pub elevation: f32,
}

impl Default for Orbit {
    /// A little above the mesh, slightly to its right.
    fn default() -> Self {
        Self {
            azimuth: 20.0,
            elevation: 20.0,
        }
    }
}

impl Orbit {
    /// Checks both angles: azimuth in [−180, 180], elevation in [−89, 89], both finite.
    pub fn validate(&self) -> Result<()> {
        let ok = self.azimuth.is_finite()
            && self.elevation.is_finite()
            && (-180.0..=180.0).contains(&self.azimuth)
            && (-MAX_ELEVATION..=MAX_ELEVATION).contains(&self.elevation);
        if ok {
            Ok(())
        } else {
            Err(Error::OutOfRange {
                name: "camera",
                value: format!("{},{}", self.azimuth, self.elevation),
                allowed: "AZ,EL in degrees, azimuth -180 to 180 and elevation -89 to 89",
            })
        }
    }

    /// The orbit turned by a drag: `delta` degrees of azimuth and elevation, the azimuth
    /// wrapped into [−180, 180] and the elevation held within ±[`MAX_ELEVATION`].
    pub fn dragged(self, delta: Vec2) -> Self {
        let az = (self.azimuth + delta.x + 180.0).rem_euclid(360.0) - 180.0;
        Self {
            azimuth: az,
            elevation: (self.elevation + delta.y).clamp(-MAX_ELEVATION, MAX_ELEVATION),
        }
    }
}

impl FromStr for Orbit {
    type Err = Error;

    /// Parses `AZ,EL` in degrees.
    fn from_str(s: &str) -> Result<Self> {
        let bad = || Error::OutOfRange {
            name: "camera",
            value: s.to_owned(),
            allowed: "AZ,EL in degrees, azimuth -180 to 180 and elevation -89 to 89",
        };
        let (az, el) = s.split_once(',').ok_or_else(bad)?;
        let orbit = Orbit {
            azimuth: az.trim().parse().map_err(|_| bad())?,
            elevation: el.trim().parse().map_err(|_| bad())?,
        };
        orbit.validate().map_err(|_| bad())?;
        Ok(orbit)
    }
}

/// How a camera maps the square image onto rays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// A pinhole: rays leave the eye, the image's height spanning `2 · atan(tan_half)`.
    Perspective {
        /// tan(vertical field of view / 2).
        tan_half: f32,
    },
    /// Parallel rays along −back from the image plane through the eye, the image's side
    /// spanning `2 · half` world units.
    Orthographic {
        /// Half the image's side in world units.
        half: f32,
    },
}

/// A camera: a pinhole placed by an [`Orbit`] around a bounding sphere, or a file's own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The eye (an orthographic camera's image centre).
    pub eye: Vec3,
    /// Camera space's +x in the world: image right.
    pub right: Vec3,
    /// Camera space's +y: image up.
    pub up: Vec3,
    /// Camera space's +z: from the target toward the eye.
    pub back: Vec3,
    /// How the image maps to rays.
    pub projection: Projection,
}

impl Camera {
    /// The camera at `orbit` around the sphere (`centre`, `radius`), far enough that the
    /// sphere fills 90 % of the frame's height.
    pub fn framing(orbit: Orbit, centre: Vec3, radius: f32) -> Self {
        let (sa, ca) = orbit.azimuth.to_radians().sin_cos();
        let (se, ce) = orbit.elevation.to_radians().sin_cos();
        let back = Vec3::new(sa * ce, se, ca * ce);
        let right = Vec3::Y.cross(back).normalize();
        let up = back.cross(right);
        let radius = radius.max(f32::MIN_POSITIVE);
        // The sphere's silhouette subtends asin(r / d); fill 90 % of the half angle.
        let half = (0.9 * FOV_Y.to_radians() / 2.0).sin();
        let distance = radius / half;
        Self {
            eye: centre + back * distance,
            right,
            up,
            back,
            projection: Projection::Perspective {
                tan_half: (FOV_Y.to_radians() / 2.0).tan(),
            },
        }
    }

    /// The camera a glTF node places (§3.10.1: it looks down its local −z, +y up), from the
    /// node's world matrix. The basis is made orthonormal (a scaled or sheared node keeps its
    /// eye and view direction, as Blender's importer does); `None` where the matrix has no
    /// view direction or its position is not finite.
    pub fn from_node(world: Mat4, projection: Projection) -> Option<Self> {
        let eye = world.w_axis.truncate();
        let back = world.z_axis.truncate().try_normalize()?;
        let up_hint = world.y_axis.truncate();
        let right = up_hint.cross(back).try_normalize()?;
        let up = back.cross(right);
        eye.is_finite().then_some(Self {
            eye,
            right,
            up,
            back,
            projection,
        })
    }

    /// The ray through image point (px, py) of a `size`-pixel square image (pixels, y
    /// down): its origin and unit direction.
    pub fn ray(&self, px: f32, py: f32, size: u32) -> (Vec3, Vec3) {
        let s = size as f32;
        let x = px / s * 2.0 - 1.0;
        let y = 1.0 - py / s * 2.0;
        match self.projection {
            Projection::Perspective { tan_half } => {
                let d = self.right * (x * tan_half) + self.up * (y * tan_half) - self.back;
                (self.eye, d.normalize())
            }
            Projection::Orthographic { half } => (
                self.eye + self.right * (x * half) + self.up * (y * half),
                -self.back,
            ),
        }
    }

    /// Whether every camera ray leaves the one eye (what screen-space binning rests on).
    pub fn is_pinhole(&self) -> bool {
        matches!(self.projection, Projection::Perspective { .. })
    }

    /// A camera-space direction in the world.
    pub fn to_world(&self, v: Vec3) -> Vec3 {
        self.right * v.x + self.up * v.y + self.back * v.z
    }

    /// A world direction in camera space: [`Self::to_world`]'s inverse (the basis is
    /// orthonormal).
    pub fn to_camera(&self, v: Vec3) -> Vec3 {
        Vec3::new(v.dot(self.right), v.dot(self.up), v.dot(self.back))
    }

    /// The image point (pixels, y down) a world point projects to, if in front of the eye
    /// (an orthographic camera's: in front of its image plane).
    pub fn project(&self, p: Vec3, size: u32) -> Option<Vec2> {
        let d = p - self.eye;
        let z = -d.dot(self.back);
        if z <= 0.0 {
            return None;
        }
        let scale = match self.projection {
            Projection::Perspective { tan_half } => z * tan_half,
            Projection::Orthographic { half } => half,
        };
        let s = size as f32;
        let x = d.dot(self.right) / scale;
        let y = d.dot(self.up) / scale;
        Some(Vec2::new((x + 1.0) / 2.0 * s, (1.0 - y) / 2.0 * s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_basis_is_the_sphere_previews_camera_space() {
        let c = Camera::framing(
            Orbit {
                azimuth: 0.0,
                elevation: 0.0,
            },
            Vec3::ZERO,
            1.0,
        );
        assert!((c.right - Vec3::X).length() < 1e-6);
        assert!((c.up - Vec3::Y).length() < 1e-6);
        assert!((c.back - Vec3::Z).length() < 1e-6);
        // The centre of the image looks at the target.
        let (_, d) = c.ray(32.0, 32.0, 64);
        assert!((d - -Vec3::Z).length() < 1e-6);
        // The sphere's top edge is at 5 % below the frame's top.
        let top = c.project(Vec3::new(0.0, 1.0, 0.0), 100).unwrap();
        assert!(top.y > 3.0 && top.y < 9.0, "{top}");
    }

    #[test]
    fn projection_inverts_the_ray_and_the_basis_is_orthonormal() {
        for (az, el) in [(20.0, 20.0), (-170.0, -80.0), (90.0, 89.0), (45.0, -30.0)] {
            let c = Camera::framing(
                Orbit {
                    azimuth: az,
                    elevation: el,
                },
                Vec3::new(1.0, 2.0, 3.0),
                2.5,
            );
            for v in [c.right, c.up, c.back] {
                assert!((v.length() - 1.0).abs() < 1e-5);
            }
            assert!(c.right.dot(c.up).abs() < 1e-5 && c.up.dot(c.back).abs() < 1e-5);
            assert!(
                (c.right.cross(c.up) - c.back).length() < 1e-5,
                "right-handed"
            );
            let (o, d) = c.ray(10.5, 70.25, 128);
            let p = o + d * 7.0;
            let back = c.project(p, 128).unwrap();
            assert!((back - Vec2::new(10.5, 70.25)).length() < 1e-2, "{back}");
        }
    }

    #[test]
    fn a_node_places_the_camera_and_orthographic_rays_are_parallel() {
        // A node at (1, 2, 3) turned 90° about +y: it looks down −x, as glTF's §3.10.1 puts it.
        let world = Mat4::from_rotation_translation(
            glam::Quat::from_rotation_y(std::f32::consts::FRAC_PI_2),
            Vec3::new(1.0, 2.0, 3.0),
        );
        let tan_half = 0.25f32;
        let c = Camera::from_node(world, Projection::Perspective { tan_half }).unwrap();
        assert!((c.eye - Vec3::new(1.0, 2.0, 3.0)).length() < 1e-6);
        assert!((c.back - Vec3::X).length() < 1e-6 && (c.up - Vec3::Y).length() < 1e-6);
        let (o, d) = c.ray(64.0, 64.0, 128);
        assert_eq!(o, c.eye);
        assert!((d + Vec3::X).length() < 1e-6);
        // The top edge's ray leans up by the half angle.
        let (_, top) = c.ray(64.0, 0.0, 128);
        assert!((top.y / -top.x - tan_half).abs() < 1e-6, "{top}");
        let o = Camera::from_node(world, Projection::Orthographic { half: 2.0 }).unwrap();
        let (o0, d0) = o.ray(0.0, 0.0, 100);
        let (o1, d1) = o.ray(100.0, 100.0, 100);
        assert_eq!(d0, d1);
        assert!(
            (o0 - (o.eye + o.up * 2.0 - o.right * 2.0)).length() < 1e-5,
            "{o0}"
        );
        assert!(
            (o1 - (o.eye - o.up * 2.0 + o.right * 2.0)).length() < 1e-5,
            "{o1}"
        );
        let back = o.project(o0 + d0 * 5.0, 100).unwrap();
        assert!(back.length() < 1e-4, "{back}");
        // No view direction: no camera.
        assert!(Camera::from_node(Mat4::ZERO, Projection::Orthographic { half: 1.0 }).is_none());
    }

    #[test]
    fn orbit_parses_validates_and_drags_within_range() {
        let o: Orbit = "30,-10".parse().unwrap();
        assert_eq!((o.azimuth, o.elevation), (30.0, -10.0));
        for bad in ["", "1", "a,b", "200,0", "0,90", "NaN,0"] {
            let e = bad.parse::<Orbit>().unwrap_err();
            assert!(e.is_usage() && e.to_string().contains("camera"), "{e}");
        }
        let d = Orbit::default().dragged(Vec2::new(400.0, 200.0));
        assert!((-180.0..=180.0).contains(&d.azimuth) && d.elevation == MAX_ELEVATION);
        assert!((d.azimuth - (20.0 + 400.0 - 360.0)).abs() < 1e-4);
    }
}
