//! `eval`: rows of (Ng, Ns, ωi) from a file or standard input, through the real binary, checked
//! against the core's vector form; and its bad input, one line and exit 2.

use crate::common::{assert_fails, bin, json_rows, run, run_ok, stdout};
use std::io::Write;
use std::process::{Output, Stdio};
use terminator_core::eval::HEADER;
use terminator_core::renderer::Renderer;
use terminator_core::{Params, Point, Technique, TechniqueRef, Vec3};

/// Rows of coplanar triples from points (x, y), Ng = +Y, with vectors of several lengths.
fn input() -> String {
    let mut s = format!("{HEADER}\n");
    for (x, y) in [
        (0.3f32, 0.2f32),
        (1.2, -0.9),
        (1.5, 0.05),
        (0.0, 0.5),
        (0.8, 0.7),
    ] {
        let ns = [x.sin() * 2.0, x.cos() * 2.0, 0.0];
        let wi = [(x + y).sin() * 0.5, (x + y).cos() * 0.5, 0.0];
        let row: Vec<String> = [0.0, 3.0, 0.0]
            .iter()
            .chain(&ns)
            .chain(&wi)
            .map(f32::to_string)
            .collect();
        s += &row.join(",");
        s.push('\n');
    }
    s
}

/// The points the rows of [`input`] come from.
fn points() -> Vec<Point> {
    [(0.3, 0.2), (1.2, -0.9), (1.5, 0.05), (0.0, 0.5), (0.8, 0.7)]
        .map(|(x, y)| Point::new(x, y))
        .to_vec()
}

/// Runs the binary with `args` and `stdin` piped in.
fn run_with_stdin(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = bin()
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("binary runs");
    let mut pipe = child.stdin.take().expect("stdin is piped");
    // The binary may stop reading early (a bad header): a broken pipe here is expected.
    let _ = pipe.write_all(stdin);
    drop(pipe);
    child.wait_with_output().expect("binary runs")
}

/// The CSV output's header and rows.
fn table(o: &Output) -> (String, Vec<Vec<f32>>) {
    let out = stdout(o);
    let mut lines = out.lines();
    let header = lines.next().expect("a header").to_owned();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect();
    (header, rows)
}

/// G of `t` at each point, in the vector form of the frame `eval` reads.
fn want(t: &TechniqueRef, p: &Params) -> Vec<f32> {
    points()
        .iter()
        .map(|at| {
            let ns = Vec3::new(at.x.sin(), at.x.cos(), 0.0);
            let wi = Vec3::new((at.x + at.y).sin(), (at.x + at.y).cos(), 0.0);
            t.g_vector(Vec3::Y, ns, wi, p)
        })
        .collect()
}

#[track_caller]
fn assert_close(got: f32, want: f32) {
    assert!((got - want).abs() < 1e-5, "{got} vs {want}");
}

#[test]
fn eval_reads_a_file_or_stdin_and_writes_a_column_per_technique() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dump.csv");
    std::fs::write(&path, input()).unwrap();
    let file = run_ok(&[
        "eval",
        "--technique",
        "chiang,dreamworks",
        "--in",
        path.to_str().unwrap(),
    ]);
    let piped = run_with_stdin(
        &["eval", "-t", "chiang,dreamworks", "--in", "-"],
        input().as_bytes(),
    );
    assert!(piped.status.success());
    assert_eq!(file.stdout, piped.stdout);
    let by_default = run_with_stdin(&["eval", "-t", "cosine,dreamworks"], input().as_bytes());
    assert_eq!(file.stdout, by_default.stdout);
    let (header, rows) = table(&file);
    assert_eq!(header, format!("{HEADER},chiang,dreamworks"));
    let p = Params::default();
    for (k, t) in [Technique::Chiang, Technique::DreamWorks]
        .into_iter()
        .enumerate()
    {
        for (row, w) in rows.iter().zip(want(&t.into(), &p)) {
            assert_close(row[9 + k], w);
        }
    }
    // The values come back as they were written.
    assert_eq!(rows[0][4], 0.3f32.cos() * 2.0);
    assert!(file.stderr.is_empty());
}

#[test]
fn eval_all_follows_the_renderer() {
    let o = run_with_stdin(
        &["eval", "--technique", "all", "--preset", "moonray"],
        input().as_bytes(),
    );
    let (header, rows) = table(&o);
    let ids: Vec<&str> = Technique::ALL.iter().map(|t| t.id()).collect();
    assert_eq!(header, format!("{HEADER},{}", ids.join(",")));
    assert_eq!(rows.len(), points().len());
    let p = Params::default().with_preset(terminator_core::Preset::MoonRay);
    for (k, t) in Technique::ALL.into_iter().enumerate() {
        for (row, w) in rows.iter().zip(want(&t.into(), &p)) {
            assert_close(row[9 + k], w);
        }
    }
    let o = run_with_stdin(
        &["eval", "-t", "all", "--renderer", "cycles"],
        input().as_bytes(),
    );
    let (header, rows) = table(&o);
    let ids: Vec<&str> = Renderer::Cycles.ships().iter().map(|t| t.id()).collect();
    assert_eq!(header, format!("{HEADER},{}", ids.join(",")));
    let p = Params {
        renderer: Renderer::Cycles,
        ..Params::default()
    };
    for (k, t) in Renderer::Cycles.ships().iter().enumerate() {
        for (row, w) in rows.iter().zip(want(&(*t).into(), &p)) {
            assert_close(row[9 + k], w);
        }
    }
}

