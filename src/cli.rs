//! The command line: clap definitions, translated into core calls.
//!
//! Every mistake in what was asked gets one line on stderr naming the bad value and what is
//! allowed, and exit code 2; a failure to write gets one line and exit code 1. Files are written
//! atomically by the core, so a failed command leaves nothing behind.

use clap::error::ErrorKind;
use clap::{Args, Parser, Subcommand};
use std::ffi::OsString;
use std::path::PathBuf;
use std::process::ExitCode;
use terminator_core::given_maps::MapsOn;

mod claims;
mod eval;
mod handout;
mod map_args;
pub mod output;
mod render;

pub use eval::EvalArgs;
pub use handout::HandoutArgs;
pub use map_args::MapArgs;
pub use render::RenderArgs;
use terminator_core::Uses;
use terminator_core::export::{self, Montage};
use terminator_core::expr::Clamped;
use terminator_core::given::{self, GivenParams};
use terminator_core::memory::{self, per_cell};
use terminator_core::metrics;
use terminator_core::renderer::Renderer;
use terminator_core::snippet::{self, Lang};
use terminator_core::{
    Colormap, Error, Field, GridSize, Light, Material, Params, Preset, Quantity, Scene, Surface,
    SurfaceKind, Technique, TechniqueRef, UserRef, Window,
};

/// See, compare and tune shadow-terminator fixes for bump and normal mapping.
///
/// With no command, opens the explorer window.
#[derive(Debug, Parser)]
#[command(name = "terminator-explorer", version, about, long_about = None)]
#[command(allow_negative_numbers = true)]
pub struct Cli {
    /// What to do; none opens the window.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Write one technique's heatmap over the (x, y) square as PNG, CSV or EXR.
    Export(ExportArgs),
    /// Write an annotated figure as PNG (or its panels as CSV columns): the Figure 1 montage,
    /// panels (a) None to (e) DreamWorks; or one technique (--technique); or two and their
    /// difference (--compare).
    Figure(FigureArgs),
    /// Render the sphere preview (one technique, or the (a)–(e) row with close-ups) as PNG, or
    /// one sphere as EXR with the framework per pixel.
    Sphere(SphereArgs),
    /// Render your own mesh (OBJ, glTF or GLB) with real shadow rays: one technique, or the
    /// (a)–(e) row, as PNG, or one technique as EXR with the framework per pixel.
    Render(RenderArgs),
    /// Evaluate G for (Ng, Ns, ωi) rows of a CSV file (or stdin): the same columns, then one
    /// per technique, as CSV (or JSON) on stdout, streamed.
    Eval(EvalArgs),
    /// Print the analysis metrics of one technique or all of them.
    Metrics(MetricsArgs),
    /// Print a self-contained shadow_terminator(ng, ns, wi) with the parameters baked in.
    Snippet(SnippetArgs),
    /// List every technique with its ids, aliases, formula and citation.
    Techniques,
    /// Write a lesson page for the classroom into a folder: index.html with the framework,
    /// Figure 1, the equations, the spheres, a cross-section, a difference map and the talk's
    /// claims checked at the given parameters; it opens offline and prints a topic a page.
    Handout(HandoutArgs),
}

/// α, δ, presets and the two published options.
#[derive(Debug, Args, Clone, Default)]
pub struct ParamArgs {
    /// α in radians (DreamWorks softening width at x = 0) [default: 0.05].
    #[arg(long, value_name = "RAD", value_parser = parse_angle, allow_negative_numbers = true)]
    pub alpha: Option<f64>,
    /// δ in radians, the lerp threshold (extra width toward x = π/2) [default: 0.1].
    #[arg(long, value_name = "RAD", value_parser = parse_angle, allow_negative_numbers = true)]
    pub delta: Option<f64>,
    /// Take α and δ from a preset: paper (0.05, 0.1), moonray (MoonRay's ISPC path: 0.02,
    /// 0.1300), moonray-scalar (its C++ path: 0.02, 0.1298), eq3 (0.05, 0); --alpha and --delta
    /// override it.
    #[arg(long, value_name = "NAME", value_parser = parse_preset)]
    pub preset: Option<Preset>,
    /// Turn off Chiang's −g³ + g² + g smoothing (chiang, sine): the talk's Eq. 1.
    #[arg(long)]
    pub no_smoothing: bool,
    /// Do not clamp Conty Estevez's α² to [0, 1]: the talk's Eq. 2.
    #[arg(long)]
    pub no_clamp: bool,
    /// s of the shading offset (shading-offset), 0 to 1 [default: 0.5].
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub offset: Option<f32>,
    /// Evaluate each technique as a renderer ships it: paper (the framework's own formulas,
    /// the default), moonray (MoonRay's ISPC path), moonray-scalar (its C++ path), cycles
    /// (Blender Cycles) or mitsuba (Mitsuba 3). A technique the renderer does not ship is
    /// refused.
    #[arg(long, value_name = "R", value_parser = parse_renderer)]
    pub renderer: Option<Renderer>,
}

impl ParamArgs {
    /// The parameters as given, for the core's checks.
    fn given(&self) -> GivenParams {
        GivenParams {
            alpha: self.alpha,
            delta: self.delta,
            preset: self.preset,
            smoothing: self.no_smoothing.then_some(false),
            clamp_alpha2: self.no_clamp.then_some(false),
            offset: self.offset,
            renderer: self.renderer,
        }
    }

    /// The parameters asked for, validated (α + δ < π/2).
    pub fn params(&self) -> Result<Params, Error> {
        self.given().params()
    }
}

