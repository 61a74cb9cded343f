//! The core's layers run one way: every top-level module imports only from the groups of
//! modules declared above its own in `lib.rs`, so no two modules depend on each other,
//! directly or in a circle. Imports are read from the source: every `crate::name` path outside
//! comments and `#[cfg(test)]` code, with the names `lib.rs` re-exports (`crate::Technique`)
//! traced to their module.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// `lib.rs`'s groups of `mod` lines (a comment line starts a group), lowest first.
fn groups(lib: &str) -> Vec<Vec<String>> {
    let body = &lib[lib.find("// The layers").expect("the layers comment")..];
    let mut out: Vec<Vec<String>> = Vec::new();
    let mut open = false;
    for line in body.lines() {
        let line = line.trim();
        if line.starts_with("//") {
            open = false;
        } else if let Some(name) = line
            .strip_prefix("pub mod ")
            .or_else(|| line.strip_prefix("mod "))
        {
            if !open {
                out.push(Vec::new());
                open = true;
            }
            out.last_mut()
                .expect("a group")
                .push(name.trim_end_matches(';').to_owned());
        } else if line.starts_with("pub use") {
            break;
        }
    }
    out
}

/// The names `lib.rs` re-exports, each with the module it comes from.
fn reexports(lib: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    for stmt in lib.split(';') {
        let stmt = stmt.trim();
        let Some(rest) = stmt.strip_prefix("pub use ") else {
            continue;
        };
        let Some((module, names)) = rest.split_once("::") else {
            continue;
        };
        for name in names.split(|c: char| !(c.is_alphanumeric() || c == '_')) {
            if !name.is_empty() {
                out.insert(name.to_owned(), module.to_owned());
            }
        }
    }
    out
}

use super::module_graph::code;

/// The crate paths a module's code names: `crate::x`, and each name of `use crate::{a, b}`.
fn crate_names(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    for (i, _) in code.match_indices("crate::") {
        let rest = &code[i + "crate::".len()..];
        if let Some(list) = rest.strip_prefix('{') {
            let list = &list[..list.find('}').unwrap_or(list.len())];
            for item in list.split(',') {
                let name = ident(item.trim());
                if !name.is_empty() {
                    out.insert(name);
                }
            }
        } else {
            out.insert(ident(rest));
        }
    }
    out
}

#[test]
fn every_module_imports_only_from_the_layers_above_it() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let lib = std::fs::read_to_string(src.join("lib.rs")).unwrap();
    let groups = groups(&lib);
    let reexports = reexports(&lib);
    let layer: BTreeMap<&str, usize> = groups
        .iter()
        .enumerate()
        .flat_map(|(k, g)| g.iter().map(move |m| (m.as_str(), k)))
        .collect();
    assert!(
        layer.len() > 20 && layer.contains_key("technique"),
        "{groups:?}"
    );
    let mut wrong = Vec::new();
    for (&module, &k) in &layer {
        let file = src.join(format!("{module}.rs"));
        let dir = src.join(module);
        let mut files = Vec::new();
        if file.exists() {
            files.push(file);
        }
        if dir.is_dir() {
            let mut stack = vec![dir];
            while let Some(d) = stack.pop() {
                for e in std::fs::read_dir(d).unwrap() {
                    let p = e.unwrap().path();
                    if p.is_dir() {
                        stack.push(p);
                    } else if p.extension().is_some_and(|x| x == "rs") {
                        files.push(p);
                    }
                }
            }
        }
        assert!(!files.is_empty(), "no source for module {module}");
        for f in files {
            let text = std::fs::read_to_string(&f).unwrap();
            for name in crate_names(&code(&text)) {
                let target = if layer.contains_key(name.as_str()) {
                    name.clone()
                } else if let Some(m) = reexports.get(&name) {
                    m.clone()
                } else {
                    continue;
                };
                if target != module && layer[target.as_str()] >= k {
                    wrong.push(format!(
                        "{} names crate::{name} ({target}, group {}) from group {k}",
                        f.strip_prefix(&src).unwrap().display(),
                        layer[target.as_str()]
                    ));
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "imports against the layers:\n{}",
        wrong.join("\n")
    );
}

/// Inside its folders too the core's files run one way: no circle of imports, however
/// long (`mesh/triangle_mesh` read its own readers, `shading/surface` and `low_poly` each
/// other).
#[test]
fn no_files_import_each_other_in_a_circle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let circles = super::module_graph::circles_in(&src);
    assert!(
        circles.is_empty(),
        "circles of imports:\n{}",
        circles.join("\n")
    );
    assert!(
        super::module_graph::modules(&src).len() > 80,
        "the reader found the files"
    );
}

#[test]
fn the_module_graph_reads_circles() {
    super::module_graph::check_the_reader();
}

#[test]
fn the_reader_sees_imports() {
    let names = crate_names(&code(
        "use crate::{Error, grid::GridSize};\nfn f() { crate::text::excerpt(); }\n// crate::hidden\n#[cfg(test)]\nuse crate::late;",
    ));
    let want: BTreeSet<String> = ["Error", "grid", "text"].map(String::from).into();
    assert_eq!(names, want);
    let lib = "// The layers\n// a\npub mod x;\npub mod y;\n// b\npub mod z;\npub use x::{A, B};\n";
    assert_eq!(groups(lib), vec![vec!["x", "y"], vec!["z"]]);
    assert_eq!(reexports(lib).get("B").map(String::as_str), Some("x"));
}
