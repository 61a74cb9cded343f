//! `sphere`: the rendered sphere for one technique and for the row, and its own bad input.

use crate::common::{
    assert_chunk, assert_fails, assert_usage_errors_leave_dir_empty, decode_png, decode_png_sized,
    dir_is_empty, run, run_ok, text_chunk,
};

#[test]
fn sphere_renders_one_technique_and_the_row() {
    let dir = tempfile::tempdir().unwrap();
    let one = dir.path().join("one.png");
    run_ok(&[
        "sphere",
        "-t",
        "chiang",
        "-o",
        one.to_str().unwrap(),
        "--size",
        "64",
        "--spp",
        "4",
        "--surface",
        "lowpoly",
        "--segments",
        "8",
        "--light",
        "-90,10",
        "--specular",
        "0.4",
    ]);
    let (info, rgb) = decode_png_sized(&one, 64, 64);
    assert_chunk(&info, "Technique", "chiang");
    assert!(text_chunk(&info, "Light").unwrap().contains("azimuth=-90"));
    // Lit from the left: the left half is brighter.
    let half = |left: bool| -> u64 {
        rgb.chunks(3)
            .enumerate()
            .filter(|(n, _)| ((n % 64) < 32) == left)
            .map(|(_, p)| p[0] as u64)
            .sum()
    };
    assert!(half(true) > 2 * half(false));

    let row = dir.path().join("row.png");
    run_ok(&[
        "sphere",
        "--row",
        "-o",
        row.to_str().unwrap(),
        "--size",
        "48",
        "--spp",
        "1",
    ]);
    let (info, _) = decode_png(&row);
    assert!(info.width > 5 * 48);
    assert_chunk(&info, "Technique", "row (a)–(e)");
    // Same settings, same bytes.
    let again = dir.path().join("again.png");
    run(&[
        "sphere",
        "--row",
        "-o",
        again.to_str().unwrap(),
        "--size",
        "48",
        "--spp",
        "1",
    ]);
    assert_eq!(std::fs::read(&row).unwrap(), std::fs::read(&again).unwrap());
}

#[test]
fn sphere_bad_input_gets_one_line_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.png");
    let out = out.to_str().unwrap();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (vec!["sphere", "-o", out], vec!["--technique"]),
        (
            vec!["sphere", "-t", "none", "-o", out, "--surface", "cube"],
            vec!["'cube'", "lowpoly"],
        ),
        (
            vec!["sphere", "-t", "none", "-o", out, "--strength", "95"],
            vec!["strength 95", "89"],
        ),
        (
            vec!["sphere", "-t", "none", "-o", out, "--strength", "-1"],
            vec!["strength -1", "89"],
        ),
        (
            vec!["sphere", "-t", "none", "-o", out, "--light", "200,0"],
            vec!["'200,0'", "-180"],
        ),
        (
            vec!["sphere", "-t", "none", "-o", out, "--light", "up"],
            vec!["'up'", "AZ,EL"],
        ),
        (
            vec!["sphere", "-t", "none", "-o", out, "--specular", "0"],
            vec!["roughness 0", "0.01"],
        ),
        (
            vec!["sphere", "-t", "none", "-o", out, "--spp", "0"],
            vec!["spp 0", "256"],
        ),
        (
            vec!["sphere", "-t", "none", "-o", out, "--size", "5"],
            vec!["size 5", "4096"],
        ),
        (
            vec!["sphere", "-t", "none", "-o", out, "--segments", "2"],
            vec!["segments 2", "256"],
        ),
        (
            vec!["sphere", "-t", "none", "-o", out, "--exposure", "nan"],
            vec!["exposure NaN", "stops"],
        ),
        (
            vec![
                "sphere", "-t", "none", "-o", out, "--alpha", "1", "--delta", "0.6",
            ],
            vec!["π/2"],
        ),
    ];
    assert_usage_errors_leave_dir_empty(dir.path(), cases);
    let csv = dir.path().join("s.csv");
    assert_fails(
        &run(&["sphere", "-t", "none", "-o", csv.to_str().unwrap()]),
        2,
        &["s.csv", ".png"],
    );
    assert!(dir_is_empty(dir.path()));
}
