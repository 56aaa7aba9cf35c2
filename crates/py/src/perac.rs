//! `PerAcBrain`: paper 001's PerAc homing brain for Python.

use animat_brain::check::{finite, index, non_negative};
use animat_brain::perac::{PerAcBrain as Rust, PerAcBrainParams};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert;
use crate::errors::{Error, Result};
use crate::shared::{saved_brain, Shared};
use crate::world::World;

/// Paper 001's PerAc homing (Gaussier et al.): landmark-azimuth place cells learned
/// around goals, each associated with the direction to its goal and a motivation (eq 2).
///
/// Every parameter is a keyword, nested as `params` lists them, in the units of the Rust
/// fields: `front_end` (`"landmarks"`, the landmark sensor, or `"visual"`, paper 000's
/// visual system on the panorama), `place_cells` (`rt`, `max_cells`), `perac` (`k`,
/// `places`, `radius` in m), `motivations`, `period` (s), `speed` (m/s), `heading_gain`
/// (1/s), `reflex_distance` (m), `reflex_turn` (rad/s), `reflex_hold` (s).
/// `PerAcBrain(**b.params)` builds `b` untaught.
///
/// Raises:
///     ParameterError: On an unknown keyword or a value out of its range, naming its
///         path.
#[pyclass(frozen, module = "animat._animat")]
pub struct PerAcBrain {
    pub(crate) inner: Shared<Rust>,
}

saved_brain!(PerAcBrain, Rust, "PerAcBrain");

/// The absolute direction from the robot of `world` to `goal`, with its senses.
/// Whether `cells` have recruited all the cells they may.
pub(crate) fn full(cells: &animat_brain::perac::AzimuthPlaceCells) -> bool {
    cells.len() >= cells.params.max_cells
}

/// Why a place taught where the robot stands was not learned: the cells are full
/// (`field` names the bound), or nothing is seen from there.
pub(crate) fn unlearned(full: bool, field: &str, s: &animat_brain::Senses) -> Error {
    if full {
        return Error::parameter(field, "every place cell is in use; raise the bound");
    }
    let [x, y, _] = s.position.unwrap_or([f64::NAN; 3]);
    Error::parameter(
        "world",
        format!("no landmark in sight from ({x:.2}, {y:.2}): a place needs landmarks in view"),
    )
}

pub(crate) fn toward(
    world: &World,
    visual: bool,
    goal: [f64; 2],
) -> Result<(f32, animat_brain::Senses)> {
    finite("goal[0]", goal[0])?;
    finite("goal[1]", goal[1])?;
    let s = crate::world::landmark_senses(world, visual)?;
    let [x, y, _] = s.position.unwrap_or([0.0; 3]);
    Ok(((goal[1] - y).atan2(goal[0] - x) as f32, s))
}

#[pymethods]
impl PerAcBrain {
    /// Every parameter of `params` as a keyword, nested as there, in the units of the
    /// Rust fields: `front_end` where eq 1's azimuths come from ("landmarks", the
    /// landmark sensor, or "visual", paper 000's visual system on the panorama),
    /// `place_cells` (`rt`, `max_cells`), `perac` (`k`, `places`, `radius` in m),
    /// `motivations`, `period` (s), `speed` (m/s), `heading_gain` (1/s),
    /// `reflex_distance` (m), `reflex_turn` (rad/s), `reflex_hold` (s).
    /// `PerAcBrain(**b.params)` builds `b` untaught.
    /// `seed` is taken as every brain takes it and unused: PerAc draws no random numbers.
    #[new]
    #[pyo3(signature = (*, seed = None, **params))]
    fn new(seed: Option<&Bound<'_, PyAny>>, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        // Checked as every brain checks it, though PerAc draws no random numbers.
        if let Some(s) = seed.filter(|s| !s.is_none()) {
            crate::convert::seed(s, "seed")?;
        }
        let p = crate::params::from_kwargs(&PerAcBrainParams::default(), params)?;
        Ok(Self::wrap(Rust::new(p)))
    }

    /// Where eq 1's azimuths come from: "landmarks" or "visual".
    #[getter]
    fn front_end(&self) -> Result<&'static str> {
        Ok(self.lock()?.params.front_end.name())
    }

    /// Number of place cells.
    #[getter]
    fn place_count(&self) -> Result<usize> {
        Ok(self.lock()?.places())
    }

    /// The motivation levels Motiv_j.
    #[getter]
    fn motivation(&self) -> Result<Vec<f32>> {
        Ok(self.lock()?.motivation.clone())
    }

    /// The winner place of the last iteration, or None.
    #[getter]
    fn winner(&self) -> Result<Option<usize>> {
        Ok(self.lock()?.last().and_then(|e| e.winner))
    }

    /// Eq 2's potential at the last iteration (0 before any).
    #[getter]
    fn potential(&self) -> Result<f32> {
        Ok(self.lock()?.last().map_or(0.0, |e| e.potential))
    }

    /// The direction (absolute, rad) chosen at the last iteration, or None.
    #[getter]
    fn direction(&self) -> Result<Option<f32>> {
        Ok(self.lock()?.last().and_then(|e| e.direction))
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

    /// "Turn back and look": learns a place where the robot of `world` stands, associated
    /// with the direction from here to `goal` (x, y) and with `motivation`. Returns the
    /// new place's index.
    #[pyo3(signature = (world, motivation, goal))]
    fn learn_place(
        &self,
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
        #[pyo3(from_py_with = crate::args::motivation)] motivation: i128,
        goal: &Bound<'_, PyAny>,
    ) -> Result<usize> {
        let motivation = convert::index(motivation, "motivation")?;
        let goal = convert::floats(goal, "goal")?;
        self.inner.with(|b| {
            index("motivation", motivation, b.motivation.len())?;
            let (dir, s) = toward(world, b.input.is_visual(), goal)?;
            let full = crate::perac::full(&b.cells);
            b.learn_place(motivation, dir, &s)
                .ok_or_else(|| unlearned(full, "place_cells.max_cells", &s))
        })
    }

    /// (potential, winner, direction) where the robot of `world` stands, under the
    /// current motivations, without learning or changing the episode.
    fn evaluate(
        &self,
        #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
    ) -> Result<(f32, Option<usize>, Option<f32>)> {
        self.inner.with(|b| {
            let s = crate::world::landmark_senses(world, b.input.is_visual())?;
            let e = b.evaluate(&s);
            Ok((e.potential, e.winner, e.direction))
        })
    }

    fn __repr__(&self) -> String {
        match self.inner.peek() {
            Some(b) => format!(
                "PerAcBrain(front_end={:?}, motivations={}, place_cells={})",
                b.params.front_end.name(),
                b.params.motivations,
                b.places()
            ),
            None => "PerAcBrain(<running>)".into(),
        }
    }
}
