//! The tour of the talk: F2 (or Help → Tour the talk) starts it; each step sets up the window
//! as it promises and shows the core's number at the window's parameters; the last step's task
//! turns green when met; Esc gives back the user's own settings and view, and a window closed
//! mid-tour saves the user's settings, not the step's.

use egui::Key;
use egui_kittest::kittest::Queryable;
use std::collections::HashMap;
use std::f32::consts::FRAC_PI_6;
use terminator_core::metrics::Region;
use terminator_core::{GridSize, Params, Preset, Quantity, Technique, Window};
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::commands::Command;
use terminator_explorer::app::state::{BottomTab, Settings, View};
use terminator_explorer::app::tour::{BAND_WINDOW, FRAMEWORK_POINT, STEPS};

use crate::harness::{harness, text_of};

/// Settings no step would set: the tour must give these back.
fn own_settings() -> Settings {
    let mut s = Settings {
        technique: Technique::Sine.into(),
        compare_with: Technique::Estevez.into(),
        view: View::Compare,
        quantity: Quantity::Shaded,
        bottom_tab: BottomTab::Expression,
        pinned: Some((1.0, -0.5)),
        ..Settings::default()
    };
    s.params.alpha = 0.3;
    s.params.delta = 0.02;
    s.params.smoothing = false;
    s.overlays.full_curve = false;
    s
}

fn own_window() -> Window {
    Window::new(0.4, 0.6, -0.2, 0.1).expect("a window")
}

/// What each step promises about the window, checked against its state.
fn check_step(k: usize, s: &Settings, window: Window) {
    let paper = Params::default();
    let at_paper = |s: &Settings| {
        (s.params.alpha, s.params.delta, s.params.smoothing) == (paper.alpha, paper.delta, true)
    };
    match k {
        0 => {
            assert_eq!(s.view, View::Single);
            assert_eq!(s.pinned, Some(FRAMEWORK_POINT));
            assert_eq!(s.bottom_tab, BottomTab::Framework);
            assert!(s.overlays.horizon && at_paper(s));
        }
        1 => {
            assert_eq!(s.technique, Technique::Harsh.into());
            assert_eq!(s.quantity, Quantity::Shaded);
            assert_eq!(s.bottom_tab, BottomTab::SphereRow);
            assert!(s.preview.close_up);
        }
        2 => {
            assert_eq!(s.view, View::Compare);
            assert_eq!(s.technique, Technique::Estevez.into());
            assert_eq!(s.compare_with, Technique::Chiang.into());
        }
        3 => {
            assert_eq!(s.view, View::Figure1);
            assert_eq!(s.bottom_tab, BottomTab::Claims);
        }
        4 => {
            assert_eq!(s.technique, Technique::Chiang.into());
            assert_eq!(s.bottom_tab, BottomTab::SphereRow);
        }
        5 => {
            assert_eq!(s.technique, Technique::DreamWorks.into());
            assert!(s.overlays.full_curve && at_paper(s));
            assert_eq!(s.bottom_tab, BottomTab::CrossSection);
        }
        6 => {
            let moonray = Params::default().with_preset(Preset::MoonRay);
            assert_eq!(
                (s.params.alpha, s.params.delta),
                (moonray.alpha, moonray.delta)
            );
            let (x0, x1, y0, y1) = BAND_WINDOW;
            assert_eq!(
                window,
                Window::new(x0, x1, y0, y1).expect("the band's window")
            );
        }
        7 => {
            assert_eq!(s.technique, Technique::DreamWorks.into());
            assert!(at_paper(s));
        }
        _ => unreachable!("eight steps"),
    }
    if k != 6 {
        assert!(window.is_full(), "step {k} shows the whole square");
    }
}

#[test]
fn each_step_sets_up_what_it_promises_and_esc_gives_everything_back() {
    let mut app = ExplorerApp::with_settings(own_settings(), None);
    app.window = own_window();
    let before = app.settings.to_json();
    let mut h = harness(app);
    h.key_press(Key::F2);
    h.run();
    for (k, step) in STEPS.iter().enumerate() {
        assert_eq!(h.state().tour.step(), Some(k));
        h.get_by_label(&format!("Tour the talk · {} of {}", k + 1, STEPS.len()));
        h.get_by_label(step.title);
        check_step(k, &h.state().settings, h.state().window);
        // The step's region is shaded on the heatmaps.
        assert_eq!(h.state().tour.region(), step.region);
        if k + 1 < STEPS.len() {
            h.get_by_label("Next ▶").click();
            h.run();
        }
    }
    // Back goes back, to the step's own set-up.
    h.get_by_label("◀ Back").click();
    h.run();
    assert_eq!(h.state().tour.step(), Some(6));
    check_step(6, &h.state().settings, h.state().window);
    // Esc leaves, and the user's settings and view are as they were.
    h.key_press(Key::Escape);
    h.run();
    assert_eq!(h.state().tour.step(), None);
    assert_eq!(h.state().settings.to_json(), before);
    assert_eq!(h.state().window, own_window());
    assert!(h.query_by_label("Next ▶").is_none());
}

