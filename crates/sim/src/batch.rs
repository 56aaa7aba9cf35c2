//! Independent simulations in parallel: each runs on one thread, so the result does not
//! depend on how many threads there are.

use animat_brain::Brain;
use animat_world::World;
use rayon::prelude::*;

use crate::run::{run, RunError, RunOptions};
use crate::trace::Trace;

/// One simulation of a batch.
pub struct Job<'a> {
    /// The world to run in.
    pub world: &'a mut World,
    /// The brain that drives it.
    pub brain: &'a mut dyn Brain,
    /// Steps to run.
    pub steps: usize,
}

/// Runs every job, on `threads` threads (0: all cores).
pub fn run_batch(
    jobs: Vec<Job<'_>>,
    options: &RunOptions,
    threads: usize,
) -> Vec<Result<Trace, RunError>> {
    let go = |jobs: Vec<Job<'_>>| -> Vec<Result<Trace, RunError>> {
        jobs.into_par_iter()
            .map(|j| run(j.world, j.brain, j.steps, options))
            .collect()
    };
    match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool.install(|| go(jobs)),
        // Could not start a pool (e.g. no threads available): run here, in order.
        Err(_) => jobs
            .into_iter()
            .map(|j| run(j.world, j.brain, j.steps, options))
            .collect(),
    }
}
