//! Failures shared by the commands: usage errors (one line on stderr, exit 2, no file
//! written), unwritable paths (exit 1), existing files left untouched, and no display.

use crate::common::{assert_fails, assert_usage_errors_leave_dir_empty, dir_is_empty, run, stderr};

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
    assert_usage_errors_leave_dir_empty(dir.path(), cases);
    let jpg = dir.path().join("x.jpg");
    let o = run(&["export", "-t", "none", "-o", jpg.to_str().unwrap()]);
    assert_fails(&o, 2, &["x.jpg", ".png, .csv or .exr"]);
    let fig_exr = dir.path().join("f.exr");
    let o = run(&["figure", "-o", fig_exr.to_str().unwrap()]);
    assert_fails(&o, 2, &["f.exr", ".png", ".csv"]);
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
