//! `NavigateVector`: many worlds of one navigation task, reset and stepped in Rust across
//! cores with the GIL released, each observation written into numpy arrays made once.
//! The Gymnasium classes of `animat.gym` wrap it; it knows nothing of Gymnasium.

use std::sync::MutexGuard;

use animat_sim::navigate::{
    float_slot, NavigateError, NavigateParams, Navigator, Observations, Sense, Task, FLOAT_SENSES,
};
use animat_world::World as RustWorld;
use numpy::ndarray::IxDyn;
use numpy::{
    PyArray1, PyArray2, PyArrayDyn, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyReadwriteArrayDyn,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::arena::Arena;
use crate::errors::{Error, Result};
use crate::shared::{guarded, Shared};
use crate::world::World;

impl From<NavigateError> for Error {
    fn from(e: NavigateError) -> Self {
        match e {
            NavigateError::Parameter(f) => Error::parameter(f.field, f.message),
            NavigateError::World(w) => w.into(),
        }
    }
}

/// Many navigation tasks (`animat.gym`) stepped in Rust across cores, with the GIL
/// released: each world's observations, rewards and flags are written into preallocated
/// arrays. `animat.gym.VectorNavigate` is the Gymnasium face of it.
#[pyclass(frozen, module = "animat._animat")]
pub struct NavigateVector {
    nav: Shared<Navigator>,
    worlds: Vec<Py<World>>,
    /// (num_envs, rows, columns, 3) bytes, when asked for.
    panorama: Option<Py<PyArrayDyn<u8>>>,
    /// The float observations, by `float_slot`.
    floats: [Option<Py<PyArrayDyn<f32>>>; FLOAT_SENSES],
    rewards: Py<PyArray1<f64>>,
    terminated: Py<PyArray1<bool>>,
    truncated: Py<PyArray1<bool>>,
    bump: Py<PyArray1<bool>>,
    goal_distance: Py<PyArray1<f64>>,
    goals: Py<PyArray2<f64>>,
    episode_steps: Py<PyArray1<u64>>,
}

fn shape(n: usize, per: Vec<usize>) -> Vec<usize> {
    std::iter::once(n).chain(per).collect()
}

/// A mutable view of a buffer; one the caller made read-only is an error.
fn writable<'py, T: numpy::Element>(
    a: &Bound<'py, PyArrayDyn<T>>,
    name: &str,
) -> Result<PyReadwriteArrayDyn<'py, T>> {
    a.try_readwrite().map_err(|e| {
        Error::parameter(
            name,
            format!("the observation buffer cannot be written ({e}); do not lock or freeze it"),
        )
    })
}

#[pymethods]
impl NavigateVector {
    /// `num_envs` worlds of `arena` on at most `threads` threads (0: all cores); the
    /// keywords are the task's (`NavigateParams`): `goal` ("random", {"point": [x, y]} or
    /// {"zone": name}), `goal_radius`, `min_goal_distance`, `observations`,
    /// `goal_reward`, `shaping`, `contact_penalty`, `time_cost`, `max_episode_steps`,
    /// `dt`, `resolution`. Call `reset` before `step`.
    #[new]
    #[pyo3(signature = (arena, num_envs, *, threads = 0, **params))]
    fn new(
        py: Python<'_>,
        #[pyo3(from_py_with = crate::arena::arena_arg)] arena: &Arena,
        #[pyo3(from_py_with = crate::args::num_envs)] num_envs: i64,
        #[pyo3(from_py_with = crate::args::threads)] threads: i64,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let n = usize::try_from(num_envs)
            .ok()
            .filter(|&n| (1..=animat_sim::navigate::MAX_ENVS).contains(&n))
            .ok_or_else(|| {
                Error::parameter(
                    "num_envs",
                    format!(
                        "must be in 1..={}, got {num_envs}",
                        animat_sim::navigate::MAX_ENVS
                    ),
                )
            })?;
        let threads = usize::try_from(threads).map_err(|_| {
            Error::parameter(
                "threads",
                format!("must be 0 (all cores) or a positive count, got {threads}"),
            )
        })?;
        let params: NavigateParams =
            crate::params::from_kwargs(&NavigateParams::default(), params)?;
        let task = Task::new(arena.config.clone(), params).map_err(Error::from)?;
        let nav = Navigator::new(task, n, threads).map_err(Error::from)?;
        let worlds = nav
            .make_worlds()
            .map_err(Error::from)?
            .into_iter()
            .map(|w| Py::new(py, World::wrap(w)))
            .collect::<PyResult<Vec<_>>>()?;
        let layout = &nav.task().layout;
        let mut panorama = None;
        let mut floats: [Option<Py<PyArrayDyn<f32>>>; FLOAT_SENSES] = Default::default();
        for &s in &layout.senses {
            let dims = IxDyn(&shape(n, layout.shape(s)));
            match float_slot(s) {
                None => panorama = Some(PyArrayDyn::<u8>::zeros(py, dims, false).unbind()),
                Some(k) => floats[k] = Some(PyArrayDyn::<f32>::zeros(py, dims, false).unbind()),
            }
        }
        Ok(Self {
            nav: Shared::new(nav, "vector env"),
            worlds,
            panorama,
            floats,
            rewards: PyArray1::zeros(py, n, false).unbind(),
            terminated: PyArray1::zeros(py, n, false).unbind(),
            truncated: PyArray1::zeros(py, n, false).unbind(),
            bump: PyArray1::zeros(py, n, false).unbind(),
            goal_distance: PyArray1::zeros(py, n, false).unbind(),
            goals: PyArray2::zeros(py, (n, 2), false).unbind(),
            episode_steps: PyArray1::zeros(py, n, false).unbind(),
        })
    }

