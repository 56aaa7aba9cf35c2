//! Shortest free paths for the robot's centre, exactly, without a grid.
//!
//! The robot's centre must keep its radius r from every obstacle: each obstacle grown by
//! r is a rounded polygon, which is replaced here by the polygon circumscribing it (its
//! arcs cut into steps of at most 22.5°, so it is at most 2 % of r larger), grown by
//! r − [`SLACK`] so that a robot pressed into a wall (the world forgives 5 mm) still sees
//! out. In that polygonal free space a shortest path is straight, or bends only at the
//! polygons' vertices, so the visibility graph of the vertices holds every shortest path:
//! a centre's distance field is its distance to each vertex (Dijkstra from the vertices
//! it sees), computed once per cell; the distance from a point p is then |p − c| if p
//! sees c, else the least |p − v| + field(v) over the vertices v that p sees. Only the
//! vertices where the line from p touches its obstacle without entering it (a tangent:
//! both neighbours on one side) can be a shortest path's first bend, so a rate map
//! takes the least over those ([`Geodesic::tangents`]): two per obstacle instead of all
//! the vertices p sees.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::error::CellError;
use crate::shadow::Sight;
use crate::shapes::{cross, dist, sub, Polygon, Shapes, P2};

/// How much less than the robot's radius the obstacles are grown by (m): the world lets
/// a robot sink 5 mm into a wall, and its centre must still see out.
pub const SLACK: f64 = 0.006;

/// The largest arc (rad) one edge of a grown polygon replaces.
const MAX_ARC: f64 = std::f64::consts::PI / 8.0;

/// The most vertices a visibility graph may hold (16 per wall, so about 128 walls);
/// beyond, `geodesic` is refused and `line_of_sight` suggested.
pub const MAX_VERTICES: usize = 2048;

/// The grown obstacles and the visibility graph of their free vertices.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Geodesic {
    /// The obstacles grown by the robot's radius less [`SLACK`].
    pub obstacles: Vec<Polygon>,
    /// The free vertices (m).
    pub vertices: Vec<P2>,
    /// For each vertex, the vertices it sees and their distance.
    links: Vec<Vec<(u32, f64)>>,
    /// Per obstacle, per vertex: its index in `vertices`, or [`NOT_FREE`].
    index: Vec<Vec<u32>>,
}

/// The index of an obstacle's vertex that is not a path vertex (inside another
/// obstacle or outside the room).
const NOT_FREE: u32 = u32::MAX;

/// `p` grown by `r` (circumscribed).
fn grow(p: &Polygon, r: f64) -> Polygon {
    let n = p.vertices.len();
    let normal = |i: usize| {
        let e = sub(p.vertices[(i + 1) % n], p.vertices[i]);
        e[1].atan2(e[0]) - std::f64::consts::FRAC_PI_2
    };
    let mut out = Vec::new();
    for j in 0..n {
        let a_in = normal((j + n - 1) % n);
        let turn = (normal(j) - a_in).rem_euclid(std::f64::consts::TAU);
        let k = (turn / MAX_ARC).ceil().max(1.0) as usize;
        let step = turn / k as f64;
        let rho = r / (step / 2.0).cos();
        let v = p.vertices[j];
        for i in 0..k {
            let a = a_in + (i as f64 + 0.5) * step;
            out.push([v[0] + rho * a.cos(), v[1] + rho * a.sin()]);
        }
    }
    Polygon::new(out)
}

/// A disc of radius `r` at `c` as the circumscribed 16-gon.
fn disc(c: P2, r: f64) -> Polygon {
    let k = 16;
    let step = std::f64::consts::TAU / k as f64;
    let rho = r / (step / 2.0).cos();
    Polygon::new(
        (0..k)
            .map(|i| {
                let a = (i as f64 + 0.5) * step;
                [c[0] + rho * a.cos(), c[1] + rho * a.sin()]
            })
            .collect(),
    )
}

