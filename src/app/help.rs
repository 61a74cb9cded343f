//! The Help menu's windows: keyboard shortcuts and About (with the three papers).

use super::commands::Command;
use egui::{Context, RichText};
use terminator_core::Technique;

/// Which help windows are open.
#[derive(Default)]
pub struct Help {
    /// The shortcuts window.
    pub shortcuts: bool,
    /// The About window.
    pub about: bool,
}

impl Help {
    /// Draws whichever windows are open; Escape closes them.
    pub fn ui(&mut self, ctx: &Context) {
        if Command::CloseWindow.was_pressed(ctx) {
            (self.shortcuts, self.about) = (false, false);
        }
        egui::Window::new("Keyboard shortcuts")
            .open(&mut self.shortcuts)
            .resizable(false)
            .show(ctx, |ui| {
                egui::Grid::new("shortcuts").num_columns(2).striped(true).show(ui, |ui| {
                    for c in Command::ALL
                        .into_iter()
                        .filter(|c| c.available() && c.shortcut().is_some())
                    {
                        ui.label(RichText::new(c.shortcut_text(ui.ctx())).monospace());
                        if cfg!(target_arch = "wasm32") && c.browser_keeps() {
                            ui.label(format!(
                                "{} (the browser keeps this key for its tabs: use the View menu)",
                                c.tooltip()
                            ));
                        } else {
                            ui.label(c.tooltip());
                        }
                        ui.end_row();
                    }
                });
                ui.label("On a heatmap: the wheel (or a pinch) zooms about the pointer, a drag pans, a double-click or Home shows the whole square, a click pins a point. The status bar shows the window.");
            });
        egui::Window::new("About terminator-explorer")
            .open(&mut self.about)
            .resizable(false)
            .show(ctx, |ui| {
                ui.label(concat!("terminator-explorer ", env!("CARGO_PKG_VERSION")));
                ui.label("See, compare and tune shadow-terminator fixes for bump and normal mapping.");
                ui.separator();
                ui.label(RichText::new("The framework").strong());
                ui.label(Technique::DreamWorks.citation());
                // Each technique's source, once (two may share a paper).
                let mut cited = vec![Technique::DreamWorks.citation()];
                for t in Technique::ALL {
                    if !cited.contains(&t.citation()) {
                        cited.push(t.citation());
                        ui.label(RichText::new(t.name()).strong());
                        ui.label(t.citation());
                    }
                }
                ui.separator();
                ui.label("x = ∠(Ns, Ng), y = signed ∠(Ns, ωi) (negative toward Ng), so ∠(Ng, ωi) = x + y.");
            });
    }
}
