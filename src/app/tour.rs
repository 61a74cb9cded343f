//! The tour of the talk (Help → Tour the talk, F2): eight steps through Deshmukh & Green 2020,
//! each of which sets the window up (view, technique, α and δ, overlays, pinned point, zoom,
//! the tab below), shades the region it speaks of on the heatmaps and shows a short text with
//! the formula, the claim and the live number that bears it out, from the core's metrics at
//! the window's parameters. The last step is a task with a live check. Back and Next move
//! between steps; Esc (or Leave) ends the tour and gives the user back their own settings and
//! view.

use super::metrics_table::MetricsCache;
use super::state::{BottomTab, PreviewSettings, Settings, SidePanels, View};
use super::user::TechniqueId;
use egui::text::{LayoutJob, TextFormat};
use egui::{Color32, RichText, Ui};
use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, FRAC_PI_6};
use terminator_core::lesson::{NOW_YOU, TaskCheck, band_width};
use terminator_core::metrics::{Metrics, Region};
use terminator_core::{GridSize, Params, Point, Preset, Quantity, Technique, TechniqueRef, Window};

/// The colour of a number that bears the claim out, and of one that does not.
const MET: Color32 = Color32::from_rgb(110, 200, 120);
const UNMET: Color32 = Color32::from_rgb(235, 110, 100);

/// One step: what it is called, what it says, how it sets the window up, the region it
/// shades and the live number it shows.
pub struct Step {
    /// Its title.
    pub title: &'static str,
    /// Its text: the idea, the formula, the claim.
    pub text: &'static str,
    /// Sets the window up for the step, from the user's own settings.
    pub set: fn(&mut Settings, &mut Window),
    /// The region of the square the step is about, shaded on the heatmaps.
    pub region: Option<Region>,
    /// The live line, in parts: what the core computes at the window's parameters, each part
    /// with whether it bears the step's claim out (None where it is a plain number).
    pub number: fn(&mut Numbers<'_>) -> Parts,
}

/// A live line in parts, each with whether it bears the claim out (None: a plain number).
pub type Parts = Vec<(String, Option<bool>)>;

/// What a step's number is worked out from: the window's settings and the metrics cache.
pub struct Numbers<'a> {
    /// The window's settings.
    pub settings: &'a Settings,
    /// The Metrics tab's cache (its grid and guard band).
    pub metrics: &'a mut MetricsCache,
    /// The last check of the task, and the parameters it was made at.
    pub task: &'a mut Option<(Params, TaskCheck)>,
}

impl Numbers<'_> {
    /// A built-in technique's metrics at the window's parameters.
    fn of(&mut self, t: Technique) -> Metrics {
        let s = self.settings;
        let pair = [(TechniqueId::from(t), TechniqueRef::from(t))];
        self.metrics.get(&pair, &s.params, s.metrics.guard)[0].1
    }

    /// The task checked at the window's parameters (again only when they change).
    fn task(&mut self) -> TaskCheck {
        let p = self.settings.params;
        match self.task {
            Some((at, check)) if *at == p => *check,
            _ => {
                let size = GridSize::square(256).expect("in range");
                let check = NOW_YOU.check(&p, size);
                *self.task = Some((p, check));
                check
            }
        }
    }
}

/// The point the first step pins: x = 30°, y = 45°, so ∠(Ng, ωi) = 75°.
pub const FRAMEWORK_POINT: (f32, f32) = (FRAC_PI_6, FRAC_PI_4);

/// The window the MoonRay step zooms to: across the horizon at x ≈ 0.2, where its band is a
/// degree wide.
pub const BAND_WINDOW: (f64, f64, f64, f64) = (0.15, 0.27, 1.29, 1.41);

/// A technique's band width at x in degrees, at `p`.
fn band_deg(x: f32, p: &Params) -> f32 {
    band_width(&Technique::DreamWorks.into(), x, p).map_or(0.0, f32::to_degrees)
}

/// The talk's own parameters, whatever the user had.
fn paper(s: &mut Settings) {
    s.params = s.params.with_preset(Preset::Paper);
    s.params.renderer = terminator_core::renderer::Renderer::Paper;
    s.params.smoothing = true;
    s.params.clamp_alpha2 = true;
}

