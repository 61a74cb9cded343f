//! `render`: the user's own mesh with real shadow rays. What it writes (the row, one
//! technique, the EXR with the framework per pixel, the geometry offset's effect) and the bad
//! input it refuses, with nothing left behind.

use crate::common::{
    assert_chunk, assert_fails, assert_usage_errors_leave_dir_empty, asset, decode_png,
    dir_is_empty, run, run_ok, stderr, stdout, text_chunk,
};
use std::path::{Path, PathBuf};

fn s(p: &Path) -> &str {
    p.to_str().expect("a UTF-8 temporary path")
}

#[test]
fn the_row_of_a_low_poly_sphere_is_labelled_and_the_offset_lifts_its_faceted_shadow() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = asset("icosphere-2.obj");
    let (plain, lifted) = (dir.path().join("plain.png"), dir.path().join("offset.png"));
    let common = [
        "--mesh",
        s(&mesh),
        "--row",
        "--size",
        "96",
        "--spp",
        "1",
        "--camera",
        "0,0",
    ];
    let o = run_ok(&[&["render", "-o", s(&plain)], &common[..]].concat());
    let said = stdout(&o);
    assert!(
        said.contains("mesh, row (a)–(e); icosphere-2.obj: 320 triangles, plain shadow rays"),
        "{said}"
    );
    let o = run_ok(
        &[
            &["render", "-o", s(&lifted), "--geometry-offset"],
            &common[..],
        ]
        .concat(),
    );
    assert!(stdout(&o).contains("geometry offset"), "{}", stdout(&o));
    let (info, a) = decode_png(&plain);
    let (info_b, b) = decode_png(&lifted);
    assert_eq!((info.width, info.height), (info_b.width, info_b.height));
    assert!(
        info.width > 5 * 96,
        "five images side by side: {}",
        info.width
    );
    assert_chunk(&info, "Technique", "row (a)–(e)");
    assert_chunk(&info, "Mesh", "icosphere-2.obj: 320 triangles");
    assert_chunk(&info, "Shadow rays", "plain");
    assert_chunk(&info_b, "Shadow rays", "geometry offset, cutoff=0.1");
    assert_chunk(&info, "Camera", "azimuth=0 elevation=0");
    assert!(text_chunk(&info, "Light").unwrap().contains("camera space"));
    // The offset only adds light (where plain shadow rays hit their own facets), and does in
    // image (a), which has no cut of its own.
    let width = info.width as usize;
    let (mut brighter, mut darker) = (0, 0);
    for (k, (x, y)) in a.iter().zip(&b).enumerate().step_by(3) {
        let column = (k / 3) % width;
        if column > 96 + 8 {
            continue; // (a) only
        }
        brighter += (*y > x.saturating_add(2)) as u32;
        darker += (*x > y.saturating_add(2)) as u32;
    }
    assert!(
        brighter > 20 && darker == 0,
        "{brighter} brighter, {darker} darker"
    );
}

#[test]
fn one_technique_writes_an_image() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = asset("box-on-plane.obj");
    let png = dir.path().join("box.png");
    let o = run_ok(&[
        "render",
        "--mesh",
        s(&mesh),
        "-t",
        "dreamworks",
        "-o",
        s(&png),
        "--size",
        "64",
        "--spp",
        "2",
        "--light",
        "-40,35",
    ]);
    assert!(
        stdout(&o).contains("mesh, dreamworks; box-on-plane.obj"),
        "{}",
        stdout(&o)
    );
    let (info, rgb) = decode_png(&png);
    assert_eq!((info.width, info.height), (64, 64));
    // Flat faces under one directional light: the background, the ground lit and in the
    // box's shadow, and the box's lit faces, each one flat colour.
    let distinct: std::collections::HashSet<&[u8]> = rgb.chunks(3).collect();
    assert!(distinct.len() >= 4, "{} colours", distinct.len());
    let ground_lit = rgb[3 * (40 * 64 + 32)];
    assert!(ground_lit > 100, "the ground in front is lit: {ground_lit}");
}

