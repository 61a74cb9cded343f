//! The status bar's messages ("Copied…", "Exported…", notes about saved state and maps): each
//! shows for [`FADE_SECS`], fading out over its last second (a note goes at once when what it
//! describes is cleared), and the last [`HISTORY`] stay in a history that clicking the status
//! text opens. Time is the caller's (the frame's input time, `ctx.input(|i| i.time)`), so tests
//! control it.

use egui::{Color32, Id, Label, Popup, PopupCloseBehavior, RectAlign, Response, RichText};
use egui::{Sense, Ui, vec2};
use std::collections::VecDeque;

/// Seconds a message shows in the status bar.
pub const FADE_SECS: f64 = 6.0;

/// Seconds at the end of [`FADE_SECS`] over which a message fades out.
const FADE_OUT_SECS: f64 = 1.0;

/// How many messages the history keeps.
pub const HISTORY: usize = 10;

/// Points of the status line kept for the refresh costs after the messages.
const TAIL_ROOM: f32 = 260.0;

/// Below this many points left, further messages are not shown (the history has them).
const MIN_ROOM: f32 = 40.0;

/// How a message reads: its colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// Something done ("Copied…", "Exported…").
    Info,
    /// Something the user should know (a note about saved state or a map).
    Warning,
    /// Something that failed.
    Error,
}

impl Level {
    fn color(self, ui: &Ui) -> Color32 {
        let v = ui.visuals();
        match self {
            Level::Info => v.text_color(),
            Level::Warning => v.warn_fg_color,
            Level::Error => v.error_fg_color,
        }
    }
}

/// One message and when it was logged.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// The input time it was logged at, seconds.
    pub time: f64,
    /// Its colour.
    pub level: Level,
    /// What it says, one line.
    pub text: String,
    /// The input time it stops showing: [`FADE_SECS`] after `time`, or when its source was
    /// cleared.
    until: f64,
    /// The state it came from, if it was watched.
    source: Option<Source>,
}

impl Message {
    /// How visible it is at `now`: 1 while fresh, falling to 0 over the fade-out, then 0.
    pub fn opacity(&self, now: f64) -> f32 {
        let left = self.until - now;
        if left <= 0.0 {
            return 0.0;
        }
        (left / FADE_OUT_SECS).clamp(0.0, 1.0) as f32
    }
}

/// The state other parts of the window keep a message in, watched for changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// The note about loading saved state.
    Note,
    /// The map controls' note.
    MapNote,
    /// The export window's outcome.
    Export,
    /// The mesh controls' note (a mesh that could not be read).
    MeshNote,
    /// The mesh loaded last: its triangles and what reading it took.
    MeshLoaded,
    /// What Copy link put on the clipboard.
    Link,
}

impl Source {
    const COUNT: usize = 6;

    fn index(self) -> usize {
        self as usize
    }
}

/// The messages, newest last, and the last value seen of each [`Source`].
#[derive(Clone, Debug, Default)]
pub struct StatusLog {
    messages: VecDeque<Message>,
    seen: [Option<String>; Source::COUNT],
}

impl StatusLog {
    /// Logs a message at `time`; the oldest beyond [`HISTORY`] is forgotten.
    pub fn push(&mut self, time: f64, level: Level, text: impl Into<String>) {
        self.push_from(time, level, text.into(), None);
    }

    fn push_from(&mut self, time: f64, level: Level, text: String, source: Option<Source>) {
        self.messages.push_back(Message {
            time,
            level,
            text,
            until: time + FADE_SECS,
            source,
        });
        while self.messages.len() > HISTORY {
            self.messages.pop_front();
        }
    }

    /// Logs `value` as a message when it differs from the last value `source` held; `None`
    /// (the source cleared) logs nothing. Either way the source's earlier message leaves the
    /// bar (it stays in the history), since it no longer holds. Whether it logged.
    pub fn watch(&mut self, time: f64, source: Source, value: Option<(Level, &str)>) -> bool {
        let seen = &mut self.seen[source.index()];
        let text = value.map(|(_, t)| t);
        if seen.as_deref() == text {
            return false;
        }
        *seen = text.map(str::to_owned);
        for m in self
            .messages
            .iter_mut()
            .filter(|m| m.source == Some(source))
        {
            m.until = m.until.min(time);
        }
        let Some((level, text)) = value else {
            return false;
        };
        self.push_from(time, level, text.to_owned(), Some(source));
        true
    }

    /// The messages still showing at `now`, newest first.
    pub fn live(&self, now: f64) -> impl Iterator<Item = &Message> {
        self.history().filter(move |m| m.opacity(now) > 0.0)
    }

    /// Every kept message, newest first.
    pub fn history(&self) -> impl Iterator<Item = &Message> {
        self.messages.iter().rev()
    }

    /// Seconds until the status bar next looks different on its own (a message fading or
    /// going), if any message still shows.
    pub fn next_change(&self, now: f64) -> Option<f64> {
        self.live(now)
            .map(|m| {
                let fade_starts = m.until - FADE_OUT_SECS - now;
                // While it fades, a few frames a second; before, wait for the fade to start.
                if fade_starts > 0.0 { fade_starts } else { 0.05 }
            })
            .reduce(f64::min)
    }