fn parse_renderer(s: &str) -> Result<Renderer, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

/// A user-defined technique, from an expression or a file, and its parameter values.
#[derive(Debug, Args, Clone, Default)]
pub struct UserArgs {
    /// A user-defined technique as an expression over x, y, ng_wi, ns_wi, ng_ns, sin_x, alpha,
    /// delta and pi, e.g. "smoothstep(0, sin(alpha), ng_wi)" (functions: sin cos tan asin acos
    /// atan sqrt exp ln abs min max pow clamp lerp smoothstep step, GLSL argument orders).
    #[arg(
        long,
        value_name = "EXPR",
        conflicts_with = "technique_file",
        allow_hyphen_values = true
    )]
    pub expr: Option<String>,
    /// A user-defined technique from a TOML file (name, expr, description, [[param]]); see
    /// the examples in techniques/.
    #[arg(long, value_name = "FILE")]
    pub technique_file: Option<PathBuf>,
    /// Set a declared parameter of the technique file, NAME=VALUE (repeatable).
    #[arg(long = "param", value_name = "NAME=VALUE", value_parser = parse_assignment)]
    pub values: Vec<(String, f32)>,
}

impl UserArgs {
    /// The user technique asked for, compiled, with its parameter values checked.
    pub fn user(&self) -> Result<Option<UserRef>, Error> {
        match (&self.expr, &self.technique_file) {
            (Some(src), _) => given::user_from_expr(src, &self.values).map(Some),
            (None, Some(path)) => given::user_from_file(path, &self.values).map(Some),
            (None, None) if self.values.is_empty() => Ok(None),
            (None, None) => Err(Error::OptionNotAllowed {
                option: "--param",
                allowed: "only with --technique-file",
            }),
        }
    }
}

/// A technique named on the command line: a built-in, or `user` for the one given by
/// --expr or --technique-file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pick {
    /// A built-in technique.
    Builtin(Technique),
    /// The user technique.
    User,
}

impl Pick {
    /// The technique picked, given the user technique if any.
    pub fn resolve(self, user: Option<&UserRef>) -> Result<TechniqueRef, Error> {
        match (self, user) {
            (Pick::Builtin(t), _) => Ok(t.into()),
            (Pick::User, Some(u)) => Ok(u.clone().into()),
            (Pick::User, None) => Err(Error::NoUserTechnique("user".to_owned())),
        }
    }
}

/// A user technique that was given but that nothing picked is a mistake, not something to
/// ignore: `-t chiang --expr …` would otherwise quietly export chiang.
fn check_used(user: &Option<UserRef>, picked: &[&TechniqueRef]) -> Result<(), Error> {
    match user {
        Some(u) if !picked.iter().any(|t| t.user() == Some(u)) => Err(Error::OptionNotAllowed {
            option: "--expr/--technique-file",
            allowed: "only with a technique of `user` (-t user, or user in --compare)",
        }),
        _ => Ok(()),
    }
}

impl ParamArgs {
    /// Under a renderer profile: refuses a built-in technique the renderer does not ship, and
    /// an option given that none of `picked` reads there (see
    /// [`GivenParams::unread_under_profile`]).
    pub fn check_profile(&self, params: &Params, picked: &[&TechniqueRef]) -> Result<(), Error> {
        match self.given().unread_under_profile(params, picked)? {
            Some((option, why)) => Err(Error::IgnoredUnderRenderer {
                option: option.flag(),
                renderer: params.renderer.id(),
                why,
            }),
            None => Ok(()),
        }
    }

    /// Refuses an option given that `technique` does not read (under `params`' renderer): the
    /// snippet bakes the values it reads into the code, so an ignored one would mislead.
    pub fn check_read(&self, params: &Params, technique: &TechniqueRef) -> Result<(), Error> {
        match self.given().unread_by(params, technique) {
            Some(option) => Err(Error::NotReadBy {
                option: option.flag(),
                technique: technique.id().to_owned(),
            }),
            None => Ok(()),
        }
    }
}

/// The panels (a)… (and with `extras` the others, then the user's technique), keeping under a
/// renderer only the techniques it ships.
fn panels_for(params: &Params, extras: bool, user: Option<&UserRef>) -> Vec<TechniqueRef> {
    terminator_core::panels_under(params.renderer, extras, user.cloned().map(Into::into))
}

fn parse_pick(s: &str) -> Result<Pick, String> {
    if s.trim().eq_ignore_ascii_case("user") {
        return Ok(Pick::User);
    }
    s.parse()
        .map(Pick::Builtin)
        .map_err(|e: Error| format!("{e}, or user"))
}

/// `export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// Technique id or alias (see `techniques`), or `user` for --expr/--technique-file
    /// [default: user when one is given].
    #[arg(long, short, value_name = "T", value_parser = parse_pick, required_unless_present_any = ["expr", "technique_file"])]
    pub technique: Option<Pick>,
    /// A user-defined technique (--expr or --technique-file) and its parameter values.
    #[command(flatten)]
    pub user: UserArgs,
    /// Output file: .png (colour-mapped), .csv (x,y,value rows) or .exr (32-bit float).
    #[arg(long, short, value_name = "FILE")]
    pub out: PathBuf,
    /// Grid size, WxH cells (or N for N×N), each side 1 to 8192.
    #[arg(long, value_name = "WxH", default_value = "512x512", value_parser = parse_size, allow_hyphen_values = true)]
    pub size: GridSize,
    /// Only this window of the square, X0:X1,Y0:Y1 in radians (e.g. 0.5:0.6,0.9:1.1): the
    /// grid's cells then lie inside it; each side at least 1e-5.
    #[arg(long, value_name = "X0:X1,Y0:Y1", value_parser = parse_window, allow_hyphen_values = true)]
    pub window: Option<Window>,
    /// g (G itself) or shaded (G · cos y).
    #[arg(long, value_name = "Q", default_value = "g", value_parser = parse_quantity)]
    pub quantity: Quantity,
    /// Colour map for PNG: viridis (the default), magma, inferno, plasma, cividis, turbo, greys.
    #[arg(long, value_name = "NAME", value_parser = parse_colormap)]
    pub colormap: Option<Colormap>,
    /// α, δ, presets and the published options.
    #[command(flatten)]
    pub params: ParamArgs,
}

