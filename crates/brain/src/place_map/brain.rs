//! `MapBrain`: paper 001's cognitive map of places (Section 5, eq 3; appendix) in the
//! loop.
//!
//! Each iteration (every `period` seconds): eq 1's place cells from the landmark
//! azimuths → recruitment when max_i Act_Pi < RT, or forced at the end of an obstacle
//! avoidance → the recognised place i* = argmax_i Act_Pi → eq 3's links between
//! successively recognised places (`PlaceMap::step`, dR/dt = `reward_rate`) and, for each
//! link i → j, the running circular mean of the direction the robot moved in from i to
//! j → goal discovery in a zone → with a motivation on, the max-rule goal diffusion and
//! the sub-goal chain (`Subgoals`): the most active neighbour of the current place is
//! the sub-goal, the stored direction of the link toward it is the heading, and the
//! sub-goal is inhibited once reached. With no motivation the robot explores: a random
//! heading kept while crossing a place, a new one on entering another place; with
//! a sated motivation (negative level, the appendix) its goals repel: the signed
//! diffusion's most active neighbour leads away from them. Between
//! iterations the heading is held; the obstacle-avoidance reflex has priority at every
//! world step.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::goal_places::GoalPlaces;
use super::links::PlaceMap;
use super::params::MapBrainParams;
use super::subgoals::Subgoals;
use crate::brain::{ArenaInfo, Brain, BrainError, Exports};
use crate::check::FieldError;
use crate::perac::azimuth_input::AzimuthInput;
use crate::perac::place_cells::{AzimuthPlaceCells, Sighting};
use crate::senses::{Motor, Needs, Senses};
use crate::steering::{self, Avoidance};

/// What set the heading at an iteration (exported as `map.mode`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// Random exploration (no motivation, or no known way to a goal).
    #[default]
    Explore = 0,
    /// Away from the repelling (sated) goals.
    Repelled = 1,
    /// The sub-goal chain.
    Subgoal = 2,
    /// The potential's ascent.
    Potential = 3,
    /// PerAc homing in a goal place.
    Homing = 4,
    /// Climbing a goal place's recognition (no PerAc places).
    Climb = 5,
    /// A few random headings after a stall.
    Wander = 6,
    /// Climbing the recognition of the sub-goal.
    Attraction = 7,
}

/// The learned state and the episode's state of the cognitive-map brain.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapBrain {
    /// Parameters.
    pub params: MapBrainParams,
    /// Eq 1's place cells.
    pub cells: AzimuthPlaceCells,
    /// Eq 3's links W_ij.
    pub map: PlaceMap,
    /// `directions[i]`: (j, Σcos, Σsin) of the unit movement directions recorded at the
    /// transitions i → j, sorted by j: their circular mean is the way from i to j.
    pub directions: Vec<Vec<(u32, f32, f32)>>,
    /// `goals[m]`: the goal places of motivation m.
    pub goals: Vec<Vec<u32>>,
    /// Motiv_m.
    pub motivation: Vec<f32>,
    /// (zone index, motivation): standing in the zone marks the current place as a goal
    /// of that motivation.
    pub goal_zones: Vec<(u32, usize)>,
    /// Learning (recruitment, links, directions) on.
    pub learning: bool,
    /// The sub-goal chain.
    pub plan: Subgoals,
    /// PerAc's goal places (paper 001, Sections 4–5), outside the map: the local homing
    /// that takes over from the plan near the goal.
    #[serde(default)]
    pub homing: GoalPlaces,
    /// Where eq 1's azimuths come from (the landmark sensor or the camera).
    #[serde(default)]
    pub input: AzimuthInput,
    /// What set the heading at the last iteration.
    #[serde(default)]
    pub mode: Mode,
    /// The goal activity G of the last iteration.
    pub activity: Vec<f32>,
    /// dR/dt of the coming iterations, added to `params.reward_rate` (e.g. a negative
    /// reward while crossing a dangerous area, Section 6.1).
    #[serde(default)]
    pub reward: f32,
    /// The most negative reward since the last place change.
    #[serde(default)]
    transit: f32,
    rng: ChaCha8Rng,
    place: Option<usize>,
    recognition: f32,
    moved: [f64; 2],
    target: Option<f32>,
    dwell: u32,
    /// The sub-goal chased and for how many iterations (a sub-goal the robot cannot
    /// reach, e.g. behind a pillar, is given up after `patience`).
    #[serde(default)]
    chase: (Option<usize>, u32),
    /// Progress along the gradient: the best G/max(s) reached while planning and the
    /// iterations since (a robot going round in circles among overlapping places, whose
    /// winner changes every iteration, makes none).
    #[serde(default)]
    progress: (f32, u32),
    /// Iterations left on the sub-goal chain after the potential's ascent stalled (at a
    /// local maximum of the interpolated potential, e.g. in a doorway).
    #[serde(default)]
    fallback: u32,
    /// Dead-reckoned position (odometry steps turned by the compass; drifts, used only
    /// over the last `2·patience` iterations).
    #[serde(default)]
    position: [f64; 2],
    /// The positions of the last `2·patience` planning iterations.
    #[serde(default)]
    track: std::collections::VecDeque<[f32; 2]>,
    wandering: u32,
    next_time: f64,
    hold_until: f64,
    pending: bool,
    reflex: bool,
    avoided: bool,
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
    sources: Vec<f32>,
    /// The links both ways, rebuilt each planning iteration (`MapBrainParams::both_ways`).
    graph: Option<PlaceMap>,
}

