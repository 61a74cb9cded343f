//! `eval`: G for (Ng, Ns, ωi) triples a renderer dumped, read as CSV and written back as CSV or
//! JSON with one column per technique, streamed in bounded memory. It is how a TD checks their
//! renderer's numbers against the tool's.
//!
//! The input is CSV with exactly the header [`HEADER`] (whitespace around each name allowed),
//! then one row per triple. Vectors need not be unit length: each is normalised; a zero vector,
//! or a component that is not a finite number, is an error naming its row (and column). Rows
//! are counted from 1 after the header. Blank lines are allowed only at the end. A line longer
//! than [`MAX_LINE`] bytes is refused once the chunk that passes the bound is read (at most
//! [`CHUNK_BYTES`]), never read whole.
//!
//! The output repeats the nine input columns, each value as the input wrote it (so a row's
//! first nine fields can be diffed against the dump; in JSON a value that is not a JSON
//! number, such as `.5`, is written as the shortest text that reads back as the same `f32`),
//! then G of each technique in a column named by its id:
//! [`TechniqueRef::g_vector`] on the row's vectors, so under a renderer profile
//! ([`Params::renderer`]) a built-in it ships gives [`crate::renderer::Renderer::g`] of the
//! row's dot products.
//!
//! Streaming: the input is read in chunks of whole lines, at most [`CHUNK_BYTES`] each; while
//! one chunk is split into lines, parsed, evaluated and formatted in parallel (rayon, pieces of
//! about 192 KiB), the next is read on the calling thread; each chunk's output is written with
//! a few large writes. Memory is bounded by two chunks and their output, never by the file. On
//! a bad row, every row before it has been written, and nothing after.

use crate::framework::Cosines;
use crate::params::Params;
use crate::technique_ref::TechniqueRef;
use crate::text::excerpt;
use crate::{Error, Result as CoreResult};
use glam::Vec3;
use rayon::prelude::*;
use std::fmt;
use std::io::{self, BufRead, Read, Write};
use std::path::Path;

/// The input's columns, in order: Ng, Ns and ωi, x, y and z each.
pub const COLUMNS: [&str; 9] = [
    "ng_x", "ng_y", "ng_z", "ns_x", "ns_y", "ns_z", "wi_x", "wi_y", "wi_z",
];

/// The header the input must start with (whitespace around each name is allowed).
pub const HEADER: &str = "ng_x,ng_y,ng_z,ns_x,ns_y,ns_z,wi_x,wi_y,wi_z";

/// The longest input line accepted, in bytes (without its line ending).
pub const MAX_LINE: usize = 4096;

/// The most bytes read into one chunk (about 80 Ki rows of a typical dump). A chunk holds
/// whole lines: the start of a line it cuts is carried into the next.
pub const CHUNK_BYTES: usize = 8 << 20;

/// How `eval` writes its rows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum EvalFormat {
    /// CSV: the header, then one line per row.
    #[default]
    Csv,
    /// A JSON array with one object per row (keys: the column names), one object a line.
    Json,
}

/// Where in the input a mistake is, and what it is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputError {
    /// The row, counted from 1 after the header; `None` for the header (or the empty input).
    pub row: Option<u64>,
    /// The column, where one value is at fault.
    pub column: Option<&'static str>,
    /// What is wrong, e.g. "'abc' is not a number".
    pub message: String,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.row, self.column) {
            (None, _) => f.write_str(&self.message),
            (Some(r), None) => write!(f, "row {r}: {}", self.message),
            (Some(r), Some(c)) => write!(f, "row {r}, column {c}: {}", self.message),
        }
    }
}

/// Why [`eval_csv`] stopped.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    /// The input is not what `eval` reads: a usage error.
    #[error("{0}")]
    Input(InputError),
    /// Reading the input failed.
    #[error("cannot read the input: {0}")]
    Read(io::Error),
    /// Writing the output failed (a closed pipe shows as [`io::ErrorKind::BrokenPipe`]).
    #[error("cannot write the output: {0}")]
    Write(io::Error),
}

