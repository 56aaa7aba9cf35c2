//! `MapBrain`: paper 001's cognitive map of places for Python.

use animat_brain::check::{index, non_negative};
use animat_brain::place_map::{MapBrain as Rust, MapBrainParams};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{self, zone_index};
use crate::errors::{Error, Result};
use crate::shared::{saved_brain, Shared};
use crate::world::World;

/// Paper 001's cognitive map (Section 5): landmark-azimuth places linked by eq 3,
/// max-rule goal diffusion and a chain of sub-goals followed with learned movements.
///
/// Every parameter is a keyword, nested as `params` lists them, in the units of the Rust
/// fields: `front_end` (`"landmarks"` or `"visual"`; not with `navigation="potential"`),
/// `place_cells` (`rt`, `max_cells`), `map` (eq 3's `c`, `lambda` per iteration,
/// `trace_tau` in iterations, `held`), `motivations`, `reward_rate`, `period` (s),
/// `speed` (m/s), `heading_gain` (1/s), `reflex_distance` (m), `reflex_turn` (rad/s),
/// `reflex_hold` (s), `avoidance_rt`, `patience` and `wander` (iterations), `both_ways`,
/// `explore_turn`, `source_rt`, `homing_rt`, `stall_radius` (m), `navigation`
/// (`"subgoals"`, `"potential"` or `"attraction"`) and `probe` (`directions`, `step` in
/// m). `MapBrain(**b.params)` builds `b` untrained.
///
/// Args:
///     seed: The exploration's random headings; None means 0.
///     **params: The parameters above, nested.
///
/// Raises:
///     ParameterError: On an unknown keyword or a value out of its range, naming its
///         path.
#[pyclass(frozen, module = "animat._animat")]
pub struct MapBrain {
    pub(crate) inner: Shared<Rust>,
}

saved_brain!(MapBrain, Rust, "MapBrain");

impl MapBrain {
    /// A Python `MapBrain` holding `brain` (a copy of a survival brain's map).
    pub(crate) fn of(brain: Rust) -> Self {
        Self::wrap(brain)
    }
}

#[pymethods]
impl MapBrain {
    /// `seed` for the exploration's random headings; every parameter of `params` as a
    /// keyword, nested as there, in the units of the Rust fields: `front_end` where eq
    /// 1's azimuths come from ("landmarks", the landmark sensor, or "visual", paper 000's
    /// visual system on the panorama; not with `navigation="potential"`), `place_cells`
    /// (`rt`, `max_cells`), `map` (eq 3's `c`, `lambda` per iteration, `trace_tau` in
    /// iterations, `held`), `motivations`, `reward_rate`, `period` (s), `speed` (m/s),
    /// `heading_gain` (1/s), `reflex_distance` (m), `reflex_turn` (rad/s), `reflex_hold`
    /// (s), `avoidance_rt`, `patience` and `wander` (iterations), `both_ways`,
    /// `explore_turn`, `source_rt`, `homing_rt`, `stall_radius` (m), `navigation`
    /// ("subgoals", "potential" or "attraction") and `probe` (`directions`, `step` in m).
    /// `MapBrain(**b.params)` builds `b` untrained.
    #[new]
    #[pyo3(signature = (*, seed = None, **params))]
    fn new(seed: Option<&Bound<'_, PyAny>>, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let seed = seed
            .map(|s| crate::convert::seed(s, "seed"))
            .transpose()?
            .unwrap_or(0);
        let p = crate::params::from_kwargs(&MapBrainParams::default(), params)?;
        Ok(Self::wrap(Rust::new(p, seed)))
    }