/// Whether, from vertex `m` of polygon `q`, the direction to `t` enters `q`.
fn enters(q: &Polygon, m: usize, t: P2) -> bool {
    let n = q.vertices.len();
    let p = q.vertices[m];
    let (prev, next) = (q.vertices[(m + n - 1) % n], q.vertices[(m + 1) % n]);
    let d = sub(t, p);
    cross(sub(next, p), d) > 0.0 && cross(d, sub(prev, p)) > 0.0
}

#[derive(PartialEq)]
struct Item(f64, u32);
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        // A min-heap on distance, ties by index: the same order on every run.
        o.0.total_cmp(&self.0).then_with(|| o.1.cmp(&self.1))
    }
}

impl Geodesic {
    /// The grown obstacles of `shapes` and their visibility graph.
    pub fn new(shapes: &Shapes) -> Result<Self, CellError> {
        let r = (shapes.robot_radius - SLACK).max(0.0);
        let mut obstacles: Vec<Polygon> = shapes.polygons.iter().map(|p| grow(p, r)).collect();
        obstacles.extend(shapes.discs.iter().map(|d| disc(d.centre, d.radius + r)));
        let [w, h] = shapes.size;
        let mut vertices = Vec::new();
        let mut owner = Vec::new();
        let mut index: Vec<Vec<u32>> = obstacles
            .iter()
            .map(|q| vec![NOT_FREE; q.vertices.len()])
            .collect();
        for (j, q) in obstacles.iter().enumerate() {
            for (m, &v) in q.vertices.iter().enumerate() {
                let inside = v[0] >= r && v[1] >= r && v[0] <= w - r && v[1] <= h - r;
                let free = inside
                    && obstacles
                        .iter()
                        .enumerate()
                        .all(|(i, o)| i == j || !o.contains(v));
                if free {
                    index[j][m] = vertices.len() as u32;
                    vertices.push(v);
                    owner.push((j, m));
                }
            }
        }
        if vertices.len() > MAX_VERTICES {
            return Err(CellError::new(
                "wall_geometry",
                format!(
                    "geodesic distances in this arena need {} path vertices, more than the \
                     {MAX_VERTICES} allowed; use \"line_of_sight\"",
                    vertices.len()
                ),
            ));
        }
        let mut links = vec![Vec::new(); vertices.len()];
        let mut sight = Sight::default();
        for a in 0..vertices.len() {
            sight.look(vertices[a], &obstacles, &[], f64::INFINITY, None);
            let (ja, ma) = owner[a];
            for b in a + 1..vertices.len() {
                let (jb, mb) = owner[b];
                let (pa, pb) = (vertices[a], vertices[b]);
                let rel = sub(pb, pa);
                if enters(&obstacles[ja], ma, pb)
                    || enters(&obstacles[jb], mb, pa)
                    || sight.hides(rel[0] as f32, rel[1] as f32)
                {
                    continue;
                }
                let d = dist(pa, pb);
                links[a].push((b as u32, d));
                links[b].push((a as u32, d));
            }
        }
        Ok(Self {
            obstacles,
            vertices,
            links,
            index,
        })
    }

    /// The vertices seen from `p` and their distance, into `out` (`sight` is left
    /// looking from `p`, to test the centres with [`Geodesic::sees`]).
    pub fn visible(&self, p: P2, sight: &mut Sight, out: &mut Vec<(u32, f32)>) {
        sight.look(p, &self.obstacles, &[], f64::INFINITY, None);
        out.clear();
        for (i, &v) in self.vertices.iter().enumerate() {
            let rel = sub(v, p);
            if !sight.hides(rel[0] as f32, rel[1] as f32) {
                out.push((i as u32, dist(p, v) as f32));
            }
        }
    }

