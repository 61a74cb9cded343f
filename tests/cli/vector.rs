//! Annotated figures as SVG and PDF: the same layout as the PNG, read back by the tools a
//! researcher's pipeline uses (poppler's `pdftoppm`, `pdftotext`, `pdfinfo` and `pdffonts`;
//! librsvg's `rsvg-convert`; `.ci/install-deps.sh` installs both), so a figure that lost its
//! text, its fonts, its heatmaps or its settings fails here.

// The helpers below run only inside tests, where a failed unwrap is a failed test.
#![allow(clippy::unwrap_used)]

use crate::common::{assert_fails, dir_is_empty, run, run_ok};
use base64::Engine;
use image::RgbImage;
use std::path::Path;
use std::process::Command;
use terminator_core::export::Montage;
use terminator_core::export::montage::panel_origin;
use terminator_core::{Colormap, Params, Quantity};

/// Runs a tool CI installs; a missing tool fails the test with what to install.
#[track_caller]
fn tool(name: &str, args: &[&str]) -> String {
    let out = Command::new(name).args(args).output().unwrap_or_else(|e| {
        panic!(
            "{name} did not run ({e}): install poppler-utils and librsvg2-bin (.ci/install-deps.sh)"
        )
    });
    assert!(
        out.status.success(),
        "{name} {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn rgb(path: &Path) -> RgbImage {
    image::open(path).expect("decodes").to_rgb8()
}

/// The PDF's page rendered at 96 dpi, one pixel a canvas pixel, by poppler's cairo renderer
/// (`pdftoppm` smooths images drawn at less than four times their size; cairo draws them
/// pixel for pixel, as they are marked: no interpolation).
fn pdf_pixels(pdf: &Path) -> RgbImage {
    let stem = pdf.with_extension("");
    tool(
        "pdftocairo",
        &[
            "-png",
            "-r",
            "96",
            "-singlefile",
            pdf.to_str().unwrap(),
            stem.to_str().unwrap(),
        ],
    );
    rgb(&stem.with_extension("png"))
}

/// The SVG rendered by librsvg at its own size.
fn svg_pixels(svg: &Path) -> RgbImage {
    let png = svg.with_extension("svg.png");
    tool(
        "rsvg-convert",
        &[svg.to_str().unwrap(), "-o", png.to_str().unwrap()],
    );
    rgb(&png)
}

/// Each panel's heatmap, a pixel in from its frame, against the PNG's: the share of pixels
/// further than `tol` from it is at most `most`.
#[track_caller]
fn heatmaps_match(
    what: &str,
    png: &RgbImage,
    other: &RgbImage,
    m: &Montage,
    (tol, most): (u8, f64),
) {
    assert_eq!(png.dimensions(), other.dimensions(), "{what}: size");
    let n = m.panel_size;
    for p in 0..m.techniques.len() {
        let (x0, y0) = panel_origin(m, p);
        let mut off = 0;
        for y in y0 + 1..y0 + n - 1 {
            for x in x0 + 1..x0 + n - 1 {
                let (a, b) = (png.get_pixel(x, y).0, other.get_pixel(x, y).0);
                off += usize::from((0..3).any(|c| a[c].abs_diff(b[c]) > tol));
            }
        }
        let share = off as f64 / f64::from((n - 2) * (n - 2));
        assert!(
            share <= most,
            "{what}: panel {p}: {:.2} % of pixels differ",
            share * 100.0
        );
    }
}

/// The images a PDF embeds, as `pdfimages` extracts them at their own resolution.
fn pdf_images(pdf: &Path) -> Vec<RgbImage> {
    let dir = pdf.with_extension("images");
    std::fs::create_dir_all(&dir).unwrap();
    let prefix = dir.join("im");
    tool(
        "pdfimages",
        &["-png", pdf.to_str().unwrap(), prefix.to_str().unwrap()],
    );
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    names.sort();
    names.iter().map(|p| rgb(p)).collect()
}

/// Outside the heatmaps, only text may differ: few pixels in all.
#[track_caller]
fn mostly_equal(what: &str, png: &RgbImage, other: &RgbImage, most: f64) {
    let differ = png
        .pixels()
        .zip(other.pixels())
        .filter(|(a, b)| (0..3).any(|c| a.0[c].abs_diff(b.0[c]) > 48))
        .count();
    let share = differ as f64 / f64::from(png.width() * png.height());
    assert!(
        share < most,
        "{what}: {:.2} % of pixels differ",
        share * 100.0
    );
}

#[test]
fn figure_1_as_pdf_is_the_png_with_vector_text_in_embedded_fonts() {
    let dir = tempfile::tempdir().unwrap();
    let (png, pdf) = (dir.path().join("f.png"), dir.path().join("f.pdf"));
    for out in [&png, &pdf] {
        run_ok(&[
            "figure",
            "--panel-size",
            "96",
            "--out",
            out.to_str().unwrap(),
        ]);
    }
    let m = Montage::figure_1(Params::default(), Quantity::G, Colormap::Viridis, 96).unwrap();
    let (png_px, pdf_px) = (rgb(&png), pdf_pixels(&pdf));
    heatmaps_match("pdf", &png_px, &pdf_px, &m, (2, 0.0));
    // The same glyphs from the same font outlines, rasterised by another renderer.
    mostly_equal("pdf", &png_px, &pdf_px, 0.06);
    // Embedded at full grid resolution: each panel's image is the PNG's panel, pixel for
    // pixel, then the colour bar.
    let images = pdf_images(&pdf);
    assert_eq!(images.len(), 6, "five heatmaps and the colour bar");
    for (p, image) in images.iter().take(5).enumerate() {
        let (x0, y0) = panel_origin(&m, p);
        let panel = image::imageops::crop_imm(&png_px, x0, y0, 96, 96).to_image();
        assert_eq!(image, &panel, "panel {p}");
    }

    let text = tool("pdftotext", &[pdf.to_str().unwrap(), "-"]);
    for want in [
        "(a) None",
        "(e) DreamWorks",
        "α = 0.05 rad",
        "π/2",
        "π/4",
        "0.5",
    ] {
        assert!(text.contains(want), "{want} in {text}");
    }
    let fonts = tool("pdffonts", &[pdf.to_str().unwrap()]);
    let ubuntu = fonts
        .lines()
        .find(|l| l.contains("+Ubuntu-Light"))
        .expect(&fonts);
    assert!(ubuntu.contains("CID TrueType"), "{ubuntu}");
    let flags: Vec<&str> = ubuntu.split_whitespace().skip(4).take(3).collect();
    assert_eq!(
        flags,
        ["yes", "yes", "yes"],
        "embedded, subset, unicode: {ubuntu}"
    );
    let info = tool("pdfinfo", &[pdf.to_str().unwrap()]);
    assert!(info.contains("Deshmukh & Green 2020, Figure 1"), "{info}");
    assert!(info.contains("Parameters: alpha=0.05 delta=0.1"), "{info}");
    assert!(!info.contains('{'), "readable metadata, not a dump: {info}");
}

#[test]
fn figures_as_svg_hold_text_images_at_grid_resolution_and_settings() {
    let dir = tempfile::tempdir().unwrap();
    let (png, svg) = (dir.path().join("c.png"), dir.path().join("c.svg"));
    for out in [&png, &svg] {
        run_ok(&[
            "figure",
            "--compare",
            "chiang,dreamworks",
            "--panel-size",
            "80",
            "--out",
            out.to_str().unwrap(),
        ]);
    }
    let doc = std::fs::read_to_string(&svg).unwrap();
    for want in [
        "(d) Chiang",
        "(e) DreamWorks",
        "Chiang − DreamWorks",
        "A − B",
        "π/4",
    ] {
        assert!(doc.contains(want), "{want}");
    }
    assert!(doc.contains("<desc>") && doc.contains("Parameters: alpha=0.05 delta=0.1"));
    assert!(doc.contains("Difference: chiang - dreamworks"));
    // Three heatmaps at 80² cells and two colour bars, each a PNG of its own pixels.
    let images: Vec<RgbImage> = doc
        .split("data:image/png;base64,")
        .skip(1)
        .map(|rest| {
            let b64 = &rest[..rest.find('"').unwrap()];
            let bytes = base64::engine::general_purpose::STANDARD
                .decode(b64)
                .unwrap();
            image::load_from_memory(&bytes).unwrap().to_rgb8()
        })
        .collect();
    let heatmaps = images.iter().filter(|i| i.dimensions() == (80, 80)).count();
    assert_eq!((images.len(), heatmaps), (5, 3));

    let a = terminator_core::TechniqueRef::from(terminator_core::Technique::Chiang);
    let b = terminator_core::TechniqueRef::from(terminator_core::Technique::DreamWorks);
    let m = Montage::compare(a, b, Params::default(), Quantity::G, Colormap::Viridis, 80).unwrap();
    let (png_px, svg_px) = (rgb(&png), svg_pixels(&svg));
    heatmaps_match("svg", &png_px, &svg_px, &m, (2, 0.0));
    let heatmaps = images.iter().filter(|i| i.dimensions() == (80, 80));
    for (p, image) in heatmaps.take(m.techniques.len()).enumerate() {
        let (x0, y0) = panel_origin(&m, p);
        let panel = image::imageops::crop_imm(&png_px, x0, y0, 80, 80).to_image();
        assert_eq!(image, &panel, "panel {p}");
    }
}

#[test]
fn a_zoomed_figure_and_the_sphere_row_as_vector_files() {
    let dir = tempfile::tempdir().unwrap();
    let zoom = dir.path().join("zoom.pdf");
    run_ok(&[
        "figure",
        "-t",
        "dreamworks",
        "--window",
        "1.0:1.02,0.55:0.57",
        "--panel-size",
        "64",
        "--out",
        zoom.to_str().unwrap(),
    ]);
    let text = tool("pdftotext", &[zoom.to_str().unwrap(), "-"]);
    assert!(text.contains("window x 1 to 1.02"), "{text}");
    assert!(text.contains("57.3°") || text.contains("57.9°"), "{text}");

    for ext in ["png", "svg", "pdf"] {
        let out = dir.path().join(format!("row.{ext}"));
        let o = run_ok(&[
            "sphere",
            "--row",
            "--size",
            "96",
            "--spp",
            "1",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(crate::common::stdout(&o).contains("row (a)–(e)"));
    }
    // The spheres and close-ups are one embedded image, the PNG's pixels wherever no label,
    // caption or square is drawn over them; the page renders at the PNG's size.
    let png_px = rgb(&dir.path().join("row.png"));
    let images = pdf_images(&dir.path().join("row.pdf"));
    assert_eq!(images.len(), 1);
    assert_eq!(images[0].dimensions(), png_px.dimensions());
    let same = images[0]
        .pixels()
        .zip(png_px.pixels())
        .filter(|(a, b)| a == b)
        .count();
    let share = same as f64 / f64::from(png_px.width() * png_px.height());
    assert!(
        share > 0.85,
        "{:.1} % of the row's pixels are the PNG's",
        share * 100.0
    );
    let pdf_px = pdf_pixels(&dir.path().join("row.pdf"));
    assert_eq!(png_px.dimensions(), pdf_px.dimensions());
    let text = tool(
        "pdftotext",
        &[dir.path().join("row.pdf").to_str().unwrap(), "-"],
    );
    assert!(
        text.contains("(c) Conty Estevez") && text.contains("close-ups"),
        "{text}"
    );
    let info = tool("pdfinfo", &[dir.path().join("row.pdf").to_str().unwrap()]);
    assert!(
        info.contains("Surface: bumps") || info.contains("Surface:"),
        "{info}"
    );
    assert!(!info.contains('{'), "{info}");
    let doc = std::fs::read_to_string(dir.path().join("row.svg")).unwrap();
    assert!(doc.contains("(e) DreamWorks") && doc.contains("Light: azimuth="));
}

#[test]
fn vector_formats_only_where_a_figure_is_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(&[
        "export",
        "-t",
        "chiang",
        "--out",
        dir.path().join("a.svg").to_str().unwrap(),
    ]);
    assert_fails(&o, 2, &["a.svg", ".png, .csv or .exr", "figure"]);
    let o = run(&[
        "figure",
        "--out",
        dir.path().join("a.eps").to_str().unwrap(),
    ]);
    assert_fails(&o, 2, &["a.eps", ".png, .svg or .pdf"]);
    assert!(dir_is_empty(dir.path()));
}