impl EvalError {
    /// The core error for this failure, `input` being the file read (`None`: standard input):
    /// [`Error::InvalidCsv`] (usage), [`Error::Read`] or [`Error::ReadStdin`], and
    /// [`Error::WriteStdout`] (I/O).
    pub fn into_error(self, input: Option<&Path>) -> Error {
        match (self, input) {
            (EvalError::Input(e), _) => Error::InvalidCsv {
                input: input.map_or_else(
                    || "standard input".to_owned(),
                    |p| format!("'{}'", p.display()),
                ),
                message: e.to_string(),
            },
            (EvalError::Read(source), Some(path)) => Error::Read {
                path: path.to_path_buf(),
                source,
            },
            (EvalError::Read(source), None) => Error::ReadStdin(source),
            (EvalError::Write(source), _) => Error::WriteStdout(source),
        }
    }
}

/// Checks that the techniques' columns are distinct from each other and from the input's (a
/// user technique is named by its name), so every CSV column and JSON key is unique.
pub fn check_columns(techniques: &[TechniqueRef]) -> CoreResult<()> {
    for (k, t) in techniques.iter().enumerate() {
        let id = t.id();
        if COLUMNS.contains(&id) || techniques[..k].iter().any(|u| u.id() == id) {
            return Err(Error::RepeatedColumn {
                name: excerpt(id, 40),
            });
        }
    }
    Ok(())
}

/// Reads the CSV rows of `input` and writes, for each, its nine values and G of each of
/// `techniques` under `params` to `output` as `format`; returns the number of rows written.
/// See the [module documentation](self) for the input, the output and the bounds.
///
/// Pass `output` unbuffered or with a large buffer: each chunk is written with a few large
/// writes. It is flushed at the end. Rows before a bad one are written before the error is
/// returned, and in JSON the array is closed, so what was written is a valid document.
pub fn eval_csv(
    mut input: impl BufRead,
    mut output: impl Write,
    techniques: &[TechniqueRef],
    params: &Params,
    format: EvalFormat,
) -> Result<u64, EvalError> {
    let layout = Layout::new(techniques, format);
    if let Err(e) = read_header(&mut input).and_then(|h| check_header(&h)) {
        // JSON output is a document whatever the input was: empty, CR-only, binary or a bad
        // header give the empty array, and the error goes to standard error.
        if format == EvalFormat::Json {
            output
                .write_all(b"[]\n")
                .and_then(|()| output.flush())
                .map_err(EvalError::Write)?;
        }
        return Err(e);
    }
    let mut sink = Sink::default();
    output.write_all(&layout.start).map_err(EvalError::Write)?;
    let mut reader = Reader {
        input,
        carry: Vec::new(),
        eof: false,
    };
    let (mut chunk, mut next) = (Vec::new(), Vec::new());
    let mut read = reader.fill(&mut chunk);
    loop {
        let too_long = read?;
        if chunk.is_empty() && !too_long {
            break;
        }
        let more = !too_long && !reader.eof;
        let (pieces, next_read) = std::thread::scope(|s| {
            // The chunk is processed while the next one is read; where no thread can be
            // started (little memory), one after the other.
            let work = (!crate::memory::one_thread())
                .then(|| {
                    std::thread::Builder::new()
                        .name("eval".to_owned())
                        .spawn_scoped(s, || process(&chunk, techniques, params, &layout))
                        .ok()
                })
                .flatten();
            let next_read = if more {
                reader.fill(&mut next)
            } else {
                next.clear();
                Ok(false)
            };
            let pieces = match work {
                Some(work) => work
                    .join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
                None => process(&chunk, techniques, params, &layout),
            };
            (pieces, next_read)
        });
        let written = sink.write(&mut output, pieces, format).and_then(|()| {
            if too_long {
                Err(EvalError::Input(InputError {
                    row: Some(sink.lines + 1),
                    column: None,
                    message: format!("the line is longer than {MAX_LINE} bytes"),
                }))
            } else {
                Ok(())
            }
        });
        if let Err(e) = written {
            // The rows before a bad one stay a whole document: JSON's array is closed.
            if matches!(e, EvalError::Input(_)) {
                let _ = output
                    .write_all(layout.end(sink.rows))
                    .and_then(|()| output.flush());
            }
            return Err(e);
        }
        read = next_read;
        std::mem::swap(&mut chunk, &mut next);
    }
    output
        .write_all(layout.end(sink.rows))
        .and_then(|()| output.flush())
        .map_err(EvalError::Write)?;
    Ok(sink.rows)
}

