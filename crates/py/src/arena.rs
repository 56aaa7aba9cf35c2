//! `Arena`: an arena description, parsed strictly.

use animat_world::ArenaConfig;
use pyo3::prelude::*;
use pyo3::types::PyList;

use crate::errors::{Error, Kind, Result};

/// An arena: room, walls, landmarks, zones and robot (see the README's arena format).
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
    fn parse(text: &str) -> Result<Self> {
        Ok(Self {
            config: ArenaConfig::from_toml(text)?,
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
    fn preset(py: Python<'_>, name: &str) -> PyResult<Self> {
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
        let json = py.import("json")?;
        let text: String = match json.call_method1("dumps", (data,)) {
            Ok(t) => t.extract()?,
            Err(e) => {
                return Err(Error {
                    kind: Kind::Arena,
                    field: String::new(),
                    message: format!("the arena dict holds a value that is not plain data: {e}"),
                }
                .into())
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
