//! The `Brain` trait: senses in, a motor command out.
//!
//! It lives here rather than in `animat-sim` because the brains of this crate implement
//! it and this crate must not depend on the simulator.

use std::collections::BTreeMap;
use std::fmt;

use crate::check::FieldError;
use crate::senses::{Motor, Needs, Senses};

/// A brain's failure, e.g. a user's Python controller raising.
#[derive(Clone, Debug, PartialEq)]
pub struct BrainError(pub String);

impl fmt::Display for BrainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BrainError {}

/// A parameter or state out of its domain fails the step with its message (`map.lambda:
/// must be positive, got -1`).
impl From<FieldError> for BrainError {
    fn from(e: FieldError) -> Self {
        BrainError(e.to_string())
    }
}

/// Per-step values a brain exports to the trace: named vectors of fixed width, and events.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Exports {
    /// Named vectors exported at this step.
    pub values: BTreeMap<String, Vec<f32>>,
    /// Named events (with a value) that happened at this step.
    pub events: Vec<(String, f64)>,
}

impl Exports {
    /// Exports a vector under `name`.
    pub fn set(&mut self, name: &str, values: &[f32]) {
        match self.values.get_mut(name) {
            Some(v) => {
                v.clear();
                v.extend_from_slice(values);
            }
            None => {
                self.values.insert(name.to_string(), values.to_vec());
            }
        }
    }

    /// Records an event.
    pub fn event(&mut self, name: &str, value: f64) {
        self.events.push((name.to_string(), value));
    }
}

/// What a brain may check about the arena it is about to run in; the loop builds it from
/// the world before the first step of every run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ArenaInfo {
    /// The kind of each zone, by index: `food`, `water`, `nest`, `danger`, `goal`,
    /// `platform` or `arm`.
    pub zones: Vec<String>,
    /// The number of landmarks (their ids are `0..landmarks`).
    pub landmarks: usize,
    /// The range fans' names, in order.
    pub range: Vec<String>,
    /// Each range fan's ray directions (degrees counter-clockwise from the heading, as
    /// in the arena file), in the order of `range`.
    pub range_angles: Vec<Vec<f64>>,
    /// The ceiling camera's image (width, height px), if the arena has one.
    pub ceiling_camera: Option<[u32; 2]>,
}

/// A controller in the loop world → senses → brain → motor → world.
pub trait Brain: Send {
    /// A short name for traces and recordings.
    fn name(&self) -> &str;

    /// The senses this brain reads at its next step; the simulator computes only those.
    /// Asked before every step, so a brain that looks only now and then pays only then.
    fn needs(&self) -> Needs;

    /// One decision.
    fn step(&mut self, senses: &Senses) -> Result<Motor, BrainError>;

    /// Forgets the episode's transient state (not what was learned).
    fn reset(&mut self);

    /// Writes this step's exported values (called after `step`).
    fn export(&self, _out: &mut Exports) {}

    /// Checks that what this brain refers to in the arena exists there (the zones it
    /// eats from, the range fan it reads); the error names the brain's field. Called by
    /// the loop before the first step of every run, so a setting that could only be
    /// meaningless in this arena is an error, never a silent no-op.
    fn check_arena(&self, _arena: &ArenaInfo) -> Result<(), FieldError> {
        Ok(())
    }

    /// Whether the episode is over (a trial of a task that ends by itself, as paper
    /// 003's goal hunting does at the arm's end): the loop stops before stepping a
    /// finished brain, so a run ends on the step that finished it. `reset` starts the
    /// next episode.
    fn finished(&self) -> bool {
        false
    }

    /// The activities of this brain's place-like units (its place cells) for `senses`,
    /// without learning or changing the episode; `None` for a brain that has none. Rate
    /// maps of a brain are this, evaluated over the arena.
    fn place_units(&mut self, _senses: &Senses) -> Option<Vec<f32>> {
        None
    }

    /// The senses [`Brain::place_units`] reads (the pose is always given).
    fn place_needs(&self) -> Needs {
        Needs::default()
    }
}

/// A boxed brain is a brain (the bindings keep controllers as `Box<dyn Brain>`).
impl<B: Brain + ?Sized> Brain for Box<B> {
    fn name(&self) -> &str {
        (**self).name()
    }

    fn needs(&self) -> Needs {
        (**self).needs()
    }

    fn step(&mut self, senses: &Senses) -> Result<Motor, BrainError> {
        (**self).step(senses)
    }

    fn reset(&mut self) {
        (**self).reset()
    }

    fn export(&self, out: &mut Exports) {
        (**self).export(out)
    }

    fn check_arena(&self, arena: &ArenaInfo) -> Result<(), FieldError> {
        (**self).check_arena(arena)
    }

    fn finished(&self) -> bool {
        (**self).finished()
    }

    fn place_units(&mut self, senses: &Senses) -> Option<Vec<f32>> {
        (**self).place_units(senses)
    }

    fn place_needs(&self) -> Needs {
        (**self).place_needs()
    }
}

/// Whether a network iterating at its own period, next due at `next_time` (s), runs at
/// this step (within 1e-9 s of its time).
pub(crate) fn iteration_due(senses: &Senses, next_time: f64) -> bool {
    senses.time + 1e-9 >= next_time
}

/// After an iteration at `senses.time`: the next one a `period` later on the network's
/// own clock, or a period from now if the clock fell a whole period behind (a world step
/// longer than the period). Returns whether it falls within the next world step (a brain
/// asks for its costly senses, the panorama, only then).
pub(crate) fn schedule_next(next_time: &mut f64, senses: &Senses, period: f64) -> bool {
    *next_time += period;
    if *next_time <= senses.time {
        *next_time = senses.time + period;
    }
    next_due(senses, *next_time)
}

/// Whether an iteration due at `next_time` falls within the next world step.
pub(crate) fn next_due(senses: &Senses, next_time: f64) -> bool {
    senses.time + senses.dt + 1e-9 >= next_time
}

#[cfg(test)]
mod clock_tests {
    use super::*;

    fn at(time: f64, dt: f64) -> Senses {
        Senses {
            time,
            dt,
            ..Senses::default()
        }
    }

    #[test]
    fn the_clock_keeps_its_period_and_catches_up_a_whole_period_behind() {
        let mut next = 0.0;
        assert!(iteration_due(&at(0.0, 0.5), next));
        // 0.9 s period, 0.5 s steps: due at 0.9, run at 1.0, next at 1.8 (not 1.9).
        assert!(!schedule_next(&mut next, &at(0.0, 0.5), 0.9));
        assert_eq!(next, 0.9);
        assert!(!iteration_due(&at(0.5, 0.5), next) && iteration_due(&at(1.0, 0.5), next));
        assert!(
            !schedule_next(&mut next, &at(1.0, 0.5), 0.9),
            "1.8 is past 1.5"
        );
        assert!((next - 1.8).abs() < 1e-12);
        assert!(
            next_due(&at(1.5, 0.5), next),
            "the step from 1.5 reaches 1.8"
        );
        // A step of 3 s leaves the clock behind: it restarts a period from now.
        schedule_next(&mut next, &at(5.0, 3.0), 0.9);
        assert!((next - 5.9).abs() < 1e-12);
    }
}
