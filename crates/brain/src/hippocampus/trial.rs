//! A trial of Algorithm 1 as the brain keeps it: its phase, what it looked at, what it
//! decided and what it found (saved with the brain), and the step's events. The state
//! machine that moves it on is in `algorithm.rs`.

use serde::{Deserialize, Serialize};

use super::decision::Decision;
use crate::check::{all_finite, count, finite, in_range, length, Checked, FieldError, Validate};

/// Where a trial is in Algorithm 1.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// Not begun: the first step reads the arm's direction from the compass.
    #[default]
    Start,
    /// MoveToIntersection: along the arm until both side IR rays see no wall.
    ToIntersection,
    /// ... then on to the intersection's centre, from where the side walls ended
    /// (odometry, m).
    ToCentre {
        /// Where the side walls ended (odometry x, y in m).
        from: [f64; 2],
    },
    /// Turning in place to look at location `look` (0 front, 1 left, 2 right).
    TurnToLook {
        /// Which location.
        look: usize,
    },
    /// One view of location `look` (the camera).
    Look {
        /// Which location.
        look: usize,
    },
    /// Turning in place to the chosen arm (a probe: turning round).
    TurnToGoal,
    /// MoveToGoalLocation: along the arm to its end wall.
    ToArmEnd,
    /// RewardUpdate and learning on the close view (the camera and the platform).
    Reward,
    /// A probe's close view, without learning.
    CloseView,
    /// The trial is over.
    Done,
}

impl Phase {
    /// Its name (the serde name).
    pub fn name(self) -> &'static str {
        match self {
            Phase::Start => "start",
            Phase::ToIntersection => "to_intersection",
            Phase::ToCentre { .. } => "to_centre",
            Phase::TurnToLook { .. } => "turn_to_look",
            Phase::Look { .. } => "look",
            Phase::TurnToGoal => "turn_to_goal",
            Phase::ToArmEnd => "to_arm_end",
            Phase::Reward => "reward",
            Phase::CloseView => "close_view",
            Phase::Done => "done",
        }
    }

    /// Its index in the declaration order (exported as `hippocampus.phase`).
    pub fn index(self) -> usize {
        match self {
            Phase::Start => 0,
            Phase::ToIntersection => 1,
            Phase::ToCentre { .. } => 2,
            Phase::TurnToLook { .. } => 3,
            Phase::Look { .. } => 4,
            Phase::TurnToGoal => 5,
            Phase::ToArmEnd => 6,
            Phase::Reward => 7,
            Phase::CloseView => 8,
            Phase::Done => 9,
        }
    }
}

/// Wall time (ms) spent perceiving and deciding; equal to any other (it is not state).
#[derive(Clone, Copy, Debug, Default)]
pub struct WallTime(pub f64);

impl PartialEq for WallTime {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// A trial: its phase, what it looked at, what it decided and what it found.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trial {
    /// Where it is.
    pub phase: Phase,
    /// A probe (no learning) rather than a trial of Algorithm 1.
    pub probe: bool,
    /// Steps taken.
    pub steps: u64,
    /// The arm's direction held from the start (degrees), once read.
    pub heading: Option<f64>,
    /// The locations to look at: front, left, right (degrees).
    pub looks: Vec<f64>,
    /// The decision at the intersection.
    pub decision: Option<Decision>,
    /// The direction of the arm driven to its end (degrees).
    pub target: Option<f64>,
    /// Whether the platform was under the robot at the arm's end.
    pub found: Option<bool>,
    /// Wall time of the three views and the decision (ms; not saved).
    #[serde(skip)]
    pub decision_ms: WallTime,
}

fn degrees(field: &str, v: Option<f64>) -> Checked {
    v.map_or(Ok(()), |h| in_range(field, h, 0.0, 360.0))
}

impl Validate for Trial {
    fn validate(&self) -> Checked {
        length(
            "looks",
            self.looks.len(),
            if self.looks.is_empty() { 0 } else { 3 },
            "front, left and right",
        )?;
        for (k, &h) in self.looks.iter().enumerate() {
            in_range(&format!("looks[{k}]"), h, 0.0, 360.0)?;
        }
        if let Phase::TurnToLook { look } | Phase::Look { look } = self.phase {
            count(
                "phase.look",
                look,
                0,
                self.looks.len().saturating_sub(1) as u64,
            )?;
            if self.looks.is_empty() {
                return Err(FieldError::new("looks", "is empty while looking"));
            }
        }
        if let Phase::ToCentre { from } = self.phase {
            finite("phase.from[0]", from[0])?;
            finite("phase.from[1]", from[1])?;
        }
        degrees("heading", self.heading)?;
        degrees("target", self.target)?;
        let moving = !matches!(self.phase, Phase::Start | Phase::Done);
        if moving && self.heading.is_none() {
            return Err(FieldError::new("heading", "is unset after the start"));
        }
        let driving = matches!(self.phase, Phase::TurnToGoal | Phase::ToArmEnd);
        if driving && self.target.is_none() {
            return Err(FieldError::new("target", "is unset while driving to it"));
        }
        if let Some(d) = &self.decision {
            count("decision.choice", d.choice, 0, 2)?;
            in_range("decision.heading", d.heading, 0.0, 360.0)?;
            if let Some(v) = d.decoded {
                in_range("decision.decoded", v, 0.0, 360.0)?;
            }
            all_finite("decision.mhdg", &d.mhdg)?;
        }
        Ok(())
    }
}

/// The events of one step (for `export`).
#[derive(Clone, Debug, Default)]
pub struct Events(pub Vec<(&'static str, f64)>);

impl PartialEq for Events {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}