#[test]
fn the_help_menu_starts_the_tour_and_leave_ends_it() {
    let mut h = harness(ExplorerApp::with_settings(own_settings(), None));
    let before = h.state().settings.to_json();
    h.get_by_label("Help").click();
    h.run();
    h.get_by_label_contains("Tour the talk").click();
    h.run();
    assert_eq!(h.state().tour.step(), Some(0));
    h.get_by_label("Leave").click();
    h.run();
    assert_eq!(h.state().tour.step(), None);
    assert_eq!(h.state().settings.to_json(), before);
}

/// The numbers are the core's at the window's parameters, never text: the Ng-side step shows
/// the metrics' losses, and the task turns green when α and δ meet it.
#[test]
fn the_numbers_are_the_cores_and_the_task_turns_green() {
    let mut h = harness(ExplorerApp::default());
    h.key_press(Key::F2);
    h.run();
    for _ in 0..3 {
        h.get_by_label("Next ▶").click();
        h.run();
    }
    assert_eq!(h.state().tour.region(), Some(Region::NgSide));
    let size = GridSize::square(512).unwrap();
    let guard = h.state().settings.metrics.guard;
    let p = h.state().settings.params;
    let chiang = terminator_core::metrics::compute(Technique::Chiang, &p, size, guard);
    let estevez = terminator_core::metrics::compute(Technique::Estevez, &p, size, guard);
    let want = format!(
        "Light lost where y ≤ 0: Chiang {:.6}, Conty Estevez {:.6}",
        chiang.loss_ng_side, estevez.loss_ng_side
    );
    h.get_by_label_contains(&want);
    // To the task.
    for _ in 0..4 {
        h.get_by_label("Next ▶").click();
        h.run();
    }
    assert_eq!(h.state().tour.step(), Some(7));
    // At the talk's parameters the band at 30° is 3.6°: not met.
    let line = text_of(&h.get_by_label_contains("band at x = 30°"));
    assert!(line.starts_with("✖ band at x = 30°: 3.6"), "{line}");
    assert!(!line.contains("Done"), "{line}");
    // α = 5°, δ = 0: a 5° band everywhere, nothing far from the horizon dimmed.
    h.state_mut().settings.params.alpha = 5f32.to_radians();
    h.state_mut().settings.params.delta = 0.0;
    h.run();
    let line = text_of(&h.get_by_label_contains("band at x = 30°"));
    assert!(line.starts_with("✔ band at x = 30°: 5.00°"), "{line}");
    assert!(line.contains("Done: both hold."), "{line}");
    // The same band from a tiny α and a wide δ reaches light far from the horizon: red again.
    let cos30 = FRAC_PI_6.cos();
    let alpha = 2f32.to_radians();
    let delta = ((5f32.to_radians().sin() - cos30 * alpha.sin()) / (1.0 - cos30)).asin() - alpha;
    h.state_mut().settings.params.alpha = alpha;
    h.state_mut().settings.params.delta = delta;
    h.run();
    let line = text_of(&h.get_by_label_contains("band at x = 30°"));
    assert!(
        line.starts_with("✔ band") && line.contains("✖ light more than 15°"),
        "{line}"
    );
    assert!(!line.contains("Done"), "{line}");
    // A step back and forth keeps the student's attempt.
    h.get_by_label("◀ Back").click();
    h.run();
    let moonray = Params::default().with_preset(Preset::MoonRay);
    assert_eq!(h.state().settings.params.alpha, moonray.alpha);
    h.get_by_label("Next ▶").click();
    h.run();
    assert_eq!(h.state().settings.params.alpha, alpha);
    assert_eq!(h.state().settings.params.delta, delta);
}

