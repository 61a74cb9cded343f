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

/// Options that cannot both apply are refused, not silently ignored; α + δ is checked as typed;
/// a size that starts with '-' is still named as --size's value.
#[test]
fn conflicting_options_and_values_as_typed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    let out = out.to_str().unwrap();
    let power = crate::common::example_technique("cosine-power.toml");
    let power = power.to_str().unwrap();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec!["sphere", "--row", "-t", "chiang", "-o", out],
            vec!["--row", "--technique"],
        ),
        (
            vec!["figure", "-t", "chiang", "--extras", "-o", out],
            vec!["--extras"],
        ),
        (
            vec!["figure", "--compare", "none,harsh", "--extras", "-o", out],
            vec!["--extras"],
        ),
        (
            vec!["sphere", "-t", "chiang", "--extras", "-o", out],
            vec!["--extras", "--row"],
        ),
        (
            vec![
                "export",
                "--technique-file",
                power,
                "--param",
                "k=2",
                "--param",
                "k=3",
                "-o",
                out,
            ],
            vec!["k", "twice"],
        ),
        (
            // An expression declares no parameters: a value for one is refused, not ignored.
            vec!["export", "--expr", "ng_wi", "--param", "k=2", "-o", out],
            vec!["'k'", "declares no parameters"],
        ),
        (
            // 1 + 0.57079634 = 1.57079634 > π/2, though its f32 rounding is not.
            vec![
                "export",
                "-t",
                "none",
                "--alpha",
                "1",
                "--delta",
                "0.57079634",
                "-o",
                out,
            ],
            vec!["1.57079634", "π/2"],
        ),
        (
            vec!["export", "-t", "none", "--size", "-3x4", "-o", out],
            vec!["--size", "'-3x4'"],
        ),
        (
            vec!["figure", "--panel-size", "31", "-o", out],
            vec!["panel size 31", "32 to 2048"],
        ),
    ];
    assert_usage_errors_leave_dir_empty(dir.path(), cases);
}

/// Hostile expressions and technique files: bounded, one line each (the expression shortened),
/// exit 2 for what was asked and 1 for files that cannot be read, never a crash.
#[test]
fn hostile_expressions_and_technique_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    let out = out.to_str().unwrap();
    let sum = vec!["x"; 30_000].join("+");
    for command in ["export", "figure", "sphere", "metrics", "snippet"] {
        let mut args = vec![command, "--expr", sum.as_str()];
        if command != "metrics" && command != "snippet" {
            args.extend(["-o", out]);
        }
        let o = run(&args);
        assert_fails(&o, 2, &["characters long", "16384"]);
        assert!(stderr(&o).len() < 300, "{}", stderr(&o));
    }
    let calls = "sin(".repeat(32) + "x" + &")".repeat(32);
    assert!(run(&["snippet", "--expr", &calls]).status.success());
    // Names and descriptions that would break generated code or metadata are refused.
    let evil = dir.path().join("evil.toml");
    std::fs::write(&evil, "name = \"a */\\nint x;\"\nexpr = \"ng_wi\"\n").unwrap();
    let o = run(&["snippet", "--technique-file", evil.to_str().unwrap()]);
    assert_fails(&o, 2, &["evil.toml", "control character"]);
    // Devices, FIFOs and huge files are refused without reading them.
    let big = dir.path().join("big.toml");
    std::fs::write(&big, vec![b' '; 2 << 20]).unwrap();
    let o = run(&["snippet", "--technique-file", big.to_str().unwrap()]);
    assert_fails(&o, 1, &["big.toml", "at most 1048576 bytes"]);
    let o = run(&["snippet", "--technique-file", "/dev/zero"]);
    assert_fails(&o, 1, &["/dev/zero", "not a regular file"]);
    let fifo = dir.path().join("pipe.toml");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    let o = run(&["snippet", "--technique-file", fifo.to_str().unwrap()]);
    assert_fails(&o, 1, &["pipe.toml", "not a regular file"]);
    std::fs::remove_file(&fifo).unwrap();
    std::fs::remove_file(&evil).unwrap();
    std::fs::remove_file(&big).unwrap();
    assert!(dir_is_empty(dir.path()));
}
