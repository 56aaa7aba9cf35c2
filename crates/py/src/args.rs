//! Named argument extractors for `#[pyo3(from_py_with = args::NAME)]`: a number, flag,
//! integer, string or list argument of the wrong type is a `ParameterError` naming it
//! (`object` serves `world.rs`'s and `arena.rs`'s extractors). pyo3's own conversion
//! raised a bare `TypeError` ("must be real number, not str", "'str' object is not an
//! instance of 'Arena'") that named the argument only in a note.

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyInt};

use crate::errors::Error;

/// A real number (an int or float, a numpy scalar; not a bool).
pub fn real(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<f64> {
    not_a_bool(obj).ok_or_else(|| {
        Error::parameter(field, format!("must be a number, got {}", show(obj))).into()
    })
}

/// `obj` as a `T` when it is one, and not a bool (which Python counts as an int).
pub(crate) fn not_a_bool<'py, T: for<'a> FromPyObject<'a, 'py>>(
    obj: &Bound<'py, PyAny>,
) -> Option<T> {
    if obj.is_instance_of::<PyBool>() {
        return None;
    }
    obj.extract::<T>().ok()
}

/// None, or what `extract` makes of `obj`.
fn optional<T>(
    obj: &Bound<'_, PyAny>,
    field: &str,
    extract: fn(&Bound<'_, PyAny>, &str) -> PyResult<T>,
) -> PyResult<Option<T>> {
    if obj.is_none() {
        return Ok(None);
    }
    extract(obj, field).map(Some)
}

/// A real number or None.
pub fn optional_real(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<Option<f64>> {
    optional(obj, field, real)
}

/// True or False (or a numpy bool).
pub fn flag(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<bool> {
    obj.extract::<bool>().map_err(|_| {
        Error::parameter(field, format!("must be True or False, got {}", show(obj))).into()
    })
}

/// An integer in [-2^63, 2^63) (not a bool); its range is the caller's to check.
pub fn integer(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<i64> {
    not_a_bool(obj).ok_or_else(|| not_an_integer(obj, field, "[-2**63, 2**63)"))
}

/// A wide integer (not a bool): an index or count whose range the caller checks, so that
/// a negative or huge one is named there, not Python's `OverflowError`.
pub fn wide(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<i128> {
    not_a_bool(obj).ok_or_else(|| not_an_integer(obj, field, "[-2**127, 2**127)"))
}

/// The error for a value that is not an integer, or one past `range`.
fn not_an_integer(obj: &Bound<'_, PyAny>, field: &str, range: &str) -> PyErr {
    let what = if obj.is_instance_of::<PyInt>() && !obj.is_instance_of::<PyBool>() {
        format!("must be an integer in {range}")
    } else {
        "must be an integer".to_string()
    };
    Error::parameter(field, format!("{what}, got {}", show(obj))).into()
}

/// A wide integer or None.
pub fn optional_wide(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<Option<i128>> {
    optional(obj, field, wide)
}

/// A string.
pub fn text(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<String> {
    obj.extract::<String>()
        .map_err(|_| Error::parameter(field, format!("must be a string, got {}", show(obj))).into())
}

/// A string or None.
pub fn optional_text(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<Option<String>> {
    optional(obj, field, text)
}

/// A list (any sequence but a string) of items of type `T`, as `what` says.
pub(crate) fn list<'py, T: for<'a> FromPyObject<'a, 'py>>(
    obj: &Bound<'py, PyAny>,
    field: &str,
    what: &str,
) -> PyResult<Vec<T>> {
    let items = (!obj.is_instance_of::<pyo3::types::PyString>())
        .then(|| obj.extract::<Vec<T>>().ok())
        .flatten();
    items.ok_or_else(|| {
        Error::parameter(
            field,
            format!("must be a list of {what}, got {}", show(obj)),
        )
        .into()
    })
}

/// The value as Python shows it, cut short.
fn show(obj: &Bound<'_, PyAny>) -> String {
    let r = obj
        .repr()
        .map(|r| r.to_string())
        .unwrap_or_else(|_| "an unprintable value".into());
    match r.char_indices().nth(80) {
        Some((i, _)) => format!("{}…", &r[..i]),
        None => r,
    }
}

/// One extractor per argument name and kind.
macro_rules! named {
    ($kind:ident -> $t:ty: $($name:ident),* $(,)?) => {
        $(
            #[doc = concat!("The argument `", stringify!($name), "`.")]
            pub fn $name(obj: &Bound<'_, PyAny>) -> PyResult<$t> {
                $kind(obj, stringify!($name))
            }
        )*
    };
}

named!(real -> f64: compass, dt, forward, heading, level, resolution, thickness, turn, x, y);
named!(optional_real -> Option<f64>: height);
named!(flag -> bool: camera, found, landmarks, learn, living, on, range, record_range, repeat);
named!(integer -> i64: camera_every, chunk, cycles, num_envs, record_every, threads);
named!(wide -> i128: drive, i, index, j, motivation, place);
named!(optional_wide -> Option<i128>: zone);
named!(text -> String: area, name, source, target);
named!(optional_text -> Option<String>: reward);

/// A native object of class `T`, borrowed for the call.
pub(crate) fn object<'a, T: pyo3::PyClass<Frozen = pyo3::pyclass::boolean_struct::True> + Sync>(
    obj: &'a Bound<'_, PyAny>,
    field: &str,
) -> PyResult<&'a T> {
    match obj.cast::<T>() {
        Ok(b) => Ok(b.get()),
        Err(_) => {
            let want = T::NAME;
            let got = obj
                .get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_else(|_| "?".into());
            Err(Error::parameter(
                field,
                format!("must be an animat {want}, got {} of type {got}", show(obj)),
            )
            .into())
        }
    }
}

/// The argument `values`: numbers.
pub fn values(obj: &Bound<'_, PyAny>) -> PyResult<Vec<f32>> {
    list(obj, "values", "numbers")
}

/// The argument `samples`: (x, y) pairs.
pub fn samples(obj: &Bound<'_, PyAny>) -> PyResult<Vec<(f32, f32)>> {
    list(obj, "samples", "(x, y) pairs")
}

/// The argument `cells`: cell populations.
pub fn cells<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Vec<Bound<'py, PyAny>>> {
    list(obj, "cells", "cell populations")
}

/// The argument `brains`: brains.
pub fn brains<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Vec<Bound<'py, PyAny>>> {
    list(obj, "brains", "brains")
}
