//! Time per frame of the real app, headless (egui without a renderer, so no GPU): the Figure 1
//! view at 512² while α changes every frame (the `dreamworks` panel re-evaluates and the six
//! preview spheres re-shade at one sample per pixel), while the colour map changes every frame
//! (all five panels re-colour), and while idle.
//!
//! `cargo bench --bench frame`

use criterion::{Criterion, criterion_group, criterion_main};
use egui::{Context, Pos2, RawInput, Rect, vec2};
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::state::View;

fn input() -> RawInput {
    RawInput {
        screen_rect: Some(Rect::from_min_size(Pos2::ZERO, vec2(1360.0, 860.0))),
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

criterion_group!(benches, frames);
criterion_main!(benches);