impl PartialEq for Buffers {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl MapBrain {
    /// A brain that has learned nothing, every motivation off, reading its azimuths from
    /// `params.front_end`.
    pub fn new(params: MapBrainParams, seed: u64) -> Self {
        Self {
            cells: AzimuthPlaceCells::new(params.place_cells),
            map: PlaceMap::new(params.map),
            directions: Vec::new(),
            goals: vec![Vec::new(); params.motivations],
            motivation: vec![0.0; params.motivations],
            goal_zones: Vec::new(),
            learning: true,
            plan: Subgoals::default(),
            homing: GoalPlaces {
                cells: AzimuthPlaceCells::new(params.place_cells),
                ..GoalPlaces::default()
            },
            input: AzimuthInput::new(params.front_end),
            activity: Vec::new(),
            mode: Mode::Explore,
            reward: 0.0,
            transit: 0.0,
            rng: ChaCha8Rng::seed_from_u64(seed),
            place: None,
            recognition: 0.0,
            moved: [0.0; 2],
            target: None,
            dwell: 0,
            chase: (None, 0),
            progress: (0.0, 0),
            fallback: 0,
            position: [0.0; 2],
            track: std::collections::VecDeque::new(),
            wandering: 0,
            next_time: 0.0,
            hold_until: 0.0,
            pending: true,
            reflex: false,
            avoided: false,
            avoidance: Avoidance::default(),
            scratch: Buffers::default(),
            params,
        }
    }

    /// The sightings of `senses` (learning visual landmarks with `learn`), in the
    /// scratch buffer's allocation.
    pub(crate) fn read(&mut self, senses: &Senses, learn: bool) -> Vec<Sighting> {
        let mut seen = std::mem::take(&mut self.scratch.seen);
        let mut raw = std::mem::take(&mut self.scratch.raw);
        self.input.read(senses, learn, &mut raw, &mut seen);
        self.scratch.raw = raw;
        seen
    }

    /// Number of places.
    pub fn places(&self) -> usize {
        self.cells.len()
    }

    /// Number of links.
    pub fn links(&self) -> usize {
        self.map.synapses()
    }

    /// The place recognised at the last iteration.
    pub fn place(&self) -> Option<usize> {
        self.place
    }

    /// The current sub-goal.
    pub fn subgoal(&self) -> Option<usize> {
        self.plan.target
    }

    /// The goal activity of the current place (0 without one).
    pub fn goal_activity(&self) -> f32 {
        self.place
            .and_then(|p| self.activity.get(p).copied())
            .unwrap_or(0.0)
    }

    /// Sets Motiv_m (unknown motivations are ignored). A negative level makes the goals
    /// of m repellers (the appendix's sated goals). A change of sign releases the plan.
    pub fn motivate(&mut self, motivation: usize, level: f32) {
        if let Some(m) = self.motivation.get_mut(motivation) {
            // The plan depends on which motivations attract or repel, not on how much
            // (the gradient's order is unchanged by a common scale): a level that moves
            // without changing its sign keeps the sub-goal chain.
            if m.total_cmp(&0.0) != level.total_cmp(&0.0) {
                self.plan.release();
            }
            *m = level;
        }
    }

    /// Marks `place` as a goal of `motivation`. False when either is unknown.
    pub fn set_goal(&mut self, place: usize, motivation: usize) -> bool {
        if place >= self.places() || motivation >= self.goals.len() {
            return false;
        }
        let g = &mut self.goals[motivation];
        if !g.contains(&(place as u32)) {
            g.push(place as u32);
        }
        true
    }

    /// "Turn back and look" (PerAc, paper 001 Section 4): learns a goal place from the
    /// landmarks seen now, associated with `direction` (absolute, rad: the way to the
    /// goal from here) and with `motivation`. In a goal place of the map of a motivation
    /// on, the robot follows the direction of the most recognised
    /// goal place instead of the plan. Returns the goal place's index, or None when no
    /// landmark is seen, the cells are full or the motivation is unknown.
    pub fn learn_goal_place(
        &mut self,
        motivation: usize,
        direction: f32,
        senses: &Senses,
    ) -> Option<usize> {
        if motivation >= self.motivation.len() {
            return None;
        }
        let seen = self.read(senses, self.learning);
        let mut act = std::mem::take(&mut self.scratch.act);
        self.homing.cells.activities(&seen, &mut act);
        let cell = self.homing.cells.force_learn(&seen, &mut act);
        self.scratch.seen = seen;
        self.scratch.act = act;
        let cell = cell?;
        self.homing.perac.associate(cell, direction);
        self.homing.motivation.resize(cell + 1, 0);
        self.homing.motivation[cell] = motivation as u32;
        Some(cell)
    }

