//! Algorithm 1 (paper 003's goal hunting) as the brain's per-step control in the loop:
//! a trial is a state machine whose phases follow the algorithm, each step's senses in
//! and a motor command out. `Brain::reset` starts a trial at the end of an arm, facing
//! the intersection:
//!
//! 1. MoveToIntersection ([`Phase::ToIntersection`]): along the arm, the compass holding
//!    its direction (the start heading rounded to a multiple of `drive.arm_angle`),
//!    until the IR rays at ±90° both read their maximum (the side walls end), then
//!    `drive.centre_offset` on by odometry ([`Phase::ToCentre`]) to the centre; stop.
//! 2. For location = front, left, right: turn in place to it ([`Phase::TurnToLook`],
//!    within `drive.aligned`), stop, then GetInput, StateUpdate, HMAX and the 13 cycles
//!    with BCM ([`Phase::Look`]: `view`, the camera asked for on that step only);
//!    S_Mhdg += S_Mhdg.
//! 3. EstimateGoalLocation = Decoding(S_Mhdg) (`decide`, never back); turn to it
//!    ([`Phase::TurnToGoal`]), stop.
//! 4. MoveToGoalLocation ([`Phase::ToArmEnd`]): along the chosen arm until the IR ray
//!    ahead reads below `drive.end_distance` (its end wall); stop.
//! 5. RewardUpdate and the 13 learning cycles ([`Phase::Reward`]): the close view and
//!    the platform sensor (zone `platform_zone` under the robot, the paper's bottom IR
//!    sensor), `reward`. The trial is over ([`Phase::Done`], `Brain::finished`).
//!
//! A probe ([`HippocampusBrain::begin_probe`], for Figs. 6–8) instead turns round at the
//! start, drives to the arm's end and looks there without learning
//! ([`Phase::CloseView`]).
//!
//! Every stop is one step at rest, so the camera sees the robot standing. The drives go
//! through the shared obstacle behaviour (`drive.avoid`); the paper's arms are clear and
//! it never acts there.

use std::time::Instant;

use super::brain::HippocampusBrain;
use super::drive::{sides_open, IR};
use super::trial::{Phase, Trial};
use crate::brain::{ArenaInfo, Brain, BrainError, Exports};
use crate::check::{Checked, FieldError};
use crate::senses::{Image, Motor, Needs, Range, Senses};

fn fan(s: &Senses) -> Result<&Range, BrainError> {
    s.range
        .iter()
        .find(|r| r.name == IR)
        .ok_or_else(|| BrainError(format!("no range fan {IR:?} in the senses")))
}

fn camera(s: &Senses) -> Result<&Image, BrainError> {
    s.camera
        .as_ref()
        .ok_or_else(|| BrainError("no camera image on a step that looks".into()))
}

fn failed(e: FieldError) -> BrainError {
    BrainError(e.to_string())
}

/// What a look is called in recordings.
const LOOKS: [&str; 3] = ["look forward", "look left", "look right"];

impl HippocampusBrain {
    /// The trial under way.
    pub fn trial(&self) -> &Trial {
        &self.trial
    }

    /// Starts a probe (after a reset): turn round, drive to the end of the arm and look
    /// there without learning (the close view of Figs. 6–8).
    pub fn begin_probe(&mut self) {
        Brain::reset(self);
        self.trial.probe = true;
    }

    /// Along `heading` (degrees), through the obstacle behaviour.
    fn drive_along(&mut self, heading: f64, s: &Senses) -> Motor {
        let d = self.params.drive;
        self.avoidance.step(&d.avoid, s, d.go(heading, s.compass))
    }

    /// One view at location `look` or the close view: perceive (and, unless a probe,
    /// learn) and keep the look while recording.
    fn perceive_at(&mut self, what: &'static str, s: &Senses, learn: bool) -> Checked {
        let image = camera(s).map_err(|e| FieldError::new("camera", e.0))?;
        let cycle = self.network.cycle_count();
        self.view(image, s.compass, learn)?;
        let heading = s.compass.to_degrees().rem_euclid(360.0);
        self.keep_look(what, heading, cycle, image);
        Ok(())
    }

