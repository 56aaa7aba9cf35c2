//! `simulate` and `run_batch`: N steps in Rust with the GIL released.

use animat_brain::Brain;
use animat_cells::Population;
use animat_sim::{run_batch as rust_batch, run_with_cells, Job, RunOptions, Trace as RustTrace};
use pyo3::prelude::*;

use std::sync::MutexGuard;

use crate::errors::{Error, Result};
use crate::native::{brain_arg, lock_native, BrainArg};
use crate::trace::Trace;
use crate::world::World;

/// A step count: an integer (not a bool) that fits a `usize`.
fn steps_arg(steps: &Bound<'_, PyAny>) -> Result<usize> {
    (!steps.is_instance_of::<pyo3::types::PyBool>())
        .then(|| steps.extract::<i128>().ok())
        .flatten()
        .and_then(|v| usize::try_from(v).ok())
        .ok_or_else(|| {
            Error::parameter(
                "steps",
                format!(
                    "must be a non-negative integer, got {}",
                    steps.repr().map(|r| r.to_string()).unwrap_or_default()
                ),
            )
        })
}

fn options(record_every: i64, camera_every: i64, record_range: bool) -> Result<RunOptions> {
    let stride = |field: &str, v: i64| {
        usize::try_from(v).map_err(|_| {
            Error::parameter(
                field,
                format!("must be 0 (never) or a positive step count, got {v}"),
            )
        })
    };
    Ok(RunOptions {
        record_every: stride("record_every", record_every)?,
        camera_every: stride("camera_every", camera_every)?,
        record_range,
        stop_at: None,
    })
}

fn stop_at_arg(stop_at: Option<Bound<'_, PyAny>>) -> Result<Option<[f64; 3]>> {
    let stop_at = stop_at
        .filter(|s| !s.is_none())
        .map(|s| crate::convert::floats::<3>(&s, "stop_at"))
        .transpose()?;
    match stop_at {
        None => Ok(None),
        Some([x, y, r]) if x.is_finite() && y.is_finite() && r.is_finite() && r > 0.0 => {
            Ok(Some([x, y, r]))
        }
        Some(v) => Err(Error::parameter(
            "stop_at",
            format!("must be (x, y, radius) with a positive radius, got {v:?}"),
        )),
    }
}

/// The populations of the `cells` argument, locked for the run.
fn lock_cells<'a>(
    cells: &'a [Bound<'_, PyAny>],
    world: &animat_world::World,
) -> Result<Vec<MutexGuard<'a, Box<dyn Population>>>> {
    let mut guards = Vec::with_capacity(cells.len());
    for (i, c) in cells.iter().enumerate() {
        if let Some(j) = cells[..i].iter().position(|d| d.is(c)) {
            return Err(Error::parameter(
                format!("cells[{i}]"),
                format!("is cells[{j}] again: give each population once"),
            ));
        }
        let shared = crate::cells::cells_of(c).ok_or_else(|| {
            Error::parameter(
                format!("cells[{i}]"),
                "must be a cell population (PlaceCells, GridCells, BoundaryVectorCells, \
                 HeadDirectionCells, ObjectVectorCells)",
            )
        })?;
        shared.check_world(world, &format!("cells[{i}]"))?;
        guards.push(shared.cells.lock()?);
    }
    Ok(guards)
}

/// Runs `brain` in `world` for `steps` steps and returns the `Trace`. Calls
/// `progress(done)` between chunks of `chunk` steps when given. The rates of the
/// populations in `cells` are recorded in every row as channel `cells.<name>`.
#[pyfunction]
#[pyo3(signature = (world, brain, steps, *, record_every = 1, camera_every = 0, record_range = true, stop_at = None, progress = None, chunk = 2000, cells = Vec::new()))]
#[allow(clippy::too_many_arguments)]
pub fn simulate(
    py: Python<'_>,
    #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
    brain: &Bound<'_, PyAny>,
    steps: &Bound<'_, PyAny>,
    #[pyo3(from_py_with = crate::args::record_every)] record_every: i64,
    #[pyo3(from_py_with = crate::args::camera_every)] camera_every: i64,
    #[pyo3(from_py_with = crate::args::record_range)] record_range: bool,
    stop_at: Option<Bound<'_, PyAny>>,
    progress: Option<Bound<'_, PyAny>>,
    #[pyo3(from_py_with = crate::args::chunk)] chunk: i64,
    #[pyo3(from_py_with = crate::args::cells)] cells: Vec<Bound<'_, PyAny>>,
) -> PyResult<Trace> {
    let steps = steps_arg(steps)?;
    let mut opts = options(record_every, camera_every, record_range)?;
    opts.stop_at = stop_at_arg(stop_at)?;
    let chunk = usize::try_from(chunk)
        .ok()
        .filter(|&c| c > 0)
        .ok_or_else(|| Error::parameter("chunk", "must be a positive step count"))?;
    let arg = brain_arg(brain)?;
    let mut w = world.lock()?;
    let mut cell_guards = lock_cells(&cells, &w)?;
    let mut pops: Vec<&mut dyn Population> = cell_guards
        .iter_mut()
        .map(|g| &mut ***g as &mut dyn Population)
        .collect();
    // The whole run's trace, not each chunk's, must fit.
    animat_sim::memory::check_budget(&w, steps, &opts).map_err(Error::from)?;
    let mut trace = RustTrace {
        dt: w.options().dt,
        ..RustTrace::default()
    };
    if !pops.is_empty() {
        // Room for the whole run's rates at once: chunks then never regrow them.
        let attached = animat_sim::cells::Attached::new(&mut pops, &w).map_err(Error::from)?;
        attached
            .reserve(&mut trace, w.steps(), steps, &opts)
            .map_err(Error::from)?;
    }
    let mut done = 0;
    let mut py_brain = match arg {
        BrainArg::Python(b) => Some(b),
        BrainArg::Native => None,
    };
    let native = match &py_brain {
        None => Some(lock_native(brain)?),
        Some(_) => None,
    };
    let mut native = native;
    while done < steps || (steps == 0 && trace.brain.is_empty()) {
        let n = chunk.min(steps - done);
        let b: &mut dyn Brain = match (&mut py_brain, &mut native) {
            (Some(p), _) => p,
            (None, Some(g)) => g.brain(),
            (None, None) => unreachable!("one brain kind is always set"),
        };
        trace.brain = b.name().to_string();
        let wr: &mut animat_world::World = &mut w;
        let result = py.detach(|| {
            crate::shared::guarded("simulation", || {
                run_with_cells(wr, b, n, &opts, &mut trace, &mut pops).map_err(Error::from)
            })
        });
        let ran = match result {
            Ok(ran) => ran,
            Err(e) => {
                if let Some(err) = py_brain.as_mut().and_then(|p| p.error.take()) {
                    return Err(err);
                }
                return Err(e.into());
            }
        };
        done += n;
        if let Some(cb) = &progress {
            cb.call1((done,))?;
        }
        if steps == 0 || ran < n {
            break;
        }
    }
    Ok(Trace { inner: trace })
}