    /// The status line: the messages still showing (newest first), then `tail` in weak text,
    /// each a label that elides rather than run off the bar (the messages leave the tail some
    /// room). Clicking any of them opens the history; the response covers them all.
    pub fn ui(&self, ui: &mut Ui, now: f64, tail: &str) -> Response {
        let mut parts = Vec::new();
        ui.push_id("status-text", |ui| {
            for m in self.live(now) {
                let room = ui.available_width() - TAIL_ROOM;
                if room < MIN_ROOM {
                    break;
                }
                let color = m.level.color(ui).gamma_multiply(m.opacity(now));
                let label = Label::new(RichText::new(&m.text).color(color));
                let size = vec2(room, ui.available_height());
                parts.push(ui.allocate_ui(size, |ui| clickable(ui, label)).inner);
                ui.label(RichText::new("·").weak());
            }
            parts.push(clickable(ui, Label::new(RichText::new(tail).weak())));
        });
        let response = parts
            .into_iter()
            .reduce(|a, b| a.union(b))
            .expect("the tail is always there")
            .on_hover_text(format!("Click for the last {HISTORY} messages"));
        self.history_popup(&response, now);
        response
    }

    /// The history under the status text, toggled by clicking it.
    fn history_popup(&self, response: &Response, now: f64) {
        // One id whichever label was clicked, and however many messages show.
        let shown = Popup::from_toggle_button_response(response)
            .id(Id::new("status-history"))
            .align(RectAlign::TOP_START)
            .close_behavior(PopupCloseBehavior::CloseOnClickOutside)
            .show(|ui| {
                ui.label(RichText::new("Messages").strong());
                if self.messages.is_empty() {
                    ui.label(RichText::new("No messages yet.").weak());
                    return;
                }
                egui::Grid::new("status-history")
                    .num_columns(2)
                    .striped(true)
                    .show(ui, |ui| {
                        for m in self.history() {
                            ui.label(RichText::new(age(now - m.time)).weak());
                            ui.colored_label(m.level.color(ui), &m.text);
                            ui.end_row();
                        }
                    });
            });
        if shown.is_some() {
            // The ages tick on while the history is open.
            response
                .ctx
                .request_repaint_after(std::time::Duration::from_secs(1));
        }
    }
}

/// A one-line label that elides at the edge and takes clicks.
fn clickable(ui: &mut Ui, label: Label) -> Response {
    ui.add(label.truncate().sense(Sense::click()))
}

/// How long ago, in words: "4 s ago", "3 min ago", "2 h ago".
pub fn age(secs: f64) -> String {
    let secs = secs.max(0.0);
    if secs < 60.0 {
        format!("{:.0} s ago", secs.floor())
    } else if secs < 3600.0 {
        format!("{:.0} min ago", (secs / 60.0).floor())
    } else {
        format!("{:.0} h ago", (secs / 3600.0).floor())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_fade_and_the_history_is_bounded() {
        let mut log = StatusLog::default();
        log.push(0.0, Level::Info, "first");
        assert_eq!(log.live(1.0).count(), 1);
        assert_eq!(log.history().next().map(|m| m.opacity(5.5)), Some(0.5));
        assert_eq!(log.live(FADE_SECS).count(), 0);
        assert_eq!(log.history().count(), 1);
        assert_eq!(log.next_change(1.0), Some(FADE_SECS - FADE_OUT_SECS - 1.0));
        assert_eq!(log.next_change(FADE_SECS + 1.0), None);
        for k in 0..20 {
            log.push(k as f64, Level::Info, format!("{k}"));
        }
        assert_eq!(log.history().count(), HISTORY);
        assert_eq!(log.history().next().map(|m| m.text.as_str()), Some("19"));
    }

    #[test]
    fn a_watched_source_logs_each_new_value_once() {
        let mut log = StatusLog::default();
        assert!(!log.watch(0.0, Source::Export, None));
        assert!(log.watch(1.0, Source::Export, Some((Level::Info, "Exported a.png"))));
        assert!(!log.watch(2.0, Source::Export, Some((Level::Info, "Exported a.png"))));
        assert!(log.watch(3.0, Source::Export, Some((Level::Error, "cannot write"))));
        // Cleared, then the same again: a new message.
        assert!(!log.watch(4.0, Source::Export, None));
        assert!(log.watch(5.0, Source::Export, Some((Level::Error, "cannot write"))));
        // Sources are watched apart.
        assert!(log.watch(5.0, Source::Note, Some((Level::Warning, "cannot write"))));
        assert_eq!(log.history().count(), 4);
        // A cleared note leaves the bar at once, and stays in the history.
        assert_eq!(log.live(5.5).count(), 2);
        assert!(!log.watch(5.5, Source::Note, None));
        let live: Vec<_> = log.live(5.5).map(|m| m.level).collect();
        assert_eq!(live, vec![Level::Error]);
        assert_eq!(log.history().count(), 4);
    }

    #[test]
    fn ages_read_in_words() {
        assert_eq!(age(4.7), "4 s ago");
        assert_eq!(age(-1.0), "0 s ago");
        assert_eq!(age(185.0), "3 min ago");
        assert_eq!(age(7300.0), "2 h ago");
    }
}