/// Reads the header line, at most [`MAX_LINE`] bytes of it, without its line ending.
fn read_header<R: BufRead>(input: &mut R) -> Result<Vec<u8>, EvalError> {
    let mut line = Vec::new();
    Read::take(&mut *input, MAX_LINE as u64 + 1)
        .read_until(b'\n', &mut line)
        .map_err(EvalError::Read)?;
    let ended = line.ends_with(b"\n");
    if ended {
        line.pop();
    }
    if !ended && line.len() > MAX_LINE {
        return Err(EvalError::Input(InputError {
            row: None,
            column: None,
            message: format!("the header line is longer than {MAX_LINE} bytes"),
        }));
    }
    if line.is_empty() && !ended {
        return Err(EvalError::Input(InputError {
            row: None,
            column: None,
            message: format!(
                "it is empty: expected the header {HEADER}, then one row per (Ng, Ns, ωi)"
            ),
        }));
    }
    Ok(line)
}

/// The header line's check: exactly [`COLUMNS`], whitespace around each allowed, after a
/// UTF-8 byte-order mark if there is one.
fn check_header(line: &[u8]) -> Result<(), EvalError> {
    let line = line.strip_suffix(b"\r").unwrap_or(line);
    let line = line.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(line);
    let text = String::from_utf8_lossy(line);
    let names: Vec<&str> = text.split(',').map(str::trim).collect();
    if names != COLUMNS && text.contains('\r') {
        return Err(EvalError::Input(InputError {
            row: None,
            column: None,
            message: "its lines end with a carriage return alone: end them with LF or CRLF".into(),
        }));
    }
    if names != COLUMNS {
        return Err(EvalError::Input(InputError {
            row: None,
            column: None,
            message: format!(
                "the header must be {HEADER} (spaces around names allowed), got '{}'",
                excerpt(&text, 80)
            ),
        }));
    }
    Ok(())
}

/// Reads the input in chunks of whole lines.
struct Reader<R> {
    /// The input.
    input: R,
    /// The start of a line that the last chunk cut.
    carry: Vec<u8>,
    /// Whether the input has ended.
    eof: bool,
}

impl<R: BufRead> Reader<R> {
    /// Replaces `chunk` with the next whole lines: about [`CHUNK_BYTES`] of them, or the rest
    /// of the input. Returns `true` if it stopped at a line longer than [`MAX_LINE`] bytes
    /// (within the chunk that passed the bound), `chunk` then holding the lines before it.
    fn fill(&mut self, chunk: &mut Vec<u8>) -> Result<bool, EvalError> {
        chunk.clear();
        chunk.append(&mut self.carry);
        if !self.eof {
            // Straight into the chunk's spare room (a buffered reader passes a read this large
            // through), never copied twice.
            let want = CHUNK_BYTES.saturating_sub(chunk.len());
            let got = Read::take(&mut self.input, want as u64)
                .read_to_end(chunk)
                .map_err(EvalError::Read)?;
            self.eof = got < want;
        }
        let line_start = memchr::memrchr(b'\n', chunk).map_or(0, |i| i + 1);
        if chunk.len() - line_start > MAX_LINE {
            chunk.truncate(line_start);
            return Ok(true);
        }
        if !self.eof {
            self.carry.extend_from_slice(&chunk[line_start..]);
            chunk.truncate(line_start);
        }
        Ok(false)
    }
}

/// The fixed text around the values: what starts the output, each value's prefix, each row's
/// end, and what ends it.
struct Layout {
    format: EvalFormat,
    /// What the output starts with: the CSV header, or `[`.
    start: Vec<u8>,
    /// The text before each value of a row (its key in JSON), input columns first.
    before: Vec<Vec<u8>>,
    /// The text after each row.
    row_end: &'static [u8],
}

