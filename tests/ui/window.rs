//! Drives the real app headless through its accessibility tree with egui_kittest.

use egui::accesskit::Role;
use egui::{Key, Modifiers};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use terminator_core::{Colormap, Field, GridSize, Preset, Quantity, Technique};
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::state::{PixelOverlay, View};

use crate::harness::{click_at, harness, settle, text_of, type_expression};

fn generation(h: &Harness<'_, ExplorerApp>, t: Technique) -> u64 {
    h.state()
        .heatmaps
        .get(t)
        .expect("heatmap exists")
        .generation
}

#[test]
fn moving_alpha_changes_the_heatmap() {
    let mut h = harness(ExplorerApp::default());
    assert_eq!(h.state().settings.technique, Technique::DreamWorks.into());
    let before = h
        .state()
        .heatmaps
        .get(Technique::DreamWorks)
        .unwrap()
        .image
        .clone();
    let gen_before = generation(&h, Technique::DreamWorks);
    h.get_by_role_and_label(Role::Slider, "α").focus();
    h.run();
    for _ in 0..5 {
        h.key_press(Key::ArrowRight);
        h.run();
    }
    let alpha = h.state().settings.params.alpha;
    assert!(alpha > 0.05, "α did not move: {alpha}");
    assert!(generation(&h, Technique::DreamWorks) > gen_before);
    let after = h
        .state()
        .heatmaps
        .get(Technique::DreamWorks)
        .unwrap()
        .image
        .clone();
    assert_ne!(before.pixels, after.pixels, "the heatmap did not change");
    // And the pixels are those of the new α.
    let key = h
        .state()
        .heatmaps
        .get(Technique::DreamWorks)
        .unwrap()
        .key
        .clone();
    assert_eq!(key.params.alpha, alpha);
}

#[test]
fn idle_frames_do_no_evaluation() {
    let mut h = harness(ExplorerApp::default());
    let n = h.state().heatmaps.evaluations;
    for _ in 0..5 {
        h.step();
    }
    assert_eq!(h.state().heatmaps.evaluations, n);
}

#[test]
fn switching_technique_and_view() {
    let mut h = harness(ExplorerApp::default());
    // The cross-section legend also has a "(d) Chiang" entry, so pick the popup's item by role.
    h.get_by_role_and_label(Role::ComboBox, "Technique").click();
    h.run();
    h.query_all_by_label("(d) Chiang")
        .find(|n| n.accesskit_node().role() == Role::Button)
        .expect("popup item")
        .click();
    h.run();
    assert_eq!(h.state().settings.technique, Technique::Chiang.into());
    assert!(h.state().heatmaps.get(Technique::Chiang).is_some());

    h.get_by_label("Figure 1").click();
    h.run();
    assert_eq!(h.state().settings.view, View::Figure1);
    for t in Technique::FIGURE_1 {
        assert!(h.state().heatmaps.get(t).is_some(), "no panel for {t}");
        assert!(
            h.query_all_by_label(&t.panel_label()).count() >= 1,
            "no label for {t}"
        );
    }
    // Ctrl+T cycles the technique.
    h.key_press_modifiers(Modifiers::COMMAND, Key::T);
    h.run();
    assert_eq!(h.state().settings.technique, Technique::DreamWorks.into());
}

#[test]
fn presets_set_both_sliders() {
    let mut h = harness(ExplorerApp::default());
    h.get_by_label("MoonRay (ISPC)").click_accesskit();
    h.run();
    let p = h.state().settings.params;
    assert!(Preset::MoonRay.matches(&p));
    let alpha = h
        .get_by_role_and_label(Role::Slider, "α")
        .accesskit_node()
        .numeric_value()
        .unwrap();
    let delta = h
        .get_by_role_and_label(Role::Slider, "δ")
        .accesskit_node()
        .numeric_value()
        .unwrap();
    assert!((alpha - 0.02).abs() < 1e-4, "α slider shows {alpha}");
    assert!((delta - 0.13).abs() < 1e-4, "δ slider shows {delta}");
    h.get_by_label("Eq. 3").click_accesskit();
    h.run();
    assert_eq!(h.state().settings.params.delta, 0.0);
    assert_eq!(
        h.get_by_role_and_label(Role::Slider, "δ")
            .accesskit_node()
            .numeric_value(),
        Some(0.0)
    );
}

#[test]
fn export_through_the_typed_path_writes_the_export_grid() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("from-window.png");
    let mut app = ExplorerApp::default();
    app.settings.resolution = 128;
    app.settings.colormap = Colormap::Inferno;
    let mut h = harness(app);
    h.key_press_modifiers(Modifiers::COMMAND, Key::E);
    h.run();
    assert!(h.state().export.open);
    h.state_mut().settings.export_path.clear();
    h.get_by_label("path").focus();
    h.run();
    h.get_by_label("path").type_text(path.to_str().unwrap());
    h.run();
    h.get_by_role_and_label(Role::Button, "Export").click();
    h.run();
    let status = h.state().export.status.clone();
    assert!(matches!(status, Some(Ok(_))), "{status:?}");
    // Decode and compare with the core's values on the export grid, in the window's colours.
    let img = image::open(&path).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (128, 128));
    let s = &h.state().settings;
    let grid =
        Field::new(s.selected(), s.params, s.quantity).evaluate(GridSize::square(128).unwrap());
    let lut = Colormap::Inferno.lut();
    for (px, &v) in img.pixels().zip(&grid.values) {
        assert_eq!(px.0, lut.color(v));
    }
    // A failing export says so and writes nothing.
    let bad = dir.path().join("nope/x.png");
    h.state_mut().settings.export_path = bad.display().to_string();
    h.get_by_role_and_label(Role::Button, "Export").click();
    h.run();
    assert!(matches!(h.state().export.status, Some(Err(_))));
    assert!(!bad.exists());
    assert!(h.query_all_by_label_contains("cannot write").count() >= 1);
}

