//! The *Mesh* surface of the window's preview, driven headless with egui_kittest: loading a
//! mesh (and failing to), orbiting and moving the light by dragging, the geometry offset's
//! toggle, the pixel → heatmap link, the linked analysis and the saved mesh read again at start.
//! The preview renders small (64 or 96 pixels) so each test stays quick.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};
use terminator_core::mesh::Orbit;
use terminator_core::shading::preview::BACKGROUND;
use terminator_core::shading::srgb;
use terminator_core::{Light, Technique, TechniqueRef};
use terminator_explorer::app::ExplorerApp;
use terminator_explorer::app::state::Settings;

use crate::harness::{harness, settle};

/// Writes an icosphere as OBJ with smooth (radial) vertex normals.
fn write_icosphere(path: &Path, level: u32) {
    let mesh = terminator_core::mesh::shapes::icosphere(level);
    let mut text = String::from("# icosphere\n");
    for p in &mesh.positions {
        text += &format!("v {} {} {}\nvn {} {} {}\n", p.x, p.y, p.z, p.x, p.y, p.z);
    }
    for [a, b, c] in mesh.triangles {
        let (a, b, c) = (a + 1, b + 1, c + 1);
        text += &format!("f {a}//{a} {b}//{b} {c}//{c}\n");
    }
    std::fs::write(path, text).expect("the mesh is written");
}

/// The example icosphere-2.obj of `assets/` if it is there, else one written to `dir`: the
/// icosahedron split twice, 320 triangles.
fn icosphere_2(dir: &Path) -> PathBuf {
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/icosphere-2.obj");
    if example.is_file() {
        return example;
    }
    let path = dir.join("icosphere-2.obj");
    write_icosphere(&path, 2);
    path
}

/// The default app with a small preview.
fn small_app(size: u32) -> ExplorerApp {
    let mut app = ExplorerApp::default();
    app.settings.preview.scene.size = size;
    app
}

/// The app with `mesh` loaded through its API, run until it settles.
fn with_mesh(size: u32, mesh: &Path) -> Harness<'static, ExplorerApp> {
    let mut h = harness(small_app(size));
    h.state_mut().load_mesh(mesh).expect("the mesh loads");
    h.run();
    h
}

/// The selected technique's image as the window's one-sample mesh renders it now.
fn mesh_pixels(h: &Harness<'_, ExplorerApp>) -> Vec<u8> {
    let app = h.state();
    let key = app.preview_key();
    let mesh = key.mesh.as_ref().expect("the preview shows the mesh");
    let shot = app.previews.mesh_shot().expect("a mesh shot");
    assert!(
        shot.fits(mesh, &key.scene, 1),
        "the shot is of the view shown"
    );
    let t = app.settings.selected();
    shot.geometry
        .render(&shot.asset, &t, &key.params, &key.scene, &shot.shadows)
        .into_raw()
}

/// The middle of the mesh (or sphere) image.
fn preview_centre(h: &Harness<'_, ExplorerApp>) -> egui::Pos2 {
    crate::harness::preview_centre(h)
}

/// Drags from `from` by `by` in four moves.
fn drag(h: &mut Harness<'_, ExplorerApp>, from: egui::Pos2, by: egui::Vec2) {
    h.hover_at(from);
    h.run();
    h.drag_at(from);
    h.run();
    for k in 1..=4 {
        h.hover_at(from + by * (k as f32 / 4.0));
        h.run();
    }
    h.drop_at(from + by);
    h.run();
}

/// Steps until the mesh being read at start has arrived.
fn read_meshes(h: &mut Harness<'_, ExplorerApp>) {
    let start = Instant::now();
    while h.state().meshes.loading().is_some() {
        assert!(start.elapsed().as_secs() < 60, "the mesh was never read");
        std::thread::sleep(Duration::from_millis(10));
        h.step();
    }
    h.run();
}