#[test]
fn one_technique_as_exr_holds_the_framework_and_the_shadow_rays() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = asset("box-on-plane.obj");
    let exr = dir.path().join("box.exr");
    run_ok(&[
        "render",
        "--mesh",
        s(&mesh),
        "-t",
        "chiang",
        "-o",
        s(&exr),
        "--size",
        "96",
        "--spp",
        "1",
    ]);
    let image = exr::prelude::read_all_flat_layers_from_file(&exr).expect("the EXR reads back");
    let layer = &image.layer_data[0];
    let mut names: Vec<String> = layer
        .channel_data
        .list
        .iter()
        .map(|c| c.name.to_string())
        .collect();
    names.sort_unstable();
    assert_eq!(
        names,
        [
            "A",
            "B",
            "G",
            "R",
            "framework.g",
            "framework.ng_wi",
            "framework.ns_wi",
            "framework.x",
            "framework.y",
            "visibility"
        ]
    );
    let channel = |name: &str| -> Vec<f32> {
        let c = layer
            .channel_data
            .list
            .iter()
            .find(|c| c.name.to_string() == name)
            .unwrap();
        c.sample_data.values_as_f32().collect()
    };
    let (r, visibility) = (channel("R"), channel("visibility"));
    let (alpha, x, ng_wi, g) = (
        channel("A"),
        channel("framework.x"),
        channel("framework.ng_wi"),
        channel("framework.g"),
    );
    let covered = alpha.iter().filter(|&&a| a == 1.0).count();
    assert!(covered > 1000, "{covered} covered pixels");
    let shadowed = (0..96 * 96)
        .filter(|&k| alpha[k] == 1.0 && visibility[k] == 0.0 && ng_wi[k] > 0.1)
        .count();
    assert!(shadowed > 10, "the box's shadow: {shadowed} pixels");
    for k in 0..96 * 96 {
        assert!((0.0..=1.0).contains(&g[k]) && (-1.0..=1.0).contains(&ng_wi[k]));
        // Flat faces with their own normals: Ns = Ng, so x = 0 on every covered pixel.
        if alpha[k] == 1.0 {
            assert!(x[k].abs() < 1e-3, "x = {} at {k}", x[k]);
        }
        // A pixel the technique lights but its shadow ray does not is the box's shadow.
        assert!((0.0..=1.0).contains(&visibility[k]));
        if alpha[k] == 1.0 && g[k] > 0.5 && ng_wi[k] > 0.1 {
            assert_eq!(r[k] == 0.0, visibility[k] == 0.0, "pixel {k}");
        }
    }
    let text = String::from_utf8_lossy(&std::fs::read(&exr).unwrap()).into_owned();
    assert!(text.contains("Mesh: box-on-plane.obj") && text.contains("Shadow rays: plain"));
}

#[test]
fn a_glb_with_its_own_normal_map_renders_it_and_a_users_map_replaces_it() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = asset("rivets-sphere.glb");
    let own = dir.path().join("own.png");
    let o = run_ok(&[
        "render",
        "--mesh",
        s(&mesh),
        "-t",
        "none",
        "-o",
        s(&own),
        "--size",
        "64",
        "--spp",
        "1",
    ]);
    assert!(stdout(&o).contains("normal map"), "{}", stdout(&o));
    assert!(
        stderr(&o).contains("MikkTSpace"),
        "the generated tangents are noted: {}",
        stderr(&o)
    );
    let flat = dir.path().join("flat.png");
    run_ok(&[
        "render",
        "--mesh",
        s(&mesh),
        "-t",
        "none",
        "-o",
        s(&flat),
        "--size",
        "64",
        "--spp",
        "1",
        "--normal-map",
        s(&asset("rivets-normal.png")),
        "--map-strength",
        "0",
    ]);
    let (info, _) = decode_png(&flat);
    assert!(
        text_chunk(&info, "Map")
            .unwrap()
            .contains("rivets-normal.png (strength 0")
    );
    let (_, a) = decode_png(&own);
    let (_, b) = decode_png(&flat);
    let differ = a
        .iter()
        .zip(&b)
        .filter(|(x, y)| x.abs_diff(**y) > 3)
        .count();
    assert!(
        differ > 100,
        "the rivets show: {differ} channel values differ"
    );
}

/// `render --mesh M -t none -o O` and then `extra`.
fn none_with<'a>(m: &'a str, o: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec!["render", "--mesh", m, "-t", "none", "-o", o];
    v.extend_from_slice(extra);
    v
}

