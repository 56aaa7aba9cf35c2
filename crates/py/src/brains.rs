//! Brains for Python: the native controllers, and any Python object with a `step` method.

use std::sync::Mutex;

use animat_brain::{
    Brain, BrainError, Commands as RustCommands, Motor, Needs, RandomWalk as RustRandomWalk,
};
use animat_brain::{RandomWalkParams, Senses as RustSenses};
use pyo3::prelude::*;

use crate::errors::{Error, Result};
use crate::senses::Senses;

/// A native brain's state, locked while it runs.
pub type Native = Mutex<Box<dyn Brain>>;

fn param(field: &str, v: f64, ok: bool, what: &str) -> Result<f64> {
    if v.is_finite() && ok {
        Ok(v)
    } else {
        Err(Error::parameter(field, format!("must be {what}, got {v}")))
    }
}

/// Smooth random turning with wall avoidance from the range sensors.
#[pyclass(frozen, module = "animat._animat")]
pub struct RandomWalk {
    pub(crate) inner: Native,
    params: RandomWalkParams,
    seed: u64,
}

#[pymethods]
impl RandomWalk {
    /// `speed` (m/s); the random turn rate's `turn_sigma` (rad/s) and `turn_tau` (s);
    /// avoidance below `avoid_distance` (m) at up to `avoid_turn` (rad/s); its own `seed`.
    #[new]
    #[pyo3(signature = (*, speed = 0.2, turn_sigma = 1.0, turn_tau = 1.0, avoid_distance = 0.3, avoid_turn = 3.0, seed = None))]
    fn new(
        speed: f64,
        turn_sigma: f64,
        turn_tau: f64,
        avoid_distance: f64,
        avoid_turn: f64,
        seed: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let seed = seed
            .map(|s| crate::convert::seed(s, "seed"))
            .transpose()?
            .unwrap_or(0);
        let params = RandomWalkParams {
            speed: param("speed", speed, speed >= 0.0, "a non-negative speed (m/s)")?,
            turn_sigma: param(
                "turn_sigma",
                turn_sigma,
                turn_sigma >= 0.0,
                "non-negative (rad/s)",
            )?,
            turn_tau: param("turn_tau", turn_tau, turn_tau > 0.0, "a positive time (s)")?,
            avoid_distance: param(
                "avoid_distance",
                avoid_distance,
                avoid_distance > 0.0,
                "a positive distance (m)",
            )?,
            avoid_turn: param(
                "avoid_turn",
                avoid_turn,
                avoid_turn >= 0.0,
                "non-negative (rad/s)",
            )?,
        };
        Ok(Self {
            inner: Mutex::new(Box::new(RustRandomWalk::new(params, seed))),
            params,
            seed,
        })
    }

    /// Its parameters, as a dict.
    #[getter]
    fn params(&self) -> std::collections::BTreeMap<&'static str, f64> {
        let p = self.params;
        [
            ("speed", p.speed),
            ("turn_sigma", p.turn_sigma),
            ("turn_tau", p.turn_tau),
            ("avoid_distance", p.avoid_distance),
            ("avoid_turn", p.avoid_turn),
        ]
        .into_iter()
        .collect()
    }

    /// Its seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.seed
    }

    /// Restarts its random stream.
    fn reset(&self) -> Result<()> {
        lock(&self.inner)?.reset();
        Ok(())
    }

    fn __repr__(&self) -> String {
        let p = self.params;
        format!(
            "RandomWalk(speed={}, turn_sigma={}, turn_tau={}, seed={})",
            p.speed, p.turn_sigma, p.turn_tau, self.seed
        )
    }
}

/// Replays a sequence of (forward, turn) commands, one per step.
#[pyclass(frozen, module = "animat._animat")]
pub struct Commands {
    pub(crate) inner: Native,
    len: usize,
}

#[pymethods]
impl Commands {
    /// `commands`: an (N, 2) array of forward speed (m/s) and turn rate (rad/s). After the
    /// last one the robot stands still, or starts over if `repeat`.
    #[new]
    #[pyo3(signature = (commands, *, repeat = false))]
    fn new(commands: &Bound<'_, PyAny>, repeat: bool) -> PyResult<Self> {
        let commands = crate::convert::f64_2d(commands, "commands")?;
        let a = commands.as_array();
        if a.ncols() != 2 {
            return Err(PyErr::from(Error::parameter(
                "commands",
                format!("must have shape (N, 2), got (N, {})", a.ncols()),
            )));
        }
        let mut seq = Vec::with_capacity(a.nrows());
        for (i, r) in a.rows().into_iter().enumerate() {
            if !r[0].is_finite() || !r[1].is_finite() {
                return Err(PyErr::from(Error::parameter(
                    format!("commands[{i}]"),
                    "holds a non-finite value",
                )));
            }
            seq.push(Motor {
                forward: r[0],
                turn: r[1],
            });
        }
        let len = seq.len();
        Ok(Self {
            inner: Mutex::new(Box::new(RustCommands::new(seq, repeat))),
            len,
        })
    }

