//! What a hostile trial of every command found, each class checked at its root: output that is
//! not a file (a FIFO, `/dev/stdout`, a full disk behind standard output), messages that carry
//! whatever a file or an option held (escape sequences, newlines, direction overrides, values
//! thousands of characters long, numbers typed out to 309 digits), options that would be
//! ignored, names that would be taken for a built-in, and meshes beyond the ray tracer's range.

use crate::common::{assert_fails, asset, bin, dir_is_empty, run, run_ok, stderr};
use std::path::Path;
use std::process::Stdio;

fn s(p: &Path) -> &str {
    p.to_str().expect("a UTF-8 temporary path")
}

#[test]
fn a_full_disk_behind_standard_output_is_one_line_not_a_panic() {
    let full = Path::new("/dev/full");
    assert!(full.exists(), "this test needs Linux's /dev/full");
    for args in [
        vec!["techniques"],
        vec!["snippet", "-t", "chiang"],
        vec!["metrics", "--size", "8"],
    ] {
        let o = bin()
            .args(&args)
            .stdout(std::fs::File::create(full).unwrap())
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        assert_fails(&o, 1, &["cannot write to standard output", "No space left"]);
    }
    // A closed pipe is not an error: the reader had what it wanted.
    let mut child = bin()
        .args(["snippet", "-t", "chiang", "--lang", "rust"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stderr.is_empty(), "{}", stderr(&o));
}

#[test]
fn a_fifo_or_a_stream_is_never_replaced_by_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.png");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    let o = run(&["export", "-t", "chiang", "--size", "4", "-o", s(&fifo)]);
    assert_fails(&o, 1, &["not a regular file", "pipe.png"]);
    use std::os::unix::fs::FileTypeExt;
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo()
    );
    // `-o /dev/stdout >> log` would have replaced the log with the snippet.
    let log = dir.path().join("log.txt");
    std::fs::write(&log, "OLD\n").unwrap();
    let appended = std::fs::OpenOptions::new().append(true).open(&log).unwrap();
    let o = bin()
        .args(["snippet", "-t", "chiang", "-o", "/dev/stdout"])
        .stdout(appended)
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    assert_fails(&o, 1, &["'/dev/stdout'", "a stream"]);
    assert_eq!(std::fs::read_to_string(&log).unwrap(), "OLD\n");
    let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(names.len(), 2, "a temporary was left");
}

#[test]
fn messages_are_one_clean_bounded_line_whatever_the_input_held() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    let long = "a".repeat(5000);
    let escape = dir.path().join("esc.obj");
    std::fs::write(
        &escape,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \u{1b}]0;PWNED\u{7}\u{1b}[2J\n",
    )
    .unwrap();
    let newline = dir.path().join("no\nerror: fake/x.png");
    let huge = format!("1{}", "0".repeat(308));
    let cases: Vec<Vec<&str>> = vec![
        vec!["export", "-t", "chiang", "--colormap", &long, "-o", s(&out)],
        vec!["export", "-t", &long, "-o", s(&out)],
        vec![
            "render",
            "-t",
            "chiang",
            "--mesh",
            s(&escape),
            "--size",
            "16",
            "--spp",
            "1",
            "-o",
            s(&out),
        ],
        vec!["export", "-t", "chiang", "--size", "4", "-o", s(&newline)],
        vec!["snippet", "-t", "dreamworks", "--alpha", &huge],
        vec!["export", "--expr", "x + \u{1b}[2J", "-o", s(&out)],
    ];
    for args in cases {
        let o = run(&args);
        let err = stderr(&o);
        assert!(matches!(o.status.code(), Some(1 | 2)), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.chars().count() < 400, "{} characters: {err}", err.len());
        assert!(!err.chars().any(|c| c.is_control() && c != '\n'), "{err:?}");
        assert!(!err.contains("panicked"), "{err}");
    }
    assert!(
        stderr(&run(&["snippet", "-t", "dreamworks", "--alpha", &huge])).contains("1e308"),
        "the number is written short"
    );
    assert!(!out.exists());
}

#[test]
fn each_bad_value_names_what_is_allowed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.png");
    let o = s(&out);
    let cases = vec![
        (
            vec!["sphere", "-t", "chiang", "--size=-1", "-o", o],
            vec!["--size", "from 16 to 4096"],
        ),
        (
            vec!["sphere", "-t", "chiang", "--spp", "x", "-o", o],
            vec!["--spp", "from 1 to 256"],
        ),
        (
            vec!["sphere", "-t", "chiang", "--seed=-1", "-o", o],
            vec!["--seed", "seed -1 is not a whole number"],
        ),
        (
            vec!["metrics", "--size", "0"],
            vec!["--size", "from 1 to 8192"],
        ),
        (
            vec!["export", "-t", "chiang", "--preset", "foo", "-o", o],
            vec!["moonray-scalar"],
        ),
        (
            vec!["export", "--expr", "k", "--param", "=", "-o", o],
            vec!["a name before '='"],
        ),
    ];
    for (args, needles) in cases {
        assert_fails(&run(&args), 2, &needles);
    }
    // An expression may start with a minus.
    let csv = dir.path().join("e.csv");
    run_ok(&[
        "export",
        "--expr",
        "-ng_wi + 1",
        "--size",
        "4",
        "-o",
        s(&csv),
    ]);
    assert!(csv.exists());
}

