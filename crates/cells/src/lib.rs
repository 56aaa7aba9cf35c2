//! animat-cells: populations of RatInABox-style cells computed from animat's world.
//! Cells are sensors: place, grid, boundary-vector, head-direction and object-vector
//! cells fire as functions of the robot's true pose and of the world's obstacles (read
//! from its rapier colliders: walls occlude, fields follow free paths, boundaries are
//! found by casting rays), with Poisson spikes on request and rate maps evaluated in
//! parallel. Knows nothing of brains or Python.
//!
//! ```no_run
//! use animat_cells::{PlaceCellParams, PlaceCells, Population, rate_map};
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let arena = animat_world::ArenaConfig::from_toml("[arena]\nsize = [4.0, 4.0]\n")?;
//! let world = animat_world::World::new(arena, Default::default())?;
//! let params = PlaceCellParams { n: 100, ..Default::default() };
//! let mut cells = PlaceCells::new(params, &world)?;
//! let rates = cells.rates(&world)?;                  // Hz, one per cell
//! let map = rate_map(&mut cells, &world, 0.05, 0.0, 0)?;
//! assert_eq!((rates.len(), map.units), (100, 100));
//! # Ok(()) }
//! ```

#![warn(missing_docs)]

pub mod boundary_vector;
pub mod distribution;
pub mod error;
pub mod fan;
pub mod free_space;
pub mod geodesic;
pub mod grid;
pub mod head_direction;
pub mod map_grid;
pub mod math;
pub mod object_vector;
pub mod place;
pub mod placement;
pub mod population;
pub mod rate_map;
pub mod shadow;
pub mod shapes;
pub mod spikes;
pub mod terms;
pub mod vector;
pub mod wide;

pub use boundary_vector::{BoundaryVectorCells, BoundaryVectorParams};
pub use distribution::Distribution;
pub use error::{CellError, Checked};
pub use grid::{GridCellParams, GridCells, GridDescription};
pub use head_direction::{HeadDirectionCells, HeadDirectionParams};
pub use object_vector::{ObjectVectorCells, ObjectVectorParams};
pub use place::{Centres, Description, PlaceCellParams, PlaceCells, WallGeometry};
pub use population::{Population, Scratch, Surroundings};
pub use rate_map::{rate_map, MapGrid, RateMap};
pub use shapes::Shapes;
pub use vector::ReferenceFrame;
