//! Help → *Guide for this view* opens the guide's page for the view in use.

use super::harness::harness;
use egui::OutputCommand;
use egui_kittest::kittest::Queryable;
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::guide;
use terminator_explorer::app::state::{Settings, View};

/// The addresses the frame asked the platform to open.
fn opened(h: &egui_kittest::Harness<'_, ExplorerApp>) -> Vec<String> {
    h.output()
        .platform_output
        .commands
        .iter()
        .filter_map(|c| match c {
            OutputCommand::OpenUrl(u) => Some(u.url.clone()),
            _ => None,
        })
        .collect()
}

#[test]
fn the_help_menu_opens_the_guide_page_of_each_view() {
    // The checkout's docs/ is there, so the desktop always finds at least its Markdown.
    for view in View::ALL {
        let settings = Settings {
            view,
            ..Settings::default()
        };
        let mut h = harness(ExplorerApp::with_settings(settings, None));
        h.get_by_label("Help").click();
        h.run();
        h.get_by_label_contains("Guide for this view").click();
        h.step();
        let (stem, anchor) = guide::page(view);
        let urls = opened(&h);
        assert_eq!(urls.len(), 1, "{view:?}: {urls:?}");
        let url = &urls[0];
        assert!(url.starts_with("file://"), "{url}");
        let end = [".html", ".md"].map(|ext| format!("/{stem}{ext}#{anchor}"));
        assert!(
            end.iter().any(|e| url.ends_with(e)),
            "{view:?} opened {url}"
        );
        assert_eq!(guide::url(view).as_deref(), Some(url.as_str()));
        // The status bar says where, for a desktop where no browser answers.
        h.run();
        let said = format!("Opening the guide's page for this view: {url}");
        assert!(h.query_by_label_contains(&said).is_some(), "no {said:?}");
    }
}
