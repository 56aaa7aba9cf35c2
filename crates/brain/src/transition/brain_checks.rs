//! What a saved `TransitionBrain` must satisfy before it runs (`Validate`), and what it
//! needs of the arena (`check_arena`): every index a step or a query follows in range,
//! every length that must agree agreeing, every number finite.

use super::TransitionBrain;
use crate::brain::ArenaInfo;
use crate::check::{
    all_indices, finite, index, length, nested, non_negative, Checked, FieldError, Validate,
};
use crate::transition::consistency::{at_most, landmarks, same, zone};
use crate::transition::params::FrontEndKind;

/// An optional value checked when present.
fn maybe<T: Copy>(v: Option<T>, check: impl FnOnce(T) -> Checked) -> Checked {
    v.map_or(Ok(()), check)
}

impl Validate for TransitionBrain {
    fn validate(&self) -> Checked {
        let p = &self.params;
        nested("params", p)?;
        nested("front_end", &self.front_end)?;
        if self.front_end.kind() != p.front_end {
            return Err(FieldError::new(
                "front_end",
                format!(
                    "is a {} front end, but params.front_end is {}",
                    self.front_end.kind().name(),
                    p.front_end.name()
                ),
            ));
        }
        self.front_end.agrees(p).map_err(|e| e.under("front_end"))?;
        let places = self.front_end.places();
        nested("tags", &self.tags)?;
        at_most("tags.at", self.tags.at.len(), places, "place cells")?;

        // TP: transitions between known places.
        let t = &self.transitions;
        nested("transitions", t)?;
        same(
            "transitions.theta_r",
            &t.theta_r,
            &p.theta_r,
            "params.theta_r",
        )?;
        all_indices("transitions.departure", &t.departure, places)?;
        all_indices("transitions.arrival", &t.arrival, places)?;
        let n = t.len();

        // TC: a trace per transition.
        let c = &self.chronology;
        nested("chronology", c)?;
        same(
            "chronology.lambda",
            &c.lambda,
            &p.lambda_t,
            "params.lambda_t",
        )?;
        same("chronology.s_b", &c.s_b, &p.s_b, "params.s_b")?;
        length(
            "chronology.trace",
            c.trace.len(),
            n,
            "the number of transitions",
        )?;
        maybe(c.realised, |k| index("chronology.realised", k, n))?;

        // C: a row of synapses per transition, an ω^MB row per drive.
        length(
            "map.links",
            self.map.links.len(),
            n,
            "the number of transitions",
        )?;
        length(
            "map.drives",
            self.map.drives.len(),
            p.drives,
            "params.drives",
        )?;
        nested("map", &self.map)?;
        same("map.params", &self.map.params, &p.map, "params.map")?;

        // M^P and ω^TM: fields of nM neurons, a learned movement per transition at most.
        nested("movement", &self.movement)?;
        length("movement.m", self.movement.m.len(), p.n_m, "params.n_m")?;
        let m = &self.motor;
        nested("motor", m)?;
        same("motor.rate", &m.rate, &p.motor_rate, "params.motor_rate")?;
        if m.w.len() > n {
            return Err(FieldError::new(
                "motor.w",
                format!("has {} rows, but there are {n} transitions", m.w.len()),
            ));
        }
        for (k, row) in m.w.iter().enumerate() {
            if !row.is_empty() {
                length(&format!("motor.w[{k}]"), row.len(), p.n_m, "params.n_m")?;
            }
        }

        // The drives and the episode.
        length(
            "motivation",
            self.motivation.len(),
            p.drives,
            "params.drives",
        )?;
        for (d, &v) in self.motivation.iter().enumerate() {
            non_negative(&format!("motivation[{d}]"), v)?;
        }
        maybe(self.place, |k| index("place", k, places))?;
        maybe(self.previous_place, |k| index("previous_place", k, places))?;
        maybe(self.candidate.map(|c| c.0), |k| {
            index("candidate", k, places)
        })?;
        maybe(self.chosen, |k| index("chosen", k, n))?;
        maybe(self.target, |a| finite("target", a))?;
        finite("best_seen", self.best_seen)?;
        finite("next_time", self.next_time)
    }
}

impl TransitionBrain {
    /// The goal zone exists in `arena`, and the landmark front end has landmarks to see.
    pub(super) fn check_zones(&self, arena: &ArenaInfo) -> Checked {
        maybe(self.goal_zone, |z| zone("goal_zone", z, None, arena))?;
        if self.params.front_end == FrontEndKind::Landmarks {
            landmarks("front_end", arena)?;
        }
        Ok(())
    }
}

#[cfg(test)]
#[path = "brain_checks_tests.rs"]
mod tests;
