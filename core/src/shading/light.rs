//! The preview's directional light, given by azimuth and elevation in degrees.
//!
//! Camera space: x to the right, y up, z toward the camera. Azimuth 0 is a light from the
//! camera, +90 from the right, −90 from the left; elevation 0 is level, +90 from above:
//!   ωi = (sin az · cos el, sin el, cos az · cos el).

use crate::{Error, Result};
use glam::Vec3;
use serde::{Deserialize, Serialize};
use std::str::FromStr;

/// A directional light.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Light {
    /// Degrees around the vertical axis: 0 from the camera, +90 from the right.
    pub azimuth: f32,
    /// Degrees above the horizontal plane: +90 from above.
    pub elevation: f32,
}

impl Default for Light {
    /// A grazing light from the right, so that the terminator crosses the visible disc.
    fn default() -> Self {
        Self {
            azimuth: 80.0,
            elevation: 15.0,
        }
    }
}

impl Light {
    /// The unit direction toward the light, ωi.
    pub fn direction(&self) -> Vec3 {
        let (sa, ca) = self.azimuth.to_radians().sin_cos();
        let (se, ce) = self.elevation.to_radians().sin_cos();
        Vec3::new(sa * ce, se, ca * ce)
    }

    /// The light whose direction is `v` (need not be unit length; zero gives the default).
    pub fn from_direction(v: Vec3) -> Self {
        let Some(v) = v.try_normalize() else {
            return Self::default();
        };
        Self {
            azimuth: v.x.atan2(v.z).to_degrees(),
            elevation: v.y.clamp(-1.0, 1.0).asin().to_degrees(),
        }
    }

    /// Checks both angles: azimuth in [−180, 180], elevation in [−90, 90], both finite.
    pub fn validate(&self) -> Result<()> {
        let ok = self.azimuth.is_finite()
            && self.elevation.is_finite()
            && (-180.0..=180.0).contains(&self.azimuth)
            && (-90.0..=90.0).contains(&self.elevation);
        if ok {
            Ok(())
        } else {
            Err(Error::InvalidLight(format!(
                "{},{}",
                self.azimuth, self.elevation
            )))
        }
    }
}

impl FromStr for Light {
    type Err = Error;

    /// Parses `AZ,EL` in degrees.
    fn from_str(s: &str) -> Result<Self> {
        let bad = || Error::InvalidLight(s.to_owned());
        let (az, el) = s.split_once(',').ok_or_else(bad)?;
        let light = Light {
            azimuth: az.trim().parse().map_err(|_| bad())?,
            elevation: el.trim().parse().map_err(|_| bad())?,
        };
        light.validate().map_err(|_| bad())?;
        Ok(light)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_follow_the_convention() {
        let d = |az, el| {
            Light {
                azimuth: az,
                elevation: el,
            }
            .direction()
        };
        assert!((d(0.0, 0.0) - Vec3::Z).length() < 1e-6, "from the camera");
        assert!((d(90.0, 0.0) - Vec3::X).length() < 1e-6, "from the right");
        assert!((d(-90.0, 0.0) + Vec3::X).length() < 1e-6, "from the left");
        assert!((d(30.0, 90.0) - Vec3::Y).length() < 1e-6, "from above");
    }

    #[test]
    fn round_trips_and_parses() {
        let l = Light {
            azimuth: -120.0,
            elevation: 35.0,
        };
        let back = Light::from_direction(l.direction());
        assert!(
            (back.azimuth - l.azimuth).abs() < 1e-3 && (back.elevation - l.elevation).abs() < 1e-3
        );
        assert_eq!("80,15".parse::<Light>().unwrap(), Light::default());
        assert_eq!(
            " -90 , 0 ".parse::<Light>().unwrap(),
            Light {
                azimuth: -90.0,
                elevation: 0.0
            }
        );
        for bad in ["80", "a,b", "200,0", "0,95", "nan,0", ""] {
            let err = bad.parse::<Light>().unwrap_err().to_string();
            assert!(err.contains(&format!("'{bad}'")), "{err}");
        }
    }
}
