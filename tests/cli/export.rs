//! `export`: the PNG, CSV and EXR files it writes, decoded and checked against the core.

use crate::common::{assert_chunk, decode_png_sized, run_ok, text_chunk};
use terminator_core::{Colormap, Field, GridSize, Params, Quantity, Technique};

#[test]
fn export_png_holds_the_core_colours_and_records_its_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dw.png");
    run_ok(&[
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
    let (info, rgb) = decode_png_sized(&path, 64, 32);
    assert_eq!(info.color_type, png::ColorType::Rgb);
    assert!(info.srgb.is_some());
    assert_chunk(&info, "Technique", "dreamworks");
    assert_chunk(&info, "Quantity", "shaded");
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
    run_ok(&[
        "export",
        "-t",
        "cosine",
        "-o",
        path.to_str().unwrap(),
        "--size",
        "8x4",
        "--no-smoothing",
    ]);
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
    run_ok(&[
        "export",
        "-t",
        "ggx",
        "-o",
        path.to_str().unwrap(),
        "--size",
        "16x8",
        "--no-clamp",
    ]);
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

/// `--window`: the grid's cells lie inside the window, placed in f64 (the CSV's x and y keep
/// their digits), the colours are the core's over that window, and the file says so.
#[test]
fn export_a_window_of_the_square() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("w.csv");
    let window = "0.4:0.40001,1.17079:1.17081";
    run_ok(&[
        "export",
        "-t",
        "harsh",
        "--window",
        window,
        "--size",
        "8x4",
        "-o",
        csv.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 32);
    let w: terminator_core::Window = window.parse().unwrap();
    for r in &rows {
        assert!(
            w.x0 < r[0] && r[0] < w.x1 && w.y0 < r[1] && r[1] < w.y1,
            "{r:?}"
        );
        // The cut exactly at the horizon x + y = π/2 (1.5707963…).
        let above = r[0] + r[1] < std::f64::consts::FRAC_PI_2;
        assert_eq!(r[2] == 1.0, above, "{r:?}");
    }
    let xs: std::collections::BTreeSet<u64> = rows.iter().map(|r| r[0].to_bits()).collect();
    assert_eq!(xs.len(), 8, "eight distinct columns 1.25e-6 apart");
    let png = dir.path().join("w.png");
    run_ok(&[
        "export",
        "-t",
        "chiang",
        "--window",
        window,
        "--size",
        "16",
        "-o",
        png.to_str().unwrap(),
    ]);
    let (info, rgb) = decode_png_sized(&png, 16, 16);
    let recorded = text_chunk(&info, "Window").unwrap();
    assert!(recorded.contains("0.4:0.40001"), "{recorded}");
    let size = GridSize::square(16).unwrap().with_window(w);
    let grid = Field::new(Technique::Chiang, Params::default(), Quantity::G).evaluate(size);
    let lut = Colormap::Viridis.lut();
    for (n, &v) in grid.values.iter().enumerate() {
        assert_eq!(rgb[n * 3..n * 3 + 3], lut.color(v), "cell {n}");
    }
}
