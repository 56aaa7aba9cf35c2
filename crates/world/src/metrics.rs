//! Metrics over the free space: the free space reachable from the start, geodesic
//! distances, distance fields and coverage.

use crate::error::{finite, Error, Result};
use crate::geodesic::FreeGrid;
use crate::limits::CONTACT_TOLERANCE;
use crate::world::World;

/// Default cell side of the metric grid (m).
pub const DEFAULT_RESOLUTION: f64 = 0.05;

impl World {
    /// The free space reachable from the robot's start, and from where it stands when
    /// this is computed (on first use, and again after an obstacle is added, which may
    /// cover the start); the person is no obstacle in it.
    pub fn reach(&self) -> &std::sync::Arc<crate::reach::Reach> {
        self.reach.get_or_init(|| {
            let (size, radius) = (self.config.arena.size, self.config.robot.radius);
            let [x, y, _] = self.pose();
            let fits = |x, y| self.robot_fits(x, y, false, CONTACT_TOLERANCE);
            let reach = crate::reach::Reach::new(size, radius, self.start, &[[x, y]], fits);
            std::sync::Arc::new(reach)
        })
    }

    /// Takes the reachable free space another world of the same arena made (a task that
    /// builds a world per episode computes it once); `false`, and nothing taken, when
    /// this world already has one, has obstacles added, or `reach` was made for another
    /// size, radius or start. The caller vouches that the arenas are the same.
    pub fn share_reach(&self, reach: std::sync::Arc<crate::reach::Reach>) -> bool {
        let (size, radius) = (self.config.arena.size, self.config.robot.radius);
        if !self.added.is_empty() || !reach.made_for(size, radius, self.start) {
            return false;
        }
        self.reach.set(reach).is_ok()
    }

    /// The free-space grid of this arena for the robot's radius, at `resolution` m:
    /// the cells where it fits that are reachable from its start (the person, who
    /// moves, is not an obstacle in it).
    pub fn free_grid(&self, resolution: f64) -> Result<FreeGrid> {
        let size = self.config().arena.size;
        crate::bounds::resolution(size, resolution)?;
        let reach = self.reach();
        Ok(FreeGrid::new(size, resolution, |x, y| {
            self.robot_fits(x, y, false, 0.0) && reach.contains(x, y)
        }))
    }

    /// Shortest collision-free path length from `a` to `b` for the robot (m), or `None`
    /// when they are not connected or one of them lies more than two grid cells from the
    /// reachable free space (an end nearer is taken from its nearest free cell, as a
    /// zone's centre by a wall). A point outside the arena's frame is an error.
    pub fn geodesic_distance(
        &self,
        a: [f64; 2],
        b: [f64; 2],
        resolution: f64,
    ) -> Result<Option<f64>> {
        let [w, h] = self.config().arena.size;
        for (name, p) in [("a", a), ("b", b)] {
            finite(&format!("{name}[0]"), p[0])?;
            finite(&format!("{name}[1]"), p[1])?;
            for (k, side) in [w, h].into_iter().enumerate() {
                if !(0.0..=side).contains(&p[k]) {
                    return Err(Error::value(
                        format!("{name}[{k}]"),
                        format!("({}, {}) lies outside the arena ({w} × {h} m)", p[0], p[1]),
                    ));
                }
            }
        }
        Ok(self.free_grid(resolution)?.distance(a, b))
    }

    /// Geodesic distance from every cell of the grid to `goal` (infinite where unreachable),
    /// row-major with `ny` rows of `nx` cells.
    pub fn distance_field(&self, goal: [f64; 2], resolution: f64) -> Result<(FreeGrid, Vec<f64>)> {
        finite("goal[0]", goal[0])?;
        finite("goal[1]", goal[1])?;
        let grid = self.free_grid(resolution)?;
        let cell = grid.nearest_free(goal[0], goal[1]).ok_or_else(|| {
            Error::value(
                "goal",
                format!("({}, {}) is not in the free space", goal[0], goal[1]),
            )
        })?;
        let field = grid.distance_field(cell);
        Ok((grid, field))
    }
}

/// Fraction of the free cells reachable from the first point that a disc of `radius`
/// following `path` swept.
pub fn coverage(grid: &FreeGrid, path: &[[f64; 2]], radius: f64) -> f64 {
    let Some(first) = path.first().and_then(|p| grid.nearest_free(p[0], p[1])) else {
        return 0.0;
    };
    let reachable = grid.reachable(first);
    let mut seen = vec![false; grid.free.len()];
    let r = (radius / grid.resolution).ceil() as i64;
    for p in path {
        let Some(c) = grid.cell(p[0], p[1]) else {
            continue;
        };
        let (ix, iy) = ((c % grid.nx) as i64, (c / grid.nx) as i64);
        // The disc's square of cells, cut to the grid (a large robot on a fine grid).
        let (x0, x1) = ((ix - r).max(0), (ix + r).min(grid.nx as i64 - 1));
        let (y0, y1) = ((iy - r).max(0), (iy + r).min(grid.ny as i64 - 1));
        for jy in y0..=y1 {
            for jx in x0..=x1 {
                let k = jy as usize * grid.nx + jx as usize;
                let q = grid.centre(k);
                if (q[0] - p[0]).hypot(q[1] - p[1]) <= radius {
                    seen[k] = true;
                }
            }
        }
    }
    let total = reachable.iter().filter(|&&r| r).count();
    let hit = reachable
        .iter()
        .zip(&seen)
        .filter(|(&r, &s)| r && s)
        .count();
    if total == 0 {
        0.0
    } else {
        hit as f64 / total as f64
    }
}
