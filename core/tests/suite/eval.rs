//! `eval` ([`terminator_core::eval`]) against the planar framework: coplanar triples from points
//! (x, y) give the heatmap's values ([`Field`], [`TechniqueRef::g_planar`]) for every technique,
//! whatever the vectors' lengths; renderer profiles give [`Renderer::g`]; every malformed input
//! is refused with its row and column, a line without end without reading it whole; the output
//! is the same however the input arrives, across chunks, and JSON parses.

// Test helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use std::io::{BufRead, BufReader, Read};
use std::time::{Duration, Instant};
use terminator_core::eval::{
    CHUNK_BYTES, EvalError, EvalFormat, HEADER, InputError, check_columns, eval_csv,
};
use terminator_core::renderer::{Dots, Renderer};
use terminator_core::{
    Cosines, Field, GridSize, Params, Point, Quantity, Technique, TechniqueRef, UserRef,
    UserTechnique, Vec3,
};

/// The coplanar triple of the framework's point (x, y), as `eval` reads it: Ng = +Y,
/// Ns = (sin x, cos x, 0), ωi = (sin(x + y), cos(x + y), 0).
fn triple(p: Point) -> [Vec3; 3] {
    [
        Vec3::Y,
        Vec3::new(p.x.sin(), p.x.cos(), 0.0),
        Vec3::new((p.x + p.y).sin(), (p.x + p.y).cos(), 0.0),
    ]
}

/// CSV text: the header, then one row per triple, each vector scaled by `scale`.
fn csv(triples: &[[Vec3; 3]], scale: [f32; 3]) -> String {
    let mut s = format!("{HEADER}\n");
    for t in triples {
        let v: Vec<String> = (0..3)
            .flat_map(|k| (t[k] * scale[k]).to_array())
            .map(|v| v.to_string())
            .collect();
        s += &v.join(",");
        s.push('\n');
    }
    s
}

/// Runs `eval` over `input` and returns its output as text.
fn run(input: &str, techniques: &[TechniqueRef], p: &Params, format: EvalFormat) -> String {
    let mut out = Vec::new();
    eval_csv(input.as_bytes(), &mut out, techniques, p, format).unwrap();
    String::from_utf8(out).unwrap()
}