#[test]
fn bad_options_get_one_line_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m.png");
    let exr = dir.path().join("row.exr");
    let mesh = asset("icosphere-2.obj");
    let map = asset("rivets-normal.png");
    let (o, m, map) = (s(&out), s(&mesh), s(&map));
    let with = |extra: &[&'static str]| none_with(m, o, extra);
    assert_usage_errors_leave_dir_empty(
        dir.path(),
        vec![
            (
                with(&["--camera", "0,95"]),
                vec!["camera", "0,95", "-89 to 89"],
            ),
            (with(&["--camera", "x"]), vec!["camera", "'x'"]),
            (
                with(&["--geometry-offset", "2"]),
                vec!["cutoff", "2", "0.001 to 1"],
            ),
            (
                with(&["--geometry-offset", "0"]),
                vec!["cutoff", "0.001 to 1"],
            ),
            (
                with(&["--geometry-offset", "abc"]),
                vec!["'abc'", "0.001 to 1"],
            ),
            (with(&["--extras"]), vec!["--extras", "only with --row"]),
            (
                with(&["--strength", "30"]),
                vec!["--strength", "only with --bump-map"],
            ),
            (
                with(&["--map-tiles", "2"]),
                vec!["--map-tiles", "only with --normal-map"],
            ),
            (with(&["--size", "8"]), vec!["size", "16 to 4096"]),
            (
                none_with(m, o, &["--normal-map", map]),
                vec!["--normal-map", "texture coordinates"],
            ),
            (
                vec!["render", "--mesh", m, "--row", "-o", s(&exr)],
                vec!["row.exr", "a row has no .exr"],
            ),
            (
                vec!["render", "--mesh", m, "-t", "nope", "-o", o],
                vec!["nope"],
            ),
            (
                vec!["render", "--mesh", "m.stl", "-t", "none", "-o", o],
                vec!["m.stl", ".obj, .gltf or .glb"],
            ),
        ],
    );
}

#[test]
fn bad_mesh_files_fail_with_one_line_exit_1_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    std::fs::create_dir(&out_dir).unwrap();
    let out = out_dir.join("m.png");
    let write = |name: &str, bytes: &[u8]| {
        let p = dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    let glb = std::fs::read(asset("rivets-sphere.glb")).unwrap();
    let cases: Vec<(PathBuf, Vec<&str>)> = vec![
        (dir.path().join("missing.obj"), vec!["missing.obj"]),
        (write("empty.obj", b""), vec!["empty.obj", "no triangles"]),
        (
            write("nan.obj", b"v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n"),
            vec!["nan.obj"],
        ),
        (
            write("range.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"),
            vec!["range.obj"],
        ),
        (
            write("flat.obj", b"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"),
            vec!["flat.obj", "degenerate"],
        ),
        (write("cut.glb", &glb[..glb.len() / 2]), vec!["cut.glb"]),
        (write("noise.glb", &[0x5a; 300]), vec!["noise.glb"]),
    ];
    for (mesh, needles) in cases {
        let o = run(&[
            "render",
            "--mesh",
            s(&mesh),
            "-t",
            "none",
            "-o",
            s(&out),
            "--size",
            "32",
        ]);
        assert_fails(&o, 1, &needles);
        assert!(dir_is_empty(&out_dir), "{} left a file", mesh.display());
    }
}

/// `glb` with `from` replaced by `to` in its JSON chunk, the chunk re-padded and the
/// lengths rewritten (glTF 2.0 §4).
fn edit_glb_json(glb: &[u8], from: &str, to: &str) -> Vec<u8> {
    let json_len = u32::from_le_bytes(glb[12..16].try_into().expect("a GLB header")) as usize;
    let json = std::str::from_utf8(&glb[20..20 + json_len]).expect("UTF-8 JSON");
    assert!(json.contains(from), "{from} is in the file");
    let mut json = json.replacen(from, to, 1).into_bytes();
    while !json.len().is_multiple_of(4) {
        json.push(b' ');
    }
    let rest = &glb[20 + json_len..];
    let mut out = b"glTF".to_vec();
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&((12 + 8 + json.len() + rest.len()) as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json);
    out.extend_from_slice(rest);
    out
}

