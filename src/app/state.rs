//! The window's persisted settings: plain data, serde with defaults so that older or partial
//! saved state still loads, and a sanitiser so that hand-edited state cannot break the window.

use super::user::{TechniqueId, UserEntry, UserSource};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::sync::Arc;
use terminator_core::mesh::Orbit;
use terminator_core::mesh::offset;
use terminator_core::mesh::render::{MeshAsset, MeshView};
use terminator_core::mesh::staging::{Keep, Staged, stage_scene};
use terminator_core::{
    Colormap, MapKind, NormalMap, Params, Point, Quantity, Scene, SurfaceMap, Technique,
    TechniqueRef,
};

/// The key under which settings are stored in eframe's storage.
pub const STORAGE_KEY: &str = "terminator-explorer/settings";

/// Which heatmaps the centre shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum View {
    /// One technique, large.
    #[default]
    Single,
    /// Figure 1's panels (a)–(e).
    Figure1,
    /// Two techniques and their difference.
    Compare,
}

impl View {
    /// Every view, in menu order.
    pub const ALL: [View; 3] = [View::Single, View::Figure1, View::Compare];

    /// The command that shows this view (its label, tooltip and shortcut).
    pub fn command(self) -> super::commands::Command {
        use super::commands::Command;
        match self {
            View::Single => Command::ViewSingle,
            View::Figure1 => Command::ViewFigure1,
            View::Compare => Command::ViewCompare,
        }
    }
}

/// Which way the cross-section cuts the square.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Section {
    /// The quantity against y at a chosen x.
    #[default]
    AlongY,
    /// The quantity against x at a chosen y.
    AlongX,
}

/// What the panel under the heatmaps shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum BottomTab {
    /// The cross-section plot.
    #[default]
    CrossSection,
    /// The (a)–(e) row of spheres.
    SphereRow,
    /// The metrics table.
    Metrics,
    /// The talk's claims, checked.
    Claims,
    /// The talk's Figure 2 for the point under the cursor.
    Framework,
    /// The editor of user-defined techniques.
    Expression,
}

impl BottomTab {
    /// Every tab, in tab-bar order.
    pub const ALL: [BottomTab; 6] = [
        BottomTab::CrossSection,
        BottomTab::SphereRow,
        BottomTab::Metrics,
        BottomTab::Claims,
        BottomTab::Framework,
        BottomTab::Expression,
    ];

    /// The tab's title.
    pub fn label(self) -> &'static str {
        match self {
            BottomTab::CrossSection => "Cross-section",
            BottomTab::SphereRow => "Spheres (a)–(e)",
            BottomTab::Metrics => "Metrics",
            BottomTab::Claims => "Claims",
            BottomTab::Framework => "Framework (Figure 2)",
            BottomTab::Expression => "Expression",
        }
    }
}

/// The metrics table's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MetricsSettings {
    /// The guard band β, radians.
    pub guard: f32,
    /// The column the rows are sorted by, if any.
    pub sort: Option<terminator_core::metrics::Metric>,
    /// Ascending instead of descending.
    pub ascending: bool,
}

impl Default for MetricsSettings {
    fn default() -> Self {
        Self {
            guard: terminator_core::metrics::DEFAULT_GUARD,
            sort: None,
            ascending: false,
        }
    }
}

/// What the heatmaps show of the preview's lit pixels: where they fall on the square.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", from = "OverlayRepr")]
pub enum PixelOverlay {
    /// Nothing.
    #[default]
    Off,
    /// A point per lit pixel (every 4th pixel each way).
    Points,
    /// How many lit pixels fall in each part of the square, as a white veil.
    Density,
}

impl PixelOverlay {
    /// Every choice, in the order the controls offer them.
    pub const ALL: [PixelOverlay; 3] = [
        PixelOverlay::Off,
        PixelOverlay::Points,
        PixelOverlay::Density,
    ];

    /// The choice's label.
    pub fn label(self) -> &'static str {
        match self {
            PixelOverlay::Off => "Off",
            PixelOverlay::Points => "Points",
            PixelOverlay::Density => "Density",
        }
    }
}

/// How [`PixelOverlay`] reads: a name, or the boolean `scatter` of older sessions (true was
/// the points).
#[derive(Deserialize)]
#[serde(untagged)]
enum OverlayRepr {
    Scatter(bool),
    Named(OverlayName),
}

