//! The core's errors as Python exceptions, each with the core's one-line message: `OSError`
//! for what failed reading or writing a file, `MemoryError` where the memory a result needs is
//! not there, `ValueError` for everything that was asked wrongly.

use pyo3::PyErr;
use pyo3::exceptions::{PyMemoryError, PyOSError, PyValueError};
use terminator_core::Error;

/// The exception for a core error.
pub fn to_py(e: Error) -> PyErr {
    let message = e.to_string();
    match e {
        Error::OutOfMemory { .. } => PyMemoryError::new_err(message),
        e if e.is_usage() => PyValueError::new_err(message),
        _ => PyOSError::new_err(message),
    }
}

/// `ValueError(message)`.
pub fn value_error(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

/// Results of the core, turned into Python's.
pub trait OrRaise<T> {
    /// The value, or the exception for the core's error.
    fn or_raise(self) -> pyo3::PyResult<T>;
}

impl<T> OrRaise<T> for terminator_core::Result<T> {
    fn or_raise(self) -> pyo3::PyResult<T> {
        self.map_err(to_py)
    }
}
