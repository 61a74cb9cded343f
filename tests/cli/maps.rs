//! `sphere` with the user's own maps, the plane, the EXR with the framework per pixel, and the
//! row's close-ups: what they write, and the bad input they refuse.

use crate::common::{
    assert_chunk, assert_fails, assert_usage_errors_leave_dir_empty, asset, decode_png,
    dir_is_empty, exr_channels, run, run_ok, stdout, text_chunk,
};

use std::path::Path;

#[test]
fn a_normal_map_replaces_the_bumps_and_is_named_in_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let map = asset("rivets-normal.png");
    let with = dir.path().join("with.png");
    let o = run_ok(&[
        "sphere",
        "-t",
        "none",
        "-o",
        with.to_str().unwrap(),
        "--size",
        "64",
        "--spp",
        "1",
        "--normal-map",
        map.to_str().unwrap(),
        "--map-tiles",
        "2",
        "--normal-y",
        "dx",
    ]);
    let said = stdout(&o);
    assert!(
        said.contains("sphere, normal map rivets-normal.png (512×512, dx)")
            && said.contains("2 tiles"),
        "{said}"
    );
    let (info, rgb) = decode_png(&with);
    let surface = text_chunk(&info, "Surface").unwrap();
    assert_eq!(
        surface,
        "sphere, normal map rivets-normal.png (512×512, dx), strength 1, 2 tiles"
    );
    let without = dir.path().join("without.png");
    run_ok(&[
        "sphere",
        "-t",
        "none",
        "-o",
        without.to_str().unwrap(),
        "--size",
        "64",
        "--spp",
        "1",
    ]);
    assert_ne!(rgb, decode_png(&without).1, "the map changes the sphere");
    // Strength 0 flattens the map: the smooth sphere, as with bumps of strength 0.
    let flat = dir.path().join("flat.png");
    run_ok(&[
        "sphere",
        "-t",
        "none",
        "-o",
        flat.to_str().unwrap(),
        "--size",
        "64",
        "--spp",
        "1",
        "--normal-map",
        map.to_str().unwrap(),
        "--map-strength",
        "0",
    ]);
    let smooth = dir.path().join("smooth.png");
    run_ok(&[
        "sphere",
        "-t",
        "none",
        "-o",
        smooth.to_str().unwrap(),
        "--size",
        "64",
        "--spp",
        "1",
        "--strength",
        "0",
    ]);
    assert_eq!(decode_png(&flat).1, decode_png(&smooth).1);
}

#[test]
fn a_bump_map_and_the_plane() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("plane.png");
    let o = run_ok(&[
        "sphere",
        "--row",
        "-o",
        out.to_str().unwrap(),
        "--size",
        "48",
        "--spp",
        "1",
        "--surface",
        "plane",
        "--bump-map",
        asset("scales-height.png").to_str().unwrap(),
        "--strength",
        "30",
    ]);
    assert!(stdout(&o).contains("plane, bump map scales-height.png (512×512), strength 30°"));
    let (info, rgb) = decode_png(&out);
    assert_chunk(&info, "Technique", "row (a)–(e)");
    // The tile is lit: the row has bright pixels, not only background.
    assert!(rgb.iter().filter(|&&v| v > 100).count() > 1000);
}

#[test]
fn the_row_has_close_ups_unless_asked_not_to() {
    let dir = tempfile::tempdir().unwrap();
    let with = dir.path().join("with.png");
    let without = dir.path().join("without.png");
    let args = |out: &Path| {
        vec![
            "sphere".to_owned(),
            "--row".into(),
            "-o".into(),
            out.display().to_string(),
            "--size".into(),
            "48".into(),
            "--spp".into(),
            "1".into(),
        ]
    };
    let a = args(&with);
    run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let mut b = args(&without);
    b.push("--no-close-up".into());
    run_ok(&b.iter().map(String::as_str).collect::<Vec<_>>());
    let (with, _) = decode_png(&with);
    let (without, _) = decode_png(&without);
    assert_eq!(with.width, without.width);
    assert!(
        with.height > without.height + 48,
        "{} vs {}",
        with.height,
        without.height
    );
}

