//! Geodesic distances over the free space, for metrics.
//!
//! The free space is a grid of cells whose centres a disc of the robot's radius can
//! occupy. Distances run over a 16-neighbourhood (the 8 neighbours plus the knight's
//! moves), which overestimates a straight line by at most 2.7 %; where the straight
//! segment between two points is free, the Euclidean distance is exact and used instead.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// An occupancy grid of the robot's configuration space.
#[derive(Clone, Debug, PartialEq)]
pub struct FreeGrid {
    /// Cell side (m).
    pub resolution: f64,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// `free[iy * nx + ix]`: the robot fits with its centre at the cell's centre.
    pub free: Vec<bool>,
}

/// The 16 moves of the grid: the 8 neighbours and the knight's moves.
pub(crate) const MOVES: [(i32, i32); 16] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
    (2, 1),
    (2, -1),
    (-2, 1),
    (-2, -1),
    (1, 2),
    (1, -2),
    (-1, 2),
    (-1, -2),
];

/// The moves that leave each cell of a [`FreeGrid`] (bit `k` for the `k`-th of the 16),
/// made once by [`FreeGrid::moves`].
#[derive(Clone, Debug, PartialEq)]
pub struct Moves(Vec<u16>);

#[derive(PartialEq)]
struct Item(f64, usize);
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        // Min-heap on distance, ties broken by index for determinism.
        o.0.total_cmp(&self.0).then_with(|| o.1.cmp(&self.1))
    }
}

impl FreeGrid {
    /// Builds the grid over `size` with `is_free(x, y)` deciding each cell centre.
    pub fn new(size: [f64; 2], resolution: f64, is_free: impl Fn(f64, f64) -> bool) -> Self {
        let nx = (size[0] / resolution).ceil().max(1.0) as usize;
        let ny = (size[1] / resolution).ceil().max(1.0) as usize;
        let mut free = vec![false; nx * ny];
        for iy in 0..ny {
            for ix in 0..nx {
                let (x, y) = (
                    (ix as f64 + 0.5) * resolution,
                    (iy as f64 + 0.5) * resolution,
                );
                free[iy * nx + ix] = is_free(x, y);
            }
        }
        Self {
            resolution,
            nx,
            ny,
            free,
        }
    }

    /// The cell containing (x, y), if it is inside the grid.
    pub fn cell(&self, x: f64, y: f64) -> Option<usize> {
        if !(x >= 0.0 && y >= 0.0) {
            return None;
        }
        let (ix, iy) = (
            (x / self.resolution) as usize,
            (y / self.resolution) as usize,
        );
        (ix < self.nx && iy < self.ny).then_some(iy * self.nx + ix)
    }

    /// Centre of cell `c`.
    pub fn centre(&self, c: usize) -> [f64; 2] {
        let (ix, iy) = (c % self.nx, c / self.nx);
        [
            (ix as f64 + 0.5) * self.resolution,
            (iy as f64 + 0.5) * self.resolution,
        ]
    }

    /// The free cell nearest to (x, y) within two cells, if any.
    pub fn nearest_free(&self, x: f64, y: f64) -> Option<usize> {
        let c = self.cell(x, y)?;
        if self.free[c] {
            return Some(c);
        }
        let (ix, iy) = ((c % self.nx) as i64, (c / self.nx) as i64);
        let mut best: Option<(f64, usize)> = None;
        for dy in -2..=2_i64 {
            for dx in -2..=2_i64 {
                let (jx, jy) = (ix + dx, iy + dy);
                if jx < 0 || jy < 0 || jx >= self.nx as i64 || jy >= self.ny as i64 {
                    continue;
                }
                let k = jy as usize * self.nx + jx as usize;
                if self.free[k] {
                    let p = self.centre(k);
                    let d = (p[0] - x).hypot(p[1] - y);
                    if best.is_none_or(|b| d < b.0) {
                        best = Some((d, k));
                    }
                }
            }
        }
        best.map(|b| b.1)
    }