    /// The vertices seen from `p` where the line from `p` is tangent to their obstacle
    /// (both neighbours on one side of it, or on it), with their distance, into `out`;
    /// `sight` is left looking from `p`. A shortest path from `p` that bends first bends
    /// at one of these (at any other vertex it could be shortened by cutting the
    /// corner), so the least of `|p − v| + field(v)` over them is the least over all of
    /// [`Geodesic::visible`], a subset of it, found without testing every vertex against
    /// every shadow. Returns false (and `out` is to be ignored) when `p` is inside or on
    /// an obstacle, where the tangents are not defined: use [`Geodesic::visible`].
    pub fn tangents(&self, p: P2, sight: &mut Sight, out: &mut Vec<(u32, f32)>) -> bool {
        sight.look(p, &self.obstacles, &[], f64::INFINITY, None);
        out.clear();
        if sight.shadows() != self.obstacles.len() {
            return false;
        }
        for (q, index) in self.obstacles.iter().zip(&self.index) {
            let n = q.vertices.len();
            for (m, (&v, &i)) in q.vertices.iter().zip(index).enumerate() {
                if i == NOT_FREE {
                    continue;
                }
                let d = sub(v, p);
                let prev = cross(d, sub(q.vertices[(m + n - 1) % n], v));
                let next = cross(d, sub(q.vertices[(m + 1) % n], v));
                if (prev < 0.0 && next > 0.0) || (prev > 0.0 && next < 0.0) {
                    continue;
                }
                if !sight.hides(d[0] as f32, d[1] as f32) {
                    out.push((i, dist(p, v) as f32));
                }
            }
        }
        true
    }

    /// The distance field of centre `c`: its shortest free path to every vertex (m;
    /// infinite where none).
    pub fn field(&self, c: P2) -> Vec<f64> {
        let mut d = vec![f64::INFINITY; self.vertices.len()];
        let mut sight = Sight::default();
        let mut seen = Vec::new();
        self.visible(c, &mut sight, &mut seen);
        let mut heap = BinaryHeap::new();
        for &(v, _) in &seen {
            let l = dist(c, self.vertices[v as usize]);
            if l < d[v as usize] {
                d[v as usize] = l;
                heap.push(Item(l, v));
            }
        }
        while let Some(Item(l, v)) = heap.pop() {
            if l > d[v as usize] {
                continue;
            }
            for &(u, w) in &self.links[v as usize] {
                let nl = l + w;
                if nl < d[u as usize] {
                    d[u as usize] = nl;
                    heap.push(Item(nl, u));
                }
            }
        }
        d
    }

    /// The shortest free path from `a` to `b` (m), or infinity when they are not
    /// connected: straight if `a` sees `b`, else through the vertices.
    pub fn distance(&self, a: P2, b: P2) -> f64 {
        let mut sight = Sight::default();
        let mut seen = Vec::new();
        self.visible(a, &mut sight, &mut seen);
        let rel = sub(b, a);
        if !sight.hides(rel[0] as f32, rel[1] as f32) {
            return dist(a, b);
        }
        let field = self.field(b);
        seen.iter()
            .map(|&(v, l)| l as f64 + field[v as usize])
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grown_boxes_circumscribe_their_rounded_shape() {
        let b = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 0.1], [0.0, 0.1]]);
        let g = grow(&b, 0.2);
        // Four corners of 90°, four edges each.
        assert_eq!(g.vertices.len(), 16);
        for v in &g.vertices {
            let d = b.distance(*v);
            assert!(
                d >= 0.2 - 1e-12 && d <= 0.2 / (MAX_ARC / 2.0).cos() + 1e-12,
                "{d}"
            );
        }
        // Every point at distance 0.2 from the box (found by bisection along a ray from
        // its centre) is on the grown polygon or inside it, and close to its boundary.
        for k in 0..360 {
            let a = (k as f64).to_radians();
            let at = |t: f64| [0.5 + t * a.cos(), 0.05 + t * a.sin()];
            let (mut lo, mut hi) = (0.0, 2.0);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if b.distance(at(mid)) > 0.2 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let q = at(lo);
            assert!(!g.contains(at(2.0)));
            assert!(g.contains(at(lo - 1e-9)) || g.distance(q) < 1e-9, "{q:?}");
            assert!(g.distance(q) < 0.2 * 0.02, "{q:?}");
        }
    }
}
