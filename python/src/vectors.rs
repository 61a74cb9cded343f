//! `g`: G for (Ng, Ns, ωi) triples held in numpy arrays, the same numbers `eval` writes for the
//! same rows ([`terminator_core::eval::g_of_unit_rows`]).
//!
//! Each argument is an array of shape (..., 3) — rows of vectors — in any real dtype and any
//! strides, or a single vector that every row shares. float32 and float64 arrays are read where
//! they lie; other dtypes are converted to float64 first. Vectors need not be unit length; a
//! zero vector, or a component that is NaN or infinite, raises ValueError naming the row.

use crate::errors::value_error;
use crate::options;
use numpy::ndarray::{Array2, ArrayView2, ArrayViewD, IxDyn};
use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use terminator_core::batch::{CosinesWork, Soa, cosines_soa, normalise_packed};
use terminator_core::eval::{g_of_unit_rows, normalise, reads_unit_rows};
use terminator_core::{Params, TechniqueRef, Vec3};

/// Rows evaluated together: a chunk's vectors, cosines and output stay in the caches.
const CHUNK: usize = 4096;

/// One argument's vectors, read where the array lies where its dtype allows.
pub enum Rows<'a> {
    /// float32 components.
    F32(RowsOf<'a, f32>),
    /// float64 components.
    F64(RowsOf<'a, f64>),
}

/// Rows of three components: packed (C order, the common case, read as a slice) or strided.
pub enum RowsOf<'a, T> {
    /// Row k is `[3k, 3k + 3)`.
    Packed(&'a [T]),
    /// Row k is `[[k, 0]]` to `[[k, 2]]`.
    Strided(ArrayView2<'a, T>),
}

impl<T: Copy> RowsOf<'_, T> {
    /// The number of rows.
    fn len(&self) -> usize {
        match self {
            RowsOf::Packed(s) => s.len() / 3,
            RowsOf::Strided(a) => a.nrows(),
        }
    }

    /// Row `k`.
    fn get(&self, k: usize) -> [T; 3] {
        match self {
            RowsOf::Packed(s) => [s[3 * k], s[3 * k + 1], s[3 * k + 2]],
            RowsOf::Strided(a) => [a[[k, 0]], a[[k, 1]], a[[k, 2]]],
        }
    }
}

/// An array's `n` rows, viewed where it lies: packed where it is C-contiguous, strided where
/// its strides allow rows, and otherwise copied into `copy` once.
fn rows_of<'a, T: Clone>(
    a: ArrayViewD<'a, T>,
    n: usize,
    copy: &'a mut Option<Array2<T>>,
) -> PyResult<RowsOf<'a, T>> {
    if let Some(s) = a.to_slice() {
        return Ok(RowsOf::Packed(s));
    }
    match a.clone().into_shape_with_order((n, 3)) {
        Ok(v) => Ok(RowsOf::Strided(v)),
        Err(_) => {
            let packed = a
                .as_standard_layout()
                .into_owned()
                .into_shape_with_order((n, 3))
                .map_err(|e| value_error(format!("cannot read the array's rows: {e}")))?;
            let packed = copy.insert(packed);
            Ok(RowsOf::Packed(
                packed.as_slice().expect("a standard-layout copy"),
            ))
        }
    }
}

impl Rows<'_> {
    /// The number of rows.
    fn len(&self) -> usize {
        match self {
            Rows::F32(a) => a.len(),
            Rows::F64(a) => a.len(),
        }
    }

    /// Row `k` at unit length, or why it cannot be.
    fn unit(&self, k: usize) -> Result<Vec3, &'static str> {
        match self {
            Rows::F32(a) => {
                let v = Vec3::from_array(a.get(k));
                if !v.is_finite() {
                    return Err("has a component that is NaN or infinite");
                }
                normalise(v).ok_or("is the zero vector")
            }
            Rows::F64(a) => {
                let v = a.get(k);
                if !v.iter().all(|c| c.is_finite()) {
                    return Err("has a component that is NaN or infinite");
                }
                // Scaled in f64 first, so a vector of tiny or huge float64 components keeps
                // its direction in float32.
                let m = v.iter().fold(0.0f64, |m, c| m.max(c.abs()));
                if m == 0.0 {
                    return Err("is the zero vector");
                }
                let v = Vec3::new((v[0] / m) as f32, (v[1] / m) as f32, (v[2] / m) as f32);
                normalise(v).ok_or("is the zero vector")
            }
        }
    }
}

/// An argument as numpy sees it: converted to an array, its dtype checked to be real.
pub fn as_array<'py>(value: &Bound<'py, PyAny>, name: &str) -> PyResult<Bound<'py, PyAny>> {
    let np = value.py().import("numpy")?;
    let array = np.call_method1("asarray", (value,)).map_err(|_| {
        PyTypeError::new_err(format!(
            "{name} must be an array of numbers, not {}",
            options::type_name(value)
        ))
    })?;
    let kind: String = array.getattr("dtype")?.getattr("kind")?.extract()?;
    if !matches!(kind.as_str(), "f" | "i" | "u") {
        let dtype = array.getattr("dtype")?.str()?.to_string();
        return Err(PyTypeError::new_err(format!(
            "{name} must hold real numbers (a float or integer dtype), not {dtype}"
        )));
    }
    Ok(array)
}

