//! The robot's physics step, in sub-steps bounded by the smallest body or obstacle it
//! could pass through (or whose far half it could reach) in one, and the projection that
//! keeps it out of obstacles: functions of the physics and the robot's body, which
//! [`crate::World::step`] calls.

use rapier2d::prelude::*;

use crate::config::{ArenaConfig, LandmarkKind, WallConfig};
use crate::geometry::wrap_angle;
use crate::limits::{
    CONTACT_TOLERANCE, MAX_SUBSTEP_LENGTH, MAX_SUBSTEP_TURN, MIN_FEATURE, SUBSTEP_FRACTION,
};
use crate::robot_body::pose;

/// How many physics sub-steps a step of `dt` s with the (clamped) command `v` (m/s), `w`
/// (rad/s) takes when the smaller of the robot's radius and the thinnest obstacle is
/// `thinnest` m: enough that none moves the robot more than [`SUBSTEP_FRACTION`] of it,
/// nor more than [`MAX_SUBSTEP_LENGTH`], nor turns it more than [`MAX_SUBSTEP_TURN`].
pub(crate) fn substeps(dt: f64, thinnest: f64, v: f64, w: f64) -> usize {
    let length = (SUBSTEP_FRACTION * thinnest).min(MAX_SUBSTEP_LENGTH);
    let along = (v.abs() * dt / length).ceil();
    let round = (w.abs() * dt / MAX_SUBSTEP_TURN).ceil();
    along.max(round).max(1.0) as usize
}

/// Runs `n` > 1 physics sub-steps of `dt / n` from the pose `before` of the robot (of
/// `radius` m); returns the pose after them and the angle turned (which may exceed half
/// a turn).
pub(crate) fn substep(
    physics: &mut PhysicsWorld,
    robot: RigidBodyHandle,
    radius: f64,
    dt: f64,
    n: usize,
    before: [f64; 3],
) -> ([f64; 3], f64) {
    let params = physics.integration_parameters;
    physics.integration_parameters.dt = (dt / n as f64) as f32;
    let (mut last, mut turned) = (before, 0.0);
    for _ in 0..n {
        physics.step();
        depenetrate(physics, robot, radius, [last[0], last[1]]);
        let now = pose(physics, robot);
        // Each sub-step turns less than half a turn: its wrapped rotation is exact.
        turned += wrap_angle(now[2] - last[2]);
        last = now;
    }
    physics.integration_parameters = params;
    (last, turned)
}

/// Puts the robot (of `radius` m) back on the surface of any obstacle (or the person) it
/// lies more than [`CONTACT_TOLERANCE`] inside; a few passes for corners. Only the
/// colliders whose boxes overlap the robot's are looked at: next to nothing at rest.
/// Wedged in a gap narrower than itself (between the person and a wall, say), where no
/// pass gets it out of both sides, the robot goes back to `fallback`, where it was before
/// the physics step (and fitted).
pub(crate) fn depenetrate(
    physics: &mut PhysicsWorld,
    robot: RigidBodyHandle,
    radius: f64,
    fallback: [f64; 2],
) {
    let radius = radius as f32;
    let start = physics.bodies[robot].translation();
    let mut at = start;
    let mut settled = false;
    // Four passes, and a fifth that only looks.
    for pass in 0..5 {
        let qp =
            physics.query_pipeline_with_filter(QueryFilter::default().exclude_rigid_body(robot));
        let aabb = Aabb::from_half_extents(at, Vector::splat(radius));
        // The deepest overlap: (depth, from the obstacle's surface to the centre).
        let mut deepest: Option<(f32, Vector)> = None;
        for (_, c) in qp.intersect_aabb_conservative(aabb) {
            let proj = c.shape().project_point(c.position(), at, true);
            let out = at - proj.point;
            let depth = radius - out.length();
            // A centre inside an obstacle has no outward direction to trust (the
            // sub-steps keep it from getting there).
            if proj.is_inside || out.length() == 0.0 {
                continue;
            }
            if depth as f64 > CONTACT_TOLERANCE && deepest.is_none_or(|d| depth > d.0) {
                deepest = Some((depth, out));
            }
        }
        let Some((depth, out)) = deepest else {
            settled = true;
            break;
        };
        if pass == 4 {
            break;
        }
        at += out * (depth / out.length());
    }
    if !settled {
        at = Vector::new(fallback[0] as f32, fallback[1] as f32);
    }
    if at != start {
        physics.bodies[robot].set_translation(at, true);
    }
}

