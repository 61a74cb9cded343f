//! The window's layout for the room it has: what one screen holds at 1360 × 860, the side
//! panels folded into tabs at 1024 × 700 and 800 × 560, the tabs under the heatmaps always
//! reachable, and nothing that moves unless the user moved it.

use crate::harness::{click_at, harness, harness_sized, settle, title_rect};
use egui::accesskit::Role;
use egui::{Key, Rect};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::changes_table::summary;
use terminator_explorer::app::state::BottomTab;

/// The window's bottom edge less the status bar: what is above it is on screen.
fn fold(h: &Harness<'_, ExplorerApp>) -> f32 {
    h.ctx.content_rect().bottom() - 24.0
}

/// Every tab under the heatmaps ends inside the window: none is cut off at its right edge.
fn every_tab_is_whole(h: &Harness<'_, ExplorerApp>) {
    let width = h.ctx.content_rect().right();
    for tab in BottomTab::ALL {
        let r = h.get_by_label(tab.label()).rect();
        assert!(
            r.right() <= width,
            "the {:?} tab is cut at {width}",
            tab.label()
        );
    }
}

/// The selected technique's changed pixels in words, as the preview shows them.
fn sentence(h: &Harness<'_, ExplorerApp>) -> String {
    let app = h.state();
    let (_, c) = app
        .analysis
        .changes()
        .iter()
        .find(|(id, _)| *id == app.settings.technique)
        .expect("the selected technique's changed pixels");
    summary(app.settings.selected().name(), c)
}

#[test]
fn one_screen_holds_the_preview_its_controls_and_the_number_to_pick_alpha_by() {
    let mut h = harness(ExplorerApp::default());
    settle(&mut h);
    let fold = fold(&h);
    let text = sentence(&h);
    let on_screen = |h: &Harness<'_, ExplorerApp>, label: &str| {
        // A slider's label is a widget of its own: every widget of the name is on screen.
        let bottom = h
            .query_all_by_label(label)
            .map(|n| n.rect().bottom())
            .fold(f32::NAN, f32::max);
        assert!(
            bottom <= fold,
            "{label:?} is below the fold: {bottom:.0} > {fold:.0}"
        );
    };
    for label in [
        text.as_str(),
        "Surface",
        "Normal map…",
        "Grazing light",
        "light elevation",
        "Close-up of the terminator band",
    ] {
        on_screen(&h, label);
    }
    // With a mesh and its controls, the image gives up room for them.
    let mesh = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/rivets-sphere.glb");
    h.state_mut()
        .load_mesh(&mesh)
        .expect("the example mesh loads");
    settle(&mut h);
    let text = sentence(&h);
    for label in [
        text.as_str(),
        "Open mesh…",
        "Geometry offset",
        "camera elevation",
        "Normal map…",
        "light elevation",
        "Grazing light",
    ] {
        on_screen(&h, label);
    }
}

#[test]
fn a_laptop_window_folds_the_side_panels_into_tabs_and_keeps_the_heatmap_large() {
    let mut h = harness_sized(ExplorerApp::default(), [1024.0, 700.0]);
    settle(&mut h);
    let [side, _] = h.state().panel_px;
    assert!(side >= 300, "the heatmap is {side} px");
    // One side panel, its tabs at the top: the controls first.
    assert!(h.query_by_label("Shadow terminator").is_some());
    assert!(h.query_by_label("Grazing light").is_none());
    every_tab_is_whole(&h);
    let title = title_rect(&h, "(e) DreamWorks");
    h.get_by_role_and_label(Role::Button, "Preview").click();
    settle(&mut h);
    // α and δ over the sphere, so the slider and the number share the tab; the heatmap stays.
    h.get_by_role_and_label(Role::SpinButton, "α in degrees");
    assert_eq!(title_rect(&h, "(e) DreamWorks"), title, "the heatmap moved");
    assert_eq!(
        h.state().settings.panels.folded,
        terminator_explorer::app::layout::FoldedTab::Preview
    );
    assert!(h.query_by_label("Shadow terminator").is_none());
    let fold = fold(&h);
    let text = sentence(&h);
    for label in [text.as_str(), "Surface", "Grazing light"] {
        let r = h.get_by_label(label).rect();
        assert!(r.bottom() <= fold, "{label:?} is below the fold");
    }
    // The heatmap keeps its size whichever tab shows.
    assert_eq!(h.state().panel_px[0], side);
    // The hovered pixel's numbers open to the right of the panel, over the heatmap's edge.
    h.hover_at(crate::harness::preview_centre(&h));
    h.run();
    let readout = h.get_by_label("Ng·Ns").rect();
    assert!(
        readout.left() >= 290.0,
        "the readout {readout:?} covers the panel"
    );
}

