//! `TransitionBrain`: paper 000's brain for Python.

use animat_brain::transition::{FrontEndKind, TransitionBrain as Rust, TransitionParams};
use animat_brain::Senses as RustSenses;
use animat_world::SenseRequest;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{self, zone_index};
use crate::errors::{Error, Result};
use crate::shared::{saved_brain, Shared};
use crate::world::World;

/// Paper 000 (Giovannangeli & Gaussier): place cells, transition cells, a cognitive
/// map of transitions with drives, and sensory-motor learning of movements.
///
/// Every parameter of the model is a keyword, nested as `params` lists them, in the
/// units of the Rust fields: `period` (s), `vigilance`, `max_places`, `ideal_sigma` (m),
/// `product` (`bins`, `sigma` in rad), `theta_r`, `lambda_t`, `s_b`, `map` (`gamma_t`,
/// `gamma0`, `gamma1`, `gamma2`), `drives`, `n_m`, `motor_rate`, `speed` (m/s),
/// `heading_gain` (1/s), `obstacle` (`"avoidance"` or `"reflex"`), `avoid` (`distance`
/// and `margin` in m, `turn` in rad/s, `escape`, ...), `patience`, `wander` and `confirm`
/// (iterations), `explore_turn` (rad), `contact_heading`, `path_integration` (m),
/// `vision` (`dog`, `focus`, `view`, `landmarks`: the visual system), `cosine`.
/// `TransitionBrain(**b.params)` builds `b` untrained.
///
/// Args:
///     seed: The exploration's random headings; None means 0.
///     front_end: The place code: `"visual"` (the paper's visual system on the
///         panorama), `"landmarks"` (the landmark sensor's identities and azimuths) or
///         `"ideal"` (Gaussian cells of the true position); their defaults differ
///         (the vigilance, the cosine).
///     **params: The model's parameters, nested (`map={"gamma0": 0.2}`).
///
/// Raises:
///     ParameterError: On an unknown keyword or a value out of its range, naming its
///         path (`map.gamma1`).
#[pyclass(frozen, module = "animat._animat")]
pub struct TransitionBrain {
    pub(crate) inner: Shared<Rust>,
}

saved_brain!(TransitionBrain, Rust, "TransitionBrain");

/// Senses `world` now as the brain would (all its senses, no noise drawn twice).
fn sense_for(world: &World, brain: &Rust) -> Result<RustSenses> {
    let mut w = world.lock()?;
    let needs = brain.front_end.needs();
    let p = w.sense(SenseRequest {
        camera: needs.camera,
        landmarks: needs.landmarks,
        range: true,
    });
    let mut s = RustSenses::default();
    animat_sim::to_senses(&p, w.options().dt, &mut s);
    s.position = Some(w.pose());
    s.camera_fov = w.camera().config().fov.to_radians() as f32;
    Ok(s)
}

#[pymethods]
impl TransitionBrain {
    /// `front_end`: "visual", "landmarks" or "ideal" (its defaults differ: the vigilance,
    /// the cosine); `seed` for the exploration's random headings; every other parameter
    /// of `params` as a keyword, nested as there (`map={"gamma0": 0.2}`), in the units of
    /// the Rust fields: `period` (s), `vigilance`, `max_places`, `ideal_sigma` (m),
    /// `product` (`bins`, `sigma` in rad), `theta_r`, `lambda_t`, `s_b`, `map` (`gamma_t`,
    /// `gamma0`, `gamma1`, `gamma2`), `drives`, `n_m`, `motor_rate`, `speed` (m/s),
    /// `heading_gain` (1/s), `avoid` (the obstacle behaviour: `distance`, `margin` (m),
    /// `clear`, `turn` (rad/s), `escape` (on/off), `stall_window` (s), `stall_distance`
    /// (m), `back_speed` (m/s), `back_time` (s), `escape_turn` (rad/s), `turn_time` (s)),
    /// `patience` and `wander` (iterations), `cosine`. `TransitionBrain(**b.params)`
    /// builds `b` untrained.
    #[new]
    #[pyo3(signature = (*, seed = None, front_end = None, **params))]
    fn new(
        seed: Option<&Bound<'_, PyAny>>,
        front_end: Option<&Bound<'_, PyAny>>,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let seed = seed
            .map(|s| crate::convert::seed(s, "seed"))
            .transpose()?
            .unwrap_or(0);
        // None is the default, "visual"; anything but a known name is named.
        let kind = match front_end {
            None => FrontEndKind::Visual,
            Some(f) => f
                .extract::<String>()
                .ok()
                .as_deref()
                .and_then(FrontEndKind::parse)
                .ok_or_else(|| {
                    Error::parameter(
                        "front_end",
                        format!(
                            "must be \"visual\", \"landmarks\" or \"ideal\", got {}",
                            f.repr().map(|r| r.to_string()).unwrap_or_default()
                        ),
                    )
                })?,
        };
        let p = crate::params::from_kwargs(&TransitionParams::for_front_end(kind), params)?;
        Ok(Self::wrap(Rust::new(p, seed)))
    }

