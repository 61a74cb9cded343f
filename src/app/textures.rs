//! Heatmap textures, cached behind the inputs that produced them.
//!
//! Each technique's texture is keyed by exactly the inputs it depends on (its own parameters,
//! the quantity, the colour map and the grid: the window of the square in view at the plot's
//! size in pixels), so an idle frame does no work and a change of α re-evaluates only
//! `dreamworks`. A built-in of up to [`SYNC_CELLS`] cells a panel is evaluated on the UI thread
//! (over both cores), so a zoom or pan is exact in the next frame; a user technique or a
//! renderer's cell-by-cell code past [`SYNC_SLOW_CELLS`] goes to a worker thread, one job a
//! panel at a time, and the last image stays on screen, placed at its own window, until the
//! new one is ready.

use super::user::TechniqueId;
use egui::{Color32, ColorImage, Context, TextureHandle, TextureOptions};
use std::collections::HashMap;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, channel};
use terminator_core::expr::Clamped;
use terminator_core::{Colormap, Field, GridSize, Params, Quantity, TechniqueRef};
use web_time::{Duration, Instant};

/// A built-in's grids up to this many cells (2 megapixels, a full-screen panel) are evaluated
/// on the UI thread: its kernels do that in a few milliseconds on two cores.
pub const SYNC_CELLS: usize = 2 << 20;

/// A user expression's or a renderer profile's grids (interpreted, or cell by cell) up to this
/// many cells are evaluated on the UI thread; larger ones on a worker.
pub const SYNC_SLOW_CELLS: usize = 512 * 512;

/// Everything a heatmap's pixels depend on.
#[derive(Clone, Debug, PartialEq)]
pub struct Key {
    /// The technique (a user technique with its expression and values).
    pub technique: TechniqueRef,
    /// Its parameters, with the ones it ignores set to defaults (so they never invalidate it).
    pub params: Params,
    /// G or G · cos y.
    pub quantity: Quantity,
    /// The colour map.
    pub colormap: Colormap,
    /// The cells: the window of the square and the pixels it is shown at.
    pub size: GridSize,
}

impl Key {
    /// The key for a technique under the given settings, over the whole square at
    /// `resolution` cells a side.
    pub fn new(
        technique: TechniqueRef,
        params: Params,
        quantity: Quantity,
        colormap: Colormap,
        resolution: u32,
    ) -> Self {
        let side = resolution.clamp(1, GridSize::MAX_SIDE);
        let size = GridSize::square(side).expect("clamped");
        Self::sized(technique, params, quantity, colormap, size)
    }

    /// The key for a technique under the given settings on the grid `size`.
    pub fn sized(
        technique: TechniqueRef,
        params: Params,
        quantity: Quantity,
        colormap: Colormap,
        size: GridSize,
    ) -> Self {
        let params = technique.masked(&params);
        Self {
            technique,
            params,
            quantity,
            colormap,
            size,
        }
    }

    /// Whether its grid is evaluated on the UI thread (see [`SYNC_CELLS`]).
    pub fn sync(&self) -> bool {
        let fast = self
            .technique
            .builtin()
            .is_some_and(|t| !self.params.renderer.ships_own(t));
        let limit = if fast { SYNC_CELLS } else { SYNC_SLOW_CELLS };
        self.size.cells() <= limit
    }

    /// The field these pixels show.
    pub fn field(&self) -> Field {
        Field::new(&self.technique, self.params, self.quantity)
    }

    /// The grid size.
    pub fn size(&self) -> GridSize {
        self.size
    }
}

/// How long the last refresh took, summed over the panels it refreshed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timings {
    /// Evaluating G on the grids and colouring it, row by row.
    pub evaluate: Duration,
    /// Handing the images to egui.
    pub upload: Duration,
    /// Panels refreshed.
    pub panels: usize,
}

/// A colour table's entries as egui colours, entry 0 (the value 0) first.
pub fn lut_colors(lut: &terminator_core::Lut) -> Vec<Color32> {
    lut.entries()
        .iter()
        .map(|&[r, g, b, _]| Color32::from_rgb(r, g, b))
        .collect()
}

