//! The closed loop: sense, decide, act, N steps without returning to Python.

use animat_brain::{ArenaInfo, Brain, Ceiling, Exports, Image, Landmark, Range, Senses};
use animat_world::{Percept, SenseRequest, World};

use animat_cells::Population;

use crate::cells::Attached;
use crate::memory::{check_budget, GROW_ROWS};
use crate::trace::{Event, RangeTrace, Trace};

// The run's options and error, at their old paths too (`run::RunOptions`).
pub use crate::run_error::RunError;
pub use crate::run_options::RunOptions;

/// Copies a world percept into a brain's senses, reusing `out`'s buffers.
pub fn to_senses(p: &Percept, dt: f64, out: &mut Senses) {
    out.time = p.time;
    out.dt = dt;
    out.compass = p.compass;
    out.odometry = p.odometry.delta;
    out.odometry_pose = p.odometry.pose;
    out.range.resize_with(p.range.len(), Range::default);
    for (dst, src) in out.range.iter_mut().zip(&p.range) {
        if dst.name != src.name {
            dst.name.clone_from(&src.name);
            dst.angles.clone_from(&src.angles);
        }
        dst.max_range = src.max_range;
        dst.values.clone_from(&src.values);
    }
    out.landmarks.clear();
    out.landmarks.extend(p.landmarks.iter().map(|l| Landmark {
        id: l.id,
        azimuth: l.azimuth,
        distance: l.distance,
    }));
    match &p.panorama {
        Some(pano) => {
            let img = out.camera.get_or_insert_with(Image::default);
            img.rows = pano.rows;
            img.columns = pano.columns;
            img.pixels.clone_from(&pano.pixels);
            img.depth.clone_from(&pano.depth);
            img.hit.clone_from(&pano.hit);
        }
        None => out.camera = None,
    }
    out.bump = p.bump;
    out.zones.clone_from(&p.zones);
    out.ceiling = p.ceiling.map(|c| Ceiling {
        person: c.person,
        robot: c.robot,
        image_size: c.image_size,
    });
}

/// What a brain may check about `world`'s arena (see [`Brain::check_arena`]).
pub fn arena_info(world: &World) -> ArenaInfo {
    let c = world.config();
    ArenaInfo {
        zones: c.zones.iter().map(|z| z.kind.name().to_string()).collect(),
        landmarks: c.landmarks.len(),
        range: c.robot.range.iter().map(|r| r.name.clone()).collect(),
        range_angles: c.robot.range.iter().map(|r| r.angles.clone()).collect(),
        ceiling_camera: c.ceiling_camera.as_ref().map(|k| k.image_size),
    }
}

/// Fills the ground-truth pose for brains that asked for it.
fn set_position(world: &World, needs: animat_brain::Needs, out: &mut Senses) {
    out.position = needs.position.then(|| world.pose());
    out.camera_fov = world.camera().config().fov.to_radians() as f32;
    out.body_radius = world.config().robot.radius as f32;
}

/// Runs `steps` steps of `brain` in `world`, recording a [`Trace`].
pub fn run(
    world: &mut World,
    brain: &mut dyn Brain,
    steps: usize,
    options: &RunOptions,
) -> Result<Trace, RunError> {
    let mut trace = Trace {
        brain: brain.name().to_string(),
        dt: world.options().dt,
        ..Trace::default()
    };
    run_into(world, brain, steps, options, &mut trace)?;
    Ok(trace)
}

/// Like [`run`], appending to `trace` (for chunked runs with progress reports).
/// Returns the number of steps run (fewer than `steps` when `stop_at` was reached or
/// the brain finished its episode, [`Brain::finished`]).
pub fn run_into(
    world: &mut World,
    brain: &mut dyn Brain,
    steps: usize,
    options: &RunOptions,
    trace: &mut Trace,
) -> Result<usize, RunError> {
    run_with_cells(world, brain, steps, options, trace, &mut [])
}

