//! Obstacles added at run time (paper 002 drops one on the floor after the mapping
//! phase): a wall segment or a rectangle, seen and felt from the very next `sense`.

use rapier2d::prelude::*;

use crate::bounds::LENGTH;
use crate::config::{Blocks, Pattern, WallConfig};
use crate::error::{finite, Error, ErrorKind, Result};
use crate::geometry::point_rectangle_distance;
use crate::person_body;
use crate::scene::{material, v, Entity, EntityKind, SurfaceShape};
use crate::world::World;

impl WallConfig {
    /// A grey wall from `from` to `to`, 0.1 m thick, of the arena's wall height, that
    /// blocks everyone.
    pub fn segment(from: [f64; 2], to: [f64; 2]) -> Self {
        Self {
            from,
            to,
            color: crate::color::Rgb([128, 128, 128]),
            pattern: Pattern::Solid,
            color2: None,
            period: 0.25,
            glyph: None,
            thickness: 0.1,
            height: None,
            blocks: Blocks::All,
        }
    }

    /// An axis-aligned rectangle of `size` m centred at `centre`: a segment along its
    /// longer side, as thick as its shorter side.
    pub fn rectangle(centre: [f64; 2], size: [f64; 2]) -> Self {
        let [cx, cy] = centre;
        let (hx, hy) = (size[0] / 2.0, size[1] / 2.0);
        let mut w = if size[0] >= size[1] {
            Self::segment([cx - hx, cy], [cx + hx, cy])
        } else {
            Self::segment([cx, cy - hy], [cx, cy + hy])
        };
        w.thickness = size[0].min(size[1]);
        w
    }
}

fn bad(field: &str, message: String) -> Error {
    Error::value(format!("obstacle.{field}"), message)
}

fn check(w: &WallConfig, size: [f64; 2]) -> Result<()> {
    for (name, p) in [("from", w.from), ("to", w.to)] {
        finite(&format!("obstacle.{name}[0]"), p[0])?;
        finite(&format!("obstacle.{name}[1]"), p[1])?;
        if p[0] < 0.0 || p[1] < 0.0 || p[0] > size[0] || p[1] > size[1] {
            return Err(bad(
                name,
                format!(
                    "({}, {}) is outside the arena, which spans [0, {}] × [0, {}]",
                    p[0], p[1], size[0], size[1]
                ),
            ));
        }
    }
    let value = |e: Error| Error::value(e.field, e.message);
    let len = (w.to[0] - w.from[0]).hypot(w.to[1] - w.from[1]);
    crate::validate::wall_length("obstacle.to", len, "obstacle").map_err(value)?;
    let b = &crate::bounds::FEATURE;
    crate::bounds::check(ErrorKind::Value, "obstacle.thickness", w.thickness, b)?;
    if let Some(h) = w.height {
        crate::bounds::check(ErrorKind::Value, "obstacle.height", h, &LENGTH)?;
    }
    crate::validate::surface("obstacle", w.pattern, &w.glyph, w.period).map_err(value)
}

impl World {
    /// Fixes this world's layout as its arena gives it: `add_obstacle` is refused from
    /// now on, naming `owner` (what depends on the layout) in its error.
    pub fn fix_layout(&mut self, owner: &'static str) {
        self.layout_fixed_by = Some(owner);
    }

    /// Adds an obstacle (a wall segment with a thickness, e.g. from
    /// [`WallConfig::rectangle`]) and returns its entity id. It must lie inside the arena
    /// and must not overlap the robot, nor the person unless it blocks only the robot.
    /// Ray casts, range sensors, cameras and collisions see it from the next call on
    /// (the query structure is refreshed now), and the person replans around it. A world
    /// whose layout is fixed ([`World::fix_layout`]) refuses it, naming `world`.
    pub fn add_obstacle(&mut self, wall: WallConfig) -> Result<usize> {
        if let Some(owner) = self.layout_fixed_by {
            return Err(Error::value(
                "world",
                format!(
                    "is stepped by {owner}, whose goal distances and rewards come from the \
                     arena's layout and which rebuilds the world at every reset: add the wall \
                     to the arena instead"
                ),
            ));
        }
        check(&wall, self.config.arena.size)?;
        // The arena file's bound on its walls, for the walls and the added ones together.
        let limit = crate::limits::MAX_ITEMS;
        if self.config.walls.len() + self.added.len() >= limit {
            return Err(Error::value(
                "obstacle",
                format!("at most {limit} walls and added obstacles in one world"),
            ));
        }
        let half = wall.thickness / 2.0;
        let r = self.pose();
        if point_rectangle_distance([r[0], r[1]], wall.from, wall.to, half)
            < self.config.robot.radius
        {
            return Err(Error::value(
                "obstacle",
                format!(
                    "the obstacle overlaps the robot at ({:.3}, {:.3})",
                    r[0], r[1]
                ),
            ));
        }
        if let (Some(p), Blocks::All) = (self.person_pose(), wall.blocks) {
            let radius = self.person().map_or(0.0, |w| w.config().radius);
            if point_rectangle_distance([p[0], p[1]], wall.from, wall.to, half) < radius {
                return Err(Error::value(
                    "obstacle",
                    format!(
                        "the obstacle overlaps the person at ({:.3}, {:.3})",
                        p[0], p[1]
                    ),
                ));
            }
        }
        let (p, q) = (v(wall.from), v(wall.to));
        let d = q - p;
        let len = d.length();
        let dir = d / len;
        let collider = ColliderBuilder::cuboid(len / 2.0, half as f32)
            .position(Pose::new((p + q) * 0.5, dir.y.atan2(dir.x)))
            .friction(0.0)
            .restitution(0.0)
            .user_data(self.scene.entities.len() as u128);
        self.physics.insert_collider(collider, None);
        let height = wall.height.unwrap_or(self.config.arena.wall_height) as f32;
        let id = self.scene.entities.len();
        self.scene.entities.push(Entity {
            kind: EntityKind::Wall,
            label: format!("obstacles[{}]", self.added.len()),
            material: material(
                wall.color,
                wall.color2,
                wall.pattern,
                wall.period,
                &wall.glyph,
            ),
            height,
            shape: SurfaceShape::Segment {
                from: p,
                dir,
                length: len,
            },
            cards: Vec::new(),
            robot_only: wall.blocks == Blocks::Robot,
        });
        self.scene.max_height = self.scene.max_height.max(height);
        let blocks_person = wall.blocks == Blocks::All;
        let dimension = crate::substep::wall_dimension(&wall).max(crate::limits::MIN_FEATURE);
        self.thinnest = self.thinnest.min(dimension);
        self.added.push(wall);
        // The reachable free space is filled again on its next use.
        self.reach = std::sync::OnceLock::new();
        // Rapier refreshes its query structure only in a step: refresh it now, without
        // moving anything, so that the very next ray cast sees the obstacle.
        self.physics.detect_collisions(&(), &());
        self.free.forget();
        if blocks_person {
            if let Some(radius) = self.person().map(|w| w.config().radius) {
                let size = self.config.arena.size;
                let grid = person_body::person_grid(&self.physics, &self.scene, size, radius);
                if let Some(p) = &mut self.person {
                    p.walker.set_grid(grid);
                }
            }
        }
        Ok(id)
    }

    /// The obstacles added by [`World::add_obstacle`], in order (not part of `config`).
    pub fn added_obstacles(&self) -> &[WallConfig] {
        &self.added
    }
}
