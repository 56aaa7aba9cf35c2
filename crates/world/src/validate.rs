//! Semantic checks of an arena after parsing: every error names its field.

use crate::bounds::{self, arena as check, items, FEATURE, HEIGHT0, LENGTH, PERIOD, SIZE};
use crate::config::{
    ArenaConfig, LandmarkKind, Pattern, DEFAULT_CARD_WIDTH, DEFAULT_PILLAR_RADIUS,
};
use crate::error::{Error, Result};
use crate::geometry::point_segment_distance;
use crate::glyph::Glyph;
use crate::limits::MIN_FEATURE;
use crate::placement::{inside, point, Disc, Segment};

/// How far (m) a card's `at` may lie from a wall face.
pub const CARD_TOLERANCE: f64 = 0.05;

/// Checks the length of a wall or an obstacle (`what`) between its end points.
pub(crate) fn wall_length(field: &str, len: f64, what: &str) -> Result<()> {
    if len < 1e-6 {
        return Err(Error::arena(
            field,
            format!("the {what} has zero length (from == to)"),
        ));
    }
    // (Lengths are computed from the end points: forgive their rounding.)
    if len < MIN_FEATURE - 1e-9 {
        return Err(Error::arena(
            field,
            format!(
                "the {what} is {} m long; at least {MIN_FEATURE} m (the thinnest obstacle \
                 the physics sub-steps for)",
                bounds::num(len)
            ),
        ));
    }
    Ok(())
}

pub(crate) fn surface(
    field: &str,
    pattern: Pattern,
    glyph: &Option<String>,
    period: f64,
) -> Result<()> {
    check(&format!("{field}.period"), period, &PERIOD)?;
    match (pattern, glyph) {
        (Pattern::Glyph, None) => Err(Error::arena(
            format!("{field}.glyph"),
            "pattern \"glyph\" needs a glyph (a letter, a digit or a shape name)",
        )),
        (Pattern::Glyph, Some(g)) => Glyph::parse(g).map(|_| ()).ok_or_else(|| {
            Error::arena(
                format!("{field}.glyph"),
                format!(
                    "unknown glyph {g:?}; use A–Z, 0–9 or one of {}",
                    Glyph::SHAPES.join(", ")
                ),
            )
        }),
        (_, Some(_)) => Err(Error::arena(
            format!("{field}.glyph"),
            "a glyph is given but the pattern is not \"glyph\"",
        )),
        (_, None) => Ok(()),
    }
}