#[test]
fn corrupt_saved_state_loads_defaults_with_a_note() {
    let app = ExplorerApp::from_saved(Some("{\"technique\": 42, garbage"));
    assert_eq!(
        app.settings,
        terminator_explorer::app::state::Settings::default()
    );
    let h = harness(app);
    h.get_by_label_contains("defaults loaded");
}

#[test]
fn an_over_long_saved_draft_is_dropped_with_a_note() {
    // A session saved with a 100 000-character draft (say, from an older version without
    // bounds): the window starts, keeps the last good version, and says what it dropped.
    let mut app = ExplorerApp::default();
    let id = app.settings.add_user(Default::default()).unwrap();
    let good = app.settings.user_entry(id).unwrap().good.clone();
    app.settings.user_entry_mut(id).unwrap().draft.expr = vec!["x"; 50_000].join("+");
    let restored = ExplorerApp::from_saved(Some(&app.settings.to_json()));
    let entry = restored
        .settings
        .user_entry(id)
        .expect("the technique stays");
    assert_eq!(entry.draft, good);
    let note = restored.note.clone().expect("a note");
    assert!(note.contains("draft") && note.contains("dropped"), "{note}");
    let h = harness(restored);
    h.get_by_label_contains("was dropped");
}

#[test]
fn saved_state_restores_the_session() {
    let mut app = ExplorerApp::default();
    app.settings.technique = Technique::Sine.into();
    app.settings.quantity = Quantity::Shaded;
    let restored = ExplorerApp::from_saved(Some(&app.settings.to_json()));
    assert_eq!(restored.settings, app.settings);
    assert!(restored.note.is_none());
}

#[test]
fn reset_all_restores_defaults() {
    let mut app = ExplorerApp::default();
    app.settings.params.alpha = 0.4;
    app.settings.view = View::Figure1;
    let mut h = harness(app);
    h.get_by_label("Reset all").click();
    h.run();
    assert_eq!(
        h.state().settings,
        terminator_explorer::app::state::Settings::default()
    );
}

/// The heatmap's texture is the core's `Field` on the plot's own pixels over the window in
/// view, colour for colour: at the whole square, and after a zoom to a 1e-5 rad window at the
/// horizon, where the grid's cells are 1e-8 rad apart.
#[test]
fn window_pixels_match_the_core_at_screen_density_at_any_zoom() {
    let mut h = harness(ExplorerApp::default());
    let deep = terminator_core::Window::new(0.7, 0.70001, 0.87078, 0.87082).unwrap();
    for window in [terminator_core::Window::FULL, deep] {
        h.state_mut().window = window;
        h.run();
        let app = h.state();
        let heatmap = app.heatmaps.get(Technique::DreamWorks).unwrap();
        let size = heatmap.key.size();
        assert_eq!(size.window, window);
        // One cell a physical pixel of the plot area.
        assert_eq!([size.width, size.height], app.panel_px);
        assert!(size.width > 300 && size.height > 300, "{size:?}");
        let s = &app.settings;
        let grid = Field::new(s.selected(), s.params, s.quantity).evaluate(size);
        let lut = s.colormap.lut();
        let shown = &heatmap.image;
        assert_eq!(shown.pixels.len(), grid.values.len());
        for (c, &v) in shown.pixels.iter().zip(&grid.values) {
            assert_eq!([c.r(), c.g(), c.b()], lut.color(v));
        }
        // The deep window straddles the horizon: culled cells above it, lit ones below.
        if window == deep {
            let (lo, hi) = grid
                .values
                .iter()
                .fold((1f32, 0f32), |(lo, hi), &v| (lo.min(v), hi.max(v)));
            assert!(lo == 0.0 && hi > 0.0, "{lo}..{hi}");
        }
    }
}

/// The middle of the sphere image.
fn sphere_centre(h: &Harness<'_, ExplorerApp>) -> egui::Pos2 {
    crate::harness::preview_centre(h)
}

#[test]
fn hovering_a_sphere_pixel_marks_its_point_on_the_heatmap() {
    let mut h = harness(ExplorerApp::default());
    let c = sphere_centre(&h);
    h.hover_at(c);
    h.run();
    let marker = h
        .state()
        .sphere_marker
        .expect("a sphere pixel is under the pointer");
    assert!((0.0..=std::f32::consts::FRAC_PI_2).contains(&marker.x));
    // The readout shows both forms of G and says which one renders.
    assert!(h.query_all_by_label_contains("G(ng, ns, wi)").count() >= 1);
    assert!(h.query_all_by_label_contains("G(x, y)").count() >= 1);
    assert!(
        h.query_all_by_label_contains("uses the vector form")
            .count()
            >= 1
    );
    // Off the sphere, no marker.
    h.hover_at(egui::pos2(5.0, 5.0));
    h.run();
    assert!(h.state().sphere_marker.is_none());
}

