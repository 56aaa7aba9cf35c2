//! One obstacle behaviour for every body: turn away from what blocks the way ahead and
//! keep that side until the way is clear (so the turn never flips sign between two
//! headings in a corner), and escape when stalled: when the robot, told to go forward,
//! has moved less than `stall_distance` over `stall_window`, it backs off, turns in place
//! towards the most open direction of its range fans (135° without any), and goes on; a
//! stall again where the last one was turns it instead towards the way it came and
//! drives back along it (`retrace`, [`super::trail`]).
//!
//! No paper prescribes the stall escape: it is animat's addition, switchable
//! (`escape = false`), documented in `docs/reproduction.md`. Without it a robot pressed
//! into a pocket narrower than itself (a chair leg next to a wall) stays there for good.

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use super::trail::Trail;
use super::wrap;
use crate::check::{above_up_to, finite, in_range, Checked, FieldError, Validate};
use crate::senses::{Motor, Range, Senses};

/// Without the body's radius, a ray counts as ahead within this cosine of the heading
/// (±78°).
const AHEAD_COS: f64 = 0.2;

/// A point this close to the centre line (in body radii) is in the path; a glancing one
/// farther out is left to the physics, which slides the body along it.
const PATH_FRACTION: f64 = 0.98;

/// Parameters of [`Avoidance`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AvoidParams {
    /// A ray ahead reading under this distance (m) blocks the way.
    pub distance: f32,
    /// Once turning, the side is kept until every ray ahead reads beyond
    /// `clear × distance`.
    pub clear: f32,
    /// Turn rate of a full-strength avoidance (rad/s).
    pub turn: f64,
    /// Something alongside, outside the path but nearer to the body's flank than this
    /// (m), steers the robot gently away without slowing it (both flanks cancel, so a
    /// corridor is driven down its middle).
    pub margin: f32,
    /// Whether a stall triggers the escape.
    pub escape: bool,
    /// The stall detector's window (s).
    pub stall_window: f64,
    /// Less displacement than this (m) over the window, while told to go forward at
    /// least a third of the time, is a stall.
    pub stall_distance: f64,
    /// The escape backs off at this speed (m/s) ...
    pub back_speed: f64,
    /// ... for this long (s), unless something is close behind.
    pub back_time: f64,
    /// It then turns in place at this rate (rad/s) towards the most open ray, for at most
    /// `turn_time` (s).
    pub escape_turn: f64,
    /// The longest turn of an escape (s).
    pub turn_time: f64,
    /// When a stall comes within `retrace_distance` of the last one (turning towards
    /// the most open ray did not free the body), the escape, after backing off, turns
    /// towards the way the body came (the newest point of its trail at least
    /// `retrace_distance` away) and drives there (ours; `false`: always the most open
    /// ray).
    #[serde(default = "yes")]
    pub retrace: bool,
    /// How far back along its trail the escape drives (m).
    #[serde(default = "half_metre")]
    pub retrace_distance: f64,
}

fn yes() -> bool {
    true
}

fn half_metre() -> f64 {
    0.5
}

impl Default for AvoidParams {
    fn default() -> Self {
        Self {
            distance: 0.3,
            clear: 1.2,
            turn: 3.0,
            margin: 0.05,
            escape: true,
            stall_window: 3.0,
            stall_distance: 0.08,
            back_speed: 0.1,
            back_time: 1.0,
            escape_turn: 2.0,
            turn_time: 4.0,
            retrace: true,
            retrace_distance: 0.5,
        }
    }
}

impl Validate for AvoidParams {
    fn validate(&self) -> Checked {
        above_up_to("distance", self.distance, 0.0, 100.0)?;
        in_range("clear", self.clear, 1.0, 10.0)?;
        in_range("turn", self.turn, 0.0, 1000.0)?;
        in_range("margin", self.margin, 0.0, 100.0)?;
        above_up_to("stall_window", self.stall_window, 0.0, 3600.0)?;
        above_up_to("stall_distance", self.stall_distance, 0.0, 100.0)?;
        in_range("back_speed", self.back_speed, 0.0, 100.0)?;
        in_range("back_time", self.back_time, 0.0, 3600.0)?;
        above_up_to("escape_turn", self.escape_turn, 0.0, 1000.0)?;
        above_up_to("turn_time", self.turn_time, 0.0, 3600.0)?;
        above_up_to("retrace_distance", self.retrace_distance, 0.0, 6.0)
    }
}

