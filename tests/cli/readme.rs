//! The samples of the README and the guide (`docs/`) are the program's: the `metrics` and
//! `metrics --claims` output they show is what those print, the README's commands print the
//! lines it shows under them, and every command of their `sh` blocks runs (at a small size, so
//! the test stays quick) and succeeds.

// Test helpers unwrap: a panic here is the failure report.
#![allow(clippy::unwrap_used)]

use crate::common::{run, stderr};
use std::path::Path;
use terminator_core::eval::HEADER;

/// The README and every page of the guide, one after another (a marker names one place).
fn readme() -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut pages: Vec<_> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    pages.sort();
    let mut text = std::fs::read_to_string(root.join("README.md")).unwrap();
    for page in pages {
        text += &std::fs::read_to_string(page).unwrap();
    }
    text
}

/// The fenced block right after the first line of the README or the guide containing `marker`.
fn block_after(readme: &str, marker: &str) -> String {
    let start = readme
        .find(marker)
        .unwrap_or_else(|| panic!("no {marker:?} in the README or the guide"));
    let rest = &readme[start..];
    let open = rest.find("```").unwrap();
    let body = &rest[open..];
    let body = &body[body.find('\n').unwrap() + 1..];
    body[..body.find("```").unwrap()].to_owned()
}

/// Every fenced `sh` block of the README and the guide: the examples a reader copies.
fn sh_blocks(readme: &str) -> Vec<&str> {
    readme
        .split("```sh\n")
        .skip(1)
        .map(|rest| &rest[..rest.find("```").unwrap()])
        .collect()
}

/// Whether a printed line is the one shown: the same, or, where the shown line has a `…`, the
/// same text before and after it (a time that varies from run to run).
fn shows(shown: &str, printed: &str) -> bool {
    match shown.split_once('…') {
        Some((before, after)) => {
            printed.len() >= before.len() + after.len()
                && printed.starts_with(before)
                && printed.ends_with(after)
        }
        None => shown == printed,
    }
}

#[test]
fn the_readme_s_commands_print_what_it_shows() {
    let block = block_after(&readme(), "What each prints, run from a checkout");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(
        root.join("assets/rivets-sphere.glb"),
        dir.path().join("my-asset.glb"),
    )
    .unwrap();
    let mut ran = 0;
    for session in block.split("$ terminator-explorer ").skip(1) {
        let (command, shown) = session.split_once('\n').unwrap();
        let args: Vec<&str> = command.split(' ').collect();
        let o = crate::common::bin()
            .args(&args)
            .current_dir(dir.path())
            .output()
            .unwrap();
        assert!(o.status.success(), "{command}: {}", stderr(&o));
        let printed = String::from_utf8(o.stderr).unwrap() + &String::from_utf8(o.stdout).unwrap();
        let (shown, printed): (Vec<_>, Vec<_>) =
            (shown.lines().collect(), printed.lines().collect());
        assert_eq!(
            shown.len(),
            printed.len(),
            "{command} printed:\n{}",
            printed.join("\n")
        );
        for (s, p) in shown.iter().zip(&printed) {
            assert!(
                shows(s, p),
                "{command}: the README shows {s:?}, it printed {p:?}"
            );
        }
        ran += 1;
    }
    assert_eq!(ran, 5, "the README shows five commands");
}

