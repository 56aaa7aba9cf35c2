//! Rate maps of a brain's place-like units (`Brain::place_units`): the robot is put at
//! every point of the reachable free space in turn, senses what the brain reads there,
//! and the brain's units answer without learning. One interface for every brain that
//! has such units, in place of hand-written teleport loops.

use animat_brain::{Brain, Senses};
use animat_cells::{MapGrid, RateMap, Surroundings};
use animat_world::{Percept, SenseRequest, World as RustWorld};
use pyo3::prelude::*;

use crate::errors::{Error, Result};
use crate::world::World;

/// The map of `brain`'s place-like units over `w`; the robot is back where it stood
/// afterwards (its odometry restarts there, as after `teleport`).
fn brain_map(
    w: &mut RustWorld,
    brain: &mut dyn Brain,
    resolution: f64,
    heading: f64,
) -> Result<RateMap> {
    animat_cells::rate_map::check_heading(heading)?;
    let surroundings = Surroundings::of(w)?;
    let pose = w.pose();
    let grid = MapGrid::new(
        &surroundings.shapes,
        surroundings.free(),
        [pose[0], pose[1]],
        resolution,
    )?;
    let needs = brain.place_needs();
    let request = SenseRequest {
        camera: needs.camera,
        landmarks: needs.landmarks,
        range: needs.range,
    };
    let dt = w.options().dt;
    let (mut percept, mut senses) = (Percept::default(), Senses::default());
    let mut rows: Vec<(usize, Vec<f32>)> = Vec::new();
    let mut visit = |w: &mut RustWorld| -> Result<()> {
        for c in (0..grid.nx * grid.ny).filter(|&c| grid.inside[c]) {
            let p = grid.centre(c);
            // A point of the free space the robot's body does not quite fit stays NaN.
            if w.teleport(p[0], p[1], heading).is_err() {
                continue;
            }
            w.sense_into(request, &mut percept);
            animat_sim::to_senses(&percept, dt, &mut senses);
            senses.position = Some(w.pose());
            senses.camera_fov = w.camera().config().fov.to_radians() as f32;
            senses.body_radius = w.config().robot.radius as f32;
            let units = brain.place_units(&senses).ok_or_else(|| {
                Error::parameter(
                    "brain",
                    format!(
                        "the {:?} brain has no place-like units to map",
                        brain.name()
                    ),
                )
            })?;
            rows.push((c, units));
        }
        Ok(())
    };
    let result = visit(w);
    w.teleport(pose[0], pose[1], pose[2])?;
    result?;
    // A brain that recruits cells has more units at later points: NaN before they exist.
    let units = rows.iter().map(|(_, u)| u.len()).max().unwrap_or(0);
    let mut data = vec![f32::NAN; grid.nx * grid.ny * units];
    for (c, u) in rows {
        data[c * units..c * units + u.len()].copy_from_slice(&u);
    }
    Ok(RateMap {
        resolution,
        nx: grid.nx,
        ny: grid.ny,
        units,
        heading,
        data,
    })
}

/// Activities of `brain`'s place-like units (the place cells of TransitionBrain, PerAcBrain,
/// MapBrain; FollowPersonBrain's GNG neurons seeing the robot through the ceiling camera;
/// HippocampusBrain's CA1 for the view there)
/// over the free space the robot of `world` can reach: an array (units, rows,
/// columns) laid out as `rate_map`'s, NaN off the free space. Computed in Rust with the
/// GIL released, point by point (the robot senses at each); without learning. The robot
/// is back at its pose afterwards (by `teleport`: to float32 precision), its odometry
/// restarted there.
#[pyfunction]
#[pyo3(signature = (world, brain, resolution = 0.05, *, heading = 0.0))]
pub fn brain_rate_map<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = crate::world::world_arg)] world: &World,
    brain: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::args::resolution)] resolution: f64,
    #[pyo3(from_py_with = crate::args::heading)] heading: f64,
) -> PyResult<Bound<'py, PyAny>> {
    if !crate::native::is_native(brain) {
        return Err(Error::parameter(
            "brain",
            "must be a native brain with place-like units (TransitionBrain, PerAcBrain, \
             MapBrain, FollowPersonBrain, HippocampusBrain)",
        )
        .into());
    }
    let mut guard = crate::native::lock_native(brain)?;
    let mut w = world.lock()?;
    let b = guard.brain();
    let wr: &mut RustWorld = &mut w;
    let map =
        py.detach(|| crate::shared::guarded("brain", || brain_map(wr, b, resolution, heading)))?;
    crate::cells::map_array(py, map)
}
