//! animat-brain: the neural engine. Its own `Senses` and `Motor` types, the `Brain`
//! trait, and the brains: for now the simple controllers `RandomWalk` and `Commands`.
//! Knows nothing of the physics world or of Python.

#![warn(missing_docs)]

pub mod brain;
pub mod commands;
pub mod hippocampus;
pub mod hmax;
pub mod imitation;
pub mod perac;
pub mod random_walk;
pub mod rate;
pub mod senses;
pub mod steering;
pub mod transition;
pub mod vision;

pub use brain::{Brain, BrainError, Exports};
pub use commands::Commands;
pub use random_walk::{RandomWalk, RandomWalkParams};
pub use senses::{Ceiling, Image, Landmark, Motor, Needs, Range, Senses};