/// Checks an arena for everything serde cannot: finite numbers, positive sizes, geometry.
pub fn validate(cfg: &ArenaConfig) -> Result<()> {
    let a = &cfg.arena;
    let size = [
        check("arena.size[0]", a.size[0], &SIZE)?,
        check("arena.size[1]", a.size[1], &SIZE)?,
    ];
    check("arena.wall_height", a.wall_height, &LENGTH)?;
    check("arena.wall_thickness", a.wall_thickness, &FEATURE)?;
    items("walls", cfg.walls.len())?;
    items("landmarks", cfg.landmarks.len())?;
    items("zones", cfg.zones.len())?;
    if a.wall_pattern == Pattern::Glyph {
        return Err(Error::arena(
            "arena.wall_pattern",
            "the outer wall cannot carry a glyph",
        ));
    }

    crate::outline::validate_outline(cfg)?;

    // (segment, half thickness) of every wall, for the overlap checks below; the
    // outline's edges are the inner faces of its wall.
    let mut segments: Vec<Segment> = outline_faces(cfg);
    let n_outline = segments.len();
    for (i, w) in cfg.walls.iter().enumerate() {
        let f = format!("walls[{i}]");
        let from = point(&format!("{f}.from"), w.from)?;
        let to = point(&format!("{f}.to"), w.to)?;
        inside(&format!("{f}.from"), from, size, 0.0)?;
        inside(&format!("{f}.to"), to, size, 0.0)?;
        let len = ((to[0] - from[0]).powi(2) + (to[1] - from[1]).powi(2)).sqrt();
        wall_length(&format!("{f}.to"), len, "wall")?;
        let t = check(&format!("{f}.thickness"), w.thickness, &FEATURE)?;
        if let Some(h) = w.height {
            check(&format!("{f}.height"), h, &LENGTH)?;
        }
        surface(&f, w.pattern, &w.glyph, w.period)?;
        segments.push((f, from, to, t / 2.0));
    }
    // The outer wall's inner faces, as zero-thickness segments.
    let (wd, ht) = (size[0], size[1]);
    let outer = [
        ("the outer wall (y = 0)", [0.0, 0.0], [wd, 0.0]),
        ("the outer wall (x = width)", [wd, 0.0], [wd, ht]),
        ("the outer wall (y = height)", [wd, ht], [0.0, ht]),
        ("the outer wall (x = 0)", [0.0, ht], [0.0, 0.0]),
    ];

    let mut pillars: Vec<Disc> = Vec::new();
    for (i, l) in cfg.landmarks.iter().enumerate() {
        let f = format!("landmarks[{i}]");
        let at = point(&format!("{f}.at"), l.at)?;
        surface(&f, l.pattern, &l.glyph, l.period)?;
        if let Some(h) = l.height {
            check(&format!("{f}.height"), h, &LENGTH)?;
        }
        match l.kind {
            LandmarkKind::Pillar => {
                // The key has a default, so a saved arena writes it: only another value is
                // someone's mistake (it would be ignored).
                if l.width != DEFAULT_CARD_WIDTH {
                    return Err(Error::arena(
                        format!("{f}.width"),
                        "only a card has a width (a pillar's size is its radius)",
                    ));
                }
                let r = check(&format!("{f}.radius"), l.radius, &bounds::PILLAR_RADIUS)?;
                inside(&format!("{f}.at"), at, size, r)?;
                crate::outline::check_inside(cfg, &format!("{f}.at"), at)?;
                for (name, p, q, half) in &segments {
                    if point_segment_distance(at, *p, *q) < r + half {
                        return Err(Error::arena(
                            format!("{f}.at"),
                            format!("the pillar (radius {r} m) overlaps {name}"),
                        ));
                    }
                }
                if l.bottom.is_some() {
                    return Err(Error::arena(
                        format!("{f}.bottom"),
                        "only a card has a bottom edge",
                    ));
                }
                pillars.push((f, at, r));
            }
            LandmarkKind::Card => {
                inside(&format!("{f}.at"), at, size, 0.0)?;
                if l.radius != DEFAULT_PILLAR_RADIUS {
                    return Err(Error::arena(
                        format!("{f}.radius"),
                        "only a pillar has a radius (a card's size is its width, bottom and height)",
                    ));
                }
                check(&format!("{f}.width"), l.width, &LENGTH)?;
                let top = l.height.unwrap_or(0.8 * a.wall_height);
                let bottom = check(
                    &format!("{f}.bottom"),
                    l.bottom.unwrap_or(0.2 * a.wall_height),
                    &HEIGHT0,
                )?;
                if bottom >= top {
                    return Err(Error::arena(
                        format!("{f}.bottom"),
                        format!("the card's bottom ({bottom} m) must be below its top ({top} m)"),
                    ));
                }
                // The faces: the walls', and the outline's or else the rectangle's.
                let mut faces: Vec<Face> = segments
                    .iter()
                    .enumerate()
                    .map(|(k, (name, p, q, half))| {
                        let h = k
                            .checked_sub(n_outline)
                            .and_then(|w| cfg.walls[w].height)
                            .unwrap_or(a.wall_height);
                        (name.as_str(), *p, *q, *half, h)
                    })
                    .collect();
                if cfg.arena.outline.is_none() {
                    faces.extend(
                        outer
                            .iter()
                            .map(|(n, p, q)| (*n, *p, *q, 0.0, a.wall_height)),
                    );
                }
                card_on_face(&f, at, l.width, top, &faces)?;
            }
        }
    }

    for (i, z) in cfg.zones.iter().enumerate() {
        let f = format!("zones[{i}]");
        if let Some(name) = &z.name {
            // Protocols find zones by name: two of one name would be read as one.
            if let Some(j) = cfg.zones[..i]
                .iter()
                .position(|y| y.name.as_ref() == Some(name))
            {
                return Err(Error::arena(
                    format!("{f}.name"),
                    format!("{name:?} names zones[{j}] too: zone names must differ"),
                ));
            }
        }
        let at = point(&format!("{f}.at"), z.at)?;
        inside(&format!("{f}.at"), at, size, 0.0)?;
        crate::outline::check_inside(cfg, &format!("{f}.at"), at)?;
        match (z.radius, z.size) {
            (Some(r), None) => {
                check(&format!("{f}.radius"), r, &LENGTH)?;
            }
            (None, Some(s)) => {
                check(&format!("{f}.size[0]"), s[0], &LENGTH)?;
                check(&format!("{f}.size[1]"), s[1], &LENGTH)?;
            }
            (None, None) => {
                return Err(Error::arena(
                    &f,
                    "a zone needs either a radius (disc) or a size (rectangle)",
                ))
            }
            (Some(_), Some(_)) => {
                return Err(Error::arena(
                    &f,
                    "a zone has either a radius or a size, not both",
                ))
            }
        }
    }

    crate::robot_check::validate_robot(&cfg.robot, size, &segments, &pillars)?;
    match cfg.robot.start {
        Some(s) => crate::outline::check_inside(cfg, "robot.start", [s[0], s[1]])?,
        None if cfg.arena.outline.is_some() => {
            let centre = [size[0] / 2.0, size[1] / 2.0];
            crate::outline::check_inside(cfg, "robot.start", centre).map_err(|_| {
                Error::arena(
                    "robot.start",
                    "the arena's centre (the default start) lies outside arena.outline: \
                     give a start",
                )
            })?;
        }
        None => {}
    }
    crate::person_check::validate_person(cfg)?;
    if let Some(p) = &cfg.person {
        crate::outline::check_inside(cfg, "person.start", p.start)?;
        for (i, q) in p.points.iter().enumerate() {
            crate::outline::check_inside(cfg, &format!("person.points[{i}]"), *q)?;
        }
    }
    if let Some(c) = &cfg.ceiling_camera {
        crate::ceiling::validate_ceiling(c, size)?;
    }
    Ok(())
}

