//! The free space reachable from the robot's start: a flood fill of a fine grid, so
//! that a region sealed off by walls or outside a polygon outline is never "free"
//! (`World::is_free`, `World::free_grid`, hence coverage and geodesic distances). Filled
//! again after an obstacle is added, from the start and from where the robot stands
//! then (an obstacle may cover the start).

use crate::geodesic::FreeGrid;
use crate::limits::MAX_GRID_CELLS;

/// The finest cell side of the reachability grid (m): with a quarter of the robot's
/// radius below it, a passage the robot fits through with that much to spare is open on
/// the grid (as in the cells' free space). Coarser in an arena so large that this would
/// exceed a sixteenth of [`MAX_GRID_CELLS`].
pub const REACH_RESOLUTION: f64 = 0.025;

/// Cells of a grid over the arena that the robot's centre can reach from its start.
#[derive(Clone, Debug)]
pub struct Reach {
    grid: FreeGrid,
    reached: Vec<bool>,
    /// What it was made for: the arena's size, the robot's radius and start.
    made_for: ([f64; 2], f64, [f64; 2]),
    /// How many cells around a point `contains` looks (half the radius).
    near: i64,
}

impl Reach {
    /// Flood-fills the cells of an arena of `size` (m) where a robot of `radius` fits
    /// (`fits(x, y)`) from the free cell nearest to `start` and to each of `also` (a
    /// point with no free cell within two cells seeds nothing).
    pub fn new(
        size: [f64; 2],
        radius: f64,
        start: [f64; 2],
        also: &[[f64; 2]],
        fits: impl Fn(f64, f64) -> bool,
    ) -> Self {
        let most = (MAX_GRID_CELLS / 16) as f64;
        let resolution = (radius / 4.0)
            .min(REACH_RESOLUTION)
            .max((size[0] * size[1] / most).sqrt());
        let grid = FreeGrid::new(size, resolution, fits);
        let mut reached = vec![false; grid.free.len()];
        for p in std::iter::once(&start).chain(also) {
            let Some(c) = grid.nearest_free(p[0], p[1]) else {
                continue;
            };
            if reached[c] {
                continue;
            }
            for (r, new) in reached.iter_mut().zip(grid.reachable(c)) {
                *r |= new;
            }
        }
        let near = ((0.5 * radius / resolution).ceil() as i64).max(1);
        Self {
            grid,
            reached,
            made_for: (size, radius, start),
            near,
        }
    }

    /// Whether it was made for this arena size, robot radius and start.
    pub fn made_for(&self, size: [f64; 2], radius: f64, start: [f64; 2]) -> bool {
        self.made_for == (size, radius, start)
    }