/// The shape of an array, for messages: `(5, 3)`.
pub fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        s => format!(
            "({})",
            s.iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// A (..., 3) array's rows as (n, 3), with its leading shape.
fn rows<'py>(array: &Bound<'py, PyAny>, name: &str) -> PyResult<(Vec<usize>, Held<'py>)> {
    let untyped = array.cast::<numpy::PyUntypedArray>()?;
    let shape = untyped.shape().to_vec();
    if shape.last() != Some(&3) {
        return Err(value_error(format!(
            "{name} has shape {}: expected (3,) for one vector or (..., 3) for rows of them",
            shape_text(&shape)
        )));
    }
    let lead = shape[..shape.len() - 1].to_vec();
    let held = if let Ok(a) = array.cast::<PyArrayDyn<f32>>() {
        Held::F32(a.readonly())
    } else if let Ok(a) = array.cast::<PyArrayDyn<f64>>() {
        Held::F64(a.readonly())
    } else {
        let a = array.call_method1("astype", ("float64",))?;
        Held::F64(a.cast::<PyArrayDyn<f64>>()?.readonly())
    };
    Ok((lead, held))
}

/// An array held for reading while the computation runs.
enum Held<'py> {
    F32(PyReadonlyArrayDyn<'py, f32>),
    F64(PyReadonlyArrayDyn<'py, f64>),
}

/// Room for an argument whose strides do not allow rows to be viewed: its rows copied once.
#[derive(Default)]
struct Copies {
    f32: Option<Array2<f32>>,
    f64: Option<Array2<f64>>,
}

impl Held<'_> {
    /// Its `n` rows (see [`rows_of`]).
    fn rows<'a>(&'a self, n: usize, copies: &'a mut Copies) -> PyResult<Rows<'a>> {
        Ok(match self {
            Held::F32(a) => Rows::F32(rows_of(a.as_array(), n, &mut copies.f32)?),
            Held::F64(a) => Rows::F64(rows_of(a.as_array(), n, &mut copies.f64)?),
        })
    }
}

/// The rows an argument of leading shape `lead` holds.
fn rows_in(lead: &[usize]) -> usize {
    lead.iter().product()
}

/// The leading shape the three arguments share: each is the common shape, or a single vector.
fn common_shape(shapes: [(&str, &[usize]); 3]) -> PyResult<Vec<usize>> {
    let mut common: Option<(&str, &[usize])> = None;
    for (name, s) in shapes {
        if rows_in(s) == 1 {
            continue;
        }
        match common {
            None => common = Some((name, s)),
            Some((other, c)) if c != s => {
                return Err(value_error(format!(
                    "{other} has rows of shape {} and {name} {}: give each the same rows, or a \
                     single vector (3,) to share",
                    shape_text(c),
                    shape_text(s)
                )));
            }
            Some(_) => {}
        }
    }
    Ok(common.map_or_else(
        || {
            // Every argument one vector: the result has the shape of the deepest.
            shapes
                .iter()
                .map(|(_, s)| s.to_vec())
                .max_by_key(Vec::len)
                .unwrap_or_default()
        },
        |(_, s)| s.to_vec(),
    ))
}

