//! A glTF file's stage — its cameras, lights and base colour — read, checked and drawn: the
//! file's camera placed where the orbit camera would be renders the orbit's picture, an
//! orthographic camera frames what its magnification says, and bad stages are refused with
//! one line.

use glam::{Quat, Vec3};
use std::f32::consts::{FRAC_PI_2, PI};
use std::path::Path;
use terminator_core::mesh::camera::{Camera, Projection};
use terminator_core::mesh::channels::render_channels;
use terminator_core::mesh::gltf as gltf_loader;
use terminator_core::mesh::render::{MeshAsset, MeshGeometry, MeshView};
use terminator_core::mesh::shapes::icosphere;
use terminator_core::mesh::stage::{LUMENS_PER_WATT, LightKind, MAX_LIGHTS};
use terminator_core::mesh::staging::{Keep, inside, stage_scene};
use terminator_core::mesh::{Mesh, Orbit};
use terminator_core::shading::preview::{BACKGROUND, no_progress};
use terminator_core::shading::srgb;
use terminator_core::{Light, Params, Scene, Technique, TechniqueRef};

/// A GLB of `mesh` (positions, normals, u32 indices) with `stage_json` spliced into the
/// document: extra nodes (from index 1; node 0 is the mesh), "cameras", "extensions", … and
/// `material` as the primitive's material JSON.
fn glb(mesh: &Mesh, extra_nodes: &[String], rest: &str, material: &str) -> Vec<u8> {
    glb_with_image(mesh, extra_nodes, rest, material, None)
}

/// [`glb`] with the mesh's texture coordinates (`TEXCOORD_0`, where it has them) and `image`'s
/// bytes in the last buffer view (number 3, or 4 after the coordinates), for `rest` to name.
fn glb_with_image(
    mesh: &Mesh,
    extra_nodes: &[String],
    rest: &str,
    material: &str,
    image: Option<&[u8]>,
) -> Vec<u8> {
    let mut bin: Vec<u8> = Vec::new();
    let mut view = |bytes: Vec<u8>| {
        let offset = bin.len();
        bin.extend_from_slice(&bytes);
        format!(
            r#"{{"buffer":0,"byteOffset":{offset},"byteLength":{}}}"#,
            bytes.len()
        )
    };
    fn floats(v: &[Vec3]) -> Vec<u8> {
        v.iter()
            .flat_map(|p| p.to_array())
            .flat_map(f32::to_le_bytes)
            .collect()
    }
    let (lo, hi) = mesh.bounds();
    let mut views = vec![
        view(floats(&mesh.positions)),
        view(floats(&mesh.normals)),
        view(
            mesh.triangles
                .iter()
                .flatten()
                .flat_map(|i| i.to_le_bytes())
                .collect(),
        ),
    ];
    let n = mesh.positions.len();
    let (mut uv_attribute, mut uv_accessor) = (String::new(), String::new());
    if !mesh.uvs.is_empty() {
        let bytes = mesh
            .uvs
            .iter()
            .flat_map(|t| t.to_array())
            .flat_map(f32::to_le_bytes);
        views.push(view(bytes.collect()));
        uv_attribute = r#","TEXCOORD_0":3"#.into();
        uv_accessor =
            format!(r#",{{"bufferView":3,"componentType":5126,"count":{n},"type":"VEC2"}}"#);
    }
    if let Some(image) = image {
        // Each view 4-byte aligned, as GLB wants.
        let mut bytes = image.to_vec();
        bytes.resize(image.len().div_ceil(4) * 4, 0);
        let v = view(bytes);
        views.push(v.replace(
            &format!(r#""byteLength":{}"#, image.len().div_ceil(4) * 4),
            &format!(r#""byteLength":{}"#, image.len()),
        ));
    }
    let nodes: Vec<String> = std::iter::once(r#"{"mesh":0}"#.to_owned())
        .chain(extra_nodes.iter().cloned())
        .collect();
    let scene_nodes: Vec<String> = (0..nodes.len()).map(|i| i.to_string()).collect();
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[{}]}}],"nodes":[{}],
        "meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1{uv_attribute}}},"indices":2,"material":0}}]}}],
        "materials":[{material}],
        "accessors":[{{"bufferView":0,"componentType":5126,"count":{n},"type":"VEC3","min":[{},{},{}],"max":[{},{},{}]}},
          {{"bufferView":1,"componentType":5126,"count":{n},"type":"VEC3"}},
          {{"bufferView":2,"componentType":5125,"count":{},"type":"SCALAR"}}{uv_accessor}],
        "bufferViews":[{}],"buffers":[{{"byteLength":{}}}]{rest}}}"#,
        scene_nodes.join(","),
        nodes.join(","),
        lo.x,
        lo.y,
        lo.z,
        hi.x,
        hi.y,
        hi.z,
        mesh.triangles.len() * 3,
        views.join(","),
        bin.len()
    );
    crate::mesh_load::glb_bytes(json.as_bytes(), &bin)
}

