//! `FollowPersonBrain`: paper 002's whole loop (its Fig. 1). Every step the ceiling
//! camera's detections drive the person's and the robot's particle filters (the robot's
//! also predicts from its own last command). In the mapping phase the robot stands
//! while the GNG (and the Sigma-Pi on its links) learns from the person's cloud; in the
//! approach phase the reward spreads from the person's winner (eqs 6–7), the belief
//! picks the next state (eqs 8–9), the Sigma-Pi's action code (eq 10) stimulates the
//! ring field (eqs 15–17) whose decoded orientation (eqs 18–19) steers the robot by eq
//! 20, and the chest sonars lower the followed link's c_ij (and those of the robot's
//! other links ahead) and trigger the reflex (eqs 21–22); a link the robot walks is
//! restored. The GNG keeps learning in the approach phase while the person moves.
//! Outside the reflex and the last link the walk goes through the shared obstacle
//! behaviour (`params.avoid`, steering::Avoidance), which the paper does not prescribe.

use serde::{Deserialize, Serialize};

use super::activity::winner;
use super::growing_neural_gas::GrowingNeuralGas;
use super::interaction::{links_ahead, restore_walked, Interaction, Sonars};
use super::particle_filter::{PersonFilter, RobotFilter};
use super::reward::{belief, spread_reward, Belief};
use super::ring_field::{turn_command, RingField};
use super::sigma_pi::{link_orientation, von_mises_bump, SigmaPi};
use crate::brain::{ArenaInfo, Brain, BrainError, Exports};
use crate::check::{Checked, FieldError, Validate};
use crate::senses::{Motor, Needs, Senses};
use crate::steering::Avoidance;

pub use super::follow_params::FollowParams;

/// The two phases of the experiment.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// The robot stands still and the map learns from the person.
    #[default]
    Mapping,
    /// The robot walks to the person on the map.
    Approach,
}

/// Per-step working state, recomputed at every step (not saved, not compared).
#[derive(Clone, Debug, Default)]
struct Scratch {
    person_activity: Vec<f32>,
    robot_activity: Vec<f32>,
    reward: Vec<f32>,
    belief: Belief,
    input: Vec<f32>,
}

/// Paper 002's robot: watches a person to learn a map, then walks to the person.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FollowPersonBrain {
    /// Parameters.
    pub params: FollowParams,
    /// The phase.
    pub mode: Mode,
    /// The map (None until the person is first seen: it starts at the person).
    pub gng: Option<GrowingNeuralGas>,
    /// The person's filter.
    pub person: PersonFilter,
    /// The robot's filter.
    pub robot: RobotFilter,
    /// The ring field.
    pub field: RingField,
    sigma_pi: SigmaPi,
    interaction: Interaction,
    seed: u64,
    episodes: u64,
    last: [f64; 2],
    elapsed: f64,
    reflex: bool,
    since_reflex: f64,
    turn_side: f64,
    desired: Option<f32>,
    followed: Option<(usize, usize, usize)>,
    learned: bool,
    recent: std::collections::VecDeque<[f32; 2]>,
    #[serde(default)]
    last_winner: Option<usize>,
    /// The obstacle behaviour outside the reflex.
    #[serde(default)]
    avoidance: Avoidance,
    /// Whether this step started a stall escape (for `export`).
    #[serde(skip)]
    escaped: bool,
    #[serde(skip)]
    scratch: Scratch,
}

impl PartialEq for Scratch {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// `since_reflex` before any reflex (finite: JSON has no infinity).
const NEVER: f64 = 1e9;

fn dist(a: [f32; 2], b: [f32; 2]) -> f32 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

impl FollowPersonBrain {
    /// A brain for a ceiling image of `params.image_size` px, in the mapping phase.
    pub fn new(params: FollowParams, seed: u64) -> Checked<Self> {
        params.validate()?;
        let k = &params.kernels;
        let size = params.image_size;
        Ok(Self {
            params,
            mode: Mode::Mapping,
            gng: None,
            person: PersonFilter::new(k.particles, size, seed)?,
            robot: RobotFilter::new(k.particles, k.camera, size, seed ^ 0x5eed)?,
            field: RingField::new(k.field)?,
            sigma_pi: SigmaPi::new(k.sigma_pi)?,
            interaction: Interaction::new(k.interaction)?,
            seed,
            episodes: 0,
            last: [0.0; 2],
            elapsed: 0.0,
            reflex: false,
            since_reflex: NEVER,
            turn_side: 0.0,
            desired: None,
            followed: None,
            learned: false,
            recent: Default::default(),
            last_winner: None,
            avoidance: Avoidance::default(),
            escaped: false,
            scratch: Scratch::default(),
        })
    }