#[derive(Deserialize)]
#[serde(rename_all = "lowercase")]
enum OverlayName {
    Off,
    Points,
    Density,
}

impl From<OverlayRepr> for PixelOverlay {
    fn from(r: OverlayRepr) -> Self {
        match r {
            OverlayRepr::Scatter(false) | OverlayRepr::Named(OverlayName::Off) => PixelOverlay::Off,
            OverlayRepr::Scatter(true) | OverlayRepr::Named(OverlayName::Points) => {
                PixelOverlay::Points
            }
            OverlayRepr::Named(OverlayName::Density) => PixelOverlay::Density,
        }
    }
}

/// The user's map as the settings keep it: the file and how to use it. The texture is loaded
/// from the file at start (and whenever the user loads one); it is not saved.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MapSource {
    /// The file.
    pub path: PathBuf,
    /// A normal map (and its green convention) or a height map.
    pub kind: MapKind,
    /// K, the normal map's strength (a height map leans by the surface's bump strength).
    #[serde(default = "default_map_strength")]
    pub strength: f32,
    /// Copies across the visible half of the sphere, or across the plane.
    #[serde(default = "default_map_tiles")]
    pub tiles: u32,
    /// The loaded texture (runtime state), `None` until the file is read.
    #[serde(skip)]
    pub texture: Option<Arc<NormalMap>>,
}

fn default_map_strength() -> f32 {
    1.0
}

fn default_map_tiles() -> u32 {
    1
}

impl PartialEq for MapSource {
    /// The same file used the same way; the loaded texture does not take part.
    fn eq(&self, other: &Self) -> bool {
        self.path == other.path
            && self.kind == other.kind
            && self.strength == other.strength
            && self.tiles == other.tiles
    }
}

impl MapSource {
    /// A source for `path` at the default strength and tiles, nothing loaded yet.
    pub fn new(path: PathBuf, kind: MapKind) -> Self {
        Self {
            path,
            kind,
            strength: default_map_strength(),
            tiles: default_map_tiles(),
            texture: None,
        }
    }

    /// The map as the surface takes it, once loaded.
    pub fn surface_map(&self) -> Option<SurfaceMap> {
        self.texture.clone().map(|texture| SurfaceMap {
            texture,
            strength: self.strength,
            tiles: self.tiles,
        })
    }

    /// Pulls strength and tiles into the sliders' ranges (NaN to the default).
    fn sanitize(&mut self) {
        let k = SurfaceMap::STRENGTH;
        self.strength = if self.strength.is_finite() {
            self.strength.clamp(*k.start(), *k.end())
        } else {
            default_map_strength()
        };
        self.tiles = self
            .tiles
            .clamp(*SurfaceMap::TILES.start(), *SurfaceMap::TILES.end());
    }
}

/// The sphere preview's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PreviewSettings {
    /// Surface, material, light and exposure (the window sets size and samples itself). Its
    /// surface never holds the map; [`PreviewSettings::scene`] adds it.
    pub scene: Scene,
    /// The lit pixels over the heatmaps (sessions before the choice saved a boolean
    /// `scatter`, read as the points).
    #[serde(alias = "scatter")]
    pub overlay: PixelOverlay,
    /// The close-up of the terminator band under the selected sphere.
    pub close_up: bool,
    /// The user's map in place of the procedural bumps, on the bumps and plane surfaces (and
    /// in place of the mesh's own normal texture).
    pub map: Option<MapSource>,
    /// The user's mesh in place of the sphere.
    pub mesh: MeshSettings,
}

impl Default for PreviewSettings {
    fn default() -> Self {
        Self {
            scene: Scene::default(),
            overlay: PixelOverlay::Off,
            close_up: true,
            map: None,
            mesh: MeshSettings::default(),
        }
    }
}

impl PreviewSettings {
    /// The scene the spheres, the row, the refinement and the sphere exports render: the
    /// saved scene with the loaded map on its surface, if the surface takes one (the mesh
    /// always does).
    pub fn scene(&self) -> Scene {
        let mut scene = self.scene.clone();
        scene.surface.map = self
            .map
            .as_ref()
            .filter(|_| self.mesh.shown || scene.surface.kind.bumps())
            .and_then(MapSource::surface_map);
        scene
    }

