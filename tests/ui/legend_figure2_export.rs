//! The cross-section's legend, the Figure 2 panel's fit and labels, and the export window's
//! path, driven headless with egui_kittest.

use egui::accesskit::{Role, Toggled};
use egui::{Rect, Shape, Vec2, pos2};
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT, Queryable};
use std::f32::consts::FRAC_PI_2;
use terminator_core::{Point, Technique};
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::bottom_panel::PointSource;
use terminator_explorer::app::cross_section::{self, SectionLayout, legend_entries};
use terminator_explorer::app::export_dialog::{ExportDialog, ExportTarget};
use terminator_explorer::app::framework_panel;
use terminator_explorer::app::state::{BottomTab, Settings, View};
use terminator_explorer::app::user::UserSource;

use crate::harness::{MAX_STEPS, harness};

/// Settings with (f)–(i) on and the three example user techniques added (three distinct
/// names): every row the legend can have.
fn with_users() -> Settings {
    let mut s = Settings {
        extras: true,
        ..Settings::default()
    };
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("techniques");
    for file in ["cosine-power.toml", "eq3.toml", "schussler.toml"] {
        let t = terminator_core::UserTechnique::load(&dir.join(file)).expect("example loads");
        s.add_user(UserSource::of(&t)).expect("example adds");
    }
    s.technique = Technique::DreamWorks.into();
    s
}

struct Section {
    settings: Settings,
    layout: Option<SectionLayout>,
}

/// The cross-section tab alone, in a window `size` big.
fn section_harness(settings: Settings, size: [f32; 2]) -> Harness<'static, Section> {
    let mut h = Harness::builder()
        .with_size(size)
        .with_max_steps(MAX_STEPS)
        .build_ui_state(
            |ui, s: &mut Section| {
                let at = Point::new(0.7, 0.2);
                s.layout = Some(cross_section::cross_section_ui(
                    ui,
                    &mut s.settings,
                    at,
                    PointSource::Pinned,
                ));
            },
            Section {
                settings,
                layout: None,
            },
        );
    h.run();
    h
}

/// The legend rows' rects, in the order of `legend_entries`.
fn legend_rects(h: &Harness<'_, Section>) -> Vec<Rect> {
    legend_entries(&h.state().settings)
        .iter()
        .map(|e| h.get_by_role_and_label(Role::CheckBox, &e.name).rect())
        .collect()
}

#[test]
fn the_legend_sits_beside_the_plot_in_panel_order_and_whole() {
    // As tall as the bottom panel's tab at its default height, and at its least; as wide as
    // the central panel of a large window and of a smaller one.
    for [width, height] in [
        [1100.0, 210.0],
        [1100.0, 140.0],
        [900.0, 140.0],
        [700.0, 140.0],
    ] {
        let h = section_harness(with_users(), [width, height]);
        let layout = h.state().layout.expect("drawn");
        let screen = Rect::from_min_size(pos2(0.0, 0.0), Vec2::new(width, height));
        let rects = legend_rects(&h);
        assert_eq!(rects.len(), Technique::ALL.len() + 3);
        for (rect, e) in rects.iter().zip(legend_entries(&h.state().settings)) {
            // Beside the plot, not over its curves, and not cut off.
            assert!(rect.left() >= layout.plot.right(), "{}: {rect:?}", e.name);
            assert!(!rect.intersects(layout.plot), "{}", e.name);
            assert!(screen.contains_rect(*rect), "{} cut off: {rect:?}", e.name);
            assert!(
                layout.legend.expand(1.0).contains_rect(*rect),
                "{} {rect:?} {layout:?}",
                e.name
            );
        }
        // In panel order: down each column, then on to the next column to the right.
        for (k, w) in rects.windows(2).enumerate() {
            let below = (w[1].left() - w[0].left()).abs() < 0.5 && w[1].top() >= w[0].bottom();
            let next_column = w[1].left() > w[0].left() && w[1].top() < w[0].top();
            assert!(below || next_column, "row {k} then {}: {w:?}", k + 1);
        }
        // The plot keeps most of the width.
        assert!(layout.plot.width() > 0.5 * width, "{:?}", layout.plot);
    }
}

