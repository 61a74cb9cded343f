//! What a scene file stages around its mesh: the cameras to look through, the lights, and the
//! base colour, as glTF 2.0 gives them (cameras §3.10, `KHR_lights_punctual`, the material's
//! `baseColorFactor` §3.9.2), so that `render --scene` and the window draw the file as
//! Blender's bundled glTF importer sets it up.
//!
//! How the importer reads them, and so how the tool does (Blender 4.5's
//! `io_scene_gltf2/blender/imp/camera.py` and `light.py`):
//! - a perspective camera's `yfov` spans the image's height (`sensor_fit` vertical); its
//!   `aspectRatio` is not read, the image's own aspect rules (here: square);
//! - an orthographic camera spans `2 · max(xmag, ymag)` across the image's larger side;
//! - a directional light's `intensity` in lux becomes a sun of `lux / 683` W/m² (the importer's
//!   default lighting mode, "Standard"), its `color` the sun's colour; the importer leaves the
//!   sun's angular diameter at Blender's default 0.526°, where glTF's light is a direction
//!   (the parity suite sets it to 0);
//! - a point or spot light's `intensity` in candela becomes a light of `cd · 4π / 683` W
//!   (`calc_energy_pointlike`), whose radiant intensity in Cycles is that over 4π: `cd / 683`
//!   W/sr, falling off as 1/d² (`scene/light.cpp`, `eval_fac = 1 / (4π)` for radius 0); a
//!   spot's cone is [`super::lamp::Cone::from_gltf`]'s;
//! - the base colour factor colours a Principled BSDF; the tool draws it as the diffuse
//!   albedo (see [`Stage::tint`]).

use super::camera::Camera;
use crate::{Error, Result};
use glam::Vec3;
use std::path::Path;

/// Lumens per watt at 555 nm: Blender's importer divides lux by this for a sun's W/m².
pub const LUMENS_PER_WATT: f32 = 683.0;

/// The most lights a file may declare: more is refused, not read.
pub const MAX_LIGHTS: usize = 1024;

/// The most cameras a file may declare.
pub const MAX_CAMERAS: usize = 1024;

/// A camera the file places.
#[derive(Clone, Debug, PartialEq)]
pub struct StagedCamera {
    /// Its name, or "camera N".
    pub name: String,
    /// Where it is and how it projects.
    pub camera: Camera,
    /// Its near clipping distance, world units: camera rays start there.
    pub znear: f32,
}

/// What kind of `KHR_lights_punctual` light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Parallel light along the node's −z.
    Directional,
    /// Light from the node's position in all directions.
    Point,
    /// A cone along the node's −z.
    Spot,
}

impl LightKind {
    /// The kind in words.
    pub fn name(self) -> &'static str {
        match self {
            Self::Directional => "directional",
            Self::Point => "point",
            Self::Spot => "spot",
        }
    }
}

/// A light the file places.
#[derive(Clone, Debug, PartialEq)]
pub struct StagedLight {
    /// Its name, or "light N".
    pub name: String,
    /// Its kind.
    pub kind: LightKind,
    /// ωi in the world: toward the light (the node's +z), unit length; a spot shines along
    /// −ωi.
    pub wi: Vec3,
    /// Where the node puts it, in the world (what a point or spot light shines from).
    pub position: Vec3,
    /// A spot's outer and inner cone angles, radians (glTF's defaults π/4 and 0).
    pub cone: Option<(f32, f32)>,
    /// Linear RGB colour.
    pub colour: Vec3,
    /// `intensity`: lux for a directional light, candela for point and spot.
    pub intensity: f32,
}

impl StagedLight {
    /// In watts as Cycles reads the importer's light: a directional light's irradiance in
    /// W/m² (lux / 683), a point or spot light's radiant intensity in W/sr (cd / 683).
    pub fn irradiance(&self) -> f32 {
        self.intensity / LUMENS_PER_WATT
    }

    /// The light in words, e.g. "directional light 'key', 2145.752 lux (3.142 W/m²), colour
    /// 1, 0.9, 0.8" or "spot light 'lamp', 800 cd (1.171 W/sr), cone 40°/20°, colour 1, 1, 1".
    pub fn describe(&self) -> String {
        let s = crate::text::short_number;
        let (unit, watts) = match self.kind {
            LightKind::Directional => ("lux", "W/m²"),
            LightKind::Point | LightKind::Spot => ("cd", "W/sr"),
        };
        let cone = self.cone.map_or_else(String::new, |(outer, inner)| {
            format!(
                ", cone {}°/{}°",
                s(outer.to_degrees()),
                s(inner.to_degrees())
            )
        });
        format!(
            "{} light '{}', {} {unit} ({} {watts}){cone}, colour {}",
            self.kind.name(),
            self.name,
            s(self.intensity),
            s(self.irradiance()),
            colour_words(self.colour),
        )
    }

