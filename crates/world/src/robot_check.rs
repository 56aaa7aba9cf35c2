//! The checks of the `[robot]` table: its numbers against the bounds of `limits.rs`, a
//! start clear of the walls and pillars, unique range fans.

use crate::bounds::{arena as check, closed, items, Bound, HEIGHT0, LENGTH, RANGE, ROBOT_RADIUS};
use crate::error::{Error, Result};
use crate::limits::*;
use crate::placement::{check_free, finite, point, Disc, Segment};
use crate::robot_config::RobotConfig;

/// Checks the `[robot]` table of an arena of `size` m whose walls and pillars are
/// `segments` and `pillars` (for the start pose).
pub(crate) fn validate_robot(
    r: &RobotConfig,
    size: [f64; 2],
    segments: &[Segment],
    pillars: &[Disc],
) -> Result<()> {
    let radius = check("robot.radius", r.radius, &ROBOT_RADIUS)?;
    check("robot.height", r.height, &LENGTH)?;
    let speed = closed(MIN_SPEED, MAX_SPEED, " m/s", "the physics sub-steps");
    check("robot.max_speed", r.max_speed, &speed)?;
    let turn = closed(MIN_TURN, MAX_TURN, " degrees/s", "the physics sub-steps");
    check("robot.max_turn", r.max_turn, &turn)?;
    if radius * 2.0 >= size[0].min(size[1]) {
        return Err(Error::arena(
            "robot.radius",
            "the robot does not fit in the arena",
        ));
    }
    if let Some(s) = r.start {
        let at = point("robot.start", [s[0], s[1]])?;
        // Any finite heading: it is wrapped exactly before it meets f32.
        finite("robot.start[2]", s[2])?;
        check_free("robot.start", at, radius, size, segments, pillars)?;
    }
    let c = &r.camera;
    for (name, n, most) in [
        ("columns", c.columns, MAX_CAMERA_COLUMNS),
        ("rows", c.rows, MAX_CAMERA_ROWS),
    ] {
        if n == 0 || n > most {
            return Err(Error::arena(
                format!("robot.camera.{name}"),
                format!("must be in 1..={most}, got {n}"),
            ));
        }
    }
    if c.columns * c.rows > MAX_CAMERA_PIXELS {
        return Err(Error::arena(
            "robot.camera.rows",
            format!(
                "{} columns × {} rows is more than {MAX_CAMERA_PIXELS} pixels",
                c.columns, c.rows
            ),
        ));
    }
    let fov = Bound {
        lo: 0.0,
        open: true,
        hi: 360.0,
        unit: " degrees",
        why_lo: "",
        why_hi: "a full turn",
    };
    check("robot.camera.fov", c.fov, &fov)?;
    let vfov = check("robot.camera.vfov", c.vfov, &fov)?;
    if vfov >= 180.0 {
        return Err(Error::arena(
            "robot.camera.vfov",
            format!("must be below 180 degrees, got {vfov}"),
        ));
    }
    check("robot.camera.height", c.height, &HEIGHT0)?;
    check("robot.camera.range", c.range, &RANGE)?;
    items("robot.range", r.range.len())?;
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
        if g.angles.is_empty() || g.angles.len() > MAX_RANGE_RAYS {
            return Err(Error::arena(
                format!("{f}.angles"),
                format!("needs 1 to {MAX_RANGE_RAYS} rays, got {}", g.angles.len()),
            ));
        }
        for (k, a) in g.angles.iter().enumerate() {
            // Any finite angle: it is wrapped exactly before it meets f32.
            finite(&format!("{f}.angles[{k}]"), *a)?;
        }
        check(&format!("{f}.max_range"), g.max_range, &RANGE)?;
    }
    let n = &r.noise;
    let angle = closed(0.0, MAX_ANGLE_NOISE, " degrees", "a full turn");
    let relative = closed(0.0, MAX_RELATIVE_NOISE, "", "1000 %");
    let range = closed(0.0, MAX_RANGE, " m", "the largest range");
    let pixel = closed(
        0.0,
        MAX_PIXEL_NOISE,
        " grey levels",
        "four times a pixel's range",
    );
    for (name, v, b) in [
        ("compass", n.compass, &angle),
        ("odometry_distance", n.odometry_distance, &relative),
        ("odometry_turn", n.odometry_turn, &relative),
        ("odometry_drift", n.odometry_drift, &angle),
        ("range", n.range, &range),
        ("landmark_azimuth", n.landmark_azimuth, &angle),
        ("camera", n.camera, &pixel),
    ] {
        check(&format!("robot.noise.{name}"), v, b)?;
    }
    Ok(())
}
