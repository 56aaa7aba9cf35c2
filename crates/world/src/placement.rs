//! Where things may be placed: finite points inside the arena, and discs (the robot, a
//! pillar) clear of the walls and pillars. The arena's checks share these; they know
//! nothing of the arena file's tables.

use crate::error::{Error, Result};
use crate::geometry::point_segment_distance;

/// A wall as the checks see it: its name, its centre line and its half thickness.
pub(crate) type Segment = (String, [f64; 2], [f64; 2], f64);

/// A pillar as the checks see it: its name, its centre and its radius.
pub(crate) type Disc = (String, [f64; 2], f64);

/// Checks that `v` is a finite number (an arena error at `field`).
pub(crate) fn finite(field: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::arena(
            field,
            format!("must be a finite number, got {v}"),
        ))
    }
}

/// Checks that both coordinates of `p` are finite (fields `field[0]` and `field[1]`).
pub(crate) fn point(field: &str, p: [f64; 2]) -> Result<[f64; 2]> {
    finite(&format!("{field}[0]"), p[0])?;
    finite(&format!("{field}[1]"), p[1])?;
    Ok(p)
}

/// Checks that `p` lies in the arena of `size` m, at least `margin` m from its outer wall.
pub(crate) fn inside(field: &str, p: [f64; 2], size: [f64; 2], margin: f64) -> Result<()> {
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

/// Checks that a disc of `radius` at `at` lies in the free space.
pub(crate) fn check_free(
    field: &str,
    at: [f64; 2],
    radius: f64,
    size: [f64; 2],
    segments: &[Segment],
    pillars: &[Disc],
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
