//! Snapshot tests of the main views, rendered headless with wgpu (Mesa's software Vulkan here).
//! The snapshots live in `screenshots/` and are the pictures the README shows; refresh them with
//! `UPDATE_SNAPSHOTS=1 cargo test --test ui snapshots` and look at them.

use egui_kittest::SnapshotOptions;
use std::time::Duration;
use terminator_core::{Quantity, Technique};
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::state::View;
use terminator_explorer::app::textures::Timings;

use crate::harness::harness;

fn snapshot(name: &str, app: ExplorerApp) {
    let mut h = harness(app);
    // Wait for the refined spheres and the analysis (changed pixels, density, close-ups) so the
    // picture does not depend on timing.
    let start = std::time::Instant::now();
    let pending = |app: &ExplorerApp| {
        app.previews.refining()
            || app.previews.shown_spp == 1
            || !app.analysis.current()
            || app.analysis.busy()
    };
    while pending(h.state()) {
        assert!(start.elapsed().as_secs() < 120, "the preview never refined");
        std::thread::sleep(Duration::from_millis(20));
        h.step();
    }
    h.run();
    h.state_mut().previews.last_shade = Duration::from_micros(2900);
    // Reading a mesh takes as long as the machine makes it; the caption and status bar say so.
    if let Some(mesh) = h.state_mut().meshes.loaded_mut() {
        mesh.took = Duration::from_millis(40);
    }
    // Real timings change from run to run; show fixed ones so the picture is reproducible.
    let panels = h.state().heatmaps.last.panels;
    h.state_mut().heatmaps.last = Timings {
        evaluate: Duration::from_micros(640 * panels as u64),
        upload: Duration::from_micros(30 * panels as u64),
        panels,
    };
    h.run();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("screenshots");
    // Software rasterisers differ in the last bit of anti-aliasing; a few hundred pixels of a
    // 1.2-megapixel window may differ without anything real having changed.
    let options = SnapshotOptions::new()
        .output_path(dir)
        .threshold(2.0)
        .max_failed_pixels(600);
    h.snapshot_options(name, &options);
}

#[test]
fn single_view() {
    let mut app = ExplorerApp::default();
    app.settings.pinned = Some((0.9, 0.55));
    snapshot("app-single", app);
}

#[test]
fn figure_1_view() {
    let mut app = ExplorerApp::default();
    app.settings.view = View::Figure1;
    app.settings.pinned = Some((1.1, 0.3));
    snapshot("app-figure-1", app);
}

#[test]
fn sphere_row_tab() {
    let mut app = ExplorerApp::default();
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::SphereRow;
    app.settings.preview.scene.surface.kind = terminator_core::SurfaceKind::Tilt;
    app.settings.preview.scene.surface.strength = 35.0;
    app.settings.preview.overlay = terminator_explorer::app::state::PixelOverlay::Points;
    snapshot("app-sphere-row", app);
}

#[test]
fn figure_1_with_the_other_shipped_techniques() {
    let mut app = ExplorerApp::default();
    app.settings.view = View::Figure1;
    app.settings.extras = true;
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::SphereRow;
    app.settings.preview.scene.surface.kind = terminator_core::SurfaceKind::LowPoly;
    app.settings.preview.scene.surface.segments = 10;
    app.settings.preview.scene.light.azimuth = -70.0;
    app.settings.preview.scene.light.elevation = 20.0;
    snapshot("app-figure-extras", app);
}

#[test]
fn compare_view_with_metrics() {
    let mut app = ExplorerApp::default();
    app.settings.view = View::Compare;
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::Metrics;
    snapshot("app-compare-metrics", app);
}

#[test]
fn claims_tab_with_a_wide_band() {
    let mut app = ExplorerApp::default();
    app.settings.view = View::Figure1;
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::Claims;
    // Past the 0.25 rad guard band: DreamWorks' band dims light away from the horizon.
    app.settings.params.alpha = 0.45;
    snapshot("app-claims", app);
}

/// The tour's step on Chiang's cost: Chiang's sphere and close-up in the row, small tilts
/// shaded on the heatmap, the live numbers in the bar.
#[test]
fn a_tour_step() {
    let mut app = ExplorerApp::default();
    app.tour.start(&mut app.settings, &mut app.window);
    app.tour.go(4, &mut app.settings, &mut app.window);
    snapshot("app-tour", app);
}

#[test]
fn framework_panel() {
    let mut app = ExplorerApp::default();
    app.settings.view = View::Figure1;
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::Framework;
    app.settings.pinned = Some((0.6, 0.85));
    snapshot("app-framework", app);
}

#[test]
fn shaded_chiang_against_x() {
    let mut app = ExplorerApp::default();
    app.settings.technique = Technique::Chiang.into();
    app.settings.quantity = Quantity::Shaded;
    app.settings.colormap = terminator_core::Colormap::Magma;
    app.settings.section = terminator_explorer::app::state::Section::AlongX;
    app.settings.pinned = Some((0.8, 0.4));
    snapshot("app-chiang-shaded", app);
}

#[test]
fn expression_editor() {
    use terminator_explorer::app::user::UserSource;
    let mut app = ExplorerApp::default();
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("techniques/cosine-power.toml");
    let t = terminator_core::UserTechnique::load(&file).unwrap();
    let id = app.settings.add_user(UserSource::of(&t)).unwrap();
    let entry = app.settings.user_entry_mut(id).unwrap();
    entry.values[0] = 2.5;
    // A draft being typed: the error and its position show, the last good version stays up.
    entry.draft.expr = format!("{} * ", entry.good.expr);
    entry.edited();
    app.settings.view = View::Figure1;
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::Expression;
    app.settings.pinned = Some((0.9, 0.4));
    snapshot("app-expression", app);
}

#[test]
fn a_loaded_normal_map_with_its_density() {
    let mut app = ExplorerApp::default();
    let map = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/rivets-normal.png");
    app.load_map(
        &map,
        terminator_core::MapKind::Normal(terminator_core::YConvention::Gl),
    )
    .expect("the example map loads");
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::SphereRow;
    snapshot("app-normal-map", app);
}

#[test]
fn a_mapped_gltf_mesh_with_its_row() {
    let mut app = ExplorerApp::default();
    let mesh = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/rivets-sphere.glb");
    app.load_mesh(&mesh).expect("the example mesh loads");
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::SphereRow;
    app.settings.pinned = Some((0.3, 0.9));
    snapshot("app-mesh", app);
}

#[test]
fn figure_1_as_moonray_ships_it() {
    let mut app = ExplorerApp::default();
    app.settings.view = View::Figure1;
    app.settings.params.renderer = terminator_core::renderer::Renderer::MoonRay;
    // In DreamWorks' band, where MoonRay's fixed constants and the paper's α, δ differ.
    app.settings.pinned = Some((0.6, 0.95));
    snapshot("app-renderer-moonray", app);
}