    /// Resets world `i` with episode seed `seeds[i]` wherever `mask[i]`: a fresh world
    /// (noise seeded by it), a goal and a start drawn from it; writes its observation.
    fn reset(
        &self,
        py: Python<'_>,
        seeds: PyReadonlyArray1<'_, u64>,
        mask: PyReadonlyArray1<'_, bool>,
    ) -> PyResult<()> {
        let (seeds, mask) = (slice(&seeds, "seeds")?, slice(&mask, "mask")?);
        self.run(py, |nav, worlds, obs| nav.reset(worlds, mask, seeds, obs))
    }

    /// One step: world `i` is reset with `seeds[i]` where `reset_mask[i]` (its action
    /// ignored, its reward 0), stepped with `actions[i]` (forward m/s, turn rad/s) elsewhere.
    fn step(
        &self,
        py: Python<'_>,
        actions: PyReadonlyArray2<'_, f32>,
        reset_mask: PyReadonlyArray1<'_, bool>,
        seeds: PyReadonlyArray1<'_, u64>,
    ) -> PyResult<()> {
        let actions = actions
            .as_slice()
            .map_err(|_| Error::parameter("actions", "must be a C-contiguous array"))?;
        let (mask, seeds) = (slice(&reset_mask, "reset_mask")?, slice(&seeds, "seeds")?);
        self.run(py, |nav, worlds, obs| {
            nav.step(worlds, actions, mask, seeds, obs)
        })
    }

    /// The observation arrays, by sense name in the order asked (overwritten in place by
    /// every reset and step).
    #[getter]
    fn observations<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let nav = self.nav.lock()?;
        for &s in &nav.task().layout.senses {
            match float_slot(s) {
                None => d.set_item(s.name(), self.panorama.as_ref().map(|a| a.bind(py)))?,
                Some(k) => d.set_item(s.name(), self.floats[k].as_ref().map(|a| a.bind(py)))?,
            }
        }
        Ok(d)
    }

    /// Each sense's (low, high) bounds, arrays of its shape (float32; uint8 panorama).
    #[getter]
    fn observation_bounds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let nav = self.nav.lock()?;
        let layout = &nav.task().layout;
        for &s in &layout.senses {
            let (lo, hi) = layout.bounds(s);
            let dims = layout.shape(s);
            let lo = PyArray1::from_vec(py, lo).reshape(dims.clone())?;
            let hi = PyArray1::from_vec(py, hi).reshape(dims)?;
            d.set_item(s.name(), (lo, hi))?;
        }
        Ok(d)
    }

    /// The action's bounds: (max forward speed m/s, max turn rate rad/s).
    #[getter]
    fn action_limits(&self) -> Result<(f64, f64)> {
        let nav = self.nav.lock()?;
        let r = &nav.task().config.robot;
        Ok((r.max_speed, r.max_turn.to_radians()))
    }

    /// The task's parameters, as a dict.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let nav = self.nav.lock()?;
        crate::params::to_python(py, &nav.task().params)
    }

    /// The worlds, one per episode (rebuilt in place at each reset).
    #[getter]
    fn worlds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.worlds.iter().map(|w| w.bind(py)))
    }

    /// The number of worlds.
    #[getter]
    fn num_envs(&self) -> usize {
        self.worlds.len()
    }

    /// The threads the worlds are stepped on.
    #[getter]
    fn threads(&self) -> Result<usize> {
        Ok(self.nav.lock()?.threads())
    }

    /// Each world's last reward.
    #[getter]
    fn rewards<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.rewards.bind(py).clone()
    }

    /// Each world's last step arrived in its goal.
    #[getter]
    fn terminated<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.terminated.bind(py).clone()
    }

    /// Each world's last step reached the time limit.
    #[getter]
    fn truncated<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.truncated.bind(py).clone()
    }

    /// Each robot touches an obstacle now.
    #[getter]
    fn bump<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.bump.bind(py).clone()
    }

    /// Each robot's geodesic distance to its goal now (m).
    #[getter]
    fn goal_distance<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.goal_distance.bind(py).clone()
    }

    /// Each episode's goal centre (x, y), an (num_envs, 2) array.
    #[getter]
    fn goals<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.goals.bind(py).clone()
    }

    /// World `index`'s goal zone as a dict (`kind`, `at`, and `radius` or `size`), None
    /// before its first reset.
    fn goal_zone<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::args::index)] index: i128,
    ) -> PyResult<Bound<'py, PyAny>> {
        let index = crate::convert::index(index, "index")?;
        let nav = self.nav.lock()?;
        let Some(e) = nav.episodes().get(index) else {
            let n = nav.num_envs();
            return Err(
                Error::parameter("index", format!("must be below {n}, got {index}")).into(),
            );
        };
        match &e.target {
            Some(t) => crate::params::to_python(py, &t.zone),
            None => Ok(py.None().into_bound(py)),
        }
    }

    /// Steps taken in each episode.
    #[getter]
    fn episode_steps<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u64>> {
        self.episode_steps.bind(py).clone()
    }

    fn __repr__(&self) -> String {
        format!("NavigateVector(num_envs={})", self.worlds.len())
    }
}