#[test]
fn a_small_window_keeps_the_heatmap_clear_and_every_tab_reachable() {
    let mut h = harness_sized(ExplorerApp::default(), [800.0, 560.0]);
    settle(&mut h);
    let [side, _] = h.state().panel_px;
    assert!(side >= 240, "the heatmap is {side} px");
    let heading = title_rect(&h, "(e) DreamWorks");
    // Nothing over the heatmap: the folded panel ends left of it.
    let controls = h.get_by_label("Shadow terminator").rect();
    assert!(controls.right() < heading.left());
    every_tab_is_whole(&h);
    h.get_by_label("Expression").click();
    h.run();
    assert_eq!(h.state().settings.bottom_tab, BottomTab::Expression);
    // F10 gives the tabs' room to the heatmaps (in Figure 1, where the height is what holds
    // them in), and brings them back.
    h.key_press_modifiers(egui::Modifiers::COMMAND, Key::Num2);
    h.run();
    let side = h.state().panel_px[0];
    h.key_press(Key::F10);
    h.run();
    assert!(!h.state().settings.panels.bottom);
    assert!(h.query_by_label("Cross-section").is_none());
    let bigger = h.state().panel_px[0];
    assert!(
        bigger > side + 10,
        "the heatmap grew only {side} → {bigger} px"
    );
    h.key_press(Key::F10);
    h.run();
    assert!(h.query_by_label("Cross-section").is_some());
}

/// Where the panels' fixed widgets are: the preview's, the tab bar's, the heatmap's heading.
fn positions(h: &Harness<'_, ExplorerApp>) -> Vec<(&'static str, Rect)> {
    let title = h.state().settings.selected().panel_label();
    let heading = ("the heatmap's title", title_rect(h, &title));
    let fixed = [
        "Export sphere…",
        "Every technique",
        "Surface",
        "Grazing light",
        "Close-up of the terminator band",
        "Cross-section",
        "Expression",
        "Reset all",
    ];
    // The readout's title says where its point comes from: its place is what must hold.
    let readout = h
        .query_by_label("Under the cursor")
        .or_else(|| h.query_by_label("Pinned point"))
        .expect("the readout's title")
        .rect();
    [heading, ("the readout's title", readout)]
        .into_iter()
        .chain(fixed.into_iter().map(|l| {
            let node = h.query_by_label(l).unwrap_or_else(|| panic!("no {l:?}"));
            (l, node.rect())
        }))
        .collect()
}

/// One thing a user does (or the numbers do) to the window.
type Step = dyn Fn(&mut Harness<'_, ExplorerApp>);

#[test]
fn nothing_moves_under_hovers_clicks_and_new_numbers() {
    let mut h = harness(ExplorerApp::default());
    settle(&mut h);
    let before = positions(&h);
    let heatmap = title_rect(&h, "(e) DreamWorks");
    let inside = heatmap.left_bottom() + egui::vec2(150.0, 200.0);
    let sphere = crate::harness::preview_centre(&h);
    let steps: [(&str, &Step); 5] = [
        ("hovering the heatmap", &move |h| {
            h.hover_at(inside);
            h.run();
        }),
        ("pinning a point", &move |h| {
            click_at(h, inside);
            h.run();
        }),
        ("hovering the sphere", &move |h| {
            h.hover_at(sphere);
            h.run();
        }),
        ("a new α's numbers", &move |h| {
            h.hover_at(egui::pos2(5.0, 700.0));
            h.state_mut().settings.params.alpha = 0.2;
            settle(h);
        }),
        ("another technique", &move |h| {
            h.state_mut().settings.technique = terminator_core::Technique::Chiang.into();
            settle(h);
        }),
    ];
    for (what, step) in steps {
        step(&mut h);
        let after = positions(&h);
        for ((label, a), (_, b)) in before.iter().zip(&after) {
            // Within half a point: a title's first glyph may sit a tenth of one apart.
            let moved = (a.min - b.min).length();
            assert!(
                moved < 0.5,
                "{what} moved {label:?} by {moved:.1}: {a:?} → {b:?}"
            );
        }
    }
}