    /// The place code: "visual", "landmarks" or "ideal".
    #[getter]
    fn front_end(&self) -> Result<&'static str> {
        Ok(self.lock()?.params.front_end.name())
    }

    /// Number of place cells.
    #[getter]
    fn place_count(&self) -> Result<usize> {
        Ok(self.lock()?.front_end.places())
    }

    /// Number of transition cells.
    #[getter]
    fn transition_count(&self) -> Result<usize> {
        Ok(self.lock()?.transitions.len())
    }

    /// Number of learned visual landmarks.
    #[getter]
    fn landmark_count(&self) -> Result<usize> {
        Ok(self.lock()?.front_end.landmarks())
    }

    /// Number of synapses of the cognitive map.
    #[getter]
    fn synapse_count(&self) -> Result<usize> {
        Ok(self.lock()?.map.synapses())
    }

    /// The current place, or None.
    #[getter]
    fn place(&self) -> Result<Option<u32>> {
        Ok(self.lock()?.place())
    }

    /// The transition T^G chose at the last iteration, or None.
    #[getter]
    fn chosen(&self) -> Result<Option<usize>> {
        Ok(self.lock()?.chosen())
    }

    /// Every transition as (departure place, arrival place): an (nT, 2) array.
    fn transition_pairs<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyAny>> {
        let data = self.inner.with(|b| {
            let t = &b.transitions;
            let pairs = t.departure.iter().zip(&t.arrival);
            Ok(pairs
                .flat_map(|(&d, &a)| [d as i64, a as i64])
                .collect::<Vec<_>>())
        })?;
        let a = Array2::from_shape_vec((data.len() / 2, 2), data)
            .map_err(|e| Error::brain(e.to_string()))?;
        Ok(a.into_pyarray(py).into_any())
    }

    /// The goal gradient: the cognitive map's activity of each transition under the
    /// current motivations (eq 9 at its fixed point).
    fn gradient<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArray1<f32>>> {
        let g = self.inner.with(|b| Ok(b.gradient()))?;
        Ok(PyArray1::from_vec(py, g))
    }

    /// Sets the motivation of a drive (0 switches it off).
    #[pyo3(signature = (drive = 0, level = 1.0))]
    fn motivate(
        &self,
        #[pyo3(from_py_with = crate::args::drive)] drive: i128,
        #[pyo3(from_py_with = crate::args::level)] level: f64,
    ) -> Result<()> {
        let drive = convert::index(drive, "drive")?;
        self.inner.with(|b| Ok(b.motivate(drive, level as f32)?))
    }

    /// Discovers the goal of `drive` where the robot of `world` stands now.
    #[pyo3(signature = (world, drive = 0))]
    fn discover_goal(
        &self,
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
        #[pyo3(from_py_with = crate::args::drive)] drive: i128,
    ) -> Result<()> {
        let drive = convert::index(drive, "drive")?;
        self.inner.with(|b| {
            animat_brain::check::index("drive", drive, b.motivation.len())?;
            let s = sense_for(world, b)?;
            Ok(b.discover_goal(drive, &s)?)
        })
    }

    /// Discover drive 0's goal on first entering zone `zone` (an index into the arena's
    /// zones, checked when a simulation starts), or never (None).
    fn set_goal_zone(
        &self,
        #[pyo3(from_py_with = crate::args::zone)] zone: Option<i128>,
    ) -> Result<()> {
        self.lock()?.goal_zone = zone_index(zone)?;
        Ok(())
    }

    /// Whether the goal zone set by `set_goal_zone` is still undiscovered.
    #[getter]
    fn goal_pending(&self) -> Result<bool> {
        Ok(self.lock()?.goal_zone.is_some())
    }

    /// Switches learning on or off.
    fn set_learning(&self, #[pyo3(from_py_with = crate::args::on)] on: bool) -> Result<()> {
        self.lock()?.learning = on;
        Ok(())
    }

    /// Place-cell activities where the robot of `world` stands, without learning.
    fn place_activities<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
    ) -> Result<Bound<'py, PyArray1<f32>>> {
        let a = self.inner.with(|b| {
            let s = sense_for(world, b)?;
            Ok(b.place_activities(&s))
        })?;
        Ok(PyArray1::from_vec(py, a))
    }

    fn __repr__(&self) -> String {
        match self.inner.peek() {
            Some(b) => format!(
                "TransitionBrain(front_end={:?}, place_cells={}, transitions={})",
                b.params.front_end.name(),
                b.front_end.places(),
                b.transitions.len()
            ),
            None => "TransitionBrain(<running>)".into(),
        }
    }
}
