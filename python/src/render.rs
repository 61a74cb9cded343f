//! `render`: the user's mesh with real shadow rays, one technique, as the channels
//! `terminator-explorer render … --out FILE.exr` writes ([`terminator_core::mesh::channels`]).

use crate::args;
use crate::errors::{OrRaise, value_error};
use crate::options;
use numpy::IntoPyArray;
use numpy::ndarray::Array2;
use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::Arc;
use terminator_core::given_maps::{MapSetting, MapsGiven, MapsOn};
use terminator_core::mesh::channels::render_channels;
use terminator_core::mesh::offset::DEFAULT_CUTOFF;
use terminator_core::mesh::render::{MeshAsset, MeshView};
use terminator_core::mesh::staging::{Keep, stage_scene};
use terminator_core::mesh::{Mesh, Orbit};
use terminator_core::renderer::{MapDecode, Renderer};
use terminator_core::shading::preview::no_progress;
use terminator_core::{
    Light, MapKind, Material, NormalMap, Scene, Surface, SurfaceMap, YConvention,
};

/// A map given in place of the mesh's own normal texture, and its settings.
struct Maps {
    normal_map: Option<PathBuf>,
    bump_map: Option<PathBuf>,
    normal_y: Option<String>,
    map_strength: Option<f32>,
    map_tiles: Option<u32>,
    map_decode: Option<String>,
    strength: Option<f32>,
}

impl Maps {
    /// Refuses a setting that would be ignored, by the rules the command line refuses by
    /// ([`MapsGiven::refusal`]); `own_texture` says whether the mesh has a normal texture of
    /// its own, `None` before it is read.
    fn check(&self, own_texture: Option<bool>) -> PyResult<()> {
        let given = MapsGiven {
            normal_map: self.normal_map.is_some(),
            bump_map: self.bump_map.is_some(),
            normal_y: self.normal_y.is_some(),
            map_strength: self.map_strength.is_some(),
            map_tiles: self.map_tiles.is_some(),
            map_decode: self.map_decode.is_some(),
            strength: self.strength.is_some(),
        };
        if let Some((setting, allowed)) = given.refusal(MapsOn::Mesh { own_texture }, keyword) {
            return Err(value_error(format!(
                "{} is allowed {allowed}",
                keyword(setting)
            )));
        }
        SurfaceMap::check(
            self.map_strength.unwrap_or(1.0),
            self.map_tiles.unwrap_or(1),
        )
        .or_raise()
    }

    /// The decoding asked for (checked with the mesh's own texture by [`Self::check`]).
    fn decode(&self) -> PyResult<MapDecode> {
        match &self.map_decode {
            None => Ok(MapDecode::default()),
            Some(d) => d.parse().or_raise(),
        }
    }

    /// The map asked for, loaded.
    fn load(&self, decode: MapDecode) -> PyResult<Option<SurfaceMap>> {
        let (path, kind) = match (&self.normal_map, &self.bump_map) {
            (Some(p), _) => {
                let y: YConvention = match &self.normal_y {
                    Some(y) => y.parse().or_raise()?,
                    None => YConvention::default(),
                };
                (p, MapKind::Normal(y))
            }
            (None, Some(p)) => (p, MapKind::Height),
            (None, None) => return Ok(None),
        };
        let map = NormalMap::load(path, kind).or_raise()?.with_decode(decode);
        Ok(Some(SurfaceMap {
            strength: self.map_strength.unwrap_or(1.0),
            tiles: self.map_tiles.unwrap_or(1),
            ..SurfaceMap::new(Arc::new(map))
        }))
    }
}