    /// One step of Algorithm 1: the phase's command, moving on through the phases that
    /// end on these senses.
    fn algorithm(&mut self, s: &Senses) -> Result<Motor, BrainError> {
        let d = self.params.drive;
        let stop = Motor::default();
        self.trial.steps += 1;
        loop {
            let t = &mut self.trial;
            match t.phase {
                Phase::Start => {
                    let h = d.arm_of(s.compass);
                    t.heading = Some(h);
                    self.avoidance.reset();
                    if t.probe {
                        t.target = Some((h + 180.0).rem_euclid(360.0));
                        t.phase = Phase::TurnToGoal;
                    } else {
                        let a = d.arm_angle;
                        t.looks = vec![h, (h + a).rem_euclid(360.0), (h - a).rem_euclid(360.0)];
                        t.phase = Phase::ToIntersection;
                    }
                }
                Phase::ToIntersection => {
                    if sides_open(fan(s)?) {
                        let [x, y, _] = s.odometry_pose;
                        t.phase = Phase::ToCentre { from: [x, y] };
                        continue;
                    }
                    let h = t.heading.unwrap_or_default();
                    return Ok(self.drive_along(h, s));
                }
                Phase::ToCentre { from } => {
                    let [x, y, _] = s.odometry_pose;
                    if (x - from[0]).hypot(y - from[1]) >= d.centre_offset {
                        t.phase = Phase::TurnToLook { look: 0 };
                        return Ok(stop);
                    }
                    let h = t.heading.unwrap_or_default();
                    return Ok(self.drive_along(h, s));
                }
                Phase::TurnToLook { look } => {
                    let h = t.looks.get(look).copied().unwrap_or_default();
                    return Ok(d.turn(h, s.compass).unwrap_or_else(|| {
                        t.phase = Phase::Look { look };
                        stop
                    }));
                }
                Phase::Look { look } => {
                    let t0 = Instant::now();
                    let what = LOOKS.get(look).copied().unwrap_or("look");
                    self.perceive_at(what, s, true).map_err(failed)?;
                    let h = self.trial.looks.get(look).copied().unwrap_or_default();
                    self.events.0.push(("hippocampus.look", h));
                    if look + 1 < self.trial.looks.len() {
                        self.trial.phase = Phase::TurnToLook { look: look + 1 };
                        self.trial.decision_ms.0 += t0.elapsed().as_secs_f64() * 1e3;
                        continue;
                    }
                    let decision = self.decide();
                    self.trial.decision_ms.0 += t0.elapsed().as_secs_f64() * 1e3;
                    let t = &mut self.trial;
                    let choice = decision.as_ref().map_or(0, |d| d.choice);
                    let target = t.looks.get(choice).copied().unwrap_or(h);
                    t.target = Some(target);
                    t.decision = decision;
                    t.phase = Phase::TurnToGoal;
                    self.events.0.push(("hippocampus.decision", target));
                }
                Phase::TurnToGoal => {
                    let h = t.target.unwrap_or_default();
                    return Ok(d.turn(h, s.compass).unwrap_or_else(|| {
                        t.phase = Phase::ToArmEnd;
                        self.avoidance.reset();
                        stop
                    }));
                }
                Phase::ToArmEnd => {
                    if d.at_end(fan(s)?) {
                        t.phase = if t.probe {
                            Phase::CloseView
                        } else {
                            Phase::Reward
                        };
                        return Ok(stop);
                    }
                    let h = t.target.unwrap_or_default();
                    return Ok(self.drive_along(h, s));
                }
                Phase::Reward => {
                    let image = camera(s)?;
                    let found = s.zones.contains(&(self.params.platform_zone as u32));
                    let cycle = self.network.cycle_count();
                    self.reward(image, s.compass, found).map_err(failed)?;
                    let heading = s.compass.to_degrees().rem_euclid(360.0);
                    self.keep_look("arm end (reward)", heading, cycle, image);
                    self.trial.found = Some(found);
                    self.trial.phase = Phase::Done;
                    let r = if found { 1.0 } else { -1.0 };
                    self.events.0.push(("hippocampus.reward", r));
                    return Ok(stop);
                }
                Phase::CloseView => {
                    self.perceive_at("close view (probe)", s, false)
                        .map_err(failed)?;
                    self.trial.phase = Phase::Done;
                    return Ok(stop);
                }
                Phase::Done => return Ok(stop),
            }
        }
    }
}

impl Brain for HippocampusBrain {
    fn name(&self) -> &str {
        "hippocampus"
    }

    /// The camera only on the steps that look (the three views, the close view), the
    /// IR rays while driving.
    fn needs(&self) -> Needs {
        let p = self.trial.phase;
        Needs {
            camera: matches!(p, Phase::Look { .. } | Phase::Reward | Phase::CloseView),
            range: matches!(
                p,
                Phase::Start | Phase::ToIntersection | Phase::ToCentre { .. } | Phase::ToArmEnd
            ),
            ..Needs::default()
        }
    }

    fn step(&mut self, senses: &Senses) -> Result<Motor, BrainError> {
        self.events.0.clear();
        self.algorithm(senses)
    }

    /// A new trial: the decision under way and the network's activity are forgotten,
    /// the phase is the start; what was learned is kept.
    fn reset(&mut self) {
        self.forget_decision();
        self.trial = Trial::default();
        self.avoidance.reset();
    }

    fn export(&self, out: &mut Exports) {
        out.set("hippocampus.phase", &[self.trial.phase.index() as f32]);
        for &(name, v) in &self.events.0 {
            out.event(name, v);
        }
    }

    fn check_arena(&self, arena: &ArenaInfo) -> Result<(), FieldError> {
        self.check_arena_for(arena)
    }

    /// CA1's place-like units: their activity for the view where the robot stands
    /// ([`HippocampusBrain::ca1_probe`]).
    fn place_units(&mut self, senses: &Senses) -> Option<Vec<f32>> {
        self.ca1_probe(senses.camera.as_ref()?, senses.compass)
    }

    fn place_needs(&self) -> Needs {
        Needs {
            camera: true,
            ..Needs::default()
        }
    }

    fn finished(&self) -> bool {
        self.trial.phase == Phase::Done
    }
}
