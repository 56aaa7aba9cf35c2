//! Semantic checks of an arena after parsing: every error names its field.

use crate::config::{ArenaConfig, LandmarkKind, Pattern};
use crate::error::{Error, Result};
use crate::geometry::point_segment_distance;
use crate::glyph::Glyph;

/// How far (m) a card's `at` may lie from a wall face.
pub const CARD_TOLERANCE: f64 = 0.05;

fn finite(field: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::arena(
            field,
            format!("must be a finite number, got {v}"),
        ))
    }
}

fn positive(field: &str, v: f64) -> Result<f64> {
    finite(field, v)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(Error::arena(field, format!("must be positive, got {v}")))
    }
}

fn non_negative(field: &str, v: f64) -> Result<f64> {
    finite(field, v)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::arena(
            field,
            format!("must not be negative, got {v}"),
        ))
    }
}

fn point(field: &str, p: [f64; 2]) -> Result<[f64; 2]> {
    finite(&format!("{field}[0]"), p[0])?;
    finite(&format!("{field}[1]"), p[1])?;
    Ok(p)
}

fn inside(field: &str, p: [f64; 2], size: [f64; 2], margin: f64) -> Result<()> {
    let ok = p[0] >= margin - 1e-9
        && p[0] <= size[0] - margin + 1e-9
        && p[1] >= margin - 1e-9
        && p[1] <= size[1] - margin + 1e-9;
    if ok {
        Ok(())
    } else if margin > 0.0 {
        Err(Error::arena(
            field,
            format!(
                "({}, {}) is outside the arena or closer than {margin} m to its outer wall \
                 (the arena spans [0, {}] × [0, {}])",
                p[0], p[1], size[0], size[1]
            ),
        ))
    } else {
        Err(Error::arena(
            field,
            format!(
                "({}, {}) is outside the arena, which spans [0, {}] × [0, {}]",
                p[0], p[1], size[0], size[1]
            ),
        ))
    }
}

