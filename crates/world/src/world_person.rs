//! The person's public controls on [`World`]: its walker and pose, its mode, a target
//! to walk to, a place to stand. Its body, grid and walker are made in `person_body.rs`.

use rapier2d::prelude::*;

use crate::config::LandmarkKind;
use crate::error::{finite, Error, Result};
use crate::person::{PersonMode, Walker};
use crate::person_body::PersonBody;
use crate::world::World;

impl World {
    fn person_mut(&mut self) -> Result<&mut PersonBody> {
        self.person
            .as_mut()
            .ok_or_else(|| Error::value("person", "this arena has no [person]"))
    }

    /// The person's walker (mode, path, planning grid), if the arena has a person.
    pub fn person(&self) -> Option<&Walker> {
        self.person.as_ref().map(|p| &p.walker)
    }

    /// The person's entity id (as in `Panorama::hit`), if the arena has a person.
    pub fn person_entity(&self) -> Option<usize> {
        self.person.as_ref().map(|p| p.entity)
    }

    /// The person's pose: x, y (m) and the direction of its last motion (rad).
    pub fn person_pose(&self) -> Option<[f64; 3]> {
        self.person.as_ref().map(|p| {
            let [x, y] = p.walker.position();
            [x, y, p.walker.heading()]
        })
    }

    /// Whether the person moved in the last step (false without a person).
    pub fn person_moving(&self) -> bool {
        self.person.as_ref().is_some_and(|p| p.walker.moving())
    }

    /// Sets how the person chooses where to walk. Scripted points must be reachable.
    pub fn set_person_mode(&mut self, mode: PersonMode) -> Result<()> {
        if let PersonMode::Scripted { points, .. } = &mode {
            let walker = &self.person_mut()?.walker;
            if points.is_empty() {
                return Err(Error::value("points", "needs at least one point"));
            }
            for (i, q) in points.iter().enumerate() {
                finite(&format!("points[{i}][0]"), q[0])?;
                finite(&format!("points[{i}][1]"), q[1])?;
                if !walker.can_reach(*q) {
                    return Err(Error::value(
                        format!("points[{i}]"),
                        format!("({}, {}) cannot be reached by the person", q[0], q[1]),
                    ));
                }
            }
        }
        self.person_mut()?.walker.set_mode(mode);
        Ok(())
    }

    /// Sends the person to (x, y) along a geodesic; it stands there once arrived.
    pub fn set_person_target(&mut self, x: f64, y: f64) -> Result<()> {
        finite("x", x)?;
        finite("y", y)?;
        let p = self.person_mut()?;
        if !p.walker.walk_to([x, y]) {
            return Err(Error::value(
                "x, y",
                format!("({x}, {y}) cannot be reached by the person"),
            ));
        }
        Ok(())
    }

    /// Puts the person at (x, y), standing still, if a disc of its radius fits there
    /// clear of the obstacles that stop it and of the robot.
    pub fn set_person_stand(&mut self, x: f64, y: f64) -> Result<()> {
        finite("x", x)?;
        finite("y", y)?;
        let radius = self.person_mut()?.walker.config().radius;
        let mut cfg = self.config.clone();
        cfg.walls.extend(self.added.iter().cloned());
        cfg.landmarks.retain(|l| l.kind == LandmarkKind::Pillar);
        crate::person_check::person_free(&cfg, "x, y", [x, y], radius)
            .map_err(|e| Error::value(e.field, e.message))?;
        let r = self.pose();
        if (r[0] - x).hypot(r[1] - y) < radius + self.config.robot.radius {
            return Err(Error::value(
                "x, y",
                format!("({x}, {y}): the person would overlap the robot"),
            ));
        }
        let p = self.person_mut()?;
        p.walker.place([x, y]);
        let h = p.collider;
        self.physics.colliders[h].set_translation(Vector::new(x as f32, y as f32));
        // Refresh the query structure now, so that ray casts see the person there.
        self.physics.detect_collisions(&(), &());
        Ok(())
    }
}
