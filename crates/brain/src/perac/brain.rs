//! `PerAcBrain`: paper 001's first assembled brain, the PerAc homing of Section 4 with
//! the motivated attraction basins of eq 2, in the loop.
//!
//! Teaching ("turn back and look"): the experiment puts the robot at a few points around
//! a goal and calls [`PerAcBrain::learn_place`] there, which recruits a place cell (eq 1)
//! from the landmark azimuths seen now, associates the direction toward the goal with it
//! (the PerAc bloc) and sets M_ij = 1 for the goal's motivation (eq 2).
//!
//! Each iteration (every `period` seconds): place-cell activities → motivated scores
//! Act_Pi·max_j(M_ij·Motiv_j) → the direction of the most recognised motivated place
//! (or of the `k` most, combined) becomes the heading. Between iterations the heading
//! is held; the obstacle-avoidance reflex has priority at every world step, and the
//! heading it leaves the robot on is held for `reflex_hold` seconds.

use serde::{Deserialize, Serialize};

use super::attraction::{Attraction, MAX_MOTIVATIONS};
use super::azimuth_input::{AzimuthInput, AzimuthSource};
use super::place_action::{PerAc, PerAcParams};
use super::place_cells::{AzimuthPlaceCells, PlaceCellParams, Sighting};
use crate::brain::{ArenaInfo, Brain, BrainError, Exports};
use crate::check::{count, nested, non_negative, positive, Checked, FieldError, Validate};
use crate::senses::{Motor, Needs, Senses};
use crate::steering::{self, AvoidParams, Avoidance, Obstacle};

/// Parameters of the assembled brain.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PerAcBrainParams {
    /// Where eq 1's azimuths come from: `"landmarks"` (the landmark sensor) or `"visual"`
    /// (paper 000's visual system on the panorama).
    #[serde(default)]
    pub front_end: AzimuthSource,
    /// RT and the size bound of the place cells (eq 1).
    pub place_cells: PlaceCellParams,
    /// k, the number of places per goal and their distance to it (Section 4).
    pub perac: PerAcParams,
    /// Number of motivations (goals of eq 2), in 1..=[`MAX_MOTIVATIONS`]. Ours: 2.
    pub motivations: usize,
    /// Time between two iterations of the network (s). Ours: 0.5 s.
    pub period: f64,
    /// Cruising speed (m/s). Ours, as paper 000's brain.
    pub speed: f64,
    /// Proportional gain from heading error to turn rate (1/s).
    pub heading_gain: f64,
    /// Range readings below this trigger the reflex (m).
    pub reflex_distance: f32,
    /// Turn rate of the reflex (rad/s).
    pub reflex_turn: f64,
    /// How long the heading the reflex left is held before PerAc steers again (s).
    pub reflex_hold: f64,
    /// The obstacle behaviour: `"reflex"` (the default, the brains' reflex: turn away at
    /// `reflex_distance`, `reflex_turn`; with it the paper's experiments reproduce) or
    /// `"avoidance"` (ours: the shared behaviour that keeps its side until clear and
    /// escapes a stall, `avoid`; on the t-maze it makes choices without a need, so it is
    /// opt-in).
    #[serde(default)]
    pub obstacle: Obstacle,
    /// The shared avoidance's parameters (with `obstacle = "avoidance"`).
    #[serde(default = "crate::steering::paper_avoid")]
    pub avoid: AvoidParams,
}

impl Validate for PerAcBrainParams {
    fn validate(&self) -> Checked {
        nested("place_cells", &self.place_cells)?;
        nested("perac", &self.perac)?;
        count("motivations", self.motivations, 1, MAX_MOTIVATIONS as u64)?;
        positive("period", self.period)?;
        positive("speed", self.speed)?;
        positive("heading_gain", self.heading_gain)?;
        positive("reflex_distance", self.reflex_distance)?;
        positive("reflex_turn", self.reflex_turn)?;
        non_negative("reflex_hold", self.reflex_hold)?;
        nested("avoid", &self.avoid)
    }
}