/// A wall face a card may lie on: (name, from, to, half thickness, height).
type Face<'a> = (&'a str, [f64; 2], [f64; 2], f64, f64);

/// A card at `at`, `width` wide with its top at `top`, lies on one of `faces` (within
/// `CARD_TOLERANCE`), ends within it and does not rise above it.
fn card_on_face(f: &str, at: [f64; 2], width: f64, top: f64, faces: &[Face]) -> Result<()> {
    let gap = |(_, p, q, half, _): &Face| (point_segment_distance(at, *p, *q) - half).abs();
    let Some(face) = faces.iter().min_by(|x, y| gap(x).total_cmp(&gap(y))) else {
        return Err(Error::arena(format!("{f}.at"), "a card needs a wall face"));
    };
    let nearest = gap(face);
    if nearest > CARD_TOLERANCE {
        return Err(Error::arena(
            format!("{f}.at"),
            format!(
                "a card must lie on a wall face (within {CARD_TOLERANCE} m); \
                 the nearest face is {nearest:.3} m away"
            ),
        ));
    }
    let (name, p, q, half, height) = *face;
    let length = (q[0] - p[0]).hypot(q[1] - p[1]);
    let along = ((at[0] - p[0]) * (q[0] - p[0]) + (at[1] - p[1]) * (q[1] - p[1])) / length;
    let slack = half + CARD_TOLERANCE;
    if along - width / 2.0 < -slack || along + width / 2.0 > length + slack {
        return Err(Error::arena(
            format!("{f}.width"),
            format!(
                "the card ({width} m wide, centred {along:.3} m along {name}) runs past the \
                 ends of that face ({length:.3} m long)"
            ),
        ));
    }
    if top > height + 1e-9 {
        return Err(Error::arena(
            format!("{f}.height"),
            format!("the card's top ({top} m) is above {name} ({height} m high)"),
        ));
    }
    Ok(())
}

/// The wall segments and pillars of an arena, in the form `check_free` takes.
pub(crate) type Obstacles = (Vec<Segment>, Vec<Disc>);

/// The outline's edges as zero-thickness segments (its wall lies outside the room).
fn outline_faces(cfg: &ArenaConfig) -> Vec<Segment> {
    let Some(o) = &cfg.arena.outline else {
        return Vec::new();
    };
    (0..o.len())
        .map(|i| {
            let name = format!("the outline's edge {i} (arena.outline)");
            (name, o[i], o[(i + 1) % o.len()], 0.0)
        })
        .collect()
}

/// Collects the obstacles of an already validated arena.
pub(crate) fn obstacles(cfg: &ArenaConfig) -> Obstacles {
    let mut segs = outline_faces(cfg);
    segs.extend(
        cfg.walls
            .iter()
            .enumerate()
            .map(|(i, w)| (format!("walls[{i}]"), w.from, w.to, w.thickness / 2.0)),
    );
    let pillars = cfg
        .landmarks
        .iter()
        .enumerate()
        .filter(|(_, l)| l.kind == LandmarkKind::Pillar)
        .map(|(i, l)| (format!("landmarks[{i}]"), l.at, l.radius))
        .collect();
    (segs, pillars)
}
