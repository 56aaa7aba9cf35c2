//! `SurvivalBrain`: the animat of paper 001, Section 6 — the essential variables
//! (eq 4) drive the motivations of the cognitive map of places (`MapBrain`).
//!
//! Every world step the contacts with the food, water and nest zones integrate eq 4
//! (its time unit is `SurvivalParams::time_unit`); under LT a need's
//! motivation attracts to its goal places, over HT they repel (appendix: exploration
//! away from the known goals); a dangerous zone turns dR/dt negative, so the links made
//! there are reinforced less (Section 6.1). The animat dies, and stops, when a level
//! leaves the viability range. A need is consumed only while it is on, standing still;
//! while no need is on the nest attracts (the go-and-return of Section 6.1).

use serde::{Deserialize, Serialize};

use super::essential::{Contacts, EssentialParams, Essentials, Need};
use crate::brain::{ArenaInfo, Brain, BrainError, Exports};
use crate::check::{in_range, Checked, FieldError, Validate};
use crate::place_map::{MapBrain, MapBrainParams, Navigation};
use crate::senses::{Motor, Needs, Senses};
use crate::steering::AvoidParams;

/// Parameters of the survival brain, the arena's zones of each kind included.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurvivalParams {
    /// The cognitive map; its motivations are the three needs (0 food, 1 water, 2 rest).
    /// Ours for a life of hours in several rooms: links used both ways, exploration runs
    /// of four places, the potential's ascent (appendix), a place recruited at each
    /// source (Section 6), PerAc goal places trusted only from 0.95 (learned where the
    /// robot happened to leave a source, a goal place on its far side still reads RT
    /// a metre away on the near side, and points away), and a stall given up
    /// after 10 s for 10 s of wandering. Its motivations are 3, its front end the
    /// landmark sensor (the look-back and the ascent read it).
    pub map: MapBrainParams,
    /// Eq 4, LT, HT and the viability range.
    pub essentials: EssentialParams,
    /// dR/dt while in a dangerous zone (negative); a transition between places that
    /// touched one is reinforced with it. Ours: −2, so such a transition is reinforced
    /// with C + dR/dt = −1 and unlearns its link (paths through danger look longer).
    /// A positive C + dR/dt (e.g. −0.9) is "reinforced less" too, but a link used
    /// often ends near the same weight either way (docs/reproduction.md).
    pub danger_reward: f32,
    /// Seconds per time unit of eq 4. Ours: 2 s, the time the robot takes to move its own
    /// size (0.3 m at 0.15 m/s) — the paper's animat moves one robot size per time step,
    /// so the needs run down at the paper's rate per distance travelled.
    pub time_unit: f64,
    /// "Turn back and look" (Section 4): after leaving a source, at this distance from
    /// where it left (by odometry), the animat learns a PerAc goal place associated with
    /// the direction back to the source. Ours: 0.35 m, the paper's "30 or 40 cm".
    pub look_back: f64,
    /// Whether the animat stands still while it consumes (eats, drinks or rests with
    /// the need on). Ours, default true: at 0.15 m/s the robot crosses a source in
    /// about 3 s, less than the ≈ 6 s eq 4 needs from LT to HT, and a need left half
    /// satisfied pulls weakly towards a nearby source against a stronger, farther one.
    #[serde(default = "yes")]
    pub stop_to_consume: bool,
    /// Motiv of rest (the nest's attraction) while no need is on and none is sated.
    /// Ours, default 0.2: "the animat mainly tries to go from the nest to the food
    /// source, next it returns to the nest, latter it goes to the water place and so
    /// on" (Section 6.1); 0 explores instead. Exploration remains while a need whose
    /// goal is unknown is on (no known goal draws the animat), and away from sated goals.
    #[serde(default = "home")]
    pub home: f32,
    /// Food sources (δn = 1 inside): indices of the arena's `food` zones. At most
    /// [`MAX_ZONES`] per kind.
    #[serde(default)]
    pub food: Vec<u32>,
    /// Water sources (δh = 1 inside): indices of the arena's `water` zones.
    #[serde(default)]
    pub water: Vec<u32>,
    /// Nests (rest): indices of the arena's `nest` zones.
    #[serde(default)]
    pub nest: Vec<u32>,
    /// Dangerous areas (negative reward inside): indices of the arena's `danger` zones.
    #[serde(default)]
    pub danger: Vec<u32>,
}

