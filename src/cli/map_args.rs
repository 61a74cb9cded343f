//! The map options `sphere` and `render` share: a normal or height map and its settings,
//! refused where they would be ignored.

use clap::Args;
use std::path::PathBuf;
use std::sync::Arc;
use terminator_core::given_maps::{MapSetting, MapsGiven, MapsOn};
use terminator_core::renderer::MapDecode;
use terminator_core::{Error, MapKind, NormalMap, SurfaceMap, YConvention};

/// A normal or height map, and its settings.
#[derive(Debug, Args, Clone, Default)]
pub struct MapArgs {
    /// A tangent-space normal map (PNG, JPEG, TIFF or EXR): on the sphere or the plane in
    /// place of the procedural bumps; on a mesh in place of its own normal texture, through its
    /// uvs and tangents.
    #[arg(long, value_name = "FILE", conflicts_with = "bump_map")]
    pub normal_map: Option<PathBuf>,
    /// A height map (grayscale) read as a bump map, its steepest texel leaning --strength.
    #[arg(long, value_name = "FILE")]
    pub bump_map: Option<PathBuf>,
    /// With --normal-map: which way its green channel points, gl (OpenGL, up; the default) or
    /// dx (DirectX, down).
    #[arg(long, value_name = "Y", value_parser = parse_y)]
    pub normal_y: Option<YConvention>,
    /// With --normal-map: the scale of its tangent-plane part, 0 to 8 (default 1).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub map_strength: Option<f32>,
    /// With a map: copies of it across the visible half of the sphere, across the plane, or
    /// across a mesh's uv square; 1 to 64 (default 1).
    #[arg(long, value_name = "N")]
    pub map_tiles: Option<u32>,
    /// How a normal map's 8- or 16-bit channel c is read: gltf (2c − 1, as glTF 2.0 and every
    /// renderer here read it; the default) or symmetric ((c − 128)/127, so 128 reads exactly
    /// 0). For --normal-map, and for a mesh's own normal texture.
    #[arg(long, value_name = "D", value_parser = parse_decode)]
    pub map_decode: Option<MapDecode>,
}

impl MapArgs {
    /// Which map settings were given (`strength_given`: the command's --strength).
    fn given(&self, strength_given: bool) -> MapsGiven {
        MapsGiven {
            normal_map: self.normal_map.is_some(),
            bump_map: self.bump_map.is_some(),
            normal_y: self.normal_y.is_some(),
            map_strength: self.map_strength.is_some(),
            map_tiles: self.map_tiles.is_some(),
            map_decode: self.map_decode.is_some(),
            strength: strength_given,
        }
    }

    /// Refuses the options that would be ignored, by the rules both front ends share
    /// ([`MapsGiven::refusal`]): the normal map's own options without one, tiles without a
    /// map, --strength (`strength_given`) with a normal map, and on a mesh without a bump map,
    /// --map-decode where no normal map is read (`on` says what the maps go on).
    pub fn check(&self, strength_given: bool, on: MapsOn) -> Result<(), Error> {
        match self.given(strength_given).refusal(on, MapSetting::flag) {
            Some((setting, allowed)) => Err(Error::OptionRefused {
                option: setting.flag(),
                allowed,
            }),
            None => Ok(()),
        }
    }

    /// Checks strength and tiles before any map is read.
    pub fn check_values(&self) -> Result<(), Error> {
        SurfaceMap::check(
            self.map_strength.unwrap_or(1.0),
            self.map_tiles.unwrap_or(1),
        )
    }

    /// The decoding asked for (the default: glTF's 2c − 1).
    pub fn decode(&self) -> MapDecode {
        self.map_decode.unwrap_or_default()
    }

    /// The map asked for, loaded.
    pub fn load(&self) -> Result<Option<SurfaceMap>, Error> {
        let (path, kind) = match (&self.normal_map, &self.bump_map) {
            (Some(p), _) => (p, MapKind::Normal(self.normal_y.unwrap_or_default())),
            (None, Some(p)) => (p, MapKind::Height),
            (None, None) => return Ok(None),
        };
        let map = SurfaceMap {
            strength: self.map_strength.unwrap_or(1.0),
            tiles: self.map_tiles.unwrap_or(1),
            ..SurfaceMap::new(Arc::new(
                NormalMap::load(path, kind)?.with_decode(self.decode()),
            ))
        };
        Ok(Some(map))
    }
}

fn parse_decode(s: &str) -> Result<MapDecode, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

fn parse_y(s: &str) -> Result<YConvention, String> {
    s.parse().map_err(|e: Error| e.to_string())
}
