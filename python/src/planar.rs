//! `planar` and `field`: G over the framework's square, x = ∠(Ns, Ng) across and
//! y = signed ∠(Ns, ωi) up (Deshmukh & Green 2020, Figure 1), at points of the caller's or on
//! the core's grids.

use crate::errors::{OrRaise, value_error};
use crate::options;
use crate::vectors::{as_array, shape_text};
use numpy::ndarray::{ArrayD, Zip};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayDyn, PyArrayMethods};
use pyo3::exceptions::{PyMemoryError, PyRuntimeWarning, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use terminator_core::framework::{X_MAX, Y_MAX, Y_MIN};
use terminator_core::{Field, GridSize, Point, Quantity, Window};

/// An argument of angles as a float64 array (float64 arrays as they are, without a copy).
fn angles<'py>(value: &Bound<'py, PyAny>, name: &str) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let no_copy = PyDict::new(value.py());
    no_copy.set_item("copy", false)?;
    let a = as_array(value, name)?.call_method("astype", ("float64",), Some(&no_copy))?;
    Ok(a.cast_into::<PyArrayDyn<f64>>()?)
}

/// G(x, y) of one technique at points of the framework's square, in its planar form.
///
/// ``x`` (0 to π/2) and ``y`` (−π/2 to π/2) are radians: arrays of any shape that broadcast
/// together as numpy's do, or numbers. Returns float32 G of the broadcast shape, every value
/// in [0, 1]. A point outside the square, or NaN, raises ValueError. Options as for ``g``.
#[pyfunction]
#[pyo3(signature = (technique, x, y, **options))]
pub fn planar<'py>(
    py: Python<'py>,
    technique: &Bound<'py, PyAny>,
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
    let (technique, options) = options::one(technique, options, "planar")?;
    let (xs, ys) = (angles(x, "x")?, angles(y, "y")?);
    let (xs, ys) = (xs.readonly(), ys.readonly());
    let (xv, yv) = (xs.as_array(), ys.as_array());
    let shape = broadcast(xv.shape(), yv.shape())?;
    let (xb, yb) = (
        xv.broadcast(shape.as_slice()).expect("broadcast shape"),
        yv.broadcast(shape.as_slice()).expect("broadcast shape"),
    );
    for (name, a, lo, hi, range) in [
        ("x", &xb, 0.0, X_MAX, "0 to π/2"),
        ("y", &yb, Y_MIN, Y_MAX, "−π/2 to π/2"),
    ] {
        if let Some((k, v)) = a
            .iter()
            .enumerate()
            .find(|(_, v)| !(lo..=hi).contains(&(**v as f32)))
        {
            return Err(value_error(format!(
                "{name} = {v} (element {k} of the broadcast points) is outside the framework's \
                 square: {name} is {range} radians"
            )));
        }
    }
    let cells: usize = shape.iter().product();
    let mut out = ArrayD::<f32>::from_shape_vec(
        shape.clone(),
        terminator_core::memory::try_zeros(cells).ok_or_else(|| {
            PyMemoryError::new_err(format!("not enough memory for {cells} values"))
        })?,
    )
    .map_err(|e| value_error(e.to_string()))?;
    let params = options.params;
    py.detach(|| {
        Zip::from(&mut out)
            .and(&xb)
            .and(&yb)
            .par_for_each(|g, &x, &y| {
                *g = technique.g_planar(
                    Point {
                        x: x as f32,
                        y: y as f32,
                    },
                    &params,
                );
            });
    });
    Ok(out.into_pyarray(py))
}

/// The shape `a` and `b` broadcast to, by numpy's rules.
fn broadcast(a: &[usize], b: &[usize]) -> PyResult<Vec<usize>> {
    let n = a.len().max(b.len());
    let at = |s: &[usize], k: usize| (k + s.len()).checked_sub(n).map_or(1, |i| s[i]);
    (0..n)
        .map(|k| match (at(a, k), at(b, k)) {
            (p, q) if p == q || q == 1 => Ok(p),
            (1, q) => Ok(q),
            _ => Err(value_error(format!(
                "x of shape {} and y of shape {} do not broadcast together",
                shape_text(a),
                shape_text(b)
            ))),
        })
        .collect()
}

