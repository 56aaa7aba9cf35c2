//! Turning an arena description into rapier colliders and the surfaces cameras see.
//!
//! Every visible thing is an *entity* with an id: landmarks first (their id is their
//! index in `landmarks`), then the interior walls, then the four outer walls (or the
//! edges of the outline's wall, if the arena has one), then the robot. A collider's `user_data` holds its entity id.

use rapier2d::prelude::*;

use crate::color::Rgb;
use crate::config::{ArenaConfig, Blocks, LandmarkKind, Pattern};
use crate::glyph::Glyph;
use crate::material::Material;

/// What an entity is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EntityKind {
    /// An interior wall.
    Wall,
    /// One side of the outer wall.
    OuterWall,
    /// A pillar landmark.
    Pillar,
    /// A cue card landmark (painted on a wall; no collider).
    Card,
    /// A robot.
    Robot,
    /// The walking person.
    Person,
}

impl EntityKind {
    /// Lowercase name.
    pub fn name(self) -> &'static str {
        match self {
            EntityKind::Wall => "wall",
            EntityKind::OuterWall => "outer_wall",
            EntityKind::Pillar => "pillar",
            EntityKind::Card => "card",
            EntityKind::Robot => "robot",
            EntityKind::Person => "person",
        }
    }
}

/// The geometry a surface's texture coordinate is measured on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SurfaceShape {
    /// A straight wall: `s` runs from `from` along the unit vector `dir` for `length` m.
    Segment {
        /// Start of the centre line (the inner face for the outer wall).
        from: Vector,
        /// Unit direction.
        dir: Vector,
        /// Length (m).
        length: f32,
    },
    /// A disc: `s` is the arc length counter-clockwise from the +x side.
    Disc {
        /// Centre.
        centre: Vector,
        /// Radius (m).
        radius: f32,
    },
}

/// A cue card painted on a wall surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Card {
    /// Landmark index (= entity id).
    pub landmark: usize,
    /// Side of the wall it is painted on: the sign of `cross(dir, p - from)`, or 0 for both.
    pub side: i8,
    /// Span along the wall (m).
    pub s0: f32,
    /// End of the span along the wall (m).
    pub s1: f32,
    /// Bottom edge (m).
    pub z0: f32,
    /// Top edge (m).
    pub z1: f32,
    /// Its look.
    pub material: Material,
    /// The card's centre on the wall face, at mid-height: where the landmark sensor looks.
    pub centre: Vector,
}

/// One entity as the renderer and the sensors see it.
#[derive(Clone, Debug, PartialEq)]
pub struct Entity {
    /// What it is.
    pub kind: EntityKind,
    /// A label for figures and recordings, e.g. `walls[2]` or `landmarks[0]`.
    pub label: String,
    /// Its look.
    pub material: Material,
    /// Height (m).
    pub height: f32,
    /// Texture-coordinate geometry (for a card: the wall it is on).
    pub shape: SurfaceShape,
    /// Indices into `Scene::cards` of the cards painted on this surface.
    pub cards: Vec<usize>,
    /// Whether only the robot is stopped by it (a wall with `blocks = "robot"`).
    pub robot_only: bool,
}

impl Entity {
    /// Whether the person's path planner must keep clear of it.
    pub fn blocks_person(&self) -> bool {
        matches!(
            self.kind,
            EntityKind::Wall | EntityKind::OuterWall | EntityKind::Pillar
        ) && !self.robot_only
    }
}

/// Everything static about an arena once it is built.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Entities by id.
    pub entities: Vec<Entity>,
    /// All cue cards.
    pub cards: Vec<Card>,
    /// Floor colour.
    pub floor: Rgb,
    /// Sky colour.
    pub sky: Rgb,
    /// Tallest surface (m): above it a camera sees only sky.
    pub max_height: f32,
}

pub(crate) fn material(
    color: Rgb,
    color2: Option<Rgb>,
    pattern: Pattern,
    period: f64,
    glyph: &Option<String>,
) -> Material {
    Material {
        color,
        color2: color2.unwrap_or_else(|| color.contrast()),
        pattern,
        period: period as f32,
        glyph: glyph.as_deref().and_then(Glyph::parse),
    }
}

pub(crate) fn v(p: [f64; 2]) -> Vector {
    Vector::new(p[0] as f32, p[1] as f32)
}