#[test]
fn dragging_a_sphere_moves_the_light_and_reshades() {
    let mut h = harness(ExplorerApp::default());
    let before = h.state().settings.preview.scene.light;
    let shades = h.state().previews.reshades;
    let c = sphere_centre(&h);
    h.hover_at(c);
    h.run();
    h.drag_at(c);
    h.run();
    for k in 1..=4 {
        h.hover_at(c + egui::vec2(-10.0 * k as f32, 6.0 * k as f32));
        h.run();
    }
    h.drop_at(c + egui::vec2(-40.0, 24.0));
    h.run();
    let after = h.state().settings.preview.scene.light;
    assert!(
        after.azimuth < before.azimuth - 10.0,
        "{before:?} -> {after:?}"
    );
    assert!(
        after.elevation < before.elevation - 5.0,
        "{before:?} -> {after:?}"
    );
    assert!(h.state().previews.reshades > shades);
}

#[test]
fn scatter_overlay_and_sphere_row() {
    let mut app = ExplorerApp::default();
    app.settings.preview.overlay = PixelOverlay::Points;
    let mut h = harness(app);
    h.get_by_label("Spheres (a)–(e)").click();
    h.run();
    for t in Technique::FIGURE_1 {
        assert!(h.state().previews.texture(t).is_some(), "no sphere for {t}");
    }
    let scene = h.state().settings.preview.scene();
    assert!(h.state_mut().previews.scatter(&scene).len() > 500);
}

#[test]
fn sphere_export_from_the_window() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("row.png");
    let mut h = harness(ExplorerApp::default());
    h.get_by_label("Export row…").click();
    h.run();
    assert!(h.state().export.open);
    h.state_mut().settings.export_path = path.display().to_string();
    h.get_by_role_and_label(Role::Button, "Export").click();
    h.run();
    let status = h.state().export.status.clone();
    assert!(matches!(status, Some(Ok(_))), "{status:?}");
    let img = image::open(&path).unwrap();
    assert!(img.width() > 5 * 256);
}

#[test]
fn metrics_table_sorts_and_shades_its_region() {
    let mut app = ExplorerApp::default();
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::Metrics;
    let mut h = harness(app);
    use terminator_core::metrics::Metric;
    // A row for each of (a)–(e).
    assert!(h.state().metrics.computations >= 5);
    let header = h.get_by_label(Metric::LossAwayFromHorizon.heading()).rect();
    h.hover_at(header.center());
    h.run();
    assert!(matches!(
        h.state().metric_region,
        Some(terminator_core::metrics::Region::AwayFromHorizon { .. })
    ));
    h.get_by_label(Metric::EnergyKept.heading()).click();
    h.run();
    assert_eq!(
        h.state().settings.metrics.sort,
        Some(terminator_core::metrics::Metric::EnergyKept)
    );
    // Moving α recomputes only DreamWorks.
    let before = h.state().metrics.computations;
    h.state_mut().settings.params.alpha = 0.2;
    h.run();
    assert_eq!(h.state().metrics.computations, before + 1);
}

#[test]
fn compare_view_shows_a_and_b_and_their_difference() {
    let mut h = harness(ExplorerApp::default());
    h.get_by_label("Compare").click();
    h.run();
    assert_eq!(h.state().settings.view, View::Compare);
    let d = h.state().heatmaps.difference().expect("difference texture");
    assert!(d.keys.0.technique.is(Technique::DreamWorks));
    assert!(d.keys.1.technique.is(Technique::Chiang));
    // Over a round range: DreamWorks − Chiang differ by up to 0.98, and the bar reads ±1.
    assert_eq!(d.range, 1.0);
    h.get_by_label_contains("A − B: DreamWorks − Chiang");
}

#[test]
fn framework_panel_explains_every_shown_technique() {
    let mut app = ExplorerApp::default();
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::Framework;
    app.settings.pinned = Some((1.0, 0.8));
    let mut h = harness(app);
    let explained = |h: &egui_kittest::Harness<'_, ExplorerApp>, t: Technique| {
        h.query_all_by_label_contains(&format!("{}: G =", t.panel_label()))
            .count()
    };
    // (a)–(e) under their one name; (f)–(i) only with them on.
    for t in Technique::FIGURE_1 {
        assert_eq!(explained(&h, t), 1, "{t}");
    }
    for t in Technique::extras() {
        assert_eq!(explained(&h, t), 0, "{t} with (f)–(i) off");
    }
    assert!(
        h.query_all_by_label_contains("below the geometric horizon: culled")
            .count()
            >= 3
    );
    h.state_mut().settings.extras = true;
    h.run();
    for t in Technique::ALL {
        assert_eq!(explained(&h, t), 1, "{t}");
    }
}

#[test]
fn copy_code_puts_the_snippet_on_the_clipboard() {
    let mut h = harness(ExplorerApp::default());
    h.get_by_label("Copy code").click();
    h.run();
    h.get_by_label("GLSL").click_accesskit();
    h.run();
    let (lang, code) = h.state().copied.clone().expect("copied");
    assert_eq!(lang, terminator_core::snippet::Lang::Glsl);
    assert!(code.contains("float shadow_terminator(vec3 ng, vec3 ns, vec3 wi)"));
    h.get_by_label_contains("Copied the GLSL snippet");
}