#[test]
fn the_first_rows_are_figure_1_then_the_extras_then_the_users() {
    let h = section_harness(with_users(), [1100.0, 210.0]);
    let names: Vec<String> = legend_entries(&h.state().settings)
        .into_iter()
        .map(|e| e.name)
        .collect();
    let mut want: Vec<String> = terminator_core::panels::<Technique>(true, [])
        .into_iter()
        .map(|t| t.panel_label())
        .collect();
    want.extend(
        ["cosine-power", "eq3-by-hand", "schussler-by-hand"].map(|u| format!("(user) {u}")),
    );
    assert_eq!(names, want);
    // The rows on screen run in that order too (top to bottom, column by column).
    let rects = legend_rects(&h);
    let mut by_place: Vec<(usize, Rect)> = rects.into_iter().enumerate().collect();
    by_place.sort_by(|a, b| {
        (a.1.left(), a.1.top())
            .partial_cmp(&(b.1.left(), b.1.top()))
            .expect("finite")
    });
    let order: Vec<usize> = by_place.into_iter().map(|(k, _)| k).collect();
    assert_eq!(order, (0..names.len()).collect::<Vec<_>>());
}

#[test]
fn clicking_a_legend_row_hides_and_shows_its_curve() {
    let mut h = section_harness(Settings::default(), [1100.0, 210.0]);
    let toggled = |h: &Harness<'_, Section>| {
        h.get_by_role_and_label(Role::CheckBox, "(d) Chiang")
            .accesskit_node()
            .toggled()
    };
    assert_eq!(toggled(&h), Some(Toggled::True));
    h.get_by_role_and_label(Role::CheckBox, "(d) Chiang")
        .click();
    h.run();
    assert_eq!(
        cross_section::hidden(&h.ctx),
        [Technique::Chiang.into()],
        "hidden after a click"
    );
    assert_eq!(toggled(&h), Some(Toggled::False));
    h.get_by_role_and_label(Role::CheckBox, "(d) Chiang")
        .click();
    h.run();
    assert!(cross_section::hidden(&h.ctx).is_empty());
    assert_eq!(toggled(&h), Some(Toggled::True));
}

#[test]
fn the_app_shows_the_legend_under_the_heatmaps() {
    let mut app = ExplorerApp::default();
    app.settings.extras = true;
    let h = harness(app);
    let rows: Vec<Rect> = Technique::ALL
        .iter()
        .map(|t| {
            h.get_by_role_and_label(Role::CheckBox, &t.panel_label())
                .rect()
        })
        .collect();
    let screen = Rect::from_min_size(pos2(0.0, 0.0), Vec2::new(1360.0, 860.0));
    for (t, r) in Technique::ALL.iter().zip(&rows) {
        assert!(screen.contains_rect(*r), "{t} cut off: {r:?}");
    }
    // Panel order on screen.
    for w in rows.windows(2) {
        assert!(
            w[1].left() > w[0].left() || w[1].top() > w[0].top(),
            "{w:?}"
        );
    }
}

struct Framework {
    settings: Settings,
    point: Point,
    rect: Option<Rect>,
}

fn framework_harness(point: Point, size: [f32; 2]) -> Harness<'static, Framework> {
    let mut h = Harness::builder()
        .with_size(size)
        .with_max_steps(MAX_STEPS)
        .build_ui_state(
            |ui, s: &mut Framework| {
                s.rect = Some(framework_panel::framework_ui(
                    ui,
                    s.point,
                    &s.settings,
                    terminator_explorer::app::bottom_panel::PointSource::Pinned,
                ));
            },
            Framework {
                settings: Settings::default(),
                point,
                rect: None,
            },
        );
    h.run();
    h
}

/// The rects of the painted texts `text` in the last frame.
fn painted(h: &Harness<'_, Framework>, text: &str) -> Vec<Rect> {
    h.output()
        .shapes
        .iter()
        .filter_map(|c| match &c.shape {
            Shape::Text(t) if t.galley.text() == text => Some(c.shape.visual_bounding_rect()),
            _ => None,
        })
        .collect()
}

