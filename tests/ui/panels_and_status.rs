//! UI polish: a bottom panel that keeps its height, a pinned point a double-click leaves alone,
//! honest cross-section captions, sliders that reset on a double-click, a Reset all that keeps
//! the user's techniques, and a status bar whose messages fade into a history.

use egui::accesskit::Role;
use egui::{Key, Modifiers, Pos2};
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT, Queryable};
use terminator_core::{Params, Technique};
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::state::{BottomTab, Section};
use terminator_explorer::app::user::UserSource;

use crate::harness::{click_at, double_click_at, harness, settle, text_of, type_expression};

/// Seconds of input time a `Harness::step` advances (kittest's default).
const STEP_DT: f64 = 0.25;

/// The top of the bottom panel's tab bar.
fn tab_bar_y(h: &Harness<'_, ExplorerApp>) -> f32 {
    h.get_by_label(BottomTab::CrossSection.label()).rect().top()
}

/// A point inside the Single view's heatmap, `dx`, `dy` points from a reference spot.
fn in_heatmap(h: &Harness<'_, ExplorerApp>, dx: f32, dy: f32) -> Pos2 {
    let heading = crate::harness::title_rect(h, "(e) DreamWorks");
    egui::pos2(heading.left() + 250.0 + dx, heading.bottom() + 200.0 + dy)
}

/// Somewhere away from every plot (the left panel's empty lower part).
const AWAY: Pos2 = egui::pos2(5.0, 700.0);

// ---- 1. The bottom panel keeps its height ----

#[test]
fn the_tab_bar_stays_put_across_tabs_and_while_typing() {
    let mut h = harness(ExplorerApp::default());
    let y = tab_bar_y(&h);
    for tab in BottomTab::ALL.into_iter().chain([BottomTab::CrossSection]) {
        h.get_by_label(tab.label()).click();
        h.run();
        assert_eq!(h.state().settings.bottom_tab, tab);
        assert_eq!(tab_bar_y(&h), y, "the tab bar moved on {}", tab.label());
    }
    // Typing an expression: the error text comes and goes, the tabs do not move.
    h.get_by_label("✏ Write your own").click();
    h.run();
    assert_eq!(h.state().settings.bottom_tab, BottomTab::Expression);
    assert_eq!(tab_bar_y(&h), y, "the tab bar moved on opening the editor");
    type_expression(&mut h, "max(ng_wi, 0) ^");
    assert!(
        h.query_all_by_label_contains("✖ expression at column")
            .next()
            .is_some(),
        "the error shows"
    );
    assert_eq!(tab_bar_y(&h), y, "the tab bar moved with the error");
    type_expression(&mut h, "max(ng_wi, 0)");
    assert_eq!(tab_bar_y(&h), y, "the tab bar moved when the error went");
}

#[test]
fn the_bottom_panel_is_resized_by_dragging_and_keeps_the_size() {
    let mut h = harness(ExplorerApp::default());
    let y = tab_bar_y(&h);
    // The resize handle is the panel's top edge, just above the tab bar.
    let x = h
        .get_by_label(BottomTab::CrossSection.label())
        .rect()
        .center()
        .x;
    let edge = egui::pos2(x, y - 4.0);
    h.hover_at(edge);
    h.run();
    h.drag_at(edge);
    h.run();
    for k in 1..=5 {
        h.hover_at(egui::pos2(x, edge.y - 20.0 * k as f32));
        h.step();
    }
    h.drop_at(egui::pos2(x, edge.y - 100.0));
    h.run();
    let moved = tab_bar_y(&h);
    assert!(
        (y - moved - 100.0).abs() < 3.0,
        "dragged 100 points up, the tabs moved {}",
        y - moved
    );
    for tab in BottomTab::ALL {
        h.get_by_label(tab.label()).click();
        h.run();
        assert_eq!(tab_bar_y(&h), moved, "the new size did not hold on {tab:?}");
    }
}

// ---- 2. The pinned point and the cross-section's caption ----

