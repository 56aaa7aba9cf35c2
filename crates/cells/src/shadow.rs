//! Lines of sight from one point to many: each convex obstacle casts a shadow from the
//! viewpoint (the cone between its two silhouette vertices, beyond the chord that joins
//! them), and a target is hidden when it lies in a shadow. Finding the silhouettes
//! costs one pass over the obstacles' vertices per viewpoint; testing a target then
//! costs three cross products per obstacle, in f32, in loops over the targets that
//! vectorise. Discs are tested exactly (the distance from their centre to the sight
//! line).

use crate::shapes::{cross, sub, Disc, Polygon, P2};

/// The shadow of one convex polygon from a viewpoint, in coordinates relative to it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shadow {
    /// The silhouette vertex with the rest of the polygon counter-clockwise of it.
    right: [f32; 2],
    /// The silhouette vertex with the rest of the polygon clockwise of it.
    left: [f32; 2],
    /// `left − right`.
    chord: [f32; 2],
}

impl Shadow {
    /// The shadow of `q` seen from `p`, or `None` when `p` is inside or on it (then it
    /// hides nothing: a viewpoint is never inside an obstacle except by a rounding).
    pub fn of(q: &Polygon, p: P2) -> Option<Self> {
        if !q.vertices.iter().enumerate().all(|(i, &a)| {
            let b = q.vertices[(i + 1) % q.vertices.len()];
            cross(sub(b, a), sub(p, a)) >= 0.0
        }) {
            // Outside: find the two silhouette vertices.
            let mut right = q.vertices[0];
            let mut left = q.vertices[0];
            for &v in &q.vertices[1..] {
                if cross(sub(right, p), sub(v, p)) < 0.0 {
                    right = v;
                }
                if cross(sub(left, p), sub(v, p)) > 0.0 {
                    left = v;
                }
            }
            let r = [(right[0] - p[0]) as f32, (right[1] - p[1]) as f32];
            let l = [(left[0] - p[0]) as f32, (left[1] - p[1]) as f32];
            return Some(Self {
                right: r,
                left: l,
                chord: [l[0] - r[0], l[1] - r[1]],
            });
        }
        None
    }

    /// Whether the target at `(x, y)` (relative to the viewpoint) lies in this shadow:
    /// strictly inside the cone and strictly beyond the chord. A target on the polygon's
    /// near side, or touching a silhouette ray, is seen.
    #[inline(always)]
    pub fn hides(&self, x: f32, y: f32) -> bool {
        // `&`, not `&&`: no branch, so that loops over targets vectorise.
        let in_cone = (self.right[0] * y - self.right[1] * x > 0.0)
            & (x * self.left[1] - y * self.left[0] > 0.0);
        // The viewpoint (the origin) is on the negative side of right → left.
        let beyond = self.chord[0] * (y - self.right[1]) - self.chord[1] * (x - self.right[0]);
        let origin = self.chord[0] * (-self.right[1]) - self.chord[1] * (-self.right[0]);
        in_cone & (beyond * origin < 0.0)
    }
}

/// A disc as an occluder, relative to a viewpoint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Round {
    centre: [f32; 2],
    radius2: f32,
}

impl Round {
    /// Disc `d` seen from `p`.
    pub fn of(d: &Disc, p: P2) -> Self {
        Self {
            centre: [(d.centre[0] - p[0]) as f32, (d.centre[1] - p[1]) as f32],
            radius2: (d.radius * d.radius) as f32,
        }
    }

