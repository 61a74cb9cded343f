//! What a renderer does around G: the conventions of the pipeline a technique's factor sits
//! in, one place per profile, which the sphere, the mesh, the window, the command line and the
//! EXR channels all follow. G alone (`Renderer::g`) matches a renderer's code; a render
//! matches the renderer's only when these match too:
//!
//! - **the reference normal**, the vector the technique reads as "Ng" and the one the harsh
//!   cut tests: the facet's geometric normal (the framework's definition) or the smooth
//!   interpolated normal before any map (Cycles' `sd->N`);
//! - **how a shadow ray leaves its surface**: from the hit point, skipping the triangle it
//!   starts on (Cycles' `ray->self.prim`), or lifted off the facet's plane to the light's side
//!   and skipping nothing (Mitsuba's `offset_p`);
//! - **the tangent frame** a normal map's texel is turned into the world with: orthonormal
//!   (T made perpendicular to the unit normal, B = N × T), the interpolated vectors as they
//!   are (Cycles: unnormalised normal and tangent, B = sign · (n × t)), or the facet's ∂p/∂u
//!   made perpendicular to the unit normal with B = N × T whatever the uvs' handedness
//!   (Mitsuba's `initialize_sh_frame`);
//! - **which side a surface is seen from**: both (the tool and Cycles turn the normals to the
//!   camera) or the smooth normal's alone (Mitsuba's one-sided BSDFs), and whether a texel
//!   facing away from the camera is mirrored to face it (Mitsuba's `flip_invalid_normals`);
//! - **the map's strength**: glTF's (s·X, s·Y, Z), or Cycles' (s·X, s·Y, mix(1, Z, s));
//! - **the map's decoding**: glTF 2.0's 2c − 1 (every renderer here), or the symmetric
//!   (c − 128)/127 as an option ([`MapDecode`]).
//!
//! Sources: Cycles at blender/cycles 97dbe6f5 — `kernel/geom/shader_data.h` (`sd->N`, the
//! backfacing flip), `kernel/closure/bsdf.h` (`bump_shadowing_term` on `sd->N`),
//! `kernel/svm/tex_coord.h` (`svm_node_normal_map`), `kernel/light/sample.h`
//! (`shadow_ray_offset`, `shadow_ray_setup`), checked against Blender 4.5 LTS's Cycles by the
//! parity suite (`tests/parity/`). Mitsuba 3 at v3.9.1 — `src/bsdfs/normalmap.cpp` (`frame`,
//! the mask, `flip_invalid_normals`), `src/render/mesh.cpp` (`compute_surface_interaction`:
//! `dp_du`, the interpolated `sh_frame.n`), `include/mitsuba/render/interaction.h`
//! (`initialize_sh_frame`, `offset_p`), `include/mitsuba/core/math.h` (`RayEpsilon`),
//! `src/bsdfs/diffuse.cpp` (one-sided), checked against Mitsuba 3.9.1 by the same suite.
//! MoonRay's G is transcribed from its source, but its
//! pipeline around G is not modelled: under its profiles a mesh follows the paper's
//! conventions, and no render of MoonRay's checks them.

use super::Renderer;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// The normal a technique reads as Ng on a mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ReferenceNormal {
    /// The facet's geometric normal: the framework's Ng.
    Facet,
    /// The interpolated vertex normal before any map (Cycles' `sd->N`).
    Smooth,
}

/// How a tangent-space map's texel becomes a normal in the world.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TangentFrame {
    /// T made perpendicular to the unit interpolated normal N and normalised, B = w · (N × T),
    /// and the texel normalised before it is turned.
    Orthonormal,
    /// Cycles' `svm_node_normal_map`: the interpolated normal n and tangent t unnormalised, the
    /// interpolated sign w, B = w · (n × t), N = normalize(X·t + Y·B + Z·n).
    Interpolated,
    /// Mitsuba's `initialize_sh_frame`: T the facet's ∂p/∂u (from its uvs; where they are
    /// degenerate, the first vector of `coordinate_system` of the facet normal) made
    /// perpendicular to the unit interpolated normal N and normalised, B = N × T (no sign),
    /// and the texel normalised before it is turned.
    FacetUv,
}