#[test]
fn a_double_click_resets_the_view_without_moving_the_pin() {
    let mut h = harness(ExplorerApp::default());
    // The preview's refinement lands from a worker thread and can move the heatmap between
    // two clicks on a busy machine: the clicks come after it.
    settle(&mut h);
    let a = in_heatmap(&h, 0.0, 0.0);
    h.hover_at(a);
    h.run();
    click_at(&mut h, a);
    settle(&mut h);
    let pinned = h.state().settings.pinned.expect("a click pins the point");
    // A double-click elsewhere on the heatmap (it resets the plot's view) leaves the pin.
    let b = in_heatmap(&h, 80.0, -60.0);
    double_click_at(&mut h, b);
    assert_eq!(h.state().settings.pinned, Some(pinned));
    // With nothing pinned, a double-click pins nothing.
    h.state_mut().settings.pinned = None;
    h.run();
    let c = in_heatmap(&h, -40.0, 30.0);
    double_click_at(&mut h, c);
    assert_eq!(h.state().settings.pinned, None);
    // A single click still pins.
    let b = in_heatmap(&h, 50.0, 50.0);
    h.hover_at(b);
    h.run();
    click_at(&mut h, b);
    let moved = h.state().settings.pinned.expect("a click pins");
    assert_ne!(moved, pinned);
}

/// The cross-section's caption (the label beside "Against y" / "Against x").
fn caption(h: &Harness<'_, ExplorerApp>) -> String {
    let row = h.get_by_label("Against x").rect().center().y;
    let node = h
        .query_all_by_label_contains(" at ")
        .find(|n| (n.rect().center().y - row).abs() < 4.0)
        .expect("the caption beside the toggles");
    text_of(&node)
}

#[test]
fn the_cross_section_caption_says_what_it_shows() {
    let mut h = harness(ExplorerApp::default());
    h.hover_at(AWAY);
    h.run();
    // Nothing hovered, nothing pinned: the default line.
    assert!(caption(&h).ends_with("(default x)"), "{}", caption(&h));
    h.state_mut().settings.section = Section::AlongX;
    h.run();
    assert!(caption(&h).ends_with("(default y)"), "{}", caption(&h));
    h.state_mut().settings.section = Section::AlongY;
    // Hovering the heatmap: the cursor.
    let a = in_heatmap(&h, 0.0, 0.0);
    h.hover_at(a);
    h.run();
    assert!(
        caption(&h).ends_with("(under the cursor)"),
        "{}",
        caption(&h)
    );
    // Pinned, but the cursor is still on the heatmap: the section follows the cursor.
    click_at(&mut h, a);
    assert!(h.state().settings.pinned.is_some());
    h.hover_at(in_heatmap(&h, 60.0, 0.0));
    h.run();
    assert!(
        caption(&h).ends_with("(under the cursor)"),
        "{}",
        caption(&h)
    );
    // Away from the heatmap, the pinned point.
    h.hover_at(AWAY);
    h.run();
    assert!(caption(&h).ends_with("(pinned)"), "{}", caption(&h));
    let (x, _) = h.state().settings.pinned.expect("pinned");
    let at = format!("at x = {}", terminator_explorer::app::ticks::rad_deg(x));
    assert!(caption(&h).contains(&at), "{} lacks {at}", caption(&h));
}

/// The Figure 2 panel says where its point comes from, as the cross-section does.
#[test]
fn the_framework_panel_says_what_point_it_shows() {
    let mut app = ExplorerApp::default();
    app.settings.bottom_tab = terminator_explorer::app::state::BottomTab::Framework;
    let mut h = harness(app);
    h.hover_at(AWAY);
    h.run();
    let heading =
        |h: &Harness<'_, ExplorerApp>| text_of(&h.get_by_label_contains("∠(Ng, ωi) = x + y"));
    assert!(heading(&h).ends_with("(default point)"), "{}", heading(&h));
    let a = in_heatmap(&h, 0.0, 0.0);
    h.hover_at(a);
    h.run();
    assert!(
        heading(&h).ends_with("(under the cursor)"),
        "{}",
        heading(&h)
    );
    click_at(&mut h, a);
    h.hover_at(AWAY);
    h.run();
    assert!(heading(&h).ends_with("(pinned)"), "{}", heading(&h));
}

// ---- 3. Sliders reset on a double-click ----

/// No widget has the keyboard focus (no number box is being edited).
fn nothing_focused(h: &Harness<'_, ExplorerApp>) -> bool {
    h.ctx.memory(|m| m.focused()).is_none()
}