#[test]
fn hovering_the_heatmap_reads_out_the_shown_techniques_and_clicking_pins() {
    let mut h = harness(ExplorerApp::default());
    let heading = crate::harness::title_rect(&h, "(e) DreamWorks");
    let inside = egui::pos2(heading.left() + 250.0, heading.bottom() + 200.0);
    h.hover_at(inside);
    h.run();
    // The readout lists x and y in radians and degrees, and a value for each of Figure 1's
    // techniques under their one name; with (f)–(i) off, neither it nor the cross-section's
    // legend names them.
    assert!(h.query_all_by_label_contains(" rad (").count() >= 3);
    for t in Technique::FIGURE_1 {
        assert!(
            h.query_all_by_label(&t.panel_label()).count() >= 1,
            "no readout row for {t}"
        );
    }
    for t in Technique::extras() {
        assert_eq!(
            h.query_all_by_label(&t.panel_label()).count(),
            0,
            "{t} is listed with (f)–(i) off"
        );
    }
    h.state_mut().settings.extras = true;
    h.run();
    for t in Technique::extras() {
        // Its readout row and its line in the legend.
        assert!(
            h.query_all_by_label(&t.panel_label()).count() >= 2,
            "no readout row for {t}"
        );
    }
    h.state_mut().settings.extras = false;
    h.run();
    assert!(h.state().settings.pinned.is_none());
    click_at(&mut h, inside);
    let (x, y) = h.state().settings.pinned.expect("a click pins the point");
    assert!(
        (0.0..=std::f32::consts::FRAC_PI_2).contains(&x) && y.abs() <= std::f32::consts::FRAC_PI_2
    );
    // Away from the plots the readout shows the pinned point.
    h.hover_at(egui::pos2(5.0, 845.0));
    h.run();
    h.get_by_label("Pinned point");
}

#[test]
fn writing_a_technique_in_the_editor() {
    use terminator_explorer::app::state::BottomTab;
    use terminator_explorer::app::user::TechniqueId;
    let mut h = harness(ExplorerApp::default());
    h.get_by_label("✏ Write your own").click();
    h.run();
    let id = h.state().settings.technique;
    assert!(matches!(id, TechniqueId::User { .. }), "{id:?}");
    assert_eq!(h.state().settings.bottom_tab, BottomTab::Expression);
    let first = h
        .state()
        .heatmaps
        .get(id)
        .expect("a heatmap of the new technique")
        .generation;

    // The reference beside the editor: a row a variable, at the size of the text around it
    // (it was one line of small text).
    let variable = h.get_by_label("ng_wi").rect();
    let name = h.get_by_label("Name").rect();
    assert!(
        variable.height() >= name.height() - 1.0,
        "the reference is {variable:?} against {name:?}"
    );
    assert_eq!(
        h.query_all_by_label("ns_wi").count(),
        1,
        "the variables each have their own row"
    );

    // A bad expression: the error names the position, the last good version stays on screen.
    let good = h.state().settings.resolve(id);
    type_expression(&mut h, "max(ng_wi, 0) ^");
    let error = h
        .query_all_by_label_contains("✖ expression at column 16")
        .next()
        .expect("the error beside the editor");
    assert!(text_of(&error).contains("expected"), "{}", text_of(&error));
    assert_eq!(h.state().settings.resolve(id), good);
    assert_eq!(h.state().heatmaps.get(id).unwrap().generation, first);
    assert!(
        h.query_all_by_label_contains("Showing the last version that compiled")
            .next()
            .is_some()
    );

    // An undeclared name, then declared: it compiles and gets a slider.
    type_expression(&mut h, "max(ng_wi, 0) ^ k");
    assert!(
        h.query_all_by_label_contains("unknown name 'k'")
            .next()
            .is_some()
    );
    h.get_by_label("+ Parameter").click();
    h.run();
    let t = h.state().settings.resolve(id);
    assert_eq!(t.user().unwrap().technique.expr, "max(ng_wi, 0) ^ k");
    assert!(h.state().heatmaps.get(id).unwrap().generation > first);
    let sliders = h.query_all_by_role_and_label(Role::Slider, "k").count();
    assert_eq!(sliders, 2, "one under α and δ, one in the editor");
    // Moving it re-evaluates the heatmap with the new value.
    let before = h.state().heatmaps.get(id).unwrap().generation;
    h.query_all_by_role_and_label(Role::Slider, "k")
        .next()
        .unwrap()
        .focus();
    h.run();
    h.key_press(Key::ArrowRight);
    h.run();
    assert!(h.state().settings.resolve(id).user().unwrap().values[0] > 0.5);
    assert!(h.state().heatmaps.get(id).unwrap().generation > before);

    // Values outside [0, 1] are clamped, and the panel says in how many cells.
    type_expression(&mut h, "2 * ng_wi");
    let note = h
        .query_all_by_label_contains("cells clamped into [0, 1]")
        .next()
        .expect("the clamped-cell count");
    let text = text_of(&note);
    let clamped = h.state().heatmaps.get(id).unwrap().clamped;
    assert!(clamped.out_of_range > 0);
    assert!(text.starts_with(&clamped.total().to_string()), "{text}");

    // It is a panel of the Figure 1 view, and it is saved with the session.
    h.get_by_label("Figure 1").click();
    h.run();
    assert!(h.query_all_by_label("(user) mine").count() >= 1);
    assert!(h.state().heatmaps.get(Technique::DreamWorks).is_some());
    let json = h.state().settings.to_json();
    let back = terminator_explorer::app::state::Settings::from_json(&json).unwrap();
    assert_eq!(back.resolve(id), h.state().settings.resolve(id));

    // Deleting it takes its panel and textures with it; the controls fall back to the default.
    h.get_by_label("Delete").click();
    h.run();
    assert!(h.state().settings.user.is_empty());
    assert_eq!(h.state().settings.technique, Technique::DreamWorks.into());
    assert!(h.state().heatmaps.get(id).is_none());
    assert!(h.state().previews.texture(id).is_none());
    assert_eq!(h.query_all_by_label("(user) mine").count(), 0);
}