    /// The scene and view the mesh `asset` is drawn with: the preview's own for a file that
    /// stages nothing; for one with a camera or a light, the file's stage applied
    /// ([`stage_scene`]: its base colour always, its camera and its light (in that camera's
    /// space) where the settings ask for them), with what it uses in words. A stage that
    /// cannot be drawn (a point light, a camera inside the mesh) leaves the preview's own,
    /// with the one-line reason.
    pub fn mesh_scene(
        &self,
        asset: &MeshAsset,
    ) -> (Scene, MeshView, Option<Result<Staged, String>>) {
        let (mut scene, mut view) = (self.scene(), self.mesh.view());
        let stage = &asset.mesh.stage;
        if stage.cameras.is_empty() && stage.lights.is_empty() {
            return (scene, view, None);
        }
        let keep = Keep {
            camera: !self.mesh.file_camera,
            light: !self.mesh.file_light,
        };
        let path = self
            .mesh
            .path
            .clone()
            .unwrap_or_else(|| asset.mesh.name.clone().into());
        let (mut s, mut v) = (scene.clone(), view);
        s.material.specular = false;
        match stage_scene(asset, &path, &mut s, &mut v, keep) {
            Ok(staged) => {
                (scene, view) = (s, v);
                (scene, view, Some(Ok(staged)))
            }
            Err(e) => (scene, view, Some(Err(e.to_string()))),
        }
    }

    /// The loaded map's texture, if there is one.
    pub fn texture(&self) -> Option<&Arc<NormalMap>> {
        self.map.as_ref().and_then(|m| m.texture.as_ref())
    }
}

/// The user's mesh as the settings keep it: whether the preview shows it, its file (read again
/// at start; the mesh itself is not saved), the camera's orbit and the geometry offset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MeshSettings {
    /// Whether the preview shows the mesh (the surface menu's *Mesh*) instead of the sphere.
    pub shown: bool,
    /// The mesh file last loaded, if any.
    pub path: Option<PathBuf>,
    /// Where the camera is.
    pub orbit: Orbit,
    /// Whether shadow rays leave from the geometry offset's lifted point (Hanika 2021).
    pub offset: bool,
    /// The offset's cutoff, kept while the offset is off.
    pub cutoff: f32,
    /// Whether the preview looks through the file's own camera, where it has one (a glTF
    /// scene; see [`terminator_core::mesh::staging`]).
    pub file_camera: bool,
    /// Whether the preview is lit by the file's own light, where it has one.
    pub file_light: bool,
}

impl Default for MeshSettings {
    fn default() -> Self {
        Self {
            shown: false,
            path: None,
            orbit: Orbit::default(),
            offset: false,
            cutoff: offset::DEFAULT_CUTOFF,
            file_camera: false,
            file_light: false,
        }
    }
}

impl MeshSettings {
    /// The view the core renders: the orbit, and the cutoff when the offset is on.
    pub fn view(&self) -> MeshView {
        MeshView {
            orbit: self.orbit,
            geometry_offset: self.offset.then_some(self.cutoff),
            ..MeshView::default()
        }
    }

    /// Pulls the orbit and the cutoff into range (NaN to the defaults).
    fn sanitize(&mut self) {
        let d = Self::default();
        let o = &mut self.orbit;
        o.azimuth = if o.azimuth.is_finite() {
            o.azimuth.clamp(-180.0, 180.0)
        } else {
            d.orbit.azimuth
        };
        let el = terminator_core::mesh::camera::MAX_ELEVATION;
        o.elevation = if o.elevation.is_finite() {
            o.elevation.clamp(-el, el)
        } else {
            d.orbit.elevation
        };
        let c = offset::CUTOFF;
        self.cutoff = if self.cutoff.is_finite() {
            self.cutoff.clamp(*c.start(), *c.end())
        } else {
            d.cutoff
        };
    }
}

/// Toggleable overlays on the heatmaps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct Overlays {
    /// The geometric horizon x + y = π/2.
    pub horizon: bool,
    /// For `dreamworks`, where G reaches 1: cos(x + y) = d(x).
    pub full_curve: bool,
    /// The cross at the cursor (or pinned point).
    pub cursor: bool,
}

impl Default for Overlays {
    fn default() -> Self {
        Self {
            horizon: true,
            full_curve: true,
            cursor: true,
        }
    }
}

