//! Runs the real binary: every command, every kind of bad input, and the files it writes,
//! decoded and checked against the core.

use std::path::Path;
use std::process::{Command, Output};
use terminator_core::{Colormap, Field, GridSize, Params, Quantity, Technique};

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_terminator-explorer"));
    c.env_remove("DISPLAY").env_remove("WAYLAND_DISPLAY");
    c
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts a failure with the given exit code and exactly one line on stderr containing every
/// one of `needles`.
fn assert_fails(o: &Output, code: i32, needles: &[&str]) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(code), "stderr: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "expected one line, got: {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "{n:?} not in: {err}");
    }
}

fn dir_is_empty(dir: &Path) -> bool {
    std::fs::read_dir(dir).unwrap().next().is_none()
}

fn decode_png(path: &Path) -> (png::Info<'static>, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let frame = reader.next_frame(&mut buf).unwrap();
    buf.truncate(frame.buffer_size());
    (reader.info().clone(), buf)
}

fn text_chunk(info: &png::Info<'_>, key: &str) -> Option<String> {
    info.utf8_text
        .iter()
        .find(|c| c.keyword == key)
        .map(|c| c.get_text().unwrap())
}

#[test]
fn techniques_lists_every_id_alias_formula_and_citation() {
    let o = run(&["techniques"]);
    assert!(o.status.success());
    let out = String::from_utf8(o.stdout).unwrap();
    for t in Technique::ALL {
        assert!(
            out.contains(t.id()) && out.contains(t.formula()) && out.contains(t.citation()),
            "{t}"
        );
        for a in t.aliases() {
            assert!(out.contains(a), "{a}");
        }
    }
}

#[test]
fn export_png_holds_the_core_colours_and_records_its_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dw.png");
    let o = run(&[
        "export",
        "--technique",
        "targeted",
        "--out",
        path.to_str().unwrap(),
        "--size",
        "64x32",
        "--alpha",
        "0.2",
        "--delta",
        "0.05",
        "--colormap",
        "magma",
        "--quantity",
        "shaded",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, rgb) = decode_png(&path);
    assert_eq!((info.width, info.height), (64, 32));
    assert_eq!(info.color_type, png::ColorType::Rgb);
    assert!(info.srgb.is_some());
    assert_eq!(
        text_chunk(&info, "Technique").as_deref(),
        Some("dreamworks")
    );
    assert_eq!(text_chunk(&info, "Quantity").as_deref(), Some("shaded"));
    let params = text_chunk(&info, "Parameters").unwrap();
    assert!(
        params.contains("alpha=0.2") && params.contains("delta=0.05"),
        "{params}"
    );
    let p = Params {
        alpha: 0.2,
        delta: 0.05,
        ..Params::default()
    };
    let size = GridSize::new(64, 32).unwrap();
    let grid = Field::new(Technique::DreamWorks, p, Quantity::Shaded).evaluate(size);
    let lut = Colormap::Magma.lut();
    for (n, &v) in grid.values.iter().enumerate() {
        assert_eq!(rgb[n * 3..n * 3 + 3], lut.color(v), "cell {n}");
    }
}

#[test]
fn export_csv_rows_match_the_grid() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.csv");
    let o = run(&[
        "export",
        "-t",
        "cosine",
        "-o",
        path.to_str().unwrap(),
        "--size",
        "8x4",
        "--no-smoothing",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("x,y,g"));
    let size = GridSize::new(8, 4).unwrap();
    let p = Params {
        smoothing: false,
        ..Params::default()
    };
    let grid = Field::new(Technique::Chiang, p, Quantity::G).evaluate(size);
    let rows: Vec<Vec<f32>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 32);
    for (row, (x, y, v)) in rows.iter().zip(grid.cells()) {
        assert_eq!(row.as_slice(), [x, y, v]);
    }
    // Row 0 is the top: y decreases down the file, x increases along a row.
    assert!(rows[0][1] > rows[8][1] && rows[0][0] < rows[1][0]);
}