#[test]
fn double_clicking_the_alpha_slider_resets_it() {
    let mut app = ExplorerApp::default();
    app.settings.params.alpha = 0.4;
    app.settings.params.delta = 0.3;
    let mut h = harness(app);
    // The preview and the analysis land from worker threads; let them first (as below), so
    // that no frame of the double-click depends on when they do.
    settle(&mut h);
    let rail = h.get_by_role_and_label(Role::Slider, "α").rect();
    // Off the rail's centre, so that the click's own jump is not the default by chance.
    double_click_at(
        &mut h,
        egui::pos2(rail.left() + rail.width() * 0.7, rail.center().y),
    );
    let d = Params::default();
    assert_eq!(h.state().settings.params.alpha, d.alpha);
    assert_eq!(h.state().settings.params.delta, 0.3, "δ is left alone");
    assert!(nothing_focused(&h));
    for _ in 0..4 {
        h.step();
    }
    assert_eq!(h.state().settings.params.alpha, d.alpha);
    // δ's rail too.
    let rail = h.get_by_role_and_label(Role::Slider, "δ").rect();
    double_click_at(
        &mut h,
        egui::pos2(rail.left() + rail.width() * 0.1, rail.center().y),
    );
    assert_eq!(h.state().settings.params.delta, d.delta);
}

#[test]
fn double_clicking_the_number_box_resets_and_stops_editing() {
    let mut app = ExplorerApp::default();
    app.settings.params.alpha = 0.4;
    let mut h = harness(app);
    // The preview and the analysis land from worker threads; let them, so that no frame of
    // the gesture below depends on when they do.
    settle(&mut h);
    let boxed = h
        .get_by_role_and_label(Role::SpinButton, "α")
        .rect()
        .center();
    double_click_at(&mut h, boxed);
    let d = Params::default();
    let shown = h
        .get_by_role_and_label(Role::SpinButton, "α")
        .accesskit_node()
        .value();
    assert_eq!(
        h.state().settings.params.alpha,
        d.alpha,
        "double-clicked at {boxed:?}; the box shows {shown:?}"
    );
    assert!(nothing_focused(&h), "the number box is still being edited");
    // Leaving the (stale) edit does not bring the old value back.
    h.hover_at(AWAY);
    for _ in 0..4 {
        h.step();
    }
    assert_eq!(h.state().settings.params.alpha, d.alpha);
    let shown = h
        .get_by_role_and_label(Role::Slider, "α")
        .accesskit_node()
        .numeric_value()
        .expect("a value");
    assert!(
        (shown - d.alpha as f64).abs() < 1e-6,
        "the slider shows {shown}"
    );
    // A single click still opens the box for typing.
    h.hover_at(boxed);
    h.run();
    click_at(&mut h, boxed);
    assert!(!nothing_focused(&h), "a click edits the number");
}

