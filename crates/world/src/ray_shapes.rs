//! Parry's ray casts on a cuboid and a ball, solid, repeated operation for operation
//! (parry 0.31's `Aabb::cast_local_ray` and `ray_toi_with_ball`) for the camera's caster,
//! with what depends only on the ray's origin worked out once a frame. Why repeat them:
//! the same f32 operations in the same order give the same distances bit for bit, which
//! keeps the images what they were when every ray went through rapier; a parry upgrade
//! that changes them is caught by `tests/caster_rapier.rs`.

use rapier2d::prelude::*;

/// `Aabb::cast_local_ray` for the box `[-half, half]`, solid, with `mins - o` and
/// `maxs - o` worked out beforehand (the same values it computes).
#[inline]
pub(crate) fn slab(
    o: Vector,
    half: Vector,
    to_min: Vector,
    to_max: Vector,
    d: Vector,
    max: f32,
) -> Option<f32> {
    let mut tmin: f32 = 0.0;
    let mut tmax: f32 = max;
    for (o, h, lo, hi, d) in [
        (o.x, half.x, to_min.x, to_max.x, d.x),
        (o.y, half.y, to_min.y, to_max.y, d.y),
    ] {
        if d == 0.0 {
            if o < -h || o > h {
                return None;
            }
        } else {
            let denom = 1.0 / d;
            let mut near = lo * denom;
            let mut far = hi * denom;
            if near > far {
                std::mem::swap(&mut near, &mut far);
            }
            tmin = tmin.max(near);
            tmax = tmax.min(far);
            if tmin > tmax {
                return None;
            }
        }
    }
    Some(tmin)
}

/// `ray_toi_with_ball` for a ball at the origin of its frame, solid, with the ray's
/// origin `o` and `c = |o|² − r²` worked out beforehand.
#[inline]
pub(crate) fn ball(o: Vector, c: f32, d: Vector) -> Option<f32> {
    let a = d.length_squared();
    let b = o.dot(d);
    if a == 0.0 {
        return if c > 0.0 { None } else { Some(0.0) };
    }
    if c > 0.0 && b > 0.0 {
        return None;
    }
    let delta = b * b - a * c;
    if delta < 0.0 {
        return None;
    }
    let t = (-b - delta.sqrt()) / a;
    Some(if t <= 0.0 { 0.0 } else { t })
}