/// A finished render: the image, the time spent evaluating and colouring it, and the cells a
/// user expression needed clamped.
pub type Rendered = (ColorImage, Duration, Clamped);

/// Evaluates and colours a heatmap row by row, straight into egui's pixels: the same values
/// and colours the core's PNG export writes.
pub fn render(key: &Key, parallel: bool) -> Rendered {
    let size = key.size();
    let t0 = Instant::now();
    let mut pixels = vec![Color32::TRANSPARENT; size.cells()];
    let lut = key.colormap.lut();
    let rgba: &mut [[u8; 4]] = bytemuck::cast_slice_mut(&mut pixels);
    let clamped = terminator_core::pixels::rgba(&key.field(), size, lut, rgba, parallel);
    let image = ColorImage::new([size.width as usize, size.height as usize], pixels);
    (image, t0.elapsed(), clamped)
}

/// One technique's texture.
pub struct Heatmap {
    /// What it shows.
    pub key: Key,
    /// The texture on the GPU side.
    pub texture: TextureHandle,
    /// The pixels it was made from.
    pub image: Arc<ColorImage>,
    /// Bumped on every upload.
    pub generation: u64,
    /// Cells clamped into [0, 1] (only a user expression can need that).
    pub clamped: Clamped,
}

struct Pending {
    key: Key,
    rx: Receiver<Rendered>,
}

/// The Compare view's difference A − B, in the diverging map over [−m, m].
pub struct Difference {
    /// What A and B show.
    pub keys: (Key, Key),
    /// The texture.
    pub texture: TextureHandle,
    /// m = max |A − B|.
    pub range: f32,
}

/// All heatmap textures.
#[derive(Default)]
pub struct Heatmaps {
    entries: HashMap<TechniqueId, Heatmap>,
    difference: Option<Difference>,
    pending: HashMap<TechniqueId, Pending>,
    /// Timings of the last refresh that did any work.
    pub last: Timings,
    /// How many heatmaps have been evaluated since start (for tests and the frame benchmark).
    pub evaluations: u64,
}

impl Heatmaps {
    /// Makes sure each technique's texture matches `keys`, evaluating only what changed.
    pub fn ensure(&mut self, ctx: &Context, keys: &[(TechniqueId, Key)]) {
        self.poll(ctx);
        let mut timings = Timings::default();
        for (id, key) in keys {
            if self.entries.get(id).is_some_and(|h| &h.key == key) {
                self.pending.remove(id);
                continue;
            }
            if key.sync() {
                let (image, eval, clamped) = render(key, true);
                timings.evaluate += eval;
                timings.upload += self.upload(ctx, *id, key.clone(), image, clamped);
                timings.panels += 1;
                self.pending.remove(id);
            } else if !self.pending.contains_key(id) {
                // One job a panel at a time: during a drag the last one lands (and shows, at
                // its own window) before the next starts from wherever the view is then.
                let (tx, rx) = channel();
                let (job, repaint) = (key.clone(), ctx.clone());
                super::jobs::spawn(move || {
                    let _ = tx.send(render(&job, true));
                    repaint.request_repaint();
                });
                self.pending.insert(
                    *id,
                    Pending {
                        key: key.clone(),
                        rx,
                    },
                );
            }
        }
        if timings.panels > 0 {
            self.last = timings;
        }
    }

    /// Takes in any finished background renders that are still wanted.
    fn poll(&mut self, ctx: &Context) {
        let done: Vec<(TechniqueId, Key, Rendered)> = self
            .pending
            .iter()
            .filter_map(|(&t, p)| p.rx.try_recv().ok().map(|r| (t, p.key.clone(), r)))
            .collect();
        for (t, key, (image, eval, clamped)) in done {
            self.pending.remove(&t);
            let upload = self.upload(ctx, t, key, image, clamped);
            self.last = Timings {
                evaluate: eval,
                upload,
                panels: 1,
            };
        }
    }