/// The geometry offset's cutoff: `None`/`False` for plain shadow rays, `True` for Cycles'
/// default (0.1), or a number from 0.001 to 1.
fn cutoff(value: Option<&Bound<'_, PyAny>>) -> PyResult<Option<f32>> {
    let Some(value) = value else { return Ok(None) };
    if let Ok(b) = value.cast::<pyo3::types::PyBool>() {
        return Ok(b.is_true().then_some(DEFAULT_CUTOFF));
    }
    let v: f64 = value.extract().map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err(format!(
            "geometry_offset must be True, False, None or a cutoff from 0.001 to 1, not {}",
            options::type_name(value)
        ))
    })?;
    Ok(Some(v as f32))
}

/// Python's keyword for a map setting.
fn keyword(s: MapSetting) -> &'static str {
    match s {
        MapSetting::NormalMap => "normal_map=",
        MapSetting::BumpMap => "bump_map=",
        MapSetting::NormalY => "normal_y=",
        MapSetting::MapStrength => "map_strength=",
        MapSetting::MapTiles => "map_tiles=",
        MapSetting::MapDecode => "map_decode=",
        MapSetting::Strength => "strength=",
    }
}

/// Refuses what a scene render cannot take: a file other than glTF, and specular.
fn check_scene(path: &std::path::Path, specular: Option<f32>) -> PyResult<()> {
    if specular.is_some() {
        return Err(value_error(
            "specular= is not allowed with scene=True: a scene is drawn in its base colour, \
             diffuse",
        ));
    }
    let gltf = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("gltf") || e.eq_ignore_ascii_case("glb"));
    if !gltf {
        return Err(value_error(format!(
            "scene=True reads a .gltf or .glb file, not '{}': an OBJ has no camera or light",
            path.display()
        )));
    }
    Ok(())
}

/// The loader's and the stage's notes as one `UserWarning` each, as the command line prints
/// them as `note:` lines.
fn warn_notes(py: Python<'_>, name: &str, notes: &[String]) -> PyResult<()> {
    for note in notes {
        let text = format!("{name}: {note}");
        PyErr::warn(
            py,
            &py.get_type::<PyUserWarning>(),
            &std::ffi::CString::new(text).unwrap_or_default(),
            1,
        )?;
    }
    Ok(())
}