/// Everything the window remembers between runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// The technique of the Single view and of the cross-section's highlight.
    pub technique: TechniqueId,
    /// α, δ and the two options.
    pub params: Params,
    /// G or G · cos y.
    pub quantity: Quantity,
    /// The colour map.
    pub colormap: Colormap,
    /// Cells per side of each heatmap.
    pub resolution: u32,
    /// Single or Figure 1.
    pub view: View,
    /// Overlay toggles.
    pub overlays: Overlays,
    /// The cross-section's direction.
    pub section: Section,
    /// A point pinned by clicking the heatmap, if any.
    pub pinned: Option<(f32, f32)>,
    /// The last export path typed or picked.
    pub export_path: String,
    /// The sphere preview.
    pub preview: PreviewSettings,
    /// The panel under the heatmaps.
    pub bottom_tab: BottomTab,
    /// The metrics table.
    pub metrics: MetricsSettings,
    /// The second technique of the Compare view.
    pub compare_with: TechniqueId,
    /// Show the shipped techniques beyond Figure 1 as panels (f)–(i) after (e), in the Figure 1
    /// view, the sphere row and the exported montage.
    pub extras: bool,
    /// Heatmaps at true angles (x and y to one scale, so the whole square is twice as tall as
    /// wide) instead of the talk's square panels.
    pub true_angle: bool,
    /// Which side panels are shown (the View menu's toggles).
    pub panels: SidePanels,
    /// The user-defined techniques, in the order they were added.
    pub user: Vec<UserEntry>,
}

/// The export path of fresh settings, before the export dialog proposes a name for what it
/// exports.
pub const DEFAULT_EXPORT_PATH: &str = "terminator.png";

impl Settings {
    /// The panels of the Figure 1 view and the sphere row: (a)–(e), (f)–(i) with extras, then
    /// every user technique.
    pub fn figure_techniques(&self) -> Vec<TechniqueId> {
        terminator_core::panels(self.extras, self.user_ids())
    }

    /// The techniques the readout and the cross-section list: the Figure 1 view's panels, and
    /// the selected and compared ones where they are not among them, in the order of
    /// [`Settings::all_techniques`] — (f)–(i) only with them on or one of them chosen.
    pub fn listed_techniques(&self) -> Vec<TechniqueId> {
        let panels = self.figure_techniques();
        self.all_techniques()
            .into_iter()
            .filter(|&id| {
                panels.contains(&id)
                    || id == self.technique
                    || (self.view == View::Compare && id == self.compare_with)
            })
            .collect()
    }

    /// Every technique: the built-ins in menu order, then the user techniques.
    pub fn all_techniques(&self) -> Vec<TechniqueId> {
        let mut v: Vec<TechniqueId> = Technique::ALL.map(TechniqueId::from).to_vec();
        v.extend(self.user_ids());
        v
    }