/// Starts a drag at `from` (past egui's click distance), then drags on by `dx` points, a
/// point a frame, Shift held if `shift`; returns `value` read once the drag was under way and
/// again at its end.
fn drag_by(
    h: &mut Harness<'_, ExplorerApp>,
    from: Pos2,
    (dx, shift): (i32, bool),
    value: impl Fn(&Harness<'_, ExplorerApp>) -> f64,
) -> (f64, f64) {
    h.hover_at(from);
    h.run();
    h.drag_at(from);
    h.step();
    let mut x = from.x;
    for _ in 0..10 {
        x += 1.0;
        h.hover_at(egui::pos2(x, from.y));
        h.step();
    }
    let started = value(h);
    if shift {
        h.event(egui::Event::ModifiersChanged(Modifiers::SHIFT));
    }
    for _ in 0..dx {
        x += 1.0;
        h.hover_at(egui::pos2(x, from.y));
        h.step();
    }
    let ended = value(h);
    h.drop_at(egui::pos2(x, from.y));
    h.step();
    h.event(egui::Event::ModifiersChanged(Modifiers::NONE));
    h.run();
    (started, ended)
}

#[test]
fn alpha_and_delta_tune_to_a_hundredth_of_a_degree_in_their_degree_boxes() {
    let mut h = harness(ExplorerApp::default());
    settle(&mut h);
    let alpha = |h: &Harness<'_, ExplorerApp>| f64::from(h.state().settings.params.alpha);
    let start = alpha(&h);
    let degrees = |h: &Harness<'_, ExplorerApp>, name: &str| {
        h.get_by_role_and_label(Role::SpinButton, name)
            .rect()
            .center()
    };
    // Thirty points of drag: 0.3°.
    let at = degrees(&h, "α in degrees");
    let (started, ended) = drag_by(&mut h, at, (30, false), alpha);
    assert!(started > start, "the drag did not start");
    let moved = (ended - started).to_degrees();
    assert!((moved - 0.3).abs() < 1e-4, "30 points moved α {moved}°");
    // Thirty points with Shift: 0.03°.
    let (started, ended) = drag_by(&mut h, at, (30, true), alpha);
    let moved = (ended - started).to_degrees();
    assert!(
        (moved - 0.03).abs() < 1e-4,
        "30 points with Shift moved α {moved}°"
    );
    // ↑ once the box is clicked: 0.01° a press (← and → move the caret).
    let before = alpha(&h);
    h.get_by_role_and_label(Role::SpinButton, "α in degrees")
        .focus();
    h.run();
    for _ in 0..3 {
        h.key_press(Key::ArrowUp);
        h.run();
    }
    let moved = (alpha(&h) - before).to_degrees();
    assert!((moved - 0.03).abs() < 1e-4, "3 presses moved α {moved}°");
    // From a value off the hundredths (3.355°, typed), a press is still 0.01°: the box keeps
    // the thousandths it shows (with two it went to 3.37°).
    h.state_mut().settings.params.alpha = 3.355f64.to_radians() as f32;
    h.run();
    h.get_by_role_and_label(Role::SpinButton, "α in degrees")
        .focus();
    h.run();
    h.key_press(Key::ArrowUp);
    h.run();
    let now = alpha(&h).to_degrees();
    assert!(
        (now - 3.365).abs() < 1e-4,
        "one press from 3.355° gave {now}°"
    );
    // δ's box, the same way.
    let delta = |h: &Harness<'_, ExplorerApp>| f64::from(h.state().settings.params.delta);
    let at = degrees(&h, "δ in degrees");
    let (started, ended) = drag_by(&mut h, at, (5, false), delta);
    let moved = (ended - started).to_degrees();
    assert!((moved - 0.05).abs() < 1e-4, "5 points moved δ {moved}°");
    // The box shows the value in degrees, to the hundredth.
    let shown = h
        .get_by_role_and_label(Role::SpinButton, "α in degrees")
        .accesskit_node()
        .numeric_value()
        .expect("a value");
    assert!((shown - alpha(&h).to_degrees()).abs() < 1e-9, "{shown}");
}

// ---- 4. Reset all keeps the user's techniques ----

#[test]
fn reset_all_keeps_the_users_techniques() {
    let mut app = ExplorerApp::default();
    let id = app
        .settings
        .add_user(UserSource {
            name: "mine".into(),
            expr: "max(ng_wi, 0) ^ 2".into(),
            ..UserSource::default()
        })
        .expect("compiles");
    app.settings.params.alpha = 0.4;
    app.settings.compare_with = id;
    let mut h = harness(app);
    assert_eq!(h.state().settings.technique, id);
    let button = h
        .query_all_by_label("Reset all")
        .find(|n| n.accesskit_node().role() == Role::Button)
        .expect("the Reset all button");
    button.hover();
    h.run();
    assert!(
        h.query_all_by_label_contains("keeps your own techniques")
            .next()
            .is_some(),
        "the tooltip says what it keeps"
    );
    h.query_all_by_label("Reset all")
        .find(|n| n.accesskit_node().role() == Role::Button)
        .expect("the Reset all button")
        .click();
    h.run();
    let s = &h.state().settings;
    assert_eq!(s.params.alpha, Params::default().alpha);
    assert_eq!(s.technique, Technique::DreamWorks.into());
    assert_eq!(s.user.len(), 1, "the user's technique is kept");
    assert!(s.user_entry(id).is_some());
    assert_eq!(
        s.resolve(id)
            .user()
            .expect("a user technique")
            .technique
            .expr,
        "max(ng_wi, 0) ^ 2"
    );
    // Everything else is the defaults.
    let expected = terminator_explorer::app::state::Settings {
        user: s.user.clone(),
        ..Default::default()
    };
    assert_eq!(*s, expected);
}

