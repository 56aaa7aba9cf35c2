//! Cell populations for Python: `PlaceCells`, `GridCells`, `BoundaryVectorCells`,
//! `HeadDirectionCells` and `ObjectVectorCells`, each a `Population` of animat-cells
//! behind the shared lock, with its keywords read by serde and checked by `validate`.

use std::sync::Mutex;

use animat_cells::{
    BoundaryVectorCells as RustBvc, BoundaryVectorParams, GridCellParams, GridCells as RustGrid,
    HeadDirectionCells as RustHd, HeadDirectionParams, ObjectVectorCells as RustOvc,
    ObjectVectorParams, PlaceCellParams, PlaceCells as RustPlace, Population,
};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rand_chacha::ChaCha8Rng;
use serde_json::Value;

use crate::errors::{Error, Result};
use crate::shared::{guarded, Shared};
use crate::world::World;

/// A population behind the shared lock.
pub type Cells = Shared<Box<dyn Population>>;

/// What every population class holds: the population, its parameters (for `params`)
/// and its spike stream.
pub struct Inner {
    pub(crate) cells: Cells,
    params: Value,
    seed: u64,
    spikes: Mutex<ChaCha8Rng>,
    /// The arena the population was built for: its centres, fields and landmarks are
    /// that arena's.
    arena: animat_world::ArenaConfig,
}

/// The parameters as given back by `params`, with the spikes' seed among them (head
/// direction cells keep it apart from their own parameters), so that `Cls(world,
/// **c.params)` rebuilds the same population.
fn with_seed(mut params: Value, seed: u64) -> Value {
    if let Value::Object(m) = &mut params {
        m.entry("seed").or_insert(Value::from(seed));
    }
    params
}

impl Inner {
    fn new<P: serde::Serialize>(
        cells: Box<dyn Population>,
        params: &P,
        seed: u64,
        world: &animat_world::World,
    ) -> Self {
        Self {
            cells: Shared::new(cells, "cells"),
            params: with_seed(serde_json::to_value(params).unwrap_or(Value::Null), seed),
            seed,
            spikes: Mutex::new(animat_cells::spikes::stream(seed)),
            arena: world.config().clone(),
        }
    }

    /// An error naming `field` when `world` is not of the arena the cells were built for
    /// (obstacles added since are the same arena).
    pub(crate) fn check_world(&self, world: &animat_world::World, field: &str) -> Result<()> {
        let theirs = world.config();
        if *theirs == self.arena {
            return Ok(());
        }
        let (mine, other) = (&self.arena.arena.name, &theirs.arena.name);
        let what = if mine == other {
            format!("another layout of arena {mine:?}")
        } else {
            format!("arena {other:?}")
        };
        Err(Error::parameter(
            field,
            format!(
                "these cells were built for arena {mine:?}, and this world is {what}: build \
                 the population in a world of the arena it is read in"
            ),
        ))
    }
}

/// A (rows, columns, units) point-major map as a (units, rows, columns) array.
pub(crate) fn map_array<'py>(
    py: Python<'py>,
    map: animat_cells::RateMap,
) -> PyResult<Bound<'py, PyAny>> {
    let (ny, nx, n) = (map.ny, map.nx, map.units);
    let a = PyArray1::from_vec(py, map.data).reshape([ny, nx, n])?;
    a.into_any().call_method1("transpose", ((2, 0, 1),))
}

/// The rate map of `cells` in `world` (GIL released).
fn rate_map_of<'py>(
    py: Python<'py>,
    inner: &Inner,
    world: &World,
    resolution: f64,
    heading: f64,
    threads: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let w = world.lock()?;
    inner.check_world(&w, "world")?;
    let cells = &inner.cells;
    let map = cells.with(|c| {
        let wr: &animat_world::World = &w;
        let c: &mut dyn Population = &mut **c;
        py.detach(|| {
            guarded("cells", || {
                Ok(animat_cells::rate_map(c, wr, resolution, heading, threads)?)
            })
        })
    })?;
    map_array(py, map)
}

/// Rates (Hz) as f32, from an array of float32 or float64.
fn rates_arg(rates: &Bound<'_, PyAny>) -> PyResult<(Vec<f32>, Vec<usize>)> {
    if let Ok(a) = rates.extract::<PyReadonlyArrayDyn<'_, f32>>() {
        return Ok((a.as_array().iter().copied().collect(), a.shape().to_vec()));
    }
    if let Ok(a) = rates.extract::<PyReadonlyArrayDyn<'_, f64>>() {
        return Ok((
            a.as_array().iter().map(|&r| r as f32).collect(),
            a.shape().to_vec(),
        ));
    }
    Err(Error::parameter(
        "rates",
        "must be a numpy array of float32 or float64 rates (Hz)",
    )
    .into())
}

