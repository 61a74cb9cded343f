//! The explorer in a browser: the same [`ExplorerApp`] on the page's canvas, with what the page
//! gives in place of the desktop's: the address bar's link to the view ([`page`]), downloads
//! and the browser's file picker ([`files`]). Settings persist in the browser's local storage
//! (eframe's storage on the web); a link opened takes precedence over them.

pub mod files;
pub mod page;

use crate::app::commands::Command;
use crate::app::{ExplorerApp, link};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::Closure;

/// The id of the canvas `index.html` gives the app.
const CANVAS_ID: &str = "explorer";

/// The least time between two writes of the address bar, seconds: browsers throttle pages that
/// rewrite their history faster (Chromium at about 200 in 10 s), and a slider drag changes the
/// view every frame. The last change is always written.
const ADDRESS_INTERVAL: f64 = 0.25;

/// How often the settings are written to the browser's local storage.
const AUTO_SAVE: std::time::Duration = std::time::Duration::from_secs(5);

/// The app with its link in the address bar.
struct WebApp {
    app: ExplorerApp,
    /// The fragment the address bar holds (written by the app, or opened by the user).
    shown: String,
    /// When the address bar was last written, in egui's time.
    written_at: f64,
}

impl WebApp {
    fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let mut app = ExplorerApp::new(cc);
        let shown = page::fragment();
        open_link(&mut app, &shown);
        Self {
            app,
            shown,
            written_at: f64::NEG_INFINITY,
        }
    }
}

/// Applies a link's fragment to the app; what it could not read goes to the status bar.
fn open_link(app: &mut ExplorerApp, fragment: &str) {
    if fragment.is_empty() {
        return;
    }
    let notes = link::apply(fragment, &mut app.settings, &mut app.window);
    if !notes.is_empty() {
        app.note = Some(notes.join("; "));
    }
}

impl eframe::App for WebApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        // A link typed or pasted into the address bar changes only the fragment: no reload.
        let opened = page::fragment();
        if opened != self.shown {
            open_link(&mut self.app, &opened);
            self.shown = opened;
        }
        self.app.ui(ui);
        let now = link::fragment(&self.app.settings, &self.app.window);
        if now != self.shown {
            let time = ui.input(|i| i.time);
            let wait = self.written_at + ADDRESS_INTERVAL - time;
            if wait <= 0.0 {
                page::replace_fragment(&now);
                self.shown = now;
                self.written_at = time;
            } else {
                ui.ctx()
                    .request_repaint_after(web_time::Duration::from_secs_f64(wait));
            }
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::App::save(&mut self.app, storage);
    }

    /// A page may be closed without notice (a crash, a phone dropping the tab), so the
    /// settings go to local storage every few seconds rather than eframe's 30.
    fn auto_save_interval(&self) -> std::time::Duration {
        AUTO_SAVE
    }
}

/// Keeps the browser's own action off the app's shortcuts with Ctrl (or ⌘) that a page may
/// take: without this Ctrl+E, Export, would also put the keyboard in the address bar's search.
/// The ones a browser keeps for itself (Ctrl+T, Ctrl+1–3: tabs) never reach a page at all;
/// their commands are in the View menu.
fn claim_shortcuts(window: &web_sys::Window) {
    let shortcuts: Vec<egui::KeyboardShortcut> = Command::ALL
        .into_iter()
        .filter(|c| c.available())
        .filter_map(Command::shortcut)
        .filter(|s| s.modifiers.command)
        .collect();
    let on_key =
        Closure::<dyn FnMut(web_sys::KeyboardEvent)>::new(move |e: web_sys::KeyboardEvent| {
            let key = egui::Key::from_name(&e.key().to_ascii_uppercase());
            let ours = shortcuts.iter().any(|s| {
                Some(s.logical_key) == key && s.modifiers.shift == e.shift_key() && !e.alt_key()
            });
            if ours && (e.ctrl_key() || e.meta_key()) {
                e.prevent_default();
            }
        });
    // In the capture phase: the app's own handler stops the key's propagation at the canvas.
    let callback = on_key.as_ref().unchecked_ref();
    let _ = window.add_event_listener_with_callback_and_bool("keydown", callback, true);
    // The listener lives as long as the page.
    on_key.forget();
}

/// Starts the app on the page's canvas, reporting a failure on the page and in the console.
pub fn start() {
    wasm_bindgen_futures::spawn_local(async {
        let Some(window) = web_sys::window() else {
            return;
        };
        let Some(document) = window.document() else {
            web_sys::console::error_1(&"terminator-explorer: no document to draw on".into());
            return;
        };
        claim_shortcuts(&window);
        let canvas = document
            .get_element_by_id(CANVAS_ID)
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok());
        let Some(canvas) = canvas else {
            let message = format!("terminator-explorer: no canvas #{CANVAS_ID}");
            web_sys::console::error_1(&message.into());
            return;
        };
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| Ok(Box::new(WebApp::new(cc)))),
            )
            .await;
        if let Err(e) = started {
            web_sys::console::error_2(&"terminator-explorer: cannot start".into(), &e);
        }
    });
}