/// The CSV output's rows after its header, as numbers.
fn rows(out: &str) -> Vec<Vec<f32>> {
    out.lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// The cell centres of a grid, with their (i, j).
fn cells(size: GridSize) -> Vec<(u32, u32, Point)> {
    (0..size.height)
        .flat_map(|j| (0..size.width).map(move |i| (i, j, size.point(i, j))))
        .collect()
}

/// Whether the light sits on the geometric horizon, where a cut may flip on rounding.
fn on_horizon(p: Point) -> bool {
    Cosines::planar(p).cos_xy.abs() < 1e-4
}

#[test]
fn coplanar_triples_give_the_heatmap() {
    let size = GridSize::new(29, 31).unwrap();
    let cells = cells(size);
    let triples: Vec<[Vec3; 3]> = cells.iter().map(|c| triple(c.2)).collect();
    let all: Vec<TechniqueRef> = Technique::ALL.map(TechniqueRef::from).to_vec();
    for p in Params::spread() {
        let out = run(&csv(&triples, [1.0; 3]), &all, &p, EvalFormat::Csv);
        let header = out.lines().next().unwrap();
        let ids: Vec<&str> = Technique::ALL.iter().map(|t| t.id()).collect();
        assert_eq!(header, format!("{HEADER},{}", ids.join(",")));
        let rows = rows(&out);
        assert_eq!(rows.len(), cells.len());
        for (k, t) in all.iter().enumerate() {
            let grid = Field::new(t, p, Quantity::G).evaluate(size);
            for ((i, j, at), row) in cells.iter().zip(&rows) {
                let (got, want) = (row[9 + k], grid.at(*i, *j));
                assert!(
                    (got - want).abs() < 2e-4 || on_horizon(*at),
                    "{t} {p:?} at {at:?}: eval {got}, field {want}"
                );
                let planar = t.g_planar(*at, &p);
                assert!(
                    (got - planar).abs() < 2e-4 || on_horizon(*at),
                    "{t} at {at:?}"
                );
            }
        }
    }
}

#[test]
fn values_are_written_back_as_written() {
    let input = format!("{HEADER}\n 1.50 ,0.1,0, 0,2e0,+0, 1e-3 ,.5,-0\n");
    let out = run(
        &input,
        &[Technique::Harsh.into()],
        &Params::default(),
        EvalFormat::Csv,
    );
    let row = &rows(&out)[0];
    let want = [1.5, 0.1, 0.0, 0.0, 2.0, 0.0, 0.001, 0.5, -0.0];
    assert_eq!(&row[..9], &want);
    assert!(row[8].is_sign_negative());
    // CSV: each value as the dump wrote it (trimmed), so the columns diff against the input.
    assert_eq!(
        out.lines().nth(1).unwrap(),
        "1.50,0.1,0,0,2e0,+0,1e-3,.5,-0,1.0",
        "{out}"
    );
    // JSON: the same, except where the text is not a JSON number (+0, .5): there the
    // shortest text that reads back as the same f32.
    let json = run(
        &input,
        &[Technique::Harsh.into()],
        &Params::default(),
        EvalFormat::Json,
    );
    let want = r#"{"ng_x":1.50,"ng_y":0.1,"ng_z":0,"ns_x":0,"ns_y":2e0,"ns_z":0.0,"wi_x":1e-3,"wi_y":0.5,"wi_z":-0,"harsh":1.0}"#;
    assert_eq!(json, format!("[\n{want}\n]\n"));
}

#[test]
fn vector_lengths_do_not_matter() {
    let size = GridSize::new(17, 19).unwrap();
    let triples: Vec<[Vec3; 3]> = cells(size).iter().map(|c| triple(c.2)).collect();
    let all: Vec<TechniqueRef> = Technique::ALL.map(TechniqueRef::from).to_vec();
    let p = Params::default();
    let unit = rows(&run(&csv(&triples, [1.0; 3]), &all, &p, EvalFormat::Csv));
    for scale in [[3.0, 0.25, 7.0], [1e-20, 1e20, 1e-3], [1e30, 1e-30, 123.0]] {
        let scaled = rows(&run(&csv(&triples, scale), &all, &p, EvalFormat::Csv));
        for (k, (a, b)) in unit.iter().zip(&scaled).enumerate() {
            for (t, (ga, gb)) in all.iter().zip(a[9..].iter().zip(&b[9..])) {
                let at = cells(size)[k].2;
                assert!(
                    (ga - gb).abs() < 1e-4 || on_horizon(at),
                    "{t} at {at:?}, scale {scale:?}: {ga} vs {gb}"
                );
            }
        }
    }
}

/// A small deterministic generator of vectors off the plane.
fn random_triples(n: usize) -> Vec<[Vec3; 3]> {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    };
    (0..n)
        .map(|_| {
            let ng = Vec3::new(next() * 0.3, 1.0, next() * 0.3);
            let ns = ng + Vec3::new(next(), next() * 0.5, next()) * 0.8;
            let wi = Vec3::new(next(), next(), next());
            [ng * 2.0, ns * 0.5, wi]
        })
        .filter(|[_, ns, wi]| ns.length() > 1e-3 && wi.length() > 1e-3)
        .collect()
}

#[test]
fn renderer_profiles_give_what_the_renderer_computes() {
    let triples = random_triples(2000);
    let input = csv(&triples, [1.0; 3]);
    for r in Renderer::ALL.into_iter().filter(|r| *r != Renderer::Paper) {
        let p = Params {
            renderer: r,
            ..Params::default()
        };
        let shipped: Vec<TechniqueRef> = r.ships().iter().map(|t| (*t).into()).collect();
        let rows = rows(&run(&input, &shipped, &p, EvalFormat::Csv));
        let mut off = 0;
        for (row, _) in rows.iter().zip(&triples) {
            let v = |k: usize| Vec3::from_slice(&row[3 * k..3 * k + 3]);
            let d = Dots::of(v(0), v(1), v(2)).unwrap();
            for (k, t) in r.ships().iter().enumerate() {
                let want = r.g(*t, d, &p).unwrap();
                let got = row[9 + k];
                // Normalising in another order may move a value across a renderer's cut.
                if (got - want).abs() > 1e-5 {
                    off += 1;
                    assert!(
                        (got - want).abs() < 1e-5 || off < 4,
                        "{r} {t}: {got} vs {want}"
                    );
                }
            }
        }
        assert!(off < 4, "{r}: {off} values differ");
    }
}

