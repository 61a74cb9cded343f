//! The app under egui_kittest, as every UI test drives it.

use egui::accesskit::Role;
use egui::{Key, Modifiers};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use std::time::{Duration, Instant};
use terminator_explorer::app::ExplorerApp;

/// Frames `Harness::run` may take to settle: egui's own few plus the workers' repaints.
pub const MAX_STEPS: u64 = 16;

/// The app in a 1360 × 860 window, run until it settles.
pub fn harness(app: ExplorerApp) -> Harness<'static, ExplorerApp> {
    let mut h = Harness::builder()
        .with_size([1360.0, 860.0])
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
