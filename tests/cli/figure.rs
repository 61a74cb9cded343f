//! `figure`: the labelled montage of the paper's row, a single technique, and `--compare`.

use crate::common::{assert_chunk, assert_fails, decode_png, run, run_ok, stdout, text_chunk};
use terminator_core::{Field, GridSize, Params, Quantity, Technique};

#[test]
fn figure_writes_a_labelled_montage() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fig.png");
    run_ok(&[
        "figure",
        "--out",
        path.to_str().unwrap(),
        "--panel-size",
        "64",
        "--preset",
        "moonray",
    ]);
    let (info, _) = decode_png(&path);
    assert!(
        info.width > 5 * 64 && info.height > 64,
        "{}x{}",
        info.width,
        info.height
    );
    assert_chunk(&info, "Technique", "none,harsh,estevez,chiang,dreamworks");
    assert!(
        text_chunk(&info, "Parameters")
            .unwrap()
            .contains("alpha=0.0199")
    );
}

#[test]
fn figure_single_and_compare() {
    let dir = tempfile::tempdir().unwrap();
    let one = dir.path().join("one.png");
    run_ok(&[
        "figure",
        "-o",
        one.to_str().unwrap(),
        "-t",
        "ggx",
        "--panel-size",
        "64",
    ]);
    let (info, _) = decode_png(&one);
    assert_chunk(&info, "Technique", "estevez");
    let cmp = dir.path().join("cmp.png");
    run_ok(&[
        "figure",
        "-o",
        cmp.to_str().unwrap(),
        "--compare",
        "dreamworks,chiang",
        "--panel-size",
        "64",
    ]);
    let (info2, _) = decode_png(&cmp);
    assert_chunk(&info2, "Difference", "dreamworks - chiang");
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
fn figure_writes_its_panels_as_csv_columns() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cmp.csv");
    let args = [
        "figure",
        "--compare",
        "dreamworks,chiang",
        "--panel-size",
        "32",
    ];
    let o = run_ok(&[&args[..], &["-o", path.to_str().unwrap()]].concat());
    assert!(stdout(&o).contains("32 cell panels"), "{}", stdout(&o));
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("x,y,dreamworks,chiang,dreamworks_minus_chiang")
    );
    let rows: Vec<Vec<f32>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 32 * 32);
    let size = GridSize::square(32).unwrap();
    let dw = Field::new(Technique::DreamWorks, Params::default(), Quantity::G).evaluate(size);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r[2], dw.values[k], "row {k}");
        assert!((r[2] - r[3] - r[4]).abs() < 1e-6, "row {k}: {r:?}");
    }
    // Figure 1 as CSV: a column per panel, (f)–(i) with --extras.
    let fig = dir.path().join("fig.csv");
    run_ok(&[
        "figure",
        "--extras",
        "--panel-size",
        "32",
        "-o",
        fig.to_str().unwrap(),
    ]);
    let header = std::fs::read_to_string(&fig).unwrap();
    assert_eq!(
        header.lines().next(),
        Some(
            "x,y,none,harsh,estevez,chiang,dreamworks,sine,schussler,shading-offset,estevez-smooth"
        )
    );
}

/// `figure --window`: the panels show the window, the caption and metadata name it, and a
/// window outside the square is one line and exit 2 with nothing written.
#[test]
fn figure_of_a_window() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("zoom.png");
    let o = run_ok(&[
        "figure",
        "-t",
        "dreamworks",
        "--window",
        "0.9:0.92,0.62:0.68",
        "--panel-size",
        "128",
        "-o",
        png.to_str().unwrap(),
    ]);
    assert!(stdout(&o).contains("dreamworks"), "{}", stdout(&o));
    let (info, _) = decode_png(&png);
    assert!(text_chunk(&info, "Window").unwrap().contains("0.9:0.92"));
    // The zoomed figure differs from the whole square's at the same size.
    let whole = dir.path().join("whole.png");
    run_ok(&[
        "figure",
        "-t",
        "dreamworks",
        "--panel-size",
        "128",
        "-o",
        whole.to_str().unwrap(),
    ]);
    assert_ne!(decode_png(&whole).1, decode_png(&png).1);
    let csv = dir.path().join("zoom.csv");
    run_ok(&[
        "figure",
        "--window",
        "0.5:0.7,0.8:1.1",
        "--panel-size",
        "32",
        "-o",
        csv.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let first: Vec<f64> = text
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .take(2)
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        (0.5..0.7).contains(&first[0]) && (0.8..1.1).contains(&first[1]),
        "{first:?}"
    );
    for bad in ["0:2,0:1", "0.5:0.4,0:1", "0.5,0.6", "0.5:0.500001,0:1"] {
        let out = dir.path().join("bad.png");
        let o = run(&["figure", "--window", bad, "-o", out.to_str().unwrap()]);
        assert_fails(&o, 2, &["invalid window", "X0:X1,Y0:Y1"]);
        assert!(!out.exists());
    }
}
