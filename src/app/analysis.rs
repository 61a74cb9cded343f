//! What the window works out from the one-sample spheres (or mesh) besides their pixels, off
//! the UI thread: for every technique of the preview, the share of the lit pixels it changes
//! against `harsh` ([`terminator_core::shading::changes`], on a mesh
//! [`terminator_core::mesh::linked`]); the density of the lit pixels over the
//! heatmaps' square ([`Density`]); and the close-ups of the terminator band
//! ([`terminator_core::shading::close_up`]) of the spheres that show one.
//!
//! Together they take tens of milliseconds (a close-up renders its square of the surface again,
//! three times finer, and the changes shade every technique once more), too long for a frame,
//! so one worker thread does them for the newest key while
//! the window keeps showing the last results; results for a key that has gone stale are shown
//! until the fresh ones land, and the next job starts at once.

use super::preview_geometry::{PreviewGeometry, PreviewKey};
use super::user::TechniqueId;
use egui::{Color32, ColorImage, Context, TextureHandle, TextureId, TextureOptions};
use std::collections::HashMap;
use std::sync::mpsc::{Receiver, channel};
use terminator_core::shading::changes::Changes;
use terminator_core::shading::close_up::render_close_up;
use terminator_core::shading::density::Density;
use terminator_core::shading::preview::no_progress;

/// Bins of the density across (x ∈ [0, π/2]).
pub const DENSITY_COLUMNS: usize = 64;
/// Bins of the density up (y ∈ [−π/2, π/2]).
pub const DENSITY_ROWS: usize = 128;
/// The opacity of the density's fullest bin, of 255.
pub const DENSITY_ALPHA: f32 = 220.0;
/// The density's colour: a hot pink that none of the colour maps holds, so it reads over the
/// dark and the bright end of each alike.
pub const DENSITY_COLOUR: [u8; 3] = [255, 40, 140];

/// Everything the analysis depends on: the spheres' key and the close-ups wanted.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalysisKey {
    /// The spheres: scene (with the map), parameters and techniques.
    pub preview: PreviewKey,
    /// The techniques whose close-ups are wanted (none with the close-up off).
    pub close_ups: Vec<TechniqueId>,
}

/// What a job sends back.
struct Output {
    changes: Vec<(TechniqueId, Changes)>,
    density: Density,
    density_image: ColorImage,
    close_ups: Vec<(TechniqueId, ColorImage)>,
}

/// The density as an image: [`DENSITY_COLOUR`], its opacity [`DENSITY_ALPHA`] times the bin's
/// level (0 in an empty bin), row 0 at the top (y = π/2), as the heatmaps are.
pub fn density_image(density: &Density) -> ColorImage {
    let pixels = density
        .levels()
        .into_iter()
        .map(|l| density_colour((DENSITY_ALPHA * l).round().clamp(0.0, 255.0) as u8))
        .collect();
    ColorImage::new([density.columns, density.rows], pixels)
}

/// [`DENSITY_COLOUR`] at opacity `alpha`.
fn density_colour(alpha: u8) -> Color32 {
    let [r, g, b] = DENSITY_COLOUR;
    Color32::from_rgba_unmultiplied(r, g, b, alpha)
}

/// Runs the analysis of `key` on the one-sample geometry of its scene (sphere or mesh; a mesh
/// has no close-ups).
fn analyse(geometry: &PreviewGeometry, key: &AnalysisKey) -> Output {
    let (p, scene) = (&key.preview.params, &key.preview.scene);
    let harsh = geometry.baseline(p, scene);
    let changes = key
        .preview
        .techniques
        .iter()
        .map(|(id, t)| {
            let radiance = geometry.shade(t, p, scene);
            let c = geometry.changes(t, (p, scene), &radiance, &harsh);
            (*id, c)
        })
        .collect();
    let points = geometry.points(&scene.light, 1);
    let density = Density::of(&points, DENSITY_COLUMNS, DENSITY_ROWS);
    let density_image = density_image(&density);
    let sphere = matches!(geometry, PreviewGeometry::Sphere(_));
    let close_ups = key
        .close_ups
        .iter()
        .filter(|_| sphere)
        .filter_map(|id| key.preview.techniques.iter().find(|(t, _)| t == id))
        .map(|(id, t)| {
            let img = render_close_up(t, p, scene, &no_progress);
            let size = [img.width() as usize, img.height() as usize];
            (*id, ColorImage::from_rgb(size, img.as_raw()))
        })
        .collect();
    Output {
        changes,
        density,
        density_image,
        close_ups,
    }
}

/// The results on screen and the key they are for.
struct Done {
    key: AnalysisKey,
    changes: Vec<(TechniqueId, Changes)>,
    density: Density,
    density_texture: TextureHandle,
}