/// A bad row: the row, the argument (0 for ng, 1 ns, 2 wi), and why.
type BadRow = (usize, usize, &'static str);

/// A chunk's working rows, kept by each worker between chunks.
#[derive(Default)]
struct Scratch {
    /// Each argument's unit vectors, one slice per component.
    unit: [Soa; 3],
    /// The rows of unit vectors (Ng, Ns, ωi), where the technique reads them.
    rows: Vec<[Vec3; 3]>,
    /// The rows' cosines.
    cosines: Vec<terminator_core::framework::Cosines>,
    /// The cosines' working slices.
    work: CosinesWork,
}

impl Scratch {
    /// Argument `a`'s rows `first..first + n` at unit length into `self.unit[a]`, or its first
    /// bad row: a single vector is normalised once and shared; packed float32 rows go through
    /// the core's normalisation of many rows at once ([`normalise_packed`], `normalise`'s numbers
    /// to the bit); others row by row.
    fn unit_rows(&mut self, rows: &Rows<'_>, a: usize, first: usize, n: usize) -> Option<BadRow> {
        let unit = &mut self.unit[a];
        if rows.len() == 1 {
            unit.clear();
            match rows.unit(0) {
                Ok(u) => unit.fill(u, n),
                Err(why) => return Some((first, a, why)),
            }
            return None;
        }
        if let Rows::F32(RowsOf::Packed(s)) = rows {
            return normalise_packed(&s[3 * first..3 * (first + n)], unit)
                .err()
                .map(|k| {
                    let why = rows.unit(first + k).err().unwrap_or("is the zero vector");
                    (first + k, a, why)
                });
        }
        unit.clear();
        for k in first..first + n {
            match rows.unit(k) {
                Ok(u) => unit.push(u),
                Err(why) => return Some((k, a, why)),
            }
        }
        None
    }
}

/// G of `technique` under `params` for each row of (ng, ns, wi) into `out`, chunk by chunk
/// on the core's threads; an argument of one row (a single vector) serves every row. The first
/// bad row, if any, is returned (the lowest row, and in it the first argument).
fn evaluate(
    technique: &TechniqueRef,
    params: &Params,
    vectors: [&Rows<'_>; 3],
    out: &mut [f32],
) -> Option<BadRow> {
    let reads_rows = reads_unit_rows(technique, params);
    out.par_chunks_mut(CHUNK)
        .enumerate()
        .map_init(Scratch::default, |s, (c, out)| {
            let (first, n) = (c * CHUNK, out.len());
            let bad = (0..3)
                .filter_map(|a| s.unit_rows(vectors[a], a, first, n))
                .min_by_key(|&(k, a, _)| (k, a));
            if bad.is_some() {
                return bad;
            }
            let [ng, ns, wi] = &s.unit;
            cosines_soa(ng, ns, wi, &mut s.work, &mut s.cosines);
            s.rows.clear();
            if reads_rows {
                s.rows
                    .extend((0..n).map(|k| [ng.at(k), ns.at(k), wi.at(k)]));
            }
            g_of_unit_rows(technique, params, &s.rows, &s.cosines, out);
            None
        })
        .flatten()
        .min_by_key(|&(k, a, _)| (k, a))
}

/// G(Ng, Ns, ωi) of one technique for rows of vectors.
///
/// ``ng``, ``ns`` and ``wi`` are arrays of shape (..., 3) — or a single vector (3,) that every
/// row shares — in any real dtype and any strides; vectors need not be unit length. Returns
/// float32 G of the rows' shape (``(N,)`` for (N, 3) rows), every value in [0, 1]: the numbers
/// ``terminator-explorer eval`` writes for the same rows. Options: alpha, delta (radians),
/// preset, smoothing, clamp, offset, renderer, each allowed only where the technique reads it.
#[pyfunction]
#[pyo3(signature = (technique, ng, ns, wi, **options))]
pub fn g<'py>(
    py: Python<'py>,
    technique: &Bound<'py, PyAny>,
    ng: &Bound<'py, PyAny>,
    ns: &Bound<'py, PyAny>,
    wi: &Bound<'py, PyAny>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
    let (technique, options) = options::one(technique, options, "g")?;
    let arrays = [
        as_array(ng, "ng")?,
        as_array(ns, "ns")?,
        as_array(wi, "wi")?,
    ];
    let [(s0, h0), (s1, h1), (s2, h2)] = [
        rows(&arrays[0], "ng")?,
        rows(&arrays[1], "ns")?,
        rows(&arrays[2], "wi")?,
    ];
    let shape = common_shape([("ng", &s0), ("ns", &s1), ("wi", &s2)])?;
    let n = rows_in(&shape);
    let mut copies: [Copies; 3] = Default::default();
    let [c0, c1, c2] = &mut copies;
    let (v0, v1, v2) = (
        h0.rows(rows_in(&s0), c0)?,
        h1.rows(rows_in(&s1), c1)?,
        h2.rows(rows_in(&s2), c2)?,
    );
    let mut out = terminator_core::memory::try_zeros(n).ok_or_else(|| {
        pyo3::exceptions::PyMemoryError::new_err(format!("not enough memory for {n} values of G"))
    })?;
    let params = options.params;
    let bad = py.detach(|| evaluate(&technique, &params, [&v0, &v1, &v2], &mut out));
    if let Some((k, a, why)) = bad {
        // A vector shared by every row is named alone; rows of their own by their index.
        let (name, lead) = [("ng", &s0), ("ns", &s1), ("wi", &s2)][a];
        let at = if *lead == shape {
            row_name(k, &shape)
        } else {
            String::new()
        };
        return Err(value_error(format!("{name}{at} {why}")));
    }
    let out = numpy::ndarray::ArrayD::from_shape_vec(IxDyn(&shape), out)
        .map_err(|e| value_error(e.to_string()))?;
    Ok(PyArrayDyn::from_owned_array(py, out))
}

/// Row `k` of rows of `shape`, as numpy indexes it: `[4]`, `[1, 2]`, or nothing for one.
fn row_name(k: usize, shape: &[usize]) -> String {
    if shape.is_empty() {
        return String::new();
    }
    let mut index = vec![0; shape.len()];
    let mut rest = k;
    for (i, &s) in index.iter_mut().zip(shape).rev() {
        *i = rest % s.max(1);
        rest /= s.max(1);
    }
    format!(
        "[{}]",
        index
            .iter()
            .map(usize::to_string)
            .collect::<Vec<_>>()
            .join(", ")
    )
}