/// The methods every population class has, on its `inner: Inner`.
macro_rules! population_methods {
    ($class:ident) => {
        #[pymethods]
        impl $class {
            /// Its name: the trace records its rates as channel `cells.<name>`.
            #[getter]
            fn name(&self) -> Result<String> {
                Ok(self.inner.cells.lock()?.name().to_string())
            }

            /// What kind of cells (`place`, `grid`, `boundary_vector`, ...).
            #[getter]
            fn kind(&self) -> Result<&'static str> {
                Ok(self.inner.cells.lock()?.kind())
            }

            /// Its parameters, as a dict (`Class(world, **c.params)` rebuilds it).
            #[getter]
            fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                crate::params::to_python(py, &self.inner.params)
            }

            fn __len__(&self) -> Result<usize> {
                Ok(self.inner.cells.lock()?.len())
            }

            /// Firing rates (Hz, float32, one per cell) where the robot of `world` stands.
            fn rates<'py>(
                &self,
                py: Python<'py>,
                #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
            ) -> Result<Bound<'py, PyArray1<f32>>> {
                let w = world.lock()?;
                self.inner.check_world(&w, "world")?;
                let r = self.inner.cells.with(|c| Ok(c.rates(&w)?))?;
                Ok(PyArray1::from_vec(py, r))
            }

            /// Rates over the free space the robot of `world` can reach: an array
            /// (cells, rows, columns), cell (row iy, column ix) centred at
            /// ((ix + ½)·resolution, (iy + ½)·resolution) m, NaN off the free space;
            /// the robot's heading is `heading` (rad) everywhere. Computed in Rust on
            /// `threads` threads (0: all; at most 1,024), the GIL released; the same bits whatever
            /// their number.
            #[pyo3(signature = (world, resolution = 0.05, *, heading = 0.0, threads = 0))]
            fn rate_map<'py>(
                &self,
                py: Python<'py>,
                #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
                #[pyo3(from_py_with = crate::args::resolution)] resolution: f64,
                #[pyo3(from_py_with = crate::args::heading)] heading: f64,
                #[pyo3(from_py_with = crate::args::threads)] threads: i64,
            ) -> PyResult<Bound<'py, PyAny>> {
                let threads = crate::convert::index(threads.into(), "threads")?;
                rate_map_of(py, &self.inner, world, resolution, heading, threads)
            }

            /// Poisson spike counts for `rates` (Hz, any shape: one bin per element, in
            /// bins of `dt` s), drawn from the population's own stream (seeded by its
            /// `seed`; `reset_spikes` restarts it): e.g. `c.spikes(trace.channels
            /// ["cells.place"], dt=trace.dt)`.
            #[pyo3(signature = (rates, *, dt))]
            fn spikes<'py>(
                &self,
                py: Python<'py>,
                rates: &Bound<'py, PyAny>,
                #[pyo3(from_py_with = crate::args::dt)] dt: f64,
            ) -> PyResult<Bound<'py, PyArrayDyn<u32>>> {
                let (r, shape) = rates_arg(rates)?;
                let n = self.inner.cells.peek().map(|c| c.len());
                if let Some(n) = n.filter(|&n| shape.last() != Some(&n)) {
                    return Err(Error::parameter(
                        "rates",
                        format!("must end in one rate per cell ({n}), got the shape {shape:?}"),
                    )
                    .into());
                }
                let mut out = Vec::new();
                {
                    let mut rng = self.inner.spikes.lock().unwrap_or_else(|p| p.into_inner());
                    animat_cells::spikes::spikes(&r, dt, &mut rng, &mut out)
                        .map_err(Error::from)?;
                }
                PyArray1::from_vec(py, out).reshape(shape)
            }

            /// Restarts the spike stream from the seed.
            fn reset_spikes(&self) {
                let mut rng = self.inner.spikes.lock().unwrap_or_else(|p| p.into_inner());
                *rng = animat_cells::spikes::stream(self.inner.seed);
            }

            fn __repr__(&self) -> String {
                match self.inner.cells.peek() {
                    Some(c) => {
                        format!("{}(name={:?}, n={})", stringify!($class), c.name(), c.len())
                    }
                    None => format!("{}(<running>)", stringify!($class)),
                }
            }
        }
    };
}

/// Place cells in the style of RatInABox's `PlaceCells`: `n` fields of `description`
/// (gaussian, gaussian_threshold, diff_of_gaussians, top_hat, one_hot) of width `widths`
/// (m), centred at `centres` or drawn (`place_cell_centres`), with walls taken into account
/// by `wall_geometry` (euclidean, line_of_sight or geodesic). Rates in [min_fr, max_fr] (Hz).
///
/// Raises:
///     ParameterError: On a bad parameter, naming it.
#[pyclass(frozen, module = "animat._animat")]
pub struct PlaceCells {
    pub(crate) inner: Inner,
    centres: Vec<[f64; 2]>,
}

