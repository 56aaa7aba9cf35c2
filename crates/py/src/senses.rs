//! `Senses`: one step's percept as numpy arrays (what a Python brain's `step` receives).

use animat_brain::Senses as RustSenses;
use numpy::ndarray::Array3;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Everything the robot sensed at one step.
///
/// Angles are radians, counter-clockwise, relative to the heading; distances are
/// metres. The dearer senses (camera, landmarks, range) are None or empty when not
/// asked for (`World.sense` flags, a brain's `needs`).
#[pyclass(frozen, module = "animat._animat")]
pub struct Senses {
    /// Simulated time (s).
    #[pyo3(get)]
    time: f64,
    /// Time step (s).
    #[pyo3(get)]
    dt: f64,
    /// Compass heading (rad).
    #[pyo3(get)]
    compass: f64,
    /// Last step's odometry: forward (m), leftward (m), rotation (rad).
    #[pyo3(get)]
    odometry: Py<PyAny>,
    /// Odometry's pose estimate: x, y (m), heading (rad).
    #[pyo3(get)]
    odometry_pose: Py<PyAny>,
    /// Range fans: name → distances from the body's surface.
    #[pyo3(get)]
    range: Py<PyAny>,
    /// Range fans: name → ray angles.
    #[pyo3(get)]
    range_angles: Py<PyAny>,
    /// Identities of the landmarks in line of sight.
    #[pyo3(get)]
    landmark_ids: Py<PyAny>,
    /// Their azimuths (rad).
    #[pyo3(get)]
    landmark_azimuths: Py<PyAny>,
    /// Their distances (m).
    #[pyo3(get)]
    landmark_distances: Py<PyAny>,
    /// The panorama (rows × columns × 3, uint8), or None when not sensed.
    #[pyo3(get)]
    panorama: Py<PyAny>,
    /// Per-column depth (m, inf when nothing in range), or None.
    #[pyo3(get)]
    depth: Py<PyAny>,
    /// Per-column entity id of the first hit (−1 for none), or None.
    #[pyo3(get)]
    hit: Py<PyAny>,
    /// Touching an obstacle.
    #[pyo3(get)]
    bump: bool,
    /// Indices of the zones the robot stands in.
    #[pyo3(get)]
    zones: Py<PyAny>,
    /// The true pose (x, y, heading) for brains that need "position", else None.
    #[pyo3(get)]
    position: Option<(f64, f64, f64)>,
    /// The camera's horizontal field of view (rad).
    #[pyo3(get)]
    camera_fov: f32,
    /// The ceiling camera's detection of the person (u, v px), None when missed or
    /// without a ceiling camera.
    #[pyo3(get)]
    ceiling_person: Option<(f32, f32)>,
    /// The ceiling camera's detection of the robot (u, v px), or None.
    #[pyo3(get)]
    ceiling_robot: Option<(f32, f32)>,
    /// The ceiling image's (width, height) px, None without a ceiling camera.
    #[pyo3(get)]
    ceiling_image_size: Option<(u32, u32)>,
}

impl Senses {
    /// Converts the brain crate's senses.
    pub fn from_rust(py: Python<'_>, s: &RustSenses) -> PyResult<Self> {
        let range = PyDict::new(py);
        let angles = PyDict::new(py);
        for r in &s.range {
            range.set_item(&r.name, PyArray1::from_slice(py, &r.values))?;
            angles.set_item(&r.name, PyArray1::from_slice(py, &r.angles))?;
        }
        let ids: Vec<i64> = s.landmarks.iter().map(|l| l.id as i64).collect();
        let az: Vec<f32> = s.landmarks.iter().map(|l| l.azimuth).collect();
        let dist: Vec<f32> = s.landmarks.iter().map(|l| l.distance).collect();
        let (panorama, depth, hit) = match &s.camera {
            Some(img) => {
                let a = Array3::from_shape_vec((img.rows, img.columns, 3), img.pixels.clone())
                    .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
                (
                    a.into_pyarray(py).into_any().unbind(),
                    PyArray1::from_slice(py, &img.depth).into_any().unbind(),
                    PyArray1::from_slice(py, &img.hit).into_any().unbind(),
                )
            }
            None => (py.None(), py.None(), py.None()),
        };
        let zones: Vec<i64> = s.zones.iter().map(|&z| z as i64).collect();
        Ok(Self {
            time: s.time,
            dt: s.dt,
            compass: s.compass,
            odometry: PyArray1::from_slice(py, &s.odometry).into_any().unbind(),
            odometry_pose: PyArray1::from_slice(py, &s.odometry_pose)
                .into_any()
                .unbind(),
            range: range.into_any().unbind(),
            range_angles: angles.into_any().unbind(),
            landmark_ids: PyArray1::from_vec(py, ids).into_any().unbind(),
            landmark_azimuths: PyArray1::from_vec(py, az).into_any().unbind(),
            landmark_distances: PyArray1::from_vec(py, dist).into_any().unbind(),
            panorama,
            depth,
            hit,
            bump: s.bump,
            zones: PyArray1::from_vec(py, zones).into_any().unbind(),
            position: s.position.map(|p| (p[0], p[1], p[2])),
            camera_fov: s.camera_fov,
            ceiling_person: s.ceiling.and_then(|c| c.person).map(|p| (p[0], p[1])),
            ceiling_robot: s.ceiling.and_then(|c| c.robot).map(|p| (p[0], p[1])),
            ceiling_image_size: s.ceiling.map(|c| (c.image_size[0], c.image_size[1])),
        })
    }
}

#[pymethods]
impl Senses {
    fn __repr__(&self, py: Python<'_>) -> String {
        let n = self.landmark_ids.bind(py).len().unwrap_or(0);
        format!(
            "Senses(time={:.3}, compass={:.3}, landmarks={n}, camera={}, bump={})",
            self.time,
            self.compass,
            !self.panorama.is_none(py),
            self.bump
        )
    }
}