#[test]
fn a_user_technique_reads_the_rows_cosines() {
    let u = UserTechnique::new("mine", "ng_wi * ns_wi", vec![], "").unwrap();
    let t: TechniqueRef = UserRef::new(u).into();
    let triples = random_triples(300);
    let p = Params::default();
    let rows = rows(&run(
        &csv(&triples, [1.0; 3]),
        std::slice::from_ref(&t),
        &p,
        EvalFormat::Csv,
    ));
    for (row, [ng, ns, wi]) in rows.iter().zip(&triples) {
        let want = t.g_vector(*ng, *ns, *wi, &p);
        assert!((row[9] - want).abs() < 1e-5, "{} vs {want}", row[9]);
    }
}

#[test]
fn json_is_an_array_of_objects() {
    let triples = random_triples(50);
    let ts = [Technique::Chiang.into(), Technique::DreamWorks.into()];
    let p = Params::default();
    let out = run(&csv(&triples, [1.0; 3]), &ts, &p, EvalFormat::Json);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let a = v.as_array().unwrap();
    assert_eq!(a.len(), triples.len());
    let csv_rows = rows(&run(&csv(&triples, [1.0; 3]), &ts, &p, EvalFormat::Csv));
    for (o, row) in a.iter().zip(&csv_rows) {
        let o = o.as_object().unwrap();
        let keys: Vec<&str> = o.keys().map(String::as_str).collect();
        let mut want: Vec<&str> = HEADER.split(',').chain(["chiang", "dreamworks"]).collect();
        want.sort_unstable();
        let mut keys = keys;
        keys.sort_unstable();
        assert_eq!(keys, want);
        assert_eq!(o["chiang"].as_f64().unwrap() as f32, row[9]);
        assert_eq!(o["ns_y"].as_f64().unwrap() as f32, row[4]);
    }
    let empty = run(&format!("{HEADER}\n"), &ts, &p, EvalFormat::Json);
    assert_eq!(
        serde_json::from_str::<serde_json::Value>(&empty).unwrap(),
        serde_json::json!([])
    );
}

/// The input error `eval` gives for `input`.
fn input_error(input: impl BufRead) -> InputError {
    let t = [Technique::Chiang.into()];
    match eval_csv(
        input,
        std::io::sink(),
        &t,
        &Params::default(),
        EvalFormat::Csv,
    ) {
        Err(EvalError::Input(e)) => e,
        other => panic!("expected an input error, got {other:?}"),
    }
}

#[test]
fn json_stays_a_whole_document_when_a_row_is_bad() {
    let input = format!("{HEADER}\n0,1,0,0,1,0,0,1,0\n0,1,0,0,abc,0,0,1,0\n");
    let mut out = Vec::new();
    let t = [Technique::Chiang.into()];
    let e = eval_csv(
        input.as_bytes(),
        &mut out,
        &t,
        &Params::default(),
        EvalFormat::Json,
    );
    assert!(matches!(e, Err(EvalError::Input(_))));
    let rows: serde_json::Value = serde_json::from_slice(&out).expect("valid JSON");
    assert_eq!(rows.as_array().map(Vec::len), Some(1), "the good row");
    // A bad first row: an empty array.
    let mut out = Vec::new();
    let bad_first = format!("{HEADER}\nabc,1,0,0,1,0,0,1,0\n");
    let _ = eval_csv(
        bad_first.as_bytes(),
        &mut out,
        &t,
        &Params::default(),
        EvalFormat::Json,
    );
    assert_eq!(String::from_utf8(out).unwrap(), "[]\n");
}

