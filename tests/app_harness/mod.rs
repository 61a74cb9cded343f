//! The app under egui_kittest, as every UI test drives it.

use egui_kittest::Harness;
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
