//! The second hostile pass: broken streams (standard output, error or help into `/dev/full`),
//! outputs replaced whole or not at all (a handout under a full disk, two handouts at once, a
//! FIFO in its place), names of every legal length, `eval --json` that always parses, options
//! `metrics --claims` would ignore, and memory too short for a job at every limit.

use crate::common::{asset, bin, folder, names, one_line, run, stderr};
use std::path::Path;
use std::process::{Command, Output, Stdio};

fn s(p: &Path) -> &str {
    p.to_str().expect("a UTF-8 temporary path")
}

/// Runs the binary with standard output into `/dev/full`.
fn into_full(args: &[&str]) -> Output {
    let full = Path::new("/dev/full");
    assert!(full.exists(), "this test needs Linux's /dev/full");
    bin()
        .args(args)
        .stdout(std::fs::File::create(full).expect("/dev/full opens"))
        .stderr(Stdio::piped())
        .output()
        .expect("binary runs")
}

/// Runs the binary under `limits` (bash's `ulimit` options, e.g. "-f 64").
fn limited(limits: &str, args: &[&str]) -> Output {
    let script = format!("ulimit {limits}; exec \"$0\" \"$@\"");
    Command::new("bash")
        .args(["-c", &script, env!("CARGO_BIN_EXE_terminator-explorer")])
        .args(args)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("bash runs")
}

/// Every command that writes a file, told that the line saying so cannot be written, keeps
/// the file the path held: exit 1, one line, the old bytes, no temporary.
#[test]
fn a_full_standard_output_leaves_the_file_it_would_have_replaced() {
    let dir = folder("streams-");
    let d = dir.path();
    let mesh = asset("icosphere-2.obj");
    let cases: Vec<(&str, Vec<&str>)> = vec![
        ("e.png", vec!["export", "-t", "chiang", "--size", "16"]),
        ("f.png", vec!["figure", "--panel-size", "32"]),
        (
            "s.png",
            vec!["sphere", "-t", "chiang", "--size", "16", "--spp", "1"],
        ),
        (
            "m.png",
            vec![
                "render",
                "--mesh",
                s(&mesh),
                "-t",
                "chiang",
                "--size",
                "16",
                "--spp",
                "1",
            ],
        ),
        ("c.glsl", vec!["snippet", "-t", "chiang", "--lang", "glsl"]),
    ];
    for (name, args) in cases {
        let path = d.join(name);
        std::fs::write(&path, b"the user's own file").unwrap();
        let mut all = args.clone();
        all.extend(["-o", s(&path)]);
        let o = into_full(&all);
        let line = one_line(&o, 1);
        assert!(
            line.contains("cannot write to standard output"),
            "{name}: {line}"
        );
        assert_eq!(
            std::fs::read(&path).unwrap(),
            b"the user's own file",
            "{name}"
        );
    }
    assert!(
        names(d).iter().all(|n| !n.ends_with(".tmp")),
        "{:?}",
        names(d)
    );

    // The handout, a folder of seven files: an earlier one is kept whole.
    let lesson = d.join("lesson");
    let small = ["--size", "32", "--spp", "1", "--panel-size", "32"];
    let mut args = vec!["handout", "-o", s(&lesson)];
    args.extend(small);
    assert!(run(&args).status.success());
    let before: Vec<(String, Vec<u8>)> = names(&lesson)
        .into_iter()
        .map(|n| (n.clone(), std::fs::read(lesson.join(&n)).unwrap()))
        .collect();
    args.extend(["--alpha", "0.2"]);
    one_line(&into_full(&args), 1);
    let after: Vec<(String, Vec<u8>)> = names(&lesson)
        .into_iter()
        .map(|n| (n.clone(), std::fs::read(lesson.join(&n)).unwrap()))
        .collect();
    assert!(before == after, "the handout changed");
}