/// The scene every step speaks of: the talk's bumpy sphere under the default light, with its
/// close-up, the panels (a)–(e) (and the user's own techniques), no lit pixels over the
/// heatmaps. The user's map and mesh stay loaded and come back with their settings when the
/// tour ends; the mesh's own settings are kept, only hidden.
fn talk_scene(s: &mut Settings) {
    let mesh = s.preview.mesh.clone();
    s.preview = PreviewSettings::default();
    s.preview.mesh = mesh;
    s.preview.mesh.shown = false;
    s.extras = false;
}

/// Every step, in order.
pub const STEPS: [Step; 8] = [
    Step {
        title: "The framework",
        text: "A bump or normal map tilts the shading normal Ns away from the geometric normal \
               Ng. The talk draws every fix over two angles: x = ∠(Ns, Ng) across, and y = \
               the signed angle from Ns to the light ωi up (negative toward Ng). In the plane \
               of the three, ∠(Ng, ωi) = x + y, so the geometric horizon is the diagonal \
               x + y = π/2 and light beyond it must be culled. The pinned point is drawn below \
               as the talk's Figure 2.",
        set: |s, _| {
            paper(s);
            s.view = View::Single;
            s.technique = Technique::Harsh.into();
            s.quantity = Quantity::G;
            s.overlays.horizon = true;
            s.pinned = Some(FRAMEWORK_POINT);
            s.bottom_tab = BottomTab::Framework;
        },
        region: Some(Region::Visible),
        number: |n| {
            let p = n
                .settings
                .pinned_point()
                .unwrap_or(Point::new(FRAMEWORK_POINT.0, FRAMEWORK_POINT.1));
            let sum = p.x + p.y;
            let side = if p.is_visible() {
                "above the horizon: lit"
            } else {
                "below the horizon: culled"
            };
            let line = format!(
                "At the pinned point x = {:.1}°, y = {:.1}°: ∠(Ng, ωi) = x + y = {:.1}°, cos = {:.3}, {side}",
                p.x.to_degrees(),
                p.y.to_degrees(),
                sum.to_degrees(),
                sum.cos()
            );
            vec![(line, None)]
        },
    },
    Step {
        title: "The harsh cut",
        text: "Culling the light beyond the horizon (Figure 1 b) cuts the smooth cosine falloff \
               with a hard line at x + y = π/2. On a bumpy sphere (the row below, and its \
               close-ups) that line is the black fringe of the shadow terminator: bumps facing \
               away from the light go black at once.",
        set: |s, _| {
            paper(s);
            s.view = View::Single;
            s.technique = Technique::Harsh.into();
            s.quantity = Quantity::Shaded;
            s.overlays.horizon = true;
            s.pinned = None;
            s.preview.close_up = true;
            s.bottom_tab = BottomTab::SphereRow;
        },
        region: None,
        number: |n| {
            let harsh = n.of(Technique::Harsh).max_slope_per_rad;
            let dw = n.of(Technique::DreamWorks).max_slope_per_rad;
            let line = format!(
                "harsh: G falls from 1 to 0 within one cell, its steepest slope {harsh:.0} per \
                 radian on the 512² grid (DreamWorks' smoothstep: {dw:.1})"
            );
            vec![(line, None)]
        },
    },
    Step {
        title: "Chiang and Conty Estevez, as equations",
        text: "Both published fixes fit the framework. Chiang et al. 2019 as the talk writes it \
               (Eq. 1): G = min[1, cos(x + y) / (cos x · cos y)], drawn here with the published \
               smoothing −g³ + g² + g (Chiang smoothing, on the left). Conty Estevez et al. 2019 \
               (Eq. 2): G = 2 / (1 + √(1 + ⅛ tan²x · tan²(x + y))). Side by side, with their \
               difference: both soften the edge, each in its own way.",
        set: |s, _| {
            paper(s);
            s.view = View::Compare;
            s.technique = Technique::Estevez.into();
            s.compare_with = Technique::Chiang.into();
            s.quantity = Quantity::G;
            s.pinned = None;
            s.bottom_tab = BottomTab::Metrics;
        },
        region: None,
        number: |n| {
            let e = n.of(Technique::Estevez).energy_kept;
            let c = n.of(Technique::Chiang).energy_kept;
            let line = format!(
                "Light kept above the horizon (cos y-weighted): Conty Estevez {:.1} %, Chiang \
                 {:.1} %",
                100.0 * e,
                100.0 * c
            );
            vec![(line, None)]
        },
    },
    Step {
        title: "Chiang spares the Ng side",
        text: "Where the light lies toward Ng from the shading normal (y ≤ 0, shaded), it is \
               inside the geometric hemisphere (on its horizon only at x = π/2). The talk: \
               Chiang \"performs better than [Conty Estevez] in the valid geometric hemisphere \
               when y ≤ 0, by not dampening the highlights at all\".",
        set: |s, _| {
            paper(s);
            s.view = View::Figure1;
            s.quantity = Quantity::G;
            s.pinned = None;
            s.bottom_tab = BottomTab::Claims;
        },
        region: Some(Region::NgSide),
        number: |n| {
            let c = n.of(Technique::Chiang).loss_ng_side;
            let e = n.of(Technique::Estevez).loss_ng_side;
            let line = format!(
                "Light lost where y ≤ 0: Chiang {c:.6}, Conty Estevez {e:.6} (cos y-weighted mean \
                 of 1 − G)"
            );
            vec![(
                line,
                Some(c < terminator_core::claims::ALONE && e > terminator_core::claims::DIMS),
            )]
        },
    },
    Step {
        title: "What Chiang costs",
        text: "But Chiang dims the lit part of the shading hemisphere (y > 0, x + y ≤ π/2), far \
               from any terminator, and small tilts (x near 0, shaded) far more than DreamWorks \
               does: \"small deviations from Ng are penalized heavily\", the loss of detail of \
               the talk's Figure 3. Compare its sphere and close-up with DreamWorks' in the row \
               below (scroll the row to see the close-ups).",
        set: |s, _| {
            paper(s);
            s.view = View::Single;
            s.technique = Technique::Chiang.into();
            s.quantity = Quantity::G;
            s.pinned = None;
            s.preview.close_up = true;
            s.bottom_tab = BottomTab::SphereRow;
        },
        region: Some(Region::SmallDeviation {
            guard: terminator_core::metrics::DEFAULT_GUARD,
        }),
        number: |n| {
            let c = n.of(Technique::Chiang);
            let d = n.of(Technique::DreamWorks);
            let line = format!(
                "Light lost away from the horizon: Chiang {:.4}; on small tilts (x ≤ 0.1 rad): \
                 Chiang {:.6} against DreamWorks {:.6}",
                c.loss_away_from_horizon, c.loss_small_deviation, d.loss_small_deviation
            );
            vec![(line, Some(c.loss_small_deviation > d.loss_small_deviation))]
        },
    },
    Step {
        title: "The targeted fix",
        text: "The talk's own (Eq. 3 and its listing): t = clamp(cos(x + y) / d, 0, 1), \
               G = t²(3 − 2t), a smoothstep over a band on the lit side of the horizon, \
               d = lerp(sin(α + δ), sin α, cos x). α sets the band's width at x = 0; δ widens \
               it as Ns leans, to α + δ at x = π/2. The dotted curve is where G reaches 1; \
               nothing further from the horizon changes (the speck at the bottom-left corner is \
               the same band at the other horizon, x + y = −π/2). Drag α and δ and watch it \
               move.",
        set: |s, _| {
            paper(s);
            s.view = View::Single;
            s.technique = Technique::DreamWorks.into();
            s.quantity = Quantity::G;
            s.overlays.horizon = true;
            s.overlays.full_curve = true;
            s.pinned = Some((FRAC_PI_6, FRAC_PI_2 - FRAC_PI_6 - 0.05));
            s.bottom_tab = BottomTab::CrossSection;
        },
        region: None,
        number: |n| {
            let p = n.settings.params;
            let m = n.of(Technique::DreamWorks);
            let line = format!(
                "Band: {:.2}° at x = 0, {:.2}° at x = 30°, {:.2}° at x = 90°; light lost away \
                 from the horizon {:.6}; steepest slope {:.1} per radian",
                band_deg(0.0, &p),
                band_deg(FRAC_PI_6, &p),
                band_deg(FRAC_PI_2, &p),
                m.loss_away_from_horizon,
                m.max_slope_per_rad
            );
            vec![(
                line,
                Some(m.loss_away_from_horizon < terminator_core::claims::ALONE),
            )]
        },
    },
    Step {
        title: "What MoonRay ships",
        text: "MoonRay ships the fix with a narrower α than the paper's, 0.02 against 0.05, and \
               δ = 0.13 (0.1298 on its C++ path), so the band is narrower where Ns barely leans \
               and as wide as the paper's, α + δ, where it leans most. The view is zoomed onto \
               the horizon at x ≈ 0.2, where the band is about a degree wide: a few cells of a \
               512² grid. (Scroll to zoom, drag to pan, Home for the whole square.)",
        set: |s, window| {
            paper(s);
            s.params = s.params.with_preset(Preset::MoonRay);
            s.view = View::Single;
            s.technique = Technique::DreamWorks.into();
            s.quantity = Quantity::G;
            s.overlays.horizon = true;
            s.overlays.full_curve = true;
            s.pinned = Some((0.2, 1.35));
            s.bottom_tab = BottomTab::CrossSection;
            let (x0, x1, y0, y1) = BAND_WINDOW;
            *window = Window::new(x0, x1, y0, y1).unwrap_or(Window::FULL);
        },
        region: None,
        number: |n| {
            let p = n.settings.params;
            let talk = Params::default();
            let line = format!(
                "Band at α = {:.3}, δ = {:.4}: {:.2}° at x = 0, {:.2}° at x = 90° (the paper's \
                 α = 0.05, δ = 0.1: {:.2}° and {:.2}°)",
                p.alpha,
                p.delta,
                band_deg(0.0, &p),
                band_deg(FRAC_PI_2, &p),
                band_deg(0.0, &talk),
                band_deg(FRAC_PI_2, &talk)
            );
            vec![(line, None)]
        },
    },
    Step {
        title: "Now you",
        text: "Set α and δ (on the left) so that DreamWorks' band is 5° wide at x = 30° \
               (within a quarter degree), without dimming any light more than 15° from the \
               horizon. The line below turns green when both hold.",
        set: |s, _| {
            paper(s);
            s.view = View::Single;
            s.technique = Technique::DreamWorks.into();
            s.quantity = Quantity::G;
            s.overlays.horizon = true;
            s.overlays.full_curve = true;
            s.pinned = Some((FRAC_PI_6, FRAC_PI_2 - FRAC_PI_6 - 0.05));
            s.bottom_tab = BottomTab::CrossSection;
        },
        region: None,
        number: |n| {
            let c = n.task();
            let mark = |ok: bool| if ok { "✔" } else { "✖" };
            let band = format!(
                "{} band at x = 30°: {:.2}° (want {}° ± {}°)",
                mark(c.band_ok),
                c.band_deg,
                NOW_YOU.band_deg,
                NOW_YOU.tolerance_deg
            );
            let far = format!(
                "   {} light more than {}° from the horizon dimmed by at most {:.1} % (want 0)",
                mark(c.far_ok),
                NOW_YOU.far_deg,
                100.0 * c.far_loss
            );
            let mut parts = vec![(band, Some(c.band_ok)), (far, Some(c.far_ok))];
            if c.met() {
                parts.push(("   Done: both hold.".to_owned(), Some(true)));
            }
            parts
        },
    },
];