// ---- 5. The status bar ----

/// The status bar's labels, left to right: the row of the one with the refresh's cost.
fn status_labels<'h>(h: &'h Harness<'_, ExplorerApp>) -> Vec<egui_kittest::Node<'h>> {
    let row = h.get_by_label_contains("last refresh:").rect();
    let mut labels: Vec<_> = h
        .query_all(By::new().role(Role::Label))
        .filter(|n| (n.rect().center().y - row.center().y).abs() < 4.0)
        .collect();
    labels.sort_by(|a, b| a.rect().left().total_cmp(&b.rect().left()));
    labels
}

/// The status bar's text, its labels joined.
fn status_text(h: &Harness<'_, ExplorerApp>) -> String {
    let texts: Vec<String> = status_labels(h).iter().map(text_of).collect();
    texts.join(" | ")
}

#[test]
fn status_messages_fade_and_stay_in_the_history() {
    let mut h = harness(ExplorerApp::default());
    h.get_by_label("Copy code").click();
    h.run();
    h.get_by_label("GLSL").click_accesskit();
    h.run();
    assert!(h.state().copied.is_some());
    h.hover_at(AWAY);
    h.run();
    assert!(
        status_text(&h).contains("Copied the GLSL snippet"),
        "{}",
        status_text(&h)
    );
    // Still there a little later.
    for _ in 0..(3.0 / STEP_DT) as usize {
        h.step();
    }
    assert!(status_text(&h).contains("Copied the GLSL snippet"));
    // Gone after the fade time.
    let fade = terminator_explorer::app::status::FADE_SECS;
    for _ in 0..((fade - 3.0) / STEP_DT) as usize + 2 {
        h.step();
    }
    assert!(
        !status_text(&h).contains("Copied"),
        "the message outlived the fade: {}",
        status_text(&h)
    );
    assert_eq!(h.query_all_by_label_contains("Copied the GLSL").count(), 0);
    // Clicking the status text shows the history, with the message and its age.
    h.get_by_label_contains("last refresh:").click();
    h.run();
    assert!(
        h.query_all_by_label_contains("Copied the GLSL snippet")
            .count()
            == 1,
        "the history lists the message"
    );
    // A second click closes it, a third opens it again.
    h.get_by_label_contains("last refresh:").click();
    h.run();
    assert_eq!(h.query_all_by_label_contains("Copied the GLSL").count(), 0);
    h.get_by_label_contains("last refresh:").click();
    h.run();
    let entry = h
        .query_all_by_label_contains("Copied the GLSL snippet")
        .next()
        .expect("the message in the history");
    let _ = entry;
    assert!(
        h.query_all_by_label_contains(" s ago").next().is_some(),
        "the history gives each message's age"
    );
}

#[test]
fn the_history_keeps_the_last_ten_messages() {
    let mut log = terminator_explorer::app::status::StatusLog::default();
    for k in 0..15 {
        log.push(
            k as f64,
            terminator_explorer::app::status::Level::Info,
            format!("message {k}"),
        );
    }
    let kept: Vec<&str> = log.history().map(|m| m.text.as_str()).collect();
    assert_eq!(kept.len(), 10);
    assert_eq!(kept.first(), Some(&"message 14"), "newest first");
    assert_eq!(kept.last(), Some(&"message 5"));
    let live: Vec<&str> = log.live(16.0).map(|m| m.text.as_str()).collect();
    assert!(
        live.contains(&"message 14") && !live.contains(&"message 5"),
        "{live:?}"
    );
}