    /// Number of PerAc goal places.
    pub fn goal_places(&self) -> usize {
        self.homing.cells.len()
    }

    /// The most recognised place for `senses` and its activity, without learning.
    pub fn recognise(&mut self, senses: &Senses) -> (Option<usize>, f32) {
        let seen = self.read(senses, false);
        let mut act = std::mem::take(&mut self.scratch.act);
        self.cells.activities(&seen, &mut act);
        let w = AzimuthPlaceCells::winner(&act);
        let a = w.map_or(0.0, |w| act[w]);
        self.scratch.seen = seen;
        self.scratch.act = act;
        (w, a)
    }

    /// Rebuilds the graph the plan uses: the links both ways, or the map itself.
    fn refresh_graph(&mut self) {
        self.map.resize(self.places());
        self.scratch.graph = self.params.both_ways.then(|| self.map.both_ways());
    }

    /// The graph the plan uses (after `refresh_graph`).
    pub(crate) fn graph(&self) -> &PlaceMap {
        self.scratch.graph.as_ref().unwrap_or(&self.map)
    }

    /// The goal activity of every place under the current motivations (max rule).
    pub fn goal_activities(&mut self) -> Vec<f32> {
        self.refresh_graph();
        self.diffuse();
        self.activity.clone()
    }

    /// The goal sources s_i = max_m Motiv_m over the goals of m, and the diffusion.
    fn diffuse(&mut self) {
        let mut s = std::mem::take(&mut self.scratch.sources);
        s.clear();
        s.resize(self.places(), 0.0);
        for (m, goals) in self.goals.iter().enumerate() {
            let level = self.motivation.get(m).copied().unwrap_or(0.0);
            for &g in goals {
                if let Some(v) = s.get_mut(g as usize) {
                    *v = v.max(level);
                }
            }
        }
        let mut g = std::mem::take(&mut self.activity);
        self.graph().diffuse(&s, &mut g);
        self.activity = g;
        self.scratch.sources = s;
    }
}

impl Brain for MapBrain {
    fn name(&self) -> &str {
        "map"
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
            let held = self.target;
            self.iterate(senses);
            if senses.time < self.hold_until {
                self.target = held;
            }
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
        let motor = if avoiding {
            self.reflex = true;
            m
        } else if self.reflex {
            // The end of an obstacle avoidance: recruit a place here (next iteration)
            // and go on the way the reflex turned the robot for a while.
            self.reflex = false;
            self.avoided = true;
            self.target = Some(senses.compass as f32);
            self.hold_until = senses.time + p.reflex_hold;
            steering::heading(senses.compass, senses.compass, p.heading_gain, p.speed)
        } else {
            m
        };
        // Dead reckoning from odometry turned by the compass, for `circling`.
        let [fwd, left, _] = senses.odometry;
        let (c, s) = (senses.compass.cos(), senses.compass.sin());
        self.position[0] += fwd * c - left * s;
        self.position[1] += fwd * s + left * c;
        // The movement since the last place: heading × commanded forward distance.
        let d = motor.forward * senses.dt;
        self.moved[0] += d * senses.compass.cos();
        self.moved[1] += d * senses.compass.sin();
        Ok(motor)
    }

    fn reset(&mut self) {
        self.plan.release();
        self.activity.clear();
        self.place = None;
        self.recognition = 0.0;
        self.moved = [0.0; 2];
        self.target = None;
        self.dwell = 0;
        self.chase = (None, 0);
        self.progress = (0.0, 0);
        self.fallback = 0;
        self.track.clear();
        self.wandering = 0;
        self.next_time = 0.0;
        self.hold_until = 0.0;
        self.pending = true;
        self.reflex = false;
        self.avoided = false;
        self.avoidance.reset();
        // A new episode: no trace links the last place to the next start.
        self.map.trace.clear();
        self.map.winner = None;
    }

    fn check_arena(&self, arena: &ArenaInfo) -> Result<(), FieldError> {
        self.check_zones(arena)
    }

    fn export(&self, out: &mut Exports) {
        let f = |o: Option<usize>| o.map(|v| v as f32).unwrap_or(-1.0);
        out.set("map.place", &[f(self.place)]);
        out.set("map.places", &[self.places() as f32]);
        out.set("map.links", &[self.links() as f32]);
        out.set("map.subgoal", &[f(self.plan.target)]);
        out.set("map.goal_activity", &[self.goal_activity()]);
        out.set("map.mode", &[self.mode as u8 as f32]);
        out.set("map.heading", &[self.target.unwrap_or(f32::NAN)]);
    }
}

#[path = "iterate.rs"]
mod iterate;

#[path = "ascent.rs"]
mod ascent;

#[path = "link_directions.rs"]
mod link_directions;

#[path = "brain_checks.rs"]
mod checks;

#[cfg(test)]
#[path = "brain_tests.rs"]
mod tests;