    fn user_ids(&self) -> impl Iterator<Item = TechniqueId> + '_ {
        self.user.iter().map(|e| TechniqueId::User { user: e.id })
    }

    /// The technique an id names, as the core takes it; an id that names nothing (it cannot,
    /// after [`Settings::sanitized`]) reads as `dreamworks`.
    pub fn resolve(&self, id: TechniqueId) -> TechniqueRef {
        match id {
            TechniqueId::Builtin(t) => t.into(),
            TechniqueId::User { .. } => self
                .user_entry(id)
                .and_then(UserEntry::technique)
                .unwrap_or(Technique::DreamWorks.into()),
        }
    }

    /// Each id with the technique it names.
    pub fn resolved(&self, ids: Vec<TechniqueId>) -> Vec<(TechniqueId, TechniqueRef)> {
        ids.into_iter().map(|t| (t, self.resolve(t))).collect()
    }

    /// The techniques of [`Settings::figure_techniques`], resolved.
    pub fn figure_refs(&self) -> Vec<TechniqueRef> {
        let ids = self.figure_techniques();
        ids.into_iter().map(|t| self.resolve(t)).collect()
    }

    /// The panels an exported Figure 1 holds: the view's, less the built-ins the renderer
    /// profile does not ship (greyed in the view), as the command line's `figure` makes it.
    pub fn exported_figure_refs(&self) -> Vec<TechniqueRef> {
        let ids = terminator_core::panels_under(self.params.renderer, self.extras, self.user_ids());
        ids.into_iter().map(|t| self.resolve(t)).collect()
    }

    /// The selected technique, resolved.
    pub fn selected(&self) -> TechniqueRef {
        self.resolve(self.technique)
    }

    /// A user technique's entry.
    pub fn user_entry(&self, id: TechniqueId) -> Option<&UserEntry> {
        let TechniqueId::User { user } = id else {
            return None;
        };
        self.user.iter().find(|e| e.id == user)
    }

    /// A user technique's entry, to edit.
    pub fn user_entry_mut(&mut self, id: TechniqueId) -> Option<&mut UserEntry> {
        let TechniqueId::User { user } = id else {
            return None;
        };
        self.user.iter_mut().find(|e| e.id == user)
    }

    /// Adds a user technique and selects it. `Err` is one line when the source does not compile.
    pub fn add_user(&mut self, source: UserSource) -> Result<TechniqueId, String> {
        let id = self.user.iter().map(|e| e.id + 1).max().unwrap_or(0);
        self.user.push(UserEntry::new(id, source)?);
        self.technique = TechniqueId::User { user: id };
        Ok(self.technique)
    }

    /// Removes a user technique; controls that showed it fall back to the defaults.
    pub fn remove_user(&mut self, id: TechniqueId) {
        let TechniqueId::User { user } = id else {
            return;
        };
        self.user.retain(|e| e.id != user);
        self.fix_dangling();
    }

    fn fix_dangling(&mut self) {
        let d = Settings::default();
        if matches!(self.technique, TechniqueId::User { .. })
            && self.user_entry(self.technique).is_none()
        {
            self.technique = d.technique;
        }
        if matches!(self.compare_with, TechniqueId::User { .. })
            && self.user_entry(self.compare_with).is_none()
        {
            self.compare_with = d.compare_with;
        }
    }
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            technique: Technique::DreamWorks.into(),
            params: Params::default(),
            quantity: Quantity::G,
            colormap: Colormap::Viridis,
            resolution: Settings::DEFAULT_RESOLUTION,
            view: View::Single,
            overlays: Overlays::default(),
            section: Section::AlongY,
            pinned: None,
            export_path: DEFAULT_EXPORT_PATH.to_owned(),
            preview: PreviewSettings::default(),
            bottom_tab: BottomTab::CrossSection,
            metrics: MetricsSettings::default(),
            compare_with: Technique::Chiang.into(),
            extras: false,
            true_angle: false,
            panels: SidePanels::default(),
            user: Vec::new(),
        }
    }
}

/// Whether each side panel is shown: hiding one gives its room to the heatmaps (on a small
/// screen, or once α is picked).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct SidePanels {
    /// The controls on the left.
    pub controls: bool,
    /// The preview on the right.
    pub preview: bool,
    /// The tabs under the heatmaps.
    pub bottom: bool,
    /// The tab the folded panel shows in a narrow window (see [`super::layout`]).
    pub folded: super::layout::FoldedTab,
}

impl Default for SidePanels {
    fn default() -> Self {
        Self {
            controls: true,
            preview: true,
            bottom: true,
            folded: super::layout::FoldedTab::default(),
        }
    }
}

impl Settings {
    /// The slider range of α and of δ, radians.
    pub const ANGLE_RANGE: std::ops::RangeInclusive<f32> = 0.0..=0.5;
    /// The range of grid resolutions offered.
    pub const RESOLUTION_RANGE: std::ops::RangeInclusive<u32> = 128..=2048;
    /// The default resolution.
    pub const DEFAULT_RESOLUTION: u32 = 512;

    /// Reads settings saved as JSON. `Err` carries a one-line reason; callers fall back to the
    /// defaults and tell the user.
    pub fn from_json(text: &str) -> Result<Self, String> {
        Self::from_json_noting(text).map(|(s, _)| s)
    }

    /// As [`Settings::from_json`], also saying in one line what loading dropped, if anything:
    /// user techniques whose saved version no longer compiles, drafts beyond the expression
    /// language's bounds.
    pub fn from_json_noting(text: &str) -> Result<(Self, Option<String>), String> {
        let s = serde_json::from_str::<Settings>(text)
            .map_err(|e| format!("saved settings could not be read ({e}); defaults loaded"))?;
        let (s, notes) = s.sanitized_noting();
        let note = (!notes.is_empty()).then(|| notes.join("; "));
        Ok((s, note))
    }

