//! `--renderer`: every command evaluates a technique as the renderer ships it, refuses one it
//! does not ship with the list of what it does, and defaults to the paper's framework.

use crate::common::{assert_fails, csv_values, run, run_ok, stdout};
use terminator_core::renderer::{Dots, Renderer};
use terminator_core::{GridSize, Params, Technique};

#[test]
fn an_export_under_a_renderer_is_that_renderers_term_at_every_cell() {
    let dir = tempfile::tempdir().unwrap();
    for (r, t) in [
        ("moonray", Technique::DreamWorks),
        ("moonray-scalar", Technique::DreamWorks),
        ("cycles", Technique::Estevez),
        ("moonray", Technique::Chiang),
    ] {
        let out = dir.path().join(format!("{r}-{}.csv", t.id()));
        run_ok(&[
            "export",
            "-t",
            t.id(),
            "--renderer",
            r,
            "--size",
            "48",
            "-o",
            out.to_str().unwrap(),
        ]);
        let values = csv_values(&out);
        let size = GridSize::square(48).unwrap();
        let renderer: Renderer = r.parse().unwrap();
        let p = Params {
            renderer,
            ..Params::default()
        };
        assert_eq!(values.len(), 48 * 48);
        for j in 0..48 {
            for i in 0..48 {
                let point = size.point(i, j);
                let want = renderer.g(t, Dots::planar(point), &p).unwrap();
                let got = values[(j * 48 + i) as usize];
                assert!(
                    (got - want).abs() < 1e-6,
                    "{r} {t:?} at ({i}, {j}): {got} vs {want}"
                );
            }
        }
    }
    // The two MoonRay paths give different files for the custom fix.
    let a = csv_values(dir.path().join("moonray-dreamworks.csv"));
    let b = csv_values(dir.path().join("moonray-scalar-dreamworks.csv"));
    assert!(a.iter().zip(&b).any(|(x, y)| (x - y).abs() > 1e-4));
}

#[test]
fn a_technique_the_renderer_does_not_ship_is_refused_with_what_it_ships() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.csv");
    let png = dir.path().join("x.png");
    let o = run(&[
        "export",
        "-t",
        "dreamworks",
        "--renderer",
        "cycles",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_fails(
        &o,
        2,
        &[
            "Blender Cycles does not ship dreamworks",
            "harsh, estevez, chiang, shading-offset",
        ],
    );
    assert!(!out.exists());
    let o = run(&[
        "sphere",
        "-t",
        "schussler",
        "--renderer",
        "moonray",
        "-o",
        png.to_str().unwrap(),
    ]);
    assert_fails(&o, 2, &["MoonRay (ISPC) does not ship schussler"]);
    let o = run(&["metrics", "--technique", "all", "--renderer", "arnold"]);
    assert_fails(&o, 2, &["'arnold'", "moonray-scalar"]);
    let o = run(&["snippet", "-t", "chiang", "--renderer", "moonray"]);
    assert_fails(&o, 2, &["--renderer", "snippet"]);
}

#[test]
fn all_and_the_figure_are_what_the_renderer_ships() {
    let o = run_ok(&[
        "metrics",
        "--technique",
        "all",
        "--renderer",
        "cycles",
        "--size",
        "32",
        "--json",
    ]);
    let rows: Vec<serde_json::Value> = serde_json::from_str(&stdout(&o)).unwrap();
    let ids: Vec<&str> = rows
        .iter()
        .map(|r| r["technique"].as_str().unwrap())
        .collect();
    assert_eq!(ids, ["harsh", "estevez", "chiang", "shading-offset"]);
    let dir = tempfile::tempdir().unwrap();
    let fig = dir.path().join("f.png");
    let o = run_ok(&[
        "figure",
        "--renderer",
        "moonray",
        "--panel-size",
        "64",
        "-o",
        fig.to_str().unwrap(),
    ]);
    assert!(stdout(&o).contains("Figure 1"), "{}", stdout(&o));
    // The paper's numbers stay the default.
    let a = run_ok(&["metrics", "-t", "dreamworks", "--size", "32"]);
    let b = run_ok(&[
        "metrics",
        "-t",
        "dreamworks",
        "--size",
        "32",
        "--renderer",
        "paper",
    ]);
    assert_eq!(stdout(&a), stdout(&b));
    let c = run_ok(&[
        "metrics",
        "-t",
        "dreamworks",
        "--size",
        "32",
        "--renderer",
        "moonray",
    ]);
    assert_ne!(stdout(&a), stdout(&c));
}
