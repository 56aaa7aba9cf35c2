//! Parameters of paper 000's brain. The paper gives nM = 61 and the protocol (3,000
//! iterations in 45 minutes); every other value is ours, chosen as recorded in
//! `docs/reproduction.md`.

use serde::{Deserialize, Serialize};

use super::cognitive_map::MapParams;
use super::place_cells::ProductSpace;

/// Which place code feeds the place cells.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum FrontEndKind {
    /// The panorama through the visual system of Section II.
    Visual,
    /// The landmark sensor's identities and azimuths ("non-ambiguous landmarks").
    Landmarks,
    /// Gaussian place cells of the true position.
    Ideal,
}

impl FrontEndKind {
    /// Parses `visual`, `landmarks` or `ideal`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "visual" => Some(Self::Visual),
            "landmarks" => Some(Self::Landmarks),
            "ideal" => Some(Self::Ideal),
            _ => None,
        }
    }

    /// Lowercase name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Visual => "visual",
            Self::Landmarks => "landmarks",
            Self::Ideal => "ideal",
        }
    }
}

/// Every parameter of [`super::TransitionBrain`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TransitionParams {
    /// The place code.
    pub front_end: FrontEndKind,
    /// Time between two iterations of the network (s): 45 min / 3,000 iterations.
    pub period: f64,
    /// Place-cell recruitment threshold (the vigilance of Section II).
    pub vigilance: f32,
    /// Place cells compare codes by cosine (landmarks) rather than projection (visual).
    pub cosine: bool,
    /// Largest number of place cells.
    pub max_places: usize,
    /// Field width of the ideal place cells (m).
    pub ideal_sigma: f32,
    /// Azimuth coding of the product space.
    pub product: ProductSpace,
    /// θR (eq 1): predictions read 1 − θR.
    pub theta_r: f32,
    /// λT (eq 6): fading of the chronology per iteration.
    pub lambda_t: f32,
    /// s^B (eq 6): realised-transition threshold.
    pub s_b: f32,
    /// Rates of the cognitive map (eqs 10–11).
    pub map: MapParams,
    /// Number of drives.
    pub drives: usize,
    /// nM (eq 12): neurons of the movement fields.
    pub n_m: usize,
    /// ε^TA (eq 14): sensory-motor learning rate.
    pub motor_rate: f32,
    /// Cruising speed (m/s).
    pub speed: f64,
    /// Gain of the heading controller (1/s).
    pub heading_gain: f64,
    /// The obstacle-avoidance reflex takes over below this range reading (m).
    pub reflex_distance: f32,
    /// Turn rate of the reflex (rad/s).
    pub reflex_turn: f64,
    /// Homing iterations without progress up the goal gradient before exploring.
    pub patience: u32,
    /// Iterations of exploration after a stall.
    pub wander: u32,
}

impl TransitionParams {
    /// The defaults for a front end (their vigilances differ).
    pub fn for_front_end(front_end: FrontEndKind) -> Self {
        let vigilance = match front_end {
            FrontEndKind::Ideal => 0.5,
            FrontEndKind::Landmarks => 0.85,
            FrontEndKind::Visual => 0.25,
        };
        Self {
            front_end,
            period: 0.9,
            vigilance,
            cosine: front_end == FrontEndKind::Landmarks,
            max_places: 2000,
            ideal_sigma: 0.4,
            product: ProductSpace::default(),
            theta_r: 0.1,
            lambda_t: 0.95,
            s_b: 0.5,
            map: MapParams::default(),
            drives: 1,
            n_m: 61,
            motor_rate: 0.1,
            speed: 0.15,
            heading_gain: 2.0,
            reflex_distance: 0.2,
            reflex_turn: 2.0,
            patience: 20,
            wander: 8,
        }
    }
}

impl Default for TransitionParams {
    fn default() -> Self {
        Self::for_front_end(FrontEndKind::Visual)
    }
}
