//! Brain parameters across the boundary: Python keywords, nested as the Rust structs are,
//! laid over a brain's defaults and read by serde (`pythonize`); the rules are the core
//! crate's `validate()`, so the bindings hold no per-key parsing.

use animat_brain::check::Validate;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::de::DeserializeOwned;
use serde::Serialize;
use serde_json::Value;

use crate::errors::{Error, Result};

/// `defaults` with the keywords of `overrides` laid over them (nested dicts merge key by
/// key), checked: an unknown key, a wrong type or a value out of its domain is a
/// `ParameterError` naming the field's path (`map.gamma0`).
pub fn from_kwargs<P>(defaults: &P, overrides: Option<&Bound<'_, PyDict>>) -> Result<P>
where
    P: Serialize + DeserializeOwned + Validate,
{
    let mut value =
        serde_json::to_value(defaults).map_err(|e| Error::parameter("params", e.to_string()))?;
    if let Some(kw) = overrides {
        // numpy's numbers read as Python's (a failure leaves them for depythonize).
        let kw =
            crate::convert::without_numpy(kw.as_any(), 0).unwrap_or_else(|_| kw.as_any().clone());
        reject_non_finite(&kw, "")?;
        let given: Value = pythonize::depythonize(&kw).map_err(|e| {
            Error::parameter(
                "params",
                format!("must be plain numbers, strings, lists and dicts: {e}"),
            )
        })?;
        merge(&mut value, given);
    }
    let p: P = serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        Error::parameter(clean(&path), e.inner().to_string())
    })?;
    p.validate()
        .map_err(|e| Error::parameter(e.field, e.message))?;
    Ok(p)
}

/// JSON has no NaN or infinity and no integer past 64 bits: name such a value before
/// serde would see a null or fail without a path.
fn reject_non_finite(obj: &Bound<'_, PyAny>, path: &str) -> Result<()> {
    if let Ok(d) = obj.cast::<PyDict>() {
        for (k, v) in d.iter() {
            let key = k.str().map(|s| s.to_string()).unwrap_or_default();
            reject_non_finite(&v, &animat_brain::check::join(path, &key))?;
        }
    } else if let Ok(f) = obj.cast::<pyo3::types::PyFloat>() {
        let v = f.value();
        if !v.is_finite() {
            return Err(Error::parameter(
                path,
                format!("must be a finite number, got {v}"),
            ));
        }
    } else if obj.cast::<pyo3::types::PyInt>().is_ok() {
        // JSON numbers are 64-bit: a larger integer would be named only as `params`.
        if obj.extract::<i64>().is_err() && obj.extract::<u64>().is_err() {
            return Err(Error::parameter(
                path,
                format!("must be an integer within 64 bits, got {obj}"),
            ));
        }
    } else if obj.cast::<pyo3::types::PyString>().is_err() {
        if let Ok(items) = obj.try_iter() {
            for (i, item) in items.enumerate() {
                let item = item.map_err(|_| Error::parameter(path, "could not be read"))?;
                reject_non_finite(&item, &format!("{path}[{i}]"))?;
            }
        }
    }
    Ok(())
}

/// Lays `over` onto `base`: objects merge key by key, anything else replaces.
pub fn merge(base: &mut Value, over: Value) {
    match (base, over) {
        (Value::Object(b), Value::Object(o)) => {
            for (k, v) in o {
                match b.get_mut(&k) {
                    Some(slot) => merge(slot, v),
                    None => {
                        b.insert(k, v);
                    }
                }
            }
        }
        (slot, v) => *slot = v,
    }
}

/// A parameter struct as plain Python data (dicts, lists, numbers, strings). Through JSON
/// text, so that an `f32` reads as its shortest decimal (`0.85`, not `0.8500000238418579`);
/// the value is the same.
pub fn to_python<'py, P: Serialize>(py: Python<'py>, params: &P) -> PyResult<Bound<'py, PyAny>> {
    let text =
        serde_json::to_string(params).map_err(|e| Error::parameter("params", e.to_string()))?;
    py.import("json")?.call_method1("loads", (text,))
}

/// serde_path_to_error writes `.` for the root.
fn clean(path: &str) -> String {
    if path == "." {
        String::new()
    } else {
        path.to_string()
    }
}