/// `figure`.
#[derive(Debug, Args)]
pub struct FigureArgs {
    /// Output file: .png, .svg or .pdf (the annotated figure; vector text in SVG and PDF) or
    /// .csv (x, y and a column per panel, then A − B for --compare).
    #[arg(long, short, value_name = "FILE")]
    pub out: PathBuf,
    /// One technique's annotated heatmap instead of Figure 1 (`user` for --expr or
    /// --technique-file).
    #[arg(long, short, value_name = "T", value_parser = parse_pick, conflicts_with = "compare")]
    pub technique: Option<Pick>,
    /// Two techniques A,B and their difference A − B instead of Figure 1 (either may be `user`).
    #[arg(long, value_name = "A,B", value_parser = parse_pair)]
    pub compare: Option<(Pick, Pick)>,
    /// Add the other shipped techniques as panels (f)–(i) after (e) of Figure 1.
    #[arg(long, conflicts_with_all = ["technique", "compare"])]
    pub extras: bool,
    /// A user technique: with neither --technique nor --compare it is a panel after the others.
    #[command(flatten)]
    pub user: UserArgs,
    /// g (G itself) or shaded (G · cos y).
    #[arg(long, value_name = "Q", default_value = "g", value_parser = parse_quantity)]
    pub quantity: Quantity,
    /// Side of each panel in pixels (and grid cells), 32 to 2048.
    #[arg(long, value_name = "N", default_value_t = 256, value_parser = parse_panel_side)]
    pub panel_size: u32,
    /// Only this window of the square, X0:X1,Y0:Y1 in radians: each panel shows it, its axes
    /// labelled for it (finer multiples of π, then decimal radians with degrees).
    #[arg(long, value_name = "X0:X1,Y0:Y1", value_parser = parse_window, allow_hyphen_values = true)]
    pub window: Option<Window>,
    /// Colour map for PNG: viridis (the default), magma, inferno, plasma, cividis, turbo, greys.
    #[arg(long, value_name = "NAME", value_parser = parse_colormap)]
    pub colormap: Option<Colormap>,
    /// α, δ, presets and the published options.
    #[command(flatten)]
    pub params: ParamArgs,
}

/// `snippet`.
#[derive(Debug, Args)]
pub struct SnippetArgs {
    /// Technique id or alias, or `user` [default: user when --expr or --technique-file is given].
    #[arg(long, short, value_name = "T", value_parser = parse_pick, required_unless_present_any = ["expr", "technique_file"])]
    pub technique: Option<Pick>,
    /// A user-defined technique (--expr or --technique-file) and its parameter values.
    #[command(flatten)]
    pub user: UserArgs,
    /// cpp, glsl, hlsl, osl or rust.
    #[arg(long, value_name = "LANG", default_value = "cpp", value_parser = parse_lang)]
    pub lang: Lang,
    /// Write to this file instead of standard output.
    #[arg(long, short, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// α, δ, presets and the published options.
    #[command(flatten)]
    pub params: ParamArgs,
}

fn parse_window(s: &str) -> Result<Window, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

fn parse_lang(s: &str) -> Result<Lang, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

/// `metrics`.
#[derive(Debug, Args)]
pub struct MetricsArgs {
    /// A technique id or alias, `user`, or `all` (every built-in, then the user technique).
    #[arg(long, short, value_name = "T|all", default_value = "all")]
    pub technique: String,
    /// A user-defined technique (--expr or --technique-file) and its parameter values.
    #[command(flatten)]
    pub user: UserArgs,
    /// The guard band β in radians: the loss metrics skip x + y > π/2 − β.
    #[arg(long, value_name = "RAD", default_value_t = metrics::DEFAULT_GUARD, allow_negative_numbers = true)]
    pub guard: f32,
    /// Grid cells per side, 1 to 8192.
    #[arg(long, value_name = "N", default_value_t = 512, value_parser = parse_grid_side)]
    pub size: u32,
    /// Print a JSON array instead of a table (with --claims, a JSON object).
    #[arg(long)]
    pub json: bool,
    /// Check the talk's claims instead (each a metric against a threshold, ✓ or ✗, with the
    /// number): Chiang spares the Ng side, DreamWorks leaves light away from the horizon alone, …
    #[arg(long, conflicts_with_all = ["technique", "expr", "technique_file"])]
    pub claims: bool,
    /// α, δ, presets and the published options.
    #[command(flatten)]
    pub params: ParamArgs,
}

/// One row of `metrics --json`.
#[derive(serde::Serialize)]
struct MetricsRow {
    technique: String,
    /// The renderer profile, when not the paper's.
    #[serde(skip_serializing_if = "Option::is_none")]
    renderer: Option<&'static str>,
    /// α and δ, where the technique reads them (under a renderer profile, user techniques only).
    #[serde(skip_serializing_if = "Option::is_none")]
    alpha: Option<f32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    delta: Option<f32>,
    #[serde(flatten)]
    metrics: metrics::Metrics,
}