#[test]
fn the_figure_2_drawing_fits_a_short_panel() {
    for height in [60.0, 100.0, 140.0, 210.0] {
        // x = 90°, y = 90°: the wedge and ωi reach furthest down.
        for point in [Point::new(FRAC_PI_2, FRAC_PI_2), Point::new(0.6, 0.5)] {
            let h = framework_harness(point, [900.0, height]);
            let rect = h.state().rect.expect("drawn");
            let screen = Rect::from_min_size(pos2(0.0, 0.0), Vec2::new(900.0, height));
            assert!(screen.contains_rect(rect), "{height}: {rect:?}");
            // Everything painted with the drawing's clip lies inside it: nothing is clipped.
            let mut n = 0;
            for c in h.output().shapes.iter().filter(|c| c.clip_rect == rect) {
                let b = c.shape.visual_bounding_rect();
                if b.is_positive() {
                    n += 1;
                    assert!(
                        rect.expand(0.01).contains_rect(b),
                        "{height}: {b:?} in {rect:?}"
                    );
                }
            }
            assert!(n > 10, "{n} shapes");
            for label in ["Ng", "Ns", "ωi"] {
                assert_eq!(painted(&h, label).len(), 1, "{label}");
            }
        }
    }
}

#[test]
fn the_ns_and_wi_labels_stay_apart_when_y_is_near_0() {
    for y in [0.0, 0.01, -0.02] {
        for x in [0.0, 0.6, 1.2] {
            let h = framework_harness(Point::new(x, y), [900.0, 210.0]);
            let ns = painted(&h, "Ns")[0];
            let wi = painted(&h, "ωi")[0];
            let ng = painted(&h, "Ng")[0];
            assert!(!ns.intersects(wi), "x = {x}, y = {y}: {ns:?} {wi:?}");
            if x == 0.0 {
                assert!(!ng.intersects(ns) && !ng.intersects(wi), "{ng:?}");
            }
        }
    }
}

#[test]
fn figure_2_prints_g_with_the_digits_its_verdict_needs() {
    // cos(x+y) / (cos x · cos y) = 0.993 here: dimmed, and G = 0.9999 after the smoothing.
    let h = framework_harness(Point::new(0.1, 0.07), [1100.0, 260.0]);
    let line = h
        .get_by_label_contains("Chiang: G =")
        .value()
        .unwrap_or_default();
    let line = if line.is_empty() {
        h.get_by_label_contains("Chiang: G =")
            .accesskit_node()
            .label()
            .unwrap_or_default()
    } else {
        line
    };
    assert!(
        line.contains("G = 0.9999 ") && line.contains("dimmed"),
        "{line}"
    );
    assert_eq!(
        h.query_all_by_label_contains("G = 1.000 — cos(x+y) / (cos x · cos y) = 0.993")
            .count(),
        0
    );
}

struct Export {
    dialog: ExportDialog,
    settings: Settings,
}

fn export_harness(settings: Settings) -> Harness<'static, Export> {
    let mut dialog = ExportDialog::default();
    dialog.open = true;
    let mut h = Harness::builder()
        .with_size([900.0, 700.0])
        .with_max_steps(MAX_STEPS)
        .build_ui_state(
            |ui, s: &mut Export| s.dialog.ui(ui.ctx(), &mut s.settings, None),
            Export { dialog, settings },
        );
    h.run();
    h
}

#[test]
fn the_path_label_comes_before_its_field() {
    let h = export_harness(Settings::default());
    let field = h.get_by_role_and_label(Role::TextInput, "path").rect();
    let label = h
        .get(By::new().role(Role::Label).label("path").include_labels())
        .rect();
    assert!(label.right() <= field.left(), "{label:?} {field:?}");
    assert!((label.center().y - field.center().y).abs() < 4.0);
}