    /// The point or spot light as the shading reads it; `None` for a directional light.
    pub fn lamp(&self) -> Option<super::lamp::Lamp> {
        let spot = match (self.kind, self.cone) {
            (LightKind::Directional, _) => return None,
            (LightKind::Spot, Some((outer, inner))) => {
                Some(super::lamp::Cone::from_gltf(-self.wi, outer, inner))
            }
            _ => None,
        };
        Some(super::lamp::Lamp {
            position: self.position,
            spot,
        })
    }
}

/// The stage a file sets: empty for a file that has none (an OBJ, or a glTF without cameras,
/// lights or materials).
#[derive(Clone, Debug, PartialEq)]
pub struct Stage {
    /// The cameras of the scene's nodes, in the order the nodes are walked; the first is used.
    pub cameras: Vec<StagedCamera>,
    /// The lights of the scene's nodes, in the same order; the first is used.
    pub lights: Vec<StagedLight>,
    /// The first triangle primitive's base colour factor, linear RGB (glTF's default white
    /// where the primitive has no material).
    pub base_colour: Vec3,
    /// What the stage leaves out, one sentence each (a base colour texture, other materials).
    pub notes: Vec<String>,
    /// What is wrong with its cameras and lights, one sentence each ("its camera 'C' has
    /// yfov 0: …"): a scene render refuses the file with the first, a mesh render never
    /// reads them.
    pub faults: Vec<String>,
}

impl Default for Stage {
    fn default() -> Self {
        Self {
            cameras: Vec::new(),
            lights: Vec::new(),
            base_colour: Vec3::ONE,
            notes: Vec::new(),
            faults: Vec::new(),
        }
    }
}

impl Stage {
    /// The camera a scene render looks through: the first.
    pub fn camera(&self) -> Option<&StagedCamera> {
        self.cameras.first()
    }

    /// The light a scene render uses: the first, which must be directional and lit (a
    /// positive, finite intensity and a colour that is not black). `path` names the file.
    pub fn light(&self, path: &Path) -> Result<Option<&StagedLight>> {
        let Some(light) = self.lights.first() else {
            return Ok(None);
        };
        let bad = |message: String| Error::MeshFile {
            path: path.to_path_buf(),
            message,
        };
        if let Some((outer, inner)) = light.cone {
            let ok = outer.is_finite() && inner.is_finite();
            if !(ok
                && outer > 0.0
                && outer <= std::f32::consts::FRAC_PI_2
                && (0.0..outer).contains(&inner))
            {
                return Err(bad(format!(
                    "its light '{}' has cone angles outer {outer} and inner {inner}: \
                     KHR_lights_punctual has 0 ≤ inner < outer ≤ π/2",
                    light.name
                )));
            }
        }
        if !(light.intensity.is_finite() && light.intensity > 0.0) {
            return Err(bad(format!(
                "its light '{}' has intensity {}: a light needs a positive, finite intensity",
                light.name, light.intensity
            )));
        }
        let c = light.colour;
        if !(c.is_finite() && c.min_element() >= 0.0 && c.max_element() > 0.0) {
            return Err(bad(format!(
                "its light '{}' has colour {}: each component must be 0 or more, and one above 0",
                light.name,
                colour_words(c)
            )));
        }
        Ok(Some(light))
    }

    /// The lights left undrawn, in words, for a note: every light after the first.
    pub fn unused_lights(&self) -> Option<String> {
        let rest: Vec<String> = self
            .lights
            .iter()
            .skip(1)
            .take(4)
            .map(|l| format!("'{}'", l.name))
            .collect();
        let more = self.lights.len().saturating_sub(5);
        (!rest.is_empty()).then(|| {
            format!(
                "only the first light ('{}') is drawn: the tool shades under one light; \
                 {}{} left out",
                self.lights[0].name,
                rest.join(", "),
                if more > 0 {
                    format!(" and {more} more")
                } else {
                    String::new()
                }
            )
        })
    }

    /// The factor R, G and B of a scene render's radiance carry over the grey radiance the
    /// shading computes with albedo 1 and irradiance π: the base colour times the light's
    /// colour and its irradiance over π (so that radiance = base colour / π · E · cos θ, a
    /// Lambertian surface under a sun of E W/m², as Cycles renders the same file; for a point
    /// or spot light the shading adds its 1/d² and cone), or the base colour alone under the
    /// command line's own light.
    pub fn tint(&self, light: Option<&StagedLight>) -> Vec3 {
        match light {
            Some(l) => self.base_colour * l.colour * (l.irradiance() / std::f32::consts::PI),
            None => self.base_colour,
        }
    }
}

