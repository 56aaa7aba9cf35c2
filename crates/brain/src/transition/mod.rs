//! Paper 000 (Giovannangeli & Gaussier): visual place cells, transition cells TP,
//! transition chronology TC, a cognitive map of transitions C with drives, goal
//! diffusion and active forgetting, the movement field and the sensory-motor learning.

pub mod brain;
pub mod chronology;
pub mod cognitive_map;
pub mod consistency;
#[cfg(test)]
pub(crate) mod corrupt;
pub mod front_end;
pub mod movement;
pub mod params;
pub mod path_integration;
pub mod place_cells;
pub mod transition_cells;

pub use brain::TransitionBrain;
pub use chronology::Chronology;
pub use cognitive_map::{CognitiveMap, MapParams};
pub use front_end::FrontEnd;
pub use movement::{MotorTransitions, MovementField};
pub use params::{FrontEndKind, TransitionParams};
pub use path_integration::PlaceTags;
pub use place_cells::{IdealPlaceCells, PlaceCells, ProductSpace};
pub use transition_cells::TransitionCells;