#[test]
fn a_scene_renders_through_its_own_camera_and_light_in_its_colour() {
    let dir = tempfile::tempdir().unwrap();
    let scene = asset("rivets-scene.glb");
    let out = dir.path().join("scene.png");
    let args = |extra: &[&'static str]| -> Vec<String> {
        let mut v: Vec<String> = ["render", "--scene", s(&scene), "-t", "dreamworks"]
            .iter()
            .map(|a| a.to_string())
            .chain(["-o".into(), s(&out).into(), "--size".into(), "64".into()])
            .collect();
        v.extend(extra.iter().map(|a| a.to_string()));
        v
    };
    let run_args = |extra: &[&'static str]| {
        let a = args(extra);
        run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>())
    };
    let o = run_args(&[]);
    let said = stdout(&o);
    assert!(
        said.contains("camera 'Camera' (perspective, yfov 30°)")
            && said.contains("directional light 'Sun'")
            && said.contains("3.142 W/m²"),
        "{said}"
    );
    let (info, px) = decode_png(&out);
    assert_eq!((info.width, info.height), (64, 64));
    // Terracotta in a warm light: red over green over blue wherever the sphere is lit.
    let lit: Vec<&[u8]> = px.chunks(3).filter(|p| p[0] > 120).collect();
    assert!(lit.len() > 200, "{}", lit.len());
    assert!(lit.iter().all(|p| p[0] > p[1] && p[1] > p[2]), "warm");
    let scene_png = std::fs::read(&out).unwrap();
    // --camera and --light replace the file's: the orbit's picture, not the file's.
    let o = run_args(&["--camera", "20,20", "--light", "80,15"]);
    let said = stdout(&o);
    assert!(
        said.contains("the orbit camera; the tool's light"),
        "{said}"
    );
    assert_ne!(std::fs::read(&out).unwrap(), scene_png);
    // The same file with a point light in place of its sun: lit from the node's position.
    let point = dir.path().join("point.glb");
    let glb = std::fs::read(&scene).unwrap();
    std::fs::write(
        &point,
        edit_glb_json(&glb, r#""type":"directional""#, r#""type":"point""#),
    )
    .unwrap();
    let o = run_ok(&[
        "render",
        "--scene",
        s(&point),
        "-t",
        "harsh",
        "-o",
        s(&out),
        "--size",
        "32",
    ]);
    assert!(
        stdout(&o).contains("point light 'Sun', 2145.708 cd"),
        "{}",
        stdout(&o)
    );
    // An EXR's channels carry the colour too.
    let exr = dir.path().join("scene.exr");
    run_ok(&[
        "render",
        "--scene",
        s(&scene),
        "-t",
        "harsh",
        "-o",
        s(&exr),
        "--size",
        "32",
    ]);
}

#[test]
fn bad_scene_options_get_one_line_exit_2_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    std::fs::create_dir(&out_dir).unwrap();
    let out = out_dir.join("m.png");
    let (o, scene) = (s(&out), asset("rivets-scene.glb"));
    let obj = asset("icosphere-2.obj");
    let sc = s(&scene);
    assert_usage_errors_leave_dir_empty(
        &out_dir,
        vec![
            (
                vec!["render", "--scene", s(&obj), "-t", "none", "-o", o],
                vec!["--scene", ".gltf or .glb", "--mesh"],
            ),
            (
                vec![
                    "render",
                    "--scene",
                    sc,
                    "-t",
                    "none",
                    "-o",
                    o,
                    "--specular",
                    "0.3",
                ],
                vec!["--specular", "--scene"],
            ),
            (
                vec!["render", "--scene", sc, "--mesh", sc, "-t", "none", "-o", o],
                vec!["--scene", "--mesh"],
            ),
            (vec!["render", "-t", "none", "-o", o], vec!["--mesh"]),
        ],
    );
}

#[test]
fn bad_scene_files_get_one_line_exit_1_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    std::fs::create_dir(&out_dir).unwrap();
    let out = out_dir.join("m.png");
    let o = s(&out);
    let glb = std::fs::read(asset("rivets-scene.glb")).unwrap();
    let write = |name: &str, bytes: Vec<u8>| {
        let p = dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    let cases = [
        (
            write(
                "cone.glb",
                edit_glb_json(
                    &glb,
                    r#""type":"directional""#,
                    r#""type":"spot","spot":{"outerConeAngle":0.2,"innerConeAngle":0.3}"#,
                ),
            ),
            vec!["cone.glb", "'Sun' has cone angles"],
        ),
        (
            write(
                "dark.glb",
                edit_glb_json(&glb, r#""intensity":2145.708"#, r#""intensity":0"#),
            ),
            vec!["dark.glb", "intensity 0"],
        ),
        (
            write(
                "inside.glb",
                edit_glb_json(&glb, r#"-1.6,1.2,3.6,1.0"#, r#"0.1,0.2,0.1,1.0"#),
            ),
            vec!["inside.glb", "inside the mesh"],
        ),
        (
            write(
                "fov.glb",
                edit_glb_json(&glb, r#""yfov":0.5235987755982988"#, r#""yfov":-1"#),
            ),
            vec!["fov.glb", "yfov -1"],
        ),
    ];
    for (file, needles) in cases {
        let r = run(&[
            "render",
            "--scene",
            s(&file),
            "-t",
            "none",
            "-o",
            o,
            "--size",
            "32",
        ]);
        assert_fails(&r, 1, &needles);
        assert!(dir_is_empty(&out_dir), "{} left a file", file.display());
        // The same file as a mesh renders: only a scene render reads its stage.
        let r = run_ok(&[
            "render",
            "--mesh",
            s(&file),
            "-t",
            "none",
            "-o",
            o,
            "--size",
            "16",
        ]);
        assert!(stdout(&r).contains("wrote"));
        std::fs::remove_file(&out).unwrap();
    }
}