    /// Switches the phase (the episode's transient state is reset).
    pub fn set_mode(&mut self, mode: Mode) {
        self.mode = mode;
        self.reset();
    }

    /// The reward of every GNG slot at the last step (eqs 6–7; empty before any).
    pub fn reward(&self) -> &[f32] {
        &self.scratch.reward
    }

    /// The belief of every slot at the last step (eq 9).
    pub fn belief(&self) -> &[f32] {
        &self.scratch.belief.values
    }

    /// The desired orientation (image angle, rad) of the last step.
    pub fn desired(&self) -> Option<f32> {
        self.desired
    }

    /// Whether the reflex drove the last step.
    pub fn in_reflex(&self) -> bool {
        self.reflex
    }

    /// The person's GNG winner (most active neuron), or the nearest neuron to the
    /// person's estimate when the cloud activates none.
    fn person_winner(&self, gng: &GrowingNeuralGas) -> Option<usize> {
        winner(&self.scratch.person_activity).or_else(|| {
            let p = self.person.estimate();
            nearest(gng, p)
        })
    }

    fn sonars(senses: &Senses) -> Option<Sonars> {
        let r = senses.range.iter().find(|r| r.name == check::SONAR)?;
        match r.values.as_slice() {
            [l, r, ..] => Some(Sonars {
                left: *l,
                right: *r,
            }),
            _ => None,
        }
    }

    /// One approach step on the learned map: the motor command.
    fn approach(&mut self, senses: &Senses, dt: f32) -> Motor {
        let p = self.params;
        let k = p.kernels;
        let Some(gng) = self.gng.as_mut() else {
            return Motor::default();
        };
        let s = &mut self.scratch;
        let rc = self.robot.particles();
        gng.activities(&rc.xy, &rc.weights, &mut s.robot_activity);
        let pw = winner(&s.person_activity).or_else(|| nearest(gng, self.person.estimate()));
        let rw = winner(&s.robot_activity).or_else(|| nearest(gng, rc.mean()));
        let adjacency = gng.adjacency();
        // A transition of the robot's winner along a link: the robot walked it.
        if let (Some(a), Some(b)) = (self.last_winner, rw) {
            restore_walked(&self.interaction, gng, a, b, Self::sonars(senses));
        }
        self.last_winner = rw;
        if let Some(pw) = pw {
            spread_reward(gng, pw, &k.reward, &adjacency, &mut s.reward);
        }
        belief(
            gng,
            &s.robot_activity,
            &s.reward,
            &k.reward,
            &adjacency,
            &mut s.belief,
        );
        self.followed = s.belief.followed;
        let est = self.robot.estimate();
        let person = self.person.estimate();
        let gap = dist([est[0], est[1]], person);
        // The last link: the robot is in the person's neuron, or in a neighbour of it
        // through a link the sonars have not unlearned.
        let open = |e: u32| gng.edges()[e as usize].c() >= k.reward.min_c;
        let linked = match (rw, pw) {
            (Some(a), Some(b)) => {
                // Within two open links.
                a == b
                    || adjacency[a].iter().any(|&(j, e)| {
                        open(e)
                            && (j as usize == b
                                || adjacency[j as usize]
                                    .iter()
                                    .any(|&(m, f)| m as usize == b && open(f)))
                    })
            }
            _ => false,
        };
        let near = gap < p.near_person && linked;
        if near {
            s.input.resize(k.field.neurons, 0.0);
            von_mises_bump(
                link_orientation([est[0], est[1]], person),
                k.sigma_pi.kappa,
                &mut s.input,
            );
            let top = s.input.iter().copied().fold(0.0_f32, f32::max).max(1e-9);
            s.input.iter_mut().for_each(|v| *v *= p.direct_gain / top);
        } else {
            // Eq 10 with q^r = s^r / max s^r (ours): the code's strength no longer
            // depends on how near its neuron the robot is; with q^r = s^r the field had
            // no bump on a quarter of the steps off the person's track.
            let top = s.robot_activity.iter().copied().fold(0.0_f32, f32::max);
            if top > 0.0 {
                s.robot_activity.iter_mut().for_each(|v| *v /= top);
            }
            self.sigma_pi
                .output(gng, &s.robot_activity, &s.belief.values, &mut s.input);
        }
        self.field.step(&s.input, dt);
        self.desired = self.field.desired_orientation();
        let was_reflex = self.reflex;
        self.reflex = false;
        if gap < p.arrive {
            return Motor::default();
        }
        if let Some(sonars) = Self::sonars(senses).filter(|_| !near) {
            if let Some(m) = self.interaction_step(sonars, was_reflex, rw, est) {
                return m;
            }
        }
        self.since_reflex += senses.dt;
        let turn = match self.desired {
            _ if self.since_reflex < p.after_reflex => 0.0,
            Some(d) if self.elapsed >= p.settle => turn_command(d, est[2], &k.steer, &k.camera),
            _ => 0.0,
        };
        let walk = Motor {
            forward: p.forward,
            turn,
        };
        if near {
            return walk;
        }
        let before = self.avoidance.escapes();
        let m = self.avoidance.step(&p.avoid, senses, walk);
        self.escaped = self.avoidance.escapes() > before;
        m
    }