    fn upload(
        &mut self,
        ctx: &Context,
        id: TechniqueId,
        key: Key,
        image: ColorImage,
        clamped: Clamped,
    ) -> Duration {
        let t0 = Instant::now();
        let image = Arc::new(image);
        self.evaluations += 1;
        match self.entries.get_mut(&id) {
            Some(h) => {
                h.texture.set(image.clone(), TextureOptions::NEAREST);
                h.key = key;
                h.image = image;
                h.generation += 1;
                h.clamped = clamped;
            }
            None => {
                let name = format!("heatmap-{}", id.key());
                let texture = ctx.load_texture(name, image.clone(), TextureOptions::NEAREST);
                self.entries.insert(
                    id,
                    Heatmap {
                        key,
                        texture,
                        image,
                        generation: 0,
                        clamped,
                    },
                );
            }
        }
        t0.elapsed()
    }

    /// Makes the difference texture show A − B for these keys.
    pub fn ensure_difference(&mut self, ctx: &Context, a: &Key, b: &Key) {
        if self
            .difference
            .as_ref()
            .is_some_and(|d| (&d.keys.0, &d.keys.1) == (a, b))
        {
            return;
        }
        let (a, b) = (a.clone(), b.clone());
        let ga = a.field().evaluate(a.size());
        let gb = b.field().evaluate(b.size());
        let (diff, largest) = ga.difference(&gb);
        // Over a round range, as the exported figures: ±1 and ±0.5, not ±0.9984.
        let range = terminator_core::ticks::bar_range(largest);
        let lut = terminator_core::colormap::diverging_lut();
        let pixels = diff
            .values
            .iter()
            .map(|&v| {
                let [r, g, b] = lut.color(0.5 + 0.5 * v / range);
                Color32::from_rgb(r, g, b)
            })
            .collect();
        let image = ColorImage::new(
            [diff.size.width as usize, diff.size.height as usize],
            pixels,
        );
        self.evaluations += 1;
        match &mut self.difference {
            Some(d) => {
                d.texture.set(image, TextureOptions::NEAREST);
                d.keys = (a, b);
                d.range = range;
            }
            None => {
                let texture =
                    ctx.load_texture("heatmap-difference", image, TextureOptions::NEAREST);
                self.difference = Some(Difference {
                    keys: (a, b),
                    texture,
                    range,
                });
            }
        }
    }

    /// The difference texture, if one has been made.
    pub fn difference(&self) -> Option<&Difference> {
        self.difference.as_ref()
    }

    /// A technique's heatmap, if one has been made.
    pub fn get(&self, technique: impl Into<TechniqueId>) -> Option<&Heatmap> {
        self.entries.get(&technique.into())
    }

    /// Drops the textures of techniques that no longer exist (a deleted user technique).
    pub fn retain(&mut self, keep: impl Fn(TechniqueId) -> bool) {
        self.entries.retain(|&id, _| keep(id));
        self.pending.retain(|&id, _| keep(id));
    }

    /// Whether any render is still running in the background.
    pub fn busy(&self) -> bool {
        !self.pending.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use terminator_core::Technique;

    #[test]
    fn keys_ignore_parameters_a_technique_does_not_read() {
        let a = Params::default();
        let b = Params {
            alpha: 0.3,
            smoothing: false,
            ..a
        };
        let key = |t: Technique, p| Key::new(t.into(), p, Quantity::G, Colormap::Viridis, 64);
        assert_eq!(key(Technique::Estevez, a), key(Technique::Estevez, b));
        assert_ne!(key(Technique::DreamWorks, a), key(Technique::DreamWorks, b));
        assert_ne!(key(Technique::Chiang, a), key(Technique::Chiang, b));
    }

    #[test]
    fn rendered_pixels_are_the_exported_colours() {
        let key = Key::new(
            Technique::Chiang.into(),
            Params::default(),
            Quantity::Shaded,
            Colormap::Magma,
            32,
        );
        let (image, _, _) = render(&key, false);
        let grid = key.field().evaluate(key.size());
        let lut = Colormap::Magma.lut();
        for (px, &v) in image.pixels.iter().zip(&grid.values) {
            let [r, g, b] = lut.color(v);
            assert_eq!(*px, Color32::from_rgb(r, g, b));
        }
    }
}
