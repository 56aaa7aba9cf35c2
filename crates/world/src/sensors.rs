//! Ray-cast senses other than the camera: range fans, the landmark sensor, bump, zones.

use rand_chacha::ChaCha8Rng;
use rapier2d::prelude::*;

use crate::caster::Caster;
use crate::config::{ZoneConfig, ZoneKind};
use crate::geometry::wrap_angle_f32;
use crate::rng::normal;
use crate::scene::{EntityKind, Scene};

/// The readings of one named fan of range rays.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RangeReading {
    /// Group name (`ir`, `sonar`, …).
    pub name: String,
    /// Ray directions relative to the heading (radians, counter-clockwise).
    pub angles: Vec<f32>,
    /// Distance (m) from the body's surface to the first obstacle along each ray,
    /// `max_range` when nothing is nearer.
    pub values: Vec<f32>,
    /// The group's largest reading (m).
    pub max_range: f32,
}

/// One landmark in line of sight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LandmarkSighting {
    /// Landmark identity (its index in the arena's `landmarks`).
    pub id: u32,
    /// Direction relative to the heading (radians, counter-clockwise, in (−π, π]).
    pub azimuth: f32,
    /// Distance (m) from the robot's centre to the landmark's centre.
    pub distance: f32,
}

/// Casts every ray of `reading` from the caster's origin (a body of `radius` m) with
/// `heading`. The caster (`caster.rs`) gives the distances rapier's query pipeline
/// gives bit for bit (`tests/caster_rapier.rs`), for a fraction of the cost.
pub fn range_fan(
    caster: &Caster<'_>,
    heading: f32,
    radius: f32,
    noise: f32,
    rng: &mut ChaCha8Rng,
    reading: &mut RangeReading,
) {
    reading
        .values
        .resize(reading.angles.len(), reading.max_range);
    for (k, &a) in reading.angles.iter().enumerate() {
        let th = heading + a;
        let dir = Vector::new(th.cos(), th.sin());
        let mut d = match caster.cast(dir, radius + reading.max_range) {
            Some(hit) => (hit.toi - radius).max(0.0),
            None => reading.max_range,
        };
        if noise > 0.0 {
            // A real sensor saturates: noise never reads below 0 or beyond the range.
            d = (d + noise * normal(rng) as f32).clamp(0.0, reading.max_range);
        }
        reading.values[k] = d.min(reading.max_range);
    }
}

/// Identity, azimuth and distance of every landmark in line of sight within `range`.
#[allow(clippy::too_many_arguments)]
pub fn landmarks(
    scene: &Scene,
    qp: &QueryPipeline<'_>,
    origin: Vector,
    heading: f32,
    range: f32,
    noise: f32,
    rng: &mut ChaCha8Rng,
    out: &mut Vec<LandmarkSighting>,
) {
    out.clear();
    for (id, e) in scene.entities.iter().enumerate() {
        let (target, slack) = match e.kind {
            EntityKind::Pillar => match e.shape {
                crate::scene::SurfaceShape::Disc { centre, radius } => (centre, radius + 0.01),
                _ => continue,
            },
            EntityKind::Card => match scene.cards.iter().find(|c| c.landmark == id) {
                Some(c) => (c.centre, 0.01),
                None => continue,
            },
            _ => continue,
        };
        let rel = target - origin;
        let dist = rel.length();
        if dist < 1e-6 || dist > range {
            continue;
        }
        let dir = rel / dist;
        let visible = match qp.cast_ray(&Ray::new(origin, dir), dist + 0.05, true) {
            Some((h, toi)) => {
                let hit_id = qp.colliders.get(h).map(|c| c.user_data as usize);
                match e.kind {
                    EntityKind::Pillar => hit_id == Some(id),
                    // The card's wall is hit at the card, not before it.
                    _ => {
                        toi >= dist - slack
                            && hit_id.is_some_and(|w| {
                                scene.entities[w]
                                    .cards
                                    .iter()
                                    .any(|&c| scene.cards[c].landmark == id)
                            })
                    }
                }
            }
            None => false,
        };
        if !visible {
            continue;
        }
        let mut az = dir.y.atan2(dir.x) - heading;
        if noise > 0.0 {
            az += noise * normal(rng) as f32;
        }
        out.push(LandmarkSighting {
            id: id as u32,
            azimuth: wrap_angle_f32(az),
            distance: dist,
        });
    }
}

/// Whether a body of `radius` at `origin` touches an obstacle (within 5 mm).
pub fn bump(qp: &QueryPipeline<'_>, origin: Vector, radius: f32) -> bool {
    qp.project_point(origin, radius + 0.005, true)
        .is_some_and(|(_, proj)| proj.is_inside || (proj.point - origin).length() <= radius + 0.005)
}

/// Whether the point `p` lies in zone `z`.
pub fn in_zone(z: &ZoneConfig, p: [f64; 2]) -> bool {
    let (dx, dy) = (p[0] - z.at[0], p[1] - z.at[1]);
    match (z.radius, z.size) {
        (Some(r), _) => dx * dx + dy * dy <= r * r,
        (None, Some(s)) => dx.abs() <= s[0] / 2.0 && dy.abs() <= s[1] / 2.0,
        (None, None) => false,
    }
}

/// Indices of the zones containing `p`.
pub fn zones_at(zones: &[ZoneConfig], p: [f64; 2], out: &mut Vec<u32>) {
    out.clear();
    out.extend(
        zones
            .iter()
            .enumerate()
            .filter(|(_, z)| in_zone(z, p))
            .map(|(i, _)| i as u32),
    );
}

/// Whether `p` lies in any zone of kind `kind`.
pub fn in_kind(zones: &[ZoneConfig], kind: ZoneKind, p: [f64; 2]) -> bool {
    zones.iter().any(|z| z.kind == kind && in_zone(z, p))
}
