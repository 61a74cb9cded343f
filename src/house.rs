//! The app's files run one way: no circle of imports among them, inside a folder or across
//! folders (the preview and its analysis, the layout and the bottom panel, the desktop's and
//! the browser's file pickers each read each other). The reader is the core's layer test's,
//! included by path.

#[cfg(test)]
#[path = "../core/tests/suite/module_graph.rs"]
#[allow(dead_code)]
mod module_graph;

#[cfg(test)]
mod tests {
    use super::module_graph;
    use std::path::Path;

    #[test]
    fn no_files_import_each_other_in_a_circle() {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let circles = module_graph::circles_in(&src);
        assert!(
            circles.is_empty(),
            "circles of imports:\n{}",
            circles.join("\n")
        );
        assert!(
            module_graph::modules(&src).len() > 40,
            "the reader found the files"
        );
    }
}
