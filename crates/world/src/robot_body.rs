//! The robot's rigid body in rapier: a dynamic disc with zero friction and CCD, its
//! entity in the scene, its pose, and the velocities a command sets.

use rapier2d::prelude::*;

use crate::geometry::{degrees_to_radians, wrap_angle};
use crate::material::Material;
use crate::robot_config::RobotConfig;
use crate::scene::{Entity, EntityKind, Scene, SurfaceShape};

/// Inserts the robot of `r` at `start` (x, y in m, heading in degrees) into `physics`,
/// and its entity into `scene` (its collider's user data is the entity's index).
pub(crate) fn insert_robot(
    r: &RobotConfig,
    start: [f64; 3],
    physics: &mut PhysicsWorld,
    scene: &mut Scene,
) -> RigidBodyHandle {
    let robot_id = scene.entities.len();
    let body = RigidBodyBuilder::dynamic()
        .translation(Vector::new(start[0] as f32, start[1] as f32))
        .rotation(degrees_to_radians(start[2]) as f32)
        .ccd_enabled(true)
        .can_sleep(false)
        .build();
    let robot = physics.insert_body(body);
    let collider = ColliderBuilder::ball(r.radius as f32)
        .density(1.0)
        .friction(0.0)
        .restitution(0.0)
        .user_data(robot_id as u128);
    physics.insert_collider(collider, Some(robot));
    scene.entities.push(Entity {
        kind: EntityKind::Robot,
        label: "robot".into(),
        material: Material::solid(r.color),
        height: r.height as f32,
        shape: SurfaceShape::Disc {
            centre: Vector::ZERO,
            radius: r.radius as f32,
        },
        cards: Vec::new(),
        robot_only: false,
    });
    robot
}

/// The robot's pose: x, y (m), heading (rad, in (−π, π]).
pub(crate) fn pose(physics: &PhysicsWorld, robot: RigidBodyHandle) -> [f64; 3] {
    let b = &physics.bodies[robot];
    let t = b.translation();
    [
        t.x as f64,
        t.y as f64,
        wrap_angle(b.rotation().angle() as f64),
    ]
}

/// Sets the robot's velocities to the command `v` (m/s), `w` (rad/s), along its current
/// heading.
pub(crate) fn drive(physics: &mut PhysicsWorld, robot: RigidBodyHandle, v: f64, w: f64) {
    let body = &mut physics.bodies[robot];
    let th = body.rotation().angle();
    body.set_linvel(Vector::new(th.cos(), th.sin()) * v as f32, true);
    body.set_angvel(w as f32, true);
}