/// How a shadow ray leaves the surface it starts on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ShadowStart {
    /// From the hit point, skipping the triangle it starts on (Cycles' `ray->self.prim`).
    SkipOwnTriangle,
    /// Lifted off the facet's plane to the light's side by (1 + max |p|) · `RayEpsilon`
    /// ([`ShadowStart::RAY_EPSILON`]), skipping nothing: Mitsuba's `Interaction::offset_p`.
    /// Light below the facet's plane starts the ray inside the mesh, which shadows it.
    LightSide,
}

impl ShadowStart {
    /// Mitsuba's `math::RayEpsilon<float>`: 1500 · 2⁻²⁴.
    pub const RAY_EPSILON: f32 = 1500.0 / 16_777_216.0;

    /// Where a shadow ray toward unit `wi` starts from hit point `p` on a facet of normal `ng`
    /// (either orientation), and the triangle it skips (`own`, or none).
    pub fn start(
        self,
        p: glam::Vec3,
        ng: glam::Vec3,
        wi: glam::Vec3,
        own: u32,
    ) -> (glam::Vec3, Option<u32>) {
        match self {
            ShadowStart::SkipOwnTriangle => (p, Some(own)),
            ShadowStart::LightSide => {
                let mag = (1.0 + p.abs().max_element()) * Self::RAY_EPSILON;
                let mag = if ng.dot(wi) < 0.0 { -mag } else { mag };
                (p + ng * mag, None)
            }
        }
    }
}

/// How a map's strength s (glTF's `normalTexture.scale`) scales its texel (X, Y, Z).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MapStrength {
    /// glTF 2.0 §3.9.3: (s·X, s·Y, Z).
    Gltf,
    /// Cycles' Normal Map node: (s·X, s·Y, mix(1, Z, clamp(s, 0, 1))).
    Cycles,
}

impl MapStrength {
    /// The texel (X, Y, Z) at strength `s`.
    pub fn apply(self, texel: glam::Vec3, s: f32) -> glam::Vec3 {
        match self {
            MapStrength::Gltf => glam::Vec3::new(s * texel.x, s * texel.y, texel.z),
            MapStrength::Cycles => {
                let t = s.clamp(0.0, 1.0);
                glam::Vec3::new(s * texel.x, s * texel.y, 1.0 + (texel.z - 1.0) * t)
            }
        }
    }
}

/// How a normal map's integer channel c of b bits is read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MapDecode {
    /// glTF 2.0 (§3.9.3), Cycles (`svm_node_normal_map`), Mitsuba and MoonRay: 2c/(2^b − 1) − 1,
    /// so the byte 128 reads +1/255 and a "flat" (128, 128, 255) texel leans 0.3°.
    #[default]
    Gltf,
    /// (c − 2^(b−1)) / (2^(b−1) − 1), clamped to −1: the byte 128 reads exactly 0, so a baker's
    /// flat texel is exactly the unmapped normal. What no renderer here does.
    Symmetric,
}

impl MapDecode {
    /// Both decodings, the default first.
    pub const ALL: [MapDecode; 2] = [MapDecode::Gltf, MapDecode::Symmetric];