/// The tour's state: the step showing, and the user's own settings and view to give back.
#[derive(Default)]
pub struct Tour {
    step: Option<usize>,
    saved: Option<(Settings, Window)>,
    task: Option<(Params, TaskCheck)>,
    /// The parameters the user set on the last step, kept when they step back from it.
    answer: Option<Params>,
}

/// What the tour's bar asked for this frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TourAction {
    /// Go to this step.
    Go(usize),
    /// Leave the tour.
    Leave,
}

impl Tour {
    /// The step showing, if the tour is on.
    pub fn step(&self) -> Option<usize> {
        self.step
    }

    /// The user's own settings while the tour is on (what is saved if the window closes
    /// mid-tour).
    pub fn saved_settings(&self) -> Option<&Settings> {
        self.saved.as_ref().map(|(s, _)| s)
    }

    /// The region the step shades, if any.
    pub fn region(&self) -> Option<Region> {
        self.step.and_then(|k| STEPS[k].region)
    }

    /// Starts the tour at its first step, keeping the user's settings and view to give back
    /// (a tour already on starts over, keeping the settings it kept).
    pub fn start(&mut self, settings: &mut Settings, window: &mut Window) {
        if self.saved.is_none() {
            self.saved = Some((settings.clone(), *window));
            self.answer = None;
        }
        self.go(0, settings, window);
    }

