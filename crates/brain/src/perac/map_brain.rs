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
//! heading kept while crossing a place, a new one on entering another place. Between
//! iterations the heading is held; the obstacle-avoidance reflex has priority at every
//! world step.

use std::f32::consts::PI;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::brain::sightings;
use super::perac::{PerAc, PerAcParams};
use super::place_cells::{AzimuthPlaceCells, PlaceCellParams, Sighting};
use super::place_map::{MapParams, PlaceMap, Subgoals};
use crate::brain::{Brain, BrainError, Exports};
use crate::senses::{Motor, Needs, Senses};

/// Parameters of the cognitive-map brain.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MapBrainParams {
    /// RT and the size bound of the place cells (eq 1).
    pub place_cells: PlaceCellParams,
    /// C, λ and the trace of eq 3; one time unit of eq 3 is one iteration (ours).
    pub map: MapParams,
    /// Number of motivations (goals). Ours: 2.
    pub motivations: usize,
    /// dR/dt of eq 3 (the reward rate input). Ours: 0 (no reward modulation).
    pub reward_rate: f32,
    /// Time between two iterations of the network (s). Ours: 0.5 s.
    pub period: f64,
    /// Cruising speed (m/s). Ours, as the other brains.
    pub speed: f64,
    /// Proportional gain from heading error to turn rate (1/s).
    pub heading_gain: f64,
    /// Range readings below this trigger the reflex (m).
    pub reflex_distance: f32,
    /// Turn rate of the reflex (rad/s).
    pub reflex_turn: f64,
    /// How long the heading the reflex left is held before the map steers again (s).
    pub reflex_hold: f64,
    /// The end of an obstacle avoidance forces a recruitment when max_i Act_Pi is under
    /// this (above 1: always, the paper's rule; ours 0.95, so that the reflex flickering along
    /// a wall does not pile up places).
    pub avoidance_rt: f32,
    /// Iterations in the same place while following the gradient before a few random
    /// headings (ours: a stall recovery, as paper 000's brain).
    pub patience: u32,
    /// Iterations of exploration after a stall.
    pub wander: u32,
}

impl Default for MapBrainParams {
    fn default() -> Self {
        Self {
            place_cells: PlaceCellParams::default(),
            map: MapParams::default(),
            motivations: 2,
            reward_rate: 0.0,
            avoidance_rt: 0.95,
            period: 0.5,
            speed: 0.15,
            heading_gain: 2.0,
            reflex_distance: 0.2,
            reflex_turn: 2.0,
            reflex_hold: 2.0,
            patience: 40,
            wander: 6,
        }
    }
}

/// The learned state and the episode's state of the cognitive-map brain.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
    /// The goal activity G of the last iteration.
    pub activity: Vec<f32>,
    rng: ChaCha8Rng,
    place: Option<usize>,
    recognition: f32,
    moved: [f64; 2],
    target: Option<f32>,
    dwell: u32,
    wandering: u32,
    next_time: f64,
    hold_until: f64,
    pending: bool,
    reflex: bool,
    avoided: bool,
    #[serde(skip)]
    scratch: Buffers,
}

/// PerAc's places learned around the goals ("turn back and look"), kept apart from the
/// map's places: their own eq-1 cells, each associated with the direction of its goal
/// and with a motivation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GoalPlaces {
    /// Eq 1's cells of the goal places.
    pub cells: AzimuthPlaceCells,
    /// The direction of the goal associated with each cell.
    pub perac: PerAc,
    /// `motivation[i]`: the motivation cell i is tied to.
    pub motivation: Vec<u32>,
}

impl Default for GoalPlaces {
    fn default() -> Self {
        Self {
            cells: AzimuthPlaceCells::new(PlaceCellParams::default()),
            perac: PerAc::new(PerAcParams::default()),
            motivation: Vec::new(),
        }
    }
}

#[derive(Clone, Debug, Default)]
struct Buffers {
    seen: Vec<Sighting>,
    act: Vec<f32>,
    sources: Vec<f32>,
}

impl PartialEq for Buffers {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = a.rem_euclid(t);
    if r > std::f64::consts::PI {
        r - t
    } else {
        r
    }
}