/// The state of the obstacle behaviour: the side it turns to, the recent path of the
/// stall detector, and a running escape.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Avoidance {
    /// +1 turning left, −1 turning right, 0 not avoiding.
    side: f64,
    /// Recent (time, x, y, told to go forward) samples, oldest first.
    recent: VecDeque<(f64, f64, f64, bool)>,
    /// The escape under way.
    escape: Option<Escape>,
    /// Escapes started so far.
    escapes: u64,
    /// Whether the last command was the brain's own.
    free: bool,
    /// The way the body came, for the escape to back out along.
    #[serde(default)]
    trail: Trail,
    /// Where the last stall was (odometry frame).
    #[serde(default)]
    last_stall: Option<(f64, f64)>,
}

impl Validate for Avoidance {
    /// A saved state: the side −1, 0 or +1, finite samples and escape times.
    fn validate(&self) -> Checked {
        if ![-1.0, 0.0, 1.0].contains(&self.side) {
            return Err(FieldError::new(
                "side",
                format!("must be -1, 0 or 1, got {}", self.side),
            ));
        }
        for (k, &(t, x, y, _)) in self.recent.iter().enumerate() {
            for (name, v) in [("time", t), ("x", x), ("y", y)] {
                finite(&format!("recent[{k}].{name}"), v)?;
            }
        }
        self.trail.validate()?;
        if let Some((x, y)) = self.last_stall {
            finite("last_stall.x", x)?;
            finite("last_stall.y", y)?;
        }
        match self.escape {
            Some(Escape::Back { until, .. }) => finite("escape.until", until),
            Some(Escape::Turn {
                target,
                until,
                then,
            }) => {
                finite("escape.target", target)?;
                if let Some((x, y)) = then {
                    finite("escape.then.x", x)?;
                    finite("escape.then.y", y)?;
                }
                finite("escape.until", until)
            }
            Some(Escape::Retrace { to, until }) => {
                finite("escape.to.x", to.0)?;
                finite("escape.to.y", to.1)?;
                finite("escape.until", until)
            }
            None => Ok(()),
        }
    }
}

/// What the range rays say of the way ahead.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Way {
    /// How strongly the way ahead is blocked: 0 clear, 1 touching.
    front: f64,
    /// Which way to turn (+ left, − right) to get away from what blocks it.
    push: f64,
    /// Which way (and how strongly) to steer away from what is alongside.
    beside: f64,
}

/// Reads the way ahead. A ray blocks when the point it hit lies in the path the body
/// would sweep going straight on, nearer than `distance` along it; a point outside the
/// path but within `margin` of the flank pushes sideways only. Without the body's radius,
/// a ray within ±78° of the heading blocks.
fn way(range: &[Range], radius: f32, distance: f32, margin: f32) -> Way {
    let r = radius as f64;
    let mut w = Way::default();
    for g in range {
        for (&a, &d) in g.angles.iter().zip(&g.values) {
            let (sin, cos) = (a as f64).sin_cos();
            let reach = r + d as f64;
            let (ahead, side) = (reach * cos, reach * sin);
            let away = if side.abs() > 1e-9 {
                -side.signum()
            } else {
                0.0
            };
            // How far the body can go straight on before touching the point.
            let gap = if r > 0.0 {
                if ahead <= 0.0 {
                    continue;
                }
                if side.abs() >= PATH_FRACTION * r {
                    let flank = side.abs() - r;
                    if margin > 0.0 && flank < margin as f64 && ahead < r + distance as f64 {
                        w.beside += away * (1.0 - flank.max(0.0) / margin as f64);
                    }
                    continue;
                }
                ahead - (r * r - side * side).sqrt()
            } else if cos > AHEAD_COS {
                d as f64
            } else {
                continue;
            };
            if gap < distance as f64 {
                let k = (1.0 - gap / distance as f64).clamp(0.0, 1.0);
                w.push += k * away;
                w.front = w.front.max(k);
            }
        }
    }
    w
}

