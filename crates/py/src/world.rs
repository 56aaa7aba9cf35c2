//! `World`: an arena in rapier2d with a robot, stepped and sensed from Python.

use std::sync::MutexGuard;

use animat_world::{metrics, SenseRequest, World as RustWorld, WorldOptions};
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::arena::{bad_text, text, Arena};
use crate::convert;
use crate::errors::{Error, Result};
use crate::senses::Senses;
use crate::shared::Shared;

/// An arena with a robot in it: rapier2d physics, the panoramic camera, range
/// sensors, compass, odometry and zones (and, when the arena has them, a walking person
/// and a ceiling camera).
///
/// Args:
///     arena: The arena; the robot starts at its `[robot] start`.
///     seed: Seeds the world's noise stream (the sensors' noise, the person's
///         way-points): the same seed gives the same bits. None means 0.
///     dt: The time step (s), in [0.001, 1]; default 0.05 (20 Hz).
///
/// Raises:
///     ParameterError: When `seed` is not an integer in [0, 2^64) or `dt` is out of
///         its range.
#[pyclass(frozen, module = "animat._animat")]
pub struct World {
    inner: Shared<RustWorld>,
}

impl World {
    /// Wraps a world made in Rust (the worlds of a vector env).
    pub(crate) fn wrap(world: RustWorld) -> Self {
        Self {
            inner: Shared::new(world, "world"),
        }
    }

    /// Locks the world; a brain calling back into the world it runs in gets an error.
    pub fn lock(&self) -> Result<MutexGuard<'_, RustWorld>> {
        self.inner.lock()
    }
}

/// Checks that each (name, value) is a finite number.
fn finite(values: &[(&str, f64)]) -> Result<()> {
    for (field, v) in values {
        if !v.is_finite() {
            return Err(Error::parameter(
                *field,
                format!("must be a finite number, got {v}"),
            ));
        }
    }
    Ok(())
}

/// The Python argument an obstacle's field comes from.
fn obstacle_argument(field: &str) -> String {
    match field.strip_prefix("obstacle") {
        Some("") => "start, end".into(),
        Some(rest) => {
            let rest = rest.trim_start_matches('.');
            if let Some(r) = rest.strip_prefix("from") {
                format!("start{r}")
            } else if let Some(r) = rest.strip_prefix("to") {
                format!("end{r}")
            } else {
                rest.to_string()
            }
        }
        None => field.to_string(),
    }
}