    pub(crate) fn segment_free(&self, a: usize, b: usize) -> bool {
        let (p, q) = (self.centre(a), self.centre(b));
        self.line_free(p, q)
    }

    /// Whether every grid sample along the segment p–q is free.
    pub fn line_free(&self, p: [f64; 2], q: [f64; 2]) -> bool {
        self.line_free_from(p, q, [None, None])
    }

    /// [`FreeGrid::line_free`], the cells `ends` (those of the segment's ends) counting
    /// as free.
    fn line_free_from(&self, p: [f64; 2], q: [f64; 2], ends: [Option<usize>; 2]) -> bool {
        let len = (q[0] - p[0]).hypot(q[1] - p[1]);
        let n = (len / (0.25 * self.resolution)).ceil() as usize + 1;
        (0..=n).all(|k| {
            let t = k as f64 / n as f64;
            let (x, y) = (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]));
            self.cell(x, y)
                .is_some_and(|c| self.free[c] || ends.contains(&Some(c)))
        })
    }

    /// Distance (m) from every cell to the goal cell (`f64::INFINITY` where unreachable).
    pub fn distance_field(&self, goal: usize) -> Vec<f64> {
        self.dijkstra(goal, |c, k, n| k < 4 || self.segment_free(c, n))
    }

    /// Which moves leave each cell, for [`FreeGrid::distance_field_with`]: worth making
    /// once when many fields are computed on one grid (the corner checks of the long
    /// moves are most of a field's cost).
    pub fn moves(&self) -> Moves {
        let bits = (0..self.free.len())
            .map(|c| {
                let mut b = 0u16;
                for (k, n) in self.neighbours(c) {
                    if k < 4 || self.segment_free(c, n) {
                        b |= 1 << k;
                    }
                }
                b
            })
            .collect();
        Moves(bits)
    }

    /// [`FreeGrid::distance_field`] with the moves made once by [`FreeGrid::moves`] (the
    /// same values, bit for bit).
    pub fn distance_field_with(&self, goal: usize, moves: &Moves) -> Vec<f64> {
        self.dijkstra(goal, |c, k, _| moves.0[c] & (1 << k) != 0)
    }

    /// The free cells one move from `c`, with the move's index in [`MOVES`].
    fn neighbours(&self, c: usize) -> impl Iterator<Item = (usize, usize)> + '_ {
        let (ix, iy) = ((c % self.nx) as i32, (c / self.nx) as i32);
        MOVES.iter().enumerate().filter_map(move |(k, (dx, dy))| {
            let (jx, jy) = (ix + dx, iy + dy);
            if jx < 0 || jy < 0 || jx >= self.nx as i32 || jy >= self.ny as i32 {
                return None;
            }
            let n = jy as usize * self.nx + jx as usize;
            self.free[n].then_some((k, n))
        })
    }

    /// Dijkstra from `goal` over the moves `allowed(cell, move index, neighbour)`.
    fn dijkstra(&self, goal: usize, allowed: impl Fn(usize, usize, usize) -> bool) -> Vec<f64> {
        let mut dist = vec![f64::INFINITY; self.free.len()];
        if !self.free[goal] {
            return dist;
        }
        let mut heap = BinaryHeap::new();
        dist[goal] = 0.0;
        heap.push(Item(0.0, goal));
        while let Some(Item(d, c)) = heap.pop() {
            if d > dist[c] {
                continue;
            }
            for (k, n) in self.neighbours(c) {
                // Long moves must not cut the corners they pass.
                if !allowed(c, k, n) {
                    continue;
                }
                let (dx, dy) = MOVES[k];
                let nd = d + ((dx * dx + dy * dy) as f64).sqrt() * self.resolution;
                if nd < dist[n] {
                    dist[n] = nd;
                    heap.push(Item(nd, n));
                }
            }
        }
        dist
    }

    /// Geodesic distance between two points, or `None` if either is not in the free
    /// space or they are not connected.
    pub fn distance(&self, a: [f64; 2], b: [f64; 2]) -> Option<f64> {
        let ca = self.nearest_free(a[0], a[1])?;
        let cb = self.nearest_free(b[0], b[1])?;
        // An end a hair past the last free cell centre (4.8500000000000005 against a
        // bound of 4.85) lies in a cell that is not free: the line leaving it counts as
        // free there, or the grid's path would stand in for the straight line.
        let ends = [self.cell(a[0], a[1]), self.cell(b[0], b[1])];
        if self.line_free_from(a, b, ends) {
            return Some((b[0] - a[0]).hypot(b[1] - a[1]));
        }
        let field = self.distance_field(cb);
        let d = field[ca];
        if !d.is_finite() {
            return None;
        }
        let (pa, pb) = (self.centre(ca), self.centre(cb));
        Some(d + (pa[0] - a[0]).hypot(pa[1] - a[1]) + (pb[0] - b[0]).hypot(pb[1] - b[1]))
    }

    /// Cells reachable from cell `from` (a flood fill of the free space).
    pub fn reachable(&self, from: usize) -> Vec<bool> {
        self.distance_field(from)
            .iter()
            .map(|d| d.is_finite())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn room_with_wall() -> FreeGrid {
        // A 4 × 2 m room split at x = 2 by a wall from y = 0 to y = 1.5.
        FreeGrid::new([4.0, 2.0], 0.05, |x, y| !((x - 2.0).abs() < 0.1 && y < 1.5))
    }

    #[test]
    fn straight_line_is_exact() {
        let g = FreeGrid::new([4.0, 4.0], 0.05, |_, _| true);
        let d = g.distance([0.5, 0.5], [3.5, 2.5]).unwrap();
        assert!((d - 13f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn an_end_a_hair_past_the_last_free_centre_is_still_in_sight() {
        // Free where a body of radius 0.15 fits in a 5 m square: centres in [0.15, 4.85].
        let g = FreeGrid::new([5.0, 5.0], 0.05, |x, y| {
            (0.15..=4.85).contains(&x) && (0.15..=4.85).contains(&y)
        });
        for a in [[4.850_000_000_000_000_5, 0.25], [0.15, 2.0]] {
            let d = g.distance(a, [4.0, 4.0]).unwrap();
            let straight = (4.0 - a[0]).hypot(4.0 - a[1]);
            assert!(
                (d - straight).abs() < 1e-12,
                "{a:?}: {d} against {straight}"
            );
        }
    }

    #[test]
    fn detour_around_a_wall() {
        let g = room_with_wall();
        // Around the wall's end at (2, 1.5): two straight legs of the closed-form path.
        let (a, b) = ([1.0, 0.5], [3.0, 0.5]);
        let leg = |p: [f64; 2]| (p[0] - 2.0).hypot(p[1] - 1.6);
        let exact = leg(a) + leg(b);
        let d = g.distance(a, b).unwrap();
        assert!(
            d >= exact * 0.98 && d <= exact * 1.05,
            "d = {d}, closed form = {exact}"
        );
    }

    #[test]
    fn blocked_space_is_unreachable() {
        let g = FreeGrid::new([4.0, 2.0], 0.1, |x, _| (x - 2.0).abs() > 0.2);
        assert!(g.distance([1.0, 1.0], [3.0, 1.0]).is_none());
        let reach = g.reachable(g.cell(1.0, 1.0).unwrap());
        assert!(!reach[g.cell(3.0, 1.0).unwrap()]);
        assert!(reach[g.cell(0.2, 0.2).unwrap()]);
    }

    #[test]
    fn fields_with_the_moves_made_once_are_the_same_bits() {
        let g = room_with_wall();
        let moves = g.moves();
        for goal in [g.cell(1.0, 0.5).unwrap(), g.cell(3.9, 1.9).unwrap()] {
            let (a, b) = (g.distance_field(goal), g.distance_field_with(goal, &moves));
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
        }
    }
}
