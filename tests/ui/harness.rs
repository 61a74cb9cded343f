//! The app under egui_kittest, as every UI test drives it.

use egui::accesskit::Role;
use egui::{Event, Key, Modifiers, PointerButton, Pos2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use std::time::{Duration, Instant};
use terminator_explorer::app::ExplorerApp;

/// Frames `Harness::run` may take to settle: egui's own few plus the workers' repaints.
pub const MAX_STEPS: u64 = 16;

/// The app in a 1360 × 860 window, run until it settles.
pub fn harness(app: ExplorerApp) -> Harness<'static, ExplorerApp> {
    harness_sized(app, [1360.0, 860.0])
}

/// The app in a window of `size` points, run until it settles.
pub fn harness_sized(app: ExplorerApp, size: [f32; 2]) -> Harness<'static, ExplorerApp> {
    let mut h = Harness::builder()
        .with_size(size)
        // The preview's refinement and its analysis finish on worker threads and ask for a
        // repaint when they land: a change can start up to two jobs on each (the one under
        // way, then its successor), each a repaint at a moment `run` cannot predict.
        .with_max_steps(MAX_STEPS)
        .build_ui_state(|ui, app: &mut ExplorerApp| app.ui(ui), app);
    h.run();
    h
}

/// Steps until the preview is refined and the analysis is for what the window shows: both land
/// from worker threads.
pub fn settle(h: &mut Harness<'_, ExplorerApp>) {
    let start = Instant::now();
    loop {
        h.run();
        let app = h.state();
        let refined = !app.previews.refining() && app.previews.shown_spp > 1;
        if refined && app.analysis.current() && !app.analysis.busy() {
            return;
        }
        assert!(start.elapsed().as_secs() < 300, "the preview never settled");
        std::thread::sleep(Duration::from_millis(20));
        h.step();
    }
}

/// Where the topmost label reading `label` is: a heatmap's title, over the menus, the readout
/// and the legends that name its technique too.
pub fn title_rect(h: &Harness<'_, ExplorerApp>, label: &str) -> egui::Rect {
    h.query_all_by_label(label)
        .map(|n| n.rect())
        .min_by(|a, b| a.top().total_cmp(&b.top()))
        .unwrap_or_else(|| panic!("no {label:?}"))
}

/// The middle of the preview's image (the sphere's, or the mesh's).
pub fn preview_centre(h: &Harness<'_, ExplorerApp>) -> egui::Pos2 {
    use terminator_explorer::app::preview::{MESH_IMAGE, SPHERE_IMAGE};
    h.query_by_label(SPHERE_IMAGE)
        .or_else(|| h.query_by_label(MESH_IMAGE))
        .expect("the preview's image")
        .rect()
        .center()
}

/// The text a label shows.
pub fn text_of(node: &egui_kittest::Node<'_>) -> String {
    let n = node.accesskit_node();
    n.label()
        .or_else(|| n.value())
        .unwrap_or_default()
        .to_string()
}

/// Replaces the expression in the editor by typing, as a user would.
pub fn type_expression(h: &mut Harness<'_, ExplorerApp>, text: &str) {
    h.get_by_role(Role::MultilineTextInput).focus();
    h.run();
    h.key_press_modifiers(Modifiers::COMMAND, Key::A);
    h.run();
    h.get_by_role(Role::MultilineTextInput).type_text(text);
    h.run();
}

/// A primary press and release at `pos`, queued for the next frame.
fn press_and_release(h: &mut Harness<'_, ExplorerApp>, pos: Pos2) {
    for pressed in [true, false] {
        h.input_mut().events.push(Event::PointerButton {
            pos,
            button: PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        });
    }
}

/// One primary click at `pos`: hovered a frame first, then its press and release in one frame,
/// so no worker's repaint can step input time past egui's click duration between them (a
/// press, `run`, release can: each repaint is a frame of 0.25 s).
pub fn click_at(h: &mut Harness<'_, ExplorerApp>, pos: Pos2) {
    h.hover_at(pos);
    h.step();
    press_and_release(h, pos);
    h.step();
    h.run();
}

/// Two primary clicks at `pos`, a frame (0.25 s of input time) apart: a double-click to egui.
/// Each click's press and release go in one frame, so the second release comes within egui's
/// double-click delay of the first.
pub fn double_click_at(h: &mut Harness<'_, ExplorerApp>, pos: Pos2) {
    h.hover_at(pos);
    h.step();
    for _ in 0..2 {
        press_and_release(h, pos);
        h.step();
    }
    h.run();
}
