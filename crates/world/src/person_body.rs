//! The person's body in the world: its disc collider and entity, its planning grid, and
//! its walker, as functions of the physics and the scene (the public `World` methods
//! that drive it are in `world_person.rs`).
//!
//! The person is a disc collider without a rigid body, moved by its walker before each
//! physics step: to rapier it is static geometry that changes place, so the robot cannot
//! push it (it stops against it and feels a bump), and its range sensors and camera see
//! it. (A kinematic body was tried first: rapier 0.36's island manager trips over a
//! kinematic body that stood still for seconds and is then moved.) Its walker plans on a
//! grid that ignores robot-only obstacles and keeps [`CLEARANCE`] from everything else.

use rapier2d::prelude::*;

use crate::error::{Error, Result};
use crate::geodesic::FreeGrid;
use crate::material::Material;
use crate::person::{Walker, CLEARANCE, GRID_RESOLUTION};
use crate::person_config::PersonConfig;
use crate::rng::{stream, Stream};
use crate::scene::{Entity, EntityKind, Scene, SurfaceShape};

/// The person's collider in the physics and its walker.
#[derive(Clone, Debug)]
pub(crate) struct PersonBody {
    pub(crate) walker: Walker,
    pub(crate) collider: ColliderHandle,
    pub(crate) entity: usize,
}

/// Inserts the person's collider and entity; its walker is made once the BVH is filled.
pub(crate) fn insert_person(
    p: &PersonConfig,
    robot_start: [f64; 2],
    robot_radius: f64,
    physics: &mut PhysicsWorld,
    scene: &mut Scene,
) -> Result<(ColliderHandle, usize)> {
    let gap = (p.start[0] - robot_start[0]).hypot(p.start[1] - robot_start[1]);
    if gap < p.radius + robot_radius {
        return Err(Error::arena(
            "person.start",
            format!(
                "the person (radius {} m) overlaps the robot's start ({}, {})",
                p.radius, robot_start[0], robot_start[1]
            ),
        ));
    }
    let entity = scene.entities.len();
    let collider = ColliderBuilder::ball(p.radius as f32)
        .translation(Vector::new(p.start[0] as f32, p.start[1] as f32))
        .friction(0.0)
        .restitution(0.0)
        .user_data(entity as u128);
    let collider = physics.insert_collider(collider, None);
    scene.entities.push(Entity {
        kind: EntityKind::Person,
        label: "person".into(),
        material: Material::solid(p.color),
        height: p.height as f32,
        shape: SurfaceShape::Disc {
            centre: Vector::ZERO,
            radius: p.radius as f32,
        },
        cards: Vec::new(),
        robot_only: false,
    });
    scene.max_height = scene.max_height.max(p.height as f32);
    Ok((collider, entity))
}

/// The person's planning grid over an arena of `size` m: cells whose centre a disc of
/// `radius` plus [`CLEARANCE`] can occupy, clear of every obstacle except robot-only ones.
pub(crate) fn person_grid(
    physics: &PhysicsWorld,
    scene: &Scene,
    size: [f64; 2],
    radius: f64,
) -> FreeGrid {
    let r = radius + CLEARANCE;
    let ball = Ball::new(r as f32);
    let pred = |_: ColliderHandle, c: &Collider| {
        scene
            .entities
            .get(c.user_data as usize)
            .is_some_and(|e| e.blocks_person())
    };
    let qp = physics.query_pipeline_with_filter(QueryFilter::default().predicate(&pred));
    FreeGrid::new(size, GRID_RESOLUTION, |x, y| {
        let inside = x >= r && y >= r && x <= size[0] - r && y <= size[1] - r;
        let pose = Pose::from_translation(Vector::new(x as f32, y as f32));
        inside && qp.intersect_shape(pose, &ball).next().is_none()
    })
}

/// Makes the walker of the person of `cfg`, inserted as `(collider, entity)` in an arena
/// of `size` m whose query BVH is filled, drawing from the person's stream of `seed`;
/// checks that its way-points are reachable.
pub(crate) fn spawn_walker(
    cfg: &PersonConfig,
    (collider, entity): (ColliderHandle, usize),
    physics: &PhysicsWorld,
    scene: &Scene,
    size: [f64; 2],
    seed: u64,
) -> Result<PersonBody> {
    let grid = person_grid(physics, scene, size, cfg.radius);
    if grid.nearest_free(cfg.start[0], cfg.start[1]).is_none() {
        return Err(Error::arena(
            "person.start",
            format!(
                "too close to an obstacle: the person needs {CLEARANCE} m of clearance \
                 beyond its radius to walk"
            ),
        ));
    }
    let rng = stream(seed, Stream::Person);
    let walker = Walker::new(cfg.clone(), grid, rng);
    for (i, q) in cfg.points.iter().enumerate() {
        if !walker.can_reach(*q) {
            return Err(Error::arena(
                format!("person.points[{i}]"),
                format!(
                    "({}, {}) cannot be reached by the person from person.start",
                    q[0], q[1]
                ),
            ));
        }
    }
    Ok(PersonBody {
        walker,
        collider,
        entity,
    })
}