#[test]
fn the_quick_buttons_offer_every_format_the_view_writes() {
    let mut h = export_harness(Settings::default());
    let buttons = |h: &Harness<'_, Export>| -> Vec<String> {
        [".png", ".csv", ".exr"]
            .into_iter()
            .filter(|b| h.query_by_role_and_label(Role::Button, b).is_some())
            .map(String::from)
            .collect()
    };
    assert_eq!(buttons(&h), [".png", ".csv", ".exr"]);
    h.get_by_role_and_label(Role::Button, ".exr").click();
    h.run();
    assert_eq!(h.state().settings.export_path, "dreamworks-heatmap.exr");
    h.get_by_role_and_label(Role::Button, ".csv").click();
    h.run();
    assert_eq!(h.state().settings.export_path, "dreamworks-heatmap.csv");
    h.state_mut().settings.view = View::Figure1;
    h.run();
    assert_eq!(buttons(&h), [".png", ".csv"]);
    h.state_mut().dialog.target = ExportTarget::Sphere;
    h.run();
    assert_eq!(buttons(&h), [".png", ".exr"]);
    h.state_mut().dialog.target = ExportTarget::SphereRow;
    h.run();
    assert_eq!(buttons(&h), [".png"]);
}

/// Steps until `done` holds, a frame at a time (the browser lists folders on a thread).
fn settle<S>(h: &mut Harness<'_, S>, done: impl Fn(&Harness<'_, S>) -> bool) {
    for _ in 0..200 {
        if done(h) {
            return;
        }
        h.step();
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    panic!("did not settle");
}

#[test]
fn browse_then_save_proposes_a_name_the_export_accepts() {
    let dir = tempfile::tempdir().unwrap();
    let typed = dir.path().join("figure");
    let settings = Settings {
        view: View::Figure1,
        resolution: 64,
        export_path: typed.display().to_string(),
        bottom_tab: BottomTab::CrossSection,
        ..Settings::default()
    };
    let mut h = export_harness(settings);
    h.get_by_role_and_label(Role::Button, "Browse…").click();
    h.run();
    // The browser's name field holds the typed name with the view's extension.
    settle(&mut h, |h| {
        h.query_by(|n| n.role() == Role::TextInput && n.value().as_deref() == Some("figure.png"))
            .is_some()
    });
    settle(&mut h, |h| h.query_by_label("📥  Save").is_some());
    h.get_by_label("📥  Save").click();
    settle(&mut h, |h| h.state().settings.export_path.ends_with(".png"));
    let picked = std::path::PathBuf::from(&h.state().settings.export_path);
    assert_eq!(picked.file_name().unwrap(), "figure.png");
    assert_eq!(
        picked.parent().unwrap().canonicalize().unwrap(),
        dir.path().canonicalize().unwrap()
    );
    // And the export then writes it.
    h.get_by_role_and_label(Role::Button, "Export").click();
    h.run();
    let status = h.state().dialog.status.clone();
    assert!(matches!(status, Some(Ok(_))), "{status:?}");
    assert!(picked.exists());
}

#[test]
fn the_opened_window_focuses_the_path_and_enter_exports() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("enter.png");
    let settings = Settings {
        resolution: 32,
        export_path: path.display().to_string(),
        ..Settings::default()
    };
    let mut h = export_harness(settings);
    assert!(
        h.get_by_role_and_label(Role::TextInput, "path")
            .is_focused(),
        "the path box has the keyboard when the window opens"
    );
    h.key_press(egui::Key::Enter);
    h.run();
    let status = h.state().dialog.status.clone();
    assert!(matches!(status, Some(Ok(_))), "{status:?}");
    let png = image::open(&path).unwrap();
    assert_eq!((png.width(), png.height()), (32, 32));
    // Enter with another widget holding the keyboard leaves it to that widget.
    std::fs::remove_file(&path).unwrap();
    h.get_by_role_and_label(Role::Button, ".csv").focus();
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
    assert!(!path.exists(), "Enter on a focused button does not export");
    assert!(!dir.path().join("enter.csv").exists());
}