    /// The id on the command line.
    pub fn id(self) -> &'static str {
        match self {
            MapDecode::Gltf => "gltf",
            MapDecode::Symmetric => "symmetric",
        }
    }

    /// What it does, in words.
    pub fn describe(self) -> &'static str {
        match self {
            MapDecode::Gltf => "2c − 1, as glTF 2.0 and the renderers read a texel",
            MapDecode::Symmetric => "(c − 128)/127, so 128 reads exactly 0 (no renderer's)",
        }
    }

    /// An 8-bit channel.
    #[inline]
    pub fn u8(self, c: u8) -> f32 {
        match self {
            MapDecode::Gltf => f32::from(c) * (2.0 / 255.0) - 1.0,
            MapDecode::Symmetric => ((f32::from(c) - 128.0) / 127.0).max(-1.0),
        }
    }

    /// A 16-bit channel.
    #[inline]
    pub fn u16(self, c: u16) -> f32 {
        match self {
            MapDecode::Gltf => f32::from(c) * (2.0 / 65535.0) - 1.0,
            MapDecode::Symmetric => ((f32::from(c) - 32768.0) / 32767.0).max(-1.0),
        }
    }
}

impl fmt::Display for MapDecode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

impl FromStr for MapDecode {
    type Err = crate::Error;
    fn from_str(s: &str) -> crate::Result<Self> {
        MapDecode::ALL
            .into_iter()
            .find(|d| d.id() == s.trim().to_ascii_lowercase())
            .ok_or_else(|| crate::Error::UnknownChoice {
                name: "map decode",
                value: s.to_owned(),
                allowed: "gltf (2c − 1, as glTF and every renderer here) or symmetric ((c − 128)/127)",
            })
    }
}

/// A profile's conventions around G (see the module).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Pipeline {
    /// The normal a technique reads as Ng on a mesh.
    pub reference: ReferenceNormal,
    /// How a map's texel is turned into the world.
    pub frame: TangentFrame,
    /// How a map's strength scales its texel.
    pub strength: MapStrength,
    /// Whether Z is held at 1/64 or more, so that a map never turns Ns below the surface
    /// (the tool's own guard; Cycles and Mitsuba have none).
    pub z_floor: bool,
    /// How a shadow ray leaves its surface.
    pub shadow: ShadowStart,
    /// Whether a surface seen from below its smooth normal is black (a one-sided BSDF) rather
    /// than shaded with every normal turned to the camera.
    pub one_sided: bool,
    /// Whether a texel facing away from the camera is mirrored, (X, Y, Z) → (−X, −Y, Z), as
    /// Mitsuba's `flip_invalid_normals` (on by default) does.
    pub flip_invalid: bool,
}

impl Pipeline {
    /// The tool's own conventions: the framework's facet Ng, an orthonormal frame, glTF's
    /// strength, Z held above the surface.
    pub const PAPER: Pipeline = Pipeline {
        reference: ReferenceNormal::Facet,
        frame: TangentFrame::Orthonormal,
        strength: MapStrength::Gltf,
        z_floor: true,
        shadow: ShadowStart::SkipOwnTriangle,
        one_sided: false,
        flip_invalid: false,
    };

    /// Blender Cycles' (see the module's sources).
    pub const CYCLES: Pipeline = Pipeline {
        reference: ReferenceNormal::Smooth,
        frame: TangentFrame::Interpolated,
        strength: MapStrength::Cycles,
        z_floor: false,
        shadow: ShadowStart::SkipOwnTriangle,
        one_sided: false,
        flip_invalid: false,
    };

    /// Mitsuba 3's `normalmap` over a triangle mesh (see the module's sources). Mitsuba's
    /// `normalmap` has no strength; a glTF scale other than 1 is applied as glTF has it.
    pub const MITSUBA: Pipeline = Pipeline {
        reference: ReferenceNormal::Smooth,
        frame: TangentFrame::FacetUv,
        strength: MapStrength::Gltf,
        z_floor: false,
        shadow: ShadowStart::LightSide,
        one_sided: true,
        flip_invalid: true,
    };