#[test]
fn export_exr_holds_float_values() {
    use exr::prelude::*;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("e.exr");
    let o = run(&[
        "export",
        "-t",
        "ggx",
        "-o",
        path.to_str().unwrap(),
        "--size",
        "16x8",
        "--no-clamp",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let image = read_first_flat_layer_from_file(&path).unwrap();
    let layer = &image.layer_data;
    assert_eq!(layer.size, Vec2(16, 8));
    let values = layer.channel_data.list[0]
        .sample_data
        .values_as_f32()
        .collect::<Vec<_>>();
    let p = Params {
        clamp_alpha2: false,
        ..Params::default()
    };
    let grid =
        Field::new(Technique::Estevez, p, Quantity::G).evaluate(GridSize::new(16, 8).unwrap());
    assert_eq!(values, grid.values);
}

#[test]
fn figure_writes_a_labelled_montage() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fig.png");
    let o = run(&[
        "figure",
        "--out",
        path.to_str().unwrap(),
        "--panel-size",
        "64",
        "--preset",
        "moonray",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, _) = decode_png(&path);
    assert!(
        info.width > 5 * 64 && info.height > 64,
        "{}x{}",
        info.width,
        info.height
    );
    assert_eq!(
        text_chunk(&info, "Technique").as_deref(),
        Some("none,harsh,estevez,chiang,dreamworks")
    );
    assert!(
        text_chunk(&info, "Parameters")
            .unwrap()
            .contains("alpha=0.0199")
    );
}

#[test]
fn bad_input_gets_one_line_exit_2_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    let out = out.to_str().unwrap();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec!["export", "-t", "phong", "-o", out],
            vec!["'phong'", "dreamworks"],
        ),
        (
            vec!["export", "-t", "none", "-o", out, "--colormap", "jet"],
            vec!["'jet'", "viridis"],
        ),
        (
            vec!["export", "-t", "none", "-o", out, "--preset", "pixar"],
            vec!["'pixar'", "moonray"],
        ),
        (
            vec!["export", "-t", "none", "-o", out, "--quantity", "h"],
            vec!["'h'", "shaded"],
        ),
        (
            vec!["export", "-t", "none", "-o", out, "--size", "0x5"],
            vec!["'0x5'", "8192"],
        ),
        (
            vec!["export", "-t", "none", "-o", out, "--size", "9000x5"],
            vec!["'9000x5'", "8192"],
        ),
        (
            vec!["export", "-t", "none", "-o", out, "--size", "big"],
            vec!["'big'", "WxH"],
        ),
        (
            vec!["export", "-t", "none", "-o", out, "--alpha", "-0.1"],
            vec!["'-0.1'", "at least 0"],
        ),
        (
            vec!["export", "-t", "none", "-o", out, "--delta", "nan"],
            vec!["'nan'", "finite"],
        ),
        (
            vec!["export", "-t", "none", "-o", out, "--alpha", "inf"],
            vec!["'inf'", "finite"],
        ),
        (
            vec![
                "export", "-t", "none", "-o", out, "--alpha", "1", "--delta", "0.6",
            ],
            vec!["1.6", "π/2"],
        ),
        (
            vec!["figure", "-o", out, "--panel-size", "0"],
            vec!["0", "2048"],
        ),
        (
            vec!["figure", "-o", out, "--alpha", "1.5", "--delta", "0.2"],
            vec!["1.7", "π/2"],
        ),
        (vec!["export", "-t", "none"], vec!["--out"]),
        (vec!["bogus"], vec!["bogus"]),
    ];
    for (args, needles) in cases {
        let o = run(&args);
        assert_fails(&o, 2, &needles);
        assert!(dir_is_empty(dir.path()), "{args:?} left a file");
    }
    let jpg = dir.path().join("x.jpg");
    let o = run(&["export", "-t", "none", "-o", jpg.to_str().unwrap()]);
    assert_fails(&o, 2, &["x.jpg", ".png, .csv or .exr"]);
    let fig_csv = dir.path().join("f.csv");
    let o = run(&["figure", "-o", fig_csv.to_str().unwrap()]);
    assert_fails(&o, 2, &["f.csv", ".png"]);
    assert!(dir_is_empty(dir.path()));
}

