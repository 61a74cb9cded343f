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