    /// The conventions in words, one clause each, for tooltips, captions and metadata.
    pub fn describe(&self) -> String {
        let reference = match self.reference {
            ReferenceNormal::Facet => "Ng is the facet's normal",
            ReferenceNormal::Smooth => "Ng is the smooth interpolated normal",
        };
        let frame = match self.frame {
            TangentFrame::Orthonormal => "maps turn through an orthonormal tangent frame",
            TangentFrame::Interpolated => {
                "maps turn through the interpolated normal and tangent, unnormalised"
            }
            TangentFrame::FacetUv => {
                "maps turn through the facet's dp/du made perpendicular to the normal, B = N × T"
            }
        };
        let strength = match self.strength {
            MapStrength::Gltf => "strength scales X and Y",
            MapStrength::Cycles => "strength scales X and Y and mixes Z toward 1",
        };
        let shadow = match self.shadow {
            ShadowStart::SkipOwnTriangle => {
                "shadow rays leave the hit point skipping its own triangle"
            }
            ShadowStart::LightSide => "shadow rays start just off the facet, on the light's side",
        };
        let mut text = format!("{reference}; {frame}; {strength}; {shadow}");
        if self.one_sided {
            text += "; seen from below the smooth normal, a surface is black";
        }
        if self.flip_invalid {
            text += "; a texel facing away from the camera is mirrored to face it";
        }
        text
    }

    /// The smallest Z a texel keeps where [`Self::z_floor`] holds.
    pub const Z_FLOOR: f32 = 1.0 / 64.0;

    /// The texel (X, Y, Z) at strength `s`, as this pipeline scales and guards it.
    pub fn texel(&self, texel: glam::Vec3, s: f32) -> glam::Vec3 {
        let t = self.strength.apply(texel, s);
        if self.z_floor {
            glam::Vec3::new(t.x, t.y, t.z.max(Self::Z_FLOOR))
        } else {
            t
        }
    }
}

impl Renderer {
    /// The profile's pipeline around G. MoonRay's is not modelled (see the module): its
    /// profiles follow the paper's.
    pub fn pipeline(self) -> Pipeline {
        match self {
            Renderer::Paper | Renderer::MoonRay | Renderer::MoonRayScalar => Pipeline::PAPER,
            Renderer::Cycles => Pipeline::CYCLES,
            Renderer::Mitsuba => Pipeline::MITSUBA,
        }
    }

