//! Parameters of paper 000's brain. The paper gives nM = 61 and the protocol (3,000
//! iterations in 45 minutes); every other value is ours, chosen as recorded in
//! `docs/reproduction.md`.

use serde::{Deserialize, Serialize};

use super::cognitive_map::MapParams;
use super::place_cells::ProductSpace;
use crate::check::{above_up_to, count, inside, nested, positive, Checked, FieldError, Validate};
use crate::steering::{AvoidParams, Obstacle};
use crate::vision::VisualParams;

/// The most place cells (a bound of the place cells, kept here with the other bounds of
/// the parameters).
pub use super::place_cells::MAX_PLACES;

/// The most drives (motivations) of the cognitive map.
pub const MAX_DRIVES: usize = 64;

/// The most neurons of a movement field: a tenth of a degree apart.
pub const MAX_MOVEMENT_NEURONS: usize = 3600;

/// The most iterations of `patience` and `wander`: 25 hours at the default period.
pub const MAX_ITERATIONS: u32 = 100_000;

/// Which place code feeds the place cells (saved lowercase, as the constructor's
/// `front_end`; the capitalised names of older saves still load).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FrontEndKind {
    /// The panorama through the visual system of Section II.
    #[serde(alias = "Visual")]
    Visual,
    /// The landmark sensor's identities and azimuths ("non-ambiguous landmarks").
    #[serde(alias = "Landmarks")]
    Landmarks,
    /// Gaussian place cells of the true position.
    #[serde(alias = "Ideal")]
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
#[serde(deny_unknown_fields)]
pub struct TransitionParams {
    /// The place code: `"visual"`, `"landmarks"` or `"ideal"`.
    pub front_end: FrontEndKind,
    /// Time between two iterations of the network (s): 45 min / 3,000 iterations.
    pub period: f64,
    /// Place-cell recruitment threshold (the vigilance of Section II), in (0, 1].
    pub vigilance: f32,
    /// Place cells compare codes by cosine (landmarks) rather than projection (visual).
    pub cosine: bool,
    /// Largest number of place cells, in 1..=[`MAX_PLACES`].
    pub max_places: usize,
    /// Field width of the ideal place cells (m).
    pub ideal_sigma: f32,
    /// Azimuth coding of the product space.
    pub product: ProductSpace,
    /// The visual system of Section II (the `visual` front end): DoG, focus points,
    /// local views and landmark neurons.
    #[serde(default)]
    pub vision: VisualParams,
    /// θR (eq 1): predictions read 1 − θR; in (0, 1).
    pub theta_r: f32,
    /// λT (eq 6): fading of the chronology per iteration; in (0, 1).
    pub lambda_t: f32,
    /// s^B (eq 6): realised-transition threshold; in (0, 1).
    pub s_b: f32,
    /// Rates of the cognitive map (eqs 10–11).
    pub map: MapParams,
    /// Number of drives, in 1..=[`MAX_DRIVES`].
    pub drives: usize,
    /// nM (eq 12): neurons of the movement fields, in 3..=[`MAX_MOVEMENT_NEURONS`].
    pub n_m: usize,
    /// ε^TA (eq 14): sensory-motor learning rate (positive).
    pub motor_rate: f32,
    /// Cruising speed (m/s).
    pub speed: f64,
    /// Gain of the heading controller (1/s).
    pub heading_gain: f64,
    /// The obstacle behaviour, which has priority over the network at every world step:
    /// `"avoidance"` (the default, ours: the shared behaviour that turns to the side
    /// chosen at its onset until the way is clear) or `"reflex"` (the first reflex:
    /// turn away from the nearer side while a ray in front reads under
    /// `avoid.distance` m, at `avoid.turn` rad/s; it rarely finds a door). With either,
    /// `avoid.escape` adds the stall escape (ours) out of pockets narrower than the body.
    #[serde(default = "avoidance")]
    pub obstacle: Obstacle,
    /// Parameters of the obstacle behaviour and of its stall escape.
    pub avoid: AvoidParams,
    /// Homing iterations without progress up the goal gradient before exploring, in
    /// 1..=[`MAX_ITERATIONS`].
    pub patience: u32,
    /// Iterations of exploration after a stall, in 0..=[`MAX_ITERATIONS`].
    pub wander: u32,
    /// Iterations in a row a new winner of P+ must win before it is the current place
    /// (ours, a consistency check), in 1..=[`MAX_ITERATIONS`]; 1 is the paper's WTA.
    /// A view that looks like a place elsewhere (two rooms alike near a wall) wins for
    /// an iteration or two; counted as a change of place, it would be learned as a
    /// transition between the two and planned through as a shortcut.
    #[serde(default = "one")]
    pub confirm: u32,
    /// The largest turn (rad) from the held direction when the exploration enters a new
    /// place, in (0, π]; the new direction is uniform within it. π draws it uniformly
    /// over the circle; the default, 1.2 (ours, chosen on generated arenas), keeps the
    /// walk going on along corridors and through doors. The paper fixes only that the
    /// direction changes on entering a new place (Section IV). A save without the field
    /// is given π, what it was built with.
    #[serde(default = "half_turn")]
    pub explore_turn: f32,
    /// Touching something (the bump sensor) while the network drives, the held
    /// direction becomes the robot's heading (ours): a heading into a wall at a shallow
    /// angle, which the obstacle behaviour does not block, would otherwise keep the body
    /// sliding along the wall until the next place. On by default; a save without the
    /// field is given `false`, what it was built with.
    #[serde(default)]
    pub contact_heading: bool,
    /// With r > 0 (m), a place cell reads 0 farther than r from where the odometry's pose
    /// estimate was when it was recruited (ours, a switchable addition; see
    /// [`super::path_integration`]): look-alike places in different rooms are kept
    /// apart. 1.5 m for the visual front end (chosen on generated rooms), 0 (off, the
    /// paper's model) for the others, whose landmarks are not ambiguous. A save without
    /// the field is given 0, what it was built with.
    #[serde(default)]
    pub path_integration: f32,
}

