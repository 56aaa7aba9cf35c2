//! `SurvivalBrain`: paper 001's animat with essential variables, for Python.

use animat_brain::survival::{Drive, SurvivalBrain as Rust, SurvivalParams};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::Result;
use crate::map_brain::MapBrain;
use crate::shared::{saved_brain, Shared};

/// Paper 001's animat of Section 6: hunger, thirst and rest (eq 4) drive the
/// cognitive map of places; sated goals repel; dangerous zones reinforce links less.
///
/// Every other parameter is a keyword, nested as `params` lists them, in the units of
/// the Rust fields: `food`, `water`, `nest`, `danger` (indices of the arena's zones of
/// each kind, checked when a simulation starts), `map` (every `MapBrain` parameter),
/// `essentials` (eq 4: `food`, `water` and `rest` each with `alpha`, `beta`, `gamma` per
/// time unit and `max`, `min`; `mu`, `mu_prime`, `lt`, `ht`, `viability`,
/// `consume_while_seeking`), `danger_reward` (dR/dt in a dangerous zone), `time_unit`
/// (s per unit of eq 4), `look_back` (m), `stop_to_consume`, `home` (rest's motivation
/// while no need is on). `SurvivalBrain(**b.params)` builds `b` newborn.
///
/// Args:
///     levels: The initial (food, water, rest) levels; None: all at the maximum.
///     seed: The map's random headings; None means 0.
///     **params: The parameters above, nested (`essentials={"lt": 25.0}`).
///
/// Raises:
///     ParameterError: On an unknown keyword or a value out of its range, naming its
///         path.
#[pyclass(frozen, module = "animat._animat")]
pub struct SurvivalBrain {
    pub(crate) inner: Shared<Rust>,
}

saved_brain!(SurvivalBrain, Rust, "SurvivalBrain");

fn drive_name(d: Drive) -> &'static str {
    match d {
        Drive::Off => "off",
        Drive::Seeking => "seeking",
        Drive::Sated => "sated",
    }
}

#[pymethods]
impl SurvivalBrain {
    /// `levels`: the initial (food, water, rest) levels (default: all at the maximum);
    /// `seed` for the map's random headings; every parameter of `params` as a keyword,
    /// nested as there, in the units of the Rust fields: `food`, `water`, `nest`,
    /// `danger` (the indices of the arena's zones of each kind, checked when a simulation
    /// starts), `map` (every `MapBrain` parameter), `essentials` (eq 4: `food`, `water`
    /// and `rest` each with `alpha`, `beta`, `gamma` per time unit and `max`, `min`;
    /// `mu`, `mu_prime`, `lt`, `ht`, `viability`, `consume_while_seeking`),
    /// `danger_reward` (dR/dt in a dangerous zone), `time_unit` (s per unit of eq 4),
    /// `look_back` (m), `stop_to_consume`, `home` (rest's motivation while no need is on).
    /// `SurvivalBrain(**b.params)` builds `b` newborn.
    #[new]
    #[pyo3(signature = (*, levels = None, seed = None, **params))]
    fn new(
        levels: Option<&Bound<'_, PyAny>>,
        seed: Option<&Bound<'_, PyAny>>,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let seed = seed
            .map(|s| crate::convert::seed(s, "seed"))
            .transpose()?
            .unwrap_or(0);
        let p = crate::params::from_kwargs(&SurvivalParams::default(), params)?;
        let mut b = Rust::new(p, seed).map_err(crate::errors::Error::from)?;
        if let Some(levels) = levels.filter(|l| !l.is_none()) {
            b.set_levels(crate::convert::floats(levels, "levels")?)
                .map_err(crate::errors::Error::from)?;
        }
        Ok(Self::wrap(b))
    }

    /// The (food, water, rest) levels.
    #[getter]
    fn levels(&self) -> Result<(f64, f64, f64)> {
        let l = self.lock()?.essentials.level;
        Ok((l[0], l[1], l[2]))
    }

    /// Sets the (food, water, rest) levels, each inside the viability range; the drives
    /// follow from LT.
    fn set_levels(&self, levels: &Bound<'_, PyAny>) -> Result<()> {
        let levels = crate::convert::floats(levels, "levels")?;
        self.inner.with(|b| Ok(b.set_levels(levels)?))
    }

    /// The signed motivations (food, water, rest): > 0 seeking, < 0 sated (repelling).
    #[getter]
    fn motivations(&self) -> Result<(f64, f64, f64)> {
        let m = self.lock()?.essentials.motivations();
        Ok((m[0], m[1], m[2]))
    }

    /// The drives: "off", "seeking" or "sated" for food, water and rest.
    #[getter]
    fn drives(&self) -> Result<Vec<&'static str>> {
        Ok(self.lock()?.essentials.drive.map(drive_name).to_vec())
    }

    /// False once a level has left the viability range.
    #[getter]
    fn alive(&self) -> Result<bool> {
        Ok(self.lock()?.essentials.alive)
    }

    /// Number of places of the map.
    #[getter]
    fn place_count(&self) -> Result<usize> {
        Ok(self.lock()?.map.places())
    }

    /// Number of links of the map.
    #[getter]
    fn link_count(&self) -> Result<usize> {
        Ok(self.lock()?.map.links())
    }

    /// The goal places of food, water and rest.
    #[getter]
    fn goals(&self) -> Result<Vec<Vec<u32>>> {
        Ok(self.lock()?.map.goals.clone())
    }

    /// A copy of the cognitive map as a `MapBrain` (its links, weights, goals).
    fn map_brain(&self) -> Result<MapBrain> {
        Ok(MapBrain::of(self.lock()?.map.clone()))
    }

    /// Lets the needs run (True) or holds them with every motivation off (False: the
    /// map only explores and learns).
    fn set_living(&self, #[pyo3(from_py_with = crate::args::living)] living: bool) -> Result<()> {
        self.inner.with(|b| {
            b.set_living(living);
            Ok(())
        })
    }

    /// Whether the needs run.
    #[getter]
    fn living(&self) -> Result<bool> {
        Ok(self.lock()?.living)
    }

    /// Learning (recruitment, links, movement directions) on or off.
    fn set_learning(&self, #[pyo3(from_py_with = crate::args::on)] on: bool) -> Result<()> {
        self.lock()?.map.learning = on;
        Ok(())
    }

    fn __repr__(&self) -> String {
        match self.inner.peek() {
            Some(b) => {
                let l = b.essentials.level;
                format!(
                    "SurvivalBrain(levels=({:.1}, {:.1}, {:.1}), alive={}, places={})",
                    l[0],
                    l[1],
                    l[2],
                    b.essentials.alive,
                    b.map.places()
                )
            }
            None => "SurvivalBrain(<running>)".into(),
        }
    }
}
