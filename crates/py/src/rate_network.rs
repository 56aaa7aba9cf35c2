//! `RateNetwork`: paper 003's rate-coded engine on any network description, for Python.

use animat_brain::rate::{Network, MAX_RUN_CYCLES};
use numpy::PyArray2;
use pyo3::prelude::*;

use crate::errors::{Error, Result};
use crate::hippocampus::{activity, description, reward_of, weights};
use crate::shared::Shared;

/// Paper 003's rate-coded network engine on any description (areas, projections,
/// BCM/TD rules, theta): drive its input areas, run cycles, learn, read activities.
///
/// Args:
///     network: The description: None (the paper's, `paper003_network()`), TOML text,
///         or a path to a TOML file.
///     seed: The wiring's random stream; None means 0.
///
/// Raises:
///     ParameterError: When the description is invalid, naming its field.
#[pyclass(frozen, module = "animat._animat")]
pub struct RateNetwork {
    inner: Shared<Network>,
}

impl RateNetwork {
    fn lock(&self) -> Result<std::sync::MutexGuard<'_, Network>> {
        self.inner.lock()
    }
}

#[pymethods]
impl RateNetwork {
    /// `network`: the description (None = the paper's; TOML text; or a path).
    #[new]
    #[pyo3(signature = (network = None, *, seed = None))]
    fn new(network: Option<&Bound<'_, PyAny>>, seed: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let desc = description(network)?;
        let seed = seed
            .map(|s| crate::convert::seed(s, "seed"))
            .transpose()?
            .unwrap_or(0);
        let net = Network::new(&desc, seed).map_err(|e| Error::from(e.under("network")))?;
        Ok(Self {
            inner: Shared::new(net, "network"),
        })
    }

    /// Sets an input area's activity (values in its row-major order).
    fn set_input(
        &self,
        #[pyo3(from_py_with = crate::args::area)] area: String,
        #[pyo3(from_py_with = crate::args::values)] values: Vec<f32>,
    ) -> Result<()> {
        self.inner.with(|n| {
            n.set_input(&area, &values).map_err(|e| {
                let field = match e {
                    animat_brain::rate::NetworkError::NotFinite { index, .. } => {
                        format!("values[{index}]")
                    }
                    animat_brain::rate::NetworkError::Length { .. } => "values".into(),
                    _ => "area".into(),
                };
                Error::parameter(field, e.to_string())
            })
        })
    }

    /// Runs `cycles` cycles (eqs 2–5, at most 1,000,000 a call); with `learn`, one
    /// learning step after each with `reward` (None, "none", "positive", "negative").
    #[pyo3(signature = (cycles = 1, *, learn = false, reward = None))]
    fn run(
        &self,
        #[pyo3(from_py_with = crate::args::cycles)] cycles: i64,
        #[pyo3(from_py_with = crate::args::learn)] learn: bool,
        #[pyo3(from_py_with = crate::args::reward)] reward: Option<String>,
    ) -> Result<()> {
        let reward = reward.as_deref();
        animat_brain::check::count("cycles", cycles, 0, MAX_RUN_CYCLES)?;
        let r = reward_of(reward)?;
        if !learn && !matches!(reward, None | Some("none")) {
            return Err(Error::parameter(
                "reward",
                format!("{reward:?} is a learning step's reward: give learn=True with it"),
            ));
        }
        self.inner.with(|n| {
            n.run(cycles as u64, learn.then_some(r));
            Ok(())
        })
    }

    /// Silences every area (weights are kept).
    fn reset_activity(&self) -> Result<()> {
        self.inner.with(|n| {
            n.reset_activity();
            Ok(())
        })
    }

    /// The activity of an area, shaped (rows, columns).
    fn activity<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::args::area)] area: String,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        activity(py, &*self.lock()?, &area)
    }

    /// The weights `source` → `target` as a dense (post, pre) matrix.
    fn weights<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::args::source)] source: String,
        #[pyo3(from_py_with = crate::args::target)] target: String,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        weights(py, &*self.lock()?, &source, &target)
    }

    /// The area names, in the description's order.
    #[getter]
    fn area_names(&self) -> Result<Vec<String>> {
        Ok(self
            .lock()?
            .areas()
            .iter()
            .map(|a| a.name.clone())
            .collect())
    }

    /// Areas (including the input and theta areas).
    #[getter]
    fn area_count(&self) -> Result<usize> {
        Ok(self.lock()?.area_count())
    }

    /// Units over all areas.
    #[getter]
    fn neuron_count(&self) -> Result<usize> {
        Ok(self.lock()?.neuron_count())
    }

    /// Synapses over all projections.
    #[getter]
    fn synapse_count(&self) -> Result<usize> {
        Ok(self.lock()?.synapse_count())
    }

    /// Cycles run so far.
    #[getter]
    fn cycle_count(&self) -> Result<u64> {
        Ok(self.lock()?.cycle_count())
    }

    fn __repr__(&self) -> String {
        match self.inner.peek() {
            Some(n) => format!(
                "RateNetwork(areas={}, neurons={}, synapses={})",
                n.area_count(),
                n.neuron_count(),
                n.synapse_count()
            ),
            None => "RateNetwork(<busy>)".into(),
        }
    }
}

/// The paper's default network description (Tables A1–A3, `paper003.toml`) as text.
#[pyfunction]
pub fn paper003_network() -> &'static str {
    animat_brain::rate::PAPER003_TOML
}
