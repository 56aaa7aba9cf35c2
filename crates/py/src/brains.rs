//! Brains for Python: the native controllers, and any Python object with a `step` method.

use animat_brain::{
    Brain, BrainError, Commands as RustCommands, Motor, Needs, RandomWalk as RustRandomWalk,
};
use animat_brain::{RandomWalkParams, Senses as RustSenses};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyByteArray, PyBytes, PyDict, PyFrozenSet, PySet, PyString, PyTuple};

use crate::errors::{Error, Result};
use crate::senses::Senses;
use crate::shared::Shared;

/// A native brain's state, locked while it runs.
pub type Native = Shared<Box<dyn Brain>>;

/// A smooth random walk that avoids walls: the turn rate follows an
/// Ornstein–Uhlenbeck process, and range rays closer than `avoid.distance` turn it away
/// and slow it down.
///
/// Args:
///     seed: Its own random stream's seed; None means 0.
///     speed: Forward speed (m/s); default 0.2.
///     turn_sigma: The random turn rate's standard deviation (rad/s); default 1.0.
///     turn_tau: Its correlation time (s); default 1.0.
///     avoid: The obstacle behaviour shared with the papers' brains, a dict:
///         `distance` (m, 0.3), `turn` (rad/s, 3.0), `clear`, and the stall escape's
///         `escape` (True), `stall_window` (s, 3), `stall_distance` (m, 0.08),
///         `back_speed`, `back_time`, `escape_turn`, `turn_time`.
///
/// Raises:
///     ParameterError: On an unknown keyword or a value out of its range, naming it.
#[pyclass(frozen, module = "animat._animat")]
pub struct RandomWalk {
    pub(crate) inner: Native,
    params: RandomWalkParams,
    seed: u64,
}

#[pymethods]
impl RandomWalk {
    /// Keywords: `speed` (m/s, default 0.2); the random turn rate's `turn_sigma` (rad/s,
    /// 1.0) and correlation time `turn_tau` (s, 1.0); `avoid`, the shared obstacle
    /// behaviour (a dict: `distance` 0.3 m, `turn` 3.0 rad/s, `clear`, and the stall
    /// escape's `escape` True, `stall_window` 3 s, `stall_distance` 0.08 m, `back_speed`,
    /// `back_time`, `escape_turn`, `turn_time`); its own `seed` (default 0).
    #[new]
    #[pyo3(signature = (*, seed = None, **params))]
    fn new(seed: Option<&Bound<'_, PyAny>>, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let seed = seed
            .map(|s| crate::convert::seed(s, "seed"))
            .transpose()?
            .unwrap_or(0);
        let params = crate::params::from_kwargs(&RandomWalkParams::default(), params)?;
        Ok(Self {
            inner: Shared::new(Box::new(RustRandomWalk::new(params, seed)), "brain"),
            params,
            seed,
        })
    }

    /// Its parameters, as a dict.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::params::to_python(py, &self.params)
    }

    /// Its seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.seed
    }

    /// Restarts its random stream.
    fn reset(&self) -> Result<()> {
        self.inner.with(|b| {
            b.reset();
            Ok(())
        })
    }

    fn __repr__(&self) -> String {
        let p = self.params;
        format!(
            "RandomWalk(speed={}, turn_sigma={}, turn_tau={}, seed={})",
            p.speed, p.turn_sigma, p.turn_tau, self.seed
        )
    }
}

/// Replays a sequence of commands, one per step.
///
/// Args:
///     commands: An (N, 2) array of forward speed (m/s) and turn rate (rad/s).
///     repeat: Start over after the last command; by default the robot stands still
///         after it.
///
/// Raises:
///     ParameterError: When `commands` is not an (N, 2) array of finite numbers.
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
    fn new(
        commands: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::repeat)] repeat: bool,
    ) -> PyResult<Self> {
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
            inner: Shared::new(Box::new(RustCommands::new(seq, repeat)), "brain"),
            len,
        })
    }

    fn __len__(&self) -> usize {
        self.len
    }

    /// Rewinds to the first command.
    fn reset(&self) -> Result<()> {
        self.inner.with(|b| {
            b.reset();
            Ok(())
        })
    }
}