/// A node JSON at `camera`'s eye with its basis: glTF's column-major matrix.
fn node_at(camera: &Camera, what: &str) -> String {
    let c = |v: Vec3| format!("{},{},{}", v.x, v.y, v.z);
    format!(
        r#"{{{what},"matrix":[{},0,{},0,{},0,{},1]}}"#,
        c(camera.right),
        c(camera.up),
        c(camera.back),
        c(camera.eye)
    )
}

/// A directional light's JSON list.
fn lights(list: &[&str]) -> String {
    format!(
        r#","extensionsUsed":["KHR_lights_punctual"],"extensions":{{"KHR_lights_punctual":{{"lights":[{}]}}}}"#,
        list.join(",")
    )
}

/// A node whose +z is `wi`, carrying light `k`.
fn light_node(wi: Vec3, k: usize) -> String {
    let q = Quat::from_rotation_arc(Vec3::Z, wi.normalize());
    format!(
        r#"{{"rotation":[{},{},{},{}],"extensions":{{"KHR_lights_punctual":{{"light":{k}}}}}}}"#,
        q.x, q.y, q.z, q.w
    )
}

const GREY: &str = r#"{"pbrMetallicRoughness":{"baseColorFactor":[0.8,0.8,0.8,1]}}"#;

fn load(bytes: &[u8], name: &str) -> terminator_core::Result<MeshAsset> {
    gltf_loader::from_bytes(bytes, Path::new(name), None).map(MeshAsset::new)
}

#[test]
fn cameras_lights_and_the_base_colour_are_read_from_their_nodes() {
    let sphere = icosphere(1);
    let rest = format!(
        r#","cameras":[{{"name":"Main","type":"perspective","perspective":{{"yfov":0.5,"znear":0.1}}}},
        {{"type":"orthographic","orthographic":{{"xmag":1.5,"ymag":2.5,"znear":0,"zfar":10}}}}]{}"#,
        lights(&[
            r#"{"type":"directional","name":"Key","color":[1,0.5,0.25],"intensity":683}"#,
            r#"{"type":"point","intensity":3}"#,
        ])
    );
    // The camera node turned 90° about +y at (5, 0, 0) looks down −x at the sphere.
    let q = Quat::from_rotation_y(FRAC_PI_2);
    let nodes = [
        format!(
            r#"{{"camera":0,"translation":[5,0,0],"rotation":[{},{},{},{}]}}"#,
            q.x, q.y, q.z, q.w
        ),
        r#"{"camera":1,"translation":[0,0,4]}"#.to_owned(),
        light_node(Vec3::new(1.0, 1.0, 0.0), 0),
        light_node(Vec3::Y, 1),
    ];
    let material = r#"{"pbrMetallicRoughness":{"baseColorFactor":[0.2,0.4,0.6,1]}}"#;
    let asset = load(&glb(&sphere, &nodes, &rest, material), "staged.glb").unwrap();
    let stage = &asset.mesh.stage;
    assert_eq!(stage.cameras.len(), 2);
    let main = stage.camera().unwrap();
    assert_eq!((main.name.as_str(), main.znear), ("Main", 0.1));
    assert!((main.camera.eye - Vec3::new(5.0, 0.0, 0.0)).length() < 1e-6);
    assert!(
        (main.camera.back - Vec3::X).length() < 1e-6,
        "{}",
        main.camera.back
    );
    let Projection::Perspective { tan_half } = main.camera.projection else {
        panic!("perspective")
    };
    assert!((tan_half - 0.25f32.tan()).abs() < 1e-7);
    let ortho = &stage.cameras[1];
    assert_eq!(ortho.name, "camera 1");
    // Blender's importer: 2 · max(xmag, ymag) across.
    assert_eq!(
        ortho.camera.projection,
        Projection::Orthographic { half: 2.5 }
    );
    assert_eq!(stage.lights.len(), 2);
    let key = &stage.lights[0];
    assert_eq!(
        (key.name.as_str(), key.kind),
        ("Key", LightKind::Directional)
    );
    assert!((key.wi - Vec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-6);
    assert_eq!(key.colour, Vec3::new(1.0, 0.5, 0.25));
    assert!((key.irradiance() - 683.0 / LUMENS_PER_WATT).abs() < 1e-6);
    assert_eq!(stage.lights[1].kind, LightKind::Point);
    assert_eq!(stage.base_colour, Vec3::new(0.2, 0.4, 0.6));
    assert!(stage.notes.is_empty(), "{:?}", stage.notes);
    // An OBJ, and a glTF without any of it, stage nothing.
    let plain = load(&glb(&sphere, &[], "", "{}"), "plain.glb").unwrap();
    assert!(plain.mesh.stage.cameras.is_empty() && plain.mesh.stage.lights.is_empty());
    assert_eq!(plain.mesh.stage.base_colour, Vec3::ONE);
}