#[test]
fn eval_takes_a_user_technique_and_writes_json() {
    let o = run_with_stdin(
        &["eval", "--expr", "ng_wi * 0.5", "--json"],
        input().as_bytes(),
    );
    let rows = json_rows(&o);
    assert_eq!(rows.len(), points().len());
    for (row, at) in rows.iter().zip(points()) {
        let g = row["expr"].as_f64().unwrap() as f32;
        assert_close(g, ((at.x + at.y).cos() * 0.5).clamp(0.0, 1.0));
        assert_eq!(row["ng_y"].as_f64(), Some(3.0));
    }
    let o = run_with_stdin(
        &["eval", "-t", "harsh,user", "--expr", "1", "--json"],
        input().as_bytes(),
    );
    let rows = json_rows(&o);
    assert_eq!(rows[0]["expr"].as_f64(), Some(1.0));
    assert!(rows[0]["harsh"].is_number());
    let o = run_with_stdin(&["eval", "-t", "all", "--expr", "1"], input().as_bytes());
    assert!(stdout(&o).lines().next().unwrap().ends_with(",expr"));
}

#[test]
fn eval_bad_input_gets_one_line_and_exit_2() {
    let cases: Vec<(String, Vec<&str>)> = vec![
        (String::new(), vec!["standard input", "it is empty", HEADER]),
        (
            "ng_x,ng_y\n0,1\n".into(),
            vec!["the header must be", HEADER],
        ),
        (
            format!("{HEADER}\n0,1,0,0,1,0,0,1\n"),
            vec!["row 1: 8 values, expected 9"],
        ),
        (
            format!("{HEADER}\n0,1,0,0,1,0,0,abc,0\n"),
            vec!["row 1, column wi_y: 'abc' is not a number"],
        ),
        (
            format!("{HEADER}\n0,1,0,NaN,1,0,0,1,0\n"),
            vec!["row 1, column ns_x: 'NaN' is not a finite number"],
        ),
        (
            format!("{HEADER}\n0,1,0,0,0,0,0,1,0\n"),
            vec!["row 1: ns is zero"],
        ),
    ];
    for (stdin, needles) in cases {
        let o = run_with_stdin(&["eval", "-t", "chiang"], stdin.as_bytes());
        assert_fails(&o, 2, &needles);
        // A header error leaves stdout empty.
        if needles
            .iter()
            .any(|n| n.contains("header") || n.contains("empty"))
        {
            assert!(o.stdout.is_empty(), "{stdin:?}");
        }
    }
    let mut long = format!("{HEADER}\n").into_bytes();
    long.resize(long.len() + (8 << 20), b'1');
    let o = run_with_stdin(&["eval", "-t", "chiang"], &long);
    assert_fails(&o, 2, &["row 1: the line is longer than 4096 bytes"]);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.csv");
    std::fs::write(&path, "x,y\n").unwrap();
    let o = run(&["eval", "-t", "chiang", "--in", path.to_str().unwrap()]);
    assert_fails(
        &o,
        2,
        &["invalid CSV in '", "bad.csv'", "the header must be"],
    );
    assert!(o.stdout.is_empty());
}

#[test]
fn eval_refuses_bad_options_before_reading() {
    let missing = run(&["eval", "-t", "chiang", "--in", "/nonexistent/dump.csv"]);
    assert_fails(&missing, 1, &["cannot read '/nonexistent/dump.csv'"]);
    for (args, needles) in [
        (
            vec!["eval", "-t", "chiang,nope"],
            vec!["invalid technique 'nope'"],
        ),
        (
            vec!["eval", "-t", "chiang,cosine"],
            vec!["'chiang'", "twice"],
        ),
        (
            vec!["eval", "-t", "user"],
            vec!["--expr or --technique-file"],
        ),
        (
            vec!["eval", "-t", "chiang", "--expr", "1"],
            vec!["--expr/--technique-file"],
        ),
        (
            vec!["eval", "-t", "harsh", "--renderer", "moonray"],
            vec!["does not ship harsh"],
        ),
        (vec!["eval"], vec!["--technique"]),
    ] {
        assert_fails(&run(&args), 2, &needles);
    }
}

#[test]
fn eval_stops_quietly_when_stdout_closes() {
    let mut rows = format!("{HEADER}\n");
    for _ in 0..300_000 {
        rows += "0,1,0,0.5,1,0,0.2,1,0\n";
    }
    let mut child = bin()
        .args(["eval", "-t", "chiang"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(rows.as_bytes());
    });
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let _ = writer.join();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn all_goes_alone() {
    let o = run_with_stdin(&["eval", "-t", "all,chiang"], input().as_bytes());
    assert_fails(&o, 2, &["--technique all", "`all` alone"]);
}
