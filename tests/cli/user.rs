//! User-defined techniques (`--expr`, `--technique-file`, `--param`) in every command: what
//! they write, that they match their built-in twins, and the mistakes they are refused for.

use crate::common::{
    assert_chunk, assert_fails, csv_values, decode_png, example_technique, json_rows, run, run_ok,
    stderr, text_chunk,
};
use std::path::Path;
use terminator_core::{Field, GridSize, Params, Quantity, Technique};

#[test]
fn export_user_defined_techniques() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("u.csv");
    // Eq. 3 by hand equals the built-in dreamworks with δ = 0.
    run_ok(&[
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
    let got = csv_values(&csv);
    let p = Params::default().with_preset(terminator_core::Preset::Eq3);
    let want =
        Field::new(Technique::DreamWorks, p, Quantity::G).evaluate(GridSize::new(16, 8).unwrap());
    assert!(
        got.iter()
            .zip(&want.values)
            .all(|(a, b)| (a - b).abs() < 1e-5)
    );
    // A technique file with a declared parameter set from the command line.
    let file = example_technique("cosine-power.toml");
    let png = dir.path().join("u.png");
    run_ok(&[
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
    let (info, _) = decode_png(&png);
    assert!(
        text_chunk(&info, "Technique")
            .unwrap()
            .contains("cosine-power")
    );
    // Clamped values are reported, not hidden.
    let o = run_ok(&[
        "export",
        "--expr",
        "2 * ng_wi - 0.5",
        "-o",
        csv.to_str().unwrap(),
        "--size",
        "8",
    ]);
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
    let file = example_technique("cosine-power.toml");
    let file = file.to_str().unwrap();
    let path = |n: &str| dir.path().join(n).to_str().unwrap().to_owned();
    figure_takes_it(&path, file);
    sphere_takes_it(&path, file);
    metrics_takes_it(file);
    snippet_takes_it(file);
    user_mistakes_are_refused(&path);
}

/// `figure`: the user technique as a panel after (e), and on either side of `--compare`.
fn figure_takes_it(path: &dyn Fn(&str) -> String, file: &str) {
    // A panel after (e), with the expression and its value recorded.
    let fig = path("fig.png");
    run_ok(&[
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
    let (info, _) = decode_png(&fig);
    let five = {
        let plain = path("plain.png");
        run_ok(&["figure", "-o", &plain, "--panel-size", "48"]);
        decode_png(&plain).0.width
    };
    assert!(info.width > five + 40, "{} vs {five}", info.width);
    assert_chunk(
        &info,
        "Technique",
        "none,harsh,estevez,chiang,dreamworks,cosine-power",
    );
    assert!(
        text_chunk(&info, "Expression")
            .expect("an Expression chunk")
            .contains("pow(max(ns_wi, 0), k - 1)")
    );
    assert_chunk(&info, "Values", "cosine-power: k=3");

    // figure --compare with `user` on either side.
    let cmp = path("cmp.png");
    run_ok(&[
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
    let (info, _) = decode_png(&cmp);
    assert_chunk(&info, "Difference", "expr - dreamworks");
}

/// `sphere`: the user technique alone or after the row, shading like its built-in twin.
fn sphere_takes_it(path: &dyn Fn(&str) -> String, file: &str) {
    let one = path("one.png");
    run_ok(&[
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
    let (info, _) = decode_png(&one);
    assert_chunk(&info, "Technique", "cosine-power");
    let row = path("row.png");
    run_ok(&[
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
    let (info, _) = decode_png(&row);
    assert_chunk(&info, "Technique", "row (a)–(e), expr");
    // The harsh cut written as an expression shades exactly like (b) Harsh.
    let harsh = path("harsh.png");
    let expr = path("expr.png");
    run_ok(&[
        "sphere", "-t", "harsh", "-o", &harsh, "--size", "48", "--spp", "4",
    ]);
    run_ok(&[
        "sphere",
        "--expr",
        "step(0, ng_wi)",
        "-o",
        &expr,
        "--size",
        "48",
        "--spp",
        "4",
    ]);
    let (_, a) = decode_png(&harsh);
    let (_, b) = decode_png(&expr);
    let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
    assert!(differ < a.len() / 200, "{differ} bytes differ");
}

/// `metrics`: the user technique as a row after the built-ins, equal to its built-in twin.
fn metrics_takes_it(file: &str) {
    let o = run_ok(&[
        "metrics",
        "--expr",
        "smoothstep(0, sin(alpha), ng_wi)",
        "--preset",
        "eq3",
        "--json",
        "--size",
        "64",
    ]);
    let rows = json_rows(&o);
    assert_eq!(rows.len(), Technique::ALL.len() + 1);
    let (user, dw) = (rows.last().expect("a user row"), &rows[4]);
    assert_eq!(user["technique"], "expr");
    assert_eq!(dw["technique"], "dreamworks");
    for key in ["energy_kept", "band_width_deg", "loss_away_from_horizon"] {
        let (u, d) = (
            user[key].as_f64().expect("a number"),
            dw[key].as_f64().expect("a number"),
        );
        assert!((u - d).abs() < 1e-4, "{key}: {u} vs {d}");
    }
    let o = run_ok(&[
        "metrics",
        "-t",
        "user",
        "--technique-file",
        file,
        "--size",
        "32",
    ]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("cosine-power"));
}

/// `snippet`: the user technique translated, with its parameter values baked in.
fn snippet_takes_it(file: &str) {
    let o = run_ok(&[
        "snippet",
        "--technique-file",
        file,
        "--param",
        "k=4",
        "--lang",
        "glsl",
    ]);
    let code = String::from_utf8_lossy(&o.stdout);
    assert!(
        code.contains("k=4")
            && code.contains("pow(")
            && code.contains("float shadow_terminator(vec3 ng"),
        "{code}"
    );
}

/// Mistakes with user techniques, in every command: one line on stderr, exit 2, no file.
fn user_mistakes_are_refused(path: &dyn Fn(&str) -> String) {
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
    assert!(!Path::new(&bad).exists());
}

/// Every command that evaluates a user technique says how many of its values left [0, 1] and
/// were clamped: `x` reaches π/2 at the right edge of the square, so a tenth or more of it does.
#[test]
fn every_command_reports_clamped_cells() {
    let dir = tempfile::tempdir().unwrap();
    let out = |name: &str| dir.path().join(name).display().to_string();
    let (png, csv, sphere) = (out("e.png"), out("f.csv"), out("s.png"));
    let runs: [Vec<&str>; 4] = [
        vec!["export", "--expr", "x", "-o", &png, "--size", "64"],
        vec![
            "figure",
            "--expr",
            "x",
            "-t",
            "user",
            "-o",
            &csv,
            "--panel-size",
            "32",
        ],
        vec!["metrics", "--expr", "x", "-t", "user", "--size", "64"],
        vec![
            "sphere", "--expr", "x", "-o", &sphere, "--size", "32", "--spp", "1",
        ],
    ];
    for args in runs {
        let o = run_ok(&args);
        let err = stderr(&o);
        assert!(
            err.contains("note: expr:") && err.contains("clamped into [0, 1]"),
            "{args:?}: {err}"
        );
    }
    // A technique that stays in range says nothing.
    let o = run_ok(&[
        "metrics",
        "--expr",
        "max(ng_wi, 0)",
        "-t",
        "user",
        "--size",
        "32",
    ]);
    assert!(!stderr(&o).contains("clamped"), "{}", stderr(&o));
}