    /// Eqs 21–22 and the reflex for one approach step: the reflex's motor command, or
    /// `None` when the reflex does not run. The reflex starts when the nearer sonar
    /// reads below `reflex_below` and runs while it reads below `reflex_exit`.
    fn interaction_step(
        &mut self,
        sonars: Sonars,
        was_reflex: bool,
        rw: Option<usize>,
        est: [f32; 3],
    ) -> Option<Motor> {
        let p = self.params;
        let gng = self.gng.as_mut()?;
        let nearer = sonars.left.min(sonars.right);
        let followed = self.followed.map(|(_, _, e)| e);
        if !(nearer < p.reflex_below || (was_reflex && nearer < p.reflex_exit)) {
            // Outside the reflex eq 21 may only restore c_ij (G ≈ 1 for far readings).
            if let Some(e) = followed {
                let c = gng.edges().get(e).map_or(1.0, |x| x.c());
                if self.interaction.g(sonars) > c {
                    self.interaction.adapt(gng, e, sonars);
                }
            }
            return None;
        }
        // Eq 21 while the reflex runs ("meanwhile, the connection weights c_ij of the
        // currently used connection decrease"), on the followed link and (ours) on
        // every link of the robot's winner that points into the sonars' cone.
        let mut lowered: Vec<usize> = followed.into_iter().collect();
        if let Some(i) = rw.filter(|_| p.block_cone > 0.0) {
            let ahead = links_ahead(gng, i, [est[0], est[1]], est[2], p.block_cone);
            lowered.extend(ahead.into_iter().filter(|e| Some(*e) != followed));
        }
        for e in lowered {
            self.interaction.adapt(gng, e, sonars);
        }
        let mut m = self.interaction.reflex(sonars)?;
        // The side is chosen at the reflex's onset and kept until it ends (ours:
        // choosing it at every step dithered on equal readings); a reflex that
        // restarts during the walk after the last one continues it (ours: choosing
        // afresh turned the robot back and forth in home-lab's corners, never facing
        // the open side).
        if self.since_reflex <= p.after_reflex && self.turn_side != 0.0 {
            m.turn = self.turn_side * m.turn.abs();
        }
        self.turn_side = m.turn.signum();
        self.reflex = true;
        self.since_reflex = 0.0;
        Some(m)
    }
}

#[path = "brain_check.rs"]
mod check;

/// The living neuron nearest to `p`.
fn nearest(gng: &GrowingNeuralGas, p: [f32; 2]) -> Option<usize> {
    gng.nodes()
        .iter()
        .enumerate()
        .filter(|(_, n)| n.alive)
        .min_by(|a, b| dist(a.1.position, p).total_cmp(&dist(b.1.position, p)))
        .map(|(i, _)| i)
}

impl Brain for FollowPersonBrain {
    fn name(&self) -> &str {
        "follow-person"
    }

    fn needs(&self) -> Needs {
        Needs {
            range: self.mode == Mode::Approach,
            ..Needs::default()
        }
    }

    /// The GNG neurons' activities (eq 5) for the robot seen by the ceiling camera where
    /// it stands, as one particle of weight 1 (all 0 where the camera does not see it);
    /// `None` before the map's first neurons.
    fn place_units(&mut self, senses: &Senses) -> Option<Vec<f32>> {
        let gng = self.gng.as_ref()?;
        let mut out = Vec::new();
        match senses.ceiling.and_then(|c| c.robot) {
            Some(px) => gng.activities(&[px], &[1.0], &mut out),
            None => gng.activities(&[], &[], &mut out),
        }
        Some(out)
    }