/// `--help` and `--version` that cannot be written exit 1, not 0; errors that cannot be
/// written to a full standard error keep their exit code instead of panicking (101).
#[test]
fn help_version_and_errors_into_a_full_stream_keep_the_right_exit_code() {
    for args in [vec!["--help"], vec!["--version"], vec!["export", "--help"]] {
        let o = into_full(&args);
        let line = one_line(&o, 1);
        assert!(line.contains("No space left"), "{args:?}: {line}");
    }
    let dir = folder("streams-");
    let out = dir.path().join("x.png");
    let full = || std::fs::File::create("/dev/full").expect("/dev/full opens");
    for (args, code) in [
        (vec!["export", "-t", "nope", "-o", s(&out)], 2),
        (vec!["export", "--bogus"], 2),
        (
            vec![
                "render",
                "--mesh",
                "/nonexistent.obj",
                "-t",
                "chiang",
                "-o",
                s(&out),
            ],
            1,
        ),
    ] {
        let o = bin().args(&args).stderr(full()).output().unwrap();
        assert_eq!(o.status.code(), Some(code), "{args:?}");
    }
    // A note on a full standard error does not stop a good run either.
    let o = bin()
        .args(["export", "-t", "chiang", "--size", "8", "-o", s(&out)])
        .stderr(full())
        .output()
        .unwrap();
    assert!(o.status.success());
    assert!(out.is_file());
}

/// A file-size limit (as a full disk) part-way through a handout leaves the earlier handout
/// whole: the figures are all written beside before any is swapped in.
#[test]
fn a_handout_that_cannot_be_written_whole_leaves_the_earlier_one() {
    let dir = folder("streams-");
    let lesson = dir.path().join("lesson");
    let args = [
        "handout",
        "-o",
        s(&lesson),
        "--size",
        "128",
        "--spp",
        "1",
        "--panel-size",
        "256",
    ];
    assert!(run(&args).status.success());
    let sizes: Vec<(String, u64)> = names(&lesson)
        .into_iter()
        .map(|n| (n.clone(), std::fs::metadata(lesson.join(&n)).unwrap().len()))
        .collect();
    let (small, large) = (
        sizes.iter().map(|(_, l)| *l).min().unwrap(),
        sizes.iter().map(|(_, l)| *l).max().unwrap(),
    );
    // A limit between the smallest file and the largest: some would fit, others not.
    let kb = (small + large) / 2 / 1024;
    assert!(kb * 1024 > small && kb * 1024 < large, "{sizes:?}");
    let before: Vec<Vec<u8>> = sizes
        .iter()
        .map(|(n, _)| std::fs::read(lesson.join(n)).unwrap())
        .collect();
    let mut redo = args.to_vec();
    redo.extend(["--alpha", "0.2"]);
    let o = limited(&format!("-f {kb}"), &redo);
    let line = one_line(&o, 1);
    assert!(line.contains("File too large"), "{line}");
    let after: Vec<Vec<u8>> = sizes
        .iter()
        .map(|(n, _)| std::fs::read(lesson.join(n)).unwrap())
        .collect();
    assert!(before == after, "a file of the handout was replaced");
    assert_eq!(names(&lesson).len(), sizes.len(), "{:?}", names(&lesson));
}

/// A handout that fails into folders it made takes them all away again, not only the last.
#[test]
fn a_failed_handout_leaves_no_folder_it_made() {
    let dir = folder("streams-");
    let deep = dir.path().join("g/a/b/c");
    let o = limited(
        "-f 16",
        &[
            "handout",
            "-o",
            s(&deep),
            "--size",
            "64",
            "--spp",
            "1",
            "--panel-size",
            "128",
        ],
    );
    let line = one_line(&o, 1);
    assert!(line.contains("File too large"), "{line}");
    assert!(names(dir.path()).is_empty(), "{:?}", names(dir.path()));
}

/// A FIFO where the page goes is in the way (it would block forever if read).
#[test]
fn a_fifo_in_the_handout_s_place_is_refused_at_once() {
    let dir = folder("streams-");
    let fifo = dir.path().join("index.html");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let o = run(&["handout", "-o", s(dir.path()), "--size", "32", "--spp", "1"]);
    let line = one_line(&o, 1);
    assert!(
        line.contains("index.html") && line.contains("in the way"),
        "{line}"
    );
}

