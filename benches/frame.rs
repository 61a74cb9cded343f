//! Time per frame of the real app, headless (egui without a renderer, so no GPU): the Figure 1
//! view at 512² while α changes every frame (the `dreamworks` panel re-evaluates and the six
//! preview spheres re-shade at one sample per pixel), while the colour map changes every frame
//! (all five panels re-colour), and while idle; a zoom-and-pan frame of the Single view in a
//! 1920×1080 window (the heatmap re-evaluated at the screen's pixels over the new window); and
//! the Figure 1 view's refresh at 1024² panels per slider change.
//!
//! `cargo bench --bench frame`

use criterion::{Criterion, criterion_group, criterion_main};
use egui::{Context, Pos2, RawInput, Rect, vec2};
use terminator_core::window::Window;
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::state::View;

fn input() -> RawInput {
    sized(1360.0, 860.0)
}

fn sized(w: f32, h: f32) -> RawInput {
    RawInput {
        screen_rect: Some(Rect::from_min_size(Pos2::ZERO, vec2(w, h))),
        ..Default::default()
    }
}

fn app_in_figure_view(ctx: &Context) -> ExplorerApp {
    let mut app = ExplorerApp::default();
    app.settings.view = View::Figure1;
    app.settings.pinned = Some((1.0, 0.4));
    // Two frames: fonts and first textures.
    for _ in 0..2 {
        let _ = ctx.run_ui(input(), |ui| app.ui(ui));
    }
    app
}

fn frames(c: &mut Criterion) {
    let mut group = c.benchmark_group("frame_figure_1_512");

    let ctx = Context::default();
    let mut app = app_in_figure_view(&ctx);
    let mut k = 0u32;
    group.bench_function("alpha_changes", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            app.settings.params.alpha = 0.01 + (k % 400) as f32 * 0.001;
            ctx.run_ui(input(), |ui| app.ui(ui))
        })
    });

    let ctx = Context::default();
    let mut app = app_in_figure_view(&ctx);
    let maps = terminator_core::Colormap::ALL;
    group.bench_function("colormap_changes", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            app.settings.colormap = maps[k as usize % maps.len()];
            ctx.run_ui(input(), |ui| app.ui(ui))
        })
    });

    let ctx = Context::default();
    let mut app = app_in_figure_view(&ctx);
    let before = app.heatmaps.evaluations;
    group.bench_function("idle", |b| b.iter(|| ctx.run_ui(input(), |ui| app.ui(ui))));
    assert_eq!(
        app.heatmaps.evaluations, before,
        "an idle frame evaluated a heatmap"
    );
    group.finish();

    // The work a slider change triggers, without egui's layout: evaluate, colour, upload.
    let mut group = c.benchmark_group("refresh_figure_1_512");
    let ctx = Context::default();
    let mut app = app_in_figure_view(&ctx);
    group.bench_function("alpha_change", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            app.settings.params.alpha = 0.01 + (k % 400) as f32 * 0.001;
            app.refresh(&ctx);
        })
    });
    group.bench_function("all_five_panels", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            app.settings.colormap = maps[k as usize % maps.len()];
            app.refresh(&ctx);
        })
    });
    group.finish();
}

/// A frame of the Single view at 1920×1080 whose window of the square moved: zoomed about a
/// point near the DreamWorks band and panned a little each frame, so the heatmap (about a
/// megapixel at the screen's density) is evaluated and coloured anew, and the frame laid out.
fn zoom_and_pan(c: &mut Criterion) {
    let mut group = c.benchmark_group("frame_single_1920x1080");
    let ctx = Context::default();
    let mut app = ExplorerApp::default();
    app.settings.view = View::Single;
    app.settings.technique = terminator_explorer::app::user::TechniqueId::Builtin(
        terminator_core::Technique::DreamWorks,
    );
    let full = || sized(1920.0, 1080.0);
    for _ in 0..2 {
        let _ = ctx.run_ui(full(), |ui| app.ui(ui));
    }
    let base = Window::new(0.9, 1.1, 0.4, 0.6).expect("inside the square");
    let mut k = 0u32;
    let before = app.heatmaps.evaluations;
    group.bench_function("zoom_and_pan", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let d = f64::from(k % 100) * 1e-4;
            let zoom = 1.0 - f64::from(k % 7) * 0.02;
            let (cx, cy) = (1.0 + d, 0.5 + d);
            let (hw, hh) = (0.1 * zoom, 0.1 * zoom);
            app.window = Window::new(cx - hw, cx + hw, cy - hh, cy + hh).unwrap_or(base);
            ctx.run_ui(full(), |ui| app.ui(ui))
        })
    });
    assert!(
        app.heatmaps.evaluations > before,
        "the zoom and pan never re-evaluated the heatmap"
    );
    group.finish();
}

/// The Figure 1 view's refresh after α changes, its panels 1024² cells (a large screen):
/// `dreamworks` re-evaluated and coloured, uploaded; evaluate, colour, upload without layout.
fn figure_1_at_1024(c: &mut Criterion) {
    let mut group = c.benchmark_group("refresh_figure_1_1024");
    let ctx = Context::default();
    let mut app = app_in_figure_view(&ctx);
    app.panel_px = [1024, 1024];
    app.refresh(&ctx);
    let mut k = 0u32;
    group.bench_function("alpha_change", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            app.settings.params.alpha = 0.01 + (k % 400) as f32 * 0.001;
            app.refresh(&ctx);
        })
    });
    assert_eq!(app.heatmap_grid().cells(), 1024 * 1024);
    group.finish();
}

criterion_group!(benches, frames, zoom_and_pan, figure_1_at_1024);
criterion_main!(benches);