/// Esc while typing in a number box ends the edit, not the tour; Reset all ends the tour and
/// resets everything.
#[test]
fn esc_in_a_number_box_keeps_the_tour_and_reset_all_ends_it() {
    let mut h = harness(ExplorerApp::with_settings(own_settings(), None));
    h.key_press(Key::F2);
    h.run();
    for _ in 0..7 {
        h.get_by_label("Next ▶").click();
        h.run();
    }
    let alpha_box = h
        .get_all_by_role(egui::accesskit::Role::SpinButton)
        .next()
        .expect("the α box");
    alpha_box.click();
    h.run();
    assert!(
        h.ctx.egui_wants_keyboard_input(),
        "the box takes the keyboard"
    );
    h.key_press(Key::Escape);
    h.run();
    assert_eq!(
        h.state().tour.step(),
        Some(7),
        "Esc in the box ended the tour"
    );
    let ctx = h.ctx.clone();
    h.state_mut().execute(&ctx, Command::ResetAll);
    h.run();
    assert_eq!(h.state().tour.step(), None);
    assert_eq!(h.state().settings.to_json(), Settings::default().to_json());
}

/// A store for eframe's `save`.
#[derive(Default)]
struct Memory(HashMap<String, String>);

impl eframe::Storage for Memory {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }
    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_owned(), value);
    }
    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }
    fn flush(&mut self) {}
}

#[test]
fn closing_the_window_mid_tour_saves_the_users_own_settings() {
    let mut h = harness(ExplorerApp::with_settings(own_settings(), None));
    let before = h.state().settings.to_json();
    h.key_press(Key::F2);
    h.run();
    h.get_by_label("Next ▶").click();
    h.run();
    assert_ne!(h.state().settings.to_json(), before);
    let mut store = Memory::default();
    eframe::App::save(h.state_mut(), &mut store);
    let saved = store.0.values().next().expect("saved settings");
    assert_eq!(saved, &before);
}

#[test]
fn arrow_keys_step_and_the_bar_keeps_one_height_so_nothing_under_it_moves() {
    let mut h = harness(ExplorerApp::default());
    h.key_press(Key::F2);
    h.run();
    // What sits under the bar: the menu-to-panels edge, read from the controls' heading.
    let below = |h: &egui_kittest::Harness<'_, ExplorerApp>| {
        h.get_by_label("Shadow terminator").rect().top()
    };
    let top = below(&h);
    for k in 1..STEPS.len() {
        h.key_press(Key::ArrowRight);
        h.run();
        assert_eq!(h.state().tour.step(), Some(k), "→ steps on");
        assert_eq!(below(&h), top, "the bar's height changed on step {}", k + 1);
    }
    // → on the last step stays; ← steps back.
    h.key_press(Key::ArrowRight);
    h.run();
    assert_eq!(h.state().tour.step(), Some(STEPS.len() - 1));
    h.key_press(Key::ArrowLeft);
    h.run();
    assert_eq!(h.state().tour.step(), Some(STEPS.len() - 2));
    assert_eq!(below(&h), top);
}

#[test]
fn the_tour_shows_the_bumpy_sphere_it_speaks_of_and_gives_the_users_mesh_and_map_back() {
    use terminator_explorer::app::state::PixelOverlay;
    let assets = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets");
    let mut app = ExplorerApp::default();
    app.load_mesh(&assets.join("rivets-sphere.glb"))
        .expect("the example mesh loads");
    app.load_map(
        &assets.join("scales-height.png"),
        terminator_core::MapKind::Height,
    )
    .expect("the example map loads");
    app.settings.preview.overlay = PixelOverlay::Density;
    app.settings.extras = true;
    let mut h = harness(app);
    crate::harness::settle(&mut h);
    let before = h.state().settings.to_json();
    assert!(h.state().settings.preview.mesh.shown && h.state().settings.preview.map.is_some());
    h.key_press(Key::F2);
    h.run();
    for k in 0..STEPS.len() {
        let p = &h.state().settings.preview;
        // The bumpy sphere of the talk, as every step's words have it: no mesh, no map, no
        // blocks of lit pixels over the zoomed heatmap of step 7.
        assert!(!p.mesh.shown, "step {}: the mesh shows", k + 1);
        assert!(p.map.is_none(), "step {}: the map shows", k + 1);
        assert_eq!(p.overlay, PixelOverlay::Off, "step {}", k + 1);
        assert!(!h.state().settings.extras, "step {}: (f)–(i) show", k + 1);
        h.key_press(Key::ArrowRight);
        h.run();
    }
    h.key_press(Key::Escape);
    crate::harness::settle(&mut h);
    assert_eq!(h.state().settings.to_json(), before);
    let p = &h.state().settings.preview;
    assert!(p.mesh.shown && p.map.as_ref().is_some_and(|m| m.texture.is_some()));
    assert!(h.state().previews.shows_mesh(), "the mesh is drawn again");
}