#[test]
fn loading_a_mesh_shows_it_in_the_preview_and_the_status_bar() {
    let dir = tempfile::tempdir().unwrap();
    let path = icosphere_2(dir.path());
    let mut h = harness(small_app(64));
    assert!(!h.state().previews.shows_mesh());
    h.state_mut().load_mesh(&path).unwrap();
    h.run();
    let app = h.state();
    assert!(app.settings.preview.mesh.shown, "the surface is the mesh");
    assert!(app.previews.shows_mesh());
    let triangles = app.meshes.loaded().unwrap().asset.mesh.triangles.len();
    assert_eq!(triangles, 320);
    // The preview is the mesh, not the background alone: the unit sphere in the frame of its
    // bounding box's sphere (√3 times larger) covers about a fifth of it.
    let background = srgb::encode_u8(BACKGROUND);
    let pixels = mesh_pixels(&h);
    let on_mesh = pixels.chunks(3).filter(|p| p[0] != background).count();
    assert!(on_mesh > 64 * 64 / 8, "{on_mesh} pixels show the mesh");
    for t in Technique::FIGURE_1 {
        assert!(h.state().previews.texture(t).is_some(), "no image for {t}");
    }
    // The triangle count and the load time are in the status bar, the caption in the panel.
    let status = h
        .query_all_by_label_contains("320 triangles, read in ")
        .count();
    assert!(status >= 2, "the caption and the status bar: {status}");
    assert!(h.query_all_by_label_contains(" ms").count() >= 1);
    assert_eq!(
        h.query_all_by_role_and_label(Role::CheckBox, "Geometry offset")
            .count(),
        1
    );
    // The path is saved with the settings.
    let saved = Settings::from_json(&h.state().settings.to_json()).unwrap();
    assert!(saved.preview.mesh.shown);
    assert_eq!(
        saved.preview.mesh.path.unwrap().file_name(),
        path.file_name()
    );
    // Back to a sphere surface: the sphere again, as before.
    h.state_mut().settings.preview.mesh.shown = false;
    h.run();
    assert!(!h.state().previews.shows_mesh());
    assert!(h.state().previews.geometry().is_some());
}

#[test]
fn a_failed_load_keeps_the_mesh_and_says_why() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("ico-1.obj");
    write_icosphere(&good, 1);
    let mut h = with_mesh(64, &good);
    let before = h.state().meshes.asset().unwrap();
    let shown = mesh_pixels(&h);
    for bad in [
        dir.path().join("garbage.obj"),
        dir.path().join("missing.glb"),
    ] {
        if bad.ends_with("garbage.obj") {
            std::fs::write(&bad, "f 1 2 99\nthis is no mesh\n").unwrap();
        }
        let err = h.state_mut().load_mesh(&bad).unwrap_err();
        assert!(!err.contains('\n'), "one line: {err}");
        h.run();
        let app = h.state();
        assert!(
            Arc::ptr_eq(&app.meshes.asset().unwrap(), &before),
            "the mesh stays"
        );
        assert_eq!(
            app.settings.preview.mesh.path.as_deref(),
            Some(good.as_path())
        );
        assert_eq!(app.meshes.note.as_deref(), Some(err.as_str()));
        assert_eq!(mesh_pixels(&h), shown);
        // The reason shows under the button and in the status bar.
        let name = bad.file_name().unwrap().to_string_lossy().into_owned();
        assert!(h.query_all_by_label_contains(&name).count() >= 2, "{err}");
    }
    // A good load clears the note.
    h.state_mut().load_mesh(&good).unwrap();
    h.run();
    assert!(h.state().meshes.note.is_none());
}

