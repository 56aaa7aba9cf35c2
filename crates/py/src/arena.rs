//! `Arena`: an arena description, parsed strictly.

use animat_world::ArenaConfig;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PySlice, PyString, PyTuple};

use crate::errors::{Error, Kind, Result};

/// A Python `str` as Rust text. A lone surrogate (a Python string may hold one, UTF-8
/// cannot) becomes the error `bad(text before it, its code point)`; a non-str is a
/// `ParameterError` naming `field`.
pub(crate) fn text(
    obj: &Bound<'_, PyAny>,
    field: &str,
    bad: impl FnOnce(&str, u32) -> Error,
) -> PyResult<String> {
    let py = obj.py();
    let Ok(s) = obj.cast::<PyString>() else {
        let kind = obj.get_type().name()?;
        return Err(Error::parameter(field, format!("must be a str, got {kind}")).into());
    };
    if let Ok(t) = s.to_str() {
        return Ok(t.to_string());
    }
    // The first character UTF-8 cannot encode: `str.encode` names its index.
    let start: usize = match s.call_method1("encode", ("utf-8",)) {
        Err(e) => e.value(py).getattr("start")?.extract()?,
        Ok(_) => 0,
    };
    let before = s.get_item(PySlice::new(py, 0, start as isize, 1))?;
    let before: String = before.cast::<PyString>()?.to_str()?.to_string();
    let point: u32 = py
        .import("builtins")?
        .getattr("ord")?
        .call1((s.get_item(start)?,))?
        .extract()?;
    Err(bad(&before, point).into())
}

/// The message for a lone surrogate.
pub(crate) fn surrogate(point: u32) -> String {
    format!("holds a lone surrogate (U+{point:04X}), which is not Unicode text")
}

/// A `ParameterError` about a lone surrogate in the string argument `field`.
pub(crate) fn bad_text(field: &str) -> impl FnOnce(&str, u32) -> Error + '_ {
    move |before, point| {
        let at = before.chars().count();
        Error::parameter(field, format!("{} (character {at})", surrogate(point)))
    }
}

fn arena_error(path: &str, message: String) -> Error {
    let field = if path.is_empty() {
        animat_world::parse::DOCUMENT.to_string()
    } else {
        path.to_string()
    };
    Error {
        kind: Kind::Arena,
        field,
        message,
    }
}

/// Checks that `v` at `path` is plain data JSON can carry exactly: dicts with str keys,
/// lists, tuples, str (Unicode), bool, int, finite float, None.
fn plain(v: &Bound<'_, PyAny>, path: &str, depth: usize) -> PyResult<()> {
    if depth > 32 {
        return Err(arena_error(path, "nests more than 32 levels deep".into()).into());
    }
    if v.is_none() || v.is_instance_of::<PyBool>() || v.is_instance_of::<PyInt>() {
        return Ok(());
    }
    if let Ok(x) = v.cast::<PyFloat>() {
        let x = x.value();
        if !x.is_finite() {
            let message = format!("must be a finite number, got {x}");
            return Err(arena_error(path, message).into());
        }
        return Ok(());
    }
    if v.is_instance_of::<PyString>() {
        text(v, path, |_, point| arena_error(path, surrogate(point)))?;
        return Ok(());
    }
    if let Ok(d) = v.cast::<PyDict>() {
        for (k, item) in d.iter() {
            let key = if k.is_instance_of::<PyString>() {
                text(&k, path, |_, point| {
                    arena_error(path, format!("has a key that {}", surrogate(point)))
                })?
            } else {
                let message = format!("has a key {} that is not a str", k.repr()?);
                return Err(arena_error(path, message).into());
            };
            let child = if path.is_empty() {
                key
            } else {
                format!("{path}.{key}")
            };
            plain(&item, &child, depth + 1)?;
        }
        return Ok(());
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        for (i, item) in v.try_iter()?.enumerate() {
            plain(&item?, &format!("{path}[{i}]"), depth + 1)?;
        }
        return Ok(());
    }
    let kind = v.get_type().name()?;
    let message = format!("is a {kind}, not plain data (a dict, list, str, number or bool)");
    Err(arena_error(path, message).into())
}

/// An arena: the room, its walls, landmarks and zones, and the robot's description.
///
/// Built from the TOML format (`parse`, `load`), a preset (`preset`), a dict shaped like
/// the file (`from_dict`, what `animat.ArenaBuilder` makes) or a generated family
/// (`animat.arenas.generate`). Every value is checked as it is read; arenas compare equal
/// when their descriptions are equal.
#[pyclass(frozen, module = "animat._animat")]
pub struct Arena {
    pub(crate) config: ArenaConfig,
}

