//! No accepted or refused input makes any command panic: random command lines drawn from every
//! option, with good, bad and hostile values, always end with exit 0, 1 or 2, a failure says so
//! in one line, and a failure leaves no file behind.

use crate::common::{dir_is_empty, run, stderr};
use proptest::prelude::*;

/// One option with a value (or a flag), drawn from what each command takes.
fn option() -> impl Strategy<Value = Vec<&'static str>> {
    let values = |name: &'static str, vs: Vec<&'static str>| {
        prop::sample::select(vs).prop_map(move |v| vec![name, v])
    };
    prop_oneof![
        values(
            "-t",
            vec!["chiang", "user", "all", "phong", "", "DREAMWORKS", "cycles"]
        ),
        values("--alpha", vec!["0.05", "-1", "nan", "1e40", "1", "x"]),
        values("--delta", vec!["0.1", "0.57079634", "inf", "-0"]),
        values("--preset", vec!["moonray", "eq3", "moon"]),
        values("--size", vec!["16", "7x3", "0", "-3x4", "99999", "1x1"]),
        values("--panel-size", vec!["32", "0", "31", "abc"]),
        values("--quantity", vec!["g", "shaded", "G·cos"]),
        values("--colormap", vec!["magma", "jet"]),
        values(
            "--expr",
            vec!["ng_wi", "x+", "sin(", "1/0", "ln(x)", "x^y^x"]
        ),
        values("--param", vec!["k=2", "k=99", "=", "k"]),
        values(
            "--compare",
            vec!["chiang,dreamworks", "user,chiang", "a,b", ","]
        ),
        values("--lang", vec!["glsl", "rust", "cobol"]),
        values("--guard", vec!["0.1", "-5", "nan"]),
        values("--surface", vec!["tilt", "lowpoly", "plane", "torus"]),
        values(
            "--normal-map",
            vec![
                concat!(env!("CARGO_MANIFEST_DIR"), "/assets/rivets-normal.png"),
                concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"),
                "/dev/zero",
                "/nonexistent.png",
                "",
            ]
        ),
        values(
            "--bump-map",
            vec![
                concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scales-height.png"),
                "/"
            ]
        ),
        values("--normal-y", vec!["dx", "gl", "sideways"]),
        values("--map-strength", vec!["2", "-1", "nan", "8.5"]),
        values("--map-tiles", vec!["3", "0", "65", "-2"]),
        values("--light", vec!["80,15", "0,-90", "999,0", "-,-"]),
        values("--spp", vec!["1", "0", "300"]),
        values("--strength", vec!["30", "-1", "89", "90"]),
        values("--offset", vec!["0.5", "2", "-0.1"]),
        prop::sample::select(vec![
            "--row",
            "--extras",
            "--json",
            "--no-clamp",
            "--no-smoothing",
            "--no-close-up"
        ])
        .prop_map(|f| vec![f]),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_command_lines_never_panic(
        command in prop::sample::select(vec!["export", "figure", "sphere", "metrics", "snippet"]),
        options in prop::collection::vec(option(), 0..5),
        ext in prop::sample::select(vec!["png", "csv", "exr", "txt"]),
    ) {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join(format!("out.{ext}"));
        let out = out.to_str().unwrap().to_owned();
        let mut args: Vec<&str> = vec![command];
        if command != "metrics" {
            args.extend(["-o", &out]);
        }
        // Keep the accepted runs quick: small grids and spheres unless an option says otherwise.
        match command {
            "export" | "metrics" => args.extend(["--size", "8"]),
            "figure" => args.extend(["--panel-size", "32"]),
            "sphere" => args.extend(["--size", "16", "--spp", "1"]),
            _ => {}
        }
        for o in &options {
            args.extend(o.iter().copied());
        }
        let o = run(&args);
        let err = stderr(&o);
        prop_assert!(!err.contains("panicked"), "{args:?}: {err}");
        let code = o.status.code();
        prop_assert!(matches!(code, Some(0..=2)), "{args:?}: {code:?} {err}");
        if code != Some(0) {
            prop_assert_eq!(err.trim_end().lines().count(), 1, "{:?}: {}", args, err);
            prop_assert!(dir_is_empty(dir.path()), "{:?} left a file", args);
        }
    }
}