#[test]
fn options_that_would_be_ignored_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("s.png");
    let csv = dir.path().join("x.csv");
    let p = s(&png);
    let map = asset("rivets-normal.png");
    let sphere = |more: &[&'static str]| {
        let mut v = vec!["sphere", "-t", "chiang", "-o", p];
        v.extend_from_slice(more);
        v
    };
    let cases = vec![
        (sphere(&["--segments", "5"]), "--segments"),
        (sphere(&["--surface", "tilt", "--seed", "5"]), "--seed"),
        (
            sphere(&["--surface", "lowpoly", "--strength", "10"]),
            "--strength",
        ),
        (
            vec![
                "sphere",
                "-t",
                "chiang",
                "--normal-map",
                s(&map),
                "--seed",
                "3",
                "-o",
                p,
            ],
            "--seed",
        ),
        (
            vec![
                "export",
                "-t",
                "chiang",
                "--colormap",
                "magma",
                "-o",
                s(&csv),
            ],
            "--colormap",
        ),
        (
            vec!["figure", "--colormap", "magma", "-o", s(&csv)],
            "--colormap",
        ),
    ];
    for (args, option) in cases {
        assert_fails(&run(&args), 2, &[option]);
    }
    assert!(dir_is_empty(dir.path()));
    run_ok(&sphere(&[
        "--surface",
        "lowpoly",
        "--segments",
        "5",
        "--size",
        "16",
        "--spp",
        "1",
    ]));
}

#[test]
fn a_snippet_refuses_what_its_technique_would_not_read() {
    for (args, option) in [
        (
            vec!["snippet", "-t", "chiang", "--offset", "0.3"],
            "--offset",
        ),
        (vec!["snippet", "-t", "chiang", "--alpha", "0.2"], "--alpha"),
        (
            vec!["snippet", "-t", "dreamworks", "--no-smoothing"],
            "--no-smoothing",
        ),
    ] {
        assert_fails(&run(&args), 2, &[option]);
    }
    // What a technique does read is taken.
    let o = run_ok(&[
        "snippet",
        "-t",
        "dreamworks",
        "--alpha",
        "0.2",
        "--lang",
        "glsl",
    ]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("0.2"));
}

#[test]
fn technique_files_cannot_hide_text_or_take_a_built_in_s_name() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    let file = |name: &str, body: &str| {
        let path = dir.path().join(name);
        std::fs::write(&path, body).unwrap();
        path
    };
    let bidi = file("bidi.toml", "name = \"ab\\u202Ecd\"\nexpr = \"ng_wi\"\n");
    let zero_width = file("zw.toml", "name = \"a\\u200Bb\"\nexpr = \"ng_wi\"\n");
    let builtin = file("chiang.toml", "name = \"Chiang\"\nexpr = \"ng_wi\"\n");
    let typo = file(
        "typo.toml",
        "name = \"mine\"\nexpr = \"ng_wi\"\ndescripton = \"oops\"\n",
    );
    for (path, needle) in [
        (&bidi, "invisible"),
        (&zero_width, "invisible"),
        (&builtin, "built-in chiang"),
        (&typo, "descripton"),
    ] {
        let o = run(&["export", "--technique-file", s(path), "-o", s(&out)]);
        assert_fails(&o, 2, &[needle]);
    }
    assert!(!out.exists());
}

#[test]
fn a_mesh_beyond_the_ray_tracer_s_range_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m.png");
    for c in ["1e25", "3e38"] {
        let mesh = dir.path().join(format!("big{c}.obj"));
        std::fs::write(&mesh, format!("v {c} 0 0\nv 0 {c} 0\nv 0 0 {c}\nf 1 2 3\n")).unwrap();
        let o = run(&[
            "render",
            "-t",
            "chiang",
            "--mesh",
            s(&mesh),
            "--size",
            "16",
            "--spp",
            "1",
            "-o",
            s(&out),
        ]);
        assert_fails(&o, 1, &["coordinates must be within ±1e15"]);
    }
    assert!(!out.exists());
}

/// A file its owner made read-only is left as it is (one line, exit 1), though the folder
/// would let the rename through: checked as an ordinary user, since a superuser may write any
/// file (as root, the binary runs as `nobody` through util-linux's `setpriv`).
#[test]
fn a_read_only_file_is_refused_and_kept() {
    use std::os::unix::fs::PermissionsExt;
    let mode = |m| std::fs::Permissions::from_mode(m);
    let dir = tempfile::tempdir().unwrap();
    std::fs::set_permissions(dir.path(), mode(0o777)).unwrap();
    let id = std::process::Command::new("id").arg("-u").output().unwrap();
    let root = String::from_utf8_lossy(&id.stdout).trim() == "0";
    let exe = env!("CARGO_BIN_EXE_terminator-explorer");
    for (name, args) in [
        ("ro.png", vec!["export", "-t", "chiang", "--size", "8"]),
        ("ro.pdf", vec!["figure", "--panel-size", "32"]),
        ("ro.csv", vec!["export", "-t", "harsh", "--size", "8"]),
    ] {
        let path = dir.path().join(name);
        std::fs::write(&path, b"keep").unwrap();
        std::fs::set_permissions(&path, mode(0o444)).unwrap();
        let mut cmd = if root {
            let mut c = std::process::Command::new("setpriv");
            c.args(["--reuid=65534", "--regid=65534", "--clear-groups", exe]);
            c
        } else {
            std::process::Command::new(exe)
        };
        let o = cmd.args(&args).args(["--out", s(&path)]).output().unwrap();
        assert_fails(&o, 1, &[name, "read-only"]);
        assert_eq!(std::fs::read(&path).unwrap(), b"keep", "{name}");
    }
    let left = crate::common::names(dir.path());
    assert_eq!(left, ["ro.csv", "ro.pdf", "ro.png"], "no temporaries");
}
