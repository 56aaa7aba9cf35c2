//! `TransitionBrain`: paper 000's whole architecture (Figs. 1 and 4) in the loop.
//!
//! Each iteration (every `period` seconds): place cells (P, P+) → transition cells TP →
//! chronology TC and cognitive map C (learning at each realised transition) → goal
//! gradient when a drive is motivated → T^G, the best transition from the current place
//! → M^T, its learned movement. Between iterations the heading is held; the shared
//! obstacle behaviour (`steering::Avoidance`, ours) has priority at every world step.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::chronology::Chronology;
use super::cognitive_map::CognitiveMap;
use super::front_end::{FrontEnd, Scratch};
use super::movement::{direction, MotorTransitions, MovementField};
use super::params::TransitionParams;
use super::path_integration::PlaceTags;
use super::transition_cells::TransitionCells;
use crate::brain::{ArenaInfo, Brain, BrainError, Exports};
use crate::check::{index, non_negative, Checked, FieldError};
use crate::senses::{Motor, Needs, Senses};
use crate::steering::{self, Avoidance, Obstacle};

/// The learned state and the episode's state of paper 000's brain.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransitionBrain {
    /// Parameters.
    pub params: TransitionParams,
    /// Place code and place cells.
    pub front_end: FrontEnd,
    /// TP.
    pub transitions: TransitionCells,
    /// TC.
    pub chronology: Chronology,
    /// C.
    pub map: CognitiveMap,
    /// M^P.
    pub movement: MovementField,
    /// ω^TM.
    pub motor: MotorTransitions,
    /// Motivation of each drive (the drive neurons d while planning).
    pub motivation: Vec<f32>,
    /// Learning on (latent learning runs during homing too).
    pub learning: bool,
    /// When set, entering this zone discovers the goal of drive 0 (once).
    pub goal_zone: Option<u32>,
    rng: ChaCha8Rng,
    place: Option<u32>,
    previous_place: Option<u32>,
    target: Option<f32>,
    chosen: Option<usize>,
    best_seen: f32,
    stall: u32,
    wander: u32,
    next_time: f64,
    pending: bool,
    /// The obstacle behaviour's state (its side, the stall detector, an escape).
    avoidance: Avoidance,
    /// Whether the obstacle behaviour steered the last step.
    steered: bool,
    /// A new winner of P+ not yet confirmed as the place, and its wins in a row.
    #[serde(default)]
    candidate: Option<(u32, u32)>,
    /// Where each place cell was recruited, by odometry (`params.path_integration`).
    #[serde(default)]
    pub tags: PlaceTags,
    /// Whether the last step started a stall escape (exported as an event).
    #[serde(skip)]
    escaped: bool,
    #[serde(skip)]
    scratch: Buffers,
}

#[derive(Clone, Debug, Default)]
struct Buffers {
    front: Scratch,
    places: Vec<f32>,
    tp: Vec<f32>,
    gradient: Vec<f32>,
}

impl PartialEq for Buffers {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl TransitionBrain {
    /// A brain that has learned nothing.
    pub fn new(params: TransitionParams, seed: u64) -> Self {
        Self {
            front_end: FrontEnd::new(&params),
            transitions: TransitionCells::new(params.theta_r),
            chronology: Chronology::new(params.lambda_t, params.s_b),
            map: CognitiveMap::new(params.map, params.drives),
            movement: MovementField::new(params.n_m),
            motor: MotorTransitions::new(params.motor_rate),
            motivation: vec![0.0; params.drives],
            learning: true,
            goal_zone: None,
            rng: ChaCha8Rng::seed_from_u64(seed),
            place: None,
            previous_place: None,
            target: None,
            chosen: None,
            best_seen: 0.0,
            stall: 0,
            wander: 0,
            next_time: 0.0,
            pending: true,
            avoidance: Avoidance::default(),
            steered: false,
            candidate: None,
            tags: PlaceTags::default(),
            escaped: false,
            scratch: Buffers::default(),
            params,
        }
    }

    /// The current place (winner of P+).
    pub fn place(&self) -> Option<u32> {
        self.place
    }

    /// The transition chosen by T^G at the last iteration.
    pub fn chosen(&self) -> Option<usize> {
        self.chosen
    }

