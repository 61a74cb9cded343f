//! No input, however malformed, can panic the expression parser or evaluator; every result is
//! finite and in [0, 1]. (The coverage-guided twin of this test is `fuzz/fuzz_targets/expr.rs`.)

use proptest::prelude::*;
use terminator_core::expr::UserTechnique;
use terminator_core::snippet::{Lang, snippet};
use terminator_core::{GridSize, Params, Point, TechniqueRef, UserRef};

/// Strings from the language's own alphabet, so that many of them parse.
fn near_miss() -> impl Strategy<Value = String> {
    let atoms = prop::sample::select(vec![
        "x",
        "y",
        "ng_wi",
        "ns_wi",
        "ng_ns",
        "sin_x",
        "alpha",
        "delta",
        "pi",
        "k",
        "1",
        "0",
        "-",
        "+",
        "*",
        "/",
        "^",
        "(",
        ")",
        ",",
        "sin(",
        "acos(",
        "ln(",
        "sqrt(",
        "pow(",
        "clamp(",
        "smoothstep(",
        "step(",
        "lerp(",
        "max(",
        "min(",
        "1e9",
        "1e-40",
        ".5",
        " ",
    ]);
    prop::collection::vec(atoms, 0..40).prop_map(|v| v.concat())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_strings_never_panic(src in any::<String>()) {
        let _ = UserTechnique::new("t", &src, vec![], "");
    }

    #[test]
    fn near_misses_parse_or_fail_cleanly_and_evaluate_in_range(src in near_miss(), x in -1.0f32..2.0, y in -2.0f32..2.0) {
        let decl = terminator_core::expr::ParamDecl { name: "k".into(), min: 0.0, max: 2.0, default: 1.0 };
        match UserTechnique::new("t", &src, vec![decl], "") {
            Ok(t) => {
                let v = t.g_planar(Point::new(x, y), &Params::default(), &[1.0]);
                prop_assert!(v.is_finite() && (0.0..=1.0).contains(&v), "{src:?} = {v}");
                let (g, _) = t.evaluate(GridSize::new(3, 4).unwrap(), &Params::default(), &[1.0]);
                prop_assert!(g.values.iter().all(|v| (0.0..=1.0).contains(v)));
                // Everything downstream takes it too: the vector form, a parallel field, and
                // a snippet in every language (balanced, naming the expression).
                let t = TechniqueRef::from(UserRef::new(t));
                let f = Point::new(x, y).clamped().frame();
                let v = t.g_vector(f.ng, f.ns, f.wi, &Params::default());
                prop_assert!((0.0..=1.0).contains(&v), "{src:?}: vector {v}");
                let field = terminator_core::Field::new(&t, Params::default(), terminator_core::Quantity::Shaded);
                prop_assert!(field.evaluate(GridSize::new(5, 3).unwrap()).values.iter().all(|v| (0.0..=1.0).contains(v)));
                for lang in Lang::ALL {
                    let code = snippet(&t, &Params::default(), lang);
                    prop_assert_eq!(code.matches('(').count(), code.matches(')').count(), "{}", code);
                }
            }
            Err(e) => prop_assert!(e.pos <= src.chars().count(), "{src:?}: {e}"),
        }
    }

    #[test]
    fn arbitrary_technique_files_never_panic(text in any::<String>()) {
        let _ = UserTechnique::from_toml(&text, std::path::Path::new("fuzz.toml"));
    }

    /// Technique files from TOML fragments, hostile names and descriptions among them (the twin
    /// of `fuzz/fuzz_targets/technique_file.rs`): what loads has a one-line printable name, and
    /// no snippet comment it produces can be ended early.
    #[test]
    fn near_miss_technique_files_load_safely(
        name in prop::sample::select(vec!["ok", "two words", "a\\nb", "x */ evil", "nul\\u0000", "", "é"]),
        description in prop::sample::select(vec!["", "plain", "line\\n#error boom", "*/ int x;"]),
        expr in near_miss(),
        param in prop::sample::select(vec!["", "[[param]]\nname = 'k'\nmin = 0\nmax = 2\ndefault = 1\n", "[[param]]\nname = 'x'\nmin = 0\nmax = 1\ndefault = 0\n"]),
    ) {
        let text = format!("name = \"{name}\"\ndescription = \"{description}\"\nexpr = '{}'\n{param}", expr.replace('\'', ""));
        if let Ok(t) = UserTechnique::from_toml(&text, std::path::Path::new("fuzz.toml")) {
            prop_assert!(terminator_core::text::check_name(&t.name).is_ok(), "{:?}", t.name);
            for lang in Lang::ALL {
                let code = snippet(UserRef::new(t.clone()), &Params::default(), lang);
                for line in code.lines().filter(|l| l.starts_with("//")) {
                    prop_assert!(!line.contains("*/"), "{line}");
                }
                prop_assert!(!code.contains("\n#error"), "{code}");
            }
        }
    }
}
