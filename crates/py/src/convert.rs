//! Argument conversions that raise `ParameterError` naming the argument.

use numpy::{PyArray2, PyArrayMethods, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

use crate::errors::{Error, Result};

/// Any array-like of numbers with two dimensions, as float64.
pub fn f64_2d<'py>(obj: &Bound<'py, PyAny>, field: &str) -> PyResult<PyReadonlyArray2<'py, f64>> {
    let py = obj.py();
    let np = py.import("numpy")?;
    let arr = np
        .call_method1("asarray", (obj, "float64"))
        .map_err(|_| Error::parameter(field, "must be an array of numbers"))?;
    let ndim: usize = arr.getattr("ndim")?.extract()?;
    if ndim != 2 {
        return Err(Error::parameter(field, format!("must have 2 dimensions, got {ndim}")).into());
    }
    let arr = arr
        .cast_into::<PyArray2<f64>>()
        .map_err(|_| Error::parameter(field, "must be a float64 array"))?;
    Ok(arr.readonly())
}

/// `v` with numpy's scalars and arrays made Python numbers and lists (their `tolist`),
/// inside dicts, lists and tuples: a `np.float32(0.2)` is the number a numpy user means.
/// Anything else is left as it is, for the caller's own checks.
pub fn without_numpy<'py>(v: &Bound<'py, PyAny>, depth: usize) -> PyResult<Bound<'py, PyAny>> {
    let py = v.py();
    if depth > 32 {
        return Ok(v.clone());
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let out = PyDict::new(py);
        for (k, item) in d.iter() {
            out.set_item(k, without_numpy(&item, depth + 1)?)?;
        }
        return Ok(out.into_any());
    }
    let tuple = v.is_instance_of::<PyTuple>();
    if tuple || v.is_instance_of::<PyList>() {
        let items = v
            .try_iter()?
            .map(|i| i.and_then(|i| without_numpy(&i, depth + 1)))
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(if tuple {
            PyTuple::new(py, items)?.into_any()
        } else {
            PyList::new(py, items)?.into_any()
        });
    }
    let numpy = v.get_type().module().is_ok_and(|m| m == "numpy");
    if numpy && v.hasattr("tolist")? {
        return without_numpy(&v.call_method0("tolist")?, depth + 1);
    }
    Ok(v.clone())
}

/// A seed: any integer in [0, 2^64).
pub fn seed(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<u64> {
    // A bool is an int to Python; as a seed it is a mistake.
    crate::args::not_a_bool::<u64>(obj).ok_or_else(|| {
        Error::parameter(
            field,
            format!("must be an integer in [0, 2**64), got {obj}"),
        )
        .into()
    })
}

/// An index argument, taken as a wide integer so that a negative or huge one is a
/// `ParameterError` naming it, not Python's `OverflowError`.
pub fn index(v: i128, field: &str) -> Result<usize> {
    usize::try_from(v)
        .map_err(|_| Error::parameter(field, format!("must be a non-negative integer, got {v}")))
}

/// A zone index argument (an index into the arena's zones), or None.
pub fn zone_index(zone: Option<i128>) -> Result<Option<u32>> {
    zone.map(|z| {
        u32::try_from(z).map_err(|_| {
            Error::parameter("zone", format!("must be an integer in [0, 2**32), got {z}"))
        })
    })
    .transpose()
}

/// `N` numbers, as a tuple or any sequence (a point, a pose, three levels); anything else
/// is a `ParameterError` naming `field` (pyo3's own tuple conversion raised a bare
/// `ValueError`).
pub fn floats<const N: usize>(obj: &Bound<'_, PyAny>, field: &str) -> Result<[f64; N]> {
    obj.extract::<Vec<f64>>()
        .ok()
        .and_then(|v| <[f64; N]>::try_from(v.as_slice()).ok())
        .ok_or_else(|| Error::parameter(field, format!("must be {N} numbers, got {obj}")))
}
