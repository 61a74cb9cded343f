//! `handout`: the lesson page and its figures, written into a folder. Every image the page
//! links exists and decodes (the SVGs through librsvg, which `.ci/install-deps.sh` installs),
//! the claims table says what `metrics --claims` says, each figure is the one its "Made with"
//! command writes, and bad input leaves nothing behind.

// The helpers below run only inside tests, where a failed unwrap is a failed test.
#![allow(clippy::unwrap_used)]

use crate::common::{decode_png, folder, names, one_line, run, run_ok, stdout};
use std::path::Path;
use std::process::Command;

/// The quick handout of these tests: small panels and spheres, one sample.
const SMALL: [&str; 6] = ["--panel-size", "64", "--size", "48", "--spp", "1"];

fn handout(dir: &Path, extra: &[&str]) -> String {
    let mut args = vec!["handout", "--out", dir.to_str().unwrap()];
    args.extend(SMALL);
    args.extend(extra);
    stdout(&run_ok(&args))
}

/// The `src` of every `<img>` on the page.
fn images(html: &str) -> Vec<String> {
    html.split("<img ")
        .skip(1)
        .filter_map(|tag| tag.split("src=\"").nth(1)?.split('"').next())
        .map(str::to_owned)
        .collect()
}

#[test]
fn the_handout_links_images_that_exist_and_decode() {
    let tmp = folder("handout");
    let dir = tmp.path().join("lesson");
    let said = handout(&dir, &[]);
    assert!(
        said.starts_with("wrote ") && said.contains("index.html"),
        "{said}"
    );
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    let srcs = images(&html);
    assert_eq!(srcs.len(), 6, "{srcs:?}");
    for src in &srcs {
        let path = dir.join(src);
        assert!(path.is_file(), "{src} is linked but missing");
        if src.ends_with(".png") {
            let (info, _) = decode_png(&path);
            assert!(info.width > 64, "{src}");
        } else {
            let png = tmp.path().join(format!("{src}.png"));
            let o = Command::new("rsvg-convert")
                .args([path.to_str().unwrap(), "-o", png.to_str().unwrap()])
                .output()
                .unwrap_or_else(|e| panic!("rsvg-convert (librsvg2-bin) must be installed: {e}"));
            assert!(
                o.status.success(),
                "{src}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            let (info, _) = decode_png(&png);
            assert!(info.width > 300, "{src}");
        }
    }
    // The folder holds the page and its figures, nothing else (no temporary).
    let mut want: Vec<String> = srcs.clone();
    want.push("index.html".into());
    want.sort();
    assert_eq!(names(&dir), want);
}

#[test]
fn the_claims_table_matches_metrics_claims() {
    let tmp = folder("handout-claims");
    for alpha in ["0.05", "0.45"] {
        let dir = tmp.path().join(alpha);
        handout(&dir, &["--alpha", alpha]);
        let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
        let o = run_ok(&["metrics", "--claims", "--json", "--alpha", alpha]);
        let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let claims = report["claims"].as_array().unwrap();
        assert_eq!(claims.len(), terminator_core::claims::CLAIMS.len());
        for c in claims {
            let id = c["id"].as_str().unwrap();
            let at = html.find(&format!("id=\"claim-{id}\"")).expect("a row");
            let row = &html[at..at + html[at..].find("</tr>").unwrap()];
            let holds = c["holds"].as_bool().unwrap();
            assert!(
                row.contains(if holds { "✓" } else { "✗" }),
                "{id} at {alpha}: {row}"
            );
            let value = c["value"].as_f64().unwrap() as f32;
            assert!(
                row.contains(&format!("{value:.6}")),
                "{id}: {value} not in {row}"
            );
        }
        let hold = report["hold"].as_u64().unwrap();
        assert!(html.contains(&format!("{hold} of {} hold", claims.len())));
    }
}

/// Each figure is what its caption's command writes.
#[test]
fn each_figure_is_what_its_command_makes() {
    let tmp = folder("handout-same");
    let dir = tmp.path().join("lesson");
    handout(&dir, &["--alpha", "0.08"]);
    let fig = tmp.path().join("figure-1.png");
    run_ok(&[
        "figure",
        "--panel-size",
        "64",
        "--alpha",
        "0.08",
        "--delta",
        "0.1",
        "--out",
        fig.to_str().unwrap(),
    ]);
    assert_eq!(decode_png(&fig).1, decode_png(dir.join("figure-1.png")).1);
    let row = tmp.path().join("spheres.png");
    run_ok(&[
        "sphere",
        "--row",
        "--size",
        "48",
        "--spp",
        "1",
        "--alpha",
        "0.08",
        "--delta",
        "0.1",
        "--out",
        row.to_str().unwrap(),
    ]);
    assert_eq!(decode_png(&row).1, decode_png(dir.join("spheres.png")).1);
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(
        html.contains("figure --panel-size 64 --alpha 0.08 --delta 0.1 --out"),
        "{html}"
    );
    assert!(html.contains("sphere --row --size 48 --spp 1 --alpha 0.08 --delta 0.1"));
}

#[test]
fn bad_input_leaves_nothing_behind() {
    let tmp = folder("handout-bad");
    // α + δ past π/2: a usage error, and no folder.
    let dir = tmp.path().join("never");
    let o = run(&["handout", "--alpha", "1.5", "--out", dir.to_str().unwrap()]);
    let line = one_line(&o, 2);
    assert!(line.contains("1.6") || line.contains("π/2"), "{line}");
    assert!(!dir.exists());
    let o = run(&["handout", "--spp", "0", "--out", dir.to_str().unwrap()]);
    assert!(one_line(&o, 2).contains("spp"));
    assert!(!dir.exists());
    // A file where the folder should go: an I/O error, and the file kept.
    let file = tmp.path().join("notes.txt");
    std::fs::write(&file, "mine").unwrap();
    let mut args = vec!["handout", "--out", file.to_str().unwrap()];
    args.extend(SMALL);
    let o = run(&args);
    let line = one_line(&o, 1);
    assert!(
        line.contains("notes.txt") && line.contains("folder"),
        "{line}"
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "mine");
    // No panel reads the shading offset.
    let o = run(&["handout", "--offset", "0.3", "--out", dir.to_str().unwrap()]);
    assert!(one_line(&o, 2).contains("--offset"));
    assert!(!dir.exists());
    // A renderer's built-in constants cannot be overridden.
    let o = run(&[
        "handout",
        "--renderer",
        "moonray",
        "--alpha",
        "0.1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(one_line(&o, 2).contains("--alpha"));
    assert!(!dir.exists());
}