impl MapBrain {
    /// A brain that has learned nothing, every motivation off.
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
            activity: Vec::new(),
            rng: ChaCha8Rng::seed_from_u64(seed),
            place: None,
            recognition: 0.0,
            moved: [0.0; 2],
            target: None,
            dwell: 0,
            wandering: 0,
            next_time: 0.0,
            hold_until: 0.0,
            pending: true,
            reflex: false,
            avoided: false,
            scratch: Buffers::default(),
            params,
        }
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

    /// Sets Motiv_m (unknown motivations are ignored; negative levels count as 0). The
    /// plan is released (a new plan for the new motivations).
    pub fn motivate(&mut self, motivation: usize, level: f32) {
        if let Some(m) = self.motivation.get_mut(motivation) {
            *m = level.max(0.0);
            self.plan.release();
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
        let mut seen = std::mem::take(&mut self.scratch.seen);
        let mut act = std::mem::take(&mut self.scratch.act);
        sightings(senses, &mut seen);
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

    /// The PerAc direction of the goal places for `seen`: the one of the most
    /// recognised goal place of a motivation on (scores Act·Motiv).
    fn homing_movement(&self, seen: &[Sighting], act: &mut Vec<f32>) -> Option<f32> {
        if self.homing.cells.is_empty() {
            return None;
        }
        self.homing.cells.activities(seen, act);
        for (i, a) in act.iter_mut().enumerate() {
            let m = self.homing.motivation.get(i).copied().unwrap_or(0) as usize;
            *a *= self.motivation.get(m).copied().unwrap_or(0.0);
        }
        Some(self.homing.perac.movement(act)?.direction)
    }

    /// The circular mean of the movement directions recorded from `i` to `j` (rad).
    pub fn direction(&self, i: usize, j: usize) -> Option<f32> {
        let row = self.directions.get(i)?;
        let k = row.binary_search_by_key(&(j as u32), |e| e.0).ok()?;
        let (_, c, s) = row[k];
        (c.hypot(s) > 1e-6).then(|| s.atan2(c))
    }

    /// Adds a movement direction to the link i → j's running circular mean.
    pub fn record_direction(&mut self, i: usize, j: usize, heading: f32) {
        if self.directions.len() <= i {
            self.directions.resize(i + 1, Vec::new());
        }
        let row = &mut self.directions[i];
        let (c, s) = (heading.cos(), heading.sin());
        match row.binary_search_by_key(&(j as u32), |e| e.0) {
            Ok(k) => {
                row[k].1 += c;
                row[k].2 += s;
            }
            Err(k) => row.insert(k, (j as u32, c, s)),
        }
    }

    /// The most recognised place for `senses` and its activity, without learning.
    pub fn recognise(&mut self, senses: &Senses) -> (Option<usize>, f32) {
        let mut seen = std::mem::take(&mut self.scratch.seen);
        let mut act = std::mem::take(&mut self.scratch.act);
        sightings(senses, &mut seen);
        self.cells.activities(&seen, &mut act);
        let w = AzimuthPlaceCells::winner(&act);
        let a = w.map_or(0.0, |w| act[w]);
        self.scratch.seen = seen;
        self.scratch.act = act;
        (w, a)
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
        self.map.resize(self.places());
        let mut g = std::mem::take(&mut self.activity);
        self.map.diffuse(&s, &mut g);
        self.activity = g;
        self.scratch.sources = s;
    }

    fn random_heading(&mut self) -> f32 {
        self.rng.random_range(-PI..PI)
    }

    /// One iteration of the network.
    fn iterate(&mut self, senses: &Senses) {
        let mut seen = std::mem::take(&mut self.scratch.seen);
        let mut act = std::mem::take(&mut self.scratch.act);
        sightings(senses, &mut seen);
        self.cells.activities(&seen, &mut act);
        if self.learning {
            let max = act.iter().copied().fold(0.0_f32, f32::max);
            if self.avoided && max < self.params.avoidance_rt {
                self.cells.force_learn(&seen, &mut act);
            } else {
                self.cells.learn(&seen, &mut act);
            }
        }
        self.avoided = false;
        let winner = AzimuthPlaceCells::winner(&act);
        let recognition = winner.map_or(0.0, |w| act[w]);
        let homing = self.homing_movement(&seen, &mut act);
        self.scratch.seen = seen;
        self.scratch.act = act;
        self.map.resize(self.places());

        // Eq 3 (a step with no place recognised only forgets) and the movement made
        // since the previous place, for the link just crossed.
        let previous = self.place;
        let changed = winner.is_some() && previous.is_some() && winner != previous;
        if self.learning {
            self.map.step(winner, self.params.reward_rate, 1.0);
            if let (true, Some(i), Some(j)) = (changed, previous, winner) {
                let [dx, dy] = self.moved;
                if dx.hypot(dy) > 1e-9 {
                    self.record_direction(i, j, dy.atan2(dx) as f32);
                }
            }
        }
        let last_recognition = self.recognition;
        if winner.is_some() {
            if changed || previous.is_none() {
                self.moved = [0.0; 2];
                self.dwell = 0;
            } else {
                self.dwell += 1;
            }
            self.place = winner;
            self.recognition = recognition;
        }
        let Some(place) = self.place else {
            self.target.get_or_insert(senses.compass as f32);
            return;
        };

        // Goal discovery by zone.
        for k in 0..self.goal_zones.len() {
            let (z, m) = self.goal_zones[k];
            if senses.zones.contains(&z) {
                self.set_goal(place, m);
            }
        }

        // Planning.
        let motivated = self.motivation.iter().any(|&m| m > 0.0);
        self.activity.clear();
        if motivated {
            self.diffuse();
        }
        if motivated && self.wandering > 0 {
            self.wandering -= 1;
            if changed {
                self.target = Some(self.random_heading());
            }
            return;
        }
        if motivated {
            let here = self.activity.get(place).copied().unwrap_or(0.0);
            let is_goal = self
                .goals
                .iter()
                .enumerate()
                .any(|(m, g)| self.motivation[m] > 0.0 && g.contains(&(place as u32)));
            if let (true, Some(direction)) = (is_goal, homing) {
                // In a goal place with PerAc goal places learned (paper 001, Sections
                // 4–5): the map has brought the robot to the goal's neighbourhood, the
                // direction of the most recognised PerAc place brings it home.
                self.plan.release();
                self.target = Some(direction);
                return;
            }
            if is_goal {
                // In a goal place without PerAc places: climb its recognition (keep the heading while it
                // grows, a new one when it falls) toward where it was learned.
                self.plan.release();
                if recognition + 1e-4 < last_recognition && !changed || self.target.is_none() {
                    self.target = Some(self.random_heading());
                }
                return;
            }
            if here > 0.0 {
                if self.dwell >= self.params.patience {
                    self.dwell = 0;
                    self.plan.release();
                    self.wandering = self.params.wander;
                    self.target = Some(self.random_heading());
                    return;
                }
                // A sub-goal not reachable by a learned move from here: plan again here.
                if let Some(t) = self.plan.target {
                    if t != place && self.direction(place, t).is_none() {
                        self.plan.target = None;
                    }
                }
                let mut sub = self.plan.update(&self.map, &self.activity, place);
                if sub.is_none() {
                    // Every neighbour inhibited: lift the inhibitions and plan again.
                    self.plan.release();
                    sub = self.plan.update(&self.map, &self.activity, place);
                }
                if let Some(d) = sub.and_then(|j| self.direction(place, j)) {
                    self.target = Some(d);
                    return;
                }
            }
        }
        // Exploration: a new random direction on entering another place.
        if changed || self.target.is_none() {
            self.target = Some(self.random_heading());
        }
    }
}

impl Brain for MapBrain {
    fn name(&self) -> &str {
        "map"
    }

    fn needs(&self) -> Needs {
        Needs {
            landmarks: self.pending,
            range: true,
            ..Needs::default()
        }
    }

    fn step(&mut self, senses: &Senses) -> Result<Motor, BrainError> {
        let p = self.params;
        if senses.time + 1e-9 >= self.next_time {
            let held = self.target;
            self.iterate(senses);
            if senses.time < self.hold_until {
                self.target = held;
            }
            self.next_time += p.period;
            if self.next_time <= senses.time {
                self.next_time = senses.time + p.period;
            }
        }
        self.pending = senses.time + senses.dt + 1e-9 >= self.next_time;

        // The reflex: the nearest range reading in front turns the robot away.
        let mut push = 0.0_f64;
        let mut front = 0.0_f64;
        for g in &senses.range {
            for (&a, &d) in g.angles.iter().zip(&g.values) {
                let c = (a as f64).cos();
                if d < p.reflex_distance && c > 0.2 {
                    let w = 1.0 - (d / p.reflex_distance) as f64;
                    push -= w * (a as f64).sin().signum() * c;
                    front = front.max(w * c);
                }
            }
        }
        let motor = if front > 0.0 {
            self.reflex = true;
            let dir = if push.abs() < 1e-9 {
                1.0
            } else {
                push.signum()
            };
            Motor {
                forward: p.speed * (1.0 - front).max(0.0) * 0.5,
                turn: p.reflex_turn * dir,
            }
        } else {
            if self.reflex {
                // The end of an obstacle avoidance: recruit a place here (next
                // iteration) and go on the way the reflex turned the robot for a while.
                self.reflex = false;
                self.avoided = true;
                self.target = Some(senses.compass as f32);
                self.hold_until = senses.time + p.reflex_hold;
            }
            let target = self.target.unwrap_or(senses.compass as f32) as f64;
            let err = wrap(target - senses.compass);
            Motor {
                forward: p.speed * err.cos().max(0.0),
                turn: p.heading_gain * err,
            }
        };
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
        self.wandering = 0;
        self.next_time = 0.0;
        self.hold_until = 0.0;
        self.pending = true;
        self.reflex = false;
        self.avoided = false;
        // A new episode: no trace links the last place to the next start.
        self.map.trace.clear();
        self.map.winner = None;
    }

    fn export(&self, out: &mut Exports) {
        let f = |o: Option<usize>| o.map(|v| v as f32).unwrap_or(-1.0);
        out.set("map.place", &[f(self.place)]);
        out.set("map.places", &[self.places() as f32]);
        out.set("map.links", &[self.links() as f32]);
        out.set("map.subgoal", &[f(self.plan.target)]);
        out.set("map.goal_activity", &[self.goal_activity()]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::perac::perac::direction_to;
    use crate::senses::{Landmark, Range};

    const LANDMARKS: [(u32, [f32; 2]); 4] = [
        (1, [5.0, 0.0]),
        (2, [5.0, 5.0]),
        (3, [0.0, 5.0]),
        (4, [0.0, 0.0]),
    ];

    fn senses_at(p: [f32; 2], heading: f32, t: f64) -> Senses {
        Senses {
            time: t,
            dt: 0.05,
            compass: heading as f64,
            landmarks: LANDMARKS
                .iter()
                .map(|&(id, l)| Landmark {
                    id,
                    azimuth: direction_to(p, l) - heading,
                    distance: (l[0] - p[0]).hypot(l[1] - p[1]),
                })
                .collect(),
            range: vec![Range {
                name: "ir".into(),
                angles: vec![0.0],
                values: vec![0.5],
                max_range: 0.5,
            }],
            ..Senses::default()
        }
    }

    /// Places learned at `points` (in order), each linked both ways to the next with
    /// weight 0.9 and the true directions between them.
    fn hand_built(points: &[[f32; 2]]) -> MapBrain {
        let mut b = MapBrain::new(MapBrainParams::default(), 1);
        let mut act = Vec::new();
        for &p in points {
            let s = senses_at(p, 0.0, 0.0);
            let mut seen = Vec::new();
            sightings(&s, &mut seen);
            b.cells.activities(&seen, &mut act);
            b.cells.force_learn(&seen, &mut act).unwrap();
        }
        for k in 0..points.len() - 1 {
            let (a, c) = (points[k], points[k + 1]);
            b.map.set_link(k, k + 1, 0.9);
            b.map.set_link(k + 1, k, 0.9);
            b.record_direction(k, k + 1, direction_to(a, c));
            b.record_direction(k + 1, k, direction_to(c, a));
        }
        b
    }

    /// An L-shaped route around (2.5, 2.5): 0 at the bottom left, 4 at the top right.
    const ROUTE: [[f32; 2]; 5] = [[1.0, 1.0], [2.5, 1.0], [4.0, 1.0], [4.0, 2.5], [4.0, 4.0]];

    #[test]
    fn directions_are_circular_means() {
        let mut b = MapBrain::new(MapBrainParams::default(), 0);
        b.record_direction(0, 1, 3.0);
        b.record_direction(0, 1, -3.0);
        // Mean of ±3 rad is π (not 0).
        assert!((b.direction(0, 1).unwrap().abs() - PI).abs() < 1e-5);
        b.record_direction(0, 2, 0.2);
        b.record_direction(0, 2, 0.4);
        assert!((b.direction(0, 2).unwrap() - 0.3).abs() < 1e-5);
        assert_eq!(b.direction(1, 0), None);
        assert_eq!(b.direction(0, 5), None);
    }

    #[test]
    fn plans_along_the_hand_built_map() {
        let mut b = hand_built(&ROUTE);
        b.learning = false;
        assert_eq!(b.places(), 5);
        assert_eq!(b.links(), 8);
        assert!(b.set_goal(4, 1));
        assert!(!b.set_goal(9, 1) && !b.set_goal(0, 5));
        b.motivate(1, 1.0);
        // At place 0: the gradient goes 0 → 1, the heading is the stored one (east).
        b.step(&senses_at(ROUTE[0], 2.0, 0.0)).unwrap();
        assert_eq!(b.place(), Some(0));
        assert_eq!(b.subgoal(), Some(1));
        assert!(b.target.unwrap().abs() < 1e-5, "{:?}", b.target);
        // Max-rule activity 0.9^4 here.
        assert!((b.goal_activity() - 0.9_f32.powi(4)).abs() < 1e-5);
        // At place 2 (place 1 reached and inhibited): head north toward 3.
        b.step(&senses_at(ROUTE[1], 0.0, 0.5)).unwrap();
        assert_eq!(b.subgoal(), Some(2));
        b.step(&senses_at(ROUTE[2], 0.0, 1.0)).unwrap();
        assert_eq!(b.subgoal(), Some(3));
        assert!((b.target.unwrap() - PI / 2.0).abs() < 1e-5);
        assert!(b.plan.inhibited[0] && b.plan.inhibited[1] && b.plan.inhibited[2]);
        let mut out = Exports::default();
        b.export(&mut out);
        assert_eq!(out.values["map.place"], vec![2.0]);
        assert_eq!(out.values["map.subgoal"], vec![3.0]);
        assert_eq!(out.values["map.places"], vec![5.0]);
        assert!((out.values["map.goal_activity"][0] - 0.81).abs() < 1e-5);
        // No motivation: no plan, exploration.
        b.motivate(1, 0.0);
        b.step(&senses_at(ROUTE[3], 0.0, 1.5)).unwrap();
        assert_eq!(b.subgoal(), None);
        assert_eq!(b.goal_activity(), 0.0);
    }

    #[test]
    fn homes_around_the_corner_in_closed_loop() {
        let mut b = hand_built(&ROUTE);
        b.learning = false;
        b.set_goal(4, 0);
        b.motivate(0, 1.0);
        let goal = ROUTE[4];
        let (mut p, mut h) = ([1.0_f32, 1.2_f32], 2.5_f32);
        for k in 0..4000 {
            let m = b.step(&senses_at(p, h, k as f64 * 0.05)).unwrap();
            h += (m.turn * 0.05) as f32;
            p[0] += (m.forward * 0.05) as f32 * h.cos();
            p[1] += (m.forward * 0.05) as f32 * h.sin();
            // The straight way (through the middle) is forbidden: a wall.
            assert!(
                !(p[0] > 1.8 && p[0] < 3.2 && p[1] > 1.8 && p[1] < 3.2),
                "{p:?}"
            );
            if (p[0] - goal[0]).hypot(p[1] - goal[1]) < 0.3 {
                return;
            }
        }
        panic!("never reached the goal: ended at {p:?}");
    }

    #[test]
    fn perac_goal_places_bring_it_home_from_the_goal_place() {
        // The map's goal place is at ROUTE[4]; the goal itself 0.36 m away, with PerAc's
        // three places learned 0.35 m around it, each with the direction of the goal.
        let mut b = hand_built(&ROUTE);
        b.learning = false;
        b.set_goal(4, 0);
        let goal = [4.2_f32, 4.3];
        for k in 0..3 {
            let a = PI / 2.0 + 2.0 * PI * k as f32 / 3.0;
            let at = [goal[0] + 0.35 * a.cos(), goal[1] + 0.35 * a.sin()];
            let s = senses_at(at, a + PI, 0.0);
            assert_eq!(b.learn_goal_place(0, direction_to(at, goal), &s), Some(k));
        }
        assert_eq!(b.learn_goal_place(3, 0.0, &senses_at(goal, 0.0, 0.0)), None);
        assert_eq!(b.goal_places(), 3);
        assert_eq!(b.places(), 5, "the map is unchanged");
        b.motivate(0, 1.0);
        // Far from the goal the plan steers; in the goal place PerAc does.
        b.step(&senses_at(ROUTE[0], 0.0, 0.0)).unwrap();
        assert_eq!(b.subgoal(), Some(1));
        let mut c = b.clone();
        c.reset();
        c.step(&senses_at(ROUTE[4], 0.0, 0.0)).unwrap();
        assert_eq!(c.place(), Some(4));
        let d = c.homing.perac.directions.iter().flatten();
        assert!(d.into_iter().any(|&d| (c.target.unwrap() - d).abs() < 1e-6));
        // Closed loop from the start of the route: within 0.15 m of the goal.
        b.reset();
        let (mut p, mut h) = ([1.0_f32, 1.2_f32], 2.5_f32);
        for k in 0..6000 {
            let m = b.step(&senses_at(p, h, k as f64 * 0.05)).unwrap();
            h += (m.turn * 0.05) as f32;
            p[0] += (m.forward * 0.05) as f32 * h.cos();
            p[1] += (m.forward * 0.05) as f32 * h.sin();
            if (p[0] - goal[0]).hypot(p[1] - goal[1]) < 0.15 {
                return;
            }
        }
        panic!("never reached the goal: ended at {p:?}");
    }

    #[test]
    fn explores_learns_links_and_directions() {
        let mut b = MapBrain::new(MapBrainParams::default(), 3);
        // Walk east along y = 1 at the commanded speed, whatever the brain wants.
        let mut p = [0.5_f32, 1.0];
        for k in 0..800 {
            b.step(&senses_at(p, 0.0, k as f64 * 0.05)).unwrap();
            p[0] += 0.15 * 0.05;
            if p[0] > 4.5 {
                break;
            }
        }
        assert!(b.places() >= 3, "{}", b.places());
        assert!(b.links() >= b.places() - 1);
        // Every recorded direction of a forward link points east.
        for (i, row) in b.directions.iter().enumerate() {
            for &(j, _, _) in row {
                if j as usize > i {
                    assert!(b.direction(i, j as usize).unwrap().abs() < 0.1);
                }
            }
        }
        assert!(b.map.weight(0, 1) > 0.0);
    }

    #[test]
    fn zone_discovers_the_goal_and_reflex_has_priority() {
        let mut b = hand_built(&ROUTE);
        b.params.avoidance_rt = 1.01;
        b.goal_zones.push((7, 1));
        let mut s = senses_at(ROUTE[2], 0.0, 0.0);
        s.zones = vec![7];
        b.step(&s).unwrap();
        assert_eq!(b.goals[1], vec![2]);
        assert!(!b.needs().landmarks, "0.05 s later is no iteration");
        let mut s = senses_at(ROUTE[2], 0.0, 0.05);
        s.range[0].values[0] = 0.05;
        let m = b.step(&s).unwrap();
        assert!(m.turn.abs() >= b.params.reflex_turn - 1e-9);
        // Leaving the reflex forces a recruitment at the next iteration.
        let n = b.places();
        b.step(&senses_at(ROUTE[2], 0.0, 0.1)).unwrap();
        b.step(&senses_at(ROUTE[2], 0.0, 0.5)).unwrap();
        assert_eq!(b.places(), n + 1);
    }

    #[test]
    fn saved_state_loads_back_identical() {
        let mut b = hand_built(&ROUTE);
        b.set_goal(4, 0);
        b.motivate(0, 0.8);
        for k in 0..30 {
            b.step(&senses_at(
                [1.0 + 0.05 * k as f32, 1.0],
                0.0,
                k as f64 * 0.05,
            ))
            .unwrap();
        }
        let text = serde_json::to_string(&b).unwrap();
        let c: MapBrain = serde_json::from_str(&text).unwrap();
        assert_eq!(b, c);
        let (mut b2, mut c2) = (b.clone(), c);
        for k in 30..60 {
            let s = senses_at([2.5, 1.2], 0.3, k as f64 * 0.05);
            assert_eq!(b2.step(&s).unwrap(), c2.step(&s).unwrap());
        }
        assert_eq!(b2, c2);
    }
}