#[test]
fn dragging_orbits_the_camera_and_shift_dragging_moves_the_light() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = with_mesh(64, &icosphere_2(dir.path()));
    let (orbit, light) = {
        let p = &h.state().settings.preview;
        (p.mesh.orbit, p.scene.light)
    };
    let shades = h.state().previews.reshades;
    let c = preview_centre(&h);
    drag(&mut h, c, egui::vec2(40.0, 20.0));
    let p = &h.state().settings.preview;
    assert!(
        p.mesh.orbit.azimuth < orbit.azimuth - 10.0,
        "{orbit:?} -> {:?}",
        p.mesh.orbit
    );
    assert!(
        p.mesh.orbit.elevation > orbit.elevation + 5.0,
        "{orbit:?} -> {:?}",
        p.mesh.orbit
    );
    assert_eq!(p.scene.light, light, "a plain drag leaves the light");
    assert!(
        h.state().previews.reshades > shades,
        "the mesh was traced again"
    );
    let orbit = p.mesh.orbit;
    h.event(egui::Event::ModifiersChanged(egui::Modifiers::SHIFT));
    drag(&mut h, c, egui::vec2(-40.0, 20.0));
    h.event(egui::Event::ModifiersChanged(egui::Modifiers::NONE));
    let p = &h.state().settings.preview;
    assert_eq!(p.mesh.orbit, orbit, "a shift-drag leaves the camera");
    assert!(
        p.scene.light.azimuth < light.azimuth - 10.0,
        "{light:?} -> {:?}",
        p.scene.light
    );
    assert!(
        p.scene.light.elevation < light.elevation - 5.0,
        "{light:?} -> {:?}",
        p.scene.light
    );
}

#[test]
fn the_geometry_offset_changes_the_none_image_near_grazing() {
    let dir = tempfile::tempdir().unwrap();
    let mut app = small_app(96);
    app.settings.technique = Technique::None.into();
    app.settings.preview.scene.light = Light {
        azimuth: 80.0,
        elevation: 10.0,
    };
    app.settings.preview.mesh.orbit = Orbit {
        azimuth: 0.0,
        elevation: 0.0,
    };
    let mut h = harness(app);
    h.state_mut().load_mesh(&icosphere_2(dir.path())).unwrap();
    h.run();
    assert!(
        h.state()
            .preview_key()
            .mesh
            .unwrap()
            .view
            .geometry_offset
            .is_none()
    );
    let plain = mesh_pixels(&h);
    h.get_by_role_and_label(Role::CheckBox, "Geometry offset")
        .click_accesskit();
    h.run();
    let view = h.state().preview_key().mesh.unwrap().view;
    assert_eq!(view.geometry_offset, Some(0.1), "Cycles' default cutoff");
    let offset = mesh_pixels(&h);
    // The offset lets light through where the facets shadowed the smooth surface, and only
    // there: pixels brighten, none darkens.
    let brighter = plain.iter().zip(&offset).filter(|(a, b)| b > a).count();
    assert!(brighter > 20, "{brighter} channels brighter");
    assert!(plain.iter().zip(&offset).all(|(a, b)| b >= a));
    // The cutoff's slider works while it is on.
    assert_eq!(
        h.query_all_by_role_and_label(Role::Slider, "offset cutoff")
            .count(),
        1
    );
}

#[test]
fn hovering_a_mesh_pixel_marks_its_point_and_the_views_are_linked() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = with_mesh(64, &icosphere_2(dir.path()));
    let c = preview_centre(&h);
    h.hover_at(c);
    h.run();
    let point = h.state().sphere_marker.expect("a point under the pointer");
    assert!(
        (0.0..=std::f32::consts::FRAC_PI_2).contains(&point.x),
        "{point:?}"
    );
    assert!(h.query_all_by_label_contains("G(ng, ns, wi)").count() >= 1);
    // The centre faces the camera and the light comes from the right: its shadow ray is clear.
    assert!(h.query_all_by_label_contains("reaches the light").count() >= 1);
    // Off the mesh, no point.
    h.hover_at(c + egui::vec2(-128.0, -128.0));
    h.run();
    assert!(h.state().sphere_marker.is_none());
    // The changed pixels and the density are of the mesh.
    settle(&mut h);
    let app = h.state();
    let key = app.analysis.key().expect("analysed");
    assert_eq!(key.preview, app.preview_key());
    assert!(key.preview.mesh.is_some() && key.close_ups.is_empty());
    let rows = app.analysis.changes();
    assert_eq!(rows.len(), app.preview_key().techniques.len());
    let lit = rows[0].1.lit;
    assert!(lit > 200, "{lit} lit pixels");
    let density = app.analysis.density().expect("a density");
    assert_eq!(
        density.total as usize, lit,
        "the density counts the lit pixels"
    );
    let dw: TechniqueRef = Technique::DreamWorks.into();
    let (_, dw) = rows
        .iter()
        .find(|(id, _)| app.settings.resolve(*id) == dw)
        .expect("a dreamworks row");
    assert_eq!(dw.outside_band, Some(0));
    assert!(app.previews.shown_spp > 1, "refined in the background");
    assert!(h.query_all_by_label_contains("of lit pixels").count() >= 1);
    assert!(
        h.query_all_by_label_contains("Close-ups are drawn on the sphere only")
            .count()
            >= 1
    );
}