    /// Whether a reached cell lies within half the robot's radius of (x, y) (in cells,
    /// rounded up): a point where the robot fits may lie in a sliver, pressed between a
    /// wall and a pillar, whose nearby cell centres it does not fit. Free centres of two
    /// regions the robot cannot pass between are at least a body apart unless the
    /// passage misses by less than that.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let r = self.grid.resolution;
        let Some(c) = self.grid.cell(
            x.clamp(0.0, r * self.grid.nx as f64 - 1e-9),
            y.clamp(0.0, r * self.grid.ny as f64 - 1e-9),
        ) else {
            return false;
        };
        let (ix, iy) = ((c % self.grid.nx) as i64, (c / self.grid.nx) as i64);
        let k = self.near;
        (-k..=k).any(|dy| {
            (-k..=k).any(|dx| {
                let (jx, jy) = (ix + dx, iy + dy);
                jx >= 0
                    && jy >= 0
                    && (jx as usize) < self.grid.nx
                    && (jy as usize) < self.grid.ny
                    && self.reached[jy as usize * self.grid.nx + jx as usize]
            })
        })
    }

    /// Whether (x, y), where the robot fits but no reached cell is near enough for
    /// [`Reach::contains`], lies in a sliver of the reached space: a reached cell centre
    /// within `radius` m that the body slides to in a straight line, fitting
    /// (`fits`) at every 5 mm of the way. A wedge between two walls narrower at its tip
    /// than the body less the contact tolerance has no free cell centres for the last
    /// centimetres the physics lets the body into.
    pub fn joins_sliver(
        &self,
        x: f64,
        y: f64,
        radius: f64,
        fits: impl Fn(f64, f64) -> bool,
    ) -> bool {
        let r = self.grid.resolution;
        let k = (radius / r).ceil() as i64;
        let (ix, iy) = ((x / r).floor() as i64, (y / r).floor() as i64);
        let mut near: Vec<(f64, [f64; 2])> = Vec::new();
        for jy in (iy - k).max(0)..=(iy + k).min(self.grid.ny as i64 - 1) {
            for jx in (ix - k).max(0)..=(ix + k).min(self.grid.nx as i64 - 1) {
                let c = jy as usize * self.grid.nx + jx as usize;
                if self.reached[c] {
                    let q = self.grid.centre(c);
                    let d = (q[0] - x).hypot(q[1] - y);
                    if d <= radius {
                        near.push((d, q));
                    }
                }
            }
        }
        near.sort_by(|a, b| a.0.total_cmp(&b.0));
        near.iter().take(8).any(|&(d, q)| {
            let n = (d / 0.005).ceil().max(1.0) as usize;
            (1..n).all(|i| {
                let t = i as f64 / n as f64;
                fits(x + t * (q[0] - x), y + t * (q[1] - y))
            })
        })
    }

    /// The number of reached cells and the cell side (m).
    pub fn cells(&self) -> (usize, f64) {
        (
            self.reached.iter().filter(|&&r| r).count(),
            self.grid.resolution,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sealed_box_is_not_reached() {
        // A 4 × 2 m room with a closed 1 × 1 m box (walls 0.1 m) at x in 2.5..3.5.
        let fits = |x: f64, y: f64| {
            let in_box_wall = (2.4..=3.6).contains(&x)
                && (0.4..=1.6).contains(&y)
                && !((2.6..=3.4).contains(&x) && (0.6..=1.4).contains(&y));
            !in_box_wall
        };
        let r = Reach::new([4.0, 2.0], 0.15, [1.0, 1.0], &[], fits);
        assert!(r.contains(1.0, 1.0));
        assert!(r.contains(3.9, 1.9));
        assert!(!r.contains(3.0, 1.0));
        // 8 m² less the box's 1.44 m² outer square, at 0.025 m cells.
        let (n, res) = r.cells();
        assert_eq!(res, REACH_RESOLUTION);
        let area = n as f64 * res * res;
        assert!((area - (8.0 - 1.44)).abs() < 0.05, "{area}");
    }

    #[test]
    fn a_second_seed_adds_its_region() {
        // Two halves of a 4 × 2 m room split at x = 2: seeded in both, both are reached.
        let fits = |x: f64, _: f64| (x - 2.0).abs() > 0.1;
        let one = Reach::new([4.0, 2.0], 0.15, [1.0, 1.0], &[], fits);
        let both = Reach::new([4.0, 2.0], 0.15, [1.0, 1.0], &[[3.0, 1.0]], fits);
        assert!(!one.contains(3.0, 1.0) && both.contains(3.0, 1.0) && both.contains(1.0, 1.0));
        // A seed inside an obstacle seeds nothing.
        let none = Reach::new([4.0, 2.0], 0.15, [2.0, 1.0], &[], fits);
        assert_eq!(none.cells().0, 0);
    }

    #[test]
    fn a_huge_arena_gets_coarser_cells() {
        let r = Reach::new([1000.0, 1000.0], 0.15, [1.0, 1.0], &[], |_, _| true);
        let (n, res) = r.cells();
        assert!(res > REACH_RESOLUTION);
        assert!(n <= MAX_GRID_CELLS / 16 + 2000);
    }
}
