//! `shadow_terminator._native`: the terminator-explorer core from Python, over numpy arrays.
//! A thin layer: every number comes from `terminator-core`, and every check is the core's or
//! the command line's, said in Python's words (see `python/README.md`).

mod args;
mod errors;
mod info;
mod options;
mod planar;
mod render;
mod user;
mod vectors;

use pyo3::prelude::*;

/// Shadow-terminator techniques from the terminator-explorer core: G over numpy arrays of
/// vectors (``g``) or framework angles (``planar``), heatmaps (``field``), mesh renders
/// (``render``), code (``snippet``), metrics and the talk's claims.
#[pymodule]
mod _native {
    #[pymodule_export]
    use super::info::{claims, metrics, renderers, snippet, techniques};
    #[pymodule_export]
    use super::planar::{field, planar};
    #[pymodule_export]
    use super::render::render;
    #[pymodule_export]
    use super::user::{UserTechnique, expr, technique_file};
    #[pymodule_export]
    use super::vectors::g;

    use pyo3::prelude::*;

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        m.add("__version__", env!("CARGO_PKG_VERSION"))
    }
}