/// The most zones of a kind the survival brain refers to.
pub const MAX_ZONES: usize = 256;

fn home() -> f32 {
    0.2
}

impl Default for SurvivalParams {
    fn default() -> Self {
        Self {
            map: MapBrainParams {
                motivations: 3,
                both_ways: true,
                explore_turn: 0.25,
                navigation: Navigation::Potential,
                source_rt: 0.97,
                homing_rt: 0.95,
                patience: 20,
                wander: 20,
                stall_radius: 0.5,
                // Section 6's animat rests pressed against its sources and its nest: a
                // stall there is its behaviour, and the stall escape (on for the map
                // brain alone) turned t-maze lives away from them.
                avoid: AvoidParams {
                    escape: false,
                    ..crate::steering::paper_avoid()
                },
                ..MapBrainParams::default()
            },
            essentials: EssentialParams::default(),
            danger_reward: -2.0,
            time_unit: 2.0,
            look_back: 0.35,
            stop_to_consume: true,
            home: home(),
            food: Vec::new(),
            water: Vec::new(),
            nest: Vec::new(),
            danger: Vec::new(),
        }
    }
}

impl SurvivalParams {
    /// The zone lists by kind, as the arena names the kinds.
    pub fn zones(&self) -> [(&'static str, &[u32]); 4] {
        [
            ("food", &self.food),
            ("water", &self.water),
            ("nest", &self.nest),
            ("danger", &self.danger),
        ]
    }

    /// The goal zones of the map: each source with the need it satisfies.
    pub fn goal_zones(&self) -> Vec<(u32, usize)> {
        let mut out = Vec::new();
        for (list, need) in [
            (&self.food, Need::Food),
            (&self.water, Need::Water),
            (&self.nest, Need::Rest),
        ] {
            out.extend(list.iter().map(|&z| (z, need as usize)));
        }
        out
    }

    fn contacts(&self, inside: &[u32]) -> (Contacts, bool) {
        let any = |zs: &[u32]| zs.iter().any(|z| inside.contains(z));
        (
            Contacts {
                food: any(&self.food),
                water: any(&self.water),
                nest: any(&self.nest),
            },
            any(&self.danger),
        )
    }
}

/// The animat with essential variables and a cognitive map.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurvivalBrain {
    /// Parameters.
    pub params: SurvivalParams,
    /// The cognitive map of places, motivated by the needs.
    pub map: MapBrain,
    /// The essential variables.
    pub essentials: Essentials,
    /// Whether the robot is in a dangerous zone now.
    pub in_danger: bool,
    /// The contacts of the last step.
    pub contacts: Contacts,
    /// False: the needs are held and every motivation is off, the map only explores and
    /// learns (a protected first exploration, ours).
    #[serde(default = "yes")]
    pub living: bool,
    /// The source just left: (need, x, y travelled since, m).
    #[serde(default)]
    pub left: Option<(usize, f64, f64)>,
}

fn yes() -> bool {
    true
}

impl SurvivalBrain {
    /// A newborn animat: nothing learned, every level at its maximum. Fails (naming the
    /// field) when the parameters are unusable.
    pub fn new(params: SurvivalParams, seed: u64) -> Result<Self, FieldError> {
        params.validate()?;
        let mut map = MapBrain::new(params.map, seed);
        map.goal_zones = params.goal_zones();
        let mut b = Self {
            map,
            essentials: Essentials::new(params.essentials),
            in_danger: false,
            contacts: Contacts::default(),
            living: true,
            left: None,
            params,
        };
        b.motivate();
        Ok(b)
    }

    /// Sets the levels (n, h, rest), each inside the viability range (an error names
    /// `levels[k]`); the drives follow from the thresholds.
    pub fn set_levels(&mut self, level: [f64; 3]) -> Checked {
        let [lo, hi] = self.params.essentials.viability;
        for (k, &x) in level.iter().enumerate() {
            in_range(&format!("levels[{k}]"), x, lo, hi)?;
        }
        self.essentials = Essentials::with_levels(self.params.essentials, level);
        self.motivate();
        Ok(())
    }