#[test]
fn the_files_camera_where_the_orbit_would_be_renders_the_orbits_picture() {
    let sphere = icosphere(2);
    let orbit_view = MeshView::default();
    let asset = MeshAsset::new(sphere.clone());
    let orbit_camera = orbit_view.camera(&asset);
    let light = Light::default();
    let wi = orbit_camera.to_world(light.direction());
    // The same camera (30° of yfov) and light, and a sun of 683 π lux: π W/m², the tool's own.
    let rest = format!(
        r#","cameras":[{{"type":"perspective","perspective":{{"yfov":{},"znear":0.001}}}}]{}"#,
        30f32.to_radians(),
        lights(&[&format!(
            r#"{{"type":"directional","intensity":{}}}"#,
            LUMENS_PER_WATT * PI
        )])
    );
    let nodes = [node_at(&orbit_camera, r#""camera":0"#), light_node(wi, 0)];
    let material = r#"{"pbrMetallicRoughness":{"baseColorFactor":[0.8,0.8,0.8,1]}}"#;
    let staged_asset = load(&glb(&sphere, &nodes, &rest, material), "same.glb").unwrap();
    let mut scene = Scene {
        size: 64,
        spp: 4,
        light: Light {
            azimuth: -30.0,
            elevation: 50.0,
        },
        ..Scene::default()
    };
    let mut view = MeshView::default();
    let staged = stage_scene(
        &staged_asset,
        Path::new("same.glb"),
        &mut scene,
        &mut view,
        Keep::default(),
    )
    .unwrap();
    assert!(view.file_camera);
    assert!(
        staged.camera.as_deref().unwrap().contains("yfov 30°"),
        "{staged:?}"
    );
    assert!(
        staged.light.as_deref().unwrap().contains("3.142 W/m²"),
        "{staged:?}"
    );
    assert!(
        (scene.light.direction() - light.direction()).length() < 1e-5,
        "the file's light in the file camera's space: {:?}",
        scene.light
    );
    for (a, b) in view.tint.iter().zip([0.8f32; 3]) {
        assert!((a - b).abs() < 1e-5, "{:?}", view.tint);
    }
    let t = TechniqueRef::from(Technique::Harsh);
    let params = Params::default();
    let want = render_channels(
        &asset,
        &t,
        &params,
        &Scene {
            size: 64,
            spp: 4,
            ..Scene::default()
        },
        &orbit_view,
        &no_progress,
    );
    let got = render_channels(&staged_asset, &t, &params, &scene, &view, &no_progress);
    let (want, got) = (
        want.channels.into_exr_planes(),
        got.channels.into_tinted_exr_planes(view.tint),
    );
    let mut lit = 0;
    for ((name, w), (_, g)) in want.iter().zip(&got).take(4) {
        for (a, b) in w.iter().zip(g) {
            assert!((a - b).abs() < 2e-3, "{name}: {a} vs {b}");
            lit += usize::from(*a > 0.1);
        }
    }
    assert!(lit > 1000, "the sphere is lit in view: {lit}");
}

#[test]
fn an_orthographic_camera_frames_its_magnification_and_rays_are_parallel() {
    let sphere = icosphere(3);
    // xmag 2 across a unit sphere: its silhouette spans half the image's width.
    let rest = r#","cameras":[{"type":"orthographic","orthographic":{"xmag":2,"ymag":1,"znear":0,"zfar":100}}]"#;
    let nodes = [r#"{"camera":0,"translation":[0,0,10]}"#.to_owned()];
    let asset = load(&glb(&sphere, &nodes, rest, GREY), "ortho.glb").unwrap();
    let mut scene = Scene {
        size: 128,
        spp: 1,
        light: Light {
            azimuth: 0.0,
            elevation: 0.0,
        },
        ..Scene::default()
    };
    let mut view = MeshView::default();
    stage_scene(
        &asset,
        Path::new("ortho.glb"),
        &mut scene,
        &mut view,
        Keep::default(),
    )
    .unwrap();
    let geometry = MeshGeometry::build(&asset, &view, &scene, Params::default().renderer);
    let row = 64u32;
    let covered: Vec<u32> = (0..128)
        .filter(|&px| geometry.sample_at(px, row).is_some())
        .collect();
    let width = covered.len() as f32;
    assert!((width - 64.0).abs() <= 2.0, "silhouette {width} px of 128");
    // Parallel rays along −z: every hit's view direction is +z.
    for &px in &covered {
        let s = geometry.sample_at(px, row).unwrap();
        assert!((s.wo - Vec3::Z).length() < 1e-6, "{}", s.wo);
    }
}

#[test]
fn the_near_plane_hides_what_lies_nearer() {
    let sphere = icosphere(2);
    // The camera on +z at 4 looks at the unit sphere; a near plane at 4.5 lies past it all.
    let asset_with = |znear: f32| {
        let rest = format!(
            r#","cameras":[{{"type":"perspective","perspective":{{"yfov":0.8,"znear":{znear}}}}}]"#
        );
        let nodes = [r#"{"camera":0,"translation":[0,0,4]}"#.to_owned()];
        load(&glb(&sphere, &nodes, &rest, GREY), "near.glb").unwrap()
    };
    let hits = |znear: f32| {
        let asset = asset_with(znear);
        let mut scene = Scene {
            size: 32,
            ..Scene::default()
        };
        let mut view = MeshView::default();
        let keep = Keep {
            light: true,
            ..Keep::default()
        };
        stage_scene(&asset, Path::new("near.glb"), &mut scene, &mut view, keep).unwrap();
        let g = MeshGeometry::build(&asset, &view, &scene, Params::default().renderer);
        let seen: Vec<_> = g.samples.iter().filter(|s| s.hit()).map(|s| s.p).collect();
        seen
    };
    let all = hits(0.01);
    assert!(
        all.len() > 200 && all.iter().all(|p| p.z > 0.0),
        "the near side"
    );
    // At 4: the near side cut off, the far (inner) side seen through it.
    let cut = hits(4.0);
    assert!(
        !cut.is_empty() && cut.iter().all(|p| p.z < 0.05),
        "the far side only"
    );
    assert!(hits(5.5).is_empty(), "everything nearer than the plane");
}

#[test]
fn a_white_tint_draws_the_grey_radiance_to_the_byte_and_a_colour_tints_the_surface_only() {
    let asset = MeshAsset::new(icosphere(2));
    let scene = Scene {
        size: 48,
        spp: 4,
        ..Scene::default()
    };
    let t = TechniqueRef::from(Technique::Chiang);
    let params = Params::default();
    let view = MeshView::default();
    let g = MeshGeometry::build(&asset, &view, &scene, params.renderer);
    let shadows = g.shadows(&asset, &scene, &view);
    let grey: Vec<u8> = g
        .shade(&asset, &t, &params, &scene, &shadows)
        .iter()
        .flat_map(|&l| [srgb::encode_u8(l); 3])
        .collect();
    assert_eq!(
        g.render(&asset, &t, &params, &scene, &shadows).into_raw(),
        grey
    );
    let tinted = MeshGeometry {
        view: MeshView {
            tint: [1.0, 0.5, 0.0],
            ..view
        },
        ..g
    };
    let image = tinted.render(&asset, &t, &params, &scene, &shadows);
    let bg = srgb::encode_u8(BACKGROUND);
    let (mut surface, mut background) = (0, 0);
    for (px, grey) in image.pixels().zip(grey.chunks(3)) {
        if grey[0] == bg && px.0 == [bg; 3] {
            background += 1;
        } else if grey[0] > 60 {
            surface += 1;
            assert_eq!(px.0[0], grey[0]);
            assert!(
                px.0[1] < px.0[0] && px.0[2] <= bg.max(px.0[1]),
                "{:?}",
                px.0
            );
        }
    }
    assert!(surface > 100 && background > 100, "{surface} {background}");
}

#[test]
fn bad_stages_are_refused_in_one_line_naming_the_value() {
    let sphere = icosphere(1);
    let error = |nodes: &[String], rest: &str| -> String {
        let bytes = glb(&sphere, nodes, rest, GREY);
        let e = match load(&bytes, "bad.glb") {
            Err(e) => e,
            Ok(asset) => {
                let (mut scene, mut view) = (Scene::default(), MeshView::default());
                stage_scene(
                    &asset,
                    Path::new("bad.glb"),
                    &mut scene,
                    &mut view,
                    Keep::default(),
                )
                .expect_err("a bad stage")
            }
        };
        let text = e.to_string();
        assert!(text.contains("bad.glb") && !text.contains('\n'), "{text}");
        assert!(!e.is_usage(), "a bad file is an I/O error: {text}");
        text
    };
    let at = |z: f32| vec![format!(r#"{{"camera":0,"translation":[0,0,{z}]}}"#)];
    let camera = |projection: &str| format!(r#","cameras":[{projection}]"#);
    for (projection, says) in [
        (
            r#"{"type":"perspective","perspective":{"yfov":0,"znear":0.1}}"#,
            "yfov 0",
        ),
        (
            r#"{"type":"perspective","perspective":{"yfov":3.5,"znear":0.1}}"#,
            "yfov 3.5",
        ),
        (
            r#"{"type":"perspective","perspective":{"yfov":1,"znear":-1}}"#,
            "znear -1",
        ),
        (
            r#"{"type":"orthographic","orthographic":{"xmag":0,"ymag":-2,"znear":0,"zfar":1}}"#,
            "xmag 0 and ymag -2",
        ),
    ] {
        let text = error(&at(5.0), &camera(projection));
        assert!(text.contains(says), "{text}");
    }
    // A camera inside the closed sphere.
    let inside_camera = camera(r#"{"type":"perspective","perspective":{"yfov":1,"znear":0.01}}"#);
    let text = error(&at(0.2), &inside_camera);
    assert!(text.contains("inside the mesh"), "{text}");
    // Lights: zero intensity, a point light, 10 000 lights.
    let one = |light: &str| lights(&[light]);
    let node = [light_node(Vec3::Y, 0)];
    let text = error(&node, &one(r#"{"type":"directional","intensity":0}"#));
    assert!(text.contains("intensity 0"), "{text}");
    let text = error(
        &node,
        &one(r#"{"type":"spot","name":"lamp","spot":{"innerConeAngle":0.6,"outerConeAngle":0.5}}"#),
    );
    assert!(text.contains("'lamp' has cone angles"), "{text}");
    let many: Vec<&str> = vec![r#"{"type":"directional"}"#; 10_000];
    let text = error(&node, &lights(&many));
    assert!(
        text.contains("10000 lights") && text.contains(&MAX_LIGHTS.to_string()),
        "{text}"
    );
    let text = error(&node, &one(r#"{"type":"area"}"#));
    assert!(text.contains("type"), "{text}");
}

#[test]
fn inside_tells_the_inside_of_a_closed_mesh_from_outside() {
    let asset = MeshAsset::new(icosphere(2));
    assert!(inside(&asset, Vec3::ZERO));
    assert!(inside(&asset, Vec3::new(0.5, -0.3, 0.2)));
    for p in [
        Vec3::new(0.0, 0.0, 3.0),
        Vec3::new(-2.0, 1.0, 0.0),
        Vec3::splat(10.0),
    ] {
        assert!(!inside(&asset, p), "{p}");
    }
    // The user's orbit: its eye is outside.
    let eye = MeshView {
        orbit: Orbit::default(),
        ..MeshView::default()
    }
    .camera(&asset)
    .eye;
    assert!(!inside(&asset, eye));
}

#[test]
fn more_lights_than_one_leave_a_note_and_the_first_is_drawn() {
    let sphere = icosphere(1);
    let rest = lights(&[
        r#"{"type":"directional","name":"key","intensity":2000}"#,
        r#"{"type":"directional","name":"fill","intensity":500}"#,
    ]);
    let nodes = [light_node(Vec3::X, 0), light_node(Vec3::Y, 1)];
    let asset = load(&glb(&sphere, &nodes, &rest, GREY), "two.glb").unwrap();
    let (mut scene, mut view) = (Scene::default(), MeshView::default());
    let staged = stage_scene(
        &asset,
        Path::new("two.glb"),
        &mut scene,
        &mut view,
        Keep::default(),
    )
    .unwrap();
    assert!(!view.file_camera, "no camera in the file: the orbit");
    assert!(staged.light.as_deref().unwrap().contains("'key'"));
    assert!(
        staged.notes.iter().any(|n| n.contains("'fill'")),
        "{:?}",
        staged.notes
    );
    // The light's direction is the file's, in the orbit camera's space.
    let camera = view.camera(&asset);
    let wi = camera.to_world(scene.light.direction());
    assert!((wi - Vec3::X).length() < 1e-5, "{wi}");
    // Kept: the caller's own light, and no tint but the base colour.
    let (mut kept_scene, mut kept_view) = (Scene::default(), MeshView::default());
    let keep = Keep {
        light: true,
        camera: true,
    };
    let staged = stage_scene(
        &asset,
        Path::new("two.glb"),
        &mut kept_scene,
        &mut kept_view,
        keep,
    )
    .unwrap();
    assert_eq!(staged.light, None);
    assert_eq!(kept_scene.light, Scene::default().light);
    assert_eq!(kept_view.tint, [0.8; 3]);
}

#[test]
fn a_point_light_far_away_renders_the_sun_it_tends_to() {
    // A point light 1000 radii off along ωi, its candela scaled by d² so that it gives the
    // sun's irradiance: every channel as the sun's within the change of ωi across the sphere
    // (1e-3 rad) and of the distance (±0.1 %).
    let sphere = icosphere(2);
    let wi = Vec3::new(0.8, 0.3, 0.52).normalize();
    let d = 1000.0f32;
    let sun_lux = LUMENS_PER_WATT * PI;
    let sun = lights(&[&format!(
        r#"{{"type":"directional","intensity":{sun_lux}}}"#
    )]);
    let point = lights(&[&format!(
        r#"{{"type":"point","intensity":{}}}"#,
        sun_lux * d * d
    )]);
    let point_node = format!(
        r#"{{"translation":[{},{},{}],"extensions":{{"KHR_lights_punctual":{{"light":0}}}}}}"#,
        wi.x * d,
        wi.y * d,
        wi.z * d
    );
    let render = |rest: &str, node: String| {
        let asset = load(&glb(&sphere, &[node], rest, GREY), "lamp.glb").unwrap();
        let mut scene = Scene {
            size: 48,
            spp: 4,
            ..Scene::default()
        };
        let mut view = MeshView {
            geometry_offset: Some(0.1),
            ..MeshView::default()
        };
        let staged = stage_scene(
            &asset,
            Path::new("lamp.glb"),
            &mut scene,
            &mut view,
            Keep::default(),
        )
        .unwrap();
        let t = TechniqueRef::from(Technique::DreamWorks);
        let c = render_channels(&asset, &t, &Params::default(), &scene, &view, &no_progress);
        (
            staged,
            c.channels.into_tinted_exr_planes(view.tint),
            c.visibility,
        )
    };
    let (s_sun, sun_planes, sun_vis) = render(&sun, light_node(wi, 0));
    let (s_point, point_planes, point_vis) = render(&point, point_node);
    assert!(s_sun.light.unwrap().starts_with("directional"));
    assert!(s_point.light.unwrap().starts_with("point light"));
    let mut lit = 0;
    for ((name, a), (_, b)) in sun_planes.iter().zip(&point_planes).take(4) {
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() < 4e-3, "{name}: {x} vs {y}");
            lit += usize::from(*x > 0.2);
        }
    }
    assert!(lit > 500, "{lit}");
    let shadowed = sun_vis
        .iter()
        .zip(&point_vis)
        .filter(|(a, b)| a != b)
        .count();
    assert!(shadowed <= 2, "{shadowed} pixels' shadow rays differ");
}

/// `mesh` with planar texture coordinates: s from x (left to right), t from y (top down).
fn planar_uvs(mut mesh: Mesh) -> Mesh {
    let (lo, hi) = mesh.bounds();
    mesh.uvs = mesh
        .positions
        .iter()
        .map(|p| glam::Vec2::new((p.x - lo.x) / (hi.x - lo.x), (hi.y - p.y) / (hi.y - lo.y)))
        .collect();
    mesh
}

/// A PNG of `pixels` (RGBA bytes), `width` across.
fn png(width: u32, pixels: &[[u8; 4]]) -> Vec<u8> {
    let height = pixels.len() as u32 / width;
    let image = image::RgbaImage::from_raw(width, height, pixels.concat()).expect("pixels");
    let mut out = std::io::Cursor::new(Vec::new());
    image
        .write_to(&mut out, image::ImageFormat::Png)
        .expect("encodes");
    out.into_inner()
}

/// A base colour texture's material and JSON, with `sampler`'s JSON, the image in buffer view
/// `image_view` (see [`glb_with_image`]), and a sun for node 1.
fn textured_rest(sampler: &str, tex_coord: u32, image_view: usize) -> (String, String) {
    let material = format!(
        r#"{{"pbrMetallicRoughness":{{"baseColorFactor":[1,0.5,1,1],"baseColorTexture":{{"index":0,"texCoord":{tex_coord}}}}}}}"#
    );
    let rest = format!(
        r#","samplers":[{sampler}],"images":[{{"bufferView":{image_view},"mimeType":"image/png"}}],"textures":[{{"sampler":0,"source":0}}]{}"#,
        lights(&[r#"{"type":"directional","intensity":2145.7}"#])
    );
    (material, rest)
}

#[test]
fn a_base_colour_texture_colours_each_sample_as_its_texel_says() {
    let mesh = planar_uvs(icosphere(3));
    // The left half of the texture one colour, the right half another, nearest texel.
    let (left, right) = ([200u8, 100, 50, 255], [20u8, 150, 250, 255]);
    let (material, rest) = textured_rest(r#"{"magFilter":9728,"minFilter":9728}"#, 0, 4);
    let sun = light_node(Vec3::new(0.3, 0.4, 1.0), 0);
    let image = png(2, &[left, right]);
    let bytes = glb_with_image(&mesh, &[sun], &rest, &material, Some(&image));
    let asset = load(&bytes, "textured.glb").expect("loads");
    let texture = asset.mesh.base_colour_texture.as_deref().expect("read");
    assert_eq!((texture.width, texture.height), (2, 1));
    let mut scene = Scene {
        size: 64,
        spp: 4,
        ..Scene::default()
    };
    let mut view = MeshView::default();
    let keep = Keep {
        camera: true,
        light: false,
    };
    let staged =
        stage_scene(&asset, Path::new("t.glb"), &mut scene, &mut view, keep).expect("stages");
    assert!(
        staged
            .summary()
            .contains("base colour texture 'textured.glb image 0' (2×1, closest)"),
        "{}",
        staged.summary()
    );
    assert!(view.albedo_texture);
    let t = TechniqueRef::from(Technique::Chiang);
    let params = Params::default();
    let m = render_channels(&asset, &t, &params, &scene, &view, &no_progress);
    let grey = m.channels.radiance.clone();
    let planes = m.into_exr_planes(view.tint);
    let linear = |c: [u8; 4]| {
        c.map(|v| f32::from(v) / 255.0)
            .map(terminator_core::shading::colour_texture::srgb_to_linear)
    };
    let (l, r) = (linear(left), linear(right));
    let (mut on_left, mut on_right) = (0, 0);
    for (i, &g) in grey.iter().enumerate() {
        if g <= 1e-3 {
            continue;
        }
        // Each channel over the grey radiance and the tint: the albedo, a mix of the two
        // texels' (the pixel's samples may straddle the middle).
        let albedo: Vec<f32> = (0..3)
            .map(|c| planes[c].1[i] / (g * view.tint[c]))
            .collect();
        for c in 0..3 {
            let (lo, hi) = (l[c].min(r[c]), l[c].max(r[c]));
            assert!(
                albedo[c] >= lo * (1.0 - 1e-4) && albedo[c] <= hi * (1.0 + 1e-4),
                "pixel {i} channel {c}: {albedo:?}"
            );
        }
        let near = |t: [f32; 4]| (0..3).all(|c| (albedo[c] - t[c]).abs() < 1e-4 * t[c].max(1e-2));
        on_left += usize::from(near(l));
        on_right += usize::from(near(r));
    }
    assert!(on_left > 200 && on_right > 200, "{on_left} {on_right}");
    // The PNG's bytes are the EXR's colours, encoded.
    let g = MeshGeometry::build(&asset, &view, &scene, params.renderer);
    let shadows = g.shadows(&asset, &scene, &view);
    let image = g.render(&asset, &t, &params, &scene, &shadows);
    let alpha = &planes[3].1;
    for (i, px) in image.pixels().enumerate() {
        // Where the pixel is all surface: the EXR is premultiplied, the PNG on the background.
        if grey[i] <= 1e-3 || alpha[i] < 1.0 {
            continue;
        }
        for (plane, &got) in planes.iter().zip(&px.0) {
            let want = srgb::encode_u8(plane.1[i]);
            assert!(
                got.abs_diff(want) <= 1,
                "pixel {i}: {:?} against {want}",
                px.0
            );
        }
    }
    // Without the stage, the texture colours nothing.
    let plain = render_channels(
        &asset,
        &t,
        &params,
        &scene,
        &MeshView::default(),
        &no_progress,
    );
    let planes = plain.into_exr_planes([1.0; 3]);
    assert_eq!(planes[0].1, planes[2].1);
}

#[test]
fn what_keeps_a_base_colour_texture_out_of_the_render_is_noted() {
    let sun = light_node(Vec3::Z, 0);
    let opaque = png(1, &[[90, 90, 90, 255]]);
    let notes = |mesh: &Mesh, tex_coord: u32, image: &[u8]| {
        let view = if mesh.uvs.is_empty() { 3 } else { 4 };
        let (material, rest) = textured_rest("{}", tex_coord, view);
        let bytes = glb_with_image(
            mesh,
            std::slice::from_ref(&sun),
            &rest,
            &material,
            Some(image),
        );
        let asset = load(&bytes, "n.glb").expect("loads: a texture is never an error");
        (
            asset.mesh.base_colour_texture.is_some(),
            asset.mesh.stage.notes.join(" | "),
        )
    };
    let textured = planar_uvs(icosphere(1));
    let (drawn, said) = notes(&textured, 0, &opaque);
    assert!(drawn && said.is_empty(), "{said}");
    let (drawn, said) = notes(&textured, 1, &opaque);
    assert!(!drawn && said.contains("reads TEXCOORD_1"), "{said}");
    let (drawn, said) = notes(&textured, 0, &png(1, &[[90, 90, 90, 128]]));
    assert!(drawn && said.contains("alpha below 1"), "{said}");
    let (drawn, said) = notes(&textured, 0, b"not a png at all");
    assert!(!drawn && said.contains("could not be read"), "{said}");
    let (drawn, said) = notes(&icosphere(1), 0, &opaque);
    assert!(!drawn && said.contains("no texture coordinates"), "{said}");
}