#[test]
fn the_metrics_sample_is_what_metrics_prints() {
    let shown = block_after(&readme(), "`terminator-explorer metrics` at the defaults");
    let o = run(&["metrics"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let printed = String::from_utf8(o.stdout).unwrap();
    assert_eq!(
        shown, printed,
        "update the README's metrics sample to this output"
    );
}

#[test]
fn the_claims_sample_is_what_metrics_claims_prints() {
    let shown = block_after(
        &readme(),
        "`terminator-explorer metrics --claims --alpha 0.45`",
    );
    let o = run(&["metrics", "--claims", "--alpha", "0.45"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let printed = String::from_utf8(o.stdout).unwrap();
    assert_eq!(
        shown, printed,
        "update the README's claims sample to this output"
    );
}

/// A README command made quick: sizes and sample counts cut down, paths left as written.
fn quick(args: Vec<String>) -> Vec<String> {
    let mut out = Vec::new();
    let mut it = args.into_iter().peekable();
    let mut sized = false;
    while let Some(a) = it.next() {
        match a.as_str() {
            "--size" => {
                it.next();
                out.extend(["--size".to_owned(), "16".to_owned()]);
                sized = true;
            }
            "--spp" | "--panel-size" => {
                it.next();
                let v = if a == "--spp" { "1" } else { "32" };
                out.extend([a, v.to_owned()]);
            }
            _ => out.push(a),
        }
    }
    let command = out.first().cloned().unwrap_or_default();
    if !sized && matches!(command.as_str(), "export" | "sphere" | "render" | "metrics") {
        out.extend(["--size".to_owned(), "16".to_owned()]);
    }
    if matches!(command.as_str(), "sphere" | "render") && !out.iter().any(|a| a == "--spp") {
        out.extend(["--spp".to_owned(), "1".to_owned()]);
    }
    out
}

/// The commands of a `sh` block: each line starting `terminator-explorer`, comments dropped,
/// split at spaces (with double quotes kept together).
fn commands(block: &str) -> Vec<Vec<String>> {
    block
        .lines()
        .filter_map(|l| l.strip_prefix("terminator-explorer "))
        .map(|l| {
            let l = l.split("  #").next().unwrap();
            let mut args = Vec::new();
            let (mut word, mut quoted) = (String::new(), false);
            for ch in l.chars() {
                match ch {
                    '"' => quoted = !quoted,
                    ' ' if !quoted => {
                        if !word.is_empty() {
                            args.push(std::mem::take(&mut word));
                        }
                    }
                    _ => word.push(ch),
                }
            }
            if !word.is_empty() {
                args.push(word);
            }
            args
        })
        .collect()
}

/// The arguments without a shell's `< FILE` and `> FILE`, and those two files.
fn redirections(args: Vec<String>) -> (Vec<String>, Option<String>, Option<String>) {
    let (mut rest, mut stdin, mut stdout) = (Vec::new(), None, None);
    let mut it = args.into_iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "<" => stdin = it.next(),
            ">" => stdout = it.next(),
            _ => rest.push(a),
        }
    }
    (rest, stdin, stdout)
}

#[test]
fn every_example_command_runs() {
    let readme = readme();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap();
    // The examples name the repository's folders and two files of the user's own.
    #[cfg(unix)]
    for folder in ["techniques", "assets"] {
        std::os::unix::fs::symlink(root.join(folder), dir.path().join(folder)).unwrap();
    }
    std::fs::copy(
        root.join("assets/rivets-normal.png"),
        dir.path().join("my-asset-normal.png"),
    )
    .unwrap();
    std::fs::copy(
        root.join("assets/rivets-sphere.glb"),
        dir.path().join("my-asset.glb"),
    )
    .unwrap();
    // A renderer's dump for the `eval` examples.
    std::fs::write(
        dir.path().join("dump.csv"),
        format!("{HEADER}\n0,0,1,0.3,0,1,0.9,0,0.2\n0,0,2,0,0,1,0,0.5,1\n"),
    )
    .unwrap();
    let mut ran = 0;
    for block in sh_blocks(&readme) {
        for args in commands(block) {
            let (args, stdin, stdout) = redirections(quick(args));
            let mut cmd = crate::common::bin();
            cmd.args(&args).current_dir(dir.path());
            if let Some(f) = stdin {
                cmd.stdin(std::fs::File::open(dir.path().join(f)).unwrap());
            }
            let o = cmd.output().unwrap();
            assert!(o.status.success(), "{args:?}: {}", stderr(&o));
            if let Some(f) = stdout {
                assert!(!o.stdout.is_empty(), "{args:?} wrote nothing to {f}");
                std::fs::write(dir.path().join(f), &o.stdout).unwrap();
            }
            ran += 1;
        }
    }
    assert!(ran >= 43, "only {ran} example commands found");
}