#[test]
fn failures_leave_an_existing_file_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("keep.png");
    std::fs::write(&path, b"precious").unwrap();
    let p = path.to_str().unwrap();
    for args in [
        vec!["export", "-t", "none", "-o", p, "--alpha", "-1"],
        vec!["export", "-t", "none", "-o", p, "--size", "0"],
        vec!["figure", "-o", p, "--panel-size", "9999"],
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert_eq!(std::fs::read(&path).unwrap(), b"precious", "{args:?}");
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn unwritable_paths_exit_1_naming_the_path() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("no/such/dir/x.png");
    let o = run(&[
        "export",
        "-t",
        "none",
        "-o",
        missing.to_str().unwrap(),
        "--size",
        "4",
    ]);
    assert_fails(&o, 1, &["no/such/dir/x.png", "No such file"]);
    let o = run(&["export", "-t", "none", "-o", dir.path().to_str().unwrap()]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "a directory has no image extension: {}",
        stderr(&o)
    );
    let as_dir = dir.path().join("d.png");
    std::fs::create_dir(&as_dir).unwrap();
    let o = run(&[
        "export",
        "-t",
        "none",
        "-o",
        as_dir.to_str().unwrap(),
        "--size",
        "4",
    ]);
    assert_fails(&o, 1, &["d.png", "directory"]);
    assert!(as_dir.is_dir());
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
}

#[test]
fn no_command_without_a_display_says_so_and_exits_1() {
    let o = run(&[]);
    assert_fails(&o, 1, &["no display", "export", "figure"]);
}

#[test]
fn help_and_version_succeed() {
    let o = run(&["--help"]);
    assert!(o.status.success());
    let out = String::from_utf8(o.stdout).unwrap();
    for cmd in ["export", "figure", "techniques"] {
        assert!(out.contains(cmd), "{out}");
    }
    assert!(run(&["--version"]).status.success());
    let o = run(&["export", "--help"]);
    let out = String::from_utf8(o.stdout).unwrap();
    for flag in [
        "--technique",
        "--out",
        "--alpha",
        "--delta",
        "--preset",
        "--quantity",
        "--size",
        "--colormap",
        "--no-smoothing",
        "--no-clamp",
    ] {
        assert!(out.contains(flag), "{flag} missing from export --help");
    }
}