/// Names of 244 to 255 bytes are legal, and written (the temporary's name fits too).
#[test]
fn a_name_of_every_legal_length_is_written() {
    let dir = folder("streams-");
    for len in [243, 244, 250, 255] {
        let name = format!("{}.csv", "k".repeat(len - 4));
        let path = dir.path().join(&name);
        let o = run(&["export", "-t", "chiang", "--size", "4", "-o", s(&path)]);
        assert!(o.status.success(), "{len}: {}", stderr(&o));
        assert!(path.is_file());
    }
    let too_long = dir.path().join(format!("{}.csv", "k".repeat(252)));
    let line = one_line(
        &run(&["export", "-t", "chiang", "--size", "4", "-o", s(&too_long)]),
        1,
    );
    assert!(line.contains("File name too long"), "{line}");
    assert!(names(dir.path()).iter().all(|n| !n.ends_with(".tmp")));
}

/// `eval --json` writes a document whatever the input: `[]` where no row could be read, the
/// error on standard error.
#[test]
fn eval_json_always_parses() {
    for input in [
        &b""[..],
        b"\r\r\r",
        b"\x00\x01\xff\xfe binary",
        b"a,b,c\n1,2,3\n",
    ] {
        let mut child = bin()
            .args(["eval", "-t", "chiang", "--json"])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut pipe = child.stdin.take().unwrap();
        let _ = std::io::Write::write_all(&mut pipe, input);
        drop(pipe);
        let o = child.wait_with_output().unwrap();
        one_line(&o, 2);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout)
            .unwrap_or_else(|e| panic!("{input:?}: {e}: {:?}", o.stdout));
        assert_eq!(v, serde_json::json!([]), "{input:?}");
    }
    // Refused before any row is read: an unknown technique, a bad option, a missing file.
    for (args, code) in [
        (vec!["-t", "nope"], 2),
        (vec!["-t", "chiang", "--offset", "2"], 2),
        (vec!["-t", "dreamworks", "--renderer", "cycles"], 2),
        (vec!["-t", "chiang", "--in", "/nonexistent.csv"], 1),
    ] {
        let mut all = vec!["eval", "--json"];
        all.extend(args);
        let o = run(&all);
        one_line(&o, code);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
        assert_eq!(v, serde_json::json!([]), "{all:?}");
    }
}

/// `metrics --claims` refuses what none of the claims' techniques reads under the renderer,
/// and takes what one does (and then its verdicts change).
#[test]
fn metrics_claims_refuses_what_it_would_ignore() {
    let claims = |extra: &[&str]| {
        let mut args = vec!["metrics", "--claims", "--size", "64"];
        args.extend(extra);
        run(&args)
    };
    for (renderer, option) in [
        ("paper", &["--offset", "0.2"][..]),
        ("moonray", &["--alpha", "0.1"]),
        ("moonray", &["--delta", "0.2"]),
        ("moonray", &["--preset", "eq3"]),
        ("moonray", &["--no-smoothing"]),
        ("moonray-scalar", &["--no-clamp"]),
        ("cycles", &["--no-smoothing"]),
        ("cycles", &["--no-clamp"]),
        ("cycles", &["--offset", "0.2"]),
    ] {
        let mut args = vec!["--renderer", renderer];
        args.extend(option);
        let line = one_line(&claims(&args), 2);
        assert!(
            line.contains(option[0]) && line.contains("change nothing"),
            "{line}"
        );
    }
    let plain = claims(&[]).stdout;
    for option in [
        &["--alpha", "0.3"][..],
        &["--no-smoothing"],
        &["--no-clamp"],
    ] {
        let o = claims(option);
        assert!(o.status.success(), "{}", stderr(&o));
        assert_ne!(o.stdout, plain, "{option:?} changed nothing");
    }
}

