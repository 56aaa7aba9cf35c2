//! Shared motor primitives of the brains: the obstacle-avoidance reflex, the obstacle
//! behaviour with its stall escape (`avoidance`), the choice between them of a paper
//! brain (`Obstacle`, `obstacle`), and a heading controller.

pub mod avoidance;
pub mod trail;

pub use avoidance::{AvoidParams, Avoidance};

use serde::{Deserialize, Serialize};

use crate::senses::{Motor, Range, Senses};

/// Which obstacle behaviour a paper brain uses where its paper prescribes none.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Obstacle {
    /// [`reflex`]: turn away from the nearer side while something is close ahead (the
    /// brains' first reflex; a robot in a pocket can flip sides for good). What a brain
    /// saved without the choice had.
    #[default]
    Reflex,
    /// [`Avoidance`]: keep the side until clear, escape a stall (animat's addition).
    Avoidance,
}

/// The obstacle behaviour's command for this step and whether it, not the brain, set
/// it: with [`Obstacle::Avoidance`] the shared behaviour (`state`, `avoid`) over the
/// brain's `wanted` command, with [`Obstacle::Reflex`] the [`reflex`] at `distance`
/// and `turn` (slowing from `speed`) when something is close ahead, else `wanted`. The
/// stall escape of `avoid` (`avoid.escape`) guards both.
#[allow(clippy::too_many_arguments)]
pub fn obstacle(
    kind: Obstacle,
    state: &mut Avoidance,
    avoid: &AvoidParams,
    senses: &Senses,
    wanted: Motor,
    distance: f32,
    speed: f64,
    turn: f64,
) -> (Motor, bool) {
    match kind {
        Obstacle::Avoidance => {
            let m = state.step(avoid, senses, wanted);
            (m, state.is_avoiding())
        }
        Obstacle::Reflex => {
            // The stall escape guards the reflex too (`avoid.escape`): a pocket narrower
            // than the robot makes the reflex flip sides with the robot pressed in it.
            let r = reflex(&senses.range, distance, speed, turn);
            let m = state.guard(avoid, senses, r.unwrap_or(wanted));
            (m, r.is_some() || state.is_escaping())
        }
    }
}

/// Paper 001's avoidance parameters: the shared defaults at its reflex's distance
/// (0.2 m) and turn rate (2 rad/s).
pub fn paper_avoid() -> AvoidParams {
    AvoidParams {
        distance: 0.2,
        turn: 2.0,
        ..AvoidParams::default()
    }
}

/// Wraps an angle to (−π, π].
pub fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = a.rem_euclid(t);
    if r > std::f64::consts::PI {
        r - t
    } else {
        r
    }
}

/// The obstacle-avoidance reflex: when a range ray in front (within ±78°) reads under
/// `distance`, turn away from the nearer side at `turn` rad/s and slow down from `speed`.
/// `None` when nothing is that close.
pub fn reflex(range: &[Range], distance: f32, speed: f64, turn: f64) -> Option<Motor> {
    let mut push = 0.0_f64;
    let mut front = 0.0_f64;
    for g in range {
        for (&a, &d) in g.angles.iter().zip(&g.values) {
            let c = (a as f64).cos();
            if d < distance && c > 0.2 {
                let w = 1.0 - (d / distance) as f64;
                push -= w * (a as f64).sin().signum() * c;
                front = front.max(w * c);
            }
        }
    }
    (front > 0.0).then(|| {
        // Both sides equally near: turn left. (A ray at exactly 0 counts as a left one.)
        let dir = if push.abs() < 1e-9 {
            1.0
        } else {
            push.signum()
        };
        Motor {
            forward: speed * (1.0 - front).max(0.0) * 0.5,
            turn: turn * dir,
        }
    })
}

/// Turns towards `target` (rad) at `gain`·error and moves at `speed`·cos(error) (never
/// backwards).
pub fn heading(target: f64, compass: f64, gain: f64, speed: f64) -> Motor {
    let err = wrap(target - compass);
    Motor {
        forward: speed * err.cos().max(0.0),
        turn: gain * err,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(values: Vec<f32>) -> Vec<Range> {
        let angles = vec![0.0, 0.7, -0.7, std::f32::consts::PI];
        vec![Range {
            name: "ir".into(),
            angles,
            values,
            max_range: 0.5,
        }]
    }

    #[test]
    fn reflex_turns_away_from_the_nearer_side() {
        assert!(
            reflex(&ring(vec![0.5, 0.5, 0.5, 0.0]), 0.2, 0.2, 2.0).is_none(),
            "behind does not count"
        );
        let left = reflex(&ring(vec![0.5, 0.05, 0.5, 0.5]), 0.2, 0.2, 2.0).unwrap();
        assert_eq!(left.turn, -2.0);
        let right = reflex(&ring(vec![0.5, 0.5, 0.05, 0.5]), 0.2, 0.2, 2.0).unwrap();
        assert_eq!(right.turn, 2.0);
        let ahead = reflex(&ring(vec![0.1, 0.5, 0.5, 0.5]), 0.2, 0.2, 2.0).unwrap();
        assert_eq!(ahead.turn, -2.0, "the 0° ray pushes like a left one");
        assert!((ahead.forward - 0.2 * 0.5 * 0.5).abs() < 1e-12);
        let balanced = reflex(&ring(vec![0.5, 0.05, 0.05, 0.5]), 0.2, 0.2, 2.0).unwrap();
        assert_eq!(balanced.turn, 2.0);
    }

    #[test]
    fn heading_controller() {
        let m = heading(1.0, 0.5, 2.0, 0.2);
        assert!((m.turn - 1.0).abs() < 1e-12 && (m.forward - 0.2 * 0.5f64.cos()).abs() < 1e-12);
        assert_eq!(heading(3.0, -3.0, 1.0, 0.2).turn, wrap(6.0));
        assert_eq!(heading(std::f64::consts::PI, 0.0, 1.0, 0.2).forward, 0.0);
    }
}