#[test]
fn the_saved_mesh_is_read_again_at_start() {
    let dir = tempfile::tempdir().unwrap();
    let path = icosphere_2(dir.path());
    let mut settings = Settings::default();
    settings.preview.mesh.shown = true;
    settings.preview.mesh.path = Some(path.clone());
    settings.preview.mesh.offset = true;
    let json = settings.to_json();
    let mut app = ExplorerApp::from_saved(Some(&json));
    app.settings.preview.scene.size = 64;
    let mut h = harness(app);
    read_meshes(&mut h);
    let app = h.state();
    assert!(app.meshes.loaded().is_some() && app.previews.shows_mesh());
    assert_eq!(
        app.preview_key().mesh.unwrap().view.geometry_offset,
        Some(0.1)
    );
    // A mesh gone by the next start falls back to the sphere, with a note.
    let mut gone = settings.clone();
    gone.preview.mesh.path = Some(dir.path().join("gone.obj"));
    let mut app = ExplorerApp::from_saved(Some(&gone.to_json()));
    app.settings.preview.scene.size = 64;
    let mut h = harness(app);
    read_meshes(&mut h);
    let app = h.state();
    assert!(!app.settings.preview.mesh.shown && app.settings.preview.mesh.path.is_none());
    assert!(
        app.meshes
            .note
            .as_deref()
            .unwrap()
            .contains("showing the sphere")
    );
    assert!(!app.previews.shows_mesh());
}

/// Picks `entry` in the preview's surface menu (opening it unless it is open).
fn pick_surface(h: &mut Harness<'_, ExplorerApp>, entry: &str) {
    let item = |h: &Harness<'_, ExplorerApp>| {
        h.query_all_by_label(entry)
            .any(|n| n.accesskit_node().role() == Role::Button)
    };
    if !item(h) {
        h.get_by_role_and_label(Role::ComboBox, "Surface")
            .click_accesskit();
        h.run();
    }
    h.query_all_by_label(entry)
        .find(|n| n.accesskit_node().role() == Role::Button)
        .expect("the menu's entry")
        .click_accesskit();
    h.run();
}

#[test]
fn the_surface_menu_offers_the_mesh_and_waits_for_one() {
    let mut h = harness(small_app(64));
    pick_surface(&mut h, "Mesh");
    let app = h.state();
    assert!(app.settings.preview.mesh.shown && app.mesh_waiting());
    assert!(!app.previews.shows_mesh());
    // Where the image goes, the placeholder says what to do.
    let placeholder = h.output().shapes.iter().any(|c| match &c.shape {
        egui::Shape::Text(t) => t.galley.text().starts_with("No mesh yet"),
        _ => false,
    });
    assert!(placeholder, "no placeholder");
    assert_eq!(
        h.query_all_by_role_and_label(Role::Button, "Open mesh…")
            .count(),
        1
    );
    // A mesh dropped or opened then shows at once.
    let dir = tempfile::tempdir().unwrap();
    h.state_mut().load_mesh(&icosphere_2(dir.path())).unwrap();
    h.run();
    assert!(h.state().previews.shows_mesh() && !h.state().mesh_waiting());
    // Choosing a sphere surface goes back to the sphere.
    pick_surface(&mut h, "Low-poly");
    let app = h.state();
    assert!(!app.settings.preview.mesh.shown && !app.previews.shows_mesh());
    assert_eq!(
        app.settings.preview.scene.surface.kind,
        terminator_core::SurfaceKind::LowPoly
    );
}