#[test]
fn malformed_input_names_its_row_and_column() {
    let ok = "0,1,0,0,1,0,0,1,0";
    let cases: Vec<(String, &str)> = vec![
        (
            String::new(),
            "it is empty: expected the header ng_x,ng_y,ng_z",
        ),
        (
            "ng_x,ng_y,ng_z\n".into(),
            "the header must be ng_x,ng_y,ng_z,ns_x",
        ),
        ("a,b\n1,2\n".into(), "got 'a,b'"),
        (format!("{HEADER},g\n"), "the header must be"),
        (
            format!("{HEADER}\n{ok}\n0,1,0,0,1,0,0,1\n"),
            "row 2: 8 values, expected 9",
        ),
        (
            format!("{HEADER}\n{ok},3\n"),
            "row 1: 10 values, expected 9",
        ),
        (
            format!("{HEADER}\n{ok}\n{ok}\n0,abc,0,0,1,0,0,1,0\n"),
            "row 3, column ng_y: 'abc' is not a number",
        ),
        (
            format!("{HEADER}\n0,1,0,NaN,1,0,0,1,0\n"),
            "row 1, column ns_x: 'NaN' is not a finite number",
        ),
        (
            format!("{HEADER}\n0,1,0,0,1e39,0,0,1,0\n"),
            "row 1, column ns_y: '1e39' is beyond the 32-bit float range (±3.4e38)",
        ),
        (
            format!("{HEADER}\n0,1,0,0,1,0,1e-50,-2e-46,0\n"),
            "row 1: wi is zero (its components are below the smallest 32-bit float",
        ),
        (
            format!("{HEADER}\n0;1;0;0;1;0;0;1;0\n"),
            "row 1: 1 value, expected 9 separated by commas, this line seems to use ';'",
        ),
        (
            format!("{HEADER}\r{ok}\r"),
            "its lines end with a carriage return alone",
        ),
        (
            format!("{HEADER}\n0,1,0,0,1,0,0,1,-inf\n"),
            "row 1, column wi_z: '-inf' is not a finite",
        ),
        (
            format!("{HEADER}\n0,1,0,0,1,0,0,1e39,0\n"),
            "row 1, column wi_y: '1e39' is beyond the 32-bit float range",
        ),
        (
            format!("{HEADER}\n0,1,0,0,,0,0,1,0\n"),
            "row 1, column ns_y: the value is empty",
        ),
        (
            format!("{HEADER}\n0,1,0,0,0,0,0,1,0\n"),
            "row 1: ns is zero",
        ),
        (
            format!("{HEADER}\n{ok}\n0,0,0,0,1,0,0,1,0\n"),
            "row 2: ng is zero",
        ),
        (
            format!("{HEADER}\n0,1,0,0,1,0,0,-0,0\n"),
            "row 1: wi is zero",
        ),
        (
            format!("{HEADER}\n{ok}\n\n{ok}\n"),
            "row 2: blank line before more rows",
        ),
        (
            format!("{HEADER}\n0,1,0,0,1,0,0,1,\u{fffd}\n"),
            "row 1, column wi_z: '\u{fffd}' is not a number",
        ),
    ];
    for (input, want) in cases {
        let e = input_error(input.as_bytes()).to_string();
        assert!(e.contains(want), "{input:?}: {e}");
    }
    let bytes = [HEADER.as_bytes(), b"\n0,1,0,0,1,0,0,1,\xff\n"].concat();
    // A byte that is not UTF-8 is shown as U+FFFD, in one line.
    assert_eq!(
        input_error(&bytes[..]).to_string(),
        "row 1, column wi_z: '\u{fffd}' is not a number"
    );
}

#[test]
fn spaces_crlf_a_bom_and_trailing_blank_lines_are_fine() {
    let input = "\u{feff} ng_x , ng_y,ng_z,ns_x,ns_y,ns_z,wi_x,wi_y,\twi_z\r\n0,2,0,0,1,0,0,1,0\r\n1,1,0,1,1,0,0,1,0\r\n\r\n  \n\n";
    let out = run(
        input,
        &[Technique::Harsh.into()],
        &Params::default(),
        EvalFormat::Csv,
    );
    assert_eq!(rows(&out).len(), 2);
    let last = format!("{HEADER}\n0,1,0,0,1,0,0,1,0");
    assert_eq!(
        rows(&run(
            &last,
            &[Technique::Harsh.into()],
            &Params::default(),
            EvalFormat::Csv
        ))
        .len(),
        1
    );
}

#[test]
fn a_line_without_end_is_refused_without_reading_it() {
    let start = Instant::now();
    let endless = BufReader::new(std::io::repeat(b'1').take(1 << 30));
    let e = input_error(endless).to_string();
    assert!(
        e.contains("the header line is longer than 4096 bytes"),
        "{e}"
    );
    let rows = BufReader::new(
        std::io::Cursor::new(format!("{HEADER}\n0,1,0,0,1,0,0,1,0\n").into_bytes())
            .chain(std::io::repeat(b'7').take(1 << 30)),
    );
    let e = input_error(rows).to_string();
    assert_eq!(e, "row 2: the line is longer than 4096 bytes");
    assert!(
        start.elapsed() < Duration::from_secs(2),
        "{:?}",
        start.elapsed()
    );
}

