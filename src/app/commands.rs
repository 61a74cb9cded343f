//! The window's commands, each defined once: its label, tooltip and keyboard shortcut live
//! here, and the menus, the controls, the shortcut handler and the help window all read them.
//! What a command does is [`super::ExplorerApp::execute`].

use egui::{Button, Context, Key, KeyboardShortcut, Modifiers, Ui};

/// Something the user can ask the window to do from a menu, a button or the keyboard.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Command {
    /// Open the export window for the current view.
    Export,
    /// Put a link to the current view on the clipboard (in the browser).
    CopyLink,
    /// Restore every setting to its default, keeping the user's own techniques.
    ResetAll,
    /// Close the window (settings are saved).
    Quit,
    /// The Single view.
    ViewSingle,
    /// The Figure 1 view.
    ViewFigure1,
    /// The Compare view.
    ViewCompare,
    /// Select the previous technique.
    PreviousTechnique,
    /// Select the next technique.
    NextTechnique,
    /// Show the whole square again after a zoom or pan.
    ResetView,
    /// Show or hide the controls panel on the left.
    ToggleControls,
    /// Show or hide the preview panel on the right.
    TogglePreview,
    /// Show or hide the panel of tabs under the heatmaps.
    ToggleBottom,
    /// Show the keyboard shortcuts.
    Shortcuts,
    /// Show the About window.
    About,
    /// Start the guided tour of the talk.
    Tour,
    /// Open the guide's page for the view in use.
    Guide,
    /// Close the open window (help, About, export; the export's file browser first). Each
    /// window answers it itself, so [`Command::pressed`] leaves the key to them.
    CloseWindow,
}

impl Command {
    /// Every command, in the order the shortcut handler tries them and the help window lists
    /// them. A shortcut with more modifiers comes before one it contains (Ctrl+Shift+T before
    /// Ctrl+T), since egui matches Ctrl+T on Ctrl+Shift+T too.
    pub const ALL: [Command; 18] = [
        Command::Export,
        Command::CopyLink,
        Command::PreviousTechnique,
        Command::NextTechnique,
        Command::ViewSingle,
        Command::ViewFigure1,
        Command::ViewCompare,
        Command::ResetView,
        Command::ToggleControls,
        Command::TogglePreview,
        Command::ToggleBottom,
        Command::ResetAll,
        Command::Quit,
        Command::Shortcuts,
        Command::About,
        Command::Tour,
        Command::Guide,
        Command::CloseWindow,
    ];