fn slice<'a, T: numpy::Element>(a: &'a PyReadonlyArray1<'_, T>, name: &str) -> Result<&'a [T]> {
    a.as_slice()
        .map_err(|_| Error::parameter(name, "must be a C-contiguous array"))
}

impl NavigateVector {
    /// Locks the worlds and buffers, runs `f` with the GIL released, then copies each
    /// episode's outcome into the outcome arrays.
    fn run<F>(&self, py: Python<'_>, f: F) -> PyResult<()>
    where
        F: FnOnce(
                &mut Navigator,
                &mut [&mut RustWorld],
                Observations<'_>,
            ) -> std::result::Result<(), NavigateError>
            + Send,
    {
        let mut nav = self.nav.lock()?;
        let mut guards: Vec<MutexGuard<'_, RustWorld>> = Vec::with_capacity(self.worlds.len());
        for w in &self.worlds {
            guards.push(w.get().lock()?);
        }
        let mut worlds: Vec<&mut RustWorld> = guards.iter_mut().map(|g| &mut **g).collect();
        let mut pano = match &self.panorama {
            Some(a) => Some(writable(a.bind(py), "panorama")?),
            None => None,
        };
        let mut floats: Vec<(usize, PyReadwriteArrayDyn<'_, f32>)> = Vec::new();
        for (k, a) in self.floats.iter().enumerate() {
            if let Some(a) = a {
                floats.push((k, writable(a.bind(py), "observations")?));
            }
        }
        let mut obs = Observations::default();
        if let Some(p) = pano.as_mut() {
            obs.panorama = Some(p.as_slice_mut().map_err(|_| contiguous())?);
        }
        for (k, a) in floats.iter_mut() {
            obs.floats[*k] = Some(a.as_slice_mut().map_err(|_| contiguous())?);
        }
        let nav_ref: &mut Navigator = &mut nav;
        py.detach(|| {
            guarded("vector env", || {
                f(nav_ref, &mut worlds, obs).map_err(Error::from)
            })
        })?;
        drop(floats);
        drop(pano);
        self.copy_outcomes(py, &nav)
    }

    fn copy_outcomes(&self, py: Python<'_>, nav: &Navigator) -> PyResult<()> {
        let n = nav.num_envs();
        let (rewards, terminated) = (self.rewards.bind(py), self.terminated.bind(py));
        let (truncated, bump) = (self.truncated.bind(py), self.bump.bind(py));
        let (distance, goals) = (self.goal_distance.bind(py), self.goals.bind(py));
        let steps = self.episode_steps.bind(py);
        let mut r = rewards.try_readwrite().map_err(|_| busy("rewards"))?;
        let mut te = terminated.try_readwrite().map_err(|_| busy("terminated"))?;
        let mut tr = truncated.try_readwrite().map_err(|_| busy("truncated"))?;
        let mut b = bump.try_readwrite().map_err(|_| busy("bump"))?;
        let mut d = distance
            .try_readwrite()
            .map_err(|_| busy("goal_distance"))?;
        let mut g = goals.try_readwrite().map_err(|_| busy("goals"))?;
        let mut s = steps.try_readwrite().map_err(|_| busy("episode_steps"))?;
        let (r, te, tr) = (r.as_slice_mut(), te.as_slice_mut(), tr.as_slice_mut());
        let (b, d, g, s) = (
            b.as_slice_mut(),
            d.as_slice_mut(),
            g.as_slice_mut(),
            s.as_slice_mut(),
        );
        let (Ok(r), Ok(te), Ok(tr), Ok(b), Ok(d), Ok(g), Ok(s)) = (r, te, tr, b, d, g, s) else {
            return Err(contiguous().into());
        };
        for (i, e) in nav.episodes().iter().enumerate().take(n) {
            r[i] = e.reward;
            te[i] = e.terminated;
            tr[i] = e.truncated;
            b[i] = e.bump;
            d[i] = e.distance;
            g[2 * i..2 * i + 2].copy_from_slice(&e.goal());
            s[i] = e.steps;
        }
        Ok(())
    }
}

fn contiguous() -> Error {
    Error::parameter("observations", "an output buffer is not C-contiguous")
}

fn busy(name: &str) -> Error {
    Error::parameter(
        name,
        "the array cannot be written; do not lock or freeze it",
    )
}

/// The Python names of the senses, in order.
pub fn sense_names() -> Vec<&'static str> {
    Sense::ALL.iter().map(|s| s.name()).collect()
}