    /// Lets the needs run (true) or holds them, every motivation off (false).
    pub fn set_living(&mut self, living: bool) {
        self.living = living;
        self.motivate();
    }

    /// The map's motivations from the needs: eq 4's signed motivations, rest's at
    /// `home` while every need is off (0 while not living).
    fn motivate(&mut self) {
        let mut m = if self.living {
            self.essentials.motivations()
        } else {
            [0.0; 3]
        };
        if self.living && m.iter().all(|&v| v == 0.0) {
            m[Need::Rest as usize] = f64::from(self.params.home);
        }
        for (k, &v) in m.iter().enumerate() {
            self.map.motivate(k, v as f32);
        }
    }
}

impl SurvivalBrain {
    /// "Turn back and look": remembers where a source was left, and once `look_back`
    /// away (with landmarks in sight) learns a goal place pointing back at it.
    fn look_back(&mut self, now: Contacts, senses: &Senses) {
        // The way travelled since the source, from the step's odometry in the robot's
        // frame turned by the compass (the integrated odometry pose drifts in heading
        // over a long life; the compass does not).
        if let Some((_, x, y)) = self.left.as_mut() {
            let [fwd, left, _] = senses.odometry;
            let (c, s) = (senses.compass.cos(), senses.compass.sin());
            *x += fwd * c - left * s;
            *y += fwd * s + left * c;
        }
        let was = self.contacts;
        for (k, (before, after)) in [
            (was.food, now.food),
            (was.water, now.water),
            (was.nest, now.nest),
        ]
        .into_iter()
        .enumerate()
        {
            if before && !after {
                self.left = Some((k, 0.0, 0.0));
            }
            if after {
                self.left = None;
            }
        }
        if let Some((k, x, y)) = self.left {
            if x.hypot(y) >= self.params.look_back && !senses.landmarks.is_empty() {
                self.left = None;
                let back = (-y).atan2(-x) as f32;
                self.map.learn_goal_place(k, back, senses);
            }
        }
    }
}

impl Brain for SurvivalBrain {
    fn name(&self) -> &str {
        "survival"
    }

    fn needs(&self) -> Needs {
        if self.essentials.alive {
            self.map.needs()
        } else {
            Needs::default()
        }
    }

    fn step(&mut self, senses: &Senses) -> Result<Motor, BrainError> {
        if !self.essentials.alive {
            return Ok(Motor::default());
        }
        let (contacts, danger) = self.params.contacts(&senses.zones);
        self.look_back(contacts, senses);
        self.contacts = contacts;
        self.in_danger = danger;
        let consuming = self.living
            && self
                .essentials
                .step(contacts, senses.dt / self.params.time_unit)
                .any();
        self.motivate();
        self.map.reward = if danger {
            self.params.danger_reward
        } else {
            0.0
        };
        if !self.essentials.alive {
            return Ok(Motor::default());
        }
        // The map goes on learning and planning while the animat consumes.
        let motor = self.map.step(senses)?;
        Ok(if consuming && self.params.stop_to_consume {
            Motor::default()
        } else {
            motor
        })
    }

    fn reset(&mut self) {
        self.map.reset();
    }

    fn check_arena(&self, arena: &ArenaInfo) -> Result<(), FieldError> {
        self.check_zones(arena)
    }

    fn export(&self, out: &mut Exports) {
        self.map.export(out);
        let l = self.essentials.level;
        out.set("essentials.level", &[l[0] as f32, l[1] as f32, l[2] as f32]);
        let m = self.essentials.motivations();
        out.set(
            "essentials.motivation",
            &[m[0] as f32, m[1] as f32, m[2] as f32],
        );
        out.set(
            "essentials.alive",
            &[f32::from(u8::from(self.essentials.alive))],
        );
        out.set("essentials.danger", &[f32::from(u8::from(self.in_danger))]);
    }
}

#[path = "brain_checks.rs"]
mod checks;

#[cfg(test)]
#[path = "brain_tests.rs"]
mod tests;
