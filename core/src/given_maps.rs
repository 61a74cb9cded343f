//! The map settings a front end was given — a normal or height map and its settings — and the
//! one rule set both front ends refuse by: a setting given where it would be ignored is
//! refused, not dropped. The command line names them `--normal-y`, Python `normal_y=`; the
//! rules here name them through the caller's own words ([`MapsGiven::refusal`]).

/// A map setting.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapSetting {
    /// A tangent-space normal map.
    NormalMap,
    /// A height map read as a bump map.
    BumpMap,
    /// Which way a normal map's green channel points.
    NormalY,
    /// The scale of a normal map's tangent-plane part.
    MapStrength,
    /// Copies of the map across the surface.
    MapTiles,
    /// How a normal map's channels are decoded.
    MapDecode,
    /// How far a bump map's steepest texel leans.
    Strength,
}

impl MapSetting {
    /// The command line's option for it, e.g. `--normal-y` (as [`crate::given::Given::flag`]
    /// names the shared parameters').
    pub fn flag(self) -> &'static str {
        match self {
            MapSetting::NormalMap => "--normal-map",
            MapSetting::BumpMap => "--bump-map",
            MapSetting::NormalY => "--normal-y",
            MapSetting::MapStrength => "--map-strength",
            MapSetting::MapTiles => "--map-tiles",
            MapSetting::MapDecode => "--map-decode",
            MapSetting::Strength => "--strength",
        }
    }
}

/// Which map settings were given.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MapsGiven {
    /// A normal map.
    pub normal_map: bool,
    /// A bump map.
    pub bump_map: bool,
    /// Its green channel's convention.
    pub normal_y: bool,
    /// Its strength.
    pub map_strength: bool,
    /// Its tiles.
    pub map_tiles: bool,
    /// Its decoding.
    pub map_decode: bool,
    /// A bump strength.
    pub strength: bool,
}

/// Where the maps go, for the rules that depend on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapsOn {
    /// The sphere or the plane: a bump strength also leans the procedural bumps, and there is
    /// no texture of its own for a decoding to apply to.
    Sphere,
    /// A mesh: a bump strength needs a bump map; `own_texture` says whether the mesh has a
    /// normal texture of its own (which a decoding applies to).
    Mesh {
        /// Whether the mesh has its own normal texture; `None` while it is not read yet (the
        /// decoding is then checked once it is).
        own_texture: Option<bool>,
    },
}