#[test]
fn the_status_bar_elides_instead_of_running_off_the_edge() {
    let mut h = harness(ExplorerApp::default());
    let y = tab_bar_y(&h);
    // A deep zoom: the window's readout makes the line long.
    h.state_mut().window = terminator_core::Window::new(0.5, 0.5003, 0.1, 0.1006).unwrap();
    h.hover_at(AWAY);
    let start = std::time::Instant::now();
    h.step();
    while h.state().heatmaps.busy() {
        assert!(
            start.elapsed().as_secs() < 120,
            "the zoomed grids never landed"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
        h.step();
    }
    // A long message on top of the long line (the note is logged when it appears).
    h.state_mut().note = Some(format!(
        "a long note about the map: {}",
        "details ".repeat(40)
    ));
    h.run();
    let width = 1360.0;
    let labels = status_labels(&h);
    assert!(
        status_text(&h).contains("a long note about the map"),
        "{}",
        status_text(&h)
    );
    assert!(
        status_text(&h).contains("view: x 0.5000"),
        "{}",
        status_text(&h)
    );
    for node in &labels {
        let rect = node.rect();
        assert!(
            rect.right() <= width + 0.5,
            "{} runs to x = {}",
            text_of(node),
            rect.right()
        );
        assert!(
            rect.bottom() <= 860.5,
            "{} is off the window: {rect:?}",
            text_of(node)
        );
    }
    // The note was cut short, not the refresh costs dropped.
    let note = labels
        .iter()
        .find(|n| text_of(n).contains("a long note"))
        .expect("the note");
    assert!(note.rect().width() < width - 200.0, "{:?}", note.rect());
    // A note that no longer holds (its source cleared) leaves the bar at once.
    h.state_mut().note = None;
    h.run();
    assert!(
        !status_text(&h).contains("a long note"),
        "{}",
        status_text(&h)
    );
    // And the bar is one line: the tab bar has not moved.
    assert_eq!(tab_bar_y(&h), y);
}

/// Escape closes the help and export windows, as it closes dialogs everywhere.
#[test]
fn escape_closes_the_help_and_export_windows() {
    let mut h = harness(ExplorerApp::default());
    h.key_press(Key::F1);
    h.run();
    assert!(h.state().help.shortcuts, "F1 opens the shortcuts");
    h.key_press(Key::Escape);
    h.run();
    assert!(!h.state().help.shortcuts, "Escape closes them");
    h.key_press_modifiers(Modifiers::COMMAND, Key::E);
    h.run();
    assert!(h.state().export.open, "Ctrl+E opens the export window");
    h.key_press(Key::Escape);
    h.run();
    assert!(!h.state().export.open, "Escape closes it");
}

#[test]
fn hovering_the_sphere_opens_its_pixel_beside_the_panel_and_moves_nothing_in_it() {
    let mut h = harness(ExplorerApp::default());
    settle(&mut h);
    let changed = |h: &Harness<'_, ExplorerApp>| h.get_by_label_contains("Changed pixels").rect();
    let before = changed(&h);
    let panel = h.get_by_label("Preview").rect();
    let on_sphere = crate::harness::preview_centre(&h);
    h.hover_at(on_sphere);
    h.run();
    let readout = h
        .query_by_label("Ng·Ns")
        .expect("the pixel's numbers show")
        .rect();
    assert!(
        readout.right() <= panel.left(),
        "the readout {readout:?} is not beside the panel at {}",
        panel.left()
    );
    assert_eq!(changed(&h), before, "the panel's contents moved on hover");
    assert!(
        h.query_by_label_contains("The pixel under the pointer")
            .is_some()
    );
    // Off the sphere, the numbers go and nothing moves either.
    h.hover_at(AWAY);
    h.run();
    assert!(h.query_by_label("Ng·Ns").is_none());
    assert_eq!(changed(&h), before);
}

#[test]
fn grazing_light_leaves_the_button_where_it_was_while_the_numbers_update() {
    let mut app = ExplorerApp::default();
    app.settings.preview.scene.light.elevation = 40.0;
    let mut h = harness(app);
    settle(&mut h);
    // The button is below the preview panel's fold: scroll to it.
    h.get_by_label("Grazing light").scroll_to_me();
    h.run();
    // Its top-left corner (a hovered button grows a little).
    let button = |h: &Harness<'_, ExplorerApp>| h.get_by_label("Grazing light").rect().min;
    let before = button(&h);
    h.get_by_label("Grazing light").click();
    // Every frame from the click until the numbers are in: the button stays put.
    for _ in 0..6 {
        h.step();
        assert_eq!(
            button(&h),
            before,
            "the button moved while the panel updated"
        );
    }
    settle(&mut h);
    assert_eq!(
        button(&h),
        before,
        "the button moved once the numbers were in"
    );
    assert_eq!(
        h.state().settings.preview.scene.light.elevation,
        terminator_core::Light::default().elevation
    );
}