#[test]
fn the_exr_holds_the_framework_per_pixel() {
    let dir = tempfile::tempdir().unwrap();
    let exr = dir.path().join("s.exr");
    let png = dir.path().join("s.png");
    let common = [
        "-t",
        "chiang",
        "--size",
        "48",
        "--spp",
        "4",
        "--surface",
        "tilt",
        "--strength",
        "20",
    ];
    let with = |out: &Path| {
        let mut v: Vec<String> = vec!["sphere".into(), "-o".into(), out.display().to_string()];
        v.extend(common.iter().map(|s| s.to_string()));
        v
    };
    run_ok(&with(&exr).iter().map(String::as_str).collect::<Vec<_>>());
    run_ok(&with(&png).iter().map(String::as_str).collect::<Vec<_>>());
    let (size, c) = exr_channels(&exr);
    assert_eq!(size, 48);
    let mut names: Vec<&str> = c.keys().map(String::as_str).collect();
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
            "framework.y"
        ]
    );
    let (_, rgb) = decode_png(&png);
    let mut covered = 0;
    for k in 0..48 * 48 {
        let a = c["A"][k];
        assert!((0.0..=1.0).contains(&a));
        assert_eq!(c["R"][k], c["G"][k]);
        if a == 0.0 {
            for ch in [
                "R",
                "framework.x",
                "framework.y",
                "framework.g",
                "framework.ng_wi",
            ] {
                assert_eq!(c[ch][k], 0.0, "{ch} at background pixel {k}");
            }
            continue;
        }
        if a < 1.0 {
            continue;
        }
        covered += 1;
        // The tilt surface: x is 20° everywhere, and x + y is the angle between Ng and ωi.
        let x = c["framework.x"][k];
        assert!((x.to_degrees() - 20.0).abs() < 0.05, "x = {x}");
        let g = c["framework.g"][k];
        assert!((0.0..=1.0).contains(&g));
        // The PNG is the EXR's radiance through the sRGB curve (a covered pixel: no background).
        let encoded = terminator_core::shading::srgb::encode_u8(c["R"][k]);
        assert!(
            encoded.abs_diff(rgb[3 * k]) <= 1,
            "pixel {k}: {encoded} vs {}",
            rgb[3 * k]
        );
        let (ng_wi, y) = (c["framework.ng_wi"][k], c["framework.y"][k]);
        if ng_wi > 0.05 {
            assert!(
                ((x + y).cos() - ng_wi).abs() < 0.02,
                "cos(x + y) {} vs Ng·ωi {ng_wi}",
                (x + y).cos()
            );
        }
    }
    assert!(covered > 1000);
    // The metadata travels in the header.
    let bytes = std::fs::read(&exr).unwrap();
    let text = String::from_utf8_lossy(&bytes);
    assert!(text.contains("Technique: chiang") && text.contains("Surface: tilt, x 20°"));
}

#[test]
fn map_and_exr_misuse_gets_one_line_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.png");
    let out = out.to_str().unwrap();
    let map = asset("rivets-normal.png");
    let map = map.to_str().unwrap();
    let row_exr = dir.path().join("row.exr");
    // `sphere -t none -o s.png` (and `--normal-map rivets-normal.png`), then the case's options.
    let one = ["sphere", "-t", "none", "-o", out];
    let with = ["sphere", "-t", "none", "-o", out, "--normal-map", map];
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            then(&with, &["--surface", "tilt"]),
            vec!["--normal-map", "bumps", "plane"],
        ),
        (then(&one, &["--normal-y", "dx"]), vec!["--normal-map"]),
        (then(&with, &["--normal-y", "up"]), vec!["'up'", "gl", "dx"]),
        (
            then(&with, &["--map-tiles", "0"]),
            vec!["map tiles 0", "1 to 64"],
        ),
        (
            then(&with, &["--map-strength", "9"]),
            vec!["map strength 9", "0 to 8"],
        ),
        (then(&with, &["--bump-map", map]), vec!["--bump-map"]),
        (then(&one, &["--map-tiles", "2"]), vec!["--normal-map"]),
        (
            then(&one, &["--bump-map", map, "--normal-y", "dx"]),
            vec!["--normal-y", "only with --normal-map"],
        ),
        (
            then(&one, &["--bump-map", map, "--map-strength", "2"]),
            vec!["--map-strength", "--strength"],
        ),
        (
            then(&with, &["--strength", "10"]),
            vec!["--strength", "--map-strength"],
        ),
        (
            then(&one, &["--no-close-up"]),
            vec!["--no-close-up", "--row"],
        ),
        (
            vec!["sphere", "--row", "-o", row_exr.to_str().unwrap()],
            vec!["row.exr", "a row has no .exr"],
        ),
    ];
    assert_usage_errors_leave_dir_empty(dir.path(), cases);
}

#[test]
fn unreadable_maps_fail_with_exit_1_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let maps = tempfile::tempdir().unwrap();
    let garbage = maps.path().join("garbage.png");
    std::fs::write(&garbage, b"\x89PNG\r\n\x1a\nnot really").unwrap();
    let empty = maps.path().join("empty.png");
    std::fs::write(&empty, b"").unwrap();
    let out = dir.path().join("s.png");
    for (map, needle) in [
        (garbage, "garbage.png"),
        (empty, "empty.png"),
        (maps.path().join("missing.png"), "missing.png"),
        (maps.path().to_path_buf(), "not a regular file"),
    ] {
        let o = run(&[
            "sphere",
            "-t",
            "none",
            "-o",
            out.to_str().unwrap(),
            "--size",
            "32",
            "--normal-map",
            map.to_str().unwrap(),
        ]);
        assert_fails(&o, 1, &[needle]);
        assert!(dir_is_empty(dir.path()));
    }
}

/// `head` followed by `extra`.
fn then<'a>(head: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
    [head, extra].concat()
}
