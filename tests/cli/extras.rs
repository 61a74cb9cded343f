//! The extra panels (f)–(i) and the `--offset` flag of the shading-offset technique, across
//! `figure`, `export` and `sphere`.

use crate::common::{assert_chunk, assert_fails, csv_values, decode_png, run, run_ok, text_chunk};
use terminator_core::{Field, GridSize, Params, Quantity, Technique};

#[test]
fn extra_panels_and_the_shading_offset_flag() {
    let dir = tempfile::tempdir().unwrap();
    let fig = dir.path().join("ext.png");
    run_ok(&[
        "figure",
        "-o",
        fig.to_str().unwrap(),
        "--extras",
        "--panel-size",
        "48",
        "--offset",
        "0.8",
    ]);
    let (info, _) = decode_png(&fig);
    assert_chunk(
        &info,
        "Technique",
        "none,harsh,estevez,chiang,dreamworks,sine,schussler,shading-offset,estevez-smooth",
    );
    assert!(
        text_chunk(&info, "Parameters")
            .unwrap()
            .contains("offset=0.8")
    );
    let csv = dir.path().join("so.csv");
    run_ok(&[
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
    let p = Params {
        offset: 1.0,
        ..Params::default()
    };
    let grid =
        Field::new(Technique::ShadingOffset, p, Quantity::G).evaluate(GridSize::square(4).unwrap());
    let values = csv_values(&csv);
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
    run_ok(&[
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
    let (info, _) = decode_png(&row);
    assert_chunk(&info, "Technique", "row (a)–(i)");
    assert!(info.width > 9 * 32);
}
