//! The `Brain` interface of `TransitionBrain`: the world step (the obstacle behaviour's
//! priority, an iteration every `period` seconds, the heading held in between), the
//! episode's reset, the arena check and the exported channels.

use super::*;

impl Brain for TransitionBrain {
    fn name(&self) -> &str {
        "transition"
    }

    fn place_units(&mut self, senses: &Senses) -> Option<Vec<f32>> {
        Some(self.place_activities(senses))
    }

    fn place_needs(&self) -> Needs {
        self.front_end.needs()
    }

    fn needs(&self) -> Needs {
        let mut n = if self.pending {
            self.front_end.needs()
        } else {
            Needs::default()
        };
        n.range = true;
        n
    }

    fn step(&mut self, senses: &Senses) -> Result<Motor, BrainError> {
        let p = self.params;
        if crate::brain::iteration_due(senses, self.next_time) {
            let mut recruited = None;
            self.iterate(senses, &mut recruited);
            self.pending = crate::brain::schedule_next(&mut self.next_time, senses, p.period);
        } else {
            self.pending = crate::brain::next_due(senses, self.next_time);
        }

        // The obstacle behaviour has priority over everything the network proposes.
        let target = self.target.unwrap_or(senses.compass as f32) as f64;
        let wanted = steering::heading(target, senses.compass, p.heading_gain, p.speed);
        let before = self.avoidance.escapes();
        // Homing, the way the robot came is the way it planned to leave: the escape turns
        // to the most open ray (the stall recovery's wander does the rest).
        let mut avoid = p.avoid;
        avoid.retrace &= !self.motivation.iter().any(|&m| m > 0.0);
        let (m, overriding) = match p.obstacle {
            Obstacle::Avoidance => {
                let m = self.avoidance.step(&avoid, senses, wanted);
                (m, self.avoidance.is_avoiding())
            }
            Obstacle::Reflex => {
                let r = steering::reflex(&senses.range, p.avoid.distance, p.speed, p.avoid.turn);
                let m = self.avoidance.guard(&avoid, senses, r.unwrap_or(wanted));
                (m, r.is_some() || self.avoidance.is_escaping())
            }
        };
        self.escaped = self.avoidance.escapes() > before;
        // Turning away or escaping overrides the network; a nudge away from a wall
        // alongside does not (the held heading stays the network's).
        if overriding || self.escaped {
            self.steered = true;
            return Ok(m);
        }
        if self.steered {
            // Leaving the obstacle behaviour: go on the way it turned the robot.
            self.steered = false;
            self.target = Some(senses.compass as f32);
            return Ok(steering::heading(
                senses.compass,
                senses.compass,
                p.heading_gain,
                p.speed,
            ));
        }
        if senses.bump && p.contact_heading {
            // Grazing a wall the held heading leads into (the nudge away from a flank
            // and the heading controller balance at contact): hold the heading the
            // contact leaves instead, as after the obstacle behaviour (ours).
            self.target = Some(senses.compass as f32);
        }
        Ok(m)
    }

    fn reset(&mut self) {
        self.place = None;
        self.previous_place = None;
        self.target = None;
        self.chosen = None;
        self.best_seen = 0.0;
        self.stall = 0;
        self.wander = 0;
        self.next_time = 0.0;
        self.pending = true;
        self.avoidance.reset();
        self.steered = false;
        self.candidate = None;
        self.escaped = false;
        self.movement = MovementField::new(self.params.n_m);
        self.chronology.realised = None;
        self.chronology.trace.iter_mut().for_each(|c| *c = 0.0);
    }

    fn check_arena(&self, arena: &ArenaInfo) -> Result<(), FieldError> {
        self.check_zones(arena)
    }

    fn export(&self, out: &mut Exports) {
        let f = |o: Option<u32>| o.map(|v| v as f32).unwrap_or(-1.0);
        out.set("transition.place", &[f(self.place)]);
        out.set("transition.place_cells", &[self.front_end.places() as f32]);
        out.set("transition.transitions", &[self.transitions.len() as f32]);
        out.set(
            "transition.chosen",
            &[self.chosen.map(|k| k as f32).unwrap_or(-1.0)],
        );
        out.set(
            "transition.drive",
            &[self.motivation.first().copied().unwrap_or(0.0)],
        );
        out.set("transition.target", &[self.target.unwrap_or(f32::NAN)]);
        out.set("transition.movement", &self.movement.m);
        if self.escaped {
            out.event("avoid.escape", 1.0);
        }
        if let FrontEnd::Visual { vision, .. } = &self.front_end {
            // Focus points of the last perception as (column, row) pairs, for display.
            let pts: Vec<f32> = vision
                .focus_points()
                .iter()
                .flat_map(|p| [p.column as f32, p.row as f32])
                .collect();
            out.set("vision.focus", &pts);
        }
    }
}