    fn step(&mut self, senses: &Senses) -> Result<Motor, BrainError> {
        let dt = senses.dt as f32;
        let det = senses.ceiling.unwrap_or_default();
        self.person.step(dt, det.person);
        self.robot
            .step(dt, self.last[0] as f32, self.last[1] as f32, det.robot);
        // The map starts at the person's first sight (GrowingNeuralGas::starting_at).
        if self.gng.is_none() {
            if let Some(d) = det.person.filter(|_| self.mode == Mode::Mapping) {
                let g =
                    GrowingNeuralGas::starting_at(self.params.kernels.gng, d, [d[0] + 1.0, d[1]])
                        .map_err(|e| BrainError(format!("the map's first neurons: {e}")))?;
                self.gng = Some(g);
            }
        }
        self.learned = false;
        self.escaped = false;
        let now = self.person.estimate();
        let moving = self.recent.front().is_some_and(|&then| {
            self.recent.len() >= self.params.motion_window
                && dist(then, now) >= self.params.motion_px
        });
        self.recent.push_back(now);
        while self.recent.len() > self.params.motion_window {
            self.recent.pop_front();
        }
        let learn = moving && (self.mode == Mode::Mapping || self.params.learn_in_approach);
        if let Some(gng) = self.gng.as_mut() {
            let pc = self.person.particles();
            if learn {
                let s = &mut self.scratch.person_activity;
                if let Some(a) = gng.learn_person(&pc.xy, &pc.weights, s) {
                    self.sigma_pi.train(gng, &a.touched);
                    self.learned = true;
                }
            } else {
                gng.activities(&pc.xy, &pc.weights, &mut self.scratch.person_activity);
            }
        }
        let motor = match self.mode {
            Mode::Mapping => {
                if let Some(g) = self.gng.as_ref() {
                    let adjacency = g.adjacency();
                    if let Some(w) = self.person_winner(g) {
                        let r = &mut self.scratch.reward;
                        spread_reward(g, w, &self.params.kernels.reward, &adjacency, r);
                    }
                }
                Motor::default()
            }
            Mode::Approach => self.approach(senses, dt),
        };
        self.elapsed += senses.dt;
        self.last = [motor.forward, motor.turn];
        Ok(motor)
    }

    /// A new episode: the field rests, the robot filter starts afresh (uniform), the
    /// settle time restarts; the map, c_ij and the Sigma-Pi are kept.
    fn reset(&mut self) {
        self.episodes += 1;
        let k = &self.params.kernels;
        let seed = self.seed ^ 0x5eed ^ self.episodes.wrapping_mul(0x9e37_79b9_7f4a_7c15);
        if let Ok(r) = RobotFilter::new(k.particles, k.camera, self.params.image_size, seed) {
            self.robot = r;
        }
        self.field.reset();
        self.last = [0.0; 2];
        self.elapsed = 0.0;
        self.reflex = false;
        self.since_reflex = NEVER;
        self.desired = None;
        self.followed = None;
        self.last_winner = None;
        self.avoidance.reset();
    }

    fn check_arena(&self, arena: &ArenaInfo) -> Result<(), FieldError> {
        self.check_arena_for(arena)
    }

    fn export(&self, out: &mut Exports) {
        let (nodes, edges) = self
            .gng
            .as_ref()
            .map_or((0, 0), |g| (g.len(), g.edges().len()));
        out.set("gng_nodes", &[nodes as f32]);
        out.set("gng_edges", &[edges as f32]);
        out.set("field", self.field.potentials());
        out.set("desired", &[self.desired.unwrap_or(f32::NAN)]);
        out.set("robot_px", &self.robot.estimate());
        out.set("person_px", &self.person.estimate());
        let bmax = self
            .scratch
            .belief
            .values
            .iter()
            .copied()
            .fold(0.0, f32::max);
        out.set("belief_max", &[bmax]);
        out.set("reflex", &[self.reflex as u8 as f32]);
        let c = match (self.followed, self.gng.as_ref()) {
            (Some((_, _, e)), Some(g)) => g.edges().get(e).map_or(f32::NAN, |e| e.c()),
            _ => f32::NAN,
        };
        out.set("c_followed", &[c]);
        let (i, j) = self
            .followed
            .map_or((f32::NAN, f32::NAN), |(i, j, _)| (i as f32, j as f32));
        out.set("followed", &[i, j]);
        out.set("learned", &[self.learned as u8 as f32]);
        if self.escaped {
            out.event("avoid.escape", 1.0);
        }
    }
}