impl Layout {
    fn new(techniques: &[TechniqueRef], format: EvalFormat) -> Self {
        let names: Vec<&str> = COLUMNS
            .iter()
            .copied()
            .chain(techniques.iter().map(TechniqueRef::id))
            .collect();
        match format {
            EvalFormat::Csv => {
                let header: Vec<String> = names.iter().map(|n| csv_field(n)).collect();
                let before = (0..names.len())
                    .map(|k| if k == 0 { vec![] } else { b",".to_vec() })
                    .collect();
                Self {
                    format,
                    start: format!("{}\n", header.join(",")).into_bytes(),
                    before,
                    row_end: b"\n",
                }
            }
            EvalFormat::Json => {
                let before = names
                    .iter()
                    .enumerate()
                    .map(|(k, n)| {
                        let lead = if k == 0 { ",\n{" } else { "," };
                        format!("{lead}{}:", json_string(n)).into_bytes()
                    })
                    .collect();
                Self {
                    format,
                    start: b"[".to_vec(),
                    before,
                    row_end: b"}",
                }
            }
        }
    }

    /// What ends the output after `rows` rows.
    fn end(&self, rows: u64) -> &'static [u8] {
        match (self.format, rows) {
            (EvalFormat::Csv, _) => b"",
            (EvalFormat::Json, 0) => b"]\n",
            (EvalFormat::Json, _) => b"\n]\n",
        }
    }
}

/// A CSV field: as it is, or quoted (RFC 4180) if it holds a comma, a quote or a line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// A JSON string literal of `s` (RFC 8259: quote, backslash and control characters escaped).
fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if u32::from(c) < 0x20 => out.push_str(&format!("\\u{:04x}", u32::from(c))),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Why a piece stopped before its end.
enum Stop {
    /// A bad row (its row counted from 1 in the piece).
    Bad(InputError),
    /// Every line from this one (counted from 1 in the piece) to the piece's end is blank.
    BlankFrom(u64),
}

/// The output of one piece of a chunk: its rows' text, how many lines it read and how many
/// rows it wrote, and where it stopped.
struct Piece {
    out: Vec<u8>,
    lines: u64,
    rows: u64,
    stop: Option<Stop>,
}

/// The bytes of a chunk each parallel piece takes (whole lines, so a little more).
const PIECE_BYTES: usize = 192 << 10;

/// Parses, evaluates and formats a chunk of whole lines, in pieces of about [`PIECE_BYTES`]
/// over rayon.
fn process(
    chunk: &[u8],
    techniques: &[TechniqueRef],
    params: &Params,
    layout: &Layout,
) -> Vec<Piece> {
    let mut ranges = Vec::new();
    let mut start = 0;
    while start < chunk.len() {
        let end = (start + PIECE_BYTES).min(chunk.len());
        let end = memchr::memchr(b'\n', &chunk[end..]).map_or(chunk.len(), |i| end + i + 1);
        ranges.push(start..end);
        start = end;
    }
    ranges
        .into_par_iter()
        .map(|r| piece(&chunk[r], techniques, params, layout))
        .collect()
}

/// One row: where its nine values stand in the piece's text, and its three vectors
/// normalised.
struct Row {
    /// Each value's text (trimmed), as a byte range of the piece.
    fields: [(u32, u32); 9],
    unit: [Vec3; 3],
}

/// The whole lines `text`: parsed up to the first bad one, evaluated and formatted.
fn piece(text: &[u8], techniques: &[TechniqueRef], params: &Params, layout: &Layout) -> Piece {
    let mut rows = Vec::with_capacity(text.len() / 64);
    let (mut stop, mut blank) = (None, None);
    let (mut pos, mut lines) = (0, 0u64);
    while pos < text.len() {
        let end = memchr::memchr(b'\n', &text[pos..]).map_or(text.len(), |i| pos + i);
        let line_start = pos;
        let line = &text[pos..end];
        let line = line.strip_suffix(b"\r").unwrap_or(line);
        pos = end + 1;
        lines += 1;
        if line.iter().all(u8::is_ascii_whitespace) {
            blank = blank.or(Some(lines));
            continue;
        }
        let parsed = match blank {
            Some(b) => Err(blank_before_rows(b)),
            None if line.len() > MAX_LINE => Err(InputError {
                row: Some(lines),
                column: None,
                message: format!("the line is longer than {MAX_LINE} bytes"),
            }),
            None => parse_row(line, line_start, lines),
        };
        match parsed {
            Ok(r) => rows.push(r),
            Err(e) => {
                stop = Some(Stop::Bad(e));
                break;
            }
        }
    }
    if stop.is_none() {
        stop = blank.map(Stop::BlankFrom);
    }
    let g = evaluate(&rows, techniques, params);
    Piece {
        out: format_rows(text, &rows, &g, layout),
        lines,
        rows: rows.len() as u64,
        stop,
    }
}