/// The metrics table or JSON for the given techniques.
pub fn metrics_report(
    techniques: &[TechniqueRef],
    params: &Params,
    size: GridSize,
    guard: f32,
    json: bool,
) -> String {
    let rows: Vec<MetricsRow> = techniques
        .iter()
        .map(|t| {
            let paper = params.renderer == Renderer::Paper;
            let angles = paper || t.uses_under(params.renderer).alpha_delta;
            MetricsRow {
                technique: t.id().to_owned(),
                renderer: (!paper).then(|| params.renderer.id()),
                alpha: angles.then_some(params.alpha),
                delta: angles.then_some(params.delta),
                metrics: metrics::compute(t, params, size, guard),
            }
        })
        .collect();
    if json {
        return serde_json::to_string_pretty(&rows).unwrap_or_default() + "\n";
    }
    let width = rows
        .iter()
        .map(|r| r.technique.chars().count())
        .fold(12, usize::max);
    let angles = if params.renderer == Renderer::Paper {
        format!("alpha = {} rad, delta = {} rad", params.alpha, params.delta)
    } else {
        let mut a = format!("as {} ships it", params.renderer.name());
        if rows.iter().any(|r| r.alpha.is_some()) {
            a += &format!(
                " (user techniques: alpha = {} rad, delta = {} rad)",
                params.alpha, params.delta
            );
        }
        a
    };
    let mut out = format!(
        "{angles}, guard = {guard} rad, grid {size}\n\n{:<width$}",
        "technique"
    );
    for m in metrics::Metric::ALL {
        out += &format!(" {:>23}", m.name());
    }
    out += "\n";
    for r in &rows {
        out += &format!("{:<width$}", r.technique);
        for m in metrics::Metric::ALL {
            out += &format!(" {:>23.6}", m.of(&r.metrics));
        }
        out += "\n";
    }
    out
}

/// `sphere`.
#[derive(Debug, Args)]
pub struct SphereArgs {
    /// Technique id or alias, or `user` (not needed with --row, or with --expr or
    /// --technique-file, which it then defaults to).
    #[arg(long, short, value_name = "T", value_parser = parse_pick, required_unless_present_any = ["row", "expr", "technique_file"])]
    pub technique: Option<Pick>,
    /// A user technique: the sphere's technique, or with --row a sphere after the others.
    #[command(flatten)]
    pub user: UserArgs,
    /// Output file: .png, .svg or .pdf, or .exr for one sphere (linear RGBA with the framework
    /// per pixel).
    #[arg(long, short, value_name = "FILE")]
    pub out: PathBuf,
    /// bumps (a bump-mapped sphere), plane (a bump-mapped tile lit at grazing), tilt (Ns
    /// tilted by one x toward the light) or lowpoly (coarse facets with interpolated normals).
    #[arg(long, value_name = "S", default_value = "bumps", value_parser = parse_surface)]
    pub surface: SurfaceKind,
    /// Degrees: the largest ∠(Ns, Ng) for bumps and bump maps (default 40), the tilt x for tilt
    /// (default 40); 0 to 89. Not with --normal-map, whose lean is --map-strength.
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub strength: Option<f32>,
    /// A normal or height map, and its settings.
    #[command(flatten)]
    pub maps: MapArgs,
    /// Facets around the equator for lowpoly, 3 to 256.
    #[arg(long, value_name = "N", value_parser = parse_segments)]
    pub segments: Option<u32>,
    /// Seed of the bump field (bumps and plane).
    #[arg(long, value_name = "N", value_parser = parse_seed)]
    pub seed: Option<u64>,
    /// Light direction AZ,EL in degrees: azimuth 0 from the camera, +90 from the right, −90
    /// from the left; elevation 0 level, +90 from above.
    #[arg(long, value_name = "AZ,EL", default_value = "80,15", value_parser = parse_light, allow_hyphen_values = true)]
    pub light: Light,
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
    /// Side of each sphere image in pixels, 16 to 4096.
    #[arg(long, value_name = "N", default_value_t = 256, value_parser = parse_image_side)]
    pub size: u32,
    /// Samples per pixel, 1 to 256.
    #[arg(long, value_name = "N", default_value_t = 16, value_parser = parse_spp)]
    pub spp: u32,
    /// Render the row (a) None to (e) DreamWorks (and a user technique) instead of one technique.
    #[arg(long, conflicts_with = "technique")]
    pub row: bool,
    /// With --row, add the other shipped techniques as (f)–(i) after (e).
    #[arg(long)]
    pub extras: bool,
    /// With --row, leave out the second row of close-ups of the terminator band.
    #[arg(long)]
    pub no_close_up: bool,
    /// α, δ, presets and the published options.
    #[command(flatten)]
    pub params: ParamArgs,
}

