//! The camera's own 2-D ray caster: the colliders it sees, read from rapier's collider
//! set for one frame, and each ray's nearest surfaces found by a plain loop over them.
//!
//! Why not rapier's query pipeline: a panorama casts a ray per column and layer, and each
//! cast through the pipeline pays for its generality (a BVH traversal, a filter closure
//! and a virtual call per collider, the ray moved into each shape's frame from scratch)
//! on scenes of a few dozen colliders. Here a frame moves the origin into every
//! collider's frame once; a ray skips the colliders whose bounding circle it passes
//! (four multiplications) and costs a few more for the others; one pass gives all the
//! layers of a column.
//!
//! Why the hits are rapier's bit for bit: the world makes only cuboids and balls, and for
//! those the caster repeats parry's arithmetic (`Ray::inverse_transform_by`, the slab
//! test of `Aabb::cast_local_ray`, `ray_toi_with_ball`) operation for operation, in f32;
//! other shapes go through parry's own `cast_ray`. It sees the colliders its pipeline
//! sees (enabled, passing its filter) and keeps those strictly nearer than the range.
//! Only the order rapier's BVH gives two colliders at exactly the same distance (faces
//! that coincide, as where a maze's walls meet end to end) is out of its reach: a ray
//! with such a tie is cast again through the pipeline, so that it gets rapier's choice.
//!
//! Why it cannot see stale geometry: it keeps nothing between frames. Made from the
//! collider set at the moment of the render, it sees an obstacle just added or the
//! person where it just moved, whatever code path changed them, for well under a
//! microsecond a frame.

use rapier2d::prelude::*;

use crate::ray_shapes::{ball, slab};

/// Up to this many surfaces are found along one ray by [`Caster::cast_layers`].
pub const MAX_LAYERS: usize = 4;

/// One surface a ray meets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// The collider hit.
    pub handle: ColliderHandle,
    /// Its entity id (the collider's `user_data`).
    pub entity: usize,
    /// Distance along the ray (m, the ray's direction being a unit vector), as rapier's
    /// `QueryPipeline::cast_ray` gives it.
    pub toi: f32,
}

/// The geometry of one collider, in its own frame.
#[derive(Clone, Copy)]
enum Form<'a> {
    /// A cuboid of these half extents: what the slab test needs of the origin,
    /// `mins - o` and `maxs - o` per axis (`o` the origin in the collider's frame).
    Cuboid {
        local: Vector,
        half: Vector,
        to_min: Vector,
        to_max: Vector,
    },
    /// A ball: the origin in its frame and `|o|² − r²`.
    Ball { local: Vector, c: f32 },
    /// Any other shape, cast by parry.
    Other(&'a dyn Shape, Pose),
}

/// One collider the camera sees.
#[derive(Clone, Copy)]
struct Part<'a> {
    handle: ColliderHandle,
    entity: usize,
    /// From the origin to the centre of a circle round the collider, and that circle's
    /// radius with a margin far above rounding, squared (infinite for other shapes): a
    /// ray that passes outside it cannot hit, which is cheaper to see than the cast.
    to_centre: Vector,
    reach2: f32,
    /// The collider's rotation as the unit complex number (re, im).
    re: f32,
    im: f32,
    form: Form<'a>,
}

/// The colliders seen from one origin, ready to cast rays from there.
pub struct Caster<'a> {
    origin: Vector,
    parts: Vec<Part<'a>>,
    /// The pipeline the parts come from, for rays with tied layers.
    query: QueryPipeline<'a>,
}

impl<'a> Caster<'a> {
    /// Reads every collider `query` would cast against (enabled and passing its filter:
    /// the camera's leaves out the carrying robot), and moves `origin` into each one's
    /// frame. `query`'s BVH must be current, as for any of its casts.
    pub fn new(query: &QueryPipeline<'a>, origin: Vector) -> Self {
        Self::near(query, origin, f32::INFINITY)
    }

    /// Like [`Caster::new`], reading only the colliders that may lie within `reach` of
    /// `origin` (those whose bounding circle, with its margin, comes that near, and any
    /// shape it has no circle for): for rays no longer than `reach`, the same hits, from
    /// fewer colliders. The range fans' rays are short.
    pub fn near(query: &QueryPipeline<'a>, origin: Vector, reach: f32) -> Self {
        let parts = query
            .colliders
            .iter()
            .filter(|&(h, co)| co.is_enabled() && query.filter.test(query.bodies, h, co))
            .map(|(handle, co)| {
                let pose = *co.position();
                let (re, im) = (pose.rotation.re, pose.rotation.im);
                // `Pose::inverse_transform_point`, as parry moves a ray's origin.
                let d = origin - pose.translation;
                let local = Vector::new(re * d.x + im * d.y, -im * d.x + re * d.y);
                let shape = co.shape();
                let to_centre = pose.translation - origin;
                let margin = |r: f32| {
                    let reach = r * (1.0 + 1e-4) + 1e-4 * (1.0 + to_centre.length());
                    reach * reach
                };
                let reach2 = match (shape.as_cuboid(), shape.as_ball()) {
                    (Some(c), _) => margin(c.half_extents.length()),
                    (None, Some(b)) => margin(b.radius),
                    _ => f32::INFINITY,
                };
                let form = if let Some(c) = shape.as_cuboid() {
                    let half = c.half_extents;
                    Form::Cuboid {
                        local,
                        half,
                        to_min: -half - local,
                        to_max: half - local,
                    }
                } else if let Some(b) = shape.as_ball() {
                    let c = local.length_squared() - b.radius * b.radius;
                    Form::Ball { local, c }
                } else {
                    Form::Other(shape, pose)
                };
                Part {
                    handle,
                    entity: co.user_data as usize,
                    to_centre,
                    reach2,
                    re,
                    im,
                    form,
                }
            })
            // Every point of a part lies within sqrt(reach2) of its centre; one farther
            // than `reach` from the origin (by a margin far above rounding) is out of
            // reach of every ray of that length.
            .filter(|p| {
                let far = p.to_centre.length() - p.reach2.sqrt();
                far.is_nan() || far <= reach * (1.0 + 1e-4) + 1e-4
            })
            .collect();
        Self {
            origin,
            parts,
            query: *query,
        }
    }

