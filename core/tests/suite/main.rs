//! The core's tests that use it as a library, one module per subject, in one test binary: one
//! link instead of twelve (each would carry the core and its dependencies), so `cargo test`
//! builds in less time. Run one subject with its module's name, e.g.
//! `cargo test -p terminator-core --test suite figure_3`.

mod eval;
mod expr_fuzz;
mod figure_3;
mod layers;
mod maps;
mod mesh_load;
mod mesh_render;
mod module_graph;
mod preview;
mod properties;
mod renderers;
mod scene_file;
mod web_paths;
mod zoom;