impl SphereArgs {
    /// Refuses the map options that would be ignored (see [`MapArgs::check`]), and a map on
    /// a surface that takes none.
    fn check_map_options(&self) -> Result<(), Error> {
        self.maps.check(self.strength.is_some(), MapsOn::Sphere)?;
        let m = &self.maps;
        let mapped = m.normal_map.is_some() || m.bump_map.is_some();
        let kind = self.surface;
        if self.segments.is_some() && kind != SurfaceKind::LowPoly {
            return Err(Error::OptionNotAllowed {
                option: "--segments",
                allowed: "only with --surface lowpoly (the facets of the low-poly sphere)",
            });
        }
        if self.seed.is_some() && (!kind.bumps() || mapped) {
            return Err(Error::OptionNotAllowed {
                option: "--seed",
                allowed: "only with the procedural bumps (--surface bumps or plane, no map)",
            });
        }
        if self.strength.is_some() && kind == SurfaceKind::LowPoly {
            return Err(Error::OptionNotAllowed {
                option: "--strength",
                allowed: "only with --surface bumps, plane or tilt (lowpoly's facets have no lean)",
            });
        }
        if (m.normal_map.is_some() || m.bump_map.is_some()) && !self.surface.bumps() {
            let option = if m.normal_map.is_some() {
                "--normal-map"
            } else {
                "--bump-map"
            };
            return Err(Error::OptionNotAllowed {
                option,
                allowed: "only with --surface bumps (the sphere) or plane, not tilt or lowpoly",
            });
        }
        Ok(())
    }

    /// The scene asked for, validated, with its map loaded.
    pub fn scene(&self) -> Result<Scene, Error> {
        let mut scene = Scene {
            surface: Surface {
                kind: self.surface,
                strength: self.strength.unwrap_or(Surface::DEFAULT_STRENGTH),
                segments: self.segments.unwrap_or(Surface::default().segments),
                seed: self.seed.unwrap_or(Surface::default().seed),
                map: None,
            },
            material: Material::with_specular(self.specular),
            light: self.light,
            exposure: self.exposure,
            size: self.size,
            spp: self.spp,
        };
        scene.validate()?;
        // The cheap checks first, so a bad flag is named before a large map is read.
        self.check_map_options()?;
        self.maps.check_values()?;
        scene.surface.map = self.maps.load()?;
        Ok(scene)
    }
}

fn parse_surface(s: &str) -> Result<SurfaceKind, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

fn parse_light(s: &str) -> Result<Light, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

fn parse_assignment(s: &str) -> Result<(String, f32), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("expected NAME=VALUE, got '{s}'"))?;
    if name.trim().is_empty() {
        return Err(format!(
            "expected NAME=VALUE with a name before '=', got '{s}'"
        ));
    }
    let v = value
        .trim()
        .parse::<f32>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("'{value}' is not a finite number"))?;
    Ok((name.trim().to_owned(), v))
}

fn parse_pair(s: &str) -> Result<(Pick, Pick), String> {
    let (a, b) = s
        .split_once(',')
        .ok_or_else(|| format!("expected two techniques as A,B, got '{s}'"))?;
    Ok((parse_pick(a)?, parse_pick(b)?))
}

fn parse_preset(s: &str) -> Result<Preset, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

fn parse_quantity(s: &str) -> Result<Quantity, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

fn parse_colormap(s: &str) -> Result<Colormap, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

fn parse_size(s: &str) -> Result<GridSize, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

/// A whole number within `range`; the message names the range (clap's own names the type's).
fn whole(s: &str, what: &str, range: std::ops::RangeInclusive<u64>) -> Result<u64, String> {
    match s.trim().parse::<u64>() {
        Ok(v) if range.contains(&v) => Ok(v),
        _ => Err(format!(
            "{what} {} is not a whole number from {} to {}",
            s.trim(),
            range.start(),
            range.end()
        )),
    }
}

/// A whole number within a `u32` range.
fn whole32(s: &str, what: &str, range: std::ops::RangeInclusive<u32>) -> Result<u32, String> {
    let wide = u64::from(*range.start())..=u64::from(*range.end());
    whole(s, what, wide).map(|v| v as u32)
}

/// An image's side in pixels (the sphere, the row, the mesh).
pub(crate) fn parse_image_side(s: &str) -> Result<u32, String> {
    whole32(s, "size", Scene::SIZES)
}

/// Samples per pixel.
pub(crate) fn parse_spp(s: &str) -> Result<u32, String> {
    whole32(s, "spp", Scene::SPP)
}

/// Facets around a low-poly sphere's equator.
fn parse_segments(s: &str) -> Result<u32, String> {
    whole32(s, "segments", Surface::SEGMENTS)
}

/// A figure panel's side.
pub(crate) fn parse_panel_side(s: &str) -> Result<u32, String> {
    whole32(s, "panel size", Montage::MIN_PANEL..=Montage::MAX_PANEL)
}

/// A square grid's side (a number out of range gets the grid's own message).
fn parse_grid_side(s: &str) -> Result<u32, String> {
    let side = whole32(s, "size", 0..=u32::MAX)?;
    GridSize::square(side).map_err(|e| e.to_string())?;
    Ok(side)
}

/// A seed: any whole number that fits 64 bits.
fn parse_seed(s: &str) -> Result<u64, String> {
    whole(s, "seed", 0..=u64::MAX)
}

/// An angle as typed, in f64, so that α + δ is checked on what the user wrote, not on its f32
/// rounding.
fn parse_angle(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err("expected a finite angle in radians, at least 0".to_owned()),
    }
}