/// A reader that hands out at most `step` bytes a call, to cut lines anywhere.
struct Trickle<'a> {
    data: &'a [u8],
    step: usize,
}

impl Read for Trickle<'_> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.step.min(buf.len()).min(self.data.len());
        buf[..n].copy_from_slice(&self.data[..n]);
        self.data = &self.data[n..];
        Ok(n)
    }
}

#[test]
fn output_is_the_same_however_the_input_arrives_and_across_chunks() {
    // Rows are about 90 bytes: some 2.3 chunks.
    let triples = random_triples(CHUNK_BYTES / 40);
    let input = csv(&triples, [1.0; 3]);
    let t = [Technique::DreamWorks.into()];
    let p = Params::default();
    let whole = run(&input, &t, &p, EvalFormat::Csv);
    assert_eq!(whole.lines().count(), triples.len() + 1);
    for step in [1usize, 7, 4099] {
        let small = &input[..input.len().min(40_000)];
        let want = run(small, &t, &p, EvalFormat::Csv);
        let reader = BufReader::with_capacity(
            13,
            Trickle {
                data: small.as_bytes(),
                step,
            },
        );
        let mut out = Vec::new();
        eval_csv(reader, &mut out, &t, &p, EvalFormat::Csv).unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), want, "step {step}");
    }
    // A bad row past the first chunk: every row before it is written, none after.
    let bad_row = triples.len() * 2 / 3;
    assert!(input[..input.len() * 2 / 3].len() > CHUNK_BYTES);
    let mut lines: Vec<&str> = input.lines().collect();
    lines[bad_row] = "0,1,0,x,1,0,0,1,0";
    let broken = lines.join("\n");
    let mut out = Vec::new();
    let e = eval_csv(broken.as_bytes(), &mut out, &t, &p, EvalFormat::Csv).unwrap_err();
    assert!(
        e.to_string()
            .starts_with(&format!("row {bad_row}, column ns_x")),
        "{e}"
    );
    let written = String::from_utf8(out).unwrap();
    assert_eq!(written.lines().count(), bad_row);
    assert!(whole.starts_with(&written));
    // A blank line at the end of a chunk, with rows in the next one.
    lines[bad_row] = "";
    let e = eval_csv(
        lines.join("\n").as_bytes(),
        std::io::sink(),
        &t,
        &p,
        EvalFormat::Csv,
    );
    assert!(
        e.unwrap_err()
            .to_string()
            .starts_with(&format!("row {bad_row}: blank line"))
    );
    let mut tail = lines[..=bad_row].join("\n");
    tail += "\n\n \n";
    let n = eval_csv(tail.as_bytes(), std::io::sink(), &t, &p, EvalFormat::Csv).unwrap();
    assert_eq!(n, bad_row as u64 - 1);
}

#[test]
fn columns_must_be_distinct() {
    let chiang = TechniqueRef::from(Technique::Chiang);
    assert!(check_columns(&[chiang.clone(), Technique::DreamWorks.into()]).is_ok());
    let e = check_columns(&[chiang.clone(), chiang]).unwrap_err();
    assert!(e.is_usage() && e.to_string().contains("'chiang'"), "{e}");
    let named = |n: &str| {
        TechniqueRef::from(UserRef::new(
            UserTechnique::new(n, "1", vec![], "").unwrap(),
        ))
    };
    assert!(check_columns(&[named("ng_x")]).is_err());
    assert!(check_columns(&[named("harsh"), Technique::Harsh.into()]).is_err());
    // Any name is a valid CSV column and JSON key.
    let odd = [named("a,\"b\"")];
    let input = format!("{HEADER}\n0,1,0,0,1,0,0,1,0\n");
    let out = run(&input, &odd, &Params::default(), EvalFormat::Csv);
    assert!(
        out.starts_with(&format!("{HEADER},\"a,\"\"b\"\"\"\n")),
        "{out}"
    );
    let json = run(&input, &odd, &Params::default(), EvalFormat::Json);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v[0]["a,\"b\""], serde_json::json!(1.0));
}
