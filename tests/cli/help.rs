//! `--help`, `export --help` and `--version`: what the binary says about itself.

use crate::common::{run, run_ok, stdout};

#[test]
fn help_and_version_succeed() {
    let o = run_ok(&["--help"]);
    let out = stdout(&o);
    for cmd in ["export", "figure", "techniques"] {
        assert!(out.contains(cmd), "{out}");
    }
    run_ok(&["--version"]);
    let o = run(&["export", "--help"]);
    let out = stdout(&o);
    for flag in [
        "--technique",
        "--out",
        "--alpha",
        "--delta",
        "--preset",
        "--quantity",
        "--size",
        "--colormap",
        "--no-smoothing",
        "--no-clamp",
    ] {
        assert!(out.contains(flag), "{flag} missing from export --help");
    }
}

/// The commands `--help` lists, in its order (`help` itself left out).
fn commands() -> Vec<String> {
    let help = stdout(&run_ok(&["--help"]));
    help.lines()
        .skip_while(|l| *l != "Commands:")
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_owned)
        .collect()
}

/// The command-line reference as the binary gives it: its `--help` and each command's.
fn reference() -> String {
    let mut page = String::from(
        "# Command-line reference\n\n[The guide](README.md) · [README](../README.md)\n\n\
         Every command and option, as `terminator-explorer help COMMAND` prints them. This page \
         is made from the binary's own help (`UPDATE_REFERENCE=1 cargo test --test cli \
         reference`), and a test fails when the two differ.\n",
    );
    let mut section = |title: &str, args: &[&str]| {
        let help = stdout(&run_ok(args));
        page += &format!("\n## {title}\n\n```text\n{}\n```\n", help.trim_end());
    };
    section("terminator-explorer", &["--help"]);
    for c in commands() {
        section(&format!("terminator-explorer {c}"), &[c.as_str(), "--help"]);
    }
    page
}

#[test]
fn the_reference_page_is_the_binary_s_help() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/reference.md");
    let made = reference();
    if std::env::var_os("UPDATE_REFERENCE").is_some() {
        std::fs::write(&path, &made).expect("docs/reference.md is writable");
    }
    let page = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        page == made,
        "docs/reference.md differs from the binary's help: run UPDATE_REFERENCE=1 cargo test \
         --test cli reference, and read the change"
    );
    assert!(commands().len() >= 9, "{:?}", commands());
}