    /// The settings as JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Forces every field into the range the controls offer: α and δ onto the sliders (so
    /// α + δ ≤ 1 < π/2 always holds), the resolution into range, NaNs to defaults.
    pub fn sanitized(self) -> Self {
        self.sanitized_noting().0
    }

    /// As [`Settings::sanitized`], also saying what it dropped (see
    /// [`Settings::from_json_noting`]).
    fn sanitized_noting(mut self) -> (Self, Vec<String>) {
        let d = Params::default();
        let fix = |v: f32, default: f32| {
            if v.is_finite() {
                v.clamp(*Self::ANGLE_RANGE.start(), *Self::ANGLE_RANGE.end())
            } else {
                default
            }
        };
        self.params.alpha = fix(self.params.alpha, d.alpha);
        self.params.delta = fix(self.params.delta, d.delta);
        if !(self.params.offset.is_finite() && (0.0..=1.0).contains(&self.params.offset)) {
            self.params.offset = d.offset;
        }
        self.resolution = self.resolution.clamp(
            *Self::RESOLUTION_RANGE.start(),
            *Self::RESOLUTION_RANGE.end(),
        );
        if let Some((x, y)) = self.pinned
            && !(x.is_finite() && y.is_finite())
        {
            self.pinned = None;
        }
        if self.preview.scene.validate().is_err() {
            let scene = Scene::default();
            let s = &mut self.preview.scene;
            let fix =
                |v: f32, lo: f32, hi: f32, d: f32| if v.is_finite() { v.clamp(lo, hi) } else { d };
            s.surface.strength = fix(s.surface.strength, 0.0, 89.0, scene.surface.strength);
            s.surface.segments = s.surface.segments.clamp(3, 256);
            s.light.azimuth = fix(s.light.azimuth, -180.0, 180.0, scene.light.azimuth);
            s.light.elevation = fix(s.light.elevation, -90.0, 90.0, scene.light.elevation);
            s.material.roughness = fix(s.material.roughness, 0.01, 1.0, scene.material.roughness);
            s.material.albedo = fix(s.material.albedo, 0.0, 1.0, scene.material.albedo);
            s.exposure = fix(s.exposure, -10.0, 10.0, 0.0);
        }
        if !(self.metrics.guard.is_finite() && (0.0..=1.2).contains(&self.metrics.guard)) {
            self.metrics.guard = terminator_core::metrics::DEFAULT_GUARD;
        }
        self.preview.scene.size = scene_size();
        self.preview.scene.spp = 1;
        self.preview.scene.surface.map = None;
        if let Some(map) = &mut self.preview.map {
            map.sanitize();
        }
        self.preview.mesh.sanitize();
        let notes = self.sanitize_users();
        (self, notes)
    }

    /// Rebuilds the user techniques' unsaved parts and drops what cannot be used: a draft
    /// beyond the expression language's bounds (the last good version stays), an entry whose
    /// good version does not compile (hand-edited state), a repeated number. Says what it
    /// dropped, one clause each.
    fn sanitize_users(&mut self) -> Vec<String> {
        use terminator_core::expr::parse::MAX_LEN;
        let mut notes = Vec::new();
        let mut seen = std::collections::HashSet::new();
        let name_of = |e: &UserEntry| terminator_core::text::excerpt(&e.good.name, 24);
        self.user.retain_mut(|e| {
            if !seen.insert(e.id) {
                return false;
            }
            if e.draft.expr.chars().count() > MAX_LEN {
                notes.push(format!(
                    "the saved draft of '{}' is over {MAX_LEN} characters and was dropped",
                    name_of(e)
                ));
                e.draft = e.good.clone();
            }
            let ok = e.restore();
            if !ok {
                notes.push(format!(
                    "the saved technique '{}' does not compile and was dropped",
                    name_of(e)
                ));
            }
            ok
        });
        self.fix_dangling();
        notes
    }

    /// The pinned point, if any.
    pub fn pinned_point(&self) -> Option<Point> {
        self.pinned.map(|(x, y)| Point::new(x, y).clamped())
    }
}

