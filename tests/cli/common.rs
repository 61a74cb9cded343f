//! Helpers shared by the tests that run the real `terminator-explorer` binary: running it,
//! checking how it failed, and decoding the files it writes.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The binary under test, with no display in its environment so that it never opens a window.
pub fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_terminator-explorer"));
    c.env_remove("DISPLAY").env_remove("WAYLAND_DISPLAY");
    c
}

/// Runs the binary with `args` and returns its output, whatever its exit status.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("binary runs")
}

/// Runs the binary with `args`, asserts that it succeeded (showing its stderr if not) and
/// returns its output.
#[track_caller]
pub fn run_ok(args: &[&str]) -> Output {
    let o = run(args);
    assert!(o.status.success(), "{}", stderr(&o));
    o
}

/// The binary's stderr as text, with any invalid UTF-8 replaced.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The binary's stdout as text, asserting that it is valid UTF-8.
#[track_caller]
pub fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("stdout is UTF-8")
}

/// The binary's stdout parsed as a JSON array, asserting that it is one.
#[track_caller]
pub fn json_rows(o: &Output) -> Vec<serde_json::Value> {
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("stdout is JSON");
    v.as_array().expect("stdout is a JSON array").clone()
}

/// Asserts a failure with the given exit code and exactly one line on stderr containing every
/// one of `needles`.
#[track_caller]
pub fn assert_fails(o: &Output, code: i32, needles: &[&str]) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(code), "stderr: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "expected one line, got: {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "{n:?} not in: {err}");
    }
}

/// Runs every case, asserting that each fails with exit code 2 and one line on stderr holding
/// all of its needles, and that `dir` is still empty afterwards (nothing half-written).
#[track_caller]
pub fn assert_usage_errors_leave_dir_empty(dir: &Path, cases: Vec<(Vec<&str>, Vec<&str>)>) {
    for (args, needles) in cases {
        let o = run(&args);
        assert_fails(&o, 2, &needles);
        assert!(dir_is_empty(dir), "{args:?} left a file");
    }
}

/// Whether the directory holds no entries at all.
pub fn dir_is_empty(dir: &Path) -> bool {
    std::fs::read_dir(dir)
        .expect("directory reads")
        .next()
        .is_none()
}

/// Decodes the PNG at `path`, asserting that it decodes, and returns its header and pixels.
#[track_caller]
pub fn decode_png(path: impl AsRef<Path>) -> (png::Info<'static>, Vec<u8>) {
    let file = std::fs::File::open(path.as_ref()).expect("PNG opens");
    let decoder = png::Decoder::new(std::io::BufReader::new(file));
    let mut reader = decoder.read_info().expect("PNG header decodes");
    let mut buf = vec![
        0;
        reader
            .output_buffer_size()
            .expect("PNG size fits in memory")
    ];
    let frame = reader.next_frame(&mut buf).expect("PNG pixels decode");
    buf.truncate(frame.buffer_size());
    (reader.info().clone(), buf)
}

/// Decodes the PNG at `path` like [`decode_png`] and asserts that it is `width` × `height`.
#[track_caller]
pub fn decode_png_sized(
    path: impl AsRef<Path>,
    width: u32,
    height: u32,
) -> (png::Info<'static>, Vec<u8>) {
    let (info, pixels) = decode_png(path);
    assert_eq!((info.width, info.height), (width, height));
    (info, pixels)
}

/// The text of the PNG's UTF-8 text chunk with keyword `key`, if it has one.
pub fn text_chunk(info: &png::Info<'_>, key: &str) -> Option<String> {
    info.utf8_text
        .iter()
        .find(|c| c.keyword == key)
        .map(|c| c.get_text().expect("text chunk decodes"))
}

/// Asserts that the PNG has a UTF-8 text chunk `key` whose text is exactly `want`.
#[track_caller]
pub fn assert_chunk(info: &png::Info<'_>, key: &str, want: &str) {
    assert_eq!(text_chunk(info, key).as_deref(), Some(want));
}

/// The last column of every row of the CSV file at `path`, after its header line.
#[track_caller]
pub fn csv_values(path: impl AsRef<Path>) -> Vec<f32> {
    let text = std::fs::read_to_string(path.as_ref()).expect("CSV reads");
    text.lines()
        .skip(1)
        .map(|l| {
            let last = l.rsplit(',').next().expect("a row has a column");
            last.parse().expect("the last column is a number")
        })
        .collect()
}

/// The path of one of the example technique files shipped in `techniques/`.
pub fn example_technique(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("techniques")
        .join(file)
}

/// One of the example maps or meshes shipped in `assets/`.
pub fn asset(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets")
        .join(name)
}

/// An EXR's width and its channels by name.
pub fn exr_channels(path: &Path) -> (usize, HashMap<String, Vec<f32>>) {
    use exr::prelude::*;
    let image = read_all_flat_layers_from_file(path).expect("the EXR reads back");
    let layer = &image.layer_data[0];
    let channels = layer
        .channel_data
        .list
        .iter()
        .map(|c| (c.name.to_string(), c.sample_data.values_as_f32().collect()))
        .collect();
    (layer.size.0, channels)
}

/// A fresh folder whose own name has no `.tmp` in it (unlike `tempfile::tempdir`'s), so that a
/// message can be checked for a temporary's suffix.
pub fn folder(prefix: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(prefix)
        .tempdir()
        .expect("temporary folder")
}

/// The names in `dir`, hidden ones included, sorted.
pub fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("directory reads")
        .map(|e| {
            e.expect("entry reads")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    v.sort();
    v
}

/// Asserts the exit code (not a death by signal) and exactly one line on stderr, and returns
/// that line.
#[track_caller]
pub fn one_line(o: &Output, code: i32) -> String {
    let err = stderr(o);
    assert_eq!(
        o.status.code(),
        Some(code),
        "status {:?}, stderr: {err}",
        o.status
    );
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "expected one line, got: {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    err.trim_end().to_owned()
}
