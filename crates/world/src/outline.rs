//! Polygon outlines: `arena.outline = [[x, y], ...]`, a simple polygon whose edges carry
//! the outer wall, so that an L-shaped or irregular room needs no sealing walls.
//!
//! The rectangle `arena.size` stays the arena's frame (grids, figures, bounds); the
//! outline's wall replaces the rectangle's. Each outline edge is a cuboid outside the room
//! with its inner face exactly on the edge, seen from inside only, like a side of the
//! rectangle's outer wall.

use crate::config::ArenaConfig;
use crate::error::{Error, Result};
use crate::limits::{MAX_ITEMS, MIN_FEATURE};

/// One edge of the outline's wall: its inner face runs from `from` along `dir` for
/// `length` (counter-clockwise, the room on its left), and the cuboid behind it, of
/// half extents `half`, is centred at `centre` and turned by `angle` (rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutlineEdge {
    /// Start of the inner face (m).
    pub from: [f64; 2],
    /// Unit direction of the inner face.
    pub dir: [f64; 2],
    /// Length of the inner face (m).
    pub length: f64,
    /// Centre of the cuboid (m).
    pub centre: [f64; 2],
    /// Half length and half thickness of the cuboid (m).
    pub half: [f64; 2],
    /// Rotation of the cuboid (rad).
    pub angle: f64,
}

