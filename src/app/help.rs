//! The Help menu's windows: keyboard shortcuts and About (with the three papers).

use super::commands::Command;
use egui::{Context, RichText};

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
        if ctx.input(|i| i.key_pressed(egui::Key::Escape)) {
            (self.shortcuts, self.about) = (false, false);
        }
        egui::Window::new("Keyboard shortcuts")
            .open(&mut self.shortcuts)
            .resizable(false)
            .show(ctx, |ui| {
                egui::Grid::new("shortcuts").num_columns(2).striped(true).show(ui, |ui| {
                    for c in Command::ALL.into_iter().filter(|c| c.shortcut().is_some()) {
                        ui.label(RichText::new(c.shortcut_text(ui.ctx())).monospace());
                        ui.label(c.tooltip());
                        ui.end_row();
                    }
                });
                ui.label("On the heatmap: drag to pan, scroll to zoom, double-click to reset, click to pin a point.");
            });
        egui::Window::new("About terminator-explorer")
            .open(&mut self.about)
            .resizable(false)
            .show(ctx, |ui| {
                ui.label(concat!("terminator-explorer ", env!("CARGO_PKG_VERSION")));
                ui.label("See, compare and tune shadow-terminator fixes for bump and normal mapping.");
                ui.separator();
                ui.label(RichText::new("The framework and the targeted fix").strong());
                ui.label("Deshmukh & Green 2020, \"Predictable and Targeted Softening of the Shadow Terminator\", SIGGRAPH 2020 Talks (DreamWorks; shipped in MoonRay).");
                ui.label(RichText::new("Cosine compensation").strong());
                ui.label("Chiang, Li & Burley 2019, \"Taming the Shadow Terminator\", SIGGRAPH 2019 Talks (Disney).");
                ui.label(RichText::new("Microfacet shadowing").strong());
                ui.label("Conty Estevez, Lecocq & Stein 2019, \"A Microfacet-Based Shadowing Function to Solve the Bump Terminator Problem\", Ray Tracing Gems ch. 12 (Sony Imageworks).");
                ui.separator();
                ui.label("x = ∠(Ns, Ng), y = signed ∠(Ns, ωi) (negative toward Ng), so ∠(Ng, ωi) = x + y.");
            });
    }
}