/// The grid's size: one side for a square, or (width, height).
fn grid_size(size: &Bound<'_, PyAny>) -> PyResult<GridSize> {
    let (w, h): (i64, i64) = if let Ok(n) = size.extract::<i64>() {
        (n, n)
    } else if let Ok(pair) = size.extract::<(i64, i64)>() {
        pair
    } else {
        return Err(PyTypeError::new_err(format!(
            "size must be an int or a (width, height) pair, not {}",
            options::type_name(size)
        )));
    };
    let side = |v: i64| u32::try_from(v).unwrap_or(0);
    GridSize::new(side(w), side(h)).map_err(|_| {
        value_error(format!(
            "size {w}x{h} is out of range: each side is 1 to {}",
            GridSize::MAX_SIDE
        ))
    })
}

/// The window's corners, (x0, x1, y0, y1) in radians, from any sequence of four numbers.
fn window(window: Option<&Bound<'_, PyAny>>) -> PyResult<Window> {
    let Some(window) = window else {
        return Ok(Window::FULL);
    };
    let [x0, x1, y0, y1] =
        crate::args::numbers::<4>(window, "window", "(x0, x1, y0, y1) in radians")?;
    Window::new(x0, x1, y0, y1).map_err(|e| {
        // The core's reason, without the command line's X0:X1,Y0:Y1 syntax after it.
        let text = e.to_string();
        let why = text.split_once(": ").map_or(text.as_str(), |(_, why)| why);
        let why = why.split(" (expected").next().unwrap_or(why);
        value_error(format!(
            "window=({x0}, {x1}, {y0}, {y1}) is not a window of the square: {why}"
        ))
    })
}

/// One technique's heatmap over the framework's square (or a window of it) on a grid: the
/// picture of Figure 1's panels.
///
/// ``size`` is the cells per side (1 to 8192; 256 by default) or (width, height); ``window`` the corners
/// (x0, x1, y0, y1) in radians, the whole square by default; ``quantity`` ``"g"`` (G) or
/// ``"shaded"`` (G · cos y, the light the surface reflects). Returns ``(values, x, y)``:
/// ``values`` float32 of shape (height, width), row 0 on top (the largest y, as an image is
/// drawn), and the cells' centres ``x`` (width,) and ``y`` (height,), float64. Options as for
/// ``g``. A user technique's values outside [0, 1] or NaN are clamped into it, with a
/// RuntimeWarning that counts them.
#[pyfunction]
#[pyo3(signature = (technique, size=None, window=None, quantity="g", **options))]
#[allow(clippy::type_complexity)]
pub fn field<'py>(
    py: Python<'py>,
    technique: &Bound<'py, PyAny>,
    size: Option<&Bound<'py, PyAny>>,
    window: Option<&Bound<'py, PyAny>>,
    quantity: &str,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<(
    Bound<'py, PyArray2<f32>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
)> {
    let (technique, options) = options::one(technique, options, "field")?;
    let quantity: Quantity = quantity.parse().or_raise()?;
    let size = match size {
        Some(s) => grid_size(s)?,
        None => GridSize::square(256).or_raise()?,
    }
    .with_window(self::window(window)?);
    let mut values = terminator_core::memory::try_zeros(size.cells())
        .ok_or_else(|| PyMemoryError::new_err(format!("not enough memory for a {size} grid")))?;
    let f = Field::new(technique.clone(), options.params, quantity);
    let clamped = py.detach(|| f.evaluate_into(size, &mut values, true));
    if let Some(note) = clamped.note(technique.id(), size.cells(), "") {
        PyErr::warn(
            py,
            &py.get_type::<PyRuntimeWarning>(),
            &std::ffi::CString::new(note).unwrap_or_default(),
            1,
        )?;
    }
    let (w, h) = (size.width as usize, size.height as usize);
    let values = numpy::ndarray::Array2::from_shape_vec((h, w), values)
        .map_err(|e| value_error(e.to_string()))?;
    let xs: Vec<f64> = (0..size.width).map(|i| size.x64(i)).collect();
    let ys: Vec<f64> = (0..size.height).map(|j| size.y64(j)).collect();
    Ok((
        values.into_pyarray(py),
        xs.into_pyarray(py),
        ys.into_pyarray(py),
    ))
}
