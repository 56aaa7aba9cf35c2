//! animat-sim: the closed loop world → senses → brain → motor → world, run for N steps
//! in Rust and recorded as a [`Trace`]; batches of independent runs in parallel; one
//! decision of a brain as a policy ([`decide`]); navigation tasks for reinforcement
//! learning, many worlds stepped in parallel ([`navigate`]).

#![warn(missing_docs)]

pub mod batch;
pub mod cells;
pub mod memory;
pub mod navigate;
pub mod policy;
pub mod run;
pub mod run_error;
pub mod run_options;
pub mod trace;

pub use animat_brain::{ArenaInfo, Brain, BrainError, Exports, Motor, Needs, Senses};
pub use batch::{batch_threads, panic_text, run_batch, Job};
pub use policy::decide;
pub use run::{arena_info, run, run_into, run_with_cells, to_senses};
pub use run_error::RunError;
pub use run_options::RunOptions;
pub use trace::{Channel, Event, RangeTrace, Trace};
