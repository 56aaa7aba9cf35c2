//! The checks of the `[person]` table against the rest of the arena: its numbers, its
//! planning grid's size, and a start and way-points clear of what stops the person.

use crate::bounds::{arena as check, closed, grid_cells, items};
use crate::config::{ArenaConfig, Blocks, LandmarkKind};
use crate::error::{Error, Result};
use crate::geometry::point_rectangle_distance;
use crate::limits::{
    MAX_GRID_CELLS, MAX_PAUSE, PERSON_GRID_RESOLUTION, PERSON_HEIGHT, PERSON_RADIUS, PERSON_SPEED,
};
use crate::person_config::PersonModeKind;

fn bad(field: &str, message: String) -> Error {
    Error::arena(format!("person.{field}"), message)
}

fn number(field: &str, v: f64, [lo, hi]: [f64; 2], unit: &'static str) -> Result<f64> {
    let b = closed(lo, hi, unit, "a person");
    check(&format!("person.{field}"), v, &b)
}

/// Checks the `[person]` table of an arena whose other tables are valid.
pub(crate) fn validate_person(cfg: &ArenaConfig) -> Result<()> {
    let Some(p) = &cfg.person else {
        return Ok(());
    };
    let (size, cell) = (cfg.arena.size, PERSON_GRID_RESOLUTION);
    if grid_cells(size, cell).is_none() {
        return Err(Error::arena(
            "person",
            format!(
                "the person's planning grid ({cell} m cells) over this {} × {} m \
                 arena would have more than {MAX_GRID_CELLS} cells: an arena with a person \
                 is at most {:.0} m² large",
                size[0],
                size[1],
                MAX_GRID_CELLS as f64 * cell * cell
            ),
        ));
    }
    let radius = number("radius", p.radius, PERSON_RADIUS, " m")?;
    if 2.0 * radius >= size[0].min(size[1]) {
        return Err(bad("radius", "the person does not fit in the arena".into()));
    }
    number("height", p.height, PERSON_HEIGHT, " m")?;
    number("speed", p.speed, PERSON_SPEED, " m/s")?;
    number("speed_noise", p.speed_noise, [0.0, 1.0], "")?;
    number("pause_probability", p.pause_probability, [0.0, 1.0], "")?;
    let lo = number(
        "pause_seconds[0]",
        p.pause_seconds[0],
        [0.0, MAX_PAUSE],
        " s",
    )?;
    let hi = number(
        "pause_seconds[1]",
        p.pause_seconds[1],
        [0.0, MAX_PAUSE],
        " s",
    )?;
    items("person.points", p.points.len())?;
    if lo > hi {
        return Err(bad(
            "pause_seconds",
            format!("the shortest pause ({lo} s) must not exceed the longest ({hi} s)"),
        ));
    }
    person_free(cfg, "person.start", p.start, radius)?;
    match p.mode {
        PersonModeKind::Scripted if p.points.is_empty() => {
            return Err(bad(
                "points",
                "the scripted mode needs at least one point".into(),
            ))
        }
        PersonModeKind::Scripted => {}
        _ if !p.points.is_empty() => {
            return Err(bad(
                "points",
                "points are given but the mode is not \"scripted\"".into(),
            ))
        }
        _ => {}
    }
    for (i, q) in p.points.iter().enumerate() {
        person_free(cfg, &format!("person.points[{i}]"), *q, radius)?;
    }
    Ok(())
}

/// Checks that a disc of `radius` at `at` is clear of every obstacle that stops the
/// person (robot-only walls do not).
pub(crate) fn person_free(cfg: &ArenaConfig, field: &str, at: [f64; 2], radius: f64) -> Result<()> {
    for (k, v) in at.iter().enumerate() {
        if !v.is_finite() {
            return Err(Error::arena(
                format!("{field}[{k}]"),
                format!("must be a finite number, got {v}"),
            ));
        }
    }
    let size = cfg.arena.size;
    if at[0] < radius || at[1] < radius || at[0] > size[0] - radius || at[1] > size[1] - radius {
        return Err(Error::arena(
            field,
            format!(
                "({}, {}) is outside the arena or closer than {radius} m to its outer wall",
                at[0], at[1]
            ),
        ));
    }
    for (i, w) in cfg.walls.iter().enumerate() {
        // A wall is the cuboid round its segment (as in the physics), not a capsule: a
        // capsule refused a person beside a thick wall's end, in the free space.
        if w.blocks == Blocks::All
            && point_rectangle_distance(at, w.from, w.to, w.thickness / 2.0) < radius
        {
            return Err(Error::arena(
                field,
                format!("a person of radius {radius} m here overlaps walls[{i}]"),
            ));
        }
    }
    for (i, l) in cfg.landmarks.iter().enumerate() {
        let d = (at[0] - l.at[0]).hypot(at[1] - l.at[1]);
        if l.kind == LandmarkKind::Pillar && d < radius + l.radius {
            return Err(Error::arena(
                field,
                format!("a person of radius {radius} m here overlaps landmarks[{i}]"),
            ));
        }
    }
    Ok(())
}