/// Folds a clap error into one line: its first paragraph, whitespace collapsed.
fn one_line(err: &clap::Error) -> String {
    let text = err.render().to_string();
    let first = text.split("\n\n").next().unwrap_or(&text);
    first.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// What `main` should do after parsing.
pub enum Parsed {
    /// Run a subcommand (or open the window for `None`); boxed, as commands are large.
    Run(Option<Box<Command>>),
    /// Parsing ended the program (help, version, or a usage error already reported).
    Exit(ExitCode),
}

/// Parses arguments, printing help or a one-line usage error as needed.
pub fn parse<I, T>(args: I) -> Parsed
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    match Cli::try_parse_from(args) {
        Ok(cli) => Parsed::Run(cli.command.map(Box::new)),
        Err(err) => match err.kind() {
            // Help and version go to standard output, and a write that fails there (a full
            // disk) is exit 1, as for any other output; a closed pipe is not a failure.
            ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                let text = if std::io::IsTerminal::is_terminal(&std::io::stdout()) {
                    err.render().ansi().to_string()
                } else {
                    err.render().to_string()
                };
                match output::say(&text) {
                    Ok(()) => Parsed::Exit(ExitCode::SUCCESS),
                    Err(e) => {
                        output::error(&e.to_string());
                        Parsed::Exit(ExitCode::from(1))
                    }
                }
            }
            _ => {
                output::to_stderr(&terminator_core::text::message_line(&one_line(&err)));
                Parsed::Exit(ExitCode::from(2))
            }
        },
    }
}

/// Runs a subcommand, reporting any error as one line; returns the exit code.
pub fn run(command: Command) -> ExitCode {
    match execute(command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            output::error(&err.to_string());
            ExitCode::from(if err.is_usage() { 2 } else { 1 })
        }
    }
}

fn execute(command: Command) -> Result<(), Error> {
    // Where memory is short, the loops run on this thread alone instead of panicking.
    memory::start_threads();
    match command {
        Command::Export(a) => export(a),
        Command::Figure(a) => figure(a),
        Command::Sphere(a) => sphere(a),
        Command::Render(a) => render::render(a),
        Command::Eval(a) => eval::eval(a),
        Command::Metrics(a) => metrics_command(a),
        Command::Snippet(a) => snippet_command(a),
        Command::Techniques => output::say(&techniques_listing()),
        Command::Handout(a) => handout::handout(a),
    }
}

/// `export`: one heatmap as PNG, CSV or EXR.
fn export(a: ExportArgs) -> Result<(), Error> {
    let params = a.params.params()?;
    let user = a.user.user()?;
    let technique = a.technique.unwrap_or(Pick::User).resolve(user.as_ref())?;
    check_used(&user, &[&technique])?;
    a.params.check_profile(&params, &[&technique])?;
    let colormap = colours_for(&a.out, a.colormap)?;
    let field = Field::new(&technique, params, a.quantity);
    let size = a.size.with_window(a.window.unwrap_or_default());
    if let Ok(format) = export::Format::from_path(&a.out) {
        let per = match format {
            export::Format::Exr => per_cell::GRID_EXR,
            export::Format::Csv => per_cell::GRID_CSV,
            _ if technique.user().is_some() => per_cell::GRID_PNG,
            _ => 0,
        };
        let cells = u64::from(size.width) * u64::from(size.height);
        memory::ensure(cells * per, || format!("a {} {format}", a.size))?;
    }
    let window = a
        .window
        .map_or_else(String::new, |w| format!(" over the window {w}"));
    let (_, clamped) = output::write_then_say(
        &a.out,
        |out| export::export_grid_to(out, &field, size, colormap),
        |(format, _)| {
            format!(
                "wrote {} ({}, {} cells{window}, {} {})",
                a.out.display(),
                format,
                a.size,
                technique,
                a.quantity
            )
        },
    )?;
    note_clamped(&technique, clamped, a.size);
    Ok(())
}

/// The colour map for an output: the one given (only a PNG has colours), else viridis.
fn colours_for(out: &std::path::Path, given: Option<Colormap>) -> Result<Colormap, Error> {
    // A bad extension is the writer's to name.
    let values = matches!(
        export::Format::from_path(out),
        Ok(export::Format::Csv | export::Format::Exr)
    );
    match given {
        Some(_) if values => Err(Error::OptionNotAllowed {
            option: "--colormap",
            allowed: "only with a .png output (CSV and EXR hold the values themselves)",
        }),
        Some(c) => Ok(c),
        None => Ok(Colormap::Viridis),
    }
}

/// `figure`: an annotated figure as PNG, SVG or PDF, or its panels as CSV.
fn figure(a: FigureArgs) -> Result<(), Error> {
    let format = export::figure_format(&a.out)?;
    let p = a.params.params()?;
    let user = a.user.user()?;
    let (q, c, n) = (a.quantity, colours_for(&a.out, a.colormap)?, a.panel_size);
    let (montage, what) = match (a.technique, a.compare) {
        (Some(t), _) => {
            let t = t.resolve(user.as_ref())?;
            let what = t.id().to_owned();
            (Montage::single(t, p, q, c, n)?, what)
        }
        (None, Some((x, y))) => {
            let (x, y) = (x.resolve(user.as_ref())?, y.resolve(user.as_ref())?);
            let what = format!("{x} vs {y}");
            (Montage::compare(x, y, p, q, c, n)?, what)
        }
        (None, None) => {
            let mut m = Montage::figure_1(p, q, c, n)?;
            m.techniques = panels_for(&p, a.extras, user.as_ref());
            let mut what = "Figure 1".to_owned();
            if let Some(u) = &user {
                what += &format!(" and {}", u.technique.name);
            }
            (m, what)
        }
    };
    check_used(&user, &montage.techniques.iter().collect::<Vec<_>>())?;
    a.params
        .check_profile(&p, &montage.techniques.iter().collect::<Vec<_>>())?;
    let montage = Montage {
        window: a.window.unwrap_or_default(),
        ..montage
    };
    let panels = montage.techniques.len() + usize::from(montage.difference.is_some());
    let per = match format {
        export::Format::Svg | export::Format::Pdf => per_cell::FIGURE_VECTOR,
        _ => per_cell::FIGURE,
    };
    memory::ensure(u64::from(n).pow(2) * panels as u64 * per, || {
        format!("a figure of {panels} {n}-pixel panels")
    })?;
    let cells = if format == export::Format::Csv {
        "cell"
    } else {
        "px"
    };
    let window = a
        .window
        .map_or_else(String::new, |w| format!(", window {w}"));
    let clamped = output::write_then_say(
        &a.out,
        |out| export::export_montage_to(out, &montage),
        |_| {
            format!(
                "wrote {} ({what}, {n} {cells} panels{window})",
                a.out.display()
            )
        },
    )?;
    for (t, c) in montage.techniques.iter().zip(clamped) {
        note_clamped(t, c, GridSize::square(n)?.with_window(montage.window));
    }
    Ok(())
}

