//! The `[person]` table: a second agent that walks through the free space (paper 002,
//! where the robot learns its map by watching a person through a ceiling camera). Its
//! checks against the rest of the arena are in `person_check.rs`.

use serde::{Deserialize, Serialize};

use crate::color::Rgb;

/// How the person chooses where to walk.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PersonModeKind {
    /// Random way-points drawn in the free space the person can reach, each walked to
    /// along a geodesic path.
    #[default]
    Waypoints,
    /// The way-points of `points`, in order (looped when `looped`).
    Scripted,
    /// Stand still at `start`.
    Stand,
}

/// The `[person]` table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PersonConfig {
    /// Where the person starts (m).
    pub start: [f64; 2],
    /// How the person chooses where to walk.
    #[serde(default)]
    pub mode: PersonModeKind,
    /// Way-points of the `scripted` mode (m).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub points: Vec<[f64; 2]>,
    /// Whether the `scripted` mode starts again at the first point after the last.
    #[serde(default = "default_looped")]
    pub looped: bool,
    /// Body radius (m): a disc, as obstacles, range sensors and cameras see it.
    #[serde(default = "default_radius")]
    pub radius: f64,
    /// Height, as the robot's camera sees it (m).
    #[serde(default = "default_height")]
    pub height: f64,
    /// Colour, as the robot's camera sees it.
    #[serde(default = "default_color")]
    pub color: Rgb,
    /// Mean walking speed (m/s).
    #[serde(default = "default_speed")]
    pub speed: f64,
    /// Relative standard deviation of the speed, drawn afresh for every leg between
    /// way-points (0.1 = 10 %); the draw is clamped to [0.5, 1.5] × `speed`.
    #[serde(default = "default_speed_noise")]
    pub speed_noise: f64,
    /// Probability of a pause on reaching a way-point.
    #[serde(default = "default_pause_probability")]
    pub pause_probability: f64,
    /// Shortest and longest pause (s); a pause's length is uniform in between.
    #[serde(default = "default_pause_seconds")]
    pub pause_seconds: [f64; 2],
}

impl PersonConfig {
    /// A person at `start` with every other key at its default.
    pub fn at(start: [f64; 2]) -> Self {
        Self {
            start,
            mode: PersonModeKind::default(),
            points: Vec::new(),
            looped: default_looped(),
            radius: default_radius(),
            height: default_height(),
            color: default_color(),
            speed: default_speed(),
            speed_noise: default_speed_noise(),
            pause_probability: default_pause_probability(),
            pause_seconds: default_pause_seconds(),
        }
    }
}

fn default_looped() -> bool {
    true
}
fn default_radius() -> f64 {
    0.25
}
fn default_height() -> f64 {
    1.7
}
fn default_color() -> Rgb {
    Rgb([220, 110, 30])
}
fn default_speed() -> f64 {
    1.0
}
fn default_speed_noise() -> f64 {
    0.1
}
fn default_pause_probability() -> f64 {
    0.3
}
fn default_pause_seconds() -> [f64; 2] {
    [1.0, 5.0]
}