    fn __len__(&self) -> usize {
        self.len
    }

    /// Rewinds to the first command.
    fn reset(&self) -> Result<()> {
        lock(&self.inner)?.reset();
        Ok(())
    }
}

impl RandomWalk {
    /// Locks the brain, refusing re-entrant use.
    pub fn lock(&self) -> Result<std::sync::MutexGuard<'_, Box<dyn Brain>>> {
        lock(&self.inner)
    }
}

impl Commands {
    /// Locks the brain, refusing re-entrant use.
    pub fn lock(&self) -> Result<std::sync::MutexGuard<'_, Box<dyn Brain>>> {
        lock(&self.inner)
    }
}

/// Locks a native brain, refusing re-entrant use.
pub fn lock(m: &Native) -> Result<std::sync::MutexGuard<'_, Box<dyn Brain>>> {
    m.try_lock()
        .map_err(|_| Error::parameter("brain", "this brain is busy in another simulation"))
}

/// A Python object with `step(senses) -> (forward, turn)`: the slow path for users' own
/// controllers. Optional: `needs` (a collection of "camera", "landmarks", "range"),
/// `reset()`, and `name`.
pub struct PyBrain {
    obj: Py<PyAny>,
    name: String,
    needs: Needs,
    /// The Python exception that stopped the run, re-raised by `simulate`.
    pub error: Option<PyErr>,
}

impl PyBrain {
    /// Wraps `obj`, checking that it has a callable `step`.
    pub fn new(obj: &Bound<'_, PyAny>) -> PyResult<Self> {
        let has_step = obj.hasattr("step")? && obj.getattr("step")?.is_callable();
        if !has_step {
            let t = obj.get_type().name()?.to_string();
            return Err(Error::parameter(
                "brain",
                format!("a {t} is not a brain: it needs a step(senses) -> (forward, turn) method"),
            )
            .into());
        }
        let name = match obj.getattr("name") {
            Ok(n) => n.extract::<String>().unwrap_or_else(|_| "python".into()),
            Err(_) => obj.get_type().name()?.to_string(),
        };
        let mut needs = Needs {
            camera: false,
            landmarks: true,
            range: true,
            position: false,
        };
        if obj.hasattr("needs")? {
            let mut n = Needs::default();
            for item in obj.getattr("needs")?.try_iter()? {
                match item?.extract::<String>()?.as_str() {
                    "camera" => n.camera = true,
                    "landmarks" => n.landmarks = true,
                    "range" => n.range = true,
                    "position" => n.position = true,
                    other => {
                        return Err(Error::parameter(
                            "brain.needs",
                            format!(
                                "unknown sense {other:?}; use camera, landmarks, range or position"
                            ),
                        )
                        .into())
                    }
                }
            }
            needs = n;
        }
        Ok(Self {
            obj: obj.clone().unbind(),
            name,
            needs,
            error: None,
        })
    }
}

impl Brain for PyBrain {
    fn name(&self) -> &str {
        &self.name
    }

    fn needs(&self) -> Needs {
        self.needs
    }

    fn step(&mut self, senses: &RustSenses) -> std::result::Result<Motor, BrainError> {
        Python::attach(|py| {
            let out = Senses::from_rust(py, senses)
                .and_then(|s| self.obj.bind(py).call_method1("step", (s,)))
                .and_then(|r| {
                    r.extract::<(f64, f64)>().map_err(|_| {
                        Error::brain(format!(
                            "{}.step() must return (forward, turn) as two numbers, got {r}",
                            self.name
                        ))
                        .into()
                    })
                });
            match out {
                Ok((forward, turn)) => Ok(Motor { forward, turn }),
                Err(e) => {
                    let msg = e.to_string();
                    self.error = Some(e);
                    Err(BrainError(msg))
                }
            }
        })
    }

    fn reset(&mut self) {
        Python::attach(|py| {
            let o = self.obj.bind(py);
            if o.hasattr("reset").unwrap_or(false) {
                if let Err(e) = o.call_method0("reset") {
                    self.error = Some(e);
                }
            }
        })
    }
}