/// `--geometry-offset` is checked on the number typed: 1e-300 is not "cutoff 0".
#[test]
fn a_tiny_cutoff_is_named_as_typed() {
    let mesh = asset("icosphere-2.obj");
    let dir = folder("streams-");
    let out = dir.path().join("m.png");
    for cutoff in ["1e-300", "0.000999", "1.0000001", "-0"] {
        let o = run(&[
            "render",
            "--mesh",
            s(&mesh),
            "-t",
            "chiang",
            "-o",
            s(&out),
            &format!("--geometry-offset={cutoff}"),
        ]);
        let line = one_line(&o, 2);
        assert!(
            line.contains(&format!("{cutoff} is out of range")),
            "{line}"
        );
    }
}

/// The virtual memory the binary needs to start and run a tiny job, in KB: the lowest
/// `ulimit -v` at which `techniques` succeeds, found by bisection.
fn smallest_limit() -> u64 {
    let ok = |kb: u64| {
        limited(&format!("-v {kb}"), &["techniques"])
            .status
            .success()
    };
    let (mut lo, mut hi) = (1_000, 4_000_000);
    assert!(
        ok(hi),
        "the binary does not start under 4 GB of address space"
    );
    while hi - lo > 500 {
        let mid = (lo + hi) / 2;
        if ok(mid) { hi = mid } else { lo = mid }
    }
    hi
}

/// Short of memory at any limit, every large job ends with exit 0, or exit 1 and one line
/// saying what needed how much; never a panic (101), an abort (134) or a leftover temporary.
#[test]
fn memory_short_at_any_limit_is_one_line_never_a_crash() {
    let dir = folder("streams-");
    let d = dir.path();
    let mesh = asset("icosphere-2.obj");
    let (e, f, sp, m, h) = (
        d.join("e.exr"),
        d.join("f.png"),
        d.join("s.exr"),
        d.join("m.png"),
        d.join("lesson"),
    );
    let jobs: Vec<Vec<&str>> = vec![
        vec!["metrics", "--size", "1024"],
        vec!["metrics", "--claims", "--size", "256"],
        vec!["export", "-t", "chiang", "--size", "2048", "-o", s(&e)],
        vec!["figure", "--panel-size", "1024", "-o", s(&f)],
        vec![
            "sphere",
            "-t",
            "chiang",
            "--size",
            "256",
            "--spp",
            "1",
            "-o",
            s(&sp),
        ],
        vec![
            "render",
            "--mesh",
            s(&mesh),
            "-t",
            "chiang",
            "--size",
            "64",
            "--spp",
            "1",
            "-o",
            s(&m),
        ],
        vec![
            "handout",
            "-o",
            s(&h),
            "--size",
            "64",
            "--spp",
            "1",
            "--panel-size",
            "128",
        ],
    ];
    let base = smallest_limit();
    let mut refused = 0;
    // From 4 MB above the least the binary starts in: nearer the edge even its own first
    // bytes (parsing the arguments, formatting a message) may not be had, and no program can
    // say so; above it, only the large buffers are short, and those are asked for first.
    for extra_mb in [4, 5, 6, 8, 10, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256] {
        let limit = format!("-v {}", base + extra_mb * 1024);
        for job in &jobs {
            let o = limited(&limit, job);
            let err = stderr(&o);
            match o.status.code() {
                Some(0) => {}
                Some(1) => {
                    let line = one_line(&o, 1);
                    assert!(
                        line.contains("not enough memory") && line.contains("MB"),
                        "{line}"
                    );
                    refused += 1;
                }
                other => panic!("{job:?} under {limit}: {other:?} {err}"),
            }
            assert!(!err.contains("panicked"), "{job:?} under {limit}: {err}");
        }
    }
    assert!(refused > 0, "no limit was low enough to refuse a job");
    assert!(
        names(d).iter().all(|n| !n.ends_with(".tmp")),
        "{:?}",
        names(d)
    );
}