impl Default for PerAcBrainParams {
    fn default() -> Self {
        Self {
            front_end: AzimuthSource::Landmarks,
            place_cells: PlaceCellParams::default(),
            perac: PerAcParams::default(),
            motivations: 2,
            period: 0.5,
            speed: 0.15,
            heading_gain: 2.0,
            reflex_distance: 0.2,
            reflex_turn: 2.0,
            reflex_hold: 2.0,
            obstacle: Obstacle::Reflex,
            avoid: crate::steering::paper_avoid(),
        }
    }
}

/// What the network computes for one view, without learning.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Evaluation {
    /// Eq 2, Pot = max_i Act_Pi·max_j(M_ij·Motiv_j).
    pub potential: f32,
    /// The most recognised motivated place (the winner of the PerAc read-out).
    pub winner: Option<usize>,
    /// The direction the read-out chose (absolute, rad), when a place is motivated.
    pub direction: Option<f32>,
}

/// The learned state and the episode's state of paper 001's PerAc brain.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PerAcBrain {
    /// Parameters.
    pub params: PerAcBrainParams,
    /// Eq 1's place cells.
    pub cells: AzimuthPlaceCells,
    /// The place → movement associations.
    pub perac: PerAc,
    /// M_ij of eq 2.
    pub attraction: Attraction,
    /// Motiv_j.
    pub motivation: Vec<f32>,
    /// Where eq 1's azimuths come from (the landmark sensor or the camera).
    #[serde(default)]
    pub input: AzimuthInput,
    target: Option<f32>,
    last: Option<Evaluation>,
    next_time: f64,
    hold_until: f64,
    pending: bool,
    reflex: bool,
    /// The state of the shared obstacle behaviour.
    #[serde(default)]
    avoidance: Avoidance,
    #[serde(skip)]
    scratch: Buffers,
}

#[derive(Clone, Debug, Default)]
struct Buffers {
    seen: Vec<Sighting>,
    raw: Vec<crate::vision::Sighting>,
    act: Vec<f32>,
    scores: Vec<f32>,
}

impl PartialEq for Buffers {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl PerAcBrain {
    /// A brain that has learned nothing, every motivation off, reading its azimuths
    /// from `params.front_end`.
    pub fn new(params: PerAcBrainParams) -> Self {
        Self {
            cells: AzimuthPlaceCells::new(params.place_cells),
            perac: PerAc::new(params.perac),
            attraction: Attraction::new(params.motivations),
            motivation: vec![0.0; params.motivations],
            input: AzimuthInput::new(params.front_end),
            target: None,
            last: None,
            next_time: 0.0,
            hold_until: 0.0,
            pending: true,
            reflex: false,
            avoidance: Avoidance::default(),
            scratch: Buffers::default(),
            params,
        }
    }

    /// Number of place cells.
    pub fn places(&self) -> usize {
        self.cells.len()
    }

    /// The sightings of `senses` into the scratch buffer (learning visual landmarks
    /// with `learn`).
    fn read(&mut self, senses: &Senses, learn: bool) -> Vec<Sighting> {
        let mut seen = std::mem::take(&mut self.scratch.seen);
        let mut raw = std::mem::take(&mut self.scratch.raw);
        self.input.read(senses, learn, &mut raw, &mut seen);
        self.scratch.raw = raw;
        seen
    }

    /// The last iteration's evaluation.
    pub fn last(&self) -> Option<Evaluation> {
        self.last
    }

    /// Sets Motiv_j (unknown motivations are ignored; negative levels count as 0).
    pub fn motivate(&mut self, motivation: usize, level: f32) {
        if let Some(m) = self.motivation.get_mut(motivation) {
            *m = level.max(0.0);
        }
    }

    /// "Turn back and look": recruits a place cell from the landmarks seen now (always,
    /// even near a known place), associates `direction` (absolute, rad: the way to the
    /// goal from here) with it and ties it to `motivation` (M = 1). Returns the new
    /// place, or None when no landmark is seen, the cells are full or the motivation is
    /// unknown.
    pub fn learn_place(
        &mut self,
        motivation: usize,
        direction: f32,
        senses: &Senses,
    ) -> Option<usize> {
        if motivation >= self.params.motivations {
            return None;
        }
        let seen = self.read(senses, true);
        let mut act = std::mem::take(&mut self.scratch.act);
        self.cells.activities(&seen, &mut act);
        let cell = self.cells.force_learn(&seen, &mut act);
        self.scratch.seen = seen;
        self.scratch.act = act;
        let cell = cell?;
        self.perac.associate(cell, direction);
        self.attraction.resize(self.cells.len());
        self.attraction.set_goal(cell, motivation);
        Some(cell)
    }