    /// Shows step `k` (clamped to the last): the user's own settings, then the step's set-up.
    pub fn go(&mut self, k: usize, settings: &mut Settings, window: &mut Window) {
        let Some((own, _)) = &self.saved else {
            return;
        };
        let k = k.min(STEPS.len() - 1);
        let last = STEPS.len() - 1;
        if self.step == Some(last) && k != last {
            self.answer = Some(settings.params);
        }
        *settings = own.clone();
        *window = Window::FULL;
        // Every step speaks of the controls and the preview: both are shown while it lasts
        // (the user's own panels come back with the rest of their settings).
        settings.panels = SidePanels::default();
        talk_scene(settings);
        (STEPS[k].set)(settings, window);
        // Back on the task, the user's own attempt.
        if k == last
            && let Some(answer) = self.answer
        {
            settings.params = answer;
        }
        self.step = Some(k);
    }

    /// Ends the tour and gives back the user's own settings and view.
    pub fn leave(&mut self, settings: &mut Settings, window: &mut Window) {
        if let Some((own, w)) = self.saved.take() {
            *settings = own;
            *window = w;
        }
        self.end();
    }

    /// Ends the tour keeping the settings showing (Reset all then resets them).
    pub fn end(&mut self) {
        self.step = None;
        self.saved = None;
        self.answer = None;
    }