fn half_turn() -> f32 {
    std::f32::consts::PI
}

fn one() -> u32 {
    1
}

/// What a saved brain without the choice had.
fn avoidance() -> Obstacle {
    Obstacle::Avoidance
}

impl Validate for TransitionParams {
    fn validate(&self) -> Checked {
        positive("period", self.period)?;
        above_up_to("vigilance", self.vigilance, 0.0, 1.0)?;
        count("max_places", self.max_places, 1, MAX_PLACES as u64)?;
        positive("ideal_sigma", self.ideal_sigma)?;
        nested("product", &self.product)?;
        nested("vision", &self.vision)?;
        inside("theta_r", self.theta_r, 0.0, 1.0)?;
        inside("lambda_t", self.lambda_t, 0.0, 1.0)?;
        inside("s_b", self.s_b, 0.0, 1.0)?;
        nested("map", &self.map)?;
        count("drives", self.drives, 1, MAX_DRIVES as u64)?;
        count("n_m", self.n_m, 3, MAX_MOVEMENT_NEURONS as u64)?;
        positive("motor_rate", self.motor_rate)?;
        positive("speed", self.speed)?;
        positive("heading_gain", self.heading_gain)?;
        nested("avoid", &self.avoid)?;
        count("patience", self.patience, 1, MAX_ITERATIONS as u64)?;
        count("wander", self.wander, 0, MAX_ITERATIONS as u64)?;
        count("confirm", self.confirm, 1, MAX_ITERATIONS as u64)?;
        let r = self.path_integration;
        if !(r.is_finite() && r >= 0.0) {
            return Err(FieldError::new(
                "path_integration",
                format!("must be a finite radius of at least 0 m (0: off), got {r}"),
            ));
        }
        let w = self.explore_turn;
        if !(w > 0.0 && w <= std::f32::consts::PI) {
            return Err(FieldError::new(
                "explore_turn",
                format!("must be in (0, π] rad (π: a direction uniform over the circle), got {w}"),
            ));
        }
        Ok(())
    }
}

impl TransitionParams {
    /// The defaults for a front end (their vigilances differ).
    pub fn for_front_end(front_end: FrontEndKind) -> Self {
        // Path integration's radius (m): only the visual code has look-alike places.
        let path_integration = if front_end == FrontEndKind::Visual {
            1.5
        } else {
            0.0
        };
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
            vision: VisualParams::default(),
            theta_r: 0.1,
            lambda_t: 0.95,
            s_b: 0.5,
            map: MapParams::default(),
            drives: 1,
            n_m: 61,
            motor_rate: 0.1,
            speed: 0.15,
            heading_gain: 2.0,
            obstacle: Obstacle::Avoidance,
            avoid: AvoidParams {
                distance: 0.2,
                turn: 2.0,
                ..AvoidParams::default()
            },
            patience: 20,
            wander: 8,
            confirm: 1,
            explore_turn: 1.2,
            contact_heading: true,
            path_integration,
        }
    }
}

impl Default for TransitionParams {
    fn default() -> Self {
        Self::for_front_end(FrontEndKind::Visual)
    }
}
