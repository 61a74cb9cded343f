//! `render`: the user's own mesh with real shadow rays, one technique or the (a)–(e) row, as
//! PNG, or one technique as EXR with the framework per pixel; with `--scene`, through the
//! file's own camera, under its light and in its base colour.

use super::{
    MapArgs, ParamArgs, Pick, SPHERE_CLAMP_GRID, UserArgs, check_used, note_clamped_in, panels_for,
    parse_light, parse_pick, with_progress,
};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;
use terminator_core::export::mesh::{export_mesh, mesh_format};
use terminator_core::given_maps::MapsOn;
use terminator_core::mesh::offset::DEFAULT_CUTOFF;
use terminator_core::mesh::render::{MeshAsset, MeshView};
use terminator_core::mesh::staging::{Keep, Staged, stage_scene};
use terminator_core::mesh::{Mesh, Orbit};
use terminator_core::renderer::Renderer;
use terminator_core::{Error, GridSize, Light, Material, Scene, Surface, TechniqueRef};

/// `render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The mesh: Wavefront OBJ (.obj) or glTF 2.0 (.gltf with its buffers, or .glb).
    #[arg(
        long,
        value_name = "FILE",
        required_unless_present = "scene",
        conflicts_with = "scene"
    )]
    pub mesh: Option<PathBuf>,
    /// A glTF 2.0 scene (.gltf or .glb): the mesh seen through the file's first camera, lit
    /// by its first KHR_lights_punctual light (directional, point or spot) and drawn in its
    /// base colour (factor and texture), as Blender's glTF importer sets the file up. --camera
    /// or --light replace the file's.
    #[arg(long, value_name = "FILE")]
    pub scene: Option<PathBuf>,
    /// Technique id or alias, or `user` (not needed with --row, or with --expr or
    /// --technique-file, which it then defaults to).
    #[arg(long, short, value_name = "T", value_parser = parse_pick, required_unless_present_any = ["row", "expr", "technique_file"])]
    pub technique: Option<Pick>,
    /// A user technique: the image's technique, or with --row an image after the others.
    #[command(flatten)]
    pub user: UserArgs,
    /// Output file: .png, .svg or .pdf, or .exr for one technique (linear RGBA with the
    /// framework per pixel).
    #[arg(long, short, value_name = "FILE")]
    pub out: PathBuf,
    /// Render the row (a) None to (e) DreamWorks (and a user technique) instead of one.
    #[arg(long, conflicts_with = "technique")]
    pub row: bool,
    /// With --row, add the other shipped techniques as (f)–(i) after (e).
    #[arg(long)]
    pub extras: bool,
    /// Camera AZ,EL in degrees around the mesh: azimuth 0 on +z, +90 on +x; elevation above
    /// the horizontal plane, -89 to 89. The camera looks at the mesh's centre and frames it.
    /// [default: 20,20]
    #[arg(long, value_name = "AZ,EL", value_parser = parse_orbit, allow_hyphen_values = true)]
    pub camera: Option<Orbit>,
    /// Light direction AZ,EL in degrees, relative to the camera as on the sphere: azimuth 0
    /// from the camera, +90 from the right; elevation 0 level, +90 from above. [default:
    /// 80,15]
    #[arg(long, value_name = "AZ,EL", value_parser = parse_light, allow_hyphen_values = true)]
    pub light: Option<Light>,
    /// Start shadow rays from the smooth surface the vertex normals describe (Hanika 2021, as
    /// Blender Cycles' Shadow Terminator Geometry Offset), applied below CUTOFF (0.001 to 1;
    /// 0.1, Cycles' default, without a value).
    #[arg(long, value_name = "CUTOFF", num_args = 0..=1, default_missing_value = "0.1", value_parser = parse_cutoff)]
    pub geometry_offset: Option<f32>,
    /// A normal or height map in place of the mesh's own normal texture.
    #[command(flatten)]
    pub maps: MapArgs,
    /// With --bump-map: degrees its steepest texel leans, 0 to 89 (default 40).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub strength: Option<f32>,
    /// Add GGX specular with this roughness (0.01 to 1); diffuse only without it.
    #[arg(long, value_name = "ROUGHNESS", allow_negative_numbers = true)]
    pub specular: Option<f32>,
    /// Exposure in stops (−10 to 10).
    #[arg(
        long,
        value_name = "EV",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub exposure: f32,
    /// Side of each image in pixels, 16 to 4096.
    #[arg(long, value_name = "N", default_value_t = 512, value_parser = super::parse_image_side)]
    pub size: u32,
    /// Samples per pixel, 1 to 256.
    #[arg(long, value_name = "N", default_value_t = 4, value_parser = super::parse_spp)]
    pub spp: u32,
    /// α, δ, presets and the published options.
    #[command(flatten)]
    pub params: ParamArgs,
}

/// A cutoff, its range checked on the number as typed (in f64, so that `1e-300` is not
/// reported as the 0 an f32 would round it to).
fn parse_cutoff(s: &str) -> Result<f32, String> {
    const RANGE: &str = "the cutoff is 0.001 to 1 (Cycles' default is 0.1)";
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number: {RANGE}"))?;
    // The core's range, as typed: 0.001 to 1.
    if !(v.is_finite() && (0.001..=1.0).contains(&v)) {
        return Err(format!(
            "{} is out of range: {RANGE}",
            terminator_core::text::excerpt(s.trim(), 40)
        ));
    }
    Ok(v as f32)
}

/// Whether `path` names a glTF file by its extension.
fn is_gltf(path: &std::path::Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("gltf") || e.eq_ignore_ascii_case("glb"))
}

fn parse_orbit(s: &str) -> Result<Orbit, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