/// `sphere`: the preview of one technique or the row.
fn sphere(a: SphereArgs) -> Result<(), Error> {
    // clap counts --row's default as present, so `requires` cannot say this.
    if a.extras && !a.row {
        return Err(Error::OptionNotAllowed {
            option: "--extras",
            allowed: "only with --row (the extra spheres go after (e) of the row)",
        });
    }
    if a.no_close_up && !a.row {
        return Err(Error::OptionNotAllowed {
            option: "--no-close-up",
            allowed: "only with --row (a single sphere has no close-up)",
        });
    }
    export::sphere::sphere_format(&a.out, if a.row { 2 } else { 1 })?;
    let params = a.params.params()?;
    let scene = a.scene()?;
    let user = a.user.user()?;
    let techniques: Vec<TechniqueRef> = match (a.row, a.technique) {
        (false, Some(t)) => vec![t.resolve(user.as_ref())?],
        (false, None) => vec![Pick::User.resolve(user.as_ref())?],
        (true, _) => panels_for(&params, a.extras, user.as_ref()),
    };
    check_used(&user, &techniques.iter().collect::<Vec<_>>())?;
    a.params
        .check_profile(&params, &techniques.iter().collect::<Vec<_>>())?;
    let options = export::sphere::SphereOptions {
        close_ups: !a.no_close_up,
    };
    memory::ensure(
        sphere_bytes(&a.out, a.size, techniques.len(), a.row),
        || format!("a {}-pixel sphere", a.size),
    )?;
    output::write_then_say(
        &a.out,
        |out| {
            with_progress("writing PNG", |report| {
                export::sphere::export_sphere_with(
                    out,
                    &techniques,
                    &params,
                    &scene,
                    options,
                    report,
                )
            })
        },
        |what| {
            format!(
                "wrote {} (sphere, {what}; {})",
                a.out.display(),
                scene.surface.summary()
            )
        },
    )?;
    // A sphere samples G anywhere on the square; the heatmap's cells say how often the user's
    // expression leaves [0, 1] there.
    let grid = GridSize::square(SPHERE_CLAMP_GRID)?;
    for t in techniques.iter().filter(|t| t.user().is_some()) {
        note_clamped_in(t, t.clamped_cells(grid, &params), grid, "of its heatmap");
    }
    Ok(())
}

/// Runs `work` with a progress bar on a terminal (nothing when stderr is a file or a pipe),
/// showing `last` once every step is done (the file is written after the last step).
fn with_progress<T>(
    last: &'static str,
    work: impl FnOnce(terminator_core::shading::preview::Progress) -> T,
) -> T {
    if !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        return work(&export::sphere::no_progress);
    }
    let style = indicatif::ProgressStyle::with_template(
        "{msg} [{bar:40}] {percent:>3}% {elapsed} elapsed, {eta} left",
    )
    .expect("a valid template")
    .progress_chars("=> ");
    let bar = indicatif::ProgressBar::new(0)
        .with_style(style)
        .with_message("rendering");
    let report = |done: u64, total: u64| {
        bar.set_length(total);
        bar.set_position(done);
        if done == total {
            bar.set_message(last);
        }
    };
    let out = work(&report);
    bar.finish_and_clear();
    out
}

/// Refuses an option `metrics --claims` would ignore: one that no technique the claims judge
/// reads under the renderer (the shading offset, which none of them is; under a renderer, α
/// and δ where its code has them built in; …), as every other command refuses what it does
/// not read.
fn check_claims_options(given: &ParamArgs, params: &Params) -> Result<(), Error> {
    let judged: Vec<TechniqueRef> = terminator_core::claims::TECHNIQUES
        .iter()
        .map(|&t| t.into())
        .collect();
    match given
        .given()
        .unread_by_any(params, &judged.iter().collect::<Vec<_>>())
    {
        Some(option) => Err(Error::OptionNotAllowed {
            option: option.flag(),
            allowed: "only where a technique the claims judge reads it, and none does under \
                      this renderer (it would change nothing)",
        }),
        None => Ok(()),
    }
}