#[pymethods]
impl PlaceCells {
    /// Keywords (RatInABox's names and defaults): `n` (10), `description` ("gaussian",
    /// "gaussian_threshold", "diff_of_gaussians", "top_hat", "one_hot"), `widths` (0.2 m),
    /// `place_cell_centres` ("uniform_jitter", "uniform", "random"), `wall_geometry`
    /// ("geodesic", "line_of_sight", "euclidean"), `min_fr`, `max_fr` (Hz), `seed`,
    /// `name`; or `centres`, a list of (x, y) in m, one cell each.
    #[new]
    #[pyo3(signature = (world, *, centres = None, **params))]
    fn new(
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
        centres: Option<&Bound<'_, PyAny>>,
        params: Option<&Bound<'_, PyDict>>,
    ) -> Result<Self> {
        let p = crate::params::from_kwargs(&PlaceCellParams::default(), params)?;
        // Any sequence of (x, y) points, a numpy array of shape (n, 2) too.
        let centres = match centres.filter(|c| !c.is_none()) {
            None => None,
            Some(c) if c.is_instance_of::<pyo3::types::PyString>() => {
                return Err(Error::parameter(
                    "centres",
                    format!("must be a list of (x, y) points, got {c:?}"),
                ));
            }
            Some(c) => {
                let items = c.try_iter().map_err(|_| {
                    Error::parameter(
                        "centres",
                        format!("must be a list of (x, y) points, got {c}"),
                    )
                })?;
                let mut points = Vec::new();
                for (i, item) in items.enumerate() {
                    let item =
                        item.map_err(|_| Error::parameter("centres", "could not be read"))?;
                    points.push(crate::convert::floats::<2>(
                        &item,
                        &format!("centres[{i}]"),
                    )?);
                }
                Some(points)
            }
        };
        if let (Some(c), Some(n)) = (
            &centres,
            params.and_then(|d| d.get_item("n").ok().flatten()),
        ) {
            // One cell per centre: an `n` that says otherwise would be dropped in silence.
            if n.extract::<i128>().ok() != Some(c.len() as i128) {
                return Err(Error::parameter(
                    "n",
                    format!("is {n}, but {} centres are given (one cell each)", c.len()),
                ));
            }
        }
        let w = world.lock()?;
        let given = centres.is_some();
        let cells = match centres {
            Some(c) => RustPlace::with_centres(p, c, &w)?,
            None => RustPlace::new(p, &w)?,
        };
        let centres = cells.centres.clone();
        let params = cells.params.clone();
        let mut inner = Inner::new(Box::new(cells), &params, params.seed, &w);
        if given {
            // `PlaceCells(world, **c.params)` rebuilds it: the centres are a keyword too.
            if let Value::Object(m) = &mut inner.params {
                m.insert("centres".into(), serde_json::json!(centres));
            }
        }
        Ok(Self { inner, centres })
    }

    /// The centres (m): an array (n, 2).
    #[getter]
    fn centres<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let flat: Vec<f64> = self.centres.iter().flatten().copied().collect();
        Ok(PyArray1::from_vec(py, flat)
            .reshape([self.centres.len(), 2])?
            .into_any())
    }
}
population_methods!(PlaceCells);

/// Grid cells in the style of RatInABox's `GridCells`: `n` cells, each the sum of three
/// cosines at 60° (`description`), of scale `gridscale` (m), `orientation` (rad) and
/// `phase_offset`, drawn per module or uniformly. Rates in [min_fr, max_fr] (Hz).
///
/// Raises:
///     ParameterError: On a bad parameter, naming it.
#[pyclass(frozen, module = "animat._animat")]
pub struct GridCells {
    pub(crate) inner: Inner,
}

#[pymethods]
impl GridCells {
    /// Keywords (RatInABox's): `n` (30), `gridscale` ([0.3, 0.5, 0.8] m) with
    /// `gridscale_distribution` ("modules"), `orientation` (rad) with
    /// `orientation_distribution`, `phase_offset` (rad) with `phase_offset_distribution`,
    /// `description` ("rectified_cosines", "shifted_cosines"), `width_ratio`, `min_fr`,
    /// `max_fr`, `seed`, `name`.
    #[new]
    #[pyo3(signature = (world, **params))]
    fn new(
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
        params: Option<&Bound<'_, PyDict>>,
    ) -> Result<Self> {
        let p = crate::params::from_kwargs(&GridCellParams::default(), params)?;
        let w = world.lock()?;
        let cells = RustGrid::new(p.clone(), &w)?;
        Ok(Self {
            inner: Inner::new(Box::new(cells), &p, p.seed, &w),
        })
    }
}
population_methods!(GridCells);

