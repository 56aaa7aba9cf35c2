//! Shortest paths over a [`FreeGrid`], as polylines that walkers can follow.

use crate::geodesic::{FreeGrid, MOVES};

impl FreeGrid {
    /// A shortest path from `a` to `b` as a polyline of corner points (the first is `a`,
    /// the last is `b`), or `None` when either is not in the free space (within two
    /// cells) or they are not connected. Every segment is [`FreeGrid::line_free`],
    /// except that `a` and `b` themselves may lie up to two cells from the nearest free
    /// cell centre, which the path passes through.
    pub fn path(&self, a: [f64; 2], b: [f64; 2]) -> Option<Vec<[f64; 2]>> {
        let ca = self.nearest_free(a[0], a[1])?;
        let cb = self.nearest_free(b[0], b[1])?;
        if self.free_at(a) && self.free_at(b) && self.line_free(a, b) {
            return Some(vec![a, b]);
        }
        let field = self.distance_field(cb);
        if !field[ca].is_finite() {
            return None;
        }
        // Descend the distance field from `a`'s cell to the goal cell.
        let mut cells = vec![ca];
        let mut c = ca;
        while c != cb {
            let (ix, iy) = ((c % self.nx) as i32, (c / self.nx) as i32);
            let mut best: Option<(f64, usize)> = None;
            for (dx, dy) in MOVES {
                let (jx, jy) = (ix + dx, iy + dy);
                if jx < 0 || jy < 0 || jx >= self.nx as i32 || jy >= self.ny as i32 {
                    continue;
                }
                let n = jy as usize * self.nx + jx as usize;
                if !self.free[n] || !field[n].is_finite() {
                    continue;
                }
                if dx.abs() + dy.abs() > 1 && !self.segment_free(c, n) {
                    continue;
                }
                let cost = field[n] + ((dx * dx + dy * dy) as f64).sqrt() * self.resolution;
                if best.is_none_or(|b| cost < b.0) {
                    best = Some((cost, n));
                }
            }
            // Dijkstra's field always has a strictly closer neighbour; guard anyway.
            match best {
                Some((_, n)) if field[n] < field[c] => {
                    cells.push(n);
                    c = n;
                }
                _ => return None,
            }
        }
        // Pull the string over a, the cell centres, b: from each corner, go straight to
        // the farthest point of the sequence that a free segment reaches. `a` and `b`
        // are joined to their own cells' centres when nothing farther is free.
        let mut seq = Vec::with_capacity(cells.len() + 2);
        seq.push(a);
        seq.extend(cells.iter().map(|&c| self.centre(c)));
        seq.push(b);
        seq.dedup();
        let mut out = vec![a];
        let mut i = 0;
        while i + 1 < seq.len() {
            let mut j = i + 1;
            while j + 1 < seq.len() && self.line_free(seq[i], seq[j + 1]) {
                j += 1;
            }
            out.push(seq[j]);
            i = j;
        }
        Some(out)
    }

    /// Whether the cell containing `p` is free.
    pub fn free_at(&self, p: [f64; 2]) -> bool {
        self.cell(p[0], p[1]).is_some_and(|c| self.free[c])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn room_with_wall() -> FreeGrid {
        // A 4 × 2 m room split at x = 2 by a wall from y = 0 to y = 1.5.
        FreeGrid::new([4.0, 2.0], 0.05, |x, y| !((x - 2.0).abs() < 0.1 && y < 1.5))
    }

    fn length(p: &[[f64; 2]]) -> f64 {
        p.windows(2)
            .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
            .sum()
    }

    #[test]
    fn a_clear_line_is_one_segment() {
        let g = FreeGrid::new([4.0, 4.0], 0.05, |_, _| true);
        let p = g.path([0.5, 0.5], [3.5, 2.5]).unwrap();
        assert_eq!(p, vec![[0.5, 0.5], [3.5, 2.5]]);
    }

    #[test]
    fn the_path_round_a_wall_is_free_and_near_the_geodesic() {
        let g = room_with_wall();
        let (a, b) = ([1.0, 0.5], [3.0, 0.5]);
        let p = g.path(a, b).unwrap();
        assert_eq!((p[0], p[p.len() - 1]), (a, b));
        assert!(p.len() >= 3, "it turns round the wall's end: {p:?}");
        for w in p.windows(2) {
            assert!(g.line_free(w[0], w[1]), "segment {w:?} is not free");
        }
        let d = g.distance(a, b).unwrap();
        let l = length(&p);
        assert!(l <= d * 1.01 && l >= d * 0.9, "path {l} m, geodesic {d} m");
    }

    #[test]
    fn no_path_between_disconnected_parts() {
        let g = FreeGrid::new([4.0, 2.0], 0.1, |x, _| (x - 2.0).abs() > 0.2);
        assert!(g.path([1.0, 1.0], [3.0, 1.0]).is_none());
        assert!(g.path([1.0, 1.0], [9.0, 1.0]).is_none(), "outside the grid");
    }
}