/// Renders one technique on a mesh with real shadow rays, and returns its channels as the EXR
/// of ``terminator-explorer render`` holds them.
///
/// ``mesh`` is a Wavefront OBJ (.obj) or glTF 2.0 (.gltf with its buffers, or .glb) file.
/// ``camera`` is (azimuth, elevation) in degrees around the mesh (default (20, 20)),
/// ``light`` (azimuth, elevation) relative to the camera (default (80, 15)); ``scene=True``
/// reads a glTF file's own first camera, first light (directional, point or spot) and base
/// colour instead, as ``render --scene`` and Blender's glTF importer do (``camera`` or
/// ``light`` given replace the file's), and R, G and B carry the colour; ``geometry_offset``
/// True (Cycles' cutoff 0.1) or a cutoff starts shadow rays from the smooth surface;
/// ``normal_map`` or ``bump_map`` replaces the mesh's own normal texture. Returns a dict of float32 arrays of shape (size, size), row 0 on
/// top: ``R``, ``G``, ``B`` (linear, premultiplied), ``A`` (coverage), ``framework.x``,
/// ``framework.y``, ``framework.ng_wi``, ``framework.ns_wi``, ``framework.g`` (each pixel's
/// framework, averaged over its samples) and ``visibility`` (the share of its samples whose
/// shadow ray reached the light). Options as for ``g``.
#[pyfunction]
#[pyo3(signature = (
    mesh, technique, *, size=256, spp=4, camera=None, light=None, scene=false,
    geometry_offset=None, normal_map=None, bump_map=None, normal_y=None, map_strength=None,
    map_tiles=None, map_decode=None, strength=None, specular=None, exposure=0.0, **options
))]
#[allow(clippy::too_many_arguments)]
pub fn render<'py>(
    py: Python<'py>,
    mesh: PathBuf,
    technique: &Bound<'py, PyAny>,
    size: i64,
    spp: i64,
    camera: Option<&Bound<'py, PyAny>>,
    light: Option<&Bound<'py, PyAny>>,
    scene: bool,
    geometry_offset: Option<&Bound<'py, PyAny>>,
    normal_map: Option<PathBuf>,
    bump_map: Option<PathBuf>,
    normal_y: Option<String>,
    map_strength: Option<f32>,
    map_tiles: Option<u32>,
    map_decode: Option<String>,
    strength: Option<f32>,
    specular: Option<f32>,
    exposure: f32,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (technique, options) = options::one(technique, options, "render")?;
    let (size, spp) = (args::count(size, "size")?, args::count(spp, "spp")?);
    let degrees = |v: Option<&Bound<'py, PyAny>>, name: &str, what: &str| {
        v.map(|v| args::numbers::<2>(v, name, what).map(|[a, b]| (a as f32, b as f32)))
            .transpose()
    };
    let camera = degrees(camera, "camera", "(azimuth, elevation) in degrees")?;
    let light = degrees(light, "light", "(azimuth, elevation) in degrees")?;
    let params = options.params;
    let staged = scene;
    let orbit = camera.map_or_else(Orbit::default, |(azimuth, elevation)| Orbit {
        azimuth,
        elevation,
    });
    let mut view = MeshView {
        orbit,
        geometry_offset: cutoff(geometry_offset)?,
        ..MeshView::default()
    };
    view.validate().or_raise()?;
    if params.renderer == Renderer::Mitsuba && view.geometry_offset.is_some() {
        return Err(value_error(
            "geometry_offset= is not allowed with renderer='mitsuba': Mitsuba 3 has no geometry \
             offset (its shadow rays start just off the facet, on the light's side)",
        ));
    }
    let mut scene = Scene {
        surface: Surface {
            strength: strength.unwrap_or(Surface::DEFAULT_STRENGTH),
            ..Surface::default()
        },
        material: Material::with_specular(specular),
        light: light.map_or_else(Light::default, |(azimuth, elevation)| Light {
            azimuth,
            elevation,
        }),
        exposure,
        size,
        spp,
    };
    scene.validate().or_raise()?;
    if staged {
        check_scene(&mesh, specular)?;
    }
    let maps = Maps {
        normal_map,
        bump_map,
        normal_y,
        map_strength,
        map_tiles,
        map_decode,
        strength,
    };
    maps.check(None)?;
    let mut loaded = Mesh::load(&mesh).or_raise()?;
    maps.check(Some(loaded.normal_texture.is_some()))?;
    let decode = maps.decode()?;
    scene.surface.map = maps.load(decode)?;
    loaded.set_map_decode(decode);
    if scene.surface.map.is_some() && !loaded.takes_a_map() {
        return Err(value_error(
            "a map is allowed only on a mesh with texture coordinates, and this one has none",
        ));
    }
    terminator_core::memory::ensure(
        u64::from(size).pow(2) * terminator_core::memory::per_cell::SPHERE_EXR,
        || format!("a {size}-pixel render"),
    )
    .or_raise()?;
    let asset = py.detach(|| MeshAsset::new(loaded));
    let mut notes = asset.mesh.notes.clone();
    if staged {
        let keep = Keep {
            camera: camera.is_some(),
            light: light.is_some(),
        };
        let s = stage_scene(&asset, &mesh, &mut scene, &mut view, keep).or_raise()?;
        notes.extend(s.notes);
    }
    warn_notes(py, &asset.mesh.name, &notes)?;
    let channels =
        py.detach(|| render_channels(&asset, &technique, &params, &scene, &view, &no_progress));
    let side = size as usize;
    let out = PyDict::new(py);
    let planes = channels.into_exr_planes(view.tint);
    for (name, plane) in planes {
        let image =
            Array2::from_shape_vec((side, side), plane).map_err(|e| value_error(e.to_string()))?;
        out.set_item(name, image.into_pyarray(py))?;
    }
    Ok(out)
}
