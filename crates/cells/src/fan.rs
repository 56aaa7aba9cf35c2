//! A fan of rays from one point: the distance to the first boundary along each of `n`
//! evenly spaced directions. The rays are those rapier would cast against the world's
//! colliders (the tests compare them with the world's query pipeline), but they are
//! traced obstacle by obstacle: each edge facing the point, and each disc, covers a
//! range of ray directions, found from its two endpoints' angles, and only those rays
//! are intersected with it. So a point costs the rays its near obstacles cover, not
//! rays × obstacles, and obstacles farther than `reach` are never looked at; of an
//! edge, only the rays that meet it within `reach` are cast.

use std::f64::consts::{PI, TAU};

use crate::shapes::{cross, dist, dot, sub, Shapes, P2};

/// Evenly spaced directions: ray `k` points at `offset + k · 2π / n`, `offset` given
/// per cast (0 for a fan fixed in the room, the heading for one fixed to the robot).
#[derive(Clone, Debug, PartialEq)]
pub struct Fan {
    /// Number of rays.
    pub n: usize,
    /// `cos` of each ray's direction at offset 0.
    cos: Vec<f64>,
    /// `sin` of each ray's direction at offset 0.
    sin: Vec<f64>,
}

/// A fan turned by an offset: the rays' directions.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Rays {
    offset: f64,
    cos: Vec<f64>,
    sin: Vec<f64>,
    best: Vec<f64>,
}

impl Fan {
    /// `n` rays.
    pub fn new(n: usize) -> Self {
        let step = TAU / n as f64;
        let (sin, cos) = (0..n).map(|k| (k as f64 * step).sin_cos()).unzip();
        Self { n, cos, sin }
    }

    /// The rays turned by `offset` (rad), into `rays`.
    pub fn turn(&self, offset: f64, rays: &mut Rays) {
        rays.offset = offset;
        let (s, c) = offset.sin_cos();
        rays.cos.clear();
        rays.sin.clear();
        for (&ck, &sk) in self.cos.iter().zip(&self.sin) {
            rays.cos.push(c * ck - s * sk);
            rays.sin.push(s * ck + c * sk);
        }
    }

    /// The angle between two rays (rad).
    pub fn step(&self) -> f64 {
        TAU / self.n as f64
    }

    /// The rays whose direction lies in the arc from `a` counter-clockwise to `b`
    /// (`b − a` in [0, 2π)), as an iterator of ray indices.
    fn arc(&self, offset: f64, a: f64, b: f64) -> impl Iterator<Item = usize> + '_ {
        let step = self.step();
        // A hair wider than the arc, so that a ray through an endpoint is not lost.
        let from = ((a - offset) / step - 1e-9).ceil();
        let span = (b - a).rem_euclid(TAU);
        let to = ((a - offset + span) / step + 1e-9).floor();
        let n = self.n as i64;
        (from as i64..=to as i64).map(move |k| k.rem_euclid(n) as usize)
    }

    /// Distances (m) from `p` to the first boundary along every ray of `rays` (this fan
    /// turned by [`Fan::turn`]), into `out` (resized to `n`): `f32::INFINITY` where
    /// nothing lies within `reach`. `p` must be outside every obstacle (a robot's centre
    /// always is).
    pub fn cast(&self, shapes: &Shapes, p: P2, reach: f64, rays: &mut Rays, out: &mut Vec<f32>) {
        let offset = rays.offset;
        let mut best = std::mem::take(&mut rays.best);
        best.clear();
        best.resize(self.n, f64::INFINITY);
        let polygons = shapes.polygons.iter().chain(&shapes.outer);
        for q in polygons {
            if q.bbox_distance(p) > reach {
                continue;
            }
            for (a, b) in q.edges() {
                let e = sub(b, a);
                // Only the edges facing p (it is on their outer side) can be hit first.
                if cross(e, sub(p, a)) >= 0.0 {
                    continue;
                }
                let (pa, pb) = (sub(a, p), sub(b, p));
                let denom_base = cross(pa, e);
                // Seen from outside, a counter-clockwise polygon's facing edge runs
                // clockwise: from b's direction counter-clockwise to a's; only the rays
                // that meet its line within reach are cast.
                let Some((from, to)) = within(pa, pb, e, denom_base, reach) else {
                    continue;
                };
                for k in self.arc(offset, from, to) {
                    let d = [rays.cos[k], rays.sin[k]];
                    let den = cross(d, e);
                    if den == 0.0 {
                        continue;
                    }
                    // p + t d = a + s e  ⇒  t = cross(a − p, e) / cross(d, e).
                    let t = denom_base / den;
                    if t >= 0.0 && t < best[k] {
                        best[k] = t;
                    }
                }
            }
        }
        for c in &shapes.discs {
            let rel = sub(c.centre, p);
            let l = dist(c.centre, p);
            if l - c.radius > reach || l <= c.radius {
                continue;
            }
            let half = (c.radius / l).asin();
            let mid = rel[1].atan2(rel[0]);
            let c2 = dot(rel, rel) - c.radius * c.radius;
            for k in self.arc(offset, mid - half, mid + half) {
                let b = rays.cos[k] * rel[0] + rays.sin[k] * rel[1];
                let disc = b * b - c2;
                if disc < 0.0 {
                    continue;
                }
                let t = b - disc.sqrt();
                if t >= 0.0 && t < best[k] {
                    best[k] = t;
                }
            }
        }
        out.clear();
        out.extend(
            best.iter()
                .map(|&t| if t <= reach { t as f32 } else { f32::INFINITY }),
        );
        rays.best = best;
    }
}