    /// The potential, the winner and the chosen direction for `senses`, without learning
    /// and without changing the episode.
    pub fn evaluate(&mut self, senses: &Senses) -> Evaluation {
        let seen = self.read(senses, false);
        let mut act = std::mem::take(&mut self.scratch.act);
        let mut scores = std::mem::take(&mut self.scratch.scores);
        self.cells.activities(&seen, &mut act);
        let (potential, _) = self.attraction.potential(&act, &self.motivation);
        self.attraction.scores(&act, &self.motivation, &mut scores);
        let m = self.perac.movement(&scores);
        self.scratch.seen = seen;
        self.scratch.act = act;
        self.scratch.scores = scores;
        Evaluation {
            potential,
            winner: m.map(|m| m.winner),
            direction: m.map(|m| m.direction),
        }
    }
}

impl Brain for PerAcBrain {
    fn name(&self) -> &str {
        "perac"
    }

    fn place_units(&mut self, senses: &Senses) -> Option<Vec<f32>> {
        let seen = self.read(senses, false);
        let mut act = Vec::new();
        self.cells.activities(&seen, &mut act);
        self.scratch.seen = seen;
        Some(act)
    }

    fn place_needs(&self) -> Needs {
        self.input.needs()
    }

    fn needs(&self) -> Needs {
        let input = self.input.needs();
        Needs {
            landmarks: self.pending && input.landmarks,
            camera: self.pending && input.camera,
            range: true,
            ..Needs::default()
        }
    }

    fn step(&mut self, senses: &Senses) -> Result<Motor, BrainError> {
        let p = self.params;
        if crate::brain::iteration_due(senses, self.next_time) {
            let e = self.evaluate(senses);
            if senses.time >= self.hold_until {
                if let Some(d) = e.direction {
                    self.target = Some(d);
                }
            }
            self.last = Some(e);
            self.pending = crate::brain::schedule_next(&mut self.next_time, senses, p.period);
        } else {
            self.pending = crate::brain::next_due(senses, self.next_time);
        }

        // The obstacle behaviour has priority over everything the network proposes.
        let target = self.target.unwrap_or(senses.compass as f32) as f64;
        let wanted = steering::heading(target, senses.compass, p.heading_gain, p.speed);
        let (m, avoiding) = steering::obstacle(
            p.obstacle,
            &mut self.avoidance,
            &p.avoid,
            senses,
            wanted,
            p.reflex_distance,
            p.speed,
            p.reflex_turn,
        );
        if avoiding {
            self.reflex = true;
            return Ok(m);
        }
        if self.reflex {
            // Leaving the reflex: go on the way it turned the robot for a while.
            self.reflex = false;
            self.target = Some(senses.compass as f32);
            self.hold_until = senses.time + p.reflex_hold;
            return Ok(steering::heading(
                senses.compass,
                senses.compass,
                p.heading_gain,
                p.speed,
            ));
        }
        Ok(m)
    }

    fn reset(&mut self) {
        self.target = None;
        self.last = None;
        self.next_time = 0.0;
        self.hold_until = 0.0;
        self.pending = true;
        self.reflex = false;
        self.avoidance.reset();
    }

    fn check_arena(&self, arena: &ArenaInfo) -> Result<(), FieldError> {
        self.check_landmarks(arena)
    }

    fn export(&self, out: &mut Exports) {
        let e = self.last;
        let f = |o: Option<usize>| o.map(|v| v as f32).unwrap_or(-1.0);
        out.set("perac.winner", &[f(e.and_then(|e| e.winner))]);
        out.set("perac.places", &[self.cells.len() as f32]);
        out.set("perac.potential", &[e.map_or(0.0, |e| e.potential)]);
        out.set(
            "perac.direction",
            &[e.and_then(|e| e.direction).unwrap_or(f32::NAN)],
        );
        out.set("perac.motivation", &self.motivation);
    }
}

#[path = "brain_checks.rs"]
mod checks;

#[cfg(test)]
#[path = "brain_tests.rs"]
mod tests;
