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
//! - the base colour factor colours a Principled BSDF; the tool draws it as the diffuse
//!   albedo (see [`Stage::tint`]).
//!
//! Point and spot lights are read so that they can be named, and refused where a render would
//! need them: this tool's shading takes one light direction for the whole image.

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
    /// ωi in the world: toward the light (the node's +z), unit length.
    pub wi: Vec3,
    /// Linear RGB colour.
    pub colour: Vec3,
    /// `intensity`: lux for a directional light, candela for point and spot.
    pub intensity: f32,
}

impl StagedLight {
    /// A directional light's irradiance in W/m², as Blender's importer converts its lux.
    pub fn irradiance(&self) -> f32 {
        self.intensity / LUMENS_PER_WATT
    }

    /// The light in words, e.g. "directional light 'key', 2145.752 lux (3.142 W/m²), colour
    /// 1, 0.9, 0.8".
    pub fn describe(&self) -> String {
        format!(
            "{} light '{}', {} lux ({} W/m²), colour {}",
            self.kind.name(),
            self.name,
            crate::text::short_number(self.intensity),
            crate::text::short_number(self.irradiance()),
            colour_words(self.colour),
        )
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
        if light.kind != LightKind::Directional {
            return Err(bad(format!(
                "its light '{}' is a {} light, and a scene render draws directional lights \
                 only (one direction for the whole image); render the mesh with --mesh and \
                 --light instead",
                light.name,
                light.kind.name()
            )));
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
                "only the first light ('{}') is drawn: the framework reads one ωi per image; \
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
    /// Lambertian surface under a sun of E W/m², as Cycles renders the same file), or the base
    /// colour alone under the command line's own light.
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
        for kind in [LightKind::Point, LightKind::Spot] {
            stage.lights = vec![StagedLight {
                kind,
                ..sun(1.0, Vec3::ONE)
            }];
            let text = stage.light(path).unwrap_err().to_string();
            assert!(
                text.contains(&format!("is a {} light", kind.name())),
                "{text}"
            );
        }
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