impl RenderArgs {
    /// The scene and view asked for, validated, the map loaded (the mesh is read later).
    fn scene(&self) -> Result<(Scene, MeshView), Error> {
        let mut scene = Scene {
            surface: Surface {
                strength: self.strength.unwrap_or(Surface::DEFAULT_STRENGTH),
                ..Surface::default()
            },
            material: Material::with_specular(self.specular),
            light: self.light.unwrap_or_default(),
            exposure: self.exposure,
            size: self.size,
            spp: self.spp,
        };
        scene.validate()?;
        let view = MeshView {
            orbit: self.camera.unwrap_or_default(),
            geometry_offset: self.geometry_offset,
            ..MeshView::default()
        };
        view.validate()?;
        let mesh = MapsOn::Mesh { own_texture: None };
        self.maps.check(self.strength.is_some(), mesh)?;
        self.maps.check_values()?;
        scene.surface.map = self.maps.load()?;
        Ok((scene, view))
    }

    /// Reads the mesh, or the scene and its stage into `scene` and `view`; how long it took.
    fn load(
        &self,
        scene: &mut Scene,
        view: &mut MeshView,
    ) -> Result<(MeshAsset, Option<Staged>, std::time::Duration), Error> {
        let a = self;
        if a.scene.is_some() && a.specular.is_some() {
            return Err(Error::OptionNotAllowed {
                option: "--specular",
                allowed: "not with --scene (a scene is drawn in its base colour, diffuse)",
            });
        }
        let path = a
            .mesh
            .as_ref()
            .or(a.scene.as_ref())
            .expect("clap requires one");
        if a.scene.is_some() && !is_gltf(path) {
            return Err(Error::OptionNotAllowed {
                option: "--scene",
                allowed: "a .gltf or .glb file (an OBJ has no camera or light: give it with --mesh)",
            });
        }
        let start = Instant::now();
        let mut mesh = Mesh::load(path)?;
        let own_texture = Some(mesh.normal_texture.is_some());
        a.maps
            .check(a.strength.is_some(), MapsOn::Mesh { own_texture })?;
        mesh.set_map_decode(a.maps.decode());
        let asset = MeshAsset::new(mesh);
        let loaded = start.elapsed();
        if scene.surface.map.is_some() && !asset.mesh.takes_a_map() {
            return Err(Error::OptionNotAllowed {
                option: if a.maps.normal_map.is_some() {
                    "--normal-map"
                } else {
                    "--bump-map"
                },
                allowed: "only on a mesh with texture coordinates, and this one has none",
            });
        }
        let staged = match a.scene {
            Some(_) => {
                let keep = Keep {
                    camera: a.camera.is_some(),
                    light: a.light.is_some(),
                };
                Some(stage_scene(&asset, path, scene, view, keep)?)
            }
            None => None,
        };
        Ok((asset, staged, loaded))
    }
}

/// `render`: checks everything cheap, reads the mesh, renders and writes atomically.
pub(super) fn render(a: RenderArgs) -> Result<(), Error> {
    if a.extras && !a.row {
        return Err(Error::OptionNotAllowed {
            option: "--extras",
            allowed: "only with --row (the extra images go after (e) of the row)",
        });
    }
    mesh_format(&a.out, if a.row { 2 } else { 1 })?;
    let params = a.params.params()?;
    let user = a.user.user()?;
    let techniques: Vec<TechniqueRef> = match (a.row, a.technique) {
        (false, Some(t)) => vec![t.resolve(user.as_ref())?],
        (false, None) => vec![Pick::User.resolve(user.as_ref())?],
        (true, _) => panels_for(&params, a.extras, user.as_ref()),
    };
    check_used(&user, &techniques.iter().collect::<Vec<_>>())?;
    a.params
        .check_profile(&params, &techniques.iter().collect::<Vec<_>>())?;
    if params.renderer == Renderer::Mitsuba && a.geometry_offset.is_some() {
        return Err(Error::OptionNotAllowed {
            option: "--geometry-offset",
            allowed: "not with --renderer mitsuba: Mitsuba 3 has no geometry offset (its \
                      shadow rays start just off the facet, on the light's side)",
        });
    }
    let (mut scene, mut view) = a.scene()?;
    let (asset, staged, loaded) = a.load(&mut scene, &mut view)?;
    for note in &asset.mesh.notes {
        super::output::note(&format!("{}: {note}", asset.mesh.name));
    }
    if let Some(staged) = &staged {
        for note in &staged.notes {
            super::output::note(&format!("{}: {note}", asset.mesh.name));
        }
    }
    terminator_core::memory::ensure(
        super::sphere_bytes(&a.out, a.size, techniques.len(), a.row),
        || format!("a {}-pixel render", a.size),
    )?;
    let rays = match view.geometry_offset {
        Some(c) if c == DEFAULT_CUTOFF => "geometry offset".to_owned(),
        Some(c) => format!("geometry offset, cutoff {c}"),
        None => "plain shadow rays".to_owned(),
    };
    super::output::write_then_say(
        &a.out,
        |out| {
            with_progress("writing", |report| {
                export_mesh(out, &asset, &techniques, &params, (&scene, &view), report)
            })
        },
        |what| {
            let staged = staged
                .as_ref()
                .map_or_else(String::new, |s| format!("; {}", s.summary()));
            format!(
                "wrote {} (mesh, {what}; {}, {rays}{staged}; loaded in {} ms)",
                a.out.display(),
                terminator_core::export::mesh::summary(&asset, &scene),
                loaded.as_millis()
            )
        },
    )?;
    let grid = GridSize::square(SPHERE_CLAMP_GRID)?;
    for t in techniques.iter().filter(|t| t.user().is_some()) {
        note_clamped_in(t, t.clamped_cells(grid, &params), grid, "of its heatmap");
    }
    Ok(())
}