#[test]
fn the_example_meshes_load_and_render() {
    let assets = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets");
    let mut h = harness(small_app(64));
    let background = srgb::encode_u8(BACKGROUND);
    for name in ["icosphere-2.obj", "box-on-plane.obj", "rivets-sphere.glb"] {
        let path = assets.join(name);
        if !path.is_file() {
            continue;
        }
        h.state_mut().load_mesh(&path).unwrap();
        h.run();
        let on_mesh = mesh_pixels(&h)
            .chunks(3)
            .filter(|p| p[0] != background)
            .count();
        assert!(
            on_mesh > 64 * 64 / 8,
            "{name}: {on_mesh} pixels show the mesh"
        );
        let caption = h.state().meshes.loaded().unwrap().caption();
        assert!(
            h.query_all_by_label_contains(&caption).count() >= 1,
            "{caption}"
        );
    }
}

#[test]
fn the_export_dialog_writes_the_mesh_the_preview_shows() {
    use terminator_explorer::app::export_dialog::ExportTarget;
    let dir = tempfile::tempdir().unwrap();
    let mut h = with_mesh(64, &icosphere_2(dir.path()));
    let (row, one) = (dir.path().join("row.png"), dir.path().join("one.exr"));
    let app = h.state_mut();
    app.settings.preview.mesh.offset = true;
    for (target, path) in [
        (ExportTarget::SphereRow, &row),
        (ExportTarget::Sphere, &one),
    ] {
        app.settings.export_path = path.display().to_string();
        app.export.target = target;
        let asset = app.meshes.asset();
        app.export.export(&app.settings, asset.as_deref());
        let said = app.export.status.clone().unwrap().unwrap();
        assert!(
            said.contains("Exported the mesh") && said.contains("icosphere-2.obj"),
            "{said}"
        );
    }
    let text = String::from_utf8_lossy(&std::fs::read(&row).unwrap()).into_owned();
    assert!(
        text.contains("icosphere-2.obj: 320 triangles"),
        "the PNG names the mesh"
    );
    assert!(
        text.contains("geometry offset, cutoff=0.1"),
        "and its shadow rays"
    );
    let exr = String::from_utf8_lossy(&std::fs::read(&one).unwrap()).into_owned();
    assert!(exr.contains("visibility") && exr.contains("Technique: dreamworks"));
}

/// The mesh panel says "as Blender 4.5 LTS's Cycles renders it" (or Mitsuba's) only under the
/// profiles the parity suite checks, and under the others that no render is checked.
#[test]
fn the_mesh_panel_claims_a_renderer_s_render_only_where_it_is_checked() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = with_mesh(48, &icosphere_2(dir.path()));
    let claim = "as Blender 4.5 LTS's Cycles renders it";
    assert_eq!(h.query_all_by_label_contains(claim).count(), 0);
    assert_eq!(
        h.query_all_by_label_contains("no renderer's render is checked")
            .count(),
        1
    );
    h.state_mut().settings.params.renderer = terminator_core::renderer::Renderer::Cycles;
    h.run();
    assert_eq!(h.query_all_by_label_contains(claim).count(), 1);
    assert_eq!(
        h.query_all_by_label_contains("no renderer's render is checked")
            .count(),
        0
    );
    // Mitsuba's render is checked without the geometry offset, which Mitsuba has not.
    let mitsuba = "as Mitsuba 3.9 renders it";
    h.state_mut().settings.params.renderer = terminator_core::renderer::Renderer::Mitsuba;
    h.run();
    assert_eq!(h.query_all_by_label_contains(mitsuba).count(), 1);
    h.state_mut().settings.preview.mesh.offset = true;
    h.run();
    assert_eq!(h.query_all_by_label_contains(mitsuba).count(), 0);
    assert_eq!(
        h.query_all_by_label_contains("geometry offset, which Mitsuba has not")
            .count(),
        1
    );
}