#[test]
fn technique_files_load_and_save_from_the_editor() {
    let dir = tempfile::tempdir().unwrap();
    let examples = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("techniques");
    let mut app = ExplorerApp::default();
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::Expression;
    app.editor.path = examples.join("cosine-power.toml").display().to_string();
    let mut h = harness(app);
    h.get_by_label("Load").click();
    h.run();
    let t = h.state().settings.selected();
    assert_eq!(t.id(), "cosine-power");
    assert_eq!(h.query_all_by_role_and_label(Role::Slider, "k").count(), 2);
    // Save it elsewhere and read it back with the core: the same technique.
    let out = dir.path().join("saved.toml");
    h.state_mut().editor.path = out.display().to_string();
    h.get_by_label("Save").click();
    h.run();
    let saved = terminator_core::UserTechnique::load(&out).unwrap();
    assert_eq!(&saved, t.user().unwrap().technique.as_ref());
    // A bad path is one line in the tab, and nothing changes.
    h.state_mut().editor.path = dir.path().join("missing.toml").display().to_string();
    h.get_by_label("Load").click();
    h.run();
    let status = h.state().editor.status.clone().unwrap().unwrap_err();
    assert!(status.contains("missing.toml"), "{status}");
    assert_eq!(h.state().settings.user.len(), 1);
}

// ---- The user's maps, the density of lit pixels, the changed pixels and the close-ups ----

/// Steps until the map picked, dropped or reloaded has been read on its worker thread.
fn read_maps(h: &mut Harness<'_, ExplorerApp>) {
    let start = std::time::Instant::now();
    while h.state().maps.loading().is_some() {
        assert!(start.elapsed().as_secs() < 60, "the map was never read");
        std::thread::sleep(std::time::Duration::from_millis(10));
        h.step();
    }
    h.run();
}

/// Writes a 64×64 RGB8 normal map (OpenGL convention): a tilt toward +s with a ripple along t.
fn write_normal_map(path: &std::path::Path) {
    let enc = |v: f32| ((v * 0.5 + 0.5) * 255.0).round() as u8;
    let img = image::RgbImage::from_fn(64, 64, |_, y| {
        let ripple = 0.5 * (y as f32 / 64.0 * std::f32::consts::TAU * 4.0).sin();
        let n = terminator_core::Vec3::new(0.6, ripple, 1.0).normalize();
        image::Rgb([enc(n.x), enc(n.y), enc(n.z)])
    });
    img.save(path).expect("the map is written");
}

/// The selected sphere as the window's one-sample geometry renders it now.
fn sphere_pixels(h: &Harness<'_, ExplorerApp>) -> Vec<u8> {
    let app = h.state();
    let key = app.preview_key();
    let g = app.previews.geometry().expect("a geometry");
    assert_eq!(
        g.surface, key.scene.surface,
        "the geometry is of the scene shown"
    );
    g.render(app.settings.selected(), &key.params, &key.scene)
        .into_raw()
}

#[test]
fn loading_a_normal_map_puts_it_on_the_spheres() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tilt-normal.png");
    write_normal_map(&path);
    let mut h = harness(ExplorerApp::default());
    let before = sphere_pixels(&h);
    let shades = h.state().previews.reshades;
    let kind = terminator_core::MapKind::Normal(terminator_core::YConvention::Gl);
    h.state_mut().load_map(&path, kind).unwrap();
    h.run();
    let app = h.state();
    let texture = app.settings.preview.texture().expect("loaded").clone();
    assert_eq!((texture.width, texture.height), (64, 64));
    // The scene the spheres, the refinement and the exports use carries it…
    let scene = app.preview_key().scene;
    let map = scene
        .surface
        .map
        .as_ref()
        .expect("the map is on the surface");
    assert!(std::sync::Arc::ptr_eq(&map.texture, &texture));
    // …the spheres were shaded again with it, and their pixels changed.
    assert!(app.previews.reshades > shades);
    assert_ne!(sphere_pixels(&h), before, "the sphere did not change");
    // The panel shows its thumbnail's caption and its controls.
    h.get_by_label("tilt-normal.png, 64×64, normal (gl)");
    assert_eq!(
        h.query_all_by_role_and_label(Role::Slider, "map strength K")
            .count(),
        1
    );
    assert_eq!(
        h.query_all_by_role_and_label(Role::Slider, "tiles").count(),
        1
    );
    // The strength and the tiles reach the surface.
    h.state_mut().settings.preview.map.as_mut().unwrap().tiles = 4;
    h.run();
    let tiles = h
        .state()
        .previews
        .geometry()
        .unwrap()
        .surface
        .map
        .as_ref()
        .unwrap()
        .tiles;
    assert_eq!(tiles, 4);
    // Switching the green convention reads the file again; Clear goes back to the bumps.
    h.get_by_label("dx (down)").click_accesskit();
    h.run();
    read_maps(&mut h);
    let again = h.state().settings.preview.texture().unwrap().clone();
    assert!(!std::sync::Arc::ptr_eq(&again, &texture));
    assert_eq!(
        again.kind,
        terminator_core::MapKind::Normal(terminator_core::YConvention::Dx)
    );
    assert_eq!(h.state().settings.preview.map.as_ref().unwrap().tiles, 4);
    h.get_by_label("Clear").click_accesskit();
    h.run();
    assert!(h.state().settings.preview.map.is_none());
    assert!(h.state().previews.geometry().unwrap().surface.map.is_none());
}