/// Adds the arena's static colliders to `physics` and returns its scene description.
/// The robot's entity is appended by the caller.
pub fn build(cfg: &ArenaConfig, physics: &mut PhysicsWorld) -> Scene {
    let a = &cfg.arena;
    let (w, h) = (a.size[0] as f32, a.size[1] as f32);
    let wall_h = a.wall_height as f32;
    let nl = cfg.landmarks.len();
    let mut entities: Vec<Entity> = Vec::with_capacity(
        nl + cfg.walls.len() + 5 + cfg.arena.outline.as_ref().map_or(0, Vec::len),
    );
    let ground = physics.insert_body(RigidBodyBuilder::fixed());
    let add_collider = |physics: &mut PhysicsWorld, builder: ColliderBuilder, id: usize| {
        let c = builder.friction(0.0).restitution(0.0).user_data(id as u128);
        physics.insert_collider(c, Some(ground));
    };

    // Landmarks: pillars get colliders; cards are placed once the walls exist.
    for (i, l) in cfg.landmarks.iter().enumerate() {
        let mat = material(l.color, l.color2, l.pattern, l.period, &l.glyph);
        let label = l.name.clone().unwrap_or_else(|| format!("landmarks[{i}]"));
        match l.kind {
            LandmarkKind::Pillar => {
                let r = l.radius as f32;
                add_collider(physics, ColliderBuilder::ball(r).translation(v(l.at)), i);
                entities.push(Entity {
                    kind: EntityKind::Pillar,
                    label,
                    material: mat,
                    height: l.height.unwrap_or(a.wall_height) as f32,
                    shape: SurfaceShape::Disc {
                        centre: v(l.at),
                        radius: r,
                    },
                    cards: Vec::new(),
                    robot_only: false,
                });
            }
            LandmarkKind::Card => entities.push(Entity {
                kind: EntityKind::Card,
                label,
                material: mat,
                height: l.height.unwrap_or(0.8 * a.wall_height) as f32,
                // Replaced by the carrying wall's geometry below.
                shape: SurfaceShape::Disc {
                    centre: v(l.at),
                    radius: 0.0,
                },
                cards: Vec::new(),
                robot_only: false,
            }),
        }
    }

    // Interior walls: cuboids centred on their segment.
    for (i, wc) in cfg.walls.iter().enumerate() {
        let (p, q) = (v(wc.from), v(wc.to));
        let d = q - p;
        let len = d.length();
        let dir = d / len;
        let half_t = (wc.thickness as f32) / 2.0;
        let centre = (p + q) * 0.5;
        let angle = dir.y.atan2(dir.x);
        let b = ColliderBuilder::cuboid(len / 2.0, half_t).position(Pose::new(centre, angle));
        add_collider(physics, b, nl + i);
        entities.push(Entity {
            kind: EntityKind::Wall,
            label: format!("walls[{i}]"),
            material: material(wc.color, wc.color2, wc.pattern, wc.period, &wc.glyph),
            height: wc.height.unwrap_or(a.wall_height) as f32,
            shape: SurfaceShape::Segment {
                from: p,
                dir,
                length: len,
            },
            cards: Vec::new(),
            robot_only: wc.blocks == Blocks::Robot,
        });
    }

    // The outer wall: four cuboids outside the room, their inner faces exactly on its edges.
    // Each face runs counter-clockwise, so the room is on its left (side +1).
    let t = a.wall_thickness as f32;
    let outer_mat = material(a.wall_color, None, a.wall_pattern, 0.25, &None);
    let sides = [
        (
            "outer wall (y = 0)",
            Vector::new(0.0, 0.0),
            Vector::new(1.0, 0.0),
            w,
            Vector::new(w / 2.0, -t / 2.0),
            w / 2.0 + t,
            t / 2.0,
        ),
        (
            "outer wall (x = width)",
            Vector::new(w, 0.0),
            Vector::new(0.0, 1.0),
            h,
            Vector::new(w + t / 2.0, h / 2.0),
            t / 2.0,
            h / 2.0 + t,
        ),
        (
            "outer wall (y = height)",
            Vector::new(w, h),
            Vector::new(-1.0, 0.0),
            w,
            Vector::new(w / 2.0, h + t / 2.0),
            w / 2.0 + t,
            t / 2.0,
        ),
        (
            "outer wall (x = 0)",
            Vector::new(0.0, h),
            Vector::new(0.0, -1.0),
            h,
            Vector::new(-t / 2.0, h / 2.0),
            t / 2.0,
            h / 2.0 + t,
        ),
    ];
    // With an outline its wall replaces the rectangle's (their faces would coincide).
    let sides = if a.outline.is_some() {
        &sides[..0]
    } else {
        &sides[..]
    };
    for &(label, from, dir, length, centre, hx, hy) in sides {
        let id = entities.len();
        add_collider(
            physics,
            ColliderBuilder::cuboid(hx, hy).translation(centre),
            id,
        );
        entities.push(Entity {
            kind: EntityKind::OuterWall,
            label: label.to_string(),
            material: outer_mat,
            height: wall_h,
            shape: SurfaceShape::Segment { from, dir, length },
            cards: Vec::new(),
            robot_only: false,
        });
    }

    // The outline's wall, edge by edge, like a side of the outer wall.
    if let Some(outline) = &a.outline {
        for (i, e) in crate::outline::edges(outline, a.wall_thickness)
            .into_iter()
            .enumerate()
        {
            let id = entities.len();
            let b = ColliderBuilder::cuboid(e.half[0] as f32, e.half[1] as f32)
                .position(Pose::new(v(e.centre), e.angle as f32));
            add_collider(physics, b, id);
            entities.push(Entity {
                kind: EntityKind::OuterWall,
                label: format!("arena.outline[{i}]"),
                material: outer_mat,
                height: wall_h,
                shape: SurfaceShape::Segment {
                    from: v(e.from),
                    dir: v(e.dir),
                    length: e.length as f32,
                },
                cards: Vec::new(),
                robot_only: false,
            });
        }
    }

    // Cards: attach each to the wall face nearest to its `at`.
    let mut cards = Vec::new();
    for (i, l) in cfg.landmarks.iter().enumerate() {
        if l.kind != LandmarkKind::Card {
            continue;
        }
        let at = v(l.at);
        let mut best: Option<(usize, f32, f32, i8, Vector)> = None; // (entity, |gap|, s, side, normal)
        for (id, e) in entities.iter().enumerate().skip(nl) {
            let SurfaceShape::Segment { from, dir, length } = e.shape else {
                continue;
            };
            let half_t = match e.kind {
                EntityKind::Wall => cfg.walls[id - nl].thickness as f32 / 2.0,
                _ => 0.0,
            };
            let rel = at - from;
            let s = rel.dot(dir).clamp(0.0, length);
            let off = dir.x * rel.y - dir.y * rel.x; // signed distance to the centre line
            let side: i8 = if e.kind == EntityKind::OuterWall || off >= 0.0 {
                1
            } else {
                -1
            };
            let gap = (off.abs() - half_t).abs() + (rel.dot(dir) - s).abs();
            let normal = Vector::new(-dir.y, dir.x) * side as f32;
            if best.is_none_or(|b| gap < b.1) {
                best = Some((id, gap, s, side, normal * half_t.max(0.0)));
            }
        }
        let Some((wall, _, s, side, offset)) = best else {
            continue;
        };
        let SurfaceShape::Segment { from, dir, length } = entities[wall].shape else {
            continue;
        };
        let half = l.width as f32 / 2.0;
        let z1 = l.height.unwrap_or(0.8 * a.wall_height) as f32;
        let z0 = l.bottom.unwrap_or(0.2 * a.wall_height) as f32;
        let centre = from + dir * s + offset;
        let card = Card {
            landmark: i,
            side,
            s0: (s - half).max(0.0),
            s1: (s + half).min(length),
            z0,
            z1,
            material: entities[i].material,
            centre,
        };
        entities[i].shape = entities[wall].shape;
        entities[wall].cards.push(cards.len());
        cards.push(card);
    }

    let max_height = entities.iter().map(|e| e.height).fold(wall_h, f32::max);
    Scene {
        entities,
        cards,
        floor: a.floor_color,
        sky: a.sky_color,
        max_height,
    }
}

impl Scene {
    /// The texture coordinate `s` and the side of a hit point `p` on entity `id`.
    pub fn surface_coordinate(&self, id: usize, p: Vector) -> (f32, i8) {
        match self.entities[id].shape {
            SurfaceShape::Segment { from, dir, length } => {
                let rel = p - from;
                // The outer wall is seen from inside only; rounding must not flip its side.
                let inner = self.entities[id].kind == EntityKind::OuterWall;
                let side = if inner || dir.x * rel.y - dir.y * rel.x >= 0.0 {
                    1
                } else {
                    -1
                };
                (rel.dot(dir).clamp(0.0, length), side)
            }
            SurfaceShape::Disc { centre, radius } => {
                let r = p - centre;
                let a = r.y.atan2(r.x).rem_euclid(std::f32::consts::TAU);
                (a * radius, 1)
            }
        }
    }

    /// The length of the texture coordinate's range on entity `id`.
    pub fn surface_length(&self, id: usize) -> f32 {
        match self.entities[id].shape {
            SurfaceShape::Segment { length, .. } => length,
            SurfaceShape::Disc { radius, .. } => std::f32::consts::TAU * radius,
        }
    }
}