/// The error for a blank line at `row` that more rows follow.
fn blank_before_rows(row: u64) -> InputError {
    InputError {
        row: Some(row),
        column: None,
        message: "blank line before more rows (only blank lines at the end are allowed)".into(),
    }
}

/// Parses one row, `line` starting at byte `offset` of its piece: nine finite numbers, no
/// vector zero.
///
/// One pass: each value is read where it starts (`fast-float2`'s partial parse), and must be
/// followed by blanks and a comma (or the line's end). Anything else is looked at again as a
/// whole field, to say what is wrong with it.
fn parse_row(line: &[u8], offset: usize, row: u64) -> Result<Row, InputError> {
    let bad = |column, message| InputError {
        row: Some(row),
        column,
        message,
    };
    let blank = |b: u8| b == b' ' || b == b'\t';
    let mut values = [0.0f32; 9];
    let mut fields = [(0u32, 0u32); 9];
    let mut pos = 0;
    for (k, column) in COLUMNS.into_iter().enumerate() {
        while pos < line.len() && blank(line[pos]) {
            pos += 1;
        }
        let start = pos;
        let read = fast_float2::parse_partial::<f32, _>(&line[start..])
            .ok()
            .filter(|(v, _)| v.is_finite())
            .and_then(|(v, n)| {
                let mut after = start + n;
                while after < line.len() && blank(line[after]) {
                    after += 1;
                }
                (after == line.len() || line[after] == b',').then_some((v, start + n, after))
            });
        let Some((v, end, after)) = read else {
            let field_end = memchr::memchr(b',', &line[start..]).map_or(line.len(), |i| start + i);
            let mut field = &line[start..field_end];
            while let [rest @ .., last] = field
                && blank(*last)
            {
                field = rest;
            }
            if k == 0 && !line.contains(&b',') {
                let sep = [b';', b'\t', b' ', b'|']
                    .into_iter()
                    .find(|b| line.contains(b));
                let hint = sep.map_or(String::new(), |b| {
                    format!(", this line seems to use {:?}", char::from(b))
                });
                return Err(bad(
                    None,
                    format!("1 value, expected 9 separated by commas{hint}"),
                ));
            }
            let message = match parse_value(field) {
                Err(m) => m.to_string(),
                Ok(_) => format!("'{}' is not a number", String::from_utf8_lossy(field)),
            };
            return Err(bad(Some(column), message));
        };
        values[k] = v;
        // A line is at most MAX_LINE bytes and a piece a few hundred KiB: u32 holds both.
        fields[k] = ((offset + start) as u32, (offset + end) as u32);
        let more = after < line.len();
        if more != (k < 8) {
            let count = memchr::memchr_iter(b',', line).count() + 1;
            return Err(bad(None, format!("{count} values, expected 9 ({HEADER})")));
        }
        pos = after + 1;
    }
    let mut unit = [Vec3::ZERO; 3];
    for (k, name) in ["ng", "ns", "wi"].into_iter().enumerate() {
        let v = Vec3::from_slice(&values[3 * k..3 * k + 3]);
        unit[k] = normalise(v).ok_or_else(|| {
            let why = if line_has_nonzero(line, 3 * k) {
                " (its components are below the smallest 32-bit float, 1.4e-45)"
            } else {
                ""
            };
            bad(None, format!("{name} is zero{why}"))
        })?;
    }
    Ok(Row { fields, unit })
}