    /// Sets the motivation of `drive` (0 switches it off); an unknown drive or a
    /// negative level is an error naming `drive` or `level`.
    pub fn motivate(&mut self, drive: usize, level: f32) -> Checked {
        index("drive", drive, self.motivation.len())?;
        non_negative("level", level)?;
        self.motivation[drive] = level;
        Ok(())
    }

    /// The goal gradient of the last iteration (cognitive map activity per transition).
    pub fn gradient(&self) -> Vec<f32> {
        let mut g = Vec::new();
        self.map.diffuse(&self.motivation, &mut g);
        g
    }

    /// Place-cell activities for `senses`, without learning.
    pub fn place_activities(&mut self, senses: &Senses) -> Vec<f32> {
        let mut out = Vec::new();
        let mut s = Scratch::default();
        self.perceive(senses, false, false, &mut s, &mut out);
        out
    }

    /// The front end's place activities under path integration's gate; a recruited
    /// cell is tagged with where the odometry puts it.
    fn perceive(
        &mut self,
        senses: &Senses,
        learn: bool,
        force: bool,
        s: &mut Scratch,
        out: &mut Vec<f32>,
    ) -> Option<usize> {
        let here = PlaceTags::here(senses);
        let (tags, radius) = (&self.tags, self.params.path_integration);
        let cell = self.front_end.perceive(senses, learn, force, s, out, &|a| {
            tags.gate(radius, here, a)
        });
        if let Some(c) = cell {
            self.tags.record(c, here);
        }
        cell
    }

    /// Discovers the goal of `drive` here: a place cell is learned at this very spot (if
    /// none is already centred here), the transition into it and its reflexive
    /// transition are performed, and the reflexive one is associated with the drive
    /// (eq 10 with d = 1).
    pub fn discover_goal(&mut self, drive: usize, senses: &Senses) -> Checked {
        index("drive", drive, self.motivation.len())?;
        let mut places = std::mem::take(&mut self.scratch.places);
        let mut front = std::mem::take(&mut self.scratch.front);
        self.perceive(senses, true, true, &mut front, &mut places);
        let goal = argmax(&places).map(|k| k as u32);
        self.scratch.places = places;
        self.scratch.front = front;
        let Some(goal) = goal else { return Ok(()) };
        // Enter the goal place, then stay in it: both transitions are realised. Entering
        // it is a change of place, so the movement made since the last one is learned for
        // the transition into the goal (eqs 12 and 14 with ε^P = 1).
        self.candidate = None;
        let entered = self.transit(goal);
        self.movement.update(senses.compass as f32, entered);
        if entered && self.learning {
            if let Some(k) = self.chronology.realised {
                self.motor.learn(k, &self.movement.m);
            }
        }
        self.transit(goal);
        if let Some(gg) = self.transitions.find(goal, goal) {
            self.map.associate(drive, gg, 1.0);
        }
        Ok(())
    }

    /// One pass of TP, TC and C with `place` as the current place. Returns ε^P.
    fn transit(&mut self, place: u32) -> bool {
        let previous = self.place.unwrap_or(place);
        let changed = self.place.is_some_and(|p| p != place);
        self.previous_place = Some(previous);
        self.place = Some(place);
        let mut tp = std::mem::take(&mut self.scratch.tp);
        self.transitions.activities(previous, place, &mut tp);
        if self.learning && self.transitions.learn(previous, place, &tp).is_some() {
            self.transitions.activities(previous, place, &mut tp);
            self.map.resize(self.transitions.len());
        }
        let realised = self.chronology.update(&tp);
        if realised && self.learning {
            if let Some(current) = self.chronology.two_most_active().0 {
                self.map.learn(current, &self.chronology.trace, 0.0);
            }
        }
        self.scratch.tp = tp;
        changed
    }

    /// The current place given this iteration's winner of P+: the winner once it has won
    /// `confirm` iterations in a row, else the current place (`params.confirm`).
    fn confirmed(&mut self, winner: u32) -> u32 {
        let Some(current) = self.place else {
            return winner;
        };
        if winner == current || self.params.confirm <= 1 {
            self.candidate = None;
            return winner;
        }
        let wins = match self.candidate {
            Some((c, n)) if c == winner => n + 1,
            _ => 1,
        };
        if wins >= self.params.confirm {
            self.candidate = None;
            winner
        } else {
            self.candidate = Some((winner, wins));
            current
        }
    }

