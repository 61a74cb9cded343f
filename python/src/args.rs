//! Arguments that are not arrays, read as a Python user types them: a pair or four numbers
//! from any sequence (a tuple, a list, a numpy array), and counts from any int, each refused
//! with a message that names the argument.

use crate::errors::value_error;
use crate::options::type_name;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

/// `N` numbers from a sequence, for the argument `name` described as `what` ("(azimuth,
/// elevation) in degrees").
pub fn numbers<const N: usize>(
    value: &Bound<'_, PyAny>,
    name: &str,
    what: &str,
) -> PyResult<[f64; N]> {
    let wrong = || {
        PyTypeError::new_err(format!(
            "{name} must be {N} numbers, {what}, not {}",
            type_name(value)
        ))
    };
    if value.is_instance_of::<pyo3::types::PyString>() {
        return Err(wrong());
    }
    let items: Vec<f64> = value.extract().map_err(|_| wrong())?;
    items.try_into().map_err(|items: Vec<f64>| {
        value_error(format!(
            "{name} must be {N} numbers, {what}, not {}",
            items.len()
        ))
    })
}

/// A count (a size, samples) from an int: negative or beyond 2³² − 1 is refused here, the
/// rest left to the core's own range.
pub fn count(n: i64, name: &str) -> PyResult<u32> {
    u32::try_from(n).map_err(|_| {
        value_error(format!(
            "{name}={n} is out of range: it is a count of 0 or more"
        ))
    })
}