/// Which side is more open: the sign (+1 left, −1 right) of Σ d·sin(a) over the rays
/// (reading d at angle a), so a ray straight ahead or behind counts for neither side and
/// one across counts fully; `None` when the sides balance. Head on into a wall near a
/// corner, the ray along the wall towards the corner reads short and the other long:
/// the most open single ray is often the one behind, which names no side.
pub fn open_side(range: &[Range]) -> Option<f64> {
    let lateral: f64 = range
        .iter()
        .flat_map(|g| g.angles.iter().zip(&g.values))
        .map(|(&a, &d)| d as f64 * (a as f64).sin())
        .sum();
    (lateral.abs() > 1e-6).then(|| lateral.signum())
}

/// The direction (rad, relative to the heading) of the ray reading farthest; ties go to
/// the ray nearest to straight behind, the way the robot came in.
pub fn most_open(range: &[Range]) -> Option<f64> {
    let mut best: Option<(f32, f64)> = None;
    for g in range {
        for (&a, &d) in g.angles.iter().zip(&g.values) {
            let a = a as f64;
            let better = match best {
                None => true,
                Some((bd, ba)) => d > bd || (d == bd && a.cos() < ba.cos()),
            };
            if better {
                best = Some((d, a));
            }
        }
    }
    best.map(|(_, a)| a)
}

impl Avoidance {
    /// The command for this step: an escape under way, else the avoidance when the way
    /// is blocked (or still being cleared), else `wanted`, the brain's own.
    pub fn step(&mut self, p: &AvoidParams, senses: &Senses, wanted: Motor) -> Motor {
        let t = senses.time;
        let [x, y, _] = senses.odometry_pose;
        if let Some(m) = self.escape_first(p, senses) {
            return m;
        }
        let r = senses.body_radius;
        let ahead = way(&senses.range, r, p.distance, p.margin);
        let m = if ahead.front > 0.0 {
            if self.side == 0.0 {
                // Head on (nothing in the path to one side): turn towards the more open
                // side, then towards the most open ray.
                self.side = if ahead.push.abs() > 1e-9 {
                    ahead.push.signum()
                } else if let Some(side) = open_side(&senses.range) {
                    side
                } else {
                    most_open(&senses.range).map_or(1.0, |a| if a < 0.0 { -1.0 } else { 1.0 })
                };
            }
            Motor {
                forward: wanted.forward.max(0.0) * (1.0 - ahead.front).max(0.0),
                turn: p.turn * self.side * ahead.front.max(0.3),
            }
        } else if self.side != 0.0 && way(&senses.range, r, p.distance * p.clear, 0.0).front > 0.0 {
            // Almost clear: keep turning the same way until it is.
            Motor {
                forward: wanted.forward,
                turn: p.turn * self.side * 0.3,
            }
        } else {
            self.side = 0.0;
            Motor {
                forward: wanted.forward,
                turn: wanted.turn + 0.5 * p.turn * ahead.beside.clamp(-1.0, 1.0),
            }
        };
        self.free = m == wanted;
        self.recent.push_back((t, x, y, m.forward > 0.0));
        self.trail.pass(x, y);
        m
    }

    /// The stall escape alone over another obstacle behaviour's command `m` (a paper's
    /// reflex): an escape under way or starting now, else `m`, whose forward part the
    /// stall detector watches.
    pub fn guard(&mut self, p: &AvoidParams, senses: &Senses, m: Motor) -> Motor {
        if let Some(e) = self.escape_first(p, senses) {
            return e;
        }
        let [x, y, _] = senses.odometry_pose;
        self.free = true;
        self.recent.push_back((senses.time, x, y, m.forward > 0.0));
        self.trail.pass(x, y);
        m
    }

    /// Whether the last command was the brain's own (no avoidance, no escape).
    pub fn was_free(&self) -> bool {
        self.free
    }

    /// Whether it is turning away from something ahead (until clear) or escaping: what a
    /// brain's reflex is (the gentle steering away from a flank is not).
    pub fn is_avoiding(&self) -> bool {
        self.side != 0.0 || self.escape.is_some()
    }

    /// Whether an escape is under way.
    pub fn is_escaping(&self) -> bool {
        self.escape.is_some()
    }

    /// Escapes started so far.
    pub fn escapes(&self) -> u64 {
        self.escapes
    }

    /// Forgets the episode (a teleport, a new trial): no side, no stall history, no escape.
    pub fn reset(&mut self) {
        *self = Self {
            escapes: self.escapes,
            ..Self::default()
        };
    }
}

#[path = "escape.rs"]
mod escape;
pub use escape::Escape;

#[cfg(test)]
#[path = "avoidance_tests.rs"]
mod tests;