#[test]
fn a_scene_file_opens_through_its_own_camera_and_light_and_a_drag_goes_back_to_the_users() {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/rivets-scene.glb");
    let mut h = with_mesh(64, &scene);
    {
        let m = &h.state().settings.preview.mesh;
        assert!(m.file_camera && m.file_light, "a staged file opens staged");
    }
    for label in [
        "Through the file's camera 'Camera'",
        "Lit by the file's light 'Sun'",
        "camera 'Camera' (perspective, yfov 30°); directional light 'Sun'",
    ] {
        assert!(
            h.query_all_by_label_contains(label).count() >= 1,
            "the panel says {label}"
        );
    }
    // What the core's scene render draws: the file's light in its camera's space, kept in the
    // preview's own light so that its controls show it.
    let app = h.state();
    let asset = app.meshes.asset().expect("loaded");
    let mut want = app.settings.preview.scene();
    let mut view = terminator_core::mesh::render::MeshView::default();
    terminator_core::mesh::staging::stage_scene(
        &asset,
        &scene,
        &mut want,
        &mut view,
        terminator_core::mesh::staging::Keep::default(),
    )
    .expect("the example stages");
    assert_eq!(app.settings.preview.scene.light, want.light);
    let key = app.preview_key();
    assert_eq!(key.mesh.as_ref().expect("mesh").view.tint, view.tint);
    // Terracotta under a warm sun: red over green over blue where lit.
    let staged = mesh_pixels(&h);
    let lit: Vec<&[u8]> = staged.chunks(3).filter(|p| p[0] > 120).collect();
    assert!(lit.len() > 100, "{} lit pixels", lit.len());
    assert!(lit.iter().all(|p| p[0] > p[1] && p[1] > p[2]), "warm");
    // Orbiting goes back to the orbit camera; moving the light, to the user's own light,
    // from where the file's was.
    let c = preview_centre(&h);
    drag(&mut h, c, egui::vec2(30.0, 0.0));
    let m = &h.state().settings.preview.mesh;
    assert!(!m.file_camera && m.file_light, "{m:?}");
    let apart = mean_difference(&mesh_pixels(&h), &staged);
    assert!(apart > 5.0, "another view: {apart}");
    let light = h.state().settings.preview.scene.light;
    h.event(egui::Event::ModifiersChanged(egui::Modifiers::SHIFT));
    drag(&mut h, c, egui::vec2(-20.0, 0.0));
    h.event(egui::Event::ModifiersChanged(egui::Modifiers::NONE));
    let p = &h.state().settings.preview;
    assert!(!p.mesh.file_light);
    let moved = p.scene.light.azimuth - light.azimuth;
    assert!(
        (moved + 10.0).abs() < 3.0,
        "the light moved on from the file's: {light:?} -> {:?}",
        p.scene.light
    );
    // Ticking the camera back brings the file's view back (the cached hits of the orbit at
    // the same angles are not the file camera's).
    h.state_mut().settings.preview.mesh.file_camera = true;
    h.state_mut().settings.preview.mesh.file_light = true;
    h.run();
    let back = mean_difference(&mesh_pixels(&h), &staged);
    assert!(back < 1.0, "the file's view again: {back}");
}

/// The mean absolute difference of two images' bytes.
fn mean_difference(a: &[u8], b: &[u8]) -> f64 {
    assert_eq!(a.len(), b.len(), "the same size");
    let sum: u64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| u64::from(x.abs_diff(*y)))
        .sum();
    sum as f64 / a.len() as f64
}