/// Runs independent simulations in parallel with the GIL released: `worlds[i]` with
/// `brains[i]` for `steps` steps, on at most `threads` threads (0: all cores; never more
/// than there are worlds or cores). Native brains only.
#[pyfunction]
#[pyo3(signature = (worlds, brains, steps, *, threads = 0, record_every = 1, camera_every = 0, record_range = true))]
#[allow(clippy::too_many_arguments)]
pub fn run_batch(
    py: Python<'_>,
    #[pyo3(from_py_with = crate::world::worlds_arg)] worlds: Vec<Bound<'_, World>>,
    #[pyo3(from_py_with = crate::args::brains)] brains: Vec<Bound<'_, PyAny>>,
    steps: &Bound<'_, PyAny>,
    #[pyo3(from_py_with = crate::args::threads)] threads: i64,
    #[pyo3(from_py_with = crate::args::record_every)] record_every: i64,
    #[pyo3(from_py_with = crate::args::camera_every)] camera_every: i64,
    #[pyo3(from_py_with = crate::args::record_range)] record_range: bool,
) -> PyResult<Vec<Trace>> {
    let steps = steps_arg(steps)?;
    let opts = options(record_every, camera_every, record_range)?;
    let threads = usize::try_from(threads).map_err(|_| {
        Error::parameter(
            "threads",
            format!("must be 0 (all cores) or a positive count, got {threads}"),
        )
    })?;
    if worlds.len() != brains.len() {
        return Err(Error::parameter(
            "brains",
            format!("{} worlds but {} brains", worlds.len(), brains.len()),
        )
        .into());
    }
    for (i, b) in brains.iter().enumerate() {
        if !crate::native::is_native(b) {
            return Err(Error::parameter(
                format!("brains[{i}]"),
                format!(
                    "run_batch needs native brains, got a {}; run a Python brain with \
                     simulate()",
                    b.get_type().name()?
                ),
            )
            .into());
        }
        if let Some(j) = brains[..i].iter().position(|c| c.is(b)) {
            let message = format!("is brains[{j}] again: give each run its own brain");
            return Err(Error::parameter(format!("brains[{i}]"), message).into());
        }
    }
    for (i, w) in worlds.iter().enumerate() {
        if let Some(j) = worlds[..i].iter().position(|v| v.is(w)) {
            let message = format!("is worlds[{j}] again: give each run its own world");
            return Err(Error::parameter(format!("worlds[{i}]"), message).into());
        }
    }
    let mut wguards = Vec::with_capacity(worlds.len());
    for w in &worlds {
        wguards.push(w.get().lock()?);
    }
    let need: u64 = wguards
        .iter()
        .map(|w| animat_sim::memory::trace_bytes(w, steps, &opts))
        .fold(0, u64::saturating_add);
    if need > animat_sim::memory::physical_memory().unwrap_or(u64::MAX) {
        // One job's check names the sizes; the batch's sum is what must fit.
        let all = wguards.len() as u64;
        return Err(Error::parameter(
            "steps",
            format!(
                "recording {steps} steps in each of {all} worlds needs about {:.1} GiB, more \
                 than this machine has; record fewer rows (record_every) or run in chunks",
                need as f64 / (1u64 << 30) as f64
            ),
        )
        .into());
    }
    let mut bguards = Vec::with_capacity(brains.len());
    for b in &brains {
        bguards.push(lock_native(b)?);
    }
    // The same object twice would be locked twice above and fail there, so jobs are disjoint.
    let jobs: Vec<Job<'_>> = wguards
        .iter_mut()
        .zip(bguards.iter_mut())
        .map(|(w, b)| Job {
            world: w,
            brain: b.brain(),
            steps,
        })
        .collect();
    let results = py.detach(|| rust_batch(jobs, &opts, threads));
    results
        .into_iter()
        .map(|r| {
            r.map(|t| Trace { inner: t })
                .map_err(|e| Error::from(e).into())
        })
        .collect()
}