/// Like [`run_into`], recording the rates of `cells` (at the robot's true pose, the
/// state the brain sensed) in every row as channel `cells.<name>`.
pub fn run_with_cells(
    world: &mut World,
    brain: &mut dyn Brain,
    steps: usize,
    options: &RunOptions,
    trace: &mut Trace,
    cells: &mut [&mut dyn Population],
) -> Result<usize, RunError> {
    brain
        .check_arena(&arena_info(world))
        .map_err(RunError::Arena)?;
    check_budget(world, steps, options)?;
    let mut cells = Attached::new(cells, world)?;
    if !cells.is_empty() {
        cells.reserve(trace, world.steps(), steps, options)?;
    }
    let dt = world.options().dt;
    let mut percept = Percept::default();
    let mut senses = Senses::default();
    let mut exports = Exports::default();
    // Zone events are changes; a continued trace starts from where the robot stands.
    let mut zones_before: Vec<u32> = Vec::new();
    if !trace.is_empty() {
        let pose = world.pose();
        animat_world::sensors::zones_at(
            &world.config().zones,
            [pose[0], pose[1]],
            &mut zones_before,
        );
    }
    for done in 0..steps {
        if brain.finished() {
            return Ok(done);
        }
        let needs = brain.needs();
        let step = world.steps();
        let row = options.record_every > 0 && step.is_multiple_of(options.record_every as u64);
        let frame = options.camera_every > 0 && step.is_multiple_of(options.camera_every as u64);
        let request = SenseRequest {
            camera: needs.camera || frame,
            landmarks: needs.landmarks,
            range: needs.range || (options.record_range && row),
        };
        world.sense_into(request, &mut percept);
        // A frame rendered only for the trace is not copied into the brain's senses.
        let frame_only = if needs.camera {
            None
        } else {
            percept.panorama.take()
        };
        to_senses(&percept, dt, &mut senses);
        set_position(world, needs, &mut senses);
        let motor = brain.step(&senses).map_err(RunError::Brain)?;
        exports.events.clear();
        brain.export(&mut exports);

        if row {
            if trace.step.len() == trace.step.capacity() {
                trace.try_reserve(GROW_ROWS).map_err(RunError::Memory)?;
            }
            trace.step.push(step);
            trace.time.push(world.time());
            trace.pose.push(world.pose());
            trace.odometry_pose.push(percept.odometry.pose);
            trace.bump.push(percept.bump);
            for r in &percept.range {
                // Looked up by reference: `entry` would clone the name at every row.
                if let Some(e) = trace.range.get_mut(&r.name) {
                    e.values.extend_from_slice(&r.values);
                } else {
                    trace.range.insert(
                        r.name.clone(),
                        RangeTrace {
                            angles: r.angles.clone(),
                            max_range: r.max_range,
                            values: r.values.clone(),
                        },
                    );
                }
            }
            for (name, v) in &exports.values {
                trace.push_channel(name, step, v);
            }
            if !cells.is_empty() {
                cells.record(world.pose(), step, trace);
            }
        }
        if frame {
            if let Some(p) = frame_only {
                let img = Image {
                    rows: p.rows,
                    columns: p.columns,
                    pixels: p.pixels,
                    depth: p.depth,
                    hit: p.hit,
                };
                trace.frames.push((step, img));
            } else if let Some(img) = &senses.camera {
                trace.frames.push((step, img.clone()));
            }
        }
        let events = options.record_every > 0;
        for (name, value) in exports.events.iter().filter(|_| events) {
            trace.events.push(Event {
                step,
                name: name.clone(),
                value: *value,
            });
        }
        if events && percept.zones != zones_before {
            for &z in percept.zones.iter().filter(|z| !zones_before.contains(z)) {
                trace.events.push(Event {
                    step,
                    name: "zone.enter".into(),
                    value: z as f64,
                });
            }
            for &z in zones_before.iter().filter(|z| !percept.zones.contains(z)) {
                trace.events.push(Event {
                    step,
                    name: "zone.exit".into(),
                    value: z as f64,
                });
            }
            zones_before.clone_from(&percept.zones);
        }

        world
            .step(motor.forward, motor.turn)
            .map_err(RunError::World)?;
        if row {
            trace.command.push(world.last_command());
        }
        if let Some([x, y, r]) = options.stop_at {
            let p = world.pose();
            if (p[0] - x).hypot(p[1] - y) <= r {
                return Ok(done + 1);
            }
        }
    }
    Ok(steps)
}