/// The analysis' results and its worker.
#[derive(Default)]
pub struct Analyses {
    done: Option<Done>,
    close_ups: HashMap<TechniqueId, TextureHandle>,
    job: Option<(AnalysisKey, Receiver<Output>)>,
    wanted: Option<AnalysisKey>,
    /// How many analyses have landed (for tests).
    pub runs: u64,
}

impl Analyses {
    /// Works towards results for `key`: takes in a finished job, and starts one for `key` if
    /// none is running and the results are not already for it. `geometry` is the one-sample
    /// geometry of `key`'s scene, sphere or mesh (nothing starts without it).
    pub fn ensure(&mut self, ctx: &Context, geometry: Option<PreviewGeometry>, key: AnalysisKey) {
        self.poll(ctx);
        let fresh = self.done.as_ref().is_some_and(|d| d.key == key);
        self.wanted = Some(key.clone());
        if fresh || self.job.is_some() {
            return;
        }
        let (scene, mesh) = (&key.preview.scene, key.preview.mesh.as_ref());
        let Some(geometry) = geometry.filter(|g| g.fits(scene, mesh, 1)) else {
            return;
        };
        let (tx, rx) = channel();
        let (job_key, repaint) = (key.clone(), ctx.clone());
        super::jobs::spawn(move || {
            let out = analyse(&geometry, &job_key);
            // The window may have closed meanwhile; then nobody is waiting.
            let _ = tx.send(out);
            repaint.request_repaint();
        });
        self.job = Some((key, rx));
    }

    fn poll(&mut self, ctx: &Context) {
        let Some((key, rx)) = &self.job else { return };
        let Ok(out) = rx.try_recv() else { return };
        let key = key.clone();
        self.job = None;
        self.runs += 1;
        let options = TextureOptions::NEAREST;
        let density_texture = match self.done.take() {
            Some(d) => {
                let mut t = d.density_texture;
                t.set(out.density_image, options);
                t
            }
            None => ctx.load_texture("lit-pixel-density", out.density_image, options),
        };
        let wanted: Vec<TechniqueId> = out.close_ups.iter().map(|(id, _)| *id).collect();
        self.close_ups.retain(|id, _| wanted.contains(id));
        for (id, image) in out.close_ups {
            match self.close_ups.get_mut(&id) {
                Some(t) => t.set(image, TextureOptions::LINEAR),
                None => {
                    let name = format!("close-up-{}", id.key());
                    let t = ctx.load_texture(name, image, TextureOptions::LINEAR);
                    self.close_ups.insert(id, t);
                }
            }
        }
        self.done = Some(Done {
            key,
            changes: out.changes,
            density: out.density,
            density_texture,
        });
        // The next key's job starts in the next frame's `ensure`.
        ctx.request_repaint();
    }

    /// Whether the results on screen are for the last key asked for.
    pub fn current(&self) -> bool {
        self.done
            .as_ref()
            .is_some_and(|d| Some(&d.key) == self.wanted.as_ref())
    }

    /// Whether a job is running.
    pub fn busy(&self) -> bool {
        self.job.is_some()
    }

    /// The key of the results on screen.
    pub fn key(&self) -> Option<&AnalysisKey> {
        self.done.as_ref().map(|d| &d.key)
    }

    /// What each technique changes, in the order of the key's techniques.
    pub fn changes(&self) -> &[(TechniqueId, Changes)] {
        self.done.as_ref().map_or(&[], |d| d.changes.as_slice())
    }

    /// The density of the lit pixels.
    pub fn density(&self) -> Option<&Density> {
        self.done.as_ref().map(|d| &d.density)
    }

    /// The density's texture, for the heatmaps.
    pub fn density_texture(&self) -> Option<TextureId> {
        self.done.as_ref().map(|d| d.density_texture.id())
    }

    /// A technique's close-up.
    pub fn close_up(&self, id: impl Into<TechniqueId>) -> Option<&TextureHandle> {
        self.close_ups.get(&id.into())
    }

    /// Drops the close-ups of techniques that no longer exist (a deleted user technique).
    pub fn retain(&mut self, keep: impl Fn(TechniqueId) -> bool) {
        self.close_ups.retain(|&id, _| keep(id));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use terminator_core::Point;

    #[test]
    fn the_density_image_is_white_with_the_level_as_opacity() {
        let pts = [
            Point::new(0.1, 1.5),
            Point::new(0.1, 1.5),
            Point::new(1.5, -1.5),
        ];
        let d = Density::of(&pts, 4, 8);
        let img = density_image(&d);
        assert_eq!(img.size, [4, 8]);
        assert_eq!(img.pixels[0], density_colour(DENSITY_ALPHA as u8));
        let half = (DENSITY_ALPHA * 0.5f32.sqrt()).round() as u8;
        assert_eq!(img.pixels[7 * 4 + 3], density_colour(half));
        assert_eq!(img.pixels[1], Color32::TRANSPARENT);
    }
}