    /// One iteration of the network.
    fn iterate(&mut self, senses: &Senses, exports_place: &mut Option<usize>) {
        let mut places = std::mem::take(&mut self.scratch.places);
        let mut front = std::mem::take(&mut self.scratch.front);
        *exports_place = self.perceive(senses, self.learning, false, &mut front, &mut places);
        let winner = argmax(&places).map(|k| k as u32);
        self.scratch.places = places;
        self.scratch.front = front;
        let Some(winner) = winner else {
            self.target.get_or_insert(senses.compass as f32);
            return;
        };
        let place = self.confirmed(winner);
        let changed = self.transit(place);

        // Goal discovery by zone (the `--goal` protocol).
        if let Some(z) = self.goal_zone {
            if senses.zones.contains(&z) {
                self.goal_zone = None;
                // Drive 0 exists: there is at least one.
                let _ = self.discover_goal(0, senses);
            }
        }

        // Eq 12 with θU = the compass; eq 14 at a change of place for the transition
        // just realised (T^G = T^C+ at ε^T, eq 8's learning regime).
        self.movement.update(senses.compass as f32, changed);
        if changed && self.learning {
            if let Some(k) = self.chronology.realised {
                self.motor.learn(k, &self.movement.m);
            }
        }

        // Planning: the gradient gates the transitions possible from here (T^G).
        self.chosen = None;
        let motivated = self.motivation.iter().any(|&m| m > 0.0);
        if motivated && self.wander > 0 {
            // Stall recovery: a few iterations of exploration (latent learning goes on).
            self.wander -= 1;
        } else if motivated {
            let mut g = std::mem::take(&mut self.scratch.gradient);
            self.map.diffuse(&self.motivation, &mut g);
            let mut best: Option<(usize, f32)> = None;
            for k in 0..self.transitions.len() {
                if self.transitions.departure[k] != place {
                    continue;
                }
                let v = g.get(k).copied().unwrap_or(0.0);
                if v > 0.0 && best.is_none_or(|b| v > b.1) {
                    best = Some((k, v));
                }
            }
            self.scratch.gradient = g;
            if let Some((k, v)) = best {
                // No progress up the gradient for `patience` iterations: a local minimum
                // of the learned graph; explore for a while.
                if v > self.best_seen + 1e-6 {
                    self.best_seen = v;
                    self.stall = 0;
                } else {
                    self.stall += 1;
                }
                if self.stall >= self.params.patience {
                    self.stall = 0;
                    self.best_seen = 0.0;
                    self.wander = self.params.wander;
                    self.target = Some(
                        self.rng
                            .random_range(-std::f32::consts::PI..std::f32::consts::PI),
                    );
                    return;
                }
                self.chosen = Some(k);
                if self.transitions.arrival[k] != place {
                    // Eq 13: the movement learned for the chosen transition.
                    if let Some(dir) = self.motor.recall(k).and_then(direction) {
                        self.target = Some(dir);
                    }
                }
                // The reflexive goal transition wins in the goal place: hold the heading.
                return;
            }
        }
        // Exploration (Section IV): a new random direction on entering a new place.
        if changed || self.target.is_none() {
            let held = self.target.unwrap_or(senses.compass as f32);
            self.target = Some(self.explore_direction(held));
        }
    }

    /// The exploration's next direction: uniform over the circle (the paper's
    /// pseudo-random walk) or, with `explore_turn` under π (ours), within that many
    /// radians of the held direction.
    fn explore_direction(&mut self, held: f32) -> f32 {
        use std::f32::consts::PI;
        let w = self.params.explore_turn;
        if w >= PI {
            return self.rng.random_range(-PI..PI);
        }
        let a = held + self.rng.random_range(-w..w);
        (a + PI).rem_euclid(std::f32::consts::TAU) - PI
    }
}

fn argmax(v: &[f32]) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (k, &x) in v.iter().enumerate() {
        if x > 0.0 && best.is_none_or(|b| x > v[b]) {
            best = Some(k);
        }
    }
    best
}

#[path = "brain_loop.rs"]
mod brain_loop;

#[path = "brain_checks.rs"]
mod checks;

#[cfg(test)]
#[path = "brain_tests.rs"]
mod tests;
