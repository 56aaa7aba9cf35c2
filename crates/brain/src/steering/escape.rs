//! The stall escape of [`Avoidance`]: the stall detector (too little displacement over
//! `stall_window` while told to go forward) and the escape's phases: back off, turn
//! towards the most open ray, or, at a stall again where the last one was, towards the
//! way the body came and drive back along it ([`super::super::trail`]).

use serde::{Deserialize, Serialize};

use super::{most_open, wrap, AvoidParams, Avoidance, AHEAD_COS};
use crate::senses::{Motor, Range, Senses};

/// What an escape is doing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Escape {
    /// Backing off until this time (s).
    Back {
        /// End of the phase (s).
        until: f64,
        /// Whether to back out along the trail next (a stall again where the last one
        /// was) rather than turn towards the most open ray.
        #[serde(default)]
        retrace: bool,
    },
    /// Turning in place towards `target` (rad, world frame) until reached or `until`.
    Turn {
        /// The heading to reach.
        target: f64,
        /// End of the phase (s).
        until: f64,
        /// The point of the trail to drive to next, if retracing.
        #[serde(default)]
        then: Option<(f64, f64)>,
    },
    /// Driving to a point of the trail (odometry frame) until within reach or `until`.
    Retrace {
        /// The point.
        to: (f64, f64),
        /// End of the phase (s).
        until: f64,
    },
}

/// The nearest reading of the rays pointing backwards (m), infinite without any.
fn behind(range: &[Range]) -> f32 {
    range
        .iter()
        .flat_map(|g| g.angles.iter().zip(&g.values))
        .filter(|(a, _)| (**a as f64).cos() < -AHEAD_COS)
        .map(|(_, &d)| d)
        .fold(f32::INFINITY, f32::min)
}

impl Avoidance {
    /// The escape's command if one is under way or a stall starts one now.
    pub(super) fn escape_first(&mut self, p: &AvoidParams, senses: &Senses) -> Option<Motor> {
        let t = senses.time;
        let [x, y, _] = senses.odometry_pose;
        if let Some(m) = self.escaping(p, senses) {
            self.free = false;
            return Some(m);
        }
        if p.escape && self.stalled(p, t, x, y) {
            // A stall within `retrace_distance` of the last one: turning towards the most
            // open ray did not get the body out, so it backs out the way it came.
            let again = self
                .last_stall
                .is_some_and(|(sx, sy)| (x - sx).hypot(y - sy) < p.retrace_distance);
            self.last_stall = Some((x, y));
            self.escape = Some(Escape::Back {
                until: t + p.back_time,
                retrace: p.retrace && again,
            });
            self.escapes += 1;
            self.recent.clear();
            if let Some(m) = self.escaping(p, senses) {
                self.free = false;
                return Some(m);
            }
        }
        None
    }

    /// The escape's command, advancing its phases; `None` when none is under way.
    fn escaping(&mut self, p: &AvoidParams, senses: &Senses) -> Option<Motor> {
        let t = senses.time;
        loop {
            match self.escape? {
                Escape::Back { until, retrace } => {
                    if t < until && behind(&senses.range) > 0.05 {
                        return Some(Motor {
                            forward: -p.back_speed,
                            turn: 0.0,
                        });
                    }
                    let [x, y, heading] = senses.odometry_pose;
                    let back = if retrace {
                        self.trail.back_out(x, y, p.retrace_distance)
                    } else {
                        None
                    };
                    let target = match back {
                        // The odometry's frame: its heading error is the compass's too.
                        Some((bx, by)) => wrap(senses.compass + (by - y).atan2(bx - x) - heading),
                        // Without range rays, turn 135°: repeated escapes then do not
                        // retrace one line.
                        None => wrap(
                            senses.compass
                                + most_open(&senses.range).unwrap_or(0.75 * std::f64::consts::PI),
                        ),
                    };
                    self.escape = Some(Escape::Turn {
                        target,
                        until: t + p.turn_time,
                        then: back,
                    });
                }
                Escape::Turn {
                    target,
                    until,
                    then,
                } => {
                    let err = wrap(target - senses.compass);
                    if t < until && err.abs() > 0.15 {
                        return Some(Motor {
                            forward: 0.0,
                            turn: p.escape_turn * err.signum(),
                        });
                    }
                    match then {
                        Some(to) => {
                            let [x, y, _] = senses.odometry_pose;
                            let d = (to.0 - x).hypot(to.1 - y);
                            self.escape = Some(Escape::Retrace {
                                to,
                                until: t + 2.0 * d / p.back_speed + 1.0,
                            });
                        }
                        None => return self.finish(),
                    }
                }
                Escape::Retrace { to, until } => {
                    let [x, y, heading] = senses.odometry_pose;
                    let (dx, dy) = (to.0 - x, to.1 - y);
                    if t < until && dx.hypot(dy) > 0.1 {
                        let err = wrap(dy.atan2(dx) - heading);
                        return Some(Motor {
                            forward: if err.abs() < 0.5 { p.back_speed } else { 0.0 },
                            turn: (2.0 * err).clamp(-p.escape_turn, p.escape_turn),
                        });
                    }
                    return self.finish();
                }
            }
        }
    }

    /// Ends the escape: no side, a fresh stall window.
    fn finish(&mut self) -> Option<Motor> {
        self.escape = None;
        self.side = 0.0;
        self.recent.clear();
        None
    }

    /// Whether the robot, told to go forward, moved too little over the window.
    fn stalled(&mut self, p: &AvoidParams, t: f64, x: f64, y: f64) -> bool {
        while self
            .recent
            .front()
            .is_some_and(|s| t - s.0 > p.stall_window)
        {
            self.recent.pop_front();
        }
        let Some(&(t0, x0, y0, _)) = self.recent.front() else {
            return false;
        };
        // A full window (within one step) of samples is needed.
        let Some(dt) = self.recent.get(1).map(|s| s.0 - t0) else {
            return false;
        };
        if t - t0 + dt < p.stall_window {
            return false;
        }
        let pushing = self.recent.iter().filter(|s| s.3).count();
        pushing * 3 >= self.recent.len() && (x - x0).hypot(y - y0) < p.stall_distance
    }
}