/// `metrics`: the table or JSON.
fn metrics_command(a: MetricsArgs) -> Result<(), Error> {
    let user = a.user.user()?;
    let params = a.params.params()?;
    let cells = u64::from(a.size).pow(2);
    let grids = memory::threads() as u64 + 1;
    let need = || {
        memory::ensure(cells * per_cell::METRICS * grids, || {
            format!("the metrics on a {0}x{0} grid", a.size)
        })
    };
    if a.claims {
        check_claims_options(&a.params, &params)?;
        metrics::validate_guard(a.guard)?;
        let size = GridSize::square(a.size)?;
        need()?;
        return output::say(&claims::claims_report(&params, size, a.guard, a.json));
    }
    let techniques: Vec<TechniqueRef> = if a.technique.trim().eq_ignore_ascii_case("all") {
        panels_for(&params, true, user.as_ref())
    } else {
        let pick = parse_pick(&a.technique).map_err(|_| Error::UnknownChoice {
            name: "technique",
            value: a.technique.clone(),
            allowed: "all, user, or a technique id or alias (see `techniques`)",
        })?;
        vec![pick.resolve(user.as_ref())?]
    };
    check_used(&user, &techniques.iter().collect::<Vec<_>>())?;
    a.params
        .check_profile(&params, &techniques.iter().collect::<Vec<_>>())?;
    metrics::validate_guard(a.guard)?;
    let size = GridSize::square(a.size)?;
    need()?;
    output::say(&metrics_report(&techniques, &params, size, a.guard, a.json))?;
    // The metrics sum over the same grid, so its clamped cells are the ones that counted.
    for t in techniques.iter().filter(|t| t.user().is_some()) {
        note_clamped(t, t.clamped_cells(size, &params), size);
    }
    Ok(())
}

/// What a sphere or mesh image's buffers take at most (see [`per_cell`]): `n` pictures of
/// `size`², with as many close-ups in a row.
pub(crate) fn sphere_bytes(out: &std::path::Path, size: u32, n: usize, row: bool) -> u64 {
    let per = match export::Format::from_path(out) {
        Ok(export::Format::Exr) => per_cell::SPHERE_EXR,
        _ => per_cell::SPHERE_PNG,
    };
    let pictures = if row { 2 * n as u64 } else { n as u64 };
    u64::from(size).pow(2) * pictures * per
}

/// `snippet`: the code, printed or written.
fn snippet_command(a: SnippetArgs) -> Result<(), Error> {
    let user = a.user.user()?;
    let technique = a.technique.unwrap_or(Pick::User).resolve(user.as_ref())?;
    check_used(&user, &[&technique])?;
    let params = a.params.params()?;
    a.params.check_profile(&params, &[&technique])?;
    a.params.check_read(&params, &technique)?;
    let code = snippet::snippet(&technique, &params, a.lang);
    match &a.out {
        Some(path) => {
            output::write_then_say(
                path,
                |out| out.write(|f| f.write_all(code.as_bytes())),
                |()| {
                    format!(
                        "wrote {} ({} {})",
                        path.display(),
                        a.lang.label(),
                        technique
                    )
                },
            )?;
        }
        None => output::say(&code)?,
    }
    Ok(())
}

/// The heatmap a `sphere` of a user technique checks for clamped values: 256² cells.
const SPHERE_CLAMP_GRID: u32 = 256;

/// Tells, on stderr, how many cells of a user technique's grid were clamped into [0, 1].
fn note_clamped(technique: &TechniqueRef, clamped: Clamped, size: GridSize) {
    note_clamped_in(technique, clamped, size, "");
}

/// [`note_clamped`], saying which grid (`of`, e.g. "of its heatmap"; empty for the output's).
fn note_clamped_in(technique: &TechniqueRef, clamped: Clamped, size: GridSize, of: &str) {
    if let Some(note) = clamped.note(technique.id(), size.cells(), of) {
        output::note(&note);
    }
}

/// The options a technique reading `uses` takes, for the listing: "--alpha, --delta (or
/// --preset)", or "none of the shared options".
fn reads_options(uses: Uses) -> String {
    let mut options = Vec::new();
    if uses.alpha_delta {
        options.push("--alpha, --delta (or --preset)");
    }
    if uses.smoothing {
        options.push("--no-smoothing");
    }
    if uses.clamp_alpha2 {
        options.push("--no-clamp");
    }
    if uses.offset {
        options.push("--offset");
    }
    if options.is_empty() {
        "none of the shared options".to_owned()
    } else {
        options.join(", ")
    }
}

/// The `techniques` listing.
pub fn techniques_listing() -> String {
    let mut out = String::new();
    for t in Technique::ALL {
        let panel = if t.in_figure_1() {
            format!("  [Figure 1({})]", t.figure_letter())
        } else {
            format!("  [extra panel ({})]", t.figure_letter())
        };
        out += &format!("{}  {}{}\n", t.id(), t.name(), panel);
        if !t.aliases().is_empty() {
            out += &format!("    aliases:  {}\n", t.aliases().join(", "));
        }
        if let Some(m) = t.moonray_name() {
            out += &format!("    MoonRay:  shadow_terminator_fix = {m}\n");
        }
        out += &format!("    formula:  {}\n", t.formula());
        out += &format!("    reads:    {}\n", reads_options(t.uses()));
        out += &format!("    source:   {}\n\n", t.citation());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn preset_then_overrides() {
        let a = ParamArgs {
            preset: Some(Preset::Eq3),
            alpha: Some(0.2),
            ..Default::default()
        };
        let p = a.params().unwrap();
        assert_eq!((p.alpha, p.delta), (0.2, 0.0));
    }

    #[test]
    fn angle_sum_is_checked_after_combining() {
        let a = ParamArgs {
            alpha: Some(1.0),
            delta: Some(0.6),
            ..Default::default()
        };
        assert!(matches!(a.params(), Err(Error::AngleSumTooLarge { .. })));
    }

    #[test]
    fn clap_definition_is_consistent() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
    }
}