/// Whether any of the three values from field `first` of `line` has a non-zero digit: a
/// vector that reads as zero in f32 without being written as zero.
fn line_has_nonzero(line: &[u8], first: usize) -> bool {
    line.split(|&b| b == b',').skip(first).take(3).any(|field| {
        let mantissa = field
            .split(|&b| b == b'e' || b == b'E')
            .next()
            .unwrap_or(field);
        mantissa.iter().any(|b| (b'1'..=b'9').contains(b))
    })
}

/// Why a field is not a value.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
enum ValueFault {
    /// Nothing between the commas.
    #[error("the value is empty, expected a number")]
    Empty,
    /// A word for a number that is not finite (`inf`, `nan`).
    #[error("'{0}' is not a finite number")]
    NotFinite(String),
    /// Digits beyond the f32 range.
    #[error("'{0}' is beyond the 32-bit float range (±3.4e38)")]
    OutOfRange(String),
    /// Not a number at all.
    #[error("'{0}' is not a number")]
    NotANumber(String),
}

/// One value: a finite decimal number (as Rust's `f32` parsing reads it: an optional sign,
/// digits with an optional point, an optional exponent); `Err` says what it is instead.
/// `fast-float2` (Lemire's algorithm) parses it, correctly rounded, much faster than the
/// standard library; the words it also knows (`inf`, `nan`) are refused as not finite.
fn parse_value(field: &[u8]) -> Result<f32, ValueFault> {
    if field.is_empty() {
        return Err(ValueFault::Empty);
    }
    let text = || excerpt(&String::from_utf8_lossy(field), 40);
    let word = field.iter().any(u8::is_ascii_alphabetic)
        && !field
            .iter()
            .all(|b| b.is_ascii_digit() || b".+-eE".contains(b));
    match fast_float2::parse::<f32, _>(field) {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) if word => Err(ValueFault::NotFinite(text())),
        Ok(_) => Err(ValueFault::OutOfRange(text())),
        Err(_) => Err(ValueFault::NotANumber(text())),
    }
}

/// `v` at unit length, scaled first so that neither a huge nor a tiny finite vector overflows
/// or underflows; `None` for the zero vector. How `eval` (and the Python package's `g`) read
/// a vector that need not be unit length.
pub fn normalise(v: Vec3) -> Option<Vec3> {
    let m = v.abs().max_element();
    (m > 0.0).then(|| (v / m).normalize())
}

/// G of each technique for each row: technique-major, `rows.len()` values each.
fn evaluate(rows: &[Row], techniques: &[TechniqueRef], params: &Params) -> Vec<Vec<f32>> {
    let unit: Vec<[Vec3; 3]> = rows.iter().map(|r| r.unit).collect();
    let cosines = cosines_of(&unit);
    techniques
        .iter()
        .map(|t| {
            let mut g = vec![0.0; rows.len()];
            g_of_unit_rows(t, params, &unit, &cosines, &mut g);
            g
        })
        .collect()
}

/// The framework's cosines of each row of unit vectors (Ng, Ns, ωi), as [`normalise`] gives
/// them. ([`Cosines::from_vectors`] normalises them once more; skipping that would move G by
/// up to 2.6e-5 on a quarter of random rows, so `eval`'s numbers keep it.)
///
/// # Panics
/// If a vector is zero or not finite ([`normalise`] gives none such).
pub fn cosines_of(unit: &[[Vec3; 3]]) -> Vec<Cosines> {
    // Many rows at once, [`Cosines::from_vectors`]' numbers to the bit.
    let columns = [0, 1, 2].map(|i| {
        let mut s = crate::batch::Soa::default();
        unit.iter().for_each(|r| s.push(r[i]));
        s
    });
    let mut out = Vec::new();
    let [ng, ns, wi] = &columns;
    crate::batch::cosines_soa(ng, ns, wi, &mut Default::default(), &mut out);
    out
}