#[test]
fn a_bad_map_file_leaves_the_surface_and_says_why() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("good.png");
    write_normal_map(&good);
    let bad = dir.path().join("garbage.png");
    std::fs::write(&bad, b"this is not a picture at all").unwrap();
    let mut h = harness(ExplorerApp::default());
    h.state_mut()
        .load_map(&good, terminator_core::MapKind::Height)
        .unwrap();
    h.run();
    let loaded = h.state().settings.preview.clone();
    let err = h
        .state_mut()
        .load_map(&bad, terminator_core::MapKind::Height)
        .unwrap_err();
    assert!(!err.contains('\n') && err.contains("garbage.png"), "{err}");
    h.run();
    let now = &h.state().settings.preview;
    assert_eq!(now.map, loaded.map, "the previous map stays");
    assert!(std::sync::Arc::ptr_eq(
        now.texture().unwrap(),
        loaded.texture().unwrap()
    ));
    assert_eq!(h.state().maps.note.as_deref(), Some(err.as_str()));
    // In the panel and in the status bar.
    assert_eq!(h.query_all_by_label(&err).count(), 2);
    // A missing file too; a good load clears the note.
    let missing = dir.path().join("missing.png");
    let err = h
        .state_mut()
        .load_map(&missing, terminator_core::MapKind::Height)
        .unwrap_err();
    assert!(err.contains("missing.png"), "{err}");
    h.state_mut()
        .load_map(&good, terminator_core::MapKind::Height)
        .unwrap();
    h.run();
    assert!(h.state().maps.note.is_none());
    assert_eq!(h.query_all_by_label(&err).count(), 0);
}

#[test]
fn a_saved_map_is_loaded_again_at_start() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("saved-normal.png");
    write_normal_map(&path);
    let mut app = ExplorerApp::default();
    let kind = terminator_core::MapKind::Normal(terminator_core::YConvention::Dx);
    app.load_map(&path, kind).unwrap();
    app.settings.preview.scene.surface.kind = terminator_core::SurfaceKind::Plane;
    let source = app.settings.preview.map.as_mut().unwrap();
    (source.strength, source.tiles) = (2.5, 8);
    let json = app.settings.to_json();
    // The path, kind, strength and tiles are saved; the texture is not.
    let back = terminator_explorer::app::state::Settings::from_json(&json).unwrap();
    let saved = back.preview.map.as_ref().expect("the map is saved");
    assert_eq!(saved.path, std::path::absolute(&path).unwrap());
    assert_eq!((saved.kind, saved.strength, saved.tiles), (kind, 2.5, 8));
    assert!(saved.texture.is_none());
    assert_eq!(back.preview.overlay, PixelOverlay::Density);
    // Starting from it reads the file again.
    let restored = ExplorerApp::from_saved(Some(&json));
    assert_eq!(restored.settings, app.settings);
    let texture = restored.settings.preview.texture().expect("loaded again");
    assert_eq!((texture.kind, texture.width), (kind, 64));
    assert!(restored.maps.note.is_none());
    let scene = restored.preview_key().scene;
    assert_eq!(scene.surface.map.as_ref().unwrap().tiles, 8);
    // With the file gone: the procedural bumps, and a note that says so.
    std::fs::remove_file(&path).unwrap();
    let fallback = ExplorerApp::from_saved(Some(&json));
    assert!(fallback.settings.preview.map.is_none());
    assert!(fallback.preview_key().scene.surface.map.is_none());
    let note = fallback.maps.note.clone().expect("a note");
    assert!(
        note.contains("saved-normal.png")
            && note.contains("procedural bumps")
            && !note.contains('\n'),
        "{note}"
    );
    let h = harness(fallback);
    assert!(h.query_all_by_label(&note).count() >= 1);
}

#[test]
fn a_loaded_map_shows_the_density_of_lit_pixels_on_the_heatmaps() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("density-normal.png");
    write_normal_map(&path);
    let mut app = ExplorerApp::default();
    app.settings.view = View::Compare;
    let mut h = harness(app);
    assert_eq!(h.state().settings.preview.overlay, PixelOverlay::Off);
    let kind = terminator_core::MapKind::Normal(terminator_core::YConvention::Gl);
    h.state_mut().load_map(&path, kind).unwrap();
    assert_eq!(h.state().settings.preview.overlay, PixelOverlay::Density);
    settle(&mut h);
    let app = h.state();
    let key = app.analysis.key().expect("analysed");
    assert_eq!(
        key.preview,
        app.preview_key(),
        "the density is of the map's spheres"
    );
    let density = app.analysis.density().expect("a density");
    assert_eq!((density.columns, density.rows), (64, 128));
    assert!(
        density.total > 1000 && density.peak() > 0,
        "{}",
        density.total
    );
    assert!(app.analysis.density_texture().is_some());
    // The user can take it off again, and choose it back, in the controls.
    h.get_by_label("Off").click_accesskit();
    h.run();
    assert_eq!(h.state().settings.preview.overlay, PixelOverlay::Off);
    h.get_by_label("Density").click_accesskit();
    h.run();
    assert_eq!(h.state().settings.preview.overlay, PixelOverlay::Density);
}