/// A colour as three short numbers.
pub(crate) fn colour_words(c: Vec3) -> String {
    let s = crate::text::short_number;
    format!("{}, {}, {}", s(c.x), s(c.y), s(c.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sun(intensity: f32, colour: Vec3) -> StagedLight {
        StagedLight {
            name: "key".into(),
            kind: LightKind::Directional,
            wi: Vec3::Y,
            position: Vec3::ZERO,
            cone: None,
            colour,
            intensity,
        }
    }

    #[test]
    fn a_sun_of_683_pi_lux_gives_the_tools_own_light() {
        // 683 π lux is π W/m², the irradiance the tool's own light has: a white base colour
        // and a white sun leave the grey radiance as it is.
        let stage = Stage::default();
        let l = sun(LUMENS_PER_WATT * std::f32::consts::PI, Vec3::ONE);
        assert!((stage.tint(Some(&l)) - Vec3::ONE).abs().max_element() < 1e-6);
        let stage = Stage {
            base_colour: Vec3::new(0.8, 0.5, 0.25),
            ..Stage::default()
        };
        let l = sun(LUMENS_PER_WATT, Vec3::new(1.0, 0.5, 0.0));
        let t = stage.tint(Some(&l));
        let want = Vec3::new(0.8, 0.25, 0.0) / std::f32::consts::PI;
        assert!((t - want).abs().max_element() < 1e-6, "{t}");
        assert_eq!(stage.tint(None), stage.base_colour);
    }

    #[test]
    fn only_a_lit_directional_light_is_drawn() {
        let path = Path::new("scene.glb");
        let mut stage = Stage::default();
        assert_eq!(stage.light(path).unwrap(), None);
        for (intensity, colour, says) in [
            (0.0, Vec3::ONE, "intensity 0"),
            (-1.0, Vec3::ONE, "intensity -1"),
            (f32::NAN, Vec3::ONE, "intensity NaN"),
            (f32::INFINITY, Vec3::ONE, "intensity inf"),
            (1.0, Vec3::ZERO, "colour 0, 0, 0"),
            (1.0, Vec3::new(1.0, -1.0, 0.0), "colour 1, -1, 0"),
        ] {
            stage.lights = vec![sun(intensity, colour)];
            let e = stage.light(path).unwrap_err();
            let text = e.to_string();
            assert!(text.contains(says) && text.contains("scene.glb"), "{text}");
            assert!(!text.contains('\n'), "{text}");
        }
        for (outer, inner, says) in [
            (0.0, 0.0, "outer 0"),
            (2.0, 0.1, "outer 2"),
            (0.5, 0.5, "inner 0.5"),
            (0.5, f32::NAN, "inner NaN"),
        ] {
            stage.lights = vec![StagedLight {
                kind: LightKind::Spot,
                cone: Some((outer, inner)),
                ..sun(1.0, Vec3::ONE)
            }];
            let text = stage.light(path).unwrap_err().to_string();
            assert!(text.contains(says) && text.contains("cone"), "{text}");
        }
        stage.lights = vec![StagedLight {
            kind: LightKind::Point,
            position: Vec3::new(1.0, 2.0, 3.0),
            ..sun(800.0, Vec3::ONE)
        }];
        let point = stage.light(path).unwrap().unwrap();
        assert!(point.describe().contains("800 cd"), "{}", point.describe());
        assert_eq!(point.lamp().unwrap().position, Vec3::new(1.0, 2.0, 3.0));
        stage.lights = vec![sun(5.0, Vec3::ONE)];
        assert_eq!(stage.light(path).unwrap().unwrap().intensity, 5.0);
        assert_eq!(stage.unused_lights(), None);
    }

    #[test]
    fn lights_after_the_first_are_named_in_a_note() {
        let stage = Stage {
            lights: (0..8)
                .map(|k| StagedLight {
                    name: format!("l{k}"),
                    ..sun(1.0, Vec3::ONE)
                })
                .collect(),
            ..Stage::default()
        };
        let note = stage.unused_lights().unwrap();
        assert!(
            note.contains("('l0')") && note.contains("'l1', 'l2', 'l3', 'l4'"),
            "{note}"
        );
        assert!(
            note.contains("and 3 more") && !note.contains("'l5'"),
            "{note}"
        );
    }
}