/// Whether [`g_of_unit_rows`] reads the rows' unit vectors for `technique` under `params` (a
/// built-in whose renderer profile has its own code), or their cosines alone.
pub fn reads_unit_rows(technique: &TechniqueRef, params: &Params) -> bool {
    technique
        .builtin()
        .is_some_and(|b| params.renderer.ships_own(b))
}

/// G of `technique` under `params` for each row of unit vectors (Ng, Ns, ωi) into `out`,
/// `cosines` being [`cosines_of`] the rows: a built-in whose renderer profile has its own
/// code runs [`TechniqueRef::g_vector`] row by row; everything else runs over the rows'
/// cosines at once ([`TechniqueRef::g_many`]), the same values as `g_vector`. What `eval`
/// writes in a technique's column. `unit` may be empty where [`reads_unit_rows`] is false.
///
/// # Panics
/// If `cosines` and `out` differ in length, or `unit` does where it is read.
pub fn g_of_unit_rows(
    technique: &TechniqueRef,
    params: &Params,
    unit: &[[Vec3; 3]],
    cosines: &[Cosines],
    out: &mut [f32],
) {
    assert_eq!(cosines.len(), out.len(), "one G per row");
    match technique.builtin() {
        Some(b) if params.renderer.ships_own(b) => {
            assert_eq!(unit.len(), out.len(), "one G per row");
            for (g, &[ng, ns, wi]) in out.iter_mut().zip(unit) {
                *g = technique.g_vector(ng, ns, wi, params);
            }
        }
        _ => technique.g_many(cosines, params, out),
    }
}

/// The rows' text: each input value as the input wrote it (in JSON, rewritten by zmij where
/// the input's text is not a JSON number, such as `.5` or `+1`), then each G, shortest
/// round-trip (zmij), each after its prefix, then the row's end.
fn format_rows(text: &[u8], rows: &[Row], g: &[Vec<f32>], layout: &Layout) -> Vec<u8> {
    let mut out = Vec::with_capacity(rows.len() * (12 * (9 + g.len()) + 8) + text.len());
    let mut buf = zmij::Buffer::new();
    let (inputs, outputs) = layout.before.split_at(9);
    let json = layout.format == EvalFormat::Json;
    for (k, r) in rows.iter().enumerate() {
        for (before, &(a, b)) in inputs.iter().zip(&r.fields) {
            put_before(&mut out, before);
            let field = &text[a as usize..b as usize];
            if json && !is_json_number(field) {
                let v = fast_float2::parse::<f32, _>(field).unwrap_or(0.0);
                out.extend_from_slice(buf.format(v).as_bytes());
            } else {
                out.extend_from_slice(field);
            }
        }
        for (before, g) in outputs.iter().zip(g) {
            put_before(&mut out, before);
            out.extend_from_slice(buf.format(g[k]).as_bytes());
        }
        out.extend_from_slice(layout.row_end);
    }
    out
}

/// Appends a value's prefix (a CSV comma is pushed, not copied).
#[inline]
fn put_before(out: &mut Vec<u8>, before: &[u8]) {
    match before {
        [] => {}
        [b] => out.push(*b),
        b => out.extend_from_slice(b),
    }
}

/// Whether `s` is a number as JSON writes one (RFC 8259 §6): `-`? (`0` | [1-9] digits)
/// (`.` digits)? ([eE] [+-]? digits)?.
fn is_json_number(s: &[u8]) -> bool {
    let digits = |s: &[u8]| s.iter().take_while(|c| c.is_ascii_digit()).count();
    let s = s.strip_prefix(b"-").unwrap_or(s);
    let n = digits(s);
    if n == 0 || (n > 1 && s[0] == b'0') {
        return false;
    }
    let mut s = &s[n..];
    if let Some(rest) = s.strip_prefix(b".") {
        let n = digits(rest);
        if n == 0 {
            return false;
        }
        s = &rest[n..];
    }
    if let Some(rest) = s.strip_prefix(b"e").or_else(|| s.strip_prefix(b"E")) {
        let rest = rest
            .strip_prefix(b"+")
            .or_else(|| rest.strip_prefix(b"-"))
            .unwrap_or(rest);
        let n = digits(rest);
        if n == 0 {
            return false;
        }
        s = &rest[n..];
    }
    s.is_empty()
}