#[test]
fn an_existing_file_is_replaced_only_once_the_user_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mine.png");
    let settings = Settings {
        resolution: 32,
        export_path: path.display().to_string(),
        ..Settings::default()
    };
    let mut h = export_harness(settings);
    h.get_by_role_and_label(Role::Button, "Export").click();
    h.run();
    let status = h.state().dialog.status.clone();
    let full = std::path::absolute(&path).unwrap().display().to_string();
    assert!(
        matches!(&status, Some(Ok(m)) if m.ends_with(&full)),
        "the message names the full path: {status:?}"
    );
    // The file now exists: the next export asks, and "Keep it" leaves the file as it is.
    std::fs::write(&path, b"the user's own").unwrap();
    h.get_by_role_and_label(Role::Button, "Export").click();
    h.run();
    assert!(
        h.query_by_label_contains("exists. Replace it?").is_some(),
        "no question"
    );
    h.get_by_role_and_label(Role::Button, "Keep it").click();
    h.run();
    assert_eq!(std::fs::read(&path).unwrap(), b"the user's own");
    assert!(h.query_by_label_contains("exists. Replace it?").is_none());
    // Asked again, "Replace" writes it.
    h.get_by_role_and_label(Role::Button, "Export").click();
    h.run();
    h.get_by_role_and_label(Role::Button, "Replace").click();
    h.run();
    assert_eq!(image::open(&path).unwrap().width(), 32);
    // Enter asks too, and a question goes when the path changes.
    h.get_by_role_and_label(Role::TextInput, "path").focus();
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
    assert!(h.query_by_label_contains("exists. Replace it?").is_some());
    h.state_mut().settings.export_path = dir.path().join("other.png").display().to_string();
    h.run();
    assert!(h.query_by_label_contains("exists. Replace it?").is_none());
}

#[test]
fn each_view_proposes_its_own_name_in_the_folder_last_used() {
    let dir = tempfile::tempdir().unwrap();
    let single = dir.path().join("my-heatmap.png");
    let settings = Settings {
        export_path: single.display().to_string(),
        ..Settings::default()
    };
    let mut h = export_harness(settings);
    let path = |h: &Harness<'_, Export>| std::path::PathBuf::from(&h.state().settings.export_path);
    // The folder it writes to, in full.
    let folder = std::path::absolute(dir.path())
        .unwrap()
        .display()
        .to_string();
    assert!(
        h.query_by_label(&format!("in {folder}")).is_some(),
        "the folder is shown"
    );
    assert_eq!(path(&h), single, "the path typed for this view stays");
    h.state_mut().settings.view = View::Figure1;
    h.run();
    assert_eq!(path(&h), dir.path().join("figure-1.png"));
    h.state_mut().settings.view = View::Compare;
    h.run();
    assert_eq!(path(&h), dir.path().join("dreamworks-vs-chiang.png"));
    h.state_mut().dialog.target = ExportTarget::Sphere;
    h.run();
    assert_eq!(path(&h), dir.path().join("dreamworks-sphere.png"));
    h.state_mut().dialog.target = ExportTarget::SphereRow;
    h.run();
    assert_eq!(path(&h), dir.path().join("sphere-row.png"));
    // Back to the heatmap in the single view: its own path again.
    h.state_mut().dialog.target = ExportTarget::View;
    h.state_mut().settings.view = View::Single;
    h.run();
    assert_eq!(path(&h), single);
    // Another technique's heatmap gets its own name (it kept dreamworks' path), and the
    // sphere's follows it too; back on DreamWorks, the path typed for it.
    h.state_mut().settings.technique = Technique::Chiang.into();
    h.run();
    assert_eq!(path(&h), dir.path().join("chiang-heatmap.png"));
    h.state_mut().dialog.target = ExportTarget::Sphere;
    h.run();
    assert_eq!(path(&h), dir.path().join("chiang-sphere.png"));
    h.state_mut().dialog.target = ExportTarget::View;
    h.state_mut().settings.technique = Technique::DreamWorks.into();
    h.run();
    assert_eq!(path(&h), single);
}

#[test]
fn fresh_settings_propose_the_views_own_name_at_once() {
    let h = export_harness(Settings::default());
    assert_eq!(h.state().settings.export_path, "dreamworks-heatmap.png");
}
