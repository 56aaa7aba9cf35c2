//! `Trace`: a run's record, handed to numpy on access.

use animat_sim::Trace as RustTrace;
use numpy::ndarray::{Array2, Array4};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::errors::Error;

/// What a run recorded; row `k` is the state the brain sensed at a recorded step and
/// the command it chose (applied, clamped), before the world moved.
#[pyclass(frozen, module = "animat._animat")]
pub struct Trace {
    pub(crate) inner: RustTrace,
}

fn rows3(v: &[[f64; 3]]) -> Array2<f64> {
    Array2::from_shape_vec((v.len(), 3), v.iter().flatten().copied().collect()).unwrap_or_default()
}

fn shape_err(e: impl std::fmt::Display) -> PyErr {
    pyo3::exceptions::PyRuntimeError::new_err(e.to_string())
}

#[pymethods]
impl Trace {
    fn __len__(&self) -> usize {
        self.inner.len()
    }

    /// The brain's name.
    #[getter]
    fn brain(&self) -> &str {
        &self.inner.brain
    }

    /// Time step (s).
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.dt
    }

    /// Step indices, (N,) int64.
    #[getter]
    fn step<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        PyArray1::from_vec(py, self.inner.step.iter().map(|&s| s as i64).collect())
    }

    /// Time (s), (N,).
    #[getter]
    fn time<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.inner.time)
    }

    /// True pose (x, y, heading), (N, 3).
    #[getter]
    fn pose<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        rows3(&self.inner.pose).into_pyarray(py).into_any()
    }

    /// Odometry's pose estimate, (N, 3).
    #[getter]
    fn odometry_pose<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        rows3(&self.inner.odometry_pose).into_pyarray(py).into_any()
    }

    /// Applied command (forward m/s, turn rad/s), (N, 2).
    #[getter]
    fn command<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let c = &self.inner.command;
        let a = Array2::from_shape_vec((c.len(), 2), c.iter().flatten().copied().collect())
            .map_err(shape_err)?;
        Ok(a.into_pyarray(py).into_any())
    }

    /// Touching an obstacle, (N,) bool.
    #[getter]
    fn bump<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_slice(py, &self.inner.bump)
    }

    /// Range fans: name → (N, k) distances from the body's surface (m).
    #[getter]
    fn range<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, r) in &self.inner.range {
            let k = r.angles.len().max(1);
            let a = Array2::from_shape_vec((r.values.len() / k, k), r.values.clone())
                .map_err(shape_err)?;
            d.set_item(name, a.into_pyarray(py))?;
        }
        Ok(d)
    }

    /// Range fans: name → (k,) ray angles (rad).
    #[getter]
    fn range_angles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, r) in &self.inner.range {
            d.set_item(name, PyArray1::from_slice(py, &r.angles))?;
        }
        Ok(d)
    }

    /// Range fans: name → largest reading (m).
    #[getter]
    fn range_max<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, r) in &self.inner.range {
            d.set_item(name, r.max_range)?;
        }
        Ok(d)
    }

    /// Steps of the recorded camera frames, (M,).
    #[getter]
    fn frame_steps<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        PyArray1::from_vec(
            py,
            self.inner.frames.iter().map(|(s, _)| *s as i64).collect(),
        )
    }

    /// Recorded camera frames, (M, rows, columns, 3) uint8.
    #[getter]
    fn frames<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let f = &self.inner.frames;
        let (rows, cols) = f
            .first()
            .map(|(_, i)| (i.rows, i.columns))
            .unwrap_or((0, 0));
        let data: Vec<u8> = f
            .iter()
            .flat_map(|(_, i)| i.pixels.iter().copied())
            .collect();
        let a = Array4::from_shape_vec((f.len(), rows, cols, 3), data).map_err(shape_err)?;
        Ok(a.into_pyarray(py).into_any())
    }

    /// Brain exports: name → (rows, width) float32 when every row has the same width,
    /// else a list of 1-D arrays.
    #[getter]
    fn channels<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, c) in &self.inner.channels {
            match c.width() {
                Some(w) => {
                    let n = c.steps.len();
                    let a = Array2::from_shape_vec((n, w), c.data.clone()).map_err(shape_err)?;
                    d.set_item(name, a.into_pyarray(py))?;
                }
                None => {
                    let rows = PyList::empty(py);
                    for k in 0..c.steps.len() {
                        rows.append(PyArray1::from_slice(
                            py,
                            &c.data[c.offsets[k]..c.offsets[k + 1]],
                        ))?;
                    }
                    d.set_item(name, rows)?;
                }
            }
        }
        Ok(d)
    }

    /// Steps at which channel `name` was written.
    fn channel_steps<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::args::name)] name: String,
    ) -> PyResult<Bound<'py, PyArray1<i64>>> {
        let c = self.inner.channels.get(&name).ok_or_else(|| {
            let known: Vec<&String> = self.inner.channels.keys().collect();
            PyErr::from(Error::parameter(
                "name",
                format!("no channel {name:?}; the channels are {known:?}"),
            ))
        })?;
        Ok(PyArray1::from_vec(
            py,
            c.steps.iter().map(|&s| s as i64).collect(),
        ))
    }

    /// Events: a list of (step, name, value).
    #[getter]
    fn events(&self) -> Vec<(u64, String, f64)> {
        self.inner
            .events
            .iter()
            .map(|e| (e.step, e.name.clone(), e.value))
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "Trace(brain={:?}, steps={}, frames={}, channels={:?})",
            self.inner.brain,
            self.inner.len(),
            self.inner.frames.len(),
            self.inner.channels.keys().collect::<Vec<_>>()
        )
    }
}