    /// Does what the bar asked.
    pub fn apply(&mut self, action: TourAction, settings: &mut Settings, window: &mut Window) {
        match action {
            TourAction::Go(k) => self.go(k, settings, window),
            TourAction::Leave => self.leave(settings, window),
        }
    }

    /// The tour's bar: the step's title and text, its live number, Back, Next and Leave.
    /// Returns what was clicked.
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        settings: &Settings,
        metrics: &mut MetricsCache,
    ) -> Option<TourAction> {
        let k = self.step?;
        let step = &STEPS[k];
        let mut numbers = Numbers {
            settings,
            metrics,
            task: &mut self.task,
        };
        let parts = (step.number)(&mut numbers);
        let mut action = None;
        // ← and → step, where no field or slider has the keyboard (those keep their keys).
        if ui.memory(|m| m.focused().is_none()) {
            let (back, next) = ui.input_mut(|i| {
                let back = i.consume_key(egui::Modifiers::NONE, egui::Key::ArrowLeft);
                let next = i.consume_key(egui::Modifiers::NONE, egui::Key::ArrowRight);
                (back, next)
            });
            if next && k + 1 < STEPS.len() {
                action = Some(TourAction::Go(k + 1));
            } else if back && k > 0 {
                action = Some(TourAction::Go(k - 1));
            }
        }
        ui.horizontal(|ui| {
            ui.label(RichText::new(format!("Tour the talk · {} of {}", k + 1, STEPS.len())).weak());
            ui.label(RichText::new(step.title).strong().size(16.0));
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                if ui
                    .button("Leave")
                    .on_hover_text("End the tour and get your own settings back (Esc)")
                    .clicked()
                {
                    action = Some(TourAction::Leave);
                }
                let last = k + 1 == STEPS.len();
                let next = ui.add_enabled(!last, egui::Button::new("Next ▶"));
                if next.on_hover_text("The next step (→)").clicked() {
                    action = Some(TourAction::Go(k + 1));
                }
                let back = ui.add_enabled(k > 0, egui::Button::new("◀ Back"));
                if back.on_hover_text("The step before (←)").clicked() {
                    action = Some(TourAction::Go(k - 1));
                }
            });
        });
        // The text takes the room of the longest step's at this width, so the bar keeps one
        // height from step to step and nothing under it moves.
        let font = egui::TextStyle::Body.resolve(ui.style());
        let width = ui.available_width();
        let height = |text: &str| {
            ui.ctx()
                .fonts_mut(|f| f.layout(text.to_owned(), font.clone(), Color32::WHITE, width))
                .size()
                .y
        };
        let tallest = STEPS.iter().map(|s| height(s.text)).fold(0.0, f32::max);
        let shown = ui.label(step.text).rect.height();
        ui.add_space((tallest - shown).max(0.0));
        // One label, each part in the colour of its verdict.
        let mut job = LayoutJob::default();
        for (text, holds) in parts {
            let color = match holds {
                Some(true) => MET,
                Some(false) => UNMET,
                None => ui.visuals().strong_text_color(),
            };
            job.append(&text, 0.0, TextFormat::simple(font.clone(), color));
        }
        ui.label(job);
        action
    }
}