#[pymethods]
impl World {
    /// A world built from `arena`; `seed` seeds the sensor noise, `dt` is the time step (s).
    #[new]
    #[pyo3(signature = (arena, *, seed = None, dt = 0.05))]
    fn new(
        #[pyo3(from_py_with = crate::arena::arena_arg)] arena: &Arena,
        seed: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = crate::args::dt)] dt: f64,
    ) -> PyResult<Self> {
        let seed = seed
            .map(|s| crate::convert::seed(s, "seed"))
            .transpose()?
            .unwrap_or(0);
        let w =
            RustWorld::new(arena.config.clone(), WorldOptions { seed, dt }).map_err(Error::from)?;
        Ok(Self {
            inner: Shared::new(w, "world"),
        })
    }

    /// The arena this world was built from.
    #[getter]
    fn arena(&self) -> Result<Arena> {
        Ok(Arena {
            config: self.lock()?.config().clone(),
        })
    }

    /// The true pose: (x, y, heading) in metres and radians.
    #[getter]
    fn pose(&self) -> Result<(f64, f64, f64)> {
        let p = self.lock()?.pose();
        Ok((p[0], p[1], p[2]))
    }

    /// Odometry's pose estimate: (x, y, heading).
    #[getter]
    fn odometry_pose(&self) -> Result<(f64, f64, f64)> {
        let p = self.lock()?.odometry().pose;
        Ok((p[0], p[1], p[2]))
    }

    /// Simulated time (s).
    #[getter]
    fn time(&self) -> Result<f64> {
        Ok(self.lock()?.time())
    }

    /// Steps taken so far.
    #[getter]
    fn steps(&self) -> Result<u64> {
        Ok(self.lock()?.steps())
    }

    /// The time step (s).
    #[getter]
    fn dt(&self) -> Result<f64> {
        Ok(self.lock()?.options().dt)
    }

    /// The seed of the world's noise stream.
    #[getter]
    fn seed(&self) -> Result<u64> {
        Ok(self.lock()?.options().seed)
    }

    /// Relative azimuth (rad) of each camera column.
    #[getter]
    fn camera_azimuths<'py>(&self, py: Python<'py>) -> Result<Bound<'py, PyArray1<f32>>> {
        let w = self.lock()?;
        let cam = w.camera();
        let az: Vec<f32> = (0..cam.config().columns)
            .map(|j| cam.column_azimuth(j))
            .collect();
        Ok(PyArray1::from_vec(py, az))
    }

    /// Advances one step: forward speed (m/s) and turn rate (rad/s), clamped to the limits.
    fn step(
        &self,
        #[pyo3(from_py_with = crate::args::forward)] forward: f64,
        #[pyo3(from_py_with = crate::args::turn)] turn: f64,
    ) -> Result<()> {
        Ok(self.lock()?.step(forward, turn)?)
    }

    /// Moves the robot to (x, y, heading) and stops it; odometry restarts there.
    fn teleport(
        &self,
        #[pyo3(from_py_with = crate::args::x)] x: f64,
        #[pyo3(from_py_with = crate::args::y)] y: f64,
        #[pyo3(from_py_with = crate::args::heading)] heading: f64,
    ) -> Result<()> {
        Ok(self.lock()?.teleport(x, y, heading)?)
    }

    /// Whether the robot fits with its centre at (x, y) (forgiving the 5 mm a robot
    /// pushed against a wall may sink into it).
    fn is_free(
        &self,
        #[pyo3(from_py_with = crate::args::x)] x: f64,
        #[pyo3(from_py_with = crate::args::y)] y: f64,
    ) -> Result<bool> {
        finite(&[("x", x), ("y", y)])?;
        Ok(self.lock()?.is_free(x, y))
    }

    /// Senses the world now. Flags choose the dearer senses.
    #[pyo3(signature = (*, camera = true, landmarks = true, range = true))]
    fn sense(
        &self,
        py: Python<'_>,
        #[pyo3(from_py_with = crate::args::camera)] camera: bool,
        #[pyo3(from_py_with = crate::args::landmarks)] landmarks: bool,
        #[pyo3(from_py_with = crate::args::range)] range: bool,
    ) -> PyResult<Senses> {
        let mut w = self.lock()?;
        let p = w.sense(SenseRequest {
            camera,
            landmarks,
            range,
        });
        let mut s = animat_brain::Senses::default();
        animat_sim::to_senses(&p, w.options().dt, &mut s);
        s.camera_fov = w.camera().config().fov.to_radians() as f32;
        drop(w);
        Senses::from_rust(py, &s)
    }

    /// The camera image now (rows × columns × 3 uint8), without drawing noise.
    fn render<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pano = self.lock()?.render();
        let a = Array3::from_shape_vec((pano.rows, pano.columns, 3), pano.pixels)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        Ok(a.into_pyarray(py).into_any())
    }

    /// Shortest collision-free path length (m) from `a` to `b` for this robot; inf when
    /// they are not connected.
    #[pyo3(signature = (a, b, *, resolution = metrics::DEFAULT_RESOLUTION))]
    fn geodesic_distance(
        &self,
        a: &Bound<'_, PyAny>,
        b: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::resolution)] resolution: f64,
    ) -> Result<f64> {
        let (a, b) = (convert::floats(a, "a")?, convert::floats(b, "b")?);
        let w = self.lock()?;
        Ok(w.geodesic_distance(a, b, resolution)?
            .unwrap_or(f64::INFINITY))
    }

    /// Geodesic distance from every grid cell to `goal`: an (ny, nx) array (inf where
    /// unreachable or occupied); cell (i, j) is centred at ((j + ½)·res, (i + ½)·res).
    #[pyo3(signature = (goal, *, resolution = 0.1))]
    fn distance_field<'py>(
        &self,
        py: Python<'py>,
        goal: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::resolution)] resolution: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let goal = convert::floats(goal, "goal")?;
        let (grid, field) = self
            .lock()?
            .distance_field(goal, resolution)
            .map_err(Error::from)?;
        let a = Array2::from_shape_vec((grid.ny, grid.nx), field)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        Ok(a.into_pyarray(py).into_any())
    }

    /// The free space as an (ny, nx) bool array at `resolution` (same layout as `distance_field`).
    #[pyo3(signature = (*, resolution = 0.1))]
    fn free_space<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::args::resolution)] resolution: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let grid = self.lock()?.free_grid(resolution).map_err(Error::from)?;
        let a = Array2::from_shape_vec((grid.ny, grid.nx), grid.free)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        Ok(a.into_pyarray(py).into_any())
    }

    /// Fraction of the free space reachable from the path's start that the robot's body
    /// swept along `path` (an (N, 2+) array of positions).
    #[pyo3(signature = (path, *, resolution = 0.1))]
    fn coverage(
        &self,
        path: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::resolution)] resolution: f64,
    ) -> PyResult<f64> {
        let path = crate::convert::f64_2d(path, "path")?;
        let a = path.as_array();
        if a.ncols() < 2 {
            return Err(PyErr::from(Error::parameter(
                "path",
                format!("must have at least 2 columns (x, y), got {}", a.ncols()),
            )));
        }
        let pts: Vec<[f64; 2]> = a.rows().into_iter().map(|r| [r[0], r[1]]).collect();
        if pts.iter().any(|p| !p[0].is_finite() || !p[1].is_finite()) {
            return Err(PyErr::from(Error::parameter(
                "path",
                "holds a non-finite position",
            )));
        }
        let w = self.lock()?;
        let grid = w.free_grid(resolution).map_err(Error::from)?;
        Ok(metrics::coverage(&grid, &pts, w.config().robot.radius))
    }

    /// The visible entities: a list of dicts with `id`, `kind` and `label`; camera `hit`
    /// values and landmark ids refer to these ids.
    fn entities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let w = self.lock()?;
        let list = PyList::empty(py);
        for (id, e) in w.scene().entities.iter().enumerate() {
            let d = PyDict::new(py);
            d.set_item("id", id)?;
            d.set_item("kind", e.kind.name())?;
            d.set_item("label", &e.label)?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// The person's pose (x, y, direction of its last motion), or None without one.
    #[getter]
    fn person_pose(&self) -> Result<Option<(f64, f64, f64)>> {
        Ok(self.lock()?.person_pose().map(|p| (p[0], p[1], p[2])))
    }

    /// Whether the person moved in the last step.
    #[getter]
    fn person_moving(&self) -> Result<bool> {
        Ok(self.lock()?.person_moving())
    }

    /// Puts the person at (x, y), standing still.
    fn set_person_stand(
        &self,
        #[pyo3(from_py_with = crate::args::x)] x: f64,
        #[pyo3(from_py_with = crate::args::y)] y: f64,
    ) -> Result<()> {
        Ok(self.lock()?.set_person_stand(x, y)?)
    }

    /// Sends the person to (x, y) along a geodesic; it stands there once arrived.
    fn set_person_target(
        &self,
        #[pyo3(from_py_with = crate::args::x)] x: f64,
        #[pyo3(from_py_with = crate::args::y)] y: f64,
    ) -> Result<()> {
        Ok(self.lock()?.set_person_target(x, y)?)
    }

    /// Lets the person walk to random reachable way-points again.
    fn set_person_walking(&self) -> Result<()> {
        Ok(self
            .lock()?
            .set_person_mode(animat_world::PersonMode::Waypoints)?)
    }

    /// Adds an obstacle (a wall from `start` to `end`, centre line, m) now; returns its
    /// entity id (as in `entities()`). `blocks` is "all" (default) or "robot"; `color`
    /// defaults to "#c03030". An obstacle on the robot (or, blocking all, on the person)
    /// is refused.
    #[pyo3(signature = (start, end, *, thickness = 0.1, height = None, blocks = None,
        color = None))]
    fn add_obstacle(
        &self,
        start: &Bound<'_, PyAny>,
        end: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::thickness)] thickness: f64,
        #[pyo3(from_py_with = crate::args::height)] height: Option<f64>,
        blocks: Option<&Bound<'_, PyAny>>,
        color: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<usize> {
        let start: [f64; 2] = convert::floats(start, "start")?;
        let end: [f64; 2] = convert::floats(end, "end")?;
        let blocks = match blocks {
            Some(b) => text(b, "blocks", bad_text("blocks"))?,
            None => "all".to_string(),
        };
        let color = match color {
            Some(c) => text(c, "color", bad_text("color"))?,
            None => "#c03030".to_string(),
        };
        if !matches!(blocks.as_str(), "all" | "robot") {
            let message = format!("must be \"all\" or \"robot\", got {blocks:?}");
            return Err(Error::parameter("blocks", message).into());
        }
        finite(&[
            ("start[0]", start[0]),
            ("start[1]", start[1]),
            ("end[0]", end[0]),
            ("end[1]", end[1]),
            ("thickness", thickness),
        ])?;
        if let Some(h) = height {
            finite(&[("height", h)])?;
        }
        let mut spec = serde_json::json!({
            "from": start,
            "to": end,
            "thickness": thickness,
            "blocks": blocks,
            "color": color,
        });
        if let Some(h) = height {
            spec["height"] = serde_json::json!(h);
        }
        let wall: animat_world::WallConfig =
            serde_json::from_value(spec).map_err(|e| Error::parameter("color", e.to_string()))?;
        let id = self.lock()?.add_obstacle(wall).map_err(|e| {
            let mut e = Error::from(e);
            e.field = obstacle_argument(&e.field);
            e
        })?;
        Ok(id)
    }

    /// The ceiling camera's noise-free image point (u, v px) of the floor point (x, y),
    /// or None when the arena has no ceiling camera (for evaluation, not for brains).
    fn ceiling_project(
        &self,
        #[pyo3(from_py_with = crate::args::x)] x: f64,
        #[pyo3(from_py_with = crate::args::y)] y: f64,
    ) -> Result<Option<(f64, f64)>> {
        finite(&[("x", x), ("y", y)])?;
        Ok(self.lock()?.ceiling_camera().map(|c| {
            let p = c.project([x, y]);
            (p[0], p[1])
        }))
    }

    /// The ceiling image's (width, height) in pixels, or None without a ceiling camera.
    #[getter]
    fn ceiling_image_size(&self) -> Result<Option<(u32, u32)>> {
        Ok(self
            .lock()?
            .ceiling_camera()
            .map(|c| (c.config().image_size[0], c.config().image_size[1])))
    }

    fn __repr__(&self) -> String {
        match self.inner.peek() {
            Some(w) => {
                let p = w.pose();
                format!(
                    "World(arena={:?}, steps={}, pose=({:.3}, {:.3}, {:.3}))",
                    w.config().arena.name,
                    w.steps(),
                    p[0],
                    p[1],
                    p[2]
                )
            }
            None => "World(<running>)".into(),
        }
    }
}

/// Senses `world` now with the landmarks, the range fans and the true pose (and the
/// panorama when `camera`), for the brains' teaching and probing methods
/// (`learn_goal_place`, `recognise`, …).
pub(crate) fn landmark_senses(world: &World, camera: bool) -> Result<animat_brain::Senses> {
    let mut w = world.lock()?;
    let p = w.sense(SenseRequest {
        camera,
        landmarks: true,
        range: true,
    });
    let mut s = animat_brain::Senses::default();
    animat_sim::to_senses(&p, w.options().dt, &mut s);
    s.position = Some(w.pose());
    s.camera_fov = w.camera().config().fov.to_radians() as f32;
    Ok(s)
}

/// The argument `world` (`#[pyo3(from_py_with = world::world_arg)]`): anything but a
/// `World` is a `ParameterError` naming it.
pub fn world_arg<'a>(obj: &'a Bound<'_, PyAny>) -> PyResult<&'a World> {
    crate::args::object(obj, "world")
}

/// The argument `worlds`: a list of `World`s.
pub fn worlds_arg<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Vec<Bound<'py, World>>> {
    crate::args::list(obj, "worlds", "animat Worlds")
}