    /// Whether the parity suite (`tests/parity/`) has shown that a mesh rendered under this
    /// profile, with the geometry offset on or off, is what the renderer itself renders: the
    /// window's caption says "as Cycles 4.5 renders it" only then. Mitsuba has no geometry
    /// offset, so a render with it on is not Mitsuba's.
    pub fn render_checked(self, geometry_offset: bool) -> Option<&'static str> {
        match self {
            Renderer::Cycles => Some("as Blender 4.5 LTS's Cycles renders it"),
            Renderer::Mitsuba if !geometry_offset => Some("as Mitsuba 3.9 renders it"),
            Renderer::Mitsuba | Renderer::Paper | Renderer::MoonRay | Renderer::MoonRayScalar => {
                None
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn gltf_decoding_is_two_c_minus_one_and_symmetric_centres_128() {
        // Values derived by hand: 2·128/255 − 1 = 1/255, 2·255/255 − 1 = 1, 0 → −1.
        let d = MapDecode::Gltf;
        assert!((d.u8(128) - 1.0 / 255.0).abs() < 1e-7);
        assert_eq!((d.u8(0), d.u8(255)), (-1.0, 1.0));
        assert!((d.u16(32768) - 1.0 / 65535.0).abs() < 1e-7);
        assert_eq!((d.u16(0), d.u16(65535)), (-1.0, 1.0));
        let s = MapDecode::Symmetric;
        assert_eq!(
            (s.u8(128), s.u8(255), s.u8(0), s.u8(1)),
            (0.0, 1.0, -1.0, -1.0)
        );
        assert_eq!((s.u16(32768), s.u16(65535), s.u16(0)), (0.0, 1.0, -1.0));
        for c in 0..=255u8 {
            for v in [d.u8(c), s.u8(c)] {
                assert!((-1.0..=1.0).contains(&v), "{c}: {v}");
            }
        }
    }

    #[test]
    fn the_flat_texel_leans_a_third_of_a_degree_under_gltf() {
        let d = MapDecode::Gltf;
        let n = Vec3::new(d.u8(128), d.u8(128), d.u8(255)).normalize();
        let lean = n.z.acos().to_degrees();
        assert!((lean - 0.3177).abs() < 1e-3, "{lean}");
    }

    #[test]
    fn strength_scales_the_tangent_part_and_cycles_mixes_z_toward_one() {
        let t = Vec3::new(0.3, -0.4, 0.5);
        assert_eq!(MapStrength::Gltf.apply(t, 0.5), Vec3::new(0.15, -0.2, 0.5));
        assert_eq!(
            MapStrength::Cycles.apply(t, 0.5),
            Vec3::new(0.15, -0.2, 0.75)
        );
        // At strength 1 the two agree; past 1 Cycles keeps Z.
        assert_eq!(
            MapStrength::Gltf.apply(t, 1.0),
            MapStrength::Cycles.apply(t, 1.0)
        );
        assert_eq!(MapStrength::Cycles.apply(t, 2.0), Vec3::new(0.6, -0.8, 0.5));
        assert_eq!(MapStrength::Cycles.apply(t, 0.0), Vec3::new(0.0, -0.0, 1.0));
        assert_eq!(
            Pipeline::PAPER.texel(Vec3::new(0.0, 0.0, -1.0), 1.0).z,
            1.0 / 64.0
        );
        assert_eq!(
            Pipeline::CYCLES.texel(Vec3::new(0.0, 0.0, -1.0), 1.0).z,
            -1.0
        );
    }

    #[test]
    fn decodings_parse_by_id_and_refuse_anything_else() {
        for d in MapDecode::ALL {
            assert_eq!(d.id().parse::<MapDecode>().ok(), Some(d));
        }
        let e = "signed".parse::<MapDecode>().unwrap_err();
        assert!(
            e.to_string().contains("signed") && e.to_string().contains("gltf"),
            "{e}"
        );
    }

    #[test]
    fn cycles_reads_the_smooth_normal_and_the_paper_the_facet() {
        assert_eq!(
            Renderer::Cycles.pipeline().reference,
            ReferenceNormal::Smooth
        );
        assert_eq!(Renderer::Paper.pipeline().reference, ReferenceNormal::Facet);
        assert!(Renderer::Cycles.render_checked(true).is_some());
        assert!(Renderer::MoonRay.render_checked(false).is_none());
        assert!(Renderer::Mitsuba.render_checked(false).is_some());
        assert!(Renderer::Mitsuba.render_checked(true).is_none());
        assert_eq!(
            Renderer::Mitsuba.pipeline().reference,
            ReferenceNormal::Smooth
        );
    }

    #[test]
    fn mitsuba_s_shadow_ray_starts_on_the_light_s_side_of_the_facet() {
        // RayEpsilon = 1500 · 2⁻²⁴ = 8.9407e-5; at p with max |p| = 1 the lift is twice it.
        assert!((ShadowStart::RAY_EPSILON - 8.940_697e-5).abs() < 1e-10);
        let (p, ng) = (Vec3::new(0.0, 1.0, 0.0), Vec3::Y);
        let (above, skip) = ShadowStart::LightSide.start(p, ng, Vec3::new(0.6, 0.8, 0.0), 7);
        assert_eq!(skip, None);
        assert!((above.y - (1.0 + 2.0 * ShadowStart::RAY_EPSILON)).abs() < 1e-7);
        // Light below the facet's plane: the ray starts below it, whichever way Ng points.
        for n in [ng, -ng] {
            let (below, _) = ShadowStart::LightSide.start(p, n, Vec3::new(0.8, -0.6, 0.0), 7);
            assert!(below.y < 1.0, "{below}");
        }
        assert_eq!(
            ShadowStart::SkipOwnTriangle.start(p, ng, Vec3::X, 7),
            (p, Some(7))
        );
    }
}