    /// Whether the sight line from the viewpoint to `(x, y)` passes through the disc.
    #[inline(always)]
    pub fn hides(&self, x: f32, y: f32) -> bool {
        let len2 = x * x + y * y;
        let t = if len2 > 0.0 {
            ((self.centre[0] * x + self.centre[1] * y) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (ex, ey) = (self.centre[0] - t * x, self.centre[1] - t * y);
        ex * ex + ey * ey < self.radius2
    }
}

/// Every occluder seen from one viewpoint.
#[derive(Clone, Debug, Default)]
pub struct Sight {
    /// The viewpoint (m).
    pub origin: P2,
    shadows: Vec<Shadow>,
    rounds: Vec<Round>,
}

impl Sight {
    /// Sets the viewpoint to `p` with `polygons` and `discs` as occluders, keeping only
    /// those whose bounding box comes within `reach` of `p` (nothing farther can hide a
    /// target within `reach`). Disc `skip` is left out.
    pub fn look(
        &mut self,
        p: P2,
        polygons: &[Polygon],
        discs: &[Disc],
        reach: f64,
        skip: Option<usize>,
    ) {
        self.origin = p;
        self.shadows.clear();
        self.rounds.clear();
        for q in polygons {
            if q.bbox_distance(p) <= reach {
                if let Some(s) = Shadow::of(q, p) {
                    self.shadows.push(s);
                }
            }
        }
        for (i, d) in discs.iter().enumerate() {
            if Some(i) != skip && crate::shapes::dist(p, d.centre) - d.radius <= reach {
                self.rounds.push(Round::of(d, p));
            }
        }
    }

    /// How many polygons cast a shadow (those within reach that the viewpoint is not
    /// inside or on).
    pub fn shadows(&self) -> usize {
        self.shadows.len()
    }

    /// Whether nothing occludes.
    pub fn is_clear(&self) -> bool {
        self.shadows.is_empty() && self.rounds.is_empty()
    }

    /// Whether the target at `(x, y)` (relative to the viewpoint) is hidden.
    #[inline]
    pub fn hides(&self, x: f32, y: f32) -> bool {
        self.shadows.iter().any(|s| s.hides(x, y)) || self.rounds.iter().any(|r| r.hides(x, y))
    }

    /// Clears `visible[i]` for every target `(dx[i], dy[i])` (relative to the viewpoint)
    /// that is hidden: one pass per occluder, each a loop over the targets.
    pub fn mask(&self, dx: &[f32], dy: &[f32], visible: &mut [bool]) {
        mask(self, dx, dy, visible)
    }

    #[inline(always)]
    fn mask_in(&self, dx: &[f32], dy: &[f32], visible: &mut [bool]) {
        for s in &self.shadows {
            for ((v, &x), &y) in visible.iter_mut().zip(dx).zip(dy) {
                *v &= !s.hides(x, y);
            }
        }
        for r in &self.rounds {
            for ((v, &x), &y) in visible.iter_mut().zip(dx).zip(dy) {
                *v &= !r.hides(x, y);
            }
        }
    }
}

crate::wide_fn!(fn mask(sight: &Sight, dx: &[f32], dy: &[f32], visible: &mut [bool]) => mask_body);

#[inline(always)]
fn mask_body(sight: &Sight, dx: &[f32], dy: &[f32], visible: &mut [bool]) {
    sight.mask_in(dx, dy, visible)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::segment_crosses;

    #[test]
    fn shadows_agree_with_segment_tests() {
        let wall = Polygon::new(vec![[1.0, -0.5], [1.2, -0.5], [1.2, 0.5], [1.0, 0.5]]);
        let disc = Disc {
            centre: [0.0, 1.0],
            radius: 0.2,
        };
        let p = [0.0, 0.0];
        let mut sight = Sight::default();
        sight.look(p, std::slice::from_ref(&wall), &[disc], f64::INFINITY, None);
        let mut k = 0;
        for i in 0..40 {
            for j in 0..40 {
                let c = [-2.0 + 0.1037 * i as f64, -2.0 + 0.1041 * j as f64];
                if wall.contains(c) || crate::shapes::dist(c, disc.centre) < disc.radius {
                    continue;
                }
                let want = segment_crosses(&wall, p, c)
                    || crate::shapes::point_segment(disc.centre, p, c) < disc.radius;
                assert_eq!(sight.hides(c[0] as f32, c[1] as f32), want, "{c:?}");
                k += want as usize;
            }
        }
        assert!(k > 20, "only {k} hidden targets");
    }
}
