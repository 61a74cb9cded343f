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
        ("mitsuba", Technique::Estevez),
        ("mitsuba", Technique::Harsh),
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
            "harsh (bump_shadowing_term, Bump Map Correction off), estevez (",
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
    let o = run(&["snippet", "-t", "schussler", "--renderer", "cycles"]);
    assert_fails(&o, 2, &["Blender Cycles does not ship schussler"]);
}

/// `snippet --renderer` prints the renderer's own code: its constants and guards, and a
/// comment naming the source it mirrors. (tests/snippets.rs compiles them all.)
#[test]
fn snippets_follow_the_renderer() {
    let code = |args: &[&str]| stdout(&run_ok(&[&["snippet"], args].concat()));
    let scalar = code(&["-t", "dreamworks", "--renderer", "moonray-scalar"]);
    for want in [
        "lib/rendering/shading/bsdf/BsdfSlice.cc",
        "shadow_terminator_fix = Custom",
        "0.14922f",
        "0.01999f",
        "0.14944 (sin 0.15)",
    ] {
        assert!(scalar.contains(want), "{want}:\n{scalar}");
    }
    let ispc = code(&["-t", "dreamworks", "--renderer", "moonray"]);
    assert!(
        ispc.contains("BsdfSlice.ispc") && ispc.contains("0.14944f"),
        "{ispc}"
    );
    assert!(!ispc.contains("0.14922"), "{ispc}");
    let ggx = code(&["-t", "estevez", "--renderer", "moonray-scalar"]);
    assert!(
        ggx.contains("sEpsilon = FLT_EPSILON") && ggx.contains("1.1920929e-7f"),
        "{ggx}"
    );
    let cycles = code(&["-t", "estevez", "--renderer", "cycles", "--lang", "osl"]);
    for want in ["kernel/closure/bsdf.h", "sd->N", "1e-6", "vector ng"] {
        assert!(cycles.contains(want), "{want}:\n{cycles}");
    }
    // The paper's snippet of the same technique is the framework's formula, not Cycles' code.
    let paper = code(&["-t", "estevez", "--lang", "osl"]);
    assert!(
        !paper.contains("bsdf.h") && paper.contains("Formula:"),
        "{paper}"
    );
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

/// Under a profile the renderer's code has its own constants: an option none of the picked
/// techniques reads there is refused, not silently ignored.
#[test]
fn options_a_profile_does_not_read_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("dw.png");
    let out = png.to_str().unwrap();
    for (args, want) in [
        (
            vec![
                "export",
                "-t",
                "dreamworks",
                "--renderer",
                "moonray",
                "--alpha",
                "0.3",
                "-o",
                out,
            ],
            "--alpha has no effect under --renderer moonray",
        ),
        (
            vec![
                "metrics",
                "-t",
                "all",
                "--renderer",
                "moonray-scalar",
                "--preset",
                "moonray",
            ],
            "--preset has no effect under --renderer moonray-scalar",
        ),
        (
            vec![
                "snippet",
                "-t",
                "chiang",
                "--renderer",
                "moonray",
                "--no-smoothing",
            ],
            "--no-smoothing has no effect",
        ),
        (
            vec!["figure", "--renderer", "cycles", "--no-clamp", "-o", out],
            "--no-clamp has no effect under --renderer cycles",
        ),
        (
            vec![
                "metrics",
                "-t",
                "estevez",
                "--renderer",
                "cycles",
                "--offset",
                "0.7",
            ],
            "only Cycles' shading-offset reads it",
        ),
    ] {
        let o = run(&args);
        assert_fails(&o, 2, &[want]);
    }
    assert!(!png.exists());
}

/// What does read an option under a profile takes it, and the metrics say whose numbers they
/// are, with α and δ only where a technique reads them.
#[test]
fn under_a_profile_what_reads_an_option_takes_it() {
    // Cycles' shading offset reads s; a user technique α.
    run_ok(&[
        "metrics",
        "-t",
        "shading-offset",
        "--renderer",
        "cycles",
        "--offset",
        "0.7",
        "--size",
        "16",
    ]);
    run_ok(&[
        "metrics",
        "--expr",
        "smoothstep(0, sin(alpha), ng_wi)",
        "--renderer",
        "moonray",
        "--alpha",
        "0.1",
        "--size",
        "16",
    ]);
    let text = stdout(&run_ok(&[
        "metrics",
        "-t",
        "all",
        "--renderer",
        "moonray",
        "--size",
        "16",
    ]));
    assert!(
        text.starts_with("as MoonRay (ISPC) ships it, guard"),
        "{text}"
    );
    let json = stdout(&run_ok(&[
        "metrics",
        "-t",
        "dreamworks",
        "--renderer",
        "moonray",
        "--size",
        "16",
        "--json",
    ]));
    let rows: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(rows[0]["renderer"], "moonray");
    assert!(rows[0].get("alpha").is_none(), "{json}");
}

/// The refusal names each shipped technique with the renderer's own name for it, so a TD who
/// types MoonRay's "off" finds `none`.
#[test]
fn a_refusal_names_the_renderers_own_modes() {
    let o = run(&["metrics", "-t", "off", "--renderer", "moonray"]);
    assert_fails(
        &o,
        2,
        &["does not ship harsh", "none (shadow_terminator_fix = Off)"],
    );
    let o = run(&["metrics", "-t", "cycles", "--renderer", "cycles"]);
    assert_fails(
        &o,
        2,
        &[
            "does not ship estevez-smooth",
            "Cycles' own term is estevez here",
        ],
    );
}

#[test]
fn mitsuba_ships_its_two_modes_and_no_geometry_offset() {
    let o = run(&[
        "export",
        "-t",
        "chiang",
        "--renderer",
        "mitsuba",
        "-o",
        "x.csv",
    ]);
    assert_fails(
        &o,
        2,
        &[
            "Mitsuba 3 does not ship chiang",
            "harsh (normalmap or bumpmap, use_shadowing_function = false)",
            "estevez (normalmap or bumpmap, use_shadowing_function = true",
        ],
    );
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m.exr");
    let render = |extra: &[&str]| {
        let mut args = vec![
            "render",
            "--mesh",
            "assets/icosphere-2.obj",
            "--renderer",
            "mitsuba",
            "-t",
            "estevez",
            "--size",
            "16",
            "-o",
            out.to_str().unwrap(),
        ];
        args.extend(extra);
        run(&args)
    };
    assert_fails(
        &render(&["--geometry-offset"]),
        2,
        &["--geometry-offset", "Mitsuba 3 has no geometry offset"],
    );
    assert!(!out.exists());
    // Without it the render is written, its pipeline named in the metadata.
    let o = render(&["--spp", "1"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = std::fs::read(&out).unwrap();
    let text = String::from_utf8_lossy(&bytes);
    assert!(
        text.contains("shadow rays start just off the facet, on the light's side"),
        "the EXR names Mitsuba's pipeline"
    );
}