#[test]
fn the_changes_table_has_a_row_per_technique() {
    let mut app = ExplorerApp::default();
    app.settings.extras = true;
    let mut h = harness(app);
    settle(&mut h);
    let app = h.state();
    let ids: Vec<_> = app.analysis.changes().iter().map(|(id, _)| *id).collect();
    assert_eq!(ids, app.settings.figure_techniques());
    assert_eq!(ids.len(), 9);
    for (id, c) in app.analysis.changes() {
        let t = app.settings.resolve(*id);
        assert!(c.lit > 1000 && c.changed <= c.lit, "{t}: {c:?}");
        if t.is(Technique::Harsh) {
            assert_eq!(c.changed, 0);
        }
        if t.is(Technique::DreamWorks) {
            assert_eq!(c.outside_band, Some(0));
        }
    }
    // The table folds under the selected technique's sentence: open it.
    let outside = terminator_explorer::app::changes_table::CHANGES_HEADINGS[3];
    assert!(h.query_by_label(outside).is_none());
    let panel = h.get_by_label("Surface").rect().left();
    h.get_by_label("Every technique").click();
    h.run();
    h.get_by_label(outside);
    // The open table scrolls sideways in the panel rather than widening it.
    assert_eq!(h.get_by_label("Surface").rect().left(), panel);
    let dw = h.state().analysis.changes()[4].1;
    h.get_by_label(&terminator_explorer::app::changes_table::summary(
        "DreamWorks",
        &dw,
    ));
    h.get_by_label_contains("Changed pixels (of ");
    // Moving α works them out again.
    let runs = h.state().analysis.runs;
    h.state_mut().settings.params.alpha = 0.2;
    settle(&mut h);
    assert!(h.state().analysis.runs > runs);
    assert_eq!(h.state().analysis.key().unwrap().preview.params.alpha, 0.2);
}

#[test]
fn the_close_up_shows_under_the_sphere_and_toggles() {
    let mut h = harness(ExplorerApp::default());
    assert!(h.state().settings.preview.close_up, "on by default");
    settle(&mut h);
    let selected = h.state().settings.technique;
    assert!(h.state().analysis.close_up(selected).is_some());
    assert_eq!(h.state().analysis.key().unwrap().close_ups, vec![selected]);
    let tex = h.state().analysis.close_up(selected).unwrap().size();
    assert_eq!(tex, [256, 256]);
    h.get_by_label("Close-up of the terminator band")
        .click_accesskit();
    h.run();
    assert!(!h.state().settings.preview.close_up);
    settle(&mut h);
    assert!(h.state().analysis.close_up(selected).is_none());
    // On again, with the sphere row showing: every sphere of the row gets one.
    h.get_by_label("Close-up of the terminator band")
        .click_accesskit();
    h.get_by_label("Spheres (a)–(e)").click();
    settle(&mut h);
    for t in Technique::FIGURE_1 {
        assert!(
            h.state().analysis.close_up(t).is_some(),
            "no close-up for {t}"
        );
    }
    // The toggle is saved.
    let mut s = h.state().settings.clone();
    s.preview.close_up = false;
    let back = terminator_explorer::app::state::Settings::from_json(&s.to_json()).unwrap();
    assert!(!back.preview.close_up);
}