#[test]
fn sphere_renders_one_technique_and_the_row() {
    let dir = tempfile::tempdir().unwrap();
    let one = dir.path().join("one.png");
    let o = run(&[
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
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, rgb) = decode_png(&one);
    assert_eq!((info.width, info.height), (64, 64));
    assert_eq!(text_chunk(&info, "Technique").as_deref(), Some("chiang"));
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
    let o = run(&[
        "sphere",
        "--row",
        "-o",
        row.to_str().unwrap(),
        "--size",
        "48",
        "--spp",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, _) = decode_png(&row);
    assert!(info.width > 5 * 48);
    assert_eq!(
        text_chunk(&info, "Technique").as_deref(),
        Some("row (a)–(e)")
    );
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
    for (args, needles) in cases {
        let o = run(&args);
        assert_fails(&o, 2, &needles);
        assert!(dir_is_empty(dir.path()), "{args:?} left a file");
    }
    let csv = dir.path().join("s.csv");
    assert_fails(
        &run(&["sphere", "-t", "none", "-o", csv.to_str().unwrap()]),
        2,
        &["s.csv", ".png"],
    );
    assert!(dir_is_empty(dir.path()));
}

#[test]
fn metrics_prints_a_table_and_json() {
    let o = run(&["metrics", "--size", "64"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8(o.stdout).unwrap();
    for t in Technique::ALL {
        assert!(out.contains(t.id()), "{out}");
    }
    assert!(out.contains("loss_away_from_horizon") && out.contains("energy_kept"));
    let o = run(&[
        "metrics", "-t", "cosine", "--json", "--size", "64", "--guard", "0.3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 1);
    let row = rows[0].as_object().unwrap();
    let keys: Vec<&str> = row.keys().map(String::as_str).collect();
    for k in [
        "technique",
        "alpha",
        "delta",
        "loss_away_from_horizon",
        "loss_ng_side",
        "loss_small_deviation",
        "band_width_deg",
        "max_slope_per_rad",
        "energy_kept",
    ] {
        assert!(keys.contains(&k), "{k} missing from {keys:?}");
    }
    assert_eq!(row["technique"], "chiang");
    let core = terminator_core::metrics::compute(
        Technique::Chiang,
        &Params::default(),
        GridSize::square(64).unwrap(),
        0.3,
    );
    assert!((row["energy_kept"].as_f64().unwrap() - core.energy_kept as f64).abs() < 1e-6);
    assert_fails(&run(&["metrics", "-t", "phong"]), 2, &["'phong'", "all"]);
    assert_fails(&run(&["metrics", "--guard", "2"]), 2, &["guard 2", "π/2"]);
    assert_fails(&run(&["metrics", "--size", "0"]), 2, &["'0x0'", "8192"]);
}

#[test]
fn figure_single_and_compare() {
    let dir = tempfile::tempdir().unwrap();
    let one = dir.path().join("one.png");
    let o = run(&[
        "figure",
        "-o",
        one.to_str().unwrap(),
        "-t",
        "ggx",
        "--panel-size",
        "64",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, _) = decode_png(&one);
    assert_eq!(text_chunk(&info, "Technique").as_deref(), Some("estevez"));
    let cmp = dir.path().join("cmp.png");
    let o = run(&[
        "figure",
        "-o",
        cmp.to_str().unwrap(),
        "--compare",
        "dreamworks,chiang",
        "--panel-size",
        "64",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info2, _) = decode_png(&cmp);
    assert_eq!(
        text_chunk(&info2, "Difference").as_deref(),
        Some("dreamworks - chiang")
    );
    assert!(info2.width > info.width + 2 * 64);
    assert_fails(
        &run(&[
            "figure",
            "-o",
            cmp.to_str().unwrap(),
            "--compare",
            "dreamworks",
        ]),
        2,
        &["A,B"],
    );
}

#[test]
fn extra_panels_and_the_shading_offset_flag() {
    let dir = tempfile::tempdir().unwrap();
    let fig = dir.path().join("ext.png");
    let o = run(&[
        "figure",
        "-o",
        fig.to_str().unwrap(),
        "--extras",
        "--panel-size",
        "48",
        "--offset",
        "0.8",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, _) = decode_png(&fig);
    assert_eq!(
        text_chunk(&info, "Technique").as_deref(),
        Some("none,harsh,estevez,chiang,dreamworks,sine,schussler,shading-offset,estevez-smooth")
    );
    assert!(
        text_chunk(&info, "Parameters")
            .unwrap()
            .contains("offset=0.8")
    );
    let csv = dir.path().join("so.csv");
    let o = run(&[
        "export",
        "-t",
        "offset",
        "-o",
        csv.to_str().unwrap(),
        "--size",
        "4x4",
        "--offset",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let p = Params {
        offset: 1.0,
        ..Params::default()
    };
    let grid =
        Field::new(Technique::ShadingOffset, p, Quantity::G).evaluate(GridSize::square(4).unwrap());
    let text = std::fs::read_to_string(&csv).unwrap();
    let values: Vec<f32> = text
        .lines()
        .skip(1)
        .map(|l| l.rsplit(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(values, grid.values);
    assert_fails(
        &run(&[
            "export",
            "-t",
            "none",
            "-o",
            csv.to_str().unwrap(),
            "--offset",
            "1.5",
        ]),
        2,
        &["offset 1.5", "0 to 1"],
    );
    let row = dir.path().join("row.png");
    let o = run(&[
        "sphere",
        "--row",
        "--extras",
        "-o",
        row.to_str().unwrap(),
        "--size",
        "32",
        "--spp",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, _) = decode_png(&row);
    assert_eq!(
        text_chunk(&info, "Technique").as_deref(),
        Some("row (a)–(i)")
    );
    assert!(info.width > 9 * 32);
}

#[test]
fn export_user_defined_techniques() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("u.csv");
    // Eq. 3 by hand equals the built-in dreamworks with δ = 0.
    let o = run(&[
        "export",
        "--expr",
        "smoothstep(0, sin(alpha), ng_wi)",
        "-o",
        csv.to_str().unwrap(),
        "--size",
        "16x8",
        "--preset",
        "eq3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    let got: Vec<f32> = text
        .lines()
        .skip(1)
        .map(|l| l.rsplit(',').next().unwrap().parse().unwrap())
        .collect();
    let p = Params::default().with_preset(terminator_core::Preset::Eq3);
    let want =
        Field::new(Technique::DreamWorks, p, Quantity::G).evaluate(GridSize::new(16, 8).unwrap());
    assert!(
        got.iter()
            .zip(&want.values)
            .all(|(a, b)| (a - b).abs() < 1e-5)
    );
    // A technique file with a declared parameter set from the command line.
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("techniques/cosine-power.toml");
    let png = dir.path().join("u.png");
    let o = run(&[
        "export",
        "--technique-file",
        file.to_str().unwrap(),
        "--param",
        "k=3",
        "-o",
        png.to_str().unwrap(),
        "--size",
        "8",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, _) = decode_png(&png);
    assert!(
        text_chunk(&info, "Technique")
            .unwrap()
            .contains("cosine-power")
    );
    // Clamped values are reported, not hidden.
    let o = run(&[
        "export",
        "--expr",
        "2 * ng_wi - 0.5",
        "-o",
        csv.to_str().unwrap(),
        "--size",
        "8",
    ]);
    assert!(o.status.success());
    assert!(stderr(&o).contains("clamped into [0, 1]"), "{}", stderr(&o));
    // Bad input: one line, exit 2, nothing written.
    let bad = dir.path().join("bad.csv");
    let b = bad.to_str().unwrap();
    assert_fails(
        &run(&["export", "--expr", "ng_wi +", "-o", b]),
        2,
        &["column 8", "expected"],
    );
    assert_fails(
        &run(&["export", "--expr", "foo(x)", "-o", b]),
        2,
        &["unknown function 'foo'"],
    );
    assert_fails(
        &run(&[
            "export",
            "--technique-file",
            file.to_str().unwrap(),
            "--param",
            "q=1",
            "-o",
            b,
        ]),
        2,
        &["'q'"],
    );
    assert_fails(
        &run(&[
            "export",
            "--technique-file",
            file.to_str().unwrap(),
            "--param",
            "k=99",
            "-o",
            b,
        ]),
        2,
        &["k=99"],
    );
    assert_fails(
        &run(&["export", "--technique-file", "/no/such.toml", "-o", b]),
        1,
        &["/no/such.toml"],
    );
    assert!(!bad.exists());
}

#[test]
fn every_command_takes_a_user_technique() {
    let dir = tempfile::tempdir().unwrap();
    let file =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("techniques/cosine-power.toml");
    let file = file.to_str().unwrap();
    let path = |n: &str| dir.path().join(n).to_str().unwrap().to_owned();

    // figure: a panel after (e), with the expression and its value recorded.
    let fig = path("fig.png");
    let o = run(&[
        "figure",
        "--technique-file",
        file,
        "--param",
        "k=3",
        "-o",
        &fig,
        "--panel-size",
        "48",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, _) = decode_png(std::path::Path::new(&fig));
    let five = {
        let plain = path("plain.png");
        assert!(
            run(&["figure", "-o", &plain, "--panel-size", "48"])
                .status
                .success()
        );
        decode_png(std::path::Path::new(&plain)).0.width
    };
    assert!(info.width > five + 40, "{} vs {five}", info.width);
    assert_eq!(
        text_chunk(&info, "Technique").unwrap(),
        "none,harsh,estevez,chiang,dreamworks,cosine-power"
    );
    assert!(
        text_chunk(&info, "Expression")
            .unwrap()
            .contains("pow(max(ns_wi, 0), k - 1)")
    );
    assert_eq!(text_chunk(&info, "Values").unwrap(), "cosine-power: k=3");

    // figure --compare with `user` on either side.
    let cmp = path("cmp.png");
    let o = run(&[
        "figure",
        "--expr",
        "smoothstep(0, sin(alpha), ng_wi)",
        "--compare",
        "user,dreamworks",
        "-o",
        &cmp,
        "--panel-size",
        "48",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, _) = decode_png(std::path::Path::new(&cmp));
    assert_eq!(
        text_chunk(&info, "Difference").unwrap(),
        "expr - dreamworks"
    );

    // sphere: the user technique alone, or after the row.
    let one = path("one.png");
    let o = run(&[
        "sphere",
        "--technique-file",
        file,
        "-o",
        &one,
        "--size",
        "32",
        "--spp",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, _) = decode_png(std::path::Path::new(&one));
    assert_eq!(text_chunk(&info, "Technique").unwrap(), "cosine-power");
    let row = path("row.png");
    let o = run(&[
        "sphere",
        "--row",
        "--expr",
        "step(0, ng_wi)",
        "-o",
        &row,
        "--size",
        "32",
        "--spp",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let (info, _) = decode_png(std::path::Path::new(&row));
    assert_eq!(text_chunk(&info, "Technique").unwrap(), "row (a)–(e), expr");
    // The harsh cut written as an expression shades exactly like (b) harsh.
    let harsh = path("harsh.png");
    let expr = path("expr.png");
    assert!(
        run(&[
            "sphere", "-t", "harsh", "-o", &harsh, "--size", "48", "--spp", "4"
        ])
        .status
        .success()
    );
    assert!(
        run(&[
            "sphere",
            "--expr",
            "step(0, ng_wi)",
            "-o",
            &expr,
            "--size",
            "48",
            "--spp",
            "4"
        ])
        .status
        .success()
    );
    let (_, a) = decode_png(std::path::Path::new(&harsh));
    let (_, b) = decode_png(std::path::Path::new(&expr));
    let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
    assert!(differ < a.len() / 200, "{differ} bytes differ");

    // metrics: a row after the built-ins, equal to its built-in twin.
    let o = run(&[
        "metrics",
        "--expr",
        "smoothstep(0, sin(alpha), ng_wi)",
        "--preset",
        "eq3",
        "--json",
        "--size",
        "64",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rows: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), Technique::ALL.len() + 1);
    let (user, dw) = (rows.last().unwrap(), &rows[4]);
    assert_eq!(user["technique"], "expr");
    assert_eq!(dw["technique"], "dreamworks");
    for key in ["energy_kept", "band_width_deg", "loss_away_from_horizon"] {
        let (u, d) = (user[key].as_f64().unwrap(), dw[key].as_f64().unwrap());
        assert!((u - d).abs() < 1e-4, "{key}: {u} vs {d}");
    }
    let o = run(&[
        "metrics",
        "-t",
        "user",
        "--technique-file",
        file,
        "--size",
        "32",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("cosine-power"));

    // snippet: the expression translated, the values baked in.
    let o = run(&[
        "snippet",
        "--technique-file",
        file,
        "--param",
        "k=4",
        "--lang",
        "glsl",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let code = String::from_utf8_lossy(&o.stdout);
    assert!(
        code.contains("k=4")
            && code.contains("pow(")
            && code.contains("float shadow_terminator(vec3 ng"),
        "{code}"
    );

    // Mistakes: one line, exit 2.
    let bad = path("bad.png");
    assert_fails(
        &run(&["figure", "-t", "user", "-o", &bad]),
        2,
        &["'user'", "--expr"],
    );
    assert_fails(&run(&["sphere", "-o", &bad]), 2, &["--technique"]);
    // Given but not picked: a mistake, not something to ignore.
    for args in [
        vec!["export", "-t", "chiang", "--expr", "ng_wi", "-o", &bad],
        vec!["figure", "-t", "chiang", "--expr", "ng_wi", "-o", &bad],
        vec![
            "figure",
            "--compare",
            "harsh,chiang",
            "--expr",
            "ng_wi",
            "-o",
            &bad,
        ],
        vec!["sphere", "-t", "chiang", "--expr", "ng_wi", "-o", &bad],
        vec!["metrics", "-t", "chiang", "--expr", "ng_wi"],
        vec!["snippet", "-t", "chiang", "--expr", "ng_wi"],
    ] {
        assert_fails(&run(&args), 2, &["--expr/--technique-file", "-t user"]);
    }
    assert_fails(
        &run(&["snippet", "--param", "k=2", "-t", "chiang"]),
        2,
        &["--param", "--technique-file"],
    );
    assert_fails(&run(&["metrics", "-t", "phong"]), 2, &["'phong'", "user"]);
    assert_fails(
        &run(&["snippet", "--expr", "ng_wi * (1"]),
        2,
        &["column", "expected"],
    );
    assert!(!std::path::Path::new(&bad).exists());
}
