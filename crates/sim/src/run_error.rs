//! Why a run stopped early: the brain, the world, the arena, the trace's memory, an
//! attached cell population, or a bug.

use animat_brain::{BrainError, FieldError};

/// Why a run stopped early.
#[derive(Clone, Debug, PartialEq)]
pub enum RunError {
    /// The brain failed (its message).
    Brain(BrainError),
    /// The world refused a command (e.g. a non-finite speed).
    World(animat_world::Error),
    /// The brain refers to something the arena lacks (a zone index, a range fan).
    Arena(FieldError),
    /// The trace would not fit in memory; the message says how much it needs.
    Memory(String),
    /// An attached cell population does not fit this world (its field's path).
    Cells(FieldError),
    /// A bug: the run panicked (the panic's message).
    Panic(String),
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Brain(e) => write!(f, "the brain failed: {e}"),
            RunError::World(e) => write!(f, "{e}"),
            RunError::Arena(e) => write!(f, "the brain does not fit this arena: {e}"),
            RunError::Cells(e) => write!(f, "{e}"),
            RunError::Memory(m) => write!(f, "steps: {m}"),
            RunError::Panic(m) => {
                write!(f, "internal error: {m} (a bug of animat; please report it)")
            }
        }
    }
}

impl std::error::Error for RunError {}
