//! A crate's modules, file by file, and which of them each one names: `crate::a::b`,
//! `super::x` and `self::y` paths (and each item of their `{…}` lists) in the code outside
//! comments and `#[cfg(test)]`, each resolved to the deepest module file it reaches. A file
//! naming an ancestor (its `mod.rs`) is not counted: a folder's `mod.rs` declares its files,
//! so that way always runs both ways. The circles are the strongly connected components of
//! more than one module (Tarjan's algorithm).
//!
//! Shared by the core's layer test and the app's (which includes this file by path).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Every module of the crate under `src`: its path (`mesh::gltf`) and its file's text.
pub fn modules(src: &Path) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).expect("a source folder") {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            if path.extension().is_none_or(|x| x != "rs") {
                continue;
            }
            let rel = path
                .strip_prefix(src)
                .expect("under src")
                .with_extension("");
            let mut parts: Vec<String> = rel
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            if matches!(
                parts.last().map(String::as_str),
                Some("mod" | "lib" | "main")
            ) {
                parts.pop();
            }
            let text = std::fs::read_to_string(&path).expect("a source file");
            out.insert(parts.join("::"), text);
        }
    }
    out
}

/// The code of a file without its comments and test code.
pub fn code(text: &str) -> String {
    let text = text.split("#[cfg(test)]").next().unwrap_or(text);
    text.lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The paths a file's code names that start at `crate`, `super` or `self`, split into their
/// segments, a `{…}` list giving one path per item.
fn paths(code: &str) -> Vec<Vec<String>> {
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    let mut out = Vec::new();
    let bytes = code.as_bytes();
    for start in ["crate::", "super::", "self::"] {
        for (i, _) in code.match_indices(start) {
            // A whole word: not the tail of another name (`my_crate::`).
            if i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_') {
                continue;
            }
            let mut segs = vec![start.trim_end_matches(':').to_owned()];
            let mut rest = &code[i + start.len()..];
            loop {
                if let Some(list) = rest.strip_prefix('{') {
                    let list = &list[..list.find('}').unwrap_or(list.len())];
                    for item in list.split(',') {
                        let mut path = segs.clone();
                        path.extend(
                            item.trim()
                                .split("::")
                                .map(ident)
                                .filter(|s| !s.is_empty() && s != "self"),
                        );
                        out.push(path);
                    }
                    break;
                }
                let name = ident(rest);
                if name.is_empty() {
                    out.push(segs);
                    break;
                }
                rest = &rest[name.len()..];
                segs.push(name);
                match rest.strip_prefix("::") {
                    Some(r) => rest = r,
                    None => {
                        out.push(segs);
                        break;
                    }
                }
            }
        }
    }
    out
}

/// The module `path` names from module `from`: the deepest module file it reaches.
fn resolve(from: &str, path: &[String], modules: &BTreeMap<String, String>) -> Option<String> {
    let mut base: Vec<&str> = if from.is_empty() {
        Vec::new()
    } else {
        from.split("::").collect()
    };
    let (first, mut rest) = path.split_first()?;
    match first.as_str() {
        "crate" => base.clear(),
        "self" => {}
        "super" => {
            base.pop();
            while rest.first().map(String::as_str) == Some("super") {
                base.pop();
                rest = &rest[1..];
            }
        }
        _ => return None,
    }
    deepest(&base, rest, modules)
}

/// The deepest module `base::segs[..k]` that has a file.
fn deepest(base: &[&str], segs: &[String], modules: &BTreeMap<String, String>) -> Option<String> {
    (0..=segs.len()).rev().find_map(|k| {
        let mut parts: Vec<&str> = base.to_vec();
        parts.extend(segs[..k].iter().map(String::as_str));
        let name = parts.join("::");
        modules.contains_key(&name).then_some(name)
    })
}

/// Which modules each module names (itself and its ancestors left out).
pub fn edges(modules: &BTreeMap<String, String>) -> BTreeMap<String, BTreeSet<String>> {
    modules
        .iter()
        .map(|(m, text)| {
            let named = paths(&code(text))
                .iter()
                .filter_map(|p| resolve(m, p, modules))
                .filter(|t| t != m && !t.is_empty() && !m.starts_with(&format!("{t}::")))
                .collect();
            (m.clone(), named)
        })
        .collect()
}

/// The circles among the modules: each strongly connected component of more than one, its
/// modules sorted, with the names each one of them takes from the others.
pub fn circles(edges: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    struct Tarjan<'a> {
        edges: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on: BTreeSet<&'a str>,
        out: Vec<Vec<String>>,
    }
    impl<'a> Tarjan<'a> {
        fn visit(&mut self, v: &'a str) {
            let k = self.index.len();
            self.index.insert(v, k);
            self.low.insert(v, k);
            self.stack.push(v);
            self.on.insert(v);
            for w in self.edges.get(v).into_iter().flatten() {
                let w = w.as_str();
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let lw = self.low[w];
                    let lv = self.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(lw);
                } else if self.on.contains(w) {
                    let iw = self.index[w];
                    let lv = self.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(iw);
                }
            }
            if self.low[v] == self.index[v] {
                let mut component = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on.remove(w);
                    component.push(w.to_owned());
                    if w == v {
                        break;
                    }
                }
                if component.len() > 1 {
                    component.sort();
                    self.out.push(component);
                }
            }
        }
    }
    let mut t = Tarjan {
        edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in edges.keys() {
        if !t.index.contains_key(v.as_str()) {
            t.visit(v);
        }
    }
    t.out
}

/// The circles of the crate under `src`, each written as its modules and what each names of
/// the others: empty when its modules run one way.
pub fn circles_in(src: &Path) -> Vec<String> {
    let modules = modules(src);
    let edges = edges(&modules);
    circles(&edges)
        .into_iter()
        .map(|c| {
            let set: BTreeSet<&String> = c.iter().collect();
            c.iter()
                .map(|m| {
                    let to: Vec<&str> = edges[m]
                        .iter()
                        .filter(|t| set.contains(t))
                        .map(String::as_str)
                        .collect();
                    format!("{m} → {}", to.join(", "))
                })
                .collect::<Vec<_>>()
                .join("; ")
        })
        .collect()
}

/// The reader on a made-up crate: a circle through `super::`, one through `crate::{…}`, and
/// paths it must not count (a child naming its folder's `mod.rs`, a comment, test code).
pub fn check_the_reader() {
    let m = |pairs: &[(&str, &str)]| -> BTreeMap<String, String> {
        pairs
            .iter()
            .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
            .collect()
    };
    let crate_ = m(&[
        ("", "mod a; mod b;"),
        ("a", "pub mod x; pub mod y; pub struct Shared;"),
        ("a::x", "use super::y::Y; use super::Shared;"),
        (
            "a::y",
            "use crate::a::{x::X, y};\n// crate::b\n#[cfg(test)]\nuse crate::b;",
        ),
        ("b", "fn f() { crate::a::Shared; }"),
    ]);
    let e = edges(&crate_);
    assert_eq!(e["a::x"], BTreeSet::from(["a::y".to_owned()]));
    assert_eq!(e["a::y"], BTreeSet::from(["a::x".to_owned()]));
    assert_eq!(e["b"], BTreeSet::from(["a".to_owned()]));
    assert_eq!(
        circles(&e),
        vec![vec!["a::x".to_owned(), "a::y".to_owned()]]
    );
}