/// The smaller dimension of a wall's cuboid: its thickness or its length.
pub(crate) fn wall_dimension(w: &WallConfig) -> f64 {
    let len = (w.to[0] - w.from[0]).hypot(w.to[1] - w.from[1]);
    w.thickness.min(len)
}

/// The smallest of the robot's radius, the outer wall's thickness, every wall's
/// thickness and length, every pillar's diameter and the person's diameter (m); never
/// below [`MIN_FEATURE`] (a wall's length may round a hair under it).
pub(crate) fn thinnest(cfg: &ArenaConfig) -> f64 {
    let walls = cfg.walls.iter().map(wall_dimension);
    let pillars = cfg
        .landmarks
        .iter()
        .filter(|l| l.kind == LandmarkKind::Pillar)
        .map(|l| 2.0 * l.radius);
    let person = cfg.person.iter().map(|p| 2.0 * p.radius);
    walls
        .chain(pillars)
        .chain(person)
        .fold(cfg.robot.radius.min(cfg.arena.wall_thickness), f64::min)
        .max(MIN_FEATURE)
}

#[cfg(test)]
mod tests {
    use crate::limits::{MAX_DT, MAX_SPEED, MAX_SUBSTEPS, MAX_TURN, MIN_FEATURE, MIN_ROBOT_RADIUS};
    use crate::{ArenaConfig, WallConfig, World, WorldOptions};

    fn world(text: &str, dt: f64) -> World {
        let cfg = ArenaConfig::from_toml(text).unwrap();
        World::new(cfg, WorldOptions { seed: 0, dt }).unwrap()
    }

    const PRESETS: [&str; 9] = [
        "danger",
        "follow-person",
        "home-lab",
        "open-field",
        "plus-maze-front",
        "plus-maze",
        "survival",
        "t-maze",
        "two-rooms",
    ];

    #[test]
    fn the_presets_at_their_settings_take_one_sub_step() {
        for name in PRESETS {
            let path = format!(
                "{}/../../python/animat/arenas/{name}.toml",
                env!("CARGO_MANIFEST_DIR")
            );
            let w = world(&std::fs::read_to_string(path).unwrap(), 0.05);
            let r = &w.config().robot;
            let (v, turn) = (r.max_speed, r.max_turn.to_radians());
            assert_eq!(w.substeps(v, turn), 1, "{name}");
            assert_eq!(w.substeps(-v, -turn), 1, "{name}");
            assert!(w.thinnest >= 0.1, "{name}: {}", w.thinnest);
        }
    }

    #[test]
    fn the_bounds_give_at_most_max_substeps() {
        let text = format!(
            "[arena]\nsize = [4.0, 3.0]\nwall_thickness = {MIN_FEATURE}\n[robot]\n\
             radius = {MIN_ROBOT_RADIUS}\nmax_speed = {MAX_SPEED}\nmax_turn = {MAX_TURN}\n"
        );
        let mut w = world(&text, MAX_DT);
        assert_eq!(w.thinnest, MIN_FEATURE);
        let n = w.substeps(MAX_SPEED, MAX_TURN.to_radians());
        assert!((MAX_SUBSTEPS - 1..=MAX_SUBSTEPS).contains(&n), "{n}");
        assert_eq!(
            w.substeps(0.0, MAX_TURN.to_radians()),
            63,
            "4π rad in 0.2 rad"
        );
        assert_eq!(w.substeps(0.0, 0.0), 1);
        // A thinner obstacle added at run time counts from then on.
        let before = w.substeps(1.0, 0.0);
        let mut wall = WallConfig::segment([0.5, 0.5], [0.5, 1.0]);
        wall.thickness = MIN_FEATURE;
        w.add_obstacle(wall).unwrap();
        assert_eq!(w.substeps(1.0, 0.0), before);
        let text = "[arena]\nsize = [4.0, 3.0]\n[robot]\nmax_speed = 2.0\n";
        let mut w = world(text, 0.12);
        assert_eq!(w.substeps(2.0, 0.0), 10, "0.24 m in sub-steps of 0.025 m");
        let mut wall = WallConfig::segment([0.5, 0.5], [0.5, 1.0]);
        wall.thickness = 0.035;
        w.add_obstacle(wall).unwrap();
        assert_eq!(w.substeps(2.0, 0.0), 14, "0.24 m in sub-steps of 0.0175 m");
        assert_eq!(w.substeps(-2.0, 0.0), 14);
    }
}