    /// The text of its menu entry or button.
    pub fn label(self) -> &'static str {
        match self {
            Command::Export => "Export…",
            Command::CopyLink => "Copy link",
            Command::ResetAll => "Reset all",
            Command::Quit => "Quit",
            Command::ViewSingle => "Single",
            Command::ViewFigure1 => "Figure 1",
            Command::ViewCompare => "Compare",
            Command::PreviousTechnique => "Previous technique",
            Command::NextTechnique => "Next technique",
            Command::ResetView => "Whole square",
            Command::ToggleControls => "Controls panel",
            Command::TogglePreview => "Preview panel",
            Command::ToggleBottom => "Tabs under the heatmaps",
            Command::Shortcuts => "Keyboard shortcuts",
            Command::About => "About",
            Command::Tour => "Tour the talk",
            Command::Guide => "Guide for this view",
            Command::CloseWindow => "Close window",
        }
    }

    /// What it does, in a sentence: the hover text of its entry and its line in the help.
    pub fn tooltip(self) -> &'static str {
        match self {
            Command::Export => "Export the current view: PNG, SVG, PDF, CSV or EXR",
            Command::CopyLink => {
                "Put a link to this view on the clipboard: it opens the same technique, α, δ, \
                 options and zoom (the address bar keeps it too)"
            }
            Command::ResetAll => {
                "Restore every setting to its default; keeps your own techniques (delete those \
                 in the Expression tab)"
            }
            Command::Quit => "Close the window (settings are saved)",
            Command::ViewSingle => "Single view: one technique, large",
            Command::ViewFigure1 => "Figure 1 view: panels (a)–(e) with linked axes",
            Command::ViewCompare => "Compare view: A, B and their difference A − B",
            Command::PreviousTechnique => "Select the previous technique",
            Command::NextTechnique => "Select the next technique",
            Command::ResetView => {
                "Show the whole square again (a double-click on a heatmap does too)"
            }
            Command::ToggleControls => {
                "Show or hide the controls on the left (a tab of the one side panel in a window \
                 under 1100 points wide): hidden, their room goes to the heatmaps"
            }
            Command::TogglePreview => {
                "Show or hide the preview on the right (a tab of the one side panel in a window \
                 under 1100 points wide): hidden, its room goes to the heatmaps"
            }
            Command::ToggleBottom => {
                "Show or hide the cross-section, sphere row, metrics, claims, Figure 2 and \
                 Expression tabs under the heatmaps: hidden, their room goes to the heatmaps"
            }
            Command::Shortcuts => "This list",
            Command::About => "The tool and the papers it draws",
            Command::Tour => {
                "A guided tour of the talk in eight steps, each setting the window up with its \
                 claim and live number; Esc leaves it and gives your settings back"
            }
            Command::Guide => {
                "Open the guide's page for the view in use in your browser: tuning α on your \
                 asset (Single), the framework (Figure 1), figures for a paper (Compare)"
            }
            Command::CloseWindow => "Close the help, About or export window, or leave the tour",
        }
    }

    /// Its keyboard shortcut, if it has one.
    pub fn shortcut(self) -> Option<KeyboardShortcut> {
        let ctrl = |key| Some(KeyboardShortcut::new(Modifiers::COMMAND, key));
        match self {
            Command::Export => ctrl(Key::E),
            Command::CopyLink => Some(KeyboardShortcut::new(
                Modifiers::COMMAND | Modifiers::SHIFT,
                Key::L,
            )),
            Command::Quit => ctrl(Key::Q),
            Command::ViewSingle => ctrl(Key::Num1),
            Command::ViewFigure1 => ctrl(Key::Num2),
            Command::ViewCompare => ctrl(Key::Num3),
            Command::PreviousTechnique => Some(KeyboardShortcut::new(
                Modifiers::COMMAND | Modifiers::SHIFT,
                Key::T,
            )),
            Command::NextTechnique => ctrl(Key::T),
            Command::ResetView => Some(KeyboardShortcut::new(Modifiers::NONE, Key::Home)),
            Command::Shortcuts => Some(KeyboardShortcut::new(Modifiers::NONE, Key::F1)),
            Command::Tour => Some(KeyboardShortcut::new(Modifiers::NONE, Key::F2)),
            Command::ToggleControls => Some(KeyboardShortcut::new(Modifiers::NONE, Key::F8)),
            Command::TogglePreview => Some(KeyboardShortcut::new(Modifiers::NONE, Key::F9)),
            Command::ToggleBottom => Some(KeyboardShortcut::new(Modifiers::NONE, Key::F10)),
            Command::CloseWindow => Some(KeyboardShortcut::new(Modifiers::NONE, Key::Escape)),
            Command::ResetAll | Command::About | Command::Guide => None,
        }
    }

    /// Whether the command exists where the window runs: links are the browser's, and a
    /// browser tab is closed by the browser, not by Quit.
    pub fn available(self) -> bool {
        let web = cfg!(target_arch = "wasm32");
        match self {
            Command::CopyLink => web,
            Command::Quit => !web,
            _ => true,
        }
    }

    /// Whether browsers keep its shortcut for themselves, so that a page never sees it:
    /// Ctrl+T and Ctrl+Shift+T open and reopen tabs, Ctrl+1–3 switch to them.
    pub fn browser_keeps(self) -> bool {
        matches!(
            self,
            Command::NextTechnique
                | Command::PreviousTechnique
                | Command::ViewSingle
                | Command::ViewFigure1
                | Command::ViewCompare
        )
    }

    /// Its shortcut as the platform writes it (e.g. "Ctrl+E"), or "".
    pub fn shortcut_text(self, ctx: &Context) -> String {
        self.shortcut()
            .map(|s| ctx.format_shortcut(&s))
            .unwrap_or_default()
    }

    /// The shortcut its menu entry and tooltip show: none in the browser for one the browser
    /// keeps (see [`Command::browser_keeps`]), which the page never gets.
    fn offered_shortcut(self, ctx: &Context) -> Option<String> {
        let kept = cfg!(target_arch = "wasm32") && self.browser_keeps();
        self.shortcut()
            .filter(|_| !kept)
            .map(|s| ctx.format_shortcut(&s))
    }

    /// The commands whose shortcut was pressed this frame, consuming the key presses
    /// ([`Command::CloseWindow`] apart: the open window reads it, see [`Command::was_pressed`]).
    /// A shortcut without modifiers on an editing key (Home) is left to a text field that has
    /// the keyboard.
    pub fn pressed(ctx: &Context) -> Vec<Command> {
        let typing = ctx.egui_wants_keyboard_input();
        Command::ALL
            .into_iter()
            .filter(|&c| c != Command::CloseWindow && c.available())
            .filter(|c| !(typing && c.shortcut().is_some_and(|s| s.logical_key == Key::Home)))
            .filter(|c| {
                c.shortcut()
                    .is_some_and(|s| ctx.input_mut(|i| i.consume_shortcut(&s)))
            })
            .collect()
    }

    /// Whether its shortcut was pressed this frame, leaving the key press for others.
    pub fn was_pressed(self, ctx: &Context) -> bool {
        self.shortcut().is_some_and(|s| {
            ctx.input(|i| {
                i.modifiers.matches_logically(s.modifiers) && i.key_pressed(s.logical_key)
            })
        })
    }

    /// A selectable menu entry for the command (a view that can be the current one), showing
    /// its shortcut and tooltip; whether it was clicked.
    pub fn selectable_entry(self, ui: &mut Ui, selected: bool) -> bool {
        let shortcut = self.offered_shortcut(ui.ctx()).unwrap_or_default();
        ui.add(Button::selectable(selected, self.label()).shortcut_text(shortcut))
            .on_hover_text(self.tooltip())
            .clicked()
    }

    /// A menu entry for the command, showing its shortcut and tooltip; whether it was
    /// clicked.
    pub fn menu_entry(self, ui: &mut Ui) -> bool {
        let shortcut = self.offered_shortcut(ui.ctx()).unwrap_or_default();
        ui.add(Button::new(self.label()).shortcut_text(shortcut))
            .on_hover_text(self.tooltip())
            .clicked()
    }

    /// A compact button for the command, its shortcut in the tooltip; whether it was clicked.
    pub fn button(self, ui: &mut Ui) -> bool {
        ui.button(self.label())
            .on_hover_text(self.hover_text(ui.ctx()))
            .clicked()
    }

    /// The tooltip with the shortcut after it, e.g. "Select the next technique (Ctrl+T)".
    pub fn hover_text(self, ctx: &Context) -> String {
        match self.offered_shortcut(ctx) {
            Some(s) => format!("{} ({s})", self.tooltip()),
            None => self.tooltip().to_owned(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_desktop_has_quit_and_no_link() {
        // The browser build has it the other way round (links are its, tabs close themselves).
        assert!(Command::Quit.available());
        assert!(!Command::CopyLink.available());
        assert!(Command::ALL.iter().filter(|c| !c.available()).count() == 1);
    }

    #[test]
    fn shortcuts_are_distinct_and_contained_ones_come_later() {
        let shortcuts: Vec<_> = Command::ALL.iter().filter_map(|c| c.shortcut()).collect();
        for (i, a) in shortcuts.iter().enumerate() {
            for b in &shortcuts[i + 1..] {
                assert_ne!(a, b);
                // A later shortcut never has more modifiers on the same key than an earlier one.
                if a.logical_key == b.logical_key {
                    assert!(a.modifiers.contains(b.modifiers), "{a:?} before {b:?}");
                }
            }
        }
    }
}