/// The side of the window's preview spheres, in pixels.
pub const fn scene_size() -> u32 {
    256
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_exported_figure_holds_what_the_renderer_ships() {
        let mut s = Settings {
            extras: true,
            ..Settings::default()
        };
        let ids = |v: Vec<TechniqueRef>| v.iter().map(|t| t.id().to_owned()).collect::<Vec<_>>();
        assert_eq!(ids(s.exported_figure_refs()), ids(s.figure_refs()));
        s.params.renderer = terminator_core::renderer::Renderer::MoonRay;
        let shipped = s.params.renderer.ships();
        let exported = s.exported_figure_refs();
        assert_eq!(exported.len(), shipped.len());
        assert!(
            exported
                .iter()
                .all(|t| t.builtin().is_some_and(|b| shipped.contains(&b)))
        );
        // The view keeps every panel (the unshipped ones greyed).
        assert_eq!(s.figure_refs().len(), Technique::ALL.len());
    }

    #[test]
    fn round_trips_through_json() {
        let mut s = Settings::default();
        s.params.alpha = 0.2;
        s.view = View::Figure1;
        s.pinned = Some((0.5, -0.25));
        assert_eq!(Settings::from_json(&s.to_json()).unwrap(), s);
    }

    #[test]
    fn partial_state_fills_in_defaults() {
        let s = Settings::from_json(r#"{"technique":"chiang","params":{"alpha":0.3}}"#).unwrap();
        assert_eq!(s.technique, Technique::Chiang.into());
        assert_eq!(s.params.alpha, 0.3);
        assert_eq!(s.params.delta, Params::default().delta);
        assert_eq!(s.resolution, 512);
    }

    #[test]
    fn user_techniques_are_saved_with_the_session() {
        let mut s = Settings::default();
        let id = s
            .add_user(UserSource {
                expr: "max(ng_wi, 0) ^ k".into(),
                params: vec![terminator_core::expr::ParamDecl {
                    name: "k".into(),
                    min: 0.5,
                    max: 4.0,
                    default: 1.0,
                }],
                ..UserSource::default()
            })
            .unwrap();
        s.user_entry_mut(id).unwrap().values[0] = 3.0;
        s.compare_with = id;
        // A draft that does not compile is saved too, beside the good version.
        s.user_entry_mut(id).unwrap().draft.expr = "max(ng_wi,".into();
        s.user_entry_mut(id).unwrap().edited();
        let back = Settings::from_json(&s.to_json()).unwrap();
        assert_eq!(back, s);
        assert_eq!(back.technique, id);
        assert!(back.user_entry(id).unwrap().error.is_some());
        assert_eq!(back.resolve(id).user().unwrap().values, vec![3.0]);
        assert_eq!(back.figure_techniques().last(), Some(&id));
        // Removing it sends the controls that showed it back to the defaults.
        let mut gone = back.clone();
        gone.remove_user(id);
        assert_eq!(gone.technique, Settings::default().technique);
        assert_eq!(gone.compare_with, Settings::default().compare_with);
    }

    #[test]
    fn hand_edited_user_techniques_cannot_break_the_window() {
        let text = r#"{"technique":{"user":7},"user":[{"id":1,"good":{"name":"x","expr":"ng_wi +"}},{"id":2,"good":{"name":"ok","expr":"ng_wi","params":[]},"values":[5.0]}]}"#;
        let s = Settings::from_json(text).unwrap();
        assert_eq!(s.user.len(), 1, "the one that does not compile is dropped");
        assert_eq!(
            s.technique,
            Settings::default().technique,
            "a dangling id falls back"
        );
        assert_eq!(s.user[0].values, Vec::<f32>::new());
    }

    #[test]
    fn corrupt_state_is_an_error_not_a_panic() {
        for bad in ["", "{", "[1,2]", r#"{"technique":"phong"}"#, "\u{0}\u{1}"] {
            let err = Settings::from_json(bad).unwrap_err();
            assert!(err.contains("defaults loaded"), "{err}");
        }
    }

    #[test]
    fn older_sessions_scatter_reads_as_the_points() {
        let on = Settings::from_json(r#"{"preview":{"scatter":true}}"#).unwrap();
        assert_eq!(on.preview.overlay, PixelOverlay::Points);
        let off = Settings::from_json(r#"{"preview":{"scatter":false}}"#).unwrap();
        assert_eq!(off.preview.overlay, PixelOverlay::Off);
        let mut s = Settings::default();
        s.preview.overlay = PixelOverlay::Density;
        let json = s.to_json();
        assert!(json.contains(r#""overlay":"density""#), "{json}");
        assert_eq!(Settings::from_json(&json).unwrap(), s);
        assert!(Settings::default().preview.close_up);
    }

    #[test]
    fn a_saved_map_keeps_its_file_and_settings_in_range() {
        let text = r#"{"preview":{"map":{"path":"/maps/rivets.png","kind":{"normal":"dx"},"strength":50.0,"tiles":0}}}"#;
        let s = Settings::from_json(text).unwrap();
        let m = s.preview.map.as_ref().unwrap();
        assert_eq!(m.path, PathBuf::from("/maps/rivets.png"));
        assert_eq!(m.kind, MapKind::Normal(terminator_core::YConvention::Dx));
        assert_eq!((m.strength, m.tiles), (8.0, 1));
        assert!(m.texture.is_none() && s.preview.scene().surface.map.is_none());
        // Strength and tiles default when absent.
        let s =
            Settings::from_json(r#"{"preview":{"map":{"path":"h.png","kind":"height"}}}"#).unwrap();
        let m = s.preview.map.unwrap();
        assert_eq!((m.kind, m.strength, m.tiles), (MapKind::Height, 1.0, 1));
    }

    #[test]
    fn the_map_goes_on_the_surfaces_that_take_one() {
        let img = image::RgbImage::from_pixel(4, 4, image::Rgb([200, 128, 220]));
        let map = NormalMap::from_image(
            image::DynamicImage::ImageRgb8(img),
            MapKind::Height,
            "h.png".into(),
        );
        let mut p = PreviewSettings::default();
        let mut source = MapSource::new("h.png".into(), MapKind::Height);
        source.tiles = 3;
        source.texture = Some(Arc::new(map));
        p.map = Some(source);
        for (kind, takes) in [
            (terminator_core::SurfaceKind::Bumps, true),
            (terminator_core::SurfaceKind::Plane, true),
            (terminator_core::SurfaceKind::Tilt, false),
            (terminator_core::SurfaceKind::LowPoly, false),
        ] {
            p.scene.surface.kind = kind;
            let scene = p.scene();
            assert_eq!(scene.surface.map.is_some(), takes, "{kind}");
            assert!(scene.validate().is_ok(), "{kind}");
        }
        assert!(
            p.scene.surface.map.is_none(),
            "the saved scene never holds it"
        );
    }

    #[test]
    fn the_mesh_settings_are_saved_and_older_state_still_loads() {
        let old = Settings::from_json(r#"{"preview":{"close_up":false}}"#).unwrap();
        assert_eq!(old.preview.mesh, MeshSettings::default());
        assert!(!old.preview.mesh.shown && old.preview.mesh.view().geometry_offset.is_none());
        let mut s = Settings::default();
        s.preview.mesh = MeshSettings {
            shown: true,
            path: Some(PathBuf::from("/meshes/icosphere-2.obj")),
            orbit: Orbit {
                azimuth: -30.0,
                elevation: 10.0,
            },
            offset: true,
            cutoff: 0.25,
            file_camera: true,
            file_light: false,
        };
        let back = Settings::from_json(&s.to_json()).unwrap();
        assert_eq!(back.preview.mesh, s.preview.mesh);
        assert_eq!(back.preview.mesh.view().geometry_offset, Some(0.25));
        let wild =
            r#"{"preview":{"mesh":{"orbit":{"azimuth":900.0,"elevation":-95.0},"cutoff":7.0}}}"#;
        let m = Settings::from_json(wild).unwrap().preview.mesh;
        assert!(m.view().validate().is_ok() && m.cutoff == 1.0, "{m:?}");
        assert_eq!((m.orbit.azimuth, m.orbit.elevation), (180.0, -89.0));
    }

    #[test]
    fn out_of_range_values_are_pulled_in() {
        let s = Settings::from_json(r#"{"params":{"alpha":9.0,"delta":-1.0},"resolution":100000}"#)
            .unwrap();
        assert_eq!((s.params.alpha, s.params.delta), (0.5, 0.0));
        assert_eq!(s.resolution, 2048);
        assert!(s.params.validate().is_ok());
        let s = Settings::from_json(
            r#"{"preview":{"scene":{"light":{"azimuth":500.0},"surface":{"strength":-4.0}}}}"#,
        )
        .unwrap();
        assert_eq!(s.preview.scene.light.azimuth, 180.0);
        assert_eq!(s.preview.scene.surface.strength, 0.0);
        assert!(s.preview.scene.validate().is_ok());
    }
}
