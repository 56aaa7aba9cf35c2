//! Rate maps of a population: every unit's rate at every point of a grid over the
//! reachable free space (NaN elsewhere), evaluated in parallel on the grid of
//! `map_grid.rs`.

use animat_world::World;

use crate::error::{CellError, Checked};
pub use crate::map_grid::{in_pool, MapGrid, RateMap, MAX_MAP_VALUES, MIN_RESOLUTION};

/// The most threads of one rate map (each is an OS thread: 10⁶ of them never finished).
pub const MAX_THREADS: usize = 1024;
use crate::population::{Population, Scratch};

/// The rate map of `population` in `world`: its rates at every reachable free point of
/// a grid of side `resolution` (m), the robot heading `heading` (rad) everywhere.
pub fn rate_map(
    population: &mut dyn Population,
    world: &World,
    resolution: f64,
    heading: f64,
    threads: usize,
) -> Result<RateMap, CellError> {
    check_heading(heading)?;
    crate::error::count("threads", threads, 0, MAX_THREADS)?;
    population.prepare(world)?;
    let pose = world.pose();
    let grid = population
        .surroundings()
        .grid([pose[0], pose[1]], resolution)?;
    let pop: &dyn Population = population;
    grid.evaluate(
        pop.len(),
        heading,
        threads,
        Scratch::for_maps,
        |s, p, out| pop.rates_at([p[0], p[1], heading], s, out),
    )
}

/// A heading must be finite.
pub fn check_heading(heading: f64) -> Checked {
    crate::error::finite("heading", heading).map(|_| ())
}