/// Twice the signed area of a polygon (positive when counter-clockwise).
fn twice_area(p: &[[f64; 2]]) -> f64 {
    (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

/// The outline's vertices counter-clockwise (the file may give them either way).
pub fn counter_clockwise(outline: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p = outline.to_vec();
    if twice_area(&p) < 0.0 {
        p.reverse();
    }
    p
}

/// Whether `q` lies inside the polygon (even-odd rule; points on an edge count as inside).
pub fn contains(outline: &[[f64; 2]], q: [f64; 2]) -> bool {
    let n = outline.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (outline[i], outline[(i + 1) % n]);
        if crate::geometry::point_segment_distance(q, a, b) < 1e-9 {
            return true;
        }
        if (a[1] > q[1]) != (b[1] > q[1]) {
            let x = a[0] + (q[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if q[0] < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// The cross product of (b − a) and (c − a).
fn cross(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Whether the closed segments ab and cd share a point.
fn segments_meet(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (d1, d2) = (cross(c, d, a), cross(c, d, b));
    let (d3, d4) = (cross(a, b, c), cross(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        crate::geometry::point_segment_distance(r, p, q) < 1e-9
    };
    on(c, d, a) || on(c, d, b) || on(a, b, c) || on(a, b, d)
}

/// Checks `arena.outline`: at least three finite vertices inside `arena.size`, edges at
/// least [`MIN_FEATURE`] long, a simple polygon (no edge meets another but its
/// neighbours at their shared vertex) with an area.
pub(crate) fn validate_outline(cfg: &ArenaConfig) -> Result<()> {
    let Some(outline) = &cfg.arena.outline else {
        return Ok(());
    };
    let size = cfg.arena.size;
    let n = outline.len();
    if n < 3 {
        return Err(Error::arena(
            "arena.outline",
            format!("a polygon needs at least 3 vertices, got {n}"),
        ));
    }
    if n > MAX_ITEMS {
        return Err(Error::arena(
            "arena.outline",
            format!("at most {MAX_ITEMS} vertices, got {n}"),
        ));
    }
    for (i, p) in outline.iter().enumerate() {
        for (k, &c) in p.iter().enumerate() {
            if !c.is_finite() {
                return Err(Error::arena(
                    format!("arena.outline[{i}][{k}]"),
                    format!("must be finite, got {c}"),
                ));
            }
            if !(0.0..=size[k]).contains(&c) {
                return Err(Error::arena(
                    format!("arena.outline[{i}][{k}]"),
                    format!("{c} m lies outside the arena (0 to {} m)", size[k]),
                ));
            }
        }
    }
    for i in 0..n {
        let (a, b) = (outline[i], outline[(i + 1) % n]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        if len < MIN_FEATURE {
            return Err(Error::arena(
                format!("arena.outline[{}]", (i + 1) % n),
                format!(
                    "the edge from vertex {i} is {len} m long; at least {MIN_FEATURE} m \
                     (repeat no vertex)"
                ),
            ));
        }
    }
    for i in 0..n {
        for j in i + 1..n {
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            let (a, b) = (outline[i], outline[(i + 1) % n]);
            let (c, d) = (outline[j], outline[(j + 1) % n]);
            let meet = if adjacent {
                // Neighbours share one vertex; they must not fold back onto each other.
                let (p, shared, q) = if j == i + 1 { (a, b, d) } else { (b, a, c) };
                cross(p, shared, q).abs() < 1e-12
                    && (q[0] - shared[0]) * (p[0] - shared[0])
                        + (q[1] - shared[1]) * (p[1] - shared[1])
                        > 0.0
            } else {
                segments_meet(a, b, c, d)
            };
            if meet {
                return Err(Error::arena(
                    "arena.outline",
                    format!(
                        "not a simple polygon: edge {i} (from vertex {i}) meets edge {j} \
                         (from vertex {j})"
                    ),
                ));
            }
        }
    }
    if twice_area(outline).abs() / 2.0 < MIN_FEATURE * MIN_FEATURE {
        return Err(Error::arena("arena.outline", "the polygon has no area"));
    }
    Ok(())
}

/// Checks that a point given by a field lies inside the outline, if there is one.
pub(crate) fn check_inside(cfg: &ArenaConfig, field: &str, p: [f64; 2]) -> Result<()> {
    match &cfg.arena.outline {
        Some(o) if !contains(o, p) => Err(Error::arena(
            field,
            format!("({}, {}) lies outside arena.outline", p[0], p[1]),
        )),
        _ => Ok(()),
    }
}

/// The outline's wall, edge by edge (counter-clockwise), each cuboid `thickness` thick
/// and, at a convex corner, long enough to close the corner behind the faces.
pub fn edges(outline: &[[f64; 2]], thickness: f64) -> Vec<OutlineEdge> {
    let p = counter_clockwise(outline);
    let n = p.len();
    let convex = |i: usize| cross(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) > 0.0;
    (0..n)
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % n]);
            let length = (b[0] - a[0]).hypot(b[1] - a[1]);
            let dir = [(b[0] - a[0]) / length, (b[1] - a[1]) / length];
            // Extended behind a convex corner only: at a reflex one it would enter the room.
            let back = if convex(i) { thickness } else { 0.0 };
            let ahead = if convex((i + 1) % n) { thickness } else { 0.0 };
            let mid = (ahead - back) / 2.0;
            // The room is on the left: the cuboid lies to the right of the face.
            let out = [dir[1], -dir[0]];
            let centre = [
                (a[0] + b[0]) / 2.0 + dir[0] * mid + out[0] * thickness / 2.0,
                (a[1] + b[1]) / 2.0 + dir[1] * mid + out[1] * thickness / 2.0,
            ];
            OutlineEdge {
                from: a,
                dir,
                length,
                centre,
                half: [(length + back + ahead) / 2.0, thickness / 2.0],
                angle: dir[1].atan2(dir[0]),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const L: [[f64; 2]; 6] = [
        [0.0, 0.0],
        [4.0, 0.0],
        [4.0, 2.0],
        [2.0, 2.0],
        [2.0, 4.0],
        [0.0, 4.0],
    ];

    #[test]
    fn an_l_room_contains_its_arms_and_not_its_cut_quadrant() {
        assert!(contains(&L, [1.0, 3.0]));
        assert!(contains(&L, [3.0, 1.0]));
        assert!(contains(&L, [2.0, 3.0])); // on an edge
        assert!(!contains(&L, [3.0, 3.0]));
        assert!(!contains(&L, [5.0, 1.0]));
    }

    #[test]
    fn either_winding_gives_the_same_counter_clockwise_edges() {
        let mut cw = L.to_vec();
        cw.reverse();
        assert!(twice_area(&counter_clockwise(&cw)) > 0.0);
        // The L's area: 4 × 4 less the 2 × 2 quadrant.
        assert!((twice_area(&L) / 2.0 - 12.0).abs() < 1e-12);
    }

    #[test]
    fn edges_lie_outside_and_close_the_convex_corners_only() {
        let e = edges(&L, 0.1);
        assert_eq!(e.len(), 6);
        // Edge 0 runs along y = 0 from (0, 0), the cuboid below it, extended by 0.1 m
        // at both (convex) ends: half length (4 + 0.2) / 2, centre (2, -0.05).
        assert_eq!(e[0].from, [0.0, 0.0]);
        assert!((e[0].half[0] - 2.1).abs() < 1e-12);
        assert!((e[0].centre[0] - 2.0).abs() < 1e-12 && (e[0].centre[1] + 0.05).abs() < 1e-12);
        // Edge 2 runs (4, 2) → (2, 2), ending at the reflex corner: extended at its
        // (convex) start only, so its cuboid spans x from 2.0 to 4.1.
        let (c, h) = (e[2].centre, e[2].half);
        assert!((c[0] - h[0] - 2.0).abs() < 1e-12, "{c:?} {h:?}");
        assert!((c[0] + h[0] - 4.1).abs() < 1e-12);
        assert!((c[1] - 2.05).abs() < 1e-12); // above the edge: outside the room
    }

    fn arena(outline: Vec<[f64; 2]>) -> ArenaConfig {
        let mut cfg: ArenaConfig =
            ArenaConfig::from_toml("[arena]\nsize = [4.0, 4.0]\n").expect("a valid arena");
        cfg.arena.outline = Some(outline);
        cfg
    }

    #[test]
    fn bad_outlines_name_the_vertex_or_the_edges() {
        let err = |o: Vec<[f64; 2]>| validate_outline(&arena(o)).unwrap_err().to_string();
        assert!(err(vec![[0.0, 0.0], [1.0, 0.0]]).contains("at least 3 vertices"));
        assert!(err(vec![[0.0, 0.0], [5.0, 0.0], [0.0, 1.0]]).contains("arena.outline[1][0]"));
        assert!(err(vec![[0.0, 0.0], [f64::NAN, 0.0], [0.0, 1.0]]).contains("finite"));
        // A bow tie crosses itself.
        let bow = vec![[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]];
        assert!(err(bow).contains("not a simple polygon"));
        // A repeated vertex is an edge of no length.
        let rep = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
        assert!(err(rep).contains("arena.outline[2]"));
        // Collinear vertices have no area.
        assert!(err(vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).contains("simple"));
        assert!(validate_outline(&arena(L.to_vec())).is_ok());
    }
}