    /// The origin rays start from.
    pub fn origin(&self) -> Vector {
        self.origin
    }

    /// How many colliders the caster sees.
    pub fn len(&self) -> usize {
        self.parts.len()
    }

    /// Whether it sees no collider at all.
    pub fn is_empty(&self) -> bool {
        self.parts.is_empty()
    }

    /// The nearest surface along `dir` strictly within `range`, as
    /// `QueryPipeline::cast_ray(ray, range, true)` finds it.
    pub fn cast(&self, dir: Vector, range: f32) -> Option<Hit> {
        let mut out = [None; 1];
        self.cast_layers(dir, range, &mut out);
        out[0]
    }

    /// The `out.len()` nearest surfaces along `dir` strictly within `range`, one per
    /// collider, nearest first (`None` past the last): what casting again and again,
    /// each time excluding the colliders already hit, gives. Returns how many.
    pub fn cast_layers(&self, dir: Vector, range: f32, out: &mut [Option<Hit>]) -> usize {
        out.iter_mut().for_each(|h| *h = None);
        let cap = out.len();
        let (mut n, mut tied) = (0, false);
        let dd = dir.length_squared();
        for part in &self.parts {
            // Past the circle round the part, sideways or behind (scaled by |dir|²).
            let (v, r2) = (part.to_centre, part.reach2 * dd);
            let (along, across) = (dir.dot(v), dir.perp_dot(v));
            if across * across > r2 || (along < 0.0 && along * along > r2) {
                continue;
            }
            let Some(toi) = self.toi(part, dir, range) else {
                continue;
            };
            // Strictly within range (NaN never is), and not farther than the farthest kept.
            if cap == 0
                || toi.is_nan()
                || toi >= range
                || (n == cap && out[cap - 1].is_some_and(|h| h.toi < toi))
            {
                continue;
            }
            if out[..n].iter().flatten().any(|h| h.toi == toi) {
                // Which of two colliders at the same distance comes first is the BVH's.
                tied = true;
                break;
            }
            // Insert after every kept hit as near or nearer, dropping the farthest.
            let mut k = n.min(cap - 1);
            n = (n + 1).min(cap);
            while k > 0 && out[k - 1].is_some_and(|h| h.toi > toi) {
                out[k] = out[k - 1];
                k -= 1;
            }
            out[k] = Some(Hit {
                handle: part.handle,
                entity: part.entity,
                toi,
            });
        }
        if tied {
            return self.cast_through_pipeline(dir, range, out);
        }
        n
    }

    /// [`Caster::cast_layers`] through rapier's pipeline: one cast per layer, each
    /// excluding the colliders already hit.
    fn cast_through_pipeline(&self, dir: Vector, range: f32, out: &mut [Option<Hit>]) -> usize {
        out.iter_mut().for_each(|h| *h = None);
        let ray = Ray::new(self.origin, dir);
        for k in 0..out.len() {
            let hit = {
                let (hits, base) = (&out[..k], self.query.filter.predicate);
                let unseen = |h: ColliderHandle, c: &Collider| {
                    hits.iter().flatten().all(|x| x.handle != h) && base.is_none_or(|f| f(h, c))
                };
                let mut q = self.query;
                q.filter = q.filter.predicate(&unseen);
                q.cast_ray(&ray, range, true)
            };
            let Some((handle, toi)) = hit else {
                return k;
            };
            let entity = self
                .query
                .colliders
                .get(handle)
                .map_or(usize::MAX, |c| c.user_data as usize);
            out[k] = Some(Hit {
                handle,
                entity,
                toi,
            });
        }
        out.len()
    }

    /// The time of impact of the ray from the origin along `dir` on one collider, solid,
    /// computed as parry does (`range` only bounds the generic fallback).
    #[inline]
    fn toi(&self, part: &Part<'_>, dir: Vector, range: f32) -> Option<f32> {
        let (re, im) = (part.re, part.im);
        // `Rot2::inverse() * dir`, as parry moves a ray's direction.
        let d = Vector::new(re * dir.x + im * dir.y, -im * dir.x + re * dir.y);
        match part.form {
            Form::Cuboid {
                local,
                half,
                to_min,
                to_max,
            } => slab(local, half, to_min, to_max, d, range),
            Form::Ball { local, c } => ball(local, c, d),
            Form::Other(shape, pose) => {
                shape.cast_ray(&pose, &Ray::new(self.origin, dir), range, true)
            }
        }
    }
}
