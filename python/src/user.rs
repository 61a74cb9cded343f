//! A user technique — an expression over the framework's variables, or a TOML file of
//! techniques/ — that goes wherever a built-in's id goes.

use crate::errors::OrRaise;
use crate::options::type_name;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use terminator_core::UserRef;
use terminator_core::given;

/// A user-defined technique, compiled, with the values of its declared parameters. Make one
/// with `expr()` or `technique_file()`; pass it wherever a technique's id goes.
#[pyclass(frozen, module = "shadow_terminator", name = "UserTechnique")]
pub struct UserTechnique {
    /// The technique and its values.
    pub user: UserRef,
}

#[pymethods]
impl UserTechnique {
    /// Its name: `expr` for an expression, the file's `name` for a file.
    #[getter]
    fn name(&self) -> &str {
        &self.user.technique.name
    }

    /// The expression, as written.
    #[getter]
    fn expression(&self) -> &str {
        &self.user.technique.expr
    }

    /// What it is, from the file's `description` (empty for an expression).
    #[getter]
    fn description(&self) -> &str {
        &self.user.technique.description
    }

    /// Each declared parameter and the value it reads (clamped into its declared range).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (p, v) in self
            .user
            .technique
            .params
            .iter()
            .zip(self.user.effective_values())
        {
            d.set_item(&p.name, v)?;
        }
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let values = self.user.values_summary();
        let values = if values.is_empty() {
            String::new()
        } else {
            format!(", {values}")
        };
        format!(
            "UserTechnique({:?}: {}{values})",
            self.user.technique.name, self.user.technique.expr
        )
    }
}

/// A user technique from an expression over x, y, ng_wi, ns_wi, ng_ns, sin_x, alpha, delta
/// and pi, e.g. ``"smoothstep(0, sin(alpha), ng_wi)"`` (functions: sin cos tan asin acos atan
/// sqrt exp ln abs min max pow clamp lerp smoothstep step, GLSL argument orders). Raises
/// ValueError, saying where and why, if it does not compile.
#[pyfunction]
pub fn expr(source: &Bound<'_, PyAny>) -> PyResult<UserTechnique> {
    let source: String = source.extract().map_err(|_| {
        PyTypeError::new_err(format!("expr() takes a str, not {}", type_name(source)))
    })?;
    Ok(UserTechnique {
        user: given::user_from_expr(&source, &[]).or_raise()?,
    })
}

/// A user technique from a TOML file (name, expr, description, [[param]]; see techniques/ in
/// the repository), each keyword setting one of its declared parameters:
/// ``technique_file("cosine-power.toml", k=3)``. Raises OSError if the file cannot be read,
/// ValueError if it is not a technique or a value is not one it declares.
#[pyfunction]
#[pyo3(signature = (path, **values))]
pub fn technique_file(
    path: PathBuf,
    values: Option<&Bound<'_, PyDict>>,
) -> PyResult<UserTechnique> {
    let mut set = Vec::new();
    if let Some(values) = values {
        for (name, value) in values.iter() {
            let name: String = name.extract()?;
            let v: f64 = value.extract().map_err(|_| {
                PyTypeError::new_err(format!(
                    "the value of {name} must be a number, not {}",
                    type_name(&value)
                ))
            })?;
            set.push((name, v as f32));
        }
    }
    Ok(UserTechnique {
        user: given::user_from_file(&path, &set).or_raise()?,
    })
}