pub(crate) fn surface(
    field: &str,
    pattern: Pattern,
    glyph: &Option<String>,
    period: f64,
) -> Result<()> {
    positive(&format!("{field}.period"), period)?;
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
        positive("arena.size[0]", a.size[0])?,
        positive("arena.size[1]", a.size[1])?,
    ];
    positive("arena.wall_height", a.wall_height)?;
    positive("arena.wall_thickness", a.wall_thickness)?;
    if a.wall_pattern == Pattern::Glyph {
        return Err(Error::arena(
            "arena.wall_pattern",
            "the outer wall cannot carry a glyph",
        ));
    }

    // (segment, half thickness) of every wall, for the overlap checks below.
    let mut segments: Vec<(String, [f64; 2], [f64; 2], f64)> = Vec::new();
    for (i, w) in cfg.walls.iter().enumerate() {
        let f = format!("walls[{i}]");
        let from = point(&format!("{f}.from"), w.from)?;
        let to = point(&format!("{f}.to"), w.to)?;
        inside(&format!("{f}.from"), from, size, 0.0)?;
        inside(&format!("{f}.to"), to, size, 0.0)?;
        let len = ((to[0] - from[0]).powi(2) + (to[1] - from[1]).powi(2)).sqrt();
        if len < 1e-6 {
            return Err(Error::arena(
                format!("{f}.to"),
                "the wall has zero length (from == to)",
            ));
        }
        let t = positive(&format!("{f}.thickness"), w.thickness)?;
        if let Some(h) = w.height {
            positive(&format!("{f}.height"), h)?;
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

    let mut pillars: Vec<(String, [f64; 2], f64)> = Vec::new();
    for (i, l) in cfg.landmarks.iter().enumerate() {
        let f = format!("landmarks[{i}]");
        let at = point(&format!("{f}.at"), l.at)?;
        surface(&f, l.pattern, &l.glyph, l.period)?;
        if let Some(h) = l.height {
            positive(&format!("{f}.height"), h)?;
        }
        match l.kind {
            LandmarkKind::Pillar => {
                let r = positive(&format!("{f}.radius"), l.radius)?;
                inside(&format!("{f}.at"), at, size, r)?;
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
                positive(&format!("{f}.width"), l.width)?;
                let top = l.height.unwrap_or(0.8 * a.wall_height);
                let bottom = non_negative(
                    &format!("{f}.bottom"),
                    l.bottom.unwrap_or(0.2 * a.wall_height),
                )?;
                if bottom >= top {
                    return Err(Error::arena(
                        format!("{f}.bottom"),
                        format!("the card's bottom ({bottom} m) must be below its top ({top} m)"),
                    ));
                }
                let mut nearest = f64::INFINITY;
                for (_, p, q, half) in &segments {
                    nearest = nearest.min((point_segment_distance(at, *p, *q) - half).abs());
                }
                for (_, p, q) in &outer {
                    nearest = nearest.min(point_segment_distance(at, *p, *q));
                }
                if nearest > CARD_TOLERANCE {
                    return Err(Error::arena(
                        format!("{f}.at"),
                        format!(
                            "a card must lie on a wall face (within {CARD_TOLERANCE} m); \
                             the nearest face is {nearest:.3} m away"
                        ),
                    ));
                }
            }
        }
    }

    for (i, z) in cfg.zones.iter().enumerate() {
        let f = format!("zones[{i}]");
        let at = point(&format!("{f}.at"), z.at)?;
        inside(&format!("{f}.at"), at, size, 0.0)?;
        match (z.radius, z.size) {
            (Some(r), None) => {
                positive(&format!("{f}.radius"), r)?;
            }
            (None, Some(s)) => {
                positive(&format!("{f}.size[0]"), s[0])?;
                positive(&format!("{f}.size[1]"), s[1])?;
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

    let r = &cfg.robot;
    let radius = positive("robot.radius", r.radius)?;
    positive("robot.height", r.height)?;
    positive("robot.max_speed", r.max_speed)?;
    positive("robot.max_turn", r.max_turn)?;
    if radius * 2.0 >= size[0].min(size[1]) {
        return Err(Error::arena(
            "robot.radius",
            "the robot does not fit in the arena",
        ));
    }
    if let Some(s) = r.start {
        let at = point("robot.start", [s[0], s[1]])?;
        finite("robot.start[2]", s[2])?;
        check_free("robot.start", at, radius, size, &segments, &pillars)?;
    }
    let c = &r.camera;
    if c.columns == 0 || c.columns > 16384 {
        return Err(Error::arena(
            "robot.camera.columns",
            format!("must be in 1..=16384, got {}", c.columns),
        ));
    }
    if c.rows == 0 || c.rows > 4096 {
        return Err(Error::arena(
            "robot.camera.rows",
            format!("must be in 1..=4096, got {}", c.rows),
        ));
    }
    let fov = positive("robot.camera.fov", c.fov)?;
    if fov > 360.0 {
        return Err(Error::arena(
            "robot.camera.fov",
            format!("must be at most 360 degrees, got {fov}"),
        ));
    }
    let vfov = positive("robot.camera.vfov", c.vfov)?;
    if vfov >= 180.0 {
        return Err(Error::arena(
            "robot.camera.vfov",
            format!("must be below 180 degrees, got {vfov}"),
        ));
    }
    non_negative("robot.camera.height", c.height)?;
    positive("robot.camera.range", c.range)?;
    let mut names = std::collections::BTreeSet::new();
    for (i, g) in r.range.iter().enumerate() {
        let f = format!("robot.range[{i}]");
        if g.name.trim().is_empty() {
            return Err(Error::arena(format!("{f}.name"), "must not be empty"));
        }
        if !names.insert(g.name.clone()) {
            return Err(Error::arena(
                format!("{f}.name"),
                format!("duplicate range sensor name {:?}", g.name),
            ));
        }
        if g.angles.is_empty() {
            return Err(Error::arena(
                format!("{f}.angles"),
                "needs at least one ray",
            ));
        }
        for (k, a) in g.angles.iter().enumerate() {
            finite(&format!("{f}.angles[{k}]"), *a)?;
        }
        positive(&format!("{f}.max_range"), g.max_range)?;
    }
    let n = &r.noise;
    for (name, v) in [
        ("compass", n.compass),
        ("odometry_distance", n.odometry_distance),
        ("odometry_turn", n.odometry_turn),
        ("odometry_drift", n.odometry_drift),
        ("range", n.range),
        ("landmark_azimuth", n.landmark_azimuth),
        ("camera", n.camera),
    ] {
        non_negative(&format!("robot.noise.{name}"), v)?;
    }
    crate::person_config::validate_person(cfg)?;
    if let Some(c) = &cfg.ceiling_camera {
        crate::ceiling::validate_ceiling(c, size)?;
    }
    Ok(())
}

/// Checks that a disc of `radius` at `at` lies in the free space.
pub(crate) fn check_free(
    field: &str,
    at: [f64; 2],
    radius: f64,
    size: [f64; 2],
    segments: &[(String, [f64; 2], [f64; 2], f64)],
    pillars: &[(String, [f64; 2], f64)],
) -> Result<()> {
    inside(field, at, size, radius)?;
    for (name, p, q, half) in segments {
        if point_segment_distance(at, *p, *q) < radius + half {
            return Err(Error::arena(
                field,
                format!("a disc of radius {radius} m here overlaps {name}"),
            ));
        }
    }
    for (name, c, r) in pillars {
        let d = ((at[0] - c[0]).powi(2) + (at[1] - c[1]).powi(2)).sqrt();
        if d < radius + r {
            return Err(Error::arena(
                field,
                format!("a disc of radius {radius} m here overlaps {name}"),
            ));
        }
    }
    Ok(())
}

/// The wall segments and pillars of an arena, in the form `check_free` takes.
pub(crate) type Obstacles = (
    Vec<(String, [f64; 2], [f64; 2], f64)>,
    Vec<(String, [f64; 2], f64)>,
);

/// Collects the obstacles of an already validated arena.
pub(crate) fn obstacles(cfg: &ArenaConfig) -> Obstacles {
    let segs = cfg
        .walls
        .iter()
        .enumerate()
        .map(|(i, w)| (format!("walls[{i}]"), w.from, w.to, w.thickness / 2.0))
        .collect();
    let pillars = cfg
        .landmarks
        .iter()
        .enumerate()
        .filter(|(_, l)| l.kind == LandmarkKind::Pillar)
        .map(|(i, l)| (format!("landmarks[{i}]"), l.at, l.radius))
        .collect();
    (segs, pillars)
}