/// Boundary vector cells in the style of RatInABox's: each fires when a wall lies at its
/// preferred distance and direction (allocentric or egocentric), read along a fan of rays
/// over the world's colliders, so walls occlude. Rates in [min_fr, max_fr] (Hz).
///
/// Raises:
///     ParameterError: On a bad parameter, naming it.
#[pyclass(frozen, module = "animat._animat")]
pub struct BoundaryVectorCells {
    pub(crate) inner: Inner,
}

#[pymethods]
impl BoundaryVectorCells {
    /// Keywords (RatInABox's): `n` (10), `reference_frame` ("allocentric",
    /// "egocentric"), `tuning_distance` (m), `sigma_distance` (m), `tuning_angle` (deg),
    /// `sigma_angle` (deg), each with its `*_distribution`, `dtheta` (2°), `min_fr`,
    /// `max_fr`, `seed`, `name`.
    #[new]
    #[pyo3(signature = (world, **params))]
    fn new(
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
        params: Option<&Bound<'_, PyDict>>,
    ) -> Result<Self> {
        let p = crate::params::from_kwargs(&BoundaryVectorParams::default(), params)?;
        let w = world.lock()?;
        let cells = RustBvc::new(p.clone(), &w)?;
        Ok(Self {
            inner: Inner::new(Box::new(cells), &p, p.seed, &w),
        })
    }
}
population_methods!(BoundaryVectorCells);

/// Head-direction cells: von Mises tuning around preferred headings (rad). Rates in
/// [min_fr, max_fr] (Hz).
///
/// Raises:
///     ParameterError: On a bad parameter, naming it.
#[pyclass(frozen, module = "animat._animat")]
pub struct HeadDirectionCells {
    pub(crate) inner: Inner,
}

#[pymethods]
impl HeadDirectionCells {
    /// Keywords (RatInABox's): `n` (10; cell i prefers i·360°/n),
    /// `angular_spread_degrees` (45), `min_fr`, `max_fr`, `name`; `seed` for spikes.
    #[new]
    #[pyo3(signature = (world, *, seed = None, **params))]
    fn new(
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
        seed: Option<&Bound<'_, PyAny>>,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let seed = seed
            .map(|s| crate::convert::seed(s, "seed"))
            .transpose()?
            .unwrap_or(0);
        let p = crate::params::from_kwargs(&HeadDirectionParams::default(), params)?;
        let w = world.lock()?;
        let cells = RustHd::new(p.clone(), &w).map_err(Error::from)?;
        Ok(Self {
            inner: Inner::new(Box::new(cells), &p, seed, &w),
        })
    }
}
population_methods!(HeadDirectionCells);

/// Object vector cells: each fires when one of the arena's landmarks lies at its
/// preferred distance (m) and direction (rad). Rates in [min_fr, max_fr] (Hz).
///
/// Raises:
///     ParameterError: On a bad parameter, naming it.
#[pyclass(frozen, module = "animat._animat")]
pub struct ObjectVectorCells {
    pub(crate) inner: Inner,
}

#[pymethods]
impl ObjectVectorCells {
    /// Keywords (RatInABox's): `n` (10), `reference_frame`, `object_tuning_type`
    /// (landmark indices: empty for random), `walls_occlude` (True), `tuning_distance`,
    /// `sigma_distance` (m), `tuning_angle`, `sigma_angle` (deg), each with its
    /// `*_distribution`, `min_fr`, `max_fr`, `seed`, `name`.
    #[new]
    #[pyo3(signature = (world, **params))]
    fn new(
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
        params: Option<&Bound<'_, PyDict>>,
    ) -> Result<Self> {
        let p = crate::params::from_kwargs(&ObjectVectorParams::default(), params)?;
        let w = world.lock()?;
        let cells = RustOvc::new(p.clone(), &w)?;
        Ok(Self {
            inner: Inner::new(Box::new(cells), &p, p.seed, &w),
        })
    }
}
population_methods!(ObjectVectorCells);

/// The population inside one of this module's population objects, if it is one.
pub fn cells_of<'a>(obj: &'a Bound<'_, PyAny>) -> Option<&'a Inner> {
    macro_rules! first_of {
        ($($t:ty),*) => {
            $(
                if let Ok(b) = obj.cast::<$t>() {
                    return Some(&b.get().inner);
                }
            )*
        };
    }
    first_of!(
        PlaceCells,
        GridCells,
        BoundaryVectorCells,
        HeadDirectionCells,
        ObjectVectorCells
    );
    None
}

/// Registers the cell classes.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PlaceCells>()?;
    m.add_class::<GridCells>()?;
    m.add_class::<BoundaryVectorCells>()?;
    m.add_class::<HeadDirectionCells>()?;
    m.add_class::<ObjectVectorCells>()?;
    Ok(())
}