/// A file dropped on the window, as the windowing system hands it over.
#[derive(Debug)]
struct Dropped(std::path::PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.0
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

#[test]
fn dropped_images_are_maps_and_dropped_toml_files_are_techniques() {
    let dir = tempfile::tempdir().unwrap();
    let image = dir.path().join("dropped-normal.PNG");
    write_normal_map(&image);
    let technique =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("techniques/cosine-power.toml");
    let mut app = ExplorerApp::default();
    app.settings.preview.scene.surface.kind = terminator_core::SurfaceKind::Tilt;
    let mut h = harness(app);
    for path in [image.clone(), technique] {
        h.input_mut()
            .dropped_files
            .push(std::sync::Arc::new(Dropped(path)));
    }
    h.run();
    // The image is read on a worker thread, the window going on meanwhile.
    read_maps(&mut h);
    let app = h.state();
    let texture = app
        .settings
        .preview
        .texture()
        .expect("the image loaded as a map");
    assert_eq!(
        texture.kind,
        terminator_core::MapKind::Normal(terminator_core::YConvention::Gl)
    );
    assert_eq!(
        app.settings.preview.scene.surface.kind,
        terminator_core::SurfaceKind::Bumps
    );
    assert_eq!(
        app.settings.user.len(),
        1,
        "only the technique file went to the editor"
    );
    assert_eq!(app.settings.selected().id(), "cosine-power");
}

#[test]
fn the_map_buttons_open_the_file_dialog() {
    let mut h = harness(ExplorerApp::default());
    assert_eq!(
        h.query_all_by_label_contains("Load a bump (height) map")
            .count(),
        0
    );
    h.get_by_label("Bump map…").click_accesskit();
    h.run();
    assert!(
        h.query_all_by_label_contains("Load a bump (height) map")
            .count()
            >= 1
    );
    // The map controls show only for the surfaces that take a map.
    h.state_mut().settings.preview.scene.surface.kind = terminator_core::SurfaceKind::LowPoly;
    h.run();
    assert_eq!(h.query_all_by_label("Normal map…").count(), 0);
}

#[test]
fn under_a_renderer_the_readout_shows_the_papers_value_beside_the_renderers() {
    let mut app = ExplorerApp::default();
    app.settings.params.renderer = terminator_core::renderer::Renderer::MoonRay;
    // In DreamWorks' band at x = 0.6: MoonRay's fixed constants and the paper's α, δ differ.
    app.settings.pinned = Some((0.6, 0.95));
    let mut h = harness(app);
    h.run();
    assert!(
        h.query_all_by_label_contains("(paper ").count() >= 1,
        "the paper's value beside MoonRay's"
    );
    assert!(
        h.query_all_by_label_contains("As MoonRay (ISPC) ships it")
            .count()
            >= 1
    );
    h.state_mut().settings.params.renderer = terminator_core::renderer::Renderer::Paper;
    h.run();
    assert_eq!(h.query_all_by_label_contains("(paper ").count(), 0);
}

#[test]
fn under_a_renderer_what_it_does_not_ship_is_greyed_and_says_so() {
    use terminator_core::renderer::Renderer;
    let mut app = ExplorerApp::default();
    app.settings.view = View::Figure1;
    app.settings.params.renderer = Renderer::MoonRay;
    let mut h = harness(app);
    h.run();
    // MoonRay ships no harsh cut (its "Off" is G = 1): panel (b) keeps the paper's formula.
    assert_eq!(h.query_all_by_label("(b) Harsh · paper").count(), 1);
    // The published options are the renderer's own under a profile: greyed.
    for option in ["Chiang smoothing", "Estevez α² clamp"] {
        assert!(
            h.get_by_label(option).accesskit_node().is_disabled(),
            "{option}"
        );
    }
    assert_eq!(h.query_all_by_label_contains("(d) Chiang ·").count(), 0);
    h.state_mut().settings.params.renderer = Renderer::Cycles;
    h.run();
    assert_eq!(
        h.query_all_by_label_contains(" · paper").count(),
        2,
        "(a) None and (e) DreamWorks"
    );
    assert_eq!(h.query_all_by_label("(e) DreamWorks · paper").count(), 1);
    h.state_mut().settings.params.renderer = Renderer::Paper;
    h.run();
    assert_eq!(h.query_all_by_label_contains(" · paper").count(), 0);
    assert!(
        !h.get_by_label("Chiang smoothing")
            .accesskit_node()
            .is_disabled()
    );
}

#[test]
fn the_side_panels_hide_and_come_back_from_their_keys_the_view_menu_and_the_tour() {
    let mut h = harness(ExplorerApp::default());
    let heading = |h: &Harness<'_, ExplorerApp>| crate::harness::title_rect(h, "(e) DreamWorks");
    // In Figure 1 the panels share the width: they grow as the heatmaps get the preview's
    // room.
    let last_panel = |h: &mut Harness<'_, ExplorerApp>| {
        h.state_mut().settings.view = View::Figure1;
        h.run();
        let x = h.state().panel_px[0] as f32;
        h.state_mut().settings.view = View::Single;
        h.run();
        x
    };
    let left = heading(&h).left();
    let centre = last_panel(&mut h);
    // F8: the controls go, and the heatmap takes their room.
    h.key_press(Key::F8);
    h.run();
    assert!(!h.state().settings.panels.controls);
    assert!(
        h.query_by_label("Shadow terminator").is_none(),
        "the controls are still drawn"
    );
    assert!(
        heading(&h).left() < left - 200.0,
        "the heatmap did not widen to the left"
    );
    h.key_press(Key::F8);
    h.run();
    assert!(h.query_by_label("Shadow terminator").is_some());
    assert_eq!(heading(&h).left(), left);
    // F9: the preview goes.
    h.key_press(Key::F9);
    h.run();
    assert!(!h.state().settings.panels.preview);
    assert!(
        h.query_by_label("Preview").is_none(),
        "the preview is still drawn"
    );
    let moved = last_panel(&mut h);
    assert!(
        moved > centre + 20.0,
        "Figure 1's panels did not grow: {centre} → {moved} px"
    );
    // The View menu shows it off and brings it back.
    h.get_by_role_and_label(Role::Button, "View").click();
    h.run();
    h.get_by_label_contains("Preview panel").click();
    h.run();
    assert!(h.state().settings.panels.preview);
    assert!(h.query_by_label("Preview").is_some());
    // The tour shows both while it lasts and gives the user's back after.
    h.key_press(Key::F8);
    h.run();
    h.key_press(Key::F2);
    h.run();
    assert!(
        h.state().settings.panels.controls,
        "the tour speaks of the controls"
    );
    h.key_press(Key::Escape);
    h.run();
    assert!(
        !h.state().settings.panels.controls,
        "the user's own panels came back"
    );
    // They are saved with the settings.
    let saved = serde_json::to_string(&h.state().settings).unwrap();
    let back: terminator_explorer::app::state::Settings = serde_json::from_str(&saved).unwrap();
    assert!(!back.panels.controls && back.panels.preview);
}