/// The arc of directions (from, counter-clockwise to) from p in which rays meet the
/// facing edge `e` (its ends `pa` and `pb` relative to p, `cross_pa_e` = `cross(pa, e)`)
/// at most `reach` away, a hair wider; `None` when no ray does. A ray at an angle δ
/// from the edge line's normal meets the line at `h / cos δ`, h the line's distance, so
/// the arc is the edge's own clipped to δ ≤ acos(h / reach). Rays left out would have
/// met the edge beyond reach, where the cast reports nothing anyway: the distances
/// are the same bits as with the whole arc.
fn within(pa: P2, pb: P2, e: P2, cross_pa_e: f64, reach: f64) -> Option<(f64, f64)> {
    let (ta, tb) = (pa[1].atan2(pa[0]), pb[1].atan2(pb[0]));
    if !reach.is_finite() {
        return Some((tb, ta));
    }
    // A relative margin far above the angles' rounding (1e-16), far below a ray step.
    let reach = reach * (1.0 + 1e-6) + 1e-9;
    let len2 = dot(e, e);
    let h = cross_pa_e.abs() / len2.sqrt();
    if h.is_nan() {
        return Some((tb, ta));
    }
    if h > reach {
        return None;
    }
    let half = (h / reach).acos();
    let s = dot(pa, e) / len2;
    let foot = [pa[0] - s * e[0], pa[1] - s * e[1]];
    let normal = foot[1].atan2(foot[0]);
    // The edge subtends less than π (p is strictly outside its line), and the normal
    // lies within π/2 of the edge's directions: measured from the arc's middle it is
    // within (−π, π), where it does not wrap.
    let span = (ta - tb).rem_euclid(TAU);
    let mid = tb + 0.5 * span;
    let u = (normal - mid + PI).rem_euclid(TAU) - PI + 0.5 * span;
    let (lo, hi) = ((u - half).max(0.0), (u + half).min(span));
    (lo <= hi).then_some((tb + lo, tb + hi))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::{Disc, Polygon};

    #[test]
    fn a_square_room_from_its_centre() {
        let s = Shapes {
            size: [2.0, 2.0],
            robot_radius: 0.1,
            outer: vec![
                Polygon::new(vec![[-1.0, -1.0], [3.0, -1.0], [3.0, 0.0], [-1.0, 0.0]]),
                Polygon::new(vec![[2.0, -1.0], [3.0, -1.0], [3.0, 3.0], [2.0, 3.0]]),
                Polygon::new(vec![[-1.0, 2.0], [3.0, 2.0], [3.0, 3.0], [-1.0, 3.0]]),
                Polygon::new(vec![[-1.0, -1.0], [0.0, -1.0], [0.0, 3.0], [-1.0, 3.0]]),
            ],
            discs: vec![Disc {
                centre: [1.5, 1.0],
                radius: 0.1,
            }],
            ..Shapes::default()
        };
        let fan = Fan::new(8);
        let mut rays = Rays::default();
        fan.turn(0.0, &mut rays);
        let mut d = Vec::new();
        fan.cast(&s, [1.0, 1.0], 10.0, &mut rays, &mut d);
        let r2 = 2f32.sqrt();
        let want = [0.4, r2, 1.0, r2, 1.0, r2, 1.0, r2];
        for (k, (&got, &w)) in d.iter().zip(&want).enumerate() {
            assert!((got - w).abs() < 1e-6, "ray {k}: {got} vs {w}");
        }
        fan.cast(&s, [1.0, 1.0], 0.9, &mut rays, &mut d);
        assert_eq!(d[2], f32::INFINITY);
        assert!((d[0] - 0.4).abs() < 1e-6);
        // Turned by 90°: ray 0 looks north.
        fan.turn(std::f64::consts::FRAC_PI_2, &mut rays);
        fan.cast(&s, [1.0, 1.0], 10.0, &mut rays, &mut d);
        assert!(
            (d[0] - 1.0).abs() < 1e-6 && (d[6] - 0.4).abs() < 1e-6,
            "{d:?}"
        );
    }

    #[test]
    fn casting_within_reach_keeps_the_bits_of_the_whole_fan() {
        // A 4 × 3 room, a slanted wall, a square block and a pillar.
        let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
            Polygon::new(vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
        };
        let s = Shapes {
            size: [4.0, 3.0],
            robot_radius: 0.1,
            outer: vec![
                rect(-1.0, -1.0, 5.0, 0.0),
                rect(4.0, -1.0, 5.0, 4.0),
                rect(-1.0, 3.0, 5.0, 4.0),
                rect(-1.0, -1.0, 0.0, 4.0),
            ],
            polygons: vec![
                Polygon::new(vec![[1.0, 1.0], [2.0, 2.0], [1.95, 2.05], [0.95, 1.05]]),
                rect(3.0, 0.5, 3.4, 0.9),
            ],
            discs: vec![Disc {
                centre: [2.5, 2.2],
                radius: 0.15,
            }],
            ..Shapes::default()
        };
        let fan = Fan::new(180);
        let mut rays = Rays::default();
        let (mut near, mut all) = (Vec::new(), Vec::new());
        let mut cut = 0;
        for i in 0..37 {
            for j in 0..29 {
                let p = [0.05 + 0.107 * i as f64, 0.05 + 0.1 * j as f64];
                let inside = s
                    .polygons
                    .iter()
                    .any(|q| q.distance(p) < 0.01 || q.contains(p))
                    || dist(p, [2.5, 2.2]) < 0.16;
                if inside {
                    continue;
                }
                for (turn, reach) in [(0.0, 0.7), (0.3, 1.3), (-2.0, 0.25)] {
                    fan.turn(turn, &mut rays);
                    fan.cast(&s, p, reach, &mut rays, &mut near);
                    fan.cast(&s, p, f64::INFINITY, &mut rays, &mut all);
                    for (k, (&a, &b)) in near.iter().zip(&all).enumerate() {
                        if a.is_finite() {
                            assert_eq!(a.to_bits(), b.to_bits(), "{p:?} ray {k}");
                        } else {
                            assert!(b as f64 > reach - 1e-6, "{p:?} ray {k}: {b} within {reach}");
                            cut += 1;
                        }
                    }
                }
            }
        }
        assert!(cut > 10_000, "only {cut} rays beyond reach");
    }
}