fn presets_dir(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    py.import("importlib.resources")?
        .call_method1("files", ("animat.arenas",))
}

/// Names of the preset arenas shipped with the package.
#[pyfunction]
pub fn presets(py: Python<'_>) -> PyResult<Vec<String>> {
    let mut names = Vec::new();
    for entry in presets_dir(py)?.call_method0("iterdir")?.try_iter()? {
        let name: String = entry?.getattr("name")?.extract()?;
        if let Some(stem) = name.strip_suffix(".toml") {
            names.push(stem.to_string());
        }
    }
    names.sort();
    Ok(names)
}

#[pymethods]
impl Arena {
    /// Parses an arena from TOML text.
    #[staticmethod]
    fn parse(text: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = self::text(text, "text", |before, point| {
            animat_world::parse::unreadable(before, &surrogate(point)).into()
        })?;
        Ok(Self {
            config: ArenaConfig::from_toml(&text).map_err(Error::from)?,
        })
    }

    /// Reads an arena file (TOML).
    #[staticmethod]
    fn load(path: std::path::PathBuf) -> Result<Self> {
        Ok(Self {
            config: ArenaConfig::load(&path)?,
        })
    }

    /// One of the preset arenas (`animat.presets()` lists them).
    #[staticmethod]
    fn preset(py: Python<'_>, name: &Bound<'_, PyAny>) -> PyResult<Self> {
        let name = &text(name, "name", bad_text("name"))?;
        let file = presets_dir(py)?.call_method1("joinpath", (format!("{name}.toml"),))?;
        if !file.call_method0("is_file")?.extract::<bool>()? {
            let known = presets(py)?.join(", ");
            return Err(Error::parameter(
                "name",
                format!("no preset arena {name:?}; the presets are {known}"),
            )
            .into());
        }
        let text: String = file.call_method0("read_text")?.extract()?;
        let config = ArenaConfig::from_toml(&text).map_err(|e| Error {
            kind: Kind::Arena,
            field: e.field,
            message: format!("{} (in preset {name:?})", e.message),
        })?;
        Ok(Self { config })
    }

    /// Builds an arena from a dict shaped like the TOML file (what `ArenaBuilder` makes).
    #[staticmethod]
    fn from_dict(py: Python<'_>, data: &Bound<'_, PyAny>) -> PyResult<Self> {
        if !data.is_instance_of::<PyDict>() {
            let kind = data.get_type().name()?;
            let message = format!("must be a dict shaped like the arena file, got {kind}");
            return Err(arena_error("", message).into());
        }
        let data = &crate::convert::without_numpy(data, 0)?;
        plain(data, "", 0)?;
        let json = py.import("json")?;
        let text: String = match json.call_method1("dumps", (data,)) {
            Ok(t) => t.extract()?,
            Err(e) => {
                let message = format!("the arena dict cannot be read: {e}");
                return Err(arena_error("", message).into());
            }
        };
        Ok(Self {
            config: ArenaConfig::from_json(&text).map_err(Error::from)?,
        })
    }

    /// The arena as TOML text (every default filled in).
    fn to_toml(&self) -> String {
        self.config.to_toml()
    }

    /// The arena as a dict shaped like the TOML file (every default filled in).
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let text = serde_json::to_string(&self.config)
            .map_err(|e| Error::parameter("arena", e.to_string()))?;
        Ok(py.import("json")?.call_method1("loads", (text,))?.unbind())
    }

    /// The arena's name.
    #[getter]
    fn name(&self) -> String {
        self.config.arena.name.clone()
    }

    /// Width and height (m).
    #[getter]
    fn size(&self) -> (f64, f64) {
        (self.config.arena.size[0], self.config.arena.size[1])
    }

    /// Kinds of the zones, in order.
    #[getter]
    fn zone_kinds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.config.zones.iter().map(|z| z.kind.name()))
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.config == other.config
    }

    fn __repr__(&self) -> String {
        let a = &self.config;
        format!(
            "Arena(name={:?}, size=({}, {}), walls={}, landmarks={}, zones={})",
            a.arena.name,
            a.arena.size[0],
            a.arena.size[1],
            a.walls.len(),
            a.landmarks.len(),
            a.zones.len()
        )
    }
}

/// The argument `arena` (`#[pyo3(from_py_with = arena::arena_arg)]`): anything but an
/// `Arena` is a `ParameterError` naming it.
pub fn arena_arg<'a>(obj: &'a Bound<'_, PyAny>) -> PyResult<&'a Arena> {
    crate::args::object(obj, "arena")
}