/// Writes pieces in order and tracks what crosses them: the lines read and rows written, and a
/// blank line that must be followed by blank lines only.
#[derive(Default)]
struct Sink {
    lines: u64,
    rows: u64,
    blank: Option<u64>,
}

impl Sink {
    /// Writes the pieces' rows up to the first problem, which it returns with its row counted
    /// from the header.
    fn write(
        &mut self,
        output: &mut impl Write,
        pieces: Vec<Piece>,
        format: EvalFormat,
    ) -> Result<(), EvalError> {
        for p in pieces {
            if let Some(b) = self.blank {
                let all_blank = matches!(p.stop, Some(Stop::BlankFrom(1)));
                if p.rows > 0 || !all_blank {
                    return Err(EvalError::Input(blank_before_rows(b)));
                }
                self.lines += p.lines;
                continue;
            }
            // JSON: every row starts ",\n{"; the first row of the output drops the comma.
            let skip = usize::from(format == EvalFormat::Json && self.rows == 0 && p.rows > 0);
            output.write_all(&p.out[skip..]).map_err(EvalError::Write)?;
            self.rows += p.rows;
            match p.stop {
                Some(Stop::Bad(mut e)) => {
                    e.row = e.row.map(|r| r + self.lines);
                    return Err(EvalError::Input(e));
                }
                Some(Stop::BlankFrom(r)) => self.blank = Some(self.lines + r),
                None => {}
            }
            self.lines += p.lines;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `parse_value` reads what the standard library reads, bit for bit, and refuses the rest.
    #[test]
    fn values_parse_as_std_does() {
        let fixed = [
            "0",
            "-0",
            "+0.0",
            "1",
            "0.1",
            "-0.5",
            "1.5e3",
            "2E-7",
            ".5",
            "5.",
            "123456789",
            "0.83712345",
            "3.4028235e38",
            "1.1754944e-38",
            "1e-45",
            "9007199254740991",
            "0000.0001",
            "16777217",
            "1.00000005960464477539",
        ];
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut cases: Vec<String> = fixed.iter().map(|s| (*s).to_owned()).collect();
        for _ in 0..100_000 {
            let r = next();
            let v = f32::from_bits(r as u32);
            if v.is_finite() {
                cases.push(v.to_string());
                cases.push(format!("{v:e}"));
                cases.push(format!("{v:.9}"));
            }
            let digits = (r >> 32) % 10_000_000_000;
            let e = ((r >> 48) % 30) as i32 - 15;
            cases.push(format!("{digits}e{e}"));
            cases.push(format!("-0.{digits:010}"));
        }
        for c in &cases {
            let want: f32 = c.parse().unwrap();
            let got = parse_value(c.as_bytes()).unwrap();
            assert_eq!(got.to_bits(), want.to_bits(), "{c}");
        }
        for bad in [
            "", "-", ".", "e5", "1e", "1e+", "1..2", "1,2", "0x10", "1 2", "abc",
        ] {
            let e = parse_value(bad.as_bytes()).unwrap_err().to_string();
            assert!(e.contains("number"), "{bad}: {e}");
        }
        for huge in ["1e39", "-3.5e38", "1e400"] {
            let e = parse_value(huge.as_bytes()).unwrap_err().to_string();
            assert!(e.contains("beyond the 32-bit float range"), "{huge}: {e}");
        }
        for word in ["inf", "-inf", "NaN", "infinity"] {
            let e = parse_value(word.as_bytes()).unwrap_err().to_string();
            assert!(e.contains("not a finite number"), "{word}: {e}");
        }
    }

    /// JSON's number grammar: what the input may pass through as it is.
    #[test]
    fn json_numbers() {
        for ok in ["0", "-0", "1", "0.5", "-12.25e-3", "1E5", "3e+2", "100"] {
            assert!(is_json_number(ok.as_bytes()), "{ok}");
        }
        for not in [
            "", "-", ".5", "5.", "+1", "01", "1e", "1e+", "0x1", "1.e3", "--1",
        ] {
            assert!(!is_json_number(not.as_bytes()), "{not}");
        }
    }
}
