//! `FollowPersonBrain`: paper 002's robot (map learned by watching a person), for Python.

use animat_brain::imitation::{FollowParams, FollowPersonBrain as Rust, Mode};
use animat_brain::Brain;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{Error, Result};
use crate::shared::{saved_brain, Shared};

/// Paper 002 (Yan, Weber & Wermter): particle filters on an uncalibrated ceiling
/// camera, a growing neural gas learned from the person's movements, reward spreading,
/// Sigma-Pi action codes, a ring neural field steering (eq 20) and the sonar
/// interaction.
///
/// Every other parameter is a keyword nested as `params` lists them: the loop's own
/// (`forward`, `settle`, `near_person`, `arrive`, `learn_in_approach`, `reflex_exit`,
/// `block_cone`, ...) and the kernels' under `kernels` (`kernels={"particles":
/// {"particles": 500}, "gng": {"lambda": 50, "max_nodes": 300}}`); sizes are bounded (at
/// most 10,000 particles and 10,000 neurons).
///
/// Args:
///     image_size: The ceiling image's (width, height) px (`World.ceiling_image_size`).
///     seed: The particle filters' and the GNG's random stream; None means 0.
///     **params: The parameters above, nested.
///
/// Raises:
///     ParameterError: On an unknown keyword or a value out of its range, naming its
///         path.
#[pyclass(frozen, module = "animat._animat")]
pub struct FollowPersonBrain {
    pub(crate) inner: Shared<Rust>,
}

saved_brain!(FollowPersonBrain, Rust, "FollowPersonBrain");

#[pymethods]
impl FollowPersonBrain {
    /// `image_size`: the ceiling image's (width, height) px (`World.ceiling_image_size`;
    /// default 640 × 480, the `follow-person` preset's camera; also a keyword).
    /// Every other parameter is a keyword nested as `FollowParams` is (`brain.params`
    /// lists them): the loop's own (`forward`, `settle`, `near_person`, `arrive`,
    /// `learn_in_approach`, `reflex_exit`, `block_cone`, ...) and the kernels' under
    /// `kernels` (`kernels={"particles": {"particles": 500}, "gng": {"lambda": 50,
    /// "max_nodes": 300}, "camera": {"pixels_per_metre": 60}, "reward": {"c_floor":
    /// 0.01}}`).
    #[new]
    #[pyo3(signature = (image_size = None, *, seed = None, **params))]
    fn new(
        py: Python<'_>,
        image_size: Option<&Bound<'_, PyAny>>,
        seed: Option<&Bound<'_, PyAny>>,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let seed = seed
            .map(|s| crate::convert::seed(s, "seed"))
            .transpose()?
            .unwrap_or(0);
        let given = match params {
            Some(p) => p.copy()?,
            None => PyDict::new(py),
        };
        if let Some(size) = image_size {
            given.set_item("image_size", size)?;
        }
        let p = crate::params::from_kwargs(&FollowParams::default(), Some(&given))?;
        Ok(Self::wrap(Rust::new(p, seed).map_err(Error::from)?))
    }

    /// "mapping" (the robot stands, the map learns) or "approach".
    #[getter]
    fn mode(&self) -> Result<&'static str> {
        Ok(match self.lock()?.mode {
            Mode::Mapping => "mapping",
            Mode::Approach => "approach",
        })
    }

    /// Switches the phase ("mapping" or "approach"); the episode's state is reset.
    fn set_mode(&self, mode: &str) -> Result<()> {
        let m = match mode {
            "mapping" => Mode::Mapping,
            "approach" => Mode::Approach,
            _ => {
                return Err(Error::parameter(
                    "mode",
                    format!("must be \"mapping\" or \"approach\", got {mode:?}"),
                ))
            }
        };
        self.inner.with(|b| {
            b.set_mode(m);
            Ok(())
        })
    }

    /// Number of GNG neurons.
    #[getter]
    fn node_count(&self) -> Result<usize> {
        Ok(self.lock()?.gng.as_ref().map_or(0, |g| g.len()))
    }

    /// Number of GNG links.
    #[getter]
    fn edge_count(&self) -> Result<usize> {
        Ok(self.lock()?.gng.as_ref().map_or(0, |g| g.edges().len()))
    }

    /// Neuron positions (slots × 2 px; dead slots are NaN).
    fn nodes<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArray2<f32>>> {
        let b = self.lock()?;
        let nodes = b.gng.as_ref().map_or(&[][..], |g| g.nodes());
        let mut a = Array2::from_elem((nodes.len(), 2), f32::NAN);
        for (k, n) in nodes.iter().enumerate().filter(|(_, n)| n.alive) {
            a[[k, 0]] = n.position[0];
            a[[k, 1]] = n.position[1];
        }
        Ok(a.into_pyarray(py))
    }

    /// Links as rows (i, j, c_ij).
    fn edges<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArray2<f32>>> {
        let b = self.lock()?;
        let edges = b.gng.as_ref().map_or(&[][..], |g| g.edges());
        let mut a = Array2::zeros((edges.len(), 3));
        for (k, e) in edges.iter().enumerate() {
            let (i, j) = e.ends();
            a[[k, 0]] = i as f32;
            a[[k, 1]] = j as f32;
            a[[k, 2]] = e.c();
        }
        Ok(a.into_pyarray(py))
    }

    /// The reward of every slot at the last step (eqs 6–7).
    fn reward<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArray1<f32>>> {
        Ok(PyArray1::from_slice(py, self.lock()?.reward()))
    }

    /// The belief of every slot at the last step (eq 9).
    fn belief<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArray1<f32>>> {
        Ok(PyArray1::from_slice(py, self.lock()?.belief()))
    }

    /// The ring field's potentials (36).
    fn field_activity<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArray1<f32>>> {
        Ok(PyArray1::from_slice(py, self.lock()?.field.potentials()))
    }

    /// The particles: (person xy, robot xy) as n × 2 px arrays.
    #[allow(clippy::type_complexity)]
    fn particles<'py>(
        &self,
        py: Python<'py>,
    ) -> Result<(Bound<'py, PyArray2<f32>>, Bound<'py, PyArray2<f32>>)> {
        let b = self.lock()?;
        let grid = |xy: &[[f32; 2]]| {
            let mut a = Array2::zeros((xy.len(), 2));
            for (k, p) in xy.iter().enumerate() {
                a[[k, 0]] = p[0];
                a[[k, 1]] = p[1];
            }
            a.into_pyarray(py)
        };
        Ok((
            grid(&b.person.particles().xy),
            grid(&b.robot.particles().xy),
        ))
    }

    /// The GNG's quantization error over `samples` (px): the mean squared distance to
    /// the nearest neuron (px²).
    fn quantization_error(
        &self,
        #[pyo3(from_py_with = crate::args::samples)] samples: Vec<(f32, f32)>,
    ) -> Result<f32> {
        let b = self.lock()?;
        let s: Vec<[f32; 2]> = samples.iter().map(|p| [p.0, p.1]).collect();
        Ok(b.gng
            .as_ref()
            .map_or(f32::NAN, |g| g.quantization_error(&s)))
    }

    fn __repr__(&self) -> String {
        match self.inner.peek() {
            Some(b) => format!(
                "FollowPersonBrain(mode={:?}, nodes={}, name={:?})",
                b.mode,
                b.gng.as_ref().map_or(0, |g| g.len()),
                b.name()
            ),
            None => "FollowPersonBrain(<running>)".into(),
        }
    }
}