impl RandomWalk {
    /// Locks the brain, refusing re-entrant use.
    pub fn lock(&self) -> Result<std::sync::MutexGuard<'_, Box<dyn Brain>>> {
        self.inner.lock()
    }
}

impl Commands {
    /// Locks the brain, refusing re-entrant use.
    pub fn lock(&self) -> Result<std::sync::MutexGuard<'_, Box<dyn Brain>>> {
        self.inner.lock()
    }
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
            needs = needs_of(&obj.getattr("needs")?)?;
        }
        Ok(Self {
            obj: obj.clone().unbind(),
            name,
            needs,
            error: None,
        })
    }
}

/// A Python brain's `needs`: one sense name, or a collection of them.
fn needs_of(obj: &Bound<'_, PyAny>) -> PyResult<Needs> {
    let names: Vec<String> = if let Ok(s) = obj.cast::<PyString>() {
        vec![s.to_str()?.to_string()]
    } else {
        let items = obj.try_iter().map_err(|_| {
            Error::parameter(
                "brain.needs",
                "must be a sense name or a collection of them (camera, landmarks, range, position)",
            )
        })?;
        let mut v = Vec::new();
        for (k, item) in items.enumerate() {
            let item = item?;
            v.push(item.extract::<String>().map_err(|_| {
                Error::parameter(
                    format!("brain.needs[{k}]"),
                    format!("must be a sense name, got {item}"),
                )
            })?);
        }
        v
    };
    let mut n = Needs::default();
    for name in names {
        match name.as_str() {
            "camera" => n.camera = true,
            "landmarks" => n.landmarks = true,
            "range" => n.range = true,
            "position" => n.position = true,
            other => {
                return Err(Error::parameter(
                    "brain.needs",
                    format!("unknown sense {other:?}; use camera, landmarks, range or position"),
                )
                .into())
            }
        }
    }
    Ok(n)
}

/// A command returned by a Python brain: any sequence of two numbers (a tuple, a list, a
/// numpy array).
fn command(r: &Bound<'_, PyAny>, name: &str) -> PyResult<(f64, f64)> {
    let (forward, turn) = pair(r, name)?;
    if !(forward.is_finite() && turn.is_finite()) {
        return Err(Error::brain(format!(
            "{name}.step() must return finite numbers (forward, turn), got ({forward}, {turn})"
        ))
        .into());
    }
    Ok((forward, turn))
}

/// The two numbers of a brain's command, in order.
fn pair(r: &Bound<'_, PyAny>, name: &str) -> PyResult<(f64, f64)> {
    let bad = || -> PyErr {
        Error::brain(format!(
            "{name}.step() must return (forward, turn), two numbers, got {}",
            r.repr().map(|s| s.to_string()).unwrap_or_default()
        ))
        .into()
    };
    // A number, not a bool (True is 1 to Python, and a mistake as a command).
    let number = |x: &Bound<'_, PyAny>| {
        (!x.is_instance_of::<PyBool>())
            .then(|| x.extract::<f64>().ok())
            .flatten()
            .ok_or_else(bad)
    };
    if let Ok(t) = r.cast::<PyTuple>() {
        if t.len() == 2 {
            return Ok((number(&t.get_item(0)?)?, number(&t.get_item(1)?)?));
        }
    }
    // Text and unordered collections are no (forward, turn), whatever their length.
    let unordered = r.is_instance_of::<PySet>()
        || r.is_instance_of::<PyFrozenSet>()
        || r.is_instance_of::<PyDict>();
    let text = r.is_instance_of::<PyString>()
        || r.is_instance_of::<PyBytes>()
        || r.is_instance_of::<PyByteArray>();
    if unordered || text {
        return Err(bad());
    }
    let items: Vec<Bound<'_, PyAny>> = r
        .try_iter()
        .map_err(|_| bad())?
        .take(3)
        .collect::<PyResult<_>>()
        .map_err(|_| bad())?;
    match items.as_slice() {
        [a, b] => Ok((number(a)?, number(b)?)),
        _ => Err(bad()),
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
                .and_then(|r| command(&r, &self.name));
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