    /// Where eq 1's azimuths come from: "landmarks" or "visual".
    #[getter]
    fn front_end(&self) -> Result<&'static str> {
        Ok(self.lock()?.params.front_end.name())
    }

    /// Number of places.
    #[getter]
    fn place_count(&self) -> Result<usize> {
        Ok(self.lock()?.places())
    }

    /// Number of PerAc goal places (`learn_goal_place`).
    #[getter]
    fn goal_place_count(&self) -> Result<usize> {
        Ok(self.lock()?.goal_places())
    }

    /// Number of links of the map.
    #[getter]
    fn link_count(&self) -> Result<usize> {
        Ok(self.lock()?.links())
    }

    /// The place recognised at the last iteration, or None.
    #[getter]
    fn place(&self) -> Result<Option<usize>> {
        Ok(self.lock()?.place())
    }

    /// The current sub-goal, or None.
    #[getter]
    fn subgoal(&self) -> Result<Option<usize>> {
        Ok(self.lock()?.subgoal())
    }

    /// The goal activity of the current place at the last iteration.
    #[getter]
    fn goal_activity(&self) -> Result<f32> {
        Ok(self.lock()?.goal_activity())
    }

    /// The motivation levels.
    #[getter]
    fn motivation(&self) -> Result<Vec<f32>> {
        Ok(self.lock()?.motivation.clone())
    }

    /// The goal places of each motivation.
    #[getter]
    fn goals(&self) -> Result<Vec<Vec<u32>>> {
        Ok(self.lock()?.goals.clone())
    }

    /// Sets the level of a motivation (0 switches it off).
    #[pyo3(signature = (motivation = 0, level = 1.0))]
    fn motivate(
        &self,
        #[pyo3(from_py_with = crate::args::motivation)] motivation: i128,
        #[pyo3(from_py_with = crate::args::level)] level: f64,
    ) -> Result<()> {
        let motivation = convert::index(motivation, "motivation")?;
        self.inner.with(|b| {
            index("motivation", motivation, b.motivation.len())?;
            non_negative("level", level as f32)?;
            b.motivate(motivation, level as f32);
            Ok(())
        })
    }

    /// Marks `place` as a goal of `motivation`.
    #[pyo3(signature = (place, motivation = 0))]
    fn set_goal(
        &self,
        #[pyo3(from_py_with = crate::args::place)] place: i128,
        #[pyo3(from_py_with = crate::args::motivation)] motivation: i128,
    ) -> Result<()> {
        let place = convert::index(place, "place")?;
        let motivation = convert::index(motivation, "motivation")?;
        self.inner.with(|b| {
            index("motivation", motivation, b.motivation.len())?;
            index("place", place, b.places())?;
            b.set_goal(place, motivation);
            Ok(())
        })
    }

    /// "Turn back and look" (PerAc): learns a goal place where the robot of `world`
    /// stands, associated with the direction from here to `goal` (x, y) and with
    /// `motivation`; in the goal's place the robot follows these places' direction instead
    /// of the plan. Returns the goal place's index.
    #[pyo3(signature = (world, motivation, goal))]
    fn learn_goal_place(
        &self,
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
        #[pyo3(from_py_with = crate::args::motivation)] motivation: i128,
        goal: &Bound<'_, PyAny>,
    ) -> Result<usize> {
        let motivation = convert::index(motivation, "motivation")?;
        let goal = convert::floats(goal, "goal")?;
        self.inner.with(|b| {
            index("motivation", motivation, b.motivation.len())?;
            let (dir, s) = crate::perac::toward(world, b.input.is_visual(), goal)?;
            let full = crate::perac::full(&b.homing.cells);
            b.learn_goal_place(motivation, dir, &s)
                .ok_or_else(|| crate::perac::unlearned(full, "place_cells.max_cells", &s))
        })
    }

    /// Standing in zone `zone` (an index into the arena's zones, checked when a
    /// simulation starts) marks the current place as a goal of `motivation` (None: no zone
    /// discovers goals any more).
    #[pyo3(signature = (zone, motivation = 0))]
    fn set_goal_zone(
        &self,
        #[pyo3(from_py_with = crate::args::zone)] zone: Option<i128>,
        #[pyo3(from_py_with = crate::args::motivation)] motivation: i128,
    ) -> Result<()> {
        let zone = zone_index(zone)?;
        let motivation = convert::index(motivation, "motivation")?;
        self.inner.with(|b| {
            index("motivation", motivation, b.motivation.len())?;
            match zone {
                Some(z) => {
                    if !b.goal_zones.contains(&(z, motivation)) {
                        b.goal_zones.push((z, motivation));
                    }
                }
                None => b.goal_zones.clear(),
            }
            Ok(())
        })
    }

    /// Learning (recruitment, links, movement directions) on or off.
    fn set_learning(&self, #[pyo3(from_py_with = crate::args::on)] on: bool) -> Result<()> {
        self.lock()?.learning = on;
        Ok(())
    }

    /// (place, activity): the most recognised place where the robot of `world` stands,
    /// without learning.
    fn recognise(
        &self,
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
    ) -> Result<(Option<usize>, f32)> {
        self.inner.with(|b| {
            let s = crate::world::landmark_senses(world, b.input.is_visual())?;
            Ok(b.recognise(&s))
        })
    }

    /// The links as an (n, 2) int64 array of (from, to) places.
    fn link_pairs<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyAny>> {
        let data: Vec<i64> = self.inner.with(|b| {
            let rows = b.map.links.iter().enumerate();
            Ok(rows
                .flat_map(|(i, row)| row.iter().flat_map(move |&(j, _)| [i as i64, j as i64]))
                .collect())
        })?;
        let a = Array2::from_shape_vec((data.len() / 2, 2), data)
            .map_err(|e| Error::brain(e.to_string()))?;
        Ok(a.into_pyarray(py).into_any())
    }

    /// The weights W of the links, in the order of `link_pairs`.
    fn link_weights<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArray1<f32>>> {
        let w: Vec<f32> = self
            .lock()?
            .map
            .links
            .iter()
            .flatten()
            .map(|e| e.1)
            .collect();
        Ok(w.into_pyarray(py))
    }

    /// The PerAc goal places as (motivation, direction to the goal in rad).
    fn goal_place_directions(&self) -> Result<Vec<(u32, Option<f32>)>> {
        let b = self.lock()?;
        let h = &b.homing;
        Ok((0..h.cells.len())
            .map(|i| {
                let m = h.motivation.get(i).copied().unwrap_or(0);
                (m, h.perac.directions.get(i).copied().flatten())
            })
            .collect())
    }

    /// The learned movement direction from place `i` to place `j` (rad), or None.
    fn link_direction(
        &self,
        #[pyo3(from_py_with = crate::args::i)] i: i128,
        #[pyo3(from_py_with = crate::args::j)] j: i128,
    ) -> Result<Option<f32>> {
        let (i, j) = (convert::index(i, "i")?, convert::index(j, "j")?);
        Ok(self.lock()?.direction(i, j))
    }

    /// The goal activity of every place under the current motivations (max rule).
    fn goal_activities<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArray1<f32>>> {
        let g = self.inner.with(|b| Ok(b.clone().goal_activities()))?;
        Ok(g.into_pyarray(py))
    }

    fn __repr__(&self) -> String {
        match self.inner.peek() {
            Some(b) => format!(
                "MapBrain(front_end={:?}, motivations={}, places={}, links={})",
                b.params.front_end.name(),
                b.params.motivations,
                b.places(),
                b.links()
            ),
            None => "MapBrain(<running>)".into(),
        }
    }
}