impl MapsGiven {
    /// The first setting given where it would be ignored, and where it is allowed, in a phrase
    /// that names the other settings as `name` says ("only with --normal-map (a bump map has
    /// no green channel)"); `None` where every setting given applies.
    pub fn refusal(
        &self,
        on: MapsOn,
        name: impl Fn(MapSetting) -> &'static str,
    ) -> Option<(MapSetting, String)> {
        use MapSetting as S;
        let normal = self.normal_map;
        let refuse = |s, allowed: String| Some((s, allowed));
        if normal && self.bump_map {
            return refuse(
                S::BumpMap,
                format!("never with {}: give one map", name(S::NormalMap)),
            );
        }
        if self.normal_y && !normal {
            return refuse(
                S::NormalY,
                format!(
                    "only with {} (a bump map has no green channel)",
                    name(S::NormalMap)
                ),
            );
        }
        if self.map_strength && !normal {
            return refuse(
                S::MapStrength,
                format!(
                    "only with {} (a bump map's lean is {})",
                    name(S::NormalMap),
                    name(S::Strength)
                ),
            );
        }
        if self.map_tiles && !normal && !self.bump_map {
            return refuse(
                S::MapTiles,
                format!("only with {} or {}", name(S::NormalMap), name(S::BumpMap)),
            );
        }
        if self.strength && normal {
            return refuse(
                S::Strength,
                format!(
                    "not with {}: scale a normal map with {}",
                    name(S::NormalMap),
                    name(S::MapStrength)
                ),
            );
        }
        if matches!(on, MapsOn::Mesh { .. }) && self.strength && !self.bump_map {
            return refuse(
                S::Strength,
                format!(
                    "only with {} (a mesh's own bumps are its normals and map)",
                    name(S::BumpMap)
                ),
            );
        }
        let own_texture = match on {
            MapsOn::Sphere => Some(false),
            MapsOn::Mesh { own_texture } => own_texture,
        };
        if self.map_decode && !normal && own_texture == Some(false) {
            return refuse(
                S::MapDecode,
                format!(
                    "only with a normal map: {}, or a mesh with a normal texture",
                    name(S::NormalMap)
                ),
            );
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_setting_without_what_it_applies_to_is_refused_naming_it() {
        let mesh = MapsOn::Mesh {
            own_texture: Some(false),
        };
        let none = MapsGiven::default();
        let cases = [
            (
                MapsGiven {
                    normal_y: true,
                    ..none
                },
                MapsOn::Sphere,
                MapSetting::NormalY,
                "--normal-map",
            ),
            (
                MapsGiven {
                    map_strength: true,
                    ..none
                },
                MapsOn::Sphere,
                MapSetting::MapStrength,
                "--strength",
            ),
            (
                MapsGiven {
                    map_tiles: true,
                    ..none
                },
                MapsOn::Sphere,
                MapSetting::MapTiles,
                "--bump-map",
            ),
            (
                MapsGiven {
                    strength: true,
                    normal_map: true,
                    ..none
                },
                MapsOn::Sphere,
                MapSetting::Strength,
                "--map-strength",
            ),
            (
                MapsGiven {
                    normal_map: true,
                    bump_map: true,
                    ..none
                },
                MapsOn::Sphere,
                MapSetting::BumpMap,
                "one map",
            ),
            (
                MapsGiven {
                    strength: true,
                    ..none
                },
                mesh,
                MapSetting::Strength,
                "own bumps",
            ),
            (
                MapsGiven {
                    map_decode: true,
                    ..none
                },
                mesh,
                MapSetting::MapDecode,
                "normal texture",
            ),
            (
                MapsGiven {
                    map_decode: true,
                    ..none
                },
                MapsOn::Sphere,
                MapSetting::MapDecode,
                "--normal-map",
            ),
        ];
        for (given, on, setting, says) in cases {
            let (s, allowed) = given.refusal(on, MapSetting::flag).expect("refused");
            assert_eq!(s, setting);
            assert!(allowed.contains(says), "{allowed}");
        }
    }

    #[test]
    fn settings_with_what_they_apply_to_pass() {
        let none = MapsGiven::default();
        let normal = MapsGiven {
            normal_map: true,
            normal_y: true,
            map_strength: true,
            map_tiles: true,
            map_decode: true,
            ..none
        };
        let bump = MapsGiven {
            bump_map: true,
            strength: true,
            map_tiles: true,
            ..none
        };
        for on in [
            MapsOn::Sphere,
            MapsOn::Mesh {
                own_texture: Some(false),
            },
        ] {
            assert_eq!(normal.refusal(on, MapSetting::flag), None);
            assert_eq!(bump.refusal(on, MapSetting::flag), None);
            assert_eq!(none.refusal(on, MapSetting::flag), None);
        }
        // The sphere's bump strength leans its procedural bumps; a mesh's own texture takes a
        // decoding; one not read yet is checked later.
        let strength = MapsGiven {
            strength: true,
            ..none
        };
        assert_eq!(strength.refusal(MapsOn::Sphere, MapSetting::flag), None);
        let decode = MapsGiven {
            map_decode: true,
            ..none
        };
        assert_eq!(
            decode.refusal(
                MapsOn::Mesh {
                    own_texture: Some(true)
                },
                MapSetting::flag
            ),
            None
        );
        assert_eq!(
            decode.refusal(MapsOn::Mesh { own_texture: None }, MapSetting::flag),
            None
        );
    }
}
