//! Moving about the square in the window as in an image viewer: the wheel zooms about the
//! pointer, a drag pans, Home and a double-click show the whole square, and the view never
//! leaves the square or narrows past 1e-5 rad.

use egui::accesskit::Role;
use egui::{Event, Key, Modifiers, MouseWheelUnit, Pos2, TouchPhase, vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use terminator_core::Window;
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::axis_labels::AXIS_TITLE;
use terminator_explorer::app::state::View;

use crate::harness::{double_click_at, harness};

/// A point inside the Single view's heatmap, below its label.
fn inside_the_heatmap(h: &Harness<'_, ExplorerApp>) -> Pos2 {
    let label = crate::harness::title_rect(h, "(e) DreamWorks");
    label.left_bottom() + vec2(260.0, 180.0)
}

/// The framework point under `pos`.
fn point_under(h: &mut Harness<'_, ExplorerApp>, pos: Pos2) -> [f64; 2] {
    h.hover_at(pos);
    h.run();
    let p = h.state().hovered().expect("the pointer is over a heatmap");
    [f64::from(p.x), f64::from(p.y)]
}

/// A turn of the wheel by `lines`, with the frames egui spreads its smooth scrolling over.
fn wheel(h: &mut Harness<'_, ExplorerApp>, lines: f32) {
    h.event(Event::MouseWheel {
        unit: MouseWheelUnit::Line,
        delta: vec2(0.0, lines),
        phase: TouchPhase::Move,
        modifiers: Modifiers::NONE,
    });
    // Each frame re-evaluates the panels for the new window, so step only while egui still
    // has scrolling to hand out.
    for _ in 0..120 {
        h.step();
        if !h
            .ctx
            .input(|i| i.is_scrolling() || i.smooth_scroll_delta != egui::Vec2::ZERO)
        {
            break;
        }
    }
    h.run();
}

fn within_square(w: Window) -> bool {
    let f = Window::FULL;
    w.x0 >= f.x0 && w.x1 <= f.x1 && w.y0 >= f.y0 && w.y1 <= f.y1 && w.x0 < w.x1 && w.y0 < w.y1
}

#[test]
fn the_wheel_zooms_about_the_pointer_and_never_leaves_the_square() {
    let mut h = harness(ExplorerApp::default());
    let pos = inside_the_heatmap(&h);
    let before = point_under(&mut h, pos);
    for _ in 0..4 {
        wheel(&mut h, 3.0);
    }
    let w = h.state().window;
    assert!(w.width() < Window::FULL.width() / 4.0, "{w:?}");
    assert!(within_square(w), "{w:?}");
    // The point under the pointer stayed under it.
    let after = point_under(&mut h, pos);
    assert!(
        (after[0] - before[0]).abs() < w.width() * 0.02
            && (after[1] - before[1]).abs() < w.height() * 0.02,
        "{before:?} → {after:?} in {w:?}"
    );
    // The status bar names the window.
    assert!(h.query_by_label_contains("view: x ").is_some());
    // Far in: the narrowest window, still inside the square.
    wheel(&mut h, 400.0);
    let w = h.state().window;
    assert!((w.width() - Window::MIN_SPAN).abs() < 1e-12, "{w:?}");
    assert!(within_square(w));
    // Far out: the whole square, exactly.
    wheel(&mut h, -400.0);
    assert_eq!(h.state().window, Window::FULL);
}

#[test]
fn a_drag_pans_within_the_square_and_home_or_a_double_click_resets() {
    let mut h = harness(ExplorerApp::default());
    let pos = inside_the_heatmap(&h);
    h.hover_at(pos);
    h.run();
    for _ in 0..3 {
        wheel(&mut h, 4.0);
    }
    let zoomed = h.state().window;
    // A drag to the right moves the view left (the content follows the pointer) …
    h.drag_at(pos);
    h.run();
    h.hover_at(pos + vec2(60.0, 0.0));
    h.run();
    h.drop_at(pos + vec2(60.0, 0.0));
    h.run();
    let dragged = h.state().window;
    assert!(dragged.x0 < zoomed.x0, "{zoomed:?} → {dragged:?}");
    assert!((dragged.width() - zoomed.width()).abs() < 1e-12);
    // … and a long drag stops at the square's edge.
    h.drag_at(pos);
    h.run();
    h.hover_at(pos + vec2(2000.0, -2000.0));
    h.run();
    h.drop_at(pos + vec2(2000.0, -2000.0));
    h.run();
    let w = h.state().window;
    assert!(within_square(w), "{w:?}");
    assert_eq!(w.x0, Window::FULL.x0);
    // Home shows the whole square.
    h.key_press(Key::Home);
    h.run();
    assert_eq!(h.state().window, Window::FULL);
    // So does a double-click, after another zoom.
    h.hover_at(pos);
    wheel(&mut h, 4.0);
    assert!(!h.state().window.is_full());
    double_click_at(&mut h, pos);
    assert_eq!(h.state().window, Window::FULL);
}

#[test]
fn the_figure_panels_share_one_view() {
    let mut h = harness(ExplorerApp::default());
    h.key_press_modifiers(Modifiers::COMMAND, Key::Num2);
    h.run();
    // The topmost label of that name: the panel's (the changed-pixels table lists it too).
    let label = h
        .query_all_by_label("(c) Conty Estevez")
        .map(|n| n.rect())
        .min_by(|a, b| a.top().total_cmp(&b.top()))
        .expect("the panel's label");
    let pos = label.left_bottom() + vec2(70.0, 50.0);
    h.hover_at(pos);
    h.run();
    wheel(&mut h, 5.0);
    let w = h.state().window;
    assert!(!w.is_full());
    // Every panel's texture covers that window.
    for t in terminator_core::Technique::FIGURE_1 {
        let heatmap = h.state().heatmaps.get(t).expect("a panel");
        assert_eq!(heatmap.key.size().window, w, "{t}");
    }
}

/// The heatmaps' plot areas: the unlabelled widgets with their x axis (its title and at most
/// two lines of labels), as wide as they are, just below them, above the bottom panel's tabs
/// (whose cross-section is a plot too).
fn plot_areas(h: &Harness<'_, ExplorerApp>) -> Vec<egui::Rect> {
    let tabs = h
        .query_all_by_label("Cross-section")
        .map(|n| n.rect().top())
        .fold(f32::INFINITY, f32::min);
    let unknown: Vec<egui::Rect> = h
        .query_all_by(|n| n.raw_bounds().is_some() && n.role() == Role::Unknown)
        .map(|n| n.rect())
        .collect();
    let near = |a: f32, b: f32| (a - b).abs() < 0.5;
    unknown
        .iter()
        .filter(|r| r.bottom() < tabs)
        .filter(|r| {
            unknown.iter().any(|a| {
                near(a.top(), r.bottom())
                    && near(a.left(), r.left())
                    && near(a.right(), r.right())
                    && (AXIS_TITLE..AXIS_TITLE + 40.0).contains(&a.height())
            })
        })
        .copied()
        .collect()
}

/// Square panels as the talk draws them, in every view, at the whole square and at deep
/// zooms (where the y labels widen the axis), in a small window and a large one.
#[test]
fn the_panels_are_square_at_every_zoom() {
    let views = [(View::Single, 1), (View::Figure1, 5), (View::Compare, 3)];
    let cases = views
        .iter()
        .flat_map(|&v| [([1360.0, 860.0], v, 0.0), ([1360.0, 860.0], v, 5e-6)])
        .chain([([1920.0, 1080.0], (View::Figure1, 5), 5e-6)]);
    for (size, (view, panels), half) in cases {
        let mut app = ExplorerApp::default();
        app.settings.view = view;
        if half > 0.0 {
            let (x, y) = (0.5, 0.9);
            app.window = Window::new(x - half, x + half, y - half, y + half)
                .expect("a window inside the square");
        }
        let mut h = Harness::builder()
            .with_size(size)
            .with_max_steps(crate::harness::MAX_STEPS)
            .build_ui_state(|ui, app: &mut ExplorerApp| app.ui(ui), app);
        h.run();
        let areas = plot_areas(&h);
        assert_eq!(areas.len(), panels, "{view:?} at {size:?}: {areas:?}");
        for a in areas {
            let (w, ht) = (a.width(), a.height());
            assert!(
                (w - ht).abs() <= 1.0 && w > 40.0,
                "{view:?} at {size:?}, window ±{half}: a plot area {w}×{ht}"
            );
        }
    }
}

/// A deep zoom across the horizon draws what a whole-square view draws, give or take: the
/// dashed horizon and the dotted DreamWorks curve are cut to the window in view, not dashed
/// along their whole length on screen (ten million dashes at 1e-5 rad).
#[test]
fn a_deep_zoom_draws_no_more_than_the_whole_square() {
    let shapes = |window: Window| {
        let mut app = ExplorerApp::default();
        app.window = window;
        let mut h = harness(app);
        h.step();
        h.output().shapes.len()
    };
    let (x, half) = (0.9, 5e-6);
    let y = std::f64::consts::FRAC_PI_2 - x;
    let deep = Window::new(x - half, x + half, y - half, y + half).expect("a window");
    let (whole, zoomed) = (shapes(Window::FULL), shapes(deep));
    assert!(
        zoomed < 2 * whole + 500,
        "{zoomed} shapes at 1e-5 rad, {whole} at the whole square"
    );
}

/// The panels keep their place and size from the whole square to a deep zoom: the x labels'
/// room is the two lines of a deep zoom's labels from the start, so neither the Single plot
/// nor Figure 1's second row moves when the labels turn into radians over degrees (they
/// moved 15 points).
#[test]
fn the_panels_keep_their_place_from_the_whole_square_to_a_deep_zoom() {
    let zoomed = |zoom: f64| {
        let (x, y) = (0.74, 0.7);
        let (hx, hy) = (
            0.5 * std::f64::consts::FRAC_PI_2 / zoom,
            0.5 * std::f64::consts::PI / zoom,
        );
        Window::new(x - hx, x + hx, y - hy, y + hy).expect("a window inside the square")
    };
    for view in [View::Single, View::Figure1] {
        let areas = |window: Window| {
            let mut app = ExplorerApp::default();
            app.settings.view = view;
            app.window = window;
            let h = harness(app);
            plot_areas(&h)
        };
        let whole = areas(Window::FULL);
        for zoom in [15.0, 300.0, 3000.0] {
            let at = areas(zoomed(zoom));
            assert_eq!(at.len(), whole.len(), "{view:?} ×{zoom}");
            for (a, b) in whole.iter().zip(&at) {
                assert!(
                    (a.min - b.min).length() < 0.5 && (a.size() - b.size()).length() < 0.5,
                    "{view:?} ×{zoom}: a panel moved from {a:?} to {b:?}"
                );
            }
        }
    }
}
